// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMultiStylePass.h"

#include "vtkFocusStyleWeights.h"
#include "vtkMultiStyleCreaseFS.h"
#include "vtkMultiStyleLineFS.h"
#include "vtkMultiStyleSurfaceFS.h"
#include "vtkMultiStyleWeightsFS.h"
#include "vtkMultiStyleWeightsVS.h"

#include "vtkCamera.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderTimer.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProp.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkMultiStylePass);
vtkCxxSetObjectMacro(vtkMultiStylePass, DelegatePass, vtkRenderPass);
vtkCxxSetObjectMacro(vtkMultiStylePass, FocusWeights, vtkFocusStyleWeights);

namespace
{
// The style array the pass recognises its geometry by.
const char* StyleArray = "StyleBuildingIndex";

// Per-corner edge distances of vtkCreaseLines' port 1: lines in the surface.
const char* CreaseEdgeArray = "StyleCreaseEdge";

bool HasPointArray(vtkAbstractMapper* mapper, const char* name)
{
  auto* pm = vtkPolyDataMapper::SafeDownCast(mapper);
  vtkPolyData* input = pm ? pm->GetInput() : nullptr;
  return input && input->GetPointData()->GetArray(name);
}

bool IsStyled(vtkAbstractMapper* mapper)
{
  return HasPointArray(mapper, StyleArray);
}

// Enough columns for 16.7 million buildings in a texture of at most 4096 rows.
constexpr int TableWidth = 4096;
}

struct vtkMultiStylePass::Internals
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  vtkSmartPointer<vtkTextureObject> Color;
  vtkSmartPointer<vtkTextureObject> Depth;
  vtkSmartPointer<vtkTextureObject> Table;
  std::unique_ptr<vtkOpenGLQuadHelper> Copy;
  vtkMTimeType TableSource = 0; // MTime of the weights output last uploaded
  std::vector<float> TableData;
  vtkTimeStamp ShaderTime;
  std::string Defines; // the shader variant of the last frame (its #defines)
  vtkOpenGLRenderTimer Timers[3];
  std::chrono::steady_clock::time_point StageStart[3];

  // The focus settings of this frame (Now) and those a transition starts
  // from (Prev, with the table they had; BeginFocusTransition).
  struct FocusSettings
  {
    std::array<float, 3 * vtkFocusStyleWeights::MaximumFocusPoints> Focus{};
    int FocusCount = 0;
    int BuildingCount = 0;
    int Metric = 1;
    int PerBuilding = 0;
    int MultiFocus = 0;
    float Zones[3] = { 30.f, 90.f, 200.f };
  };
  FocusSettings Now, Prev;
  vtkSmartPointer<vtkTextureObject> PrevTable;

  // Uniforms of this frame.
  int Parallel = 0;
  float Near = 0.1f, Far = 1000.f;
  float ViewportOrigin[2] = { 0.f, 0.f };
  int Size[2] = { 0, 0 };
  std::vector<float> Kernel; // Gaussian weights, row by row, summing to 1
};

void vtkMultiStylePass::SetLineProp(vtkProp* prop)
{
  if (prop == this->LineProp)
    return;
  if (this->LineProp)
    this->LineProp->UnRegister(this);
  this->LineProp = prop;
  if (prop)
    prop->Register(this);
  // Which fragment code a mapper gets depends on it.
  this->Internal->ShaderTime.Modified();
  this->Modified();
}

vtkMultiStylePass::vtkMultiStylePass()
  : Internal(new Internals)
{
  this->Internal->ShaderTime.Modified();
}

vtkMultiStylePass::~vtkMultiStylePass()
{
  this->SetDelegatePass(nullptr);
  this->SetFocusWeights(nullptr);
  this->SetLineProp(nullptr);
}

