// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkFacadeAtlas
 * @brief   One building's façades textured with their rasters: an atlas image and UV coordinates.
 *
 * For a view that maps thematic rasters with ordinary VTK texturing (the
 * app's detail view), the façade rasters of one building are coloured
 * through a colour map (values in [0, 1], nearest sampling, NaN as grey
 * stripes) into TileSize x TileSize tiles of one square RGBA image, one
 * tile per façade in façade-table order, and the building's façade
 * polygons get texture coordinates into their tile along the façade's own
 * right and up directions (clamped to the façade's extent).
 *
 * Input: the façade polygons of vtkFacadeExtractor (port 0; cell arrays
 * FacadeId and BuildingIndex). Also needed: its façade table
 * (SetFacadeTable) and the rasters (SetRasters; a façade without one shows
 * the no-data stripes). Output: the building's façade polygons with
 * TCoords; GetAtlas() is the image they index.
 */
#ifndef vtkFacadeAtlas_h
#define vtkFacadeAtlas_h

#include "UrbanLensThematicModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

#include <string>

class vtkFacadeRasters;
class vtkImageData;
class vtkTable;

class URBANLENSTHEMATIC_EXPORT vtkFacadeAtlas : public vtkPolyDataAlgorithm
{
public:
  static vtkFacadeAtlas* New();
  vtkTypeMacro(vtkFacadeAtlas, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The façade table of vtkFacadeExtractor (its output port 1). */
  void SetFacadeTable(vtkTable* table);
  vtkTable* GetFacadeTable();
  ///@}

  ///@{
  /** The rasters to show (their content is read at each update). */
  void SetRasters(vtkFacadeRasters* rasters);
  vtkFacadeRasters* GetRasters();
  ///@}

  ///@{
  /** The building whose façades are mapped (default 0). */
  vtkSetClampMacro(BuildingIndex, int, 0, VTK_INT_MAX);
  vtkGetMacro(BuildingIndex, int);
  ///@}

  ///@{
  /** Colour map by vtkThematicColorMap name (default "viridis"). */
  vtkSetStdStringFromCharMacro(ColorMap);
  vtkGetCharFromStdStringMacro(ColorMap);
  ///@}

  ///@{
  /**
   * The raster values mapped to the colour map's first and last entries
   * (default 0 and 1; values outside are clamped to the ends). A user's
   * legend range, in the rasters' own units.
   */
  vtkSetVector2Macro(ValueRange, double);
  vtkGetVector2Macro(ValueRange, double);
  ///@}

  ///@{
  /** Side of one façade's tile in pixels (default 64). */
  vtkSetClampMacro(TileSize, int, 1, 4096);
  vtkGetMacro(TileSize, int);
  ///@}

  /** The atlas image of the last update (RGBA, grid x grid tiles). */
  vtkImageData* GetAtlas();

protected:
  vtkFacadeAtlas();
  ~vtkFacadeAtlas() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkFacadeAtlas(const vtkFacadeAtlas&) = delete;
  void operator=(const vtkFacadeAtlas&) = delete;

  vtkSmartPointer<vtkTable> FacadeTable;
  vtkSmartPointer<vtkFacadeRasters> Rasters;
  vtkSmartPointer<vtkImageData> Atlas;
  int BuildingIndex = 0;
  std::string ColorMap = "viridis";
  int TileSize = 64;
  double ValueRange[2] = { 0.0, 1.0 };
};

#endif
