// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensPanoramaFilter
 * @brief   The MCOP panorama of one building of the city, for ParaView.
 *
 * Input: the buildings of vtkUrbanLensCityReader (or a module reader's
 * polydata). The pipeline is the CLI's `urbanlens panorama`:
 * vtkCityGMLTriangulator on the city, vtkFacadeExtractor's façade table
 * into vtkMCOPCameraRig for the building named BuildingId, the layout
 * marks, and vtkMCOPPanorama, whose output this is: a vtkImageData with the
 * point arrays `Color` (RGBA) and, with GBuffers on, `WorldPosition`,
 * `CameraId`, `Normal` and `Depth`, and the georeference as field data.
 * The settings carry the CLI's names and defaults (--max-size, --layout,
 * --aspect, --generalize, --near, --far, --style, --facade-numbers).
 *
 * The other buildings are drawn as the CLI draws its neighbours: whatever
 * the cameras see. Under several pieces (pvserver ranks) a rank that holds
 * no polygon of the building gives an empty image; the rank that holds it
 * renders what it holds.
 *
 * Renders off-screen in a window of its own (Xvfb or a display needed
 * where ParaView's VTK has no EGL).
 */
#ifndef vtkUrbanLensPanoramaFilter_h
#define vtkUrbanLensPanoramaFilter_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkImageAlgorithm.h"

#include <string>

class vtkMCOPPanorama;

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensPanoramaFilter : public vtkImageAlgorithm
{
public:
  static vtkUrbanLensPanoramaFilter* New();
  vtkTypeMacro(vtkUrbanLensPanoramaFilter, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The building (gml:id); empty (default): the only one of a one-building file. */
  vtkSetStdStringFromCharMacro(BuildingId);
  vtkGetCharFromStdStringMacro(BuildingId);
  ///@}

  ///@{
  /** Longest side of the panorama in pixels (default 2048, the CLI's --max-size). */
  vtkSetClampMacro(MaximumSize, int, 16, 16384);
  vtkGetMacro(MaximumSize, int);
  ///@}

  ///@{
  /** 0 strip (one row), 1 rows (default), as vtkMCOPCameraRig::Layouts. */
  vtkSetClampMacro(Layout, int, 0, 1);
  vtkGetMacro(Layout, int);
  ///@}

  ///@{
  /** Target width : height of the rows layout (default 3). */
  vtkSetClampMacro(TargetAspect, double, 0.1, 100.0);
  vtkGetMacro(TargetAspect, double);
  ///@}

  ///@{
  /** Façades within this many metres of one line share a camera (default 0: none). */
  vtkSetClampMacro(GeneralizeTolerance, double, 0.0, 1000.0);
  vtkGetMacro(GeneralizeTolerance, double);
  ///@}

  ///@{
  /** Metres kept in front of each façade (default 1). */
  vtkSetClampMacro(NearDistance, double, 0.001, 1.0e5);
  vtkGetMacro(NearDistance, double);
  ///@}

  ///@{
  /** Far plane behind each façade in metres; -1 (default): the building's depth + 1. */
  vtkSetClampMacro(FarDistance, double, -1.0, 1.0e5);
  vtkGetMacro(FarDistance, double);
  ///@}

  ///@{
  /** 0 none (default), 1 edges, 2 XDoG, as vtkPanoramaStylization::Styles. */
  vtkSetClampMacro(Style, int, 0, 2);
  vtkGetMacro(Style, int);
  ///@}

  ///@{
  /** Draw façade numbers in the gaps of the rows layout (default off). */
  vtkSetMacro(FacadeNumbers, bool);
  vtkGetMacro(FacadeNumbers, bool);
  vtkBooleanMacro(FacadeNumbers, bool);
  ///@}

  ///@{
  /** Output the float G-buffer arrays besides Color (default on). */
  vtkSetMacro(GBuffers, bool);
  vtkGetMacro(GBuffers, bool);
  vtkBooleanMacro(GBuffers, bool);
  ///@}

protected:
  vtkUrbanLensPanoramaFilter();
  ~vtkUrbanLensPanoramaFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensPanoramaFilter(const vtkUrbanLensPanoramaFilter&) = delete;
  void operator=(const vtkUrbanLensPanoramaFilter&) = delete;

  std::string BuildingId;
  int MaximumSize = 2048;
  int Layout = 1;
  double TargetAspect = 3.0;
  double GeneralizeTolerance = 0.0;
  double NearDistance = 1.0;
  double FarDistance = -1.0;
  int Style = 0;
  bool FacadeNumbers = false;
  bool GBuffers = true;
  // Kept between updates: its off-screen window and GL context are made once.
  vtkMCOPPanorama* Panorama;
};

#endif
