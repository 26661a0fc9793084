// SPDX-License-Identifier: BSD-3-Clause
// The multi-style pass on real data: GPU weights against the CPU weights at
// ray-cast hits (an oracle independent of the rasteriser), regression
// images of the paper's figures, and a half-hidden line that fades.
//
// Baselines live in ../Data/Baseline; URBANLENS_UPDATE_BASELINES=1 rewrites
// them and skips the comparison (look at every image you write).
#include "FocusZones.h"
#include "vtkBuildingStyleGeometry.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCityViewLegend.h"
#include "vtkCreaseLines.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMultiStylePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellLocator.h"
#include "vtkCubeSource.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericCell.h"
#include "vtkIntArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightKit.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkTesting.h"
#include "vtkTriangle.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <vector>

namespace
{
const char* BerlinFile = "berlin_open_data_sample_data.citygml";
// The Berlin building the figures focus on, and a far one for the landmark.
const char* FocusId = "BLDG_0003000e002837ee";
const char* SecondFocusId = "BLDG_0003000f001c079c";

struct CityScene
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkCityGMLTriangulator> Triangles;
  vtkNew<vtkCityView> View;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;

  explicit CityScene(const std::string& file, int w = 640, int h = 480)
  {
    this->Reader->SetFileName((std::string(URBANLENS_DATA_DIR) + "/" + file).c_str());
    this->Triangles->SetInputConnection(this->Reader->GetOutputPort());
    this->View->SetInputConnection(this->Triangles->GetOutputPort());
    this->Window->SetOffScreenRendering(true);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(w, h);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->View->Install(this->Renderer);
    this->Triangles->Update();
  }
  vtkFocusStyleWeights* Weights() { return this->View->GetWeights(); }
  vtkMultiStylePass* Pass() { return this->View->GetPass(); }
  // An oblique view from the south-west, the whole district in view.
  void Look(double azimuth = -35.0, double elevation = 40.0, bool parallel = false)
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    c->SetParallelProjection(parallel);
    this->Renderer->ResetCamera();
    c->SetViewUp(0, 0, 1);
    double b[6];
    this->Triangles->GetOutput()->GetBounds(b);
    const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    c->SetFocalPoint(centre);
    c->SetPosition(centre[0], centre[1] - 1.0, centre[2]);
    c->Azimuth(azimuth);
    c->Elevation(elevation);
    c->OrthogonalizeViewUp();
    this->Renderer->ResetCamera();
    c->Zoom(1.3);
    this->Renderer->ResetCameraClippingRange();
  }
  std::string BuildingIdOf(int b)
  {
    auto* ids = vtkStringArray::SafeDownCast(
      this->Triangles->GetOutput()->GetFieldData()->GetAbstractArray("BuildingIds"));
    return ids->GetValue(b);
  }
};

vtkSmartPointer<vtkUnsignedCharArray> Pixels(vtkRenderWindow* window)
{
  window->Render();
  auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
  const int* size = window->GetSize();
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
  return pixels;
}

void WriteWindowPNG(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> png;
  png->SetInputConnection(grab->GetOutputPort());
  png->SetFileName(path.c_str());
  png->Write();
}

void CompareWithBaseline(vtkRenderWindow* window, const std::string& name)
{
  window->Render();
  const std::string baseline = std::string(URBANLENS_BASELINE_DIR) + "/" + name + ".png";
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    WriteWindowPNG(window, baseline);
    GTEST_SKIP() << "baseline written: " << baseline;
  }
  const char* argv[] = { name.c_str(), "-V", baseline.c_str(), "-T", URBANLENS_TEMP_DIR };
  int argc = 5;
  EXPECT_EQ(vtkTesting::Test(argc, const_cast<char**>(argv), window, 10), vtkTesting::PASSED)
    << "compare " << URBANLENS_TEMP_DIR << "/" << name << ".png with " << baseline;
}

// Zone colours of the pass's zone view (red Phong, blue Gooch, yellow lines).
const double ZoneColour[3][3] = { { 0.86, 0.16, 0.14 }, { 0.18, 0.35, 0.85 },
  { 0.96, 0.84, 0.16 } };

struct Agreement
{
  int Hits = 0, Matches = 0;
  double WorstError = 0.0;
};

// The ray through the centre of pixel (x, y): its ends on the near and far planes.
void PixelRay(vtkRenderer* ren, int x, int y, double ends[2][3])
{
  for (int k = 0; k < 2; ++k)
  {
    double w[4];
    ren->SetDisplayPoint(x + 0.5, y + 0.5, k);
    ren->DisplayToWorld();
    ren->GetWorldPoint(w);
    for (int i = 0; i < 3; ++i)
      ends[k][i] = w[i] / w[3];
  }
}

// The largest difference of pixel (x, y) from the zone colours of weights w.
double ZoneColourError(vtkUnsignedCharArray* pixels, int width, int x, int y, const double w[3])
{
  double error = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    double expected = 0.0;
    for (int s = 0; s < 3; ++s)
      expected += w[s] * ZoneColour[s][c];
    error = std::max(error, std::abs(pixels->GetValue(3 * (y * width + x) + c) / 255.0 - expected));
  }
  return error;
}

// For a grid of pixels: the ray through the pixel centre hits a triangle
// (vtkCellLocator); the expected weights are those of the CPU at the hit
// point itself (Eq. 2 and 3 of its distances, or its building's row where
// that applies), not interpolated from the vertices; the pixel must show
// them in zone colours.
// The CPU's weights at a ray's hit point on cell `cellId`: its building's
// row where that applies, else Eq. 2 and 3 of the hit point's distances.
void ExpectedAtHit(vtkPolyData* weightedGeometry, vtkFocusStyleWeights* cpu, vtkIdType cellId,
  const double hit[3], double expected[3])
{
  auto* table =
    vtkFloatArray::SafeDownCast(weightedGeometry->GetFieldData()->GetArray("BuildingStyleWeights"));
  auto* cellBuilding =
    vtkIntArray::SafeDownCast(weightedGeometry->GetCellData()->GetArray("BuildingIndex"));
  const bool perBuilding = cpu->GetComposition() == vtkFocusStyleWeights::PerBuilding ||
    cpu->GetMetric() == vtkFocusStyleWeights::BuildingRank;
  const double* zones = cpu->GetEffectiveZones();
  const int b = cellBuilding->GetValue(cellId);
  if (b >= 0 && (perBuilding || table->GetTypedComponent(b, 3) > 0.5))
  {
    for (int k = 0; k < 3; ++k)
      expected[k] = table->GetTypedComponent(b, k);
    return;
  }
  std::vector<double> d;
  for (const auto& f : cpu->GetFocusPoints())
    d.push_back(urbanlens::PointDistance(
      static_cast<urbanlens::FocusMetric>(cpu->GetMetric()), hit, f.data()));
  const auto w = urbanlens::CombineFoci(
    d, static_cast<urbanlens::MultiFocusMode>(cpu->GetMultiFocus()), zones[0], zones[1], zones[2]);
  std::copy(w.begin(), w.end(), expected);
}

