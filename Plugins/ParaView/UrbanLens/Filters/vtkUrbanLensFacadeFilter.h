// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensFacadeFilter
 * @brief   vtkFacadeExtractor on the city reader's partitions, for ParaView.
 *
 * Input: the buildings of vtkUrbanLensCityReader (one partition per
 * building) or a module reader's polydata. Outputs, those of
 * vtkFacadeExtractor: port 0 the façade polygons (FacadeId, FacadeIndex,
 * BuildingIndex, SurfaceId), port 1 the façade table, port 2 the footprint
 * rings, port 3 the building table. The settings are the extractor's.
 */
#ifndef vtkUrbanLensFacadeFilter_h
#define vtkUrbanLensFacadeFilter_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class vtkFacadeExtractor;

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensFacadeFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkUrbanLensFacadeFilter* New();
  vtkTypeMacro(vtkUrbanLensFacadeFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** vtkFacadeExtractor's settings (same ranges and defaults). */
  vtkSetClampMacro(PlanarityTolerance, double, 1e-4, 10.0);
  vtkGetMacro(PlanarityTolerance, double);
  vtkSetClampMacro(AngleTolerance, double, 0.01, 45.0);
  vtkGetMacro(AngleTolerance, double);
  vtkSetClampMacro(FootprintTolerance, double, 0.0, 100.0);
  vtkGetMacro(FootprintTolerance, double);
  vtkSetClampMacro(MinimumWidth, double, 0.0, 100.0);
  vtkGetMacro(MinimumWidth, double);
  vtkSetClampMacro(MinimumArea, double, 0.0, 1000.0);
  vtkGetMacro(MinimumArea, double);
  ///@}

protected:
  vtkUrbanLensFacadeFilter();
  ~vtkUrbanLensFacadeFilter() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensFacadeFilter(const vtkUrbanLensFacadeFilter&) = delete;
  void operator=(const vtkUrbanLensFacadeFilter&) = delete;

  double PlanarityTolerance = 0.05;
  double AngleTolerance = 5.0;
  double FootprintTolerance = 0.5;
  double MinimumWidth = 0.0;
  double MinimumArea = 0.0;
};

#endif
