// SPDX-License-Identifier: BSD-3-Clause
// The statistics the benchmarks of both apps report. The median (the CLI's `urbanlens
// bench` and the desktop app's --fps-benchmark): of an even count, the mean
// of the middle two; of none, NaN (shown as "-", not as 0 ms).
#ifndef BenchmarkStatistics_h
#define BenchmarkStatistics_h

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

namespace urbanlens
{
using BenchClock = std::chrono::steady_clock;

/** Milliseconds from `a` to `b`. */
inline double Ms(BenchClock::time_point a, BenchClock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

/** `v` with `digits` decimals for a table; "-" for a figure not measured (NaN). */
inline std::string Fixed(double v, int digits = 1)
{
  if (!std::isfinite(v))
    return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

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