// One focus setting's share of the expected weights (a transition blends two).
struct WeightShare
{
  vtkPolyData* Geometry;
  vtkFocusStyleWeights* Cpu;
  double Share;
};

// For a grid of pixels: the ray through the pixel centre hits a triangle
// (vtkCellLocator); the expected weights are those of the CPU at the hit
// point itself (Eq. 2 and 3 of its distances, or its building's row where
// that applies), not interpolated from the vertices; the pixel must show
// them in zone colours.
Agreement CompareZoneView(CityScene& scene, const std::vector<WeightShare>& shares)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(shares.front().Geometry);
  locator->BuildLocator();
  auto pixels = Pixels(scene.Window);
  const int* size = scene.Window->GetSize();
  Agreement a;
  vtkNew<vtkGenericCell> cell;
  for (int y = 4; y < size[1]; y += 9)
    for (int x = 4; x < size[0]; x += 9)
    {
      double ends[2][3];
      PixelRay(scene.Renderer, x, y, ends);
      double t, hit[3], pcoords[3];
      int subId;
      vtkIdType cellId = -1;
      if (!locator->IntersectWithLine(ends[0], ends[1], 1e-9, t, hit, pcoords, subId, cellId, cell))
        continue;
      if (cell->GetNumberOfPoints() != 3)
        continue;
      double bary[3];
      double p[3][3];
      for (int k = 0; k < 3; ++k)
        shares.front().Geometry->GetPoint(cell->GetPointId(k), p[k]);
      vtkTriangle::BarycentricCoords(hit, p[0], p[1], p[2], bary);
      // Pixels on a triangle's border may be rasterised to its neighbour.
      if (std::min({ bary[0], bary[1], bary[2] }) < 0.03)
        continue;
      double expected[3] = { 0.0, 0.0, 0.0 };
      for (const WeightShare& s : shares)
      {
        double w[3];
        ExpectedAtHit(s.Geometry, s.Cpu, cellId, hit, w);
        for (int k = 0; k < 3; ++k)
          expected[k] += s.Share * w[k];
      }
      const double error = ZoneColourError(pixels, size[0], x, y, expected);
      ++a.Hits;
      a.Matches += error <= 3.0 / 255.0;
      a.WorstError = std::max(a.WorstError, error);
    }
  return a;
}

Agreement CompareZoneView(
  CityScene& scene, vtkPolyData* weightedGeometry, vtkFocusStyleWeights* cpu)
{
  return CompareZoneView(scene, { WeightShare{ weightedGeometry, cpu, 1.0 } });
}

// The CPU oracle: the same focus settings with point weights, on the pass's geometry.
vtkSmartPointer<vtkPolyData> CpuWeights(CityScene& scene, vtkFocusStyleWeights* cpu)
{
  scene.View->GetStyleGeometry()->Update();
  cpu->SetInputData(scene.View->GetStyleGeometry()->GetOutput());
  vtkFocusStyleWeights* gpu = scene.Weights();
  for (const auto& id : gpu->GetFocusBuildings())
    cpu->AddFocusBuilding(id);
  cpu->SetMetric(gpu->GetMetric());
  cpu->SetZones(gpu->GetZones());
  cpu->SetRankZones(gpu->GetRankZones());
  cpu->SetComposition(gpu->GetComposition());
  cpu->SetMultiFocus(gpu->GetMultiFocus());
  for (const auto& id : gpu->GetLandmarks())
    cpu->AddLandmark(id);
  cpu->Update();
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->ShallowCopy(cpu->GetOutput());
  return out;
}

struct WeightCase
{
  const char* Name;
  int Metric;
  int Composition;
  int MultiFocus;
  bool TwoFoci;
  bool Parallel;
};

class GpuWeights : public ::testing::TestWithParam<WeightCase>
{};
}

TEST_P(GpuWeights, MatchTheCpuAtRayHits)
{
  const WeightCase& c = GetParam();
  CityScene scene(BerlinFile, 480, 360);
  scene.Weights()->AddFocusBuilding(FocusId);
  if (c.TwoFoci)
    scene.Weights()->AddFocusBuilding(SecondFocusId);
  scene.Weights()->SetMetric(c.Metric);
  scene.Weights()->SetZones(20, 60, 140);
  scene.Weights()->SetRankZones(3, 6, 12);
  scene.Weights()->SetComposition(c.Composition);
  scene.Weights()->SetMultiFocus(c.MultiFocus);
  scene.Weights()->AddLandmark(scene.BuildingIdOf(0));
  scene.Pass()->ZoneViewOn();
  scene.View->SetLinesVisible(false);
  scene.Look(-35.0, 45.0, c.Parallel);
  vtkNew<vtkFocusStyleWeights> cpu;
  const Agreement a = CompareZoneView(scene, CpuWeights(scene, cpu), cpu);
  EXPECT_GT(a.Hits, 400);
  EXPECT_GE(a.Matches, a.Hits * 98 / 100)
    << a.Matches << " of " << a.Hits << " hits agree, worst error " << a.WorstError;
}

