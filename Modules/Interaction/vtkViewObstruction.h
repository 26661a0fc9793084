// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkViewObstruction
 * @brief   Which buildings stand between a detail camera and the façade it looks at.
 *
 * On a city block an orthogonal view of a façade often starts behind a
 * neighbour: the camera stands in, or looks through, the next building's
 * party wall. This class names the buildings whose triangles reach into the
 * camera's view volume truncated at the target: from the eye to `Margin`
 * metres before the focal plane (the façade the camera looks at), so that
 * façades flush with the target and everything behind it are not counted.
 * The app makes those buildings transparent; the decision is exact
 * (each triangle clipped against the six planes of the truncated frustum),
 * not sampled, so a sliver that hides part of the façade is found too.
 *
 * Find() is for a view of one façade (its focal point on the wall).
 * FindOccluders() is for a view framing a whole building (its focal point
 * at the building's centre: the start view, zoom-fit, the standard views):
 * the buildings that hide some visible part of the target's own surfaces.
 *
 * Input: triangles (or polygons) with a per-cell building id array
 * (BuildingArrayName, default "BuildingIndex"). Perspective and parallel
 * cameras are handled; the view angle may be vertical or horizontal.
 */
#ifndef vtkViewObstruction_h
#define vtkViewObstruction_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkCamera;
class vtkPolyData;

class URBANLENSINTERACTION_EXPORT vtkViewObstruction : public vtkObject
{
public:
  static vtkViewObstruction* New();
  vtkTypeMacro(vtkViewObstruction, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The buildings' surfaces, with a per-cell building id. */
  void SetInputData(vtkPolyData* surfaces);
  vtkPolyData* GetInput() const;

  ///@{
  /** Name of the per-cell building id array (default "BuildingIndex"). */
  vtkSetStdStringFromCharMacro(BuildingArrayName);
  vtkGetCharFromStdStringMacro(BuildingArrayName);
  ///@}

  ///@{
  /** Building never reported (the one looked at; default -1: none). */
  vtkSetMacro(ExcludedBuilding, int);
  vtkGetMacro(ExcludedBuilding, int);
  ///@}

  ///@{
  /**
   * Metres before the focal plane where the tested volume ends (default
   * 0.5): neighbours' façades flush with the target, and the target's own
   * wall, lie in that slab and stay visible.
   */
  vtkSetClampMacro(Margin, double, 0.0, 1e4);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /**
   * Metres by which a surface must lie nearer the eye than the target's to
   * hide it in FindOccluders() (default 0.05): a neighbour's party wall
   * coincident with the target's, or a roof flush with its eaves, hides
   * nothing.
   */
  vtkSetClampMacro(DepthTolerance, double, 0.0, 1e3);
  vtkGetMacro(DepthTolerance, double);
  ///@}

  /**
   * Building ids (ascending, each once) of the input that hide some part of
   * `target`'s surfaces seen by `camera` (viewport aspect width/height):
   * a polygon whose image overlaps the image of one of the target's
   * polygons over a positive area and that lies there nearer the eye by
   * more than DepthTolerance. Exact, not sampled: both are clipped to the
   * view volume and intersected on the image plane, and the depths are
   * compared at the overlap's corners and centroid (on the image plane the
   * reciprocal depth of a plane is affine, so which of two planes is nearer
   * is decided at the corners). Conservative: the target's polygons hidden
   * by the target itself count too (its back walls, a courtyard's far
   * wall), so nothing that hides a visible part is missed, and for closed
   * buildings that do not reach into each other nothing more is found than
   * what hides a visible part, but for a neighbour standing in a courtyard
   * behind the near wing.
   */
  std::vector<int> FindOccluders(vtkCamera* camera, double aspect, vtkPolyData* target) const;

  /**
   * Building ids (ascending, each once) with a triangle inside the view
   * volume of `camera` (viewport aspect width/height) between the eye and
   * the focal plane less Margin.
   */
  std::vector<int> Find(vtkCamera* camera, double aspect) const;

protected:
  vtkViewObstruction();
  ~vtkViewObstruction() override;

private:
  vtkViewObstruction(const vtkViewObstruction&) = delete;
  void operator=(const vtkViewObstruction&) = delete;

  vtkSmartPointer<vtkPolyData> Input;
  std::string BuildingArrayName = "BuildingIndex";
  int ExcludedBuilding = -1;
  double Margin = 0.5;
  double DepthTolerance = 0.05;
};

#endif
