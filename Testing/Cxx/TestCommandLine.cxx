// SPDX-License-Identifier: BSD-3-Clause
// The urbanlens command line as a user runs it: JSON output on every shipped
// file, panoramas of every shipped building, and the errors for bad input.
#include <json/json.h>

#include "UrbanLensCli.h"
#include "UrbanLensSanitizers.h"
#include "UrbanLensTestNames.h"
#include "vtkUrbanLensHugePages.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

using namespace urbanlens_test;

namespace
{
struct InfoCase
{
  const char* File;
  const char* Version;
  int Buildings, Walls;
};

class InfoJson : public ::testing::TestWithParam<InfoCase>
{};

TEST_P(InfoJson, StableKeysAndCounts)
{
  const InfoCase& c = GetParam();
  Result r = Urbanlens("info --json " + Data(c.File));
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  EXPECT_EQ(v["version"].asString(), c.Version);
  ASSERT_TRUE(v["crs"].isObject());
  EXPECT_GT(v["crs"]["epsg"].asInt(), 0);
  ASSERT_TRUE(v["origin"].isObject());
  EXPECT_EQ(v["origin"]["crs"].size(), 3u);
  ASSERT_TRUE(v["buildings"].isArray());
  ASSERT_EQ(static_cast<int>(v["buildings"].size()), c.Buildings);
  int walls = 0;
  for (const Json::Value& b : v["buildings"])
  {
    for (const char* key : { "id", "surfaces", "facades", "footprint_area", "height" })
      ASSERT_TRUE(b.isMember(key)) << key;
    for (const char* key : { "wall", "roof", "ground", "closure" })
      ASSERT_TRUE(b["surfaces"].isMember(key)) << key;
    walls += b["surfaces"]["wall"].asInt();
    EXPECT_GE(b["facades"].asInt(), b["surfaces"]["wall"].asInt());
    EXPECT_GT(b["footprint_area"].asDouble(), 0.0);
    EXPECT_GT(b["height"].asDouble(), 0.0);
  }
  EXPECT_EQ(walls, c.Walls);
}

INSTANTIATE_TEST_SUITE_P(Shipped, InfoJson,
  ::testing::Values(InfoCase{ "Building_LOD2-EPSG25832.gml", "2.0", 1, 4 },
    InfoCase{ "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", "3.0", 1, 4 },
    InfoCase{ "CityGML_v2.gml", "2.0", 1, 8 },
    InfoCase{ "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", "2.0", 1, 14 },
    InfoCase{ "berlin_open_data_sample_data.citygml", "1.0", 61, 793 },
    InfoCase{ "LoD2_32_330_5731_1_NW.gml", "1.0", 1, 80 },
    InfoCase{ "lod2_buildings_v3.gml", "3.0", 100, 400 },
    InfoCase{ "Potsdam_LoD1.gml", "1.0", 97, 1353 },
    InfoCase{ "Building_LOD3-EPSG25832.gml", "2.0", 1, 4 },
    InfoCase{ "Building_LOD4-EPSG25832.gml", "2.0", 1, 4 },
    InfoCase{ "zurich-lod2-citygml1.xml", "1.0", 4, 45 }, InfoCase{ "3880_5819.gml", "1.0", 3, 12 },
    InfoCase{ "delft.json", "CityJSON 2.0", 160, 4280 }),
  [](const ::testing::TestParamInfo<InfoCase>& info) { return TestNameOfFile(info.param.File); });

class BadFile : public ::testing::TestWithParam<const char*>
{};

TEST_P(BadFile, OneLineErrorNamingTheFileAndExitThree)
{
  const std::string path = std::string(URBANLENS_TEST_DATA_DIR) + "/bad/" + GetParam();
  Result r = Urbanlens("info '" + path + "'");
  EXPECT_EQ(r.Code, 3);
  EXPECT_TRUE(r.Out.empty()) << r.Out;
  ASSERT_FALSE(r.Err.empty());
  std::istringstream lines(r.Err);
  std::string line;
  while (std::getline(lines, line))
  {
    EXPECT_EQ(line.rfind("urbanlens: error: ", 0), 0u) << line;
    EXPECT_NE(line.find(path), std::string::npos) << line;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadFile,
  ::testing::Values("missing.gml", "empty.gml", "truncated.gml", "malformed.gml", "not_citygml.xml",
    "bad_polygons.gml", "corrupt.gml.gz", "truncated_gzip.gml.gz", "not_cityjson.json",
    "broken_json.json"),
  [](const ::testing::TestParamInfo<const char*>& info) { return TestNameOfFile(info.param); });

struct PanoramaCase
{
  const char* File;
  int Facades;
};

class PanoramaCli : public ::testing::TestWithParam<PanoramaCase>
{};

TEST_P(PanoramaCli, WritesPngAndExrAndReportsJson)
{
  const PanoramaCase& c = GetParam();
  // Named by file: two files with the same façade count run in parallel.
  const std::string png =
    std::string(URBANLENS_TEMP_DIR) + "/cli_" + TestNameOfFile(c.File) + ".png";
  const std::string exr =
    std::string(URBANLENS_TEMP_DIR) + "/cli_" + TestNameOfFile(c.File) + ".exr";
  std::remove(png.c_str());
  std::remove(exr.c_str());
  Result r = Urbanlens(
    "panorama " + Data(c.File) + " -o '" + png + "' --gbuffer '" + exr + "' --max-size 800 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  for (const char* key : { "building", "facades", "cameras", "width", "height", "pixel_size_m",
         "timings_ms", "outputs" })
    ASSERT_TRUE(v.isMember(key)) << key;
  EXPECT_EQ(v["facades"].asInt(), c.Facades);
  EXPECT_EQ(v["cameras"].asInt(), c.Facades);
  EXPECT_EQ(std::max(v["width"].asInt(), v["height"].asInt()), 800);
  // A missing key reads as null, i.e. 0: each must be there and positive.
  for (const char* key : { "synthesis", "readback", "render", "png", "exr", "total" })
  {
    ASSERT_TRUE(v["timings_ms"].isMember(key)) << key;
    EXPECT_GT(v["timings_ms"][key].asDouble(), 0.0) << key;
  }
  // Each stage lies within the whole (the EXR overlaps the PNG: no sum).
  const Json::Value& t = v["timings_ms"];
  EXPECT_LE(t["render"].asDouble(), t["total"].asDouble());
  EXPECT_LE(std::max(t["png"].asDouble(), t["exr"].asDouble()), t["total"].asDouble());
  EXPECT_TRUE(Exists(png));
  EXPECT_TRUE(Exists(exr));
  // A picture alone is drawn without the G-buffers: the same PNG, byte for byte.
  const std::string alone =
    std::string(URBANLENS_TEMP_DIR) + "/cli_" + TestNameOfFile(c.File) + "_alone.png";
  std::remove(alone.c_str());
  Result a = Urbanlens("panorama " + Data(c.File) + " -o '" + alone + "' --max-size 800");
  ASSERT_EQ(a.Code, 0) << a.Err;
  auto bytes = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const std::string withGBuffers = bytes(png);
  EXPECT_GT(withGBuffers.size(), 1000u);
  EXPECT_TRUE(bytes(alone) == withGBuffers) << "the PNG without --gbuffer differs";
}

INSTANTIATE_TEST_SUITE_P(Shipped, PanoramaCli,
  ::testing::Values(PanoramaCase{ "Building_LOD2-EPSG25832.gml", 4 },
    PanoramaCase{ "FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", 4 },
    PanoramaCase{ "CityGML_v2.gml", 8 },
    PanoramaCase{ "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml", 14 },
    PanoramaCase{ "LoD2_32_330_5731_1_NW.gml", 80 }),
  [](const ::testing::TestParamInfo<PanoramaCase>& info) {
    return TestNameOfFile(info.param.File);
  });

TEST(PanoramaCli, AllBuildingsOfTheBerlinDistrict)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_berlin_all";
  Result r = Urbanlens("panorama " + Data("berlin_open_data_sample_data.citygml") + " --all -o '" +
    dir + "' --max-size 512 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  ASSERT_TRUE(v.isArray());
  EXPECT_EQ(v.size(), 61u);
  int facades = 0;
  for (const Json::Value& b : v)
  {
    facades += b["facades"].asInt();
    EXPECT_TRUE(Exists(b["outputs"]["png"].asString())) << b["outputs"]["png"].asString();
  }
  EXPECT_EQ(facades, 793);

  // The layout (rows, the default) against the file itself: for every
  // building whose ground is one polygon, its courtyards are that
  // polygon's gml:interior rings, counted here in the CityGML text.
  std::ifstream in(std::string(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string gml = text.str();
  auto count = [](const std::string& s, const std::string& what) {
    int n = 0;
    for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1))
      ++n;
    return n;
  };
  int checked = 0, withCourtyards = 0;
  for (const Json::Value& b : v)
  {
    const std::string id = b["building"].asString();
    SCOPED_TRACE(id);
    ASSERT_EQ(b["layout"].asString(), "rows");
    // The rows partition the cameras in order; each names its ring.
    const Json::Value& rows = b["rows"];
    ASSERT_GE(rows.size(), 1u);
    int nextCamera = 0, lastY0 = 1 << 30;
    for (const Json::Value& row : rows)
    {
      EXPECT_EQ(row["first_camera"].asInt(), nextCamera);
      nextCamera = row["last_camera"].asInt() + 1;
      EXPECT_LT(row["y1"].asInt(), lastY0 + 1) << "rows from the top down";
      lastY0 = row["y0"].asInt();
    }
    EXPECT_EQ(nextCamera, b["cameras"].asInt());
    EXPECT_EQ(static_cast<int>(b["camera_places"].size()), b["cameras"].asInt());
    const Json::Value& rings = b["rings"];
    ASSERT_GE(rings.size(), 1u);
    EXPECT_EQ(rings[0]["kind"].asString(), "outer");
    int courtyards = 0, ringFacades = 0;
    for (const Json::Value& ring : rings)
    {
      courtyards += ring["kind"].asString() == "courtyard";
      ringFacades += ring["facades"].asInt();
      if (ring["kind"].asString() == "courtyard")
        EXPECT_EQ(ring["label"].asString(), "courtyard " + std::to_string(courtyards));
    }
    EXPECT_EQ(ringFacades, b["facades"].asInt());
    // The building's text in the file, and its ground polygons.
    const std::size_t start = gml.find("gml:id=\"" + id + "\"");
    ASSERT_NE(start, std::string::npos);
    const std::size_t end = gml.find("</bldg:Building>", start);
    std::string grounds;
    for (std::size_t g = gml.find("<bldg:GroundSurface", start); g < end;
         g = gml.find("<bldg:GroundSurface", g + 1))
      grounds += gml.substr(g, gml.find("</bldg:GroundSurface>", g) - g);
    if (count(grounds, "<gml:Polygon") != 1)
      continue;
    ++checked;
    EXPECT_EQ(courtyards, count(grounds, "<gml:interior"))
      << "courtyards against the ground polygon's inner rings";
    withCourtyards += courtyards > 0;
  }
  EXPECT_GE(checked, 20);
  EXPECT_EQ(withCourtyards, 3);
}

TEST(PanoramaCli, StripLayoutAndGeneralizedCameraPath)
{
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/cli_round80_generalized.png";
  Result strip = Urbanlens("panorama " + Data("LoD2_32_330_5731_1_NW.gml") + " -o '" + png +
    "' --max-size 800 --layout strip --json");
  ASSERT_EQ(strip.Code, 0) << strip.Err;
  Json::Value s = Parse(strip.Out);
  EXPECT_EQ(s["layout"].asString(), "strip");
  ASSERT_EQ(s["rows"].size(), 1u);
  EXPECT_EQ(s["rows"][0]["y0"].asInt(), 0);
  EXPECT_EQ(s["rows"][0]["y1"].asInt(), s["height"].asInt());
  EXPECT_EQ(s["cameras"].asInt(), 80);
  Result general = Urbanlens("panorama " + Data("LoD2_32_330_5731_1_NW.gml") + " -o '" + png +
    "' --max-size 800 --generalize 0.3 --json");
  ASSERT_EQ(general.Code, 0) << general.Err;
  Json::Value g = Parse(general.Out);
  EXPECT_EQ(g["cameras_before_generalize"].asInt(), 80);
  EXPECT_LT(g["cameras"].asInt(), 40);
  EXPECT_DOUBLE_EQ(g["generalize_m"].asDouble(), 0.3);
  EXPECT_NEAR(g["pixels_per_m"].asDouble() * g["pixel_size_m"].asDouble(), 1.0, 1e-9);
  int covered = 0;
  for (const Json::Value& c : g["camera_places"])
    covered += c["facades"].asInt();
  EXPECT_EQ(covered, 80) << "every façade under one camera";
  // info reports the same camera path per building, without rendering.
  Result info = Urbanlens(
    "info " + Data("LoD2_32_330_5731_1_NW.gml") + " --generalize 0.3 --max-size 800 --json");
  ASSERT_EQ(info.Code, 0) << info.Err;
  const Json::Value path = Parse(info.Out)["buildings"][0]["camera_path"];
  EXPECT_EQ(path["cameras_before"].asInt(), 80);
  EXPECT_EQ(path["cameras"].asInt(), g["cameras"].asInt());
  EXPECT_DOUBLE_EQ(path["pixels_per_m"].asDouble(), g["pixels_per_m"].asDouble());
  for (const char* bad : { "--generalize -1", "--layout spiral", "--aspect 0" })
  {
    Result r = Urbanlens("panorama " + Data("CityGML_v2.gml") + " " + bad + " -o /dev/null");
    EXPECT_EQ(r.Code, 2) << bad;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
  }
}

TEST(PanoramaCli, AllBuildingsOfTheCityGML3Grid)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_v3_all";
  Result r = Urbanlens(
    "panorama " + Data("lod2_buildings_v3.gml") + " --all -o '" + dir + "' --max-size 256 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_EQ(Parse(r.Out).size(), 100u);
}

TEST(PanoramaCli, UnknownBuildingListsValidIds)
{
  Result r = Urbanlens(
    "panorama " + Data("berlin_open_data_sample_data.citygml") + " --building nope -o /dev/null");
  EXPECT_EQ(r.Code, 3);
  // The reader says it (only the asked building and its neighbours are read).
  EXPECT_NE(r.Err.find("no building or building part with gml:id 'nope' (61 buildings; e.g. BLDG_"),
    std::string::npos)
    << r.Err;
}

TEST(PanoramaCli, DistrictNeedsABuildingChoice)
{
  Result r = Urbanlens("panorama " + Data("berlin_open_data_sample_data.citygml"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(
    r.Err.find("has 61 buildings; choose one with --building ID or use --all"), std::string::npos)
    << r.Err;
}

TEST(PanoramaCli, BadSizesAreRejectedAndNothingIsWritten)
{
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/cli_bad_size.png";
  std::remove(png.c_str());
  Result zero = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --max-size 0 -o '" + png + "'");
  EXPECT_EQ(zero.Code, 2);
  EXPECT_NE(zero.Err.find("--max-size: Value 0 not in range 1 to 1000000"), std::string::npos)
    << zero.Err;
  // Beyond one render target the panorama is tiled (PanoramaCli.BeyondOneRenderTarget...);
  // beyond a million pixels a side it is refused before anything is read.
  Result huge =
    Urbanlens("panorama " + Data("CityGML_v2.gml") + " --max-size 2000000 -o '" + png + "'");
  EXPECT_EQ(huge.Code, 2);
  // The message gives the real limit (it once said "a positive whole number").
  EXPECT_NE(huge.Err.find("not in range 1 to 1000000"), std::string::npos) << huge.Err;
  Result tile = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --tile 8x4096 -o '" + png + "'");
  EXPECT_EQ(tile.Code, 2);
  EXPECT_NE(tile.Err.find("--tile: must be WIDTHxHEIGHT, each 16 to 16384 pixels, not '8x4096'"),
    std::string::npos)
    << tile.Err;
  Result vti =
    Urbanlens("panorama " + Data("CityGML_v2.gml") + " --tile 64x64 -o '" + png + ".vti'");
  EXPECT_EQ(vti.Code, 2);
  EXPECT_NE(
    vti.Err.find("a tiled panorama is written as PNG and OpenEXR, not .vti"), std::string::npos)
    << vti.Err;
  EXPECT_FALSE(Exists(png)) << "no output after a failure";
  EXPECT_FALSE(Exists(png + ".vti"));
  Result near = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --near -1 -o '" + png + "'");
  EXPECT_EQ(near.Code, 2);
  EXPECT_FALSE(Exists(png));
}

// Outputs are judged before the model is read (a missing model would be exit
// 3): two options naming one file would leave one of them, an EXR under
// another extension would be a file no viewer opens by its name.
TEST(PanoramaCli, OutputsThatCollideOrHaveTheWrongFormatAreRefusedBeforeReading)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_outputs";
  ::mkdir(dir.c_str(), 0755);
  const std::string missing = "'" + dir + "/no_such_model.gml'";
  struct Case
  {
    std::string Args, Says;
  };
  const Case cases[] = {
    { "-o '" + dir + "/same.png' --gbuffer '" + dir + "/same.png'",
      "-o and --gbuffer both name '" + dir + "/same.png'" },
    // One file however it is spelt.
    { "-o '" + dir + "/same.png' --gbuffer '" + dir + "/../cli_outputs/./same.png'", "both name" },
    { "-o '" + dir + "/a.png' --gbuffer '" + dir + "/x.tif'",
      dir + "/x.tif: unknown output format '.tif' for --gbuffer (give OUT.exr)" },
    { "-o '" + dir + "/a.png' --gbuffer '" + dir + "/x'", "no file extension for --gbuffer" },
    { "-o '" + dir + "/a.png' --gbuffer '" + dir + "/tdir/'", "tdir/: is a folder" },
    { "-o '" + dir + "' --gbuffer '" + dir + "/a.exr'", dir + ": is a folder; -o names a file" },
    { "-o '" + dir + "/a.jpg'", "unknown output format '.jpg' for -o (give OUT.png or OUT.vti)" },
  };
  for (const Case& c : cases)
  {
    const Result r = Urbanlens("panorama " + missing + " " + c.Args);
    EXPECT_EQ(r.Code, 2) << c.Args << "\n" << r.Err;
    EXPECT_NE(r.Err.find(c.Says), std::string::npos) << c.Args << "\n" << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
  }
  // A real model: still refused, and nothing is written under either name.
  const Result same = Urbanlens("panorama " + Data("CityGML_v2.gml") + " -o '" + dir +
    "/same.png' --gbuffer '" + dir + "/same.png'");
  EXPECT_EQ(same.Code, 2) << same.Err;
  const Result tif = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " -o '" + dir + "/a.png' --gbuffer '" + dir + "/x.tif'");
  EXPECT_EQ(tif.Code, 2) << tif.Err;
  for (const char* f : { "/same.png", "/a.png", "/x.tif" })
    EXPECT_FALSE(Exists(dir + f)) << f;
}

// A writer's error names the file the user gave, not the temporary it was
// written to first (once "/proc/a.exr.part123.exr.part123").
TEST(PanoramaCli, WriteErrorsNameTheGivenPathNotATemporary)
{
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/cli_unwritable_exr.png";
  std::remove(png.c_str());
  const Result r =
    Urbanlens("panorama " + Data("CityGML_v2.gml") + " -o '" + png + "' --gbuffer /proc/a.exr");
  EXPECT_EQ(r.Code, 4) << r.Err;
  EXPECT_EQ(r.Err.rfind("urbanlens: error: /proc/a.exr: cannot write OpenEXR", 0), 0u) << r.Err;
  EXPECT_EQ(r.Err.find(".part"), std::string::npos) << r.Err;
  EXPECT_FALSE(Exists(png)) << "the PNG and the EXR are one set";
  const Result solar = Urbanlens("solar " + Data("CityGML_v2.gml") + " -o /proc/s1");
  EXPECT_EQ(solar.Code, 4) << solar.Err;
  EXPECT_NE(solar.Err.find("/proc/s1/"), std::string::npos) << solar.Err;
  EXPECT_EQ(solar.Err.find(".part"), std::string::npos) << solar.Err;
}

// --style and its parameters: a bad name or value is a usage error naming
// it; a style changes the picture and is timed in the JSON report.
TEST(PanoramaCli, StyleOptions)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR);
  Result bad = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --style toon -o /dev/null");
  EXPECT_EQ(bad.Code, 2);
  EXPECT_NE(bad.Err.find("--style: toon not in {none,edges,xdog}"), std::string::npos) << bad.Err;
  Result angle = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " --style edges --edge-angle 200 -o /dev/null");
  EXPECT_EQ(angle.Code, 2);
  EXPECT_NE(angle.Err.find("--edge-angle: Value 200 not in range 0.000000 to 180.000000"),
    std::string::npos)
    << angle.Err;
  Result missing = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --xdog-sigma");
  EXPECT_EQ(missing.Code, 2);
  EXPECT_NE(missing.Err.find("--xdog-sigma: 1 required"), std::string::npos) << missing.Err;
  auto run = [&](const std::string& style, Json::Value& report) {
    const std::string png = dir + "/cli_style_" + style + ".png";
    std::remove(png.c_str());
    // Each style with its own parameter: another style's is refused (BadCommandLines...).
    const std::string parameter = style == "edges" ? " --edge-depth 0.3"
      : style == "xdog"                            ? " --xdog-p 18"
                                                   : "";
    Result r = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --max-size 400 --json --style " +
      style + parameter + " -o '" + png + "'");
    EXPECT_EQ(r.Code, 0) << r.Err;
    Json::CharReaderBuilder builder;
    std::string errors;
    std::istringstream in(r.Out);
    EXPECT_TRUE(Json::parseFromStream(builder, in, &report, &errors)) << errors << r.Out;
    std::ifstream file(png, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), {});
  };
  Json::Value none, edges, xdog;
  const std::string plain = run("none", none), edged = run("edges", edges),
                    xdogged = run("xdog", xdog);
  ASSERT_FALSE(plain.empty());
  EXPECT_NE(plain, edged);
  EXPECT_NE(plain, xdogged);
  EXPECT_NE(edged, xdogged);
  EXPECT_EQ(none["timings_ms"]["stylization"].asDouble(), 0.0);
  EXPECT_GT(edges["timings_ms"]["stylization"].asDouble(), 0.0);
  EXPECT_GT(xdog["timings_ms"]["stylization"].asDouble(), 0.0);
  // The LoD3 house's windows lie in their walls' planes: only the surface
  // edges outline them, and --no-surface-edges leaves them out.
  auto lod3 = [&](const std::string& flag) {
    const std::string png = dir + "/cli_style_lod3" + (flag.empty() ? "" : "_nosurf") + ".png";
    Result r = Urbanlens("panorama " + Data("Building_LOD3-EPSG25832.gml") +
      " --max-size 600 --style edges " + flag + " -o '" + png + "'");
    EXPECT_EQ(r.Code, 0) << r.Err;
    std::ifstream file(png, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(file), {});
  };
  const std::string withSurfaces = lod3(""), without = lod3("--no-surface-edges");
  ASSERT_FALSE(withSurfaces.empty());
  EXPECT_NE(withSurfaces, without);
}