INSTANTIATE_TEST_SUITE_P(CityView, GpuWeights,
  ::testing::Values(
    WeightCase{ "Ground_Point", vtkFocusStyleWeights::Ground2D, vtkFocusStyleWeights::PerPoint,
      vtkFocusStyleWeights::NearestFocus, false, false },
    WeightCase{ "Euclid3D_Point_Parallel", vtkFocusStyleWeights::Euclidean3D,
      vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::NearestFocus, false, true },
    WeightCase{ "CityBlock_Point_TwoInverse", vtkFocusStyleWeights::CityBlock2D,
      vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::InverseDistance, true, false },
    WeightCase{ "Ground_Point_TwoPaper", vtkFocusStyleWeights::Ground2D,
      vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::PaperWeights, true, false },
    WeightCase{ "Ground_Building_Two", vtkFocusStyleWeights::Ground2D,
      vtkFocusStyleWeights::PerBuilding, vtkFocusStyleWeights::NearestFocus, true, false },
    WeightCase{ "Rank_Building", vtkFocusStyleWeights::BuildingRank,
      vtkFocusStyleWeights::PerBuilding, vtkFocusStyleWeights::NearestFocus, false, false }),
  [](const ::testing::TestParamInfo<WeightCase>& info) { return std::string(info.param.Name); });

TEST(MultiStylePass, FocusChangeUploadsNoGeometry)
{
  CityScene scene(BerlinFile, 320, 240);
  scene.Weights()->AddFocusBuilding(FocusId);
  scene.Look();
  scene.Window->Render();
  vtkPolyData* geometry = scene.View->GetStyleGeometry()->GetOutput();
  const vtkMTimeType geometryTime = geometry->GetMTime();
  const vtkMTimeType mapperInput =
    scene.View->GetBuildingActor()->GetMapper()->GetInput()->GetMTime();
  const int uploads = scene.Pass()->GetTableUploads();
  auto before = Pixels(scene.Window);
  scene.Weights()->RemoveAllFocusBuildings();
  scene.Weights()->AddFocusBuilding(SecondFocusId);
  scene.Weights()->SetZones(10, 40, 90);
  auto after = Pixels(scene.Window);
  EXPECT_EQ(scene.Pass()->GetTableUploads(), uploads + 1);
  EXPECT_EQ(geometry->GetMTime(), geometryTime);
  EXPECT_EQ(scene.View->GetBuildingActor()->GetMapper()->GetInput()->GetMTime(), mapperInput);
  // ... and the picture did change.
  int differing = 0;
  for (vtkIdType i = 0; i < before->GetNumberOfValues(); ++i)
    differing += before->GetValue(i) != after->GetValue(i);
  EXPECT_GT(differing, 1000);
}

struct ImageCase
{
  const char* Name;
  double Fixed[3]; // negative: the focus weights
  int Metric;
  int Composition;
  bool TwoFoci;
  bool ZoneView;
  const char* Landmark = nullptr;
};

class CityImages : public ::testing::TestWithParam<ImageCase>
{};

TEST_P(CityImages, RegressionImage)
{
  const ImageCase& c = GetParam();
  CityScene scene(BerlinFile, 640, 480);
  // The line-primitive path (its partial visibility); the default, lines in
  // the surfaces, has TestCityViewCreaseLines.
  scene.View->SetCreaseLineMode(vtkMultiStylePass::LinePrimitives);
  scene.Weights()->AddFocusBuilding(FocusId);
  if (c.TwoFoci)
    scene.Weights()->AddFocusBuilding(SecondFocusId);
  scene.Weights()->SetMetric(c.Metric);
  scene.Weights()->SetComposition(c.Composition);
  scene.Weights()->SetZones(25, 70, 160);
  scene.Weights()->SetRankZones(3, 8, 16);
  if (c.Landmark)
    scene.Weights()->AddLandmark(c.Landmark);
  if (c.Fixed[0] >= 0.0)
    scene.Pass()->SetFixedWeights(c.Fixed[0], c.Fixed[1], c.Fixed[2]);
  scene.Pass()->SetZoneView(c.ZoneView);
  scene.Look();
  CompareWithBaseline(scene.Window, std::string("TestCityView") + c.Name);
}

