// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeasurementSnap.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkMeasurementSnap);

void vtkMeasurementSnap::SetPolygons(vtkPolyData* rings)
{
  if (rings != this->Polygons)
  {
    this->Polygons = rings;
    this->Modified();
  }
}

vtkPolyData* vtkMeasurementSnap::GetPolygons()
{
  return this->Polygons;
}

int vtkMeasurementSnap::Snap(vtkIdType polygon, const double p[3], double snapped[3])
{
  snapped[0] = p[0];
  snapped[1] = p[1];
  snapped[2] = p[2];
  vtkDataArray* index =
    this->Polygons ? this->Polygons->GetCellData()->GetArray("PolygonIndex") : nullptr;
  if (!index || polygon < 0 || this->Tolerance <= 0)
    return None;
  const double tol2 = this->Tolerance * this->Tolerance;
  double bestVertex = tol2, bestEdge = tol2;
  double vertex[3] = { 0, 0, 0 }, edge[3] = { 0, 0, 0 };
  bool haveVertex = false, haveEdge = false;
  vtkPoints* points = this->Polygons->GetPoints();
  for (vtkIdType c = 0; c < this->Polygons->GetNumberOfCells(); ++c)
  {
    if (static_cast<vtkIdType>(index->GetTuple1(c)) != polygon)
      continue;
    vtkIdType n;
    const vtkIdType* ids;
    this->Polygons->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double a[3], b[3];
      points->GetPoint(ids[k], a);
      points->GetPoint(ids[(k + 1) % n], b);
      const double d2 = vtkMath::Distance2BetweenPoints(p, a);
      if (d2 <= bestVertex)
      {
        bestVertex = d2;
        std::copy(a, a + 3, vertex);
        haveVertex = true;
      }
      // The nearest point of edge ab.
      double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double len2 = vtkMath::Dot(ab, ab);
      if (len2 <= 0)
        continue;
      double ap[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
      const double t = std::max(0.0, std::min(1.0, vtkMath::Dot(ap, ab) / len2));
      const double q[3] = { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] };
      const double e2 = vtkMath::Distance2BetweenPoints(p, q);
      if (e2 <= bestEdge)
      {
        bestEdge = e2;
        std::copy(q, q + 3, edge);
        haveEdge = true;
      }
    }
  }
  if (haveVertex)
  {
    std::copy(vertex, vertex + 3, snapped);
    return Vertex;
  }
  if (haveEdge && this->SnapToEdges)
  {
    std::copy(edge, edge + 3, snapped);
    return Edge;
  }
  return None;
}

double vtkMeasurementSnap::MetresPerPixel(vtkCamera* camera, const double p[3], int heightPixels)
{
  if (!camera || heightPixels <= 0)
    return 0.0;
  if (camera->GetParallelProjection())
    return 2.0 * camera->GetParallelScale() / heightPixels;
  double eye[3], dop[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dop);
  const double d[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
  const double depth = std::fabs(vtkMath::Dot(d, dop));
  return 2.0 * depth * std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0) /
    heightPixels;
}

void vtkMeasurementSnap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Polygons: " << this->Polygons.GetPointer() << "\n";
  os << indent << "Tolerance: " << this->Tolerance << " m\n";
  os << indent << "SnapToEdges: " << (this->SnapToEdges ? "On" : "Off") << "\n";
}
