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
 * Inputs:
 * - port 0 (vtkPolyData): the shadow-casting triangles in the local frame,
 *   e.g. vtkCityGMLTriangulator's output. Latitude and longitude come from
 *   its field data (OriginLatLonHeight, set by vtkCityGMLBuildingReader)
 *   unless set.
 * - port 1 (vtkTable): the façade table, vtkFacadeExtractor's output port 1
 *   (SetFacadesConnection / SetFacadesData).
 * Both ports are required; every piece reads both inputs whole (piece 0 of
 * 1), as the shadows of every building fall on every piece's façades.
 *
 * Output: a vtkPartitionedDataSetCollection with one vtkPartitionedDataSet
 * per façade computed, in façade-table order, each holding one vtkImageData
 * of Width x Height cells (the raster; cell (i, j) is raster value (i, j),
 * rows bottom up). The image lies on its façade as vtkFacadeRasterReader's
 * do (vtkFacadeRasters::AddFacadeImage places both): origin at the façade's
 * left-bottom corner, direction matrix columns Right, Up and Normal of the
 * façade table, spacing the façade's Width/cols and Height/rows (the values
 * were computed 5 cm in front of it). Cell arrays: `Irradiation` (float,
 * annual kWh/m², the active scalars) and `NormalisedIrradiation` (float,
 * Irradiation / GetNormalisation(), in [0, 1]). Each image's field data:
 * `FacadeRow` (idtype, the façade-table row), `BuildingIndex`, `FacadeIndex`
 * (int), `BuildingId` (string) and `MeanIrradiation` (double, kWh/m²); the
 * collection's metadata names each partitioned data set
 * "<BuildingId>_facade<FacadeIndex>" (vtkCompositeDataSet::NAME()). The
 * collection's field data: `Maximum` and `Normalisation` (double, kWh/m²),
 * `RayCount` (long long), `Piece` and `NumberOfPieces` (int).
 *
 * After Update() the same results are also at hand directly: GetRasters()
 * holds the values normalised by GetNormalisation() to [0, 1], ready for
 * vtkPanoramaPass's thematic mapping; GetMaximum(), GetCellValue(),
 * GetFacadeMean() and GetRayCount() give the absolute values.
 * vtkSolarExposureWriter writes the output as EXR rasters with their index.
 *
 * Pieces: the update request's piece (UpdatePiece(piece, pieces, 0), as
 * each rank of an MPI run asks for its own) selects this run's share of the
 * selected façades: round robin, so shares differ by one façade at most.
 * The ranks then agree on one normalisation (SetNormalisation: the largest
 * of their maxima; the ray casting is not run again), and write one set
 * with vtkSolarExposureWriter's steps.
 *
 * Errors are reported with vtkErrorMacro (ErrorEvent) and fail the update:
 * unknown latitude/longitude, a façade table without vtkFacadeExtractor's
 * columns, a selection (BuildingIndex) without façades. A piece may be
 * empty where there are more pieces than façades; the selection as a whole
 * may not.
 *
 * Progress and abort, the vtkAlgorithm way: ProgressEvent after every
 * raster row of every façade (UpdateProgress, the fraction done); an
 * observer may call AbortExecuteOn() to stop it at the next row. An aborted
 * run is no error but keeps nothing (empty output, no rasters, maximum 0,
 * vtkSolarExposureWriter refuses it, GetAborted() true), and is never up to date: the next
 * Update() runs in full.
 */
#ifndef vtkSolarExposure_h
#define vtkSolarExposure_h

#include "UrbanLensThematicModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

#include <string>
#include <vector>

class vtkAlgorithmOutput;
class vtkDataObject;
class vtkFacadeRasters;
class vtkTable;

class URBANLENSTHEMATIC_EXPORT vtkSolarExposure : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkSolarExposure* New();
  vtkTypeMacro(vtkSolarExposure, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The geometry (port 0), or the input of `port`, as vtkPolyDataAlgorithm takes them. */
  void SetInputData(vtkDataObject* geometry);
  void SetInputData(int port, vtkDataObject* input);
  ///@}

  ///@{
  /** The façade table on input port 1 (port 0, the geometry: SetInputConnection/SetInputData). */
  void SetFacadesConnection(vtkAlgorithmOutput* output);
  void SetFacadesData(vtkTable* facades);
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

  /** Whether the last update was stopped by AbortExecute (its result discarded). */
  vtkGetMacro(Aborted, bool);

  ///@{
  /** The piece of the last update (its request), of NumberOfPieces. */
  int GetPiece() const { return this->Piece; }
  int GetNumberOfPieces() const { return this->NumberOfPieces; }
  ///@}

  ///@{
  /**
   * The kWh/m² that 1 in the rasters means: GetMaximum() after an update;
   * set it to the largest maximum of all pieces so that every piece's
   * rasters share one scale (GetRasters() and the output's
   * NormalisedIrradiation are normalised again, without running the
   * analysis again).
   */
  void SetNormalisation(double kWhPerSquareMetre);
  double GetNormalisation() const { return this->Normalisation; }
  ///@}

  /** Normalised rasters per façade-table row. */
  vtkFacadeRasters* GetRasters() { return this->Rasters; }
  /** The largest cell value (kWh/m² per year), the normalisation. */
  double GetMaximum() const { return this->Maximum; }
  /** Annual kWh/m² of one cell (before normalisation); NaN for a façade not computed. */
  double GetCellValue(vtkIdType facadeRow, int i, int j) const;
  /** Mean annual kWh/m² of a façade; NaN for a façade not computed. */
  double GetFacadeMean(vtkIdType facadeRow) const;
  /** Rays cast in the last update. */
  long long GetRayCount() const { return this->RayCount; }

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

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int ComputePipelineMTime(vtkInformation* request, vtkInformationVector** inInfoVec,
    vtkInformationVector* outInfoVec, int requestFromOutputPort, vtkMTimeType* mtime) override;

private:
  vtkSolarExposure(const vtkSolarExposure&) = delete;
  void operator=(const vtkSolarExposure&) = delete;

  int BuildingIndex = -1;
  double Resolution = 1.0;
  double TimeStepMinutes = 60.0;
  int Year = 2025;
  bool Shadows = true;
  bool Aborted = false;
  double Latitude;
  double Longitude;
  vtkFacadeRasters* Rasters;
  double Maximum = 0.0;
  double Normalisation = 0.0;
  int Piece = 0;
  int NumberOfPieces = 1;
  long long RayCount = 0;
  struct Internals;
  Internals* Internal;
};

#endif
