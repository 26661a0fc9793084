// SPDX-License-Identifier: BSD-3-Clause
// The bench's Markdown: the panorama's tables, the batch, the reader and
// the goals of issue 4; the city view's and the rings' sections follow
// (BenchMarkdownCity.cxx).
#include "BenchReport.h"

#include "BenchProbes.h"
#include "BenchmarkStatistics.h"

#include "vtkGBufferEXRWriter.h"
#include "vtkUrbanLensHugePages.h"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <sstream>
#include <unistd.h>

namespace urbanlens
{
namespace bench
{
namespace
{
using urbanlens::Fixed;
}

std::string Markdown(const Results& run)
{
  std::ostringstream md;
  char date[64];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md
    << "# UrbanLens benchmarks\n\n"
    << "Produced by `./build/bin/urbanlens bench" << (run.Asked.Quick ? " --quick" : "")
    << (run.Asked.Only.empty() ? "" : " --only '" + run.Asked.Only + "'")
    << (run.Asked.OursOnly ? " --ours-only" : "")
    << (run.Asked.Repeat != 9 ? " --repeat " + std::to_string(run.Asked.Repeat) : "")
    << (run.Asked.Json ? " --json" : "")
    << (run.Asked.Markdown.empty() ? "" : " --markdown " + run.Asked.Markdown) << "`"
    << " on " << date << ".\n\n"
    << "Machine: " << CpuName() << ", " << ::sysconf(_SC_NPROCESSORS_ONLN)
    << " cores; renderer: " << run.Renderer << "; huge pages for large allocations: "
    << (vtkUrbanLensHugePages::MallocGivesHugePages() ? "on" : "off")
    << " (kernel: " << vtkUrbanLensHugePages::KernelSetting()
    << "; on through bin/urbanlens's launcher, for ours and stock VTK alike). Every time is the "
       "median of "
    << run.Asked.Repeat
    << " runs after a warm-up run (the stock columns, a second or more each at hundreds of "
       "cameras: of "
    << std::max(1, run.Asked.Repeat / 2) << "), all measured in this one run.\n\n"
    << "Columns: *drawn triangles* = triangles sent to the GPU, one per camera that can see it "
       "(after culling), *synthesis* = clearing the targets and the panorama draw (GPU time, "
       "vtkOpenGLRenderTimer), *read-back* = copying colour and both "
       "float G-buffers to the CPU, *total* = render + read-back of a warm frame (geometry "
       "already on "
       "the GPU; the one-time *setup* — shaders, targets, clipping, culling and upload — is "
       "listed apart), *stock* = stock VTK "
       "with one orthographic render per façade into its own window size, vtkWindowToImageFilter "
       "and "
       "vtkImageAppend (what a user would write), with VTK's defaults (8x multisampling), and the "
       "same "
       "without multisampling (*stock no-MSAA*; the panorama has none, since G-buffer values must "
       "not be "
       "blended), *single* = one single-camera render + grab of the "
       "same geometry into the same pixel count with stock VTK (8-bit colour only), *ours "
       "1-camera* = our pass with "
       "a one-camera rig (the whole model seen from the south) into the same pixels, G-buffers "
       "and read-back, "
       "*covered %* = the share of the panorama's pixels that show geometry, for ours and for "
       "that one camera "
       "(each covered pixel is shaded and written; the background is only cleared), *cold* = the "
       "first "
       "frame: for ours *setup* (shaders compiled on first use, targets allocated, clipping, "
       "culling, upload) "
       "+ *total*, for stock its first run (its own shaders and uploads), *synthesis ns per "
       "covered pixel* = the synthesis time over the covered "
       "pixels, for ours and for that one camera (the synthesis includes clearing the whole "
       "frame, which "
       "weighs more where fewer pixels are covered; the tower series below compares at equal "
       "coverage). "
       "Multisampling is off in *single* and *ours*. *stylization* = the post-process stage alone "
       "(vtkPanoramaStylization, GPU time) on the same synthesis, edge enhancement from the "
       "G-buffers / XDoG on "
       "the colour; not part of *total*. *first frame* = all a fresh panorama costs once the file "
       "is read "
       "(new window and pass, CPU setup, target allocation, synthesis, edge stylization, first "
       "read-back, PNG and "
       "G-buffer EXR written, the EXR on a thread beside the PNG as the CLI writes them), against "
       "*stock first* = stock VTK's first panorama in a fresh "
       "window (one render + "
       "grab per façade, no multisampling, like ours) and its PNG. *first PNG* = the same job "
       "as stock's: a fresh window and pass, the panorama drawn without the G-buffers "
       "(vtkPanoramaPass::GBuffers off, as `panorama -o OUT.png`), read back and written as a PNG; "
       "*with G-buffers* the same with them drawn and read back. *every pixel tested* = the CPU "
       "scene build with hidden culling testing each pixel of a piece's box instead of row "
       "spans (vtkPanoramaSceneBuilder::RowSpans off).\n\n";
  // Two tables per series: the paper's stages, then the baselines.
  auto stageTable = [&md](const std::vector<PanoramaRow>& rows) {
    md << "| model | vertices | drawn triangles | cameras | pixels | covered % | setup ms | "
          "synthesis ms | "
          "stylization ms, edges / XDoG | read-back ms | total ms "
          "|\n|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const PanoramaRow& r : rows)
      md << "| " << r.Model << " | " << r.Vertices << " | " << r.Triangles << " | " << r.Cameras
         << " | " << r.Width << "x" << r.Height << " (" << Fixed(r.Pixels / 1e6, 2) << " MP) | "
         << Fixed(100 * r.Covered, 0) << " | " << Fixed(r.Setup) << " | " << Fixed(r.Synthesis, 2)
         << " | " << Fixed(r.Stylization, 2) << " / " << Fixed(r.StylizationXDoG, 2) << " | "
         << Fixed(r.ReadBack) << " | " << Fixed(r.Total) << " |\n";
  };
  // What a user waits for: the first frame, files written, against stock
  // VTK's first panorama in the same run.
  auto firstTable = [&md](const std::vector<PanoramaRow>& rows) {
    md << "\n| model | cameras | pixels | first PNG ms (ours) | the same with G-buffers | "
          "stock first PNG ms | stock/ours, PNG | first frame ms (ours: PNG + edges + EXR) | "
          "EXR ms (beside the PNG) | EXR as 12 float planes, 1 thread ms | stock first/ours, PNG + "
          "EXR "
          "|\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PanoramaRow& r : rows)
      md << "| " << r.Model << " | " << r.Cameras << " | " << Fixed(r.Pixels / 1e6, 2) << " MP | "
         << Fixed(r.FirstPicture) << " | " << Fixed(r.FirstPictureGBuffers) << " | "
         << Fixed(r.StockFirst) << " | " << Fixed(r.StockFirst / r.FirstPicture, 2) << " | "
         << Fixed(r.FirstFrame) << " | " << Fixed(r.FirstExr) << " | " << Fixed(r.FloatExr) << " | "
         << Fixed(r.StockFirst / r.FirstFrame, 2) << " |\n";
    md << "\n| model | cameras | pixels | first PNG: context + VTK's first render ms | setup ms | "
          "synthesis ms | read-back ms | PNG encoded + written ms | stock first PNG: panorama ms | "
          "its vtkPNGWriter ms | PNG encoding alone: ours ms (MB) | vtkPNGWriter ms (MB) | "
          "vtkPNGWriter/ours |\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PanoramaRow& r : rows)
      md << "| " << r.Model << " | " << r.Cameras << " | " << Fixed(r.Pixels / 1e6, 2) << " MP | "
         << Fixed(r.FirstRender - r.FirstPictureSetup - r.FirstSynthesis) << " | "
         << Fixed(r.FirstPictureSetup) << " | " << Fixed(r.FirstSynthesis) << " | "
         << Fixed(r.FirstPictureReadBack) << " | " << Fixed(r.FirstPng) << " | "
         << Fixed(r.StockFirst - r.StockFirstPng) << " | " << Fixed(r.StockFirstPng) << " | "
         << Fixed(r.PngOurs) << " (" << Fixed(r.PngOursMB, 3) << ") | " << Fixed(r.PngVtk) << " ("
         << Fixed(r.PngVtkMB, 3) << ") | " << Fixed(r.PngVtk / r.PngOurs, 2) << " |\n";
    md << "\n| model | pixels | CPU scene build ms, R-tree | the same, every triangle | every "
          "triangle/R-tree | R-tree, every pixel tested | every pixel/row spans | first frame: "
          "setup ms | first read-back ms |";
    for (int c = vtkGBufferEXRWriter::NoCompression; c <= vtkGBufferEXRWriter::PIZ; ++c)
      md << " EXR " << vtkGBufferEXRWriter::GetCompressionName(c) << " ms (MB) |";
    md << "\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PanoramaRow& r : rows)
    {
      md << "| " << r.Model << " | " << Fixed(r.Pixels / 1e6, 2) << " MP | "
         << Fixed(r.BuildIndexed) << " | " << Fixed(r.BuildBrute) << " | "
         << Fixed(r.BuildBrute / r.BuildIndexed, 2) << " | " << Fixed(r.BuildPerPixel) << " | "
         << Fixed(r.BuildPerPixel / r.BuildIndexed, 2) << " | " << Fixed(r.FirstSetup) << " | "
         << Fixed(r.FirstReadBack) << " |";
      for (int c = 0; c < 5; ++c)
        md << " " << Fixed(r.ExrMs[c]) << " (" << Fixed(r.ExrMB[c], 1) << ") |";
      md << "\n";
    }
  };
  // Synthesis per covered pixel: each covered pixel is shaded and
  // written, the background only cleared.
  auto perCovered = [](double ms, double covered, long long pixels) {
    return 1e6 * ms / (covered * pixels);
  };
  auto baselineTable = [&md, &perCovered](const std::vector<PanoramaRow>& rows) {
    md << "\n| model | cameras | pixels | total ms | stock ms | stock no-MSAA ms | single ms | "
          "ours 1-camera ms | "
          "1-camera covered % | stock/ours | stock no-MSAA/ours | ours/1-camera | ours/single | "
          "cold: setup + "
          "total ms | cold: stock ms | cold: stock/ours | synthesis ns per covered pixel, ours | "
          "the same, 1-camera |\n"
          "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
          "|\n";
    for (const PanoramaRow& r : rows)
      md << "| " << r.Model << " | " << r.Cameras << " | " << Fixed(r.Pixels / 1e6, 2) << " MP | "
         << Fixed(r.Total) << " | " << Fixed(r.Stock) << " | " << Fixed(r.StockNoAA) << " | "
         << Fixed(r.Single) << " | " << Fixed(r.OneCamera) << " | "
         << Fixed(100 * r.OneCameraCovered, 0) << " | " << Fixed(r.Stock / r.Total, 1) << " | "
         << Fixed(r.StockNoAA / r.Total, 1) << " | " << Fixed(r.Total / r.OneCamera, 2) << " | "
         << Fixed(r.Total / r.Single, 2) << " | " << Fixed(r.Setup + r.Total) << " | "
         << Fixed(r.StockCold) << " | " << Fixed(r.StockCold / (r.Setup + r.Total), 1) << " | "
         << Fixed(perCovered(r.Synthesis, r.Covered, r.Pixels), 1) << " | "
         << Fixed(perCovered(r.OneCameraSynthesis, r.OneCameraCovered, r.Pixels), 1) << " |\n";
  };
  md << "## Panorama stages (the paper's Table 1) against stock VTK and a single camera\n\n";
  stageTable(run.Table1);
  firstTable(run.Table1);
  md << "\nPaper (GTX 580): 22.7k vertices, 11 cameras, 5.58 MP: synthesis 1.45 ms, read-back "
        "262.75 ms, "
        "total 669.95 ms; 1.1M vertices, 49 cameras: synthesis 10.16 ms (Pasewaldt et al. 2013, "
        "Table 1).\n";
  baselineTable(run.Table1);
  md << "\n## Scaling with the number of cameras (generated round towers, ~1 MP)\n\n";
  stageTable(run.Scaling);
  firstTable(run.Scaling);
  baselineTable(run.Scaling);
  if (run.Scaling.size() >= 2)
  {
    // Every tower fills its panorama alike (one wall per camera, all of
    // the same size): the cost at equal coverage against the camera count.
    const PanoramaRow& a = run.Scaling.front();
    const PanoramaRow& b = run.Scaling.back();
    md << "\nFrom " << a.Cameras << " to " << b.Cameras << " cameras (x"
       << Fixed(double(b.Cameras) / a.Cameras, 0) << ", coverage " << Fixed(100 * a.Covered, 0)
       << " % and " << Fixed(100 * b.Covered, 0) << " %) the total grows x"
       << Fixed(b.Total / a.Total, 2) << " and the synthesis x"
       << Fixed(b.Synthesis / a.Synthesis, 2) << ".\n";
  }
  md << "\n## Scaling with the number of pixels (" << run.PixelModel << ")\n\n";
  stageTable(run.PixelRows);
  firstTable(run.PixelRows);
  baselineTable(run.PixelRows);
  md << "\n## Building after building (panorama --all)\n\n"
     << "Every building of the Berlin district in turn through one pass (its own rig, `--max-size` "
        "2048, rows "
        "layout, the district's geometry, each panorama read back), with the render targets kept "
        "while the "
        "next panorama fits them (vtkPanoramaPass::KeepTargets, the default) and made anew at "
        "every size (the "
        "baseline); median of alternating runs after a warm-up.\n\n"
     << "| buildings | targets kept ms | made anew ms | anew/kept |\n|---:|---:|---:|---:|\n"
     << "| " << run.Batch.Buildings << " | " << Fixed(run.Batch.Kept) << " | "
     << Fixed(run.Batch.Remade) << " | " << Fixed(run.Batch.Remade / run.Batch.Kept, 2) << " |\n";
  md
    << "\n## Reader: vtkCityGMLBuildingReader against VTK's vtkCityGMLReader (LOD 2)\n\n"
    << "Each measurement runs in a fresh process: *cold* is its first read (includes first-use "
       "costs "
       "such as page faults in the libraries), *warm* the median of five more reads in that "
       "process. "
       "*Peak* is how far the first read raised the process's resident-set high-water mark (VmHWM, "
       "reset just before it).\n\n"
    << "| file | MB | ours cold ms | ours warm ms | ours warm MB/s | VTK cold ms | VTK warm ms | "
       "VTK warm MB/s "
       "| speed-up cold | speed-up warm | ours peak MB | ours peak / file | VTK peak MB |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const ReaderRow& r : run.Readers)
  {
    const double ourPeak = r.Ours.PeakKB / 1024.0, vtkPeak = r.Vtk.PeakKB / 1024.0;
    md << "| " << r.File << " | " << Fixed(r.MB, 3) << " | " << Fixed(r.Ours.Ms, 2) << " | "
       << Fixed(r.Ours.WarmMs, 2) << " | " << Fixed(r.MB / (r.Ours.WarmMs / 1000)) << " | "
       << (r.Vtk.Ok ? Fixed(r.Vtk.Ms, 2) : "failed (no 3.0)") << " | "
       << (r.Vtk.Ok ? Fixed(r.Vtk.WarmMs, 2) : "-") << " | "
       << (r.Vtk.Ok ? Fixed(r.MB / (r.Vtk.WarmMs / 1000)) : "-") << " | "
       << (r.Vtk.Ok ? Fixed(r.Vtk.Ms / r.Ours.Ms, 1) : "-") << " | "
       << (r.Vtk.Ok ? Fixed(r.Vtk.WarmMs / r.Ours.WarmMs, 1) : "-") << " | " << Fixed(ourPeak)
       << " | " << Fixed(ourPeak / r.MB, 1) << " | " << (r.Vtk.Ok ? Fixed(vtkPeak) : "-") << " |\n";
  }
  // Goal check, from the rows above: how many of the rows it applies to
  // meet it.
  urbanlens::Goal stockGoal, stockNoAAGoal, flatGoal, singleGoal, readerGoal, memoryGoal, firstGoal,
    firstBigGoal, pictureGoal, pictureBigGoal;
  for (const std::vector<PanoramaRow>* rows : { &run.Table1, &run.Scaling })
    for (const PanoramaRow& r : *rows)
    {
      if (r.Cameras >= 40 && std::isfinite(r.Stock))
      {
        stockGoal.Add(r.Stock / r.Total >= 5);
        stockNoAAGoal.Add(r.StockNoAA / r.Total >= 5);
      }
      if (std::isfinite(r.OneCamera))
        flatGoal.Add(r.Total / r.OneCamera <= 1.3);
      if (std::isfinite(r.Single))
        singleGoal.Add(r.Total / r.Single <= 1.3);
    }
  // Every row with a first frame, the pixel series too (its largest sizes
  // are the ones the issue's >= 4 MP goal is about).
  for (const std::vector<PanoramaRow>* rows : { &run.Table1, &run.Scaling, &run.PixelRows })
    for (const PanoramaRow& r : *rows)
      if (std::isfinite(r.StockFirst))
      {
        // The goal: ours with every file written (PNG, EXR, edge
        // style) against stock's PNG; and the same job as stock's, a PNG.
        firstGoal.Add(r.StockFirst > r.FirstFrame);
        pictureGoal.Add(r.StockFirst > r.FirstPicture);
        if (r.Cameras >= 40 && r.Pixels >= 4e6)
        {
          firstBigGoal.Add(r.StockFirst / r.FirstFrame >= 3);
          pictureBigGoal.Add(r.StockFirst / r.FirstPicture >= 3);
        }
      }
  for (const ReaderRow& r : run.Readers)
  {
    if (r.Vtk.Ok)
      readerGoal.Add(r.Vtk.WarmMs / r.Ours.WarmMs >= 2);
    if (r.MB > 0.5)
      memoryGoal.Add(r.Ours.PeakKB / 1024.0 / r.MB <= 5);
  }
  urbanlens::Goal bigGoal;
  if (run.BigReaderRow >= 0)
  {
    const ReaderRow& r = run.Readers[run.BigReaderRow];
    bigGoal.Add(r.MB / (r.Ours.WarmMs / 1000) >= 50 && r.Ours.PeakKB / 1024.0 / r.MB <= 3);
  }
  md << "\n## Goals (issue 4)\n\n| goal | verdict |\n|---|---|\n"
     << "| stock/ours >= 5 at >= 40 cameras, stock with VTK's defaults | " << stockGoal.Verdict()
     << " |\n"
     << "| the same against stock without multisampling | " << stockNoAAGoal.Verdict() << " |\n"
     << "| first frame (fresh window; PNG, edge style and G-buffer EXR written) faster than stock "
        "VTK's first panorama (its PNG), every row (issue 13) | "
     << firstGoal.Verdict() << " |\n"
     << "| the same >= 3x at >= 40 cameras and >= 4 MP (issue 13) | " << firstBigGoal.Verdict()
     << " |\n"
     << "| first PNG alone (stock's job) faster than stock VTK's first panorama, every row | "
     << pictureGoal.Verdict() << " |\n"
     << "| the same >= 3x at >= 40 cameras and >= 4 MP | " << pictureBigGoal.Verdict() << " |\n"
     << "| ours/1-camera <= 1.3: flat in the number of cameras | " << flatGoal.Verdict() << " |\n"
     << "| ours/single <= 1.3 against stock VTK's 8-bit single render | " << singleGoal.Verdict()
     << " |\n"
     << "| reader >= 2x VTK's warm throughput (files VTK reads) | " << readerGoal.Verdict()
     << " |\n"
     << "| reader peak memory <= 5x the file size (files over 0.5 MB) | " << memoryGoal.Verdict()
     << " |\n"
     << "| reader >= 50 MB/s and peak <= 3x the file on the >= 200 MB file (issue 12) | "
     << bigGoal.Verdict() << " |\n";

  CityMarkdown(md, run);
  RingMarkdown(md, run.Rings);
  return md.str();
}
}
}
