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
};

#endif
