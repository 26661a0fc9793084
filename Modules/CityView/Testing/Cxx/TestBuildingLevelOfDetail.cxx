// SPDX-License-Identifier: BSD-3-Clause
// Importance-driven level of detail (vtkBuildingLevelOfDetail, vtkCityView's
// ImportanceLOD): the far buildings of a multi-LoD file drawn from their
// LoD1 against a separate read of the file at LoD 1, the near ones from
// their LoD2 against a read at LoD 2; a footprint block against a
// hand-built building; a focus change switching the forms without a second
// read, the crease lines following.
#include "vtkBuildingLevelOfDetail.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkCityView.h"
#include "vtkCreaseLines.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMultiStylePass.h"

#include "vtkBuildingStyleGeometry.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
const std::string MultiLod = std::string(URBANLENS_DATA_DIR) + "/multi_lod.json";
const char* FocusId = "6751773";
const char* SecondFocusId = "2921895";
const double Zones[3] = { 20.0, 60.0, 100.0 };

using Triangle = std::array<std::array<long long, 3>, 3>;

// A triangle as its three corners in the file's CRS, in whole millimetres
// (3D BAG writes millimetres), corners sorted: independent of the local
// origin of the read and of the winding.
Triangle Key(vtkPolyData* data, vtkIdType cell, const double origin[3])
{
  vtkIdType n = 0;
  const vtkIdType* pts = nullptr;
  data->GetCellPoints(cell, n, pts);
  Triangle t{};
  for (int k = 0; k < 3 && k < n; ++k)
  {
    double x[3];
    data->GetPoint(pts[k], x);
    for (int j = 0; j < 3; ++j)
      t[k][j] = std::llround((x[j] + origin[j]) * 1000.0);
  }
  std::sort(t.begin(), t.end());
  return t;
}

// Per building id, the sorted triangles of `data`.
std::map<std::string, std::vector<Triangle>> TrianglesById(
  vtkPolyData* data, const double origin[3])
{
  auto* ids = vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* building = vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("BuildingIndex"));
  std::map<std::string, std::vector<Triangle>> out;
  for (vtkIdType c = 0; c < data->GetNumberOfCells(); ++c)
    out[ids->GetValue(building->GetValue(c))].push_back(Key(data, c, origin));
  for (auto& entry : out)
    std::sort(entry.second.begin(), entry.second.end());
  return out;
}

// The file read by its own reader at one LoD, triangulated.
struct Read
{
  vtkNew<vtkCityJSONBuildingReader> Reader;
  vtkNew<vtkCityGMLTriangulator> Triangles;
  int Executions = 0;
  explicit Read(int lod)
  {
    this->Reader->SetFileName(MultiLod.c_str());
    this->Reader->SetLOD(lod);
    vtkNew<vtkCallbackCommand> count;
    count->SetClientData(&this->Executions);
    count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
    this->Reader->AddObserver(vtkCommand::EndEvent, count);
    this->Triangles->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangles->Update();
  }
  vtkPolyData* Output() { return this->Triangles->GetOutput(); }
};

// The oracle of "wholly in the line zone", by brute force on a read at LoD 2:
// the ground distance from the focus building's 3D box centre to each
// building's footprint box, at least d2.
std::map<std::string, bool> FarByBruteForce(vtkPolyData* lod2, const std::string& focus)
{
  auto* ids = vtkStringArray::SafeDownCast(lod2->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* building = vtkIntArray::SafeDownCast(lod2->GetCellData()->GetArray("BuildingIndex"));
  std::map<std::string, std::array<double, 6>> box;
  for (vtkIdType c = 0; c < lod2->GetNumberOfCells(); ++c)
  {
    auto it = box
                .emplace(ids->GetValue(building->GetValue(c)),
                  std::array<double, 6>{ 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 })
                .first;
    vtkIdType n = 0;
    const vtkIdType* pts = nullptr;
    lod2->GetCellPoints(c, n, pts);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      lod2->GetPoint(pts[k], x);
      for (int j = 0; j < 3; ++j)
      {
        it->second[2 * j] = std::min(it->second[2 * j], x[j]);
        it->second[2 * j + 1] = std::max(it->second[2 * j + 1], x[j]);
      }
    }
  }
  const auto& f = box.at(focus);
  const double cx = 0.5 * (f[0] + f[1]), cy = 0.5 * (f[2] + f[3]);
  std::map<std::string, bool> far;
  for (const auto& entry : box)
  {
    const auto& b = entry.second;
    const double dx = std::max({ b[0] - cx, 0.0, cx - b[1] });
    const double dy = std::max({ b[2] - cy, 0.0, cy - b[3] });
    far[entry.first] = std::hypot(dx, dy) >= Zones[2];
  }
  return far;
}
}

