// SPDX-License-Identifier: BSD-3-Clause
// vtkPanoramaPass::ReadBack: the render targets into a vtkImageData.
#include "vtkPanoramaPass.h"
#include "vtkPanoramaPassInternals.h"

#include "PanoramaGeometry.h"
#include "PanoramaTarget.h"
#include "vtkPanoramaAppearance.h"
#include "vtkPanoramaArrayTexture.h"
#include "vtkPanoramaDisplayPass.h"
#include "vtkPanoramaSceneBuilder.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaSynthesisFS.h"
#include "vtkPanoramaSynthesisVS.h"
#include "vtkPanoramaViewport.h"

#include "UrbanLensMCOPCameraTable.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensHugePages.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

namespace
{
// One RGBA float target split into an xyz array and a scalar one, the
// background (colour alpha 0) given `xyzBackground` and `wBackground`.
template<class W>
void SplitXYZW(const float* __restrict src, const unsigned char* __restrict rgba8, std::size_t n,
  float* __restrict xyz, float xyzBackground, W* __restrict w, W wBackground)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    const bool covered = rgba8[4 * i + 3] != 0;
    xyz[3 * i] = covered ? src[4 * i] : xyzBackground;
    xyz[3 * i + 1] = covered ? src[4 * i + 1] : xyzBackground;
    xyz[3 * i + 2] = covered ? src[4 * i + 2] : xyzBackground;
    w[i] = covered ? static_cast<W>(src[4 * i + 3]) : wBackground;
  }
}
}

bool vtkPanoramaPass::ReadBack(vtkOpenGLRenderWindow* win, vtkImageData* image)
{
  Internals& in = *this->Internal;
  if (!in.Rendered || !in.FBO || !win)
  {
    return false;
  }
  auto t0 = std::chrono::steady_clock::now();
  const int W = in.Width, H = in.Height;
  const std::size_t n = static_cast<std::size_t>(W) * H;
  // Re-rendering into the same image reuses its arrays and the staging
  // buffer: fresh 50 MB allocations each frame cost more in page faults on
  // this kind of machine than the read itself.
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != W || dims[1] != H)
  {
    image->Initialize();
    image->SetDimensions(W, H, 1);
  }
  vtkPointData* pd = image->GetPointData();
  auto array = [pd, n](auto* prototype, const char* name, int comps) {
    using T = std::remove_pointer_t<decltype(prototype)>;
    T* a = T::SafeDownCast(pd->GetAbstractArray(name));
    if (!a || a->GetNumberOfComponents() != comps ||
      a->GetNumberOfTuples() != static_cast<vtkIdType>(n))
    {
      vtkNew<T> fresh;
      fresh->SetName(name);
      fresh->SetNumberOfComponents(comps);
      if (!vtkUrbanLensHugePages::AllocateTuples(fresh, static_cast<vtkIdType>(n)))
        fresh->SetNumberOfTuples(static_cast<vtkIdType>(n));
      pd->AddArray(fresh);
      a = fresh;
    }
    a->Modified();
    return a;
  };
  vtkUnsignedCharArray* color = array(static_cast<vtkUnsignedCharArray*>(nullptr), "Color", 4);
  pd->SetActiveScalars("Color");
  image->Modified();
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushReadFramebufferBinding();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Colour as shown: the stylization's output where a style ran.
  vtkOpenGLFramebufferObject* colorSource =
    in.Stylized ? this->Stylization->GetFramebuffer() : in.FBO.GetPointer();
  colorSource->Bind(GL_READ_FRAMEBUFFER);
  colorSource->ActivateReadBuffer(0);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, color->GetPointer(0));
  if (in.DrawnGBuffers)
  {
    vtkFloatArray* position = array(static_cast<vtkFloatArray*>(nullptr), "WorldPosition", 3);
    vtkIntArray* camera = array(static_cast<vtkIntArray*>(nullptr), "CameraId", 1);
    vtkFloatArray* normal = array(static_cast<vtkFloatArray*>(nullptr), "Normal", 3);
    vtkFloatArray* depth = array(static_cast<vtkFloatArray*>(nullptr), "Depth", 1);

    // The float targets come back as they are and are split into their arrays.
    auto& rgba = in.Staging;
    rgba.resize(n * 4);
    in.FBO->Bind(GL_READ_FRAMEBUFFER);
    // Each float target is xyz + one scalar, split into their arrays here.
    // The float targets are not cleared: a background pixel (alpha 0) gets
    // the background values here, (NaN, NaN, NaN), -1, (0, 0, 0) and NaN.
    const unsigned char* rgba8 = color->GetPointer(0);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float* src = rgba.data();
    auto read = [&](unsigned int attachment) {
      in.FBO->ActivateReadBuffer(attachment);
      glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, rgba.data());
    };
    // This copy is bound by memory bandwidth (two threads are no faster, nor
    // is letting Mesa convert RGBA to RGB in glReadPixels).
    // Camera ids are exact small integers (converted only where defined).
    read(1);
    SplitXYZW(src, rgba8, n, position->GetPointer(0), nan, camera->GetPointer(0), -1);
    read(2);
    SplitXYZW(src, rgba8, n, normal->GetPointer(0), 0.0f, depth->GetPointer(0), nan);
    // The surface numbers where the edge style drew them (-1 on background);
    // without them no stale array stays behind from an earlier frame.
    if (in.DrawnSurfaces && in.Targets[3])
    {
      vtkIntArray* surface = array(static_cast<vtkIntArray*>(nullptr), "SurfaceId", 1);
      in.FBO->ActivateReadBuffer(3);
      glReadPixels(0, 0, W, H, GL_RED, GL_FLOAT, rgba.data());
      int* __restrict out = surface->GetPointer(0);
      for (std::size_t i = 0; i < n; ++i)
        out[i] = rgba8[4 * i + 3] != 0 ? static_cast<int>(src[i]) : -1;
    }
    else
    {
      pd->RemoveArray("SurfaceId");
    }
  }
  else
  {
    // Colour only: no stale G-buffer array stays behind from an earlier frame.
    for (const char* name : { "WorldPosition", "CameraId", "Normal", "Depth", "SurfaceId" })
      pd->RemoveArray(name);
  }
  ostate->PopReadFramebufferBinding();
  auto t1 = std::chrono::steady_clock::now();
  this->LastReadBackTime = std::chrono::duration<double, std::milli>(t1 - t0).count();
  this->SynthesisTimeFromTimer(true);
  this->LastStylizationTime = in.Stylized ? this->Stylization->GetLastTime(true) : 0.0;
  return true;
}
