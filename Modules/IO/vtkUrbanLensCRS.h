/**
 * @class   vtkUrbanLensCRS
 * @brief   Understands a CityGML srsName and maps CRS coordinates to latitude/longitude.
 *
 * CityGML files name their coordinate reference system in many spellings:
 * `EPSG:25833`, OGC URNs (`urn:ogc:def:crs,crs:EPSG::25832,crs:EPSG::5783`,
 * with or without a version such as `EPSG:6.12:25833`), OGC http URIs
 * (`http://www.opengis.net/def/crs/EPSG/0/25833`) and the German AdV URNs
 * (`urn:adv:crs:ETRS89_UTM32*DE_DHHN92_NH`, `urn:adv:crs:DE_DHDN_3GK4*...`).
 * SetSrsName() parses them into a horizontal EPSG code, an optional vertical
 * one, and a kind (UTM, Gauss-Krüger, Soldner, geographic, other, unknown).
 *
 * Where the kind allows it, ToGeographic() converts CRS coordinates to
 * latitude/longitude (degrees, ETRS89/WGS84) with GeographicLib. Geographic
 * CRSs (EPSG 4326, 4258, 4979, 4937, 6668, 6697) use the EPSG axis order:
 * latitude first.
 */
#ifndef vtkUrbanLensCRS_h
#define vtkUrbanLensCRS_h

#include "UrbanLensIOModule.h"
#include "vtkObject.h"

#include <string>

class URBANLENSIO_EXPORT vtkUrbanLensCRS : public vtkObject
{
public:
  static vtkUrbanLensCRS* New();
  vtkTypeMacro(vtkUrbanLensCRS, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CRSKind
  {
    Unknown = 0,
    UTM,          ///< transverse Mercator UTM zone (ETRS89 or WGS84)
    GaussKrueger, ///< DHDN 3-degree Gauss-Krüger zone (Bessel ellipsoid)
    Soldner,      ///< DHDN Soldner Berlin (EPSG 3068), Cassini-Soldner
    Geographic,   ///< latitude, longitude (degrees) [, ellipsoidal height]
    OtherProjected ///< a projected CRS we recognise but cannot invert
  };

  /**
   * Parse an srsName. Returns false (and leaves Kind == Unknown) when the
   * name is not understood; that is a warning for callers, not a failure.
   */
  bool SetSrsName(const std::string& srsName);
  const std::string& GetSrsName() const { return this->SrsName; }

  ///@{
  /** What SetSrsName() understood. Codes are 0 where unknown. */
  vtkGetMacro(Kind, int);
  vtkGetMacro(EPSG, int);
  vtkGetMacro(VerticalEPSG, int);
  vtkGetMacro(Zone, int);
  ///@}

  /** A human-readable description, e.g. "ETRS89 / UTM zone 33N (EPSG 25833) + DHHN92 height (EPSG 5783)". */
  std::string GetDescription() const;

  /** Kind as a short keyword: "utm", "gauss-krueger", "soldner", "geographic", "projected", "unknown". */
  static const char* KindToString(int kind);

  /** True when ToGeographic() can work for this CRS. */
  bool CanConvertToGeographic() const;

  /** True when coordinates are latitude/longitude degrees (local frame must be ENU). */
  bool IsGeographic() const { return this->Kind == Geographic; }

  /**
   * Convert CRS coordinates (x, y[, h]) to latitude, longitude in degrees
   * (ETRS89 ~ WGS84) and height. Returns false where the CRS does not allow it.
   */
  bool ToGeographic(const double crs[3], double latLonH[3]) const;

protected:
  vtkUrbanLensCRS() = default;
  ~vtkUrbanLensCRS() override = default;

private:
  vtkUrbanLensCRS(const vtkUrbanLensCRS&) = delete;
  void operator=(const vtkUrbanLensCRS&) = delete;

  void Classify();

  std::string SrsName;
  int Kind = Unknown;
  int EPSG = 0;
  int VerticalEPSG = 0;
  int Zone = 0;
  bool South = false;
};

#endif
