// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFocusStyleWeights.h"

#include "CityViewJson.h"
#include "FocusZones.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"

#include "vtk_jsoncpp.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

vtkStandardNewMacro(vtkFocusStyleWeights);

namespace
{
using urbanlens::FocusMetric;

bool IsTrue(std::string v)
{
  std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
  if (v == "true" || v == "yes" || v == "y")
    return true;
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  return end && end != v.c_str() && *end == '\0' && std::isfinite(x) && x != 0.0;
}

bool SameName(const std::string& a, const std::string& b)
{
  return a.size() == b.size() &&
    std::equal(a.begin(), a.end(), b.begin(),
      [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
}

// Landmark building indices from the attribute table the reader writes.
void AttributeLandmarks(vtkFieldData* fd, const std::string& name, std::vector<char>& landmark)
{
  if (name.empty())
    return;
  auto* index = vtkIntArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeIndex"));
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName"));
  auto* values = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue"));
  if (!index || !names || !values)
    return;
  const vtkIdType n = std::min(
    { index->GetNumberOfTuples(), names->GetNumberOfValues(), values->GetNumberOfValues() });
  for (vtkIdType i = 0; i < n; ++i)
  {
    const int b = index->GetValue(i);
    if (b >= 0 && b < static_cast<int>(landmark.size()) && SameName(names->GetValue(i), name) &&
      IsTrue(values->GetValue(i)))
      landmark[b] = 1;
  }
}
}

const char* vtkFocusStyleWeights::GetMetricName(int metric)
{
  switch (metric)
  {
    case Euclidean3D:
      return "3d";
    case Ground2D:
      return "ground";
    case CityBlock2D:
      return "cityblock";
    case BuildingRank:
      return "rank";
    default:
      return "unknown";
  }
}

const char* vtkFocusStyleWeights::GetMultiFocusName(int mode)
{
  switch (mode)
  {
    case NearestFocus:
      return "nearest";
    case InverseDistance:
      return "inverse";
    case PaperWeights:
      return "paper";
    default:
      return "unknown";
  }
}

int vtkFocusStyleWeights::FindNearestBuilding(double x, double y) const
{
  if (!this->Ranking)
    return -1;
  const int t = this->Ranking->Nearest(x, y);
  return t >= 0 ? this->TreeIndex[t] : -1;
}

vtkFocusStyleWeights::vtkFocusStyleWeights() = default;
vtkFocusStyleWeights::~vtkFocusStyleWeights() = default;

void vtkFocusStyleWeights::UpdateGeometryCache(vtkPolyData* input, int nb)
{
  const vtkMTimeType time =
    std::max(input->GetMTime(), input->GetPoints() ? input->GetPoints()->GetMTime() : 0);
  if (input == this->CachedInput && time == this->CachedTime &&
    static_cast<int>(this->Boxes.size()) == nb)
    return;
  auto* cellBuilding = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("BuildingIndex"));
  this->Boxes.assign(nb,
    { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
      -VTK_DOUBLE_MAX });
  const vtkIdType np = input->GetNumberOfPoints();
  this->PointBuilding.assign(np, -1);
  // Each cell's building onto its points, then one pass over the points.
  vtkIdType cellId = 0;
  for (vtkCellArray* cells :
    { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
      continue;
    auto it = vtk::TakeSmartPointer(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cellId)
    {
      const int b = cellBuilding->GetValue(cellId);
      if (b < 0 || b >= nb)
        continue;
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      for (vtkIdType k = 0; k < n; ++k)
        this->PointBuilding[ids[k]] = b;
    }
  }
  // The reader's points are float32: read them straight from the array.
  auto* floats =
    input->GetPoints() ? vtkFloatArray::SafeDownCast(input->GetPoints()->GetData()) : nullptr;
  const float* raw = floats ? floats->GetPointer(0) : nullptr;
  for (vtkIdType p = 0; p < np; ++p)
  {
    const int b = this->PointBuilding[p];
    if (b < 0)
      continue;
    double x[3];
    if (raw)
    {
      x[0] = raw[3 * p];
      x[1] = raw[3 * p + 1];
      x[2] = raw[3 * p + 2];
    }
    else
      input->GetPoint(p, x);
    auto& box = this->Boxes[b];
    for (int a = 0; a < 3; ++a)
    {
      box[2 * a] = std::min(box[2 * a], x[a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], x[a]);
    }
  }
  // The R-tree of the footprint boxes; buildings without geometry stay out.
  this->TreeIndex.clear();
  std::vector<std::array<double, 4>> treeBoxes;
  for (int b = 0; b < nb; ++b)
    if (this->Boxes[b][0] <= this->Boxes[b][1])
    {
      this->TreeIndex.push_back(b);
      treeBoxes.push_back(
        { this->Boxes[b][0], this->Boxes[b][1], this->Boxes[b][2], this->Boxes[b][3] });
    }
  this->Ranking.reset(new urbanlens::FootprintRanking(treeBoxes));
  this->CachedInput = input;
  this->CachedTime = time;
}

bool vtkFocusStyleWeights::ReadLandmarkFile(
  const std::string& path, std::vector<std::string>& ids, std::string& error)
{
  Json::Value root;
  if (!urbanlens::ReadCityViewJson(path, "landmark", false, root, error))
    return false;
  const Json::Value* list = &root;
  if (root.isObject())
    list = root.isMember("landmarks") ? &root["landmarks"] : nullptr;
  if (!list || !list->isArray())
  {
    error = path + ": expected {\"landmarks\": [\"gml:id\", ...]} or an array of ids";
    return false;
  }
  std::vector<std::string> result;
  for (Json::ArrayIndex i = 0; i < list->size(); ++i)
  {
    if (!(*list)[i].isString())
    {
      error = path + ": landmark " + std::to_string(i) + " is not a string";
      return false;
    }
    result.push_back((*list)[i].asString());
  }
  ids = std::move(result);
  return true;
}

void vtkFocusStyleWeights::AddFocusBuilding(const std::string& id)
{
  this->FocusBuildings.push_back(id);
  this->Modified();
}

void vtkFocusStyleWeights::RemoveAllFocusBuildings()
{
  if (!this->FocusBuildings.empty())
  {
    this->FocusBuildings.clear();
    this->Modified();
  }
}

void vtkFocusStyleWeights::AddFocusPoint(double x, double y, double z)
{
  this->FreeFocusPoints.push_back({ x, y, z });
  this->Modified();
}

void vtkFocusStyleWeights::RemoveAllFocusPoints()
{
  if (!this->FreeFocusPoints.empty())
  {
    this->FreeFocusPoints.clear();
    this->Modified();
  }
}

void vtkFocusStyleWeights::AddLandmark(const std::string& id)
{
  this->Landmarks.push_back(id);
  this->Modified();
}

void vtkFocusStyleWeights::RemoveAllLandmarks()
{
  if (!this->Landmarks.empty())
  {
    this->Landmarks.clear();
    this->Modified();
  }
}

int vtkFocusStyleWeights::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  output->ShallowCopy(input);
  this->FocusPoints.clear();

  auto* cellBuilding = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("BuildingIndex"));
  auto* ids = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BuildingIds"));
  if (!cellBuilding || !ids || cellBuilding->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    vtkErrorMacro("input has no BuildingIndex cell array or BuildingIds field array "
                  "(not the output of vtkCityGMLBuildingReader)");
    return 0;
  }
  const double* z = this->Zones;
  if (this->Metric != BuildingRank && !(z[0] >= 0.0 && z[0] < z[1] && z[1] < z[2]))
  {
    vtkErrorMacro(
      "zones must increase: 0 <= d0 < d1 < d2, not " << z[0] << ", " << z[1] << ", " << z[2]);
    return 0;
  }
  const int* nz = this->RankZones;
  if (this->Metric == BuildingRank && (nz[0] < 1 || nz[1] < 1 || nz[2] < 1))
  {
    vtkErrorMacro("rank zones need at least one building each, not " << nz[0] << ", " << nz[1]
                                                                     << ", " << nz[2]);
    return 0;
  }

