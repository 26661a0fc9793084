// SPDX-License-Identifier: BSD-3-Clause
// Private to UrbanLens::Rendering: one render target of the panorama's
// size, as the synthesis and the stylization attach them (read with
// texelFetch or nearest sampling only, never past the edge).
#ifndef PanoramaTarget_h
#define PanoramaTarget_h

#include "vtkOpenGLRenderWindow.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"

namespace urbanlens
{
// Releases `t` (if any) and makes it a new W x H texture of `components`
// of `vtkType` (VTK_UNSIGNED_CHAR: 8-bit normalised, VTK_FLOAT: 32-bit).
inline void RemakeTarget(vtkSmartPointer<vtkTextureObject>& t, vtkOpenGLRenderWindow* win, int W,
  int H, int components, int vtkType)
{
  if (t)
    t->ReleaseGraphicsResources(win);
  t = vtkSmartPointer<vtkTextureObject>::New();
  t->SetContext(win);
  t->SetMinificationFilter(vtkTextureObject::Nearest);
  t->SetMagnificationFilter(vtkTextureObject::Nearest);
  t->SetWrapS(vtkTextureObject::ClampToEdge);
  t->SetWrapT(vtkTextureObject::ClampToEdge);
  t->Create2D(W, H, components, vtkType, false);
}
}

#endif
