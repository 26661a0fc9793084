// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens bench [--quick] [--json] [--markdown FILE] [--repeat N] [--only TEXT] [--ours-only]`
//
// Measures, in one run, the panorama against what a user would do with stock
// VTK (one orthographic render per façade, vtkWindowToImageFilter +
// vtkImageAppend) and against one single-camera render of the same pixels;
// the paper's Table 1 stages; scaling with camera and pixel counts; and the
// reader against VTK's own vtkCityGMLReader. Every figure is a median of
// --repeat runs after one warm-up run.
#include "BenchCity.h"
#include "BenchRings.h"
#include "BenchmarkStatistics.h"
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "JsonWriter.h"
#include "OutputFiles.h"
#include "Ranks.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkActor.h"
#include "vtkBuildingPolygonBuilder.h"
#include "vtkCamera.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPNGWriter.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaSceneBuilder.h"
#include "vtkPanoramaStylization.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkTable.h"
#include "vtkUrbanLensHugePages.h"
#include "vtkUrbanLensPNGWriter.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"
#include "vtksys/SystemTools.hxx"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Fixed;
using urbanlens::Median;
using urbanlens::Ms;

struct Row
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

// Geometry + rig of one model, prepared once.
struct Model
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Geometry; // triangles
  vtkSmartPointer<vtkTable> Facades;
  int Building = 0; // -1: all buildings
};

Model FromFile(
  const std::string& name, const std::string& file, const std::string& buildingId, bool all)
{
  LoadedCity city;
  Model m;
  m.Name = name;
  if (!LoadCity(file, "", true, city))
  {
    PrintMessages(city.Messages);
    return m;
  }
  vtkNew<vtkCityGMLTriangulator> tri;
  tri->SetInputConnection(city.Reader->GetOutputPort());
  tri->Update();
  m.Geometry = tri->GetOutput();
  m.Facades = city.Extractor->GetFacadeTable();
  m.Building = all ? -1 : 0;
  vtkTable* bt = city.Extractor->GetBuildingTable();
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
    if (bt->GetValueByName(b, "BuildingId").ToString() == buildingId)
      m.Building = static_cast<int>(b);
  return m;
}

// A round tower of n walls, each about 3 m wide and 10 m high, with a flat
// roof: as the reader would deliver it, for the camera-count scaling.
Model Tower(int n)
{
  const double width = 3.0, height = 10.0, radius = width * n / (2 * M_PI);
  vtkNew<vtkBuildingPolygonBuilder> builder;
  builder->AddBuilding("Tower");
  vtkBuildingPolygonBuilder::Ring roof, ground;
  for (int i = 0; i < n; ++i)
  {
    const double a0 = 2 * M_PI * i / n, a1 = 2 * M_PI * (i + 1) / n;
    const std::array<double, 3> p0 = { radius * std::cos(a0), radius * std::sin(a0), 0 };
    const std::array<double, 3> p1 = { radius * std::cos(a1), radius * std::sin(a1), 0 };
    builder->AddPolygon({ p0, p1, { p1[0], p1[1], height }, { p0[0], p0[1], height } },
      vtkCityGMLBuildingReader::WallSurface, "W" + std::to_string(i));
    roof.push_back({ p0[0], p0[1], height });
    ground.insert(ground.begin(), p0);
  }
  builder->AddPolygon(roof, vtkCityGMLBuildingReader::RoofSurface, "R");
  builder->AddPolygon(ground, vtkCityGMLBuildingReader::GroundSurface, "G");
  vtkSmartPointer<vtkPolyData> pd = builder->Build();

  Model m;
  m.Name = "tower-" + std::to_string(n);
  vtkNew<vtkFacadeExtractor> ex;
  ex->SetInputData(pd);
  ex->Update();
  m.Facades = ex->GetFacadeTable();
  vtkNew<vtkCityGMLTriangulator> tri;
  tri->SetInputData(pd);
  tri->Update();
  m.Geometry = tri->GetOutput();
  return m;
}

// The rig whose panorama has about `pixels` pixels (longest side capped).
vtkSmartPointer<vtkTable> RigFor(const Model& m, double pixels, int maxSide)
{
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputData(m.Facades);
  rig->SetBuildingIndex(m.Building);
  rig->SetMaximumSize(1000);
  rig->Update();
  auto* size =
    vtkIntArray::SafeDownCast(rig->GetOutput()->GetFieldData()->GetArray("PanoramaSize"));
  const double aspect = static_cast<double>(std::max(size->GetValue(0), size->GetValue(1))) /
    std::min(size->GetValue(0), size->GetValue(1));
  const int side = std::min(maxSide, static_cast<int>(std::lround(std::sqrt(pixels * aspect))));
  rig->SetMaximumSize(side);
  rig->Update();
  vtkSmartPointer<vtkTable> out = vtkSmartPointer<vtkTable>::New();
  out->DeepCopy(rig->GetOutput());
  return out;
}

// A rig with one orthographic camera that sees the whole model from the
// south, rendering into the same W x H pixels: the flat-cost limit for the
// same pass, G-buffers and read-back.
vtkSmartPointer<vtkTable> OneCameraRig(vtkPolyData* geometry, int W, int H)
{
  double b[6];
  geometry->GetBounds(b);
  const double height = b[5] - b[4], width = height * W / H;
  const double cx = 0.5 * (b[0] + b[1]), cz = 0.5 * (b[4] + b[5]);
  UrbanLensMCOPCameraTable::Camera cam;
  const double position[3] = { cx, b[2] - 1, cz }, focal[3] = { cx, b[2], cz };
  std::copy(position, position + 3, cam.Position);
  std::copy(focal, focal + 3, cam.FocalPoint);
  cam.WindowWidth = std::max(width, b[1] - b[0]);
  cam.WindowHeight = height;
  cam.ClipNear = 1e-3;
  cam.ClipFar = b[3] - b[2] + 2;
  cam.ViewportX0 = 0;
  cam.ViewportX1 = W;
  return UrbanLensMCOPCameraTable::New({ cam }, W, H);
}

// What a user writes with stock VTK: one window, one renderer, one actor;
// with VTK's default multisampling (8 samples) or without it (as the
// panorama, which must not blend G-buffer values).
struct StockScene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  explicit StockScene(vtkPolyData* geometry, bool defaultMultisampling = false)
  {
    this->Window->SetOffScreenRendering(true);
    if (!defaultMultisampling)
      this->Window->SetMultiSamples(0);
    this->Mapper->SetInputData(geometry);
    this->Mapper->ScalarVisibilityOff();
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Window->AddRenderer(this->Renderer);
  }
};

