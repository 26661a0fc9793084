// SPDX-License-Identifier: BSD-3-Clause
// The multi-style pass on real data: GPU weights against the CPU weights at
// ray-cast hits (an oracle independent of the rasteriser), regression
// images of the paper's figures, and a half-hidden line that fades.
//
// Baselines live in ../Data/Baseline; URBANLENS_UPDATE_BASELINES=1 rewrites
// them and skips the comparison (look at every image you write).
#include "vtkBuildingStyleGeometry.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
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
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTesting.h"
#include "vtkTriangle.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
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

// For a grid of pixels: the ray through the pixel centre hits a triangle
// (vtkCellLocator); the expected weights are the CPU vertex weights
// interpolated at the hit; the pixel must show them in zone colours.
Agreement CompareZoneView(CityScene& scene, vtkPolyData* weightedGeometry)
{
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(weightedGeometry);
  locator->BuildLocator();
  auto* weights =
    vtkFloatArray::SafeDownCast(weightedGeometry->GetPointData()->GetArray("StyleWeights"));
  auto pixels = Pixels(scene.Window);
  const int* size = scene.Window->GetSize();
  vtkRenderer* ren = scene.Renderer;
  Agreement a;
  vtkNew<vtkGenericCell> cell;
  for (int y = 4; y < size[1]; y += 9)
    for (int x = 4; x < size[0]; x += 9)
    {
      double ends[2][4];
      for (int k = 0; k < 2; ++k)
      {
        ren->SetDisplayPoint(x + 0.5, y + 0.5, k);
        ren->DisplayToWorld();
        ren->GetWorldPoint(ends[k]);
        for (int i = 0; i < 3; ++i)
          ends[k][i] /= ends[k][3];
      }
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
        weightedGeometry->GetPoint(cell->GetPointId(k), p[k]);
      vtkTriangle::BarycentricCoords(hit, p[0], p[1], p[2], bary);
      // Pixels on a triangle's border may be rasterised to its neighbour.
      if (std::min({ bary[0], bary[1], bary[2] }) < 0.03)
        continue;
      double expected[3] = { 0, 0, 0 };
      for (int k = 0; k < 3; ++k)
        for (int s = 0; s < 3; ++s)
          for (int c = 0; c < 3; ++c)
            expected[c] +=
              bary[k] * weights->GetTypedComponent(cell->GetPointId(k), s) * ZoneColour[s][c];
      double error = 0.0;
      for (int c = 0; c < 3; ++c)
        error = std::max(
          error, std::abs(pixels->GetValue(3 * (y * size[0] + x) + c) / 255.0 - expected[c]));
      ++a.Hits;
      a.Matches += error <= 3.0 / 255.0;
      a.WorstError = std::max(a.WorstError, error);
    }
  return a;
}

// The CPU oracle: the same focus settings with point weights, on the pass's geometry.
vtkSmartPointer<vtkPolyData> CpuWeights(CityScene& scene)
{
  vtkNew<vtkFocusStyleWeights> cpu;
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
  const Agreement a = CompareZoneView(scene, CpuWeights(scene));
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
