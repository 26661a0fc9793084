// SPDX-License-Identifier: BSD-3-Clause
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

vtkStandardNewMacro(vtkPanoramaPass);
vtkCxxSetObjectMacro(vtkPanoramaPass, CameraRig, vtkTable);

namespace
{
using urbanlens::ThematicMapping;
using urbanlens::ThematicMode;
using urbanlens::Vertex;

// Capabilities vtkOpenGLState does not track (clip distances, depth
// clamping): their state before the draw comes back after it.
class ScopedRawCapability
{
public:
  explicit ScopedRawCapability(GLenum cap)
    : Cap(cap)
    , Enabled(glIsEnabled(cap) == GL_TRUE)
  {}
  ~ScopedRawCapability()
  {
    if (this->Enabled)
      glEnable(this->Cap);
    else
      glDisable(this->Cap);
  }
  ScopedRawCapability(const ScopedRawCapability&) = delete;
  ScopedRawCapability& operator=(const ScopedRawCapability&) = delete;

private:
  GLenum Cap;
  bool Enabled;
};

std::string Variant(const char* source, const std::string& defines)
{
  std::string s = source;
  vtkShaderProgram::Substitute(s, "//URBANLENS::Variant", defines);
  return s;
}

}

vtkPanoramaPass::vtkPanoramaPass()
  : SceneBuilder(vtkPanoramaSceneBuilder::New())
  , DisplayPass(vtkPanoramaDisplayPass::New())
  , Stylization(vtkPanoramaStylization::New())
  , Internal(new Internals)
{
  // Default colour table: grey ramp (vtkThematicColorMap has the presets).
  for (int i = 0; i < 256; ++i)
  {
    for (int k = 0; k < 3; ++k)
      this->Internal->Thematic.ColorTable[4 * i + k] = static_cast<unsigned char>(i);
    this->Internal->Thematic.ColorTable[4 * i + 3] = 255;
  }
}

vtkPanoramaPass::~vtkPanoramaPass()
{
  this->SetCameraRig(nullptr);
  this->SceneBuilder->Delete();
  this->DisplayPass->Delete();
  this->Stylization->Delete();
}

void vtkPanoramaPass::SetTile(int x0, int y0, int width, int height)
{
  const int tile[4] = { x0, y0, std::max(0, width), std::max(0, height) };
  if (tile[2] == 0 || tile[3] == 0)
  {
    if (this->Tile[2] == 0)
      return;
    std::fill(this->Tile, this->Tile + 4, 0);
  }
  else if (std::equal(tile, tile + 4, this->Tile))
    return;
  else
    std::copy(tile, tile + 4, this->Tile);
  this->Modified();
}

void vtkPanoramaPass::GetTile(int tile[4]) const
{
  if (this->Tile[2] > 0)
  {
    std::copy(this->Tile, this->Tile + 4, tile);
    return;
  }
  tile[0] = tile[1] = 0;
  tile[2] = this->GetWidth();
  tile[3] = this->GetHeight();
}

int vtkPanoramaPass::GetWidth() const
{
  auto* size = this->CameraRig
    ? vtkIntArray::SafeDownCast(this->CameraRig->GetFieldData()->GetArray("PanoramaSize"))
    : nullptr;
  return size ? size->GetValue(0) : 0;
}

int vtkPanoramaPass::GetHeight() const
{
  auto* size = this->CameraRig
    ? vtkIntArray::SafeDownCast(this->CameraRig->GetFieldData()->GetArray("PanoramaSize"))
    : nullptr;
  return size ? size->GetValue(1) : 0;
}

void vtkPanoramaPass::ReleaseGraphicsResources(vtkWindow* w)
{
  Internals& in = *this->Internal;
  if (in.FBO)
    in.FBO->ReleaseGraphicsResources(w);
  for (auto& t : in.Targets)
    if (t)
      t->ReleaseGraphicsResources(w);
  for (auto* t :
    { in.CameraTexture.GetPointer(), static_cast<vtkTextureObject*>(in.PhotoTexture.GetPointer()) })
    if (t)
      t->ReleaseGraphicsResources(w);
  if (in.VBO)
    in.VBO->ReleaseGraphicsResources();
  if (in.VAO)
    in.VAO->ReleaseGraphicsResources();
  in.Timer.ReleaseGraphicsResources();
  in.TimerPending = false;
  in.Thematic.Release(w);
  this->DisplayPass->ReleaseGraphicsResources(w);
  this->Stylization->ReleaseGraphicsResources(w);
  in.Stylized = false;
  this->DisplayPass->SetColorTexture(nullptr);
  this->DisplayPass->SetPositionTexture(nullptr);
  in.FBO = nullptr;
  for (auto& t : in.Targets)
    t = nullptr;
  in.CameraTexture = nullptr;
  in.PhotoTexture = nullptr;
  in.PhotoLayers = 0;
  in.VBO = nullptr;
  in.VAO = nullptr;
  in.BuiltStamp.clear();
  in.Width = in.Height = 0;
  in.Capacity[0] = in.Capacity[1] = 0;
  in.Rendered = false;
  this->Superclass::ReleaseGraphicsResources(w);
}

