// SPDX-License-Identifier: BSD-3-Clause
#include "PolygonTriangulation.h"

#include "vtkPoints.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <cmath>
#include <deque>

namespace urbanlens
{
namespace
{
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo
{
  vtkIdType Id = -1;
};
struct FaceInfo
{
  int Level = -1; // constrained edges crossed from outside; odd: inside
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Crossing edges are refused rather than split: a split needs a new point,
// which the polygon's point ids cannot name.
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds,
  CGAL::No_constraint_intersection_requiring_constructions_tag>;
}

std::vector<vtkIdType> SimplifyRing(
  vtkPoints* points, const std::vector<vtkIdType>& ring, double tolerance)
{
  const std::size_t n = ring.size();
  if (n < 4)
    return ring;
  std::vector<std::array<double, 3>> p(n);
  for (std::size_t i = 0; i < n; ++i)
    points->GetPoint(ring[i], p[i].data());
  auto dist2 = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
      (a[2] - b[2]) * (a[2] - b[2]);
  };
  std::size_t far = 0;
  for (std::size_t i = 1; i < n; ++i)
    if (dist2(p[i], p[0]) > dist2(p[far], p[0]))
      far = i;
  if (far == 0)
    return ring;
  std::vector<char> keep(n, 0);
  keep[0] = keep[far] = 1;
  // Spans of the ring (end exclusive of wrap: `b` may be n, meaning point 0).
  std::vector<std::pair<std::size_t, std::size_t>> spans = { { 0, far }, { far, n } };
  const double tol2 = tolerance * tolerance;
  while (!spans.empty())
  {
    const std::size_t a = spans.back().first, b = spans.back().second;
    spans.pop_back();
    if (b - a < 2)
      continue;
    const std::array<double, 3>& pa = p[a];
    const std::array<double, 3>& pb = p[b % n];
    const double d[3] = { pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2] };
    const double l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    std::size_t worst = a;
    double worstD2 = -1;
    for (std::size_t i = a + 1; i < b; ++i)
    {
      const double e[3] = { p[i][0] - pa[0], p[i][1] - pa[1], p[i][2] - pa[2] };
      double t = l2 > 0 ? (e[0] * d[0] + e[1] * d[1] + e[2] * d[2]) / l2 : 0;
      t = std::min(1.0, std::max(0.0, t));
      const double f[3] = { e[0] - t * d[0], e[1] - t * d[1], e[2] - t * d[2] };
      const double d2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
      if (d2 > worstD2)
        worstD2 = d2, worst = i;
    }
    if (worstD2 > tol2)
    {
      keep[worst] = 1;
      spans.emplace_back(a, worst);
      spans.emplace_back(worst, b);
    }
  }
  std::vector<vtkIdType> out;
  for (std::size_t i = 0; i < n; ++i)
    if (keep[i])
      out.push_back(ring[i]);
  return out.size() >= 3 ? out : ring;
}

bool TriangulateLargePolygon(vtkPoints* points, const std::vector<std::vector<vtkIdType>>& rings,
  const double normal[3], std::vector<std::array<vtkIdType, 3>>& triangles)
{
  const double len =
    std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(len > 0) || !std::isfinite(len))
    return false;
  const double n[3] = { normal[0] / len, normal[1] / len, normal[2] / len };
  // u, v span the plane with u x v = n: the exterior turns counter-clockwise.
  double u[3];
  if (std::fabs(n[0]) <= std::fabs(n[1]) && std::fabs(n[0]) <= std::fabs(n[2]))
    u[0] = 0, u[1] = n[2], u[2] = -n[1];
  else if (std::fabs(n[1]) <= std::fabs(n[2]))
    u[0] = -n[2], u[1] = 0, u[2] = n[0];
  else
    u[0] = n[1], u[1] = -n[0], u[2] = 0;
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u)
    c /= ul;
  const double v[3] = { n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2],
    n[0] * u[1] - n[1] * u[0] };

  // Relative to the first point, so that the 2-D coordinates keep precision.
  double origin[3];
  points->GetPoint(rings.front().front(), origin);
  std::vector<std::pair<K::Point_2, vtkIdType>> input;
  for (const std::vector<vtkIdType>& ring : rings)
    for (vtkIdType id : ring)
    {
      double p[3];
      points->GetPoint(id, p);
      const double d[3] = { p[0] - origin[0], p[1] - origin[1], p[2] - origin[2] };
      const double x = d[0] * u[0] + d[1] * u[1] + d[2] * u[2];
      const double y = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
      if (!std::isfinite(x) || !std::isfinite(y))
        return false;
      input.emplace_back(K::Point_2(x, y), id);
    }

  CDT cdt;
  // Inserted in spatial order (expected O(n log n) in all); a repeated
  // point keeps the id of its first copy.
  using Item = std::pair<K::Point_2, std::size_t>;
  std::vector<Item> order(input.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = { input[i].first, i };
  CGAL::spatial_sort(order.begin(), order.end(),
    CGAL::Spatial_sort_traits_adapter_2<K, CGAL::First_of_pair_property_map<Item>>());
  std::vector<CDT::Vertex_handle> handle(input.size());
  CDT::Face_handle hint;
  for (const Item& item : order)
  {
    const std::size_t i = item.second;
    CDT::Vertex_handle h = cdt.insert(input[i].first, hint);
    if (h->info().Id < 0)
      h->info().Id = input[i].second;
    handle[i] = h;
    hint = h->face();
  }
  try
  {
    std::size_t first = 0;
    for (const std::vector<vtkIdType>& ring : rings)
    {
      const std::size_t m = ring.size();
      for (std::size_t i = 0; i < m; ++i)
      {
        CDT::Vertex_handle a = handle[first + i], b = handle[first + (i + 1) % m];
        if (a != b)
          cdt.insert_constraint(a, b);
      }
      first += m;
    }
  }
  catch (const CDT::Intersection_of_constraints_exception&)
  {
    return false;
  }
  if (cdt.dimension() < 2)
    return true; // all points on one line: no triangle

  // Even-odd: flood each region from outside, one level deeper past every
  // constrained edge.
  std::deque<CDT::Face_handle> border{ cdt.infinite_face() };
  std::deque<CDT::Face_handle> queue;
  int level = 0;
  while (!border.empty())
  {
    std::deque<CDT::Face_handle> next;
    for (CDT::Face_handle start : border)
    {
      if (start->info().Level >= 0)
        continue;
      start->info().Level = level;
      queue.push_back(start);
      while (!queue.empty())
      {
        CDT::Face_handle f = queue.front();
        queue.pop_front();
        for (int i = 0; i < 3; ++i)
        {
          CDT::Face_handle g = f->neighbor(i);
          if (g->info().Level >= 0)
            continue;
          if (cdt.is_constrained(CDT::Edge(f, i)))
            next.push_back(g);
          else
          {
            g->info().Level = level;
            queue.push_back(g);
          }
        }
      }
    }
    border.swap(next);
    ++level;
  }
  for (CDT::Finite_faces_iterator f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
  {
    if (f->info().Level % 2 != 1)
      continue;
    // CGAL's faces turn counter-clockwise in (u, v), as the exterior does.
    triangles.push_back(
      { f->vertex(0)->info().Id, f->vertex(1)->info().Id, f->vertex(2)->info().Id });
  }
  return true;
}
}