// --exr-layers and --exr-compression: bad names are usage errors; fewer
// layers make a smaller file (uncompressed: 4 of the 40 bytes a pixel:
// half colour, float position, normal and depth, uint camera id).
TEST(PanoramaCli, ExrLayersAndCompression)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR);
  Result bad = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " --gbuffer x.exr --exr-compression dwaa -o /dev/null");
  EXPECT_EQ(bad.Code, 2);
  EXPECT_NE(
    bad.Err.find("--exr-compression: dwaa not in {none,rle,zips,zip,piz}"), std::string::npos)
    << bad.Err;
  Result layer = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " --gbuffer x.exr --exr-layers depth,rgb -o /dev/null");
  EXPECT_EQ(layer.Code, 2);
  EXPECT_NE(layer.Err.find("not 'depth,rgb'"), std::string::npos) << layer.Err;
  auto size = [&](const std::string& options) {
    const std::string exr = dir + "/cli_layers.exr";
    std::remove(exr.c_str());
    Result r =
      Urbanlens("panorama " + Data("CityGML_v2.gml") + " --max-size 400 --exr-compression none " +
        options + " --gbuffer '" + exr + "' -o '" + dir + "/cli_layers.png'");
    EXPECT_EQ(r.Code, 0) << r.Err;
    struct stat st;
    return ::stat(exr.c_str(), &st) == 0 ? static_cast<double>(st.st_size) : 0.0;
  };
  const double all = size(""), depth = size("--exr-layers depth");
  ASSERT_GT(depth, 0);
  // 4 / 40 plus the header and line offsets, which weigh on a small image.
  EXPECT_GT(depth / all, 4.0 / 40.0);
  EXPECT_LT(depth / all, 0.15);
}

