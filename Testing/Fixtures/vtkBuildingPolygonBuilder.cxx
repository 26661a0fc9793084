// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBuildingPolygonBuilder.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

vtkStandardNewMacro(vtkBuildingPolygonBuilder);

int vtkBuildingPolygonBuilder::AddBuilding(const std::string& id)
{
  this->Buildings.push_back(id);
  this->Modified();
  return static_cast<int>(this->Buildings.size()) - 1;
}

void vtkBuildingPolygonBuilder::AddPolygon(
  const Ring& exterior, int surfaceType, const std::string& surfaceId)
{
  if (this->Buildings.empty())
    this->AddBuilding("building_1");
  this->Polygons.push_back(
    { exterior, surfaceType, surfaceId, static_cast<int>(this->Buildings.size()) - 1 });
  this->Modified();
}

void vtkBuildingPolygonBuilder::Clear()
{
  this->Buildings.clear();
  this->Polygons.clear();
  this->Modified();
}

vtkSmartPointer<vtkPolyData> vtkBuildingPolygonBuilder::Build() const
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkUnsignedCharArray> type, lod;
  type->SetName("SurfaceType");
  lod->SetName("LOD");
  vtkNew<vtkStringArray> surfaceId, polygonId, buildingId, partId, ids;
  surfaceId->SetName("SurfaceId");
  polygonId->SetName("PolygonId");
  buildingId->SetName("BuildingId");
  partId->SetName("BuildingPartId");
  ids->SetName("BuildingIds");
  vtkNew<vtkIntArray> buildingIndex, ringIndex, textureIndex;
  buildingIndex->SetName("BuildingIndex");
  ringIndex->SetName("RingIndex");
  textureIndex->SetName("TextureIndex");
  vtkNew<vtkIdTypeArray> polygonIndex;
  polygonIndex->SetName("PolygonIndex");
  for (const std::string& b : this->Buildings)
    ids->InsertNextValue(b);
  for (std::size_t i = 0; i < this->Polygons.size(); ++i)
  {
    const Polygon& p = this->Polygons[i];
    std::vector<vtkIdType> cell;
    for (const auto& q : p.Points)
      cell.push_back(points->InsertNextPoint(q.data()));
    polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
    type->InsertNextValue(static_cast<unsigned char>(p.SurfaceType));
    lod->InsertNextValue(2);
    surfaceId->InsertNextValue(p.SurfaceId);
    polygonId->InsertNextValue(p.SurfaceId + "_poly" + std::to_string(i));
    buildingId->InsertNextValue(this->Buildings[p.Building]);
    partId->InsertNextValue("");
    buildingIndex->InsertNextValue(p.Building);
    ringIndex->InsertNextValue(0);
    textureIndex->InsertNextValue(-1);
    polygonIndex->InsertNextValue(static_cast<vtkIdType>(i));
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  vtkCellData* cd = pd->GetCellData();
  for (vtkAbstractArray* a : std::initializer_list<vtkAbstractArray*>{ type, surfaceId, polygonId,
         buildingId, partId, buildingIndex, polygonIndex, ringIndex, lod, textureIndex })
    cd->AddArray(a);
  cd->SetScalars(type);
  pd->GetFieldData()->AddArray(ids);
  return pd;
}

void vtkBuildingPolygonBuilder::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Buildings: " << this->Buildings.size() << "\n";
  os << indent << "Polygons: " << this->Polygons.size() << "\n";
}
