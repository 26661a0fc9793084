// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkFacadeExtractor on every shipped CityGML file and on synthetic
// buildings: footprint orientation and area, façade planarity, outward
// normals, counter-clockwise order with consecutive façades adjacent, n >= m,
// derived footprints and courtyards.
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCommand.h"
#include "vtkFacadeExtractor.h"
#include "vtkIdTypeArray.h"
#include "vtkSmartPointer.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"

#include "UrbanLensTestNames.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace
{
using Ring = std::vector<std::array<double, 2>>;

std::string DataFile(const std::string& name)
{
  return std::string(URBANLENS_DATA_DIR) + "/" + name;
}

double SignedArea(const Ring& r)
{
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
  {
    const auto& p = r[i];
    const auto& q = r[(i + 1) % r.size()];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

bool Inside(const Ring& r, double x, double y)
{
  bool in = false;
  for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
  {
    if ((r[i][1] > y) != (r[j][1] > y) &&
      x < (r[j][0] - r[i][0]) * (y - r[i][1]) / (r[j][1] - r[i][1]) + r[i][0])
      in = !in;
  }
  return in;
}

// A polygon cell's points, projected to the ground (x, y).
Ring GroundRing(vtkPolyData* pd, vtkIdType cell)
{
  vtkIdType n;
  const vtkIdType* ids;
  pd->GetCellPoints(cell, n, ids);
  Ring r;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    pd->GetPoint(ids[i], p);
    r.push_back({ p[0], p[1] });
  }
  return r;
}

// Footprint rings of one building, by ring index, with their kind.
std::map<int, std::pair<int, Ring>> FootprintRings(vtkPolyData* fp, int building)
{
  std::map<int, std::pair<int, Ring>> rings;
  auto* b = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("BuildingIndex"));
  auto* ri = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingIndex"));
  auto* kind = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingKind"));
  for (vtkIdType c = 0; c < fp->GetNumberOfCells(); ++c)
  {
    if (b->GetValue(c) != building)
      continue;
    rings[ri->GetValue(c)] = { kind->GetValue(c), GroundRing(fp, c) };
  }
  return rings;
}

double Perimeter(const Ring& r)
{
  double l = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    l += std::hypot(r[(i + 1) % r.size()][0] - r[i][0], r[(i + 1) % r.size()][1] - r[i][1]);
  return l;
}

struct Extracted
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  explicit Extracted(const std::string& file)
  {
    this->Reader->SetFileName(file.c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Extractor->Update();
  }
  vtkTable* Facades() { return this->Extractor->GetFacadeTable(); }
  vtkTable* Buildings() { return this->Extractor->GetBuildingTable(); }
  double Get(const char* col, vtkIdType row, int comp = 0)
  {
    return vtkDataArray::SafeDownCast(this->Facades()->GetColumnByName(col))
      ->GetComponent(row, comp);
  }
};

struct FileCase
{
  const char* File;
  bool StrictAdjacency; // every pair of consecutive façades shares a corner
};

class ShippedFile : public ::testing::TestWithParam<FileCase>
{};

TEST_P(ShippedFile, FootprintsAndOrderedPlanarFacades)
{
  Extracted e(DataFile(GetParam().File));
  vtkTable* ft = e.Facades();
  vtkTable* bt = e.Buildings();
  vtkPolyData* fp = e.Extractor->GetFootprints();
  ASSERT_GT(bt->GetNumberOfRows(), 0);
  const double tol = e.Extractor->GetPlanarityTolerance();

  std::map<int, std::vector<vtkIdType>> rowsOf;
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
    rowsOf[static_cast<int>(e.Get("BuildingIndex", r))].push_back(r);

  int pairs = 0, adjacentPairs = 0;
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
  {
    const int walls = bt->GetValueByName(b, "Walls").ToInt();
    const int facades = bt->GetValueByName(b, "Facades").ToInt();
    EXPECT_GE(facades, walls) << "building " << b;
    auto rings = FootprintRings(fp, static_cast<int>(b));
    ASSERT_FALSE(rings.empty()) << "building " << b << " has no footprint";
    const Ring& outer = rings[0].second;
    EXPECT_EQ(rings[0].first, 0);
    EXPECT_GT(SignedArea(outer), 0.0) << "outer ring must be counter-clockwise";
    for (const auto& r : rings)
      if (r.second.first == 1)
        EXPECT_LT(SignedArea(r.second.second), 0.0) << "courtyard rings run clockwise";

    // Façade order along ring 0, and consecutive façades adjacent.
    const double L = Perimeter(outer);
    std::vector<vtkIdType> onOuter;
    const std::vector<vtkIdType>& rows = rowsOf[static_cast<int>(b)];
    for (std::size_t i = 0; i < rows.size(); ++i)
    {
      const vtkIdType r = rows[i];
      EXPECT_EQ(e.Get("FacadeIndex", r), static_cast<double>(i));
      EXPECT_LE(e.Get("Planarity", r), tol);
      double n2 = 0;
      for (int k = 0; k < 3; ++k)
        n2 += e.Get("Normal", r, k) * e.Get("Normal", r, k);
      EXPECT_NEAR(n2, 1.0, 1e-9);
      if (e.Get("Ring", r) == 0 && e.Get("OnFootprint", r) == 1)
        onOuter.push_back(r);
    }
    double covered = 0;
    for (std::size_t i = 0; i < onOuter.size(); ++i)
    {
      const vtkIdType r = onOuter[i], next = onOuter[(i + 1) % onOuter.size()];
      covered += e.Get("Width", r);
      double gap = std::fmod(e.Get("ArcStart", next) - e.Get("ArcEnd", r) + 2 * L, L);
      gap = std::min(gap, L - gap);
      ++pairs;
      adjacentPairs += gap < 0.05;
      if (GetParam().StrictAdjacency)
        EXPECT_LT(gap, 0.05) << "façades " << r << " and " << next << " of building " << b;
      // Outward normal: just outside the footprint in front of the façade centre.
      const double w = e.Get("Width", r);
      if (w > 1.0 && GetParam().StrictAdjacency)
      {
        const double cx = e.Get("Centre", r, 0), cy = e.Get("Centre", r, 1);
        const double nx = e.Get("Normal", r, 0), ny = e.Get("Normal", r, 1);
        EXPECT_FALSE(Inside(outer, cx + 0.2 * nx, cy + 0.2 * ny)) << "façade " << r;
        EXPECT_TRUE(Inside(outer, cx - 0.2 * nx, cy - 0.2 * ny)) << "façade " << r;
      }
    }
    if (GetParam().StrictAdjacency)
      EXPECT_NEAR(covered, L, 0.01 * L) << "façades of building " << b << " cover the footprint";
  }
  if (!GetParam().StrictAdjacency)
  {
    // Districts have walls off the footprint and overlapping parts; most
    // consecutive pairs still meet.
    EXPECT_GT(adjacentPairs, 0.8 * pairs) << adjacentPairs << " of " << pairs;
  }
  std::cout << GetParam().File << ": " << ft->GetNumberOfRows() << " facades, " << adjacentPairs
            << "/" << pairs << " consecutive pairs on the outer ring adjacent\n";

  // Every façade cell lies in its façade's plane.
  vtkPolyData* geom = e.Extractor->GetOutput(0);
  auto* fid = vtkIntArray::SafeDownCast(geom->GetCellData()->GetArray("FacadeId"));
  for (vtkIdType c = 0; c < geom->GetNumberOfCells(); ++c)
  {
    const vtkIdType r = fid->GetValue(c);
    vtkIdType n;
    const vtkIdType* ids;
    geom->GetCellPoints(c, n, ids);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3], d = 0;
      geom->GetPoint(ids[i], p);
      for (int k = 0; k < 3; ++k)
        d += (p[k] - e.Get("Centre", r, k)) * e.Get("Normal", r, k);
      ASSERT_LE(std::fabs(d), tol + 1e-4) << "cell " << c << " of façade " << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllShippedFiles, ShippedFile,
  ::testing::Values(FileCase{ "Building_LOD2-EPSG25832.gml", true },
    FileCase{ "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", true },
    FileCase{ "CityGML_v2.gml", true },
    FileCase{ "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", false },
    FileCase{ "berlin_open_data_sample_data.citygml", false },
    FileCase{ "LoD2_32_330_5731_1_NW.gml", true }, FileCase{ "lod2_buildings_v3.gml", true }),
  [](const ::testing::TestParamInfo<FileCase>& info) { return TestNameOfFile(info.param.File); });

TEST(FacadeExtractor, GroundFootprintAreaMatchesShoelace)
{
  // Single ground polygon, no holes: the union must be the polygon itself.
  for (const char* file :
    { "Building_LOD2-EPSG25832.gml", "CityGML_v2.gml", "LoD2_32_330_5731_1_NW.gml" })
  {
    Extracted e(DataFile(file));
    vtkPolyData* in = e.Reader->GetOutput();
    auto* type = vtkUnsignedCharArray::SafeDownCast(in->GetCellData()->GetArray("SurfaceType"));
    double area = 0;
    for (vtkIdType c = 0; c < in->GetNumberOfCells(); ++c)
    {
      if (type->GetValue(c) != vtkCityGMLBuildingReader::GroundSurface)
        continue;
      area += std::fabs(SignedArea(GroundRing(in, c)));
    }
    EXPECT_NEAR(e.Buildings()->GetValueByName(0, "FootprintArea").ToDouble(), area, 1e-3 * area)
      << file;
  }
}

TEST(FacadeExtractor, WallsTurningCornersAreSplitAndFootprintDerived)
{
  Extracted e(std::string(URBANLENS_TEST_DATA_DIR) + "/bent_walls.gml");
  vtkTable* bt = e.Buildings();
  EXPECT_EQ(bt->GetValueByName(0, "Walls").ToInt(), 2);
  EXPECT_EQ(bt->GetValueByName(0, "Facades").ToInt(), 4);
  EXPECT_EQ(bt->GetValueByName(0, "FootprintDerived").ToInt(), 1);
  EXPECT_NEAR(bt->GetValueByName(0, "FootprintArea").ToDouble(), 200.0, 0.01);
  // Counter-clockwise from the south-west corner: south, east, north, west.
  const double widths[4] = { 10, 20, 10, 20 };
  const double normals[4][2] = { { 0, -1 }, { 1, 0 }, { 0, 1 }, { -1, 0 } };
  const char* walls[4] = { "W_SE", "W_SE", "W_NW", "W_NW" };
  for (int i = 0; i < 4; ++i)
  {
    EXPECT_NEAR(e.Get("Width", i), widths[i], 1e-3) << i;
    EXPECT_NEAR(e.Get("Height", i), 5.0, 1e-3) << i;
    EXPECT_NEAR(e.Get("Normal", i, 0), normals[i][0], 1e-6) << i;
    EXPECT_NEAR(e.Get("Normal", i, 1), normals[i][1], 1e-6) << i;
    EXPECT_EQ(e.Facades()->GetValueByName(i, "WallIds").ToString(), walls[i]);
  }
}

// Derived footprints on real files: drop the GroundSurfaces and compare.
TEST(FacadeExtractor, DerivedFootprintMatchesGround)
{
  for (const char* file :
    { "Building_LOD2-EPSG25832.gml", "CityGML_v2.gml", "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml" })
  {
    Extracted withGround(DataFile(file));
    vtkPolyData* in = withGround.Reader->GetOutput();
    vtkNew<vtkPolyData> noGround;
    noGround->DeepCopy(in);
    auto* type =
      vtkUnsignedCharArray::SafeDownCast(noGround->GetCellData()->GetArray("SurfaceType"));
    noGround->BuildLinks();
    for (vtkIdType c = 0; c < noGround->GetNumberOfCells(); ++c)
      if (type->GetValue(c) == vtkCityGMLBuildingReader::GroundSurface)
        noGround->DeleteCell(c);
    noGround->RemoveDeletedCells();
    vtkNew<vtkFacadeExtractor> derived;
    derived->SetInputData(noGround);
    derived->Update();
    vtkTable* a = withGround.Buildings();
    vtkTable* b = derived->GetBuildingTable();
    EXPECT_EQ(b->GetValueByName(0, "FootprintDerived").ToInt(), 1) << file;
    const double area = a->GetValueByName(0, "FootprintArea").ToDouble();
    EXPECT_NEAR(b->GetValueByName(0, "FootprintArea").ToDouble(), area, 0.01 * area) << file;
    // Same façades in the same cyclic order.
    vtkTable* fa = withGround.Facades();
    vtkTable* fb = derived->GetFacadeTable();
    ASSERT_EQ(fa->GetNumberOfRows(), fb->GetNumberOfRows()) << file;
    const vtkIdType n = fa->GetNumberOfRows();
    vtkIdType shift = 0;
    while (shift < n && fb->GetValueByName(shift, "WallIds") != fa->GetValueByName(0, "WallIds"))
      ++shift;
    ASSERT_LT(shift, n) << file;
    for (vtkIdType i = 0; i < n; ++i)
      EXPECT_EQ(fa->GetValueByName(i, "WallIds").ToString(),
        fb->GetValueByName((i + shift) % n, "WallIds").ToString())
        << file;
  }
}

TEST(FacadeExtractor, CourtyardsAreExtraRingsFacingInward)
{
  Extracted e(DataFile("berlin_open_data_sample_data.citygml"));
  vtkPolyData* fp = e.Extractor->GetFootprints();
  auto* kind = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingKind"));
  auto* bi = vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("BuildingIndex"));
  int courtyards = 0, checked = 0;
  for (vtkIdType c = 0; c < fp->GetNumberOfCells(); ++c)
  {
    if (kind->GetValue(c) != 1)
      continue;
    ++courtyards;
    const int b = bi->GetValue(c);
    auto rings = FootprintRings(fp, b);
    const int ringIndex =
      vtkIntArray::SafeDownCast(fp->GetCellData()->GetArray("RingIndex"))->GetValue(c);
    const Ring& hole = rings[ringIndex].second;
    for (vtkIdType r = 0; r < e.Facades()->GetNumberOfRows(); ++r)
    {
      if (e.Get("BuildingIndex", r) != b || e.Get("Ring", r) != ringIndex ||
        e.Get("OnFootprint", r) != 1 || e.Get("Width", r) < 1.0)
        continue;
      const double cx = e.Get("Centre", r, 0), cy = e.Get("Centre", r, 1);
      EXPECT_TRUE(Inside(hole, cx + 0.2 * e.Get("Normal", r, 0), cy + 0.2 * e.Get("Normal", r, 1)))
        << "courtyard façade " << r << " must face into the courtyard (width " << e.Get("Width", r)
        << ", opposite side inside: "
        << Inside(hole, cx - 0.2 * e.Get("Normal", r, 0), cy - 0.2 * e.Get("Normal", r, 1)) << ")";
      ++checked;
    }
  }
  EXPECT_GT(courtyards, 0);
  EXPECT_GT(checked, 0);
}