// Beyond 16384 px (the least render target OpenGL 4.5 allows; llvmpipe's
// limit) the panorama is made in tiles: the PNG has the full size, the
// OpenEXR is tiled, the report counts the tiles. Rendered whole it fails
// (GL_MAX_TEXTURE_SIZE), so this passes only through the tiles.
TEST(PanoramaCli, BeyondOneRenderTargetItIsWrittenInTiles)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR);
  const std::string png = dir + "/cli_tiled.png", exr = dir + "/cli_tiled.exr";
  std::remove(png.c_str());
  std::remove(exr.c_str());
  Result r = Urbanlens("panorama " + Data("berlin_open_data_sample_data.citygml") +
    " --building BLDG_0003000f001c079c --layout strip --max-size 20000 --exr-layers color,camera "
    "--json -o '" +
    png + "' --gbuffer '" + exr + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value report = Parse(r.Out);
  EXPECT_EQ(report["width"].asInt(), 20000);
  const int height = report["height"].asInt();
  EXPECT_GT(height, 256);
  EXPECT_EQ(report["tiles"].asInt(), 5 * ((height + 255) / 256)); // 4096 x 256 tiles
  // The PNG's own header (IHDR: width and height, big-endian, at byte 16).
  std::ifstream in(png, std::ios::binary);
  std::vector<unsigned char> head(24);
  ASSERT_TRUE(in.read(reinterpret_cast<char*>(head.data()), 24));
  auto be = [&](int at) {
    return (head[at] << 24) | (head[at + 1] << 16) | (head[at + 2] << 8) | head[at + 3];
  };
  EXPECT_EQ(be(16), 20000);
  EXPECT_EQ(be(20), height);
  // OpenEXR's version field: bit 9 (0x200) is set for a single-part tiled file.
  std::ifstream e(exr, std::ios::binary);
  unsigned char magic[8];
  ASSERT_TRUE(e.read(reinterpret_cast<char*>(magic), 8));
  EXPECT_EQ(magic[0], 0x76);
  EXPECT_EQ(magic[1], 0x2f);
  EXPECT_NE(magic[5] & 0x02, 0) << "a tiled OpenEXR";
  std::remove(png.c_str());
  std::remove(exr.c_str());
}

