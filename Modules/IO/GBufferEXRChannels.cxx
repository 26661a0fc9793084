// SPDX-License-Identifier: BSD-3-Clause
#include "GBufferEXRChannels.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"
#include "vtkStringArray.h"
#include "vtkTypeTraits.h"
#include "vtkUnsignedCharArray.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfDoubleAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <OpenEXR/ImfVecAttribute.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <thread>
#include <type_traits>

namespace urbanlens
{
namespace
{
const char* const ColorNames[] = { "R", "G", "B", "A" };
const char* const PositionNames[] = { "P.x", "P.y", "P.z" };
const char* const NormalNames[] = { "N.x", "N.y", "N.z" };
}

bool FindGBufferArrays(vtkImageData* image, int layers, const std::string& fileName,
  GBufferArrays& arrays, std::string& error)
{
  int dims[3];
  image->GetDimensions(dims);
  const vtkIdType n = static_cast<vtkIdType>(dims[0]) * dims[1];
  vtkPointData* pd = image->GetPointData();
  auto find = [&](auto*& into, int layer, const char* name, int components) {
    using T = std::remove_pointer_t<std::remove_reference_t<decltype(into)>>;
    if (!(layers & layer))
      return true;
    into = T::SafeDownCast(pd->GetAbstractArray(name));
    if (!into || into->GetNumberOfTuples() != n || into->GetNumberOfComponents() != components)
    {
      into = nullptr;
      error = fileName + ": the image lacks the " + std::to_string(components) + "-component " +
        vtkImageScalarTypeNameMacro(vtkTypeTraits<typename T::ValueType>::VTK_TYPE_ID) +
        " point array '" + name + "' of a panorama (connect vtkMCOPPanorama)";
      return false;
    }
    return true;
  };
  arrays = GBufferArrays();
  return find(arrays.Color, vtkGBufferEXRWriter::ColorLayer, "Color", 4) &&
    find(arrays.Position, vtkGBufferEXRWriter::PositionLayer, "WorldPosition", 3) &&
    find(arrays.Normal, vtkGBufferEXRWriter::NormalLayer, "Normal", 3) &&
    find(arrays.Depth, vtkGBufferEXRWriter::DepthLayer, "Depth", 1) &&
    find(arrays.Camera, vtkGBufferEXRWriter::CameraIdLayer, "CameraId", 1);
}

void DeclareGBufferChannels(int layers, Imf::Header& header)
{
  Imf::ChannelList& channels = header.channels();
  if (layers & vtkGBufferEXRWriter::ColorLayer)
    for (const char* name : ColorNames)
      channels.insert(name, Imf::Channel(Imf::HALF));
  if (layers & vtkGBufferEXRWriter::PositionLayer)
    for (const char* name : PositionNames)
      channels.insert(name, Imf::Channel(Imf::FLOAT));
  if (layers & vtkGBufferEXRWriter::NormalLayer)
    for (const char* name : NormalNames)
      channels.insert(name, Imf::Channel(Imf::FLOAT));
  if (layers & vtkGBufferEXRWriter::DepthLayer)
    channels.insert("Z", Imf::Channel(Imf::FLOAT));
  if (layers & vtkGBufferEXRWriter::CameraIdLayer)
    channels.insert("CameraId", Imf::Channel(Imf::UINT));
}

void InsertGBufferSlices(
  const GBufferArrays& arrays, int W, int H, int x0, int y0, HalfBuffer& rgba, Imf::FrameBuffer& fb)
{
  // OpenEXR finds pixel (x, y) of the data window at base + x xStride +
  // y yStride, in size_t arithmetic: a base moved back by the piece's
  // place, and over VTK's bottom-up rows a negative row stride (the two's
  // complement wraps back into the array), read the arrays where they are.
  auto insert = [&](const char* name, Imf::PixelType type, const void* data, std::size_t pixelBytes,
                  std::size_t offset) {
    const std::ptrdiff_t rowBytes = static_cast<std::ptrdiff_t>(pixelBytes) * W;
    const std::uintptr_t top = reinterpret_cast<std::uintptr_t>(data) +
      static_cast<std::uintptr_t>(rowBytes) * (H - 1) + offset;
    const std::uintptr_t base = top -
      static_cast<std::uintptr_t>(pixelBytes) * static_cast<std::uintptr_t>(x0) +
      static_cast<std::uintptr_t>(rowBytes) * static_cast<std::uintptr_t>(y0);
    fb.insert(name,
      Imf::Slice(
        type, reinterpret_cast<char*>(base), pixelBytes, static_cast<std::size_t>(-rowBytes)));
  };
  if (arrays.Color)
  {
    // 8 bits to half by table; half's 11-bit mantissa keeps every k / 255
    // within an eighth of a level, so round(255 h) gives k back. Top down,
    // so its slices run forwards.
    half table[256];
    for (int v = 0; v < 256; ++v)
      table[v] = half(v / 255.0f);
    const std::size_t n = static_cast<std::size_t>(W) * H;
    rgba.resize(4 * n);
    const unsigned char* src = arrays.Color->GetPointer(0);
    for (int y = 0; y < H; ++y)
    {
      const unsigned char* row = src + 4 * static_cast<std::size_t>(H - 1 - y) * W;
      half* out = rgba.data() + 4 * static_cast<std::size_t>(y) * W;
      for (std::size_t i = 0; i < 4 * static_cast<std::size_t>(W); ++i)
        out[i] = table[row[i]];
    }
    const std::size_t pixel = 4 * sizeof(half), row = pixel * W;
    for (int k = 0; k < 4; ++k)
    {
      const std::uintptr_t base = reinterpret_cast<std::uintptr_t>(rgba.data() + k) -
        pixel * static_cast<std::uintptr_t>(x0) - row * static_cast<std::uintptr_t>(y0);
      fb.insert(ColorNames[k], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(base), pixel, row));
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    if (arrays.Position)
      insert(PositionNames[k], Imf::FLOAT, arrays.Position->GetPointer(0), 3 * sizeof(float),
        k * sizeof(float));
    if (arrays.Normal)
      insert(NormalNames[k], Imf::FLOAT, arrays.Normal->GetPointer(0), 3 * sizeof(float),
        k * sizeof(float));
  }
  if (arrays.Depth)
    insert("Z", Imf::FLOAT, arrays.Depth->GetPointer(0), sizeof(float), 0);
  if (arrays.Camera)
    insert("CameraId", Imf::UINT, arrays.Camera->GetPointer(0), sizeof(int), 0);
}

void InsertGeoreference(vtkFieldData* fd, Imf::Header& header)
{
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
}

int ReadyEXRThreads(int threads)
{
  const int count =
    threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // OpenEXR's pool is one per process: grown, never shrunk, so that
  // concurrent writers keep theirs.
  if (Imf::globalThreadCount() < count)
    Imf::setGlobalThreadCount(count);
  return count;
}
}
