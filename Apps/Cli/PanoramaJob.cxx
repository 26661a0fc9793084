// SPDX-License-Identifier: BSD-3-Clause
#include "PanoramaJob.h"

#include "Commands.h"
#include "OutputFiles.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkMCOPPanorama.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaTileWriter.h"
#include "vtkTable.h"
#include "vtkThematicColorMap.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
// A panorama beyond one render target: vtkPanoramaTileWriter asks the
// panorama for one tile after another and streams them into the PNG and a
// tiled OpenEXR (both or neither); each tile comes with its part of the
// façade marks. Returns the tiles written, 0 after an error.
int WriteTiled(vtkMCOPPanorama& panorama, LoadedCity& city, const std::string& picture,
  const std::string& exr, int exrLayers, int exrCompression, const int tileSize[2])
{
  vtkNew<vtkPanoramaTileWriter> writer;
  writer->SetInputConnection(panorama.GetOutputPort());
  writer->SetFileName(picture.c_str());
  if (!exr.empty())
    writer->SetEXRFileName(exr.c_str());
  writer->SetTileSize(tileSize[0], tileSize[1]);
  writer->SetLayers(exrLayers);
  writer->SetCompression(exrCompression);
  city.Messages.Watch(writer);
  if (!writer->Write())
  {
    PrintMessages(city.Messages);
    return 0;
  }
  return writer->GetLastTileCount();
}

double Ms(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}
}

void PrintWarnings(LoadedCity& city)
{
  for (const std::string& warning : city.Messages.Warnings)
    std::cerr << "urbanlens: warning: " << warning << "\n";
  city.Messages.Warnings.clear();
}

PanoramaJob::PanoramaJob(
  const PanoramaOptions& options, LoadedCity& city, vtkMCOPPanorama* panorama)
  : Options(options)
  , City(city)
  , Panorama(panorama)
  , Vti(!options.All && LowerExtension(options.Output) == ".vti")
  , TilesAsked(options.Tile[0] > 0)
{
  // Tiles: asked for, or needed beyond what one render target surely holds.
  this->TileSize[0] = this->TilesAsked ? options.Tile[0] : 4096;
  this->TileSize[1] = this->TilesAsked ? options.Tile[1] : 256;
  this->Triangulator->SetInputConnection(city.Reader->GetOutputPort());
  // Every building's rig comes from the session (made once, kept); these
  // are the settings it makes them with.
  vtkMCOPCameraRig* rig = city.Session->GetCameraRigSettings();
  rig->SetMaximumSize(options.MaxSize);
  rig->SetNearDistance(options.Near);
  rig->SetFarDistance(options.Far);
  rig->SetLayout(options.Layout);
  rig->SetTargetAspect(options.Aspect);
  rig->SetGeneralizeTolerance(options.Generalize);
  // Ticks, ring labels and façade numbers in the rows' gaps, drawn by the
  // panorama itself so that tiles carry their part of them too.
  this->Marks->SetFacadeNumbers(options.FacadeNumbers);
  panorama->SetLayoutMarks(this->Marks);
  panorama->SetInputConnection(0, this->Triangulator->GetOutputPort());
  city.Messages.Watch(this->Triangulator);
  city.Messages.Watch(panorama);
  city.Messages.Watch(panorama->GetPanoramaPass());
}

PanoramaJob::~PanoramaJob() = default;

bool PanoramaJob::LoadThematic()
{
  const PanoramaOptions& o = this->Options;
  vtkPanoramaPass* pass = this->Panorama->GetPanoramaPass();
  const double rangeMin = o.Range.empty() ? 0.0 : o.Range[0],
               rangeMax = o.Range.empty() ? 1.0 : o.Range[1];
  if (!o.PanoramaRaster.empty())
  {
    std::string error;
    if (!vtkFacadeRasters::ReadRaster(o.PanoramaRaster, "", this->PanoramaValues, error))
    {
      std::cerr << "urbanlens: error: " << error << "\n";
      return false;
    }
  }
  if (!o.Thematic.empty() || !o.ThematicArray.empty() || !o.PanoramaRaster.empty())
  {
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(o.Colormap, table);
    pass->SetColorTable(table);
    pass->SetThematicRange(rangeMin, rangeMax);
    if (!o.ThematicArray.empty())
      pass->SetThematicArray(o.ThematicArray);
  }
  if (!o.Thematic.empty())
  {
    if (!this->Rasters->Load(o.Thematic, this->City.Extractor->GetFacadeTable()))
    {
      std::cerr << "urbanlens: error: " << this->Rasters->GetErrorMessage() << "\n";
      return false;
    }
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(o.Colormap, table);
    pass->SetColorTable(table);
    pass->SetThematicRange(rangeMin, rangeMax);
  }
  return true;
}

