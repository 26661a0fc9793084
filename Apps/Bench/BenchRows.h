// SPDX-License-Identifier: BSD-3-Clause
// What `urbanlens bench` measures, row by row: the runners fill these, the
// report (BenchReport.h) prints them as Markdown tables and as JSON.
#ifndef BenchRows_h
#define BenchRows_h

#include <cmath>
#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
/** One panorama measurement: the paper's Table 1 stages and every baseline. */
struct PanoramaRow
{
  std::string Model;
  long long Vertices = 0;
  long long Triangles = 0; // drawn: one per camera that can see it
  int Cameras = 0;
  long long Pixels = 0;
  int Width = 0, Height = 0;
  double Setup = NAN, Synthesis = NAN, Stylization = NAN, ReadBack = NAN, Total = NAN;
  double StylizationXDoG = NAN; // Stylization is the edge style's
  double Stock = NAN, StockNoAA = NAN, Single = NAN, OneCamera = NAN;
  double StockCold = NAN; // first stock run: geometry upload included
  double FirstFrame = NAN, FirstExr = NAN, StockFirst = NAN; // fresh panoramas, files written
  // A fresh panorama as a PNG alone, as stock VTK's: with the G-buffers
  // (what a pass did before they could be left out) and without.
  double FirstPictureGBuffers = NAN, FirstPicture = NAN;
  // Where the first PNG's time goes (ours, no G-buffers): the render's wall
  // time less the pass's setup and synthesis is the new window's GL context
  // and VTK's own first render; then read-back and the PNG (encoded, written).
  double FirstRender = NAN, FirstPictureSetup = NAN, FirstSynthesis = NAN,
         FirstPictureReadBack = NAN, FirstPng = NAN;
  double StockFirstPng = NAN; // vtkPNGWriter's share of StockFirst
  // The PNG of the same panorama encoded in memory: ours and vtkPNGWriter's defaults.
  double PngOurs = NAN, PngVtk = NAN, PngOursMB = NAN, PngVtkMB = NAN;
  double FloatExr = NAN;                        // the same EXR as 12 float planes, one thread
  double FirstSetup = NAN, FirstReadBack = NAN; // the first frame's own stages
  double BuildIndexed = NAN, BuildBrute = NAN;  // CPU scene build with the R-tree and without
  double BuildPerPixel = NAN; // with the R-tree, hidden culling testing every pixel (no row spans)
  // The first frame's G-buffers written again with each compression:
  // milliseconds and megabytes, in vtkGBufferEXRWriter::Compressions order.
  double ExrMs[5] = { NAN, NAN, NAN, NAN, NAN }, ExrMB[5] = { NAN, NAN, NAN, NAN, NAN };
  double Covered = NAN, OneCameraCovered = NAN; // fraction of the pixels showing geometry
  double OneCameraSynthesis = NAN;
};

/** panorama --all: the render targets kept against made anew. */
struct BatchRow
{
  int Buildings = 0;
  double Kept = NAN, Remade = NAN;
};

/** One reader's figures from a fresh process (bench-read). */
struct ReadResult
{
  double Ms = NAN, WarmMs = NAN;
  long PeakKB = 0;
  bool Ok = false;
};

struct ReaderRow
{
  std::string File;
  double MB = 0;
  ReadResult Ours, Vtk;
};

/** The city view (Pan et al. 2013); the city-scale row is one of them (IsScale). */
struct CityBenchRow
{
  std::string Model;
  long long Buildings = 0, Triangles = 0, CreaseLines = 0;
  int Width = 0, Height = 0;
  double MultiStyle = 0, PlainVtk = 0, FocusChange = 0, FirstFrame = 0;
  double GpuGeometry = -1, GpuLines = -1, GpuCopy = -1;
  // The same frame with the crease lines as line primitives (the old path)
  // and its geometry / lines / copy stages; < 0 where not measured.
  double LinePrimitives = -1, LinePrimitiveStages[3] = { -1, -1, -1 };
  // The same city under vtkCityView's ImportanceLOD, same run: triangles
  // drawn, the frame, and a focus change (geometry re-uploaded); < 0 where
  // not measured.
  long long LodTriangles = -1;
  double LodMultiStyle = -1, LodFocusChange = -1;
  // The city-scale row only (a generated file, `urbanlens city` in a fresh
  // process); < 0 elsewhere.
  double FileMb = -1, ReadMs = -1, WeightsMs = -1, LinesMs = -1, RenderMs = -1, TotalMs = -1,
         RssMb = -1;
  bool IsScale() const { return this->FileMb >= 0; }
};

struct CityWeightsRow
{
  long long Buildings = 0, Points = 0;
  double PerBuilding = 0, Rank = 0, PerPoint = 0, PerBuildingWarm = 0, RankWarm = 0;
};

/** One wall ring grown (issue 26). */
struct RingBenchRow
{
  std::string Kind; // "on its edges" or "bent"
  long long Points = 0, Distinct = 0, Triangles = 0, Facades = 0;
  double Read = 0, Triangulate = 0, FacadesMs = 0, Total = 0;
  // Ear clipping instead (measured on the smallest rings only; < 0 else).
  double EarTriangulate = -1, EarFacades = -1;
};

struct RingBench
{
  std::vector<RingBenchRow> Rows;
  double InfoMs = -1; // `urbanlens info` of the 200 000-point ring, a fresh process
};

/** How a run is asked for: `urbanlens bench`'s options. */
struct Options
{
  bool Json = false, Quick = false, OursOnly = false;
  std::string Markdown, Only;
  int Repeat = 9;
};

/** Everything one run measured, and how it was run (for the report's header). */
struct Results
{
  Options Asked;
  std::string Renderer;   // GL_RENDERER, GL_VERSION
  std::string PixelModel; // the model of the pixel series
  std::vector<PanoramaRow> Table1, Scaling, PixelRows;
  BatchRow Batch;
  std::vector<ReaderRow> Readers;
  int BigReaderRow = -1; // index in Readers of the >= 200 MB file, -1: none
  std::vector<CityBenchRow> City;
  std::vector<CityWeightsRow> Weights;
  RingBench Rings;
};
}
}

#endif
