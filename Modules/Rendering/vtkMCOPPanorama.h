// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMCOPPanorama
 * @brief   Renders the MCOP panorama of a building into a vtkImageData with G-buffers.
 *
 * Inputs: port 0, the building geometry as triangles (e.g.
 * vtkCityGMLTriangulator on vtkCityGMLBuildingReader); port 1, the camera
 * table of vtkMCOPCameraRig. Output: an image of the rig's PanoramaSize with
 * point arrays `Color` (uchar RGBA, the active scalars), `WorldPosition`
 * (float 3, the reader's local frame), `CameraId` (int, -1 on background),
 * `Normal` (float 3, facing the camera) and `Depth` (float, m along the
 * camera's view direction, NaN on background); `Color` alone with GBuffers
 * off. Field data: the input's
 * georeference (`Origin`, `SrsName`, ...), `PixelSize` and `CameraViewports`
 * (x0, x1 per camera).
 *
 * Pipeline: RequestInformation brings the rig on port 1 up to date and
 * announces the whole extent (0..width-1, 0..height-1, 0..0), the spacing
 * (the pixel size in metres) and the origin (point (i, j) at the centre of
 * pixel (i, j): x in metres along the unrolled façades, y the height in the
 * reader's local frame), so writers and image filters can be connected to
 * the output port. The output holds no run-dependent values (two runs give
 * the same bytes); the timings of the last run are GetLastSetupTime() etc.
 *
 * Streaming: an update extent smaller than the whole (e.g. from
 * vtkPanoramaTileWriter, or vtkAlgorithm::UpdateExtent()) renders only that
 * part, as a tile of vtkPanoramaPass, so panoramas beyond the GL target
 * limit (gigapixels) can be made piece by piece; the scene is set up once
 * for all pieces while the inputs do not change. With a stylization the
 * tile is rendered with the style's apron around it and cropped, so the
 * pieces put together equal the whole panorama.
 *
 * Rendering happens in an off-screen window of its own (or one set with
 * SetRenderWindow()) through vtkPanoramaPass; Debian's VTK needs an X
 * server for that (Xvfb will do).
 */
#ifndef vtkMCOPPanorama_h
#define vtkMCOPPanorama_h

#include "UrbanLensRenderingModule.h"
#include "vtkImageAlgorithm.h"
#include "vtkSmartPointer.h"

class vtkActor;
class vtkPanoramaPass;
class vtkPanoramaStylization;
class vtkPolyData;
class vtkPanoramaLayoutMarks;
class vtkPolyDataMapper;
class vtkTable;
class vtkRenderWindow;
class vtkRenderer;

class URBANLENSRENDERING_EXPORT vtkMCOPPanorama : public vtkImageAlgorithm
{
public:
  static vtkMCOPPanorama* New();
  vtkTypeMacro(vtkMCOPPanorama, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Connect the camera rig (vtkMCOPCameraRig output) to port 1. */
  void SetCameraRigConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Assign triangles only to cameras whose slab they touch (default on). */
  void SetSlabCulling(bool on);
  bool GetSlabCulling() const;
  ///@}

  ///@{
  /** Leave out pieces hidden at every pixel (vtkPanoramaPass::HiddenCulling, default on). */
  void SetHiddenCulling(bool on);
  bool GetHiddenCulling() const;
  ///@}

  ///@{
  /**
   * Whether the output carries the G-buffer arrays (default on). Off, it
   * has `Color` alone, made without the float targets
   * (vtkPanoramaPass::GBuffers): for a picture only, a fresh panorama's
   * setup and read-back are then a fraction. A stylization draws them
   * regardless, and the output then has them.
   */
  void SetGBuffers(bool on);
  bool GetGBuffers() const;
  ///@}

  ///@{
  /** Background colour (default white). */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /** The window rendered in; created off-screen on first use when not set. */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  ///@}

  ///@{
  /** The last run: setup, synthesis, stylization and read-back time (ms) and triangles drawn. */
  double GetLastSetupTime() const { return this->LastSetupTime; }
  double GetLastSynthesisTime() const { return this->LastSynthesisTime; }
  double GetLastStylizationTime() const { return this->LastStylizationTime; }
  double GetLastReadBackTime() const { return this->LastReadBackTime; }
  vtkIdType GetLastTriangleCount() const { return this->LastTriangleCount; }
  ///@}

  /** The pass doing the work (for its statistics). */
  vtkPanoramaPass* GetPanoramaPass();

  /** The pass's post-process stage (style None by default); its changes re-execute the filter. */
  vtkPanoramaStylization* GetStylization();

  ///@{
  /**
   * Façade-boundary ticks, ring labels and façade numbers drawn into the
   * output's colours in the gaps of the rows layout (none by default). In
   * the filter, not after it, so that a tile asked for by a streaming
   * writer (vtkPanoramaTileWriter) carries its part of them too.
   */
  void SetLayoutMarks(vtkPanoramaLayoutMarks* marks);
  vtkPanoramaLayoutMarks* GetLayoutMarks();
  ///@}

  /** Includes the stylization's and the marks' settings. */
  vtkMTimeType GetMTime() override;

protected:
  vtkMCOPPanorama();
  ~vtkMCOPPanorama() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkMCOPPanorama(const vtkMCOPPanorama&) = delete;
  void operator=(const vtkMCOPPanorama&) = delete;

  double Background[3] = { 1.0, 1.0, 1.0 };
  double LastSetupTime = 0.0;
  double LastSynthesisTime = 0.0;
  double LastStylizationTime = 0.0;
  double LastReadBackTime = 0.0;
  vtkIdType LastTriangleCount = 0;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkPolyDataMapper> Mapper;
  vtkSmartPointer<vtkPanoramaPass> Pass;
  vtkSmartPointer<vtkPanoramaLayoutMarks> LayoutMarks;
  // The inputs last copied for the pass, to reuse its scene across tiles.
  vtkSmartPointer<vtkPolyData> GeometryCopy;
  vtkSmartPointer<vtkTable> RigCopy;
  const void* GeometrySource = nullptr;
  const void* RigSource = nullptr;
  vtkMTimeType GeometryTime = 0, RigTime = 0;
};

#endif
