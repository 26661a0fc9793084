// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityGMLTriangulator
 * @brief   Triangulates the ring polygons of vtkCityGMLBuildingReader, holes respected.
 *
 * The reader keeps every polygon as its rings (cell array RingIndex: 0 the
 * exterior, 1.. the interior rings, consecutive cells sharing PolygonIndex).
 * This filter turns each polygon into triangles: ear clipping for polygons
 * without holes, vtkContourTriangulator for polygons with holes, and for
 * polygons of more than LargePolygonPoints points a constrained Delaunay
 * triangulation (CGAL), O(n log n) where ear clipping is quadratic. Every
 * triangle keeps the cell data of its polygon's exterior ring; point data
 * (texture coordinates) is passed. An extra cell array `Normal` holds the
 * polygon's unit normal (Newell), so that flat shading does not depend on
 * the triangle's winding.
 */
#ifndef vtkCityGMLTriangulator_h
#define vtkCityGMLTriangulator_h

#include "UrbanLensFacadesModule.h"
#include "vtkPolyDataAlgorithm.h"

class URBANLENSFACADES_EXPORT vtkCityGMLTriangulator : public vtkPolyDataAlgorithm
{
public:
  static vtkCityGMLTriangulator* New();
  vtkTypeMacro(vtkCityGMLTriangulator, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Polygons with more points than this (all rings together; default 1000,
   * above every polygon of the sample data) are triangulated by a
   * constrained Delaunay triangulation of their rings instead of ear
   * clipping: a 100 000-point wall in well under a second instead of
   * minutes. Where such a polygon's rings cross each other it goes to ear
   * clipping if it has at most 10 000 points (EarClippingPoints) and is
   * left out with a warning if it has more.
   */
  vtkSetClampMacro(LargePolygonPoints, vtkIdType, 3, VTK_ID_MAX);
  vtkGetMacro(LargePolygonPoints, vtkIdType);
  ///@}

  ///@{
  /**
   * Metres (default 0.001; 0: off): a polygon of more than
   * LargePolygonPoints points is drawn with the points of its rings that lie
   * within this distance of the line between their neighbours left out
   * (SimplifyRing, Douglas-Peucker), with one warning naming the file. A
   * wall whose 100 000 points lie on its edges is drawn as its corners,
   * exactly as before; a bent one within a millimetre. The panorama's
   * culling compares the triangles of one polygon in pairs, so 100 000 of
   * them took minutes there.
   */
  vtkSetClampMacro(SimplifyTolerance, double, 0.0, 1.0);
  vtkGetMacro(SimplifyTolerance, double);
  ///@}

  /** Ear clipping's limit for polygons whose rings cross (see LargePolygonPoints). */
  static constexpr vtkIdType EarClippingPoints = 10000;

  ///@{
  /**
   * Limits that no real building reaches but a crafted file does: a polygon
   * with more points (all its rings together) or more rings is left out with
   * a warning (defaults 2 000 000 points, 200 rings): the triangulation of a
   * ring of 2 000 000 points holds about a gigabyte; 1000 rings took tens
   * of seconds.
   */
  vtkSetClampMacro(MaximumPolygonPoints, vtkIdType, 3, VTK_ID_MAX);
  vtkGetMacro(MaximumPolygonPoints, vtkIdType);
  vtkSetClampMacro(MaximumRings, int, 1, VTK_INT_MAX);
  vtkGetMacro(MaximumRings, int);
  ///@}

protected:
  vtkCityGMLTriangulator() = default;
  ~vtkCityGMLTriangulator() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkCityGMLTriangulator(const vtkCityGMLTriangulator&) = delete;
  void operator=(const vtkCityGMLTriangulator&) = delete;

  vtkIdType LargePolygonPoints = 1000;
  double SimplifyTolerance = 0.001;
  vtkIdType MaximumPolygonPoints = 2000000;
  int MaximumRings = 200;
};

#endif