// Ours as an application sets it up: a fresh off-screen window whose
// renderer runs vtkPanoramaPass on the model (the panorama goes to the
// pass's own targets, so the window stays small).
struct OursScene
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkOpenGLRenderer> Renderer;
  vtkNew<vtkPanoramaPass> Pass;
  vtkNew<vtkPolyDataMapper> Mapper;
  vtkNew<vtkActor> Actor;
  OursScene(vtkPolyData* geometry, vtkTable* rig)
  {
    this->Window->SetOffScreenRendering(true);
    this->Window->SetSize(64, 64);
    this->Pass->SetCameraRig(rig);
    this->Pass->DisplayColorOff();
    this->Renderer->SetPass(this->Pass);
    this->Mapper->SetInputData(geometry);
    this->Actor->SetMapper(this->Mapper);
    this->Renderer->AddActor(this->Actor);
    this->Window->AddRenderer(this->Renderer);
  }
};

struct Bench
{
  int Repeat = 5;
  bool OursOnly = false; // --ours-only: no stock, single or 1-camera baselines (profiling)
  std::string Scratch;   // folder of the first frames' files
  vtkNew<vtkRenderWindow> Window;
  std::string Renderer;

  Bench()
  {
    this->Window->SetOffScreenRendering(true);
    this->Window->SetSize(64, 64);
    this->Window->Render();
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    this->Renderer = std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
  }

