// SPDX-License-Identifier: BSD-3-Clause
// Tests of vtkCityJSONBuildingReader on the shipped CityJSON files (counts
// from an independent count of the JSON, see Data/SOURCES.md), its schema
// against vtkCityGMLBuildingReader's, PROJ as the lat/lon oracle, and bad input.
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkUrbanLensCRS.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include "UrbanLensTestNames.h"

#include <gtest/gtest.h>
#include <proj.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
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

struct Catcher
{
  vtkNew<vtkCallbackCommand> Command;
  std::vector<std::string> Messages;
  Catcher(vtkObject* o, unsigned long event)
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback([](vtkObject*, unsigned long, void* cd, void* call) {
      static_cast<Catcher*>(cd)->Messages.emplace_back(static_cast<const char*>(call));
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

// Distinct SurfaceIds per type, and cells flagged derived.
std::map<int, int> SurfaceCounts(vtkPolyData* pd, int& derivedCells)
{
  auto* type = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceType"));
  auto* sid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("SurfaceId"));
  auto* derived = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceDerived"));
  std::map<int, std::set<std::string>> ids;
  derivedCells = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    ids[type->GetValue(c)].insert(sid->GetValue(c));
    derivedCells += derived->GetValue(c) != 0;
  }
  std::map<int, int> n;
  for (const auto& i : ids)
    n[i.first] = static_cast<int>(i.second.size());
  return n;
}

struct JsonCase
{
  const char* File;
  int Buildings, Walls, Roofs, Grounds;
  int Lod;
  bool Derived;
  int Errors; // degenerate surfaces reported and skipped
  int EPSG;   // horizontal CRS, 0 where the file names none
};

// Counted from the JSON by a separate script (highest LoD per building;
// every boundary surface with at least 3 distinct points; see Data/SOURCES.md).
const JsonCase Cases[] = {
  // 3D BAG LoD1 solids without semantics (and without bottom faces): walls and flat roof triangles.
  { "delft.json", 160, 4280, 1283, 0, 1, true, 0, 28992 },
  // LoD 2.2 with semantics chosen over 1.2 and 1.3.
  { "multi_lod.json", 10, 204, 84, 60, 2, false, 0, 0 },
  { "rotterdam_subset.json", 16, 179, 41, 16, 2, false, 12, 0 },
};

class ShippedCityJSON : public ::testing::TestWithParam<JsonCase>
{};

TEST_P(ShippedCityJSON, CountsLodAndCRS)
{
  const JsonCase& c = GetParam();
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(DataFile(c.File).c_str());
  Catcher errors(reader, vtkCommand::ErrorEvent);
  reader->Update();
  EXPECT_EQ(static_cast<int>(errors.Messages.size()), c.Errors);
  if (c.Errors)
    EXPECT_TRUE(
      errors.Has("a surface has 2 distinct points (a ring needs at least 3); surface skipped"));
  vtkPolyData* out = reader->GetOutput();
  auto* ids = vtkStringArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("BuildingIds"));
  ASSERT_NE(ids, nullptr);
  EXPECT_EQ(ids->GetNumberOfValues(), c.Buildings);
  int derived = 0;
  auto n = SurfaceCounts(out, derived);
  EXPECT_EQ(n[vtkCityGMLBuildingReader::WallSurface], c.Walls);
  EXPECT_EQ(n[vtkCityGMLBuildingReader::RoofSurface], c.Roofs);
  EXPECT_EQ(n[vtkCityGMLBuildingReader::GroundSurface], c.Grounds);
  EXPECT_EQ(derived == out->GetNumberOfCells(), c.Derived);
  EXPECT_EQ(derived > 0, c.Derived);
  auto* lod = vtkIntArray::SafeDownCast(out->GetFieldData()->GetArray("BuildingLOD"));
  for (vtkIdType b = 0; b < lod->GetNumberOfValues(); ++b)
    EXPECT_EQ(lod->GetValue(b), c.Lod);
  auto* llh = vtkDoubleArray::SafeDownCast(out->GetFieldData()->GetArray("OriginLatLonHeight"));
  EXPECT_EQ(std::isfinite(llh->GetComponent(0, 0)), c.EPSG != 0);
  if (c.EPSG)
  {
    // PROJ as the oracle, from the file's horizontal CRS.
    PJ_CONTEXT* ctx = proj_context_create();
    PJ* op =
      proj_create_crs_to_crs(ctx, ("EPSG:" + std::to_string(c.EPSG)).c_str(), "EPSG:4326", nullptr);
    PJ* norm = proj_normalize_for_visualization(ctx, op);
    const double* o = reader->GetLocalOrigin();
    PJ_COORD r = proj_trans(norm, PJ_FWD, proj_coord(o[0], o[1], 0, 0));
    EXPECT_NEAR(llh->GetComponent(0, 0), r.xy.y, 1e-7);
    EXPECT_NEAR(llh->GetComponent(0, 1), r.xy.x, 1e-7);
    proj_destroy(norm);
    proj_destroy(op);
    proj_context_destroy(ctx);
  }
}

