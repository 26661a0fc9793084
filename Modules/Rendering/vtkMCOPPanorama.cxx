// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMCOPPanorama.h"

#include "UrbanLensMCOPCameraTable.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMCOPPanorama);

vtkMCOPPanorama::vtkMCOPPanorama()
  : Pass(vtkSmartPointer<vtkPanoramaPass>::New())
{
  this->SetNumberOfInputPorts(2);
  this->Pass->DisplayColorOff();
}

vtkMCOPPanorama::~vtkMCOPPanorama()
{
  if (this->Window)
  {
    this->Pass->ReleaseGraphicsResources(this->Window);
  }
}

namespace
{
// A switch of the pass that is also the panorama's: a change re-runs it.
template<class Get, class Set>
void SetPassSwitch(vtkObject* panorama, vtkPanoramaPass* pass, bool on, Get get, Set set)
{
  if (on != (pass->*get)())
  {
    (pass->*set)(on);
    panorama->Modified();
  }
}
}

void vtkMCOPPanorama::SetSlabCulling(bool on)
{
  SetPassSwitch(
    this, this->Pass, on, &vtkPanoramaPass::GetSlabCulling, &vtkPanoramaPass::SetSlabCulling);
}

bool vtkMCOPPanorama::GetSlabCulling() const
{
  return this->Pass->GetSlabCulling();
}

void vtkMCOPPanorama::SetHiddenCulling(bool on)
{
  SetPassSwitch(
    this, this->Pass, on, &vtkPanoramaPass::GetHiddenCulling, &vtkPanoramaPass::SetHiddenCulling);
}

bool vtkMCOPPanorama::GetHiddenCulling() const
{
  return this->Pass->GetHiddenCulling();
}

void vtkMCOPPanorama::SetGBuffers(bool on)
{
  SetPassSwitch(this, this->Pass, on, &vtkPanoramaPass::GetGBuffers, &vtkPanoramaPass::SetGBuffers);
}

bool vtkMCOPPanorama::GetGBuffers() const
{
  return this->Pass->GetGBuffers();
}

void vtkMCOPPanorama::SetRenderWindow(vtkRenderWindow* window)
{
  if (this->Window != window)
  {
    if (this->Window)
      this->Pass->ReleaseGraphicsResources(this->Window);
    this->Window = window;
    this->Renderer = nullptr;
    this->Modified();
  }
}

vtkRenderWindow* vtkMCOPPanorama::GetRenderWindow()
{
  if (!this->Window)
  {
    this->Window = vtkSmartPointer<vtkRenderWindow>::New();
    this->Window->SetOffScreenRendering(true);
    this->Window->SetSize(64, 64); // the panorama goes to its own framebuffer
  }
  return this->Window;
}

int vtkMCOPPanorama::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

namespace
{
// The image geometry the rig's table asks for: extent, spacing (the pixel
// size in metres) and origin (so that point (i, j) lies at the centre of
// pixel (i, j): x along the unrolled façades, y the height in the local
// frame). The rig's PixelSize and WindowBottom where it has them; a bare
// camera table gives its first window's height over the panorama's.
bool ImageGeometry(vtkTable* rig, int extent[6], double spacing[3], double origin[3])
{
  int width = 0, height = 0;
  if (!UrbanLensMCOPCameraTable::GetPanoramaSize(rig, width, height) || width < 1 || height < 1)
    return false;
  auto scalar = [rig](const char* name, double& value) {
    auto* a = vtkDataArray::SafeDownCast(rig->GetFieldData()->GetArray(name));
    if (a && a->GetNumberOfTuples() > 0)
      value = a->GetTuple1(0);
    return a && a->GetNumberOfTuples() > 0;
  };
  double px = 0, z0 = 0;
  if (!scalar("PixelSize", px))
  {
    std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
    std::string error;
    if (UrbanLensMCOPCameraTable::Read(rig, cameras, error) && !cameras.empty())
      px = cameras[0].WindowHeight / height;
  }
  if (!(px > 0) || !std::isfinite(px))
    return false;
  scalar("WindowBottom", z0);
  const int e[6] = { 0, width - 1, 0, height - 1, 0, 0 };
  std::copy(e, e + 6, extent);
  spacing[0] = spacing[1] = spacing[2] = px;
  origin[0] = 0.5 * px;
  origin[1] = z0 + 0.5 * px;
  origin[2] = 0.0;
  return true;
}
}