void vtkPanoramaPass::SynthesisTimeFromTimer(bool wait)
{
  Internals& in = *this->Internal;
  if (!in.TimerPending)
    return;
  // After a read-back the GPU is done with the draw, and the query's result
  // is at most a flush away.
  for (int tries = 0; !in.Timer.Ready(); ++tries)
  {
    if (!wait || tries > 100000)
      return;
  }
  this->LastSynthesisTime = in.Timer.GetElapsedMilliseconds();
  in.TimerPending = false;
}

// The cameras and the vertex stream (CPU, vtkPanoramaSceneBuilder) and
// their upload: the camera texture, the vertex buffer and the photo layers.
bool vtkPanoramaPass::UploadScene(const vtkRenderState* s, vtkOpenGLRenderWindow* win, int culling,
  const vtkPanoramaSceneBuilder::InputStamp& stamp)
{
  Internals& in = *this->Internal;
  vtkPanoramaSceneBuilder* builder = this->SceneBuilder;
  builder->SetCulling(culling);
  builder->SetThematicArray(in.Thematic.Array);
  builder->GetAppearance()->SetUseTextures(this->UseTextures);
  if (!builder->Build(this->CameraRig, s->GetPropArray(), s->GetPropArrayCount()))
  {
    vtkErrorMacro(<< builder->GetErrorMessage());
    return false;
  }
  this->NumberOfRenderedProps = builder->GetNumberOfBuiltProps();
  for (const std::string& warning : builder->GetWarnings())
    vtkWarningMacro(<< warning);
  if (builder->GetThematicArrayMissing() && in.Thematic.On &&
    in.Thematic.Mode == ThematicMode::Array)
    vtkWarningMacro(<< "the geometry has no point or cell array '" << in.Thematic.Array << "'");

  if (!in.CameraTexture)
  {
    in.CameraTexture = vtkSmartPointer<vtkTextureObject>::New();
    in.CameraTexture->SetContext(win);
  }
  in.CameraTexture->SetMinificationFilter(vtkTextureObject::Nearest);
  in.CameraTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
  in.CameraTexture->Create2DFromRaw(vtkPanoramaSceneBuilder::CameraTexels,
    static_cast<unsigned int>(std::max(builder->GetNumberOfCameras(), 1)), 4, VTK_FLOAT,
    const_cast<float*>(builder->GetCameraTexels().data()));

  const std::vector<Vertex>& vertices = builder->GetVertices();
  if (!in.VBO)
  {
    in.VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    in.VBO->SetType(vtkOpenGLBufferObject::ArrayBuffer);
  }
  if (!vertices.empty())
  {
    in.VBO->Upload(vertices.data(), vertices.size(), vtkOpenGLBufferObject::ArrayBuffer);
  }
  in.VertexCount = vertices.size();
  // Photo layers (one texel layer at least, so that the sampler is valid).
  vtkPanoramaAppearance* appearance = builder->GetAppearance();
  const int photoLayers = appearance->GetNumberOfPhotoLayers();
  if (!in.PhotoTexture)
  {
    in.PhotoTexture = vtkSmartPointer<vtkPanoramaArrayTexture>::New();
    in.PhotoTexture->SetContext(win);
  }
  // Linear within a layer, never across layers; clamped, as the shader
  // wraps with fract().
  in.PhotoTexture->SetMinificationFilter(vtkTextureObject::Linear);
  in.PhotoTexture->SetMagnificationFilter(vtkTextureObject::Linear);
  in.PhotoTexture->SetWrapS(vtkTextureObject::ClampToEdge);
  in.PhotoTexture->SetWrapT(vtkTextureObject::ClampToEdge);
  const unsigned char white[4] = { 255, 255, 255, 255 };
  const int side = photoLayers ? vtkPanoramaAppearance::PhotoSize : 1;
  in.PhotoTexture->Create2DArrayFromRaw(side, side, std::max(1, photoLayers), 4, VTK_UNSIGNED_CHAR,
    photoLayers ? appearance->GetPhotoTexels().data() : white);
  in.PhotoLayers = photoLayers;
  in.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  in.BuiltStamp = stamp;
  in.BuiltCulling = culling;
  in.BuiltTextures = this->UseTextures;
  in.BuiltArray = in.Thematic.Array;
  return true;
}

