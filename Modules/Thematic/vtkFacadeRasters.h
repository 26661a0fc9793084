// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFacadeRasters
 * @brief   Thematic rasters on façades, named by surface gml:id in a small JSON index.
 *
 * Index file (paths relative to the index's folder):
 * @code
 * {"rasters": [
 *   {"surface": "GML_5856d7ad-...", "file": "west.exr"},
 *   {"building": "DEBY_LOD2_5744682", "facade": 3, "file": "f3.exr", "channel": "Y"}
 * ]}
 * @endcode
 * A "surface" entry applies to every façade of that WallSurface; a
 * "facade" entry to one façade (index in footprint order). Rasters are
 * OpenEXR (one float channel, or the named one) or any image VTK reads
 * (PNG, TIFF; the first component scaled to [0, 1]). Values are normalised
 * thematic values, nominally in [0, 1]; NaN means no data.
 *
 * Mapping, exactly: a raster of nx x ny pixels covers its façade's
 * rectangle, u along the façade from its left edge (seen from outside) to
 * its Width, v up from its bottom to its Height (vtkFacadeExtractor's
 * Right/Up frame). Pixel column i covers u in [i, i+1) * Width / nx; image
 * row r (EXR rows run top down) covers v in [ny-1-r, ny-r) * Height / ny.
 * Sampling is nearest: a pixel's value is never blended with its neighbours.
 *
 * Errors (one line, naming the file): missing file, wrong channel count,
 * size 0, only NaN, a surface or building id the façade table lacks, a
 * member of the wrong JSON type, a path leaving the index's folder (absolute,
 * "..", or a symbolic link out), a raster over MaximumPixels, rasters over
 * MaximumTexturePixels together, an index over MaximumIndexBytes, a FIFO or
 * directory, a 3-D image.
 *
 * In a pipeline, vtkFacadeRasterReader reads an index with Load and gives
 * the rasters as images on their façades, reporting these errors with
 * vtkErrorMacro.
 */
#ifndef vtkFacadeRasters_h
#define vtkFacadeRasters_h

#include "UrbanLensThematicModule.h"
#include "vtkObject.h"

#include <string>
#include <unordered_map>
#include <vector>

class vtkImageData;
class vtkPartitionedDataSetCollection;
class vtkTable;

class URBANLENSTHEMATIC_EXPORT vtkFacadeRasters : public vtkObject
{
public:
  static vtkFacadeRasters* New();
  vtkTypeMacro(vtkFacadeRasters, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** One raster, rows bottom up (VTK order). */
  struct Raster
  {
    int Width = 0, Height = 0;
    std::vector<float> Values;
    std::string File;
    float At(int i, int j) const
    {
      return this->Values[static_cast<std::size_t>(j) * this->Width + i];
    }
  };

  /** The default MaximumPixels, also the limit of the 4-argument ReadRaster. */
  static constexpr long long DefaultMaximumPixels = 4096LL * 4096;

  ///@{
  /**
   * Limits, checked before memory is spent. Pixels of one raster (default
   * 4096 x 4096: a 1 cm grid on a 40 m façade); pixels of all rasters
   * packed as texture layers (default 256 Mi: 1 GiB of floats); bytes of
   * the index file (default 16 MiB).
   */
  vtkSetClampMacro(MaximumPixels, long long, 1, 1LL << 40);
  vtkGetMacro(MaximumPixels, long long);
  vtkSetClampMacro(MaximumTexturePixels, long long, 1, 1LL << 40);
  vtkGetMacro(MaximumTexturePixels, long long);
  vtkSetClampMacro(MaximumIndexBytes, long long, 2, 1LL << 40);
  vtkGetMacro(MaximumIndexBytes, long long);
  ///@}

  /** Reads the index and its rasters and assigns them to the rows of `facades`. */
  bool Load(const std::string& indexFile, vtkTable* facades);

  /** Assigns a raster to a façade-table row directly (e.g. computed ones). */
  void SetRaster(vtkIdType facadeRow, const Raster& raster);
  void Clear();

  /** The raster of a façade-table row, or nullptr. */
  const Raster* GetRasterOfFacade(vtkIdType facadeRow) const;
  int GetNumberOfRasters() const { return static_cast<int>(this->Rasters.size()); }

  /**
   * For vtkPanoramaPass: the rasters as layers of one float array texture
   * (each in the lower-left corner of a width x height layer) and 16 floats
   * per camera of `rig`: façade origin (left-bottom) xyz + width, right xyz
   * + height, up xyz + layer (-1: none), raster nx, ny, on-plane tolerance (m), 0.
   */
  void BuildTextures(vtkTable* rig, vtkTable* facades, std::vector<float>& layers, int& width,
    int& height, int& count, std::vector<float>& frames) const;

  /**
   * The raster value at local point `p` on a façade, sampled as the
   * panorama's thematic mapping samples it (nearest cell of the façade's
   * (u, v) frame): the façade-table row of the façade of `building` (-1:
   * any) whose rectangle holds p within its on-plane tolerance (its
   * planarity + 2 cm, at least 5 cm), or -1 (value NaN) where p lies on
   * none. `value` is NaN where that façade has no raster or no data there.
   * Where façades meet (a corner) the nearest plane wins.
   */
  vtkIdType ValueAt(vtkTable* facades, int building, const double p[3], float& value) const;

  /**
   * Appends to `collection` a vtkPartitionedDataSet of one vtkImageData of
   * `columns` x `rows` cells laid on façade-table row `row`, and returns the
   * image (the collection holds it) for the caller's cell arrays; nullptr,
   * nothing appended, where `facades` lacks vtkFacadeExtractor's columns or
   * the row. The layout of vtkSolarExposure's and vtkFacadeRasterReader's
   * outputs, the mapping above: origin at the façade's left-bottom corner,
   * direction matrix columns Right, Up and Normal, spacing Width/columns and
   * Height/rows (cell i + j * columns is raster value (i, j)); field data
   * `FacadeRow` (idtype), `BuildingIndex`, `FacadeIndex` (int) and
   * `BuildingId` (string); the partitioned data set named
   * "<BuildingId>_facade<FacadeIndex>" (vtkCompositeDataSet::NAME()).
   */
  static vtkImageData* AddFacadeImage(vtkPartitionedDataSetCollection* collection,
    vtkTable* facades, vtkIdType row, int columns, int rows);

  ///@{
  /** Raster files. ReadRaster takes EXR or anything vtkImageReader2Factory reads. */
  static bool ReadRaster(
    const std::string& file, const std::string& channel, Raster& raster, std::string& error);
  static bool ReadRaster(const std::string& file, const std::string& channel, Raster& raster,
    std::string& error, long long maximumPixels);
  static bool WriteRaster(const std::string& file, const Raster& raster, std::string& error);
  ///@}

  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

protected:
  vtkFacadeRasters() = default;
  ~vtkFacadeRasters() override = default;

private:
  vtkFacadeRasters(const vtkFacadeRasters&) = delete;
  void operator=(const vtkFacadeRasters&) = delete;

  long long MaximumPixels = DefaultMaximumPixels;
  long long MaximumTexturePixels = 256LL * 1024 * 1024;
  long long MaximumIndexBytes = 16LL * 1024 * 1024;
  std::vector<Raster> Rasters;
  // Façade row -> raster; a later assignment replaces an earlier one, as in the index file.
  std::unordered_map<vtkIdType, int> Assignment;
  std::string ErrorMessage;
};

#endif
