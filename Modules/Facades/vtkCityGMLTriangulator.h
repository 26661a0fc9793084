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

protected:
  vtkCityGMLTriangulator() = default;
  ~vtkCityGMLTriangulator() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkCityGMLTriangulator(const vtkCityGMLTriangulator&) = delete;
  void operator=(const vtkCityGMLTriangulator&) = delete;
};

#endif