TEST(FacadeExtractor, InputWithoutSemanticsIsAnError)
{
  vtkNew<vtkPolyData> plain;
  vtkNew<vtkPoints> pts;
  plain->SetPoints(pts);
  vtkNew<vtkFacadeExtractor> e;
  e->SetInputData(plain);
  std::string message;
  vtkNew<vtkCallbackCommand> cb;
  cb->SetClientData(&message);
  cb->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
    *static_cast<std::string*>(cd) = static_cast<const char*>(call);
  });
  e->AddObserver(vtkCommand::ErrorEvent, cb);
  e->Update();
  EXPECT_NE(message.find("input lacks the CityGML semantics"), std::string::npos) << message;
}
}

// Crafted polygons (millions of points, hundreds of rings) are left out with
// a warning instead of costing minutes; tens of thousands of points no longer
// go to ear clipping.
TEST(CityGMLTriangulator, PolygonsBeyondTheLimitsAreLeftOut)
{
  auto make = [](int points, int holes) {
    vtkNew<vtkPolyData> pd;
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> polys;
    vtkNew<vtkIntArray> ring;
    ring->SetName("RingIndex");
    vtkNew<vtkIdTypeArray> polygon;
    polygon->SetName("PolygonIndex");
    std::vector<vtkIdType> ids;
    for (int i = 0; i < points; ++i)
    {
      const double a = 2.0 * M_PI * i / points;
      ids.push_back(pts->InsertNextPoint(100.0 * std::cos(a), 100.0 * std::sin(a), 0.0));
    }
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    ring->InsertNextValue(0);
    polygon->InsertNextValue(0);
    for (int h = 0; h < holes; ++h)
    {
      const double x = -60.0 + 120.0 * (h % 20) / 20.0, y = -60.0 + 120.0 * (h / 20) / 20.0;
      const vtkIdType sq[4] = { pts->InsertNextPoint(x, y, 0), pts->InsertNextPoint(x + 1, y, 0),
        pts->InsertNextPoint(x + 1, y + 1, 0), pts->InsertNextPoint(x, y + 1, 0) };
      polys->InsertNextCell(4, sq);
      ring->InsertNextValue(h + 1);
      polygon->InsertNextValue(0);
    }
    pd->SetPoints(pts);
    pd->SetPolys(polys);
    pd->GetCellData()->AddArray(ring);
    pd->GetCellData()->AddArray(polygon);
    return vtkSmartPointer<vtkPolyData>(pd.Get());
  };
  vtkNew<vtkCityGMLTriangulator> t;
  int warnings = 0;
  vtkNew<vtkCallbackCommand> count;
  count->SetClientData(&warnings);
  count->SetCallback([](vtkObject*, unsigned long, void* n, void*) { ++*static_cast<int*>(n); });
  t->AddObserver(vtkCommand::WarningEvent, count);
  // 12 000 points: over a limit of 10 000.
  auto big = make(12000, 0);
  t->SetInputData(big);
  t->SetMaximumPolygonPoints(10000);
  t->Update();
  EXPECT_EQ(t->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(warnings, 1);
  // Within the default limit (2 000 000) it is triangulated without ear
  // clipping, drawn with fewer points (the warning says so).
  t->SetMaximumPolygonPoints(2000000);
  t->Update();
  EXPECT_GT(t->GetOutput()->GetNumberOfCells(), 100);
  EXPECT_LT(t->GetOutput()->GetNumberOfCells(), 12000);
  EXPECT_EQ(warnings, 2);
  t->SetSimplifyTolerance(0);
  t->Update();
  EXPECT_EQ(t->GetOutput()->GetNumberOfCells(), 12000 - 2);
  EXPECT_EQ(warnings, 2);
  warnings = 1;
  // 300 square holes: over the ring limit.
  auto holey = make(64, 300);
  t->SetInputData(holey);
  t->Update();
  EXPECT_EQ(t->GetOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(warnings, 2);
  // Within a raised limit the holey polygon is triangulated, without warning.
  t->SetMaximumRings(400);
  t->Update();
  EXPECT_GT(t->GetOutput()->GetNumberOfCells(), 300);
  EXPECT_EQ(warnings, 2);
}
