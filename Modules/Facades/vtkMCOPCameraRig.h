// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMCOPCameraRig
 * @brief   One orthographic camera per façade, laid out side by side: the multi-perspective
 * panorama rig.
 *
 * Input: the façade table of vtkFacadeExtractor. For the façades of one
 * building (or of all buildings, BuildingIndex = -1) in footprint order, it
 * places one orthographic camera per façade (Pasewaldt et al. 2013, sec. 3.2):
 * looking at the façade's centre along its inward normal from a point
 * NearDistance in front of it, frustum width = façade width, frustum height
 * equal for all cameras (from the lowest façade bottom to the highest façade
 * top, so that roofs and chimneys behind lower walls show above them).
 * The near plane is at the camera (anything within NearDistance in front of
 * the façade is shown, occluders farther out are clipped); the far plane is
 * FarDistance behind the façade plane (automatic: the building's depth
 * behind that façade plus one metre, so the roof ridge is reached).
 *
 * Layout (Pasewaldt et al. 2013, sec. 7, "re-arranged panoramas"): each
 * camera gets a rectangle of the shared target, as wide as its façade in
 * proportion and as high as the common window. Strip: one row in façade
 * order (all rings one after the other). Rows (default): the outer ring in
 * footprint order, wrapped at façade boundaries into rows so that the
 * image comes closest to TargetAspect (width : height), then every further
 * ring (courtyards, detached pieces) in rows of its own; RowGap pixels
 * below every row are left for façade-boundary marks and labels
 * (vtkPanoramaLayoutMarks). The panorama's longest side is MaximumSize
 * pixels.
 *
 * Generalized camera path (sec. 7): with GeneralizeTolerance > 0, façades
 * along one line of the footprint within that tolerance (nearly collinear
 * walls, and walls shorter than it) share one camera looking at that
 * line; the synthesis still draws the original geometry.
 *
 * Output: the camera table, one row per camera (its columns and types are
 * those of UrbanLensMCOPCameraTable, which reads and writes them): FacadeRow (row
 * in the façade table), BuildingIndex, FacadeIndex, the orthographic camera,
 * its window and clipping range, its rectangle, ring, layout row and
 * façade count. Field data: `PanoramaSize` (width, height in pixels),
 * `PixelSize` (m per pixel), `WindowBottom`, `WindowTop` (m, local frame),
 * `Layout`, `LayoutRows` (per row: ring, ring kind, y0, y1, first and last
 * camera; ring and kind -1 in a strip), `RingKinds` (per ring: 0 outer, 1
 * courtyard, 2 further piece), `GeneralizeTolerance`,
 * `FacadesSelected` (the cameras there would be without generalization),
 * and the input's georeference arrays.
 */
#ifndef vtkMCOPCameraRig_h
#define vtkMCOPCameraRig_h

#include "UrbanLensFacadesModule.h"
#include "vtkTableAlgorithm.h"

class URBANLENSFACADES_EXPORT vtkMCOPCameraRig : public vtkTableAlgorithm
{
public:
  static vtkMCOPCameraRig* New();
  vtkTypeMacro(vtkMCOPCameraRig, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Building whose façades get cameras; -1 puts all buildings' façades in one panorama (default
   * 0). */
  vtkSetClampMacro(BuildingIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(BuildingIndex, int);
  ///@}

  ///@{
  /** Longest side of the panorama in pixels (default 2048). */
  vtkSetClampMacro(MaximumSize, int, 1, 1 << 20);
  vtkGetMacro(MaximumSize, int);
  ///@}

  enum Layouts
  {
    Strip = 0, ///< one row, façade order
    Rows       ///< rings apart, each wrapped into rows (default)
  };

  ///@{
  /** Strip or Rows (default Rows). */
  vtkSetClampMacro(Layout, int, Strip, Rows);
  vtkGetMacro(Layout, int);
  void SetLayoutToStrip() { this->SetLayout(Strip); }
  void SetLayoutToRows() { this->SetLayout(Rows); }
  ///@}

  ///@{
  /** Rows: the width : height the wrapping aims at (default 3). */
  vtkSetClampMacro(TargetAspect, double, 0.1, 100.0);
  vtkGetMacro(TargetAspect, double);
  ///@}

  ///@{
  /** Rows: pixels left below every row for marks and labels (default 16). */
  vtkSetClampMacro(RowGap, int, 0, 256);
  vtkGetMacro(RowGap, int);
  ///@}

  ///@{
  /** Generalized camera path: merge façades within this distance (m) of one line; 0 = off
   * (default). */
  vtkSetClampMacro(GeneralizeTolerance, double, 0.0, 1000.0);
  vtkGetMacro(GeneralizeTolerance, double);
  ///@}

  ///@{
  /** How far (m) in front of the façade plane the camera stands, i.e. what is kept in front
   * (default 1). */
  vtkSetClampMacro(NearDistance, double, 0.001, 1.0e5);
  vtkGetMacro(NearDistance, double);
  ///@}

  ///@{
  /** How far (m) behind the façade plane the view reaches; negative = automatic (default -1). */
  vtkSetClampMacro(FarDistance, double, -1.0, 1.0e5);
  vtkGetMacro(FarDistance, double);
  ///@}

protected:
  vtkMCOPCameraRig() = default;
  ~vtkMCOPCameraRig() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMCOPCameraRig(const vtkMCOPCameraRig&) = delete;
  void operator=(const vtkMCOPCameraRig&) = delete;

  int BuildingIndex = 0;
  int MaximumSize = 2048;
  double NearDistance = 1.0;
  double FarDistance = -1.0;
  int Layout = Rows;
  double TargetAspect = 3.0;
  int RowGap = 16;
  double GeneralizeTolerance = 0.0;
};

#endif
