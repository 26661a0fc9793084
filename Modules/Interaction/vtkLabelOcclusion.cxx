// SPDX-License-Identifier: BSD-3-Clause
#include "vtkLabelOcclusion.h"

#include "vtkCamera.h"
#include "vtkCellLocator.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <cmath>

vtkStandardNewMacro(vtkLabelOcclusion);

vtkLabelOcclusion::vtkLabelOcclusion() = default;
vtkLabelOcclusion::~vtkLabelOcclusion() = default;

void vtkLabelOcclusion::SetSurfaces(const std::vector<vtkPolyData*>& surfaces)
{
  std::vector<Entry> entries;
  for (vtkPolyData* s : surfaces)
  {
    if (!s || s->GetNumberOfCells() == 0)
      continue;
    Entry e;
    // The locator already built for this surface is kept.
    for (const Entry& old : this->Entries)
      if (old.Surface == s)
        e = old;
    e.Surface = s;
    entries.push_back(e);
  }
  this->Entries = entries;
  this->Modified();
}

bool vtkLabelOcclusion::IsOccluded(vtkCamera* camera, const double p[3])
{
  if (!camera)
    return false;
  double eye[3], dop[3];
  camera->GetDirectionOfProjection(dop);
  if (camera->GetParallelProjection())
  {
    // Far back along the projection: every surface in front of the point.
    const double back = camera->GetDistance() + 1e4;
    for (int k = 0; k < 3; ++k)
      eye[k] = p[k] - back * dop[k];
  }
  else
    camera->GetPosition(eye);
  double d[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (length <= this->Tolerance)
    return false;
  double end[3];
  for (int k = 0; k < 3; ++k)
    end[k] = eye[k] + d[k] * (length - this->Tolerance) / length;
  vtkNew<vtkGenericCell> cell;
  for (Entry& e : this->Entries)
  {
    if (!e.Locator || e.Built < e.Surface->GetMTime())
    {
      e.Locator = vtkSmartPointer<vtkCellLocator>::New();
      e.Locator->SetDataSet(e.Surface);
      e.Locator->BuildLocator();
      e.Built = e.Surface->GetMTime();
    }
    double t, x[3], pcoords[3];
    int subId;
    vtkIdType cellId;
    if (e.Locator->IntersectWithLine(eye, end, 0.0, t, x, pcoords, subId, cellId, cell))
      return true;
  }
  return false;
}

void vtkLabelOcclusion::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "Surfaces: " << this->Entries.size() << "\n";
}
