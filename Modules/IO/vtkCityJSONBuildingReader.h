// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityJSONBuildingReader
 * @brief   Reads CityJSON 1.0, 1.1 and 2.0 buildings into vtkCityModelReader's output schema.
 *
 * CityJSON (https://www.cityjson.org) is the JSON encoding of the CityGML
 * data model, the form the Dutch 3D BAG and many converters publish. This
 * reader fills the same parsed form (UrbanLensParsedCity.h) as its sibling
 * vtkCityGMLBuildingReader, so everything after parsing is shared through
 * their superclass vtkCityModelReader: LoD selection (SetLOD;
 * CityJSON's "2.2"-style LoDs count by their whole part, the highest
 * sub-LoD of each whole LoD is used), normal classification of geometry
 * without semantics (SurfaceDerived), surface ids, plausibility checks, the
 * CRS through PROJ (`metadata.referenceSystem`), the local frame and every
 * cell and field array.
 *
 * Read: `Building` objects with their `BuildingPart` children; geometries
 * MultiSurface, CompositeSurface, Solid, MultiSolid and CompositeSolid;
 * `transform` (scale, translate) or plain vertices; `semantics` (WallSurface,
 * RoofSurface, ..., Window, Door; every semantic polygon is a surface of
 * its own, id "BUILDING/Type[k]", since CityJSON's semantic objects are
 * shared by many polygons and carry no identity); `attributes` into the
 * BuildingAttribute* field arrays (strings as written, numbers and booleans
 * as JSON writes them); geometry templates (`GeometryInstance`: the
 * template's vertices through the instance's 4x4 matrix, plus its reference
 * point; the template's LoD and semantics); textures (`appearance`: the
 * first texture theme by name, images and `vertices-texture` into the same
 * TCoords, TextureIndex and TextureFiles as CityGML's ParameterizedTexture).
 * Not read: materials, objects that are not buildings.
 */
#ifndef vtkCityJSONBuildingReader_h
#define vtkCityJSONBuildingReader_h

#include "UrbanLensIOModule.h"
#include "vtkCityModelReader.h"

class URBANLENSIO_EXPORT vtkCityJSONBuildingReader : public vtkCityModelReader
{
public:
  static vtkCityJSONBuildingReader* New();
  vtkTypeMacro(vtkCityJSONBuildingReader, vtkCityModelReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * True when the file looks like CityJSON: a `.json`/`.cityjson` name, or
   * content whose first non-blank character is '{'.
   */
  static bool CanReadFile(const char* fileName);

  /** A new reader for the file: vtkCityJSONBuildingReader for CityJSON, else
   * vtkCityGMLBuildingReader (the caller owns it). */
  static vtkCityModelReader* NewReaderFor(const char* fileName);

protected:
  vtkCityJSONBuildingReader() = default;
  ~vtkCityJSONBuildingReader() override = default;

  /** The whole document through jsoncpp, then its buildings into `city`. */
  bool ReadFile(urbanlens_io::ParsedCity& city) override;

private:
  vtkCityJSONBuildingReader(const vtkCityJSONBuildingReader&) = delete;
  void operator=(const vtkCityJSONBuildingReader&) = delete;
};

#endif
