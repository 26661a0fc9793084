// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensLocalFrame
 * @brief   A reader's local metric frame mapped back to the file's CRS and to latitude/longitude.
 *
 * The building readers store points in metres relative to a local origin:
 * shifted and scaled for projected CRSs (local = (CRS - Origin) * unit
 * factor), east-north-up for geographic ones. Readouts and exports need the
 * way back: ToCRS() gives the coordinates as the file writes them (easting,
 * northing, height; latitude, longitude, height for geographic CRSs) and
 * ToLatLon() WGS 84-style latitude/longitude where the CRS allows it.
 * Adding the origin to a local point is right only for metric projected
 * CRSs; for a geographic file it adds metres to degrees.
 */
#ifndef vtkUrbanLensLocalFrame_h
#define vtkUrbanLensLocalFrame_h

#include "UrbanLensIOModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

class vtkCityModelReader;
class vtkUrbanLensCRS;

class URBANLENSIO_EXPORT vtkUrbanLensLocalFrame : public vtkObject
{
public:
  static vtkUrbanLensLocalFrame* New();
  vtkTypeMacro(vtkUrbanLensLocalFrame, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Takes the origin, units and CRS of the reader's last update. */
  void SetFromReader(vtkCityModelReader* reader);

  /** True when the CRS coordinates are latitude, longitude and height. */
  bool IsGeographic() const { return this->Geographic; }

  /** Local metres to the file's CRS coordinates. */
  void ToCRS(const double local[3], double crs[3]) const;

  /** Local metres to latitude, longitude (degrees) and height; false where the CRS cannot say. */
  bool ToLatLon(const double local[3], double latLonH[3]) const;

protected:
  vtkUrbanLensLocalFrame() = default;
  ~vtkUrbanLensLocalFrame() override = default;

private:
  vtkUrbanLensLocalFrame(const vtkUrbanLensLocalFrame&) = delete;
  void operator=(const vtkUrbanLensLocalFrame&) = delete;

  double Origin[3] = { 0, 0, 0 };
  double Unit[3] = { 1, 1, 1 };
  bool Geographic = false;
  vtkSmartPointer<vtkUrbanLensCRS> CRS;
};

#endif
