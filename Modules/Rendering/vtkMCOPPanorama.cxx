#include "vtkMCOPPanorama.h"

#include "vtkMCOPCameraTable.h"

#include "vtkActor.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"

#include <algorithm>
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

void vtkMCOPPanorama::SetSlabCulling(bool on)
{
  if (on != this->Pass->GetSlabCulling())
  {
    this->Pass->SetSlabCulling(on);
    this->Modified();
  }
}

bool vtkMCOPPanorama::GetSlabCulling() const
{
  return this->Pass->GetSlabCulling();
}

void vtkMCOPPanorama::SetHiddenCulling(bool on)
{
  if (on != this->Pass->GetHiddenCulling())
  {
    this->Pass->SetHiddenCulling(on);
    this->Modified();
  }
}

bool vtkMCOPPanorama::GetHiddenCulling() const
{
  return this->Pass->GetHiddenCulling();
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

int vtkMCOPPanorama::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The size comes from the rig's data, known only in RequestData: leave the
  // whole extent unset here so the pipeline takes the extent we produce.
  outputVector->GetInformationObject(0)->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  return 1;
}

int vtkMCOPPanorama::RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1;
}

int vtkMCOPPanorama::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* geometry = vtkPolyData::GetData(inputVector[0]);
  vtkTable* rig = vtkTable::GetData(inputVector[1]);
  vtkImageData* output = vtkImageData::GetData(outputVector);
  if (!geometry || !rig || rig->GetNumberOfRows() == 0)
  {
    vtkErrorMacro(<< "needs building geometry on port 0 and a non-empty camera rig on port 1");
    return 0;
  }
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
  // A private copy: the mapper must not hold the pipeline's output.
  vtkNew<vtkPolyData> copy;
  copy->ShallowCopy(geometry);
  this->Mapper->SetInputData(copy);
  vtkNew<vtkTable> rigCopy;
  rigCopy->ShallowCopy(rig);
  this->Pass->SetCameraRig(rigCopy);
  this->Pass->SetBackground(this->Background);
  window->Render();
  if (!this->Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), output))
  {
    vtkErrorMacro(<< "the panorama could not be rendered (see the errors above)");
    return 0;
  }
  this->Pass->SetCameraRig(nullptr);
  this->Mapper->SetInputData(nullptr);

  vtkFieldData* fd = output->GetFieldData();
  fd->PassData(rig->GetFieldData());
  vtkNew<vtkIntArray> viewports;
  viewports->SetName("CameraViewports");
  viewports->SetNumberOfComponents(2);
  std::vector<vtkMCOPCameraTable::Camera> cameras;
  std::string error;
  vtkMCOPCameraTable::Read(rig, cameras, error); // the pass has read it already
  for (const vtkMCOPCameraTable::Camera& c : cameras)
  {
    const int v[2] = { c.ViewportX0, c.ViewportX1 };
    viewports->InsertNextTypedTuple(v);
  }
  fd->AddArray(viewports);
  auto single = [fd](const char* name, double value) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(value);
    fd->AddArray(a);
  };
  single("SetupTime", this->Pass->GetLastSetupTime());
  single("SynthesisTime", this->Pass->GetLastSynthesisTime());
  single("StylizationTime", this->Pass->GetLastStylizationTime());
  single("ReadBackTime", this->Pass->GetLastReadBackTime());
  single("TriangleCount", static_cast<double>(this->Pass->GetLastTriangleCount()));
  return 1;
}

void vtkMCOPPanorama::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SlabCulling: " << (this->GetSlabCulling() ? "On" : "Off") << "\n";
  os << indent << "HiddenCulling: " << (this->GetHiddenCulling() ? "On" : "Off") << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "RenderWindow: " << this->Window.GetPointer() << "\n";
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
  return std::max(this->Superclass::GetMTime(), this->Pass->GetStylization()->GetMTime());
}
