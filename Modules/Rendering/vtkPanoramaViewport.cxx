// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaViewport.h"

#include "vtkObjectFactory.h"

#include <algorithm>

vtkStandardNewMacro(vtkPanoramaViewport);

void vtkPanoramaViewport::SetCenter(double x, double y)
{
  this->Center[0] = x;
  this->Center[1] = y;
  this->CenterSet = true;
  this->Modified();
}

void vtkPanoramaViewport::GetCenter(double c[2]) const
{
  c[0] = this->CenterSet ? this->Center[0] : 0.5 * this->PanoramaSize[0];
  c[1] = this->CenterSet ? this->Center[1] : 0.5 * this->PanoramaSize[1];
}

void vtkPanoramaViewport::Reset()
{
  this->Zoom = 1.0;
  this->CenterSet = false;
  this->Modified();
}

double vtkPanoramaViewport::GetScale() const
{
  const int W = this->PanoramaSize[0], H = this->PanoramaSize[1];
  const int* v = this->ViewportSize;
  if (W <= 0 || H <= 0 || v[0] <= 0 || v[1] <= 0)
    return 1.0;
  return std::min(static_cast<double>(v[0]) / W, static_cast<double>(v[1]) / H) * this->Zoom;
}

bool vtkPanoramaViewport::DisplayToPanorama(double x, double y, double& px, double& py) const
{
  const int W = this->PanoramaSize[0], H = this->PanoramaSize[1];
  const int* v = this->ViewportSize;
  if (W <= 0 || v[0] <= 0)
    return false;
  const double scale = this->GetScale();
  double c[2];
  this->GetCenter(c);
  px = c[0] + (x - 0.5 * v[0]) / scale;
  py = c[1] + (y - 0.5 * v[1]) / scale;
  return px >= 0 && py >= 0 && px < W && py < H;
}

bool vtkPanoramaViewport::PanoramaToDisplay(double px, double py, double& x, double& y) const
{
  const int* v = this->ViewportSize;
  if (this->PanoramaSize[0] <= 0 || v[0] <= 0)
    return false;
  const double scale = this->GetScale();
  double c[2];
  this->GetCenter(c);
  x = 0.5 * v[0] + (px - c[0]) * scale;
  y = 0.5 * v[1] + (py - c[1]) * scale;
  return true;
}

void vtkPanoramaViewport::GetTextureWindow(float window[4]) const
{
  const int W = this->PanoramaSize[0], H = this->PanoramaSize[1];
  const int vw = this->ViewportSize[0], vh = this->ViewportSize[1];
  const double scale = this->GetScale();
  double c[2];
  this->GetCenter(c);
  window[0] = static_cast<float>((c[0] - 0.5 * vw / scale) / W);
  window[1] = static_cast<float>((c[1] - 0.5 * vh / scale) / H);
  window[2] = static_cast<float>(vw / scale / W);
  window[3] = static_cast<float>(vh / scale / H);
}

void vtkPanoramaViewport::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PanoramaSize: " << this->PanoramaSize[0] << " x " << this->PanoramaSize[1]
     << "\n";
  os << indent << "ViewportSize: " << this->ViewportSize[0] << " x " << this->ViewportSize[1]
     << "\n";
  os << indent << "Zoom: " << this->Zoom << "\n";
  double c[2];
  this->GetCenter(c);
  os << indent << "Center: " << c[0] << " " << c[1] << (this->CenterSet ? "" : " (default)")
     << "\n";
  os << indent << "Scale: " << this->GetScale() << "\n";
}
