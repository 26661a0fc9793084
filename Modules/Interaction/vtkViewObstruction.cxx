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
#include <limits>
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

// The camera's frame (right, up, forward) and the four side planes of its
// view volume in camera coordinates.
struct ViewFrame
{
  double Eye[3], Right[3], Up[3], Forward[3];
  bool Parallel = false;
  double HalfHeight = 0; // of the image: tan(half angle), or the parallel scale
  std::vector<HalfSpace> Sides;

  ViewFrame(vtkCamera* camera, double aspect)
  {
    camera->GetPosition(this->Eye);
    camera->GetDirectionOfProjection(this->Forward);
    camera->GetViewUp(this->Up);
    vtkMath::Cross(this->Forward, this->Up, this->Right);
    vtkMath::Normalize(this->Right);
    vtkMath::Cross(
      this->Right, this->Forward, this->Up); // orthogonal even where the view-up is not
    this->Parallel = camera->GetParallelProjection() != 0;
    if (this->Parallel)
    {
      const double hy = camera->GetParallelScale(), hx = hy * aspect;
      this->HalfHeight = hy;
      this->Sides.push_back({ { -1, 0, 0 }, hx });
      this->Sides.push_back({ { 1, 0, 0 }, hx });
      this->Sides.push_back({ { 0, -1, 0 }, hy });
      this->Sides.push_back({ { 0, 1, 0 }, hy });
    }
    else
    {
      const double t = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2);
      const double tx = camera->GetUseHorizontalViewAngle() ? t : t * aspect;
      const double ty = camera->GetUseHorizontalViewAngle() ? t / aspect : t;
      this->HalfHeight = ty;
      this->Sides.push_back({ { -1, 0, tx }, 0 });
      this->Sides.push_back({ { 1, 0, tx }, 0 });
      this->Sides.push_back({ { 0, -1, ty }, 0 });
      this->Sides.push_back({ { 0, 1, ty }, 0 });
    }
  }

  Point ToCamera(const double p[3]) const
  {
    const double q[3] = { p[0] - this->Eye[0], p[1] - this->Eye[1], p[2] - this->Eye[2] };
    return { { vtkMath::Dot(q, this->Right), vtkMath::Dot(q, this->Up),
      vtkMath::Dot(q, this->Forward) } };
  }
};

using Corner = std::array<double, 2>; // on the image plane

// A polygon's visible part on the image plane, with its plane in camera
// coordinates (N . q = D) for the depth under any image point.
struct Imaged
{
  std::vector<Corner> Corners;
  double Box[4]; // u min, u max, v min, v max
  double N[3], D;

  // Depth (along the view direction) of the polygon's plane under image point c.
  double DepthAt(const Corner& c, bool parallel) const
  {
    if (parallel)
      return std::fabs(this->N[2]) > 1e-12
        ? (this->D - this->N[0] * c[0] - this->N[1] * c[1]) / this->N[2]
        : std::numeric_limits<double>::quiet_NaN();
    const double s = this->N[0] * c[0] + this->N[1] * c[1] + this->N[2];
    return std::fabs(s) > 1e-12 ? this->D / s : std::numeric_limits<double>::quiet_NaN();
  }
};

double SignedArea(const std::vector<Corner>& poly)
{
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Corner& p = poly[i];
    const Corner& q = poly[(i + 1) % poly.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

// Sutherland-Hodgman of `subject` against the convex polygon `clip`.
void Intersect(const std::vector<Corner>& subject, const std::vector<Corner>& clip,
  std::vector<Corner>& out, std::vector<Corner>& scratch)
{
  const double orientation = SignedArea(clip) > 0 ? 1.0 : -1.0;
  out = subject;
  for (std::size_t e = 0; e < clip.size() && out.size() >= 3; ++e)
  {
    const Corner& a = clip[e];
    const Corner& b = clip[(e + 1) % clip.size()];
    auto side = [&](const Corner& p) {
      return orientation * ((b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]));
    };
    scratch.clear();
    for (std::size_t i = 0; i < out.size(); ++i)
    {
      const Corner& p = out[i];
      const Corner& q = out[(i + 1) % out.size()];
      const double fp = side(p), fq = side(q);
      if (fp >= 0)
        scratch.push_back(p);
      if ((fp >= 0) != (fq >= 0))
      {
        const double t = fp / (fp - fq);
        scratch.push_back({ { p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]) } });
      }
    }
    out.swap(scratch);
  }
}

