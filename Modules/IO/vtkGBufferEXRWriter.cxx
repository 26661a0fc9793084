#include "vtkGBufferEXRWriter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <cstdio>
#include <vector>
#include <unistd.h>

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
  vtkPointData* pd = image->GetPointData();
  struct Source
  {
    const char* Array;
    int Component;
    const char* Channel;
    float Scale;
  };
  const Source sources[] = { { "Color", 0, "R", 1 / 255.f }, { "Color", 1, "G", 1 / 255.f },
    { "Color", 2, "B", 1 / 255.f }, { "Color", 3, "A", 1 / 255.f }, { "WorldPosition", 0, "P.x", 1 },
    { "WorldPosition", 1, "P.y", 1 }, { "WorldPosition", 2, "P.z", 1 }, { "Normal", 0, "N.x", 1 },
    { "Normal", 1, "N.y", 1 }, { "Normal", 2, "N.z", 1 }, { "Depth", 0, "Z", 1 },
    { "CameraId", 0, "CameraId", 1 } };
  const int W = dims[0], H = dims[1];
  const std::size_t n = static_cast<std::size_t>(W) * H;
  std::vector<std::vector<float>> planes;
  std::vector<const char*> names;
  for (const Source& s : sources)
  {
    vtkDataArray* a = pd->GetArray(s.Array);
    if (!a || a->GetNumberOfTuples() != static_cast<vtkIdType>(n) || s.Component >= a->GetNumberOfComponents())
    {
      fail(std::string(this->FileName) + ": the image lacks the point array '" + s.Array +
        "' of a panorama (connect vtkMCOPPanorama)");
      return;
    }
    std::vector<float> plane(n);
    for (int y = 0; y < H; ++y)
    {
      // EXR scanlines go top down.
      const vtkIdType row = static_cast<vtkIdType>(H - 1 - y) * W;
      for (int x = 0; x < W; ++x)
        plane[static_cast<std::size_t>(y) * W + x] =
          static_cast<float>(a->GetComponent(row + x, s.Component)) * s.Scale;
    }
    planes.push_back(std::move(plane));
    names.push_back(s.Channel);
  }

  Imf::Header header(W, H);
  header.compression() = Imf::ZIP_COMPRESSION;
  for (const char* name : names)
    header.channels().insert(name, Imf::Channel(Imf::FLOAT));
  vtkFieldData* fd = image->GetFieldData();
  if (auto* origin = vtkDoubleArray::SafeDownCast(fd->GetArray("Origin")))
  {
    double o[3];
    origin->GetTuple(0, o);
    header.insert("urbanlens.origin", Imf::V3dAttribute(Imath::V3d(o[0], o[1], o[2])));
  }
  for (const char* key : { "SrsName", "CRSDescription" })
  {
    if (auto* s = vtkStringArray::SafeDownCast(fd->GetAbstractArray(key)))
      header.insert(std::string("urbanlens.") + (key[0] == 'S' ? "srsName" : "crs"),
        Imf::StringAttribute(s->GetValue(0)));
  }
  if (auto* epsg = vtkIntArray::SafeDownCast(fd->GetArray("EPSG")))
    header.insert("urbanlens.epsg", Imf::IntAttribute(epsg->GetValue(0)));
  if (auto* px = vtkDoubleArray::SafeDownCast(fd->GetArray("PixelSize")))
    header.insert("urbanlens.pixelSize", Imf::DoubleAttribute(px->GetValue(0)));

  const std::string target = this->FileName;
  const std::string temporary = target + ".part" + std::to_string(::getpid());
  try
  {
    Imf::FrameBuffer fb;
    for (std::size_t i = 0; i < planes.size(); ++i)
      fb.insert(names[i],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes[i].data()), sizeof(float), sizeof(float) * W));
    Imf::OutputFile file(temporary.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(H);
  }
  catch (const std::exception& e)
  {
    std::remove(temporary.c_str());
    fail(target + ": cannot write OpenEXR: " + e.what());
    return;
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0)
  {
    std::remove(temporary.c_str());
    fail(target + ": cannot move the finished file into place");
  }
}

void vtkGBufferEXRWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
