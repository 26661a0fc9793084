// SPDX-License-Identifier: BSD-3-Clause
// The city view's CPU side: Eq. 2, the metrics, the R-tree rank against
// brute force, multi-focus and landmarks, crease lines and style geometry.
#include "FocusZones.h"

#include "vtkBuildingStyleGeometry.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCreaseLines.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkFocusStyleWeights.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

using namespace urbanlens;

namespace
{
const std::string Berlin =
  std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml";

void ExpectWeights(const std::array<double, 3>& w, double p, double n, double l)
{
  EXPECT_NEAR(w[0], p, 1e-12);
  EXPECT_NEAR(w[1], n, 1e-12);
  EXPECT_NEAR(w[2], l, 1e-12);
}

// A building of unit boxes: each box one polygon per face, one building each.
vtkSmartPointer<vtkPolyData> Boxes(const std::vector<std::array<double, 6>>& boxes)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  vtkNew<vtkStringArray> ids;
  ids->SetName("BuildingIds");
  for (std::size_t b = 0; b < boxes.size(); ++b)
  {
    const auto& x = boxes[b];
    const int faces[6][4][3] = { { { 0, 2, 4 }, { 1, 2, 4 }, { 1, 3, 4 }, { 0, 3, 4 } },
      { { 0, 2, 5 }, { 1, 2, 5 }, { 1, 3, 5 }, { 0, 3, 5 } },
      { { 0, 2, 4 }, { 1, 2, 4 }, { 1, 2, 5 }, { 0, 2, 5 } },
      { { 0, 3, 4 }, { 1, 3, 4 }, { 1, 3, 5 }, { 0, 3, 5 } },
      { { 0, 2, 4 }, { 0, 3, 4 }, { 0, 3, 5 }, { 0, 2, 5 } },
      { { 1, 2, 4 }, { 1, 3, 4 }, { 1, 3, 5 }, { 1, 2, 5 } } };
    for (const auto& f : faces)
    {
      vtkIdType ring[4];
      for (int k = 0; k < 4; ++k)
        ring[k] = points->InsertNextPoint(x[f[k][0]], x[f[k][1]], x[f[k][2]]);
      polys->InsertNextCell(4, ring);
      building->InsertNextValue(static_cast<int>(b));
    }
    ids->InsertNextValue("B" + std::to_string(b));
  }
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(building);
  pd->GetFieldData()->AddArray(ids);
  return pd;
}

vtkSmartPointer<vtkPolyData> ReadTriangles(const std::string& file)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  vtkNew<vtkCityGMLTriangulator> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->Update();
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->DeepCopy(triangles->GetOutput());
  return pd;
}

std::array<float, 4> Row(vtkPolyData* out, int b)
{
  auto* t = vtkFloatArray::SafeDownCast(out->GetFieldData()->GetArray("BuildingStyleWeights"));
  std::array<float, 4> r{};
  for (int k = 0; k < 4; ++k)
    r[k] = t->GetTypedComponent(b, k);
  return r;
}
}

TEST(ZoneWeights, Equation2AtAndBetweenTheRadii)
{
  // d0 = 10, d1 = 30, d2 = 70; values worked out by hand from Eq. 2.
  ExpectWeights(ZoneWeights(0.0, 10, 30, 70), 1, 0, 0);
  ExpectWeights(ZoneWeights(10.0, 10, 30, 70), 1, 0, 0);
  ExpectWeights(ZoneWeights(15.0, 10, 30, 70), 0.75, 0.25, 0);
  ExpectWeights(ZoneWeights(20.0, 10, 30, 70), 0.5, 0.5, 0);
  ExpectWeights(ZoneWeights(30.0, 10, 30, 70), 0, 1, 0);
  ExpectWeights(ZoneWeights(40.0, 10, 30, 70), 0, 0.75, 0.25);
  ExpectWeights(ZoneWeights(60.0, 10, 30, 70), 0, 0.25, 0.75);
  ExpectWeights(ZoneWeights(70.0, 10, 30, 70), 0, 0, 1);
  ExpectWeights(ZoneWeights(1e9, 10, 30, 70), 0, 0, 1);
  for (double d = 0; d < 100; d += 0.37)
  {
    const auto w = ZoneWeights(d, 10, 30, 70);
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12) << d;
    for (double v : w)
      EXPECT_TRUE(v >= 0.0 && v <= 1.0);
  }
}

