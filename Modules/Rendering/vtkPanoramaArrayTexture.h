// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Rendering: a 2D array texture as a vtkTextureObject.
// VTK 9.1's vtkTextureObject makes 1D, 2D, 3D and cube textures but no
// GL_TEXTURE_2D_ARRAY; the photo layers and the façade rasters need one
// (one layer per image, filtered within its layer only). As a subclass it
// keeps VTK's handle ownership, texture units and parameter handling.
#ifndef vtkPanoramaArrayTexture_h
#define vtkPanoramaArrayTexture_h

#include "vtkTextureObject.h"

class vtkPanoramaArrayTexture : public vtkTextureObject
{
public:
  static vtkPanoramaArrayTexture* New();
  vtkTypeMacro(vtkPanoramaArrayTexture, vtkTextureObject);

  /**
   * Uploads `layers` images of width x height texels from client memory
   * (rows bottom up, tightly packed). `vtkType` VTK_UNSIGNED_CHAR with 4
   * components gives RGBA8, VTK_FLOAT with 1 component R32F. The context
   * must be set and current.
   */
  bool Create2DArrayFromRaw(unsigned int width, unsigned int height, unsigned int layers,
    int numComps, int vtkType, const void* data);

protected:
  vtkPanoramaArrayTexture() = default;
  ~vtkPanoramaArrayTexture() override = default;

private:
  vtkPanoramaArrayTexture(const vtkPanoramaArrayTexture&) = delete;
  void operator=(const vtkPanoramaArrayTexture&) = delete;
};

#endif