INSTANTIATE_TEST_SUITE_P(CityView, CityImages,
  ::testing::Values(
    // Paper Fig. 3: each style alone, and Gooch with lines.
    ImageCase{ "PhongOnly", { 1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 0, false, false },
    ImageCase{ "GoochOnly", { 0, 1, 0 }, vtkFocusStyleWeights::Ground2D, 0, false, false },
    ImageCase{ "LinesOnly", { 0, 0, 1 }, vtkFocusStyleWeights::Ground2D, 0, false, false },
    ImageCase{ "GoochAndLines", { 0, 0.5, 0.5 }, vtkFocusStyleWeights::Ground2D, 0, false, false },
    // Fig. 4: the four metrics, same focus, zones shown.
    ImageCase{ "Zones3D", { -1, 0, 0 }, vtkFocusStyleWeights::Euclidean3D, 0, false, true },
    ImageCase{ "ZonesGround", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 0, false, true },
    ImageCase{ "ZonesCityBlock", { -1, 0, 0 }, vtkFocusStyleWeights::CityBlock2D, 0, false, true },
    ImageCase{ "ZonesRank", { -1, 0, 0 }, vtkFocusStyleWeights::BuildingRank, 1, false, true },
    // Fig. 6 b-e: per point and per building, one and two foci.
    ImageCase{ "PointSingle", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 0, false, false },
    ImageCase{ "PointMulti", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 0, true, false },
    ImageCase{ "BuildingSingle", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 1, false, false },
    ImageCase{ "BuildingMulti", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 1, true, false },
    // §4.2.2: a landmark far from the focus stays photorealistic.
    ImageCase{ "LandmarkFar", { -1, 0, 0 }, vtkFocusStyleWeights::Ground2D, 0, false, false,
      "BLDG_0003000e00a4fcbf" }),
  [](const ::testing::TestParamInfo<ImageCase>& info) { return std::string(info.param.Name); });

namespace
{
// One box as a building of six quads (BuildingIndex 0, BuildingIds "A").
vtkSmartPointer<vtkPolyData> Box(const double x[6])
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  const int faces[6][4][3] = { { { 0, 2, 4 }, { 1, 2, 4 }, { 1, 3, 4 }, { 0, 3, 4 } },
    { { 0, 2, 5 }, { 1, 2, 5 }, { 1, 3, 5 }, { 0, 3, 5 } },
    { { 0, 2, 4 }, { 1, 2, 4 }, { 1, 2, 5 }, { 0, 2, 5 } },
    { { 0, 3, 4 }, { 1, 3, 4 }, { 1, 3, 5 }, { 0, 3, 5 } },
    { { 0, 2, 4 }, { 0, 3, 4 }, { 0, 3, 5 }, { 0, 2, 5 } },
    { { 1, 2, 4 }, { 1, 3, 4 }, { 1, 3, 5 }, { 1, 2, 5 } } };
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  for (const auto& f : faces)
  {
    vtkIdType ring[4];
    for (int k = 0; k < 4; ++k)
      ring[k] = points->InsertNextPoint(x[f[k][0]], x[f[k][1]], x[f[k][2]]);
    polys->InsertNextCell(4, ring);
    building->InsertNextValue(0);
  }
  vtkNew<vtkStringArray> ids;
  ids->SetName("BuildingIds");
  ids->InsertNextValue("A");
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(building);
  pd->GetFieldData()->AddArray(ids);
  return pd;
}

// Intensities along the image row of the far box's top front edge, half of
// which a nearer plain (unstyled) box hides.
std::vector<int> EdgeRow(int radius, std::string* screenshot = nullptr)
{
  const double far[6] = { 0, 40, 20, 30, 0, 10 };
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(Box(far));
  vtkNew<vtkCityView> view;
  view->SetCreaseLineMode(vtkMultiStylePass::LinePrimitives); // partial visibility is theirs
  view->SetInputConnection(source->GetOutputPort());
  view->GetWeights()->AddFocusPoint(-1000, 0, 0);
  view->GetPass()->SetFixedWeights(0, 0, 1);
  view->GetPass()->SetVisibilityRadius(radius);
  vtkNew<vtkCubeSource> nearBox;
  nearBox->SetBounds(20, 60, 0, 5, 0, 14);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(nearBox->GetOutputPort());
  vtkNew<vtkActor> occluder;
  occluder->SetMapper(mapper);
  occluder->GetProperty()->SetColor(1, 1, 1);
  occluder->GetProperty()->SetAmbient(1.0);
  occluder->GetProperty()->SetDiffuse(0.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(true);
  window->SetMultiSamples(0);
  window->SetSize(200, 100);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  view->Install(renderer);
  renderer->AddActor(occluder);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(30, 20, 7);
  camera->SetPosition(30, -100, 7);
  camera->SetViewUp(0, 0, 1);
  camera->SetParallelScale(25); // 0.5 m per pixel, x from -20 to 80 m
  renderer->ResetCameraClippingRange();
  auto pixels = Pixels(window);
  if (screenshot)
    WriteWindowPNG(window, *screenshot);
  // z = 10 is 3 m above the centre: row 50 + 6 (the line may cover 55-57).
  std::vector<int> row(200, 255);
  for (int x = 0; x < 200; ++x)
    for (int y = 54; y <= 58; ++y)
      row[x] = std::min<int>(row[x], pixels->GetValue(3 * (y * 200 + x)));
  return row;
}
}

TEST(MultiStylePass, AHalfHiddenLineFadesInsteadOfBeingCut)
{
  std::string shot = std::string(URBANLENS_TEMP_DIR) + "/TestCityViewHalfHiddenLine.png";
  const std::vector<int> soft = EdgeRow(2, &shot);
  const std::vector<int> hard = EdgeRow(0);
  // x = -20 m is pixel 0, 2 pixels a metre; the near box starts at x = 20 m.
  auto column = [](double metres) { return static_cast<int>((metres + 20.0) * 2.0); };
  for (const auto& r : { soft, hard })
  {
    EXPECT_LT(r[column(12)], 90) << "the visible part is drawn";
    EXPECT_GT(r[column(30)], 200) << "the hidden part is not";
  }
  auto intermediate = [&](const std::vector<int>& r) {
    int n = 0;
    for (int x = column(18); x <= column(22); ++x)
      n += r[x] > 45 && r[x] < 235;
    return n;
  };
  std::string values;
  for (int x = column(18); x <= column(22); ++x)
    values += " " + std::to_string(soft[x]) + "/" + std::to_string(hard[x]);
  EXPECT_GE(intermediate(soft), 3) << "the line fades over a few pixels at the occluder:" << values;
  EXPECT_LE(intermediate(hard), 1) << "without the neighbourhood it is cut:" << values;
}

TEST(MultiStylePass, PhongShowsThePhotographs)
{
  // 18 ParameterizedTextures, all images shipped in Data/appearance.
  CityScene scene("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", 480, 360);
  scene.Weights()->AddFocusBuilding(scene.BuildingIdOf(0));
  scene.View->Install(scene.Renderer);
  EXPECT_EQ(scene.View->GetNumberOfPhotoActors(), 18);
  scene.Pass()->SetFixedWeights(1, 0, 0);
  scene.Look(160.0, 20.0);
  CompareWithBaseline(scene.Window, "TestCityViewPhotographs");
}

// The ground carries no building (-1): it must follow the point metric even
// when the buildings are composed per building (it must not take building 0's
// row of the table).
TEST(MultiStylePass, TheGroundShowsTheDistanceFieldUnderBuildingComposition)
{
  CityScene scene(BerlinFile, 240, 240);
  scene.Weights()->AddFocusBuilding(FocusId);
  scene.Weights()->SetComposition(vtkFocusStyleWeights::PerBuilding);
  scene.Weights()->SetZones(25, 70, 160);
  scene.Pass()->ZoneViewOn();
  scene.View->SetGroundVisible(true);
  scene.View->SetLinesVisible(false);
  scene.View->GetBuildingActor()->VisibilityOff();
  scene.Look(0.0, 89.0, true);
  auto pixels = Pixels(scene.Window);
  std::set<int> reds;
  for (vtkIdType i = 0; i < pixels->GetNumberOfTuples(); ++i)
    reds.insert(pixels->GetValue(3 * i) / 8);
  EXPECT_GE(reds.size(), 5u) << "the ground is one flat colour";
}

namespace
{
// Eq. 2 written out, for oracles that must not share the module's code.
void Eq2(double d, double d0, double d1, double d2, double w[3])
{
  if (d <= d0)
    w[0] = 1, w[1] = 0, w[2] = 0;
  else if (d <= d1)
    w[0] = (d1 - d) / (d1 - d0), w[1] = (d - d0) / (d1 - d0), w[2] = 0;
  else if (d <= d2)
    w[0] = 0, w[1] = (d2 - d) / (d2 - d1), w[2] = (d - d1) / (d2 - d1);
  else
    w[0] = 0, w[1] = 0, w[2] = 1;
}

vtkSmartPointer<vtkPolyData> OneBuilding(vtkPoints* points, vtkCellArray* polys)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  building->SetNumberOfTuples(polys->GetNumberOfCells());
  building->FillValue(0);
  vtkNew<vtkStringArray> ids;
  ids->SetName("BuildingIds");
  ids->InsertNextValue("W");
  pd->GetCellData()->AddArray(building);
  pd->GetFieldData()->AddArray(ids);
  return pd;
}
}