TEST(Metrics, HandComputedDistances)
{
  const double f[3] = { 1, 2, 3 };
  const double p[3] = { 4, 6, 15 }; // dx 3, dy 4, dz 12
  EXPECT_DOUBLE_EQ(PointDistance(FocusMetric::Euclidean3D, p, f), 13.0);
  EXPECT_DOUBLE_EQ(PointDistance(FocusMetric::Ground2D, p, f), 5.0);
  EXPECT_DOUBLE_EQ(PointDistance(FocusMetric::CityBlock2D, p, f), 7.0);
  // A box from x 10..20, y 0..5, z 0..9 seen from (0, 8, 3): nearest point (10, 5, 3).
  const double box[6] = { 10, 20, 0, 5, 0, 9 };
  const double g[3] = { 0, 8, 3 };
  EXPECT_DOUBLE_EQ(BoxDistance(FocusMetric::Ground2D, box, g), std::sqrt(109.0));
  EXPECT_DOUBLE_EQ(BoxDistance(FocusMetric::CityBlock2D, box, g), 13.0);
  const double inside[3] = { 12, 1, 100 };
  EXPECT_DOUBLE_EQ(BoxDistance(FocusMetric::Ground2D, box, inside), 0.0);
  EXPECT_DOUBLE_EQ(BoxDistance(FocusMetric::Euclidean3D, box, inside), 91.0);
}

namespace
{
// Brute force: all boxes sorted by (box distance, centre distance, index).
std::vector<int> BruteRank(
  const std::vector<std::array<double, 4>>& boxes, const std::array<double, 4>& f, int n)
{
  std::vector<std::tuple<double, double, int>> order;
  const double fcx = 0.5 * (f[0] + f[1]), fcy = 0.5 * (f[2] + f[3]);
  for (std::size_t i = 0; i < boxes.size(); ++i)
  {
    const auto& b = boxes[i];
    double gx = 0, gy = 0;
    if (b[1] < f[0])
      gx = f[0] - b[1];
    else if (b[0] > f[1])
      gx = b[0] - f[1];
    if (b[3] < f[2])
      gy = f[2] - b[3];
    else if (b[2] > f[3])
      gy = b[2] - f[3];
    const double cx = 0.5 * (b[0] + b[1]) - fcx, cy = 0.5 * (b[2] + b[3]) - fcy;
    order.emplace_back(std::sqrt(gx * gx + gy * gy), cx * cx + cy * cy, static_cast<int>(i));
  }
  std::sort(order.begin(), order.end());
  std::vector<int> rank(boxes.size(), 0);
  for (int i = 0; i < n && i < static_cast<int>(order.size()); ++i)
    rank[std::get<2>(order[i])] = i + 1;
  return rank;
}
}

TEST(Rank, RTreeEqualsBruteForceOnASyntheticGrid)
{
  // 20 000 buildings of random size on a jittered 200 x 100 grid.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> size(4.0, 14.0), jitter(-3.0, 3.0);
  std::vector<std::array<double, 4>> boxes;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 100; ++j)
    {
      const double x = 20.0 * i + jitter(random), y = 20.0 * j + jitter(random);
      boxes.push_back({ x, x + size(random), y, y + size(random) });
    }
  FootprintRanking ranking(boxes);
  for (int probe : { 0, 777, 10050, 19999 })
    for (int n : { 1, 13, 43, 500 })
      EXPECT_EQ(ranking.Rank(boxes[probe], n), BruteRank(boxes, boxes[probe], n))
        << probe << " " << n;
  // A free focus point (a degenerate box) between buildings.
  const std::array<double, 4> point = { 1234.5, 1234.5, 987.6, 987.6 };
  EXPECT_EQ(ranking.Rank(point, 43), BruteRank(boxes, point, 43));
}

