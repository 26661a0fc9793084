// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityView
 * @brief   The perception-motivated city view assembled: styled buildings, crease lines, focus
 * weights and the pass.
 *
 * Wiring only, so that the CLI, the app, the benchmark and the tests build
 * one and the same view: the input (triangles of vtkCityGMLTriangulator)
 * feeds vtkCreaseLines, whose port 1 (the triangles with their crease edges
 * marked, lines drawn inside the surfaces) feeds vtkBuildingStyleGeometry →
 * a mapper coloured by surface type (the file's X3D material where it has
 * one); port 0, the crease lines, feeds the line mapper (drawn as
 * primitives under CreaseLineMode LinePrimitives),
 * and vtkFocusStyleWeights (point weights off: the pass evaluates them on
 * the GPU); Install puts both actors and the vtkMultiStylePass into a
 * renderer. The focus is set on GetWeights(); a new focus re-renders
 * without re-uploading the geometry.
 *
 * FocusCamera computes the camera that looks at a building (its 3D box
 * centre, from the current viewing direction, its bounding sphere filling
 * about half of the view); InterpolateCamera blends two cameras for the zoom
 * animation of the paper's §6.
 */
#ifndef vtkCityView_h
#define vtkCityView_h

#include "UrbanLensCityViewModule.h"
#include "vtkObject.h"

#include <string>

class vtkActor;
class vtkAlgorithmOutput;
class vtkBuildingLevelOfDetail;
class vtkBuildingStyleGeometry;
class vtkCamera;
class vtkCreaseLines;
class vtkFocusStyleWeights;
class vtkMultiStylePass;
class vtkPolyData;
class vtkRenderer;

class URBANLENSCITYVIEW_EXPORT vtkCityView : public vtkObject
{
public:
  static vtkCityView* New();
  vtkTypeMacro(vtkCityView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The triangulated city (vtkCityGMLTriangulator's output port). */
  void SetInputConnection(vtkAlgorithmOutput* triangles);

  /**
   * The coarse forms the file has (its LoD1 triangles, the same building
   * numbering; vtkBuildingLevelOfDetail::SplitLevels), drawn under
   * ImportanceLOD; without them, buildings in the line zone become blocks.
   */
  void SetCoarseInputConnection(vtkAlgorithmOutput* coarse);

  ///@{
  /**
   * Importance-driven level of detail (default off): buildings wholly in
   * the line zone are drawn, and their crease lines found, from a coarser
   * form (vtkBuildingLevelOfDetail). A focus change then re-uploads the
   * geometry and re-runs the crease lines of the drawn city; off, it uploads
   * nothing.
   */
  void SetImportanceLOD(bool on);
  bool GetImportanceLOD() const;
  vtkBuildingLevelOfDetail* GetLevelOfDetail();
  ///@}

  vtkFocusStyleWeights* GetWeights();
  vtkCreaseLines* GetCreaseLines();
  vtkBuildingStyleGeometry* GetStyleGeometry();
  vtkMultiStylePass* GetPass();
  vtkActor* GetBuildingActor();
  vtkActor* GetLineActor();

  /**
   * Adds the actors to the renderer and makes the pass its render pass.
   * Surfaces with a photo texture (the reader's TextureIndex, TextureFiles
   * and TCoords) get one actor per image, so that Phong shows the
   * photographs; call it again when the input changes.
   */
  void Install(vtkRenderer* renderer);

  ///@{
  /**
   * Largest number of photo textures (default 64: an actor each) and of
   * pixels per image (default 16 Mi); beyond, surfaces keep their colours
   * and a warning says so.
   */
  void SetMaximumTextures(int n);
  int GetMaximumTextures() const;
  int GetNumberOfPhotoActors() const;
  vtkActor* GetPhotoActor(int i);
  ///@}
  /** Removes them again and restores the renderer's default rendering. */
  void Uninstall(vtkRenderer* renderer);

  /**
   * Sets `result` to look at building `id` from the direction `current`
   * looks in. Returns false (result untouched) for an unknown id.
   */
  bool FocusCamera(const std::string& id, vtkCamera* current, vtkCamera* result);

  /**
   * Points the renderer's camera at `target` from compass azimuth (degrees
   * clockwise from north: 180 looks from the south) and elevation above the
   * horizon, at `distance` metres; distance <= 0 fits the whole city, or,
   * with radius > 0, the sphere of that radius around the target where it
   * is smaller than the city.
   */
  void LookAt(vtkRenderer* renderer, const double target[3], double azimuth, double elevation,
    double distance, double radius = 0.0);

  /**
   * Points the renderer's camera at `centre` (the focus, or the foci's
   * centroid) from compass azimuth and elevation (as LookAt), as near as
   * the whole zone of ground radius `radius` around it (the outer zone d2)
   * stays in view: the cylinder of that radius from the city's lowest to
   * its highest point, fitted to the view angle and the window's aspect
   * (or to the parallel scale), with `centre` at the middle of the view.
   * Where the whole city is nearer to the centre than `radius`, the city's
   * extent around the centre is fitted instead.
   */
  void FrameZone(
    vtkRenderer* renderer, const double centre[3], double radius, double azimuth, double elevation);

  /** FrameZone's camera into `result`, the renderer's own camera untouched (a flight's end). */
  void ZoneCamera(vtkRenderer* renderer, const double centre[3], double radius, double azimuth,
    double elevation, vtkCamera* result);
  /** The compass azimuth (as LookAt's) the camera looks from: 180 from the south. */
  static double CompassAzimuth(vtkCamera* camera);
  /** Camera between `from` (t = 0) and `to` (t = 1), eased in and out. */
  static void InterpolateCamera(vtkCamera* from, vtkCamera* to, double t, vtkCamera* result);

  /** Shows lines (default on). */
  void SetLinesVisible(bool visible);

  ///@{
  /**
   * How the crease lines are drawn (vtkMultiStylePass::CreaseLineModes;
   * default LinesInSurfaces): sets the pass's mode and feeds the surfaces
   * from vtkCreaseLines' port 1 (triangles with their crease edges marked)
   * or, for LinePrimitives, from the triangles as they are.
   */
  void SetCreaseLineMode(int mode);
  int GetCreaseLineMode();
  ///@}

  /**
   * Shows the ground under the city as a fine grid styled by its distance
   * to the foci (default off); with the pass's ZoneView it is the paper's
   * Fig. 4 distance field. It belongs to no building, so it follows the
   * point metric; under the rank metric each ground point is ranked as the
   * building whose footprint box is nearest to it.
   */
  void SetGroundVisible(bool visible);
  vtkActor* GetGroundActor();

protected:
  vtkCityView();
  ~vtkCityView() override;

private:
  vtkCityView(const vtkCityView&) = delete;
  void operator=(const vtkCityView&) = delete;
  struct Internals;
  Internals* Internal;
};

#endif
