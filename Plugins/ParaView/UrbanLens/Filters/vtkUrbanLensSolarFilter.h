// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensSolarFilter
 * @brief   vtkSolarExposure on the city reader's partitions, for ParaView.
 *
 * Input: the buildings of vtkUrbanLensCityReader (or a module reader's
 * polydata). The pipeline is the CLI's `urbanlens solar`: the triangulated
 * city (vtkCityGMLTriangulator) casts the shadows, vtkFacadeExtractor's
 * façade table names the façades, vtkSolarExposure computes them. The
 * output is vtkSolarExposure's: one image per façade lying on it, cell
 * arrays `Irradiation` (annual kWh/m²) and `NormalisedIrradiation`.
 *
 * The analysis runs on the whole input (piece 0 of 1): every building's
 * shadow falls on every façade, so under pvserver each rank computes the
 * façades of the buildings it holds, shadowed by those it holds.
 */
#ifndef vtkUrbanLensSolarFilter_h
#define vtkUrbanLensSolarFilter_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

#include <string>

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensSolarFilter
  : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkUrbanLensSolarFilter* New();
  vtkTypeMacro(vtkUrbanLensSolarFilter, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Only this building's façades (gml:id); empty (default): every building's. */
  vtkSetStdStringFromCharMacro(BuildingId);
  vtkGetCharFromStdStringMacro(BuildingId);
  ///@}

  ///@{
  /** vtkSolarExposure's settings (same ranges and defaults). */
  vtkSetClampMacro(Resolution, double, 0.05, 100.0);
  vtkGetMacro(Resolution, double);
  vtkSetClampMacro(TimeStepMinutes, double, 1.0, 240.0);
  vtkGetMacro(TimeStepMinutes, double);
  vtkSetClampMacro(Year, int, 1900, 2100);
  vtkGetMacro(Year, int);
  vtkSetMacro(Shadows, bool);
  vtkGetMacro(Shadows, bool);
  vtkBooleanMacro(Shadows, bool);
  ///@}

protected:
  vtkUrbanLensSolarFilter() = default;
  ~vtkUrbanLensSolarFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensSolarFilter(const vtkUrbanLensSolarFilter&) = delete;
  void operator=(const vtkUrbanLensSolarFilter&) = delete;

  std::string BuildingId;
  double Resolution = 1.0;
  double TimeStepMinutes = 60.0;
  int Year = 2025;
  bool Shadows = true;
};

#endif
