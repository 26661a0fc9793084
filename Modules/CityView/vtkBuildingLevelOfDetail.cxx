// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBuildingLevelOfDetail.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

vtkStandardNewMacro(vtkBuildingLevelOfDetail);

namespace
{
// vtkCityModelReader::GroundSurface, WallSurface, RoofSurface (CityView does not link IO).
constexpr int GroundType = 3, WallType = 1, RoofType = 2;

using P2 = std::array<double, 2>;

double Cross(const P2& o, const P2& a, const P2& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Counter-clockwise convex hull (Andrew's monotone chain), collinear points dropped.
std::vector<P2> Hull(std::vector<P2> p)
{
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3)
    return {};
  std::vector<P2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    while (k >= 2 && Cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
  {
    while (k >= t && Cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

vtkIntArray* BuildingsOf(vtkPolyData* data)
{
  return data ? vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("BuildingIndex")) : nullptr;
}

// Cells of `data` grouped by building: order[start[b] .. start[b + 1]).
void GroupByBuilding(
  vtkPolyData* data, int buildings, std::vector<vtkIdType>& start, std::vector<vtkIdType>& order)
{
  start.assign(static_cast<std::size_t>(buildings) + 1, 0);
  order.clear();
  vtkIntArray* b = BuildingsOf(data);
  if (!b)
    return;
  const vtkIdType n = data->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int bi = b->GetValue(c);
    if (bi >= 0 && bi < buildings)
      ++start[bi + 1];
  }
  for (int i = 0; i < buildings; ++i)
    start[i + 1] += start[i];
  order.resize(static_cast<std::size_t>(start[buildings]));
  std::vector<vtkIdType> next(start.begin(), start.end() - 1);
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int bi = b->GetValue(c);
    if (bi >= 0 && bi < buildings)
      order[next[bi]++] = c;
  }
}

// Copies cells of one source into the output: their points once each (a
// map per source), point and cell arrays by name, defaults where the source
// lacks one.
class CellCopier
{
public:
  CellCopier(vtkPolyData* out, vtkPolyData* src)
    : Out(out)
    , Src(src)
    , PointMap(src ? src->GetNumberOfPoints() : 0, -1)
  {
    if (!src)
      return;
    Match(out->GetCellData(), src->GetCellData(), this->CellArrays);
    Match(out->GetPointData(), src->GetPointData(), this->PointArrays);
  }

  void Copy(vtkIdType cell, unsigned char form)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    this->Src->GetCellPoints(cell, n, pts);
    this->Ids.resize(static_cast<std::size_t>(n));
    for (vtkIdType k = 0; k < n; ++k)
    {
      vtkIdType& mapped = this->PointMap[pts[k]];
      if (mapped < 0)
      {
        double x[3];
        this->Src->GetPoint(pts[k], x);
        mapped = this->Out->GetPoints()->InsertNextPoint(x);
        Append(this->Out->GetPointData(), this->PointArrays, pts[k]);
      }
      this->Ids[k] = mapped;
    }
    this->Out->GetPolys()->InsertNextCell(n, this->Ids.data());
    Append(this->Out->GetCellData(), this->CellArrays, cell);
    vtkUnsignedCharArray::SafeDownCast(this->Out->GetCellData()->GetArray("LevelOfDetailForm"))
      ->InsertNextValue(form);
  }

private:
  // For every output array (but the form), the source's of the same name, class and width.
  static void Match(vtkDataSetAttributes* out, vtkDataSetAttributes* src,
    std::vector<std::pair<vtkAbstractArray*, vtkAbstractArray*>>& pairs)
  {
    for (int i = 0; i < out->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* o = out->GetAbstractArray(i);
      if (!o->GetName() || std::string(o->GetName()) == "LevelOfDetailForm")
        continue;
      vtkAbstractArray* s = src->GetAbstractArray(o->GetName());
      if (s &&
        (s->GetDataType() != o->GetDataType() ||
          s->GetNumberOfComponents() != o->GetNumberOfComponents()))
        s = nullptr;
      pairs.emplace_back(o, s);
    }
  }

  static void Append(vtkDataSetAttributes*,
    const std::vector<std::pair<vtkAbstractArray*, vtkAbstractArray*>>& pairs, vtkIdType from)
  {
    for (const auto& p : pairs)
    {
      const vtkIdType to = p.first->GetNumberOfTuples();
      if (p.second)
        p.first->InsertTuple(to, from, p.second);
      else if (auto* strings = vtkStringArray::SafeDownCast(p.first))
        strings->InsertNextValue("");
      else if (auto* numbers = vtkDataArray::SafeDownCast(p.first))
      {
        // No texture where the source has none (-1); zero else (no material: alpha 0).
        const double v = std::string(numbers->GetName()) == "TextureIndex" ? -1.0 : 0.0;
        numbers->InsertNextTuple(std::vector<double>(numbers->GetNumberOfComponents(), v).data());
      }
    }
  }

  vtkPolyData* Out;
  vtkPolyData* Src;
  std::vector<vtkIdType> PointMap;
  std::vector<vtkIdType> Ids;
  std::vector<std::pair<vtkAbstractArray*, vtkAbstractArray*>> CellArrays, PointArrays;
};

// The block of one building into `blocks` (arrays BuildingIndex, SurfaceType,
// Normal, LOD of the detailed input's types).
void MakeBlock(
  vtkPolyData* detailed, const vtkIdType* cells, vtkIdType count, int building, vtkPolyData* blocks)
{
  vtkDataArray* type = detailed->GetCellData()->GetArray("SurfaceType");
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  std::vector<P2> all;
  // Ground triangles in 2D on a 1 mm grid, each turned counter-clockwise.
  std::map<std::pair<std::int64_t, std::int64_t>, int> vertexOf;
  std::vector<P2> vertices;
  std::vector<std::array<int, 3>> triangles;
  auto vertex = [&](double x, double y) {
    const std::pair<std::int64_t, std::int64_t> key{ std::llround(x * 1000.0),
      std::llround(y * 1000.0) };
    auto it = vertexOf.emplace(key, static_cast<int>(vertices.size()));
    if (it.second)
      vertices.push_back({ x, y }); // the first point on the grid cell, not the cell
    return it.first->second;
  };
  for (vtkIdType i = 0; i < count; ++i)
  {
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    detailed->GetCellPoints(cells[i], n, pts);
    std::vector<int> ring;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      detailed->GetPoint(pts[k], x);
      zmin = std::min(zmin, x[2]);
      zmax = std::max(zmax, x[2]);
      all.push_back({ x[0], x[1] });
      ring.push_back(vertex(x[0], x[1]));
    }
    if (n != 3 || !type || static_cast<int>(type->GetComponent(cells[i], 0)) != GroundType)
      continue;
    std::array<int, 3> t{ ring[0], ring[1], ring[2] };
    const double area = Cross(vertices[t[0]], vertices[t[1]], vertices[t[2]]);
    if (std::abs(area) < 1e-9)
      continue;
    if (area < 0)
      std::swap(t[1], t[2]);
    triangles.push_back(t);
  }
  if (count == 0)
    return;
  // Outline: directed edges of the counter-clockwise triangles that no
  // neighbour runs back along (the outer ring counter-clockwise, courtyards clockwise).
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k)
    {
      const int a = t[k], b = t[(k + 1) % 3];
      auto back = edges.find({ b, a });
      if (back != edges.end() && back->second > 0)
      {
        if (--back->second == 0)
          edges.erase(back);
      }
      else
        ++edges[{ a, b }];
    }
  if (triangles.empty() || edges.empty())
  {
    // No ground surface: the hull of the building on the ground, as a fan.
    triangles.clear();
    edges.clear();
    vertexOf.clear();
    vertices.clear();
    const std::vector<P2> hull = Hull(all);
    for (const P2& p : hull)
      vertices.push_back(p);
    for (std::size_t k = 1; k + 1 < hull.size(); ++k)
      triangles.push_back({ 0, static_cast<int>(k), static_cast<int>(k + 1) });
    for (std::size_t k = 0; k < hull.size(); ++k)
      edges[{ static_cast<int>(k), static_cast<int>((k + 1) % hull.size()) }] = 1;
    if (triangles.empty())
      return;
  }
  vtkPoints* points = blocks->GetPoints();
  const vtkIdType base = points->GetNumberOfPoints();
  const vtkIdType nv = static_cast<vtkIdType>(vertices.size());
  for (const P2& v : vertices)
    points->InsertNextPoint(v[0], v[1], zmin);
  for (const P2& v : vertices)
    points->InsertNextPoint(v[0], v[1], zmax);
  auto* buildingIndex = BuildingsOf(blocks);
  vtkDataArray* types = blocks->GetCellData()->GetArray("SurfaceType");
  vtkDataArray* normals = blocks->GetCellData()->GetArray("Normal");
  vtkDataArray* lods = blocks->GetCellData()->GetArray("LOD");
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c, int surface, const double normal[3]) {
    const vtkIdType ids[3] = { a, b, c };
    blocks->GetPolys()->InsertNextCell(3, ids);
    buildingIndex->InsertNextValue(building);
    types->InsertNextTuple1(surface);
    normals->InsertNextTuple(normal);
    lods->InsertNextTuple1(1);
  };
  const double down[3] = { 0, 0, -1 }, up[3] = { 0, 0, 1 };
  for (const auto& t : triangles)
    add(base + t[0], base + t[2], base + t[1], GroundType, down);
  for (const auto& e : edges)
    for (int copies = 0; copies < e.second; ++copies)
    {
      const P2& a = vertices[e.first.first];
      const P2& b = vertices[e.first.second];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      if (len <= 0)
        continue;
      // The interior is on the left of a -> b: outward is to the right.
      const double n[3] = { (b[1] - a[1]) / len, -(b[0] - a[0]) / len, 0.0 };
      const vtkIdType a0 = base + e.first.first, b0 = base + e.first.second;
      add(a0, b0, b0 + nv, WallType, n);
      add(a0, b0 + nv, a0 + nv, WallType, n);
    }
  for (const auto& t : triangles)
    add(base + nv + t[0], base + nv + t[1], base + nv + t[2], RoofType, up);
}
}

