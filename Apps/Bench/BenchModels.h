// SPDX-License-Identifier: BSD-3-Clause
// The models `urbanlens bench` measures: real files of Data/ and synthetic
// ones made here (towers, replicated districts and files), and the names of
// every row, which `--only` is matched against before anything is measured.
#ifndef BenchModels_h
#define BenchModels_h

#include "vtkPolyData.h" // complete: a Model is copied
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <string>
#include <vector>

namespace urbanlens
{
namespace bench
{
// Geometry + façades of one model, prepared once.
struct Model
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Geometry; // triangles
  vtkSmartPointer<vtkTable> Facades;
  int Building = 0; // -1: all buildings
};

// A panorama model read from Data/: the row's name, the file, the building
// (its id; empty: the first) or all buildings as one.
struct ModelFile
{
  const char* Name;
  const char* File;
  const char* BuildingId;
  bool All;
};

/** The panorama models, in the order of the tables; [2] is the pixel series', [3] the batch's. */
const std::vector<ModelFile>& PanoramaModels();
/** The walls of the generated towers (the camera-count scaling). */
std::vector<int> TowerWalls(bool quick);
std::string TowerName(int walls);
/** The files of the reader table, in Data/. */
const std::vector<const char*>& ReaderFiles();
extern const char* const BigFileRow;   // the >= 200 MB replicated file (not --quick)
extern const char* const CityViewRow;  // the city view on the district x 25
extern const char* const WeightsRow;   // focus weights for 20 000 buildings
extern const char* const CityScaleRow; // `urbanlens city` of 100 000 buildings (not --quick)
extern const char* const RingRow;      // the grown wall rings

/** Every name a row of this run (`quick` or not) is matched by, the runners' own. */
std::vector<std::string> RowNames(bool quick);

/** A model from `file` (Data/), through the CLI's loader; no Geometry after printing its errors. */
Model FromFile(const ModelFile& file, const std::string& dataDir);

/** A round tower of `walls` walls, each about 3 m wide and 10 m high, with a flat roof. */
Model Tower(int walls);

/** The rig whose panorama has about `pixels` pixels (longest side capped at `maxSide`). */
vtkSmartPointer<vtkTable> RigFor(const Model& m, double pixels, int maxSide);

/**
 * A rig with one orthographic camera that sees the whole model from the
 * south, rendering into the same W x H pixels: the flat-cost limit for the
 * same pass, G-buffers and read-back.
 */
vtkSmartPointer<vtkTable> OneCameraRig(vtkPolyData* geometry, int W, int H);

/**
 * A CityGML file of at least `bytes` made of `source`'s cityObjectMembers
 * repeated, every gml:id (and xlink:href to one) given a per-copy prefix so
 * that ids stay unique, in /tmp; its path ("" on failure).
 */
std::string BigReplicatedFile(const std::string& source, double bytes);

/**
 * `city` copied nx x ny times on a grid (buildings renumbered, ids made
 * unique): a real district at the size of the paper's campus model.
 */
vtkSmartPointer<vtkPolyData> Replicate(vtkPolyData* city, int nx, int ny);
}
}

#endif
