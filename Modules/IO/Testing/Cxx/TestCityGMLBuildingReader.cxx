// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkCityGMLBuildingReader on every shipped CityGML file, a synthetic
// lat/lon file and the bad-input corpus. Expected counts are the ones counted
// from the files in Data/SOURCES.md; libcitygml serves as an independent
// parser for the 1.0 and 2.0 files.
#include "vtkCityGMLBuildingReader.h"
#include "vtkUrbanLensCRS.h"
#include "vtkUrbanLensLocalFrame.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVariant.h"

#include <citygml/citygml.h>
#include <citygml/citymodel.h>
#include <citygml/cityobject.h>
#include <citygml/geometry.h>
#include <citygml/polygon.h>

#include "UrbanLensTestNames.h"

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <proj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string>

namespace
{
std::string DataFile(const std::string& name)
{
  return std::string(URBANLENS_DATA_DIR) + "/" + name;
}
std::string BadFile(const std::string& name)
{
  return std::string(URBANLENS_TEST_DATA_DIR) + "/bad/" + name;
}

// Collects the reader's error events so that tests can assert on them.
struct ErrorCatcher
{
  vtkNew<vtkCallbackCommand> Command;
  std::vector<std::string> Messages;
  explicit ErrorCatcher(vtkObject* o, unsigned long event = vtkCommand::ErrorEvent)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
      static_cast<ErrorCatcher*>(cd)->Messages.emplace_back(static_cast<const char*>(call));
    });
    o->AddObserver(event, this->Command);
  }
  bool Has(const std::string& part) const
  {
    for (const auto& m : this->Messages)
      if (m.find(part) != std::string::npos)
        return true;
    return false;
  }
};

struct Counts
{
  int Buildings, Walls, Roofs, Grounds, Closures;
};

Counts CountSurfaces(vtkPolyData* pd)
{
  auto* type = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceType"));
  auto* sid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("SurfaceId"));
  std::set<std::string> ids[vtkCityGMLBuildingReader::NumberOfSurfaceTypes];
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    ids[type->GetValue(c)].insert(sid->GetValue(c));
  }
  auto* b = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("BuildingIds"));
  return { static_cast<int>(b->GetNumberOfValues()),
    static_cast<int>(ids[vtkCityGMLBuildingReader::WallSurface].size()),
    static_cast<int>(ids[vtkCityGMLBuildingReader::RoofSurface].size()),
    static_cast<int>(ids[vtkCityGMLBuildingReader::GroundSurface].size()),
    static_cast<int>(ids[vtkCityGMLBuildingReader::ClosureSurface].size()) };
}

std::string FieldString(vtkPolyData* pd, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

// Latitude, longitude (WGS 84) of easting/northing xy in EPSG:code, by PROJ.
bool ProjLatLon(int code, const double* xy, double latLon[2], const char* target = "EPSG:4326")
{
  PJ_CONTEXT* ctx = proj_context_create();
  PJ* op = proj_create_crs_to_crs(ctx, ("EPSG:" + std::to_string(code)).c_str(), target, nullptr);
  PJ* norm = op ? proj_normalize_for_visualization(ctx, op) : nullptr;
  bool ok = false;
  if (norm)
  {
    PJ_COORD out = proj_trans(norm, PJ_FWD, proj_coord(xy[0], xy[1], 0, 0));
    latLon[0] = out.xy.y;
    latLon[1] = out.xy.x;
    ok = std::isfinite(latLon[0]) && std::isfinite(latLon[1]);
    proj_destroy(norm);
  }
  if (op)
    proj_destroy(op);
  proj_context_destroy(ctx);
  return ok;
}

struct FileCase
{
  const char* File;
  const char* Version;
  Counts Expected;
  int EPSG;
  const char* Kind;
  int Lod = 2;          // every building's
  bool Derived = false; // surface types classified from normals
  int Windows = 0, Doors = 0;
  bool LatLon = true; // the CRS gives latitude/longitude
};

// From SOURCES.md (B / W / R / G / C) and the srsName of each file.
const FileCase Cases[] = {
  { "Building_LOD2-EPSG25832.gml", "2.0", { 1, 4, 2, 1, 0 }, 25832, "utm" },
  { "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "3.0", { 1, 4, 2, 1, 0 }, 25832, "utm" },
  { "CityGML_v2.gml", "2.0", { 1, 8, 2, 1, 0 }, 31468, "gauss-krueger" },
  { "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "2.0", { 1, 14, 4, 1, 0 }, 25833,
    "utm" },
  { "berlin_open_data_sample_data.citygml", "1.0", { 61, 793, 249, 83, 0 }, 25833, "utm" },
  { "LoD2_32_330_5731_1_NW.gml", "1.0", { 1, 80, 1, 1, 0 }, 25832, "utm" },
  { "lod2_buildings_v3.gml", "3.0", { 100, 400, 200, 100, 0 }, 3068, "soldner" },
  { "3880_5819.gml", "1.0", { 3, 12, 8, 3, 0 }, 25833, "utm" },
  // Outer shells: the openings outside the interior room (2 windows, 1 door
  // in both files; the LoD4 room has 3 more).
  { "Building_LOD3-EPSG25832.gml", "2.0", { 1, 4, 2, 1, 0 }, 25832, "utm", 3, false, 2, 1 },
  { "Building_LOD4-EPSG25832.gml", "2.0", { 1, 4, 2, 1, 0 }, 25832, "utm", 4, false, 2, 1 },
  // LoD1 blocks, 1547 polygons in lod1Solid: flat-roofed blocks, so one roof
  // and one ground each, the rest walls.
  { "Potsdam_LoD1.gml", "1.0", { 97, 1547 - 2 * 97, 97, 97, 0 }, 25833, "utm", 1, true },
  // A bare LoD2 gml:Solid of 9 polygons: a gabled house, 6 walls (two gable
  // pentagons), 2 roof planes, 1 ground; no srsName.
  { "b1_lod2_s.gml", "2.0", { 1, 6, 2, 1, 0 }, 0, "unknown", 2, true, 0, 0, false },
  // CH1903 by name: Swiss LV03; 4 buildings with 6 BuildingParts.
  { "zurich-lod2-citygml1.xml", "1.0", { 4, 45, 12, 4, 0 }, 21781, "projected" },
};

class ShippedFile : public ::testing::TestWithParam<FileCase>
{};

TEST_P(ShippedFile, CountsVersionAndCRS)
{
  const FileCase& c = GetParam();
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile(c.File).c_str());
  ErrorCatcher errors(reader);
  reader->Update();
  EXPECT_TRUE(errors.Messages.empty()) << errors.Messages.front();
  vtkPolyData* out = reader->GetOutput();
  Counts n = CountSurfaces(out);
  EXPECT_EQ(n.Buildings, c.Expected.Buildings);
  EXPECT_EQ(n.Walls, c.Expected.Walls);
  EXPECT_EQ(n.Roofs, c.Expected.Roofs);
  EXPECT_EQ(n.Grounds, c.Expected.Grounds);
  EXPECT_EQ(n.Closures, c.Expected.Closures);
  EXPECT_EQ(reader->GetCityGMLVersion(), c.Version);
  EXPECT_EQ(reader->GetCRS()->GetEPSG(), c.EPSG);
  EXPECT_EQ(FieldString(out, "CRSKind"), c.Kind);
  auto* lods = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("BuildingLOD"));
  ASSERT_NE(lods, nullptr);
  for (vtkIdType b = 0; b < lods->GetNumberOfValues(); ++b)
    EXPECT_EQ(lods->GetValue(b), c.Lod);
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  auto* derived =
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceDerived"));
  auto* sid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("SurfaceId"));
  ASSERT_NE(derived, nullptr);
  std::set<std::string> windows, doors;
  for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
  {
    EXPECT_EQ(derived->GetValue(i) != 0, c.Derived) << i;
    if (type->GetValue(i) == vtkCityGMLBuildingReader::WindowSurface)
      windows.insert(sid->GetValue(i));
    if (type->GetValue(i) == vtkCityGMLBuildingReader::DoorSurface)
      doors.insert(sid->GetValue(i));
  }
  EXPECT_EQ(static_cast<int>(windows.size()), c.Windows);
  EXPECT_EQ(static_cast<int>(doors.size()), c.Doors);
  // Points are float32, small, and every cell carries its semantics.
  EXPECT_EQ(out->GetPoints()->GetDataType(), VTK_FLOAT);
  double b[6];
  out->GetBounds(b);
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_LT(std::fabs(b[k]), 5000.0) << "local coordinates should be near the origin";
  }
  auto* pid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("PolygonId"));
  auto* bid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("BuildingId"));
  ASSERT_NE(pid, nullptr);
  ASSERT_NE(bid, nullptr);
  for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
  {
    ASSERT_FALSE(bid->GetValue(i).empty());
  }
  // Origin lat/lon: where the file names a CRS.
  auto* llh = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("OriginLatLonHeight"));
  ASSERT_NE(llh, nullptr);
  EXPECT_EQ(std::isfinite(llh->GetComponent(0, 0)), c.LatLon);
  if (c.LatLon)
  {
    // PROJ as the oracle, from the code the file names (the table above),
    // not from what the reader understood: the origin's lat/lon to 1e-7 deg.
    double expected[2];
    ASSERT_TRUE(ProjLatLon(c.EPSG, reader->GetLocalOrigin(), expected));
    EXPECT_NEAR(llh->GetComponent(0, 0), expected[0], 1e-7);
    EXPECT_NEAR(llh->GetComponent(0, 1), expected[1], 1e-7);
  }
}

