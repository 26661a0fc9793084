// SPDX-License-Identifier: BSD-3-Clause
// panorama --all on two MPI ranks (mpirun -n 2 --oversubscribe): every
// building rendered once, by one of the ranks, both ranks used, one merged
// --json report and one index from rank 0, the same pictures as one process.
#include "UrbanLensCli.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

using namespace urbanlens_test;

namespace
{
std::string Slurp(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the batch under mpirun with `ranks` processes (root may run it here).
Result OnRanks(int ranks, const std::string& args)
{
  const std::string env =
    "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  // Urbanlens() puts the executable first: mpirun takes it as its program.
  return Urbanlens(
    args, env + " '" + URBANLENS_MPIEXEC + "' -n " + std::to_string(ranks) + " --oversubscribe");
}

TEST(MpiBatch, EveryBuildingOnceOnTwoRanks)
{
  const std::string one = std::string(URBANLENS_TEMP_DIR) + "/mpi_one",
                    two = std::string(URBANLENS_TEMP_DIR) + "/mpi_two";
  const std::string model = Data("berlin_open_data_sample_data.citygml");
  const Result single =
    Urbanlens("panorama " + model + " --all -o '" + one + "' --max-size 128 --json");
  ASSERT_EQ(single.Code, 0) << single.Err;
  const Result r =
    OnRanks(2, "panorama " + model + " --all -o '" + two + "' --max-size 128 --json");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value report = Parse(r.Out), reference = Parse(single.Out);
  ASSERT_EQ(report.size(), 61u) << r.Out.substr(0, 500);
  ASSERT_EQ(reference.size(), 61u);
  std::map<int, int> perRank;
  std::set<std::string> seen;
  for (Json::ArrayIndex b = 0; b < report.size(); ++b)
  {
    const std::string id = report[b]["building"].asString();
    // In building order, as one process reports them.
    EXPECT_EQ(id, reference[b]["building"].asString()) << b;
    EXPECT_TRUE(seen.insert(id).second) << id << " twice";
    ++perRank[report[b]["rank"].asInt()];
    const std::string png = report[b]["outputs"]["png"].asString();
    const std::string png1 = reference[b]["outputs"]["png"].asString();
    ASSERT_TRUE(Exists(png)) << png;
    EXPECT_TRUE(Slurp(png) == Slurp(png1)) << png << " differs from " << png1;
  }
  ASSERT_EQ(perRank.size(), 2u);
  EXPECT_EQ(perRank[0] + perRank[1], 61);
  EXPECT_GE(std::min(perRank[0], perRank[1]), 30);

  // The index: one file, every building once, with its rank and outputs.
  const Json::Value index = Parse(Slurp(two + "/index.json"));
  EXPECT_EQ(index["ranks"].asInt(), 2);
  ASSERT_EQ(index["buildings"].size(), 61u);
  for (Json::ArrayIndex b = 0; b < index["buildings"].size(); ++b)
  {
    const Json::Value& entry = index["buildings"][b];
    EXPECT_EQ(entry["building"].asString(), report[b]["building"].asString());
    EXPECT_EQ(entry["rank"].asInt(), report[b]["rank"].asInt());
    EXPECT_EQ(entry["png"].asString(), report[b]["outputs"]["png"].asString());
  }
}

// solar on two ranks: each computes its share of the façades; one index
// from rank 0, in the one process's order, with one normalisation, and
// every raster byte for byte the one process's.
TEST(MpiBatch, SolarOnTwoRanksIsTheOneProcessSet)
{
  const std::string one = std::string(URBANLENS_TEMP_DIR) + "/mpi_solar_one",
                    two = std::string(URBANLENS_TEMP_DIR) + "/mpi_solar_two";
  const std::string args = "solar " + Data("berlin_open_data_sample_data.citygml") +
    " --building BLDG_0003000f001c079c --resolution 2 --step 120 --json -o ";
  const Result single = Urbanlens(args + "'" + one + "'");
  ASSERT_EQ(single.Code, 0) << single.Err;
  const Result r = OnRanks(2, args + "'" + two + "'");
  ASSERT_EQ(r.Code, 0) << r.Err;
  const Json::Value report = Parse(r.Out), reference = Parse(single.Out);
  EXPECT_EQ(report["ranks"].asInt(), 2);
  EXPECT_EQ(report["facades"].asInt(), reference["facades"].asInt());
  // Both ranks worked: round robin, shares one façade apart at most.
  ASSERT_EQ(report["facades_per_rank"].size(), 2u) << r.Out;
  EXPECT_LE(
    std::abs(report["facades_per_rank"][0].asInt() - report["facades_per_rank"][1].asInt()), 1);
  EXPECT_EQ(report["facades_per_rank"][0].asInt() + report["facades_per_rank"][1].asInt(),
    report["facades"].asInt());
  EXPECT_EQ(report["maximum_kwh_m2"].asDouble(), reference["maximum_kwh_m2"].asDouble());
  const Json::Value index = Parse(Slurp(two + "/index.json")),
                    index1 = Parse(Slurp(one + "/index.json"));
  EXPECT_EQ(index["normalisation_kwh_m2"].asDouble(), index1["normalisation_kwh_m2"].asDouble());
  ASSERT_EQ(index["rasters"].size(), index1["rasters"].size());
  ASSERT_GT(index["rasters"].size(), 50u);
  for (Json::ArrayIndex k = 0; k < index["rasters"].size(); ++k)
  {
    const std::string file = index["rasters"][k]["file"].asString();
    EXPECT_EQ(file, index1["rasters"][k]["file"].asString()) << k;
    EXPECT_EQ(
      index["rasters"][k]["mean_kwh_m2"].asDouble(), index1["rasters"][k]["mean_kwh_m2"].asDouble())
      << file;
    const std::string raster = Slurp(two + "/" + file);
    EXPECT_FALSE(raster.empty()) << file;
    EXPECT_TRUE(raster == Slurp(one + "/" + file)) << file << " differs";
  }
}
}
