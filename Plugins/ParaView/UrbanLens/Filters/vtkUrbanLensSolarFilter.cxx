// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensSolarFilter.h"

#include "UrbanLensCityInput.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkSolarExposure.h"

vtkStandardNewMacro(vtkUrbanLensSolarFilter);

int vtkUrbanLensSolarFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkUrbanLensSolarFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSmartPointer<vtkPolyData> city = urbanlens_pv::CityPolyData(
    inputVector[0]->GetInformationObject(0)->Get(vtkDataObject::DATA_OBJECT()));
  int building = -1;
  if (!this->BuildingId.empty() || !city)
  {
    std::string error;
    if ((building = urbanlens_pv::FindBuilding(city, this->BuildingId, error)) < 0)
    {
      vtkErrorMacro(<< error);
      return 0;
    }
  }
  vtkNew<vtkCityGMLTriangulator> triangles;
  triangles->SetInputData(city);
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputData(city);
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(triangles->GetOutputPort());
  solar->SetFacadesConnection(extractor->GetOutputPort(1));
  solar->SetBuildingIndex(building);
  solar->SetResolution(this->Resolution);
  solar->SetTimeStepMinutes(this->TimeStepMinutes);
  solar->SetYear(this->Year);
  solar->SetShadows(this->Shadows);
  if (!solar->UpdatePiece(0, 1, 0))
    return 0;
  vtkPartitionedDataSetCollection::GetData(outputVector)->ShallowCopy(solar->GetOutput());
  return 1;
}

void vtkUrbanLensSolarFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildingId: " << this->BuildingId << "\n";
  os << indent << "Resolution: " << this->Resolution << "\n";
  os << indent << "TimeStepMinutes: " << this->TimeStepMinutes << "\n";
  os << indent << "Year: " << this->Year << "\n";
  os << indent << "Shadows: " << this->Shadows << "\n";
}