TEST(BuildingLevelOfDetail, FarBuildingsDrawTheirLoD1AndNearOnesTheirLoD2)
{
  Read all(vtkCityModelReader::AllLODs);
  vtkNew<vtkPolyData> detailed, coarse;
  EXPECT_EQ(vtkBuildingLevelOfDetail::SplitLevels(all.Output(), -1, 1, detailed, coarse), 0);
  vtkNew<vtkTrivialProducer> detailSource, coarseSource;
  detailSource->SetOutput(detailed);
  coarseSource->SetOutput(coarse);
  vtkNew<vtkFocusStyleWeights> weights;
  weights->SetInputConnection(detailSource->GetOutputPort());
  weights->AddFocusBuilding(FocusId);
  weights->SetZones(Zones[0], Zones[1], Zones[2]);
  weights->ComputePointWeightsOff();
  vtkNew<vtkBuildingLevelOfDetail> lod;
  lod->SetInputConnection(0, detailSource->GetOutputPort());
  lod->SetCoarseConnection(coarseSource->GetOutputPort());
  lod->SetZonesConnection(weights->GetOutputPort());
  lod->Update();
  vtkPolyData* drawn = lod->GetOutput();

  // The independent reads: the file at LoD 1 and at LoD 2, each on its own.
  Read lod1(1), lod2(2);
  const auto drawnById = TrianglesById(drawn, all.Reader->GetLocalOrigin());
  const auto lod1ById = TrianglesById(lod1.Output(), lod1.Reader->GetLocalOrigin());
  const auto lod2ById = TrianglesById(lod2.Output(), lod2.Reader->GetLocalOrigin());
  const auto far = FarByBruteForce(lod2.Output(), FocusId);
  ASSERT_EQ(far.size(), 10u);
  int farCount = 0;
  for (const auto& entry : far)
  {
    const std::string& id = entry.first;
    farCount += entry.second;
    const auto& expected = entry.second ? lod1ById.at(id) : lod2ById.at(id);
    ASSERT_TRUE(drawnById.count(id)) << id;
    EXPECT_EQ(drawnById.at(id).size(), expected.size()) << id << (entry.second ? " far" : " near");
    EXPECT_TRUE(drawnById.at(id) == expected) << id << (entry.second ? " far" : " near");
    // The two LoDs do differ, or the comparison would prove nothing.
    EXPECT_FALSE(lod1ById.at(id) == lod2ById.at(id)) << id;
  }
  EXPECT_EQ(farCount, 8); // at 100 m: the focus and 3374155 (38 m away) are near
  EXPECT_EQ(lod->GetNumberOfFileCoarseBuildings(), farCount);
  EXPECT_EQ(lod->GetNumberOfBlockBuildings(), 0);
}

