// SPDX-License-Identifier: BSD-3-Clause
#include "Readout.h"

#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"
#include "vtkStringArray.h"
#include "vtkUrbanLensLocalFrame.h"

#include <cmath>

Readout::Readout() = default;
Readout::~Readout() = default;

void Readout::SetModel(vtkCityModelReader* reader, vtkPolyData* triangles)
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

vtkIdType Readout::SurfaceCellAt(const double local[3], int building) const
{
  if (!this->Triangles || this->Triangles->GetNumberOfCells() == 0)
    return -1;
  constexpr double reach = 0.05;
  const double bounds[6] = { local[0] - reach, local[0] + reach, local[1] - reach, local[1] + reach,
    local[2] - reach, local[2] + reach };
  vtkNew<vtkIdList> cells;
  this->Locator->FindCellsWithinBounds(const_cast<double*>(bounds), cells);
  vtkDataArray* owner = this->Triangles->GetCellData()->GetArray("BuildingIndex");
  // The nearest cell; where a neighbour's wall coincides with the building's
  // own (a party wall), the own one: the panorama draws that one there.
  vtkNew<vtkGenericCell> cell;
  double closest[3], pcoords[3], weights[32];
  int sub = 0;
  vtkIdType best = -1, bestOwn = -1;
  double bestD = reach, bestOwnD = reach;
  for (vtkIdType k = 0; k < cells->GetNumberOfIds(); ++k)
  {
    const vtkIdType c = cells->GetId(k);
    this->Triangles->GetCell(c, cell);
    if (cell->GetNumberOfPoints() > 32)
      continue;
    double d2 = 0;
    if (cell->EvaluatePosition(local, closest, sub, pcoords, d2, weights) < 0)
      continue;
    const double d = std::sqrt(d2);
    if (d <= bestD && (best < 0 || d < bestD))
    {
      best = c;
      bestD = d;
    }
    if (owner && building >= 0 && static_cast<int>(owner->GetTuple1(c)) == building &&
      (bestOwn < 0 || d < bestOwnD))
    {
      bestOwn = c;
      bestOwnD = d;
    }
  }
  return bestOwn >= 0 && bestOwnD <= bestD + CoplanarTolerance ? bestOwn : best;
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
