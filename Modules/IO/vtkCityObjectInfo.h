// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityObjectInfo
 * @brief   What an analyst asks of a picked surface: ids, type, building and part, area,
 * orientation, attributes.
 *
 * Works on the building readers' output (or anything derived that keeps
 * their cell arrays, e.g. vtkCityGMLTriangulator's triangles). A surface is
 * every polygon cell sharing SurfaceId within one BuildingIndex. Its area is
 * the sum of its polygons' areas (holes are left out where the cells are
 * triangles with the holes cut out); its normal the area-weighted mean of
 * the polygons' Newell normals, whose winding CityGML defines as outward.
 * Azimuth is measured clockwise from the local +y axis (grid north of a
 * projected CRS, north of a geographic file's east-north-up frame), tilt
 * from the upward vertical (0 a flat roof, 90 a wall, 180 a ground surface).
 */
#ifndef vtkCityObjectInfo_h
#define vtkCityObjectInfo_h

#include "UrbanLensIOModule.h"
#include "vtkObject.h"

#include <string>
#include <utility>
#include <vector>

class vtkFieldData;
class vtkPolyData;

class URBANLENSIO_EXPORT vtkCityObjectInfo : public vtkObject
{
public:
  static vtkCityObjectInfo* New();
  vtkTypeMacro(vtkCityObjectInfo, vtkObject);

  struct Surface
  {
    std::string Id;    ///< SurfaceId (unique per file)
    std::string GmlId; ///< the gml:id as written (empty where none)
    std::string Type;  ///< "Wall", "Roof", ...
    std::string BuildingId, PartId;
    int BuildingIndex = -1;
    int Polygons = 0;
    double Area = 0; ///< m²
    double Normal[3] = { 0, 0, 0 };
    double Azimuth = 0; ///< degrees clockwise from +y, [0, 360)
    double Tilt = 0;    ///< degrees from the upward vertical
  };

  /**
   * The surface `surfaceId` of building `buildingIndex` in `polygons` (the
   * reader's output: rings, holes as RingIndex > 0); false where it has no
   * such surface.
   */
  static bool DescribeSurface(
    vtkPolyData* polygons, int buildingIndex, const std::string& surfaceId, Surface& surface);

  /** The building's attributes (name, value), in file order, from the reader's BuildingAttribute*
   * field arrays. */
  static std::vector<std::pair<std::string, std::string>> GetBuildingAttributes(
    vtkFieldData* fd, int buildingIndex);

protected:
  vtkCityObjectInfo() = default;
  ~vtkCityObjectInfo() override = default;

private:
  vtkCityObjectInfo(const vtkCityObjectInfo&) = delete;
  void operator=(const vtkCityObjectInfo&) = delete;
};

#endif
