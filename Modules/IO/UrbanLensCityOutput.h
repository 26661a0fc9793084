// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::IO: vtkCityModelReader's output, every cell array,
// point array and field array its class comment lists, from the polygons
// of a ParsedCity already in the local metric frame.
#ifndef UrbanLensCityOutput_h
#define UrbanLensCityOutput_h

#include "UrbanLensParsedCity.h"

#include <string>
#include <vector>

class vtkPolyData;
class vtkUrbanLensCRS;

namespace urbanlens_io
{
// The frame the polygons are in, for the field data.
struct OutputFrame
{
  std::string FileName;
  std::string Version;
  std::string SrsName; // the CRS used (SrsNameOverride or the file's)
  vtkUrbanLensCRS* CRS = nullptr;
  double Origin[3] = { 0, 0, 0 };
  double Unit[3] = { 1, 1, 1 };
  double OriginLatLonHeight[3] = { 0, 0, 0 };
  bool Geographic = false;
  bool CellIdArrays = true; // the five per-cell id strings (vtkCityModelReader::CellIdArrays)
};

/**
 * Fills `output` (initialized, empty). Texture coordinates that do not fit
 * their ring are left out with one line each in `errors`.
 */
void WriteOutput(const ParsedCity& city, const OutputFrame& frame, vtkPolyData* output,
  std::vector<std::string>& errors);
}

#endif