vtkBuildingLevelOfDetail::vtkBuildingLevelOfDetail()
{
  this->SetNumberOfInputPorts(3);
}

int vtkBuildingLevelOfDetail::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int vtkBuildingLevelOfDetail::SplitLevels(
  vtkPolyData* all, int lod, int coarseLod, vtkPolyData* detailed, vtkPolyData* coarse)
{
  vtkIntArray* building = BuildingsOf(all);
  vtkDataArray* lods = all->GetCellData()->GetArray("LOD");
  auto* ids = vtkStringArray::SafeDownCast(all->GetFieldData()->GetAbstractArray("BuildingIds"));
  const int buildings = ids ? static_cast<int>(ids->GetNumberOfValues()) : 0;
  std::vector<int> highest(buildings, -1);
  std::vector<std::array<bool, 5>> has(buildings, { false, false, false, false, false });
  const vtkIdType n = all->GetNumberOfCells();
  auto lodOf = [&](vtkIdType c) { return lods ? static_cast<int>(lods->GetComponent(c, 0)) : 0; };
  for (vtkIdType c = 0; building && c < n; ++c)
  {
    const int b = building->GetValue(c);
    if (b < 0 || b >= buildings)
      continue;
    const int l = std::min(4, std::max(0, lodOf(c)));
    highest[b] = std::max(highest[b], l);
    has[b][l] = true;
  }
  std::vector<int> detail(buildings, -1);
  int missing = 0;
  for (int b = 0; b < buildings; ++b)
  {
    if (highest[b] < 0)
      continue;
    detail[b] = lod < 0 ? highest[b] : (has[b][std::min(lod, 4)] ? lod : -1);
    missing += detail[b] < 0;
  }
  vtkNew<vtkIdList> keepDetail, keepCoarse;
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int b = building ? building->GetValue(c) : -1;
    if (b < 0 || b >= buildings)
    {
      keepDetail->InsertNextId(c); // belongs to no building: as it is
      continue;
    }
    const int l = lodOf(c);
    if (l == detail[b])
      keepDetail->InsertNextId(c);
    else if (l == coarseLod && detail[b] > coarseLod)
      keepCoarse->InsertNextId(c);
  }
  for (auto& pair :
    { std::make_pair(detailed, keepDetail.Get()), std::make_pair(coarse, keepCoarse.Get()) })
  {
    vtkPolyData* out = pair.first;
    if (!out)
      continue;
    out->Initialize();
    out->SetPoints(all->GetPoints());
    out->GetPointData()->PassData(all->GetPointData());
    out->GetFieldData()->PassData(all->GetFieldData());
    vtkNew<vtkCellArray> polys;
    out->GetCellData()->CopyAllocate(all->GetCellData(), pair.second->GetNumberOfIds());
    vtkNew<vtkIdList> pts;
    for (vtkIdType i = 0; i < pair.second->GetNumberOfIds(); ++i)
    {
      all->GetCellPoints(pair.second->GetId(i), pts);
      polys->InsertNextCell(pts);
      out->GetCellData()->CopyData(all->GetCellData(), pair.second->GetId(i), i);
    }
    out->SetPolys(polys);
  }
  return missing;
}

