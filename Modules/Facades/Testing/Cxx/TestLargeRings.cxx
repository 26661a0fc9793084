// SPDX-License-Identifier: BSD-3-Clause
// A real building (Data/CityGML_v2.gml) with one wall ring grown to 200 000
// points (issue 26; UrbanLensDenseRing.h): on its own edges, the façades,
// footprint and triangulated area must be the original building's; bent out
// of its plane, the wall's pieces must cover the ring exactly once.
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include "UrbanLensDenseRing.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{
using V3 = std::array<double, 3>;

std::string Slurp(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A file of its own per test process (ctest runs cases in parallel).
std::string WriteTemp(const std::string& name, const std::string& text)
{
  const std::string path =
    std::string(URBANLENS_TEMP_DIR) + "/ring" + std::to_string(::getpid()) + "_" + name + ".gml";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// Newell normal of a cell, twice its area long: the test's own arithmetic.
V3 Newell(vtkPolyData* pd, vtkIdType cell)
{
  vtkIdType n;
  const vtkIdType* ids;
  pd->GetCellPoints(cell, n, ids);
  V3 s = { 0, 0, 0 };
  for (vtkIdType i = 0; i < n; ++i)
  {
    double a[3], b[3];
    pd->GetPoint(ids[i], a);
    pd->GetPoint(ids[(i + 1) % n], b);
    s[0] += (a[1] - b[1]) * (a[2] + b[2]);
    s[1] += (a[2] - b[2]) * (a[0] + b[0]);
    s[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return s;
}

double Length(const V3& v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

struct Read
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkCityGMLTriangulator> Whole; // every point a corner
  explicit Read(const std::string& file, vtkIdType large = 1000, double simplify = 0.001)
  {
    this->Triangulator->SetSimplifyTolerance(simplify);
    this->Whole->SetSimplifyTolerance(0);
    this->Whole->SetLargePolygonPoints(large);
    this->Whole->SetInputConnection(this->Reader->GetOutputPort());
    this->Reader->SetFileName(file.c_str());
    this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
    this->Extractor->SetLargePolygonPoints(large);
    this->Extractor->Update();
    this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangulator->SetLargePolygonPoints(large);
    this->Triangulator->Update();
  }
  // Per surface: the summed Newell vectors of the triangles (a vector of
  // twice the projected area) and the number of triangles.
  std::map<std::string, std::pair<V3, int>> TrianglesBySurface(bool whole = false)
  {
    if (whole)
      this->Whole->Update();
    vtkPolyData* t = (whole ? this->Whole : this->Triangulator)->GetOutput();
    auto* sid = vtkStringArray::SafeDownCast(t->GetCellData()->GetAbstractArray("SurfaceId"));
    std::map<std::string, std::pair<V3, int>> out;
    for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
    {
      const V3 n = Newell(t, c);
      auto& e = out[sid->GetValue(c)];
      for (int k = 0; k < 3; ++k)
        e.first[k] += n[k];
      ++e.second;
    }
    return out;
  }
  // Per façade row: the area of its pieces.
  std::vector<double> FacadeAreas()
  {
    vtkPolyData* g = this->Extractor->GetOutput(0);
    auto* row = vtkDataArray::SafeDownCast(g->GetCellData()->GetArray("FacadeId"));
    std::vector<double> area(this->Extractor->GetFacadeTable()->GetNumberOfRows(), 0.0);
    for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
      area[static_cast<std::size_t>(row->GetTuple1(c))] += 0.5 * Length(Newell(g, c));
    return area;
  }
  // The reader's polygon of the grown wall (its only cell).
  vtkIdType WallCell(const std::string& wall)
  {
    vtkPolyData* pd = this->Reader->GetOutput();
    auto* sid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("SurfaceId"));
    for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
      if (sid->GetValue(c) == wall)
        return c;
    return -1;
  }
};

const std::string Source = std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";

TEST(LargeRing, WallOnItsOwnEdgesGivesTheOriginalBuilding)
{
  urbanlens_dense::Options options; // 200 000 points, 100 000 distinct, as reported
  const urbanlens_dense::Result dense = urbanlens_dense::Densify(Slurp(Source), options);
  ASSERT_TRUE(dense.Error.empty()) << dense.Error;
  ASSERT_EQ(dense.Distinct, 100000u);
  const std::string file = WriteTemp("edges", dense.Text);
  Read original(Source), grown(file);
  std::remove(file.c_str());

  vtkIdType n;
  const vtkIdType* ids;
  grown.Reader->GetOutput()->GetCellPoints(grown.WallCell(dense.WallId), n, ids);
  ASSERT_EQ(n, 100000) << "the reader keeps every distinct point";

  // Façades: the same rows, frames and areas.
  vtkTable* a = original.Extractor->GetFacadeTable();
  vtkTable* b = grown.Extractor->GetFacadeTable();
  ASSERT_EQ(a->GetNumberOfRows(), 8);
  ASSERT_EQ(b->GetNumberOfRows(), a->GetNumberOfRows());
  for (const char* column : { "Width", "Height", "Bottom", "Top", "ArcStart", "ArcEnd" })
    for (vtkIdType r = 0; r < a->GetNumberOfRows(); ++r)
      EXPECT_NEAR(
        b->GetValueByName(r, column).ToDouble(), a->GetValueByName(r, column).ToDouble(), 1e-4)
        << column << " of façade " << r;
  EXPECT_EQ(grown.Extractor->GetBuildingTable()->GetValueByName(0, "FootprintArea").ToDouble(),
    original.Extractor->GetBuildingTable()->GetValueByName(0, "FootprintArea").ToDouble());
  const std::vector<double> areaA = original.FacadeAreas(), areaB = grown.FacadeAreas();
  for (std::size_t r = 0; r < areaA.size(); ++r)
    EXPECT_NEAR(areaB[r], areaA[r], 1e-4 * areaA[r]) << "façade " << r;

  // Triangles: the grown wall is drawn (not left out), covering the same
  // area with every triangle turned as the wall; the other surfaces alike.
  auto ta = original.TrianglesBySurface(), tb = grown.TrianglesBySurface();
  ASSERT_EQ(tb.size(), ta.size());
  for (const auto& s : ta)
  {
    const V3& na = s.second.first;
    const V3& nb = tb[s.first].first;
    // Drawn simplified (the default): within a millimetre of the ring, so
    // its area within the perimeter (26 m) times that.
    const double tolerance = s.first == dense.WallId ? 2 * 26 * 0.001 : 1e-4 * Length(na);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(nb[k], na[k], tolerance) << s.first;
  }
  // The points on the edges go, at most the corners stay.
  EXPECT_LE(tb[dense.WallId].second, ta[dense.WallId].second);
  EXPECT_GE(tb[dense.WallId].second, 2);
  // Drawn whole: every point a corner.
  auto tw = grown.TrianglesBySurface(true);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(
      tw[dense.WallId].first[k], ta[dense.WallId].first[k], 1e-4 * Length(ta[dense.WallId].first));
  EXPECT_EQ(tw[dense.WallId].second, 100000 - 2) << "a simple polygon of n points: n - 2 triangles";
  vtkPolyData* t = grown.Whole->GetOutput();
  auto* sid = vtkStringArray::SafeDownCast(t->GetCellData()->GetAbstractArray("SurfaceId"));
  const V3& wall = ta[dense.WallId].first;
  int against = 0;
  for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
  {
    if (sid->GetValue(c) != dense.WallId)
      continue;
    const V3 m = Newell(t, c);
    against += m[0] * wall[0] + m[1] * wall[1] + m[2] * wall[2] < 0;
  }
  EXPECT_EQ(against, 0) << "triangles turned against their wall";
}

TEST(LargeRing, BentWallIsCutIntoPiecesCoveringItOnce)
{
  urbanlens_dense::Options options;
  options.Bulge = 0.5; // up to half a metre out of the plane
  const urbanlens_dense::Result dense = urbanlens_dense::Densify(Slurp(Source), options);
  ASSERT_TRUE(dense.Error.empty()) << dense.Error;
  const std::string file = WriteTemp("bent", dense.Text);
  Read grown(file);
  std::remove(file.c_str());
  vtkPolyData* pd = grown.Reader->GetOutput();
  const vtkIdType cell = grown.WallCell(dense.WallId);
  ASSERT_GE(cell, 0);
  // The ring's own Newell vector: twice the area it encloses seen along it,
  // which any set of triangles spanning it exactly once has too.
  const V3 ring = Newell(pd, cell);
  const double len = Length(ring);

  vtkPolyData* g = grown.Extractor->GetOutput(0);
  auto* sid = vtkStringArray::SafeDownCast(g->GetCellData()->GetAbstractArray("SurfaceId"));
  V3 sum = { 0, 0, 0 };
  int pieces = 0;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c)
  {
    if (sid->GetValue(c) != dense.WallId)
      continue;
    const V3 m = Newell(g, c);
    for (int k = 0; k < 3; ++k)
      sum[k] += m[k];
    ++pieces;
  }
  // Of the n - 2 triangles of a ring of n points, those of no area (three
  // neighbours on a nearly straight stretch) are no pieces.
  EXPECT_LE(pieces, 100000 - 2);
  EXPECT_EQ(grown.TrianglesBySurface(true)[dense.WallId].second, 100000 - 2)
    << "a bent ring of n points: n - 2 triangles drawn";
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(sum[k], ring[k], 1e-6 * len) << "axis " << k;
  // Drawn simplified: within a millimetre of the ring, so the area within
  // the perimeter (about 26 m) times a millimetre, with far fewer triangles.
  const auto drawn = grown.TrianglesBySurface()[dense.WallId];
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(drawn.first[k], ring[k], 2 * 2 * 26 * 0.001) << "axis " << k;
  EXPECT_LT(drawn.second, 2000);
  EXPECT_GT(drawn.second, 8);
  const vtkIdType facades = grown.Extractor->GetFacadeTable()->GetNumberOfRows();
  EXPECT_GT(facades, 8) << "the bent wall is more than one plane";
}

// The constrained Delaunay path against ear clipping on a ring both can
// take quickly: the same façades.
TEST(LargeRing, BentWallFacadesMatchEarClipping)
{
  urbanlens_dense::Options options;
  options.Points = 6000;
  options.Bulge = 0.5;
  const urbanlens_dense::Result dense = urbanlens_dense::Densify(Slurp(Source), options);
  ASSERT_TRUE(dense.Error.empty()) << dense.Error;
  const std::string file = WriteTemp("bent_small", dense.Text);
  Read delaunay(file, 1000, 0.0), ears(file, VTK_ID_MAX, 0.0);
  std::remove(file.c_str());
  vtkTable* a = ears.Extractor->GetFacadeTable();
  vtkTable* b = delaunay.Extractor->GetFacadeTable();
  ASSERT_GT(a->GetNumberOfRows(), 8);
  // Triangles differ, so the planes they are grouped into may too: compare
  // what the building's façades add up to.
  double widthA = 0, widthB = 0;
  for (vtkIdType r = 0; r < a->GetNumberOfRows(); ++r)
    widthA += a->GetValueByName(r, "Width").ToDouble();
  for (vtkIdType r = 0; r < b->GetNumberOfRows(); ++r)
    widthB += b->GetValueByName(r, "Width").ToDouble();
  EXPECT_NEAR(widthB, widthA, 0.05 * widthA);
  auto ta = ears.TrianglesBySurface(), tb = delaunay.TrianglesBySurface();
  const V3& na = ta[dense.WallId].first;
  const V3& nb = tb[dense.WallId].first;
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(nb[k], na[k], 1e-6 * Length(na));
  EXPECT_EQ(tb[dense.WallId].second, ta[dense.WallId].second);
}
}
