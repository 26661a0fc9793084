// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaNavigation.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkPanoramaNavigation);

vtkPanoramaNavigation::vtkPanoramaNavigation() = default;

vtkPanoramaNavigation::~vtkPanoramaNavigation()
{
  this->SetPanorama(nullptr, nullptr);
}

void vtkPanoramaNavigation::SetPanorama(vtkImageData* gbuffers, vtkTable* rig)
{
  if (gbuffers)
    gbuffers->Register(this);
  if (rig)
    rig->Register(this);
  if (this->GBuffers)
    this->GBuffers->UnRegister(this);
  if (this->Rig)
    this->Rig->UnRegister(this);
  this->GBuffers = gbuffers;
  this->Rig = rig;
  this->Modified();
}

bool vtkPanoramaNavigation::Pick(
  double px, double py, double position[3], double normal[3], int* camera) const
{
  if (!this->GBuffers || !this->Rig)
    return false;
  int dims[3];
  this->GBuffers->GetDimensions(dims);
  const int i = static_cast<int>(std::floor(px)), j = static_cast<int>(std::floor(py));
  if (i < 0 || j < 0 || i >= dims[0] || j >= dims[1])
    return false;
  const vtkIdType id = static_cast<vtkIdType>(j) * dims[0] + i;
  vtkPointData* pd = this->GBuffers->GetPointData();
  vtkDataArray* cam = pd->GetArray("CameraId");
  vtkDataArray* pos = pd->GetArray("WorldPosition");
  vtkDataArray* dir = vtkDataArray::SafeDownCast(this->Rig->GetColumnByName("Direction"));
  if (!cam || !pos || !dir)
    return false;
  const int c = static_cast<int>(cam->GetTuple1(id));
  if (c < 0 || c >= this->Rig->GetNumberOfRows())
    return false;
  pos->GetTuple(id, position);
  // The façade's outward normal is the reverse of its camera's direction:
  // stable across the façade, unlike the per-pixel normal of roofs seen
  // above it.
  dir->GetTuple(c, normal);
  for (int k = 0; k < 3; ++k)
    normal[k] = -normal[k];
  if (camera)
    *camera = c;
  return true;
}

bool vtkPanoramaNavigation::PixelOf(
  const double p[3], double& px, double& py, double tolerance, int camera) const
{
  if (!this->GBuffers)
    return false;
  vtkPointData* pd = this->GBuffers->GetPointData();
  vtkDataArray* cam = pd->GetArray("CameraId");
  vtkDataArray* pos = pd->GetArray("WorldPosition");
  if (!cam || !pos)
    return false;
  int dims[3];
  this->GBuffers->GetDimensions(dims);
  double best = tolerance * tolerance;
  vtkIdType found = -1;
  for (vtkIdType id = 0; id < pos->GetNumberOfTuples(); ++id)
  {
    const double c = cam->GetTuple1(id);
    if (c < 0 || (camera >= 0 && c != camera))
      continue;
    double q[3];
    pos->GetTuple(id, q);
    const double d2 =
      (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
    if (d2 <= best)
    {
      best = d2;
      found = id;
    }
  }
  if (found < 0)
    return false;
  px = static_cast<double>(found % dims[0]) + 0.5;
  py = static_cast<double>(found / dims[0]) + 0.5;
  return true;
}

bool vtkPanoramaNavigation::OrthogonalView(double px, double py, Pose& pose, double distance) const
{
  double p[3], n[3];
  if (!this->Pick(px, py, p, n))
    return false;
  const double d = distance > 0 ? distance : this->Distance;
  for (int k = 0; k < 3; ++k)
  {
    pose.FocalPoint[k] = p[k];
    pose.Position[k] = p[k] + d * n[k];
  }
  pose.ViewUp = { { 0, 0, 1 } };
  if (std::fabs(n[2]) > 0.99)
    pose.ViewUp = { { 0, 1, 0 } };
  return true;
}

bool vtkPanoramaNavigation::NavigateView(double px, double py, Pose& pose) const
{
  double p[3], n[3];
  int c = -1;
  if (!this->Pick(px, py, p, n, &c))
    return false;
  return this->OrthogonalView(px, py, pose, this->HoverCamDistance(c));
}

double vtkPanoramaNavigation::HoverCamDistance(int camera) const
{
  vtkDataArray* h =
    this->Rig ? vtkDataArray::SafeDownCast(this->Rig->GetColumnByName("WindowHeight")) : nullptr;
  if (!h || camera < 0 || camera >= h->GetNumberOfTuples())
    return -1;
  const double t = std::tan(0.5 * this->ViewAngle * 3.14159265358979323846 / 180.0);
  return h->GetTuple1(camera) / (2.0 * this->HoverCamFill * t);
}

bool vtkPanoramaNavigation::HoverCamView(double px, double py, Pose& pose) const
{
  double p[3], n[3];
  int c = -1;
  if (!this->Pick(px, py, p, n, &c))
    return false;
  vtkDataArray* focal = vtkDataArray::SafeDownCast(this->Rig->GetColumnByName("FocalPoint"));
  vtkDataArray* up = vtkDataArray::SafeDownCast(this->Rig->GetColumnByName("ViewUp"));
  const double d = this->HoverCamDistance(c);
  if (!focal || !up || d <= 0)
    return false;
  double f[3], u[3];
  focal->GetTuple(c, f);
  up->GetTuple(c, u);
  // Up to the window's middle: a point picked low on the wall would
  // otherwise leave its top out of the view.
  const double shift = (f[0] - p[0]) * u[0] + (f[1] - p[1]) * u[1] + (f[2] - p[2]) * u[2];
  for (int k = 0; k < 3; ++k)
  {
    pose.FocalPoint[k] = p[k] + shift * u[k];
    pose.Position[k] = pose.FocalPoint[k] + d * n[k];
    pose.ViewUp[k] = u[k];
  }
  return true;
}

int vtkPanoramaNavigation::Glide(
  double px, double py, double dx, double& outPx, double& outPy, Pose& pose, bool& viewed) const
{
  viewed = false;
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!this->Rig || !UrbanLensMCOPCameraTable::Read(this->Rig, cameras, error))
    return -1;
  const int from = UrbanLensMCOPCameraTable::CameraAt(cameras, px, py);
  const int to = UrbanLensMCOPCameraTable::Along(cameras, from, px, py, dx, outPx, outPy);
  if (to >= 0)
    viewed = this->HoverCamView(outPx, outPy, pose);
  return to;
}

