// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityModelReader
 * @brief   Abstract base of the building readers: one output schema for every city file format.
 *
 * A subclass parses its format (vtkCityGMLBuildingReader: CityGML 1.0 to
 * 3.0; vtkCityJSONBuildingReader: CityJSON) into the format-independent
 * parsed form (UrbanLensParsedCity.h); everything after that is done here,
 * alike for every format: building selection (AddBuildingId,
 * NeighbourhoodRadius), semantics by reference, LoD selection (SetLOD),
 * coordinate plausibility, the CRS (vtkUrbanLensCRS, SrsNameOverride), the
 * local frame, classification by normal, surface ids, messages and the
 * output. Callers that read either format hold the reader through this
 * class (see vtkCityJSONBuildingReader::NewReaderFor).
 *
 * Every polygon of the chosen LoD that belongs to a building (or one of its
 * building parts) becomes one polygon cell per ring: the exterior ring first
 * (`RingIndex` 0), then its interior rings (`RingIndex` 1, 2, ...). Rings
 * keep their own points, so a polygon's rings never share point ids with
 * another polygon. The triangulated surface, holes respected, is derived
 * from this output by vtkCityGMLTriangulator (UrbanLens::Facades).
 *
 * Cell arrays: `SurfaceType` (see SurfaceTypes), `SurfaceId` (one per
 * thematic-surface element, unique: its gml:id, "~N" appended where the file
 * repeats an id, "OWNER/Type[k]" where it has none; a polygon outside any
 * thematic surface is a surface of its own), `SurfaceGmlId` (the gml:id as
 * written, empty where none), `SurfaceDerived` (1 where the type was
 * classified from the normal, see ClassifyByNormal), `PolygonId`,
 * `BuildingId` (the top-level building's gml:id), `BuildingPartId` (innermost
 * BuildingPart, empty if none), `BuildingIndex`, `PolygonIndex`, `RingIndex`,
 * `LOD`, `TextureIndex` (-1 where untextured), and `MaterialColor` (RGBA,
 * alpha 0 where none) where the file has X3DMaterial appearances (the first
 * material naming the polygon, its surface or its MultiSurface wins). Point
 * array `TCoords` where the file has texture coordinates. With CellIdArrays
 * off the five id strings (SurfaceId to BuildingPartId) are left out.
 *
 * Field data: `FileName`, `CityGMLVersion`, `SrsName`, `CRSDescription`,
 * `CRSKind`, `EPSG`, `VerticalEPSG`, `Origin` (double, CRS units; latitude,
 * longitude, height for geographic CRSs), `OriginLatLonHeight` (NaN where
 * unknown), `LocalFrame` ("shifted" or "enu"), `TextureFiles`,
 * `BuildingIds`, `BuildingLOD` (the LoD each output building was read
 * from), `UnitFactor` (metres per CRS unit along x, y, z: local = (CRS -
 * Origin) * UnitFactor), `FileSrsName` (the file's own srsName where
 * SrsNameOverride replaced it).
 *
 * Building attributes, one row per attribute of an output building (its
 * building parts' included), in file order, in three field arrays of equal
 * length: `BuildingAttributeIndex` (vtkIntArray, the building's
 * BuildingIndex), `BuildingAttributeName` and `BuildingAttributeValue`
 * (vtkStringArray, the value as written, trimmed).
 *
 * City coordinates are large (UTM northings around 5.8e6 m), so points are
 * stored in float32 relative to a local origin kept in double precision;
 * geographic CRSs are converted into a local metric east-north-up frame.
 *
 * Plausibility: coordinates that cannot belong to the declared CRS are
 * reported with one warning each, naming the file and what was assumed:
 * geographic values outside +-90/+-180 that fit longitude first are swapped,
 * values that cannot be degrees at all drop the CRS (read as metres, no
 * latitude/longitude); shells that turn clockwise in latitude-first order
 * (longitude written first) are swapped; projected coordinates outside the
 * CRS's area of use but inside it swapped are swapped, otherwise warned
 * about. A building with a coordinate beyond 1e8 (heights 1e5), or whose
 * local coordinates are not finite or over 1000 km from the origin, is left
 * out with a warning; when no building remains that is an error.
 *
 * Messages: bad input is reported with VTK error events whose messages name
 * the file (and, where the format has them, line and element); they are
 * also kept in GetErrorMessages(). Per-polygon problems skip that polygon
 * and the rest of the file is still read, so a caller may go on with the
 * valid rest (the CLI's `--keep-going`); a file that is missing, empty, not
 * well-formed or not of the format produces no output.
 */
#ifndef vtkCityModelReader_h
#define vtkCityModelReader_h

#include "UrbanLensIOModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>
#include <vector>

class vtkUrbanLensCRS;
namespace urbanlens_io
{
struct ParsedCity;
}

class URBANLENSIO_EXPORT vtkCityModelReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkCityModelReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SurfaceTypes
  {
    OtherSurface = 0,
    WallSurface = 1,
    RoofSurface = 2,
    GroundSurface = 3,
    ClosureSurface = 4,
    OuterCeilingSurface = 5,
    OuterFloorSurface = 6,
    WindowSurface = 7, ///< a bldg:Window / con:Window opening (LoD3, LoD4)
    DoorSurface = 8,   ///< a bldg:Door / con:Door opening
    NumberOfSurfaceTypes = 9
  };
  /** "Wall", "Roof", "Ground", "Closure", "OuterCeiling", "OuterFloor", "Window", "Door" or
   * "Other". */
  static const char* GetSurfaceTypeName(int type);

  ///@{
  /**
   * How polygons of buildings without thematic surfaces are classified
   * (SurfaceDerived 1): by the z component nz of the outward unit normal
   * (orientation taken from the sign of the shell's volume). |nz| <=
   * WallNormalLimit (0.17, within about 10 degrees of vertical) is a wall;
   * nz above it a roof; below -WallNormalLimit a ground surface where the
   * polygon reaches down to within GroundHeightTolerance (0.1 m) of the
   * building's lowest point, otherwise an outer ceiling (an overhang).
   * (Defined with the rest of the classification in UrbanLensCitySurfaces.cxx.)
   */
  static constexpr double WallNormalLimit = 0.17;
  static constexpr double GroundHeightTolerance = 0.1;
  static int ClassifyByNormal(double nz, double polygonMinZ, double buildingMinZ);
  ///@}

  enum LODModes
  {
    HighestLOD = -1, ///< per building, the highest LoD it has
    AllLODs = -2     ///< every LoD each building has, each polygon with its `LOD`
  };

  enum OriginModes
  {
    AutomaticOrigin = 0, ///< centre of the data's bounding box, whole metres
    UserOrigin = 1       ///< the Origin set by the user (CRS units)
  };

  ///@{
  /** The file to read. */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /**
   * Level of detail whose geometry is read: 0 to 4, or HighestLOD (the
   * default), the highest each building (or building part) has. Buildings
   * without the requested LoD are left out, with one warning. AllLODs keeps
   * the polygons of every LoD (one read for a view that switches between
   * them, see vtkBuildingLevelOfDetail); the cell array `LOD` tells them
   * apart and `BuildingLOD` holds each building's highest.
   */
  vtkSetClampMacro(LOD, int, AllLODs, 4);
  vtkGetMacro(LOD, int);
  ///@}

  ///@{
  /**
   * Restrict the output to these buildings (id of a Building or of a
   * BuildingPart). Empty (the default) reads all buildings. An id not in the
   * file is an error that lists some ids the file has.
   */
  void AddBuildingId(const std::string& id);
  ///@}

  ///@{
  /**
   * With building ids set: also keep every other building whose polygons'
   * x/y box comes within this many metres of the asked buildings' box (the
   * neighbours a panorama can show: party walls, occluders). Negative (the
   * default) keeps the asked buildings only. CityGML files are then read
   * twice, streaming, so memory holds the neighbourhood, never the whole
   * file.
   */
  vtkSetMacro(NeighbourhoodRadius, double);
  vtkGetMacro(NeighbourhoodRadius, double);
  void RemoveAllBuildingIds();
  int GetNumberOfBuildingIds() const { return static_cast<int>(this->BuildingIds.size()); }
  ///@}

  ///@{
  /**
   * A CRS that replaces the file's (any form SetSrsName of vtkUrbanLensCRS
   * understands, e.g. "EPSG:25833"); empty (the default) uses the file's.
   * For files with a missing or wrong srsName.
   */
  vtkSetStringMacro(SrsNameOverride);
  vtkGetStringMacro(SrsNameOverride);
  ///@}

  ///@{
  /** How the local origin is chosen (default AutomaticOrigin). */
  vtkSetClampMacro(OriginMode, int, AutomaticOrigin, UserOrigin);
  vtkGetMacro(OriginMode, int);
  ///@}

  ///@{
  /** Origin for UserOrigin mode, in CRS units (lat, lon, h for geographic CRSs). */
  vtkSetVector3Macro(Origin, double);
  vtkGetVector3Macro(Origin, double);
  ///@}

  ///@{
  /** Read texture coordinates and image names (default on). */
  vtkSetMacro(ReadTextures, bool);
  vtkGetMacro(ReadTextures, bool);
  vtkBooleanMacro(ReadTextures, bool);
  ///@}

  ///@{
  /**
   * Write the five per-cell id strings, `SurfaceId`, `SurfaceGmlId`,
   * `PolygonId`, `BuildingId` and `BuildingPartId` (default on). Off, for a
   * consumer that needs only `BuildingIndex` and the field data (the city
   * view): at 100 000 buildings they are 3.5 M strings, some 150 MB at the
   * reader's peak.
   */
  vtkSetMacro(CellIdArrays, bool);
  vtkGetMacro(CellIdArrays, bool);
  vtkBooleanMacro(CellIdArrays, bool);
  ///@}

  ///@{
  /**
   * Limits against crafted files (defaults no real file reaches): the
   * longest XML tag in bytes (default 1 MiB; expat's cost on one huge tag
   * grows with its square; CityJSON has no tags) and the longest id
   * (default 4096 bytes). A file beyond either is refused with an error
   * naming the place.
   */
  vtkSetClampMacro(MaximumTagLength, vtkIdType, 256, VTK_ID_MAX);
  vtkGetMacro(MaximumTagLength, vtkIdType);
  vtkSetClampMacro(MaximumIdLength, vtkIdType, 16, VTK_ID_MAX);
  vtkGetMacro(MaximumIdLength, vtkIdType);
  ///@}

  ///@{
  /** Results of the last update. */
  const double* GetLocalOrigin() const VTK_SIZEHINT(3) { return this->LocalOrigin; }
  /** "1.0", "2.0", "3.0" for CityGML, "CityJSON 2.0" and so on for CityJSON, "unknown". */
  const std::string& GetCityGMLVersion() const { return this->Version; }
  vtkUrbanLensCRS* GetCRS() const { return this->CRS; }
  const std::vector<std::string>& GetErrorMessages() const { return this->Errors; }
  int GetNumberOfSkippedPolygons() const { return this->SkippedPolygons; }
  /** Accepted but broken geometry (each also warned once per file). */
  int GetNumberOfUnclosedRings() const { return this->UnclosedRings; }
  int GetNumberOfSelfIntersectingRings() const { return this->SelfIntersectingRings; }
  /** Buildings left out for absurd or non-finite coordinates. */
  int GetNumberOfImplausibleBuildings() const { return this->ImplausibleBuildings; }
  /** Thematic surfaces whose gml:id repeats an earlier one. */
  int GetNumberOfDuplicateSurfaceIds() const { return this->DuplicateSurfaceIds; }
  ///@}

protected:
  vtkCityModelReader();
  ~vtkCityModelReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * Parses FileName into `city` (raw CRS coordinates, the file's semantics,
   * see UrbanLensParsedCity.h); RequestData does the rest. Returns false,
   * with city.Fatal set, when nothing could be read.
   */
  virtual bool ReadFile(urbanlens_io::ParsedCity& city) = 0;

  /** The ids given to AddBuildingId, for a parser that keeps only those. */
  const std::vector<std::string>& GetBuildingIds() const { return this->BuildingIds; }

private:
  vtkCityModelReader(const vtkCityModelReader&) = delete;
  void operator=(const vtkCityModelReader&) = delete;

  void ReportError(const std::string& message);
  void ReportWarnings(std::vector<std::string>& warnings);
  bool Parse(urbanlens_io::ParsedCity& city, std::string& srsName);
  void ToLocalFrame(
    urbanlens_io::ParsedCity& city, bool geographic, double unit[3], double originLatLonHeight[3]);

  char* FileName = nullptr;
  int LOD = HighestLOD;
  char* SrsNameOverride = nullptr;
  std::vector<std::string> BuildingIds;
  int OriginMode = AutomaticOrigin;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  bool ReadTextures = true;
  bool CellIdArrays = true;
  vtkIdType MaximumTagLength = 1 << 20;
  vtkIdType MaximumIdLength = 4096;
  double NeighbourhoodRadius = -1.0;

  double LocalOrigin[3] = { 0.0, 0.0, 0.0 };
  std::string Version;
  vtkUrbanLensCRS* CRS;
  std::vector<std::string> Errors;
  int SkippedPolygons = 0;
  int UnclosedRings = 0;
  int SelfIntersectingRings = 0;
  int ImplausibleBuildings = 0;
  int DuplicateSurfaceIds = 0;
};

#endif
