// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBuildingPolygonBuilder
 * @brief   Builds polydata in vtkCityGMLBuildingReader's schema from polygons given in code.
 *
 * For synthetic buildings (tests, benchmarks, generated districts): add
 * buildings and their surface polygons (exterior rings, local frame), and
 * Build() returns polydata with the reader's cell arrays (SurfaceType,
 * SurfaceId, PolygonId, BuildingId, BuildingPartId, BuildingIndex,
 * PolygonIndex, RingIndex, LOD, TextureIndex) and the BuildingIds field
 * array, ready for vtkFacadeExtractor, vtkCityGMLTriangulator and the rest.
 * No georeference is attached.
 */
#ifndef vtkBuildingPolygonBuilder_h
#define vtkBuildingPolygonBuilder_h

#include "UrbanLensFixturesModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

class URBANLENSFIXTURES_EXPORT vtkBuildingPolygonBuilder : public vtkObject
{
public:
  static vtkBuildingPolygonBuilder* New();
  vtkTypeMacro(vtkBuildingPolygonBuilder, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Ring = std::vector<std::array<double, 3>>;

  /** Starts a building; the polygons added next belong to it. Returns its index. */
  int AddBuilding(const std::string& id);

  /** Adds a polygon of the current building (a vtkCityGMLBuildingReader::SurfaceTypes value). */
  void AddPolygon(const Ring& exterior, int surfaceType, const std::string& surfaceId);

  /** The polydata of everything added so far. */
  vtkSmartPointer<vtkPolyData> Build() const;

  void Clear();

protected:
  vtkBuildingPolygonBuilder() = default;
  ~vtkBuildingPolygonBuilder() override = default;

private:
  vtkBuildingPolygonBuilder(const vtkBuildingPolygonBuilder&) = delete;
  void operator=(const vtkBuildingPolygonBuilder&) = delete;

  struct Polygon
  {
    Ring Points;
    int SurfaceType;
    std::string SurfaceId;
    int Building;
  };
  std::vector<std::string> Buildings;
  std::vector<Polygon> Polygons;
};

#endif
