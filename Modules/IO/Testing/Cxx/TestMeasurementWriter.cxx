// SPDX-License-Identifier: BSD-3-Clause
// vtkMeasurementWriter's GeoJSON: a valid document for any CRS name (quotes,
// backslashes, control characters and ill-formed UTF-8 included), distances
// as LineStrings, areas as closed Polygons, numbers rounded as in the CSV;
// and the numbers of urbanlens::json, which every JSON writer uses.
#include "UrbanLensJson.h"
#include "vtkMeasurementWriter.h"
#include "vtkNew.h"
#include "vtkUrbanLensLocalFrame.h"

#include "vtk_jsoncpp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
Json::Value ReadJson(const std::string& file)
{
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  Json::CharReaderBuilder builder;
  Json::CharReaderBuilder::strictMode(&builder.settings_);
  const std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  Json::Value root;
  std::string errors;
  EXPECT_TRUE(reader->parse(s.data(), s.data() + s.size(), &root, &errors)) << errors << "\n" << s;
  return root;
}
}

TEST(MeasurementWriter, GeoJSONIsValidForAnyCRSName)
{
  // A frame with origin 0 and unit 1: the CRS coordinates are the local ones.
  vtkNew<vtkUrbanLensLocalFrame> frame;
  std::vector<vtkMeasurementWriter::Measurement> m(2);
  m[0].Value = 12.3456;
  m[0].Points = { { 1.00049, 2.0, 3.0 }, { 4.12345, 5.6789, -6.0 } };
  m[1].Area = true;
  m[1].Value = 7.0;
  m[1].Points = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0.5 } };
  const std::string file =
    std::string(URBANLENS_TEMP_DIR) + "/measurements_" + std::to_string(::getpid()) + ".geojson";
  const std::string name = "EPSG:25832 \"a\\b\"\n\tc\xc3\xa9\xff";
  std::string error;
  ASSERT_TRUE(vtkMeasurementWriter::WriteGeoJSON(file, m, frame, name, error)) << error;
  const Json::Value root = ReadJson(file);
  std::remove(file.c_str());
  EXPECT_EQ(root["type"].asString(), "FeatureCollection");
  // Every character kept, the ill-formed byte as U+FFFD.
  EXPECT_EQ(
    root["crs"]["properties"]["name"].asString(), "EPSG:25832 \"a\\b\"\n\tc\xc3\xa9\xef\xbf\xbd");
  ASSERT_EQ(root["features"].size(), 2u);

  const Json::Value& d = root["features"][0];
  EXPECT_EQ(d["properties"]["kind"].asString(), "distance");
  EXPECT_EQ(d["properties"]["unit"].asString(), "m");
  EXPECT_DOUBLE_EQ(d["properties"]["value"].asDouble(), 12.346);
  EXPECT_EQ(d["geometry"]["type"].asString(), "LineString");
  const Json::Value& line = d["geometry"]["coordinates"];
  ASSERT_EQ(line.size(), 2u);
  EXPECT_DOUBLE_EQ(line[0][0].asDouble(), 1.0);
  EXPECT_DOUBLE_EQ(line[1][0].asDouble(), 4.123);
  EXPECT_DOUBLE_EQ(line[1][1].asDouble(), 5.679);
  EXPECT_DOUBLE_EQ(line[1][2].asDouble(), -6.0);

  const Json::Value& a = root["features"][1];
  EXPECT_EQ(a["properties"]["kind"].asString(), "area");
  EXPECT_EQ(a["properties"]["unit"].asString(), "m2");
  EXPECT_TRUE(a["properties"]["value"].isDouble());
  EXPECT_DOUBLE_EQ(a["properties"]["value"].asDouble(), 7.0);
  EXPECT_EQ(a["geometry"]["type"].asString(), "Polygon");
  ASSERT_EQ(a["geometry"]["coordinates"].size(), 1u);
  const Json::Value& ring = a["geometry"]["coordinates"][0];
  ASSERT_EQ(ring.size(), 4u); // closed: the first position again
  EXPECT_EQ(ring[3], ring[0]);
  EXPECT_DOUBLE_EQ(ring[2][2].asDouble(), 0.5);
}

TEST(UrbanLensJson, NumbersKeepIntegersAndEveryDigit)
{
  using urbanlens::json::Compact;
  using urbanlens::json::Number;
  // Integral values whose shortest form has no exponent are integers...
  EXPECT_EQ(Compact(Number(2.0)), "2");
  EXPECT_EQ(Compact(Number(-40.0)), "-40");
  EXPECT_EQ(Compact(Number(123456789.0)), "123456789");
  // ... others reals, written with the digits that give the same double back.
  EXPECT_EQ(Compact(Number(1e6)), "1000000.0"); // shortest is 1e+06: a real
  EXPECT_EQ(Compact(Number(0.5)), "0.5");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::strtod(Compact(Number(third)).c_str(), nullptr), third);
  EXPECT_EQ(Compact(Number(std::nan(""))), "null");
  EXPECT_EQ(Compact(Number(std::numeric_limits<double>::infinity())), "null");
  // One line, text as UTF-8 with the ill-formed byte replaced.
  Json::Value v;
  v["id"] = urbanlens::json::Text("b\xc3\xa9\xff\n");
  v["n"] = urbanlens::json::Numbers(std::vector<double>{ 1.0, 2.5 }.data(), 2);
  EXPECT_EQ(Compact(v), "{\"id\":\"b\xc3\xa9\xef\xbf\xbd\\n\",\"n\":[1,2.5]}");
}