// Eq. 2 is not linear in position: a 600 m wall whose two ends lie far
// beyond d2 but whose middle passes 10 m from the focus must be Phong in the
// middle. The oracle: a ray cast through each sampled pixel, Eq. 2 at the
// hit point, against the pixel's zone colour.
TEST(MultiStylePass, ALongWallIsWeightedPerFragmentNotPerVertex)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(-300, 10, 0);
  points->InsertNextPoint(300, 10, 0);
  points->InsertNextPoint(300, 10, 20);
  points->InsertNextPoint(-300, 10, 20);
  vtkNew<vtkCellArray> polys;
  const vtkIdType t1[3] = { 0, 1, 2 }, t2[3] = { 0, 2, 3 };
  polys->InsertNextCell(3, t1);
  polys->InsertNextCell(3, t2);
  auto wall = OneBuilding(points, polys);
  vtkNew<vtkTrivialProducer> source;
  source->SetOutput(wall);
  vtkNew<vtkCityView> view;
  view->SetInputConnection(source->GetOutputPort());
  view->GetWeights()->AddFocusPoint(0, 0, 0);
  view->GetWeights()->SetMetric(vtkFocusStyleWeights::Ground2D);
  view->GetWeights()->SetZones(20, 60, 140);
  view->GetPass()->ZoneViewOn();
  view->SetLinesVisible(false);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(true);
  window->SetMultiSamples(0);
  window->SetSize(400, 200);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  view->Install(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 10, 10);
  camera->SetPosition(0, -140, 10); // x from -80 to 80 m in view: all three zones
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  renderer->ResetCameraClippingRange();
  auto pixels = Pixels(window);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(wall);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  int hits = 0, matches = 0, phong = 0;
  double worst = 0.0;
  for (int y = 2; y < 200; y += 4)
    for (int x = 2; x < 400; x += 4)
    {
      double ends[2][3];
      PixelRay(renderer, x, y, ends);
      double t, hit[3], pcoords[3];
      int subId;
      vtkIdType cellId = -1;
      if (!locator->IntersectWithLine(ends[0], ends[1], 1e-9, t, hit, pcoords, subId, cellId, cell))
        continue;
      if (hit[2] < 0.5 || hit[2] > 19.5 || std::abs(hit[0]) > 299) // off the wall's border
        continue;
      double w[3];
      Eq2(std::hypot(hit[0], hit[1]), 20, 60, 140, w);
      const double error = ZoneColourError(pixels, 400, x, y, w);
      ++hits;
      matches += error <= 3.0 / 255.0;
      phong += w[0] > 0.5;
      worst = std::max(worst, error);
    }
  EXPECT_GT(hits, 500);
  EXPECT_GT(phong, 20) << "the view sees the wall's middle";
  EXPECT_GE(matches, hits * 98 / 100)
    << matches << " of " << hits << " hits agree, worst error " << worst;
}

// Under the rank metric the ground is ranked as its nearest building (its
// footprint box), so the zone view's ground shows the rank zones. Oracle:
// a ray cast onto the ground, the nearest footprint box by brute force, and
// that building's row of the CPU table (ranks are checked against brute
// force elsewhere); the ground grid carries one value per vertex, so pixels
// in grid cells whose corners are nearest to buildings of other rows are
// skipped.
TEST(MultiStylePass, TheGroundUnderTheRankMetricShowsTheRankZones)
{
  CityScene scene(BerlinFile, 300, 300);
  scene.Weights()->AddFocusBuilding(FocusId);
  scene.Weights()->SetMetric(vtkFocusStyleWeights::BuildingRank);
  scene.Weights()->SetRankZones(3, 8, 16);
  scene.Pass()->ZoneViewOn();
  scene.View->SetGroundVisible(true);
  scene.View->SetLinesVisible(false);
  scene.View->GetBuildingActor()->VisibilityOff();
  scene.Look(0.0, 89.0, true);
  auto pixels = Pixels(scene.Window);

  vtkPolyData* city = scene.Triangles->GetOutput();
  auto* cellBuilding = vtkIntArray::SafeDownCast(city->GetCellData()->GetArray("BuildingIndex"));
  std::vector<std::array<double, 4>> boxes(scene.Weights()
                                             ->GetOutput()
                                             ->GetFieldData()
                                             ->GetArray("BuildingStyleWeights")
                                             ->GetNumberOfTuples(),
    { 1e300, -1e300, 1e300, -1e300 });
  for (vtkIdType c = 0; c < city->GetNumberOfCells(); ++c)
  {
    double cb[6];
    city->GetCellBounds(c, cb);
    auto& b = boxes[cellBuilding->GetValue(c)];
    b = { std::min(b[0], cb[0]), std::max(b[1], cb[1]), std::min(b[2], cb[2]),
      std::max(b[3], cb[3]) };
  }
  auto* table = vtkFloatArray::SafeDownCast(
    scene.Weights()->GetOutput()->GetFieldData()->GetArray("BuildingStyleWeights"));
  auto rowNear = [&](double x, double y) {
    double best = 1e300;
    int nearest = -1;
    for (std::size_t b = 0; b < boxes.size(); ++b)
    {
      if (boxes[b][0] > boxes[b][1])
        continue;
      const double gx = std::max({ 0.0, boxes[b][0] - x, x - boxes[b][1] });
      const double gy = std::max({ 0.0, boxes[b][2] - y, y - boxes[b][3] });
      if (std::hypot(gx, gy) < best)
      {
        best = std::hypot(gx, gy);
        nearest = static_cast<int>(b);
      }
    }
    std::array<double, 3> w;
    for (int k = 0; k < 3; ++k)
      w[k] = table->GetTypedComponent(nearest, k);
    return w;
  };
  vtkDataSet* ground = scene.View->GetGroundActor()->GetMapper()->GetInput();
  double gb[6];
  ground->GetBounds(gb);
  const double cellX = (gb[1] - gb[0]) / 160.0, cellY = (gb[3] - gb[2]) / 160.0;
  int hits = 0, matches = 0;
  std::set<int> styles;
  double worst = 0.0;
  for (int y = 2; y < 300; y += 5)
    for (int x = 2; x < 300; x += 5)
    {
      double ends[2][3];
      PixelRay(scene.Renderer, x, y, ends);
      const double t = (gb[4] - ends[0][2]) / (ends[1][2] - ends[0][2]);
      const double hx = ends[0][0] + t * (ends[1][0] - ends[0][0]);
      const double hy = ends[0][1] + t * (ends[1][1] - ends[0][1]);
      if (hx <= gb[0] || hx >= gb[1] || hy <= gb[2] || hy >= gb[3])
        continue;
      const double i = std::floor((hx - gb[0]) / cellX), j = std::floor((hy - gb[2]) / cellY);
      const auto w = rowNear(hx, hy);
      bool uniform = true;
      for (int c = 0; c < 4; ++c)
        uniform =
          uniform && rowNear(gb[0] + (i + (c & 1)) * cellX, gb[2] + (j + (c >> 1)) * cellY) == w;
      if (!uniform)
        continue;
      ++hits;
      const double error = ZoneColourError(pixels, 300, x, y, w.data());
      matches += error <= 3.0 / 255.0;
      worst = std::max(worst, error);
      styles.insert(static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin()));
    }
  EXPECT_GT(hits, 1000);
  EXPECT_EQ(styles.size(), 3u) << "the view shows all three rank zones on the ground";
  EXPECT_GE(matches, hits * 98 / 100)
    << matches << " of " << hits << " hits agree, worst error " << worst;
}