// The messages without VTK's "In FILE, line N / CLASS (ADDRESS): " head.
std::vector<std::string> WithoutSender(const std::vector<std::string>& messages)
{
  std::vector<std::string> bare;
  for (const std::string& m : messages)
  {
    const std::size_t at = m.find("): ");
    bare.push_back(at == std::string::npos ? m : m.substr(at + 3));
  }
  return bare;
}

// Every array of `a` equals `b`'s, value for value (strings too).
void ExpectSameArrays(vtkFieldData* a, vtkFieldData* b, const std::string& what)
{
  ASSERT_EQ(a->GetNumberOfArrays(), b->GetNumberOfArrays()) << what;
  for (int i = 0; i < a->GetNumberOfArrays(); ++i)
  {
    vtkAbstractArray* x = a->GetAbstractArray(i);
    vtkAbstractArray* y = b->GetAbstractArray(x->GetName());
    ASSERT_NE(y, nullptr) << what << ": " << x->GetName();
    ASSERT_EQ(x->GetNumberOfValues(), y->GetNumberOfValues()) << what << ": " << x->GetName();
    ASSERT_EQ(x->GetDataType(), y->GetDataType()) << what << ": " << x->GetName();
    int differ = 0;
    for (vtkIdType v = 0; v < x->GetNumberOfValues(); ++v)
    {
      const vtkVariant p = x->GetVariantValue(v), q = y->GetVariantValue(v);
      const bool bothNaN = p.IsNumeric() && q.IsNumeric() && std::isnan(p.ToDouble()) &&
        std::isnan(q.ToDouble()); // unknown in both
      differ += p != q && !bothNaN;
    }
    EXPECT_EQ(differ, 0) << what << ": " << x->GetName();
  }
}

// The whole output of two reads: points, cells, point, cell and field data.
void ExpectSameOutput(vtkPolyData* a, vtkPolyData* b)
{
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  int differ = 0;
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    differ += x[0] != y[0] || x[1] != y[1] || x[2] != y[2];
  }
  EXPECT_EQ(differ, 0) << "points";
  vtkNew<vtkIdList> ca, cb;
  differ = 0;
  for (vtkIdType c = 0; c < a->GetNumberOfCells(); ++c)
  {
    a->GetCellPoints(c, ca);
    b->GetCellPoints(c, cb);
    bool same = ca->GetNumberOfIds() == cb->GetNumberOfIds();
    for (vtkIdType k = 0; same && k < ca->GetNumberOfIds(); ++k)
      same = ca->GetId(k) == cb->GetId(k);
    differ += !same;
  }
  EXPECT_EQ(differ, 0) << "cells";
  ExpectSameArrays(a->GetPointData(), b->GetPointData(), "point data");
  ExpectSameArrays(a->GetCellData(), b->GetCellData(), "cell data");
  ExpectSameArrays(a->GetFieldData(), b->GetFieldData(), "field data");
}

// A file of several buildings parsed in two halves on two threads (split
// before a member after the middle) gives the one-pass output exactly:
// buildings, surfaces, references, attributes, textures and materials of
// the second half shifted and merged in file order.
TEST_P(ShippedFile, TwoHalvesGiveTheOnePassOutput)
{
  const FileCase& c = GetParam();
  vtkNew<vtkCityGMLBuildingReader> whole, halves;
  whole->SetFileName(DataFile(c.File).c_str());
  whole->SetParallelBytes(0);
  halves->SetFileName(DataFile(c.File).c_str());
  halves->SetParallelBytes(1);
  ErrorCatcher wholeErrors(whole), halvesErrors(halves);
  ErrorCatcher wholeWarnings(whole, vtkCommand::WarningEvent),
    halvesWarnings(halves, vtkCommand::WarningEvent);
  whole->Update();
  halves->Update();
  EXPECT_FALSE(whole->GetParsedInHalves());
  // Where members are many, one starts after the middle (with few, the
  // last may begin before it: then the file is read in one pass).
  if (c.Expected.Buildings >= 50)
    EXPECT_TRUE(halves->GetParsedInHalves()) << c.File;
  ExpectSameOutput(whole->GetOutput(), halves->GetOutput());
  EXPECT_EQ(WithoutSender(halvesErrors.Messages), WithoutSender(wholeErrors.Messages));
  EXPECT_EQ(WithoutSender(halvesWarnings.Messages), WithoutSender(wholeWarnings.Messages));
}