PanoramaJob::Result PanoramaJob::Run(vtkIdType b, const std::string& picture,
  const std::string& exr, std::chrono::steady_clock::time_point start,
  PanoramaBuildingReport& report)
{
  const PanoramaOptions& o = this->Options;
  LoadedCity& city = this->City;
  vtkMCOPPanorama* panorama = this->Panorama;
  vtkMCOPCameraRig* rig = city.Session->GetCameraRig(static_cast<vtkIdType>(b));
  if (!rig) // the callers skip buildings without façades; a rig failing is an error of its own
  {
    PrintMessages(city.Messages);
    return this->Fail(ExitFailure);
  }
  const bool vti = this->Vti;
  panorama->SetCameraRigConnection(rig->GetOutputPort());
  if (!o.Thematic.empty())
  {
    rig->Update();
    std::vector<float> layers, frames;
    int lw, lh, ln;
    this->Rasters->BuildTextures(
      rig->GetOutput(), city.Extractor->GetFacadeTable(), layers, lw, lh, ln, frames);
    panorama->GetPanoramaPass()->SetThematic(lw, lh, ln, layers, frames);
    panorama->Modified();
  }
  if (!o.PanoramaRaster.empty())
  {
    rig->Update();
    panorama->GetPanoramaPass()->SetCameraRig(rig->GetOutput());
    if (!panorama->GetPanoramaPass()->SetPanoramaRaster(
          this->PanoramaValues.Width, this->PanoramaValues.Height, this->PanoramaValues.Values))
    {
      PrintMessages(city.Messages);
      return this->Fail(ExitBadInput);
    }
    panorama->Modified();
  }
  rig->Update();
  vtkTable* table = rig->GetOutput();
  int size[2] = { 0, 0 };
  UrbanLensMCOPCameraTable::GetPanoramaSize(table, size[0], size[1]);
  const bool tiled =
    this->TilesAsked || std::max(size[0], size[1]) > vtkPanoramaTileWriter::TargetSizeLimit;
  if (tiled && (vti || !o.PanoramaRaster.empty()))
  {
    std::cerr
      << "urbanlens: error: " << (vti ? o.Output : o.PanoramaRaster) << ": "
      << (vti ? "a tiled panorama is written as PNG and OpenEXR, not .vti"
              : "a panorama-space raster needs the whole panorama in one render target, not tiles")
      << "\n";
    return this->Fail(ExitUsage);
  }
  const auto writeStart = std::chrono::steady_clock::now();
  auto renderDone = writeStart, pngDone = writeStart;
  double exrMs = NAN;
  int tiles = 0;
  if (tiled)
  {
    if (!(tiles = WriteTiled(
            *panorama, city, picture, exr, o.ExrLayers, o.ExrCompression, this->TileSize)))
      return this->Fail(ExitFailure);
    PrintWarnings(city);
  }
  else
  {
    panorama->Update();
    if (!city.Messages.Errors.empty())
    {
      PrintMessages(city.Messages);
      return NotRendered;
    }
    PrintWarnings(city);
    vtkImageData* image = panorama->GetOutput();
    // The picture (PNG or VTI) and the EXR are one set: both are written to
    // temporary names and renamed only when both are complete, so a failure
    // leaves the previous pair (or nothing), never a new PNG beside a stale EXR.
    // The EXR moves first; a name taken by a folder is refused here.
    vtkNew<vtkUrbanLensFileSet> files;
    const std::string exrTemporary = exr.empty() ? std::string() : files->Stage(exr, ".exr");
    const std::string imageTemporary = files->Stage(picture, vti ? ".vti" : ".png");
    std::string error = files->GetErrorMessage();
    vtkNew<vtkXMLImageDataWriter> vtiWriter;
    vtiWriter->SetInputData(image);
    vtiWriter->SetDataModeToBinary(); // inline: what ParaView 5.11 reads (cli.md, export)
    vtkNew<vtkGBufferEXRWriter> writer;
    if (!exr.empty())
    {
      writer->SetFileName(exrTemporary.c_str());
      writer->SetLayers(o.ExrLayers);
      writer->SetCompression(o.ExrCompression);
      city.Messages.Watch(writer);
    }
    renderDone = std::chrono::steady_clock::now();
    // The picture here, the EXR on a thread beside it.
    const bool pictureWritten = error.empty() &&
      WritePictureBesideEXR(
        image, exr.empty() ? nullptr : writer.Get(),
        [&] {
          const bool ok = vti ? WriteVTKXML(vtiWriter, imageTemporary, picture, error)
                              : WritePNG(image, imageTemporary, picture, error);
          pngDone = std::chrono::steady_clock::now();
          return ok;
        },
        &exrMs);
    if (!pictureWritten)
    {
      files->Discard(); // before the ranks gather: no temporary waits on them
      std::cerr << "urbanlens: error: " << error << "\n";
      return this->Fail(ExitFailure);
    }
    if (!exr.empty() && *writer->GetLastError())
    {
      for (std::string& message : city.Messages.Errors)
        message = files->NameTargets(message);
      files->Discard();
      PrintMessages(city.Messages);
      return this->Fail(ExitFailure);
    }
    if (!files->Commit())
    {
      std::cerr << "urbanlens: error: " << files->GetErrorMessage() << "\n";
      return this->Fail(ExitFailure);
    }
  }
  const auto end = std::chrono::steady_clock::now();
  // The rig's field data: the image's is a copy of it, and a tiled run has no whole image.
  auto* pixelSize = vtkDataArray::SafeDownCast(table->GetFieldData()->GetArray("PixelSize"));
  report.Vti = vti;
  report.Picture = picture;
  report.Exr = exr;
  report.Facades = city.Extractor->GetBuildingTable()->GetValueByName(b, "Facades").ToInt();
  report.Cameras = table->GetNumberOfRows();
  report.Size[0] = size[0];
  report.Size[1] = size[1];
  report.PixelSize = pixelSize ? pixelSize->GetTuple1(0) : NAN;
  report.Rig = table;
  report.Triangles = panorama->GetLastTriangleCount();
  report.Tiles = tiles;
  report.TileSize[0] = this->TileSize[0];
  report.TileSize[1] = this->TileSize[1];
  report.SetupMs = panorama->GetLastSetupTime();
  report.TilesMs = Ms(writeStart, end);
  report.SynthesisMs = panorama->GetLastSynthesisTime();
  report.StylizationMs = panorama->GetLastStylizationTime();
  report.ReadBackMs = panorama->GetLastReadBackTime();
  report.RenderMs = Ms(writeStart, renderDone);
  report.PictureMs = Ms(renderDone, pngDone);
  report.ExrMs = exrMs;
  report.TotalMs = Ms(start, end);
  return Written;
}