namespace
{
// A hand-built building: a regular n-gon footprint of radius r at z = 2
// (its ground polygon fanned into n - 2 triangles, wound clockwise from
// above as CityGML's ground surfaces are), walls up to z = 8 and a pyramid
// roof whose apex is at z = 14; LoD 2. With `ground` false there is no
// ground surface (the block's footprint is then the points' hull).
vtkSmartPointer<vtkPolyData> NGonHouse(int n, double r, bool ground)
{
  auto house = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> building;
  building->SetName("BuildingIndex");
  vtkNew<vtkUnsignedCharArray> type, lod;
  type->SetName("SurfaceType");
  lod->SetName("LOD");
  vtkNew<vtkFloatArray> normal;
  normal->SetName("Normal");
  normal->SetNumberOfComponents(3);
  auto corner = [&](int k, double z) {
    const double a = 2.0 * vtkMath::Pi() * k / n;
    return points->InsertNextPoint(r * std::cos(a), r * std::sin(a), z);
  };
  auto add = [&](vtkIdType a, vtkIdType b, vtkIdType c, int surface) {
    const vtkIdType ids[3] = { a, b, c };
    polys->InsertNextCell(3, ids);
    building->InsertNextValue(0);
    type->InsertNextValue(surface);
    lod->InsertNextValue(2);
    normal->InsertNextTuple3(0, 0, 0); // not read by the block
  };
  std::vector<vtkIdType> bottom, top;
  for (int k = 0; k < n; ++k)
    bottom.push_back(corner(k, 2.0));
  for (int k = 0; k < n; ++k)
    top.push_back(corner(k, 8.0));
  const vtkIdType apex = points->InsertNextPoint(0.0, 0.0, 14.0);
  if (ground)
    for (int k = 1; k + 1 < n; ++k)
      add(bottom[0], bottom[k + 1], bottom[k], 3);
  for (int k = 0; k < n; ++k)
  {
    add(bottom[k], bottom[(k + 1) % n], top[(k + 1) % n], 1);
    add(bottom[k], top[(k + 1) % n], top[k], 1);
    add(top[k], top[(k + 1) % n], apex, 2);
  }
  house->SetPoints(points);
  house->SetPolys(polys);
  house->GetCellData()->AddArray(building);
  house->GetCellData()->AddArray(type);
  house->GetCellData()->AddArray(lod);
  house->GetCellData()->AddArray(normal);
  vtkNew<vtkStringArray> ids;
  ids->SetName("BuildingIds");
  ids->InsertNextValue("HOUSE");
  house->GetFieldData()->AddArray(ids);
  return house;
}

double Area(vtkPolyData* data, vtkIdType c, double normal[3])
{
  vtkIdType n = 0;
  const vtkIdType* pts = nullptr;
  data->GetCellPoints(c, n, pts);
  double a[3], b[3], d[3], e[3];
  data->GetPoint(pts[0], a);
  data->GetPoint(pts[1], b);
  data->GetPoint(pts[2], d);
  for (int k = 0; k < 3; ++k)
  {
    e[k] = d[k] - a[k];
    b[k] -= a[k];
  }
  vtkMath::Cross(b, e, normal);
  const double twice = vtkMath::Normalize(normal);
  return 0.5 * twice;
}
}

