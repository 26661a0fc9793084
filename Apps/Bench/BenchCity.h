// SPDX-License-Identifier: BSD-3-Clause
// The city view's rows of `urbanlens bench`: the multi-style frame against a
// plain VTK render of the same polydata, the cost of a focus change, the
// weights with the R-tree for 20 000 buildings (Pan et al. 2013, Table 1)
// and `urbanlens city` on a generated 100 000-building city.
#ifndef BenchCity_h
#define BenchCity_h

#include "BenchRows.h"

#include <functional>
#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
/** Measures the rows; false (with a message printed) when the data is missing. */
bool BenchCity(const std::string& dataDir, int repeat, bool quick,
  const std::function<bool(const std::string&)>& wanted, std::vector<CityBenchRow>& rows,
  std::vector<CityWeightsRow>& weights);
}
}

#endif
