// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaDisplayPass.h"

#include "vtkPanoramaDisplayFS.h"
#include "vtkPanoramaViewport.h"

#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkPanoramaDisplayPass);

struct vtkPanoramaDisplayPass::Internals
{
  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  std::string Defines;
};

vtkPanoramaDisplayPass::vtkPanoramaDisplayPass()
  : Viewport(vtkPanoramaViewport::New())
  , FrustumMatrix(vtkMatrix4x4::New())
  , Internal(new Internals)
{}

vtkPanoramaDisplayPass::~vtkPanoramaDisplayPass()
{
  this->Viewport->Delete();
  this->FrustumMatrix->Delete();
  this->SetColorTexture(nullptr);
  this->SetPositionTexture(nullptr);
}

void vtkPanoramaDisplayPass::SetColorTexture(vtkTextureObject* texture)
{
  vtkSetObjectBodyMacro(ColorTexture, vtkTextureObject, texture);
}

void vtkPanoramaDisplayPass::SetPositionTexture(vtkTextureObject* texture)
{
  vtkSetObjectBodyMacro(PositionTexture, vtkTextureObject, texture);
}

void vtkPanoramaDisplayPass::SetFrustum(vtkMatrix4x4* worldToClip)
{
  if (worldToClip)
  {
    // vtkShaderProgram::SetUniformMatrix uploads the elements as they lie in
    // memory, i.e. as GLSL's column-major matrix: keep the transpose.
    vtkMatrix4x4::Transpose(worldToClip, this->FrustumMatrix);
    this->ShowFrustum = true;
  }
  else
  {
    this->ShowFrustum = false;
  }
}

void vtkPanoramaDisplayPass::ReleaseGraphicsResources(vtkWindow* w)
{
  if (this->Internal->Quad)
    this->Internal->Quad->ReleaseGraphicsResources(w);
  this->Internal->Quad.reset();
  this->Superclass::ReleaseGraphicsResources(w);
}

void vtkPanoramaDisplayPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  Internals& in = *this->Internal;
  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win || !this->ColorTexture || (this->ShowFrustum && !this->PositionTexture))
  {
    vtkErrorMacro(<< "needs an OpenGL renderer and the panorama's colour texture (and, for the "
                     "frustum overlay, its position texture)");
    return;
  }
  // Without the frustum the positions are not read: the colour stands in.
  vtkTextureObject* position = this->PositionTexture ? this->PositionTexture : this->ColorTexture;
  vtkOpenGLState* ostate = win->GetState();
  int vw, vh, vx, vy;
  ren->GetTiledSizeAndOrigin(&vw, &vh, &vx, &vy);
  this->Viewport->SetViewportSize(vw, vh);
  const int W = this->Viewport->GetPanoramaSize()[0], H = this->Viewport->GetPanoramaSize()[1];

  std::string defines = std::string("#define FRUSTUM ") + (this->ShowFrustum ? "1" : "0") +
    "\n#define MARKERS " + (this->Markers.empty() ? "0" : "1");
  if (!in.Quad || in.Defines != defines)
  {
    if (in.Quad)
      in.Quad->ReleaseGraphicsResources(win);
    std::string fragment = vtkPanoramaDisplayFS;
    vtkShaderProgram::Substitute(fragment, "//URBANLENS::Variant", defines);
    in.Quad.reset(new vtkOpenGLQuadHelper(win,
      vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fragment.c_str(), ""));
    in.Defines = defines;
  }
  else
  {
    win->GetShaderCache()->ReadyShaderProgram(in.Quad->Program);
  }
  vtkShaderProgram* prog = in.Quad->Program;
  if (!prog)
  {
    vtkErrorMacro(<< "the panorama display shader did not compile");
    return;
  }
  const double scale = this->Viewport->GetScale();
  float window[4];
  this->Viewport->GetTextureWindow(window);
  ostate->vtkglViewport(vx, vy, vw, vh);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  this->ColorTexture->Activate();
  if (position != this->ColorTexture)
    position->Activate();
  prog->SetUniformi("colorTexture", this->ColorTexture->GetTextureUnit());
  prog->SetUniformi("positionTexture", position->GetTextureUnit());
  // 1 exactly where a texture is the panorama's size (tc * 1 is tc to the bit).
  auto share = [W, H](vtkTextureObject* t, float s[2]) {
    s[0] = t->GetWidth() ? static_cast<float>(static_cast<double>(W) / t->GetWidth()) : 1.0f;
    s[1] = t->GetHeight() ? static_cast<float>(static_cast<double>(H) / t->GetHeight()) : 1.0f;
  };
  float colorScale[2], positionScale[2];
  share(this->ColorTexture, colorScale);
  share(position, positionScale);
  prog->SetUniform2f("colorScale", colorScale);
  prog->SetUniform2f("positionScale", positionScale);
  prog->SetUniform4f("window", window);
  const float bg[3] = { static_cast<float>(this->Background[0]),
    static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]) };
  prog->SetUniform3f("background", bg);
  prog->SetUniformMatrix("frustum", this->FrustumMatrix);
  const float fc[3] = { 0.93f, 0.93f, 0.93f };
  prog->SetUniform3f("frustumColor", fc);
  const int count = static_cast<int>(
    std::min<std::size_t>(this->Markers.size(), static_cast<std::size_t>(MaximumMarkers)));
  prog->SetUniformi("markerCount", count);
  if (count)
  {
    std::vector<float> m(static_cast<std::size_t>(count) * 4);
    for (int i = 0; i < count; ++i)
      for (int k = 0; k < 4; ++k)
        m[4 * i + k] = static_cast<float>(this->Markers[i][k]);
    prog->SetUniform4fv("markers", count, m.data());
  }
  const float ps[2] = { static_cast<float>(W), static_cast<float>(H) };
  prog->SetUniform2f("panoramaSize", ps);
  prog->SetUniformf("markerWidth", static_cast<float>(1.5 / scale));
  // The viewport is cleared to the background and only the panorama's
  // rectangle on screen runs the display shader: a long, thin panorama
  // fitted to the view covers a few percent of it, and the overview is
  // drawn at every frame of the detail view.
  {
    vtkOpenGLState::ScopedglScissor savedScissor(ostate);
    vtkOpenGLState::ScopedglEnableDisable savedTest(ostate, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglClearColor savedColor(ostate);
    ostate->vtkglEnable(GL_SCISSOR_TEST);
    ostate->vtkglScissor(vx, vy, vw, vh);
    ostate->vtkglClearColor(bg[0], bg[1], bg[2], 1.0f);
    ostate->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    // texCoord t in [0, 1] over the viewport shows panorama coordinate
    // window.xy + t * window.zw: the panorama is where that is in [0, 1].
    auto span = [](double offset, double extent, int pixels, int& lo, int& hi) {
      const double a = -offset / extent * pixels, b = (1 - offset) / extent * pixels;
      lo = static_cast<int>(std::max(0.0, std::min<double>(pixels, std::floor(a) - 1)));
      hi = static_cast<int>(std::max(0.0, std::min<double>(pixels, std::ceil(b) + 1)));
    };
    int x0, x1, y0, y1;
    span(window[0], window[2], vw, x0, x1);
    span(window[1], window[3], vh, y0, y1);
    if (x1 > x0 && y1 > y0)
    {
      ostate->vtkglScissor(vx + x0, vy + y0, x1 - x0, y1 - y0);
      in.Quad->Render();
    }
  }
  if (position != this->ColorTexture)
    position->Deactivate();
  this->ColorTexture->Deactivate();
  ostate->vtkglEnable(GL_DEPTH_TEST);
}

void vtkPanoramaDisplayPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Viewport:\n";
  this->Viewport->PrintSelf(os, indent.GetNextIndent());
  os << indent << "ColorTexture: " << this->ColorTexture << "\n";
  os << indent << "PositionTexture: " << this->PositionTexture << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "ShowFrustum: " << (this->ShowFrustum ? "On" : "Off") << "\n";
  if (this->ShowFrustum)
  {
    os << indent << "Frustum (world to clip, transposed):\n";
    this->FrustumMatrix->PrintSelf(os, indent.GetNextIndent());
  }
  os << indent << "Markers: " << this->Markers.size() << "\n";
  for (const auto& m : this->Markers)
    os << indent.GetNextIndent() << m[0] << " " << m[1] << " -> " << m[2] << " " << m[3] << "\n";
}
