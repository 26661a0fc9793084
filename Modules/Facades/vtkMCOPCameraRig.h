/**
 * @class   vtkMCOPCameraRig
 * @brief   One orthographic camera per façade, laid out side by side: the multi-perspective panorama rig.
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
 * Layout: viewports side by side in façade order, each as wide as its
 * façade in proportion; the panorama's longest side is MaximumSize pixels.
 *
 * Output: the camera table, one row per camera (its columns and types are
 * those of vtkMCOPCameraTable, which reads and writes them): FacadeRow (row
 * in the façade table), BuildingIndex, FacadeIndex, the orthographic camera,
 * its window and clipping range, and its viewport columns [x0, x1). Field
 * data: `PanoramaSize` (width, height in pixels), `PixelSize` (m per
 * pixel), `WindowBottom`, `WindowTop` (m, local frame), and the input's
 * georeference arrays.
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
  /** Building whose façades get cameras; -1 puts all buildings' façades in one panorama (default 0). */
  vtkSetClampMacro(BuildingIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(BuildingIndex, int);
  ///@}

  ///@{
  /** Longest side of the panorama in pixels (default 2048). */
  vtkSetClampMacro(MaximumSize, int, 1, 1 << 20);
  vtkGetMacro(MaximumSize, int);
  ///@}

  ///@{
  /** How far (m) in front of the façade plane the camera stands, i.e. what is kept in front (default 1). */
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
};

#endif
