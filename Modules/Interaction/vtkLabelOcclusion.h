// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkLabelOcclusion
 * @brief   Whether a labelled 3D point is hidden from a camera by the model.
 *
 * Labels (e.g. a measurement's value) are 2D overlays drawn on top of
 * everything; a label whose point lies behind a wall, seen from the
 * camera, should not show. This class answers that by a ray cast against
 * the geometry (one vtkCellLocator per surface set, built on first use and
 * again whenever the surfaces change), not by reading the z-buffer: it
 * needs no rendered frame, answers before the frame that draws the labels,
 * and is exact where a depth test at one pixel would depend on the depth
 * resolution and on what else was drawn.
 *
 * The segment tested runs from the eye (the camera's position; for a
 * parallel projection a point far back along the direction of projection)
 * to `Tolerance` metres short of the point, so that the surface the point
 * lies on does not hide it.
 */
#ifndef vtkLabelOcclusion_h
#define vtkLabelOcclusion_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <vector>

class vtkCamera;
class vtkCellLocator;
class vtkPolyData;

class URBANLENSINTERACTION_EXPORT vtkLabelOcclusion : public vtkObject
{
public:
  static vtkLabelOcclusion* New();
  vtkTypeMacro(vtkLabelOcclusion, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The surfaces that can hide a point (e.g. the building and its neighbours). */
  void SetSurfaces(const std::vector<vtkPolyData*>& surfaces);
  ///@}

  ///@{
  /** Metres before the point where the tested segment ends (default 0.05). */
  vtkSetClampMacro(Tolerance, double, 0.0, 100.0);
  vtkGetMacro(Tolerance, double);
  ///@}

  /** True when a surface lies between `camera`'s eye and point p. */
  bool IsOccluded(vtkCamera* camera, const double p[3]);

protected:
  vtkLabelOcclusion();
  ~vtkLabelOcclusion() override;

private:
  vtkLabelOcclusion(const vtkLabelOcclusion&) = delete;
  void operator=(const vtkLabelOcclusion&) = delete;

  struct Entry
  {
    vtkSmartPointer<vtkPolyData> Surface;
    vtkSmartPointer<vtkCellLocator> Locator;
    vtkMTimeType Built = 0;
  };
  std::vector<Entry> Entries;
  double Tolerance = 0.05;
};

#endif
