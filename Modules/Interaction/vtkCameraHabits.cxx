// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCameraHabits.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkCameraHabits);

void vtkCameraHabits::Turntable(vtkCamera* camera, double azimuthDegrees, double elevationDegrees)
{
  double f[3], p[3];
  camera->GetFocalPoint(f);
  camera->GetPosition(p);
  const double v[3] = { p[0] - f[0], p[1] - f[1], p[2] - f[2] };
  const double r = vtkMath::Norm(v);
  if (r <= 0)
    return;
  const double limit = vtkMath::RadiansFromDegrees(MaximumElevation);
  const double elevation = std::max(-limit,
    std::min(limit,
      std::asin(std::max(-1.0, std::min(1.0, v[2] / r))) +
        vtkMath::RadiansFromDegrees(elevationDegrees)));
  // Straight down (a top view) has no azimuth of its own: the view up's.
  double azimuth = std::atan2(v[1], v[0]);
  if (std::hypot(v[0], v[1]) < 1e-9 * r)
  {
    double up[3];
    camera->GetViewUp(up);
    azimuth = std::atan2(-up[1] * (v[2] > 0 ? 1 : -1), -up[0] * (v[2] > 0 ? 1 : -1));
  }
  azimuth += vtkMath::RadiansFromDegrees(azimuthDegrees);
  camera->SetPosition(f[0] + r * std::cos(elevation) * std::cos(azimuth),
    f[1] + r * std::cos(elevation) * std::sin(azimuth), f[2] + r * std::sin(elevation));
  camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
}

void vtkCameraHabits::Frame(vtkCamera* camera, const double b[6], double azimuthDegrees,
  double elevationDegrees, double aspect)
{
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double radius = std::max(1e-3,
    0.5 *
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4])));
  // The sphere must fit the narrower of the two view angles, with 10 % margin.
  const double half = vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle());
  const double narrow = aspect < 1.0 ? std::atan(std::tan(half) * aspect) : half;
  const double distance = 1.1 * radius / std::sin(narrow);
  const double az = vtkMath::RadiansFromDegrees(azimuthDegrees);
  const double el = vtkMath::RadiansFromDegrees(elevationDegrees);
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + distance * std::cos(el) * std::cos(az),
    c[1] + distance * std::cos(el) * std::sin(az), c[2] + distance * std::sin(el));
  if (std::abs(std::cos(el)) < 1e-9)
    camera->SetViewUp(0, 1, 0); // the top view: north up
  else
    camera->SetViewUp(0, 0, 1);
  camera->OrthogonalizeViewUp();
  camera->SetParallelScale(1.1 * radius / std::min(1.0, aspect));
}

void vtkCameraHabits::ZoomTowards(vtkCamera* camera, const double target[3], double factor)
{
  if (!camera || !(factor > 0.0 && factor <= 100.0))
    return;
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  for (int k = 0; k < 3; ++k)
  {
    position[k] = target[k] + (position[k] - target[k]) / factor;
    focal[k] = target[k] + (focal[k] - target[k]) / factor;
  }
  if (camera->GetParallelProjection())
  {
    // The eye's distance does not size a parallel view: keep the position's
    // distance along the view and shrink the scale instead.
    double direction[3];
    camera->GetDirectionOfProjection(direction);
    const double distance = camera->GetDistance();
    for (int k = 0; k < 3; ++k)
      position[k] = focal[k] - distance * direction[k];
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
}

void vtkCameraHabits::SetParallel(vtkCamera* camera, bool parallel)
{
  if (parallel && !camera->GetParallelProjection())
    camera->SetParallelScale(
      camera->GetDistance() * std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle())));
  camera->SetParallelProjection(parallel);
}
