// SPDX-License-Identifier: BSD-3-Clause
#include "vtkViewObstruction.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

vtkStandardNewMacro(vtkViewObstruction);

namespace
{
using Point = std::array<double, 3>; // camera coordinates: right, up, forward

// Half-space a·q + d >= 0 in camera coordinates.
struct HalfSpace
{
  double A[3];
  double D;
  double Eval(const Point& q) const { return A[0] * q[0] + A[1] * q[1] + A[2] * q[2] + D; }
};

// Sutherland-Hodgman against one half-space.
void Clip(const std::vector<Point>& in, const HalfSpace& h, std::vector<Point>& out)
{
  out.clear();
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point& a = in[i];
    const Point& b = in[(i + 1) % n];
    const double fa = h.Eval(a), fb = h.Eval(b);
    if (fa >= 0)
      out.push_back(a);
    if ((fa >= 0) != (fb >= 0))
    {
      const double t = fa / (fa - fb);
      out.push_back(
        { { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) } });
    }
  }
}

double Area(const std::vector<Point>& poly)
{
  double s[3] = { 0, 0, 0 };
  for (std::size_t i = 1; i + 1 < poly.size(); ++i)
  {
    double u[3], v[3], c[3];
    for (int k = 0; k < 3; ++k)
    {
      u[k] = poly[i][k] - poly[0][k];
      v[k] = poly[i + 1][k] - poly[0][k];
    }
    vtkMath::Cross(u, v, c);
    for (int k = 0; k < 3; ++k)
      s[k] += c[k];
  }
  return 0.5 * vtkMath::Norm(s);
}
}

vtkViewObstruction::vtkViewObstruction() = default;
vtkViewObstruction::~vtkViewObstruction() = default;

void vtkViewObstruction::SetInputData(vtkPolyData* surfaces)
{
  if (this->Input == surfaces)
    return;
  this->Input = surfaces;
  this->Modified();
}

vtkPolyData* vtkViewObstruction::GetInput() const
{
  return this->Input;
}

std::vector<int> vtkViewObstruction::Find(vtkCamera* camera, double aspect) const
{
  std::vector<int> result;
  if (!this->Input || !camera || aspect <= 0)
    return result;
  vtkDataArray* ids = this->Input->GetCellData()->GetArray(this->BuildingArrayName.c_str());
  if (!ids)
    return result;

  double eye[3], dop[3], up[3], right[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(dop);
  camera->GetViewUp(up);
  vtkMath::Cross(dop, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, dop, up); // orthogonal even where the view-up is not
  const double far = camera->GetDistance() - this->Margin;
  if (far <= 0)
    return result;

  // The truncated view volume: 0 <= z <= far and inside the four sides.
  std::vector<HalfSpace> planes;
  planes.push_back({ { 0, 0, 1 }, 0 });
  planes.push_back({ { 0, 0, -1 }, far });
  if (camera->GetParallelProjection())
  {
    const double hy = camera->GetParallelScale(), hx = hy * aspect;
    planes.push_back({ { -1, 0, 0 }, hx });
    planes.push_back({ { 1, 0, 0 }, hx });
    planes.push_back({ { 0, -1, 0 }, hy });
    planes.push_back({ { 0, 1, 0 }, hy });
  }
  else
  {
    const double t = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2);
    const double tx = camera->GetUseHorizontalViewAngle() ? t : t * aspect;
    const double ty = camera->GetUseHorizontalViewAngle() ? t / aspect : t;
    planes.push_back({ { -1, 0, tx }, 0 });
    planes.push_back({ { 1, 0, tx }, 0 });
    planes.push_back({ { 0, -1, ty }, 0 });
    planes.push_back({ { 0, 1, ty }, 0 });
  }

  std::set<int> found;
  vtkPoints* pts = this->Input->GetPoints();
  if (!pts)
    return result;
  vtkNew<vtkIdList> cell;
  std::vector<Point> poly, clipped;
  const vtkIdType n = this->Input->GetNumberOfCells();
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int b = static_cast<int>(ids->GetTuple1(c));
    if (b == this->ExcludedBuilding || found.count(b))
      continue;
    const int type = this->Input->GetCellType(c);
    if (type != VTK_TRIANGLE && type != VTK_POLYGON && type != VTK_QUAD)
      continue;
    this->Input->GetCellPoints(c, cell);
    poly.clear();
    for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
    {
      double p[3];
      pts->GetPoint(cell->GetId(i), p);
      const double q[3] = { p[0] - eye[0], p[1] - eye[1], p[2] - eye[2] };
      poly.push_back({ { vtkMath::Dot(q, right), vtkMath::Dot(q, up), vtkMath::Dot(q, dop) } });
    }
    // Cheap rejection first: every vertex outside one plane.
    bool outside = false;
    for (const HalfSpace& h : planes)
    {
      outside =
        std::all_of(poly.begin(), poly.end(), [&h](const Point& q) { return h.Eval(q) < 0; });
      if (outside)
        break;
    }
    if (outside)
      continue;
    for (const HalfSpace& h : planes)
    {
      Clip(poly, h, clipped);
      poly.swap(clipped);
      if (poly.size() < 3)
        break;
    }
    // Touching an edge of the volume (zero area) does not hide anything.
    if (poly.size() >= 3 && Area(poly) > 1e-9)
      found.insert(b);
  }
  result.assign(found.begin(), found.end());
  return result;
}

void vtkViewObstruction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Input: " << this->Input.GetPointer() << "\n";
  os << indent << "BuildingArrayName: " << this->BuildingArrayName << "\n";
  os << indent << "ExcludedBuilding: " << this->ExcludedBuilding << "\n";
  os << indent << "Margin: " << this->Margin << "\n";
}
