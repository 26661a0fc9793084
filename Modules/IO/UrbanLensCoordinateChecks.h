// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: can these coordinates belong to the declared
// CRS? vtkCityModelReader's checks before and after the conversion to the
// local frame (axis order, degrees that are not degrees, absurd or
// non-finite values) and its count of accepted but broken rings. Each
// problem is one warning line naming the file; what cannot be placed is
// left out, so nothing non-finite or absurd reaches the geometry filters.
#ifndef UrbanLensCoordinateChecks_h
#define UrbanLensCoordinateChecks_h

#include "UrbanLensParsedCity.h"

#include <cstddef>
#include <string>
#include <vector>

class vtkUrbanLensCRS;

namespace urbanlens_io
{
/**
 * Checks the raw CRS coordinates against the CRS; may swap axes, drop the
 * CRS (degrees that are not degrees: crs->SetSrsName("")) or leave
 * buildings out, each with one warning. Returns whether the coordinates
 * are (still) geographic.
 */
bool CheckCoordinates(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  vtkUrbanLensCRS* crs, const std::string& file, std::vector<std::string>& warnings);

/**
 * In the local frame: leaves out every building with a coordinate that is
 * not finite or over 1000 km from the origin. Returns how many.
 */
int DropImplausibleLocal(std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  std::vector<std::string>& warnings, const std::string& file);

/** Counts unclosed and self-intersecting rings, one warning for each kind found. */
void CountRingDefects(const std::vector<Polygon>& polys, const std::vector<std::string>& ids,
  const std::string& file, std::vector<std::string>& warnings, int& unclosed,
  int& selfIntersecting);

/** How many buildings the polygons belong to. */
std::size_t CountBuildings(const std::vector<Polygon>& polys);
}

#endif
