// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityViewSetup
 * @brief   A focus setup of the city view as one JSON document: foci, attribute queries, metric,
 * zones, composition, multi-focus rule, landmarks, camera.
 *
 * The document (every key optional; a key left out keeps the default):
 * @code{.json}
 * {
 *   "urbanlens_city_setup": 1,
 *   "focus": { "ids": ["BLDG_..."], "points": [[x, y], [x, y, z]], "where": ["roofType=2100"] },
 *   "landmarks": ["BLDG_..."],
 *   "metric": "ground",            // 3d | ground | cityblock | rank
 *   "zones": [30, 90, 200],        // metres, 0 <= d0 < d1 < d2
 *   "rank_zones": [3, 10, 30],     // whole numbers of buildings, 1 to 1000000
 *   "composition": "point",        // point | building
 *   "multi_focus": "nearest",      // nearest | inverse | paper
 *   "importance_lod": false,       // buildings wholly in the line zone drawn coarse
 *   "camera": { "position": [x, y, z], "focal_point": [x, y, z], "view_up": [x, y, z],
 *               "view_angle": 30 }
 * }
 * @endcode
 * Points and the camera are in the model file's CRS (as `--focus-point`),
 * so a setup stays valid when the reader's local origin changes. `where`
 * holds vtkBuildingQuery texts. Read rejects bad JSON, unknown keys, wrong
 * types and values out of range with one line naming the file and the key.
 */
#ifndef vtkCityViewSetup_h
#define vtkCityViewSetup_h

#include "UrbanLensCityViewModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class URBANLENSCITYVIEW_EXPORT vtkCityViewSetup : public vtkObject
{
public:
  static vtkCityViewSetup* New();
  vtkTypeMacro(vtkCityViewSetup, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  struct Camera
  {
    bool Valid = false; ///< false: the view chooses (the CLI fits the zones)
    double Position[3] = { 0, 0, 1 };
    double FocalPoint[3] = { 0, 0, 0 };
    double ViewUp[3] = { 0, 1, 0 };
    double ViewAngle = 30.0; ///< degrees, (0, 180)
  };

  /** The settings, public members: the document's keys one to one. Defaults are the CLI's. */
  struct Settings
  {
    std::vector<std::string> FocusIds;
    std::vector<std::vector<double>> FocusPoints; ///< 2 or 3 numbers each, CRS
    std::vector<std::string> FocusWhere;
    std::vector<std::string> Landmarks;
    int Metric = 1; ///< vtkFocusStyleWeights::Metrics
    double Zones[3] = { 30.0, 90.0, 200.0 };
    int RankZones[3] = { 3, 10, 30 };
    int Composition = 0;        ///< vtkFocusStyleWeights::Compositions
    int MultiFocus = 0;         ///< vtkFocusStyleWeights::MultiFocusModes
    bool ImportanceLOD = false; ///< vtkCityView::SetImportanceLOD
    Camera View;
  };

  Settings& GetSettings() { return this->Values; }
  void SetSettings(const Settings& s)
  {
    this->Values = s;
    this->Modified();
  }

  /**
   * Reads `path` over the defaults. False with a one-line error naming the
   * file and the key where the file cannot be read or is not a valid setup;
   * the settings are then unchanged.
   */
  bool Read(const std::string& path, std::string& error);
  /** Writes every key, atomically (a temporary renamed). False with a one-line error. */
  bool Write(const std::string& path, std::string& error) const;

  /** Checks the settings as Read does (key names in the error). */
  static bool Check(const Settings& s, std::string& error);

protected:
  vtkCityViewSetup() = default;
  ~vtkCityViewSetup() override = default;

private:
  vtkCityViewSetup(const vtkCityViewSetup&) = delete;
  void operator=(const vtkCityViewSetup&) = delete;

  Settings Values;
};

#endif
