// SPDX-License-Identifier: BSD-3-Clause
#include "OverviewStyle.h"

#include "vtkObjectFactory.h"
#include "vtkPanoramaPass.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"

#include <cstdlib>

vtkStandardNewMacro(OverviewStyle);

// Kept beside the handlers below; the modes' effects are MainWindow's callbacks.
std::vector<std::pair<const char*, const char*>> OverviewStyle::MouseBindings()
{
  return { { "Wheel", "zoom about the pixel under the mouse" }, { "Middle drag", "pan" },
    { "Left drag", "Navigate, HoverCam: pan; Sketch: draw the path the detail camera flies" },
    { "Shift+left drag", "Measure: an area (a rectangle on a façade)" },
    { "Click", "Navigate: fly to face the façade clicked; Measure: a point of the distance" },
    { "Hover",
      "HoverCam: the detail camera follows the mouse; the status bar reads out the "
      "position and the surface" } };
}

bool OverviewStyle::ToPanorama(double& px, double& py) const
{
  if (!this->Pass || !this->Interactor)
    return false;
  const int* p = this->Interactor->GetEventPosition();
  int origin[2] = { 0, 0 };
  if (this->CurrentRenderer)
  {
    int size[2];
    this->CurrentRenderer->GetTiledSizeAndOrigin(&size[0], &size[1], &origin[0], &origin[1]);
  }
  return this->Pass->DisplayToPanorama(p[0] - origin[0] + 0.5, p[1] - origin[1] + 0.5, px, py);
}

void OverviewStyle::OnLeftButtonDown()
{
  this->FindPokedRenderer(
    this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
  this->Left = true;
  this->Dragged = false;
  this->Interactor->GetEventPosition(this->Last);
  this->Interactor->GetEventPosition(this->Press);
  if (!this->ToPanorama(this->PressPixel[0], this->PressPixel[1]))
    this->PressPixel[0] = this->PressPixel[1] = -1;
}

void OverviewStyle::OnLeftButtonUp()
{
  double px, py;
  const bool on = this->ToPanorama(px, py);
  if (this->Left && !this->Dragged && on && this->Click)
    this->Click(px, py);
  if (this->Left && this->Dragged && this->Release)
    this->Release(px, py, this->Interactor->GetShiftKey() != 0);
  this->Left = false;
}

void OverviewStyle::OnMiddleButtonDown()
{
  this->FindPokedRenderer(
    this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
  this->Middle = true;
  this->Interactor->GetEventPosition(this->Last);
}

void OverviewStyle::OnMiddleButtonUp()
{
  this->Middle = false;
}

void OverviewStyle::OnMouseMove()
{
  const int* p = this->Interactor->GetEventPosition();
  double px, py;
  const bool on = this->ToPanorama(px, py);
  if (this->Left && (std::abs(p[0] - this->Press[0]) > 3 || std::abs(p[1] - this->Press[1]) > 3))
    this->Dragged = true;
  const bool pan = this->Middle || (this->Left && this->Dragged && this->PanWithLeftButton);
  if (pan && this->Pass)
  {
    double c[2];
    this->Pass->GetDisplayCenter(c);
    const double s = this->Pass->GetDisplayScale();
    this->Pass->SetDisplayCenter(
      c[0] - (p[0] - this->Last[0]) / s, c[1] - (p[1] - this->Last[1]) / s);
    if (this->Changed)
      this->Changed();
  }
  else if (this->Left && this->Dragged && this->Drag)
  {
    this->Drag(px, py, this->Interactor->GetShiftKey() != 0);
  }
  if (on && this->Hover)
    this->Hover(px, py);
  this->Last[0] = p[0];
  this->Last[1] = p[1];
}

void OverviewStyle::Zoom(double factor)
{
  if (!this->Pass)
    return;
  this->FindPokedRenderer(
    this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
  // Zoom about the pixel under the mouse: it stays where it is.
  double before[2], after[2], c[2];
  this->ToPanorama(before[0], before[1]);
  this->Pass->SetDisplayZoom(this->Pass->GetDisplayZoom() * factor);
  this->ToPanorama(after[0], after[1]);
  this->Pass->GetDisplayCenter(c);
  this->Pass->SetDisplayCenter(c[0] + before[0] - after[0], c[1] + before[1] - after[1]);
  if (this->Changed)
    this->Changed();
}

void OverviewStyle::OnMouseWheelForward()
{
  this->Zoom(1.25);
}

void OverviewStyle::OnMouseWheelBackward()
{
  this->Zoom(1.0 / 1.25);
}