TEST(Rank, RTreeEqualsBruteForceOnTheBerlinDistrict)
{
  auto triangles = ReadTriangles(Berlin);
  auto* building = vtkIntArray::SafeDownCast(triangles->GetCellData()->GetArray("BuildingIndex"));
  auto* ids =
    vtkStringArray::SafeDownCast(triangles->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_TRUE(building && ids);
  const int nb = static_cast<int>(ids->GetNumberOfValues());
  ASSERT_EQ(nb, 61);
  std::vector<std::array<double, 4>> boxes(nb, { 1e300, -1e300, 1e300, -1e300 });
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    double cb[6];
    triangles->GetCellBounds(c, cb);
    auto& b = boxes[building->GetValue(c)];
    b = { std::min(b[0], cb[0]), std::max(b[1], cb[1]), std::min(b[2], cb[2]),
      std::max(b[3], cb[3]) };
  }
  FootprintRanking ranking(boxes);
  for (int focus = 0; focus < nb; ++focus)
    EXPECT_EQ(ranking.Rank(boxes[focus], 20), BruteRank(boxes, boxes[focus], 20)) << focus;

  // Through the filter: the focus building is rank 1, d = 1/n, fully Phong;
  // buildings beyond n0 + n1 + n2 are lines.
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(triangles);
  weights->SetMetric(vtkFocusStyleWeights::BuildingRank);
  weights->SetRankZones(2, 3, 5);
  weights->AddFocusBuilding(ids->GetValue(10));
  weights->Update();
  const auto expected = BruteRank(boxes, boxes[10], 10);
  auto* out = weights->GetOutput();
  for (int b = 0; b < nb; ++b)
  {
    const auto r = Row(out, b);
    const auto w = expected[b] == 0 ? std::array<double, 3>{ 0, 0, 1 }
                                    : ZoneWeights(expected[b] / 10.0, 0.2, 0.5, 1.0);
    EXPECT_NEAR(r[0], w[0], 1e-6) << b;
    EXPECT_NEAR(r[2], w[2], 1e-6) << b;
  }
  EXPECT_FLOAT_EQ(Row(out, 10)[0], 1.0f);
  // i = 1, 2 fully Phong; i = 3 in the second zone.
  int phong = 0;
  for (int b = 0; b < nb; ++b)
    phong += Row(out, b)[0] == 1.0f;
  EXPECT_EQ(phong, 2);
}

TEST(MultiFocus, APointAtAnyFocusIsFullyPhong)
{
  for (auto mode : { MultiFocusMode::Nearest, MultiFocusMode::InverseDistance })
  {
    // At focus 2 (distance 0), focus 1 far away.
    ExpectWeights(CombineFoci({ 500.0, 0.0 }, mode, 10, 30, 70), 1, 0, 0);
    ExpectWeights(CombineFoci({ 0.0, 500.0, 20.0 }, mode, 10, 30, 70), 1, 0, 0);
  }
  // Nearest: inside d0 of one focus is fully Phong whatever the others.
  ExpectWeights(CombineFoci({ 5.0, 1000.0 }, MultiFocusMode::Nearest, 10, 30, 70), 1, 0, 0);
  // Inverse distance, worked by hand: d = 20 (0.5, 0.5, 0) with weight 1/20,
  // d = 80 (0, 0, 1) with weight 1/80: (0.4, 0.4, 0.2).
  ExpectWeights(
    CombineFoci({ 20.0, 80.0 }, MultiFocusMode::InverseDistance, 10, 30, 70), 0.4, 0.4, 0.2);
  // The paper's w_i = d_i / sum d would give (0.1, 0.1, 0.8) here: the far focus wins.
  const auto far = CombineFoci({ 20.0, 80.0 }, MultiFocusMode::InverseDistance, 10, 30, 70);
  EXPECT_GT(far[0], 0.1 + 1e-9);

  // Through the filter, per point: every focus point's own vertices are Phong.
  auto city =
    Boxes({ { 0, 10, 0, 10, 0, 10 }, { 500, 510, 0, 10, 0, 10 }, { 250, 260, 0, 10, 0, 10 } });
  for (int mode : { vtkFocusStyleWeights::NearestFocus, vtkFocusStyleWeights::InverseDistance })
  {
    vtkNew<vtkFocusStyleWeights> weights;
    weights->SetInputData(city);
    weights->SetMetric(vtkFocusStyleWeights::Euclidean3D);
    weights->SetZones(10, 30, 70);
    weights->SetMultiFocus(mode);
    weights->AddFocusPoint(0, 0, 0);
    weights->AddFocusPoint(510, 10, 10);
    weights->Update();
    auto* w =
      vtkFloatArray::SafeDownCast(weights->GetOutput()->GetPointData()->GetArray("StyleWeights"));
    ASSERT_TRUE(w);
    for (vtkIdType p = 0; p < city->GetNumberOfPoints(); ++p)
    {
      double x[3];
      city->GetPoint(p, x);
      const bool atFocus =
        (x[0] == 0 && x[1] == 0 && x[2] == 0) || (x[0] == 510 && x[1] == 10 && x[2] == 10);
      if (atFocus)
        EXPECT_FLOAT_EQ(w->GetTypedComponent(p, 0), 1.0f) << mode;
      EXPECT_NEAR(
        w->GetTypedComponent(p, 0) + w->GetTypedComponent(p, 1) + w->GetTypedComponent(p, 2), 1.0,
        1e-6);
    }
  }
}