INSTANTIATE_TEST_SUITE_P(AllShipped, ShippedCityJSON, ::testing::ValuesIn(Cases),
  [](const ::testing::TestParamInfo<JsonCase>& info) { return TestNameOfFile(info.param.File); });

TEST(CityJSONBuildingReader, SameSchemaAsTheCityGMLReader)
{
  vtkNew<vtkCityGMLBuildingReader> gml;
  gml->SetFileName(DataFile("CityGML_v2.gml").c_str());
  gml->SetReadTextures(false);
  gml->Update();
  vtkNew<vtkCityJSONBuildingReader> json;
  json->SetFileName(DataFile("multi_lod.json").c_str());
  json->Update();
  auto names = [](vtkFieldData* fd) {
    std::set<std::string> s;
    for (int i = 0; i < fd->GetNumberOfArrays(); ++i)
      s.insert(fd->GetAbstractArray(i)->GetName());
    return s;
  };
  EXPECT_EQ(names(json->GetOutput()->GetCellData()), names(gml->GetOutput()->GetCellData()));
  EXPECT_EQ(names(json->GetOutput()->GetFieldData()), names(gml->GetOutput()->GetFieldData()));
}

TEST(CityJSONBuildingReader, RequestedSubLoDAndAttributes)
{
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(DataFile("multi_lod.json").c_str());
  reader->SetLOD(1);
  reader->Update();
  // LoD1: the 1.3 solids (224 surfaces in all), not the 1.2 ones; no semantics.
  int derived = 0;
  auto n = SurfaceCounts(reader->GetOutput(), derived);
  int total = 0;
  for (const auto& t : n)
    total += t.second;
  EXPECT_EQ(total, 224);
  EXPECT_EQ(derived, reader->GetOutput()->GetNumberOfCells());
  // Attributes as written: building 2128302 was built in 1963, roof "slanted".
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  auto* index = vtkIntArray::SafeDownCast(fd->GetArray("BuildingAttributeIndex"));
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName"));
  auto* value = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue"));
  auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingIds"));
  std::map<std::string, std::string> got;
  for (vtkIdType i = 0; i < index->GetNumberOfValues(); ++i)
    if (ids->GetValue(index->GetValue(i)) == "2128302")
      got[name->GetValue(i)] = value->GetValue(i);
  EXPECT_EQ(got["oorspronkelijk_bouwjaar"], "1963");
  EXPECT_EQ(got["dak_type"], "slanted");
  EXPECT_EQ(got["geconstateerd"], "false");
  EXPECT_EQ(got.size(), 26u);
}

TEST(CityJSONBuildingReader, ChosenByExtensionOrContent)
{
  EXPECT_TRUE(vtkCityJSONBuildingReader::CanReadFile(DataFile("delft.json").c_str()));
  EXPECT_FALSE(vtkCityJSONBuildingReader::CanReadFile(DataFile("CityGML_v2.gml").c_str()));
  vtkSmartPointer<vtkCityModelReader> r;
  r.TakeReference(
    vtkCityJSONBuildingReader::NewReaderFor(DataFile("rotterdam_subset.json").c_str()));
  EXPECT_TRUE(r->IsA("vtkCityJSONBuildingReader"));
  r.TakeReference(vtkCityJSONBuildingReader::NewReaderFor(DataFile("CityGML_v2.gml").c_str()));
  EXPECT_FALSE(r->IsA("vtkCityJSONBuildingReader"));
}

