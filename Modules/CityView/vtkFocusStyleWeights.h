// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFocusStyleWeights
 * @brief   Proportions of Phong, Gooch and line drawing from the distance to focus points (Pan et
 * al. 2013, Eq. 1–3).
 *
 * Input: polygons or triangles of vtkCityGMLBuildingReader (or of
 * vtkCityGMLTriangulator) with the cell array `BuildingIndex` and the field
 * array `BuildingIds`. The output is the input geometry, shallow-copied,
 * with:
 * - point array `StyleWeights` (float, 3 components: f_p, f_n, f_l, summing
 *   to 1) when ComputePointWeights is on;
 * - field array `BuildingStyleWeights` (float, 4 components per building:
 *   f_p, f_n, f_l of the building as a whole, and 1 for a landmark);
 * - field array `BuildingFocusDistance` (double per building: the distance
 *   d(b) that entered Eq. 2, infinite beyond the ranked buildings);
 * - field array `FocusPoints` (double, 3 components, local frame);
 * - field array `ZoneBuildingCounts` (3 ints: buildings whose largest
 *   weight is Phong, Gooch, line; landmarks count as Phong).
 *
 * Focus: any number of focus buildings (gml:id of a Building; the focus
 * point is the centre of its 3D bounding box, the paper's §4.2.2) and free
 * focus points in the input's local frame.
 *
 * Distances (§4.2.1): 3D Euclidean, 2D ground Euclidean and 2D city-block
 * between a point and a focus point; and the per-building rank, where the
 * buildings are ordered by the distance of their footprint boxes from the
 * focus building's (a Boost.Geometry R-tree) and d(b_i) = i/n with
 * n = n0 + n1 + n2; the zones are then d0 = n0/n, d1 = (n0+n1)/n, d2 = 1, so
 * that n0 buildings are fully Phong, the next n1 turn Gooch and the next n2
 * turn to lines. A free focus point ranks the buildings from its own
 * position. For building composition under a point metric, a building's
 * distance is that of its bounding box (0 for the box that contains the
 * focus).
 *
 * Several focus points (Eq. 3): the paper weighs focus i by
 * w_i = d_i / sum_j d_j, which gives the farther focus the larger weight,
 * so that a point at one focus is not photorealistic when another focus is
 * far. NearestFocus (the default) takes the zones of the nearest focus,
 * i.e. the union of all foci's zones; InverseDistance weighs by
 * w_i = (1/e_i) / sum_j (1/e_j) with e_i = d_i - d0, the distance beyond
 * focus i's Phong zone, so that inside d0 of any focus f_p = 1 (Eq. 2);
 * PaperWeights is Eq. 3 as printed, for reproducing the paper's figures.
 * See Documentation/cityview.md.
 *
 * A building's zone (ZoneBuildingCounts, the CLI's zone_buildings) is the
 * style with the largest weight in its row of BuildingStyleWeights: Eq. 2
 * and 3 at the distance of its bounding box (0 when the box contains the
 * focus), or its rank, whatever the composition; per-building composition
 * draws exactly that row.
 *
 * Points without a building (BuildingIndex -1, e.g. the ground) follow the
 * point metric; under the rank metric, where metres mean nothing, they take
 * the row of the building whose footprint box is nearest on the ground
 * (FindNearestBuilding).
 *
 * Landmarks (§4.2.2) are always fully Phong: buildings listed with
 * AddLandmark, and buildings whose CityGML attribute named
 * LandmarkAttribute (default "landmark", a generic attribute as read into
 * the field arrays BuildingAttributeIndex/Name/Value) is true, yes or a
 * non-zero number.
 */
#ifndef vtkFocusStyleWeights_h
#define vtkFocusStyleWeights_h

#include "UrbanLensCityViewModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace urbanlens
{
class FootprintRanking;
}

