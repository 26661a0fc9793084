// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Facades: the 2D polygon work behind footprints,
// done with CGAL's exact kernel so that unions and orientations are robust.
// CGAL stays inside FootprintPolygons.cxx; nothing here includes it.
#ifndef FootprintPolygons_h
#define FootprintPolygons_h

#include <array>
#include <string>
#include <vector>

namespace urbanlens
{
using Point2 = std::array<double, 2>;
using Ring2 = std::vector<Point2>;

struct PolygonWithHoles2
{
  Ring2 Outer;              // counter-clockwise
  std::vector<Ring2> Holes; // clockwise
};

struct FootprintResult
{
  // Ring 0: the outer boundary of the largest piece (counter-clockwise);
  // then its holes (clockwise: building interior on the left), then the
  // outer boundaries of further disjoint pieces (counter-clockwise).
  std::vector<Ring2> Rings;
  std::vector<int> RingKind; // 0 outer of main piece, 1 hole, 2 other piece
  double Area = 0.0;         // all pieces, holes subtracted
  std::vector<std::string> Warnings;
};

/**
 * Union of polygons with holes (any orientation on input; orientation is
 * enforced here). Coordinates are snapped to `grid` (metres) first so that
 * shared edges of adjacent ground polygons coincide exactly. Holes whose
 * mean width (2 area / perimeter) is below `minHoleWidth` are slivers left
 * between ground polygons that nearly touch, not courtyards: they are
 * filled. Before the union, vertices closer than `snapDistance` to another
 * polygon's vertex or edge are moved onto it (and inserted into that edge),
 * so that neighbouring ground polygons whose shared boundary was written
 * with small differences join without slits.
 */
bool UnionPolygons(std::vector<PolygonWithHoles2> input, double grid, double snapDistance,
  double minHoleWidth, FootprintResult& out);

/** Signed area (positive = counter-clockwise). */
double SignedArea(const Ring2& ring);

/** Convex hull, counter-clockwise. */
Ring2 ConvexHull(const std::vector<Point2>& points);
}

#endif
