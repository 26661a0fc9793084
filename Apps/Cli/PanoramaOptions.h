// SPDX-License-Identifier: BSD-3-Clause
// The options of `urbanlens panorama`: declared to CLI11 (each value parsed
// and checked once, there) and the checks of options that depend on each other.
#ifndef PanoramaOptions_h
#define PanoramaOptions_h

#include "CityLoader.h"
#include "Progress.h"

#include "vtkGBufferEXRWriter.h"
#include "vtkMCOPCameraRig.h"
#include "vtkPanoramaStylization.h"

#include <CLI/CLI.hpp>

#include <map>
#include <memory>
#include <string>
#include <vector>

struct PanoramaOptions
{
  std::string File, Building, Output, GBuffer, Thematic, ThematicArray, PanoramaRaster;
  std::string Colormap = "viridis";
  int MaxSize = 2048;
  double Near = 1.0, Far = -1.0; // Far < 0: auto (the building's depth + 1)
  std::vector<double> Range;     // MIN MAX, MIN < MAX (checked by CLI11)
  std::string ProgressMode;
  int Layout = vtkMCOPCameraRig::Rows, ExrLayers = vtkGBufferEXRWriter::AllLayers,
      ExrCompression = vtkGBufferEXRWriter::PIZ, Style = vtkPanoramaStylization::None;
  double Aspect = 3.0, Generalize = 0.0;
  int Tile[2] = { 0, 0 };                    // 0 x 0: no --tile
  std::map<std::string, double> StyleValues; // --edge-depth etc., each in its range
  bool All = false, Json = false, KeepGoing = false, FacadeNumbers = false, NoSurfaceEdges = false;
  bool ColormapGiven = false; // --colormap on the command line, not its default
  ReaderOptions Reader;
};

/**
 * Declares the command's options on `app`, their values going into
 * `options`; returns --colormap, whose presence (not its default) matters.
 */
CLI::Option* AddPanoramaOptions(CLI::App& app, const std::shared_ptr<PanoramaOptions>& options);

/**
 * What CLI11 cannot judge alone (a style parameter without its style, a
 * colour map without a thematic value, the outputs' extensions, the reader
 * options...), in the order the command has always checked it: false after
 * one error line on stderr. Sets `progressMode` and the reader's LoD.
 */
bool CheckPanoramaOptions(PanoramaOptions& options, Progress::Mode& progressMode);

/** --style, --no-surface-edges and the style parameters onto `style`. */
void ApplyStyleOptions(const PanoramaOptions& options, vtkPanoramaStylization* style);

#endif