  // Ours: vtkPanoramaPass in a persistent renderer; warm runs reuse the
  // uploaded geometry, as an application re-rendering the overview does.
  void Ours(const Model& m, vtkTable* rig, Row& row)
  {
    OursScene scene(m.Geometry, rig);
    vtkRenderWindow* window = scene.Window;
    vtkPanoramaPass* pass = scene.Pass;
    vtkNew<vtkImageData> image;
    window->Render();
    row.Setup = pass->GetLastSetupTime();
    // The CPU scene build alone (clipping, culling), with the R-tree of the
    // triangles and with every camera looking at every triangle, and with
    // hidden culling testing every pixel instead of row spans.
    enum Variant
    {
      Default,
      EveryTriangle,
      EveryPixel
    };
    for (Variant variant : { Default, EveryTriangle, EveryPixel })
    {
      vtkNew<vtkPanoramaSceneBuilder> builder;
      builder->SetSpatialIndex(variant != EveryTriangle);
      builder->SetRowSpans(variant != EveryPixel);
      vtkProp* props[] = { scene.Actor };
      std::vector<double> t;
      for (int i = 0; i < std::max(1, this->Repeat / 2); ++i)
      {
        const auto b0 = Clock::now();
        builder->Build(rig, props, 1);
        t.push_back(Ms(b0, Clock::now()));
      }
      (variant == Default ? row.BuildIndexed
                          : (variant == EveryTriangle ? row.BuildBrute : row.BuildPerPixel)) =
        Median(t);
    }
    pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), image);
    std::vector<double> synth, read, total;
    for (int i = 0; i < this->Repeat; ++i)
    {
      pass->Invalidate(); // measure a full synthesis each time
      auto t0 = Clock::now();
      window->Render();
      pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), image);
      auto t1 = Clock::now();
      synth.push_back(pass->GetLastSynthesisTime());
      read.push_back(pass->GetLastReadBackTime());
      total.push_back(Ms(t0, t1));
    }
    row.Synthesis = Median(synth);
    row.ReadBack = Median(read);
    row.Total = Median(total);
    // The stylization stage alone (the paper's Table 1 column): a change of
    // its settings re-runs it on the same synthesis.
    for (int style : { vtkPanoramaStylization::Edges, vtkPanoramaStylization::XDoG })
    {
      pass->GetStylization()->SetStyle(style);
      std::vector<double> times;
      for (int i = 0; i <= this->Repeat; ++i)
      {
        pass->GetStylization()->Modified();
        window->Render();
        pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(window), image);
        if (i > 0) // the first compiles the style's shaders
          times.push_back(pass->GetLastStylizationTime());
      }
      (style == vtkPanoramaStylization::Edges ? row.Stylization : row.StylizationXDoG) =
        Median(times);
    }
    pass->GetStylization()->SetStyleToNone();
    int dims[3];
    image->GetDimensions(dims);
    row.Width = dims[0];
    row.Height = dims[1];
    row.Pixels = static_cast<long long>(dims[0]) * dims[1];
    row.Vertices = m.Geometry->GetNumberOfPoints();
    row.Triangles = pass->GetLastTriangleCount();
    auto* ids = vtkIntArray::SafeDownCast(image->GetPointData()->GetArray("CameraId"));
    long long covered = 0;
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfValues(); ++i)
      covered += ids->GetValue(i) >= 0;
    row.Covered = static_cast<double>(covered) / std::max<long long>(1, row.Pixels);
    row.Cameras = static_cast<int>(rig->GetNumberOfRows());
    pass->ReleaseGraphicsResources(window);
  }

  // Stock VTK's panorama: one orthographic render per façade, grabbed and
  // appended.
  static vtkSmartPointer<vtkImageData> StockPanorama(StockScene& scene, vtkTable* rig, int H)
  {
    vtkRenderWindow* window = scene.Window;
    vtkCamera* cam = scene.Renderer->GetActiveCamera();
    cam->ParallelProjectionOn();
    std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
    std::string error;
    UrbanLensMCOPCameraTable::Read(rig, cameras, error);
    vtkNew<vtkImageAppend> append;
    append->SetAppendAxis(0);
    for (const UrbanLensMCOPCameraTable::Camera& c : cameras)
    {
      const int w = c.ViewportX1 - c.ViewportX0;
      if (w <= 0)
        continue;
      window->SetSize(w, H);
      cam->SetPosition(c.Position);
      cam->SetFocalPoint(c.FocalPoint);
      cam->SetViewUp(c.ViewUp);
      cam->SetParallelScale(0.5 * c.WindowHeight);
      cam->SetClippingRange(c.ClipNear, c.ClipFar);
      window->Render();
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->Update();
      vtkNew<vtkImageData> copy;
      copy->ShallowCopy(grab->GetOutput());
      append->AddInputData(copy);
    }
    append->Update();
    return append->GetOutput();
  }

  // Stock VTK, warm median; `cold` gets the first run (uploads included).
  double Stock(
    const Model& m, vtkTable* rig, int H, bool defaultMultisampling, double* cold = nullptr)
  {
    StockScene scene(m.Geometry, defaultMultisampling);
    auto once = [&]() { StockPanorama(scene, rig, H); };
    const auto c0 = Clock::now();
    once();
    if (cold)
      *cold = Ms(c0, Clock::now());
    std::vector<double> t;
    for (int i = 0; i < std::max(1, this->Repeat / 2); ++i)
    {
      auto t0 = Clock::now();
      once();
      t.push_back(Ms(t0, Clock::now()));
    }
    return Median(t);
  }

  // A fresh window and pass, drawn (with the G-buffers where `gbuffers`, in
  // the edge style where `edges`), read back into `image` and written as a
  // PNG, with the G-buffer EXR beside it where `exr` (as `panorama -o
  // OUT.png --gbuffer OUT.exr` writes them).
  struct Fresh
  {
    double Ms = NAN, Setup = NAN, ReadBack = NAN, Exr = NAN;
    double Render = NAN, Synthesis = NAN, ReadBackWall = NAN, Png = NAN; // wall times
  };
  Fresh FreshPanorama(
    const Model& m, vtkTable* rig, bool gbuffers, bool edges, bool exr, vtkImageData* image)
  {
    const std::string png = this->Scratch + (exr ? "/first.png" : "/picture.png");
    const auto t0 = Clock::now();
    OursScene scene(m.Geometry, rig);
    scene.Pass->SetGBuffers(gbuffers);
    if (edges)
      scene.Pass->GetStylization()->SetStyleToEdges();
    const auto r0 = Clock::now();
    scene.Window->Render();
    const auto r1 = Clock::now();
    scene.Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(scene.Window), image);
    const auto r2 = Clock::now();
    std::string error;
    vtkNew<vtkGBufferEXRWriter> writer;
    writer->SetFileName((this->Scratch + "/first.exr").c_str());
    Fresh fresh;
    WritePictureBesideEXR(
      image, exr ? writer.Get() : nullptr, [&] { return WritePNG(image, png, png, error); },
      &fresh.Exr);
    const auto r3 = Clock::now();
    fresh.Ms = Ms(t0, r3);
    fresh.Render = Ms(r0, r1);
    fresh.Synthesis = scene.Pass->GetLastSynthesisTime();
    fresh.ReadBackWall = Ms(r1, r2);
    fresh.Png = Ms(r2, r3);
    fresh.Setup = scene.Pass->GetLastSetupTime();
    fresh.ReadBack = scene.Pass->GetLastReadBackTime();
    scene.Pass->ReleaseGraphicsResources(scene.Window);
    return fresh;
  }

  // What a user waits for once the file is read: a fresh window and pass,
  // the CPU setup, target allocation, synthesis, stylization (edges), the
  // first read-back into fresh memory, the PNG and the EXR written.
  double FirstFrame(const Model& m, vtkTable* rig, Row& row)
  {
    vtkNew<vtkImageData> image;
    const Fresh fresh = this->FreshPanorama(m, rig, true, true, true, image);
    row.FirstExr = fresh.Exr;
    row.FirstSetup = fresh.Setup;
    row.FirstReadBack = fresh.ReadBack;
    row.FloatExr = FloatPlanesExr(image, this->Scratch + "/float.exr");
    // The same G-buffers with each compression, the file cache warm: what
    // the choice costs in time and space.
    for (int c = vtkGBufferEXRWriter::NoCompression; c <= vtkGBufferEXRWriter::PIZ; ++c)
    {
      const std::string path = this->Scratch + "/compression.exr";
      vtkNew<vtkGBufferEXRWriter> again;
      again->SetInputData(image);
      again->SetFileName(path.c_str());
      again->SetCompression(c);
      const auto c0 = Clock::now();
      again->Write();
      row.ExrMs[c] = Ms(c0, Clock::now());
      row.ExrMB[c] = vtksys::SystemTools::FileLength(path) / 1e6;
    }
    return fresh.Ms;
  }

  // The obvious alternative to vtkGBufferEXRWriter, as the CLI wrote it
  // before issue 13: every value through GetComponent into 12 new float32
  // planes, ZIP in one thread. Returns its time (ms).
  static double FloatPlanesExr(vtkImageData* image, const std::string& path)
  {
    const auto t0 = Clock::now();
    int dims[3];
    image->GetDimensions(dims);
    const int W = dims[0], H = dims[1];
    const std::pair<const char*, int> sources[] = { { "Color", 0 }, { "Color", 1 }, { "Color", 2 },
      { "Color", 3 }, { "WorldPosition", 0 }, { "WorldPosition", 1 }, { "WorldPosition", 2 },
      { "Normal", 0 }, { "Normal", 1 }, { "Normal", 2 }, { "Depth", 0 }, { "CameraId", 0 } };
    const char* names[] = { "R", "G", "B", "A", "P.x", "P.y", "P.z", "N.x", "N.y", "N.z", "Z",
      "CameraId" };
    std::vector<std::vector<float>> planes;
    Imf::Header header(W, H);
    header.compression() = Imf::ZIP_COMPRESSION;
    Imf::FrameBuffer fb;
    for (int c = 0; c < 12; ++c)
    {
      vtkDataArray* a = image->GetPointData()->GetArray(sources[c].first);
      const float scale = c < 4 ? 1 / 255.f : 1.f;
      std::vector<float> plane(static_cast<std::size_t>(W) * H);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          plane[static_cast<std::size_t>(y) * W + x] =
            static_cast<float>(
              a->GetComponent(static_cast<vtkIdType>(H - 1 - y) * W + x, sources[c].second)) *
            scale;
      planes.push_back(std::move(plane));
      header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
      fb.insert(names[c],
        Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(planes.back().data()), sizeof(float),
          sizeof(float) * W));
    }
    {
      Imf::OutputFile file(path.c_str(), header, 0);
      file.setFrameBuffer(fb);
      file.writePixels(H);
    }
    return Ms(t0, Clock::now());
  }

  // A fresh panorama written as a PNG alone, the job stock VTK's first
  // panorama does: `gbuffers` off is the CLI's `panorama -o OUT.png`.
  double FirstPicture(const Model& m, vtkTable* rig, bool gbuffers, Row* stages = nullptr)
  {
    vtkNew<vtkImageData> image;
    const Fresh fresh = this->FreshPanorama(m, rig, gbuffers, false, false, image);
    if (stages)
    {
      stages->FirstRender = fresh.Render;
      stages->FirstPictureSetup = fresh.Setup;
      stages->FirstSynthesis = fresh.Synthesis;
      stages->FirstPictureReadBack = fresh.ReadBackWall;
      stages->FirstPng = fresh.Png;
      EncoderComparison(image, *stages);
    }
    return fresh.Ms;
  }

  // The PNG encoders alone on one panorama, in memory: ours against
  // vtkPNGWriter with its defaults (what stock VTK writes).
  void EncoderComparison(vtkImageData* image, Row& row)
  {
    std::vector<double> ours, stock;
    for (int i = 0; i < std::max(3, this->Repeat / 3); ++i)
    {
      vtkNew<vtkUrbanLensPNGWriter> a;
      a->SetInputData(image);
      a->WriteToMemoryOn();
      const auto t0 = Clock::now();
      a->Write();
      ours.push_back(Ms(t0, Clock::now()));
      row.PngOursMB = a->GetResult() ? a->GetResult()->GetNumberOfValues() / 1e6 : NAN;
      vtkNew<vtkPNGWriter> b;
      b->SetInputData(image);
      b->WriteToMemoryOn();
      const auto t1 = Clock::now();
      b->Write();
      stock.push_back(Ms(t1, Clock::now()));
      row.PngVtkMB = b->GetResult() ? b->GetResult()->GetNumberOfValues() / 1e6 : NAN;
    }
    row.PngOurs = Median(ours);
    row.PngVtk = Median(stock);
  }

  // Stock VTK's first panorama (fresh window, no multisampling, like ours)
  // and its PNG, written by vtkPNGWriter as a stock VTK program would.
  double StockFirst(const Model& m, vtkTable* rig, int H, double* pngMs)
  {
    const std::string png = this->Scratch + "/stock.png";
    const auto t0 = Clock::now();
    StockScene scene(m.Geometry);
    vtkSmartPointer<vtkImageData> image = StockPanorama(scene, rig, H);
    const auto t1 = Clock::now();
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(png.c_str());
    writer->Write();
    const auto t2 = Clock::now();
    *pngMs = Ms(t1, t2);
    return Ms(t0, t2);
  }

  // panorama --all: every building of `m` after the other through one
  // pass (a new rig each, the whole city's geometry), each read back;
  // the targets kept while they fit, or made anew at each size. Returns
  // the whole batch's wall time (ms); `buildings` gets their number.
  double Batch(const Model& m, bool keepTargets, int maxSide, int& buildings)
  {
    OursScene scene(m.Geometry, nullptr);
    scene.Pass->SetKeepTargets(keepTargets);
    vtkDataArray* index = vtkDataArray::SafeDownCast(m.Facades->GetColumnByName("BuildingIndex"));
    buildings = 0;
    for (vtkIdType r = 0; index && r < index->GetNumberOfTuples(); ++r)
      buildings = std::max(buildings, static_cast<int>(index->GetTuple1(r)) + 1);
    vtkNew<vtkImageData> image;
    const auto t0 = Clock::now();
    for (int b = 0; b < buildings; ++b)
    {
      vtkNew<vtkMCOPCameraRig> rig;
      rig->SetInputData(m.Facades);
      rig->SetBuildingIndex(b);
      rig->SetMaximumSize(maxSide);
      rig->Update();
      scene.Pass->SetCameraRig(rig->GetOutput());
      scene.Window->Render();
      scene.Pass->ReadBack(vtkOpenGLRenderWindow::SafeDownCast(scene.Window), image);
    }
    const double ms = Ms(t0, Clock::now());
    scene.Pass->ReleaseGraphicsResources(scene.Window);
    return ms;
  }

  // One camera, the same geometry, the same pixel count.
  double Single(const Model& m, int W, int H)
  {
    StockScene scene(m.Geometry);
    vtkRenderWindow* window = scene.Window;
    window->SetSize(W, H);
    scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
    scene.Renderer->ResetCamera();
    window->Render();
    std::vector<double> t;
    for (int i = 0; i < this->Repeat; ++i)
    {
      auto t0 = Clock::now();
      window->Render();
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      grab->Update();
      t.push_back(Ms(t0, Clock::now()));
    }
    return Median(t);
  }

  Row Measure(const Model& m, double pixels, bool stock, const std::string& label)
  {
    Row row;
    row.Model = label;
    vtkSmartPointer<vtkTable> rig = RigFor(m, pixels, 16384);
    // First frames before the warm runs, each in fresh windows.
    row.FirstFrame = this->FirstFrame(m, rig, row);
    row.FirstPictureGBuffers = this->FirstPicture(m, rig, true);
    row.FirstPicture = this->FirstPicture(m, rig, false, &row);
    this->Ours(m, rig, row);
    if (this->OursOnly)
      return row;
    row.StockFirst = this->StockFirst(m, rig, row.Height, &row.StockFirstPng);
    if (stock)
    {
      row.Stock = this->Stock(m, rig, row.Height, true, &row.StockCold);
      row.StockNoAA = this->Stock(m, rig, row.Height, false);
    }
    row.Single = this->Single(m, row.Width, row.Height);
    Row one;
    this->Ours(m, OneCameraRig(m.Geometry, row.Width, row.Height), one);
    row.OneCamera = one.Total;
    row.OneCameraCovered = one.Covered;
    row.OneCameraSynthesis = one.Synthesis;
    return row;
  }
};

