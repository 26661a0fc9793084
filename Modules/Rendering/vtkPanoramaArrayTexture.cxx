// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaArrayTexture.h"

#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkPanoramaArrayTexture);

bool vtkPanoramaArrayTexture::Create2DArrayFromRaw(unsigned int width, unsigned int height,
  unsigned int layers, int numComps, int vtkType, const void* data)
{
  if (!this->Context)
  {
    vtkErrorMacro(<< "no context to create the array texture in");
    return false;
  }
  this->Target = GL_TEXTURE_2D_ARRAY;
  this->Components = numComps;
  this->Width = width;
  this->Height = height;
  this->Depth = layers;
  this->NumberOfDimensions = 3;
  this->GetDataType(vtkType);
  this->GetInternalFormat(vtkType, numComps, false);
  this->GetFormat(vtkType, numComps, false);
  if (!this->InternalFormat || !this->Format || !this->Type)
  {
    vtkErrorMacro(<< "no texture format for " << numComps << " components of VTK type " << vtkType);
    return false;
  }
  this->Context->ActivateTexture(this);
  this->CreateTexture();
  // Bound, and its parameters sent, here: vtkTextureObject::Bind() sends
  // them through SendParameters(), whose IsBound() knows no
  // GL_TEXTURE_2D_ARRAY and aborts where VTK keeps its assertions (Debian
  // 12's ParaView 5.11); VTK 9.1's release build skips the check and sends
  // these same values. Later binds find them sent (SendParametersTime).
  glBindTexture(this->Target, this->Handle);
  glTexParameteri(this->Target, GL_TEXTURE_WRAP_S, this->GetWrapSMode(this->WrapS));
  glTexParameteri(this->Target, GL_TEXTURE_WRAP_T, this->GetWrapTMode(this->WrapT));
  glTexParameteri(this->Target, GL_TEXTURE_WRAP_R, this->GetWrapRMode(this->WrapR));
  glTexParameteri(
    this->Target, GL_TEXTURE_MIN_FILTER, this->GetMinificationFilterMode(this->MinificationFilter));
  glTexParameteri(this->Target, GL_TEXTURE_MAG_FILTER,
    this->GetMagnificationFilterMode(this->MagnificationFilter));
  glTexParameterf(this->Target, GL_TEXTURE_MIN_LOD, this->MinLOD);
  glTexParameterf(this->Target, GL_TEXTURE_MAX_LOD, this->MaxLOD);
  glTexParameteri(this->Target, GL_TEXTURE_BASE_LEVEL, this->BaseLevel);
  glTexParameteri(this->Target, GL_TEXTURE_MAX_LEVEL, this->MaxLevel);
  this->SendParametersTime.Modified();
  // Rows are tightly packed (a 1-texel RGBA8 layer or any float row would
  // be fine at 4; photo rows of odd width would not).
  this->Context->GetState()->vtkglPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(this->Target, 0, this->InternalFormat, static_cast<GLsizei>(width),
    static_cast<GLsizei>(height), static_cast<GLsizei>(layers), 0, this->Format, this->Type, data);
  this->Deactivate();
  return true;
}
