// SPDX-License-Identifier: BSD-3-Clause
#include "vtkPanoramaStylization.h"

#include "PanoramaTarget.h"
#include "vtkPanoramaStylizationFS.h"

#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstring>
#include <string>

vtkStandardNewMacro(vtkPanoramaStylization);

namespace
{
// A target of the panorama's size, kept while the size holds.
void Ready(vtkSmartPointer<vtkTextureObject>& t, vtkOpenGLRenderWindow* win, int W, int H,
  int components, int type)
{
  if (!t || t->GetContext() != win || static_cast<int>(t->GetWidth()) != W ||
    static_cast<int>(t->GetHeight()) != H)
    urbanlens::RemakeTarget(t, win, W, H, components, type);
}
}

struct vtkPanoramaStylization::Internals
{
  std::unique_ptr<vtkOpenGLQuadHelper> Quads[4]; // STAGE 1, 2, 3; 1 with surfaces
  vtkSmartPointer<vtkTextureObject> Output, Blur;
  vtkSmartPointer<vtkOpenGLFramebufferObject> OutputFBO, BlurFBO;
  vtkOpenGLRenderTimer Timer;
  bool TimerPending = false;
  double LastTime = 0;

  // The quad of a stage's variant, its program compiled and bound (its
  // Program null where it did not compile).
  vtkOpenGLQuadHelper* Quad(vtkOpenGLRenderWindow* win, int stage, bool surfaces)
  {
    std::unique_ptr<vtkOpenGLQuadHelper>& quad = this->Quads[surfaces ? 3 : stage - 1];
    if (!quad)
    {
      std::string fragment = vtkPanoramaStylizationFS;
      vtkShaderProgram::Substitute(fragment, "//URBANLENS::Variant",
        "#define STAGE " + std::to_string(stage) + "\n#define SURFACES " + (surfaces ? "1" : "0"));
      quad.reset(new vtkOpenGLQuadHelper(win,
        vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fragment.c_str(), ""));
    }
    else
    {
      win->GetShaderCache()->ReadyShaderProgram(quad->Program);
    }
    return quad.get();
  }

  // One framebuffer per output; attaching again follows a remade texture.
  void Attach(vtkSmartPointer<vtkOpenGLFramebufferObject>& fbo, vtkTextureObject* t,
    vtkOpenGLRenderWindow* win)
  {
    if (!fbo)
    {
      fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      fbo->SetContext(win);
    }
    fbo->Bind();
    fbo->AddColorAttachment(0, t);
    fbo->ActivateDrawBuffers(1);
  }
};

vtkPanoramaStylization::vtkPanoramaStylization()
  : Internal(new Internals)
{}

vtkPanoramaStylization::~vtkPanoramaStylization() = default;

const char* vtkPanoramaStylization::GetStyleName(int style)
{
  switch (style)
  {
    case Edges:
      return "edges";
    case XDoG:
      return "xdog";
    default:
      return "none";
  }
}

bool vtkPanoramaStylization::StyleFromName(const char* name, int& style)
{
  for (int s : { None, Edges, XDoG })
    if (name && std::strcmp(name, GetStyleName(s)) == 0)
    {
      style = s;
      return true;
    }
  return false;
}

vtkTextureObject* vtkPanoramaStylization::GetOutput() const
{
  return this->Internal->Output;
}

vtkOpenGLFramebufferObject* vtkPanoramaStylization::GetFramebuffer() const
{
  return this->Internal->OutputFBO;
}

double vtkPanoramaStylization::GetLastTime(bool wait)
{
  Internals& in = *this->Internal;
  for (int tries = 0; in.TimerPending && !in.Timer.Ready(); ++tries)
    if (!wait || tries > 100000)
      return in.LastTime;
  if (in.TimerPending)
  {
    in.LastTime = in.Timer.GetElapsedMilliseconds();
    in.TimerPending = false;
  }
  return in.LastTime;
}

void vtkPanoramaStylization::ReleaseGraphicsResources(vtkWindow* w)
{
  Internals& in = *this->Internal;
  for (auto& quad : in.Quads)
  {
    if (quad)
      quad->ReleaseGraphicsResources(w);
    quad.reset();
  }
  for (auto* t : { in.Output.GetPointer(), in.Blur.GetPointer() })
    if (t)
      t->ReleaseGraphicsResources(w);
  for (auto* f : { in.OutputFBO.GetPointer(), in.BlurFBO.GetPointer() })
    if (f)
      f->ReleaseGraphicsResources(w);
  in.Output = in.Blur = nullptr;
  in.OutputFBO = in.BlurFBO = nullptr;
  in.Timer.ReleaseGraphicsResources();
  in.TimerPending = false;
}