  const int nb = static_cast<int>(ids->GetNumberOfValues());
  this->UpdateGeometryCache(input, nb);
  const std::vector<std::array<double, 6>>& boxes = this->Boxes;
  const std::vector<int>& pointBuilding = this->PointBuilding;
  const vtkIdType np = input->GetNumberOfPoints();

  // Focus points: building centres first, then the free points.
  std::map<std::string, int> byId;
  for (int b = 0; b < nb; ++b)
    byId.emplace(ids->GetValue(b), b);
  std::vector<int> focusBuilding;
  for (const std::string& id : this->FocusBuildings)
  {
    auto it = byId.find(id);
    if (it == byId.end())
    {
      vtkErrorMacro(
        "no building with gml:id '" << id << "' (the input has " << nb << " buildings)");
      return 0;
    }
    const auto& box = boxes[it->second];
    if (box[0] > box[1])
    {
      vtkErrorMacro("focus building '" << id << "' has no geometry");
      return 0;
    }
    this->FocusPoints.push_back(
      { 0.5 * (box[0] + box[1]), 0.5 * (box[2] + box[3]), 0.5 * (box[4] + box[5]) });
    focusBuilding.push_back(it->second);
  }
  for (const auto& p : this->FreeFocusPoints)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro("focus point is not finite");
      return 0;
    }
    this->FocusPoints.push_back(p);
    focusBuilding.push_back(-1);
  }
  const int nf = static_cast<int>(this->FocusPoints.size());
  if (nf == 0)
  {
    vtkErrorMacro("no focus: add a focus building or a focus point");
    return 0;
  }
  if (nf > MaximumFocusPoints)
  {
    vtkErrorMacro("at most " << MaximumFocusPoints << " focus points, not " << nf);
    return 0;
  }

  // Landmarks.
  std::vector<char> landmark(nb, 0);
  for (const std::string& id : this->Landmarks)
  {
    auto it = byId.find(id);
    if (it == byId.end())
    {
      vtkErrorMacro("no building with gml:id '" << id << "' to tag as landmark");
      return 0;
    }
    landmark[it->second] = 1;
  }
  AttributeLandmarks(input->GetFieldData(), this->LandmarkAttribute, landmark);

  const auto metric = static_cast<FocusMetric>(this->Metric);
  const auto mode = static_cast<urbanlens::MultiFocusMode>(this->MultiFocus);
  // Per building and focus: the distance that enters Eq. 2.
  std::vector<std::vector<double>> buildingDistance(nb, std::vector<double>(nf, 0.0));
  if (this->Metric == BuildingRank)
  {
    const int n = nz[0] + nz[1] + nz[2];
    this->EffectiveZones[0] = static_cast<double>(nz[0]) / n;
    this->EffectiveZones[1] = static_cast<double>(nz[0] + nz[1]) / n;
    this->EffectiveZones[2] = 1.0;
    std::vector<std::array<double, 4>> footprints(nb);
    for (int b = 0; b < nb; ++b)
      footprints[b] = { boxes[b][0], boxes[b][1], boxes[b][2], boxes[b][3] };
    const std::vector<int>& treeIndex = this->TreeIndex;
    const urbanlens::FootprintRanking& ranking = *this->Ranking;
    for (int f = 0; f < nf; ++f)
    {
      const auto& p = this->FocusPoints[f];
      const std::array<double, 4> focusBox = focusBuilding[f] >= 0
        ? footprints[focusBuilding[f]]
        : std::array<double, 4>{ p[0], p[0], p[1], p[1] };
      const std::vector<int> rank = ranking.Rank(focusBox, n);
      for (int b = 0; b < nb; ++b)
        buildingDistance[b][f] = std::numeric_limits<double>::infinity();
      for (std::size_t t = 0; t < treeIndex.size(); ++t)
        if (rank[t] > 0)
          buildingDistance[treeIndex[t]][f] = static_cast<double>(rank[t]) / n;
    }
  }
  else
  {
    std::copy(z, z + 3, this->EffectiveZones);
    for (int b = 0; b < nb; ++b)
      for (int f = 0; f < nf; ++f)
        buildingDistance[b][f] = boxes[b][0] <= boxes[b][1]
          ? urbanlens::BoxDistance(metric, boxes[b].data(), this->FocusPoints[f].data())
          : std::numeric_limits<double>::infinity();
  }
  const double* ez = this->EffectiveZones;

  vtkNew<vtkFloatArray> table;
  table->SetName("BuildingStyleWeights");
  table->SetNumberOfComponents(4);
  table->SetNumberOfTuples(nb);
  vtkNew<vtkDoubleArray> nearest;
  nearest->SetName("BuildingFocusDistance");
  nearest->SetNumberOfTuples(nb);
  std::vector<std::array<double, 3>> buildingWeights(nb);
  for (int b = 0; b < nb; ++b)
  {
    buildingWeights[b] = landmark[b]
      ? std::array<double, 3>{ 1.0, 0.0, 0.0 }
      : urbanlens::CombineFoci(buildingDistance[b], mode, ez[0], ez[1], ez[2]);
    const auto& w = buildingWeights[b];
    table->SetTuple4(b, w[0], w[1], w[2], landmark[b] ? 1.0 : 0.0);
    nearest->SetValue(b, *std::min_element(buildingDistance[b].begin(), buildingDistance[b].end()));
  }

  // Point weights.
  const bool perPoint = this->Composition == PerPoint && this->Metric != BuildingRank;
  if (this->ComputePointWeights)
  {
    vtkNew<vtkFloatArray> weights;
    weights->SetName("StyleWeights");
    weights->SetNumberOfComponents(3);
    weights->SetNumberOfTuples(np);
    std::vector<double> d(nf);
    for (vtkIdType p = 0; p < np; ++p)
    {
      const int b = pointBuilding[p];
      std::array<double, 3> w;
      if (b >= 0 && (!perPoint || landmark[b]))
        w = buildingWeights[b];
      else if (this->Metric == BuildingRank)
      {
        // No building of its own: ranked as the nearest building.
        double x[3];
        input->GetPoint(p, x);
        const int near = this->FindNearestBuilding(x[0], x[1]);
        w = near >= 0 ? buildingWeights[near] : std::array<double, 3>{ 0.0, 0.0, 1.0 };
      }
      else
      {
        double x[3];
        input->GetPoint(p, x);
        for (int f = 0; f < nf; ++f)
          d[f] = urbanlens::PointDistance(metric, x, this->FocusPoints[f].data());
        w = urbanlens::CombineFoci(d, mode, ez[0], ez[1], ez[2]);
      }
      weights->SetTuple3(p, w[0], w[1], w[2]);
    }
    output->GetPointData()->AddArray(weights);
  }

  // One definition of a building's zone, whatever the composition: its row.
  vtkNew<vtkIntArray> counts;
  counts->SetName("ZoneBuildingCounts");
  counts->SetNumberOfTuples(3);
  counts->FillValue(0);
  for (int b = 0; b < nb; ++b)
  {
    if (boxes[b][0] > boxes[b][1])
      continue;
    const auto& w = buildingWeights[b];
    const int style = static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
    counts->SetValue(style, counts->GetValue(style) + 1);
  }
  vtkNew<vtkDoubleArray> focus;
  focus->SetName("FocusPoints");
  focus->SetNumberOfComponents(3);
  for (const auto& p : this->FocusPoints)
    focus->InsertNextTuple(p.data());
  output->GetFieldData()->AddArray(table);
  output->GetFieldData()->AddArray(nearest);
  output->GetFieldData()->AddArray(focus);
  output->GetFieldData()->AddArray(counts);
  return 1;
}

void vtkFocusStyleWeights::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FocusBuildings:";
  for (const auto& id : this->FocusBuildings)
    os << " " << id;
  os << "\n" << indent << "FreeFocusPoints:";
  for (const auto& p : this->FreeFocusPoints)
    os << " (" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  os << "\n" << indent << "Landmarks:";
  for (const auto& id : this->Landmarks)
    os << " " << id;
  os << "\n" << indent << "LandmarkAttribute: " << this->LandmarkAttribute << "\n";
  os << indent << "Metric: " << GetMetricName(this->Metric) << "\n";
  os << indent << "Zones: " << this->Zones[0] << ", " << this->Zones[1] << ", " << this->Zones[2]
     << "\n";
  os << indent << "RankZones: " << this->RankZones[0] << ", " << this->RankZones[1] << ", "
     << this->RankZones[2] << "\n";
  os << indent << "Composition: " << (this->Composition == PerPoint ? "PerPoint" : "PerBuilding")
     << "\n";
  os << indent << "MultiFocus: " << GetMultiFocusName(this->MultiFocus) << "\n";
  os << indent << "ComputePointWeights: " << this->ComputePointWeights << "\n";
}
