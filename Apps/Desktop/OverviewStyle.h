// SPDX-License-Identifier: BSD-3-Clause
// Interaction in the panorama overview: pan and zoom only (no rotation),
// and the gestures that drive the detail view, forwarded to MainWindow.
#ifndef OverviewStyle_h
#define OverviewStyle_h

#include "vtkInteractorStyle.h"

#include <functional>
#include <utility>
#include <vector>

class vtkPanoramaPass;

class OverviewStyle : public vtkInteractorStyle
{
public:
  static OverviewStyle* New();
  vtkTypeMacro(OverviewStyle, vtkInteractorStyle);

  vtkPanoramaPass* Pass = nullptr;
  // Called with panorama pixel coordinates.
  std::function<void(double, double)> Click; // a press and release without dragging
  std::function<void(double, double)> Hover; // every mouse move
  std::function<void(double, double, bool)>
    Drag; // left-button drag with the modifier (shift) state
  std::function<void(double, double, bool)> Release;
  std::function<void()> Changed; // zoom or pan changed: re-render
  bool PanWithLeftButton = true;

  /** What the mouse does here in each mode, (gesture, effect), for Help > Keyboard and mouse. */
  static std::vector<std::pair<const char*, const char*>> MouseBindings();

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnChar() override {}

  /** Panorama pixel under the interactor's event position. */
  bool ToPanorama(double& px, double& py) const;

  /** The panorama pixel where the left button went down (drags start there, not at their first
   * motion). */
  const double* GetPressPixel() const { return this->PressPixel; }

private:
  void Zoom(double factor);
  bool Left = false, Middle = false, Dragged = false;
  int Last[2] = { 0, 0 };
  int Press[2] = { 0, 0 };
  double PressPixel[2] = { -1, -1 };
};

#endif