int vtkMCOPPanorama::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The image size is the rig's data, not its information: bring the rig's
  // table up to date now (it is small and would be computed for RequestData
  // anyway) so that downstream filters and writers see the whole extent.
  vtkAlgorithm* source =
    this->GetNumberOfInputConnections(1) ? this->GetInputAlgorithm(1, 0) : nullptr;
  if (!source)
  {
    vtkErrorMacro(<< "no camera rig on port 1");
    return 0;
  }
  source->UpdatePiece(0, 1, 0);
  int extent[6];
  double spacing[3], origin[3];
  if (!ImageGeometry(vtkTable::GetData(inputVector[1]), extent, spacing, origin))
  {
    vtkErrorMacro(
      << "the camera table on port 1 has no PanoramaSize or no cameras (connect vtkMCOPCameraRig)");
    return 0;
  }
  vtkInformation* info = outputVector->GetInformationObject(0);
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_UNSIGNED_CHAR, 4);
  return 1;
}

int vtkMCOPPanorama::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkMCOPPanorama::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* geometry = vtkPolyData::GetData(inputVector[0]);
  vtkTable* rig = vtkTable::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  int extent[6];
  double spacing[3], origin[3];
  if (!geometry || !rig || rig->GetNumberOfRows() == 0 ||
    !ImageGeometry(rig, extent, spacing, origin))
  {
    vtkErrorMacro(<< "needs building geometry on port 0 and a non-empty camera rig on port 1");
    return 0;
  }
  this->UpdateProgress(0.0);
  vtkRenderWindow* window = this->GetRenderWindow();
  if (!this->Renderer)
  {
    this->Renderer = vtkSmartPointer<vtkOpenGLRenderer>::New();
    this->Mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    this->Actor = vtkSmartPointer<vtkActor>::New();
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    vtkOpenGLRenderer::SafeDownCast(this->Renderer)->SetPass(this->Pass);
    window->AddRenderer(this->Renderer);
  }
  // Private copies: the mapper must not hold the pipeline's output. They
  // are kept while the inputs stay the same, so that the tiles of one
  // panorama (update extents) reuse the pass's scene instead of setting
  // it up again for each.
  if (this->GeometrySource != geometry || this->GeometryTime != geometry->GetMTime() ||
    this->RigSource != rig || this->RigTime != rig->GetMTime())
  {
    this->GeometryCopy = vtkSmartPointer<vtkPolyData>::New();
    this->GeometryCopy->ShallowCopy(geometry);
    this->RigCopy = vtkSmartPointer<vtkTable>::New();
    this->RigCopy->ShallowCopy(rig);
    this->GeometrySource = geometry;
    this->GeometryTime = geometry->GetMTime();
    this->RigSource = rig;
    this->RigTime = rig->GetMTime();
  }
  this->Mapper->SetInputData(this->GeometryCopy);
  this->Pass->SetCameraRig(this->RigCopy);
  this->Pass->SetBackground(this->Background);

  // The part asked for (the update extent; the whole extent by default),
  // rendered as a tile when it is less than the whole, grown by what the
  // stylization reads around each pixel so that its inside comes out as
  // in the whole panorama.
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int piece[6];
  std::copy(extent, extent + 6, piece);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), piece);
  for (int a = 0; a < 2; ++a)
  {
    piece[2 * a] = std::max(piece[2 * a], extent[2 * a]);
    piece[2 * a + 1] = std::min(piece[2 * a + 1], extent[2 * a + 1]);
  }
  if (piece[1] < piece[0] || piece[3] < piece[2])
  {
    vtkErrorMacro(<< "the update extent " << piece[0] << ".." << piece[1] << " x " << piece[2]
                  << ".." << piece[3] << " lies outside the panorama");
    return 0;
  }
  const bool whole = std::equal(piece, piece + 4, extent);
  int rendered[6];
  std::copy(piece, piece + 6, rendered);
  if (whole)
    this->Pass->ClearTile();
  else
  {
    const int apron = this->Pass->GetStylization()->GetApron();
    for (int a = 0; a < 2; ++a)
    {
      rendered[2 * a] = std::max(extent[2 * a], piece[2 * a] - apron);
      rendered[2 * a + 1] = std::min(extent[2 * a + 1], piece[2 * a + 1] + apron);
    }
    this->Pass->SetTile(
      rendered[0], rendered[2], rendered[1] - rendered[0] + 1, rendered[3] - rendered[2] + 1);
  }
  window->Render();
  const bool drawn = this->Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), output);
  this->Pass->SetCameraRig(nullptr);
  this->Mapper->SetInputData(nullptr);
  if (!drawn)
  {
    vtkErrorMacro(<< "the panorama could not be rendered (see the errors above)");
    return 0;
  }
  // The pass sizes the image from the same table (or the tile); this places it.
  output->SetExtent(rendered);
  output->SetSpacing(spacing);
  output->SetOrigin(origin);
  if (!std::equal(piece, piece + 4, rendered))
    output->Crop(piece);

  vtkFieldData* fd = output->GetFieldData();
  // Copies, not the rig's arrays: a writer caches ranges in the arrays it
  // writes, and shared arrays would carry them into the next run's file.
  fd->Initialize();
  fd->DeepCopy(rig->GetFieldData());
  vtkNew<vtkIntArray> viewports;
  viewports->SetName("CameraViewports");
  viewports->SetNumberOfComponents(2);
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  UrbanLensMCOPCameraTable::Read(rig, cameras, error); // the pass has read it already
  for (const UrbanLensMCOPCameraTable::Camera& c : cameras)
  {
    const int v[2] = { c.ViewportX0, c.ViewportX1 };
    viewports->InsertNextTypedTuple(v);
  }
  fd->AddArray(viewports);
  // Into the gaps between rows only: the G-buffers stay what the cameras
  // saw. (After the field data: a tile is known by its PanoramaSize.)
  if (this->LayoutMarks)
    this->LayoutMarks->Draw(output, rig);
  // Timings stay out of the output: two runs must write the same file.
  this->LastSetupTime = this->Pass->GetLastSetupTime();
  this->LastSynthesisTime = this->Pass->GetLastSynthesisTime();
  this->LastStylizationTime = this->Pass->GetLastStylizationTime();
  this->LastReadBackTime = this->Pass->GetLastReadBackTime();
  this->LastTriangleCount = this->Pass->GetLastTriangleCount();
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMCOPPanorama::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SlabCulling: " << (this->GetSlabCulling() ? "On" : "Off") << "\n";
  os << indent << "HiddenCulling: " << (this->GetHiddenCulling() ? "On" : "Off") << "\n";
  os << indent << "GBuffers: " << (this->GetGBuffers() ? "On" : "Off") << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "RenderWindow: " << this->Window.GetPointer() << "\n";
  os << indent << "LayoutMarks: " << this->LayoutMarks.GetPointer() << "\n";
  if (this->LayoutMarks)
    this->LayoutMarks->PrintSelf(os, indent.GetNextIndent());
  os << indent << "LastSetupTime: " << this->LastSetupTime << " ms\n";
  os << indent << "LastSynthesisTime: " << this->LastSynthesisTime << " ms\n";
  os << indent << "LastStylizationTime: " << this->LastStylizationTime << " ms\n";
  os << indent << "LastReadBackTime: " << this->LastReadBackTime << " ms\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
  os << indent << "PanoramaPass:\n";
  this->Pass->PrintSelf(os, indent.GetNextIndent());
}

vtkPanoramaPass* vtkMCOPPanorama::GetPanoramaPass()
{
  return this->Pass;
}

vtkPanoramaStylization* vtkMCOPPanorama::GetStylization()
{
  return this->Pass->GetStylization();
}

vtkMTimeType vtkMCOPPanorama::GetMTime()
{
  vtkMTimeType t = std::max(this->Superclass::GetMTime(), this->Pass->GetStylization()->GetMTime());
  return this->LayoutMarks ? std::max(t, this->LayoutMarks->GetMTime()) : t;
}

vtkPanoramaLayoutMarks* vtkMCOPPanorama::GetLayoutMarks()
{
  return this->LayoutMarks;
}

void vtkMCOPPanorama::SetLayoutMarks(vtkPanoramaLayoutMarks* marks)
{
  if (this->LayoutMarks == marks)
    return;
  this->LayoutMarks = marks;
  this->Modified();
}
