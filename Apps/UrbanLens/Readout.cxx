// SPDX-License-Identifier: BSD-3-Clause
#include "Readout.h"

#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensLocalFrame.h"

Readout::Readout() = default;
Readout::~Readout() = default;

void Readout::SetModel(vtkCityGMLBuildingReader* reader, vtkPolyData* triangles)
{
  this->Frame->SetFromReader(reader);
  this->Triangles = triangles;
  this->Locator->SetDataSet(triangles);
  this->Locator->BuildLocator();
}

QString Readout::Position(const double local[3]) const
{
  double crs[3], llh[3];
  this->Frame->ToCRS(local, crs);
  if (this->Frame->IsGeographic())
    return QString("lat %1 lon %2 h %3  local E %4 N %5 U %6 m")
      .arg(crs[0], 0, 'f', 7)
      .arg(crs[1], 0, 'f', 7)
      .arg(crs[2], 0, 'f', 2)
      .arg(local[0], 0, 'f', 2)
      .arg(local[1], 0, 'f', 2)
      .arg(local[2], 0, 'f', 2);
  QString text =
    QString("CRS %1 %2 %3").arg(crs[0], 0, 'f', 2).arg(crs[1], 0, 'f', 2).arg(crs[2], 0, 'f', 2);
  if (this->Frame->ToLatLon(local, llh))
    text += QString("  lat %1 lon %2").arg(llh[0], 0, 'f', 6).arg(llh[1], 0, 'f', 6);
  return text;
}

vtkIdType Readout::SurfaceCellAt(const double local[3]) const
{
  if (!this->Triangles || this->Triangles->GetNumberOfCells() == 0)
    return -1;
  double closest[3], d2 = 0;
  vtkIdType cell = -1;
  int sub = 0;
  vtkNew<vtkGenericCell> scratch;
  this->Locator->FindClosestPoint(local, closest, scratch, cell, sub, d2);
  return d2 <= 0.05 * 0.05 ? cell : -1;
}

QString Readout::Surface(vtkDataSet* cells, vtkIdType cell)
{
  if (!cells || cell < 0 || cell >= cells->GetNumberOfCells())
    return QString();
  vtkDataArray* type = cells->GetCellData()->GetArray("SurfaceType");
  auto* id = vtkStringArray::SafeDownCast(cells->GetCellData()->GetAbstractArray("SurfaceId"));
  QString text = type
    ? QString(vtkCityGMLBuildingReader::GetSurfaceTypeName(static_cast<int>(type->GetTuple1(cell))))
    : QString("surface");
  const QString sid = id ? QString::fromStdString(id->GetValue(cell)) : QString();
  return sid.isEmpty() ? text : text + " " + sid;
}
