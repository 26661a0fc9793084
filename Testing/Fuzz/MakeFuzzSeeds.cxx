// SPDX-License-Identifier: BSD-3-Clause
// Writes the generated seed corpora of the fuzz targets:
// MakeFuzzSeeds DIR -> DIR/rasters/*, DIR/bookmarks/*, DIR/citygml/*,
// DIR/citysetup/* (focus setups and queries over FuzzCitySetup's model,
// Data/zurich-lod2-citygml1.xml: its gml:ids, attributes and CRS).
// The CityGML seeds are completed by the project's own samples (Data/,
// licences in Data/SOURCES.md), which scripts/fuzz.sh adds.
#include "../Cxx/HostileCorpus.h"

#include <string>
#include <sys/stat.h>

int main(int argc, char* argv[])
{
  if (argc != 2)
    return 2;
  const std::string dir = argv[1];
  for (const char* sub : { "", "/rasters", "/bookmarks", "/citygml", "/citysetup" })
    ::mkdir((dir + sub).c_str(), 0755);
  auto raster = [&](const std::string& name, char mode, const std::string& bytes) {
    hostile::Write(dir + "/rasters/" + name, std::string(1, mode) + bytes);
  };
  raster("index_surface", 0, "{\"rasters\": [{\"surface\": \"b0_w0\", \"file\": \"grey.png\"}]}");
  raster("index_facade", 0,
    "{\"rasters\": [{\"building\": \"Box\", \"facade\": 2, \"file\": \"grey.png\", "
    "\"channel\": \"Y\"}]}");
  raster("png_grey", 1, hostile::PNG(5, 4, 1));
  raster("png_rgb", 1, hostile::PNG(3, 3, 3));
  raster("png_cut", 1, hostile::PNG(16, 16, 1).substr(0, 60));
  raster("mha_3d", 5, hostile::MetaImage3D(2, 2, 2));
  raster("mha_2d", 5, hostile::MetaImage3D(3, 2, 1));
  raster("pnm", 6, std::string("P5\n3 2\n255\n") + std::string("\x01\x02\x03\x04\x05\x06", 6));
  hostile::Write(dir + "/bookmarks/two",
    "{\"bookmarks\": [{\"name\": \"start\", \"position\": [1,2,3], \"focal_point\": [0,0,0], "
    "\"view_up\": [0,0,1], "
    "\"view_angle\": 30, \"overview_zoom\": 1.5, \"overview_center\": [10, 20]}, {\"name\": \"b\", "
    "\"position\": "
    "[1e300,-2,0.5], \"focal_point\": [0,1,0], \"view_up\": [0,1,0], \"overview_center\": [0, "
    "0]}]}");
  hostile::Write(dir + "/bookmarks/empty", "{\"bookmarks\": []}");
  hostile::Write(dir + "/citygml/boxes.gml", hostile::Boxes({ "A", "B" }, "t.png"));
  // SETUP [NUL QUERY LF QUERY ...], as FuzzCitySetup reads it.
  auto setup = [&](const std::string& name, const std::string& document,
                 const std::string& queries = std::string()) {
    hostile::Write(dir + "/citysetup/" + name,
      queries.empty() ? document : document + std::string(1, '\0') + queries);
  };
  setup("full",
    "{\"urbanlens_city_setup\": 1, \"focus\": {\"ids\": "
    "[\"UUID_a3961a21-8294-4a79-9ce7-ffb0f1a4b2a3\"], \"points\": [[683300, 247460], "
    "[683290.5, 247450, 410]], \"where\": [\"class=BB01\", \"Geomtype>1\"]}, "
    "\"landmarks\": [\"UUID_39ea5cbd-d1fb-4298-aa60-ea489dcc869d\"], \"metric\": \"3d\", "
    "\"zones\": [5, 20, 60.5], \"rank_zones\": [1, 2, 3], \"composition\": \"building\", "
    "\"multi_focus\": \"inverse\", \"camera\": {\"position\": [683400, 247300, 600], "
    "\"focal_point\": [683295, 247459, 403], \"view_up\": [0, 0, 1], \"view_angle\": 40}}");
  setup("rank",
    "{\"focus\": {\"where\": [\"QUALITAETSTATUS=1.0\"]}, \"metric\": \"rank\", "
    "\"rank_zones\": [1, 1, 1000000], \"multi_focus\": \"paper\"}");
  setup("points",
    "{\"focus\": {\"points\": [[683295, 247459, 403]]}, \"metric\": "
    "\"cityblock\", \"zones\": [0, 1e-3, 1e6]}");
  setup("queries", "{}", "Region<9\nclass=BB00\nGeomtype = 2\nheight>3\n=x\nRegion>ten");
  return 0;
}