// The three colour targets (8-bit colour, two float G-buffers) and depth,
// kept while panoramas fit them and grown when one does not; the surface
// target added when `surfaces` first asks for it. The panorama is drawn
// into the bottom-left W x H of the targets. Returns whether the size
// drawn or any target changed.
//
// A new target costs more than its draw on a software rasterizer (the
// driver zero-fills it, every page faulted in afresh: ~40 bytes a pixel),
// and `panorama --all` or the app's overview go from building to building.
bool vtkPanoramaPass::UpdateTargets(
  vtkOpenGLRenderWindow* win, int W, int H, bool gbuffers, bool surfaces)
{
  Internals& in = *this->Internal;
  const bool fits = this->KeepTargets ? W <= in.Capacity[0] && H <= in.Capacity[1]
                                      : W == in.Capacity[0] && H == in.Capacity[1];
  // Targets are made when first needed and kept while they fit; ones not
  // needed now are not released (the next frame may want them again).
  auto attach = [&](bool wanted, unsigned int first, unsigned int last) {
    bool made = false;
    for (unsigned int i = first; i <= last; ++i)
      if (wanted && !in.Targets[i])
      {
        urbanlens::RemakeTarget(
          in.Targets[i], win, in.Capacity[0], in.Capacity[1], i == 3 ? 1 : 4, VTK_FLOAT);
        win->GetState()->PushFramebufferBindings();
        in.FBO->Bind();
        in.FBO->AddColorAttachment(i, in.Targets[i]);
        win->GetState()->PopFramebufferBindings();
        made = true;
      }
    return made;
  };
  if (in.FBO && fits)
  {
    const bool resized = in.Width != W || in.Height != H;
    in.Width = W;
    in.Height = H;
    const bool made = attach(gbuffers, 1, 2);
    return attach(surfaces, 3, 3) || made || resized;
  }
  // Grown to hold the old size and the new one, unless that would be more
  // than twice the pixels asked for (a tall panorama after a wide one):
  // then exactly the new size.
  int cw = std::max(W, in.FBO ? in.Capacity[0] : 0), ch = std::max(H, in.FBO ? in.Capacity[1] : 0);
  if (!this->KeepTargets || static_cast<double>(cw) * ch > 2.0 * W * H)
  {
    cw = W;
    ch = H;
  }
  vtkOpenGLState* ostate = win->GetState();
  // Colour in 8 bits (all PNG needs); the G-buffers in 32-bit float.
  // Every byte per pixel counts on a software rasterizer.
  urbanlens::RemakeTarget(in.Targets[0], win, cw, ch, 4, VTK_UNSIGNED_CHAR);
  for (int i = 1; i < 4; ++i)
  {
    if (in.Targets[i])
      in.Targets[i]->ReleaseGraphicsResources(win);
    in.Targets[i] = nullptr;
  }
  if (in.FBO)
    in.FBO->ReleaseGraphicsResources(win);
  in.FBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
  in.FBO->SetContext(win);
  ostate->PushFramebufferBindings();
  in.FBO->Bind();
  in.FBO->AddColorAttachment(0, in.Targets[0]);
  in.FBO->AddDepthAttachment();
  ostate->PopFramebufferBindings();
  in.Capacity[0] = cw;
  in.Capacity[1] = ch;
  in.Width = W;
  in.Height = H;
  attach(gbuffers, 1, 2);
  attach(surfaces, 3, 3);
  return true;
}

long long vtkPanoramaPass::GetTargetBytes() const
{
  const Internals& in = *this->Internal;
  if (!in.FBO)
    return 0;
  // RGBA8 colour, two RGBA32F G-buffers, R32F surfaces; a 32-bit depth.
  const int bytes[4] = { 4, 16, 16, 4 };
  long long perPixel = 4;
  for (int i = 0; i < 4; ++i)
    perPixel += in.Targets[i] ? bytes[i] : 0;
  return perPixel * in.Capacity[0] * in.Capacity[1];
}

