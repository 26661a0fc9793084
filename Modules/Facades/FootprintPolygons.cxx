// SPDX-License-Identifier: BSD-3-Clause
#include "FootprintPolygons.h"

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_set_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <sstream>

namespace urbanlens
{
namespace
{
using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using CPoint = Kernel::Point_2;
using CPolygon = CGAL::Polygon_2<Kernel>;
using CPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using CPolygonSet = CGAL::Polygon_set_2<Kernel>;

// CGAL's exact kernel hands doubles to GMP, which traps (SIGFPE) on NaN
// and infinity: no such value may reach a CPoint. Snapping a huge finite
// value can overflow too, so the snapped values are what is checked.
bool SnappedFinite(const Ring2& ring, double grid)
{
  for (const Point2& q : ring)
    if (!std::isfinite(std::round(q[0] / grid) * grid) ||
      !std::isfinite(std::round(q[1] / grid) * grid))
      return false;
  return true;
}

// Snapped copy without repeated points; empty when fewer than 3 remain or
// a coordinate is not finite.
CPolygon ToCGAL(const Ring2& ring, double grid)
{
  CPolygon p;
  if (!SnappedFinite(ring, grid))
    return p;
  for (const Point2& q : ring)
  {
    CPoint c(std::round(q[0] / grid) * grid, std::round(q[1] / grid) * grid);
    if (p.is_empty() || c != *(p.vertices_end() - 1))
    {
      p.push_back(c);
    }
  }
  while (p.size() > 1 && *p.vertices_begin() == *(p.vertices_end() - 1))
  {
    p.erase(p.vertices_end() - 1);
  }
  if (p.size() < 3)
  {
    p.clear();
  }
  return p;
}

Ring2 FromCGAL(const CPolygon& p)
{
  Ring2 r;
  for (auto v = p.vertices_begin(); v != p.vertices_end(); ++v)
  {
    r.push_back({ CGAL::to_double(v->x()), CGAL::to_double(v->y()) });
  }
  return r;
}
}

double SignedArea(const Ring2& ring)
{
  double a = 0.0;
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
  {
    const Point2& p = ring[i];
    const Point2& q = ring[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

namespace
{
// Moves vertices onto nearby vertices and edges of the other polygons'
// rings, inserting the snapped vertices into those edges (T-junctions).
void SnapTogether(std::vector<PolygonWithHoles2>& polys, double eps)
{
  std::vector<Ring2*> rings;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < polys.size(); ++i)
  {
    rings.push_back(&polys[i].Outer);
    owner.push_back(i);
    for (Ring2& h : polys[i].Holes)
    {
      rings.push_back(&h);
      owner.push_back(i);
    }
  }
  const double eps2 = eps * eps;
  // 1. Vertex to vertex: later vertices take the position of earlier ones.
  for (std::size_t a = 0; a < rings.size(); ++a)
    for (Point2& p : *rings[a])
      for (std::size_t b = 0; b < a; ++b)
        for (const Point2& q : *rings[b])
          if ((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) <= eps2)
            p = q;
  // 2. Vertex to edge of another polygon: project, and split that edge.
  for (std::size_t a = 0; a < rings.size(); ++a)
  {
    for (Point2& p : *rings[a])
    {
      for (std::size_t b = 0; b < rings.size(); ++b)
      {
        if (owner[b] == owner[a])
          continue;
        Ring2& r = *rings[b];
        for (std::size_t i = 0; i < r.size(); ++i)
        {
          const Point2 u = r[i], v = r[(i + 1) % r.size()];
          const double dx = v[0] - u[0], dy = v[1] - u[1], l2 = dx * dx + dy * dy;
          if (l2 <= 0)
            continue;
          const double t = ((p[0] - u[0]) * dx + (p[1] - u[1]) * dy) / l2;
          if (t <= 0 || t >= 1)
            continue;
          const Point2 q = { u[0] + t * dx, u[1] + t * dy };
          const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]);
          const bool nearEnd =
            (p[0] - u[0]) * (p[0] - u[0]) + (p[1] - u[1]) * (p[1] - u[1]) <= eps2 ||
            (p[0] - v[0]) * (p[0] - v[0]) + (p[1] - v[1]) * (p[1] - v[1]) <= eps2;
          if (d2 <= eps2 && !nearEnd)
          {
            p = q;
            r.insert(r.begin() + static_cast<std::ptrdiff_t>(i) + 1, q);
            break;
          }
        }
      }
    }
  }
}
}

bool UnionPolygons(std::vector<PolygonWithHoles2> input, double grid, double snapDistance,
  double minHoleWidth, FootprintResult& out)
{
  out = FootprintResult();
  if (!(grid > 0) || !std::isfinite(grid))
  {
    out.Warnings.push_back("footprint snapping grid is not a finite positive size");
    return false;
  }
  if (snapDistance > 0 && input.size() > 1)
  {
    SnapTogether(input, snapDistance);
  }
  CPolygonSet set;
  int used = 0;
  for (std::size_t i = 0; i < input.size(); ++i)
  {
    if (!SnappedFinite(input[i].Outer, grid))
    {
      std::ostringstream s;
      s << "ground polygon " << i
        << " has a non-finite or out-of-range coordinate; left out of the footprint";
      out.Warnings.push_back(s.str());
      continue;
    }
    CPolygon outer = ToCGAL(input[i].Outer, grid);
    if (outer.is_empty() || !outer.is_simple() || outer.area() == 0)
    {
      std::ostringstream s;
      s << "ground polygon " << i
        << " is degenerate or self-intersecting; left out of the footprint";
      out.Warnings.push_back(s.str());
      continue;
    }
    if (outer.is_clockwise_oriented())
    {
      outer.reverse_orientation();
    }
    CPolygonWithHoles pwh(outer);
    CPolygonSet holes;
    bool anyHole = false;
    for (const Ring2& h : input[i].Holes)
    {
      CPolygon hole = ToCGAL(h, grid);
      if (hole.is_empty() || !hole.is_simple() || hole.area() == 0)
      {
        continue;
      }
      if (hole.is_clockwise_oriented())
      {
        hole.reverse_orientation();
      }
      holes.join(hole);
      anyHole = true;
    }
    CPolygonSet piece(pwh);
    if (anyHole)
    {
      piece.difference(holes);
    }
    set.join(piece);
    ++used;
  }
  if (used == 0)
  {
    return false;
  }
  std::vector<CPolygonWithHoles> pieces;
  set.polygons_with_holes(std::back_inserter(pieces));
  if (pieces.empty())
  {
    return false;
  }
  std::size_t main = 0;
  for (std::size_t i = 1; i < pieces.size(); ++i)
  {
    if (pieces[i].outer_boundary().area() > pieces[main].outer_boundary().area())
    {
      main = i;
    }
  }
  auto isSliver = [minHoleWidth](const Ring2& r) {
    double perimeter = 0;
    for (std::size_t i = 0; i < r.size(); ++i)
    {
      const Point2& a = r[i];
      const Point2& b = r[(i + 1) % r.size()];
      perimeter += std::hypot(b[0] - a[0], b[1] - a[1]);
    }
    return perimeter <= 0 || 2.0 * std::fabs(SignedArea(r)) / perimeter < minHoleWidth;
  };
  int slivers = 0;
  auto addPiece = [&](const CPolygonWithHoles& pwh, bool isMain) {
    CPolygon outer = pwh.outer_boundary();
    if (outer.is_clockwise_oriented())
    {
      outer.reverse_orientation();
    }
    out.Rings.push_back(FromCGAL(outer));
    out.RingKind.push_back(isMain ? 0 : 2);
    double area = CGAL::to_double(outer.area());
    if (isMain)
    {
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
      {
        CPolygon hole = *h;
        if (hole.is_counterclockwise_oriented())
        {
          hole.reverse_orientation();
        }
        Ring2 ring = FromCGAL(hole);
        if (isSliver(ring))
        {
          ++slivers;
          continue;
        }
        area += CGAL::to_double(hole.area()); // negative
        out.Rings.push_back(ring);
        out.RingKind.push_back(1);
      }
    }
    else
    {
      for (auto h = pwh.holes_begin(); h != pwh.holes_end(); ++h)
      {
        area -= std::fabs(CGAL::to_double(h->area()));
      }
    }
    return area;
  };
  out.Area = addPiece(pieces[main], true);
  for (std::size_t i = 0; i < pieces.size(); ++i)
  {
    if (i != main)
    {
      out.Area += addPiece(pieces[i], false);
    }
  }
  return true;
}

Ring2 ConvexHull(const std::vector<Point2>& points)
{
  using EPoint = CGAL::Exact_predicates_inexact_constructions_kernel::Point_2;
  std::vector<EPoint> in, hull;
  for (const Point2& p : points)
  {
    if (std::isfinite(p[0]) && std::isfinite(p[1])) // see SnappedFinite
      in.emplace_back(p[0], p[1]);
  }
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
  Ring2 r;
  for (const EPoint& p : hull)
  {
    r.push_back({ p.x(), p.y() });
  }
  return r;
}
}
