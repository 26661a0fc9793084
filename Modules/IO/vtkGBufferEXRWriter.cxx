// SPDX-License-Identifier: BSD-3-Clause
#include "vtkGBufferEXRWriter.h"

#include "GBufferEXRChannels.h"

#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkUrbanLensFileSet.h"

#include <Imath/half.h>

#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cstdio>
#include <vector>

vtkStandardNewMacro(vtkGBufferEXRWriter);

vtkGBufferEXRWriter::~vtkGBufferEXRWriter()
{
  this->SetFileName(nullptr);
}

int vtkGBufferEXRWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

namespace
{
const char* const LayerNames[] = { "color", "position", "normal", "depth", "camera" };
const char* const CompressionNames[] = { "none", "rle", "zips", "zip", "piz" };
}

bool vtkGBufferEXRWriter::LayersFromNames(const std::string& names, int& layers)
{
  if (names == "all")
  {
    layers = AllLayers;
    return true;
  }
  int result = 0;
  std::size_t begin = 0;
  while (begin <= names.size())
  {
    const std::size_t comma = std::min(names.find(',', begin), names.size());
    const std::string name = names.substr(begin, comma - begin);
    int bit = 0;
    for (int i = 0; i < 5; ++i)
      if (name == LayerNames[i])
        bit = 1 << i;
    if (!bit)
      return false;
    result |= bit;
    begin = comma + 1;
  }
  layers = result;
  return true;
}

const char* vtkGBufferEXRWriter::GetCompressionName(int compression)
{
  return compression >= NoCompression && compression <= PIZ ? CompressionNames[compression] : "?";
}

bool vtkGBufferEXRWriter::CompressionFromName(const std::string& name, int& compression)
{
  for (int c = NoCompression; c <= PIZ; ++c)
    if (name == CompressionNames[c])
    {
      compression = c;
      return true;
    }
  return false;
}

void vtkGBufferEXRWriter::WriteData()
{
  this->LastError.clear();
  vtkImageData* image = vtkImageData::SafeDownCast(this->GetInput());
  auto fail = [this](const std::string& message) {
    this->LastError = message;
    vtkErrorMacro(<< message);
  };
  if (!this->FileName || !*this->FileName)
  {
    fail("no FileName set");
    return;
  }
  int dims[3];
  image->GetDimensions(dims);
  const int W = dims[0], H = dims[1];
  urbanlens::GBufferArrays arrays;
  std::string error;
  if (!urbanlens::FindGBufferArrays(image, this->Layers, this->FileName, arrays, error))
  {
    fail(error);
    return;
  }
  Imf::Header header(W, H);
  header.compression() = static_cast<Imf::Compression>(this->Compression);
  urbanlens::DeclareGBufferChannels(this->Layers, header);
  urbanlens::InsertGeoreference(image->GetFieldData(), header);
  Imf::FrameBuffer fb;
  urbanlens::HalfBuffer rgba;
  urbanlens::InsertGBufferSlices(arrays, W, H, 0, 0, rgba, fb);

  const std::string target = this->FileName;
  auto write = [&](const std::string& temporary, std::string& message) {
    message = target + ": cannot write OpenEXR: "; // what OpenEXR throws follows
    const int threads = urbanlens::ReadyEXRThreads(this->NumberOfThreads);
    Imf::OutputFile file(temporary.c_str(), header, threads);
    file.setFrameBuffer(fb);
    file.writePixels(H);
    return true;
  };
  if (!vtkUrbanLensFileSet::WriteFile(target, std::string(), write, error))
    fail(error);
}

void vtkGBufferEXRWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "Layers:";
  for (int i = 0; i < 5; ++i)
    if (this->Layers & (1 << i))
      os << " " << LayerNames[i];
  os << "\n";
  os << indent << "Compression: " << GetCompressionName(this->Compression) << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads ? "" : " (one per core)") << "\n";
}
