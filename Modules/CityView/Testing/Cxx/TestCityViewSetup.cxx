// SPDX-License-Identifier: BSD-3-Clause
// Semantic foci (vtkBuildingQuery) against the model file's own text, and
// the focus setup document (vtkCityViewSetup): round trip and bad documents.
#include "vtkBuildingQuery.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityViewSetup.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include <unistd.h>

namespace
{
std::string Data(const std::string& f)
{
  return std::string(URBANLENS_DATA_DIR) + "/" + f;
}

std::string Text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The oracle: the file's text cut at each <bldg:Building gml:id="...">, the
// element's occurrences of <bldg:NAME>VALUE< judged by `keep` (any will do). The
// shipped files used here have no BuildingParts, so each building's
// attributes lie between its start tag and the next building's.
std::set<std::string> TextMatches(const std::string& file, const std::string& element,
  const std::function<bool(const std::string&)>& keep)
{
  const std::string t = Text(Data(file));
  const std::string start = "<bldg:Building gml:id=\"";
  std::set<std::string> ids;
  for (std::size_t at = t.find(start); at != std::string::npos;)
  {
    const std::size_t next = t.find(start, at + 1);
    const std::string part =
      t.substr(at, next == std::string::npos ? std::string::npos : next - at);
    const std::size_t idBegin = start.size(), idEnd = part.find('"', idBegin);
    const std::string tag = "<bldg:" + element;
    for (std::size_t e = part.find(tag); e != std::string::npos; e = part.find(tag, e + 1))
    {
      const char after = part[e + tag.size()];
      if (after != '>' && after != ' ')
        continue; // another element whose name starts alike
      const std::size_t v = part.find('>', e) + 1;
      if (keep(part.substr(v, part.find('<', v) - v)))
        ids.insert(part.substr(idBegin, idEnd - idBegin));
    }
    at = next;
  }
  return ids;
}

std::set<std::string> Query(const std::string& file, const std::string& text, std::string& error)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(Data(file).c_str());
  reader->Update();
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingIds"));
  vtkNew<vtkBuildingQuery> query;
  std::vector<int> buildings;
  std::set<std::string> out;
  if (!query->SetQuery(text, error) ||
    !query->Match(fd, static_cast<int>(ids->GetNumberOfValues()), buildings, error))
    return out;
  for (int b : buildings)
    out.insert(ids->GetValue(b));
  return out;
}

std::string Temp(const std::string& name)
{
  return std::string(URBANLENS_TEMP_DIR) + "/setup_" + std::to_string(::getpid()) + "_" + name;
}
}

TEST(BuildingQuery, MatchesWhatTheFileSays)
{
  std::string error;
  // Berlin's roof type codes (37 x 1000, 18 x 1130, 5 x 2100).
  const auto roofs = TextMatches("berlin_open_data_sample_data.citygml", "roofType",
    [](const std::string& v) { return v == "2100"; });
  ASSERT_EQ(roofs.size(), 5u);
  EXPECT_EQ(Query("berlin_open_data_sample_data.citygml", "roofType=2100", error), roofs) << error;
  // Numbers: 2100.0 is 2100, and the name is not case-sensitive.
  EXPECT_EQ(Query("berlin_open_data_sample_data.citygml", "ROOFTYPE=2100.0", error), roofs)
    << error;
  // Potsdam's measured heights, above and below a threshold.
  for (const char* op : { ">", "<" })
  {
    const double limit = 55000.0;
    const auto expected =
      TextMatches("Potsdam_LoD1.gml", "measuredHeight", [&](const std::string& v) {
        const double h = std::atof(v.c_str());
        return *op == '>' ? h > limit : h < limit;
      });
    ASSERT_GT(expected.size(), 0u);
    ASSERT_LT(expected.size(), 97u);
    EXPECT_EQ(
      Query("Potsdam_LoD1.gml", std::string("measuredHeight") + op + "55000", error), expected)
      << op << " " << error;
  }
  // Text values; a building may have several functions.
  const auto homes = TextMatches(
    "Potsdam_LoD1.gml", "function", [](const std::string& v) { return v == "Wohnblock"; });
  ASSERT_GT(homes.size(), 0u);
  EXPECT_EQ(Query("Potsdam_LoD1.gml", "function=Wohnblock", error), homes) << error;
}