// Cell c of `pd` clipped to the view volume (`planes`) and put on the image
// plane; false where nothing of it is seen or it is seen edge-on. `nearest`
// and `farthest` get its depth range before clipping.
bool Image(vtkPolyData* pd, vtkIdType c, const ViewFrame& view,
  const std::vector<HalfSpace>& planes, double minimumArea, vtkIdList* cell,
  std::vector<Point>& poly, std::vector<Point>& scratch, Imaged& out, double& nearest,
  double& farthest)
{
  const int type = pd->GetCellType(c);
  if (type != VTK_TRIANGLE && type != VTK_POLYGON && type != VTK_QUAD)
    return false;
  pd->GetCellPoints(c, cell);
  poly.clear();
  nearest = std::numeric_limits<double>::infinity();
  farthest = -nearest;
  for (vtkIdType i = 0; i < cell->GetNumberOfIds(); ++i)
  {
    double p[3];
    pd->GetPoint(cell->GetId(i), p);
    poly.push_back(view.ToCamera(p));
    nearest = std::min(nearest, poly.back()[2]);
    farthest = std::max(farthest, poly.back()[2]);
  }
  if (poly.size() < 3)
    return false;
  // Newell's normal: planar polygons of any corner count.
  double n[3] = { 0, 0, 0 }, centre[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < poly.size(); ++i)
  {
    const Point& p = poly[i];
    const Point& q = poly[(i + 1) % poly.size()];
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    for (int k = 0; k < 3; ++k)
      centre[k] += p[k] / poly.size();
  }
  if (vtkMath::Normalize(n) == 0)
    return false;
  for (const HalfSpace& h : planes)
    if (std::all_of(poly.begin(), poly.end(), [&h](const Point& q) { return h.Eval(q) < 0; }))
      return false;
  for (const HalfSpace& h : planes)
  {
    Clip(poly, h, scratch);
    poly.swap(scratch);
    if (poly.size() < 3)
      return false;
  }
  out.Corners.clear();
  for (const Point& q : poly)
    out.Corners.push_back(
      view.Parallel ? Corner{ { q[0], q[1] } } : Corner{ { q[0] / q[2], q[1] / q[2] } });
  if (std::fabs(SignedArea(out.Corners)) < minimumArea)
    return false;
  out.Box[0] = out.Box[2] = std::numeric_limits<double>::infinity();
  out.Box[1] = out.Box[3] = -out.Box[0];
  for (const Corner& q : out.Corners)
  {
    out.Box[0] = std::min(out.Box[0], q[0]);
    out.Box[1] = std::max(out.Box[1], q[0]);
    out.Box[2] = std::min(out.Box[2], q[1]);
    out.Box[3] = std::max(out.Box[3], q[1]);
  }
  std::copy(n, n + 3, out.N);
  out.D = vtkMath::Dot(n, centre);
  return true;
}

bool Overlap(const double a[4], const double b[4])
{
  return a[0] < b[1] && b[0] < a[1] && a[2] < b[3] && b[2] < a[3];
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

std::vector<int> vtkViewObstruction::FindOccluders(
  vtkCamera* camera, double aspect, vtkPolyData* target) const
{
  std::vector<int> result;
  if (!this->Input || !camera || aspect <= 0 || !target || !this->Input->GetPoints() ||
    !target->GetPoints())
    return result;
  vtkDataArray* ids = this->Input->GetCellData()->GetArray(this->BuildingArrayName.c_str());
  if (!ids)
    return result;
  const ViewFrame view(camera, aspect);
  // The view volume from just before the eye (no division by zero depth).
  std::vector<HalfSpace> planes = view.Sides;
  planes.push_back({ { 0, 0, 1 }, view.Parallel ? 0.0 : -1e-4 });
  // Overlaps thinner than a hundredth of a pixel on a 1000-pixel view hide nothing.
  const double minimumArea = std::pow(2e-5 * view.HalfHeight, 2);

  vtkNew<vtkIdList> cell;
  std::vector<Point> poly, scratch;
  std::vector<Imaged> seen;
  double box[4] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  double farthest = -std::numeric_limits<double>::infinity();
  Imaged imaged;
  for (vtkIdType c = 0; c < target->GetNumberOfCells(); ++c)
  {
    double lo, hi;
    if (!Image(target, c, view, planes, minimumArea, cell, poly, scratch, imaged, lo, hi))
      continue;
    seen.push_back(imaged);
    box[0] = std::min(box[0], imaged.Box[0]);
    box[1] = std::max(box[1], imaged.Box[1]);
    box[2] = std::min(box[2], imaged.Box[2]);
    box[3] = std::max(box[3], imaged.Box[3]);
    farthest = std::max(farthest, hi);
  }
  if (seen.empty())
    return result;

  std::set<int> found;
  std::vector<Corner> overlap, scratch2;
  for (vtkIdType c = 0; c < this->Input->GetNumberOfCells(); ++c)
  {
    const int b = static_cast<int>(ids->GetTuple1(c));
    if (b == this->ExcludedBuilding || found.count(b))
      continue;
    double lo, hi;
    if (!Image(this->Input, c, view, planes, minimumArea, cell, poly, scratch, imaged, lo, hi) ||
      lo > farthest - this->DepthTolerance || !Overlap(imaged.Box, box))
      continue;
    for (const Imaged& t : seen)
    {
      if (!Overlap(imaged.Box, t.Box))
        continue;
      Intersect(imaged.Corners, t.Corners, overlap, scratch2);
      if (overlap.size() < 3 || std::fabs(SignedArea(overlap)) < minimumArea)
        continue;
      Corner centroid{ { 0, 0 } };
      for (const Corner& q : overlap)
        for (int k = 0; k < 2; ++k)
          centroid[k] += q[k] / overlap.size();
      overlap.push_back(centroid);
      const bool hides = std::any_of(overlap.begin(), overlap.end(), [&](const Corner& q) {
        const double mine = imaged.DepthAt(q, view.Parallel), theirs = t.DepthAt(q, view.Parallel);
        return theirs - mine > this->DepthTolerance; // false for NaN
      });
      if (hides)
      {
        found.insert(b);
        break;
      }
    }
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
  os << indent << "DepthTolerance: " << this->DepthTolerance << "\n";
}