namespace
{
// A unit sphere as one styled building in Gooch's style only, lit by
// `light` alone (or by a light kit when null); returns the pixels.
struct GoochSphere
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkMultiStylePass> Pass;
  vtkNew<vtkActor> Actor;
  double KdColour[3] = { 0.8, 0.6, 0.4 };

  explicit GoochSphere(vtkLight* light)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(160);
    sphere->SetPhiResolution(160);
    sphere->Update();
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->ShallowCopy(sphere->GetOutput());
    vtkNew<vtkFloatArray> index;
    index->SetName("StyleBuildingIndex");
    index->SetNumberOfTuples(pd->GetNumberOfPoints());
    index->FillValue(0.0f);
    pd->GetPointData()->AddArray(index);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(pd);
    mapper->ScalarVisibilityOff();
    vtkMultiStylePass::PrepareMapper(mapper);
    this->Actor->SetMapper(mapper);
    this->Actor->GetProperty()->SetColor(this->KdColour);
    this->Actor->GetProperty()->SetInterpolationToPhong();
    this->Window->SetOffScreenRendering(true);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(200, 200);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(0, 0, 0);
    this->Renderer->AddActor(this->Actor);
    this->Renderer->RemoveAllLights();
    if (light)
      this->Renderer->AddLight(light);
    else
    {
      vtkNew<vtkLightKit> kit;
      kit->SetKeyLightIntensity(0.85);
      kit->AddLightsToRenderer(this->Renderer);
    }
    this->Pass->SetFixedWeights(0, 1, 0);
    this->Renderer->SetPass(this->Pass);
    vtkCamera* camera = this->Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 0);
    camera->SetPosition(1, -5, 2);
    camera->SetViewUp(0, 0, 1);
    camera->SetViewAngle(30);
    this->Renderer->ResetCameraClippingRange();
  }

  // Gooch's colour (Gooch et al. 1998, the pass's defaults) at a point of
  // the sphere lit from world direction l: the sphere's own normal there.
  void Expected(const double hit[3], const double l[3], double rgb[3]) const
  {
    double n[3] = { hit[0], hit[1], hit[2] };
    vtkMath::Normalize(n);
    const double t = 0.5 * (1.0 + vtkMath::Dot(n, l));
    const double cool[3] = { 0.0, 0.0, 0.55 }, warm[3] = { 0.45, 0.45, 0.0 };
    for (int c = 0; c < 3; ++c)
      rgb[c] = std::min(1.0,
        std::max(0.0,
          t * (warm[c] + 0.5 * this->KdColour[c]) +
            (1 - t) * (cool[c] + 0.25 * this->KdColour[c])));
  }

  // Share of sampled sphere pixels within 4/255 of Gooch lit from l (world).
  double Agreement(const double lightWorld[3], int* hits)
  {
    auto pixels = Pixels(this->Window);
    double l[3] = { lightWorld[0], lightWorld[1], lightWorld[2] };
    vtkMath::Normalize(l);
    int n = 0, good = 0;
    for (int y = 1; y < 200; y += 3)
      for (int x = 1; x < 200; x += 3)
      {
        double ends[2][3];
        PixelRay(this->Renderer, x, y, ends);
        // The ray against the unit sphere, analytically.
        double o[3] = { ends[0][0], ends[0][1], ends[0][2] }, d[3];
        vtkMath::Subtract(ends[1], ends[0], d);
        vtkMath::Normalize(d);
        const double b = vtkMath::Dot(o, d), c = vtkMath::Dot(o, o) - 1.0;
        const double disc = b * b - c;
        if (disc < 0.05) // missed, or too close to the silhouette
          continue;
        const double s = -b - std::sqrt(disc);
        const double hit[3] = { o[0] + s * d[0], o[1] + s * d[1], o[2] + s * d[2] };
        double rgb[3];
        this->Expected(hit, l, rgb);
        double error = 0.0;
        for (int k = 0; k < 3; ++k)
          error =
            std::max(error, std::abs(pixels->GetValue(3 * (y * 200 + x) + k) / 255.0 - rgb[k]));
        ++n;
        good += error <= 4.0 / 255.0;
      }
    *hits = n;
    return n ? static_cast<double>(good) / n : 0.0;
  }
};
}

