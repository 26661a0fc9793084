// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: what a polygon is (its surface type) and which
// surface it belongs to (its SurfaceId), for vtkCityModelReader: surface
// type names, semantics by reference, repeated polygons, classification by
// normal where the file has no thematic surfaces, unique surface ids.
#ifndef UrbanLensCitySurfaces_h
#define UrbanLensCitySurfaces_h

#include "UrbanLensParsedCity.h"

#include <array>
#include <vector>

namespace urbanlens_io
{
/** The SurfaceTypes value of a CityGML/CityJSON surface type name, -1 if none. */
int SurfaceTypeOfName(const char* name);

/** Newell normal of a ring (x y z triples; length twice the area). */
std::array<double, 3> NewellNormal(const std::vector<double>& coords);

/**
 * Six times the signed volume a ring's fan contributes (divergence theorem):
 * positive overall for a closed shell whose rings turn counter-clockwise
 * seen from outside, as GML requires.
 */
double SignedVolume6(const std::vector<double>& coords);

/**
 * Semantics by reference: a thematic surface may point (xlink:href) at a
 * polygon written inline elsewhere, e.g. inside lod2Solid; that polygon
 * takes the surface.
 */
void ResolveSurfaceReferences(ParsedCity& city);

/**
 * The same polygon read twice (inline in two places, same id and exterior
 * ring) is kept once, the first, with the semantics of a copy in a thematic
 * surface; a repeated id on other geometry is another polygon.
 */
void DropRepeatedPolygons(std::vector<Polygon>& polys);

/**
 * Buildings (or parts) with no thematic surface at all: each polygon gets its
 * type from its normal (vtkCityModelReader::ClassifyByNormal) or its LoD0
 * hint, flagged Derived. Local metric coordinates. Returns how many such
 * buildings or parts there were.
 */
int ClassifyUnthematicPolygons(std::vector<Polygon>& polys);

/**
 * One SurfaceId per thematic-surface element and per polygon outside one
 * (see vtkCityModelReader's SurfaceId). Returns how many surfaces repeat an
 * earlier gml:id.
 */
int AssignSurfaceIds(ParsedCity& city);
}

#endif
