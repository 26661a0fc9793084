// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaAppearance
 * @brief   What a surface looks like in UrbanLens: its colour rule and its photographs.
 *
 * One rule for every view: a cell with an X3DMaterial colour (the reader's
 * `MaterialColor`, alpha > 0) shows it, where appearances are shown;
 * otherwise a cell with a `SurfaceType` gets the colour of its type
 * (vtkUrbanLensPalette); otherwise it gets the fallback colour (the
 * panorama passes the actor's diffuse colour).
 *
 * Photographs: the reader's `TextureFiles` field array (full paths),
 * `TextureIndex` per cell and TCoords per point. Each readable image becomes
 * one PhotoSize x PhotoSize RGBA layer (bilinear resampling), collected here
 * for one array texture; an unreadable one is reported, not fatal.
 */
#ifndef vtkPanoramaAppearance_h
#define vtkPanoramaAppearance_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkUnsignedCharArray;

class URBANLENSRENDERING_EXPORT vtkPanoramaAppearance : public vtkObject
{
public:
  static vtkPanoramaAppearance* New();
  vtkTypeMacro(vtkPanoramaAppearance, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Side of one photo layer in texels (CityGML façade photos are small; Berlin's are <= 512). */
  static constexpr int PhotoSize = 512;

  ///@{
  /** Show materials and photographs where the geometry has them (default on). */
  vtkSetMacro(UseTextures, bool);
  vtkGetMacro(UseTextures, bool);
  vtkBooleanMacro(UseTextures, bool);
  ///@}

  /**
   * The colour rule for one cell: `materials` (RGBA, may be null), then
   * `types` (may be null), then `fallback`. Alpha is 255 but for materials,
   * whose own alpha is kept.
   */
  static void GetCellColor(vtkUnsignedCharArray* materials, vtkUnsignedCharArray* types,
    const unsigned char fallback[4], vtkIdType cell, unsigned char rgba[4]);

  /**
   * The colour rule for every cell of `polydata`, as a 3-component cell
   * array named "AppearanceColor" (fallback: the palette's "other"), for
   * views that map it directly (e.g. the app's detail view).
   */
  static vtkSmartPointer<vtkUnsignedCharArray> NewAppearanceColors(vtkPolyData* polydata);

  /** The cell arrays of the rule in `polydata`: materials only where UseTextures. */
  vtkUnsignedCharArray* GetMaterials(vtkPolyData* polydata) const;

  /** Forgets all photo layers (before collecting a new scene). */
  void ClearPhotos();

  /**
   * Reads the photographs of `polydata` into new layers. Returns, per entry
   * of its TextureFiles, the layer (-1: unreadable); empty where the
   * geometry has no photographs or UseTextures is off. Unreadable images
   * are counted in GetMissingPhotos().
   */
  std::vector<int> AddPhotos(vtkPolyData* polydata);

  /** Number of photo layers collected since ClearPhotos(). */
  int GetNumberOfPhotoLayers() const { return this->PhotoLayers; }
  /** The layers, each PhotoSize^2 RGBA texels (rows bottom up). */
  const std::vector<unsigned char>& GetPhotoTexels() const { return this->PhotoTexels; }

  ///@{
  /** Unreadable images since ClearPhotos(), and the first of them. */
  int GetMissingPhotos() const { return this->MissingPhotos; }
  int GetPhotoFiles() const { return this->PhotoFiles; }
  const std::string& GetFirstMissingPhoto() const { return this->FirstMissingPhoto; }
  ///@}

  /** Bilinear resampling of an RGB(A) or grey image to one PhotoSize^2 RGBA layer. */
  static void Resample(vtkImageData* image, unsigned char* layer);

protected:
  vtkPanoramaAppearance() = default;
  ~vtkPanoramaAppearance() override = default;

private:
  vtkPanoramaAppearance(const vtkPanoramaAppearance&) = delete;
  void operator=(const vtkPanoramaAppearance&) = delete;

  bool UseTextures = true;
  int PhotoLayers = 0;
  int PhotoFiles = 0;
  int MissingPhotos = 0;
  std::string FirstMissingPhoto;
  std::vector<unsigned char> PhotoTexels;
};

#endif
