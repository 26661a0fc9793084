// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: the format-independent form of a parsed city
// file, the one thing a format's parser hands to vtkCityModelReader.
//
// A parser (vtkCityGMLBuildingReader's expat parser, vtkCityJSONBuildingReader's
// JSON converter) fills a ParsedCity with what the file says, untouched:
// raw CRS coordinates (x y z as written, axis order unchecked), the file's
// surfaces, references and attributes, every top-level building id in file
// order, and one line per problem met. vtkCityModelReader::RequestData then
// does everything else, the same for every format: building and LoD
// selection, semantics by reference, repeated polygons, coordinate
// plausibility, CRS and local frame, classification by normal, surface ids,
// and every output array and field array.
#ifndef UrbanLensParsedCity_h
#define UrbanLensParsedCity_h

#include "vtkCityModelReader.h"

#include <array>
#include <string>
#include <unordered_map>
#include <vector>

namespace urbanlens_io
{
struct Ring
{
  std::string Id;               // the key of its texture in ParsedCity::RingTextures, may be empty
  std::vector<double> Coords;   // x y z, CRS units, closing point removed
  std::vector<int> SourceIndex; // index of each kept point in the file's list
  bool Closed = true;           // GML: the last point repeated the first
};

// One thematic-surface element (WallSurface, ..., Window, Door) of the file.
struct Surface
{
  int Type = vtkCityModelReader::OtherSurface;
  std::string GmlId; // as written; may be empty or repeated
  std::string Id;    // unique in the output (see AssignSurfaceIds)
  int Building = -1;
  std::string Owner; // gml:id of the innermost Building/BuildingPart
};

struct Polygon
{
  std::string Id;
  int SurfaceType = vtkCityModelReader::OtherSurface;
  int Surface = -1; // index into ParsedCity::Surfaces, -1 where in no thematic surface
  std::string SurfaceId;
  bool Derived = false;      // SurfaceType classified from the normal
  bool Installation = false; // inside a BuildingInstallation: never classified
  int LodHint = -1;          // lod0FootPrint -> Ground, lod0RoofEdge -> Roof
  int Building = -1;         // index into ParsedCity::BuildingIds
  std::string PartId;
  std::string Container; // gml:id of the innermost MultiSurface/CompositeSurface/Solid around it
  int LOD = 0;
  std::vector<Ring> Rings; // [0] exterior
  bool Valid = true;
};

// A thematic surface naming a polygon written elsewhere (xlink:href).
struct Reference
{
  std::string PolygonId;
  int Surface;
};

struct BuildingAttribute
{
  int Building;
  std::string Name, Value;
};

struct TextureTarget
{
  int Image; // index into ParsedCity::Images
  std::vector<float> UV;
};

// Everything a file gives the output.
struct ParsedCity
{
  std::string Version; // "1.0", "2.0", "3.0" or "CityJSON 2.0"
  std::string SrsName;
  std::vector<std::string> BuildingIds; // top-level buildings, file order
  std::vector<Polygon> Polygons;        // raw CRS coordinates
  std::vector<Surface> Surfaces;
  std::vector<Reference> References;
  std::vector<BuildingAttribute> Attributes;
  std::vector<std::string> Images; // as written, relative to the file's folder or absolute
  std::unordered_map<std::string, TextureTarget> RingTextures; // by Ring::Id
  // X3DMaterial diffuse colours by target gml:id (polygon, surface or geometry aggregate).
  std::unordered_map<std::string, std::array<float, 3>> Materials;
  std::vector<std::string> Errors;   // per-polygon problems, one line each
  std::vector<std::string> Warnings; // one line each
  std::string Fatal;                 // set when nothing could be read
  int Skipped = 0;                   // polygons skipped
};

/**
 * Appends `later`, the city parsed from a later part of the same file, to
 * `city`: its buildings, polygons, surfaces, references and attributes
 * after `city`'s with their indices shifted, its images merged by name,
 * its ring textures and materials where `city` has none for that id (the
 * first in the file wins, as in one pass), its messages after `city`'s.
 */
void AppendCity(ParsedCity& city, ParsedCity&& later);
}

#endif
