// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::CityView: the paper's zone functions (Pan et al.
// 2013, Eq. 2), the distance metrics of its §4.2.1 and the per-building rank
// from an R-tree of footprint boxes. Kept free of VTK so that the tests can
// check every formula against hand-computed values and brute force.
#ifndef FocusZones_h
#define FocusZones_h

#include <array>
#include <vector>

namespace urbanlens
{
enum class FocusMetric
{
  Euclidean3D = 0,
  Ground2D = 1,
  CityBlock2D = 2,
  BuildingRank = 3
};

/** (f_p, f_n, f_l) of a distance d for zones d0 < d1 < d2 (Eq. 2); sums to 1. */
std::array<double, 3> ZoneWeights(double d, double d0, double d1, double d2);

enum class MultiFocusMode
{
  Nearest = 0,
  InverseDistance = 1,
  Paper = 2
};

/**
 * Combines the distances of one point from several foci into (f_p, f_n,
 * f_l):
 * - Nearest: the zones of the nearest focus;
 * - InverseDistance: the zone weights of each focus weighted by
 *   w_i = (1/e_i) / sum(1/e_j), e_i = d_i - d0 the distance beyond focus
 *   i's Phong zone, so that inside d0 of any focus f_p = 1 as Eq. 2 says
 *   (those foci take all), and the weights are continuous at d0; infinite
 *   distances weigh 0; with none finite the point is all line;
 * - Paper: Eq. 3 as printed, w_i = d_i / sum d_j (the farther focus weighs
 *   more; all at distance 0: equal weights; infinite distances share all
 *   the weight, i.e. the point is all line).
 */
std::array<double, 3> CombineFoci(
  const std::vector<double>& d, MultiFocusMode mode, double d0, double d1, double d2);

/** Distance of point p from focus f under a point metric (not BuildingRank). */
double PointDistance(FocusMetric metric, const double p[3], const double f[3]);

/**
 * Distance of an axis-aligned box (xmin,xmax,ymin,ymax,zmin,zmax) from point
 * f under a point metric: 0 inside, else the distance to its nearest point
 * (in 3D, on the ground, or along the axes for the city-block metric).
 */
double BoxDistance(FocusMetric metric, const double box[6], const double f[3]);

/**
 * Ranks buildings by the distance of their 2D footprint boxes (xmin, xmax,
 * ymin, ymax) from a focus box, nearest first, through a Boost.Geometry
 * R-tree. Returns the 1-based rank of each building (the paper's i in
 * d(b_i) = i/n), 0 for the buildings beyond the first `count`. Ties in box
 * distance are broken by centre distance, then by index, so the ranks do not
 * depend on how the tree was built.
 */
class FootprintRanking
{
public:
  explicit FootprintRanking(const std::vector<std::array<double, 4>>& boxes);
  ~FootprintRanking();
  std::vector<int> Rank(const std::array<double, 4>& focus, int count) const;
  /**
   * Index of the box nearest to ground point (x, y), ties broken as in Rank
   * (centre distance, then index); -1 without boxes.
   */
  int Nearest(double x, double y) const;
  FootprintRanking(const FootprintRanking&) = delete;
  FootprintRanking& operator=(const FootprintRanking&) = delete;

private:
  struct Tree;
  Tree* Impl;
  std::vector<std::array<double, 4>> Boxes;
};

/** Box-to-box ground distance used by the ranking (0 when they touch or overlap). */
double FootprintBoxDistance(const std::array<double, 4>& a, const std::array<double, 4>& b);
}

#endif
