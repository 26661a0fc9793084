// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensFacadeFilter.h"

#include "UrbanLensCityInput.h"
#include "vtkDataObject.h"
#include "vtkFacadeExtractor.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

vtkStandardNewMacro(vtkUrbanLensFacadeFilter);

vtkUrbanLensFacadeFilter::vtkUrbanLensFacadeFilter()
{
  this->SetNumberOfOutputPorts(4);
}

int vtkUrbanLensFacadeFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkUrbanLensFacadeFilter::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port % 2 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkUrbanLensFacadeFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkSmartPointer<vtkPolyData> city = urbanlens_pv::CityInput(this, inputVector);
  if (!city)
    return 0;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetPlanarityTolerance(this->PlanarityTolerance);
  extractor->SetAngleTolerance(this->AngleTolerance);
  extractor->SetFootprintTolerance(this->FootprintTolerance);
  extractor->SetMinimumWidth(this->MinimumWidth);
  extractor->SetMinimumArea(this->MinimumArea);
  extractor->SetInputData(city);
  extractor->Update();
  for (int port = 0; port < 4; ++port)
    outputVector->GetInformationObject(port)
      ->Get(vtkDataObject::DATA_OBJECT())
      ->ShallowCopy(extractor->GetOutputDataObject(port));
  return 1;
}

void vtkUrbanLensFacadeFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PlanarityTolerance: " << this->PlanarityTolerance << "\n";
  os << indent << "AngleTolerance: " << this->AngleTolerance << "\n";
  os << indent << "FootprintTolerance: " << this->FootprintTolerance << "\n";
  os << indent << "MinimumWidth: " << this->MinimumWidth << "\n";
  os << indent << "MinimumArea: " << this->MinimumArea << "\n";
}
