// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensStyleWeightsFilter
 * @brief   The city view's focus style weights as point arrays, for ParaView.
 *
 * Input: the buildings of vtkUrbanLensCityReader (or a module reader's
 * polydata). vtkFocusStyleWeights (Pan et al. 2013) computes, from the
 * distance to the focus buildings or points, the proportions of Phong shading, Gooch
 * shading and line drawing the city view blends; the output is the city
 * triangulated as the city view draws it (vtkCityGMLTriangulator), one
 * polydata, with them as point arrays to colour by with ParaView's own
 * colour maps: `PhongWeight`, `GoochWeight`, `LineWeight` (float, summing
 * to 1 at every point) and `StyleWeights` (the three as one vector), plus
 * vtkFocusStyleWeights' field arrays (BuildingStyleWeights,
 * BuildingFocusDistance, FocusPoints, ZoneBuildingCounts). The settings are
 * vtkFocusStyleWeights' (the CLI's `urbanlens city` options).
 */
#ifndef vtkUrbanLensStyleWeightsFilter_h
#define vtkUrbanLensStyleWeightsFilter_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkFocusStyleWeights;

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensStyleWeightsFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkUrbanLensStyleWeightsFilter* New();
  vtkTypeMacro(vtkUrbanLensStyleWeightsFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Focus buildings by gml:id (the CLI's --focus). */
  void AddFocusBuilding(const char* id);
  void RemoveAllFocusBuildings();
  ///@}

  ///@{
  /**
   * Free focus points (the CLI's --focus-point, but) in the input's local
   * frame, the coordinates ParaView shows: a point at a building's centre
   * (its 3D bounding box's) weighs as that building chosen by id. None by
   * default; they add to the focus buildings.
   */
  void AddFocusPoint(double x, double y, double z);
  void RemoveAllFocusPoints();
  ///@}

  ///@{
  /** Landmarks by gml:id: always fully Phong (the CLI's --landmark). */
  void AddLandmark(const char* id);
  void RemoveAllLandmarks();
  ///@}

  ///@{
  /** vtkFocusStyleWeights' settings (same ranges and defaults). */
  void SetMetric(int metric);
  int GetMetric();
  void SetZones(double d0, double d1, double d2);
  void SetRankZones(int n0, int n1, int n2);
  void SetComposition(int composition);
  void SetMultiFocus(int mode);
  ///@}

  vtkMTimeType GetMTime() override;

protected:
  vtkUrbanLensStyleWeightsFilter();
  ~vtkUrbanLensStyleWeightsFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensStyleWeightsFilter(const vtkUrbanLensStyleWeightsFilter&) = delete;
  void operator=(const vtkUrbanLensStyleWeightsFilter&) = delete;

  // Holds the settings, and its geometry cache between focus changes.
  vtkFocusStyleWeights* Weights;
  // Its modification time at the end of the last run: feeding it the input
  // modifies it, which must not count as a change of setting.
  vtkMTimeType WeightsRunTime = 0;
};

#endif
