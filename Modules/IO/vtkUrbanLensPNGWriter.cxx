// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensPNGWriter.h"

#include "UrbanLensPNGStream.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <vector>

vtkStandardNewMacro(vtkUrbanLensPNGWriter);

vtkUrbanLensPNGWriter::vtkUrbanLensPNGWriter() = default;

vtkUrbanLensPNGWriter::~vtkUrbanLensPNGWriter()
{
  this->SetFileName(nullptr);
}

vtkUnsignedCharArray* vtkUrbanLensPNGWriter::GetResult()
{
  return this->Result;
}

int vtkUrbanLensPNGWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkUrbanLensPNGWriter::WriteData()
{
  this->LastError.clear();
  this->Result = nullptr;
  const std::string name = this->WriteToMemory ? std::string("PNG in memory")
                                               : std::string(this->FileName ? this->FileName : "");
  auto fail = [this, &name](const std::string& why) {
    this->LastError = name + ": " + why;
    this->SetErrorCode(vtkErrorCode::UserError);
    vtkErrorMacro(<< this->LastError);
  };
  if (name.empty())
  {
    fail("no FileName set");
    return;
  }
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = { 0, 0, 0 };
  if (image)
    image->GetDimensions(dims);
  auto* bytes = vtkUnsignedCharArray::SafeDownCast(scalars);
  if (!bytes || dims[2] != 1 || bytes->GetNumberOfComponents() < 1 ||
    bytes->GetNumberOfComponents() > 4 ||
    bytes->GetNumberOfTuples() != static_cast<vtkIdType>(dims[0]) * dims[1])
  {
    fail("the input is not one slice of unsigned char scalars with 1 to 4 components");
    return;
  }
  static const int filters[] = { PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG,
    PNG_FILTER_PAETH, PNG_ALL_FILTERS };
  urbanlens::PNGSettings settings;
  settings.CompressionLevel = this->CompressionLevel;
  settings.Filter = filters[this->Filter];
  settings.RunLength = this->RunLength;
  const int W = dims[0], H = dims[1], C = bytes->GetNumberOfComponents();
  const std::ptrdiff_t rowBytes = static_cast<std::ptrdiff_t>(W) * C;
  std::vector<unsigned char> memory;
  std::string error;
  urbanlens::PNGStream png;
  const bool opened = this->WriteToMemory ? png.Open(memory, W, H, C, settings, error)
                                          : png.Open(name, W, H, C, settings, error);
  // VTK's last row is the picture's top: the rows go out from it downwards.
  const unsigned char* top = bytes->GetPointer(0) + (H - 1) * rowBytes;
  if (!opened || !png.Rows(top, H, -rowBytes, error) || !png.Close(error))
  {
    fail(error);
    return;
  }
  if (this->WriteToMemory)
  {
    this->Result = vtkSmartPointer<vtkUnsignedCharArray>::New();
    this->Result->SetNumberOfValues(static_cast<vtkIdType>(memory.size()));
    std::copy(memory.begin(), memory.end(), this->Result->GetPointer(0));
  }
}

void vtkUrbanLensPNGWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WriteToMemory: " << this->WriteToMemory << "\n";
  os << indent << "CompressionLevel: " << this->CompressionLevel << "\n";
  os << indent << "Filter: " << this->Filter << "\n";
  os << indent << "RunLength: " << this->RunLength << "\n";
  os << indent << "LastError: " << this->LastError << "\n";
}
