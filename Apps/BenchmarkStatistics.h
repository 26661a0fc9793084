// SPDX-License-Identifier: BSD-3-Clause
// The statistics the benchmarks of both apps report. The median (the CLI's `urbanlens
// bench` and the desktop app's --fps-benchmark): of an even count, the mean
// of the middle two; of none, NaN (shown as "-", not as 0 ms).
#ifndef BenchmarkStatistics_h
#define BenchmarkStatistics_h

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace urbanlens
{
inline double Median(std::vector<double> v)
{
  if (v.empty())
    return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/** A benchmark goal checked on every row it applies to: "met (3 of 3 rows)". */
struct Goal
{
  int Rows = 0, Met = 0;
  void Add(bool met)
  {
    ++this->Rows;
    this->Met += met;
  }
  std::string Verdict() const
  {
    if (!this->Rows)
      return "not measured";
    return std::string(this->Met == this->Rows ? "met" : "missed") + " (" +
      std::to_string(this->Met) + " of " + std::to_string(this->Rows) + " rows)";
  }
};
}

#endif
