// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the city view's focus setups (vtkCityViewSetup, the
// CLI's `--setup FILE`) and attribute queries (vtkBuildingQuery,
// `--focus-where`), applied as `urbanlens city` applies them to a real
// model read once at start (Data/zurich-lod2-citygml1.xml: 4 buildings, 6
// parts, numeric, text and repeated attributes): ids looked up, queries
// matched, the style weights computed on the CPU.
// The input is SETUP [NUL QUERY [LF QUERY ...]]: a setup document, then
// query texts as given on the command line.
// Properties, not only "no crash": a refusal is one line naming the file;
// whatever Read accepts passes Check and survives Write and Read unchanged
// (strings that are not UTF-8 excepted: Write replaces their bad bytes); a
// query survives GetQuery and SetQuery; Match lists buildings ascending,
// in range, or says why not; the weights are finite and sum to one.
#include "FuzzCommon.h"

#include "vtkBuildingQuery.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityViewSetup.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include <utf8.h> // utfcpp

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
struct Model
{
  vtkSmartPointer<vtkPolyData> Triangles;
  vtkStringArray* Ids = nullptr;
  double Origin[3] = { 0, 0, 0 };
};

const Model& City()
{
  static const Model model = [] {
    fuzz::Folder(); // silences VTK before the reader's first message
    Model m;
    vtkNew<vtkCityGMLBuildingReader> reader;
    reader->SetFileName(URBANLENS_FUZZ_CITY_MODEL);
    vtkNew<vtkCityGMLTriangulator> triangles;
    triangles->SetInputConnection(reader->GetOutputPort());
    triangles->Update();
    m.Triangles = triangles->GetOutput();
    m.Ids =
      vtkStringArray::SafeDownCast(m.Triangles->GetFieldData()->GetAbstractArray("BuildingIds"));
    const double* origin = reader->GetLocalOrigin();
    std::copy(origin, origin + 3, m.Origin);
    if (!m.Ids || m.Ids->GetNumberOfValues() < 2 || m.Triangles->GetNumberOfPolys() == 0)
      std::abort(); // the model is missing: every run would test nothing
    return m;
  }();
  return model;
}

bool OneLineNaming(const std::string& error, const std::string& file)
{
  return error.rfind(file + ": ", 0) == 0 && error.find_first_of("\n\r") == std::string::npos;
}

bool SameText(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i] && utf8::is_valid(a[i].begin(), a[i].end()))
      return false;
  return true;
}

bool Same(const vtkCityViewSetup::Settings& a, const vtkCityViewSetup::Settings& b)
{
  const vtkCityViewSetup::Camera &c = a.View, &d = b.View;
  return SameText(a.FocusIds, b.FocusIds) && a.FocusPoints == b.FocusPoints &&
    SameText(a.FocusWhere, b.FocusWhere) && SameText(a.Landmarks, b.Landmarks) &&
    a.Metric == b.Metric && std::equal(a.Zones, a.Zones + 3, b.Zones) &&
    std::equal(a.RankZones, a.RankZones + 3, b.RankZones) && a.Composition == b.Composition &&
    a.MultiFocus == b.MultiFocus && c.Valid == d.Valid &&
    std::equal(c.Position, c.Position + 3, d.Position) &&
    std::equal(c.FocalPoint, c.FocalPoint + 3, d.FocalPoint) &&
    std::equal(c.ViewUp, c.ViewUp + 3, d.ViewUp) && c.ViewAngle == d.ViewAngle;
}

// One query as `--focus-where TEXT` runs; the matched buildings' ids join `focus`.
void Query(const std::string& text, bool mustParse, std::vector<std::string>& focus)
{
  const Model& m = City();
  vtkNew<vtkBuildingQuery> query;
  std::string error;
  if (!query->SetQuery(text, error))
  {
    if (mustParse || error.empty() || error.find_first_of("\n\r") != std::string::npos)
      std::abort();
    return;
  }
  vtkNew<vtkBuildingQuery> again;
  if (!again->SetQuery(query->GetQuery(), error) ||
    again->GetAttributeName() != query->GetAttributeName() ||
    again->GetAttributeValue() != query->GetAttributeValue() ||
    again->GetOperator() != query->GetOperator())
    std::abort();
  std::vector<int> buildings;
  const int n = static_cast<int>(m.Ids->GetNumberOfValues());
  if (!query->Match(m.Triangles->GetFieldData(), n, buildings, error))
  {
    if (error.empty() || error.find_first_of("\n\r") != std::string::npos || !buildings.empty())
      std::abort();
    return;
  }
  if (buildings.empty() || buildings.front() < 0 || buildings.back() >= n ||
    std::adjacent_find(buildings.begin(), buildings.end(), std::greater_equal<int>()) !=
      buildings.end())
    std::abort();
  for (int b : buildings)
    if (std::find(focus.begin(), focus.end(), m.Ids->GetValue(b)) == focus.end())
      focus.push_back(m.Ids->GetValue(b));
}

