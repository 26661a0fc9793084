// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaTileWriter
 * @brief   Writes a panorama of any size piece by piece: a PNG and a tiled multi-layer OpenEXR.
 *
 * For panoramas beyond what one GL render target holds (the gigapixel
 * images of Pasewaldt et al. 2013, sec. 7: "tile-based synthesis"). The
 * input is an image algorithm that renders the update extent it is asked
 * for, e.g. vtkMCOPPanorama: Write() asks it for one tile after another
 * (vtkAlgorithm::UpdateExtent), a band of tiles from the top row down,
 * and streams them out:
 * - FileName: an 8-bit RGBA PNG, written row by row through libpng as each
 *   band is complete;
 * - EXRFileName: a tiled OpenEXR (ONE_LEVEL, tiles of TileSize) with the
 *   layers and channel types of vtkGBufferEXRWriter, each tile written as
 *   it arrives.
 * At least one of the two must be set. Memory stays bounded by the tile:
 * one tile of G-buffers, the PNG's band (the panorama's width x the tile's
 * height, RGBA) and the renderer's tile targets, whatever the panorama's
 * size. Both files are written to temporary names beside the targets and
 * renamed only when both are complete, so a failure leaves neither.
 *
 * Rows run top down in both files (EXR data window and PNG), VTK's
 * bottom-up rows flipped; pixel (0, 0) of the files is VTK's (0, H - 1).
 */
#ifndef vtkPanoramaTileWriter_h
#define vtkPanoramaTileWriter_h

#include "UrbanLensIOModule.h"
#include "vtkGBufferEXRWriter.h" // Layer and Compressions values
#include "vtkWriter.h"

#include <string>

class URBANLENSIO_EXPORT vtkPanoramaTileWriter : public vtkWriter
{
public:
  static vtkPanoramaTileWriter* New();
  vtkTypeMacro(vtkPanoramaTileWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The PNG written (none when not set). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** The tiled OpenEXR written (none when not set). */
  vtkSetStringMacro(EXRFileName);
  vtkGetStringMacro(EXRFileName);
  ///@}

  enum
  {
    /** The least GL_MAX_TEXTURE_SIZE OpenGL 4.5 allows: what one render target surely holds. */
    TargetSizeLimit = 16384,
    MinimumTileSize = 16
  };

  ///@{
  /**
   * Width and height of a tile in pixels (default 4096 x 256; each
   * MinimumTileSize to TargetSizeLimit): the piece asked of the input at a
   * time, and the OpenEXR's tile size.
   */
  vtkSetVector2Macro(TileSize, int);
  vtkGetVector2Macro(TileSize, int);
  ///@}

  ///@{
  /** OpenEXR layers, as vtkGBufferEXRWriter::Layer bits (default all). */
  vtkSetClampMacro(Layers, int, 1, vtkGBufferEXRWriter::AllLayers);
  vtkGetMacro(Layers, int);
  ///@}

  ///@{
  /** OpenEXR compression, as vtkGBufferEXRWriter::Compressions (default PIZ). */
  vtkSetClampMacro(Compression, int, vtkGBufferEXRWriter::NoCompression, vtkGBufferEXRWriter::PIZ);
  vtkGetMacro(Compression, int);
  ///@}

  ///@{
  /** zlib level of the PNG (0-9, default 1; row filter and strategy as vtkUrbanLensPNGWriter). */
  vtkSetClampMacro(PNGCompressionLevel, int, 0, 9);
  vtkGetMacro(PNGCompressionLevel, int);
  ///@}

  ///@{
  /** Threads of OpenEXR's pool; 0 = one per core (default). */
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  /** Streams the whole extent of the input out, tile by tile; 1 on success. */
  int Write() override;

  /** The message of the last failure, empty after success. */
  const char* GetLastError() const { return this->LastError.c_str(); }
  /** Tiles asked of the input by the last Write(). */
  int GetLastTileCount() const { return this->LastTileCount; }

protected:
  vtkPanoramaTileWriter() = default;
  ~vtkPanoramaTileWriter() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  /** Write() does the work; the pipeline's one-piece path is not used. */
  void WriteData() override;

private:
  vtkPanoramaTileWriter(const vtkPanoramaTileWriter&) = delete;
  void operator=(const vtkPanoramaTileWriter&) = delete;

  char* FileName = nullptr;
  char* EXRFileName = nullptr;
  int TileSize[2] = { 4096, 256 };
  int Layers = vtkGBufferEXRWriter::AllLayers;
  int Compression = vtkGBufferEXRWriter::PIZ;
  int PNGCompressionLevel = 1;
  int NumberOfThreads = 0;
  int LastTileCount = 0;
  std::string LastError;
};

#endif