// A bad polygon in the second half is reported at the file's own line (the
// half's parser counts from the root tag it is given first), and a broken
// second half is read again whole for the one-pass message.
TEST(CityGMLBuildingReader, TwoHalvesReportTheFilesLines)
{
  std::ifstream in(DataFile("berlin_open_data_sample_data.citygml"), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string original = text.str();
  auto read = [](const std::string& path, vtkTypeInt64 parallel, std::vector<std::string>& messages,
                bool& halves) {
    vtkNew<vtkCityGMLBuildingReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetParallelBytes(parallel);
    ErrorCatcher errors(reader);
    reader->Update();
    messages = errors.Messages;
    halves = reader->GetParsedInHalves();
    return reader->GetOutput()->GetNumberOfCells();
  };
  auto write = [](const std::string& name, const std::string& body) {
    const std::string path = std::string(URBANLENS_TEMP_DIR) + "/" + name;
    std::ofstream(path, std::ios::binary) << body;
    return path;
  };
  // The last posList of the file gets a fourth value on its last point.
  std::string bad = original;
  const std::size_t last = bad.rfind("</gml:posList>");
  ASSERT_NE(last, std::string::npos);
  ASSERT_GT(last, bad.size() / 2);
  bad.insert(last, " 7");
  const std::string badPath = write("halves_bad_polygon.citygml", bad);
  std::vector<std::string> whole, halves;
  bool split = false;
  const vtkIdType wholeCells = read(badPath, 0, whole, split);
  EXPECT_FALSE(split);
  EXPECT_EQ(read(badPath, 1, halves, split), wholeCells);
  EXPECT_TRUE(split);
  ASSERT_FALSE(whole.empty());
  // Reported where its ring ends.
  const std::size_t ringEnd = bad.find("</gml:LinearRing>", last);
  const std::string line =
    ":" + std::to_string(std::count(bad.begin(), bad.begin() + ringEnd, '\n') + 1) + ":";
  EXPECT_NE(whole.front().find(line), std::string::npos) << whole.front();
  EXPECT_EQ(WithoutSender(halves), WithoutSender(whole));

  // The same with CR line endings (expat counts a lone CR as a line break).
  std::string cr = bad;
  std::replace(cr.begin(), cr.end(), '\n', '\r');
  const std::string crPath = write("halves_bad_polygon_cr.citygml", cr);
  read(crPath, 0, whole, split);
  read(crPath, 1, halves, split);
  EXPECT_TRUE(split);
  ASSERT_FALSE(whole.empty());
  EXPECT_NE(whole.front().find(line), std::string::npos) << whole.front();
  EXPECT_EQ(WithoutSender(halves), WithoutSender(whole));

  // Not well-formed after the middle: the second half fails, the file is read whole.
  std::string broken = original;
  const std::size_t end = broken.rfind("</bldg:Building>");
  ASSERT_GT(end, broken.size() / 2);
  broken.replace(end, 16, "</bldg:Buildin>");
  const std::string brokenPath = write("halves_not_well_formed.citygml", broken);
  read(brokenPath, 0, whole, split);
  EXPECT_EQ(read(brokenPath, 1, halves, split), 0);
  EXPECT_FALSE(split);
  ASSERT_FALSE(whole.empty());
  EXPECT_NE(whole.back().find("XML error"), std::string::npos) << whole.back();
  EXPECT_EQ(WithoutSender(halves), WithoutSender(whole));
}

// A building without a gml:id is named by its place in the file
// (building_N), which the second half cannot know: such a file is read in
// one pass, and its names are the one-pass names.
TEST(CityGMLBuildingReader, TwoHalvesGiveWayToBuildingsWithoutIds)
{
  std::ifstream in(DataFile("berlin_open_data_sample_data.citygml"), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  std::string body = text.str();
  // The last building's gml:id removed (after the middle, in the second half).
  const std::size_t at = body.rfind("<bldg:Building gml:id=\"");
  ASSERT_NE(at, std::string::npos);
  ASSERT_GT(at, body.size() / 2);
  const std::size_t quote = body.find('"', at + 23);
  body.erase(at + 14, quote + 1 - (at + 14));
  const std::string path = std::string(URBANLENS_TEMP_DIR) + "/halves_no_id.citygml";
  std::ofstream(path, std::ios::binary) << body;
  vtkNew<vtkCityGMLBuildingReader> whole, halves;
  whole->SetFileName(path.c_str());
  whole->SetParallelBytes(0);
  halves->SetFileName(path.c_str());
  halves->SetParallelBytes(1);
  whole->Update();
  halves->Update();
  EXPECT_FALSE(halves->GetParsedInHalves());
  auto* ids = vtkStringArray::SafeDownCast(
    whole->GetOutput()->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetValue(ids->GetNumberOfValues() - 1), "building_61");
  ExpectSameOutput(whole->GetOutput(), halves->GetOutput());
}

INSTANTIATE_TEST_SUITE_P(AllShippedFiles, ShippedFile, ::testing::ValuesIn(Cases),
  [](const ::testing::TestParamInfo<FileCase>& info) { return TestNameOfFile(info.param.File); });

// Cross-check against libcitygml (the 1.0/2.0 files): same polygons with the
// same semantics, and origin + float32 point equals the file's double
// coordinates within 1 mm.
void CollectGeometry(const citygml::Geometry& geom, const std::string& type,
  std::map<std::string, std::pair<std::string, TVec3d>>& polys)
{
  for (unsigned p = 0; p < geom.getPolygonsCount(); ++p)
  {
    auto poly = geom.getPolygon(p);
    auto ring = poly->exteriorRing();
    if (ring && !ring->getVertices().empty())
      polys[poly->getId()] = { type, ring->getVertices()[0] };
  }
  for (unsigned g = 0; g < geom.getGeometriesCount(); ++g)
    CollectGeometry(geom.getGeometry(g), type, polys);
}

void CollectLibCityGML(
  const citygml::CityObject& o, std::map<std::string, std::pair<std::string, TVec3d>>& polys)
{
  for (unsigned g = 0; g < o.getGeometriesCount(); ++g)
  {
    if (o.getGeometry(g).getLOD() == 2)
      CollectGeometry(o.getGeometry(g), o.getTypeAsString(), polys);
  }
  for (unsigned i = 0; i < o.getChildCityObjectsCount(); ++i)
    CollectLibCityGML(o.getChildCityObject(i), polys);
}

class LibCityGMLFile : public ::testing::TestWithParam<const char*>
{};

TEST_P(LibCityGMLFile, SamePolygonsAndCoordinatesWithinOneMillimetre)
{
  citygml::ParserParams params;
  params.tesselate = false;
  params.keepVertices = true;
  std::map<std::string, std::pair<std::string, TVec3d>> expected;
  auto model = citygml::load(DataFile(GetParam()), params);
  ASSERT_TRUE(model);
  for (const auto& root : model->getRootCityObjects())
    if (root->getType() == citygml::CityObject::CityObjectsType::COT_Building)
      CollectLibCityGML(*root, expected);
  ASSERT_FALSE(expected.empty());

  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile(GetParam()).c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  const double* origin = reader->GetLocalOrigin();
  auto* pid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("PolygonId"));
  auto* ring = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("RingIndex"));
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  int compared = 0, exteriors = 0;
  std::vector<std::array<double, 3>> ours, theirs;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (ring->GetValue(c) != 0)
      continue;
    ++exteriors;
    if (pid->GetValue(c).empty())
    {
      // libcitygml invents ids for polygons without gml:id (we keep them
      // empty): compare those by their first vertex, as sorted lists.
      double p[3];
      out->GetPoint(out->GetCell(c)->GetPointId(0), p);
      ours.push_back({ { origin[0] + p[0], origin[1] + p[1], origin[2] + p[2] } });
      continue;
    }
    auto it = expected.find(pid->GetValue(c));
    ASSERT_NE(it, expected.end()) << "polygon " << pid->GetValue(c) << " unknown to libcitygml";
    std::string ourType =
      std::string(vtkCityGMLBuildingReader::GetSurfaceTypeName(type->GetValue(c))) + "Surface";
    if (type->GetValue(c) != vtkCityGMLBuildingReader::OtherSurface)
      EXPECT_EQ(ourType, it->second.first) << pid->GetValue(c);
    double p[3];
    out->GetPoint(out->GetCell(c)->GetPointId(0), p);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(origin[k] + p[k], it->second.second[k], 1e-3) << pid->GetValue(c);
    ++compared;
  }
  EXPECT_EQ(exteriors, static_cast<int>(expected.size()));
  if (!ours.empty())
  {
    for (const auto& e : expected)
      theirs.push_back({ { e.second.second[0], e.second.second[1], e.second.second[2] } });
    ASSERT_EQ(ours.size(), theirs.size());
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    for (std::size_t i = 0; i < ours.size(); ++i)
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(ours[i][k], theirs[i][k], 1e-3);
    compared += static_cast<int>(ours.size());
  }
  EXPECT_EQ(compared, exteriors);
}