TEST(BuildingLevelOfDetail, AFootprintBlockHasTheHandComputedTrianglesAndBounds)
{
  for (bool ground : { true, false })
    for (int n : { 4, 7, 12 })
    {
      const double r = 10.0;
      auto house = NGonHouse(n, r, ground);
      vtkNew<vtkFocusStyleWeights> weights;
      weights->SetInputData(house);
      weights->AddFocusPoint(1000.0, 0.0, 0.0); // far beyond d2 = 200 m: the house is lines
      weights->ComputePointWeightsOff();
      vtkNew<vtkBuildingLevelOfDetail> lod;
      lod->SetInputData(0, house);
      lod->SetZonesConnection(weights->GetOutputPort());
      lod->Update();
      vtkPolyData* block = lod->GetOutput();
      SCOPED_TRACE(std::to_string(n) + "-gon" + (ground ? "" : ", no ground"));
      EXPECT_EQ(lod->GetNumberOfBlockBuildings(), 1);
      EXPECT_EQ(block->GetNumberOfPolys(), 2 * (n - 2) + 2 * n);
      // Bounds by hand: the n-gon's corners at angles 2 pi k / n, z from the
      // ground (2) to the apex (14).
      double expect[6] = { r, -r, r, -r, 2.0, 14.0 };
      for (int k = 0; k < n; ++k)
      {
        const double a = 2.0 * vtkMath::Pi() * k / n;
        expect[0] = std::min(expect[0], r * std::cos(a));
        expect[1] = std::max(expect[1], r * std::cos(a));
        expect[2] = std::min(expect[2], r * std::sin(a));
        expect[3] = std::max(expect[3], r * std::sin(a));
      }
      double b[6];
      block->GetBounds(b);
      for (int k = 0; k < 6; ++k)
        EXPECT_NEAR(b[k], expect[k], 1e-3) << k;
      // Floor and roof each the n-gon's area n r^2 sin(2 pi / n) / 2, the
      // walls its perimeter 2 n r sin(pi / n) times the height 12, every
      // face turned outward.
      const double polygonArea = 0.5 * n * r * r * std::sin(2.0 * vtkMath::Pi() / n);
      const double perimeter = 2.0 * n * r * std::sin(vtkMath::Pi() / n);
      double floorArea = 0, roofArea = 0, wallArea = 0;
      auto* type = block->GetCellData()->GetArray("SurfaceType");
      auto* form = block->GetCellData()->GetArray("LevelOfDetailForm");
      auto* stored = block->GetCellData()->GetArray("Normal");
      ASSERT_TRUE(type && form && stored);
      for (vtkIdType c = 0; c < block->GetNumberOfCells(); ++c)
      {
        double nrm[3], centre[3] = { 0, 0, 0 }, x[3];
        const double a = Area(block, c, nrm);
        vtkIdType np = 0;
        const vtkIdType* pts = nullptr;
        block->GetCellPoints(c, np, pts);
        for (int k = 0; k < 3; ++k)
        {
          block->GetPoint(pts[k], x);
          for (int j = 0; j < 3; ++j)
            centre[j] += x[j] / 3.0;
        }
        EXPECT_EQ(form->GetComponent(c, 0), vtkBuildingLevelOfDetail::Block);
        for (int j = 0; j < 3; ++j)
          EXPECT_NEAR(stored->GetComponent(c, j), nrm[j], 1e-6)
            << "the Normal array is the winding's";
        switch (static_cast<int>(type->GetComponent(c, 0)))
        {
          case 3:
            floorArea += a;
            EXPECT_NEAR(nrm[2], -1.0, 1e-9);
            EXPECT_NEAR(centre[2], 2.0, 1e-5);
            break;
          case 2:
            roofArea += a;
            EXPECT_NEAR(nrm[2], 1.0, 1e-9);
            EXPECT_NEAR(centre[2], 14.0, 1e-5);
            break;
          case 1:
            wallArea += a;
            EXPECT_NEAR(nrm[2], 0.0, 1e-9);
            EXPECT_GT(nrm[0] * centre[0] + nrm[1] * centre[1], 0.0) << "outward";
            break;
          default:
            ADD_FAILURE() << "surface type " << type->GetComponent(c, 0);
        }
      }
      EXPECT_NEAR(floorArea, polygonArea, 1e-3);
      EXPECT_NEAR(roofArea, polygonArea, 1e-3);
      EXPECT_NEAR(wallArea, perimeter * 12.0, 1e-3);

      // Near the focus the house is drawn as it is.
      weights->RemoveAllFocusPoints();
      weights->AddFocusPoint(0.0, 0.0, 0.0);
      lod->Update();
      EXPECT_EQ(lod->GetNumberOfBlockBuildings(), 0);
      EXPECT_EQ(block->GetNumberOfPolys(), house->GetNumberOfPolys());
    }
}

