// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkUrbanLensRasterIndexFilter
 * @brief   A façade raster index (index.json) read onto the city's façades, for ParaView.
 *
 * Input: the buildings of vtkUrbanLensCityReader (or a module reader's
 * polydata), whose façades (vtkFacadeExtractor) the index is resolved
 * against. FileName names the index (vtkFacadeRasters' JSON, as `urbanlens
 * solar -o DIR` writes DIR/index.json, or one written by hand for any
 * thematic raster). The output is vtkFacadeRasterReader's: one image per
 * façade with a raster, lying on its façade, cell array `Value`.
 */
#ifndef vtkUrbanLensRasterIndexFilter_h
#define vtkUrbanLensRasterIndexFilter_h

#include "UrbanLensParaViewFiltersModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class URBANLENSPARAVIEWFILTERS_EXPORT vtkUrbanLensRasterIndexFilter
  : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkUrbanLensRasterIndexFilter* New();
  vtkTypeMacro(vtkUrbanLensRasterIndexFilter, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The raster index (JSON; raster paths relative to its folder). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

protected:
  vtkUrbanLensRasterIndexFilter() = default;
  ~vtkUrbanLensRasterIndexFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkUrbanLensRasterIndexFilter(const vtkUrbanLensRasterIndexFilter&) = delete;
  void operator=(const vtkUrbanLensRasterIndexFilter&) = delete;

  char* FileName = nullptr;
};

#endif