INSTANTIATE_TEST_SUITE_P(OneAndTwo, LibCityGMLFile,
  ::testing::Values("Building_LOD2-EPSG25832.gml", "CityGML_v2.gml",
    "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml",
    "berlin_open_data_sample_data.citygml", "LoD2_32_330_5731_1_NW.gml"),
  [](const ::testing::TestParamInfo<const char*>& info) { return TestNameOfFile(info.param); });

TEST(CityGMLBuildingReader, GaussKruegerOriginAndLatLon)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("CityGML_v2.gml").c_str());
  reader->Update();
  const double* o = reader->GetLocalOrigin();
  // Coordinates are x~4,490,663 y~5,322,007: the origin is whole metres near them.
  EXPECT_NEAR(o[0], 4490663, 30);
  EXPECT_NEAR(o[1], 5322007, 30);
  EXPECT_EQ(o[0], std::round(o[0]));
  auto* llh = vtkDoubleArray::SafeDownCast(
    reader->GetOutput()->GetFieldData()->GetArray("OriginLatLonHeight"));
  // GK zone 4 (central meridian 12 E): the building lies in Bavaria near 48.0 N, 11.87 E.
  EXPECT_NEAR(llh->GetComponent(0, 0), 48.03, 0.05);
  EXPECT_NEAR(llh->GetComponent(0, 1), 11.87, 0.05);
}

TEST(CityGMLBuildingReader, TextureCoordinatesOnDEB)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  auto* files = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("TextureFiles"));
  ASSERT_NE(files, nullptr);
  EXPECT_EQ(files->GetNumberOfValues(), 18);
  ASSERT_NE(out->GetPointData()->GetTCoords(), nullptr);
  auto* tex = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("TextureIndex"));
  int textured = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    textured += tex->GetValue(c) >= 0;
  EXPECT_EQ(textured, 18);
  // The file's two X3DMaterials (diffuse 0.839 0.306 0.212) target the
  // MultiSurfaces of its 4 roofs.
  auto* material =
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("MaterialColor"));
  ASSERT_NE(material, nullptr);
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  int coloured = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (material->GetValue(4 * c + 3) == 0)
      continue;
    ++coloured;
    EXPECT_EQ(type->GetValue(c), vtkCityGMLBuildingReader::RoofSurface);
    EXPECT_EQ(material->GetValue(4 * c), 214);
    EXPECT_EQ(material->GetValue(4 * c + 1), 78);
    EXPECT_EQ(material->GetValue(4 * c + 2), 54);
  }
  EXPECT_EQ(coloured, 4);
}

TEST(CityGMLBuildingReader, BuildingSelectionAndUnknownId)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  reader->Update();
  auto* ids = vtkStringArray::SafeDownCast(
    reader->GetOutput()->GetFieldData()->GetAbstractArray("BuildingIds"));
  const std::string first = ids->GetValue(0), second = ids->GetValue(1);
  reader->AddBuildingId(second);
  reader->Update();
  Counts n = CountSurfaces(reader->GetOutput());
  EXPECT_EQ(n.Buildings, 1);
  EXPECT_GT(n.Walls, 0);

  reader->RemoveAllBuildingIds();
  reader->AddBuildingId("no-such-building");
  ErrorCatcher errors(reader);
  reader->Update();
  EXPECT_TRUE(errors.Has("no building or building part with gml:id 'no-such-building'"));
  EXPECT_TRUE(errors.Has(first));
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
}

TEST(CityGMLBuildingReader, InteriorRingsAreKept)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("berlin_open_data_sample_data.citygml").c_str());
  reader->Update();
  auto* ring = vtkIntArray::SafeDownCast(reader->GetOutput()->GetCellData()->GetArray("RingIndex"));
  int interior = 0;
  for (vtkIdType c = 0; c < ring->GetNumberOfValues(); ++c)
    interior += ring->GetValue(c) > 0;
  EXPECT_EQ(interior, 5); // the file has 5 gml:interior rings
}

TEST(CityGMLBuildingReader, GeographicCRSToLocalMetres)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((std::string(URBANLENS_TEST_DATA_DIR) + "/latlon_box.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  EXPECT_EQ(reader->GetCRS()->GetEPSG(), 6697);
  EXPECT_TRUE(reader->GetCRS()->IsGeographic());
  EXPECT_EQ(FieldString(out, "LocalFrame"), "enu");
  double b[6];
  out->GetBounds(b);
  // The box was written as 10 m east x 20 m north x 5 m (see the file's comment).
  EXPECT_NEAR(b[1] - b[0], 10.0, 0.01);
  EXPECT_NEAR(b[3] - b[2], 20.0, 0.01);
  EXPECT_NEAR(b[5] - b[4], 5.0, 0.01);
  auto* llh = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("OriginLatLonHeight"));
  EXPECT_NEAR(llh->GetComponent(0, 0), 35.681 + 0.5 * 0.0001802563, 1e-9);
  EXPECT_NEAR(llh->GetComponent(0, 1), 139.767 + 0.5 * 0.0001104662, 1e-9);
}

