// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFacadeExtractor
 * @brief   Per building: footprint, and the walls as planar façades in counter-clockwise footprint
 * order.
 *
 * Input: the polygons of vtkCityGMLBuildingReader (cell arrays SurfaceType,
 * SurfaceId, BuildingIndex, RingIndex; field array BuildingIds).
 *
 * For every building the footprint is the union (CGAL, exact kernel) of its
 * GroundSurface polygons projected to the ground plane. Where a building has
 * no GroundSurface the footprint is derived from the bottom edges of its
 * walls: their horizontal extents are chained into a closed loop (or, when
 * they do not close, their convex hull is used and a warning is given). The
 * outer ring is counter-clockwise seen from above and starts at its
 * south-west-most vertex (smallest x + y); rings of inner courtyards run
 * clockwise, so that the building is always on the left of the travel
 * direction and façade normals point to the right.
 *
 * Walls become façades: the polygons of one WallSurface are grouped into
 * planes (normals within AngleTolerance, every vertex within
 * PlanarityTolerance of the plane); a single polygon that is itself not
 * planar is triangulated first, so a wall that turns a corner becomes
 * several façades and the façade count n is at least the wall count m.
 * Each façade is placed on the footprint ring nearest to its base and
 * ordered by the arc length of its base midpoint; its normal is made to
 * point outward (to the right of the ring's direction).
 *
 * Outputs:
 * - port 0 (vtkPolyData): the façade geometry, cell arrays `FacadeId` (row
 *   in the façade table), `FacadeIndex` (order within the building),
 *   `BuildingIndex`, `SurfaceId`;
 * - port 1 (vtkTable): the façade table, one row per façade, buildings in
 *   input order and façades in footprint order: `BuildingIndex`,
 *   `BuildingId`, `FacadeIndex`, `Ring` (0 outer ring, k > 0 further rings),
 *   `OnFootprint`, `WallIds`, `Centre`(3), `Normal`(3), `Right`(3), `Up`(3),
 *   `Width`, `Height`, `Bottom`, `Top`, `ArcStart`, `ArcEnd`, `Planarity`, `RingKind` (the kind of
 * its ring, as on port 2);
 * - port 2 (vtkPolyData): footprint rings as polygons at the building's
 *   ground height, cell arrays `BuildingIndex`, `RingIndex`, `RingKind`
 *   (0 outer, 1 courtyard, 2 further piece);
 * - port 3 (vtkTable): one row per building: `BuildingIndex`, `BuildingId`,
 *   `Walls`, `Roofs`, `Grounds`, `Closures` (surface counts), `Facades`,
 *   `FootprintArea`, `FootprintDerived`, `GroundHeight`, `Height`.
 */
#ifndef vtkFacadeExtractor_h
#define vtkFacadeExtractor_h

#include "UrbanLensFacadesModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkTable;

class URBANLENSFACADES_EXPORT vtkFacadeExtractor : public vtkPolyDataAlgorithm
{
public:
  static vtkFacadeExtractor* New();
  vtkTypeMacro(vtkFacadeExtractor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Largest distance (m) of a façade vertex from the façade plane (default 0.05). */
  vtkSetClampMacro(PlanarityTolerance, double, 1e-4, 10.0);
  vtkGetMacro(PlanarityTolerance, double);
  ///@}

  ///@{
  /** Largest angle (degrees) between polygon normals of one façade (default 5). */
  vtkSetClampMacro(AngleTolerance, double, 0.01, 45.0);
  vtkGetMacro(AngleTolerance, double);
  ///@}

  ///@{
  /**
   * Largest distance (m) between a façade's base and the footprint for the
   * façade to count as on the footprint (default 0.5). Walls farther away
   * (e.g. of a tower above a lower roof) are still ordered by their nearest
   * footprint position, with OnFootprint = 0.
   */
  vtkSetClampMacro(FootprintTolerance, double, 0.0, 100.0);
  vtkGetMacro(FootprintTolerance, double);
  ///@}

  ///@{
  /** Grid (m) ground polygons are snapped to before their union (default 0.001). */
  vtkSetClampMacro(SnapGrid, double, 1e-6, 1.0);
  vtkGetMacro(SnapGrid, double);
  ///@}

  ///@{
  /**
   * Drop façades narrower than this (m) or with less area (m²). Both default
   * to 0 so that every wall keeps at least one façade (n >= m); only walls
   * with no area at all are left out.
   */
  vtkSetClampMacro(MinimumWidth, double, 0.0, 100.0);
  vtkGetMacro(MinimumWidth, double);
  vtkSetClampMacro(MinimumArea, double, 0.0, 1000.0);
  vtkGetMacro(MinimumArea, double);
  ///@}

  ///@{
  /**
   * A wall polygon that is not planar is triangulated by ear clipping up to
   * this many points (default 1000) and above it by a constrained Delaunay
   * triangulation (CGAL), O(n log n) where ear clipping is quadratic (a bent
   * wall of 100 000 points took minutes). Where such a polygon's edges cross
   * it is ear-clipped if it has at most 10 000 points and left out of the
   * façades with a warning if it has more.
   */
  vtkSetClampMacro(LargePolygonPoints, vtkIdType, 3, VTK_ID_MAX);
  vtkGetMacro(LargePolygonPoints, vtkIdType);
  ///@}

  /** Output helpers. */
  vtkTable* GetFacadeTable();
  vtkPolyData* GetFootprints();
  vtkTable* GetBuildingTable();

protected:
  vtkFacadeExtractor();
  ~vtkFacadeExtractor() override = default;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFacadeExtractor(const vtkFacadeExtractor&) = delete;
  void operator=(const vtkFacadeExtractor&) = delete;

  double PlanarityTolerance = 0.05;
  double AngleTolerance = 5.0;
  double FootprintTolerance = 0.5;
  double SnapGrid = 0.001;
  double GroundSnapDistance = 0.05;
  double MinimumCourtyardWidth = 1.0;
  double MinimumWidth = 0.0;
  double MinimumArea = 0.0;
  vtkIdType LargePolygonPoints = 1000;
};

#endif
