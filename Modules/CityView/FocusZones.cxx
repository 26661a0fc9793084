// SPDX-License-Identifier: BSD-3-Clause
#include "FocusZones.h"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

namespace urbanlens
{
std::array<double, 3> ZoneWeights(double d, double d0, double d1, double d2)
{
  if (d <= d0)
    return { 1.0, 0.0, 0.0 };
  if (d <= d1)
  {
    const double t = (d - d0) / (d1 - d0);
    return { 1.0 - t, t, 0.0 };
  }
  if (d <= d2)
  {
    const double t = (d - d1) / (d2 - d1);
    return { 0.0, 1.0 - t, t };
  }
  return { 0.0, 0.0, 1.0 };
}

std::array<double, 3> CombineFoci(
  const std::vector<double>& d, MultiFocusMode mode, double d0, double d1, double d2)
{
  if (d.empty())
    return { 0.0, 0.0, 1.0 };
  if (mode == MultiFocusMode::Nearest)
    return ZoneWeights(*std::min_element(d.begin(), d.end()), d0, d1, d2);
  std::array<double, 3> sum = { 0.0, 0.0, 0.0 };
  double total = 0.0;
  if (mode == MultiFocusMode::Paper)
  {
    const bool anyInfinite =
      std::any_of(d.begin(), d.end(), [](double di) { return !std::isfinite(di); });
    if (anyInfinite)
      return ZoneWeights(std::numeric_limits<double>::infinity(), d0, d1, d2);
    double dsum = 0.0;
    for (double di : d)
      dsum += di;
    for (double di : d)
    {
      const double w = dsum > 0.0 ? di / dsum : 1.0 / static_cast<double>(d.size());
      const auto f = ZoneWeights(di, d0, d1, d2);
      for (int k = 0; k < 3; ++k)
        sum[k] += w * f[k];
    }
    return sum;
  }
  for (double di : d)
  {
    // Within the Phong zone of a focus: Eq. 2 makes it fully Phong, and as
    // e_i -> 0 the weight 1/e_i takes all, so the rule stays continuous.
    if (di <= d0)
      return ZoneWeights(di, d0, d1, d2);
    if (!std::isfinite(di))
      continue;
    const double w = 1.0 / (di - d0);
    const auto f = ZoneWeights(di, d0, d1, d2);
    for (int k = 0; k < 3; ++k)
      sum[k] += w * f[k];
    total += w;
  }
  if (total <= 0.0)
    return { 0.0, 0.0, 1.0 };
  for (int k = 0; k < 3; ++k)
    sum[k] /= total;
  return sum;
}

double PointDistance(FocusMetric metric, const double p[3], const double f[3])
{
  const double dx = p[0] - f[0], dy = p[1] - f[1], dz = p[2] - f[2];
  switch (metric)
  {
    case FocusMetric::Ground2D:
      return std::sqrt(dx * dx + dy * dy);
    case FocusMetric::CityBlock2D:
      return std::abs(dx) + std::abs(dy);
    default:
      return std::sqrt(dx * dx + dy * dy + dz * dz);
  }
}

double BoxDistance(FocusMetric metric, const double box[6], const double f[3])
{
  // The nearest point of the box to f, per axis; the metric of f to it.
  double nearest[3];
  for (int k = 0; k < 3; ++k)
    nearest[k] = std::min(std::max(f[k], box[2 * k]), box[2 * k + 1]);
  return PointDistance(metric, nearest, f);
}

double FootprintBoxDistance(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
  const double gx = std::max({ 0.0, a[0] - b[1], b[0] - a[1] });
  const double gy = std::max({ 0.0, a[2] - b[3], b[2] - a[3] });
  return std::sqrt(gx * gx + gy * gy);
}

using Point2 = bg::model::point<double, 2, bg::cs::cartesian>;
using Box2 = bg::model::box<Point2>;
using Entry = std::pair<Box2, int>;

struct FootprintRanking::Tree
{
  bgi::rtree<Entry, bgi::rstar<16>> RTree;
};

namespace
{
Box2 ToBox(const std::array<double, 4>& b)
{
  return Box2(Point2(b[0], b[2]), Point2(b[1], b[3]));
}
}

FootprintRanking::FootprintRanking(const std::vector<std::array<double, 4>>& boxes)
  : Impl(new Tree)
  , Boxes(boxes)
{
  std::vector<Entry> entries;
  entries.reserve(boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i)
    entries.emplace_back(ToBox(boxes[i]), static_cast<int>(i));
  // The packing constructor (STR bulk loading) builds a better tree, faster.
  this->Impl->RTree = bgi::rtree<Entry, bgi::rstar<16>>(entries.begin(), entries.end());
}

FootprintRanking::~FootprintRanking()
{
  delete this->Impl;
}

std::vector<int> FootprintRanking::Rank(const std::array<double, 4>& focus, int count) const
{
  std::vector<int> rank(this->Boxes.size(), 0);
  if (count <= 0 || this->Boxes.empty())
    return rank;
  const Box2 focusBox = ToBox(focus);
  // The count nearest boxes; the last one's distance bounds the candidates.
  std::vector<Entry> nearest;
  this->Impl->RTree.query(
    bgi::nearest(focusBox, static_cast<unsigned>(count)), std::back_inserter(nearest));
  double limit = 0.0;
  for (const Entry& e : nearest)
    limit = std::max(limit, FootprintBoxDistance(this->Boxes[e.second], focus));
  // Every box as near as the farthest of them (ties at the cut included).
  const double pad = limit * (1.0 + 1e-12) + 1e-9;
  const Box2 window(Point2(focus[0] - pad, focus[2] - pad), Point2(focus[1] + pad, focus[3] + pad));
  std::vector<Entry> candidates;
  this->Impl->RTree.query(bgi::intersects(window), std::back_inserter(candidates));
  const double fcx = 0.5 * (focus[0] + focus[1]), fcy = 0.5 * (focus[2] + focus[3]);
  std::vector<std::tuple<double, double, int>> order;
  for (const Entry& e : candidates)
  {
    const auto& b = this->Boxes[e.second];
    const double d = FootprintBoxDistance(b, focus);
    if (d > limit)
      continue;
    const double cx = 0.5 * (b[0] + b[1]) - fcx, cy = 0.5 * (b[2] + b[3]) - fcy;
    order.emplace_back(d, cx * cx + cy * cy, e.second);
  }
  std::sort(order.begin(), order.end());
  const std::size_t n = std::min(order.size(), static_cast<std::size_t>(count));
  for (std::size_t i = 0; i < n; ++i)
    rank[std::get<2>(order[i])] = static_cast<int>(i) + 1;
  return rank;
}

int FootprintRanking::Nearest(double x, double y) const
{
  if (this->Boxes.empty())
    return -1;
  const std::array<double, 4> point = { x, x, y, y };
  std::vector<Entry> nearest;
  this->Impl->RTree.query(bgi::nearest(Point2(x, y), 1u), std::back_inserter(nearest));
  if (nearest.empty())
    return -1;
  const double limit = FootprintBoxDistance(this->Boxes[nearest[0].second], point);
  const double pad = limit * (1.0 + 1e-12) + 1e-9;
  const Box2 window(Point2(x - pad, y - pad), Point2(x + pad, y + pad));
  std::vector<Entry> candidates;
  this->Impl->RTree.query(bgi::intersects(window), std::back_inserter(candidates));
  std::tuple<double, double, int> best(std::numeric_limits<double>::infinity(), 0.0, -1);
  for (const Entry& e : candidates)
  {
    const auto& b = this->Boxes[e.second];
    const double cx = 0.5 * (b[0] + b[1]) - x, cy = 0.5 * (b[2] + b[3]) - y;
    best =
      std::min(best, std::make_tuple(FootprintBoxDistance(b, point), cx * cx + cy * cy, e.second));
  }
  return std::get<2>(best);
}
}