void vtkPanoramaPass::GetTargetCapacity(int capacity[2]) const
{
  capacity[0] = this->Internal->Capacity[0];
  capacity[1] = this->Internal->Capacity[1];
}

// The shader variant of the current state, and the vertex layout bound to
// it (again after a rebuild or for another variant).
vtkShaderProgram* vtkPanoramaPass::ReadyProgram(vtkOpenGLRenderWindow* win, bool rebuilt)
{
  Internals& in = *this->Internal;
  const ThematicMode thematicMode = in.Thematic.On ? in.Thematic.Mode : ThematicMode::Off;
  const std::string surfaces =
    std::string("\n#define SURFACES ") + (this->NeedsSurfaces() ? "1" : "0");
  const std::string fragment = Variant(vtkPanoramaSynthesisFS,
    "#define PHOTOS " + std::to_string(in.PhotoLayers > 0 ? 1 : 0) + "\n" +
      ThematicDefines(thematicMode) + surfaces);
  const std::string vertex = Variant(vtkPanoramaSynthesisVS,
    std::string("#define GPU_CLIP ") +
      (in.BuiltCulling == vtkPanoramaSceneBuilder::NoCulling ? "1" : "0") + surfaces);
  vtkShaderProgram* program =
    win->GetShaderCache()->ReadyShaderProgram(vertex.c_str(), fragment.c_str(), "");
  if (!program)
  {
    vtkErrorMacro(<< "the panorama shaders did not compile");
    in.Rendered = false;
    return nullptr;
  }
  if (program != in.VAOProgram)
  {
    // Another variant: its attribute locations may differ.
    in.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    in.VAOProgram = program;
  }
  const bool attributes = in.VAOAttributes != in.VAO.GetPointer() || rebuilt;
  in.VAO->Bind();
  if (attributes && in.VertexCount)
  {
    const size_t stride = sizeof(Vertex);
    // A variant that does not use photographs or values has those inputs
    // optimised away: bind only what the program has.
    struct Attribute
    {
      const char* Name;
      std::size_t Offset;
      int Type, Components;
      bool Normalize;
    };
    const Attribute attributes[] = { { "vertexMC", offsetof(Vertex, Position), VTK_FLOAT, 3,
                                       false },
      { "normalMC", offsetof(Vertex, Normal), VTK_FLOAT, 3, false },
      { "colorMC", offsetof(Vertex, Color), VTK_UNSIGNED_CHAR, 4, true },
      { "cameraMC", offsetof(Vertex, Camera), VTK_FLOAT, 1, false },
      { "uvMC", offsetof(Vertex, UV), VTK_FLOAT, 2, false },
      { "layerMC", offsetof(Vertex, Layer), VTK_FLOAT, 1, false },
      { "valueMC", offsetof(Vertex, Value), VTK_FLOAT, 1, false },
      { "surfaceMC", offsetof(Vertex, Surface), VTK_FLOAT, 1, false } };
    for (const Attribute& a : attributes)
      if (program->IsAttributeUsed(a.Name))
        in.VAO->AddAttributeArray(program, in.VBO, a.Name, static_cast<int>(a.Offset), stride,
          a.Type, a.Components, a.Normalize);
    in.VAOAttributes = in.VAO.GetPointer();
  }
  return program;
}