TEST(CityGMLBuildingReader, SrsNameForms)
{
  vtkNew<vtkUrbanLensCRS> crs;
  struct
  {
    const char* Name;
    int EPSG, Vertical, Kind;
  } forms[] = {
    { "EPSG:25833", 25833, 0, vtkUrbanLensCRS::UTM },
    { "urn:ogc:def:crs,crs:EPSG::25832,crs:EPSG::5783", 25832, 5783, vtkUrbanLensCRS::UTM },
    { "urn:ogc:def:crs,crs:EPSG:6.12:25833,crs:EPSG:6.12:5783", 25833, 5783, vtkUrbanLensCRS::UTM },
    { "urn:adv:crs:ETRS89_UTM32*DE_DHHN92_NH", 25832, 5783, vtkUrbanLensCRS::UTM },
    { "urn:adv:crs:ETRS89_UTM32*DE_DHHN2016_NH*GCG2016", 25832, 7837, vtkUrbanLensCRS::UTM },
    { "urn:adv:crs:DE_DHDN_3GK4*DE_DHHN92_NH", 31468, 5783, vtkUrbanLensCRS::GaussKrueger },
    { "urn:ogc:def:crs:EPSG::28992", 28992, 0, vtkUrbanLensCRS::OtherProjected },
    { "http://www.opengis.net/def/crs/EPSG/0/25833", 25833, 0, vtkUrbanLensCRS::UTM },
    { "http://www.opengis.net/def/crs/EPSG/0/4979", 4979, 0, vtkUrbanLensCRS::Geographic },
    // JGD2011 + JGD2011 (vertical) height: PROJ knows the compound's parts.
    { "EPSG:6697", 6697, 6695, vtkUrbanLensCRS::Geographic },
    { "urn:ogc:def:crs:EPSG::25832+5783", 25832, 5783, vtkUrbanLensCRS::UTM },
    { "http://www.opengis.net/def/crs-compound?1=http://www.opengis.net/def/crs/EPSG/0/"
      "25833&2=http://www.opengis.net/def/crs/EPSG/0/7837",
      25833, 7837, vtkUrbanLensCRS::UTM },
    { "CH1903", 21781, 0, vtkUrbanLensCRS::OtherProjected },
    { "CH1903+ / LV95", 2056, 0, vtkUrbanLensCRS::OtherProjected },
    { "Amersfoort / RD New", 28992, 0, vtkUrbanLensCRS::OtherProjected },
    { "urn:ogc:def:crs:OGC:1.3:CRS84", 4326, 0, vtkUrbanLensCRS::Geographic },
    { "EPSG:3068", 3068, 0, vtkUrbanLensCRS::Soldner },
    { "EPSG:2263", 2263, 0, vtkUrbanLensCRS::OtherProjected },
    { "EPSG:999999", 999999, 0, vtkUrbanLensCRS::Unknown },
    { "local-grid", 0, 0, vtkUrbanLensCRS::Unknown },
  };
  for (const auto& f : forms)
  {
    crs->SetSrsName(f.Name);
    EXPECT_EQ(crs->GetEPSG(), f.EPSG) << f.Name;
    EXPECT_EQ(crs->GetVerticalEPSG(), f.Vertical) << f.Name;
    EXPECT_EQ(crs->GetKind(), f.Kind) << f.Name;
    EXPECT_EQ(crs->CanConvertToGeographic(), f.Kind != vtkUrbanLensCRS::Unknown) << f.Name;
  }
  crs->SetSrsName("urn:ogc:def:crs:OGC:1.3:CRS84");
  EXPECT_TRUE(crs->GetLongitudeFirst());
  crs->SetSrsName("EPSG:4326");
  EXPECT_FALSE(crs->GetLongitudeFirst());
  // UTM 33N: E 500000 lies on the central meridian 15 E.
  crs->SetSrsName("EPSG:25833");
  double xy[3] = { 500000, 5800000, 0 }, llh[3];
  ASSERT_TRUE(crs->ToGeographic(xy, llh));
  EXPECT_NEAR(llh[1], 15.0, 1e-9);
  // 52.3502933 N: numeric integration of the GRS80 meridian arc to 5800000 m / k0 (0.9996).
  EXPECT_NEAR(llh[0], 52.3502933, 1e-6);
}

// ---- bad input: each case asserts the error message, not only "no crash".
struct BadCase
{
  const char* File;
  const char* Message;
};

class BadInput : public ::testing::TestWithParam<BadCase>
{};

TEST_P(BadInput, FatalErrorNamesTheFileAndGivesNoOutput)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  std::string path = BadFile(GetParam().File);
  reader->SetFileName(path.c_str());
  ErrorCatcher errors(reader);
  reader->Update();
  ASSERT_FALSE(errors.Messages.empty());
  EXPECT_TRUE(errors.Has(path)) << errors.Messages.back();
  EXPECT_TRUE(errors.Has(GetParam().Message)) << errors.Messages.back();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput,
  ::testing::Values(BadCase{ "missing.gml", "cannot open file" },
    BadCase{ "empty.gml", "file is empty" }, BadCase{ "truncated.gml", "XML error" },
    BadCase{ "malformed.gml", "mismatched tag" },
    BadCase{ "not_citygml.xml", "not a CityGML document (root element is <kml>" },
    BadCase{ "truncated_gzip.gml.gz", "gzip data is truncated or corrupt after" },
    BadCase{
      "corrupt.gml.gz", "cannot read gzip data after 0 bytes: invalid distance too far back" }),
  [](const ::testing::TestParamInfo<BadCase>& info) { return TestNameOfFile(info.param.File); });

TEST(CityGMLBuildingReader, BadPolygonsAreReportedAndSkipped)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(BadFile("bad_polygons.gml").c_str());
  ErrorCatcher errors(reader);
  reader->Update();
  EXPECT_TRUE(errors.Has("bad_polygons.gml:"));
  EXPECT_TRUE(
    errors.Has("10 coordinate values, not a multiple of srsDimension 3 in polygon 'P_count'"));
  EXPECT_TRUE(errors.Has("NaN or infinite coordinates in polygon 'P_nan'"));
  EXPECT_TRUE(errors.Has("2 distinct points (a ring needs at least 3) in polygon 'P_degenerate'"));
  EXPECT_TRUE(errors.Has(
    "1 distinct points (a ring needs at least 3) in polygon 'P_good'; interior ring skipped"));
  EXPECT_TRUE(errors.Has("not a number in polygon 'P_text'"));
  EXPECT_EQ(reader->GetNumberOfSkippedPolygons(), 4);
  // The valid polygon is still read, without its degenerate hole.
  vtkPolyData* out = reader->GetOutput();
  ASSERT_EQ(out->GetNumberOfCells(), 1);
  auto* pid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("PolygonId"));
  EXPECT_EQ(pid->GetValue(0), "P_good");
}

std::string TestFile(const std::string& name)
{
  return std::string(URBANLENS_TEST_DATA_DIR) + "/" + name;
}

// Per building: surface type -> number of distinct SurfaceIds, and whether
// every cell is flagged derived.
std::map<std::string, std::map<int, std::set<std::string>>> SurfacesByBuilding(vtkPolyData* pd)
{
  std::map<std::string, std::map<int, std::set<std::string>>> out;
  auto* type = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceType"));
  auto* sid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("SurfaceId"));
  auto* bid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("BuildingId"));
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    out[bid->GetValue(c)][type->GetValue(c)].insert(sid->GetValue(c));
  return out;
}