void vtkMultiStylePass::PrepareMapper(vtkPolyDataMapper* mapper)
{
  if (!mapper)
    return;
  mapper->MapDataArrayToVertexAttribute(
    "styleBuildingIndex", StyleArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  // Bound only where the input has it (and the shader reads it).
  mapper->MapDataArrayToVertexAttribute(
    "styleCreaseEdge", CreaseEdgeArray, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  if (auto* gl = vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
    gl->SetVBOShiftScaleMethod(vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE);
}

void vtkMultiStylePass::SetFixedWeights(double phong, double gooch, double line)
{
  const double sum = phong + gooch + line;
  if (!(sum > 0.0) || phong < 0.0 || gooch < 0.0 || line < 0.0)
  {
    vtkErrorMacro("fixed weights must be non-negative with a positive sum");
    return;
  }
  this->FixedWeights[0] = phong / sum;
  this->FixedWeights[1] = gooch / sum;
  this->FixedWeights[2] = line / sum;
  this->UseFixedWeights = true;
  this->Modified();
}

void vtkMultiStylePass::ClearFixedWeights()
{
  if (this->UseFixedWeights)
  {
    this->UseFixedWeights = false;
    this->Modified();
  }
}

void vtkMultiStylePass::SetCreaseLineMode(int mode)
{
  mode = std::min(std::max(mode, 0), 1);
  if (mode == this->CreaseLineMode)
    return;
  this->CreaseLineMode = mode;
  // The surfaces' fragment code depends on it.
  this->Internal->ShaderTime.Modified();
  this->Modified();
}

vtkMTimeType vtkMultiStylePass::GetShaderStageMTime()
{
  return this->Internal->ShaderTime.GetMTime();
}

bool vtkMultiStylePass::PreReplaceShaderValues(std::string& vertexShader, std::string&,
  std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!IsStyled(mapper))
    return true;
  const bool line = prop && prop == this->LineProp;
  const bool creases =
    !line && this->CreaseLineMode == LinesInSurfaces && HasPointArray(mapper, CreaseEdgeArray);
  // The settings the branches depend on, as constants: a software
  // rasteriser runs both sides of a branch on a uniform, so each
  // combination is a shader of its own (compiled once, then cached).
  const std::string& defines = this->Internal->Defines;
  vtkShaderProgram::Substitute(vertexShader, "//VTK::CustomUniforms::Dec",
    "//VTK::CustomUniforms::Dec\n" + defines + vtkMultiStyleWeightsVS +
      (creases ? "in float styleCreaseEdge;\nout vec3 msCreaseEdgeVSOutput;\n" : ""));
  vtkShaderProgram::Substitute(vertexShader, "//VTK::CustomEnd::Impl",
    std::string("msPositionVSOutput = vertexMC.xyz;\n"
                "msRowVSOutput = msBuildingRow(styleBuildingIndex);\n"
                // The previous table is read only while a transition blends.
                "#if MS_TRANSITION\n"
                "msPrevRowVSOutput = msPrevBuildingRow(styleBuildingIndex);\n"
                "#else\n"
                "msPrevRowVSOutput = vec4(0.0);\n"
                "#endif\n") +
      // vtkCreaseLines' code: corner + 4 x the triangle's marked edges.
      (creases
          ? "{\n"
            "  int msCode = int(styleCreaseEdge + 0.5);\n"
            "  int msCorner = msCode & 3;\n"
            "  int msMarked = msCode >> 2;\n"
            "  vec3 msBary = vec3(msCorner == 0, msCorner == 1, msCorner == 2);\n"
            "  msCreaseEdgeVSOutput = vec3((msMarked & 1) != 0 ? msBary.z : 1.0,\n"
            "    (msMarked & 2) != 0 ? msBary.x : 1.0, (msMarked & 4) != 0 ? msBary.y : 1.0);\n"
            "}\n"
          : "") +
      "//VTK::CustomEnd::Impl");
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::CustomUniforms::Dec",
    "//VTK::CustomUniforms::Dec\n" + defines + vtkMultiStyleWeightsFS +
      (line ? vtkMultiStyleLineFS : vtkMultiStyleSurfaceFS) +
      (creases ? vtkMultiStyleCreaseFS : ""));
  if (creases)
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::UniformFlow::Impl",
      "vec3 msCreaseDx = dFdx(msCreaseEdgeVSOutput);\n"
      "vec3 msCreaseDy = dFdy(msCreaseEdgeVSOutput);\n//VTK::UniformFlow::Impl");
  // After VTK's lighting and textures, before its depth peeling and picking.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::Impl",
    std::string(line
        ? "vec3 msLineWeights = msStyleWeights();\n"
          "if (msLineWeights.z <= 0.0) discard;\n"
          "gl_FragData[0] = vec4(msLineColor, msLineVisibility() * "
          "min(msLineWeights.z, 1.0));\n"
        : "vec3 msWeights = msNormalisedWeights();\n"
          "gl_FragData[0].rgb = msBlend(gl_FragData[0].rgb, diffuseColor, normalVCVSOutput, "
          "msWeights);\n") +
      (creases ? "gl_FragData[0].rgb = mix(gl_FragData[0].rgb, msLineColor, "
                 "msCreaseCoverage(msCreaseDx, msCreaseDy) * msWeights.z);\n"
               : "") +
      "//VTK::DepthPeeling::Impl");
  return true;
}

