// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFacadeRasterReader
 * @brief   Reads a façade raster index (vtkFacadeRasters' JSON) into one image per façade.
 *
 * The pipeline form of vtkFacadeRasters::Load: FileName names the index
 * (its format, the mapping and the checks are vtkFacadeRasters'), input
 * port 0 takes the façade table the index is resolved against
 * (vtkFacadeExtractor's output port 1: SetFacadesConnection /
 * SetFacadesData, or SetInputConnection(0, ...)).
 *
 * Output: a vtkPartitionedDataSetCollection with one vtkPartitionedDataSet
 * per façade that got a raster, in façade-table order, each holding one
 * vtkImageData laid on its façade exactly as vtkSolarExposure's output
 * images (vtkFacadeRasters::AddFacadeImage: origin at the façade's
 * left-bottom corner, direction matrix columns Right, Up, Normal, spacing
 * Width/cols and Height/rows, field data FacadeRow, BuildingIndex,
 * FacadeIndex, BuildingId, the partitioned data set named
 * "<BuildingId>_facade<FacadeIndex>"). The raster values are the cell
 * array `Value` (float, rows bottom up, NaN = no data, the active scalars).
 * A "surface" entry that covers several façades gives each of them an
 * image.
 *
 * GetRasters() holds the same rasters after an update, ready for
 * vtkPanoramaPass's thematic mapping (vtkFacadeRasters::BuildTextures) and
 * vtkFacadeAtlas.
 *
 * Errors are reported with vtkErrorMacro (ErrorEvent), one line naming the
 * file, the texts of vtkFacadeRasters::Load, and fail the update: the
 * output is then empty and GetRasters() holds no raster.
 */
#ifndef vtkFacadeRasterReader_h
#define vtkFacadeRasterReader_h

#include "UrbanLensThematicModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class vtkAlgorithmOutput;
class vtkFacadeRasters;
class vtkTable;

class URBANLENSTHEMATIC_EXPORT vtkFacadeRasterReader
  : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkFacadeRasterReader* New();
  vtkTypeMacro(vtkFacadeRasterReader, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The raster index (JSON; the rasters' paths are relative to its folder). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** The façade table on input port 0. */
  void SetFacadesConnection(vtkAlgorithmOutput* output);
  void SetFacadesData(vtkTable* facades);
  ///@}

  ///@{
  /**
   * vtkFacadeRasters' limits (GetRasters()'s own, with their ranges and
   * defaults): pixels of one raster, pixels of all rasters as texture
   * layers, bytes of the index file. A change re-runs the reader.
   */
  void SetMaximumPixels(long long pixels);
  long long GetMaximumPixels() const;
  void SetMaximumTexturePixels(long long pixels);
  long long GetMaximumTexturePixels() const;
  void SetMaximumIndexBytes(long long bytes);
  long long GetMaximumIndexBytes() const;
  ///@}

  /** The rasters of the last update by façade-table row (none after a failed one). */
  vtkFacadeRasters* GetRasters() { return this->Rasters; }

protected:
  vtkFacadeRasterReader();
  ~vtkFacadeRasterReader() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFacadeRasterReader(const vtkFacadeRasterReader&) = delete;
  void operator=(const vtkFacadeRasterReader&) = delete;

  char* FileName = nullptr;
  vtkFacadeRasters* Rasters;
};

#endif