// One light: Gooch's shading takes the light that Phong's lighting uses,
// a scene light placed in the world, or a light kit's key light.
TEST(MultiStylePass, GoochUsesPhongsLight)
{
  {
    vtkNew<vtkLight> light;
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetPosition(-3, -1, 4); // from the upper left and in front
    light->SetFocalPoint(0, 0, 0);
    GoochSphere scene(light);
    int hits = 0;
    const double towards[3] = { -3, -1, 4 };
    EXPECT_GE(scene.Agreement(towards, &hits), 0.97);
    EXPECT_GT(hits, 1000);
  }
  {
    GoochSphere scene(nullptr);
    scene.Window->Render();
    // The key light: the brightest; VTK places it for the frame.
    vtkLight* key = nullptr;
    vtkCollectionSimpleIterator it;
    scene.Renderer->GetLights()->InitTraversal(it);
    while (vtkLight* light = scene.Renderer->GetLights()->GetNextLight(it))
      if (!key || light->GetIntensity() > key->GetIntensity())
        key = light;
    ASSERT_TRUE(key);
    double p[3], f[3], towards[3];
    key->GetTransformedPosition(p);
    key->GetTransformedFocalPoint(f);
    vtkMath::Subtract(p, f, towards);
    int hits = 0;
    EXPECT_GE(scene.Agreement(towards, &hits), 0.97);
    EXPECT_GT(hits, 1000);
  }
}

// Framing: the focus at the middle of the view, the whole outer zone (a
// cylinder of radius d2 over the city's height range) in view and filling
// it, checked with VTK's own world-to-display projection.
TEST(CityView, FrameZoneCentresTheFocusAndFitsTheOuterZone)
{
  for (bool parallel : { false, true })
    for (double elevation : { 30.0, 45.0, 70.0 })
    {
      CityScene scene(BerlinFile, 480, 300);
      scene.Renderer->GetActiveCamera()->SetParallelProjection(parallel);
      double b[6];
      scene.Triangles->GetOutput()->GetBounds(b);
      const double centre[3] = { 0.5 * (b[0] + b[1]) + 20.0, 0.5 * (b[2] + b[3]) - 10.0,
        0.5 * (b[4] + b[5]) };
      const double radius = 150.0;
      scene.View->FrameZone(scene.Renderer, centre, radius, 200.0, elevation);
      auto toDisplay = [&](const double p[3], double d[2]) {
        scene.Renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
        scene.Renderer->WorldToDisplay();
        double v[3];
        scene.Renderer->GetDisplayPoint(v);
        d[0] = v[0];
        d[1] = v[1];
      };
      double c[2];
      toDisplay(centre, c);
      EXPECT_NEAR(c[0], 240.0, 1.0) << elevation << " " << parallel;
      EXPECT_NEAR(c[1], 150.0, 1.0) << elevation << " " << parallel;
      double lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
      for (int k = 0; k < 360; ++k)
        for (double z : { b[4], b[5] })
        {
          const double t = vtkMath::RadiansFromDegrees(static_cast<double>(k));
          const double p[3] = { centre[0] + radius * std::cos(t), centre[1] + radius * std::sin(t),
            z };
          double d[2];
          toDisplay(p, d);
          for (int a = 0; a < 2; ++a)
          {
            lo[a] = std::min(lo[a], d[a]);
            hi[a] = std::max(hi[a], d[a]);
          }
        }
      // In view ...
      EXPECT_GE(lo[0], -1.0);
      EXPECT_GE(lo[1], -1.0);
      EXPECT_LE(hi[0], 481.0);
      EXPECT_LE(hi[1], 301.0);
      // ... and filling it in one direction at least (within 2 %).
      EXPECT_TRUE(lo[0] < 10.0 || lo[1] < 6.0 || hi[0] > 470.0 || hi[1] > 294.0)
        << elevation << " " << parallel << ": " << lo[0] << " " << lo[1] << " " << hi[0] << " "
        << hi[1];
    }
}

// The legend's texts are the zone bounds as the documentation states them:
// metres for the point metrics, buildings (n0, n1, n2) for the rank metric.
TEST(CityViewLegend, RowsNameTheStylesAndTheZoneBounds)
{
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetZones(25, 80, 150);
  vtkNew<vtkCityViewLegend> legend;
  legend->SetWeights(weights);
  legend->Update();
  EXPECT_EQ(legend->GetTitle(), "Ground distance from a focus");
  EXPECT_EQ(legend->GetRowText(0), "Phong: up to 25 m");
  EXPECT_EQ(legend->GetRowText(1), "Phong to Gooch: 25 to 80 m");
  EXPECT_EQ(legend->GetRowText(2), "Gooch to lines: 80 to 150 m");
  EXPECT_EQ(legend->GetRowText(3), "Lines: beyond 150 m");
  weights->SetMetric(vtkFocusStyleWeights::Euclidean3D);
  legend->Update();
  EXPECT_EQ(legend->GetTitle(), "3D distance from a focus");
  weights->SetMetric(vtkFocusStyleWeights::BuildingRank);
  weights->SetRankZones(2, 5, 12);
  legend->Update();
  EXPECT_EQ(legend->GetTitle(), "Buildings by rank of distance from a focus");
  EXPECT_EQ(legend->GetRowText(0), "Phong: the nearest 2");
  EXPECT_EQ(legend->GetRowText(1), "Phong to Gooch: the next 5");
  EXPECT_EQ(legend->GetRowText(2), "Gooch to lines: the next 12");
  EXPECT_EQ(legend->GetRowText(3), "Lines: all other buildings");
  weights->SetRankZones(1, 5, 12);
  legend->Update();
  EXPECT_EQ(legend->GetRowText(0), "Phong: the focus building");
}

namespace
{
// Pixels of exactly this colour (bytes) inside or outside a box.
int CountColour(
  vtkUnsignedCharArray* pixels, int width, const int box[4], const double rgb[3], bool inside)
{
  int n = 0;
  const int height = static_cast<int>(pixels->GetNumberOfTuples()) / width;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const bool in = x >= box[0] && x <= box[2] && y >= box[1] && y <= box[3];
      if (in != inside)
        continue;
      bool same = true;
      for (int c = 0; c < 3; ++c)
        same = same &&
          std::abs(pixels->GetValue(3 * (y * width + x) + c) - std::lround(255.0 * rgb[c])) <= 1;
      n += same ? 1 : 0;
    }
  return n;
}
}

