// SPDX-License-Identifier: BSD-3-Clause
// The city view's rows of `urbanlens bench`: the multi-style frame against a
// plain VTK render of the same polydata, the cost of a focus change, and the
// weights with the R-tree for 20 000 buildings (Pan et al. 2013, Table 1).
#ifndef BenchCity_h
#define BenchCity_h

#include <functional>
#include <ostream>
#include <string>
#include <vector>

class JsonWriter;

struct CityBenchRow
{
  std::string Model;
  long long Buildings = 0, Triangles = 0, CreaseLines = 0;
  int Width = 0, Height = 0;
  double MultiStyle = 0, PlainVtk = 0, FocusChange = 0, FirstFrame = 0;
  double GpuGeometry = -1, GpuLines = -1, GpuCopy = -1;
  // The city-scale row only (a generated file, `urbanlens city` in a fresh
  // process); < 0 elsewhere.
  double FileMb = -1, ReadMs = -1, WeightsMs = -1, LinesMs = -1, RenderMs = -1, TotalMs = -1,
         RssMb = -1;
  bool IsScale() const { return this->FileMb >= 0; }
};

struct CityWeightsRow
{
  long long Buildings = 0, Points = 0;
  double PerBuilding = 0, Rank = 0, PerPoint = 0, PerBuildingWarm = 0, RankWarm = 0;
};

/** Measures the rows; false (with a message printed) when the data is missing. */
bool BenchCity(const std::string& dataDir, int repeat, bool quick,
  const std::function<bool(const std::string&)>& wanted, std::vector<CityBenchRow>& rows,
  std::vector<CityWeightsRow>& weights);

void CityBenchMarkdown(std::ostream& md, const std::vector<CityBenchRow>& rows,
  const std::vector<CityWeightsRow>& weights);
void CityBenchJson(
  JsonWriter& w, const std::vector<CityBenchRow>& rows, const std::vector<CityWeightsRow>& weights);

#endif