bool vtkMultiStylePass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  // Our program (a uniform need not be used: the variant with fixed
  // weights, say, has no focus uniforms left).
  if (!program || !IsStyled(mapper) || !program->GetFragmentShader() ||
    program->GetFragmentShader()->GetSource().find("msStyleWeights") == std::string::npos)
    return true;
  Internals& in = *this->Internal;
  const bool blending = this->TransitionFraction < 1.0 && in.PrevTable;
  // The same uniforms for this frame's focus ("ms...") and the one a
  // transition starts from ("msPrev..."); a sampler must name a unit of the
  // right type even where it is not read.
  auto focusUniforms = [&](const std::string& prefix, const Internals::FocusSettings& f,
                         vtkTextureObject* table, int buildings) {
    program->SetUniform3fv(
      (prefix + "Focus").c_str(), vtkFocusStyleWeights::MaximumFocusPoints, f.Focus.data());
    program->SetUniformi((prefix + "FocusCount").c_str(), f.FocusCount);
    program->SetUniformi((prefix + "Metric").c_str(), f.Metric);
    program->SetUniformi((prefix + "PerBuilding").c_str(), f.PerBuilding);
    program->SetUniformi((prefix + "MultiFocus").c_str(), f.MultiFocus);
    program->SetUniform3f((prefix + "Zones").c_str(), f.Zones);
    program->SetUniformi((prefix + "BuildingCount").c_str(), buildings);
    if (table)
      program->SetUniformi((prefix + "BuildingTable").c_str(), table->GetTextureUnit());
  };
  focusUniforms("ms", in.Now, in.Table, in.Now.BuildingCount);
  focusUniforms("msPrev", in.Prev, blending ? in.PrevTable.Get() : in.Table.Get(),
    blending ? in.Prev.BuildingCount : 0);
  program->SetUniformi("msTableWidth", TableWidth);
  program->SetUniformf(
    "msTransition", blending ? static_cast<float>(this->TransitionFraction) : 1.f);
  program->SetUniformi("msZoneView", this->ZoneView ? 1 : 0);
  program->SetUniformi("msFixed", this->UseFixedWeights ? 1 : 0);
  program->SetUniform3f("msFixedWeights", this->FixedWeights);
  if (prop && prop == this->LineProp)
  {
    if (in.Depth)
      program->SetUniformi("msSceneDepth", in.Depth->GetTextureUnit());
    program->SetUniform2f("msViewportOrigin", in.ViewportOrigin);
    program->SetUniform2i("msViewportSize", in.Size);
    program->SetUniformf("msNear", in.Near);
    program->SetUniformf("msFar", in.Far);
    program->SetUniformi("msParallel", in.Parallel);
    program->SetUniformi("msRadius", this->VisibilityRadius);
    program->SetUniform1fv("msKernel", static_cast<int>(in.Kernel.size()), in.Kernel.data());
    program->SetUniformf("msDepthTolerance", static_cast<float>(this->DepthTolerance));
    program->SetUniformf("msDepthOffset", static_cast<float>(this->DepthOffset));
    program->SetUniform3f("msLineColor", this->LineColor);
  }
  else
  {
    program->SetUniform3f("msCoolColor", this->CoolColor);
    program->SetUniform3f("msWarmColor", this->WarmColor);
    program->SetUniformf("msGoochAlpha", static_cast<float>(this->GoochAlpha));
    program->SetUniformf("msGoochBeta", static_cast<float>(this->GoochBeta));
    program->SetUniform3f("msGoochLight", this->GoochLightDirection);
    program->SetUniform3f("msPaperColor", this->PaperColor);
    float zoneColors[3][3];
    for (int style = 0; style < 3; ++style)
    {
      double rgb[3];
      vtkMultiStylePass::GetZoneColor(style, rgb);
      for (int k = 0; k < 3; ++k)
        zoneColors[style][k] = static_cast<float>(rgb[k]);
    }
    program->SetUniform3fv("msZoneColor", 3, zoneColors);
    if (program->IsUniformUsed("msCreaseLines"))
    {
      const bool shown = this->LineProp && this->LineProp->GetVisibility();
      program->SetUniformi("msCreaseLines", shown ? 1 : 0);
      program->SetUniformf("msLineHalfWidth", static_cast<float>(this->CreaseLineWidth));
      program->SetUniform3f("msLineColor", this->LineColor);
    }
  }
  return true;
}

