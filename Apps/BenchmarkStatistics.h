// The median the benchmarks of both apps report (the CLI's `urbanlens
// bench` and the desktop app's --fps-benchmark): of an even count, the mean
// of the middle two; of none, NaN (shown as "-", not as 0 ms).
#ifndef BenchmarkStatistics_h
#define BenchmarkStatistics_h

#include <algorithm>
#include <cmath>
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
}

#endif
