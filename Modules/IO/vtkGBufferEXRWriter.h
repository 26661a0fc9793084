// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkGBufferEXRWriter
 * @brief   Writes a panorama image with its G-buffers as one multi-channel OpenEXR file.
 *
 * Input: the vtkImageData of vtkMCOPPanorama. Layers (SetLayers, all by
 * default) and their channels, each in the type its values need:
 * - Color: `R`, `G`, `B`, `A` (Color / 255) as HALF (every 8-bit value
 *   comes back as round(255 h)),
 * - Position: `P.x`, `P.y`, `P.z` (WorldPosition, the local frame), FLOAT,
 * - Normal: `N.x`, `N.y`, `N.z`, FLOAT,
 * - Depth: `Z` (m along the view), FLOAT,
 * - CameraId: `CameraId` as UINT; background (-1 in VTK) is 4294967295,
 *   the same 32 bits, so a reader that takes it as int32 gets -1.
 * The float and id channels are written straight from the arrays' memory
 * (strided slices, rows flipped by a negative row stride: EXR scanlines run
 * top down, VTK's rows bottom up); only the colour is converted, by table.
 * OpenEXR's own thread pool compresses the blocks (NumberOfThreads).
 * Header attributes let other tools go back to the CRS: `urbanlens.origin`
 * (V3d, CRS units), `urbanlens.srsName`, `urbanlens.crs` (description),
 * `urbanlens.epsg`, `urbanlens.pixelSize` (m).
 *
 * The file is written to a temporary name beside the target and renamed
 * when complete, so a failure never leaves a half-written file.
 */
#ifndef vtkGBufferEXRWriter_h
#define vtkGBufferEXRWriter_h

#include "UrbanLensIOModule.h"
#include "vtkWriter.h"

#include <string>

class vtkImageData;

class URBANLENSIO_EXPORT vtkGBufferEXRWriter : public vtkWriter
{
public:
  static vtkGBufferEXRWriter* New();
  vtkTypeMacro(vtkGBufferEXRWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Output file name. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  enum Layer
  {
    ColorLayer = 1,
    PositionLayer = 2,
    NormalLayer = 4,
    DepthLayer = 8,
    CameraIdLayer = 16,
    AllLayers = 31
  };

  ///@{
  /** The layers written, an OR of Layer values (default AllLayers; at least one). */
  vtkSetClampMacro(Layers, int, 1, AllLayers);
  vtkGetMacro(Layers, int);
  /** "color,position,normal,depth,camera" (any subset, any order) or "all"; false for anything
   * else. */
  static bool LayersFromNames(const std::string& names, int& layers);
  ///@}

  enum Compressions
  {
    NoCompression = 0,
    RLE = 1,
    ZIPS = 2,
    ZIP = 3,
    PIZ = 4
  };

  ///@{
  /**
   * Lossless compression (OpenEXR's: none, rle, zips, zip, piz; default
   * piz: on a 4.9 MP panorama's G-buffers 1.5 times as fast as zip and a
   * quarter smaller, `urbanlens bench`'s compression table).
   */
  vtkSetClampMacro(Compression, int, NoCompression, PIZ);
  vtkGetMacro(Compression, int);
  static const char* GetCompressionName(int compression);
  /** A name of GetCompressionName to its value; false for anything else. */
  static bool CompressionFromName(const std::string& name, int& compression);
  ///@}

  ///@{
  /** Threads of OpenEXR's pool for the compression; 0 = one per core (default). */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** The message of the last failure, empty after success. */
  const char* GetLastError() const { return this->LastError.c_str(); }

protected:
  vtkGBufferEXRWriter() = default;
  ~vtkGBufferEXRWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;

private:
  vtkGBufferEXRWriter(const vtkGBufferEXRWriter&) = delete;
  void operator=(const vtkGBufferEXRWriter&) = delete;

  char* FileName = nullptr;
  int Layers = AllLayers;
  int Compression = PIZ;
  int NumberOfThreads = 0;
  std::string LastError;
};

#endif