// The one draw: clears, every camera's triangles into its columns of the
// targets, timed on the GPU.
void vtkPanoramaPass::Synthesize(
  vtkOpenGLRenderWindow* win, vtkShaderProgram* program, const int tile[4])
{
  Internals& in = *this->Internal;
  vtkOpenGLState* ostate = win->GetState();
  // Whatever this draw sets goes back as it was when it returns, so that
  // the passes after it (the display, an app's overlay) find their state.
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglScissor scissorSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(ostate, GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthTestSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
  const GLenum rawCaps[] = { GL_CLIP_DISTANCE0, GL_CLIP_DISTANCE1, GL_CLIP_DISTANCE2,
    GL_CLIP_DISTANCE3, GL_CLIP_DISTANCE4, GL_CLIP_DISTANCE5, GL_DEPTH_CLAMP };
  const ScopedRawCapability rawSavers[] = { ScopedRawCapability(rawCaps[0]),
    ScopedRawCapability(rawCaps[1]), ScopedRawCapability(rawCaps[2]),
    ScopedRawCapability(rawCaps[3]), ScopedRawCapability(rawCaps[4]),
    ScopedRawCapability(rawCaps[5]), ScopedRawCapability(rawCaps[6]) };
  ostate->PushFramebufferBindings();
  in.FBO->Bind();
  const bool surfaces = this->NeedsSurfaces(), gbuffers = this->NeedsGBuffers();
  // Outputs without a draw buffer are discarded: colour alone writes 4 bytes a pixel.
  in.FBO->ActivateDrawBuffers(surfaces ? 4 : (gbuffers ? 3 : 1));
  in.DrawnSurfaces = surfaces;
  in.DrawnGBuffers = gbuffers;
  ostate->vtkglViewport(0, 0, tile[2], tile[3]);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglDepthMask(GL_TRUE);
  // GPU time of the clears and the draw, without stalling the CPU for it
  // (a glFinish per synthesis did): read once the GPU is done.
  in.Timer.Start();
  // Only colour and depth are cleared: background pixels are those of
  // alpha 0, and whatever their float targets hold is never read (the
  // read-back and the display mask it). llvmpipe clears 16-byte texels one
  // memcpy at a time: clearing both float targets took longer than the
  // whole draw of a 1 MP panorama.
  const float background[4] = { static_cast<float>(this->Background[0]),
    static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]), 0.0f };
  // Only the part drawn: the targets may be larger (kept from a larger panorama).
  ostate->vtkglEnable(GL_SCISSOR_TEST);
  ostate->vtkglScissor(0, 0, tile[2], tile[3]);
  glClearBufferfv(GL_COLOR, 0, background);
  const float one = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &one);
  ostate->vtkglDisable(GL_SCISSOR_TEST);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_LEQUAL);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglDisable(GL_CULL_FACE);

  in.CameraTexture->Activate();
  program->SetUniformi("cameras", in.CameraTexture->GetTextureUnit());
  // The tile's place: the whole panorama's normalized device coordinates
  // scaled and shifted onto the tile (1 and 0 without one, to the bit).
  const int W = this->GetWidth(), H = this->GetHeight();
  const float tileMap[4] = { static_cast<float>(static_cast<double>(W) / tile[2]),
    static_cast<float>(static_cast<double>(H) / tile[3]),
    static_cast<float>(static_cast<double>(W - 2 * tile[0]) / tile[2] - 1.0),
    static_cast<float>(static_cast<double>(H - 2 * tile[1]) / tile[3] - 1.0) };
  program->SetUniform4f("tileMap", tileMap);
  const int origin[2] = { tile[0], tile[1] };
  program->SetUniform2i("tileOrigin", origin);
  in.PhotoTexture->Activate();
  program->SetUniformi("photos", in.PhotoTexture->GetTextureUnit());
  in.Thematic.Activate(win, program, in.CameraTexture, in.PhotoTexture);

  // Culled geometry arrives clipped to each camera's box: no clipping is
  // left for the GPU (depth clamping keeps rounding at near/far from
  // sending a triangle down llvmpipe's clipping pipeline).
  const bool gpuClip = in.BuiltCulling == vtkPanoramaSceneBuilder::NoCulling;
  for (GLenum cap : rawCaps)
  {
    const bool clamp = cap == GL_DEPTH_CLAMP;
    if (clamp == !gpuClip)
      glEnable(cap);
    else
      glDisable(cap);
  }
  if (in.VertexCount)
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(in.VertexCount));
  in.Timer.Stop();
  in.TimerPending = true;
  in.Thematic.Deactivate();
  in.PhotoTexture->Deactivate();
  in.CameraTexture->Deactivate();
  in.VAO->Release();
  ostate->PopFramebufferBindings();
  in.Rendered = true;
  std::copy(this->Background, this->Background + 3, in.DrawnBackground);
  std::copy(tile, tile + 4, in.DrawnTile);
}

void vtkPanoramaPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  Internals& in = *this->Internal;
  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win =
    ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
  if (!win)
  {
    vtkErrorMacro(<< "needs an OpenGL renderer");
    return;
  }
  if (!this->CameraRig)
  {
    // Nothing to show yet (e.g. an app's overview before a file is open).
    if (this->DisplayColor)
      ren->Clear();
    return;
  }
  this->SynthesisTimeFromTimer(false);
  const int W = this->GetWidth(), H = this->GetHeight();
  int tile[4];
  this->GetTile(tile);
  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  this->MaximumSize = maxTexture;
  if (W <= 0 || H <= 0 || tile[2] > maxTexture || tile[3] > maxTexture)
  {
    if (this->Tile[2] > 0)
      vtkErrorMacro(<< "panorama tile of " << tile[2] << " x " << tile[3]
                    << " pixels: each side must be 1.." << maxTexture << " (GL_MAX_TEXTURE_SIZE)");
    else
      vtkErrorMacro(
        << "panorama of " << W << " x " << H << " pixels: each side must be 1.." << maxTexture
        << " (GL_MAX_TEXTURE_SIZE); render it in tiles (SetTile, vtkPanoramaTileWriter)");
    in.Rendered = false;
    return;
  }
  if (this->Tile[2] > 0 && in.Thematic.On && in.Thematic.Mode == ThematicMode::PanoramaRaster)
  {
    vtkErrorMacro(<< "a panorama-space raster needs the whole panorama, not a tile");
    in.Rendered = false;
    return;
  }

  // ---- Cameras and geometry (rebuilt only when something changed).
  auto t0 = std::chrono::steady_clock::now();
  vtkPanoramaSceneBuilder* builder = this->SceneBuilder;
  vtkPanoramaSceneBuilder::InputStamp stamp =
    builder->GetInputStamp(this->CameraRig, s->GetPropArray(), s->GetPropArrayCount());
  const int culling = !this->SlabCulling ? vtkPanoramaSceneBuilder::NoCulling
    : this->HiddenCulling                ? vtkPanoramaSceneBuilder::HiddenCulling
                                         : vtkPanoramaSceneBuilder::ClipCulling;
  const bool rebuild = !in.VBO || stamp != in.BuiltStamp || in.BuiltCulling != culling ||
    in.BuiltTextures != this->UseTextures || in.BuiltArray != in.Thematic.Array;
  if (rebuild && !this->UploadScene(s, win, culling, stamp))
    return;
  this->LastTriangleCount = static_cast<long long>(in.VertexCount / 3);

  // ---- Render targets.
  bool redraw = rebuild || !in.Rendered || in.DrawnBackground[0] != this->Background[0] ||
    in.DrawnBackground[1] != this->Background[1] || in.DrawnBackground[2] != this->Background[2] ||
    !std::equal(tile, tile + 4, in.DrawnTile);
  if (this->UpdateTargets(win, tile[2], tile[3], this->NeedsGBuffers(), this->NeedsSurfaces()))
    redraw = true;
  if ((this->NeedsSurfaces() && !in.DrawnSurfaces) || (this->NeedsGBuffers() && !in.DrawnGBuffers))
    redraw = true; // the edge style (or a G-buffer reader) was chosen after the last synthesis
  vtkShaderProgram* program = this->ReadyProgram(win, rebuild);
  if (!program)
    return;
  auto t1 = std::chrono::steady_clock::now();
  this->LastSetupTime = std::chrono::duration<double, std::milli>(t1 - t0).count();

  // Only the display changes (zoom, pan, frustum overlay): no new synthesis.
  this->LastRenderSynthesized = redraw;
  if (redraw)
    this->Synthesize(win, program, tile);
  else
    in.VAO->Release();
  if (!this->Stylize(win, redraw))
    return;

  // ---- Show the colour target in the renderer's viewport, aspect kept.
  if (this->DisplayColor)
  {
    this->DisplayPass->GetViewport()->SetPanoramaSize(W, H);
    this->DisplayPass->SetBackground(this->Background);
    this->DisplayPass->SetColorTexture(
      in.Stylized ? this->Stylization->GetOutput() : in.Targets[0].GetPointer());
    this->DisplayPass->SetPositionTexture(in.DrawnGBuffers ? in.Targets[1].GetPointer() : nullptr);
    this->DisplayPass->Render(s);
  }
}

// The post-process stage: run again after a synthesis or a change of its
// settings; its settings belong to it alone, so their time stamp is enough.
bool vtkPanoramaPass::Stylize(vtkOpenGLRenderWindow* win, bool synthesized)
{
  Internals& in = *this->Internal;
  vtkPanoramaStylization* style = this->Stylization;
  if (style->GetStyle() == vtkPanoramaStylization::None)
  {
    in.Stylized = false;
    this->LastStylizationTime = 0;
    return true;
  }
  if (in.Stylized && !synthesized && style->GetMTime() <= in.StylizedTime)
    return true;
  in.Stylized = style->Apply(win, in.Targets[0], in.Targets[1], in.Targets[2], in.Width, in.Height,
    in.DrawnSurfaces ? in.Targets[3].GetPointer() : nullptr);
  in.StylizedTime = style->GetMTime();
  if (!in.Stylized)
  {
    in.Rendered = false;
    return false;
  }
  return true;
}

