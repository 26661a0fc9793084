// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCameraHabits
 * @brief   The camera moves an analyst expects of a 3D view: turntable rotation, standard views,
 * zoom to fit, projection toggle.
 *
 * Turntable(): azimuth about the world's vertical (+z) through the focal
 * point and elevation clamped short of the poles, with +z kept up, so the
 * view never rolls and the building never turns upside down (a trackball
 * does both after a few diagonal drags).
 *
 * Frame(): the camera looks at the centre of `bounds` from the given
 * azimuth (degrees counter-clockwise from +x, i.e. 90 looks from the north
 * towards the south) and elevation, far enough that the bounds' enclosing
 * sphere fits the view angle (or the parallel scale) with a margin. An
 * elevation of 90 is the top view, north (+y) up.
 */
#ifndef vtkCameraHabits_h
#define vtkCameraHabits_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"

class vtkCamera;

class URBANLENSINTERACTION_EXPORT vtkCameraHabits : public vtkObject
{
public:
  static vtkCameraHabits* New();
  vtkTypeMacro(vtkCameraHabits, vtkObject);

  /** Elevation limit of Turntable(), degrees. */
  static constexpr double MaximumElevation = 89.0;

  static void Turntable(vtkCamera* camera, double azimuthDegrees, double elevationDegrees);
  static void Frame(vtkCamera* camera, const double bounds[6], double azimuthDegrees,
    double elevationDegrees, double aspect = 1.0);
  /**
   * Zooms by `factor` (> 1 nearer) towards world point `target` (what lies
   * under the cursor): position and focal point scale about it, so the
   * target keeps its place on the screen and its distance from the eye
   * shrinks by the factor (perspective); a parallel camera's scale shrinks
   * by it and the view centre moves towards the target likewise. Factors
   * outside (0, 100] are ignored.
   */
  static void ZoomTowards(vtkCamera* camera, const double target[3], double factor);
  /** Switches to parallel (true) or perspective projection, keeping the size of things at the focal
   * point. */
  static void SetParallel(vtkCamera* camera, bool parallel);

protected:
  vtkCameraHabits() = default;
  ~vtkCameraHabits() override = default;

private:
  vtkCameraHabits(const vtkCameraHabits&) = delete;
  void operator=(const vtkCameraHabits&) = delete;
};

#endif
