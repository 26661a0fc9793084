// SPDX-License-Identifier: BSD-3-Clause
// The city view's focus options, shared by `urbanlens city` (the picture)
// and `urbanlens export -o OUT.glb --focus ...` (surfaces coloured as the
// view shades them): declared once, judged once, applied to a
// vtkFocusStyleWeights the same way.
#ifndef CityViewOptions_h
#define CityViewOptions_h

#include "vtkCityViewSetup.h"

#include <CLI/CLI.hpp>

#include <array>
#include <string>
#include <vector>

class vtkCityView;
class vtkFocusStyleWeights;
class vtkPolyData;
class vtkRenderer;

/** "a,b,c" into finite numbers; count 2 or 3 where `optionalThird`. */
bool ParseList(const std::string& text, std::vector<double>& values, std::size_t count,
  bool optionalThird = false);

/** An "urbanlens: error:" line on stderr; returns `code` (the exit code). */
int Fail(const std::string& message, int code);

/** The options as given on the command line. */
struct CityViewOptions
{
  std::string LandmarkFile, Metric, Zones, RankZones, Composition, MultiFocus, Setup;
  std::vector<std::string> Focus, FocusPoints, FocusWhere, Landmarks;

  /** Whether any of them was given (the export colours as the city view only then). */
  bool Given() const;
};

/**
 * Declares --focus, --focus-point, --focus-where, --setup, --landmark,
 * --landmarks, --metric, --zones, --rank-zones, --composition and
 * --multi-focus on `command`.
 */
void AddCityViewOptions(CLI::App& command, CityViewOptions& options);

/** What the options and the setup file say, checked, and later resolved against the city. */
struct CityViewFocus
{
  std::vector<std::string> Focus;      // by id, then what --focus-where matched
  std::vector<std::string> NamedFocus; // by id only (what a saved setup keeps)
  std::vector<std::string> Where, Landmarks;
  std::vector<std::vector<std::string>> Matched; // per query, the ids it matched
  std::vector<std::vector<double>> FocusPoints;  // the file's CRS
  std::vector<std::array<double, 3>> LocalFocus; // the reader's local frame
  int Metric = 1, Composition = 0, MultiFocus = 0;
  std::vector<double> Zones, RankZones;
  vtkCityViewSetup::Camera Camera; // the setup file's, where it has one
  bool ImportanceLOD = false;      // the setup file's

  /** Sets the focus, landmarks, metric, zones, composition and multi-focus rule. */
  void Configure(vtkFocusStyleWeights* weights) const;
};

/**
 * Reads the setup file and judges every value; 0, or the exit code after
 * an "urbanlens: error:" line.
 */
int ParseCityViewOptions(const CityViewOptions& options, CityViewFocus& focus);

/** 0 where there is a focus and not too many; else the exit code after an error line. */
int CheckCityViewFoci(const CityViewFocus& focus);

/**
 * Adds the landmarks of --landmarks FILE.json and of `file`.landmarks.json
 * beside the data; 0 or the exit code after an error line.
 */
int ReadCityViewLandmarks(
  const CityViewOptions& options, const std::string& file, CityViewFocus& focus);

/**
 * Against the triangulated city (`city`, its field data): every id named
 * exists, --focus-where queries matched, landmarks once each, the focus
 * points in the local frame (`origin` the reader's local origin). 0 or the
 * exit code after an error line naming `file`.
 */
int ResolveCityViewFocus(
  const std::string& file, vtkPolyData* city, const double origin[3], CityViewFocus& focus);

/**
 * The city command's camera: the setup's, else (view empty) the foci's
 * centre framed with the outer zone around every focus, seen from the south
 * south-west at 45 degrees, else `view` (azimuth, elevation, distance).
 * `centres` are the focus points vtkFocusStyleWeights used, `origin` the
 * local origin.
 */
void PlaceCityViewCamera(vtkCityView* cityView, vtkRenderer* renderer, const CityViewFocus& focus,
  const std::vector<std::array<double, 3>>& centres, const double origin[3],
  const std::vector<double>& view);

#endif