TEST(BuildingQuery, NamesWhatIsMissing)
{
  std::string error;
  EXPECT_TRUE(Query("berlin_open_data_sample_data.citygml", "roofTyp=2100", error).empty());
  EXPECT_NE(error.find("no building has the attribute 'roofTyp'"), std::string::npos) << error;
  EXPECT_NE(error.find("roofType"), std::string::npos) << "the attributes there are: " << error;
  EXPECT_TRUE(Query("berlin_open_data_sample_data.citygml", "roofType=9999", error).empty());
  EXPECT_NE(error.find("no building matches 'roofType=9999'"), std::string::npos) << error;
  EXPECT_NE(error.find("1130"), std::string::npos) << "the values there are: " << error;
  vtkNew<vtkBuildingQuery> q;
  for (const char* bad : { "roofType", "=2100", "roofType=", "roofType>high", "h<" })
  {
    EXPECT_FALSE(q->SetQuery(bad, error)) << bad;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
  ASSERT_TRUE(q->SetQuery(" measuredHeight > 12.5 ", error));
  EXPECT_EQ(q->GetQuery(), "measuredHeight>12.5");
  EXPECT_EQ(q->GetOperator(), vtkBuildingQuery::Greater);
}

TEST(CityViewSetup, RoundTripsEveryKey)
{
  vtkCityViewSetup::Settings s;
  s.FocusIds = { "A", "B" };
  s.FocusPoints = { { 392000.125, 5819000.5 }, { 1.0 / 3.0, 2.0, 3.0 } };
  s.FocusWhere = { "roofType=2100", "measuredHeight>20" };
  s.Landmarks = { "L" };
  s.Metric = vtkFocusStyleWeights::BuildingRank;
  s.Zones[0] = 1.5;
  s.Zones[1] = 2.0 / 3.0 + 2.0;
  s.Zones[2] = 7.0;
  s.RankZones[0] = 2;
  s.RankZones[1] = 5;
  s.RankZones[2] = 1000000;
  s.Composition = vtkFocusStyleWeights::PerBuilding;
  s.MultiFocus = vtkFocusStyleWeights::PaperWeights;
  s.ImportanceLOD = true; // not the default, so a key lost on the way shows
  s.View.Valid = true;
  const double position[3] = { 392123.0 + 1.0 / 7.0, 5819432.0 + 1e-7, 250.25 };
  std::copy(position, position + 3, s.View.Position);
  s.View.FocalPoint[0] = 392000.0;
  s.View.ViewUp[0] = 0.1;
  s.View.ViewUp[2] = 0.9;
  s.View.ViewAngle = 25.0;
  vtkNew<vtkCityViewSetup> out, in;
  out->SetSettings(s);
  std::string error;
  const std::string path = Temp("roundtrip.json");
  ASSERT_TRUE(out->Write(path, error)) << error;
  ASSERT_TRUE(in->Read(path, error)) << error;
  const vtkCityViewSetup::Settings& r = in->GetSettings();
  EXPECT_EQ(r.FocusIds, s.FocusIds);
  EXPECT_EQ(r.FocusPoints, s.FocusPoints); // exact: 17 digits
  EXPECT_EQ(r.FocusWhere, s.FocusWhere);
  EXPECT_EQ(r.Landmarks, s.Landmarks);
  EXPECT_EQ(r.Metric, s.Metric);
  EXPECT_EQ(r.Composition, s.Composition);
  EXPECT_EQ(r.MultiFocus, s.MultiFocus);
  EXPECT_EQ(r.ImportanceLOD, s.ImportanceLOD);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(r.Zones[k], s.Zones[k]);
    EXPECT_EQ(r.RankZones[k], s.RankZones[k]);
    EXPECT_EQ(r.View.Position[k], s.View.Position[k]);
    EXPECT_EQ(r.View.FocalPoint[k], s.View.FocalPoint[k]);
    EXPECT_EQ(r.View.ViewUp[k], s.View.ViewUp[k]);
  }
  EXPECT_TRUE(r.View.Valid);
  EXPECT_EQ(r.View.ViewAngle, 25.0);
  // Keys left out keep the defaults; a document without a camera leaves the view free.
  {
    std::ofstream(path) << R"({"zones": [1, 2, 3]})";
  }
  vtkNew<vtkCityViewSetup> partial;
  ASSERT_TRUE(partial->Read(path, error)) << error;
  EXPECT_EQ(partial->GetSettings().Zones[2], 3.0);
  EXPECT_EQ(partial->GetSettings().Metric, vtkFocusStyleWeights::Ground2D);
  EXPECT_FALSE(partial->GetSettings().View.Valid);
  EXPECT_FALSE(partial->GetSettings().ImportanceLOD);
  std::remove(path.c_str());
}