// The two readers are siblings under vtkCityModelReader: a CityJSON reader
// is no CityGML reader, and callers that read either hold the base.
TEST(CityModelReader, ReadersAreSiblings)
{
  vtkNew<vtkCityJSONBuildingReader> json;
  vtkNew<vtkCityGMLBuildingReader> gml;
  EXPECT_TRUE(json->IsA("vtkCityModelReader"));
  EXPECT_TRUE(gml->IsA("vtkCityModelReader"));
  EXPECT_FALSE(json->IsA("vtkCityGMLBuildingReader"));
  EXPECT_EQ(vtkCityGMLBuildingReader::SafeDownCast(json.GetPointer()), nullptr);
}

// Every shared setting lives in the base and is printed by it, for both
// readers (values chosen so that none is a default).
TEST(CityModelReader, PrintSelfPrintsEverySetting)
{
  vtkSmartPointer<vtkCityModelReader> readers[] = {
    vtkSmartPointer<vtkCityGMLBuildingReader>::New(),
    vtkSmartPointer<vtkCityJSONBuildingReader>::New()
  };
  for (vtkCityModelReader* r : readers)
  {
    r->SetFileName("some/city.file");
    r->SetLOD(3);
    r->AddBuildingId("B_one");
    r->AddBuildingId("B_two");
    r->SetSrsNameOverride("EPSG:25833");
    r->SetOriginMode(vtkCityModelReader::UserOrigin);
    r->SetOrigin(1.5, 2.5, 3.5);
    r->ReadTexturesOff();
    r->SetNeighbourhoodRadius(42.5);
    r->SetMaximumTagLength(12345);
    r->SetMaximumIdLength(678);
    std::ostringstream printed;
    r->Print(printed);
    const std::string text = printed.str();
    for (const char* expected :
      { "FileName: some/city.file\n", "LOD: 3\n", "BuildingIds: B_one B_two\n",
        "SrsNameOverride: EPSG:25833\n", "OriginMode: User\n", "Origin: 1.5 2.5 3.5\n",
        "ReadTextures: Off\n", "NeighbourhoodRadius: 42.5 m\n", "MaximumTagLength: 12345\n",
        "MaximumIdLength: 678\n", "CityGMLVersion (last update): \n", "CRS:\n",
        "Errors (last update): 0\n", "SkippedPolygons (last update): 0\n" })
    {
      EXPECT_NE(text.find(expected), std::string::npos)
        << r->GetClassName() << " does not print '" << expected << "':\n"
        << text;
    }
  }
}

struct BadJson
{
  const char* File;
  const char* Message;
  int Cells; // what is left
};

class BadCityJSON : public ::testing::TestWithParam<BadJson>
{};

TEST_P(BadCityJSON, OneLineNamingTheFile)
{
  vtkNew<vtkCityJSONBuildingReader> reader;
  const std::string path = BadFile(GetParam().File);
  reader->SetFileName(path.c_str());
  Catcher errors(reader, vtkCommand::ErrorEvent);
  reader->Update();
  ASSERT_FALSE(errors.Messages.empty());
  EXPECT_TRUE(errors.Has(path + ": ")) << errors.Messages[0];
  EXPECT_TRUE(errors.Has(GetParam().Message)) << errors.Messages[0];
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), GetParam().Cells);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadCityJSON,
  ::testing::Values(BadJson{ "not_cityjson.json", "not a CityJSON document", 0 },
    BadJson{ "broken_json.json", "JSON error", 0 },
    BadJson{ "missing.json", "cannot open file", 0 },
    BadJson{ "bad_vertex.json", "vertex index 99 (the file has 4 vertices); surface skipped", 1 }),
  [](const ::testing::TestParamInfo<BadJson>& info) { return TestNameOfFile(info.param.File); });
}

