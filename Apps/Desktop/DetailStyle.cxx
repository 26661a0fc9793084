// SPDX-License-Identifier: BSD-3-Clause
#include "DetailStyle.h"

#include "vtkCameraHabits.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "vtkObjectFactory.h"
#include "vtkRenderWindowInteractor.h"

#include <algorithm>
#include <cstdlib>

vtkStandardNewMacro(DetailStyle);

// Kept beside the handlers below and the trackball camera's they inherit.
std::vector<std::pair<const char*, const char*>> DetailStyle::MouseBindings()
{
  return { { "Left drag", "turn about the focal point (turntable: no roll, never upside down)" },
    { "Shift+left drag, middle drag", "pan" },
    { "Right drag, Ctrl+Shift+left drag, wheel", "zoom (dolly)" },
    { "Ctrl+left drag", "spin about the view direction" },
    { "Click", "Navigate: select the building clicked; Measure: a point of the distance" },
    { "Hover", "the status bar reads out the position and the surface under the mouse" } };
}

void DetailStyle::OnLeftButtonDown()
{
  this->Interactor->GetEventPosition(this->Press);
  this->Down = true;
  this->Superclass::OnLeftButtonDown();
}

void DetailStyle::OnLeftButtonUp()
{
  this->Superclass::OnLeftButtonUp();
  const int* p = this->Interactor->GetEventPosition();
  if (this->Down && std::abs(p[0] - this->Press[0]) <= 3 && std::abs(p[1] - this->Press[1]) <= 3 &&
    this->Click)
    this->Click(p[0], p[1]);
  this->Down = false;
}

void DetailStyle::OnMouseMove()
{
  this->Superclass::OnMouseMove();
  if (!this->Down && this->Hover)
    this->Hover(this->Interactor->GetEventPosition()[0], this->Interactor->GetEventPosition()[1]);
}

void DetailStyle::Rotate()
{
  if (!this->CurrentRenderer)
    return;
  vtkRenderWindowInteractor* rwi = this->Interactor;
  const int dx = rwi->GetEventPosition()[0] - rwi->GetLastEventPosition()[0];
  const int dy = rwi->GetEventPosition()[1] - rwi->GetLastEventPosition()[1];
  const int* size = this->CurrentRenderer->GetRenderWindow()->GetSize();
  // The trackball's rate (20 degrees per window width), as a turntable.
  vtkCameraHabits::Turntable(this->CurrentRenderer->GetActiveCamera(),
    -20.0 / std::max(1, size[0]) * dx * this->MotionFactor,
    -20.0 / std::max(1, size[1]) * dy * this->MotionFactor);
  if (this->AutoAdjustCameraClippingRange)
    this->CurrentRenderer->ResetCameraClippingRange();
  if (rwi->GetLightFollowCamera())
    this->CurrentRenderer->UpdateLightsGeometryToFollowCamera();
  rwi->Render();
}
