// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeasurementWriter
 * @brief   Writes distance and area measurements in the file's CRS as CSV or GeoJSON.
 *
 * Measurements are taken in the readers' local metric frame; the writer
 * maps every vertex back with vtkUrbanLensLocalFrame, so the numbers can be
 * checked against the city model in any GIS. CSV has one row per vertex:
 * `measurement,kind,value,unit,vertex,x,y,z` (for a geographic CRS
 * `...,lat,lon,h`). GeoJSON is a FeatureCollection of LineStrings
 * (distances) and Polygons (areas, closed rings) with `kind`, `value` and
 * `unit` properties, positions in CRS order easting, northing, height (for
 * geographic CRSs longitude, latitude, height, GeoJSON's order) and the CRS
 * named in a `crs` member. Files are written to a temporary name and
 * renamed, so a failed write leaves an earlier export intact.
 */
#ifndef vtkMeasurementWriter_h
#define vtkMeasurementWriter_h

#include "UrbanLensIOModule.h"
#include "vtkObject.h"

#include <array>
#include <string>
#include <vector>

class vtkUrbanLensLocalFrame;

class URBANLENSIO_EXPORT vtkMeasurementWriter : public vtkObject
{
public:
  static vtkMeasurementWriter* New();
  vtkTypeMacro(vtkMeasurementWriter, vtkObject);

  struct Measurement
  {
    bool Area = false; ///< false: a distance (two points), true: an area (its outline)
    double Value = 0;  ///< m or m²
    std::vector<std::array<double, 3>> Points; ///< local metres
  };

  /** false with a one-line `error` naming the file. */
  static bool WriteCSV(const std::string& file, const std::vector<Measurement>& measurements,
    const vtkUrbanLensLocalFrame* frame, std::string& error);
  static bool WriteGeoJSON(const std::string& file, const std::vector<Measurement>& measurements,
    const vtkUrbanLensLocalFrame* frame, const std::string& srsName, std::string& error);

protected:
  vtkMeasurementWriter() = default;
  ~vtkMeasurementWriter() override = default;

private:
  vtkMeasurementWriter(const vtkMeasurementWriter&) = delete;
  void operator=(const vtkMeasurementWriter&) = delete;
};

#endif