namespace
{
// A unit cube as a geometry template (LoD 2, walls, roof and ground named)
// placed twice: scaled to 10 x 10 x 5 m at (100, 200, 0), and scaled to
// 4 x 6 x 3 m, turned 90 degrees about z, at (130, 200, 0). The expected
// boxes follow from the matrices by hand.
std::string TemplateCity(const std::string& secondMatrix)
{
  return R"({"type":"CityJSON","version":"2.0","transform":{"scale":[0.001,0.001,0.001],"translate":[0,0,0]},
"metadata":{"referenceSystem":"https://www.opengis.net/def/crs/EPSG/0/28992"},
"vertices":[[100000,200000,0],[130000,200000,0]],
"geometry-templates":{"vertices-templates":[[0,0,0],[1,0,0],[1,1,0],[0,1,0],[0,0,1],[1,0,1],[1,1,1],[0,1,1]],
 "templates":[{"type":"Solid","lod":"2.2","boundaries":[[[[0,3,2,1]],[[4,5,6,7]],[[0,1,5,4]],[[1,2,6,5]],[[2,3,7,6]],[[3,0,4,7]]]],
  "semantics":{"surfaces":[{"type":"GroundSurface"},{"type":"RoofSurface"},{"type":"WallSurface"}],"values":[[0,1,2,2,2,2]]}}]},
"CityObjects":{
 "A":{"type":"Building","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[0],
   "transformationMatrix":[10,0,0,0, 0,10,0,0, 0,0,5,0, 0,0,0,1]}]},
 "B":{"type":"Building","geometry":[{"type":"GeometryInstance","template":0,"boundaries":[1],
   "transformationMatrix":)" +
    secondMatrix + R"(}]}}})";
}

std::string WriteTemp(const std::string& name, const std::string& text)
{
  const std::string path = std::string(URBANLENS_TEMP_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Bounds of one building's cells in CRS coordinates (origin added back).
std::array<double, 6> BuildingBounds(vtkPolyData* pd, const std::string& id)
{
  auto* bid = vtkStringArray::SafeDownCast(pd->GetCellData()->GetAbstractArray("BuildingId"));
  auto* origin = vtkDoubleArray::SafeDownCast(pd->GetFieldData()->GetArray("Origin"));
  std::array<double, 6> b{ 1e300, -1e300, 1e300, -1e300, 1e300, -1e300 };
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    if (bid->GetValue(c) != id)
      continue;
    vtkIdType n;
    const vtkIdType* pts;
    pd->GetCellPoints(c, n, pts);
    for (vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      pd->GetPoint(pts[i], p);
      for (int k = 0; k < 3; ++k)
      {
        b[2 * k] = std::min(b[2 * k], p[k] + origin->GetValue(k));
        b[2 * k + 1] = std::max(b[2 * k + 1], p[k] + origin->GetValue(k));
      }
    }
  }
  return b;
}
}

TEST(CityJSONBuildingReader, GeometryTemplatesArePlacedByTheirMatrix)
{
  // Second instance: x' = -6 y, y' = 4 x (a quarter turn, scaled), z' = 3 z.
  const std::string path =
    WriteTemp("templates.city.json", TemplateCity("[0,-6,0,0, 4,0,0,0, 0,0,3,0, 0,0,0,1]"));
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(path.c_str());
  Catcher errors(reader, vtkCommand::ErrorEvent);
  reader->Update();
  EXPECT_TRUE(errors.Messages.empty()) << errors.Messages[0];
  vtkPolyData* pd = reader->GetOutput();
  ASSERT_EQ(pd->GetNumberOfCells(), 12);
  const std::array<double, 6> a = BuildingBounds(pd, "A"), b = BuildingBounds(pd, "B");
  const std::array<double, 6> wantA{ 100, 110, 200, 210, 0, 5 }, wantB{ 124, 130, 200, 204, 0, 3 };
  for (int k = 0; k < 6; ++k)
  {
    EXPECT_NEAR(a[k], wantA[k], 1e-6) << "A bound " << k;
    EXPECT_NEAR(b[k], wantB[k], 1e-6) << "B bound " << k;
  }
  int derived = 0;
  const std::map<int, int> n = SurfaceCounts(pd, derived);
  EXPECT_EQ(n.at(vtkCityGMLBuildingReader::WallSurface), 8);
  EXPECT_EQ(n.at(vtkCityGMLBuildingReader::RoofSurface), 2);
  EXPECT_EQ(n.at(vtkCityGMLBuildingReader::GroundSurface), 2);
  EXPECT_EQ(derived, 0);
}

TEST(CityJSONBuildingReader, BrokenInstanceIsOneErrorAndTheRestIsRead)
{
  const std::string path = WriteTemp("bad_template.city.json", TemplateCity("[1,0,0]"));
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(path.c_str());
  Catcher errors(reader, vtkCommand::ErrorEvent);
  reader->Update();
  EXPECT_TRUE(errors.Has(path +
    ": CityObject 'B' GeometryInstance has a transformationMatrix that is not 16 "
    "numbers; skipped"));
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 6);
}

namespace
{
// One square wall (x = 0 .. 10, z = 0 .. 5 at y = 0) with a photo texture;
// its ring writes the first vertex again at the end (the reader drops it)
// and the uv of each written vertex is known.
const char* TexturedWall = R"({"type":"CityJSON","version":"2.0",
"transform":{"scale":[1,1,1],"translate":[0,0,0]},
"vertices":[[0,0,0],[10,0,0],[10,0,5],[0,0,5]],
"appearance":{"textures":[{"type":"PNG","image":"other.png"},{"type":"JPG","image":"appearance/wall.jpg"}],
 "vertices-texture":[[0.0,0.0],[1.0,0.0],[1.0,0.5],[0.0,0.5],[0.25,0.75]]},
"CityObjects":{"W":{"type":"Building","geometry":[{"type":"MultiSurface","lod":"2",
 "boundaries":[[[0,1,2,3,0]],[[0,3,2]]],
 "semantics":{"surfaces":[{"type":"WallSurface"}],"values":[0,0]},
 "texture":{"summer":{"values":[[[1,0,1,2,3,0]],[[null]]]}}}]}}})";
}