TEST(CityViewSetup, BadDocumentsNameTheFileAndTheKey)
{
  struct Case
  {
    const char* Json;
    const char* Says;
  };
  const Case cases[] = {
    { R"({"zones": [30, 90)", "not valid JSON" },
    { R"([1, 2])", "(top)" },
    { R"({"zoom": 2})", "key 'zoom': unknown key" },
    { R"({"focus": {"ids": ["A"], "names": []}})", "key 'focus.names'" },
    { R"({"zones": [90, 30, 200]})", "key 'zones'" },
    { R"({"zones": [-1, 30, 200]})", "key 'zones'" },
    { R"({"zones": "30,90,200"})", "key 'zones'" },
    { R"({"rank_zones": [3, 10.5, 30]})", "key 'rank_zones'" },
    { R"({"rank_zones": [0, 10, 30]})", "key 'rank_zones'" },
    { R"({"metric": "manhattan"})", "key 'metric'" },
    { R"({"metric": 3})", "key 'metric'" },
    { R"({"composition": "pixel"})", "key 'composition'" },
    { R"({"multi_focus": "far"})", "key 'multi_focus'" },
    { R"({"importance_lod": "yes"})", "key 'importance_lod'" },
    { R"({"importance_lod": 1})", "key 'importance_lod'" },
    { R"({"focus": {"ids": "A"}})", "key 'focus.ids'" },
    { R"({"focus": {"points": [[1]]}})", "key 'focus.points[0]'" },
    { R"({"focus": {"where": ["roofType"]}})", "key 'focus.where[0]'" },
    { R"({"landmarks": [1]})", "key 'landmarks'" },
    { R"({"camera": {"position": [0, 0, 1], "focal_point": [0, 0, 1], "view_up": [0, 1, 0]}})",
      "key 'camera.focal_point'" },
    { R"({"camera": {"position": [0, 0, 1], "focal_point": [0, 0, 0]}})", "key 'camera.view_up'" },
    { R"({"camera": {"position": [0, 0, 1], "focal_point": [0, 0, 0], "view_up": [0, 1, 0],
      "view_angle": 180}})",
      "key 'camera.view_angle'" },
    { R"({"urbanlens_city_setup": 2})", "key 'urbanlens_city_setup'" },
  };
  const std::string path = Temp("bad.json");
  for (const Case& c : cases)
  {
    {
      std::ofstream(path) << c.Json;
    }
    vtkNew<vtkCityViewSetup> setup;
    std::string error;
    EXPECT_FALSE(setup->Read(path, error)) << c.Json;
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
    EXPECT_NE(error.find(c.Says), std::string::npos) << c.Json << "\n" << error;
    EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    EXPECT_EQ(setup->GetSettings().Zones[0], 30.0) << "unchanged on error";
  }
  std::remove(path.c_str());
  vtkNew<vtkCityViewSetup> setup;
  std::string error;
  EXPECT_FALSE(setup->Read(path, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos) << error;
}

// Found by FuzzCitySetup: a key or text holding a line break (a JSON "\n",
// or a raw one, which jsoncpp accepts) was echoed as is, so the "one line"
// error took several, and a terminal's control bytes reached the console.
TEST(CityViewSetup, ErrorsStayOneLineWhateverTheDocumentHolds)
{
  struct Case
  {
    std::string Json, Says;
  };
  const Case cases[] = {
    { R"({"zo\nom": 2})", R"(key 'zo\nom': unknown key)" },
    { "{\"zo\nom\": 2}", R"(key 'zo\nom')" },
    { R"({"camera": {"a\r\u001b[2J": 1}})", R"(key 'camera.a\r\x1b[2J')" },
    { R"({"metric": "3d\n"})", R"(not '3d\n')" },
    { R"({"focus": {"where": ["roof\nType"]}})", R"(not 'roof\nType')" },
  };
  const std::string path = Temp("lines.json");
  for (const Case& c : cases)
  {
    {
      std::ofstream(path, std::ios::binary) << c.Json;
    }
    vtkNew<vtkCityViewSetup> setup;
    std::string error;
    EXPECT_FALSE(setup->Read(path, error)) << c.Json;
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
    EXPECT_EQ(error.find_first_of("\n\r\x1b"), std::string::npos) << error;
    EXPECT_NE(error.find(c.Says), std::string::npos) << c.Json << " -> " << error;
  }
  std::remove(path.c_str());
  vtkNew<vtkBuildingQuery> q;
  std::string error;
  EXPECT_FALSE(q->SetQuery("roof\nType", error));
  EXPECT_EQ(error.find('\n'), std::string::npos) << error;
  EXPECT_NE(error.find(R"(not 'roof\nType')"), std::string::npos) << error;
  EXPECT_FALSE(q->SetQuery("height>\t1\x7f", error));
  EXPECT_EQ(error.find_first_of("\x7f"), std::string::npos) << error;
  EXPECT_NE(error.find(R"(not '1\x7f')"), std::string::npos) << error;
}