TEST(PanoramaCli, BuildingWithoutWallsIsAClearError)
{
  Result r =
    Urbanlens("panorama '" + std::string(URBANLENS_TEST_DATA_DIR) + "/roof_only.gml' -o /dev/null");
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("has no walls"), std::string::npos) << r.Err;
}

TEST(SolarCli, RastersThenAThematicPanorama)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_solar_gk";
  Result r =
    Urbanlens("solar " + Data("CityGML_v2.gml") + " --resolution 1 -o '" + dir + "' --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  EXPECT_EQ(v["facades"].asInt(), 8);
  EXPECT_GT(v["maximum_kwh_m2"].asDouble(), 500);
  EXPECT_LT(v["maximum_kwh_m2"].asDouble(), 2000)
    << "clear-sky direct irradiation on a wall at 48 N";
  ASSERT_TRUE(Exists(dir + "/index.json"));
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/cli_thematic.png";
  Result p = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --thematic '" + dir +
    "/index.json' --colormap viridis --range 0 1 --max-size 400 -o '" + png + "'");
  EXPECT_EQ(p.Code, 0) << p.Err;
  EXPECT_TRUE(Exists(png));
}

TEST(SolarCli, BadThematicInputsAreClearErrors)
{
  Result cm = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " --thematic x.json --colormap rainbow -o /dev/null");
  EXPECT_EQ(cm.Code, 2);
  EXPECT_NE(
    cm.Err.find("--colormap: rainbow not in {viridis,inferno,plasma,magma,cividis,coolwarm,grey}"),
    std::string::npos)
    << cm.Err;
  Result idx = Urbanlens("panorama " + Data("CityGML_v2.gml") + " --thematic '" +
    std::string(URBANLENS_DATA_DIR) + "/CityGML_v2.gml' -o /dev/null");
  EXPECT_EQ(idx.Code, 3);
  EXPECT_NE(idx.Err.find("not a raster index"), std::string::npos) << idx.Err;
  Result res = Urbanlens("solar " + Data("CityGML_v2.gml") + " --resolution 0 -o '" +
    std::string(URBANLENS_TEMP_DIR) + "/x'");
  EXPECT_EQ(res.Code, 2);
}