void vtkMultiStylePass::BeginFocusTransition()
{
  Internals& in = *this->Internal;
  if (!in.Table)
    return; // nothing drawn yet: nothing to blend from
  // What the last frame drew becomes the start; the current table object is
  // kept for it and the next frame uploads the new weights into a new one.
  in.PrevTable = in.Table;
  in.Table = nullptr;
  in.TableSource = 0;
  in.Prev = in.Now;
  this->TransitionFraction = 0.0;
  this->Modified();
}

void vtkMultiStylePass::EndFocusTransition()
{
  this->Internal->PrevTable = nullptr;
  this->TransitionFraction = 1.0;
  this->Modified();
}

bool vtkMultiStylePass::InFocusTransition() const
{
  return this->Internal->PrevTable && this->TransitionFraction < 1.0;
}

void vtkMultiStylePass::GetZoneColor(int style, double rgb[3])
{
  // Red, blue and yellow: told apart also by most colour-blind readers, and
  // none of them a surface type's colour.
  static const double colors[3][3] = { { 0.86, 0.16, 0.14 }, { 0.18, 0.35, 0.85 },
    { 0.96, 0.84, 0.16 } };
  const int s = std::min(std::max(style, 0), 2);
  std::copy(colors[s], colors[s] + 3, rgb);
}

void vtkMultiStylePass::BeginStage(int k)
{
  Internals& in = *this->Internal;
  if (this->FenceStages)
  {
    glFinish();
    in.StageStart[k] = std::chrono::steady_clock::now();
  }
  else if (!in.Timers[k].Started())
    in.Timers[k].Start();
}

void vtkMultiStylePass::EndStage(int k)
{
  Internals& in = *this->Internal;
  if (this->FenceStages)
  {
    glFinish();
    this->StageTimes[k] =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - in.StageStart[k])
        .count();
  }
  else if (in.Timers[k].Started() && !in.Timers[k].Stopped())
    in.Timers[k].Stop();
}

vtkLight* vtkMultiStylePass::FindKeyLight(vtkRenderer* r)
{
  // The brightest switched-on light is the key light of Phong's set (a
  // light kit's fill, head and back lights are fractions of it).
  vtkLight* key = nullptr;
  vtkLightCollection* lights = r->GetLights();
  vtkCollectionSimpleIterator it;
  lights->InitTraversal(it);
  while (vtkLight* light = lights->GetNextLight(it))
    if (light->GetSwitch() && light->GetIntensity() > 0.0 &&
      (!key || light->GetIntensity() > key->GetIntensity()))
      key = light;
  return key;
}

