// SPDX-License-Identifier: BSD-3-Clause
// Interaction in the 3D detail view: the trackball camera's pan and zoom
// with turntable rotation (no roll, never upside down), plus a click (press
// and release without dragging) and hover callbacks for picking buildings,
// measuring and the status bar.
#ifndef DetailStyle_h
#define DetailStyle_h

#include "vtkInteractorStyleTrackballCamera.h"

#include <functional>
#include <utility>
#include <vector>

class DetailStyle : public vtkInteractorStyleTrackballCamera
{
public:
  static DetailStyle* New();
  vtkTypeMacro(DetailStyle, vtkInteractorStyleTrackballCamera);

  std::function<void(int, int)> Click; // display coordinates
  std::function<void(int, int)> Hover;

  /** What the mouse does here, (gesture, effect), for Help > Keyboard and mouse. */
  static std::vector<std::pair<const char*, const char*>> MouseBindings();

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMouseMove() override;
  void Rotate() override;

private:
  int Press[2] = { 0, 0 };
  bool Down = false;
};

#endif
