// SPDX-License-Identifier: BSD-3-Clause
// What `urbanlens panorama` reports: a building's JSON object (--json), its
// entry of a batch's index and the index of a batch on several ranks.
#ifndef PanoramaReport_h
#define PanoramaReport_h

#include "vtkType.h"

#include <json/json.h>

#include <string>
#include <vector>

class vtkTable;

// One building's panorama as done: the figures its report gives.
struct PanoramaBuildingReport
{
  std::string Id;
  int Facades = 0;
  vtkIdType Cameras = 0;
  int Size[2] = { 0, 0 };
  double PixelSize = 0;    // metres a pixel
  vtkTable* Rig = nullptr; // the camera table: the layout is read from it
  vtkIdType Triangles = 0;
  int Tiles = 0; // 0: one render target, no tiles
  int TileSize[2] = { 0, 0 };
  // Milliseconds; NaN where not measured (no EXR written).
  double SetupMs = 0, SynthesisMs = 0, StylizationMs = 0, ReadBackMs = 0, RenderMs = 0,
         PictureMs = 0, ExrMs = 0, TilesMs = 0, TotalMs = 0;
  bool Vti = false; // the picture is .vti, not .png
  std::string Picture, Exr;
  int Rank = 0;
};

/** The building's --json object. */
Json::Value PanoramaReportJson(const PanoramaBuildingReport& report);

/** The line a run without --json prints for the building (`generalized`: with --generalize). */
std::string PanoramaReportLine(const PanoramaBuildingReport& report, bool generalized);

/** Its entry in a batch's index: the building, its outputs and rank. */
Json::Value PanoramaIndexEntry(const PanoramaBuildingReport& report);

/** The rows of the rig's layout (1 for a strip or a table without them). */
int LayoutRowCount(vtkTable* rig);

/**
 * DIR/index.json of a batch on several ranks: the file, the number of ranks
 * and the entries (each a Compact document of PanoramaIndexEntry), written
 * complete or not at all.
 */
bool WriteBatchIndex(const std::string& path, const std::string& file, int ranks,
  const std::vector<std::string>& entries, std::string& error);

#endif