TEST(CityGMLBuildingReader, ClassifyByNormalThresholds)
{
  using R = vtkCityGMLBuildingReader;
  // Within about 10 degrees of vertical: a wall (sin 10 deg = 0.1736).
  EXPECT_EQ(R::ClassifyByNormal(0.0, 0, 0), R::WallSurface);
  EXPECT_EQ(R::ClassifyByNormal(std::sin(9.0 * M_PI / 180), 0, 0), R::WallSurface);
  EXPECT_EQ(R::ClassifyByNormal(-std::sin(9.0 * M_PI / 180), 0, 0), R::WallSurface);
  // A 79-degree steep roof plane is still a roof.
  EXPECT_EQ(R::ClassifyByNormal(std::cos(79.0 * M_PI / 180), 5, 0), R::RoofSurface);
  EXPECT_EQ(R::ClassifyByNormal(1.0, 5, 0), R::RoofSurface);
  // Facing down: ground at the bottom, an overhang's underside above it.
  EXPECT_EQ(R::ClassifyByNormal(-1.0, 0.05, 0), R::GroundSurface);
  EXPECT_EQ(R::ClassifyByNormal(-1.0, 3.0, 0), R::OuterCeilingSurface);
}

TEST(CityGMLBuildingReader, SolidsWithoutThematicSurfacesAreClassifiedByNormal)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile("solids_without_surfaces.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  auto s = SurfacesByBuilding(out);
  using R = vtkCityGMLBuildingReader;
  // The file's comment gives the boxes; B is written inside out and must
  // still have its roof on top.
  for (const char* b : { "BlockA", "BlockB" })
  {
    EXPECT_EQ(s[b][R::WallSurface].size(), 4u) << b;
    EXPECT_EQ(s[b][R::RoofSurface].size(), 1u) << b;
    EXPECT_EQ(s[b][R::GroundSurface].size(), 1u) << b;
    EXPECT_EQ(s[b].size(), 3u) << b;
  }
  EXPECT_EQ(s["BlockC"][R::WallSurface].size(), 5u);
  EXPECT_EQ(s["BlockC"][R::RoofSurface].size(), 1u);
  EXPECT_EQ(s["BlockC"][R::GroundSurface].size(), 1u);
  EXPECT_EQ(s["BlockC"][R::OuterCeilingSurface].size(), 1u);
  // Roofs of the boxes lie at their top (z = 5 and 12 m above 30 m).
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  auto* bid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("BuildingId"));
  const double* origin = reader->GetLocalOrigin();
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    double b[6];
    out->GetCell(c)->GetBounds(b);
    if (type->GetValue(c) == R::RoofSurface && bid->GetValue(c) != "BlockC")
      EXPECT_NEAR(origin[2] + b[4], bid->GetValue(c) == "BlockA" ? 35.0 : 42.0, 1e-4);
    if (type->GetValue(c) == R::GroundSurface)
      EXPECT_NEAR(origin[2] + b[5], 30.0, 1e-4);
  }
  auto* lod = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("BuildingLOD"));
  EXPECT_EQ(lod->GetValue(0), 1);
  EXPECT_EQ(lod->GetValue(2), 2);
}

TEST(CityGMLBuildingReader, OneSurfacePerThematicElement)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile("surface_ids.gml").c_str());
  ErrorCatcher warnings(reader, vtkCommand::WarningEvent);
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  auto s = SurfacesByBuilding(out);
  using R = vtkCityGMLBuildingReader;
  // One WallSurface without gml:id holding 4 polygons is one wall.
  ASSERT_EQ(s["Ids"][R::WallSurface].size(), 1u);
  EXPECT_EQ(*s["Ids"][R::WallSurface].begin(), "Ids/Wall[1]");
  EXPECT_EQ(*s["Ids"][R::RoofSurface].begin(), "Ids/Roof[1]");
  EXPECT_EQ(*s["Ids"][R::GroundSurface].begin(), "G1");
  // Four WallSurfaces sharing one gml:id are four walls.
  EXPECT_EQ(
    s["Dups"][R::WallSurface], (std::set<std::string>{ "W_dup", "W_dup~2", "W_dup~3", "W_dup~4" }));
  auto* gml = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("SurfaceGmlId"));
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  auto* bid = vtkStringArray::SafeDownCast(out->GetCellData()->GetAbstractArray("BuildingId"));
  int dupCells = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    if (bid->GetValue(c) == "Dups" && type->GetValue(c) == R::WallSurface)
    {
      EXPECT_EQ(gml->GetValue(c), "W_dup");
      ++dupCells;
    }
    if (bid->GetValue(c) == "Ids" && type->GetValue(c) == R::WallSurface)
      EXPECT_EQ(gml->GetValue(c), "");
  }
  EXPECT_EQ(dupCells, 4); // polygons sharing a gml:id but not their geometry are all kept
  ASSERT_EQ(warnings.Messages.size(), 1u);
  EXPECT_TRUE(warnings.Has("surface_ids.gml: 3 thematic surfaces repeat the gml:id"));
  // The generated ids are stable: a second read gives the same.
  reader->Modified();
  reader->Update();
  EXPECT_EQ(SurfacesByBuilding(reader->GetOutput()), s);
}

TEST(CityGMLBuildingReader, RequestedLODAndHighestByDefault)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("Building_LOD3-EPSG25832.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  // The file has 24 gml:Polygons (all LoD3) and 3 gml:interior rings: the
  // walls keep their window and door holes.
  auto* ring = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("RingIndex"));
  auto* lod = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("LOD"));
  auto* type = vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceType"));
  int exteriors = 0, holes = 0;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(lod->GetValue(c), 3);
    exteriors += ring->GetValue(c) == 0;
    if (ring->GetValue(c) > 0)
    {
      ++holes;
      EXPECT_EQ(type->GetValue(c), vtkCityGMLBuildingReader::WallSurface);
    }
  }
  EXPECT_EQ(exteriors, 24);
  EXPECT_EQ(holes, 3);

  // LoD4: the outer shell only; the file has 24 gml:Polygons outside its
  // interiorRoom (974 inside: room walls and furniture).
  reader->SetFileName(DataFile("Building_LOD4-EPSG25832.gml").c_str());
  reader->Update();
  exteriors = 0;
  ring = vtkIntArray::SafeDownCast(reader->GetOutput()->GetCellData()->GetArray("RingIndex"));
  for (vtkIdType c = 0; c < ring->GetNumberOfValues(); ++c)
    exteriors += ring->GetValue(c) == 0;
  EXPECT_EQ(exteriors, 24);

  // A requested LoD the building does not have: nothing usable, an error.
  reader->SetLOD(2);
  ErrorCatcher errors(reader);
  reader->Update();
  EXPECT_TRUE(errors.Has("none of its 1 buildings has usable LoD2 geometry"));
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 0);
  reader->SetLOD(4);
  reader->Update();
  EXPECT_EQ(CountSurfaces(reader->GetOutput()).Walls, 4);
}

