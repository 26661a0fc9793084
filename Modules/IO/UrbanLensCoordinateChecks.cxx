// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensCoordinateChecks.h"

#include "UrbanLensCitySurfaces.h"
#include "vtkUrbanLensCRS.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/ring.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

using urbanlens_io::Polygon;
using urbanlens_io::Ring;
using urbanlens_io::SignedVolume6;

namespace
{
// Largest magnitude a CRS coordinate of a building may have: UTM northings
// with a zone prefix reach 3.3e7, Gauss-Krüger eastings 5.9e6; heights stay
// within a few km.
constexpr double MaxPlausibleCoordinate = 1.0e8;
constexpr double MaxPlausibleHeight = 1.0e5;
// Local coordinates further than this from the origin mean mixed-up data.
constexpr double MaxLocalDistance = 1.0e6;

std::string Num(double v)
{
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

void SwapAxes(std::vector<Polygon>& polys)
{
  for (Polygon& p : polys)
    for (Ring& r : p.Rings)
      for (std::size_t i = 0; i < r.Coords.size(); i += 3)
        std::swap(r.Coords[i], r.Coords[i + 1]);
}

// Leaves out every building that has a polygon for which bad(polygon)
// holds, with one line naming the first few. Returns how many were left out.
template<typename Bad>
int DropBuildings(std::vector<Polygon>& polys, const std::vector<std::string>& ids, Bad bad,
  const std::string& what, std::vector<std::string>& warnings, const std::string& file)
{
  std::set<int> dropped;
  std::string example;
  for (const Polygon& p : polys)
  {
    if (!dropped.count(p.Building))
    {
      std::string detail;
      if (bad(p, detail))
      {
        if (dropped.empty())
          example = detail;
        dropped.insert(p.Building);
      }
    }
  }
  if (dropped.empty())
    return 0;
  std::ostringstream s;
  s << file << ": " << dropped.size() << (dropped.size() == 1 ? " building" : " buildings")
    << " left out: " << what << " (";
  int n = 0;
  for (int b : dropped)
  {
    if (n++ == 3)
    {
      s << ", ...";
      break;
    }
    s << (n > 1 ? ", " : "") << ids[b];
  }
  s << "; " << example << ")";
  warnings.push_back(s.str());
  polys.erase(std::remove_if(polys.begin(), polys.end(),
                [&](const Polygon& p) { return dropped.count(p.Building) > 0; }),
    polys.end());
  return static_cast<int>(dropped.size());
}

// Six times the signed volume of each building's shell in raw coordinates
// (relative to its first point, for precision): only the sign is used.
std::vector<double> RawVolumes(const std::vector<Polygon>& polys)
{
  std::map<int, std::pair<std::array<double, 3>, double>> acc;
  for (const Polygon& p : polys)
  {
    auto it = acc.find(p.Building);
    if (it == acc.end())
    {
      const double* c = p.Rings[0].Coords.data();
      it =
        acc.emplace(p.Building, std::make_pair(std::array<double, 3>{ { c[0], c[1], c[2] } }, 0.0))
          .first;
    }
    const std::array<double, 3>& o = it->second.first;
    for (const Ring& r : p.Rings)
    {
      std::vector<double> rel(r.Coords);
      for (std::size_t i = 0; i < rel.size(); ++i)
        rel[i] -= o[i % 3];
      it->second.second += SignedVolume6(rel);
    }
  }
  std::vector<double> out;
  for (const auto& a : acc)
    out.push_back(a.second.second);
  return out;
}
}

namespace urbanlens_io
{

// Checks the raw CRS coordinates against the CRS; may swap axes, drop the
// CRS (degrees that are not degrees) or leave buildings out, each with one
// warning. Returns whether the coordinates are (still) geographic.
bool CheckCoordinates(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  vtkUrbanLensCRS* crs, const std::string& file, std::vector<std::string>& warnings)
{
  DropBuildings(
    polys, ids,
    [](const Polygon& p, std::string& detail) {
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); i += 3)
          if (std::fabs(r.Coords[i]) > MaxPlausibleCoordinate ||
            std::fabs(r.Coords[i + 1]) > MaxPlausibleCoordinate ||
            std::fabs(r.Coords[i + 2]) > MaxPlausibleHeight)
          {
            detail =
              "point " + Num(r.Coords[i]) + " " + Num(r.Coords[i + 1]) + " " + Num(r.Coords[i + 2]);
            return true;
          }
      return false;
    },
    "coordinates too large for any CRS", warnings, file);
  if (polys.empty())
    return crs->IsGeographic();

