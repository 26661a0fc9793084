// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityGMLBuildingReader
 * @brief   Reads CityGML 1.0, 2.0 and 3.0 buildings as polygons with their semantics.
 *
 * The CityGML parser of vtkCityModelReader, which documents the settings,
 * the output (one polygon cell per ring with SurfaceType, SurfaceId,
 * BuildingId, ..., the CRS and local origin as field data) and the checks
 * shared with vtkCityJSONBuildingReader.
 *
 * Every polygon of the chosen LoD (see SetLOD) that belongs to a `Building`
 * (or one of its `BuildingPart`s) is read. LoD0 footprints and roof edges,
 * LoD1 to LoD4 solids and multi-surfaces are read; LoD3/LoD4 openings
 * (Window, Door) are surfaces of their own, the walls keep the holes; LoD4
 * interiors (rooms, furniture, interior installations) are skipped.
 * Textures are ParameterizedTexture coordinates and images, colours
 * X3DMaterial diffuse colours.
 *
 * Building attributes read: the generic attributes by their name (1.0/2.0
 * `gen:stringAttribute name="..."`, int/double/date/uri/measure alike; 3.0
 * `genericAttribute` holding `gen:StringAttribute` ... with
 * `gen:name`/`gen:value`) and, under their local element names, `name`
 * (gml:name), `class`, `function`, `usage`, `roofType`, `measuredHeight`,
 * `storeysAboveGround`, `storeysBelowGround`, `yearOfConstruction`,
 * `yearOfDemolition`; only direct children of the Building or BuildingPart
 * count (a surface's gml:name does not).
 *
 * The XML is parsed with expat (which VTK already carries) in one streaming
 * pass, independent of the CityGML version: elements are matched by local
 * name, so 1.0/2.0 `bldg:boundedBy` and 3.0 `core:boundary` read alike.
 * Files compressed with gzip (`.gml.gz`) are read through zlib, streaming.
 *
 * Bad input is reported with VTK error events whose messages name the file,
 * line and element. Per-polygon problems (a posList whose length is not a
 * multiple of its dimension, NaN coordinates, fewer than three distinct
 * points) skip that polygon and the rest of the file is still read; a file
 * that is missing, empty, not well-formed or not CityGML produces no output.
 */
#ifndef vtkCityGMLBuildingReader_h
#define vtkCityGMLBuildingReader_h

#include "UrbanLensIOModule.h"
#include "vtkCityModelReader.h"

class URBANLENSIO_EXPORT vtkCityGMLBuildingReader : public vtkCityModelReader
{
public:
  static vtkCityGMLBuildingReader* New();
  vtkTypeMacro(vtkCityGMLBuildingReader, vtkCityModelReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * A plain file of at least this many bytes (default 16 MiB; 0: never) is
   * parsed in two halves on two threads, split between two top-level
   * members; the output is the one-pass parse's. Not for gzip files, nor for
   * a neighbourhood (its second pass depends on the first).
   */
  vtkSetClampMacro(ParallelBytes, vtkTypeInt64, 0, VTK_TYPE_INT64_MAX);
  vtkGetMacro(ParallelBytes, vtkTypeInt64);
  ///@}

  /** Whether the last read was parsed in two halves (ParallelBytes). */
  vtkGetMacro(ParsedInHalves, bool);

protected:
  vtkCityGMLBuildingReader() = default;
  ~vtkCityGMLBuildingReader() override = default;

  /** The expat parser (UrbanLensCityGMLParser.h); twice, streaming, for a neighbourhood. */
  bool ReadFile(urbanlens_io::ParsedCity& city) override;

private:
  vtkCityGMLBuildingReader(const vtkCityGMLBuildingReader&) = delete;
  void operator=(const vtkCityGMLBuildingReader&) = delete;

  vtkTypeInt64 ParallelBytes = vtkTypeInt64(16) << 20;
  bool ParsedInHalves = false;
};

#endif