TEST(CityGMLBuildingReader, SoldnerBerlinOriginAndDatumShift)
{
  // EPSG 3068's natural origin (false easting 40000 m, northing 10000 m) is
  // 52 25 07.1338 N, 13 37 37.9332 E on DHDN (EPSG's published parameters).
  const double lat0 = 52.0 + 25.0 / 60 + 7.1338 / 3600, lon0 = 13.0 + 37.0 / 60 + 37.9332 / 3600;
  vtkNew<vtkUrbanLensCRS> crs;
  ASSERT_TRUE(crs->SetSrsName("urn:ogc:def:crs,crs:EPSG:6.12:3068,crs:EPSG:6.12:5783"));
  const double xy[3] = { 40000, 10000, 0 };
  double dhdn[2];
  ASSERT_TRUE(ProjLatLon(3068, xy, dhdn, "EPSG:4314")); // DHDN geographic
  EXPECT_NEAR(dhdn[0], lat0, 1e-8);
  EXPECT_NEAR(dhdn[1], lon0, 1e-8);
  // The reader's WGS 84 lat/lon includes the DHDN -> ETRS89 shift, about
  // 150 m around Berlin (EPSG 1776: 598 m, 74 m, 418 m geocentric).
  double llh[3];
  ASSERT_TRUE(crs->ToGeographic(xy, llh));
  double shift;
  GeographicLib::Geodesic::WGS84().Inverse(lat0, lon0, llh[0], llh[1], shift);
  EXPECT_GT(shift, 100.0);
  EXPECT_LT(shift, 200.0);
  double expected[2];
  ASSERT_TRUE(ProjLatLon(3068, xy, expected));
  EXPECT_NEAR(llh[0], expected[0], 1e-9);
  EXPECT_NEAR(llh[1], expected[1], 1e-9);
}

TEST(CityGMLBuildingReader, USSurveyFeetBecomeMetres)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile("us_feet.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  // The US survey foot is 1200/3937 m; the box is 10 x 20 x 5 m (file comment).
  EXPECT_NEAR(reader->GetCRS()->GetUnitFactor(), 1200.0 / 3937.0, 1e-12);
  auto* unit = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("UnitFactor"));
  ASSERT_NE(unit, nullptr);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(unit->GetComponent(0, k), 1200.0 / 3937.0, 1e-12);
  double b[6];
  out->GetBounds(b);
  EXPECT_NEAR(b[1] - b[0], 10.0, 1e-3);
  EXPECT_NEAR(b[3] - b[2], 20.0, 1e-3);
  EXPECT_NEAR(b[5] - b[4], 5.0, 1e-3);
  double expected[2];
  ASSERT_TRUE(ProjLatLon(2263, reader->GetLocalOrigin(), expected));
  auto* llh = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("OriginLatLonHeight"));
  EXPECT_NEAR(llh->GetComponent(0, 0), expected[0], 1e-7);
  EXPECT_NEAR(llh->GetComponent(0, 1), expected[1], 1e-7);
}

// The way back from local metres: every output point must land on one of
// the corners as the file writes them (its posList values are the oracle).
void ExpectCornersOfTheFile(const std::string& file, const double x[2], const double y[2],
  const double z[2], double xyTolerance, bool latLon)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkNew<vtkUrbanLensLocalFrame> frame;
  frame->SetFromReader(reader);
  vtkPoints* points = reader->GetOutput()->GetPoints();
  ASSERT_GT(points->GetNumberOfPoints(), 20);
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double local[3], c[3];
    points->GetPoint(i, local);
    if (latLon)
      ASSERT_TRUE(frame->ToLatLon(local, c));
    else
      frame->ToCRS(local, c);
    auto near = [](double v, const double ends[2], double tolerance) {
      return std::abs(v - ends[0]) < tolerance || std::abs(v - ends[1]) < tolerance;
    };
    EXPECT_TRUE(near(c[0], x, xyTolerance) && near(c[1], y, xyTolerance) && near(c[2], z, 2e-3))
      << "point " << i << " -> " << std::setprecision(12) << c[0] << " " << c[1] << " " << c[2];
  }
}

TEST(UrbanLensLocalFrame, GeographicPointsComeBackAsTheFilesLatLon)
{
  const double lat[2] = { 35.681, 35.6811802563 }, lon[2] = { 139.767, 139.7671104662 },
               h[2] = { 40, 45 };
  ExpectCornersOfTheFile(TestFile("latlon_box.gml"), lat, lon, h, 1e-8, false);
  ExpectCornersOfTheFile(TestFile("latlon_box.gml"), lat, lon, h, 1e-8, true);
}

TEST(UrbanLensLocalFrame, FeetPointsComeBackInFeet)
{
  const double x[2] = { 987000, 987032.808333 }, y[2] = { 211000, 211065.616667 },
               z[2] = { 98.425, 114.829167 };
  ExpectCornersOfTheFile(TestFile("us_feet.gml"), x, y, z, 1e-3, false);
}

TEST(CityGMLBuildingReader, SrsNameOverride)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("b1_lod2_s.gml").c_str());
  reader->SetSrsNameOverride("EPSG:25833");
  reader->Update();
  EXPECT_EQ(reader->GetCRS()->GetEPSG(), 25833);
  EXPECT_EQ(FieldString(reader->GetOutput(), "SrsName"), "EPSG:25833");
  EXPECT_EQ(FieldString(reader->GetOutput(), "FileSrsName"), "");
}

// ---- plausibility: one synthetic file per case (see each file's comment).
struct PlausibilityCase
{
  const char* File;
  const char* Warning; // part of the one warning expected
  bool LatLon;         // lat/lon of the origin known afterwards
  double Lat, Lon;     // expected origin lat/lon (where known), 0.001 deg
  int Buildings;
};

class Plausibility : public ::testing::TestWithParam<PlausibilityCase>
{};

