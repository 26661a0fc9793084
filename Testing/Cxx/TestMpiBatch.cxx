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
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1";
  // Urbanlens() puts the executable first: mpirun takes it as its program.
  return Urbanlens(args, env + " '" + URBANLENS_MPIEXEC + "' -n " + std::to_string(ranks) + " --oversubscribe");
}

TEST(MpiBatch, EveryBuildingOnceOnTwoRanks)
{
  const std::string one = std::string(URBANLENS_TEMP_DIR) + "/mpi_one", two = std::string(URBANLENS_TEMP_DIR) + "/mpi_two";
  const std::string model = Data("berlin_open_data_sample_data.citygml");
  const Result single = Urbanlens("panorama " + model + " --all -o '" + one + "' --max-size 128 --json");
  ASSERT_EQ(single.Code, 0) << single.Err;
  const Result r = OnRanks(2, "panorama " + model + " --all -o '" + two + "' --max-size 128 --json");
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
}