void vtkBuildingLevelOfDetail::UpdateCache(vtkPolyData* detailed, vtkPolyData* coarse, int nb)
{
  if (detailed == this->CachedDetailedInput && detailed->GetMTime() == this->CachedDetailed &&
    coarse == this->CachedCoarseInput && (!coarse || coarse->GetMTime() == this->CachedCoarse) &&
    static_cast<int>(this->CoarseForm.size()) == nb && this->CachedCoarseLOD == this->CoarseLOD)
    return;
  this->CachedCoarseLOD = this->CoarseLOD;
  this->CachedDetailedInput = detailed;
  this->CachedDetailed = detailed->GetMTime();
  this->CachedCoarseInput = coarse;
  this->CachedCoarse = coarse ? coarse->GetMTime() : 0;

  std::vector<vtkIdType> detailStart, detailOrder;
  GroupByBuilding(detailed, nb, detailStart, detailOrder);
  GroupByBuilding(coarse, nb, this->CoarseCellStart, this->CoarseCellOrder);
  vtkDataArray* lods = detailed->GetCellData()->GetArray("LOD");
  this->CoarseForm.assign(nb, Detailed);
  this->BlockCellStart.assign(static_cast<std::size_t>(nb) + 1, 0);
  this->Blocks = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataType(detailed->GetPoints() ? detailed->GetPoints()->GetDataType() : VTK_FLOAT);
  this->Blocks->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  this->Blocks->SetPolys(polys);
  // The block's arrays of the detailed input's types, so the copy matches them by name.
  for (const char* name : { "BuildingIndex", "SurfaceType", "Normal", "LOD" })
  {
    vtkDataArray* like = detailed->GetCellData()->GetArray(name);
    vtkSmartPointer<vtkDataArray> a;
    if (like)
      a.TakeReference(like->NewInstance());
    else if (std::string(name) == "BuildingIndex")
      a = vtkSmartPointer<vtkIntArray>::New();
    else if (std::string(name) == "Normal")
      a = vtkSmartPointer<vtkFloatArray>::New();
    else
      a = vtkSmartPointer<vtkUnsignedCharArray>::New();
    a->SetName(name);
    a->SetNumberOfComponents(std::string(name) == "Normal" ? 3 : 1);
    this->Blocks->GetCellData()->AddArray(a);
  }
  if (!vtkIntArray::SafeDownCast(this->Blocks->GetCellData()->GetArray("BuildingIndex")))
  {
    vtkErrorMacro(<< "BuildingIndex is not an int array");
    return;
  }
  for (int b = 0; b < nb; ++b)
  {
    const vtkIdType first = detailStart[b], count = detailStart[b + 1] - first;
    if (this->CoarseCellStart[b + 1] > this->CoarseCellStart[b])
      this->CoarseForm[b] = FileCoarse;
    else if (count > 0)
    {
      int finest = lods ? 0 : this->CoarseLOD + 1;
      for (vtkIdType i = 0; lods && i < count; ++i)
        finest = std::max(finest, static_cast<int>(lods->GetComponent(detailOrder[first + i], 0)));
      if (finest > this->CoarseLOD)
      {
        MakeBlock(detailed, detailOrder.data() + first, count, b, this->Blocks);
        this->CoarseForm[b] = Block;
      }
    }
    this->BlockCellStart[b + 1] = this->Blocks->GetNumberOfCells();
  }
}

