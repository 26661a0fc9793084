// SPDX-License-Identifier: BSD-3-Clause
// The work of `urbanlens panorama` for one building: the pipeline (façade
// triangles, camera rig, layout marks, thematic colouring) set up once for
// the loaded city, then run building by building, from its cameras to its
// files (PNG or VTI, the EXR beside it, or tiles), its report's figures filled.
#ifndef PanoramaJob_h
#define PanoramaJob_h

#include "CityLoader.h"
#include "PanoramaOptions.h"
#include "PanoramaReport.h"

#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeRasters.h"
#include "vtkMCOPCameraRig.h"
#include "vtkNew.h"
#include "vtkPanoramaLayoutMarks.h"

#include <chrono>
#include <string>

class vtkMCOPPanorama;

/** Prints the reader's and the pipeline's warnings gathered so far, once. */
void PrintWarnings(LoadedCity& city);

class PanoramaJob
{
public:
  PanoramaJob(const PanoramaOptions& options, LoadedCity& city, vtkMCOPPanorama* panorama);
  ~PanoramaJob();

  /**
   * Reads --panorama-raster and --thematic's index and sets the colour map:
   * false after an error line (bad input).
   */
  bool LoadThematic();

  enum Result
  {
    Written,     // the building's files are there, the report filled
    NotRendered, // its rendering failed (errors printed): the batch goes on
    Stop         // the command ends, with GetStopCode()
  };

  /**
   * Building `building` (a row of the building table) into `picture` and,
   * where not empty, `exr`; `start` is when its turn began (the report's
   * total). Fills every figure of `report` but its id and rank.
   */
  Result Run(vtkIdType building, const std::string& picture, const std::string& exr,
    std::chrono::steady_clock::time_point start, PanoramaBuildingReport& report);
  int GetStopCode() const { return this->StopCode; }

private:
  Result Fail(int code)
  {
    this->StopCode = code;
    return Stop;
  }

  const PanoramaOptions& Options;
  LoadedCity& City;
  vtkMCOPPanorama* Panorama;
  bool Vti;
  int TileSize[2];
  bool TilesAsked;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkPanoramaLayoutMarks> Marks;
  // Loaded directly, not through vtkFacadeRasterReader: the panorama needs
  // the rasters, not the reader's images of them (a copy of every value).
  vtkNew<vtkFacadeRasters> Rasters;
  vtkFacadeRasters::Raster PanoramaValues;
  int StopCode = 0;
};

#endif