  double lo[3] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() };
  double hi[3] = { -lo[0], -lo[1], -lo[2] };
  auto bounds = [&]() {
    for (int k = 0; k < 3; ++k)
      lo[k] = std::numeric_limits<double>::max(), hi[k] = -lo[k];
    for (const Polygon& p : polys)
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); i += 3)
          for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], r.Coords[i + k]), hi[k] = std::max(hi[k], r.Coords[i + k]);
  };
  bounds();
  const std::string code = "EPSG:" + std::to_string(crs->GetEPSG());

  if (crs->IsGeographic())
  {
    if (crs->GetLongitudeFirst())
    {
      SwapAxes(polys); // the CRS's name says longitude first
      bounds();
    }
    auto within = [&](int k, double limit) { return lo[k] >= -limit && hi[k] <= limit; };
    const bool latLon = within(0, 90) && within(1, 180);
    const bool lonLat = within(0, 180) && within(1, 90);
    if (!latLon && lonLat)
    {
      warnings.push_back(file + ": the first coordinate reaches " +
        Num(std::fabs(lo[0]) > hi[0] ? lo[0] : hi[0]) + ", not a latitude of the geographic CRS " +
        code + ": coordinates read as longitude, latitude (axes swapped)");
      SwapAxes(polys);
    }
    else if (!latLon)
    {
      warnings.push_back(file + ": coordinates up to " +
        Num(std::max(std::fabs(lo[0]), std::fabs(hi[0]))) +
        " cannot be degrees of the geographic CRS " + code +
        " (metres?): read as metres in an unknown CRS, without latitude/longitude; name the right "
        "CRS with --crs");
      crs->SetSrsName("");
      return false;
    }
    else
    {
      // Both orders fit: GML rings turn counter-clockwise seen from outside,
      // which in (latitude, longitude, height), a left-handed frame, gives
      // shells a negative volume. Most shells positive: longitude first.
      int negative = 0, positive = 0;
      for (double v : RawVolumes(polys))
        (v < 0 ? negative : positive) += v != 0;
      if (positive > 0 && positive >= 3 * negative)
      {
        warnings.push_back(file + ": " + std::to_string(positive) + " of " +
          std::to_string(positive + negative) +
          " building shells turn clockwise when read latitude first, as when longitude is written "
          "first: "
          "coordinates read as longitude, latitude (axes swapped) for the geographic CRS " +
          code);
        SwapAxes(polys);
      }
    }
    return true;
  }

  // Projected: the centre should fall within (near) the CRS's area of use.
  double area[4];
  if (crs->CanConvertToGeographic() && crs->GetAreaOfUse(area))
  {
    const double c[3] = { 0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.0 };
    const double swapped[3] = { c[1], c[0], 0.0 };
    auto inside = [&](const double* p, double margin) {
      double llh[3];
      return crs->ToGeographic(p, llh) && llh[1] >= area[0] - margin &&
        llh[1] <= area[2] + margin && llh[0] >= area[1] - margin && llh[0] <= area[3] + margin;
    };
    // Data in a UTM or Gauss-Krüger zone often reaches several degrees
    // beyond the zone's official area of use.
    constexpr double margin = 3.0;
    if (!inside(c, margin) && inside(swapped, 0.0))
    {
      warnings.push_back(file + ": coordinates (centre " + Num(c[0]) + " " + Num(c[1]) +
        ") lie outside the area of use of " + code +
        " but inside it with the axes swapped: read as northing, easting");
      SwapAxes(polys);
    }
    else if (!inside(c, 0.0))
    {
      warnings.push_back(file + ": coordinates (centre " + Num(c[0]) + " " + Num(c[1]) +
        ") lie outside the area of use of " + code + " (longitude " + Num(area[0]) + " to " +
        Num(area[2]) + ", latitude " + Num(area[1]) + " to " + Num(area[3]) +
        "): latitude/longitude may be meaningless; name the right CRS with --crs");
    }
  }
  return false;
}

// After the conversion to the local frame: no building whose coordinates are
// not finite or lie absurdly far from the others goes on to the geometry
// filters (CGAL among them).
int DropImplausibleLocal(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  std::vector<std::string>& warnings, const std::string& file)
{
  return DropBuildings(
    polys, ids,
    [](const Polygon& p, std::string& detail) {
      for (const Ring& r : p.Rings)
        for (std::size_t i = 0; i < r.Coords.size(); ++i)
          if (!std::isfinite(r.Coords[i]) || std::fabs(r.Coords[i]) > MaxLocalDistance)
          {
            detail = "local coordinate " + Num(r.Coords[i]) + " m";
            return true;
          }
      return false;
    },
    "not finite or over 1000 km from the other buildings in the local frame", warnings, file);
}

