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
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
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

namespace
{
// The oracle for --focus-where: the buildings `info --json` lists with the
// attribute value, compared by `keep`.
std::set<std::string> InfoMatches(const std::string& file, const std::string& name,
  const std::function<bool(const std::string&)>& keep)
{
  const Json::Value v = Parse(Urbanlens("info " + Data(file) + " --json --keep-going").Out);
  std::set<std::string> ids;
  for (const Json::Value& b : v["buildings"])
    for (const Json::Value& a : b["attributes"])
      if (a["name"].asString() == name && keep(a["value"].asString()))
        ids.insert(b["id"].asString());
  return ids;
}

std::set<std::string> Set(const Json::Value& list)
{
  std::set<std::string> s;
  for (const Json::Value& x : list)
    s.insert(x.asString());
  return s;
}

// The pixels of a PNG (empty where it cannot be read).
std::vector<unsigned char> Pixels(const std::string& png)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(png.c_str());
  reader->Update();
  auto* s = vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  if (!s)
    return {};
  return std::vector<unsigned char>(s->GetPointer(0), s->GetPointer(0) + s->GetNumberOfValues());
}
}

// The paper's "all hospitals": every building whose attribute matches is a focus.
TEST(CityCommand, FocusWhereFocusesEveryMatchingBuilding)
{
  const std::string out = Temp("where.png");
  const auto roofs =
    InfoMatches(Berlin, "roofType", [](const std::string& v) { return v == "2100"; });
  ASSERT_EQ(roofs.size(), 5u); // 37 x 1000, 18 x 1130, 5 x 2100
  const Result r = Urbanlens("city " + Data(Berlin) + " --focus-where roofType=2100 --focus " +
    FarBuilding + " --composition building --size 320x240 -o '" + out + "' --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value v = Parse(r.Out);
  ASSERT_EQ(v["focus"]["where"].size(), 1u);
  EXPECT_EQ(v["focus"]["where"][0]["query"].asString(), "roofType=2100");
  EXPECT_EQ(Set(v["focus"]["where"][0]["ids"]), roofs);
  auto all = roofs;
  all.insert(FarBuilding);
  EXPECT_EQ(Set(v["focus"]["ids"]), all);
  EXPECT_EQ(v["focus"]["points"].size(), all.size());
  // Each focus building is at distance 0 of itself: photorealistic.
  EXPECT_GE(v["zone_buildings"]["pr"].asInt(), static_cast<int>(all.size()));

  // Numbers: Potsdam's measured heights above a threshold, two queries united.
  const auto high = InfoMatches("Potsdam_LoD1.gml", "measuredHeight",
    [](const std::string& h) { return std::atof(h.c_str()) > 58000.0; });
  const auto block = InfoMatches(
    "Potsdam_LoD1.gml", "function", [](const std::string& f) { return f == "Doppelhaus"; });
  ASSERT_FALSE(high.empty());
  ASSERT_FALSE(block.empty());
  const Result p = Urbanlens("city " + Data("Potsdam_LoD1.gml") +
    " --focus-where 'measuredHeight>58000' --focus-where function=Doppelhaus --size 320x240 -o '" +
    out + "' --json");
  ASSERT_EQ(p.Code, 0) << p.Err;
  const Json::Value pv = Parse(p.Out);
  EXPECT_EQ(Set(pv["focus"]["where"][0]["ids"]), high);
  EXPECT_EQ(Set(pv["focus"]["where"][1]["ids"]), block);
  auto united = high;
  united.insert(block.begin(), block.end());
  EXPECT_EQ(Set(pv["focus"]["ids"]), united);
  std::remove(out.c_str());
}

// --save-setup writes what was used; --setup gives the same picture and report.
TEST(CityCommand, SetupsRoundTrip)
{
  const std::string a = Temp("setup_a.png"), b = Temp("setup_b.png"), c = Temp("setup_c.png");
  const std::string setup = Temp("setup.json"), again = Temp("setup_again.json");
  const Result first = Urbanlens("city " + Data(Berlin) + " --focus-where roofType=2100 --focus " +
    Focus + " --landmark " + FarBuilding +
    " --zones 20,60,150 --multi-focus inverse --composition building --view 30,60,400"
    " --size 320x240 -o '" +
    a + "' --json --save-setup '" + setup + "'");
  ASSERT_EQ(first.Code, 0) << first.Err;
  const Result second = Urbanlens("city " + Data(Berlin) + " --setup '" + setup +
    "' --size 320x240 -o '" + b + "' --json --save-setup '" + again + "'");
  ASSERT_EQ(second.Code, 0) << second.Err;
  Json::Value r1 = Parse(first.Out), r2 = Parse(second.Out);
  for (Json::Value* r : { &r1, &r2 })
  {
    r->removeMember("timings_ms");
    r->removeMember("output");
  }
  EXPECT_EQ(r1, r2);
  const auto p1 = Pixels(a), p2 = Pixels(b);
  ASSERT_FALSE(p1.empty());
  EXPECT_TRUE(p1 == p2) << "the same camera (not the default view), the same picture";
  // Saved again from the loaded setup: the same document.
  Json::Value s1 = Parse(Slurp(setup)), s2 = Parse(Slurp(again));
  // The camera's CRS coordinates went through the local frame and back: equal to rounding.
  for (const char* key : { "position", "focal_point", "view_up" })
    for (Json::ArrayIndex k = 0; k < 3; ++k)
      EXPECT_NEAR(s1["camera"][key][k].asDouble(), s2["camera"][key][k].asDouble(), 1e-6) << key;
  EXPECT_EQ(s1["camera"]["view_angle"], s2["camera"]["view_angle"]);
  EXPECT_TRUE(s1["camera"]["position"].isArray());
  s1.removeMember("camera");
  s2.removeMember("camera");
  EXPECT_EQ(s1, s2);
  EXPECT_EQ(s1["zones"][1].asDouble(), 60.0);
  EXPECT_EQ(s1["focus"]["where"][0].asString(), "roofType=2100");
  EXPECT_EQ(s1["focus"]["ids"].size(), 1u) << "matched ids are not saved as named foci";

  // An option given beside the setup wins over its key; the rest stays.
  const Result third = Urbanlens("city " + Data(Berlin) + " --setup '" + setup +
    "' --zones 5,10,20 --size 320x240 -o '" + c + "' --json");
  ASSERT_EQ(third.Code, 0) << third.Err;
  const Json::Value r3 = Parse(third.Out);
  EXPECT_EQ(r3["zones"][2].asDouble(), 20.0);
  EXPECT_EQ(r3["multi_focus"].asString(), "inverse");
  EXPECT_EQ(r3["focus"]["ids"], r1["focus"]["ids"]);
  EXPECT_FALSE(Pixels(c) == p1) << "other zones, another picture";
  for (const std::string& f : { a, b, c, setup, again })
    std::remove(f.c_str());
}

TEST(CityCommand, BadQueriesAndSetupsAreOneLineErrors)
{
  const std::string out = Temp("badsetup.png");
  const std::string setup = Temp("bad_setup.json");
  struct Case
  {
    std::string Args, Json;
    int Code;
    std::vector<std::string> Says;
  };
  const std::string city = "city " + Data(Berlin) + " -o '" + out + "' ";
  const Case cases[] = {
    { city + "--focus-where roofTyp=2100", "", 3, { Berlin, "'roofTyp'" } },
    { city + "--focus-where roofType=9999", "", 3, { Berlin, "roofType=9999" } },
    { city + "--focus-where roofType", "", 2, { "--focus-where", "NAME=VALUE" } },
    { city + "--focus-where 'roofType>flat'", "", 2, { "--focus-where", "flat" } },
    { city + "--focus-where roofType=1000", "", 2, { "at most 16" } },
    { city + "--setup '" + setup + "'", "{\"zones\": [30, 90", 3, { setup, "not valid JSON" } },
    { city + "--setup '" + setup + "'", R"({"zoom": 1})", 3, { setup, "'zoom'" } },
    { city + "--setup '" + setup + "'", R"({"zones": [90, 30, 200]})", 3, { setup, "'zones'" } },
    { city + "--setup '" + setup + "'", R"({"metric": 1})", 3, { setup, "'metric'" } },
    { city + "--setup '" + setup + "'", R"({"focus": {"ids": ["GHOST"]}})", 3, { "GHOST" } },
    { city + "--setup '" + setup + "' --focus " + Focus, R"({"rank_zones": [3, 0, 30]})", 3,
      { setup, "'rank_zones'" } },
    { city + "--setup '" + Temp("nothing.json") + "' --focus " + Focus, "", 3,
      { "nothing.json", "cannot open" } },
  };
  for (const Case& c : cases)
  {
    std::remove(setup.c_str());
    if (!c.Json.empty())
      std::ofstream(setup) << c.Json;
    const Result r = Urbanlens(c.Args);
    EXPECT_EQ(r.Code, c.Code) << c.Args << "\n" << c.Json << "\n" << r.Err;
    for (const std::string& say : c.Says)
      EXPECT_NE(r.Err.find(say), std::string::npos) << say << " in: " << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << "one line: " << r.Err;
    EXPECT_FALSE(Exists(out)) << c.Args;
  }
  std::remove(setup.c_str());
}

// --legend: the picture with the legend differs from the one without only in
// the lower left corner (the legend's box at 13 pt: under 320 x 150 pixels
// from the corner), and differs there; the zone bounds given are the ones
// drawn (other zones, other legend pixels, the same city outside it).
TEST(CityCommand, TheLegendIsDrawnInTheCornerOnly)
{
  const std::string plain = Temp("nolegend.png"), with = Temp("legend.png"),
                    other = Temp("legend_other.png");
  const std::string common =
    "city " + Data(Berlin) + " --focus " + Focus + " --size 640x480 --view 200,45,0 -o '";
  ASSERT_EQ(Urbanlens(common + plain + "'").Code, 0);
  const Result r = Urbanlens(common + with + "' --legend");
  ASSERT_EQ(r.Code, 0) << r.Err;
  ASSERT_EQ(Urbanlens(common + other + "' --legend --zones 20,60,150").Code, 0);
  const auto p0 = Pixels(plain), p1 = Pixels(with), p2 = Pixels(other);
  ASSERT_EQ(p0.size(), 640u * 480u * 3u);
  ASSERT_EQ(p1.size(), p0.size());
  ASSERT_EQ(p2.size(), p0.size());
  // vtkPNGReader's first row is the bottom of the picture.
  auto corner = [](std::size_t i) {
    const std::size_t pixel = i / 3, x = pixel % 640, rowFromBottom = pixel / 640;
    return x < 320 && rowFromBottom < 150;
  };
  std::size_t outside = 0, inside = 0, legendsDiffer = 0;
  for (std::size_t i = 0; i < p0.size(); ++i)
  {
    (corner(i) ? inside : outside) += p0[i] != p1[i] ? 1 : 0;
    legendsDiffer += p1[i] != p2[i] && corner(i) ? 1 : 0;
  }
  EXPECT_EQ(outside, 0u) << "the legend changed the picture outside the corner";
  EXPECT_GT(inside, 3000u) << "no legend in the corner";
  EXPECT_GT(legendsDiffer, 100u) << "other zones, the same legend";
  for (const std::string& f : { plain, with, other })
    std::remove(f.c_str());
}

// --importance-lod: the report's coarse buildings and triangles drawn against
// separate runs of the file at one LoD; the option and the setup key round trip.
TEST(CityCommand, ImportanceLodDrawsTheCoarseFormsAndRoundTripsInSetups)
{
  const std::string png = Temp("lod.png"), setup = Temp("lod_setup.json");
  const std::string multi = "multi_lod.json", focus = " --focus 6751773 --zones 20,60,100";
  auto run = [&](const std::string& file, const std::string& args) {
    const Result r =
      Urbanlens("city " + Data(file) + args + " --size 320x240 -o '" + png + "' --json");
    EXPECT_EQ(r.Code, 0) << args << "\n" << r.Err;
    return Parse(r.Out);
  };
  // Off by default: no such report, the detailed triangles.
  const Json::Value off = run(multi, focus);
  EXPECT_FALSE(off.isMember("importance_lod"));
  // Everything far (a focus point 5 km away): every building from its LoD1,
  // as many triangles as the file read at LoD 1 alone.
  const Json::Value lod1 = run(multi, " --lod 1" + focus);
  const Json::Value allFar = run(multi, " --focus-point 148000,410000 --importance-lod");
  const Json::Value& l = allFar["importance_lod"];
  EXPECT_EQ(l["coarse_buildings"].asInt(), 10);
  EXPECT_EQ(l["lod1_buildings"].asInt(), 10);
  EXPECT_EQ(l["block_buildings"].asInt(), 0);
  EXPECT_EQ(l["triangles_drawn"].asInt64(), lod1["triangles"].asInt64());
  EXPECT_EQ(allFar["triangles"], off["triangles"]) << "the detailed city is the same";
  EXPECT_LT(lod1["triangles"].asInt64(), off["triangles"].asInt64());
  // A LoD2-only file: blocks, 2(n - 2) + 2n triangles a building at least 10 (a triangle).
  const Json::Value berlin = run(Berlin, " --focus-point 380000,5810000 --importance-lod");
  EXPECT_EQ(berlin["importance_lod"]["block_buildings"].asInt(), berlin["buildings"].asInt());
  EXPECT_EQ(berlin["importance_lod"]["lod1_buildings"].asInt(), 0);
  EXPECT_GE(
    berlin["importance_lod"]["triangles_drawn"].asInt64(), 8 * berlin["buildings"].asInt64());

  // Near the focus some stay detailed; the setup keeps the switch.
  const Result on = Urbanlens("city " + Data(multi) + focus +
    " --importance-lod --size 320x240 -o '" + png + "' --json --save-setup '" + setup + "'");
  ASSERT_EQ(on.Code, 0) << on.Err;
  const Json::Value r1 = Parse(on.Out);
  const int coarse = r1["importance_lod"]["coarse_buildings"].asInt();
  EXPECT_GT(coarse, 0);
  EXPECT_LT(coarse, 10);
  EXPECT_GT(r1["importance_lod"]["triangles_drawn"].asInt64(), lod1["triangles"].asInt64());
  EXPECT_LT(r1["importance_lod"]["triangles_drawn"].asInt64(), off["triangles"].asInt64());
  EXPECT_TRUE(Parse(Slurp(setup))["importance_lod"].asBool());
  const Json::Value r2 = run(multi, " --setup '" + setup + "'");
  EXPECT_EQ(r2["importance_lod"], r1["importance_lod"]);
  // The option beside the setup wins.
  EXPECT_FALSE(
    run(multi, " --setup '" + setup + "' --no-importance-lod").isMember("importance_lod"));
  std::remove(png.c_str());
  std::remove(setup.c_str());
}