TEST(CityJSONBuildingReader, TexturesGiveTheUVsOfEachWrittenVertex)
{
  const std::string path = WriteTemp("textured.city.json", TexturedWall);
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(path.c_str());
  Catcher errors(reader, vtkCommand::ErrorEvent);
  reader->Update();
  ASSERT_TRUE(errors.Messages.empty()) << errors.Messages[0];
  vtkPolyData* pd = reader->GetOutput();
  ASSERT_EQ(pd->GetNumberOfCells(), 2);
  auto* files = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("TextureFiles"));
  ASSERT_NE(files, nullptr);
  auto* index = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("TextureIndex"));
  ASSERT_NE(index, nullptr);
  ASSERT_GE(index->GetValue(0), 0);
  EXPECT_NE(files->GetValue(index->GetValue(0)).find("appearance/wall.jpg"), std::string::npos);
  EXPECT_EQ(index->GetValue(1), -1); // the triangle has no texture
  vtkDataArray* tc = pd->GetPointData()->GetTCoords();
  ASSERT_NE(tc, nullptr);
  vtkIdType n;
  const vtkIdType* pts;
  pd->GetCellPoints(0, n, pts);
  ASSERT_EQ(n, 4);
  // (x / 10, z / 10) is the uv given for each corner of this wall.
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], uv[2];
    pd->GetPoint(pts[i], p);
    tc->GetTuple(pts[i], uv);
    const double* o =
      vtkDoubleArray::SafeDownCast(pd->GetFieldData()->GetArray("Origin"))->GetPointer(0);
    EXPECT_NEAR(uv[0], (p[0] + o[0]) / 10.0, 1e-6) << i;
    EXPECT_NEAR(uv[1], (p[2] + o[2]) / 10.0, 1e-6) << i;
  }
  reader->ReadTexturesOff();
  reader->Update();
  index = vtkIntArray::SafeDownCast(reader->GetOutput()->GetCellData()->GetArray("TextureIndex"));
  EXPECT_TRUE(!index || index->GetValue(0) == -1);
}