TEST(Weights, LandmarksAreAlwaysPhong)
{
  auto city =
    Boxes({ { 0, 10, 0, 10, 0, 10 }, { 900, 910, 0, 10, 0, 10 }, { 400, 410, 0, 10, 0, 10 } });
  for (int composition : { vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::PerBuilding })
  {
    vtkNew<vtkFocusStyleWeights> weights;
    weights->SetInputData(city);
    weights->SetComposition(composition);
    weights->AddFocusBuilding("B0");
    weights->AddLandmark("B1");
    weights->Update();
    auto* out = weights->GetOutput();
    EXPECT_EQ(Row(out, 1)[0], 1.0f);
    EXPECT_EQ(Row(out, 1)[3], 1.0f);
    EXPECT_EQ(Row(out, 2)[2], 1.0f); // 400 m away, not a landmark: lines
    auto* w = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("StyleWeights"));
    for (vtkIdType p = 24; p < 48; ++p) // the landmark's points
      EXPECT_EQ(w->GetTypedComponent(p, 0), 1.0f);
    auto* counts = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("ZoneBuildingCounts"));
    EXPECT_EQ(counts->GetValue(0), 2);
    EXPECT_EQ(counts->GetValue(2), 1);
  }
  // The generic attribute "landmark" tags building 2.
  vtkNew<vtkIntArray> index;
  index->SetName("BuildingAttributeIndex");
  vtkNew<vtkStringArray> names, values;
  names->SetName("BuildingAttributeName");
  values->SetName("BuildingAttributeValue");
  index->InsertNextValue(2);
  names->InsertNextValue("Landmark");
  values->InsertNextValue("true");
  index->InsertNextValue(1);
  names->InsertNextValue("landmark");
  values->InsertNextValue("0");
  city->GetFieldData()->AddArray(index);
  city->GetFieldData()->AddArray(names);
  city->GetFieldData()->AddArray(values);
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(city);
  weights->AddFocusBuilding("B0");
  weights->Update();
  EXPECT_EQ(Row(weights->GetOutput(), 2)[0], 1.0f);
  EXPECT_EQ(Row(weights->GetOutput(), 1)[2], 1.0f);
}

TEST(Weights, PerBuildingUsesTheBoxDistanceAndRejectsBadSettings)
{
  auto city =
    Boxes({ { 0, 10, 0, 10, 0, 10 }, { 30, 40, 0, 10, 0, 10 }, { 0, 10, 100, 110, 0, 10 } });
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(city);
  weights->SetComposition(vtkFocusStyleWeights::PerBuilding);
  weights->SetMetric(vtkFocusStyleWeights::Ground2D);
  weights->SetZones(10, 30, 100);
  weights->AddFocusBuilding("B0"); // focus (5, 5, 5)
  weights->Update();
  auto* out = weights->GetOutput();
  EXPECT_EQ(Row(out, 0)[0], 1.0f);
  // B1's box is 25 m from (5, 5): (1 - 15/20, 15/20, 0).
  EXPECT_NEAR(Row(out, 1)[0], 0.25, 1e-6);
  EXPECT_NEAR(Row(out, 1)[1], 0.75, 1e-6);
  // B2's box is 95 m away: (0, 5/70, 65/70).
  EXPECT_NEAR(Row(out, 2)[2], 65.0 / 70.0, 1e-6);

  weights->SetZones(10, 10, 100);
  weights->SetGlobalWarningDisplay(0);
  EXPECT_EQ(weights->GetExecutive()->Update(), 0);
  weights->SetZones(10, 30, 100);
  weights->AddFocusBuilding("nope");
  EXPECT_EQ(weights->GetExecutive()->Update(), 0);
}

