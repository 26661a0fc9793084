// SPDX-License-Identifier: BSD-3-Clause
// vtkPanoramaPass's state between renders, shared by its translation units
// (vtkPanoramaPass.cxx draws, vtkPanoramaPassReadBack.cxx reads back): the
// render targets, the uploaded scene and the thematic mapping.
#ifndef vtkPanoramaPassInternals_h
#define vtkPanoramaPassInternals_h

#include "vtkPanoramaPass.h"

#include "vtkMCOPCameraTable.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPanoramaArrayTexture.h"
#include "vtkPanoramaSceneBuilder.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkUrbanLensHugePages.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace urbanlens
{
// What colours the panorama besides the plain surface colours; the
// synthesis shader is compiled for one of them (THEMATIC, the same numbers).
enum class ThematicMode
{
  Off = 0,
  FacadeRasters = 1,  // per-façade rasters of a raster index (vtkFacadeRasters)
  Array = 2,          // a point or cell array of the geometry
  PanoramaRaster = 3, // one raster in panorama space
};

// The shader's names for the modes, so that it compares with names, not numbers.
inline std::string ThematicDefines(ThematicMode mode)
{
  return "#define THEMATIC_OFF " + std::to_string(static_cast<int>(ThematicMode::Off)) +
    "\n#define THEMATIC_FACADE_RASTERS " +
    std::to_string(static_cast<int>(ThematicMode::FacadeRasters)) + "\n#define THEMATIC_ARRAY " +
    std::to_string(static_cast<int>(ThematicMode::Array)) + "\n#define THEMATIC_PANORAMA_RASTER " +
    std::to_string(static_cast<int>(ThematicMode::PanoramaRaster)) + "\n#define THEMATIC " +
    std::to_string(static_cast<int>(mode));
}

// The thematic mapping's state and textures (uploaded at the next Render when dirty).
struct ThematicMapping
{
  bool On = false, Dirty = false;
  ThematicMode Mode = ThematicMode::FacadeRasters; // which, while On
  std::string Array;
  std::vector<float> PanoramaRaster;
  int PanoramaRasterSize[2] = { 0, 0 };
  int Size[3] = { 1, 1, 1 };
  std::vector<float> Values, Frames;
  unsigned char ColorTable[256 * 4];
  double Range[2] = { 0.0, 1.0 };
  vtkSmartPointer<vtkPanoramaArrayTexture> ValueTexture;
  vtkSmartPointer<vtkTextureObject> FrameTexture, ColorTableTexture, PanoramaRasterTexture;

  void Release(vtkWindow* w)
  {
    for (auto* t : { static_cast<vtkTextureObject*>(this->ValueTexture.GetPointer()),
           this->FrameTexture.GetPointer(), this->ColorTableTexture.GetPointer(),
           this->PanoramaRasterTexture.GetPointer() })
      if (t)
        t->ReleaseGraphicsResources(w);
    this->ValueTexture = nullptr;
    this->FrameTexture = nullptr;
    this->ColorTableTexture = nullptr;
    this->PanoramaRasterTexture = nullptr;
    this->Dirty = this->On;
  }

  // Binds the mapping's textures to `program`; the samplers it does not use
  // get units of their own type (GL refuses a draw with a sampler2D and a
  // sampler2DArray on one unit).
  void Activate(vtkOpenGLRenderWindow* win, vtkShaderProgram* program, vtkTextureObject* any2D,
    vtkTextureObject* anyArray)
  {
    if (!this->On)
    {
      program->SetUniformi("thematicValues", anyArray->GetTextureUnit());
      program->SetUniformi("thematicFrames", any2D->GetTextureUnit());
      program->SetUniformi("colorTable", any2D->GetTextureUnit());
      program->SetUniformi("panoramaRaster", any2D->GetTextureUnit());
      return;
    }
    if (this->Dirty || !this->ValueTexture)
    {
      if (!this->ValueTexture)
      {
        this->ValueTexture = vtkSmartPointer<vtkPanoramaArrayTexture>::New();
        this->ValueTexture->SetContext(win);
      }
      this->ValueTexture->SetMinificationFilter(vtkTextureObject::Nearest);
      this->ValueTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->ValueTexture->Create2DArrayFromRaw(
        this->Size[0], this->Size[1], this->Size[2], 1, VTK_FLOAT, this->Values.data());
      for (auto* t : { &this->FrameTexture, &this->ColorTableTexture })
      {
        if (!*t)
        {
          *t = vtkSmartPointer<vtkTextureObject>::New();
          (*t)->SetContext(win);
        }
        (*t)->SetMinificationFilter(vtkTextureObject::Nearest);
        (*t)->SetMagnificationFilter(vtkTextureObject::Nearest);
      }
      constexpr unsigned int floats = vtkMCOPCameraTable::FacadeFrame::Floats;
      const unsigned int cameras =
        static_cast<unsigned int>(std::max<std::size_t>(1, this->Frames.size() / floats));
      this->Frames.resize(cameras * floats, -1.0f);
      this->FrameTexture->Create2DFromRaw(4, cameras, 4, VTK_FLOAT, this->Frames.data());
      this->ColorTableTexture->Create2DFromRaw(256, 1, 4, VTK_UNSIGNED_CHAR, this->ColorTable);
      this->Dirty = false;
    }
    this->ValueTexture->Activate();
    program->SetUniformi("thematicValues", this->ValueTexture->GetTextureUnit());
    this->FrameTexture->Activate();
    this->ColorTableTexture->Activate();
    program->SetUniformi("thematicFrames", this->FrameTexture->GetTextureUnit());
    program->SetUniformi("colorTable", this->ColorTableTexture->GetTextureUnit());
    const float range[2] = { static_cast<float>(this->Range[0]),
      static_cast<float>(this->Range[1]) };
    program->SetUniform2f("thematicRange", range);
    if (this->Mode == ThematicMode::PanoramaRaster)
    {
      if (!this->PanoramaRasterTexture)
      {
        this->PanoramaRasterTexture = vtkSmartPointer<vtkTextureObject>::New();
        this->PanoramaRasterTexture->SetContext(win);
        this->PanoramaRasterTexture->SetMinificationFilter(vtkTextureObject::Nearest);
        this->PanoramaRasterTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
        this->PanoramaRasterTexture->Create2DFromRaw(this->PanoramaRasterSize[0],
          this->PanoramaRasterSize[1], 1, VTK_FLOAT, this->PanoramaRaster.data());
      }
      this->PanoramaRasterTexture->Activate();
      program->SetUniformi("panoramaRaster", this->PanoramaRasterTexture->GetTextureUnit());
    }
    else
    {
      program->SetUniformi("panoramaRaster", any2D->GetTextureUnit());
    }
  }

  void Deactivate()
  {
    if (!this->On)
      return;
    this->ValueTexture->Deactivate();
    this->FrameTexture->Deactivate();
    this->ColorTableTexture->Deactivate();
    if (this->Mode == ThematicMode::PanoramaRaster && this->PanoramaRasterTexture)
      this->PanoramaRasterTexture->Deactivate();
  }
};
}

