// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityObjectInfo.h"

#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCityObjectInfo);

namespace
{
std::string StringOf(vtkPolyData* pd, const char* name, vtkIdType cell)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray(name));
  return a ? a->GetValue(cell) : std::string();
}
}

bool vtkCityObjectInfo::DescribeSurface(
  vtkPolyData* polygons, int buildingIndex, const std::string& surfaceId, Surface& s)
{
  s = Surface();
  auto* ids = vtkStringArray::SafeDownCast(
    polygons ? polygons->GetCellData()->GetAbstractArray("SurfaceId") : nullptr);
  vtkDataArray* building = polygons ? polygons->GetCellData()->GetArray("BuildingIndex") : nullptr;
  if (!ids || !building)
    return false;
  vtkIdType first = -1;
  for (vtkIdType c = 0; c < polygons->GetNumberOfCells() && first < 0; ++c)
    if (static_cast<int>(building->GetTuple1(c)) == buildingIndex && ids->GetValue(c) == surfaceId)
      first = c;
  if (first < 0)
    return false;
  s.Id = surfaceId;
  s.GmlId = StringOf(polygons, "SurfaceGmlId", first);
  s.BuildingId = StringOf(polygons, "BuildingId", first);
  s.PartId = StringOf(polygons, "BuildingPartId", first);
  s.BuildingIndex = buildingIndex;
  vtkDataArray* type = polygons->GetCellData()->GetArray("SurfaceType");
  s.Type = vtkCityGMLBuildingReader::GetSurfaceTypeName(
    type ? static_cast<int>(type->GetTuple1(first)) : 0);
  vtkDataArray* ring = polygons->GetCellData()->GetArray("RingIndex");
  vtkNew<vtkIdList> points;
  double sum[3] = { 0, 0, 0 };
  for (vtkIdType c = first; c < polygons->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(building->GetTuple1(c)) != s.BuildingIndex || ids->GetValue(c) != s.Id)
      continue;
    // Newell: twice the vector area of the ring; interior rings (reader
    // output) wind the other way and subtract themselves.
    polygons->GetCellPoints(c, points);
    double n[3] = { 0, 0, 0 }, p[3], q[3];
    const vtkIdType m = points->GetNumberOfIds();
    for (vtkIdType i = 0; i < m; ++i)
    {
      polygons->GetPoint(points->GetId(i), p);
      polygons->GetPoint(points->GetId((i + 1) % m), q);
      n[0] += (p[1] - q[1]) * (p[2] + q[2]);
      n[1] += (p[2] - q[2]) * (p[0] + q[0]);
      n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    const bool hole = ring && ring->GetTuple1(c) > 0;
    for (int k = 0; k < 3; ++k)
      sum[k] += 0.5 * n[k];
    s.Area += (hole ? -0.5 : 0.5) * vtkMath::Norm(n);
    s.Polygons += hole ? 0 : 1;
  }
  const double length = vtkMath::Norm(sum);
  if (length > 0)
  {
    for (int k = 0; k < 3; ++k)
      s.Normal[k] = sum[k] / length;
    s.Tilt = vtkMath::DegreesFromRadians(std::acos(std::max(-1.0, std::min(1.0, s.Normal[2]))));
    const double azimuth = vtkMath::DegreesFromRadians(std::atan2(s.Normal[0], s.Normal[1]));
    s.Azimuth = azimuth < 0 ? azimuth + 360.0 : azimuth;
  }
  return true;
}

std::vector<std::pair<std::string, std::string>> vtkCityObjectInfo::GetBuildingAttributes(
  vtkFieldData* fd, int buildingIndex)
{
  std::vector<std::pair<std::string, std::string>> out;
  auto* index = fd ? vtkIntArray::SafeDownCast(fd->GetArray("BuildingAttributeIndex")) : nullptr;
  auto* name =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName")) : nullptr;
  auto* value =
    fd ? vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue")) : nullptr;
  if (!index || !name || !value)
    return out;
  const vtkIdType n =
    std::min({ index->GetNumberOfValues(), name->GetNumberOfValues(), value->GetNumberOfValues() });
  for (vtkIdType i = 0; i < n; ++i)
    if (index->GetValue(i) == buildingIndex)
      out.emplace_back(name->GetValue(i), value->GetValue(i));
  return out;
}