TEST(PanoramaCli, WithoutDisplayItSaysSoInOneLine)
{
  Result r = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " -o /dev/null", "env -u DISPLAY URBANLENS_NO_XVFB=1");
  EXPECT_EQ(r.Code, 4);
  EXPECT_NE(r.Err.find("no X display"), std::string::npos) << r.Err;
  EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
}

TEST(PanoramaCli, WithoutDisplayItStartsXvfbItself)
{
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/cli_xvfb.png";
  std::remove(png.c_str());
  Result r = Urbanlens(
    "panorama " + Data("CityGML_v2.gml") + " --max-size 300 -o '" + png + "'", "env -u DISPLAY");
  EXPECT_EQ(r.Code, 0) << r.Err;
  EXPECT_TRUE(Exists(png));
}

#ifdef URBANLENS_HAVE_BENCH
// The benchmark as scripts read it: one row, every key of issue 4, sane
// figures (a stock render per façade costs more than the one panorama).
TEST(BenchCli, OneRowAsJson)
{
  const std::string md = std::string(URBANLENS_TEMP_DIR) + "/bench_one_row.md";
  std::remove(md.c_str());
  Result r = Urbanlens("bench --quick --only 'SIG3D' --repeat 1 --json --markdown '" + md + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  // The Markdown names the command that made it, not one that would
  // overwrite the committed Documentation/benchmarks.md.
  std::ifstream mdIn(md);
  std::string header;
  std::getline(mdIn, header);
  std::getline(mdIn, header);
  std::getline(mdIn, header);
  EXPECT_EQ(header.rfind("Produced by `./build/bin/urbanlens bench --quick --only 'SIG3D' "
                         "--repeat 1 --json --markdown " +
                md + "` on ",
              0),
    0u)
    << header;
  Json::Value rows;
  Json::CharReaderBuilder builder;
  std::string errors;
  const std::string json = r.Out.substr(r.Out.find('['));
  std::istringstream jsonIn(json);
  ASSERT_TRUE(Json::parseFromStream(builder, jsonIn, &rows, &errors)) << errors;
  ASSERT_EQ(rows.size(), 1u) << r.Out;
  const Json::Value& row = rows[0];
  for (const char* key :
    { "model", "vertices", "cameras", "pixels", "synthesis_ms", "stylization_ms",
      "stylization_xdog_ms", "readback_ms", "total_ms", "stock_ms", "single_ms" })
    EXPECT_TRUE(row.isMember(key)) << key;
  EXPECT_EQ(row["model"].asString(), "SIG3D house");
  EXPECT_EQ(row["cameras"].asInt(), 4);
  EXPECT_GT(row["pixels"].asDouble(), 1e6);
  EXPECT_GT(row["synthesis_ms"].asDouble(), 0);
  EXPECT_GT(row["readback_ms"].asDouble(), 0);
  EXPECT_GT(row["stylization_ms"].asDouble(), 0);
  EXPECT_GT(row["stylization_xdog_ms"].asDouble(), 0);
  EXPECT_GE(row["total_ms"].asDouble(), row["synthesis_ms"].asDouble());
  // Which of the two is faster is the benchmark's finding, not a test's.
  EXPECT_GT(row["stock_ms"].asDouble(), 0);
  EXPECT_GT(row["covered"].asDouble(), 0.5);
}

// An --only that no row has once gave exit 0 and empty tables, then was
// refused only after the models were read (seconds); it is refused before
// any work: the error is all that stderr holds, nothing is written.
TEST(BenchCli, OnlyMatchingNoRowIsAUsageError)
{
  const std::string md = std::string(URBANLENS_TEMP_DIR) + "/bench_no_row.md";
  std::remove(md.c_str());
  Result r = Urbanlens("bench --quick --repeat 1 --only NoSuchModel --markdown '" + md + "'");
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_NE(
    r.Err.find("urbanlens: error: bench: --only 'NoSuchModel' matches no row"), std::string::npos)
    << r.Err;
  EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
  EXPECT_TRUE(r.Out.empty()) << r.Out;
  EXPECT_FALSE(Exists(md));
  // A row of the full run only (the big file) is none of a --quick run's.
  r = Urbanlens("bench --quick --repeat 1 --only big");
  EXPECT_EQ(r.Code, 2) << r.Err;
  EXPECT_EQ(r.Err.rfind("urbanlens: error: bench: --only 'big' matches no row", 0), 0u) << r.Err;
}

TEST(BenchCli, UnknownArgumentIsAUsageError)
{
  Result r = Urbanlens("bench --fast");
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("unexpected argument '--fast'"), std::string::npos) << r.Err;
}
#else
// Built with URBANLENS_BUILD_BENCHMARKS=OFF: the command is there to say so,
// whatever options follow it.
TEST(BenchCli, ThisBuildHasNoBench)
{
  for (const std::string command : { "bench", "bench-read" })
    for (const std::string args : { "", " --quick --json", " urbanlens x.gml" })
    {
      const Result r = Urbanlens(command + args);
      EXPECT_EQ(r.Code, 2) << command + args;
      EXPECT_EQ(r.Err.rfind("urbanlens: error: " + command +
                    ": this build has no bench (configured with URBANLENS_BUILD_BENCHMARKS=OFF)",
                  0),
        0u)
        << r.Err;
      EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
      EXPECT_TRUE(r.Out.empty()) << r.Out;
    }
}
#endif

