// SPDX-License-Identifier: BSD-3-Clause
#include "vtkViewHistory.h"

#include "vtkObjectFactory.h"

#include <array>
#include <cmath>

vtkStandardNewMacro(vtkViewHistory);

namespace
{
// The view-up as the camera uses it: orthogonal to the view direction (a
// pose set by hand and the same pose after vtkCamera::OrthogonalizeViewUp
// are one view).
std::array<double, 3> EffectiveUp(const vtkPanoramaNavigation::Pose& p)
{
  double d[3], n = 0;
  for (int k = 0; k < 3; ++k)
  {
    d[k] = p.FocalPoint[k] - p.Position[k];
    n += d[k] * d[k];
  }
  n = std::sqrt(n);
  std::array<double, 3> u = p.ViewUp;
  if (n <= 0)
    return u;
  double dot = 0;
  for (int k = 0; k < 3; ++k)
    dot += u[k] * d[k] / n;
  double m = 0;
  for (int k = 0; k < 3; ++k)
  {
    u[k] -= dot * d[k] / n;
    m += u[k] * u[k];
  }
  m = std::sqrt(m);
  for (int k = 0; k < 3 && m > 0; ++k)
    u[k] /= m;
  return u;
}
}

vtkViewHistory::vtkViewHistory() = default;
vtkViewHistory::~vtkViewHistory() = default;

bool vtkViewHistory::Push(const Pose& pose)
{
  if (this->Current >= 0)
  {
    const Pose& c = this->Entries[this->Current];
    if (vtkPanoramaNavigation::Distance3D(c.Position.data(), pose.Position.data()) <=
        this->Tolerance &&
      vtkPanoramaNavigation::Distance3D(c.FocalPoint.data(), pose.FocalPoint.data()) <=
        this->Tolerance &&
      vtkPanoramaNavigation::Distance3D(EffectiveUp(c).data(), EffectiveUp(pose).data()) <= 1e-6)
      return false;
  }
  this->Entries.resize(this->Current + 1);
  this->Entries.push_back(pose);
  if (static_cast<int>(this->Entries.size()) > this->MaximumSize)
    this->Entries.erase(this->Entries.begin(), this->Entries.end() - this->MaximumSize);
  this->Current = static_cast<int>(this->Entries.size()) - 1;
  this->Modified();
  return true;
}

bool vtkViewHistory::Back(Pose& pose)
{
  if (!this->CanGoBack())
    return false;
  pose = this->Entries[--this->Current];
  this->Modified();
  return true;
}

bool vtkViewHistory::Forward(Pose& pose)
{
  if (!this->CanGoForward())
    return false;
  pose = this->Entries[++this->Current];
  this->Modified();
  return true;
}

void vtkViewHistory::Clear()
{
  this->Entries.clear();
  this->Current = -1;
  this->Modified();
}

void vtkViewHistory::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "Tolerance: " << this->Tolerance << "\n";
  os << indent << "NumberOfEntries: " << this->Entries.size() << "\n";
  os << indent << "CurrentIndex: " << this->Current << "\n";
}
