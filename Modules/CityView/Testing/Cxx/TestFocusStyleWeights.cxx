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
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>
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
  // Inverse distance beyond d0, worked by hand: d = 20 (0.5, 0.5, 0) with
  // weight 1/(20 - 10), d = 80 (0, 0, 1) with weight 1/(80 - 10):
  // (0.05, 0.05, 1/70) / (1/10 + 1/70) = (0.4375, 0.4375, 0.125).
  ExpectWeights(CombineFoci({ 20.0, 80.0 }, MultiFocusMode::InverseDistance, 10, 30, 70), 0.4375,
    0.4375, 0.125);
  // The paper's Eq. 3 as printed, w_i = d_i / sum d: w = (0.2, 0.8), so
  // (0.1, 0.1, 0.8): the far focus wins; at focus A it is all B's lines.
  ExpectWeights(CombineFoci({ 20.0, 80.0 }, MultiFocusMode::Paper, 10, 30, 70), 0.1, 0.1, 0.8);
  ExpectWeights(CombineFoci({ 0.0, 500.0 }, MultiFocusMode::Paper, 10, 30, 70), 0, 0, 1);
  // Both at distance 0: equal weights.
  ExpectWeights(CombineFoci({ 0.0, 0.0 }, MultiFocusMode::Paper, 10, 30, 70), 1, 0, 0);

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