TEST(BuildingLevelOfDetail, AFocusChangeSwitchesTheFormsWithoutASecondRead)
{
  Read all(vtkCityModelReader::AllLODs);
  ASSERT_EQ(all.Executions, 1);
  vtkNew<vtkPolyData> detailed, coarse;
  vtkBuildingLevelOfDetail::SplitLevels(all.Output(), -1, 1, detailed, coarse);
  vtkNew<vtkTrivialProducer> detailSource, coarseSource;
  detailSource->SetOutput(detailed);
  coarseSource->SetOutput(coarse);
  vtkNew<vtkCityView> view;
  view->SetInputConnection(detailSource->GetOutputPort());
  view->SetCoarseInputConnection(coarseSource->GetOutputPort());
  // Line cells are written for line primitives only (in the surfaces the
  // creases are edge marks); they are what is compared with the oracle.
  view->SetCreaseLineMode(vtkMultiStylePass::LinePrimitives);
  view->GetWeights()->SetZones(Zones[0], Zones[1], Zones[2]);
  view->GetWeights()->AddFocusBuilding(FocusId);
  // Off (the default), the view draws the detailed city whatever the focus.
  EXPECT_FALSE(view->GetImportanceLOD());
  view->GetStyleGeometry()->Update();
  EXPECT_EQ(
    view->GetStyleGeometry()->GetOutput()->GetNumberOfPolys(), detailed->GetNumberOfPolys());
  view->SetImportanceLOD(true);

  Read lod1(1), lod2(2);
  const auto far1 = FarByBruteForce(lod2.Output(), FocusId);
  const auto far2 = FarByBruteForce(lod2.Output(), SecondFocusId);
  // Crease lines per building of a form read on its own: the oracle of the drawn lines.
  auto linesById = [](vtkPolyData* triangles) {
    vtkNew<vtkCreaseLines> lines;
    lines->SetInputData(triangles);
    lines->Update();
    vtkPolyData* out = lines->GetOutput();
    auto* ids =
      vtkStringArray::SafeDownCast(triangles->GetFieldData()->GetAbstractArray("BuildingIds"));
    auto* b = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("BuildingIndex"));
    std::map<std::string, int> count;
    for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
      ++count[ids->GetValue(b->GetValue(c))];
    return count;
  };
  const auto lines1 = linesById(lod1.Output()), lines2 = linesById(lod2.Output());

  auto check = [&](const std::map<std::string, bool>& far) {
    view->GetStyleGeometry()->Update();
    view->GetCreaseLines()->Update();
    vtkPolyData* drawn = view->GetLevelOfDetail()->GetOutput();
    const auto drawnById = TrianglesById(drawn, all.Reader->GetLocalOrigin());
    const auto lod1ById = TrianglesById(lod1.Output(), lod1.Reader->GetLocalOrigin());
    const auto lod2ById = TrianglesById(lod2.Output(), lod2.Reader->GetLocalOrigin());
    auto* ids =
      vtkStringArray::SafeDownCast(drawn->GetFieldData()->GetAbstractArray("BuildingIds"));
    vtkPolyData* lines = view->GetCreaseLines()->GetOutput();
    auto* lineBuilding = vtkIntArray::SafeDownCast(lines->GetCellData()->GetArray("BuildingIndex"));
    std::map<std::string, int> drawnLines;
    for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
      ++drawnLines[ids->GetValue(lineBuilding->GetValue(c))];
    int coarseCount = 0;
    for (const auto& entry : far)
    {
      coarseCount += entry.second;
      EXPECT_TRUE(drawnById.at(entry.first) ==
        (entry.second ? lod1ById.at(entry.first) : lod2ById.at(entry.first)))
        << entry.first;
      EXPECT_EQ(
        drawnLines[entry.first], entry.second ? lines1.at(entry.first) : lines2.at(entry.first))
        << entry.first << ": the crease lines of the form drawn";
    }
    EXPECT_EQ(view->GetLevelOfDetail()->GetNumberOfCoarseBuildings(), coarseCount);
    return coarseCount;
  };
  const int first = check(far1);
  view->GetWeights()->RemoveAllFocusBuildings();
  view->GetWeights()->AddFocusBuilding(SecondFocusId);
  const int second = check(far2);
  EXPECT_GT(first, 0);
  EXPECT_GT(second, 0);
  EXPECT_NE(far1, far2) << "the two foci must make different buildings far";
  EXPECT_EQ(all.Executions, 1) << "the file was read again";
  // And back off: the detailed city again.
  view->SetImportanceLOD(false);
  view->GetStyleGeometry()->Update();
  EXPECT_EQ(
    view->GetStyleGeometry()->GetOutput()->GetNumberOfPolys(), detailed->GetNumberOfPolys());
}