TEST_P(Plausibility, OneWarningRightPlaceRightSize)
{
  const PlausibilityCase& c = GetParam();
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile(c.File).c_str());
  ErrorCatcher warnings(reader, vtkCommand::WarningEvent);
  ErrorCatcher errors(reader);
  reader->Update();
  EXPECT_TRUE(errors.Messages.empty());
  if (*c.Warning)
  {
    ASSERT_EQ(warnings.Messages.size(), 1u);
    EXPECT_TRUE(warnings.Has(c.File)) << warnings.Messages[0];
    EXPECT_TRUE(warnings.Has(c.Warning)) << warnings.Messages[0];
  }
  else
  {
    EXPECT_TRUE(warnings.Messages.empty()) << warnings.Messages[0];
  }
  vtkPolyData* out = reader->GetOutput();
  EXPECT_EQ(CountSurfaces(out).Buildings, c.Buildings);
  // Every box is 10 m east-west x (10 or) 20 m north-south x 5 m: not
  // mirrored, not stretched.
  for (vtkIdType b = 0; b < c.Buildings; ++b)
  {
    double lo[3] = { 1e30, 1e30, 1e30 }, hi[3] = { -1e30, -1e30, -1e30 };
    auto* index = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("BuildingIndex"));
    for (vtkIdType i = 0; i < out->GetNumberOfCells(); ++i)
    {
      if (index->GetValue(i) != b)
        continue;
      double cb[6];
      out->GetCell(i)->GetBounds(cb);
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], cb[2 * k]), hi[k] = std::max(hi[k], cb[2 * k + 1]);
    }
    EXPECT_NEAR(hi[0] - lo[0], 10.0, 0.02) << c.File;
    EXPECT_NEAR(hi[2] - lo[2], 5.0, 0.02) << c.File;
    EXPECT_TRUE(std::fabs(hi[1] - lo[1] - 20.0) < 0.02 || std::fabs(hi[1] - lo[1] - 10.0) < 0.02)
      << c.File;
  }
  auto* llh = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("OriginLatLonHeight"));
  EXPECT_EQ(std::isfinite(llh->GetComponent(0, 0)), c.LatLon) << c.File;
  if (c.LatLon)
  {
    EXPECT_NEAR(llh->GetComponent(0, 0), c.Lat, 1e-3) << c.File;
    EXPECT_NEAR(llh->GetComponent(0, 1), c.Lon, 1e-3) << c.File;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Plausibility,
  ::testing::Values(PlausibilityCase{ "geographic_metres.gml",
                      "cannot be degrees of the geographic CRS EPSG:4326", false, 0, 0, 1 },
    PlausibilityCase{ "lonlat_tokyo.gml", "not a latitude of the geographic CRS EPSG:4326", true,
      35.681, 139.767, 1 },
    PlausibilityCase{
      "lonlat_berlin.gml", "3 of 3 building shells turn clockwise", true, 52.501, 13.4, 3 },
    PlausibilityCase{ "latlon_berlin.gml", "", true, 52.501, 13.4, 3 },
    PlausibilityCase{
      "northing_first.gml", "inside it with the axes swapped", true, 52.519, 13.379, 1 },
    PlausibilityCase{ "absurd_coordinates.gml",
      "1 building left out: coordinates too large for any CRS (Absurd", true, 52.519, 13.379, 1 }),
  [](const ::testing::TestParamInfo<PlausibilityCase>& info) {
    return TestNameOfFile(info.param.File);
  });

TEST(CityGMLBuildingReader, LocalCoordinatesInAProjectedCRSAreWarnedAbout)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("lod2_buildings_v3.gml").c_str());
  ErrorCatcher warnings(reader, vtkCommand::WarningEvent);
  reader->Update();
  EXPECT_TRUE(warnings.Has("lie outside the area of use of EPSG:3068"));
}

TEST(CityGMLBuildingReader, GzipFileReadsLikeThePlainOne)
{
  // Testing/Data/CityGML_v2.gml.gz is `gzip -9 -n` of Data/CityGML_v2.gml.
  vtkNew<vtkCityGMLBuildingReader> plain, gz;
  plain->SetFileName(DataFile("CityGML_v2.gml").c_str());
  gz->SetFileName(TestFile("CityGML_v2.gml.gz").c_str());
  ErrorCatcher errors(gz);
  plain->Update();
  gz->Update();
  EXPECT_TRUE(errors.Messages.empty());
  vtkPolyData* a = plain->GetOutput();
  vtkPolyData* b = gz->GetOutput();
  ASSERT_GT(a->GetNumberOfCells(), 0);
  ASSERT_EQ(a->GetNumberOfCells(), b->GetNumberOfCells());
  ASSERT_EQ(a->GetNumberOfPoints(), b->GetNumberOfPoints());
  for (vtkIdType i = 0; i < a->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    a->GetPoint(i, p);
    b->GetPoint(i, q);
    ASSERT_EQ(p[0], q[0]);
    ASSERT_EQ(p[1], q[1]);
    ASSERT_EQ(p[2], q[2]);
  }
  EXPECT_EQ(CountSurfaces(b).Walls, 8);
}

std::vector<std::array<std::string, 3>> AttributeRows(vtkPolyData* pd)
{
  vtkFieldData* fd = pd->GetFieldData();
  auto* index = vtkIntArray::SafeDownCast(fd->GetArray("BuildingAttributeIndex"));
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName"));
  auto* value = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue"));
  auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingIds"));
  std::vector<std::array<std::string, 3>> rows;
  if (!index || !name || !value)
    return rows;
  EXPECT_EQ(name->GetNumberOfValues(), index->GetNumberOfValues());
  EXPECT_EQ(value->GetNumberOfValues(), index->GetNumberOfValues());
  for (vtkIdType i = 0; i < index->GetNumberOfValues(); ++i)
    rows.push_back(
      { { ids->GetValue(index->GetValue(i)), name->GetValue(i), value->GetValue(i) } });
  return rows;
}

TEST(CityGMLBuildingReader, BuildingAttributesTwoZeroEncoding)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile("attributes.gml").c_str());
  reader->Update();
  // As the file's comment lists them, in file order; the wall's gml:name is not one.
  const std::vector<std::array<std::string, 3>> expected = {
    { { "A", "name", "Rathaus" } },
    { { "A", "class", "1000" } },
    { { "A", "function", "31001_3010" } },
    { { "A", "function", "31001_2000" } },
    { { "A", "Landmark", "yes" } },
    { { "A", "Floors", "4" } },
    { { "A", "Eaves", "12.5" } },
    { { "A", "yearOfConstruction", "1911" } },
    { { "A", "roofType", "1000" } },
    { { "A", "measuredHeight", "5.0" } },
    { { "A", "storeysAboveGround", "4" } },
    { { "A", "PartUse", "shop" } },
  };
  EXPECT_EQ(AttributeRows(reader->GetOutput()), expected);
  // Only the selected building's rows, indexed by its output BuildingIndex.
  reader->AddBuildingId("B");
  reader->Update();
  EXPECT_TRUE(AttributeRows(reader->GetOutput()).empty());
}

TEST(CityGMLBuildingReader, BuildingAttributesThreeZeroEncoding)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(DataFile("FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml").c_str());
  reader->Update();
  std::map<std::string, std::string> got;
  for (const auto& r : AttributeRows(reader->GetOutput()))
    got[r[1]] = r[2];
  // Values as written in the file (gen:MeasureAttribute, gen:StringAttribute, con:/bldg:
  // properties).
  EXPECT_EQ(got["GrossPlannedArea"], "120.0");
  EXPECT_EQ(got["ConstructionMethod"], "New Building");
  EXPECT_EQ(got["IsLandmarked"], "NO");
  EXPECT_EQ(got["name"], "AC14-FZK-Haus");
  EXPECT_EQ(got["roofType"], "1030");
  EXPECT_EQ(got["storeysAboveGround"], "2");
  EXPECT_EQ(got.size(), 10u);
}

TEST(CityGMLBuildingReader, PolygonWrittenTwiceIsKeptOnceWithItsSemantics)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(TestFile("repeated_polygons.gml").c_str());
  reader->Update();
  vtkPolyData* out = reader->GetOutput();
  // 6 polygons, each twice in the file (see its comment).
  EXPECT_EQ(out->GetNumberOfCells(), 6);
  Counts n = CountSurfaces(out);
  EXPECT_EQ(n.Walls, 4);
  EXPECT_EQ(n.Roofs, 1);
  EXPECT_EQ(n.Grounds, 1);
  auto* derived =
    vtkUnsignedCharArray::SafeDownCast(out->GetCellData()->GetArray("SurfaceDerived"));
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
    EXPECT_EQ(derived->GetValue(c), 0);
}
}