struct vtkPanoramaPass::Internals
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  // Colour, position + camera, normal + depth; and the surface numbers
  // (R32F), made and drawn only while the edge style needs them.
  vtkSmartPointer<vtkTextureObject> Targets[4];
  bool DrawnSurfaces = false;
  bool DrawnGBuffers = false;
  vtkSmartPointer<vtkTextureObject> CameraTexture;
  vtkSmartPointer<vtkPanoramaArrayTexture> PhotoTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkOpenGLRenderTimer Timer;
  bool TimerPending = false;
  vtkPanoramaSceneBuilder::InputStamp BuiltStamp; // what the uploaded scene was built from
  int BuiltCulling = vtkPanoramaSceneBuilder::HiddenCulling;
  bool BuiltTextures = true;
  std::string BuiltArray;
  std::size_t VertexCount = 0;
  int Width = 0, Height = 0;  // the panorama (or tile) drawn
  int Capacity[2] = { 0, 0 }; // the targets' size: at least Width x Height
  bool Rendered = false;
  std::vector<float, urbanlens::HugePageAllocator<float>> Staging;
  vtkShaderProgram* VAOProgram = nullptr;
  vtkOpenGLVertexArrayObject* VAOAttributes = nullptr;
  urbanlens::ThematicMapping Thematic;
  double DrawnBackground[3] = { -1, -1, -1 };
  int DrawnTile[4] = { -1, -1, -1, -1 };
  int PhotoLayers = 0;
  bool Stylized = false; // the stylization's output is of the current synthesis
  vtkMTimeType StylizedTime = 0;
};

#endif