namespace
{
using FlatRing =
  boost::geometry::model::ring<boost::geometry::model::d2::point_xy<double>, true, false>;

// Whether a ring crosses itself, tested in its own plane: the 2-D projection
// along the dominant axis of its Newell normal keeps every crossing.
bool RingCrosses(const Ring& r, FlatRing& flat)
{
  const std::size_t n = r.Coords.size() / 3;
  if (n < 4) // a triangle cannot cross itself
    return false;
  const std::array<double, 3> normal = NewellNormal(r.Coords);
  // A ring that crosses itself can have a Newell normal near zero (a bow
  // tie's two halves cancel): then the plane of its most spread points.
  const double* p0 = &r.Coords[0];
  auto sub = [&](std::size_t i, double d[3]) {
    for (int k = 0; k < 3; ++k)
      d[k] = r.Coords[3 * i + k] - p0[k];
  };
  std::size_t far = 0;
  double farD = -1, d[3], f[3], c[3], spread[3] = { 0, 0, 0 }, spreadLen = 0;
  for (std::size_t i = 1; i < n; ++i)
  {
    sub(i, d);
    const double len = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (len > farD)
      farD = len, far = i;
  }
  sub(far, f);
  for (std::size_t i = 1; i < n; ++i)
  {
    sub(i, d);
    c[0] = f[1] * d[2] - f[2] * d[1];
    c[1] = f[2] * d[0] - f[0] * d[2];
    c[2] = f[0] * d[1] - f[1] * d[0];
    const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    if (len > spreadLen)
      spreadLen = len, std::copy(c, c + 3, spread);
  }
  const double newell =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const double* axis = newell > 1e-3 * spreadLen ? normal.data() : spread;
  int drop = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(axis[k]) > std::fabs(axis[drop]))
      drop = k;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  flat.clear();
  for (std::size_t i = 0; i < n; ++i)
    flat.emplace_back(r.Coords[3 * i + u], r.Coords[3 * i + v]);
  return boost::geometry::intersects(flat);
}
}

// Accepted but broken rings, counted for the report (GDAL and PROJ accept
// such data too; the user should know it is there). The rings are tested in
// parallel (a city has millions), then counted in file order, so that the
// example named is the first in the file.
void CountRingDefects(const std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  const std::string& file, std::vector<std::string>& warnings, int& unclosed, int& selfIntersecting)
{
  // Per polygon: its unclosed rings, and its crossing rings.
  std::vector<std::array<int, 2>> defects(polys.size(), { 0, 0 });
  vtkSMPThreadLocal<FlatRing> flats;
  vtkSMPTools::For(0, static_cast<vtkIdType>(polys.size()), [&](vtkIdType begin, vtkIdType end) {
    FlatRing& flat = flats.Local();
    for (vtkIdType pi = begin; pi < end; ++pi)
      for (const Ring& r : polys[pi].Rings)
        if (!r.Coords.empty())
        {
          defects[pi][0] += !r.Closed;
          defects[pi][1] += RingCrosses(r, flat);
        }
  });
  unclosed = selfIntersecting = 0;
  std::string unclosedExample, crossingExample;
  auto where = [&](const Polygon& p) {
    return (p.Id.empty() ? "a polygon" : "polygon '" + p.Id + "'") + " of building '" +
      (p.Building >= 0 ? ids[p.Building] : std::string("?")) + "'";
  };
  for (std::size_t pi = 0; pi < polys.size(); ++pi)
  {
    if (defects[pi][0] && unclosed == 0)
      unclosedExample = where(polys[pi]);
    if (defects[pi][1] && selfIntersecting == 0)
      crossingExample = where(polys[pi]);
    unclosed += defects[pi][0];
    selfIntersecting += defects[pi][1];
  }
  if (unclosed)
    warnings.push_back(file + ": " + std::to_string(unclosed) +
      " rings are not closed (the last point does not repeat the first; closed as read), e.g. in " +
      unclosedExample);
  if (selfIntersecting)
    warnings.push_back(file + ": " + std::to_string(selfIntersecting) +
      " rings intersect themselves (kept; their triangulation may be wrong), e.g. in " +
      crossingExample);
}

std::size_t CountBuildings(const std::vector<Polygon>& polys)
{
  std::vector<char> seen;
  std::size_t count = 0;
  for (const Polygon& p : polys)
  {
    const std::size_t b = static_cast<std::size_t>(p.Building + 1); // -1 counts as one too
    if (b >= seen.size())
      seen.resize(std::max(b + 1, 2 * seen.size()), 0);
    count += !seen[b];
    seen[b] = 1;
  }
  return count;
}
}
