// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensPanoramaFilter.h"

#include "UrbanLensCityInput.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaStylization.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkVariant.h"

vtkStandardNewMacro(vtkUrbanLensPanoramaFilter);

vtkUrbanLensPanoramaFilter::vtkUrbanLensPanoramaFilter()
  : Panorama(vtkMCOPPanorama::New())
{}

vtkUrbanLensPanoramaFilter::~vtkUrbanLensPanoramaFilter()
{
  this->Panorama->Delete();
}

int vtkUrbanLensPanoramaFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkUrbanLensPanoramaFilter::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  // The image's size follows from the building's façades, known only once
  // the input is: the extent is that of the data made (no streaming here;
  // the CLI's tiles are for sizes beyond one render target).
  return 1;
}

int vtkUrbanLensPanoramaFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkImageData* output = vtkImageData::GetData(outInfo);
  vtkSmartPointer<vtkPolyData> city = urbanlens_pv::CityPolyData(
    inputVector[0]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
  std::string error;
  const int building = urbanlens_pv::FindBuilding(city, this->BuildingId, error);
  if (building < 0)
  {
    vtkErrorMacro(<< error);
    return 0;
  }
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputData(city);
  extractor->Update();
  vtkTable* buildings = extractor->GetBuildingTable();
  if (building >= buildings->GetNumberOfRows() ||
    buildings->GetValueByName(building, "Facades").ToInt() == 0)
  {
    // Another rank's building: nothing to draw here.
    if (urbanlens_pv::RequestedPieces(outInfo) > 1)
      return 1;
    vtkErrorMacro(<< "building '" << this->BuildingId << "' has no walls, so no façades to show");
    return 0;
  }
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputData(city);
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(extractor->GetOutputPort(1));
  rig->SetBuildingIndex(building);
  rig->SetMaximumSize(this->MaximumSize);
  rig->SetNearDistance(this->NearDistance);
  rig->SetFarDistance(this->FarDistance);
  rig->SetLayout(this->Layout);
  rig->SetTargetAspect(this->TargetAspect);
  rig->SetGeneralizeTolerance(this->GeneralizeTolerance);
  vtkNew<vtkPanoramaLayoutMarks> marks;
  marks->SetFacadeNumbers(this->FacadeNumbers);
  vtkMCOPPanorama* panorama = this->Panorama;
  panorama->GetStylization()->SetStyle(this->Style);
  panorama->SetGBuffers(this->GBuffers);
  panorama->SetLayoutMarks(marks);
  panorama->SetInputConnection(0, triangulator->GetOutputPort());
  panorama->SetCameraRigConnection(rig->GetOutputPort());
  panorama->Update();
  output->ShallowCopy(panorama->GetOutput());
  // Not held beyond the update: the inputs are this run's.
  panorama->SetInputConnection(0, nullptr);
  panorama->SetInputConnection(1, nullptr);
  return output->GetNumberOfPoints() > 0 ? 1 : 0;
}

void vtkUrbanLensPanoramaFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingId: " << this->BuildingId << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  os << indent << "Layout: " << (this->Layout ? "rows" : "strip") << "\n";
  os << indent << "TargetAspect: " << this->TargetAspect << "\n";
  os << indent << "GeneralizeTolerance: " << this->GeneralizeTolerance << "\n";
  os << indent << "NearDistance: " << this->NearDistance << "\n";
  os << indent << "FarDistance: " << this->FarDistance << "\n";
  os << indent << "Style: " << vtkPanoramaStylization::GetStyleName(this->Style) << "\n";
  os << indent << "FacadeNumbers: " << this->FacadeNumbers << "\n";
  os << indent << "GBuffers: " << this->GBuffers << "\n";
}
