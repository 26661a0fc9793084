// SPDX-License-Identifier: BSD-3-Clause
#include "vtkFacadeRasterReader.h"

#include "vtkCellData.h"
#include "vtkFacadeRasters.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkTable.h"

#include <algorithm>

vtkStandardNewMacro(vtkFacadeRasterReader);

vtkFacadeRasterReader::vtkFacadeRasterReader()
  : Rasters(vtkFacadeRasters::New())
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
}

vtkFacadeRasterReader::~vtkFacadeRasterReader()
{
  this->SetFileName(nullptr);
  this->Rasters->Delete();
}

void vtkFacadeRasterReader::SetFacadesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(0, output);
}

void vtkFacadeRasterReader::SetFacadesData(vtkTable* facades)
{
  this->SetInputDataObject(0, facades);
}

int vtkFacadeRasterReader::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  return 1;
}

int vtkFacadeRasterReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPartitionedDataSetCollection");
  return 1;
}

int vtkFacadeRasterReader::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* facades = vtkTable::GetData(inputVector[0]);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outputVector);
  output->Initialize();
  this->Rasters->Clear();
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro(<< "no raster index to read (FileName is not set)");
    return 0;
  }
  const std::string file = this->FileName;
  if (!facades)
  {
    vtkErrorMacro(<< file << ": a raster index needs the façade table (input port 0)");
    return 0;
  }
  if (!this->Rasters->Load(file, facades))
  {
    // Load may stop after some entries were read: a failed update keeps none.
    this->Rasters->Clear();
    vtkErrorMacro(<< this->Rasters->GetErrorMessage());
    return 0;
  }
  for (vtkIdType r = 0; r < facades->GetNumberOfRows(); ++r)
  {
    const vtkFacadeRasters::Raster* raster = this->Rasters->GetRasterOfFacade(r);
    if (!raster)
      continue;
    vtkImageData* image =
      vtkFacadeRasters::AddFacadeImage(output, facades, r, raster->Width, raster->Height);
    if (!image)
    {
      output->Initialize();
      this->Rasters->Clear();
      vtkErrorMacro(<< file << ": the façade table lacks columns of vtkFacadeExtractor");
      return 0;
    }
    vtkNew<vtkFloatArray> values;
    values->SetName("Value");
    values->SetNumberOfValues(static_cast<vtkIdType>(raster->Values.size()));
    std::copy(raster->Values.begin(), raster->Values.end(), values->GetPointer(0));
    image->GetCellData()->SetScalars(values);
  }
  return 1;
}

// The limits live in the rasters (one copy); a change that sticks
// modifies the reader, so that the pipeline reads again.
#define URBANLENS_FORWARD_LIMIT(Name)                                                              \
  void vtkFacadeRasterReader::Set##Name(long long value)                                           \
  {                                                                                                \
    const long long before = this->Rasters->Get##Name();                                           \
    this->Rasters->Set##Name(value);                                                               \
    if (this->Rasters->Get##Name() != before)                                                      \
      this->Modified();                                                                            \
  }                                                                                                \
  long long vtkFacadeRasterReader::Get##Name() const                                               \
  {                                                                                                \
    return this->Rasters->Get##Name();                                                             \
  }
URBANLENS_FORWARD_LIMIT(MaximumPixels)
URBANLENS_FORWARD_LIMIT(MaximumTexturePixels)
URBANLENS_FORWARD_LIMIT(MaximumIndexBytes)
#undef URBANLENS_FORWARD_LIMIT

void vtkFacadeRasterReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "MaximumPixels: " << this->GetMaximumPixels() << "\n";
  os << indent << "MaximumTexturePixels: " << this->GetMaximumTexturePixels() << "\n";
  os << indent << "MaximumIndexBytes: " << this->GetMaximumIndexBytes() << "\n";
  os << indent << "Rasters:\n";
  this->Rasters->PrintSelf(os, indent.GetNextIndent());
}