// Eq. 2: inside d0 the point is fully Phong, whichever other foci there are.
TEST(MultiFocus, InsideD0OfOneOfTwoFociIsFullyPhong)
{
  // 5 m from focus A, focus B 500 m away, zones 30/90/200 m.
  for (auto mode : { MultiFocusMode::Nearest, MultiFocusMode::InverseDistance })
  {
    const auto w = CombineFoci({ 5.0, 500.0 }, mode, 30, 90, 200);
    EXPECT_EQ(w[0], 1.0) << static_cast<int>(mode);
    EXPECT_EQ(w[2], 0.0) << static_cast<int>(mode);
    // Just beyond d0 the weights move on continuously from there.
    const auto beyond = CombineFoci({ 30.01, 500.0 }, mode, 30, 90, 200);
    EXPECT_GT(beyond[0], 0.99) << static_cast<int>(mode);
  }
  // Through the filter, per point: a building 3 to 7 m from focus A.
  auto city = Boxes({ { 3, 7, -1, 1, 0, 10 }, { 250, 260, 0, 10, 0, 10 } });
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(city);
  weights->SetMetric(vtkFocusStyleWeights::Ground2D);
  weights->SetZones(30, 90, 200);
  weights->SetMultiFocus(vtkFocusStyleWeights::InverseDistance);
  weights->AddFocusPoint(0, 0, 0);
  weights->AddFocusPoint(500, 0, 0);
  weights->Update();
  auto* w =
    vtkFloatArray::SafeDownCast(weights->GetOutput()->GetPointData()->GetArray("StyleWeights"));
  ASSERT_TRUE(w);
  for (vtkIdType p = 0; p < 24; ++p) // the first box's points, all within 7.1 m of A
    EXPECT_EQ(w->GetTypedComponent(p, 0), 1.0f) << p;
  EXPECT_EQ(Row(weights->GetOutput(), 0)[0], 1.0f);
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

namespace
{
// Eq. 2 written out for the oracles below.
std::array<double, 3> Eq2(double d, double d0, double d1, double d2)
{
  if (d <= d0)
    return { 1, 0, 0 };
  if (d > d2)
    return { 0, 0, 1 };
  if (d <= d1)
    return { (d1 - d) / (d1 - d0), (d - d0) / (d1 - d0), 0 };
  return { 0, (d2 - d) / (d2 - d1), (d - d1) / (d2 - d1) };
}
}

// A building's zone has one definition: the CLI's zone_buildings (the
// filter's ZoneBuildingCounts) is the same under either composition, and
// equal to the zone of Eq. 2 at the distance of the building's box,
// computed here by brute force from the triangles.
TEST(Zones, OneDefinitionOfABuildingsZoneWhateverTheComposition)
{
  auto triangles = ReadTriangles(Berlin);
  auto* cellBuilding =
    vtkIntArray::SafeDownCast(triangles->GetCellData()->GetArray("BuildingIndex"));
  auto* ids =
    vtkStringArray::SafeDownCast(triangles->GetFieldData()->GetAbstractArray("BuildingIds"));
  const int nb = static_cast<int>(ids->GetNumberOfValues());
  std::vector<std::array<double, 6>> box(nb, { 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 });
  for (vtkIdType c = 0; c < triangles->GetNumberOfCells(); ++c)
  {
    const int b = cellBuilding->GetValue(c);
    vtkNew<vtkIdList> pts;
    triangles->GetCellPoints(c, pts);
    for (vtkIdType k = 0; k < pts->GetNumberOfIds(); ++k)
    {
      double x[3];
      triangles->GetPoint(pts->GetId(k), x);
      for (int a = 0; a < 3; ++a)
      {
        box[b][2 * a] = std::min(box[b][2 * a], x[a]);
        box[b][2 * a + 1] = std::max(box[b][2 * a + 1], x[a]);
      }
    }
  }
  const int focus = static_cast<int>(ids->LookupValue("BLDG_0003000e002837ee"));
  ASSERT_GE(focus, 0);
  const double fx = 0.5 * (box[focus][0] + box[focus][1]),
               fy = 0.5 * (box[focus][2] + box[focus][3]);
  int expected[3] = { 0, 0, 0 };
  for (int b = 0; b < nb; ++b)
  {
    if (box[b][0] > box[b][1])
      continue;
    const double gx = std::max({ 0.0, box[b][0] - fx, fx - box[b][1] });
    const double gy = std::max({ 0.0, box[b][2] - fy, fy - box[b][3] });
    const auto w = Eq2(std::hypot(gx, gy), 20, 60, 140);
    ++expected[std::max_element(w.begin(), w.end()) - w.begin()];
  }
  for (int composition : { vtkFocusStyleWeights::PerPoint, vtkFocusStyleWeights::PerBuilding })
  {
    vtkNew<vtkFocusStyleWeights> weights;
    weights->SetInputData(triangles);
    weights->SetComposition(composition);
    weights->SetZones(20, 60, 140);
    weights->AddFocusBuilding("BLDG_0003000e002837ee");
    weights->Update();
    auto* counts = vtkIntArray::SafeDownCast(
      weights->GetOutput()->GetFieldData()->GetArray("ZoneBuildingCounts"));
    ASSERT_TRUE(counts);
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(counts->GetValue(k), expected[k]) << "composition " << composition << " zone " << k;
  }
}

// Under the rank metric a point with no building (the ground) is ranked as
// the building whose footprint box is nearest, not by metres compared with
// zones of at most 1.
TEST(Weights, TheGroundUnderTheRankMetricTakesItsNearestBuildingsRank)
{
  const std::vector<std::array<double, 6>> houses = { { 0, 10, 0, 10, 0, 10 },
    { 40, 50, 0, 10, 0, 10 }, { 100, 110, 0, 10, 0, 10 } };
  auto city = Boxes(houses);
  // The ground: a grid of quads that belong to no building.
  auto* points = city->GetPoints();
  auto* building = vtkIntArray::SafeDownCast(city->GetCellData()->GetArray("BuildingIndex"));
  const vtkIdType firstGround = city->GetNumberOfPoints();
  const int n = 40;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      points->InsertNextPoint(-20 + 150.0 * i / n, -30 + 70.0 * j / n, 0.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
    {
      const vtkIdType q[4] = { firstGround + j * (n + 1) + i, firstGround + j * (n + 1) + i + 1,
        firstGround + (j + 1) * (n + 1) + i + 1, firstGround + (j + 1) * (n + 1) + i };
      city->GetPolys()->InsertNextCell(4, q);
      building->InsertNextValue(-1);
    }
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputData(city);
  weights->SetMetric(vtkFocusStyleWeights::BuildingRank);
  weights->SetRankZones(1, 1, 1); // ranks 1, 2, 3: Phong, Gooch, lines
  weights->AddFocusBuilding("B0");
  weights->Update();
  auto* w =
    vtkFloatArray::SafeDownCast(weights->GetOutput()->GetPointData()->GetArray("StyleWeights"));
  ASSERT_TRUE(w);
  int checked = 0, styles[3] = { 0, 0, 0 };
  for (vtkIdType p = firstGround; p < city->GetNumberOfPoints(); ++p)
  {
    double x[3];
    city->GetPoint(p, x);
    // Brute force: the nearest footprint box (ties, on the bisectors, skipped).
    double best = 1e300, second = 1e300;
    int nearest = -1;
    for (int b = 0; b < 3; ++b)
    {
      const double gx = std::max({ 0.0, houses[b][0] - x[0], x[0] - houses[b][1] });
      const double gy = std::max({ 0.0, houses[b][2] - x[1], x[1] - houses[b][3] });
      const double d = std::hypot(gx, gy);
      if (d < best)
      {
        second = best;
        best = d;
        nearest = b;
      }
      else
        second = std::min(second, d);
    }
    if (second - best < 1e-6)
      continue;
    ++checked;
    ++styles[nearest];
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(w->GetTypedComponent(p, k), k == nearest ? 1.0f : 0.0f)
        << "ground point " << x[0] << ", " << x[1] << " near B" << nearest;
  }
  EXPECT_GT(checked, 1500);
  EXPECT_GT(styles[0], 100);
  EXPECT_GT(styles[1], 100);
  EXPECT_GT(styles[2], 100);
  EXPECT_EQ(weights->FindNearestBuilding(45, -25), 1);
  EXPECT_EQ(weights->FindNearestBuilding(5, 5), 0);
}

namespace
{
// A convex solid of planar faces, each ring wound outward, the rings of
// every other face then reversed (CityGML's unreliable winding).
struct Solid
{
  std::vector<std::vector<std::array<double, 3>>> Faces;
};

Solid GableHouse(double x0, double length, double width, double eaves, double pitchDegrees)
{
  const double w = width, h = eaves,
               ridge = eaves + 0.5 * width * std::tan(vtkMath::RadiansFromDegrees(pitchDegrees));
  const double x1 = x0 + length;
  Solid s;
  s.Faces = {
    { { x0, 0, 0 }, { x0, w, 0 }, { x1, w, 0 }, { x1, 0, 0 } },                       // ground
    { { x0, 0, 0 }, { x1, 0, 0 }, { x1, 0, h }, { x0, 0, h } },                       // south wall
    { { x1, w, 0 }, { x0, w, 0 }, { x0, w, h }, { x1, w, h } },                       // north wall
    { { x0, w, 0 }, { x0, 0, 0 }, { x0, 0, h }, { x0, w / 2, ridge }, { x0, w, h } }, // west gable
    { { x1, 0, 0 }, { x1, w, 0 }, { x1, w, h }, { x1, w / 2, ridge }, { x1, 0, h } }, // east gable
    { { x0, 0, h }, { x1, 0, h }, { x1, w / 2, ridge }, { x0, w / 2, ridge } },       // south roof
    { { x1, w, h }, { x0, w, h }, { x0, w / 2, ridge }, { x1, w / 2, ridge } },       // north roof
  };
  return s;
}

// A flat-roofed prism on a triangle with a plan corner of `corner` degrees
// at (x0, 0) (the other two corners share the rest).
Solid WedgeBlock(double x0, double side, double corner, double height)
{
  const double c = vtkMath::RadiansFromDegrees(corner);
  const std::array<double, 2> p[3] = { { x0, 0 }, { x0 + side, 0 },
    { x0 + side * std::cos(c), side * std::sin(c) } };
  Solid s;
  s.Faces.push_back({ { p[0][0], p[0][1], 0 }, { p[2][0], p[2][1], 0 }, { p[1][0], p[1][1], 0 } });
  s.Faces.push_back(
    { { p[0][0], p[0][1], height }, { p[1][0], p[1][1], height }, { p[2][0], p[2][1], height } });
  for (int k = 0; k < 3; ++k)
  {
    const auto& a = p[k];
    const auto& b = p[(k + 1) % 3];
    s.Faces.push_back(
      { { a[0], a[1], 0 }, { b[0], b[1], 0 }, { b[0], b[1], height }, { a[0], a[1], height } });
  }
  return s;
}

using Segment = std::array<std::array<long long, 3>, 2>;

Segment Key(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  std::array<long long, 3> ka, kb;
  for (int k = 0; k < 3; ++k)
  {
    ka[k] = std::llround(a[k] * 1000.0);
    kb[k] = std::llround(b[k] * 1000.0);
  }
  return ka < kb ? Segment{ ka, kb } : Segment{ kb, ka };
}

std::array<double, 3> Newell(const std::vector<std::array<double, 3>>& f)
{
  std::array<double, 3> n = { 0, 0, 0 };
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    const auto& a = f[i];
    const auto& b = f[(i + 1) % f.size()];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  return { n[0] / len, n[1] / len, n[2] / len };
}
}

// Creases by the dihedral angle, against brute force: every pair of faces
// of a convex solid, the shared edge found by coordinates, the normals
// turned to point away from the solid's centroid, the angle between them
// compared with the feature angle. A gable roof of 80° pitch (its ridge
// bends the normals by 160°), a 50° one, and a block with a 20° plan corner,
// their rings wound every which way, at feature angles below and above 90°.
TEST(CreaseLines, DihedralAnglesOfHandBuiltRoofsAgainstBruteForce)
{
  const std::vector<Solid> solids = { GableHouse(0, 12, 6, 5, 80), GableHouse(30, 10, 8, 4, 50),
    WedgeBlock(60, 20, 20, 9) };
  vtkNew<vtkPolyData> city;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  int face = 0;
  for (std::size_t b = 0; b < solids.size(); ++b)
    for (const auto& f : solids[b].Faces)
    {
      std::vector<vtkIdType> ring;
      for (const auto& p : f)
        ring.push_back(points->InsertNextPoint(p.data()));
      if (face++ % 2 == 1)
        std::reverse(ring.begin(), ring.end());
      polys->InsertNextCell(static_cast<vtkIdType>(ring.size()), ring.data());
      building->InsertNextValue(static_cast<int>(b));
    }
  city->SetPoints(points);
  city->SetPolys(polys);
  city->GetCellData()->AddArray(building);

  for (double angle : { 30.0, 60.0, 95.0, 120.0, 150.0, 165.0 })
  {
    std::set<Segment> expected;
    for (const Solid& s : solids)
    {
      std::array<double, 3> centroid = { 0, 0, 0 };
      int count = 0;
      for (const auto& f : s.Faces)
        for (const auto& p : f)
        {
          for (int k = 0; k < 3; ++k)
            centroid[k] += p[k];
          ++count;
        }
      for (auto& c : centroid)
        c /= count;
      auto outward = [&](const std::vector<std::array<double, 3>>& f) {
        auto n = Newell(f);
        double toFace = 0.0;
        for (int k = 0; k < 3; ++k)
          toFace += n[k] * (f[0][k] - centroid[k]);
        if (toFace < 0)
          n = { -n[0], -n[1], -n[2] };
        return n;
      };
      for (std::size_t i = 0; i < s.Faces.size(); ++i)
        for (std::size_t j = i + 1; j < s.Faces.size(); ++j)
        {
          const auto& fi = s.Faces[i];
          const auto& fj = s.Faces[j];
          for (std::size_t a = 0; a < fi.size(); ++a)
            for (std::size_t c = 0; c < fj.size(); ++c)
            {
              const Segment ei = Key(fi[a], fi[(a + 1) % fi.size()]);
              if (ei != Key(fj[c], fj[(c + 1) % fj.size()]))
                continue;
              const auto ni = outward(fi), nj = outward(fj);
              const double cosine = ni[0] * nj[0] + ni[1] * nj[1] + ni[2] * nj[2];
              const double dihedral =
                vtkMath::DegreesFromRadians(std::acos(std::max(-1.0, std::min(1.0, cosine))));
              if (dihedral > angle)
                expected.insert(ei);
            }
        }
    }
    vtkNew<vtkCreaseLines> lines;
    lines->SetInputData(city);
    lines->SetFeatureAngle(angle);
    lines->BorderEdgesOff();
    lines->MergeCollinearOff();
    lines->Update();
    vtkPolyData* out = lines->GetOutput();
    std::set<Segment> found;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    {
      double a[3], b[3];
      out->GetPoint(out->GetCell(c)->GetPointId(0), a);
      out->GetPoint(out->GetCell(c)->GetPointId(1), b);
      found.insert(Key({ a[0], a[1], a[2] }, { b[0], b[1], b[2] }));
    }
    EXPECT_EQ(found, expected) << "feature angle " << angle << ": " << found.size() << " found, "
                               << expected.size() << " expected";
    EXPECT_EQ(expected.empty(), angle > 160.0) << angle; // 160°: the sharpest bend here
  }
  // The 80° ridge and the 20° corner bend the normals by 160°.
  vtkNew<vtkCreaseLines> steep;
  steep->SetInputData(city);
  steep->SetFeatureAngle(155.0);
  steep->BorderEdgesOff();
  steep->Update();
  EXPECT_EQ(steep->GetOutput()->GetNumberOfLines(), 2); // the ridge and the corner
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
  // The reader's rings never share points: nothing duplicated on real data,
  // and then nothing copied either (at 100 000 buildings the copy was
  // ~150 MB): the output holds the input's own points and polygons.
  vtkSmartPointer<vtkPolyData> berlin = ReadTriangles(Berlin);
  geometry->SetInputData(berlin);
  geometry->Update();
  EXPECT_EQ(geometry->GetDuplicatedPoints(), 0);
  out = geometry->GetOutput();
  EXPECT_EQ(out->GetPoints(), berlin->GetPoints());
  EXPECT_EQ(out->GetPolys(), berlin->GetPolys());
  // Each point's building is its cells' (brute force over the cells).
  index = vtkFloatArray::SafeDownCast(out->GetPointData()->GetArray("StyleBuildingIndex"));
  ASSERT_NE(index, nullptr);
  auto* cellBuilding = vtkIntArray::SafeDownCast(berlin->GetCellData()->GetArray("BuildingIndex"));
  int wrong = 0;
  for (vtkIdType c = 0; c < berlin->GetNumberOfCells(); ++c)
  {
    berlin->GetCellPoints(c, cell);
    for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      wrong += index->GetValue(cell->GetId(k)) != static_cast<float>(cellBuilding->GetValue(c));
  }
  EXPECT_EQ(wrong, 0);
}

// Without the line cells the joined runs are counted, not walked: the count
// must be the number of lines the walk writes, on a real district (its
// rings split straight edges, so many runs join several edges).
TEST(CreaseLines, TheCountWithoutLinesIsTheNumberOfLinesWritten)
{
  vtkSmartPointer<vtkPolyData> district = ReadTriangles(Berlin);
  vtkNew<vtkCreaseLines> written, counted;
  written->SetInputData(district);
  written->Update();
  counted->SetInputData(district);
  counted->SetGenerateLines(false);
  counted->Update();
  EXPECT_EQ(counted->GetOutput()->GetNumberOfLines(), 0);
  EXPECT_GT(written->GetMergedEdges(), 100) << "the district's runs join edges";
  EXPECT_EQ(counted->GetNumberOfCreaseLines(), written->GetOutput()->GetNumberOfLines());
  EXPECT_EQ(counted->GetMergedEdges(), written->GetMergedEdges());
  EXPECT_EQ(written->GetNumberOfCreaseLines(), written->GetOutput()->GetNumberOfLines());
}

// The triangles of port 1 carry one code a corner: its index in the
// triangle plus 4 x the mask of the triangle's crease edges. Checked
// against the crease edges of port 0 (the lines, by their end points) on a
// gable house: a triangle edge is marked exactly where it lies on a line.
TEST(CreaseLines, SurfaceEdgeCodesMarkTheCreaseEdgesOfEachTriangle)
{
  vtkSmartPointer<vtkPolyData> house = ReadTriangles(Berlin);
  vtkNew<vtkCreaseLines> lines;
  lines->SetInputData(house);
  lines->SetGenerateSurfaceEdges(true);
  lines->SetMergeCollinear(false); // each line one edge, so that edges can be matched
  lines->Update();
  vtkPolyData* edges = lines->GetOutput();
  vtkPolyData* surface = lines->GetOutput(1);
  ASSERT_GT(edges->GetNumberOfLines(), 0);
  EXPECT_EQ(lines->GetNumberOfCreaseLines(), edges->GetNumberOfLines());
  auto key = [](const double a[3], const double b[3]) {
    auto q = [](const double* x) {
      return std::array<long long, 3>{ std::llround(x[0] * 1000), std::llround(x[1] * 1000),
        std::llround(x[2] * 1000) };
    };
    auto p = q(a), r = q(b);
    return p < r ? std::make_pair(p, r) : std::make_pair(r, p);
  };
  std::set<std::pair<std::array<long long, 3>, std::array<long long, 3>>> creases;
  for (vtkIdType l = 0; l < edges->GetNumberOfCells(); ++l)
  {
    double a[3], b[3];
    edges->GetPoint(2 * l, a);
    edges->GetPoint(2 * l + 1, b);
    creases.insert(key(a, b));
  }
  auto* code = vtkFloatArray::SafeDownCast(surface->GetPointData()->GetArray("StyleCreaseEdge"));
  ASSERT_NE(code, nullptr);
  ASSERT_EQ(code->GetNumberOfComponents(), 1);
  ASSERT_EQ(surface->GetNumberOfPoints(), 3 * surface->GetNumberOfCells());
  int wrong = 0, marked = 0;
  for (vtkIdType t = 0; t < surface->GetNumberOfCells(); ++t)
  {
    const int c0 = static_cast<int>(code->GetValue(3 * t));
    for (int v = 0; v < 3; ++v)
    {
      const int c = static_cast<int>(code->GetValue(3 * t + v));
      wrong += (c & 3) != v || (c >> 2) != (c0 >> 2); // its corner, the triangle's mask
    }
    for (int e = 0; e < 3; ++e)
    {
      double a[3], b[3];
      surface->GetPoint(3 * t + e, a);
      surface->GetPoint(3 * t + (e + 1) % 3, b);
      const bool isCrease = creases.count(key(a, b)) > 0;
      const bool isMarked = ((c0 >> 2) >> e) & 1;
      marked += isMarked;
      wrong += isCrease != isMarked;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(marked, 0);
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