int vtkBuildingLevelOfDetail::RequestData(
  vtkInformation*, vtkInformationVector** inputs, vtkInformationVector* outputs)
{
  vtkPolyData* detailed = vtkPolyData::GetData(inputs[0]);
  vtkPolyData* coarse = vtkPolyData::GetData(inputs[1]);
  vtkPolyData* zones = vtkPolyData::GetData(inputs[2]);
  vtkPolyData* output = vtkPolyData::GetData(outputs);
  auto* ids =
    vtkStringArray::SafeDownCast(detailed->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* rows = zones
    ? vtkFloatArray::SafeDownCast(zones->GetFieldData()->GetArray("BuildingStyleWeights"))
    : nullptr;
  const int nb = ids ? static_cast<int>(ids->GetNumberOfValues()) : 0;
  if (!rows || rows->GetNumberOfComponents() != 4)
  {
    vtkErrorMacro(<< "port 2 has no BuildingStyleWeights (4 components per building)");
    return 0;
  }
  this->UpdateCache(detailed, coarse, nb);

  this->BuildingForms.assign(nb, Detailed);
  this->NumberOfFileCoarseBuildings = this->NumberOfBlockBuildings = 0;
  for (int b = 0; b < nb && b < rows->GetNumberOfTuples(); ++b)
  {
    float row[4];
    rows->GetTypedTuple(b, row);
    // Wholly lines (a landmark's row is Phong; its fourth value says so too).
    if (row[2] >= 1.0f - 1e-6f && row[3] == 0.0f)
      this->BuildingForms[b] = this->CoarseForm[b];
    this->NumberOfFileCoarseBuildings += this->BuildingForms[b] == FileCoarse;
    this->NumberOfBlockBuildings += this->BuildingForms[b] == Block;
  }

  vtkNew<vtkPoints> points;
  points->SetDataType(detailed->GetPoints() ? detailed->GetPoints()->GetDataType() : VTK_FLOAT);
  output->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  output->SetPolys(polys);
  using Attributes = std::pair<vtkDataSetAttributes*, vtkDataSetAttributes*>;
  for (const Attributes& pair : { Attributes(output->GetCellData(), detailed->GetCellData()),
         Attributes(output->GetPointData(), detailed->GetPointData()) })
    for (int i = 0; i < pair.second->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* like = pair.second->GetAbstractArray(i);
      if (!like->GetName())
        continue;
      vtkSmartPointer<vtkAbstractArray> a;
      a.TakeReference(like->NewInstance());
      a->SetName(like->GetName());
      a->SetNumberOfComponents(like->GetNumberOfComponents());
      pair.first->AddArray(a);
    }
  if (vtkDataArray* t = detailed->GetPointData()->GetTCoords())
    if (t->GetName())
      output->GetPointData()->SetActiveTCoords(t->GetName());
  vtkNew<vtkUnsignedCharArray> form;
  form->SetName("LevelOfDetailForm");
  output->GetCellData()->AddArray(form);

  vtkIntArray* building = BuildingsOf(detailed);
  {
    CellCopier copy(output, detailed);
    for (vtkIdType c = 0; c < detailed->GetNumberOfCells(); ++c)
    {
      const int b = building ? building->GetValue(c) : -1;
      if (b < 0 || b >= nb || this->BuildingForms[b] == Detailed)
        copy.Copy(c, Detailed);
    }
  }
  if (coarse && this->NumberOfFileCoarseBuildings)
  {
    CellCopier copy(output, coarse);
    for (int b = 0; b < nb; ++b)
      if (this->BuildingForms[b] == FileCoarse)
        for (vtkIdType i = this->CoarseCellStart[b]; i < this->CoarseCellStart[b + 1]; ++i)
          copy.Copy(this->CoarseCellOrder[i], FileCoarse);
  }
  if (this->NumberOfBlockBuildings)
  {
    CellCopier copy(output, this->Blocks);
    for (int b = 0; b < nb; ++b)
      if (this->BuildingForms[b] == Block)
        for (vtkIdType c = this->BlockCellStart[b]; c < this->BlockCellStart[b + 1]; ++c)
          copy.Copy(c, Block);
  }
  output->GetFieldData()->PassData(detailed->GetFieldData());
  return 1;
}

void vtkBuildingLevelOfDetail::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CoarseLOD: " << this->CoarseLOD << "\n";
  os << indent << "NumberOfFileCoarseBuildings: " << this->NumberOfFileCoarseBuildings << "\n";
  os << indent << "NumberOfBlockBuildings: " << this->NumberOfBlockBuildings << "\n";
}
