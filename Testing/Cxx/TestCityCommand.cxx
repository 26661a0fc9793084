// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens city` as a user runs it: every shipped file, the JSON report
// against independent counts, focus points in CRS coordinates, landmarks,
// and the errors for bad settings and bad input.
#include "UrbanLensCli.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <vector>

using namespace urbanlens_test;

namespace
{
std::string Temp(const std::string& name)
{
  return std::string(URBANLENS_TEMP_DIR) + "/city_" + std::to_string(::getpid()) + "_" + name;
}

// Pixels of the PNG that are not the white background.
long long Drawn(const std::string& png)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  auto* s = vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  if (!s)
    return -1;
  long long n = 0;
  const int c = s->GetNumberOfComponents();
  for (vtkIdType i = 0; i < s->GetNumberOfTuples(); ++i)
    n += s->GetValue(c * i) < 250 || s->GetValue(c * i + 1) < 250 || s->GetValue(c * i + 2) < 250;
  return n;
}

std::string FirstBuilding(const std::string& file)
{
  const Result info = Urbanlens("info " + Data(file) + " --json --keep-going");
  const Json::Value v = Parse(info.Out);
  return v["buildings"][0]["id"].asString();
}

std::vector<std::string> ShippedFiles()
{
  std::vector<std::string> files;
  if (DIR* d = ::opendir(URBANLENS_DATA_DIR))
  {
    while (dirent* e = ::readdir(d))
    {
      const std::string n = e->d_name;
      for (const char* ext : { ".gml", ".citygml", ".xml", ".json" })
        if (n.size() > std::string(ext).size() &&
          n.compare(n.size() - std::string(ext).size(), std::string::npos, ext) == 0)
          files.push_back(n);
    }
    ::closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

const char* Berlin = "berlin_open_data_sample_data.citygml";
const char* Focus = "BLDG_0003000e002837ee";
const char* FarBuilding = "BLDG_0003000f001c079c";

std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}

// Testing/Tools/MakeCity, the city-scale generator: the same seed writes the
// same bytes, and what it writes is what a gable-roofed LoD2 house is, by
// counts made by hand: 1 ground, 2 eave walls, 2 gables, 2 roof planes (16
// triangles: 2 + 2 x 2 + 2 x 3 + 2 x 2), 15 creases (4 ground edges, 4
// corners, 2 eaves, 4 gable verges, the ridge), footprints of 8-14 m by
// 10-18 m, EPSG:25833, a function attribute and no geometry warnings.
TEST(CityCommand, GeneratedCityIsDeterministicLoD2Houses)
{
  const std::string a = Temp("made_a.gml"), b = Temp("made_b.gml"), c = Temp("made_c.gml");
  const std::string make = std::string("'") + URBANLENS_MAKE_CITY + "' 30 ";
  ASSERT_EQ(std::system((make + "'" + a + "'").c_str()), 0);
  ASSERT_EQ(std::system((make + "'" + b + "'").c_str()), 0);
  ASSERT_EQ(std::system((make + "'" + c + "' 7").c_str()), 0);
  EXPECT_EQ(Slurp(a), Slurp(b));
  EXPECT_NE(Slurp(a), Slurp(c));
  EXPECT_NE(std::system((make.substr(0, make.size() - 3) + "0 x.gml 2>/dev/null").c_str()), 0);

  const Result info = Urbanlens("info '" + a + "' --json");
  ASSERT_EQ(info.Code, 0) << info.Err;
  const Json::Value v = Parse(info.Out);
  EXPECT_EQ(v["crs"]["epsg"].asInt(), 25833);
  for (const char* key :
    { "skipped_polygons", "unclosed_rings", "self_intersecting_rings", "implausible_buildings" })
    EXPECT_EQ(v["geometry_warnings"][key].asInt(), 0) << key;
  ASSERT_EQ(v["buildings"].size(), 30u);
  for (Json::ArrayIndex k = 0; k < 30; ++k)
  {
    const Json::Value& building = v["buildings"][k];
    char id[32];
    std::snprintf(id, sizeof id, "BLDG_%07u", k);
    EXPECT_EQ(building["id"].asString(), id);
    EXPECT_EQ(building["lod"].asInt(), 2);
    EXPECT_EQ(building["surfaces"]["wall"].asInt(), 4) << id;
    EXPECT_EQ(building["surfaces"]["roof"].asInt(), 2) << id;
    EXPECT_EQ(building["surfaces"]["ground"].asInt(), 1) << id;
    const double area = building["footprint_area"].asDouble();
    EXPECT_TRUE(area >= 8.0 * 10.0 - 0.5 && area <= 14.0 * 18.0 + 0.5) << id << ": " << area;
    std::string function;
    for (const Json::Value& attribute : building["attributes"])
      if (attribute["name"].asString() == "function")
        function = attribute["value"].asString();
    EXPECT_EQ(function.rfind("31001_", 0), 0u) << id;
  }

  const std::string png = Temp("made.png");
  const Result city =
    Urbanlens("city '" + a + "' --focus BLDG_0000015 --size 200x150 -o '" + png + "' --json");
  ASSERT_EQ(city.Code, 0) << city.Err;
  const Json::Value report = Parse(city.Out);
  EXPECT_EQ(report["buildings"].asInt(), 30);
  EXPECT_EQ(report["triangles"].asInt(), 30 * 16);
  EXPECT_EQ(report["crease_lines"].asInt(), 30 * 15);
  for (const std::string& f : { a, b, c, png })
    std::remove(f.c_str());
}

TEST(CityCommand, EveryShippedFileRendersAndReports)
{
  const auto files = ShippedFiles();
  ASSERT_GE(files.size(), 6u);
  for (const std::string& f : files)
  {
    const std::string out = Temp(f + ".png");
    // Per building: the focus building is at distance 0, so fully Phong.
    const Result r = Urbanlens("city " + Data(f) + " --focus '" + FirstBuilding(f) +
      "' --composition building --size 320x240 --keep-going -o '" + out + "' --json");
    ASSERT_EQ(r.Code, 0) << f << "\n" << r.Err;
    const Json::Value v = Parse(r.Out);
    const Json::Value& z = v["zone_buildings"];
    EXPECT_GE(z["pr"].asInt(), 1) << f << ": the focus building is photorealistic";
    EXPECT_GT(v["triangles"].asInt(), 0) << f;
    EXPECT_GT(Drawn(out), 30) << f << ": the image is blank";
    std::remove(out.c_str());
  }
}

TEST(CityCommand, ReportMatchesTheDistrict)
{
  const std::string out = Temp("berlin.png");
  const Result r = Urbanlens(
    "city " + Data(Berlin) + " --focus " + Focus + " --size 400x300 -o '" + out + "' --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value v = Parse(r.Out);
  EXPECT_EQ(v["buildings"].asInt(), 61); // Data/SOURCES.md: 61 buildings
  EXPECT_GT(v["crease_lines"].asInt(), 1000);
  const Json::Value& z = v["zone_buildings"];
  EXPECT_EQ(z["pr"].asInt() + z["npr"].asInt() + z["line"].asInt(), 61);
  for (const char* key : { "weights", "lines", "render", "total" })
    EXPECT_TRUE(v["timings_ms"][key].isDouble() && v["timings_ms"][key].asDouble() > 0.0) << key;
  // The focus point is in CRS coordinates (EPSG:25833 northings near 5.8e6 m).
  const Json::Value& p = v["focus"]["points"][0];
  EXPECT_NEAR(p[1].asDouble(), 5.82e6, 0.01e6);

  // The same point given as --focus-point gives the same zones (per point: the
  // building's centre is the focus either way).
  char point[128];
  std::snprintf(
    point, sizeof point, "%.6f,%.6f,%.6f", p[0].asDouble(), p[1].asDouble(), p[2].asDouble());
  const Result r2 = Urbanlens(
    "city " + Data(Berlin) + " --focus-point " + point + " --size 400x300 -o '" + out + "' --json");
  ASSERT_EQ(r2.Code, 0) << r2.Err;
  EXPECT_EQ(Parse(r2.Out)["zone_buildings"], z);

  // A far landmark moves one building into the Phong count.
  const Result r3 = Urbanlens("city " + Data(Berlin) + " --focus " + Focus + " --landmark " +
    FarBuilding + " --zones 5,10,20 --size 400x300 -o '" + out + "' --json");
  const Result r4 = Urbanlens("city " + Data(Berlin) + " --focus " + Focus +
    " --zones 5,10,20 --size 400x300 -o '" + out + "' --json");
  ASSERT_EQ(r3.Code, 0);
  ASSERT_EQ(r4.Code, 0);
  EXPECT_EQ(Parse(r3.Out)["zone_buildings"]["pr"].asInt(),
    Parse(r4.Out)["zone_buildings"]["pr"].asInt() + 1);
  std::remove(out.c_str());
}

// One definition of a building's zone: the report does not depend on the
// composition (the view draws per building exactly that zone).
TEST(CityCommand, ZoneBuildingsDoNotDependOnTheComposition)
{
  const std::string out = Temp("zones.png");
  Json::Value zones[2];
  const char* compositions[2] = { "point", "building" };
  for (int k = 0; k < 2; ++k)
  {
    const Result r =
      Urbanlens("city " + Data(Berlin) + " --focus " + Focus + " --zones 20,60,140 --composition " +
        compositions[k] + " --size 200x150 -o '" + out + "' --json");
    ASSERT_EQ(r.Code, 0) << r.Err;
    zones[k] = Parse(r.Out)["zone_buildings"];
  }
  EXPECT_EQ(zones[0], zones[1]);
  std::remove(out.c_str());
}

// --multi-focus paper is Eq. 3 as printed: a building at one focus takes the
// other, far focus's weight, so neither focus building is photorealistic.
TEST(CityCommand, ThePapersMultiFocusRuleIsSelectable)
{
  const std::string out = Temp("paper.png");
  auto run = [&](const char* rule) {
    const Result r = Urbanlens("city " + Data(Berlin) + " --focus " + Focus + " --focus " +
      FarBuilding + " --zones 5,10,20 --composition building --multi-focus " + rule +
      " --size 200x150 -o '" + out + "' --json");
    EXPECT_EQ(r.Code, 0) << r.Err;
    return Parse(r.Out);
  };
  const Json::Value nearest = run("nearest"), paper = run("paper");
  EXPECT_EQ(paper["multi_focus"].asString(), "paper");
  EXPECT_GE(nearest["zone_buildings"]["pr"].asInt(), 2);
  EXPECT_EQ(paper["zone_buildings"]["pr"].asInt(), 0);
  std::remove(out.c_str());
}

TEST(CityCommand, BadSettingsAndInputAreOneLineErrors)
{
  const std::string out = Temp("bad.png");
  struct Case
  {
    std::string Args;
    int Code;
    const char* Says;
  };
  const std::string empty = Temp("empty.gml");
  {
    std::ofstream(empty.c_str());
  }
  const Case cases[] = {
    { "city " + Data(Berlin) + " --focus NOPE -o '" + out + "'", 3, "NOPE" },
    { "city " + Data(Berlin) + " --focus " + Focus + " --zones 10,5,20 -o '" + out + "'", 2,
      "--zones" },
    { "city " + Data(Berlin) + " --focus " + Focus + " --metric manhattan -o '" + out + "'", 2,
      "--metric" },
    { "city " + Data(Berlin) + " -o '" + out + "'", 2, "no focus" },
    { "city " + Data(Berlin) + " --focus " + Focus + " --landmark GHOST -o '" + out + "'", 3,
      "GHOST" },
    { "city '" + empty + "' --focus X -o '" + out + "'", 3, "empty.gml" },
    { "city " + Data(Berlin) + " --focus " + Focus + " -o '" + Temp("x.jpg") + "'", 2, "PNG" },
  };
  for (const Case& c : cases)
  {
    const Result r = Urbanlens(c.Args);
    EXPECT_EQ(r.Code, c.Code) << c.Args << "\n" << r.Err;
    EXPECT_NE(r.Err.find(c.Says), std::string::npos) << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << "one line: " << r.Err;
    EXPECT_FALSE(Exists(out)) << c.Args;
  }
  std::remove(empty.c_str());
}