std::string TestData(const std::string& f)
{
  return "'" + std::string(URBANLENS_TEST_DATA_DIR) + "/" + f + "'";
}

TEST(ReaderCli, DegreesThatAreMetresNeitherCrashNorMisplace)
{
  // EPSG:4326 declared, Gauss-Krueger metres written: once SIGFPE in CGAL.
  Result info = Urbanlens("info --json " + TestData("geographic_metres.gml"));
  ASSERT_EQ(info.Code, 0) << info.Err;
  EXPECT_NE(info.Err.find("urbanlens: warning: "), std::string::npos);
  EXPECT_NE(info.Err.find("cannot be degrees of the geographic CRS EPSG:4326"), std::string::npos)
    << info.Err;
  Json::Value v = Parse(info.Out);
  EXPECT_NEAR(v["buildings"][0]["footprint_area"].asDouble(), 200.0, 0.01);
  const std::string png = std::string(URBANLENS_TEMP_DIR) + "/degrees_metres.png";
  Result pano = Urbanlens("panorama " + TestData("geographic_metres.gml") + " -o '" + png + "'");
  EXPECT_EQ(pano.Code, 0) << pano.Err;
  EXPECT_TRUE(Exists(png));
}

TEST(ReaderCli, LodOptionAndTheLodOfEachBuilding)
{
  Result r = Urbanlens("info --json " + Data("Building_LOD3-EPSG25832.gml"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value b = Parse(r.Out)["buildings"][0];
  EXPECT_EQ(b["lod"].asInt(), 3);
  EXPECT_EQ(b["surfaces"]["window"].asInt(), 2);
  EXPECT_EQ(b["surfaces"]["door"].asInt(), 1);
  r = Urbanlens("info --json --lod 1 " + Data("Potsdam_LoD1.gml"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  for (const Json::Value& p : Parse(r.Out)["buildings"])
  {
    EXPECT_EQ(p["lod"].asInt(), 1);
    EXPECT_TRUE(p["surfaces_derived"].asBool());
  }
  // Nothing usable in the requested LoD: exit 3, and it says why.
  r = Urbanlens("info --lod 2 " + Data("Potsdam_LoD1.gml"));
  EXPECT_EQ(r.Code, 3);
  EXPECT_NE(r.Err.find("none of its 97 buildings has usable LoD2 geometry"), std::string::npos)
    << r.Err;
  r = Urbanlens("info --lod 7 " + Data("Potsdam_LoD1.gml"));
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("--lod must be 0, 1, 2, 3 or 4"), std::string::npos) << r.Err;
}

TEST(ReaderCli, FeetAreMetresInTheLocalFrame)
{
  Result r = Urbanlens("info --json " + TestData("us_feet.gml"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  // 1 US survey foot = 1200/3937 m; the box is 10 x 20 x 5 m (file comment).
  EXPECT_NEAR(v["crs"]["unit_factor"].asDouble(), 1200.0 / 3937.0, 1e-12);
  EXPECT_NEAR(v["buildings"][0]["footprint_area"].asDouble(), 200.0, 0.01);
  EXPECT_NEAR(v["buildings"][0]["height"].asDouble(), 5.0, 0.001);
}

TEST(ReaderCli, CrsOptionOverridesTheFile)
{
  Result r = Urbanlens("info --json --crs CH1903 " + Data("zurich-lod2-citygml1.xml"));
  ASSERT_EQ(r.Code, 0) << r.Err;
  Json::Value v = Parse(r.Out);
  EXPECT_EQ(v["crs"]["epsg"].asInt(), 21781);
  // Zurich's old town: about 47.37 N, 8.54 E.
  EXPECT_NEAR(v["origin"]["lat"].asDouble(), 47.37, 0.02);
  EXPECT_NEAR(v["origin"]["lon"].asDouble(), 8.54, 0.02);
  r = Urbanlens("info --crs EPSG:99999999 " + Data("zurich-lod2-citygml1.xml"));
  EXPECT_EQ(r.Code, 2);
  EXPECT_NE(r.Err.find("--crs 'EPSG:99999999' is not a CRS PROJ knows"), std::string::npos)
    << r.Err;
}
}

// Every command answers --help on stdout with exit 0, naming every option it
// takes (the options are declared once, in the command's own file).
TEST(Cli, EveryCommandHasHelp)
{
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
    { "info", { "--building", "--facades", "--json", "--keep-going", "--lod", "--crs" } },
    { "panorama",
      { "--building", "--all", "--output", "--gbuffer", "--max-size", "--near", "--far",
        "--thematic", "--thematic-array", "--panorama-raster", "--colormap", "--range", "--json",
        "--keep-going", "--lod", "--crs" } },
    { "solar",
      { "--building", "--resolution", "--step", "--no-shadows", "--output", "--json", "--lod",
        "--crs" } },
    { "city",
      { "--focus", "--focus-point", "--landmark", "--landmarks", "--metric", "--zones",
        "--rank-zones", "--composition", "--multi-focus", "--size", "--view", "--zone-view",
        "--no-lines", "--feature-angle", "--output", "--json", "--keep-going", "--lod", "--crs" } },
    { "export", { "--output", "--building", "--keep-going", "--lod", "--crs" } },
#ifdef URBANLENS_HAVE_BENCH
    { "bench", { "--quick", "--repeat", "--only", "--ours-only", "--json", "--markdown" } },
#endif
  };
  const Result top = Urbanlens("--help");
  ASSERT_EQ(top.Code, 0) << top.Err;
  for (const auto& command : commands)
  {
    EXPECT_NE(top.Out.find("\n  " + command.first + " "), std::string::npos)
      << command.first << " not in\n"
      << top.Out;
    for (const std::string& flag : { std::string("--help"), std::string("-h") })
    {
      const Result r = Urbanlens(command.first + " " + flag);
      EXPECT_EQ(r.Code, 0) << command.first << " " << flag << ": " << r.Err;
      EXPECT_TRUE(r.Err.empty()) << r.Err;
      EXPECT_NE(r.Out.find("Usage: urbanlens " + command.first), std::string::npos) << r.Out;
      for (const std::string& option : command.second)
        EXPECT_NE(r.Out.find(option), std::string::npos)
          << command.first << " --help lacks " << option;
    }
  }
}

TEST(Cli, VersionIsTheProjectVersion)
{
  const Result r = Urbanlens("--version");
  EXPECT_EQ(r.Code, 0) << r.Err;
  EXPECT_EQ(r.Out.substr(0, r.Out.find('\n') + 1),
    std::string("urbanlens ") + URBANLENS_PROJECT_VERSION + "\n");
}

// bin/urbanlens is a launcher: the program it starts gets huge pages for
// its big malloc blocks where the kernel gives them to advised memory, and
// the program started directly, or with URBANLENS_HUGE_PAGES=0, does not.
// The program's report is the kernel's own account of a touched block.
TEST(Cli, TheLauncherGivesTheProgramHugePages)
{
  const std::string kernel = vtkUrbanLensHugePages::KernelSetting();
  auto reported = [](const Result& r) {
    const std::string key = "memory: huge pages for large allocations: ";
    const auto at = r.Out.find(key);
    return at == std::string::npos
      ? std::string("(none)")
      : r.Out.substr(at + key.size(), r.Out.find(' ', at + key.size()) - at - key.size());
  };
#if URBANLENS_UNDER_ASAN
  // The sanitizer's allocator maps its own memory: glibc's tunable is not its.
  const bool launched = kernel == "always";
#else
  const bool launched = kernel == "always" || kernel == "madvise";
#endif
  const Result viaLauncher = Urbanlens("--version", "env -u GLIBC_TUNABLES");
  ASSERT_EQ(viaLauncher.Code, 0) << viaLauncher.Err;
  EXPECT_EQ(reported(viaLauncher), launched ? "on" : "off") << viaLauncher.Out;
  const Result optedOut = Urbanlens("--version", "env -u GLIBC_TUNABLES URBANLENS_HUGE_PAGES=0");
  EXPECT_EQ(reported(optedOut), kernel == "always" ? "on" : "off") << optedOut.Out;
  // The program itself, without the launcher.
  const std::string out = std::string(URBANLENS_TEMP_DIR) + "/program-version.out";
  const int code = std::system(
    ("env -u GLIBC_TUNABLES '" + std::string(URBANLENS_PROGRAM) + "' --version > '" + out + "'")
      .c_str());
  ASSERT_EQ(code, 0);
  std::ifstream in(out);
  const Result direct{ 0, std::string(std::istreambuf_iterator<char>(in), {}), "" };
  EXPECT_EQ(reported(direct), kernel == "always" ? "on" : "off") << direct.Out;
}

// Unknown options, values missing and unknown commands: one line, exit 2.
TEST(Cli, BadCommandLinesAreUsageErrors)
{
  const std::string model = Data("CityGML_v2.gml");
  struct Case
  {
    std::string Args, Says;
  };
  for (const Case& c :
    {
      Case{ "info " + model + " --bogus", "unexpected argument '--bogus'" },
      Case{ "panorama " + model + " --bogus 3", "unexpected argument '--bogus'" },
      Case{ "solar " + model + " -o x --frobnicate", "unexpected argument '--frobnicate'" },
      Case{ "export " + model + " -o x.vtp extra.gml", "unexpected argument 'extra.gml'" },
      Case{ "export " + model, "--output is required" },
      Case{ "panorama " + model + " --max-size", "--max-size" },
      Case{ "panorama " + model + " --range 1", "--range" },
      Case{ "frobnicate", "unknown command 'frobnicate'" },
      // Options that would be ignored silently, and values once taken as 1.
      Case{ "info " + model + " --max-size 100", "--max-size requires --generalize" },
      Case{ "panorama " + model + " --edge-depth 0.3",
        "--edge-depth applies to --style edges only (the style is none)" },
      Case{ "panorama " + model + " --style xdog --edge-angle 20",
        "--edge-angle applies to --style edges only (the style is xdog)" },
      Case{ "panorama " + model + " --style edges --xdog-k 2", "--xdog-k applies to --style xdog" },
      Case{ "panorama " + model + " --no-surface-edges", "--no-surface-edges applies" },
      Case{ "panorama " + model + " --exr-layers color", "--exr-layers requires --gbuffer" },
      Case{
        "panorama " + model + " --exr-compression zip", "--exr-compression requires --gbuffer" },
      Case{ "panorama " + model + " --colormap magma", "--colormap colours a thematic value" },
      Case{ "panorama " + model + " --range 0 1", "--range colours a thematic value" },
      Case{ "panorama " + model + " --building X --all", "--building excludes --all" },
      Case{ "panorama " + model + " --thematic a.json --thematic-array H",
        "--thematic excludes --thematic-array" },
      Case{ "panorama " + model + " --thematic-array H --colormap rainbow",
        "{viridis,inferno,plasma,magma,cividis,coolwarm,grey}" },
#ifdef URBANLENS_HAVE_BENCH
      Case{ "bench --repeat abc", "--repeat: Value abc not in range 1 to 1000" },
      Case{ "bench --repeat 0", "--repeat: Value 0 not in range" },
      Case{ "bench --repeat -3", "--repeat: Value -3 not in range" },
      Case{ "bench --markdown bench.txt", "unknown output format '.txt' for --markdown" },
#endif
    })
  {
    const Result r = Urbanlens(c.Args);
    EXPECT_EQ(r.Code, 2) << c.Args << "\n" << r.Err;
    EXPECT_NE(r.Err.find(c.Says), std::string::npos) << c.Args << "\n" << r.Err;
    EXPECT_EQ(r.Err.rfind("urbanlens: error: ", 0), 0u) << r.Err;
    EXPECT_EQ(std::count(r.Err.begin(), r.Err.end(), '\n'), 1) << r.Err;
  }
}

// --progress json: one object a line on stderr. Every stage's fractions rise
// to 1, and the batch counts each building once, in order, with its id (the
// ids and their number from the --json report on stdout).
TEST(ProgressCli, JsonLinesForEveryStageAndEveryBuilding)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_progress_all";
  const Result r = Urbanlens("panorama " + Data("berlin_open_data_sample_data.citygml") +
    " --all -o '" + dir + "' --max-size 64 --json --progress json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value report = Parse(r.Out);
  ASSERT_EQ(report.size(), 61u);
  std::map<std::string, std::vector<double>> fractions;
  std::vector<std::string> items;
  std::istringstream lines(r.Err);
  std::string line;
  while (std::getline(lines, line))
  {
    ASSERT_EQ(line.find('\r'), std::string::npos) << "a bar on a pipe: " << line;
    if (line.rfind("urbanlens: ", 0) == 0)
      continue; // warnings of the reader
    ASSERT_EQ(line.rfind("{", 0), 0u) << line;
    const Json::Value v = Parse(line);
    const double f = v["fraction"].asDouble();
    EXPECT_GE(f, 0.0) << line;
    EXPECT_LE(f, 1.0) << line;
    EXPECT_TRUE(v["elapsed_s"].isNumeric()) << line;
    fractions[v["stage"].asString()].push_back(f);
    if (v["stage"].asString() == "panorama")
    {
      items.push_back(v["item"].asString());
      EXPECT_EQ(v["done"].asInt(), static_cast<int>(items.size())) << line;
      EXPECT_EQ(v["total"].asInt(), 61) << line;
    }
  }
  for (const char* stage : { "read", "facades", "panorama" })
  {
    const std::vector<double>& f = fractions[stage];
    // Steps between the ends: a stage that reports only 0 and 1 is no progress.
    EXPECT_GE(std::count_if(f.begin(), f.end(), [](double x) { return x > 0 && x < 1; }), 3)
      << stage;
    EXPECT_TRUE(std::is_sorted(f.begin(), f.end())) << stage;
    ASSERT_FALSE(f.empty()) << stage;
    EXPECT_EQ(f.back(), 1.0) << stage;
  }
  ASSERT_EQ(items.size(), 61u);
  for (Json::ArrayIndex b = 0; b < report.size(); ++b)
    EXPECT_EQ(items[b], report[b]["building"].asString()) << b;
}

TEST(ProgressCli, SolarReportsItsFacades)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_progress_solar";
  const Result r =
    Urbanlens("solar " + Data("CityGML_v2.gml") + " --step 240 -o '" + dir + "' --progress json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  std::vector<double> solar;
  std::istringstream lines(r.Err);
  std::string line;
  while (std::getline(lines, line))
    if (line.rfind("{", 0) == 0 && Parse(line)["stage"].asString() == "solar")
      solar.push_back(Parse(line)["fraction"].asDouble());
  EXPECT_GE(std::count_if(solar.begin(), solar.end(), [](double x) { return x > 0 && x < 1; }), 3)
    << r.Err;
  ASSERT_FALSE(solar.empty()) << r.Err;
  EXPECT_TRUE(std::is_sorted(solar.begin(), solar.end()));
  EXPECT_EQ(solar.back(), 1.0);
  const Result bad =
    Urbanlens("solar " + Data("CityGML_v2.gml") + " -o '" + dir + "' --progress loud");
  EXPECT_EQ(bad.Code, 2);
  EXPECT_NE(bad.Err.find("--progress is auto, bar, json or none, not 'loud'"), std::string::npos)
    << bad.Err;
}

// The bar (count and ETA) is drawn only when stderr is a terminal: a pseudo
// terminal from script(1) gets it, a pipe gets none.
TEST(ProgressCli, BarOnlyOnATerminal)
{
  const std::string dir = std::string(URBANLENS_TEMP_DIR) + "/cli_progress_bar";
  const std::string args =
    "panorama " + Data("lod2_buildings_v3.gml") + " --all -o '" + dir + "' --max-size 64";
  const Result piped = Urbanlens(args);
  ASSERT_EQ(piped.Code, 0) << piped.Err;
  EXPECT_EQ(piped.Err.find('\r'), std::string::npos) << piped.Err;
  EXPECT_EQ(piped.Err.find("ETA"), std::string::npos) << piped.Err;

  const std::string typescript = std::string(URBANLENS_TEMP_DIR) + "/cli_progress_bar.txt";
  const std::string inner = "'" + std::string(URBANLENS_EXECUTABLE) + "' " + args + " >/dev/null";
  std::string quoted; // inner as one single-quoted shell word
  for (char c : inner)
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  const int status =
    std::system(("script -qec '" + quoted + "' '" + typescript + "' >/dev/null 2>&1").c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  std::ifstream in(typescript);
  std::stringstream text;
  text << in.rdbuf();
  const std::string tty = text.str();
  EXPECT_NE(tty.find("\rpanorama ["), std::string::npos) << tty.substr(0, 2000);
  EXPECT_NE(tty.find(" 100/100 "), std::string::npos) << tty.substr(0, 2000);
  EXPECT_NE(tty.find("ETA "), std::string::npos) << tty.substr(0, 2000);
}
