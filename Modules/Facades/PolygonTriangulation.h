// SPDX-License-Identifier: BSD-3-Clause
// Triangulation of big polygons in O(n log n): ear clipping (vtkPolygon,
// vtkContourTriangulator) tests every remaining vertex for every ear, so a
// wall ring of 100 000 points took minutes. Small polygons keep ear
// clipping (their triangles stay exactly as they were).
#ifndef urbanlens_PolygonTriangulation_h
#define urbanlens_PolygonTriangulation_h

#include "vtkType.h"

#include <array>
#include <vector>

class vtkPoints;

namespace urbanlens
{
/**
 * Triangulates the polygon whose rings (the exterior first, then holes)
 * hold ids into `points`, in the plane through its points perpendicular to
 * `normal` (the exterior's Newell normal; need not be unit): a constrained
 * Delaunay triangulation of the rings' edges (CGAL, exact predicates), the
 * triangles inside by the even-odd rule. Every triangle uses the input ids
 * only and turns as the exterior does seen along `normal`. Returns false,
 * adding nothing, where edges of the rings cross (a crossing would need new
 * points) or `normal` is zero; repeated points and points on other edges
 * are fine.
 */
/**
 * The ring (ids into `points`, not closed) with every point left out that
 * lies within `tolerance` of the straight line between the points kept
 * around it (Douglas-Peucker, in 3-D; the ring's first point and the one
 * farthest from it are kept). A wall ring whose 100 000 points lie on its
 * few edges becomes those edges' corners. Rings that would keep fewer than
 * three points are returned whole.
 */
std::vector<vtkIdType> SimplifyRing(
  vtkPoints* points, const std::vector<vtkIdType>& ring, double tolerance);

bool TriangulateLargePolygon(vtkPoints* points, const std::vector<std::vector<vtkIdType>>& rings,
  const double normal[3], std::vector<std::array<vtkIdType, 3>>& triangles);
}

#endif