// Reader throughput and peak memory, each measurement in a fresh process.
struct ReadResult
{
  double Ms = NAN, WarmMs = NAN;
  long PeakKB = 0;
  bool Ok = false;
};

ReadResult ReadInChild(
  const std::string& self, const std::string& which, const std::string& file, bool once = false)
{
  ReadResult r;
  int fd[2];
  if (::pipe(fd) != 0)
    return r;
  const pid_t pid = ::fork();
  if (pid == 0)
  {
    ::dup2(fd[1], 1);
    ::close(fd[0]);
    if (once)
      ::execl(self.c_str(), self.c_str(), "bench-read", which.c_str(), file.c_str(), "once",
        static_cast<char*>(nullptr));
    else
      ::execl(self.c_str(), self.c_str(), "bench-read", which.c_str(), file.c_str(),
        static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fd[1]);
  std::string text;
  char buf[256];
  ssize_t n;
  while ((n = ::read(fd[0], buf, sizeof(buf))) > 0)
    text.append(buf, static_cast<std::size_t>(n));
  ::close(fd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.Ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  std::istringstream in(text);
  in >> r.Ms >> r.WarmMs >> r.PeakKB;
  return r;
}

// Writes a CityGML file of at least `bytes` made of the source's
// cityObjectMembers repeated, every gml:id (and xlink:href to one) given a
// per-copy prefix so that ids stay unique; returns its path ("" on failure).
std::string BigReplicatedFile(const std::string& source, double bytes)
{
  std::ifstream in(source, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const std::size_t a = text.find("<cityObjectMember");
  const std::string close = "</cityObjectMember>";
  const std::size_t b = text.rfind(close);
  if (a == std::string::npos || b == std::string::npos)
    return "";
  const std::string head = text.substr(0, a), body = text.substr(a, b + close.size() - a),
                    tail = text.substr(b + close.size());
  char name[] = "/tmp/urbanlens-bench-big-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0)
    return "";
  ::close(fd);
  std::ofstream out(name, std::ios::binary);
  out << head;
  double written = static_cast<double>(head.size());
  for (int k = 0; written < bytes; ++k)
  {
    std::string copy;
    copy.reserve(body.size() + body.size() / 20);
    const std::string prefix = "r" + std::to_string(k) + "_";
    for (std::size_t i = 0; i < body.size();)
    {
      if (body.compare(i, 8, "gml:id=\"") == 0)
      {
        copy += "gml:id=\"" + prefix;
        i += 8;
      }
      else if (body.compare(i, 7, "href=\"#") == 0)
      {
        copy += "href=\"#" + prefix;
        i += 7;
      }
      else
        copy += body[i++];
    }
    out << copy;
    written += static_cast<double>(copy.size());
  }
  out << tail;
  return out ? std::string(name) : std::string();
}

std::string CpuName()
{
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0)
      return line.substr(line.find(':') + 2);
  return "unknown CPU";
}
}

// Child side of the reader measurement: prints "cold_ms warm_ms peak_kB":
// the first read in this process, the median of 5 more, and the growth of
// the resident set's high-water mark over the reads (reset before them).
namespace
{
long StatusKB(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0)
      return std::atol(line.c_str() + std::strlen(key));
  return 0;
}

bool ReadOnce(const std::string& which, const std::string& file)
{
  if (which == "urbanlens")
  {
    vtkNew<vtkCityGMLBuildingReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    return r->GetOutput()->GetNumberOfCells() > 0;
  }
  vtkNew<vtkCityGMLReader> r;
  r->SetFileName(file.c_str());
  r->SetLOD(2);
  r->Update();
  return r->GetOutput()->GetNumberOfCells() > 0; // VTK's reader knows no CityGML 3.0
}

int RunBenchRead(const std::vector<std::string>& args)
{
  // A third argument "once": the cold read only (big files).
  if (args.size() < 2 || args.size() > 3 || (args[0] != "urbanlens" && args[0] != "vtk") ||
    (args.size() == 3 && args[2] != "once"))
    return ExitUsage;
  const bool once = args.size() == 3;
  {
    std::ofstream clear("/proc/self/clear_refs");
    clear << "5"; // resets VmHWM to the current resident set
  }
  const long before = StatusKB("VmRSS:");
  auto t0 = Clock::now();
  if (!ReadOnce(args[0], args[1]))
    return ExitBadInput;
  const double cold = Ms(t0, Clock::now());
  const long peak = StatusKB("VmHWM:") - before;
  std::vector<double> warm;
  for (int i = 0; i < (once ? 0 : 5); ++i)
  {
    auto t1 = Clock::now();
    ReadOnce(args[0], args[1]);
    warm.push_back(Ms(t1, Clock::now()));
  }
  if (once)
    warm.push_back(cold);
  std::cout << cold << " " << Median(warm) << " " << peak << "\n";
  return ExitOk;
}

struct BenchOptions
{
  bool Json = false, Quick = false, OursOnly = false;
  std::string Markdown, Only;
  int Repeat = 9;
};

int RunBench(const BenchOptions& options, const std::string& self)
{
  const bool json = options.Json, quick = options.Quick, oursOnly = options.OursOnly;
  const std::string markdown = options.Markdown, only = options.Only;
  const int repeat = options.Repeat;
  std::string dataDir = URBANLENS_SOURCE_DATA_DIR;
  if (const char* d = std::getenv("URBANLENS_DATA"))
    dataDir = d;
  const std::string data = dataDir + "/";
  // --only: the rows whose model or file name contains TEXT (profiling one
  // case without the rest of the run).
  // Every row asks, so a TEXT that no row has is found whatever rows exist.
  bool anyWanted = false;
  auto wanted = [&only, &anyWanted](const std::string& name) {
    const bool yes = only.empty() || name.find(only) != std::string::npos;
    anyWanted = anyWanted || yes;
    return yes;
  };
  Bench bench;
  bench.Repeat = repeat;
  bench.OursOnly = oursOnly;
  char scratch[] = "/tmp/urbanlens-bench-XXXXXX";
  if (!::mkdtemp(scratch))
  {
    std::cerr << "urbanlens: error: cannot create a scratch folder in /tmp: "
              << std::strerror(errno) << "\n";
    return ExitFailure;
  }
  bench.Scratch = scratch;
  // The first frames' files go when the run ends, however it ends here.
  struct RemoveScratch
  {
    std::string Dir;
    // The whole folder, whatever the runs wrote into it.
    ~RemoveScratch() { vtksys::SystemTools::RemoveADirectory(this->Dir); }
  } removeScratch{ scratch };
  std::vector<Row> table1, scaling, pixelRows;

  std::cerr << "urbanlens bench: preparing models\n";
  std::vector<Model> models = {
    FromFile("SIG3D house", data + "Building_LOD2-EPSG25832.gml", "", false),
    FromFile("80-wall round", data + "LoD2_32_330_5731_1_NW.gml", "", false),
    FromFile("Berlin, most walls", data + "berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c", false),
    FromFile("Berlin, all 61 as one block", data + "berlin_open_data_sample_data.citygml", "", true)
  };
  const std::vector<double> sizes =
    quick ? std::vector<double>{ 1.07e6 } : std::vector<double>{ 1.07e6, 5.5e6 };
  for (const Model& m : models)
  {
    if (!m.Geometry)
      return ExitBadInput;
    for (double px : sizes)
    {
      if (!wanted(m.Name))
        continue;
      std::cerr << "urbanlens bench: " << m.Name << " at " << px / 1e6 << " MP\n";
      table1.push_back(bench.Measure(m, px, true, m.Name));
    }
  }
  const std::vector<int> towers =
    quick ? std::vector<int>{ 5, 40, 160 } : std::vector<int>{ 5, 20, 40, 80, 160, 320, 600 };
  for (int n : towers)
  {
    if (!wanted("tower, " + std::to_string(n) + " walls"))
      continue;
    std::cerr << "urbanlens bench: tower of " << n << " walls\n";
    scaling.push_back(bench.Measure(
      Tower(n), 1.07e6, n <= 320 || !quick, "tower, " + std::to_string(n) + " walls"));
  }
  for (double px :
    quick ? std::vector<double>{ 0.25e6, 1e6 } : std::vector<double>{ 0.25e6, 1e6, 4e6, 8e6 })
  {
    if (wanted(models[2].Name))
      pixelRows.push_back(bench.Measure(models[2], px, false, models[2].Name));
  }

  // Building after building (panorama --all): targets kept against made
  // anew, alternating so that neither gets the warmer machine.
  struct BatchRow
  {
    int Buildings = 0;
    double Kept = NAN, Remade = NAN;
  } batch;
  if (wanted(models[3].Name) && models[3].Geometry)
  {
    std::cerr << "urbanlens bench: building after building\n";
    std::vector<double> kept, remade;
    int warm = 0;
    bench.Batch(models[3], true, 2048, warm); // shaders compiled, caches warm
    for (int i = 0; i < std::max(1, bench.Repeat / 4); ++i)
    {
      remade.push_back(bench.Batch(models[3], false, 2048, batch.Buildings));
      kept.push_back(bench.Batch(models[3], true, 2048, batch.Buildings));
    }
    batch.Kept = Median(kept);
    batch.Remade = Median(remade);
  }

  struct ReaderRow
  {
    std::string File;
    double MB;
    ReadResult Ours, Vtk;
  };
  std::vector<ReaderRow> readers;
  int bigReaderRow = -1;
  for (const char* f :
    { "berlin_open_data_sample_data.citygml", "lod2_buildings_v3.gml", "LoD2_32_330_5731_1_NW.gml",
      "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "CityGML_v2.gml",
      "Building_LOD2-EPSG25832.gml", "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml" })
  {
    if (!wanted(f))
      continue;
    std::cerr << "urbanlens bench: reading " << f << "\n";
    struct stat st;
    ::stat((data + f).c_str(), &st);
    ReaderRow r{ f, st.st_size / 1.0e6, {}, {} };
    std::vector<double> a, b, aw, bw;
    for (int i = 0; i < repeat; ++i)
    {
      r.Ours = ReadInChild(self, "urbanlens", data + f);
      r.Vtk = ReadInChild(self, "vtk", data + f);
      a.push_back(r.Ours.Ms);
      b.push_back(r.Vtk.Ms);
      aw.push_back(r.Ours.WarmMs);
      bw.push_back(r.Vtk.WarmMs);
    }
    r.Ours.Ms = Median(a);
    r.Vtk.Ms = Median(b);
    r.Ours.WarmMs = Median(aw);
    r.Vtk.WarmMs = Median(bw);
    readers.push_back(r);
  }

  // The big-file row: the Berlin district replicated (unique ids) to over
  // 200 MB in a temporary file; one cold read each, in fresh processes.
  if (!quick && wanted("big"))
  {
    const std::string big = BigReplicatedFile(data + "berlin_open_data_sample_data.citygml", 200e6);
    if (!big.empty())
    {
      std::cerr << "urbanlens bench: reading " << big << "\n";
      struct stat st;
      ::stat(big.c_str(), &st);
      ReaderRow r{ "berlin x" + std::to_string(static_cast<long long>(st.st_size / 932125)) +
          " (replicated, unique ids; cold reads)",
        st.st_size / 1.0e6, {}, {} };
      r.Ours = ReadInChild(self, "urbanlens", big, true);
      r.Vtk = ReadInChild(self, "vtk", big, true);
      readers.push_back(r);
      bigReaderRow = static_cast<int>(readers.size()) - 1;
      std::remove(big.c_str());
    }
  }

  std::vector<CityBenchRow> cityRows;
  std::vector<CityWeightsRow> cityWeights;
  if (!BenchCity(dataDir, repeat, quick, wanted, cityRows, cityWeights))
    return ExitBadInput;
  RingBench rings;
  if (!BenchRings(dataDir, scratch, self, repeat, quick, wanted, rings))
    return ExitBadInput;

  if (!anyWanted)
  {
    std::cerr << "urbanlens: error: bench: --only '" << only
              << "' matches no row (models such as 'SIG3D house', 'tower, 40 walls', "
                 "'CityGML_v2.gml', 'Berlin district')\n";
    return ExitUsage;
  }

  // ---- Report.
  std::ostringstream md;
  char date[64];
  std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  md
    << "# UrbanLens benchmarks\n\n"
    << "Produced by `./build/bin/urbanlens bench" << (quick ? " --quick" : "")
    << (only.empty() ? "" : " --only '" + only + "'") << (oursOnly ? " --ours-only" : "")
    << (repeat != 9 ? " --repeat " + std::to_string(repeat) : "") << (json ? " --json" : "")
    << (markdown.empty() ? "" : " --markdown " + markdown) << "`"
    << " on " << date << ".\n\n"
    << "Machine: " << CpuName() << ", " << ::sysconf(_SC_NPROCESSORS_ONLN)
    << " cores; renderer: " << bench.Renderer << "; huge pages for large allocations: "
    << (vtkUrbanLensHugePages::MallocGivesHugePages() ? "on" : "off")
    << " (kernel: " << vtkUrbanLensHugePages::KernelSetting()
    << "; on through bin/urbanlens's launcher, for ours and stock VTK alike). Every time is the "
       "median of "
    << repeat
    << " runs after a warm-up run (the stock columns, a second or more each at hundreds of "
       "cameras: of "
    << std::max(1, repeat / 2) << "), all measured in this one run.\n\n"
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
  auto stageTable = [&md](const std::vector<Row>& rows) {
    md << "| model | vertices | drawn triangles | cameras | pixels | covered % | setup ms | "
          "synthesis ms | "
          "stylization ms, edges / XDoG | read-back ms | total ms "
          "|\n|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows)
      md << "| " << r.Model << " | " << r.Vertices << " | " << r.Triangles << " | " << r.Cameras
         << " | " << r.Width << "x" << r.Height << " (" << Fixed(r.Pixels / 1e6, 2) << " MP) | "
         << Fixed(100 * r.Covered, 0) << " | " << Fixed(r.Setup) << " | " << Fixed(r.Synthesis, 2)
         << " | " << Fixed(r.Stylization, 2) << " / " << Fixed(r.StylizationXDoG, 2) << " | "
         << Fixed(r.ReadBack) << " | " << Fixed(r.Total) << " |\n";
  };
  // What a user waits for: the first frame, files written, against stock
  // VTK's first panorama in the same run.
  auto firstTable = [&md](const std::vector<Row>& rows) {
    md << "\n| model | cameras | pixels | first PNG ms (ours) | the same with G-buffers | "
          "stock first PNG ms | stock/ours, PNG | first frame ms (ours: PNG + edges + EXR) | "
          "EXR ms (beside the PNG) | EXR as 12 float planes, 1 thread ms | stock first/ours, PNG + "
          "EXR "
          "|\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows)
      md << "| " << r.Model << " | " << r.Cameras << " | " << Fixed(r.Pixels / 1e6, 2) << " MP | "
         << Fixed(r.FirstPicture) << " | " << Fixed(r.FirstPictureGBuffers) << " | "
         << Fixed(r.StockFirst) << " | " << Fixed(r.StockFirst / r.FirstPicture, 2) << " | "
         << Fixed(r.FirstFrame) << " | " << Fixed(r.FirstExr) << " | " << Fixed(r.FloatExr) << " | "
         << Fixed(r.StockFirst / r.FirstFrame, 2) << " |\n";
    md << "\n| model | cameras | pixels | first PNG: context + VTK's first render ms | setup ms | "
          "synthesis ms | read-back ms | PNG encoded + written ms | stock first PNG: panorama ms | "
          "its vtkPNGWriter ms | PNG encoding alone: ours ms (MB) | vtkPNGWriter ms (MB) | "
          "vtkPNGWriter/ours |\n|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Row& r : rows)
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
    for (const Row& r : rows)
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
  auto baselineTable = [&md, &perCovered](const std::vector<Row>& rows) {
    md << "\n| model | cameras | pixels | total ms | stock ms | stock no-MSAA ms | single ms | "
          "ours 1-camera ms | "
          "1-camera covered % | stock/ours | stock no-MSAA/ours | ours/1-camera | ours/single | "
          "cold: setup + "
          "total ms | cold: stock ms | cold: stock/ours | synthesis ns per covered pixel, ours | "
          "the same, 1-camera |\n"
          "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:"
          "|\n";
    for (const Row& r : rows)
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
  stageTable(table1);
  firstTable(table1);
  md << "\nPaper (GTX 580): 22.7k vertices, 11 cameras, 5.58 MP: synthesis 1.45 ms, read-back "
        "262.75 ms, "
        "total 669.95 ms; 1.1M vertices, 49 cameras: synthesis 10.16 ms (Pasewaldt et al. 2013, "
        "Table 1).\n";
  baselineTable(table1);
  md << "\n## Scaling with the number of cameras (generated round towers, ~1 MP)\n\n";
  stageTable(scaling);
  firstTable(scaling);
  baselineTable(scaling);
  if (scaling.size() >= 2)
  {
    // Every tower fills its panorama alike (one wall per camera, all of
    // the same size): the cost at equal coverage against the camera count.
    const Row& a = scaling.front();
    const Row& b = scaling.back();
    md << "\nFrom " << a.Cameras << " to " << b.Cameras << " cameras (x"
       << Fixed(double(b.Cameras) / a.Cameras, 0) << ", coverage " << Fixed(100 * a.Covered, 0)
       << " % and " << Fixed(100 * b.Covered, 0) << " %) the total grows x"
       << Fixed(b.Total / a.Total, 2) << " and the synthesis x"
       << Fixed(b.Synthesis / a.Synthesis, 2) << ".\n";
  }
  md << "\n## Scaling with the number of pixels (" << models[2].Name << ")\n\n";
  stageTable(pixelRows);
  firstTable(pixelRows);
  baselineTable(pixelRows);
  md << "\n## Building after building (panorama --all)\n\n"
     << "Every building of the Berlin district in turn through one pass (its own rig, `--max-size` "
        "2048, rows "
        "layout, the district's geometry, each panorama read back), with the render targets kept "
        "while the "
        "next panorama fits them (vtkPanoramaPass::KeepTargets, the default) and made anew at "
        "every size (the "
        "baseline); median of alternating runs after a warm-up.\n\n"
     << "| buildings | targets kept ms | made anew ms | anew/kept |\n|---:|---:|---:|---:|\n"
     << "| " << batch.Buildings << " | " << Fixed(batch.Kept) << " | " << Fixed(batch.Remade)
     << " | " << Fixed(batch.Remade / batch.Kept, 2) << " |\n";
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
  for (const ReaderRow& r : readers)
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
  for (const std::vector<Row>* rows : { &table1, &scaling })
    for (const Row& r : *rows)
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
  for (const std::vector<Row>* rows : { &table1, &scaling, &pixelRows })
    for (const Row& r : *rows)
      if (std::isfinite(r.StockFirst))
      {
        // The issue's goal: ours with every file written (PNG, EXR, edge
        // style) against stock's PNG; and the same job as stock's, a PNG.
        firstGoal.Add(r.StockFirst > r.FirstFrame);
        pictureGoal.Add(r.StockFirst > r.FirstPicture);
        if (r.Cameras >= 40 && r.Pixels >= 4e6)
        {
          firstBigGoal.Add(r.StockFirst / r.FirstFrame >= 3);
          pictureBigGoal.Add(r.StockFirst / r.FirstPicture >= 3);
        }
      }
  for (const ReaderRow& r : readers)
  {
    if (r.Vtk.Ok)
      readerGoal.Add(r.Vtk.WarmMs / r.Ours.WarmMs >= 2);
    if (r.MB > 0.5)
      memoryGoal.Add(r.Ours.PeakKB / 1024.0 / r.MB <= 5);
  }
  urbanlens::Goal bigGoal;
  if (bigReaderRow >= 0)
  {
    const ReaderRow& r = readers[bigReaderRow];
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

  CityBenchMarkdown(md, cityRows, cityWeights);
  RingBenchMarkdown(md, rings);

  if (json)
  {
    JsonWriter w(std::cout);
    w.BeginArray();
    CityBenchJson(w, cityRows, cityWeights);
    RingBenchJson(w, rings);
    for (const std::vector<Row>* rows : { &table1, &scaling, &pixelRows })
      for (const Row& r : *rows)
      {
        w.BeginObject()
          .Value("model", r.Model)
          .Value("vertices", r.Vertices)
          .Value("covered", r.Covered)
          .Value("one_camera_covered", r.OneCameraCovered)
          .Value("drawn_triangles", r.Triangles)
          .Value("cameras", r.Cameras)
          .Value("pixels", r.Pixels)
          .Value("setup_ms", r.Setup)
          .Value("synthesis_ms", r.Synthesis)
          .Value("stylization_ms", r.Stylization)
          .Value("stylization_xdog_ms", r.StylizationXDoG)
          .Value("readback_ms", r.ReadBack)
          .Value("total_ms", r.Total)
          .Value("stock_ms", r.Stock)
          .Value("stock_no_msaa_ms", r.StockNoAA)
          .Value("single_ms", r.Single)
          .Value("one_camera_ms", r.OneCamera)
          .Value("stock_cold_ms", r.StockCold)
          .Value("first_frame_ms", r.FirstFrame)
          .Value("first_frame_exr_ms", r.FirstExr)
          .Value("exr_float_planes_ms", r.FloatExr)
          .Value("stock_first_ms", r.StockFirst)
          .Value("first_png_ms", r.FirstPicture)
          .Value("first_png_gbuffers_ms", r.FirstPictureGBuffers)
          .Value("first_png_render_ms", r.FirstRender)
          .Value("first_png_setup_ms", r.FirstPictureSetup)
          .Value("first_png_readback_ms", r.FirstPictureReadBack)
          .Value("first_png_write_ms", r.FirstPng)
          .Value("stock_first_png_write_ms", r.StockFirstPng)
          .Value("png_encode_ours_ms", r.PngOurs)
          .Value("png_encode_vtk_ms", r.PngVtk)
          .Value("first_setup_ms", r.FirstSetup)
          .Value("first_readback_ms", r.FirstReadBack)
          .Value("scene_build_rtree_ms", r.BuildIndexed)
          .Value("scene_build_every_triangle_ms", r.BuildBrute)
          .Value("scene_build_every_pixel_ms", r.BuildPerPixel);
        w.BeginObject("exr_by_compression");
        for (int c = vtkGBufferEXRWriter::NoCompression; c <= vtkGBufferEXRWriter::PIZ; ++c)
          w.BeginObject(vtkGBufferEXRWriter::GetCompressionName(c))
            .Value("ms", r.ExrMs[c])
            .Value("mb", r.ExrMB[c])
            .EndObject();
        w.EndObject().Value("one_camera_synthesis_ms", r.OneCameraSynthesis).EndObject();
      }
    if (batch.Buildings > 0)
      w.BeginObject()
        .Value("model", "building after building")
        .Value("buildings", batch.Buildings)
        .Value("targets_kept_ms", batch.Kept)
        .Value("targets_made_anew_ms", batch.Remade)
        .EndObject();
    w.EndArray();
    w.Finish();
  }
  else
  {
    std::cout << md.str();
  }
  std::string error;
  if (!markdown.empty() && !WriteTextAtomically(markdown, md.str(), error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return ExitFailure;
  }
  return ExitOk;
}
}

Command AddBenchCommand(CLI::App& cli)
{
  auto options = std::make_shared<BenchOptions>();
  CLI::App* app = NewCommand(cli, "bench", "benchmarks of the panorama, its scaling and the reader",
    "Panorama stages (the paper's Table 1) against stock VTK (one render per\n"
    "facade) and a single-camera render; scaling with cameras and pixels; the\n"
    "reader against VTK's vtkCityGMLReader. Data from the source tree's Data/\n"
    "(or $URBANLENS_DATA). See Documentation/benchmarks.md.");
  app->add_flag("--quick", options->Quick, "one size per model");
  app->add_option("--repeat", options->Repeat, "repetitions per measurement (default 9)")
    ->type_name("N")
    ->check(CLI::Range(1, 1000));
  app->add_option("--only", options->Only, "only the rows whose model or file name contains TEXT")
    ->type_name("TEXT");
  app->add_flag("--ours-only", options->OursOnly, "leave out the stock VTK comparisons");
  app->add_flag("--json", options->Json, "the tables as JSON on stdout");
  app
    ->add_option("--markdown", options->Markdown,
      "the tables as Markdown, written only where named (Documentation/benchmarks.md is "
      "regenerated whole by scripts/bench.sh)")
    ->type_name("FILE.md");
  return { app,
    [options](const Ranks&) {
      // Refused before the minutes of measuring, not when writing them.
      if (std::string error;
          !CheckOutputs({ { "--markdown", options->Markdown } }, { { ".md" } }, error))
      {
        std::cerr << "urbanlens: error: " << error << "\n";
        return static_cast<int>(ExitUsage);
      }
      return RunBench(*options, "/proc/self/exe");
    },
    true };
}

Command AddBenchReadCommand(CLI::App& cli)
{
  // Internal: one reader measurement in a fresh process (bench runs it).
  auto args = std::make_shared<std::vector<std::string>>();
  CLI::App* app = NewCommand(cli, "bench-read", "");
  app->group(""); // hidden from the help
  app->add_option("ARGS", *args, "urbanlens|vtk FILE [once]")->expected(-1);
  return { app, [args](const Ranks&) { return RunBenchRead(*args); }, false };
}