void vtkMultiStylePass::GetTowardsKeyLight(vtkRenderer* r, double towards[3])
{
  vtkLight* key = vtkMultiStylePass::FindKeyLight(r);
  vtkCamera* camera = r->GetActiveCamera();
  double p[4] = { 0, 0, 0, 1 }, f[4] = { 0, 0, 0, 1 };
  if (!key || key->LightTypeIsHeadlight())
  {
    camera->GetPosition(p);
    camera->GetFocalPoint(f);
  }
  else
  {
    key->GetPosition(p);
    key->GetFocalPoint(f);
    if (key->LightTypeIsCameraLight())
    {
      // What vtkRenderer::UpdateLightGeometry gives the light before it is drawn.
      vtkMatrix4x4* toWorld = camera->GetCameraLightTransformMatrix();
      toWorld->MultiplyPoint(p, p);
      toWorld->MultiplyPoint(f, f);
      for (int k = 0; k < 3; ++k)
      {
        p[k] /= p[3];
        f[k] /= f[3];
      }
    }
  }
  vtkMath::Subtract(p, f, towards);
}

void vtkMultiStylePass::UpdateGoochLight(vtkRenderer* r)
{
  double towards[3] = { 0.0, 0.0, 1.0 }; // a headlight
  vtkLight* key = vtkMultiStylePass::FindKeyLight(r);
  if (key && !key->LightTypeIsHeadlight())
  {
    // World direction towards the light, as VTK's lighting takes it (camera
    // lights follow the camera through their transform), into view space.
    double world[3];
    vtkMultiStylePass::GetTowardsKeyLight(r, world);
    vtkMatrix4x4* view = r->GetActiveCamera()->GetViewTransformMatrix();
    for (int i = 0; i < 3; ++i)
      towards[i] = view->GetElement(i, 0) * world[0] + view->GetElement(i, 1) * world[1] +
        view->GetElement(i, 2) * world[2];
    if (vtkMath::Normalize(towards) <= 0.0)
    {
      towards[0] = towards[1] = 0.0;
      towards[2] = 1.0;
    }
  }
  std::copy(towards, towards + 3, this->GoochLightDirection);
}

