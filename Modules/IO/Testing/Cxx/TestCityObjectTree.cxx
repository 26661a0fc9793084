// SPDX-License-Identifier: BSD-3-Clause
// vtkCityObjectTree against the CityGML text itself: the surfaces of each
// kind are the file's thematic-surface elements, and each opening hangs
// under the WallSurface element whose text holds its bldg:opening (the
// tree finds it from the geometry; the reader keeps no such link).
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityObjectTree.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace
{
std::string Text(const std::string& file)
{
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The gml:ids of the openings inside each <bldg:WallSurface> element, in file order.
std::vector<std::vector<std::string>> OpeningsPerWall(const std::string& text)
{
  std::vector<std::vector<std::string>> walls;
  for (std::size_t at = text.find("<bldg:WallSurface"); at != std::string::npos;
       at = text.find("<bldg:WallSurface", at + 1))
  {
    const std::size_t end = text.find("</bldg:WallSurface>", at);
    walls.emplace_back();
    for (const char* tag : { "<bldg:Window gml:id=\"", "<bldg:Door gml:id=\"" })
      for (std::size_t o = text.find(tag, at); o != std::string::npos && o < end;
           o = text.find(tag, o + 1))
      {
        const std::size_t q = o + std::string(tag).size();
        walls.back().push_back(text.substr(q, text.find('"', q) - q));
      }
  }
  return walls;
}

int Count(const std::string& text, const std::string& element)
{
  int n = 0;
  for (std::size_t at = text.find(element); at != std::string::npos;
       at = text.find(element, at + 1))
    n += text[at + element.size()] == ' ' || text[at + element.size()] == '>';
  return n;
}
}

TEST(CityObjectTree, LoD3OpeningsUnderTheWallsTheFileNestsThemIn)
{
  const std::string file = std::string(URBANLENS_DATA_DIR) + "/Building_LOD3-EPSG25832.gml";
  const std::string text = Text(file);
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkNew<vtkCityObjectTree> tree;
  ASSERT_TRUE(tree->Build(reader->GetOutput(), 0));
  const auto& nodes = tree->GetNodes();
  ASSERT_FALSE(nodes.empty());
  EXPECT_EQ(nodes[0].Kind, vtkCityObjectTree::Building);
  std::map<std::string, int> types;
  std::vector<int> walls;
  for (std::size_t i = 1; i < nodes.size(); ++i)
  {
    ++types[nodes[i].Type];
    if (nodes[i].Type == "Wall")
      walls.push_back(static_cast<int>(i));
  }
  EXPECT_EQ(types["Wall"], Count(text, "<bldg:WallSurface"));
  EXPECT_EQ(types["Roof"], Count(text, "<bldg:RoofSurface"));
  EXPECT_EQ(types["Ground"], Count(text, "<bldg:GroundSurface"));
  EXPECT_EQ(types["Window"], Count(text, "<bldg:Window"));
  EXPECT_EQ(types["Door"], Count(text, "<bldg:Door"));
  EXPECT_EQ(nodes.size(),
    1u + Count(text, "<bldg:WallSurface") + Count(text, "<bldg:RoofSurface") +
      Count(text, "<bldg:GroundSurface") + Count(text, "<bldg:Window") + Count(text, "<bldg:Door"));
  const auto expected = OpeningsPerWall(text);
  ASSERT_EQ(walls.size(), expected.size());
  int openings = 0;
  for (std::size_t w = 0; w < walls.size(); ++w)
  {
    std::vector<std::string> children;
    for (int c : nodes[walls[w]].Children)
    {
      EXPECT_EQ(nodes[c].Kind, vtkCityObjectTree::Opening);
      EXPECT_EQ(nodes[c].Parent, walls[w]);
      children.push_back(nodes[c].Id);
    }
    EXPECT_EQ(children, expected[w]) << "wall " << w << " (" << nodes[walls[w]].Id << ")";
    openings += static_cast<int>(children.size());
  }
  EXPECT_EQ(openings, 3);
  // The building's surface ids: all of them, each once; a wall's: it and its openings.
  EXPECT_EQ(tree->GetSurfaceIds(0).size(), nodes.size() - 1);
  EXPECT_EQ(tree->GetSurfaceIds(walls[0]).size(), 1 + expected[0].size());
  EXPECT_FALSE(tree->Build(reader->GetOutput(), 7)) << "no such building";
  std::ostringstream printed;
  tree->Print(printed);
  EXPECT_NE(printed.str().find("OpeningTolerance: 0.3"), std::string::npos);
}

// Parts: the LoD2 file with BuildingParts has a part node per part, its
// surfaces under it.
TEST(CityObjectTree, PartsOfAZurichBuilding)
{
  const std::string file = std::string(URBANLENS_DATA_DIR) + "/zurich-lod2-citygml1.xml";
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkNew<vtkCityObjectTree> tree;
  int withParts = 0;
  for (int b = 0; b < 50 && tree->Build(reader->GetOutput(), b); ++b)
  {
    const auto& nodes = tree->GetNodes();
    for (int c : nodes[0].Children)
      if (nodes[c].Kind == vtkCityObjectTree::Part)
      {
        ++withParts;
        EXPECT_FALSE(nodes[c].Children.empty()) << "a part has its surfaces";
        for (int s : nodes[c].Children)
          EXPECT_EQ(nodes[s].Parent, c);
      }
  }
  EXPECT_GT(withParts, 0);
}