// Under the zone view the legend's Phong and line swatches have the colours
// the picture gives the Phong and line zones (the oracle: the documented
// red and yellow, not the module's table), and the legend changes no pixel
// of the city outside its box: it draws on a layer of its own, not through
// the styling pass.
TEST(CityViewLegend, ZoneViewSwatchesHaveThePicturesColoursAndLeaveTheCityAlone)
{
  CityScene scene(BerlinFile, 480, 360);
  scene.Weights()->AddFocusBuilding(FocusId);
  scene.Pass()->ZoneViewOn();
  scene.Look();
  auto before = Pixels(scene.Window);
  vtkNew<vtkCityViewLegend> legend;
  legend->SetWeights(scene.Weights());
  legend->SetPass(scene.Pass());
  legend->Install(scene.Window);
  auto after = Pixels(scene.Window);
  int box[4];
  legend->GetBox(box);
  ASSERT_GT(box[2] - box[0], 100) << "the legend has no width";
  ASSERT_LT(box[3], 360);
  const int fontPx = legend->GetFontSize(); // 72 dpi: one point a pixel
  const int swatch = 3 * fontPx * fontPx;
  EXPECT_GE(CountColour(after, 480, box, ZoneColour[0], true), swatch * 8 / 10)
    << "no red (Phong zone) swatch in the legend";
  EXPECT_GE(CountColour(after, 480, box, ZoneColour[2], true), swatch * 8 / 10)
    << "no yellow (line zone) swatch in the legend";
  EXPECT_GT(CountColour(after, 480, box, ZoneColour[0], false), 50)
    << "the picture shows no Phong zone to compare with";
  int changed = 0, inBox = 0;
  for (int y = 0; y < 360; ++y)
    for (int x = 0; x < 480; ++x)
    {
      const bool in = x >= box[0] && x <= box[2] && y >= box[1] && y <= box[3];
      bool same = true;
      for (int c = 0; c < 3; ++c)
        same =
          same && before->GetValue(3 * (y * 480 + x) + c) == after->GetValue(3 * (y * 480 + x) + c);
      (in ? inBox : changed) += same ? 0 : 1;
    }
  EXPECT_EQ(changed, 0) << "pixels of the city outside the legend changed";
  EXPECT_GT(inBox, 1000) << "the legend drew nothing";
  legend->Uninstall(scene.Window);
  auto removed = Pixels(scene.Window);
  int differ = 0;
  for (vtkIdType i = 0; i < before->GetNumberOfValues(); ++i)
    differ += before->GetValue(i) != removed->GetValue(i) ? 1 : 0;
  EXPECT_EQ(differ, 0) << "Uninstall left the legend in the picture";
}

// The styles' legend as the CLI's --legend draws it (looked at: the four
// rows, Phong's wall colour, the Gooch ramp, the paper with its stroke).
TEST(CityViewLegend, RegressionImage)
{
  CityScene scene(BerlinFile, 640, 480);
  scene.Weights()->AddFocusBuilding(FocusId);
  scene.Look();
  vtkNew<vtkCityViewLegend> legend;
  legend->SetWeights(scene.Weights());
  legend->SetPass(scene.Pass());
  legend->Install(scene.Window);
  CompareWithBaseline(scene.Window, "TestCityViewLegend");
}

// A focus change blends the weights over the camera flight: at fraction t
// every fragment shows (1 - t) times the old focus's weights plus t times
// the new one's (the oracle: each focus's CPU weights at the ray-cast hit
// point, blended), t = 0 is the old picture, t = 1 the new one, and no
// geometry is uploaded. Per building (a table each) and per point.
TEST(MultiStylePass, AFocusTransitionBlendsTheWeightsPerFragment)
{
  for (int composition : { vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::PerBuilding })
  {
    CityScene scene(BerlinFile, 480, 360);
    scene.Weights()->AddFocusBuilding(FocusId);
    scene.Weights()->SetZones(20, 60, 140);
    scene.Weights()->SetComposition(composition);
    scene.Pass()->ZoneViewOn();
    scene.View->SetLinesVisible(false);
    scene.Look(-35.0, 45.0);
    vtkNew<vtkFocusStyleWeights> cpuOld;
    vtkSmartPointer<vtkPolyData> oldGeometry = CpuWeights(scene, cpuOld);
    auto oldPicture = Pixels(scene.Window);
    vtkPolyData* geometry = scene.View->GetStyleGeometry()->GetOutput();
    const vtkMTimeType geometryTime = geometry->GetMTime();

    scene.Pass()->BeginFocusTransition();
    EXPECT_TRUE(scene.Pass()->InFocusTransition());
    scene.Weights()->RemoveAllFocusBuildings();
    scene.Weights()->AddFocusBuilding(SecondFocusId);
    scene.Weights()->SetZones(10, 40, 90);
    vtkNew<vtkFocusStyleWeights> cpuNew;
    vtkSmartPointer<vtkPolyData> newGeometry = CpuWeights(scene, cpuNew);

    auto start = Pixels(scene.Window);
    int differ = 0;
    for (vtkIdType i = 0; i < start->GetNumberOfValues(); ++i)
      differ += std::abs(start->GetValue(i) - oldPicture->GetValue(i)) > 1 ? 1 : 0;
    EXPECT_EQ(differ, 0) << "t = 0 is not the old picture (composition " << composition << ")";

    scene.Pass()->SetTransitionFraction(0.3);
    const Agreement a = CompareZoneView(
      scene, { WeightShare{ oldGeometry, cpuOld, 0.7 }, WeightShare{ newGeometry, cpuNew, 0.3 } });
    EXPECT_GT(a.Hits, 400);
    EXPECT_GE(a.Matches, a.Hits * 98 / 100)
      << a.Matches << " of " << a.Hits << " hits agree, worst error " << a.WorstError
      << " (composition " << composition << ")";
    EXPECT_EQ(geometry->GetMTime(), geometryTime) << "the transition uploaded geometry";

    scene.Pass()->EndFocusTransition();
    EXPECT_FALSE(scene.Pass()->InFocusTransition());
    const Agreement b = CompareZoneView(scene, newGeometry, cpuNew);
    EXPECT_GE(b.Matches, b.Hits * 98 / 100) << "after the transition: not the new focus";
  }
}
