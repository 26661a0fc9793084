// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaNavigation
 * @brief   The panorama overview as interaction proxy for a 3D detail view.
 *
 * Holds a panorama's G-buffers (the image of vtkMCOPPanorama or
 * vtkPanoramaPass::ReadBack) and its camera rig, and turns overview
 * gestures into detail-camera poses (Pasewaldt et al. 2013, sec. 4):
 *
 * - point-and-click: a panorama pixel gives a 3D point (its G-buffer
 *   position) and the façade's outward normal; the detail camera looks at
 *   the point along the normal (an orthogonal view); NavigateView stands
 *   at the HoverCam distance, so that the façade is framed as in HoverCam;
 * - HoverCam: the same view for every pixel the mouse passes, at a constant
 *   distance, so moving along the overview glides along the façades and
 *   around corners; the distance follows from the detail camera's view
 *   angle so that the façade's window height fills HoverCamFill of the view
 *   (two thirds by default: close enough to read the façade, far enough to
 *   keep the street and the neighbours in sight); Glide() moves along the footprint itself, on from
 * the end of a row into the next and round a courtyard's closed ring
 * (UrbanLensMCOPCameraTable::Along);
 * - sketching: a polyline drawn on the overview becomes a camera path
 *   through the sketched 3D points;
 * - measurement: the 3D distance of two picked points, and the façade area
 *   under a rectangle drawn on the overview.
 *
 * Poses interpolate for animated transitions (Interpolate()).
 */
#ifndef vtkPanoramaNavigation_h
#define vtkPanoramaNavigation_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"

#include <array>
#include <vector>

class vtkCamera;
class vtkImageData;
class vtkTable;

class URBANLENSINTERACTION_EXPORT vtkPanoramaNavigation : public vtkObject
{
public:
  static vtkPanoramaNavigation* New();
  vtkTypeMacro(vtkPanoramaNavigation, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A detail-camera pose. */
  struct Pose
  {
    std::array<double, 3> Position{ { 0, 0, 1 } };
    std::array<double, 3> FocalPoint{ { 0, 0, 0 } };
    std::array<double, 3> ViewUp{ { 0, 0, 1 } };
  };

  ///@{
  /** The panorama G-buffers and the rig they were rendered with. */
  void SetPanorama(vtkImageData* gbuffers, vtkTable* rig);
  vtkImageData* GetGBuffers() const { return this->GBuffers; }
  vtkTable* GetRig() const { return this->Rig; }
  ///@}

  ///@{
  /** Distance (m) of orthogonal views and HoverCam from the façade (default 15). */
  vtkSetClampMacro(Distance, double, 0.1, 1e5);
  vtkGetMacro(Distance, double);
  ///@}

  ///@{
  /**
   * Share of the view's height that the façade's window height (the rig
   * camera's WindowHeight) fills in HoverCam views (default 2/3).
   */
  vtkSetClampMacro(HoverCamFill, double, 0.05, 1.0);
  vtkGetMacro(HoverCamFill, double);
  ///@}

  ///@{
  /** The detail camera's vertical view angle (degrees, default 30) for the HoverCam distance. */
  vtkSetClampMacro(ViewAngle, double, 1.0, 179.0);
  vtkGetMacro(ViewAngle, double);
  ///@}

  /** HoverCam distance (m) for panorama camera `camera`: WindowHeight / (2 HoverCamFill
   * tan(ViewAngle / 2)); -1 if none. */
  double HoverCamDistance(int camera) const;

  /**
   * The HoverCam view of pixel (px, py): orthogonal to the façade at
   * HoverCamDistance, at the picked point's place along the façade and at
   * the window's middle height, so that the whole window height is framed.
   */
  bool HoverCamView(double px, double py, Pose& pose) const;

  /**
   * What the panorama shows at pixel (px, py) (continuous coordinates,
   * origin bottom left): the 3D point, the outward normal of the façade
   * whose camera the pixel belongs to, and that camera. False on background.
   */
  bool Pick(
    double px, double py, double position[3], double normal[3], int* camera = nullptr) const;

  /**
   * The reverse of Pick: the centre of the panorama pixel whose G-buffer
   * point lies nearest world point p, if within `tolerance` metres (false
   * where the panorama does not show p). A search of every pixel, or, with
   * `camera` >= 0, of that camera's pixels only (a point on a wall's edge
   * shows in two cameras, perhaps rows apart).
   */
  bool PixelOf(
    const double p[3], double& px, double& py, double tolerance = 0.1, int camera = -1) const;

  /** The orthogonal view of a picked pixel at `distance` (Distance when < 0). */
  bool OrthogonalView(double px, double py, Pose& pose, double distance = -1) const;

  /**
   * Click-to-navigate's view of pixel (px, py): the orthogonal view of the
   * picked point (the point stays in the middle of the view) at the HoverCam
   * distance of the pixel's camera, so that the façade's window height fills
   * HoverCamFill of the view's height (ViewAngle is the detail camera's);
   * at Distance where the rig has no window height.
   */
  bool NavigateView(double px, double py, Pose& pose) const;

  /**
   * HoverCam along the footprint: from pixel (px, py), `dx` pixel columns
   * on in footprint order (across row ends, round closed rings), the pixel
   * reached (outPx, outPy) and, where it shows the model, its HoverCam
   * view. Returns the camera reached, -1 where (px, py) is in no camera's
   * rectangle; `pose` is set only where `viewed` comes back true.
   */
  int Glide(
    double px, double py, double dx, double& outPx, double& outPy, Pose& pose, bool& viewed) const;

  /** Camera path for a sketched polyline of panorama pixels (background pixels skipped). */
  std::vector<Pose> SketchPath(const std::vector<std::array<double, 2>>& pixels) const;

  /** Façade area (m²) under the pixel rectangle [x0,x1] x [y0,y1]: covered pixels times pixel area.
   */
  double RectangleArea(double x0, double y0, double x1, double y1) const;

  /** Euclidean distance of two points. */
  static double Distance3D(const double a[3], const double b[3]);

  ///@{
  /** Pose helpers. */
  static void Apply(const Pose& pose, vtkCamera* camera);
  static Pose FromCamera(vtkCamera* camera);
  /** Smooth (ease in/out) interpolation from a to b, t in [0, 1]. */
  static Pose Interpolate(const Pose& a, const Pose& b, double t);
  ///@}

protected:
  vtkPanoramaNavigation();
  ~vtkPanoramaNavigation() override;

private:
  vtkPanoramaNavigation(const vtkPanoramaNavigation&) = delete;
  void operator=(const vtkPanoramaNavigation&) = delete;

  vtkImageData* GBuffers = nullptr;
  vtkTable* Rig = nullptr;
  double Distance = 15.0;
  double HoverCamFill = 2.0 / 3.0;
  double ViewAngle = 30.0;
};

#endif
