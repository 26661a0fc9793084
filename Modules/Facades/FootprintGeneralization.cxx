// SPDX-License-Identifier: BSD-3-Clause
#include "FootprintGeneralization.h"

#include <algorithm>
#include <cmath>

namespace urbanlens
{
namespace
{
// Distance of p from the segment a b: across its line, or beyond an end.
double FromSegment(
  const std::array<double, 2>& p, const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length = std::hypot(dx, dy);
  if (length < 1e-12)
    return std::hypot(p[0] - a[0], p[1] - a[1]);
  const double across = std::fabs((p[0] - a[0]) * dy - (p[1] - a[1]) * dx) / length;
  const double along = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length;
  return std::max(across, std::max(-along, along - length));
}
}

std::vector<FacadeGroup> GroupFacades(const std::vector<FacadeBase>& bases, double tolerance)
{
  std::vector<FacadeGroup> groups;
  const int n = static_cast<int>(bases.size());
  for (int i = 0; i < n;)
  {
    FacadeGroup g;
    g.First = i;
    g.Count = 1;
    g.Start = bases[i].Start;
    g.End = bases[i].End;
    if (tolerance > 0)
    {
      for (int j = i + 1; j < n && bases[j].Ring == bases[i].Ring; ++j)
      {
        const std::array<double, 2>& end = bases[j].End;
        const double cx = end[0] - g.Start[0], cy = end[1] - g.Start[1];
        // The candidate must not run back against the chord.
        const double bx = bases[j].End[0] - bases[j].Start[0],
                     by = bases[j].End[1] - bases[j].Start[1];
        bool fits = cx * bx + cy * by >= 0 && std::hypot(cx, cy) > tolerance;
        for (int k = i; fits && k <= j; ++k)
          fits = FromSegment(bases[k].Start, g.Start, end) <= tolerance &&
            FromSegment(bases[k].End, g.Start, end) <= tolerance;
        if (!fits)
          break;
        g.Count = j - i + 1;
        g.End = end;
      }
    }
    groups.push_back(g);
    i += g.Count;
  }
  return groups;
}
}
