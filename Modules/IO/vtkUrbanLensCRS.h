// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensCRS
 * @brief   Understands a CityGML srsName and maps CRS coordinates to latitude/longitude with PROJ.
 *
 * CityGML files name their coordinate reference system in many spellings:
 * `EPSG:25833`, OGC URNs (`urn:ogc:def:crs,crs:EPSG::25832,crs:EPSG::5783`,
 * with or without a version such as `EPSG:6.12:25833`), compound URNs
 * (`urn:ogc:def:crs:EPSG::25832+5783`), OGC http URIs
 * (`http://www.opengis.net/def/crs/EPSG/0/25833`), the German AdV URNs
 * (`urn:adv:crs:ETRS89_UTM32*DE_DHHN92_NH`, `urn:adv:crs:DE_DHDN_3GK4*...`)
 * and bare names (`CH1903`). SetSrsName() parses them into a horizontal EPSG
 * code and an optional vertical one; names without a code are mapped by one
 * table (EPSGFromName). PROJ (its EPSG database) then defines the CRS: every
 * EPSG code PROJ knows works, whatever its projection.
 *
 * ToGeographic() converts CRS coordinates to WGS 84 latitude/longitude
 * (degrees) with the transformation PROJ chooses (datum shifts included,
 * e.g. DHDN to ETRS89 through the BETA2007 grid where installed). Axis order:
 * projected coordinates are taken easting first, as CityGML files write them
 * whatever the EPSG axis order; geographic ones latitude first (the EPSG
 * order); names that say otherwise (OGC CRS84, AdV LON-LAT) set
 * GetLongitudeFirst() for the reader to swap.
 *
 * Units come from the CRS: GetUnitFactor() is metres per horizontal CRS unit
 * (0.3048006 for US survey feet), GetVerticalUnitFactor() metres per height
 * unit (the vertical CRS's unit, else the horizontal one for projected CRSs).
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
    UTM,           ///< transverse Mercator UTM zone (ETRS89 or WGS84)
    GaussKrueger,  ///< DHDN 3-degree Gauss-Krüger zone (Bessel ellipsoid)
    Soldner,       ///< DHDN Soldner Berlin (EPSG 3068), Cassini-Soldner
    Geographic,    ///< latitude, longitude (degrees) [, ellipsoidal height]
    OtherProjected ///< any other projected CRS PROJ knows
  };

  /**
   * Parse an srsName. Returns false (and leaves Kind == Unknown) when the
   * name is not understood or PROJ does not know the code; that is a
   * warning for callers, not a failure.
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

  /** Metres per horizontal CRS unit (1 for geographic CRSs and unknown ones). */
  vtkGetMacro(UnitFactor, double);
  /** Metres per height unit. */
  vtkGetMacro(VerticalUnitFactor, double);
  /** The horizontal unit's name as PROJ gives it ("metre", "US survey foot", "degree"). */
  const std::string& GetUnitName() const { return this->UnitName; }

  /** True where the file's geographic coordinates are longitude first (CRS84, AdV LON-LAT). */
  bool GetLongitudeFirst() const { return this->LongitudeFirst; }

  /** A human-readable description from PROJ, e.g. "ETRS89 / UTM zone 33N (EPSG 25833) + DHHN92
   * height (EPSG 5783)". */
  std::string GetDescription() const;

  /** Kind as a short keyword: "utm", "gauss-krueger", "soldner", "geographic", "projected",
   * "unknown". */
  static const char* KindToString(int kind);

  /**
   * The EPSG code of a CRS given by a name without a code (CH1903 -> 21781,
   * CH1903+/LV95 -> 2056, Amersfoort / RD New -> 28992, AdV names, ...), 0
   * where the name is not in the table. Sets longitudeFirst where the name
   * implies longitude-first geographic coordinates.
   */
  static int EPSGFromName(const std::string& name, bool* longitudeFirst = nullptr);

  /** True when ToGeographic() can work for this CRS. */
  bool CanConvertToGeographic() const { return this->Transform != nullptr; }

  /** True when coordinates are latitude/longitude degrees (local frame must be ENU). */
  bool IsGeographic() const { return this->Kind == Geographic; }

  /**
   * Convert CRS coordinates (x, y[, h]: easting first for projected CRSs,
   * latitude first for geographic ones; a reader swaps longitude-first
   * files, see GetLongitudeFirst) to WGS 84 latitude,
   * longitude in degrees and height (the file's, unconverted). Returns false
   * where the CRS does not allow it or the point is outside PROJ's reach.
   */
  bool ToGeographic(const double crs[3], double latLonH[3]) const;

  /**
   * The CRS's area of use as PROJ gives it: west, south, east, north
   * (degrees). Returns false where unknown.
   */
  bool GetAreaOfUse(double westSouthEastNorth[4]) const;

protected:
  vtkUrbanLensCRS();
  ~vtkUrbanLensCRS() override;

private:
  vtkUrbanLensCRS(const vtkUrbanLensCRS&) = delete;
  void operator=(const vtkUrbanLensCRS&) = delete;

  void Reset();
  bool Define();

  std::string SrsName;
  int Kind = Unknown;
  int EPSG = 0;
  int VerticalEPSG = 0;
  int Zone = 0;
  bool LongitudeFirst = false;
  double UnitFactor = 1.0;
  double VerticalUnitFactor = 1.0;
  std::string UnitName;
  std::string Name, VerticalName;

  // PROJ objects (PJ_CONTEXT*, PJ*): one context per CRS object, so that
  // objects in different threads never share one.
  void* Context = nullptr;
  void* Horizontal = nullptr;
  void* Transform = nullptr;
};

#endif
