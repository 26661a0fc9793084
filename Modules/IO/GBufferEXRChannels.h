// SPDX-License-Identifier: BSD-3-Clause
// The OpenEXR side of a panorama's G-buffers, shared by the scanline writer
// (vtkGBufferEXRWriter, the whole image) and the tiled one
// (vtkPanoramaTileWriter, piece by piece): which arrays each layer needs,
// its channels and their types, the slices over a VTK image, and the
// georeference attributes.
#ifndef GBufferEXRChannels_h
#define GBufferEXRChannels_h

#include "vtkUrbanLensHugePages.h"

#include <Imath/half.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>

#include <string>
#include <vector>

class vtkFieldData;
class vtkFloatArray;
class vtkImageData;
class vtkIntArray;
class vtkUnsignedCharArray;

namespace urbanlens
{
/** The EXR's converted colour: 8 bytes a pixel, advised as huge pages. */
using HalfBuffer = std::vector<half, HugePageAllocator<half>>;

struct GBufferArrays
{
  vtkUnsignedCharArray* Color = nullptr;
  vtkFloatArray* Position = nullptr;
  vtkFloatArray* Normal = nullptr;
  vtkFloatArray* Depth = nullptr;
  vtkIntArray* Camera = nullptr;
};

/**
 * The point arrays of `image` for `layers` (vtkGBufferEXRWriter::Layer
 * bits), of the panorama's types and sizes; false with a message naming
 * `fileName` and the missing array otherwise.
 */
bool FindGBufferArrays(vtkImageData* image, int layers, const std::string& fileName,
  GBufferArrays& arrays, std::string& error);

/** The channels of `layers` in `header`: colour as HALF, positions, normals and depth FLOAT, the
 * camera id UINT. */
void DeclareGBufferChannels(int layers, Imf::Header& header);

/**
 * Slices over the image of `arrays` (width x height pixels, VTK's rows
 * bottom up) placed with its top-left pixel at (x0, y0) of the EXR's data
 * window (rows top down). The float and id slices read the arrays' memory
 * as it is; the colour is converted into `rgba` (kept alive by the caller).
 */
void InsertGBufferSlices(const GBufferArrays& arrays, int width, int height, int x0, int y0,
  HalfBuffer& rgba, Imf::FrameBuffer& frameBuffer);

/** `urbanlens.origin`, `.srsName`, `.crs`, `.epsg`, `.pixelSize` from a panorama's field data. */
void InsertGeoreference(vtkFieldData* fieldData, Imf::Header& header);

/** Grows OpenEXR's one pool to `threads` (0: one per core); returns the count to use. */
int ReadyEXRThreads(int threads);
}

#endif
