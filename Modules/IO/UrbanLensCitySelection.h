// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: which buildings and which LoD of them a
// vtkCityModelReader outputs. The asked buildings (AddBuildingId) and their
// neighbourhood (NeighbourhoodRadius, an x/y box in CRS units, also used
// by the CityGML parser to keep memory to the neighbourhood while
// streaming), and one LoD per building or building part (SetLOD).
#ifndef UrbanLensCitySelection_h
#define UrbanLensCitySelection_h

#include "UrbanLensParsedCity.h"

#include <cstddef>
#include <string>
#include <vector>

namespace urbanlens_io
{
///@{
/** x/y boxes (xmin, xmax, ymin, ymax), raw CRS units. */
void EmptyBox(double box[4]);
void GrowBox(const Polygon& p, double box[4]);
bool BoxesMeet(const double a[4], const double b[4]);
///@}

/** `radius` metres in the units of the CRS `srsName` names (degrees for a geographic one). */
double NeighbourhoodGrowth(const std::string& srsName, double radius);

/** The x/y box of the polygons `wanted` accepts, grown by `grow`. */
template<typename Wanted>
void NeighbourhoodOf(
  const std::vector<Polygon>& polys, Wanted wanted, double grow, double region[4])
{
  EmptyBox(region);
  for (const Polygon& p : polys)
    if (wanted(p))
      GrowBox(p, region);
  region[0] -= grow;
  region[1] += grow;
  region[2] -= grow;
  region[3] += grow;
}

/**
 * Keeps the polygons of the asked buildings (or building parts) and, with
 * radius >= 0, of every other building whose box meets their box grown by
 * radius metres (srsName: the CRS that gives the metres). Nothing asked:
 * keeps all. False, with `error`, when an asked id is not in the file.
 */
bool SelectBuildings(ParsedCity& city, const std::vector<std::string>& asked, double radius,
  const std::string& srsName, const std::string& file, std::string& error);

/**
 * Keeps, per building or building part, the polygons of LoD `lod` (-1: the
 * highest it has; vtkCityModelReader::AllLODs: all of them); those without
 * it are left out with one warning. Returns
 * how many buildings or parts had any polygon.
 */
std::size_t SelectLevelOfDetail(
  ParsedCity& city, int lod, const std::string& file, std::vector<std::string>& warnings);
}

#endif