void vtkMultiStylePass::Render(const vtkRenderState* s)
{
  vtkOpenGLClearErrorMacro();
  this->NumberOfRenderedProps = 0;
  Internals& in = *this->Internal;
  vtkRenderer* r = s->GetRenderer();
  auto* renWin = static_cast<vtkOpenGLRenderWindow*>(r->GetRenderWindow());
  vtkOpenGLState* ostate = renWin->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglScissor scissorSaver(ostate);

  if (!this->DelegatePass)
  {
    vtkNew<vtkRenderStepsPass> steps;
    this->SetDelegatePass(steps);
  }
  int x = 0, y = 0, w = 0, h = 0;
  if (vtkFrameBufferObjectBase* target = s->GetFrameBuffer())
    target->GetLastSize(w, h);
  else
    r->GetTiledSizeAndOrigin(&w, &h, &x, &y);
  if (w <= 0 || h <= 0)
    return;

  for (int k = 0; k < 3; ++k)
    if (!this->FenceStages && in.Timers[k].Ready())
    {
      this->StageTimes[k] = in.Timers[k].GetElapsedMilliseconds();
      in.Timers[k].Reset();
    }

  // The focus: uniforms, and the per-building table when it changed. A
  // failed update (e.g. zones not increasing) keeps the last good focus.
  if (this->FocusWeights)
  {
    vtkFocusStyleWeights* fw = this->FocusWeights;
    fw->Update();
    vtkPolyData* out = fw->GetOutput();
    auto* table =
      vtkFloatArray::SafeDownCast(out->GetFieldData()->GetArray("BuildingStyleWeights"));
    if (table)
    {
      const auto& focus = fw->GetFocusPoints();
      in.Now.FocusCount = static_cast<int>(
        std::min<std::size_t>(focus.size(), vtkFocusStyleWeights::MaximumFocusPoints));
      for (int i = 0; i < in.Now.FocusCount; ++i)
        for (int k = 0; k < 3; ++k)
          in.Now.Focus[3 * i + k] = static_cast<float>(focus[i][k]);
      in.Now.Metric = fw->GetMetric();
      in.Now.PerBuilding = fw->GetComposition() == vtkFocusStyleWeights::PerBuilding ? 1 : 0;
      in.Now.MultiFocus = fw->GetMultiFocus();
      for (int k = 0; k < 3; ++k)
        in.Now.Zones[k] = static_cast<float>(fw->GetEffectiveZones()[k]);
    }
    if (table && (out->GetMTime() != in.TableSource || !in.Table))
    {
      const vtkIdType n = std::max<vtkIdType>(table->GetNumberOfTuples(), 1);
      const int rows = static_cast<int>((n + TableWidth - 1) / TableWidth);
      in.TableData.assign(static_cast<std::size_t>(TableWidth) * rows * 4, 0.f);
      std::copy(table->GetPointer(0), table->GetPointer(0) + 4 * table->GetNumberOfTuples(),
        in.TableData.begin());
      if (!in.Table)
      {
        in.Table = vtkSmartPointer<vtkTextureObject>::New();
        in.Table->SetContext(renWin);
      }
      in.Table->Create2DFromRaw(TableWidth, rows, 4, VTK_FLOAT, in.TableData.data());
      in.TableSource = out->GetMTime();
      in.Now.BuildingCount = static_cast<int>(table->GetNumberOfTuples());
      ++this->TableUploads;
    }
  }
  if (!in.Table)
  {
    // No focus source: every styled building all lines (a row of zeros but f_l).
    in.TableData.assign(static_cast<std::size_t>(TableWidth) * 4, 0.f);
    in.Table = vtkSmartPointer<vtkTextureObject>::New();
    in.Table->SetContext(renWin);
    in.Table->Create2DFromRaw(TableWidth, 1, 4, VTK_FLOAT, in.TableData.data());
  }

  {
    const int radius = this->VisibilityRadius;
    const double sigma = this->VisibilitySigma;
    in.Kernel.clear();
    double sum = 0.0;
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx)
      {
        const double w = std::exp(-(dx * dx + dy * dy) / (2.0 * sigma * sigma));
        in.Kernel.push_back(static_cast<float>(w));
        sum += w;
      }
    for (float& w : in.Kernel)
      w = static_cast<float>(w / sum);
  }
  vtkCamera* camera = r->GetActiveCamera();
  in.Parallel = camera->GetParallelProjection() ? 1 : 0;
  this->UpdateGoochLight(r);

  std::vector<vtkProp*> geometry, lines;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* p = s->GetPropArray()[i];
    (p == this->LineProp ? lines : geometry).push_back(p);
  }
  const bool blending = this->TransitionFraction < 1.0 && in.PrevTable;
  {
    // The shader variant of this frame's settings (see PreReplaceShaderValues).
    auto flag = [](const char* name, int value) {
      return std::string("#define ") + name + " " + std::to_string(value) + "\n";
    };
    std::string defines = flag("MS_FIXED", this->UseFixedWeights ? 1 : 0) +
      flag("MS_ZONE_VIEW", this->ZoneView ? 1 : 0) + flag("MS_TRANSITION", blending ? 1 : 0) +
      flag("MS_METRIC", in.Now.Metric) + flag("MS_MULTI_FOCUS", in.Now.MultiFocus) +
      flag("MS_PREV_METRIC", blending ? in.Prev.Metric : 0) +
      flag("MS_PREV_MULTI_FOCUS", blending ? in.Prev.MultiFocus : 0);
    if (defines != in.Defines)
    {
      in.Defines = defines;
      in.ShaderTime.Modified();
    }
  }

  if (this->CreaseLineMode == LinesInSurfaces)
  {
    // The lines are in the surfaces and nothing later reads the depth: the
    // delegate draws straight into the target, one stage, no copy. The line
    // prop is not drawn (its visibility reaches the surfaces' shaders).
    in.Table->Activate();
    if (blending)
      in.PrevTable->Activate();
    vtkRenderState direct(r);
    direct.SetPropArrayAndCount(geometry.data(), static_cast<int>(geometry.size()));
    direct.SetFrameBuffer(s->GetFrameBuffer());
    this->BeginStage(0);
    this->PreRender(&direct);
    this->DelegatePass->Render(&direct);
    this->PostRender(&direct);
    this->EndStage(0);
    this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
    if (blending)
      in.PrevTable->Deactivate();
    in.Table->Deactivate();
    if (this->FenceStages)
      this->StageTimes[1] = this->StageTimes[2] = 0.0;
    vtkOpenGLCheckErrorMacro("failed after the multi-style pass");
    return;
  }

  // Targets.
  if (!in.Framebuffer)
  {
    in.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.Framebuffer->SetContext(renWin);
    in.Color = vtkSmartPointer<vtkTextureObject>::New();
    in.Color->SetContext(renWin);
    in.Color->Create2D(w, h, 4, VTK_UNSIGNED_CHAR, false);
    in.Depth = vtkSmartPointer<vtkTextureObject>::New();
    in.Depth->SetContext(renWin);
    in.Depth->AllocateDepth(w, h, vtkTextureObject::Float32);
    // Sampled with texelFetch: the texture must be complete (no mipmaps).
    for (vtkTextureObject* t : { in.Color.Get(), in.Depth.Get() })
    {
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
    }
  }
  in.Color->Resize(w, h);
  in.Depth->Resize(w, h);
  in.Size[0] = w;
  in.Size[1] = h;
  in.ViewportOrigin[0] = 0.f;
  in.ViewportOrigin[1] = 0.f;

  ostate->PushFramebufferBindings();
  in.Framebuffer->Bind();
  in.Framebuffer->AddColorAttachment(0, in.Color);
  in.Framebuffer->ActivateDrawBuffers(1);
  in.Framebuffer->AddDepthAttachment(in.Depth);
  in.Framebuffer->StartNonOrtho(w, h);
  ostate->vtkglViewport(0, 0, w, h);
  ostate->vtkglScissor(0, 0, w, h);
  ostate->vtkglDepthMask(GL_TRUE);
  ostate->vtkglClearDepth(1.0);
  ostate->vtkglClear(GL_DEPTH_BUFFER_BIT);
  in.Table->Activate();
  if (blending)
    in.PrevTable->Activate();

  // Geometry stage: the delegate renders all but the lines, styled where styled.
  {
    vtkRenderState geometryState(r);
    geometryState.SetPropArrayAndCount(geometry.data(), static_cast<int>(geometry.size()));
    geometryState.SetFrameBuffer(in.Framebuffer);
    this->BeginStage(0);
    this->PreRender(&geometryState);
    this->DelegatePass->Render(&geometryState);
    this->PostRender(&geometryState);
    this->EndStage(0);
    this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  }

  // Line stage: depth read from the texture, not tested.
  if (!lines.empty())
  {
    double range[2];
    camera->GetClippingRange(range);
    in.Near = static_cast<float>(range[0]);
    in.Far = static_cast<float>(range[1]);
    in.Framebuffer->RemoveDepthAttachment();
    in.Depth->Activate();
    in.Depth->SendParameters(); // a new texture's filters reach GL only here
    // The camera pass restored the viewport and scissor box it found.
    ostate->vtkglViewport(0, 0, w, h);
    ostate->vtkglScissor(0, 0, w, h);
    ostate->vtkglDisable(GL_DEPTH_TEST);
    ostate->vtkglEnable(GL_BLEND);
    ostate->vtkglBlendFuncSeparate(
      GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    vtkRenderState lineState(r);
    lineState.SetPropArrayAndCount(lines.data(), static_cast<int>(lines.size()));
    lineState.SetFrameBuffer(in.Framebuffer);
    this->BeginStage(1);
    this->PreRender(&lineState);
    for (vtkProp* p : lines)
      this->NumberOfRenderedProps += p->RenderOpaqueGeometry(r);
    this->PostRender(&lineState);
    this->EndStage(1);
    in.Depth->Deactivate();
  }
  if (blending)
    in.PrevTable->Deactivate();
  in.Table->Deactivate();
  in.Framebuffer->RemoveColorAttachments(1);
  in.Framebuffer->RemoveDepthAttachment();
  ostate->PopFramebufferBindings();

  // Copy colour and depth into the target.
  if (!in.Copy)
  {
    std::string fs = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(
      fs, "//VTK::FSQ::Decl", "uniform sampler2D msColor;\nuniform sampler2D msDepth;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::FSQ::Impl",
      "  gl_FragData[0] = texture(msColor, texCoord);\n  gl_FragDepth = texture(msDepth, "
      "texCoord).r;\n");
    in.Copy.reset(new vtkOpenGLQuadHelper(
      renWin, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fs.c_str(), ""));
  }
  else
    renWin->GetShaderCache()->ReadyShaderProgram(in.Copy->Program);
  if (!in.Copy->Program || !in.Copy->Program->GetCompiled())
  {
    vtkErrorMacro("could not build the copy shader");
    return;
  }
  this->BeginStage(2);
  ostate->vtkglViewport(x, y, w, h);
  ostate->vtkglScissor(x, y, w, h);
  ostate->vtkglDisable(GL_BLEND);
  ostate->vtkglEnable(GL_DEPTH_TEST);
  ostate->vtkglDepthFunc(GL_ALWAYS);
  ostate->vtkglDepthMask(GL_TRUE);
  in.Color->Activate();
  in.Depth->Activate();
  in.Copy->Program->SetUniformi("msColor", in.Color->GetTextureUnit());
  in.Copy->Program->SetUniformi("msDepth", in.Depth->GetTextureUnit());
  in.Copy->Render();
  in.Depth->Deactivate();
  in.Color->Deactivate();
  this->EndStage(2);
  vtkOpenGLCheckErrorMacro("failed after the multi-style pass");
}