bool vtkPanoramaStylization::Apply(vtkOpenGLRenderWindow* win, vtkTextureObject* color,
  vtkTextureObject* position, vtkTextureObject* normal, int W, int H, vtkTextureObject* surface)
{
  Internals& in = *this->Internal;
  if (this->Style == None || !win || !color || !position || !normal || W <= 0 || H <= 0)
    return false;
  vtkOpenGLState* ostate = win->GetState();
  Ready(in.Output, win, W, H, 4, VTK_UNSIGNED_CHAR);
  const bool xdog = this->Style == XDoG;
  if (xdog || !this->SurfaceEdges)
    surface = nullptr;
  if (xdog)
    Ready(in.Blur, win, W, H, 2, VTK_FLOAT);

  // Program of each stage first: compiling may change the bound state.
  vtkOpenGLQuadHelper* quads[2] = { nullptr, nullptr };
  const int stages[2] = { xdog ? 2 : 1, 3 };
  for (int i = 0; i < (xdog ? 2 : 1); ++i)
    if (!(quads[i] = in.Quad(win, stages[i], surface != nullptr))->Program)
    {
      vtkErrorMacro(<< "the " << GetStyleName(this->Style)
                    << " stylization shader did not compile");
      return false;
    }

  ostate->PushFramebufferBindings();
  vtkOpenGLState::ScopedglEnableDisable depth(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blend(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable scissor(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglViewport viewport(ostate);
  ostate->vtkglDisable(GL_DEPTH_TEST);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglViewport(0, 0, W, H);
  in.Timer.Start();
  color->Activate();
  position->Activate();
  normal->Activate();
  if (surface)
    surface->Activate();
  const int size[2] = { W, H };
  const float rgb[3] = { static_cast<float>(this->EdgeColor[0]),
    static_cast<float>(this->EdgeColor[1]), static_cast<float>(this->EdgeColor[2]) };
  if (!xdog)
  {
    in.Attach(in.OutputFBO, in.Output, win);
    vtkShaderProgram* prog = quads[0]->Program;
    win->GetShaderCache()->ReadyShaderProgram(prog);
    prog->SetUniformi("colorTexture", color->GetTextureUnit());
    prog->SetUniformi("positionTexture", position->GetTextureUnit());
    prog->SetUniformi("normalTexture", normal->GetTextureUnit());
    if (surface)
      prog->SetUniformi("surfaceTexture", surface->GetTextureUnit());
    prog->SetUniform2i("size", size);
    prog->SetUniformf("depthThreshold", static_cast<float>(this->DepthThreshold));
    prog->SetUniformf(
      "normalCosine", static_cast<float>(std::cos(vtkMath::RadiansFromDegrees(this->NormalAngle))));
    prog->SetUniform3f("edgeColor", rgb);
    quads[0]->Render();
  }
  else
  {
    const int radius = this->GetApron();
    auto common = [&](vtkShaderProgram* prog) {
      prog->SetUniformi("colorTexture", color->GetTextureUnit());
      prog->SetUniform2i("size", size);
      prog->SetUniformf("sigma", static_cast<float>(this->Sigma));
      prog->SetUniformf("sigmaK", static_cast<float>(this->Sigma * this->K));
      prog->SetUniformi("radius", radius);
    };
    in.Attach(in.BlurFBO, in.Blur, win);
    win->GetShaderCache()->ReadyShaderProgram(quads[0]->Program);
    common(quads[0]->Program);
    quads[0]->Render();

    in.Attach(in.OutputFBO, in.Output, win);
    in.Blur->Activate();
    vtkShaderProgram* prog = quads[1]->Program;
    win->GetShaderCache()->ReadyShaderProgram(prog);
    common(prog);
    prog->SetUniformi("blurTexture", in.Blur->GetTextureUnit());
    prog->SetUniformf("sharpness", static_cast<float>(this->Sharpness));
    prog->SetUniformf("epsilon", static_cast<float>(this->Epsilon));
    prog->SetUniformf("phi", static_cast<float>(this->Phi));
    prog->SetUniformf("colorMix", static_cast<float>(this->ColorMix));
    quads[1]->Render();
    in.Blur->Deactivate();
  }
  if (surface)
    surface->Deactivate();
  normal->Deactivate();
  position->Deactivate();
  color->Deactivate();
  in.Timer.Stop();
  in.TimerPending = true;
  ostate->PopFramebufferBindings();
  return true;
}

int vtkPanoramaStylization::GetApron() const
{
  if (this->Style == XDoG)
    // The blurs' radius covers 3 sigma of the wider Gaussian.
    return static_cast<int>(std::ceil(3.0 * this->K * this->Sigma));
  return this->Style == None ? 0 : 1;
}

void vtkPanoramaStylization::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Style: " << GetStyleName(this->Style) << "\n";
  os << indent << "DepthThreshold: " << this->DepthThreshold << " m\n";
  os << indent << "NormalAngle: " << this->NormalAngle << " degrees\n";
  os << indent << "SurfaceEdges: " << (this->SurfaceEdges ? "On" : "Off") << "\n";
  os << indent << "EdgeColor: " << this->EdgeColor[0] << " " << this->EdgeColor[1] << " "
     << this->EdgeColor[2] << "\n";
  os << indent << "Sigma: " << this->Sigma << " px\n";
  os << indent << "K: " << this->K << "\n";
  os << indent << "Sharpness: " << this->Sharpness << "\n";
  os << indent << "Epsilon: " << this->Epsilon << "\n";
  os << indent << "Phi: " << this->Phi << "\n";
  os << indent << "ColorMix: " << this->ColorMix << "\n";
  os << indent << "LastTime: " << this->Internal->LastTime << " ms (GPU)\n";
}
