// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSolarExposure
 * @brief   Annual direct solar irradiation of façades, with shadows cast by the other buildings.
 *
 * For every façade (of one building, or all) a raster of Resolution-metre
 * cells in the façade's own parameterization (vtkFacadeRasters) receives
 * the year's direct irradiation in kWh/m²: for sun positions on the 21st of
 * every month (weighted by the month's days) every TimeStepMinutes through
 * the day, the clear-sky direct normal irradiance times the cosine of the
 * angle between the sun and the façade normal, unless the ray from the
 * cell centre towards the sun hits any triangle of the geometry (ray
 * casting with a vtkStaticCellLocator: shadows of the neighbours and of the
 * building's own parts).
 *
 * Sun position: the NOAA solar calculator's equations (after Meeus,
 * Astronomical Algorithms), good to about 0.01° of elevation for
 * 1800-2100. Direct normal irradiance: Meinel & Meinel (1976),
 * DNI = 1353 W/m² · 0.7^(AM^0.678), with the air mass AM of Kasten & Young
 * (1989). Diffuse and reflected light are not included. The local frame's
 * x and y are taken as east and north (UTM grid convergence, below 2° in a
 * zone, is ignored).
 *
 * Latitude and longitude come from the geometry's field data
 * (OriginLatLonHeight, set by vtkCityGMLBuildingReader) unless set.
 * GetRasters() holds the values normalised by GetMaximum() to [0, 1], ready
 * for vtkPanoramaPass's thematic mapping; Write() stores them as EXR files
 * with a raster index.
 *
 * Pieces: with NumberOfPieces > 1 this object computes only its Piece of
 * the selected façades (round robin, so shares differ by one façade at
 * most), as each rank of an MPI run does. The ranks then agree on one
 * normalisation (SetNormalisation: the largest of their maxima), stage
 * their rasters (StageRasters), and only when every rank has staged its
 * own do they move them into place (CommitRasters) and rank 0 the index of
 * all (StageIndex, CommitIndex): one set, as Write() gives a single process.
 *
 * Compute() sends vtkCommand::ProgressEvent (call data: a double, the
 * fraction done) after every raster row of every façade. An observer may
 * call AbortExecuteOn() to stop it, the vtkAlgorithm way: Compute() then
 * returns false at the next row with GetAborted() true, and nothing of the
 * run is kept (no rasters, maximum 0, Write() refuses).
 */
#ifndef vtkSolarExposure_h
#define vtkSolarExposure_h

#include "UrbanLensThematicModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkFacadeRasters;
class vtkPolyData;
class vtkTable;

class URBANLENSTHEMATIC_EXPORT vtkSolarExposure : public vtkObject
{
public:
  static vtkSolarExposure* New();
  vtkTypeMacro(vtkSolarExposure, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Shadow-casting geometry (triangles, local frame) and the façade table. */
  void SetGeometry(vtkPolyData* triangles);
  void SetFacades(vtkTable* facades);
  ///@}

  ///@{
  /** Building whose façades get rasters; -1 for all (default -1). */
  vtkSetClampMacro(BuildingIndex, int, -1, VTK_INT_MAX);
  vtkGetMacro(BuildingIndex, int);
  ///@}

  ///@{
  /** Raster cell size in metres (default 1). */
  vtkSetClampMacro(Resolution, double, 0.05, 100.0);
  vtkGetMacro(Resolution, double);
  ///@}

  ///@{
  /** Time step of the daily sampling, minutes (default 60). */
  vtkSetClampMacro(TimeStepMinutes, double, 1.0, 240.0);
  vtkGetMacro(TimeStepMinutes, double);
  ///@}

  ///@{
  /** Year of the sun positions (default 2025). */
  vtkSetClampMacro(Year, int, 1900, 2100);
  vtkGetMacro(Year, int);
  ///@}

  ///@{
  /** Cast shadows (default on). */
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  ///@}

  ///@{
  /** Site latitude/longitude (degrees); NaN (default) = from the geometry's georeference. */
  vtkSetMacro(Latitude, double);
  vtkGetMacro(Latitude, double);
  vtkSetMacro(Longitude, double);
  vtkGetMacro(Longitude, double);
  ///@}

  ///@{
  /** This object's piece of the selected façades, of NumberOfPieces (default 0 of 1: all). */
  vtkSetClampMacro(Piece, int, 0, VTK_INT_MAX);
  vtkGetMacro(Piece, int);
  vtkSetClampMacro(NumberOfPieces, int, 1, VTK_INT_MAX);
  vtkGetMacro(NumberOfPieces, int);
  ///@}

  ///@{
  /**
   * Set (by a ProgressEvent observer) to stop a running Compute(); cleared
   * when Compute() starts (default off).
   */
  vtkSetMacro(AbortExecute, bool);
  vtkGetMacro(AbortExecute, bool);
  vtkBooleanMacro(AbortExecute, bool);
  ///@}

  /** Whether the last Compute() was stopped by AbortExecute (its result discarded). */
  vtkGetMacro(Aborted, bool);

  /**
   * Runs the analysis; false with GetErrorMessage() on failure or abort (a
   * piece may be empty where there are more pieces than façades; the
   * selection as a whole may not).
   */
  bool Compute();

  ///@{
  /**
   * The kWh/m² that 1 in the rasters means: GetMaximum() after Compute();
   * set it to the largest maximum of all pieces so that every piece's
   * rasters share one scale (the rasters are normalised again).
   */
  void SetNormalisation(double kWhPerSquareMetre);
  double GetNormalisation() const { return this->Normalisation; }
  ///@}

  /** Normalised rasters per façade-table row. */
  vtkFacadeRasters* GetRasters() { return this->Rasters; }
  /** The largest cell value (kWh/m² per year), the normalisation. */
  double GetMaximum() const { return this->Maximum; }
  /** Annual kWh/m² of one cell (before normalisation). */
  double GetCellValue(vtkIdType facadeRow, int i, int j) const;
  /** Mean annual kWh/m² of a façade. */
  double GetFacadeMean(vtkIdType facadeRow) const;
  /** Rays cast in the last Compute(). */
  long long GetRayCount() const { return this->RayCount; }

  /**
   * Writes one EXR per façade and `index.json` into `directory`, as one
   * set: everything to temporary names first, moved into place only when
   * all are complete (StageRasters, StageIndex, CommitRasters, CommitIndex).
   */
  bool Write(const std::string& directory);

  ///@{
  /**
   * The steps of Write(), for pieces written by several processes.
   * StageRasters writes this piece's rasters to temporary names and gives
   * each one's index entry (a JSON object as text); StageIndex writes the
   * index of `entries` (every piece's) to a temporary name; a target taken
   * by a folder fails either before anything moves. CommitRasters and
   * CommitIndex move what was staged into place, the index last (it names
   * the rest); DiscardStaged removes it. False with GetErrorMessage(), the
   * staged files removed.
   */
  bool StageRasters(const std::string& directory, std::vector<std::string>& entries);
  bool StageIndex(const std::string& directory, const std::vector<std::string>& entries);
  bool CommitRasters();
  bool CommitIndex();
  void DiscardStaged();
  ///@}

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  ///@{
  /** Sun elevation and azimuth (degrees; azimuth clockwise from north) at a UTC time. */
  static void SunPosition(double latitude, double longitude, int year, int month, int day,
    double utcHours, double& elevation, double& azimuth);
  /** Clear-sky direct normal irradiance (W/m²) for a sun elevation (degrees). */
  static double ClearSkyDNI(double elevation);
  ///@}

protected:
  vtkSolarExposure();
  ~vtkSolarExposure() override;

private:
  vtkSolarExposure(const vtkSolarExposure&) = delete;
  void operator=(const vtkSolarExposure&) = delete;

  vtkPolyData* Geometry = nullptr;
  vtkTable* Facades = nullptr;
  int BuildingIndex = -1;
  double Resolution = 1.0;
  double TimeStepMinutes = 60.0;
  int Year = 2025;
  bool Shadows = true;
  bool AbortExecute = false;
  bool Aborted = false;
  double Latitude;
  double Longitude;
  vtkFacadeRasters* Rasters;
  double Maximum = 0.0;
  double Normalisation = 0.0;
  int Piece = 0;
  int NumberOfPieces = 1;
  long long RayCount = 0;
  std::string ErrorMessage;
  struct Internals;
  Internals* Internal;
};

#endif