class URBANLENSCITYVIEW_EXPORT vtkFocusStyleWeights : public vtkPolyDataAlgorithm
{
public:
  static vtkFocusStyleWeights* New();
  vtkTypeMacro(vtkFocusStyleWeights, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Metrics
  {
    Euclidean3D = 0,
    Ground2D = 1,
    CityBlock2D = 2,
    BuildingRank = 3
  };
  enum Compositions
  {
    PerPoint = 0,
    PerBuilding = 1
  };
  enum MultiFocusModes
  {
    NearestFocus = 0,
    InverseDistance = 1,
    PaperWeights = 2
  };
  /** "3d", "ground", "cityblock", "rank". */
  static const char* GetMetricName(int metric);
  /** "nearest", "inverse", "paper". */
  static const char* GetMultiFocusName(int mode);

  ///@{
  /** Focus buildings by gml:id (of a Building). */
  void AddFocusBuilding(const std::string& id);
  void RemoveAllFocusBuildings();
  const std::vector<std::string>& GetFocusBuildings() const { return this->FocusBuildings; }
  ///@}

  ///@{
  /** Free focus points in the input's local frame (metres). */
  void AddFocusPoint(double x, double y, double z);
  void RemoveAllFocusPoints();
  int GetNumberOfFreeFocusPoints() const { return static_cast<int>(this->FreeFocusPoints.size()); }
  ///@}

  ///@{
  /** Landmark buildings by gml:id; always fully Phong. */
  void AddLandmark(const std::string& id);
  void RemoveAllLandmarks();
  const std::vector<std::string>& GetLandmarks() const { return this->Landmarks; }
  ///@}

  /**
   * Reads landmark ids from a JSON file: {"landmarks": ["id", ...]} or a
   * plain array of ids. Returns false with a one-line error naming the file
   * and what is wrong.
   */
  static bool ReadLandmarkFile(
    const std::string& path, std::vector<std::string>& ids, std::string& error);

  ///@{
  /** Name of the CityGML attribute that tags landmarks (default "landmark"; empty: none). */
  vtkSetStdStringFromCharMacro(LandmarkAttribute);
  vtkGetCharFromStdStringMacro(LandmarkAttribute);
  ///@}

  ///@{
  /** Distance metric (default Ground2D). */
  vtkSetClampMacro(Metric, int, Euclidean3D, BuildingRank);
  vtkGetMacro(Metric, int);
  ///@}

  ///@{
  /** Zone radii d0 < d1 < d2 in metres for the point metrics (default 30, 90, 200). */
  vtkSetVector3Macro(Zones, double);
  vtkGetVector3Macro(Zones, double);
  ///@}

  ///@{
  /** Buildings per zone n0, n1, n2 for the rank metric (default 3, 10, 30). */
  vtkSetVector3Macro(RankZones, int);
  vtkGetVector3Macro(RankZones, int);
  ///@}

  ///@{
  /** Per point (weights vary over a building) or per building (default PerPoint). */
  vtkSetClampMacro(Composition, int, PerPoint, PerBuilding);
  vtkGetMacro(Composition, int);
  ///@}

  ///@{
  /** How several foci combine (default NearestFocus). */
  vtkSetClampMacro(MultiFocus, int, NearestFocus, PaperWeights);
  vtkGetMacro(MultiFocus, int);
  ///@}

  ///@{
  /**
   * Compute the point array StyleWeights (default on). The multi-style pass
   * evaluates the point weights on the GPU and needs only the per-building
   * table, so an interactive view turns this off.
   */
  vtkSetMacro(ComputePointWeights, bool);
  vtkGetMacro(ComputePointWeights, bool);
  vtkBooleanMacro(ComputePointWeights, bool);
  ///@}

  ///@{
  /** Results of the last update (local frame). */
  const std::vector<std::array<double, 3>>& GetFocusPoints() const { return this->FocusPoints; }
  /** Zone radii in the units of the metric (for the rank metric d0 = n0/n, ...). */
  const double* GetEffectiveZones() const VTK_SIZEHINT(3) { return this->EffectiveZones; }
  ///@}

  /**
   * Index of the building whose footprint box is nearest to ground point
   * (x, y) of the local frame (0 inside it; ties: the nearer box centre,
   * then the lower index), -1 without buildings. Valid after an update.
   */
  int FindNearestBuilding(double x, double y) const;

  /** Maximum number of focus points (the GPU pass holds them in a uniform array). */
  static constexpr int MaximumFocusPoints = 16;

protected:
  vtkFocusStyleWeights();
  ~vtkFocusStyleWeights() override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFocusStyleWeights(const vtkFocusStyleWeights&) = delete;
  void operator=(const vtkFocusStyleWeights&) = delete;

  std::vector<std::string> FocusBuildings;
  std::vector<std::array<double, 3>> FreeFocusPoints;
  std::vector<std::string> Landmarks;
  std::string LandmarkAttribute = "landmark";
  int Metric = Ground2D;
  double Zones[3] = { 30.0, 90.0, 200.0 };
  int RankZones[3] = { 3, 10, 30 };
  int Composition = PerPoint;
  int MultiFocus = NearestFocus;
  bool ComputePointWeights = true;

  std::vector<std::array<double, 3>> FocusPoints;
  double EffectiveZones[3] = { 0.0, 0.0, 0.0 };

  // What depends on the geometry only, kept while the input is unmodified:
  // a new focus or new zones then cost O(buildings), not a pass over every
  // point (the interactive view changes the focus, never the geometry).
  void UpdateGeometryCache(vtkPolyData* input, int numberOfBuildings);
  vtkPolyData* CachedInput = nullptr;
  vtkMTimeType CachedTime = 0;
  std::vector<std::array<double, 6>> Boxes;
  std::vector<int> PointBuilding;
  std::vector<int> TreeIndex;
  std::unique_ptr<urbanlens::FootprintRanking> Ranking;
};

#endif