void vtkMultiStylePass::ReleaseGraphicsResources(vtkWindow* w)
{
  this->Superclass::ReleaseGraphicsResources(w);
  Internals& in = *this->Internal;
  if (this->DelegatePass)
    this->DelegatePass->ReleaseGraphicsResources(w);
  if (in.Copy)
  {
    in.Copy->ReleaseGraphicsResources(w);
    in.Copy.reset();
  }
  for (auto* t : { in.Color.Get(), in.Depth.Get(), in.Table.Get() })
    if (t)
      t->ReleaseGraphicsResources(w);
  if (in.Framebuffer)
    in.Framebuffer->ReleaseGraphicsResources(w);
  in.Framebuffer = nullptr;
  in.Color = nullptr;
  in.Depth = nullptr;
  in.Table = nullptr;
  in.TableSource = 0;
  for (auto& t : in.Timers)
    t.ReleaseGraphicsResources();
}

void vtkMultiStylePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  auto v3 = [&](const char* name, const double* v) {
    os << indent << name << ": " << v[0] << ", " << v[1] << ", " << v[2] << "\n";
  };
  os << indent << "DelegatePass: " << this->DelegatePass << "\n";
  os << indent << "FocusWeights: " << this->FocusWeights << "\n";
  os << indent << "LineProp: " << this->LineProp << "\n";
  v3("CoolColor", this->CoolColor);
  v3("WarmColor", this->WarmColor);
  os << indent << "GoochAlpha: " << this->GoochAlpha << "\n";
  os << indent << "GoochBeta: " << this->GoochBeta << "\n";
  v3("GoochLightDirection (last frame)", this->GoochLightDirection);
  v3("PaperColor", this->PaperColor);
  v3("LineColor", this->LineColor);
  os << indent << "CreaseLineMode: "
     << (this->CreaseLineMode == LinesInSurfaces ? "LinesInSurfaces" : "LinePrimitives") << "\n";
  os << indent << "CreaseLineWidth: " << this->CreaseLineWidth << "\n";
  os << indent << "VisibilityRadius: " << this->VisibilityRadius << "\n";
  os << indent << "VisibilitySigma: " << this->VisibilitySigma << "\n";
  os << indent << "DepthTolerance: " << this->DepthTolerance << "\n";
  os << indent << "DepthOffset: " << this->DepthOffset << "\n";
  os << indent << "ZoneView: " << this->ZoneView << "\n";
  os << indent << "TransitionFraction: " << this->TransitionFraction << "\n";
  os << indent << "FixedWeights: " << (this->UseFixedWeights ? "" : "(off) ")
     << this->FixedWeights[0] << ", " << this->FixedWeights[1] << ", " << this->FixedWeights[2]
     << "\n";
  os << indent << "FenceStages: " << this->FenceStages << "\n";
  os << indent << "TableUploads: " << this->TableUploads << "\n";
  os << indent << "StageTimes (ms): " << this->StageTimes[0] << ", " << this->StageTimes[1] << ", "
     << this->StageTimes[2] << "\n";
}
