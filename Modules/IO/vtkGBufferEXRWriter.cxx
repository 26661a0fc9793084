#include "vtkGBufferEXRWriter.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTypeTraits.h"
#include "vtkUnsignedCharArray.h"

#include <Imath/half.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <thread>
#include <type_traits>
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
  vtkPointData* pd = image->GetPointData();
  const int W = dims[0], H = dims[1];
  const std::size_t n = static_cast<std::size_t>(W) * H;
  // The arrays of the layers asked for, of the panorama's types.
  auto array = [&](auto* prototype, const char* name, int components) {
    using T = std::remove_pointer_t<decltype(prototype)>;
    T* a = T::SafeDownCast(pd->GetAbstractArray(name));
    if (!a || a->GetNumberOfTuples() != static_cast<vtkIdType>(n) || a->GetNumberOfComponents() != components)
    {
      fail(std::string(this->FileName) + ": the image lacks the " + std::to_string(components) + "-component " +
        vtkImageScalarTypeNameMacro(vtkTypeTraits<typename T::ValueType>::VTK_TYPE_ID) + " point array '" + name +
        "' of a panorama (connect vtkMCOPPanorama)");
      return static_cast<T*>(nullptr);
    }
    return a;
  };
  const int layers = this->Layers;
  vtkUnsignedCharArray* color = nullptr;
  vtkFloatArray *position = nullptr, *normal = nullptr, *depth = nullptr;
  vtkIntArray* camera = nullptr;
  if (((layers & ColorLayer) && !(color = array(static_cast<vtkUnsignedCharArray*>(nullptr), "Color", 4))) ||
    ((layers & PositionLayer) &&
      !(position = array(static_cast<vtkFloatArray*>(nullptr), "WorldPosition", 3))) ||
    ((layers & NormalLayer) && !(normal = array(static_cast<vtkFloatArray*>(nullptr), "Normal", 3))) ||
    ((layers & DepthLayer) && !(depth = array(static_cast<vtkFloatArray*>(nullptr), "Depth", 1))) ||
    ((layers & CameraIdLayer) && !(camera = array(static_cast<vtkIntArray*>(nullptr), "CameraId", 1))))
    return;

  // Colour: 8 bits to half by table, top down; half's 11-bit mantissa keeps
  // every k / 255 within an eighth of a level, so round(255 h) gives k back.
  std::vector<half> rgba;
  if (color)
  {
    half table[256];
    for (int v = 0; v < 256; ++v)
      table[v] = half(v / 255.0f);
    rgba.resize(4 * n);
    const unsigned char* src = color->GetPointer(0);
    for (int y = 0; y < H; ++y)
    {
      const unsigned char* row = src + 4 * static_cast<std::size_t>(H - 1 - y) * W;
      half* out = rgba.data() + 4 * static_cast<std::size_t>(y) * W;
      for (std::size_t i = 0; i < 4 * static_cast<std::size_t>(W); ++i)
        out[i] = table[row[i]];
    }
  }

  Imf::Header header(W, H);
  header.compression() = static_cast<Imf::Compression>(this->Compression);
  Imf::FrameBuffer fb;
  // A slice over VTK's bottom-up rows read top down: the base is the top
  // row and the row stride negative (OpenEXR adds y * yStride in size_t
  // arithmetic, so the two's complement wraps back into the array).
  auto insert = [&](const char* name, Imf::PixelType type, const void* data, std::size_t pixelBytes,
                  int component, std::size_t componentBytes) {
    const std::size_t rowBytes = pixelBytes * W;
    const char* top = static_cast<const char*>(data) + rowBytes * (H - 1) + componentBytes * component;
    header.channels().insert(name, Imf::Channel(type));
    fb.insert(name, Imf::Slice(type, const_cast<char*>(top), pixelBytes, static_cast<std::size_t>(-static_cast<std::ptrdiff_t>(rowBytes))));
  };
  if (color)
  {
    const char* names[] = { "R", "G", "B", "A" };
    for (int k = 0; k < 4; ++k)
    {
      header.channels().insert(names[k], Imf::Channel(Imf::HALF));
      fb.insert(names[k], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(rgba.data() + k), 4 * sizeof(half),
                            4 * sizeof(half) * W));
    }
  }
  if (position)
    for (int k = 0; k < 3; ++k)
      insert(k == 0 ? "P.x" : k == 1 ? "P.y" : "P.z", Imf::FLOAT, position->GetPointer(0), 3 * sizeof(float), k,
        sizeof(float));
  if (normal)
    for (int k = 0; k < 3; ++k)
      insert(k == 0 ? "N.x" : k == 1 ? "N.y" : "N.z", Imf::FLOAT, normal->GetPointer(0), 3 * sizeof(float), k,
        sizeof(float));
  if (depth)
    insert("Z", Imf::FLOAT, depth->GetPointer(0), sizeof(float), 0, sizeof(float));
  if (camera)
    insert("CameraId", Imf::UINT, camera->GetPointer(0), sizeof(int), 0, sizeof(int));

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
    const int threads = this->NumberOfThreads > 0
      ? this->NumberOfThreads
      : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    // OpenEXR's pool is one per process: grown, never shrunk, so that
    // concurrent writers keep theirs.
    if (Imf::globalThreadCount() < threads)
      Imf::setGlobalThreadCount(threads);
    Imf::OutputFile file(temporary.c_str(), header, threads);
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
  os << indent << "Layers:";
  for (int i = 0; i < 5; ++i)
    if (this->Layers & (1 << i))
      os << " " << LayerNames[i];
  os << "\n";
  os << indent << "Compression: " << GetCompressionName(this->Compression) << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << (this->NumberOfThreads ? "" : " (one per core)")
     << "\n";
}
