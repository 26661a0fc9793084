// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityGMLTriangulator
 * @brief   Triangulates the ring polygons of vtkCityGMLBuildingReader, holes respected.
 *
 * The reader keeps every polygon as its rings (cell array RingIndex: 0 the
 * exterior, 1.. the interior rings, consecutive cells sharing PolygonIndex).
 * This filter turns each polygon into triangles: ear clipping for polygons
 * without holes, vtkContourTriangulator for polygons with holes. Every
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
   * Limits that no real building reaches but a crafted file does: a polygon
   * with more points (all its rings together) or more rings is left out with
   * a warning (defaults 10 000 points, 200 rings). Ear clipping is
   * super-quadratic in the point count: 64 000 points of a self-intersecting
   * wall took 86 s, 1000 rings tens of seconds.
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

  vtkIdType MaximumPolygonPoints = 10000;
  int MaximumRings = 200;
};

#endif
