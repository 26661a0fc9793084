// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaTileWriter.h"

#include "GBufferEXRChannels.h"
#include "UrbanLensPNGStream.h"

#include "vtkAlgorithmOutput.h"
#include "vtkExecutive.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensFileSet.h"

#include <OpenEXR/ImfTileDescription.h>
#include <OpenEXR/ImfTiledOutputFile.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <unistd.h>
#include <vector>

vtkStandardNewMacro(vtkPanoramaTileWriter);

vtkPanoramaTileWriter::~vtkPanoramaTileWriter()
{
  this->SetFileName(nullptr);
  this->SetEXRFileName(nullptr);
}

int vtkPanoramaTileWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

void vtkPanoramaTileWriter::WriteData()
{
  this->Write();
}

int vtkPanoramaTileWriter::Write()
{
  this->LastError.clear();
  this->LastTileCount = 0;
  const std::string png = this->FileName ? this->FileName : "";
  const std::string exr = this->EXRFileName ? this->EXRFileName : "";
  const std::string name = png.empty() ? exr : png;
  // One set: both in place, or neither. The EXR is moved first, as before.
  vtkNew<vtkUrbanLensFileSet> files;
  auto fail = [&](const std::string& message) {
    files->Discard();
    this->LastError = message;
    vtkErrorMacro(<< message);
    return 0;
  };
  if (png.empty() && exr.empty())
    return fail("neither FileName (PNG) nor EXRFileName (OpenEXR) is set");
  // A target taken by a folder is refused before any tile is asked for.
  const std::string exrTemporary = exr.empty() ? std::string() : files->Stage(exr);
  const std::string pngTemporary = png.empty() ? std::string() : files->Stage(png);
  if (files->GetNumberOfStaged() != !exr.empty() + !png.empty())
    return fail(files->GetErrorMessage());
  vtkAlgorithmOutput* connection =
    this->GetNumberOfInputConnections(0) ? this->GetInputConnection(0, 0) : nullptr;
  vtkAlgorithm* source = connection ? connection->GetProducer() : nullptr;
  if (!source)
    return fail(name + ": no input connection (connect vtkMCOPPanorama's output port)");
  const int port = connection->GetIndex();
  source->UpdateInformation();
  vtkInformation* sourceInfo = source->GetOutputInformation(port);
  int whole[6];
  if (!sourceInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    return fail(name + ": the input announces no whole extent");
  sourceInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  const int W = whole[1] - whole[0] + 1, H = whole[3] - whole[2] + 1;
  if (W < 1 || H < 1 || whole[5] != whole[4])
    return fail(name + ": the input's whole extent is not a 2-D image");
  const int tw = std::min(std::max(this->TileSize[0], int(MinimumTileSize)), int(TargetSizeLimit));
  const int th = std::min(std::max(this->TileSize[1], int(MinimumTileSize)), int(TargetSizeLimit));
  const int columns = (W + tw - 1) / tw, bands = (H + th - 1) / th;
  const int layers = this->Layers;

  urbanlens::PNGStream pngStream;
  std::unique_ptr<Imf::TiledOutputFile> exrFile;
  std::vector<unsigned char> band; // the PNG's rows of one band, top down
  if (!png.empty())
  {
    std::string error;
    urbanlens::PNGSettings settings; // those of vtkUrbanLensPNGWriter, the level set here
    settings.CompressionLevel = this->PNGCompressionLevel;
    if (!pngStream.Open(pngTemporary, W, H, 4, settings, error))
      return fail(png + ": " + error);
    band.resize(static_cast<std::size_t>(W) * 4 * th);
  }
  const int threads = urbanlens::ReadyEXRThreads(this->NumberOfThreads);
  urbanlens::HalfBuffer rgba;
  vtkNew<vtkImageData> cropped;
  for (int b = 0; b < bands; ++b)
  {
    // EXR/PNG rows [top, top + rows) of the band; VTK's rows run the other way.
    const int top = b * th, rows = std::min(th, H - top);
    const int yHigh = whole[3] - top, yLow = yHigh - rows + 1;
    for (int c = 0; c < columns; ++c)
    {
      const int x0 = whole[0] + c * tw, x1 = std::min(whole[1], x0 + tw - 1);
      const int piece[6] = { x0, x1, yLow, yHigh, whole[4], whole[4] };
      if (!source->UpdateExtent(piece))
        return fail(name + ": the input failed to produce tile " +
          std::to_string(this->LastTileCount + 1) + " (see the errors above)");
      ++this->LastTileCount;
      vtkImageData* image = vtkImageData::SafeDownCast(source->GetOutputDataObject(port));
      int have[6];
      if (image)
        image->GetExtent(have);
      if (!image || have[0] > x0 || have[1] < x1 || have[2] > yLow || have[3] < yHigh)
        return fail(name + ": the input did not produce the tile asked for");
      if (!std::equal(have, have + 4, piece))
      {
        // More than asked for (e.g. the whole image was up to date): cut the tile out.
        cropped->ShallowCopy(image);
        cropped->Crop(piece);
        image = cropped;
      }
      urbanlens::GBufferArrays arrays;
      std::string error;
      if (!urbanlens::FindGBufferArrays(image,
            (exr.empty() ? 0 : layers) | (png.empty() ? 0 : int(vtkGBufferEXRWriter::ColorLayer)),
            name, arrays, error))
        return fail(error);
      const int pw = x1 - x0 + 1;
      if (!png.empty())
      {
        const unsigned char* src = arrays.Color->GetPointer(0);
        for (int r = 0; r < rows; ++r)
          std::memcpy(band.data() + (static_cast<std::size_t>(r) * W + (x0 - whole[0])) * 4,
            src + static_cast<std::size_t>(rows - 1 - r) * pw * 4,
            static_cast<std::size_t>(pw) * 4);
      }
      if (exr.empty())
        continue;
      try
      {
        if (!exrFile)
        {
          // The header needs the georeference, which comes with the first tile.
          Imf::Header header(W, H);
          header.compression() = static_cast<Imf::Compression>(this->Compression);
          header.setTileDescription(Imf::TileDescription(tw, th, Imf::ONE_LEVEL));
          urbanlens::DeclareGBufferChannels(layers, header);
          urbanlens::InsertGeoreference(image->GetFieldData(), header);
          exrFile.reset(new Imf::TiledOutputFile(exrTemporary.c_str(), header, threads));
        }
        Imf::FrameBuffer frameBuffer;
        if (!(layers & vtkGBufferEXRWriter::ColorLayer))
          arrays.Color = nullptr;
        urbanlens::InsertGBufferSlices(arrays, pw, rows, x0 - whole[0], top, rgba, frameBuffer);
        exrFile->setFrameBuffer(frameBuffer);
        exrFile->writeTile(c, b);
      }
      catch (const std::exception& e)
      {
        exrFile.reset();
        return fail(exr + ": cannot write OpenEXR: " + e.what());
      }
    }
    if (!png.empty())
    {
      std::string error;
      if (!pngStream.Rows(band.data(), rows, static_cast<std::size_t>(W) * 4, error))
        return fail(png + ": " + error);
    }
    this->UpdateProgress(static_cast<double>(b + 1) / bands);
  }
  try
  {
    exrFile.reset(); // writes the tile offsets and closes the file
  }
  catch (const std::exception& e)
  {
    return fail(exr + ": cannot finish OpenEXR: " + e.what());
  }
  if (!png.empty())
  {
    std::string error;
    if (!pngStream.Close(error))
      return fail(png + ": " + error);
  }
  if (!files->Commit())
  {
    // The EXR moved but the PNG did not: the new EXR goes too, so neither is new.
    if (files->GetNumberOfMoved() > 0)
      std::remove(exr.c_str());
    return fail(files->GetErrorMessage());
  }
  return 1;
}

void vtkPanoramaTileWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "EXRFileName: " << (this->EXRFileName ? this->EXRFileName : "(none)") << "\n";
  os << indent << "TileSize: " << this->TileSize[0] << " x " << this->TileSize[1] << "\n";
  os << indent << "Layers: " << this->Layers << "\n";
  os << indent << "Compression: " << vtkGBufferEXRWriter::GetCompressionName(this->Compression)
     << "\n";
  os << indent << "PNGCompressionLevel: " << this->PNGCompressionLevel << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads
     << (this->NumberOfThreads ? "" : " (one per core)") << "\n";
  os << indent << "LastTileCount: " << this->LastTileCount << "\n";
}