vtkPanoramaViewport* vtkPanoramaPass::GetViewport() const
{
  // The rig may change size in place: the viewport follows it when asked.
  vtkPanoramaViewport* viewport = this->DisplayPass->GetViewport();
  viewport->SetPanoramaSize(this->GetWidth(), this->GetHeight());
  return viewport;
}

void vtkPanoramaPass::SetDisplayZoom(double zoom)
{
  this->DisplayPass->GetViewport()->SetZoom(zoom);
}

double vtkPanoramaPass::GetDisplayZoom() const
{
  return this->DisplayPass->GetViewport()->GetZoom();
}

double vtkPanoramaPass::GetDisplayScale() const
{
  return this->GetViewport()->GetScale();
}

bool vtkPanoramaPass::DisplayToPanorama(double x, double y, double& px, double& py) const
{
  return this->GetViewport()->DisplayToPanorama(x, y, px, py);
}

void vtkPanoramaPass::SetDisplayCenter(double x, double y)
{
  this->DisplayPass->GetViewport()->SetCenter(x, y);
}

void vtkPanoramaPass::ResetDisplay()
{
  this->DisplayPass->GetViewport()->Reset();
}

void vtkPanoramaPass::GetDisplayCenter(double c[2]) const
{
  this->GetViewport()->GetCenter(c);
}

void vtkPanoramaPass::SetFrustum(vtkMatrix4x4* worldToClip)
{
  this->DisplayPass->SetFrustum(worldToClip);
}

bool vtkPanoramaPass::GetShowFrustum() const
{
  return this->DisplayPass->GetShowFrustum();
}

void vtkPanoramaPass::SetMarkers(const std::vector<std::array<double, 4>>& segments)
{
  this->DisplayPass->SetMarkers(segments);
}

void vtkPanoramaPass::SetThematic(int width, int height, int layers,
  const std::vector<float>& values, const std::vector<float>& frames)
{
  Internals& in = *this->Internal;
  in.Thematic.On = true;
  in.Thematic.Mode = ThematicMode::FacadeRasters;
  in.Thematic.Dirty = true;
  in.Thematic.Size[0] = std::max(1, width);
  in.Thematic.Size[1] = std::max(1, height);
  in.Thematic.Size[2] = std::max(1, layers);
  in.Thematic.Values = values;
  in.Thematic.Values.resize(
    static_cast<std::size_t>(in.Thematic.Size[0]) * in.Thematic.Size[1] * in.Thematic.Size[2],
    std::numeric_limits<float>::quiet_NaN());
  in.Thematic.Frames = frames;
  in.Rendered = false;
}

void vtkPanoramaPass::SetThematicArray(const std::string& name)
{
  Internals& in = *this->Internal;
  in.Thematic.On = true;
  in.Thematic.Mode = ThematicMode::Array;
  in.Thematic.Array = name;
  in.Thematic.Dirty = true;
  in.Rendered = false;
}

bool vtkPanoramaPass::SetPanoramaRaster(int width, int height, const std::vector<float>& values)
{
  Internals& in = *this->Internal;
  if (width != this->GetWidth() || height != this->GetHeight() ||
    values.size() != static_cast<std::size_t>(width) * height)
  {
    vtkErrorMacro(<< "panorama raster of " << width << " x " << height
                  << " pixels: the panorama is " << this->GetWidth() << " x " << this->GetHeight());
    return false;
  }
  in.Thematic.On = true;
  in.Thematic.Mode = ThematicMode::PanoramaRaster;
  in.Thematic.PanoramaRaster = values;
  in.Thematic.PanoramaRasterSize[0] = width;
  in.Thematic.PanoramaRasterSize[1] = height;
  in.Thematic.PanoramaRasterTexture = nullptr; // re-uploaded at the next Render
  in.Thematic.Dirty = true;
  in.Rendered = false;
  return true;
}

void vtkPanoramaPass::ClearThematic()
{
  this->Internal->Thematic.On = false;
  this->Internal->Rendered = false;
}

bool vtkPanoramaPass::GetThematic() const
{
  return this->Internal->Thematic.On;
}

