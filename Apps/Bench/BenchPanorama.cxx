// SPDX-License-Identifier: BSD-3-Clause
#include "BenchPanorama.h"

#include "BenchmarkStatistics.h"
#include "OutputFiles.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPNGWriter.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaSceneBuilder.h"
#include "vtkPanoramaStylization.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensPNGWriter.h"
#include "vtkWindowToImageFilter.h"
#include "vtk_glew.h"
#include "vtksys/SystemTools.hxx"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfOutputFile.h>

#include <algorithm>
#include <vector>

namespace urbanlens
{
namespace bench
{
namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Median;
using urbanlens::Ms;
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

namespace
{
// Stock VTK's panorama: one orthographic render per façade, grabbed and
// appended.
vtkSmartPointer<vtkImageData> StockPanorama(StockScene& scene, vtkTable* rig, int H)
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

// The obvious alternative to vtkGBufferEXRWriter, as the CLI wrote it
// before issue 13: every value through GetComponent into 12 new float32
// planes, ZIP in one thread. Returns its time (ms).
double FloatPlanesExr(vtkImageData* image, const std::string& path)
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
}

PanoramaRunner::PanoramaRunner()
{
  this->Window->SetOffScreenRendering(true);
  this->Window->SetSize(64, 64);
  this->Window->Render();
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  this->RendererName = std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?");
}

// Ours: vtkPanoramaPass in a persistent renderer; warm runs reuse the
// uploaded geometry, as an application re-rendering the overview does.
void PanoramaRunner::Ours(const Model& m, vtkTable* rig, PanoramaRow& row)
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

// Stock VTK, warm median; `cold` gets the first run (uploads included).
double PanoramaRunner::Stock(
  const Model& m, vtkTable* rig, int H, bool defaultMultisampling, double* cold)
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
PanoramaRunner::Fresh PanoramaRunner::FreshPanorama(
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
double PanoramaRunner::FirstFrame(const Model& m, vtkTable* rig, PanoramaRow& row)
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

// A fresh panorama written as a PNG alone, the job stock VTK's first
// panorama does: `gbuffers` off is the CLI's `panorama -o OUT.png`.
double PanoramaRunner::FirstPicture(
  const Model& m, vtkTable* rig, bool gbuffers, PanoramaRow* stages)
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
void PanoramaRunner::EncoderComparison(vtkImageData* image, PanoramaRow& row)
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
double PanoramaRunner::StockFirst(const Model& m, vtkTable* rig, int H, double* pngMs)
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

double PanoramaRunner::Batch(const Model& m, bool keepTargets, int maxSide, int& buildings)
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
double PanoramaRunner::Single(const Model& m, int W, int H)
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

PanoramaRow PanoramaRunner::Measure(
  const Model& m, double pixels, bool stock, const std::string& label)
{
  PanoramaRow row;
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
  PanoramaRow one;
  this->Ours(m, OneCameraRig(m.Geometry, row.Width, row.Height), one);
  row.OneCamera = one.Total;
  row.OneCameraCovered = one.Covered;
  row.OneCameraSynthesis = one.Synthesis;
  return row;
}
}
}