std::vector<vtkPanoramaNavigation::Pose> vtkPanoramaNavigation::SketchPath(
  const std::vector<std::array<double, 2>>& pixels) const
{
  std::vector<Pose> path;
  for (const auto& px : pixels)
  {
    Pose pose;
    if (this->OrthogonalView(px[0], px[1], pose))
      path.push_back(pose);
  }
  return path;
}

double vtkPanoramaNavigation::RectangleArea(double x0, double y0, double x1, double y1) const
{
  if (!this->GBuffers || !this->Rig)
    return 0.0;
  vtkDataArray* px = vtkDataArray::SafeDownCast(this->Rig->GetFieldData()->GetArray("PixelSize"));
  vtkDataArray* cam = this->GBuffers->GetPointData()->GetArray("CameraId");
  if (!px || !cam)
    return 0.0;
  int dims[3];
  this->GBuffers->GetDimensions(dims);
  const int i0 = std::max(0, static_cast<int>(std::floor(std::min(x0, x1))));
  const int i1 = std::min(dims[0] - 1, static_cast<int>(std::floor(std::max(x0, x1))));
  const int j0 = std::max(0, static_cast<int>(std::floor(std::min(y0, y1))));
  const int j1 = std::min(dims[1] - 1, static_cast<int>(std::floor(std::max(y0, y1))));
  long covered = 0;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      covered += cam->GetTuple1(static_cast<vtkIdType>(j) * dims[0] + i) >= 0;
  const double s = px->GetTuple1(0);
  return covered * s * s;
}

double vtkPanoramaNavigation::Distance3D(const double a[3], const double b[3])
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void vtkPanoramaNavigation::Apply(const Pose& pose, vtkCamera* camera)
{
  camera->SetPosition(pose.Position.data());
  camera->SetFocalPoint(pose.FocalPoint.data());
  camera->SetViewUp(pose.ViewUp.data());
  camera->OrthogonalizeViewUp();
}

vtkPanoramaNavigation::Pose vtkPanoramaNavigation::FromCamera(vtkCamera* camera)
{
  Pose p;
  camera->GetPosition(p.Position.data());
  camera->GetFocalPoint(p.FocalPoint.data());
  camera->GetViewUp(p.ViewUp.data());
  return p;
}

vtkPanoramaNavigation::Pose vtkPanoramaNavigation::Interpolate(
  const Pose& a, const Pose& b, double t)
{
  t = std::min(1.0, std::max(0.0, t));
  const double s = t * t * (3 - 2 * t); // ease in and out
  Pose r;
  for (int k = 0; k < 3; ++k)
  {
    r.Position[k] = a.Position[k] + s * (b.Position[k] - a.Position[k]);
    r.FocalPoint[k] = a.FocalPoint[k] + s * (b.FocalPoint[k] - a.FocalPoint[k]);
    r.ViewUp[k] = a.ViewUp[k] + s * (b.ViewUp[k] - a.ViewUp[k]);
  }
  return r;
}

void vtkPanoramaNavigation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Distance: " << this->Distance << "\n";
  os << indent << "HoverCamFill: " << this->HoverCamFill << "\n";
  os << indent << "ViewAngle: " << this->ViewAngle << "\n";
  os << indent << "GBuffers: " << this->GBuffers << "\n";
  os << indent << "Rig: " << this->Rig << "\n";
}