bool Known(const std::vector<std::string>& ids)
{
  for (const std::string& id : ids)
    if (City().Ids->LookupValue(id) < 0)
      return false;
  return true;
}

// Every row of `a` (`components` values, the first three the style
// proportions) finite, in [0, 1], the three summing to one.
void CheckWeights(vtkDataArray* a, int components)
{
  if (!a || a->GetNumberOfComponents() != components)
    std::abort();
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
  {
    double sum = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double w = a->GetComponent(i, k);
      if (!(w >= -1e-6 && w <= 1 + 1e-6))
        std::abort();
      sum += w;
    }
    if (std::abs(sum - 1) > 1e-4)
      std::abort();
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const Model& m = City();
  const auto* nul = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t setupSize = nul ? static_cast<std::size_t>(nul - data) : size;
  std::vector<std::string> lines;
  if (nul)
  {
    std::string line;
    for (const std::uint8_t* p = nul + 1; p <= data + size; ++p)
    {
      if (p == data + size || *p == '\n')
      {
        lines.push_back(line);
        line.clear();
      }
      else
        line += static_cast<char>(*p);
    }
  }

  const std::string file = fuzz::WriteInput("setup.json", data, setupSize);
  vtkNew<vtkCityViewSetup> setup;
  std::string error;
  vtkCityViewSetup::Settings s; // the defaults where the document is refused, as the CLI's
  if (setup->Read(file, error))
  {
    s = setup->GetSettings();
    if (!vtkCityViewSetup::Check(s, error))
      std::abort();
    const std::string copy = fuzz::Folder() + "/copy.json";
    vtkNew<vtkCityViewSetup> again;
    if (!setup->Write(copy, error) || !again->Read(copy, error) || !Same(s, again->GetSettings()))
      std::abort();
  }
  else if (!OneLineNaming(error, file))
    std::abort();

  // As `urbanlens city` resolves them: ids must name buildings of the file,
  // every query's matches join the focus buildings, at most 16 foci.
  std::vector<std::string> focus = s.FocusIds;
  for (const std::string& q : s.FocusWhere)
    Query(q, true, focus);
  for (const std::string& q : lines)
    Query(q, false, focus);
  if (!Known(s.FocusIds) || !Known(s.Landmarks) || (focus.empty() && s.FocusPoints.empty()) ||
    focus.size() + s.FocusPoints.size() >
      static_cast<std::size_t>(vtkFocusStyleWeights::MaximumFocusPoints))
    return 0;
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(m.Triangles);
  for (const std::string& id : focus)
    weights->AddFocusBuilding(id);
  for (const auto& p : s.FocusPoints)
    weights->AddFocusPoint(
      p[0] - m.Origin[0], p[1] - m.Origin[1], p.size() > 2 ? p[2] - m.Origin[2] : 0.0);
  for (const std::string& id : s.Landmarks)
    weights->AddLandmark(id);
  weights->SetMetric(s.Metric);
  weights->SetZones(s.Zones[0], s.Zones[1], s.Zones[2]);
  weights->SetRankZones(s.RankZones[0], s.RankZones[1], s.RankZones[2]);
  weights->SetComposition(s.Composition);
  weights->SetMultiFocus(s.MultiFocus);
  weights->Update();
  vtkPolyData* out = weights->GetOutput();
  CheckWeights(out->GetPointData()->GetArray("StyleWeights"), 3);
  CheckWeights(out->GetFieldData()->GetArray("BuildingStyleWeights"), 4);
  auto* counts = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("ZoneBuildingCounts"));
  if (!counts || counts->GetNumberOfValues() != 3 ||
    counts->GetValue(0) + counts->GetValue(1) + counts->GetValue(2) != m.Ids->GetNumberOfValues())
    std::abort();
  return 0;
}