TEST(CreaseLines, ABoxWithMixedWindingHasTwelveEdges)
{
  // Box faces written with alternating orientation, a coplanar split top.
  auto city = Boxes({ { 0, 10, 0, 10, 0, 10 } });
  vtkNew<vtkCreaseLines> lines;
  lines->SetInputData(city);
  lines->Update();
  EXPECT_EQ(lines->GetOutput()->GetNumberOfLines(), 12);
  // Two coplanar quads of opposite winding sharing an edge: no crease.
  {
    vtkNew<vtkPolyData> flat;
    vtkNew<vtkPoints> points;
    const double xy[6][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 }, { 2, 0 }, { 2, 1 } };
    for (const auto& p : xy)
      points->InsertNextPoint(p[0], p[1], 0.0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType a[4] = { 0, 1, 2, 3 }, b[4] = { 1, 2, 5, 4 }; // b runs clockwise
    polys->InsertNextCell(4, a);
    polys->InsertNextCell(4, b);
    vtkNew<vtkIntArray> building;
    building->SetName("BuildingIndex");
    building->InsertNextValue(0);
    building->InsertNextValue(0);
    flat->SetPoints(points);
    flat->SetPolys(polys);
    flat->GetCellData()->AddArray(building);
    vtkNew<vtkCreaseLines> flatLines;
    flatLines->SetInputData(flat);
    flatLines->BorderEdgesOff();
    flatLines->Update();
    EXPECT_EQ(flatLines->GetOutput()->GetNumberOfLines(), 0);
    // The outline: 4 straight sides; two of them run through the shared
    // edge's ends and are joined unless MergeCollinear is off.
    flatLines->BorderEdgesOn();
    flatLines->Update();
    EXPECT_EQ(flatLines->GetOutput()->GetNumberOfLines(), 4);
    EXPECT_EQ(flatLines->GetMergedEdges(), 2);
    flatLines->MergeCollinearOff();
    flatLines->Update();
    EXPECT_EQ(flatLines->GetOutput()->GetNumberOfLines(), 6);
  }
  // Triangulated, the diagonals are not creases.
  auto triangles = ReadTriangles(std::string(URBANLENS_DATA_DIR) + "/Building_LOD2-EPSG25832.gml");
  lines->SetInputData(triangles);
  lines->Update();
  vtkPolyData* out = lines->GetOutput();
  // The SIG3D house: 4 walls, 2 roof planes, a ground: 4 ground edges, 4
  // vertical corners, 2 eaves, 2 gable tops x 2 sides, 1 ridge = 15 creases.
  EXPECT_EQ(out->GetNumberOfLines(), 15);
  auto* index = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("StyleBuildingIndex"));
  ASSERT_TRUE(index);
  EXPECT_EQ(index->GetNumberOfTuples(), 2 * out->GetNumberOfLines());
  // 90 degrees apart everywhere but the roof pitch: a feature angle above it leaves fewer.
  lines->SetFeatureAngle(89.0);
  lines->Update();
  EXPECT_LT(lines->GetOutput()->GetNumberOfLines(), 15);
}

TEST(StyleGeometry, PointsSharedByTwoBuildingsAreDuplicated)
{
  vtkNew<vtkPolyData> pd;
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 4; ++i)
    points->InsertNextPoint(i, i % 2, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType a[3] = { 0, 1, 2 }, b[3] = { 1, 2, 3 };
  polys->InsertNextCell(3, a);
  polys->InsertNextCell(3, b);
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  building->InsertNextValue(4);
  building->InsertNextValue(9);
  pd->SetPoints(points);
  pd->SetPolys(polys);
  pd->GetCellData()->AddArray(building);
  vtkNew<vtkBuildingStyleGeometry> geometry;
  geometry->SetInputData(pd);
  geometry->Update();
  vtkPolyData* out = geometry->GetOutput();
  EXPECT_EQ(geometry->GetDuplicatedPoints(), 2);
  EXPECT_EQ(out->GetNumberOfPoints(), 6);
  auto* index = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("StyleBuildingIndex"));
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < 2; ++c)
  {
    out->GetCellPoints(c, cell);
    for (vtkIdType k = 0; k < 3; ++k)
      EXPECT_EQ(index->GetValue(cell->GetId(k)), c == 0 ? 4.0f : 9.0f);
  }
  // The reader's rings never share points: nothing duplicated on real data.
  geometry->SetInputData(ReadTriangles(Berlin));
  geometry->Update();
  EXPECT_EQ(geometry->GetDuplicatedPoints(), 0);
}

TEST(Weights, TheGeometryCacheFollowsTheInput)
{
  auto city = Boxes({ { 0, 10, 0, 10, 0, 10 }, { 20, 30, 0, 10, 0, 10 } });
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(city);
  weights->SetComposition(vtkFocusStyleWeights::PerBuilding);
  weights->SetZones(10, 30, 100);
  weights->AddFocusBuilding("B0");
  weights->Update();
  // B1's box is 15 m from the focus (5, 5): f_p = 1 - 5/20.
  EXPECT_NEAR(Row(weights->GetOutput(), 1)[0], 0.75, 1e-6);
  // Move B1 500 m east: the cached boxes must follow (lines), and a new
  // focus alone must not lose them.
  vtkPoints* points = city->GetPoints();
  for (vtkIdType p = 24; p < 48; ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    points->SetPoint(p, x[0] + 500.0, x[1], x[2]);
  }
  points->Modified();
  weights->Update();
  EXPECT_EQ(Row(weights->GetOutput(), 1)[2], 1.0f);
  weights->RemoveAllFocusBuildings();
  weights->AddFocusBuilding("B1");
  weights->Update();
  EXPECT_EQ(Row(weights->GetOutput(), 1)[0], 1.0f);
  EXPECT_EQ(Row(weights->GetOutput(), 0)[2], 1.0f);
}
