// SPDX-License-Identifier: BSD-3-Clause
// A real building with one wall ring grown to many points: the points lie on
// the ring's own edges (optionally each written twice in a row), so the
// geometry is the original one and every result built from it must be too.
// Shared by `urbanlens bench` (the ring rows), the tests with a big ring and
// the MakeDenseRing helper; header-only, no VTK.
#ifndef UrbanLensDenseRing_h
#define UrbanLensDenseRing_h

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace urbanlens_dense
{
struct Options
{
  // Points in the ring as written, without the closing point.
  std::size_t Points = 200000;
  // Each point written twice in a row (then Points / 2 are distinct), as in
  // the report of issue 26.
  bool Repeat = true;
  // Metres every point is moved out of the wall's plane, in a sine bump
  // along the ring (0 at its first point): 0 keeps the points on the edges;
  // more than the façade planarity tolerance (5 cm) makes the wall bent, so
  // that it is triangulated into planar pieces.
  double Bulge = 0;
};

struct Result
{
  std::string Text;         // the whole CityGML document
  std::string WallId;       // gml:id of the WallSurface grown
  std::size_t Corners = 0;  // distinct points of the ring before
  std::size_t Distinct = 0; // distinct points of the ring after
  std::size_t Written = 0;  // positions in its posList, the closing one included
  std::string Error;        // why nothing was made
};

namespace detail
{
inline std::string Number(double v)
{
  char buf[64];
  // Micrometres: interpolated points stay on their edge to half a micrometre,
  // and a point of the source (millimetres) keeps its double value.
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  return buf;
}

inline bool Numbers(const std::string& text, std::vector<double>& out)
{
  const char* p = text.c_str();
  char* end = nullptr;
  while (true)
  {
    const double v = std::strtod(p, &end);
    if (end == p)
      break;
    out.push_back(v);
    p = end;
  }
  for (; *p; ++p)
    if (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\r')
      return false;
  return true;
}
}

/**
 * The document `source` with its wall ring of longest perimeter grown to
 * `options.Points` points: each edge gets new points in proportion to its
 * length, evenly spaced, the corners kept. 3-D posLists only.
 */
inline Result Densify(const std::string& source, const Options& options)
{
  Result r;
  const std::string open = "<gml:posList", close = "</gml:posList>";
  // The exterior posList of each WallSurface, with its perimeter.
  struct Candidate
  {
    std::size_t Begin = 0, End = 0; // the numbers between the tags
    std::vector<double> Values;
    double Perimeter = 0;
    std::string Id;
  };
  Candidate best;
  std::size_t at = 0;
  while ((at = source.find("WallSurface", at)) != std::string::npos)
  {
    const std::size_t tagStart = source.rfind('<', at);
    at += 11;
    if (tagStart == std::string::npos || source[tagStart + 1] == '/' ||
      (source[at] != ' ' && source[at] != '>'))
      continue;
    const std::size_t tagEnd = source.find('>', at);
    const std::size_t list = source.find(open, at);
    const std::size_t wallEnd = source.find("WallSurface>", at);
    if (tagEnd == std::string::npos || list == std::string::npos || list > wallEnd)
      continue;
    Candidate c;
    const std::size_t idAt = source.find("gml:id=\"", tagStart);
    if (idAt != std::string::npos && idAt < tagEnd)
      c.Id = source.substr(idAt + 8, source.find('"', idAt + 8) - idAt - 8);
    c.Begin = source.find('>', list) + 1;
    c.End = source.find(close, c.Begin);
    if (c.End == std::string::npos)
      break;
    if (!detail::Numbers(source.substr(c.Begin, c.End - c.Begin), c.Values) ||
      c.Values.size() % 3 != 0 || c.Values.size() < 12)
      continue;
    const std::size_t n = c.Values.size() / 3;
    for (std::size_t i = 0; i + 1 < n; ++i)
      c.Perimeter += std::sqrt(std::pow(c.Values[3 * i + 3] - c.Values[3 * i], 2) +
        std::pow(c.Values[3 * i + 4] - c.Values[3 * i + 1], 2) +
        std::pow(c.Values[3 * i + 5] - c.Values[3 * i + 2], 2));
    if (c.Perimeter > best.Perimeter)
      best = std::move(c);
  }
  if (best.Values.empty())
  {
    r.Error = "no WallSurface with a 3-D gml:posList ring";
    return r;
  }
  // Corners: the ring without its closing point.
  std::vector<double>& v = best.Values;
  std::size_t corners = v.size() / 3;
  if (v[0] == v[v.size() - 3] && v[1] == v[v.size() - 2] && v[2] == v[v.size() - 1])
    --corners;
  const std::size_t distinct = options.Repeat ? options.Points / 2 : options.Points;
  if (distinct < corners)
  {
    r.Error = "the ring has more corners than the points asked for";
    return r;
  }
  // New points per edge, in proportion to its length (largest remainders).
  std::vector<double> length(corners);
  for (std::size_t i = 0; i < corners; ++i)
  {
    const double* a = &v[3 * i];
    const double* b = &v[3 * ((i + 1) % corners)];
    length[i] =
      std::sqrt(std::pow(b[0] - a[0], 2) + std::pow(b[1] - a[1], 2) + std::pow(b[2] - a[2], 2));
  }
  double perimeter = 0;
  for (double l : length)
    perimeter += l;
  const std::size_t extra = distinct - corners;
  std::vector<std::size_t> add(corners, 0);
  std::vector<double> remainder(corners, 0);
  std::size_t given = 0;
  for (std::size_t i = 0; i < corners; ++i)
  {
    const double share = perimeter > 0 ? extra * length[i] / perimeter : 0;
    add[i] = static_cast<std::size_t>(std::floor(share));
    remainder[i] = share - add[i];
    given += add[i];
  }
  while (given < extra)
  {
    std::size_t k = 0;
    for (std::size_t i = 1; i < corners; ++i)
      if (remainder[i] > remainder[k])
        k = i;
    ++add[k];
    remainder[k] = -1;
    ++given;
  }
  // The wall's horizontal normal (Newell), for the bulge.
  double normal[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < corners; ++i)
  {
    const double* a = &v[3 * i];
    const double* b = &v[3 * ((i + 1) % corners)];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
  }
  const double h = std::hypot(normal[0], normal[1]);
  if (options.Bulge != 0 && !(h > 0))
  {
    r.Error = "the ring is not a wall (no horizontal normal) to bulge";
    return r;
  }
  double arc = 0;
  const double pi = 3.14159265358979323846;
  std::string list;
  list.reserve(distinct * (options.Repeat ? 2 : 1) * 44 + 64);
  auto put = [&](const double at[3]) {
    const double out = options.Bulge != 0 ? options.Bulge * std::sin(pi * arc / perimeter) / h : 0;
    const double p[3] = { at[0] + out * normal[0], at[1] + out * normal[1], at[2] };
    for (int copy = 0; copy < (options.Repeat ? 2 : 1); ++copy)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (!list.empty())
          list += ' ';
        list += detail::Number(p[k]);
      }
      ++r.Written;
    }
  };
  for (std::size_t i = 0; i < corners; ++i)
  {
    const double* a = &v[3 * i];
    const double* b = &v[3 * ((i + 1) % corners)];
    put(a);
    for (std::size_t j = 1; j <= add[i]; ++j)
    {
      const double t = static_cast<double>(j) / static_cast<double>(add[i] + 1);
      const double p[3] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]) };
      arc += length[i] / static_cast<double>(add[i] + 1);
      put(p);
    }
    arc += length[i] / static_cast<double>(add[i] + 1);
  }
  // The closing point, once.
  for (int k = 0; k < 3; ++k)
    list += ' ' + detail::Number(v[k]);
  ++r.Written;
  r.Text = source.substr(0, best.Begin) + list + source.substr(best.End);
  r.WallId = best.Id;
  r.Corners = corners;
  r.Distinct = distinct;
  return r;
}
}

#endif
