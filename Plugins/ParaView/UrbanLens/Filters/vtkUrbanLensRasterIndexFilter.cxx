// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensRasterIndexFilter.h"

#include "UrbanLensCityInput.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasterReader.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(vtkUrbanLensRasterIndexFilter);

vtkUrbanLensRasterIndexFilter::~vtkUrbanLensRasterIndexFilter()
{
  this->SetFileName(nullptr);
}

int vtkUrbanLensRasterIndexFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkUrbanLensRasterIndexFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no FileName (the raster index) set");
    return 0;
  }
  vtkSmartPointer<vtkPolyData> city = urbanlens_pv::CityInput(this, inputVector);
  if (!city)
    return 0;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputData(city);
  vtkNew<vtkFacadeRasterReader> reader;
  reader->SetFileName(this->FileName);
  reader->SetFacadesConnection(extractor->GetOutputPort(1));
  // Its errors (one line naming the index and what is wrong) are its own.
  if (!reader->UpdatePiece(0, 1, 0))
    return 0;
  vtkPartitionedDataSetCollection::GetData(outputVector)->ShallowCopy(reader->GetOutput());
  return 1;
}

void vtkUrbanLensRasterIndexFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