void vtkPanoramaPass::SetColorTable(const unsigned char rgba[256 * 4])
{
  std::copy(rgba, rgba + 256 * 4, this->Internal->Thematic.ColorTable);
  this->Internal->Thematic.Dirty = true;
  this->Internal->Rendered = false;
}

void vtkPanoramaPass::SetThematicRange(double minimum, double maximum)
{
  this->Internal->Thematic.Range[0] = minimum;
  this->Internal->Thematic.Range[1] = maximum > minimum ? maximum : minimum + 1e-12;
  this->Internal->Rendered = false;
}

bool vtkPanoramaPass::NeedsGBuffers() const
{
  return this->GBuffers || this->Stylization->GetStyle() != vtkPanoramaStylization::None ||
    this->DisplayPass->GetShowFrustum();
}

bool vtkPanoramaPass::GetDrewGBuffers() const
{
  return this->Internal->DrawnGBuffers;
}

bool vtkPanoramaPass::NeedsSurfaces() const
{
  return this->Stylization->GetStyle() == vtkPanoramaStylization::Edges &&
    this->Stylization->GetSurfaceEdges();
}

void vtkPanoramaPass::Invalidate()
{
  this->Internal->Rendered = false;
}

void vtkPanoramaPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& in = *this->Internal;
  os << indent << "CameraRig: " << this->CameraRig << "\n";
  os << indent << "SlabCulling: " << (this->SlabCulling ? "On" : "Off") << "\n";
  os << indent << "HiddenCulling: " << (this->HiddenCulling ? "On" : "Off") << "\n";
  os << indent << "UseTextures: " << (this->UseTextures ? "On" : "Off") << "\n";
  os << indent << "DisplayColor: " << (this->DisplayColor ? "On" : "Off") << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "Size: " << this->GetWidth() << " x " << this->GetHeight() << "\n";
  os << indent << "TargetCapacity: " << in.Capacity[0] << " x " << in.Capacity[1] << " ("
     << this->GetTargetBytes() << " bytes)\n";
  os << indent << "KeepTargets: " << (this->KeepTargets ? "On" : "Off") << "\n";
  os << indent << "GBuffers: " << (this->GBuffers ? "On" : "Off") << "\n";
  static const char* modes[] = { "off", "facade rasters", "array", "panorama raster" };
  const ThematicMapping& t = in.Thematic;
  os << indent << "Thematic: " << modes[static_cast<int>(t.On ? t.Mode : ThematicMode::Off)]
     << "\n";
  os << indent << "ThematicArray: " << t.Array << "\n";
  os << indent << "ThematicRasters: " << t.Size[0] << " x " << t.Size[1] << " x " << t.Size[2]
     << ", " << t.Frames.size() / 16 << " camera frames\n";
  os << indent << "PanoramaRaster: " << t.PanoramaRasterSize[0] << " x " << t.PanoramaRasterSize[1]
     << "\n";
  os << indent << "ThematicRange: " << t.Range[0] << " " << t.Range[1] << "\n";
  os << indent << "ColorTable: (" << int(t.ColorTable[0]) << " " << int(t.ColorTable[1]) << " "
     << int(t.ColorTable[2]) << ") .. (" << int(t.ColorTable[1020]) << " "
     << int(t.ColorTable[1021]) << " " << int(t.ColorTable[1022]) << ")\n";
  os << indent << "LastSetupTime: " << this->LastSetupTime << " ms\n";
  os << indent << "LastSynthesisTime: " << this->LastSynthesisTime << " ms (GPU)\n";
  os << indent << "LastStylizationTime: " << this->LastStylizationTime << " ms (GPU)\n";
  os << indent << "LastReadBackTime: " << this->LastReadBackTime << " ms\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
  os << indent << "LastRenderSynthesized: " << (this->LastRenderSynthesized ? "yes" : "no") << "\n";
  os << indent << "MaximumSize: " << this->MaximumSize << "\n";
  if (this->Tile[2] > 0)
    os << indent << "Tile: " << this->Tile[0] << " " << this->Tile[1] << " " << this->Tile[2]
       << " x " << this->Tile[3] << "\n";
  else
    os << indent << "Tile: (the whole panorama)\n";
  os << indent << "SceneBuilder:\n";
  this->SceneBuilder->PrintSelf(os, indent.GetNextIndent());
  os << indent << "Stylization:\n";
  this->Stylization->PrintSelf(os, indent.GetNextIndent());
  os << indent << "DisplayPass:\n";
  this->DisplayPass->PrintSelf(os, indent.GetNextIndent());
}
