#include "vtkPanoramaPass.h"

#include "PanoramaGeometry.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkImageReader2.h"
#include "vtkImageReader2Factory.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkIntArray.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkStringArray.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"
#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <array>
#include <chrono>
#include <type_traits>
#include <cmath>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkPanoramaPass);
vtkCxxSetObjectMacro(vtkPanoramaPass, CameraRig, vtkTable);

namespace
{
using urbanlens::Camera;
using urbanlens::Cross;
using urbanlens::Dot;
using urbanlens::Triangle;
using urbanlens::Vec3;
using urbanlens::Vertex;

// Photo textures share one 2D array texture, each image resampled to one
// layer of this size (CityGML façade photos are small; Berlin's are <= 512).
constexpr int PhotoSize = 512;

// Bilinear resampling of an RGB(A) image to PhotoSize x PhotoSize RGBA.
void Resample(vtkImageData* image, unsigned char* out)
{
  int dims[3];
  image->GetDimensions(dims);
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  const int comps = scalars->GetNumberOfComponents();
  for (int y = 0; y < PhotoSize; ++y)
  {
    const double fy = std::max(0.0, (y + 0.5) * dims[1] / PhotoSize - 0.5);
    const int y0 = std::min(static_cast<int>(fy), dims[1] - 1), y1 = std::min(y0 + 1, dims[1] - 1);
    const double wy = fy - y0;
    for (int x = 0; x < PhotoSize; ++x)
    {
      const double fx = std::max(0.0, (x + 0.5) * dims[0] / PhotoSize - 0.5);
      const int x0 = std::min(static_cast<int>(fx), dims[0] - 1), x1 = std::min(x0 + 1, dims[0] - 1);
      const double wx = fx - x0;
      for (int c = 0; c < 4; ++c)
      {
        if (c >= comps || (comps < 3 && c < 3 && c > 0))
        {
          // grey images: repeat the grey; missing alpha: opaque
          out[4 * (y * PhotoSize + x) + c] = c == 3 ? 255 : out[4 * (y * PhotoSize + x)];
          continue;
        }
        auto at = [&](int xx, int yy) { return scalars->GetComponent(static_cast<vtkIdType>(yy) * dims[0] + xx, c); };
        const double v = (1 - wy) * ((1 - wx) * at(x0, y0) + wx * at(x1, y0)) + wy * ((1 - wx) * at(x0, y1) + wx * at(x1, y1));
        out[4 * (y * PhotoSize + x) + c] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, v + 0.5)));
      }
    }
  }
}

// Per camera: the world -> clip rows of its orthographic view-projection,
// then (viewport NDC x0, x1, near, far). One texture row per camera.
constexpr int CameraTexels = 4;

const char* VertexShader = R"(//VTK::System::Dec
//URBANLENS::Variant
in vec3 vertexMC;
in vec3 normalMC;
in vec4 colorMC;
in float cameraMC;
in vec2 uvMC;
in float layerMC;
in float valueMC;
uniform sampler2D cameras;
out vec2 uv;
flat out float layer;
out float value;
// Few varyings: llvmpipe sets up every one for every triangle, and the
// triangles are many (one per camera that sees them).
out vec4 positionDepth; // world position, distance along the view
flat out vec4 normalCamera; // normal turned to the camera, camera id
flat out vec3 shade; // the face's lit colour (flat faces, directional lights)
void main()
{
  int c = int(cameraMC + 0.5);
  vec4 r0 = texelFetch(cameras, ivec2(0, c), 0);
  vec4 r1 = texelFetch(cameras, ivec2(1, c), 0);
  vec4 r2 = texelFetch(cameras, ivec2(2, c), 0);
  vec4 vp = texelFetch(cameras, ivec2(3, c), 0);
  vec4 p = vec4(vertexMC, 1.0);
  vec3 clip = vec3(dot(r0, p), dot(r1, p), dot(r2, p));
#if GPU_CLIP
  // Keep the camera's window only. (Culled geometry comes clipped to it:
  // a shader that merely writes gl_ClipDistance sends every triangle down
  // llvmpipe's clipping pipeline, enabled or not.)
  gl_ClipDistance[0] = clip.x + 1.0;
  gl_ClipDistance[1] = 1.0 - clip.x;
#else
  // Clipped on the CPU, a corner on the window's edge may still come out a
  // rounding error beyond it, and llvmpipe would clip its whole batch.
  clip.xy = clamp(clip.xy, -1.0, 1.0);
#endif
  // Squeeze the camera's window into its viewport columns.
  gl_Position = vec4(mix(vp.x, vp.y, 0.5 * (clip.x + 1.0)), clip.y, clip.z, 1.0);
  positionDepth = vec4(vertexMC, 0.5 * (clip.z * (vp.w - vp.z) + vp.w + vp.z));
  vec3 viewDirection = normalize(r2.xyz);
  vec3 n = dot(normalMC, viewDirection) > 0.0 ? -normalMC : normalMC;
  normalCamera = vec4(n, cameraMC);
  // Head light (each façade is seen frontally, so it alone would give every
  // wall the same shade) plus a fixed sky light from the south-west, which
  // tells façades of different orientation apart.
  const vec3 sky = vec3(-0.48, -0.64, 0.6);
  shade = colorMC.rgb * (0.3 + 0.4 * max(dot(n, -viewDirection), 0.0) + 0.3 * max(dot(n, sky), 0.0));
  uv = uvMC;
  layer = layerMC;
  value = valueMC;
}
)";

// Variants by preprocessor (PHOTOS, THEMATIC 0-3), not by uniform
// branches: a software rasterizer pays for every branch of every fragment.
const char* FragmentShader = R"(//VTK::System::Dec
//URBANLENS::Variant
in vec4 positionDepth;
flat in vec4 normalCamera;
flat in vec3 shade;
in vec2 uv;
flat in float layer;
uniform sampler2DArray photos;
uniform sampler2D thematicFrames;
uniform sampler2DArray thematicValues;
uniform sampler2D colorTable;
uniform vec2 thematicRange;
uniform sampler2D panoramaRaster;
in float value;
//VTK::Output::Dec
#if THEMATIC
// A thematic value through the colour table; NaN (no data) as grey stripes,
// unlike any colour map.
vec3 ThematicColor(float v)
{
  if (isnan(v))
  {
    return mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 4.0), 2.0) < 1.0 ? vec3(0.42) : vec3(0.62);
  }
  float t = clamp((v - thematicRange.x) / (thematicRange.y - thematicRange.x), 0.0, 1.0);
  return texelFetch(colorTable, ivec2(int(t * 255.0 + 0.5), 0), 0).rgb;
}
#endif
void main()
{
  vec3 base = shade;
#if PHOTOS
  if (layer >= 0.0)
  {
    // Photographs already carry their light: shown as they are (wrap mode).
    base = texture(photos, vec3(fract(uv), layer)).rgb;
  }
#endif
#if THEMATIC == 2 || THEMATIC == 3
#if THEMATIC == 2
  // A VTK array of the geometry, interpolated like any scalar.
  float thematicValue = value;
#else
  // One raster in panorama space: pixel for pixel.
  float thematicValue = texelFetch(panoramaRaster, ivec2(gl_FragCoord.xy), 0).r;
#endif
  base = ThematicColor(thematicValue);
#endif
#if THEMATIC == 1
  {
    // The façade raster under this pixel, in the façade's own (u, v) frame,
    // where the pixel lies on the façade's plane (not a roof behind it).
    int c = int(normalCamera.w + 0.5);
    vec4 f0 = texelFetch(thematicFrames, ivec2(0, c), 0);
    vec4 f1 = texelFetch(thematicFrames, ivec2(1, c), 0);
    vec4 f2 = texelFetch(thematicFrames, ivec2(2, c), 0);
    vec4 f3 = texelFetch(thematicFrames, ivec2(3, c), 0);
    if (f2.w >= 0.0)
    {
      vec3 d = positionDepth.xyz - f0.xyz;
      float u = dot(d, f1.xyz);
      float v = dot(d, f2.xyz);
      float off = abs(dot(d, cross(f1.xyz, f2.xyz)));
      if (off < max(f3.z, 0.05) && u >= -1e-3 && u <= f0.w + 1e-3 && v >= -1e-3 && v <= f1.w + 1e-3)
      {
        ivec2 cell = ivec2(clamp(floor(u / f0.w * f3.x), 0.0, f3.x - 1.0), clamp(floor(v / f1.w * f3.y), 0.0, f3.y - 1.0));
        base = ThematicColor(texelFetch(thematicValues, ivec3(cell, int(f2.w + 0.5)), 0).r);
      }
    }
  }
#endif
  gl_FragData[0] = vec4(base, 1.0);
  gl_FragData[1] = vec4(positionDepth.xyz, normalCamera.w);
  gl_FragData[2] = vec4(normalCamera.xyz, positionDepth.w);
}
)";

// Shows the colour target in the viewport (zoomed and panned by `window`)
// and, on the GPU, marks which pixels' G-buffer positions lie inside the
// detail camera's view frustum (Pasewaldt et al. 2013, sec. 3.3): the rest
// is washed out.
const char* DisplayShader = R"(//VTK::System::Dec
//URBANLENS::Variant
in vec2 texCoord;
uniform sampler2D colorTexture;
uniform sampler2D positionTexture;
uniform vec4 window;
uniform vec3 background;
uniform mat4 frustum;
uniform vec3 frustumColor;
uniform int markerCount;
uniform vec4 markers[16]; // segments (x0, y0, x1, y1) in panorama pixels
uniform vec2 panoramaSize;
uniform float markerWidth; // in panorama pixels
//VTK::Output::Dec
void main()
{
  vec2 tc = window.xy + texCoord * window.zw;
  if (any(lessThan(tc, vec2(0.0))) || any(greaterThan(tc, vec2(1.0))))
  {
    gl_FragData[0] = vec4(background, 1.0);
    return;
  }
  vec4 color = texture(colorTexture, tc);
  vec3 c = color.rgb;
#if FRUSTUM
  {
    // Pixels outside the frustum are washed out; those inside keep their
    // true colours, so that thematic values still read against the legend.
    // Background pixels (alpha 0) have no position.
    vec4 p = texture(positionTexture, tc);
    if (color.a > 0.5)
    {
      vec4 q = frustum * vec4(p.xyz, 1.0);
      if (!(q.w > 0.0 && all(lessThanEqual(abs(q.xyz), vec3(q.w)))))
      {
        c = mix(c, frustumColor, 0.6);
      }
    }
  }
#endif
#if MARKERS
  // Measurement overlays: segments drawn over the panorama.
  vec2 px = tc * panoramaSize;
  for (int i = 0; i < markerCount; ++i)
  {
    vec2 a = markers[i].xy, b = markers[i].zw, ab = b - a;
    float t = dot(ab, ab) > 0.0 ? clamp(dot(px - a, ab) / dot(ab, ab), 0.0, 1.0) : 0.0;
    if (length(px - (a + t * ab)) <= markerWidth)
    {
      c = vec3(0.85, 0.1, 0.1);
    }
  }
#endif
  gl_FragData[0] = vec4(c, 1.0);
}
)";

std::string Variant(const char* source, const std::string& defines)
{
  std::string s = source;
  const std::string tag = "//URBANLENS::Variant";
  s.replace(s.find(tag), tag.size(), defines);
  return s;
}

void SurfaceColor(int type, unsigned char c[4])
{
  // Walls light stone, roofs tile red, ground grey, closure light blue.
  static const unsigned char palette[7][3] = { { 200, 200, 200 }, { 236, 226, 204 },
    { 184, 78, 58 }, { 115, 115, 115 }, { 150, 190, 230 }, { 200, 170, 120 }, { 170, 200, 150 } };
  const int t = (type >= 0 && type < 7) ? type : 0;
  c[0] = palette[t][0];
  c[1] = palette[t][1];
  c[2] = palette[t][2];
  c[3] = 255;
}

}

struct vtkPanoramaPass::Internals
{
  vtkSmartPointer<vtkOpenGLFramebufferObject> FBO;
  vtkSmartPointer<vtkTextureObject> Targets[3];
  vtkSmartPointer<vtkTextureObject> CameraTexture;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  std::unique_ptr<vtkOpenGLQuadHelper> Display;
  vtkMTimeType BuiltTime = 0;
  urbanlens::Culling BuiltCulling = urbanlens::Culling::Hidden;
  bool BuiltTextures = true;
  std::string BuiltArray;
  std::size_t VertexCount = 0;
  int Width = 0, Height = 0;
  bool Rendered = false;
  std::vector<Camera> Cameras;
  std::vector<float> Staging;
  vtkShaderProgram* VAOProgram = nullptr;
  vtkOpenGLVertexArrayObject* VAOAttributes = nullptr;
  std::string DisplayDefines;
  unsigned int PhotoTexture = 0;
  // Thematic mapping (uploaded at the next Render when dirty).
  bool ThematicOn = false, ThematicDirty = false;
  int ThematicMode = 1; // 1 façade rasters, 2 VTK array, 3 panorama raster
  std::string ThematicArray;
  vtkSmartPointer<vtkTextureObject> PanoramaRasterTexture;
  std::vector<float> PanoramaRaster;
  int PanoramaRasterSize[2] = { 0, 0 };
  int ThematicSize[3] = { 1, 1, 1 };
  std::vector<float> ThematicValues, ThematicFrames;
  unsigned char ColorTable[256 * 4];
  double ThematicRange[2] = { 0.0, 1.0 };
  unsigned int ThematicValueTexture = 0;
  vtkSmartPointer<vtkTextureObject> ThematicFrameTexture, ColorTableTexture;
  int ViewportSize[2] = { 0, 0 };
  double DrawnBackground[3] = { -1, -1, -1 };
  int PhotoLayers = 0;
};

vtkPanoramaPass::vtkPanoramaPass()
  : Internal(new Internals)
{
  // Default colour table: grey ramp (vtkThematicColorMap has the presets).
  for (int i = 0; i < 256; ++i)
  {
    for (int k = 0; k < 3; ++k)
      this->Internal->ColorTable[4 * i + k] = static_cast<unsigned char>(i);
    this->Internal->ColorTable[4 * i + 3] = 255;
  }
  this->FrustumMatrix = vtkMatrix4x4::New();
}

vtkPanoramaPass::~vtkPanoramaPass()
{
  this->SetCameraRig(nullptr);
  this->FrustumMatrix->Delete();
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
  if (in.CameraTexture)
    in.CameraTexture->ReleaseGraphicsResources(w);
  if (in.VBO)
    in.VBO->ReleaseGraphicsResources();
  if (in.VAO)
    in.VAO->ReleaseGraphicsResources();
  if (in.Display)
    in.Display->ReleaseGraphicsResources(w);
  if (in.PhotoTexture)
  {
    glDeleteTextures(1, &in.PhotoTexture);
    in.PhotoTexture = 0;
    in.PhotoLayers = 0;
  }
  if (in.ThematicValueTexture)
  {
    glDeleteTextures(1, &in.ThematicValueTexture);
    in.ThematicValueTexture = 0;
  }
  for (auto* t : { in.ThematicFrameTexture.GetPointer(), in.ColorTableTexture.GetPointer(),
         in.PanoramaRasterTexture.GetPointer() })
    if (t)
      t->ReleaseGraphicsResources(w);
  in.ThematicFrameTexture = nullptr;
  in.ColorTableTexture = nullptr;
  in.PanoramaRasterTexture = nullptr;
  in.ThematicDirty = in.ThematicOn;
  in.FBO = nullptr;
  for (auto& t : in.Targets)
    t = nullptr;
  in.CameraTexture = nullptr;
  in.VBO = nullptr;
  in.VAO = nullptr;
  in.Display.reset();
  in.BuiltTime = 0;
  in.Width = in.Height = 0;
  in.Rendered = false;
}

void vtkPanoramaPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  Internals& in = *this->Internal;
  vtkOpenGLRenderer* ren = vtkOpenGLRenderer::SafeDownCast(s->GetRenderer());
  vtkOpenGLRenderWindow* win = ren ? vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()) : nullptr;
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
  vtkOpenGLState* ostate = win->GetState();
  const int W = this->GetWidth(), H = this->GetHeight();
  GLint maxTexture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  this->MaximumSize = maxTexture;
  if (W <= 0 || H <= 0 || W > maxTexture || H > maxTexture)
  {
    vtkErrorMacro(<< "panorama of " << W << " x " << H << " pixels: each side must be 1.."
                  << maxTexture << " (GL_MAX_TEXTURE_SIZE)");
    in.Rendered = false;
    return;
  }

  // ---- Cameras and geometry (rebuilt only when something changed).
  auto t0 = std::chrono::steady_clock::now();
  vtkMTimeType mtime = this->CameraRig->GetMTime();
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkActor* actor = vtkActor::SafeDownCast(s->GetPropArray()[i]);
    auto* mapper = actor ? vtkPolyDataMapper::SafeDownCast(actor->GetMapper()) : nullptr;
    if (mapper && mapper->GetInput())
    {
      mtime = std::max({ mtime, actor->GetMTime(), mapper->GetInput()->GetMTime() });
    }
  }
  const urbanlens::Culling culling = !this->SlabCulling ? urbanlens::Culling::None
    : this->HiddenCulling                                 ? urbanlens::Culling::Hidden
                                                          : urbanlens::Culling::Clip;
  const bool rebuild = !in.VBO || mtime > in.BuiltTime || in.BuiltCulling != culling ||
    in.BuiltTextures != this->UseTextures || in.BuiltArray != in.ThematicArray;
  if (rebuild)
  {
    vtkTable* rig = this->CameraRig;
    auto col = [rig](const char* name) { return vtkDataArray::SafeDownCast(rig->GetColumnByName(name)); };
    vtkDataArray *pos = col("Position"), *dir = col("Direction"), *up = col("ViewUp"),
                 *ww = col("WindowWidth"), *wh = col("WindowHeight"), *cn = col("ClipNear"),
                 *cf = col("ClipFar"), *x0 = col("ViewportX0"), *x1 = col("ViewportX1");
    if (!pos || !dir || !up || !ww || !wh || !cn || !cf || !x0 || !x1)
    {
      vtkErrorMacro(<< "the camera table lacks columns of vtkMCOPCameraRig");
      return;
    }
    const vtkIdType numCameras = rig->GetNumberOfRows();
    in.Cameras.resize(numCameras);
    std::vector<float> texels(static_cast<std::size_t>(numCameras) * CameraTexels * 4);
    for (vtkIdType c = 0; c < numCameras; ++c)
    {
      Camera& cam = in.Cameras[c];
      pos->GetTuple(c, cam.Pos.data());
      dir->GetTuple(c, cam.Dir.data());
      up->GetTuple(c, cam.Up.data());
      cam.Right = Cross(cam.Dir, cam.Up);
      cam.HalfW = 0.5 * ww->GetTuple1(c);
      cam.HalfH = 0.5 * wh->GetTuple1(c);
      cam.Near = cn->GetTuple1(c);
      cam.Far = cf->GetTuple1(c);
      cam.X0 = static_cast<int>(x0->GetTuple1(c));
      cam.X1 = static_cast<int>(x1->GetTuple1(c));
      float* t = &texels[static_cast<std::size_t>(c) * CameraTexels * 4];
      const double fn = cam.Far - cam.Near;
      for (int k = 0; k < 3; ++k)
      {
        t[k] = static_cast<float>(cam.Right[k] / cam.HalfW);
        t[4 + k] = static_cast<float>(cam.Up[k] / cam.HalfH);
        t[8 + k] = static_cast<float>(2.0 * cam.Dir[k] / fn);
      }
      t[3] = static_cast<float>(-Dot(cam.Right, cam.Pos) / cam.HalfW);
      t[7] = static_cast<float>(-Dot(cam.Up, cam.Pos) / cam.HalfH);
      t[11] = static_cast<float>(-2.0 * Dot(cam.Dir, cam.Pos) / fn - (cam.Far + cam.Near) / fn);
      t[12] = static_cast<float>(2.0 * cam.X0 / W - 1.0);
      t[13] = static_cast<float>(2.0 * cam.X1 / W - 1.0);
      t[14] = static_cast<float>(cam.Near);
      t[15] = static_cast<float>(cam.Far);
    }
    if (!in.CameraTexture)
    {
      in.CameraTexture = vtkSmartPointer<vtkTextureObject>::New();
      in.CameraTexture->SetContext(win);
    }
    in.CameraTexture->SetMinificationFilter(vtkTextureObject::Nearest);
    in.CameraTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
    in.CameraTexture->Create2DFromRaw(CameraTexels, static_cast<unsigned int>(std::max<vtkIdType>(numCameras, 1)),
      4, VTK_FLOAT, texels.data());

    // Triangles of every visible actor; their photographs as layers.
    std::vector<Triangle> tris;
    std::vector<unsigned char> photoTexels;
    int photoLayers = 0;
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      vtkActor* actor = vtkActor::SafeDownCast(s->GetPropArray()[i]);
      if (!actor || !actor->GetVisibility())
        continue;
      auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
      vtkPolyData* pd = mapper ? mapper->GetInput() : nullptr;
      if (!pd || !pd->GetPolys() || !pd->GetPoints())
        continue;
      ++this->NumberOfRenderedProps;
      vtkMatrix4x4* m = actor->GetMatrix();
      const bool identity = m->IsIdentity();
      auto* types = vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("SurfaceType"));
      // X3DMaterial colours belong to the appearance, shown with the photographs.
      auto* materials = this->UseTextures
        ? vtkUnsignedCharArray::SafeDownCast(pd->GetCellData()->GetArray("MaterialColor"))
        : nullptr;
      auto* normals = vtkDataArray::SafeDownCast(pd->GetCellData()->GetArray("Normal"));
      // The triangulator's PolygonIndex ties triangles to their polygon.
      vtkDataArray* polygonIndex = pd->GetCellData()->GetArray("PolygonIndex");
      const long long polygonBase = static_cast<long long>(i) << 40; // actor i
      // Thematic values from a named point or cell array (first component).
      vtkDataArray* pointValues = nullptr;
      vtkDataArray* cellValues = nullptr;
      if (!in.ThematicArray.empty())
      {
        pointValues = pd->GetPointData()->GetArray(in.ThematicArray.c_str());
        if (!pointValues)
          cellValues = pd->GetCellData()->GetArray(in.ThematicArray.c_str());
        if (!pointValues && !cellValues && in.ThematicOn && in.ThematicMode == 2)
          vtkWarningMacro(<< "the geometry has no point or cell array '" << in.ThematicArray << "'");
      }
      // Photographs: the reader's TextureFiles (full paths), TextureIndex
      // per cell and TCoords per point. A missing image is a warning and
      // its surfaces keep their plain colour.
      auto* textureIndex = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("TextureIndex"));
      auto* files = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("TextureFiles"));
      vtkDataArray* tcoords = pd->GetPointData()->GetTCoords();
      std::vector<int> layerOf;
      if (this->UseTextures && textureIndex && files && tcoords)
      {
        int missing = 0;
        std::string firstMissing;
        for (vtkIdType f = 0; f < files->GetNumberOfValues(); ++f)
        {
          // Safe reader: size limit, no FIFO, no crash on a truncated PNG.
          vtkNew<vtkImageData> img;
          std::string imageError;
          int layer = -1;
          if (vtkUrbanLensImageReader::ReadImage(files->GetValue(f), img, imageError))
          {
            if (img->GetNumberOfPoints() > 0 && img->GetPointData()->GetScalars())
            {
              photoTexels.resize(static_cast<std::size_t>(photoLayers + 1) * PhotoSize * PhotoSize * 4);
              Resample(img, &photoTexels[static_cast<std::size_t>(photoLayers) * PhotoSize * PhotoSize * 4]);
              layer = photoLayers++;
            }
          }
          if (layer < 0 && missing++ == 0)
            firstMissing = imageError.empty() ? files->GetValue(f) : imageError;
          layerOf.push_back(layer);
        }
        if (missing)
        {
          vtkWarningMacro(<< missing << " of " << files->GetNumberOfValues()
                          << " texture images could not be read (e.g. " << firstMissing
                          << "); those surfaces keep their plain colour");
        }
      }
      unsigned char actorColor[4] = { 255, 255, 255, 255 };
      double rgb[3];
      actor->GetProperty()->GetDiffuseColor(rgb);
      for (int k = 0; k < 3; ++k)
        actorColor[k] = static_cast<unsigned char>(std::lround(255.0 * rgb[k]));
      const vtkIdType offset = pd->GetNumberOfVerts() + pd->GetNumberOfLines();
      vtkIdType cellId = offset;
      auto iter = vtk::TakeSmartPointer(pd->GetPolys()->NewIterator());
      for (iter->GoToFirstCell(); !iter->IsDoneWithTraversal(); iter->GoToNextCell(), ++cellId)
      {
        vtkIdType n;
        const vtkIdType* ids;
        iter->GetCurrentCell(n, ids);
        if (n < 3)
          continue;
        std::vector<Vec3> p(n);
        for (vtkIdType k = 0; k < n; ++k)
        {
          pd->GetPoint(ids[k], p[k].data());
          if (!identity)
          {
            double h[4] = { p[k][0], p[k][1], p[k][2], 1.0 };
            m->MultiplyPoint(h, h);
            p[k] = { h[0] / h[3], h[1] / h[3], h[2] / h[3] };
          }
        }
        Vec3 nrm = { 0, 0, 0 };
        if (normals && identity)
        {
          normals->GetTuple(cellId - offset, nrm.data());
        }
        else
        {
          const Vec3 a = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
          const Vec3 b = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
          nrm = Cross(a, b);
          const double l = std::sqrt(Dot(nrm, nrm));
          if (l > 0)
            nrm = { nrm[0] / l, nrm[1] / l, nrm[2] / l };
        }
        Triangle t;
        t.Polygon = polygonBase +
          (polygonIndex ? static_cast<long long>(polygonIndex->GetTuple1(cellId - offset)) : cellId - offset);
        if (materials && materials->GetValue(4 * (cellId - offset) + 3) > 0)
          for (int k = 0; k < 4; ++k)
            t.C[k] = materials->GetValue(4 * (cellId - offset) + k);
        else if (types)
          SurfaceColor(types->GetValue(cellId - offset), t.C);
        else
          std::copy(actorColor, actorColor + 4, t.C);
        for (int k = 0; k < 3; ++k)
          t.N[k] = static_cast<float>(nrm[k]);
        t.Layer = -1;
        const int tex = textureIndex ? textureIndex->GetValue(cellId - offset) : -1;
        if (tex >= 0 && tex < static_cast<int>(layerOf.size()) && layerOf[tex] >= 0)
          t.Layer = static_cast<float>(layerOf[tex]);
        // Fan: the reader's polygons come triangulated (vtkCityGMLTriangulator);
        // other convex polygons are fine too.
        for (vtkIdType k = 1; k + 1 < n; ++k)
        {
          for (int c = 0; c < 3; ++c)
          {
            t.P[0][c] = static_cast<float>(p[0][c]);
            t.P[1][c] = static_cast<float>(p[k][c]);
            t.P[2][c] = static_cast<float>(p[k + 1][c]);
          }
          {
            const vtkIdType corner[3] = { ids[0], ids[k], ids[k + 1] };
            for (int c = 0; c < 3; ++c)
              t.Value[c] = pointValues ? static_cast<float>(pointValues->GetComponent(corner[c], 0))
                : cellValues             ? static_cast<float>(cellValues->GetComponent(cellId - offset, 0))
                                         : std::numeric_limits<float>::quiet_NaN();
          }
          if (t.Layer >= 0)
          {
            const vtkIdType corner[3] = { ids[0], ids[k], ids[k + 1] };
            for (int c = 0; c < 3; ++c)
            {
              t.UV[c][0] = static_cast<float>(tcoords->GetComponent(corner[c], 0));
              t.UV[c][1] = static_cast<float>(tcoords->GetComponent(corner[c], 1));
            }
          }
          else
          {
            std::fill(&t.UV[0][0], &t.UV[0][0] + 6, 0.0f);
          }
          tris.push_back(t);
        }
      }
    }

    // Each camera gets the pieces of the triangles it can see.
    const std::vector<Vertex> vertices = urbanlens::AssignToCameras(tris, in.Cameras, H, culling);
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
    if (!in.PhotoTexture)
      glGenTextures(1, &in.PhotoTexture);
    glBindTexture(GL_TEXTURE_2D_ARRAY, in.PhotoTexture);
    if (photoLayers == 0)
      photoTexels.assign(4, 255);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_RGBA8, photoLayers ? PhotoSize : 1, photoLayers ? PhotoSize : 1,
      std::max(1, photoLayers), 0, GL_RGBA, GL_UNSIGNED_BYTE, photoTexels.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    in.PhotoLayers = photoLayers;
    in.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    in.BuiltTime = mtime;
    in.BuiltCulling = culling;
    in.BuiltTextures = this->UseTextures;
    in.BuiltArray = in.ThematicArray;
  }
  this->LastTriangleCount = static_cast<long long>(in.VertexCount / 3);

  // ---- Render targets.
  bool redraw = rebuild || !in.Rendered || in.DrawnBackground[0] != this->Background[0] ||
    in.DrawnBackground[1] != this->Background[1] || in.DrawnBackground[2] != this->Background[2];
  if (!in.FBO || in.Width != W || in.Height != H)
  {
    redraw = true;
    for (int i = 0; i < 3; ++i)
    {
      auto& t = in.Targets[i];
      if (t)
        t->ReleaseGraphicsResources(win);
      t = vtkSmartPointer<vtkTextureObject>::New();
      t->SetContext(win);
      t->SetMinificationFilter(vtkTextureObject::Nearest);
      t->SetMagnificationFilter(vtkTextureObject::Nearest);
      t->SetWrapS(vtkTextureObject::ClampToEdge);
      t->SetWrapT(vtkTextureObject::ClampToEdge);
      // Colour in 8 bits (all PNG needs); the G-buffers in 32-bit float.
      // Every byte per pixel counts on a software rasterizer.
      t->Create2D(W, H, 4, i == 0 ? VTK_UNSIGNED_CHAR : VTK_FLOAT, false);
    }
    if (in.FBO)
      in.FBO->ReleaseGraphicsResources(win);
    in.FBO = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    in.FBO->SetContext(win);
    ostate->PushFramebufferBindings();
    in.FBO->Bind();
    for (unsigned int i = 0; i < 3; ++i)
      in.FBO->AddColorAttachment(i, in.Targets[i]);
    in.FBO->AddDepthAttachment();
    ostate->PopFramebufferBindings();
    in.Width = W;
    in.Height = H;
  }
  const int thematicMode = in.ThematicOn ? in.ThematicMode : 0;
  const std::string fragment = Variant(FragmentShader,
    "#define PHOTOS " + std::to_string(in.PhotoLayers > 0 ? 1 : 0) + "\n#define THEMATIC " + std::to_string(thematicMode));
  const std::string vertex = Variant(VertexShader, std::string("#define GPU_CLIP ") + (in.BuiltCulling == urbanlens::Culling::None ? "1" : "0"));
  vtkShaderProgram* program = win->GetShaderCache()->ReadyShaderProgram(vertex.c_str(), fragment.c_str(), "");
  if (!program)
  {
    vtkErrorMacro(<< "the panorama shaders did not compile");
    in.Rendered = false;
    return;
  }
  if (program != in.VAOProgram)
  {
    // Another variant: its attribute locations may differ.
    in.VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    in.VAOProgram = program;
  }
  const bool attributes = in.VAOAttributes != in.VAO.GetPointer() || rebuild;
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
    const Attribute attributes[] = { { "vertexMC", offsetof(Vertex, Position), VTK_FLOAT, 3, false },
      { "normalMC", offsetof(Vertex, Normal), VTK_FLOAT, 3, false },
      { "colorMC", offsetof(Vertex, Color), VTK_UNSIGNED_CHAR, 4, true },
      { "cameraMC", offsetof(Vertex, Camera), VTK_FLOAT, 1, false },
      { "uvMC", offsetof(Vertex, UV), VTK_FLOAT, 2, false },
      { "layerMC", offsetof(Vertex, Layer), VTK_FLOAT, 1, false },
      { "valueMC", offsetof(Vertex, Value), VTK_FLOAT, 1, false } };
    for (const Attribute& a : attributes)
      if (program->IsAttributeUsed(a.Name))
        in.VAO->AddAttributeArray(
          program, in.VBO, a.Name, static_cast<int>(a.Offset), stride, a.Type, a.Components, a.Normalize);
    in.VAOAttributes = in.VAO.GetPointer();
  }
  auto t1 = std::chrono::steady_clock::now();
  this->LastSetupTime = std::chrono::duration<double, std::milli>(t1 - t0).count();

  // Only the display changes (zoom, pan, frustum overlay): no new synthesis.
  this->LastRenderSynthesized = redraw;
  if (redraw)
  {
    ostate->PushFramebufferBindings();
    in.FBO->Bind();
    in.FBO->ActivateDrawBuffers(3);
    ostate->vtkglViewport(0, 0, W, H);
    ostate->vtkglDisable(GL_SCISSOR_TEST);
    ostate->vtkglDepthMask(GL_TRUE);
    glFinish(); // the synthesis time starts here: clears and the draw
    auto t2 = std::chrono::steady_clock::now();
    // Only colour and depth are cleared: background pixels are those of
    // alpha 0, and whatever their float targets hold is never read (the
    // read-back and the display mask it). llvmpipe clears 16-byte texels one
    // memcpy at a time: clearing both float targets took longer than the
    // whole draw of a 1 MP panorama.
    const float background[4] = { static_cast<float>(this->Background[0]),
      static_cast<float>(this->Background[1]), static_cast<float>(this->Background[2]), 0.0f };
    glClearBufferfv(GL_COLOR, 0, background);
    const float one = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &one);
    ostate->vtkglEnable(GL_DEPTH_TEST);
    ostate->vtkglDepthFunc(GL_LEQUAL);
    ostate->vtkglDisable(GL_BLEND);
    ostate->vtkglDisable(GL_CULL_FACE);

    in.CameraTexture->Activate();
    program->SetUniformi("cameras", in.CameraTexture->GetTextureUnit());
    // The photo array texture is raw GL: borrow a unit from VTK's manager.
    vtkTextureUnitManager* units = win->GetTextureUnitManager();
    const int photoUnit = units->Allocate();
    ostate->vtkglActiveTexture(GL_TEXTURE0 + photoUnit); // VTK caches the active unit
    glBindTexture(GL_TEXTURE_2D_ARRAY, in.PhotoTexture);
    program->SetUniformi("photos", photoUnit);
  int valueUnit = -1;
  if (in.ThematicOn)
  {
    if (in.ThematicDirty || !in.ThematicValueTexture)
    {
      if (!in.ThematicValueTexture)
        glGenTextures(1, &in.ThematicValueTexture);
      glBindTexture(GL_TEXTURE_2D_ARRAY, in.ThematicValueTexture);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, in.ThematicSize[0], in.ThematicSize[1], in.ThematicSize[2], 0,
        GL_RED, GL_FLOAT, in.ThematicValues.data());
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      for (auto* t : { &in.ThematicFrameTexture, &in.ColorTableTexture })
      {
        if (!*t)
        {
          *t = vtkSmartPointer<vtkTextureObject>::New();
          (*t)->SetContext(win);
        }
        (*t)->SetMinificationFilter(vtkTextureObject::Nearest);
        (*t)->SetMagnificationFilter(vtkTextureObject::Nearest);
      }
      const unsigned int cameras = static_cast<unsigned int>(std::max<std::size_t>(1, in.ThematicFrames.size() / 16));
      in.ThematicFrames.resize(cameras * 16, -1.0f);
      in.ThematicFrameTexture->Create2DFromRaw(4, cameras, 4, VTK_FLOAT, in.ThematicFrames.data());
      in.ColorTableTexture->Create2DFromRaw(256, 1, 4, VTK_UNSIGNED_CHAR, in.ColorTable);
      in.ThematicDirty = false;
    }
    valueUnit = units->Allocate();
    ostate->vtkglActiveTexture(GL_TEXTURE0 + valueUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, in.ThematicValueTexture);
    program->SetUniformi("thematicValues", valueUnit);
    in.ThematicFrameTexture->Activate();
    in.ColorTableTexture->Activate();
    program->SetUniformi("thematicFrames", in.ThematicFrameTexture->GetTextureUnit());
    program->SetUniformi("colorTable", in.ColorTableTexture->GetTextureUnit());
    const float range[2] = { static_cast<float>(in.ThematicRange[0]), static_cast<float>(in.ThematicRange[1]) };
    program->SetUniform2f("thematicRange", range);
    if (in.ThematicMode == 3)
    {
      if (!in.PanoramaRasterTexture)
      {
        in.PanoramaRasterTexture = vtkSmartPointer<vtkTextureObject>::New();
        in.PanoramaRasterTexture->SetContext(win);
        in.PanoramaRasterTexture->SetMinificationFilter(vtkTextureObject::Nearest);
        in.PanoramaRasterTexture->SetMagnificationFilter(vtkTextureObject::Nearest);
        in.PanoramaRasterTexture->Create2DFromRaw(in.PanoramaRasterSize[0], in.PanoramaRasterSize[1], 1, VTK_FLOAT,
          in.PanoramaRaster.data());
      }
      in.PanoramaRasterTexture->Activate();
      program->SetUniformi("panoramaRaster", in.PanoramaRasterTexture->GetTextureUnit());
    }
    else
    {
      program->SetUniformi("panoramaRaster", in.CameraTexture->GetTextureUnit());
    }
  }
  else
  {
    // Unused samplers still need units of their own type (GL refuses a draw
    // with a sampler2D and a sampler2DArray on one unit).
    program->SetUniformi("thematicValues", photoUnit);
    program->SetUniformi("thematicFrames", in.CameraTexture->GetTextureUnit());
    program->SetUniformi("colorTable", in.CameraTexture->GetTextureUnit());
    program->SetUniformi("panoramaRaster", in.CameraTexture->GetTextureUnit());
  }

    // Culled geometry arrives clipped to each camera's box: no clipping is
    // left for the GPU (depth clamping keeps rounding at near/far from
    // sending a triangle down llvmpipe's clipping pipeline).
    const bool gpuClip = in.BuiltCulling == urbanlens::Culling::None;
    if (gpuClip)
    {
      glEnable(GL_CLIP_DISTANCE0);
      glEnable(GL_CLIP_DISTANCE1);
    }
    else
    {
      glEnable(GL_DEPTH_CLAMP);
    }
    if (in.VertexCount)
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(in.VertexCount));
    glFinish();
    auto t3 = std::chrono::steady_clock::now();
    this->LastSynthesisTime = std::chrono::duration<double, std::milli>(t3 - t2).count();
    glDisable(GL_CLIP_DISTANCE0);
    glDisable(GL_CLIP_DISTANCE1);
    glDisable(GL_DEPTH_CLAMP);
    ostate->vtkglActiveTexture(GL_TEXTURE0 + photoUnit); // VTK caches the active unit
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    units->Free(photoUnit);
  if (valueUnit >= 0)
  {
    ostate->vtkglActiveTexture(GL_TEXTURE0 + valueUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    units->Free(valueUnit);
    in.ThematicFrameTexture->Deactivate();
    in.ColorTableTexture->Deactivate();
    if (in.ThematicMode == 3 && in.PanoramaRasterTexture)
      in.PanoramaRasterTexture->Deactivate();
  }
    in.CameraTexture->Deactivate();
    in.VAO->Release();
    ostate->PopFramebufferBindings();
    in.Rendered = true;
    std::copy(this->Background, this->Background + 3, in.DrawnBackground);
  }
  else
  {
    in.VAO->Release();
  }

  // ---- Show the colour target in the renderer's viewport, aspect kept.
  if (this->DisplayColor)
  {
    int vw, vh, vx, vy;
    ren->GetTiledSizeAndOrigin(&vw, &vh, &vx, &vy);
    in.ViewportSize[0] = vw;
    in.ViewportSize[1] = vh;
    const std::string defines = std::string("#define FRUSTUM ") + (this->ShowFrustum ? "1" : "0") +
      "\n#define MARKERS " + (this->Markers.empty() ? "0" : "1");
    if (!in.Display || in.DisplayDefines != defines)
    {
      if (in.Display)
        in.Display->ReleaseGraphicsResources(win);
      in.Display.reset(new vtkOpenGLQuadHelper(win, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(),
        Variant(DisplayShader, defines).c_str(), ""));
      in.DisplayDefines = defines;
    }
    else
    {
      win->GetShaderCache()->ReadyShaderProgram(in.Display->Program);
    }
    if (in.Display->Program)
    {
      const double scale = this->GetDisplayScale();
      const double cx = this->DisplayCenterValid ? this->DisplayCenter[0] : 0.5 * W;
      const double cy = this->DisplayCenterValid ? this->DisplayCenter[1] : 0.5 * H;
      const float window[4] = { static_cast<float>((cx - 0.5 * vw / scale) / W),
        static_cast<float>((cy - 0.5 * vh / scale) / H), static_cast<float>(vw / scale / W),
        static_cast<float>(vh / scale / H) };
      vtkShaderProgram* prog = in.Display->Program;
      ostate->vtkglViewport(vx, vy, vw, vh);
      ostate->vtkglDisable(GL_DEPTH_TEST);
      in.Targets[0]->Activate();
      in.Targets[1]->Activate();
      prog->SetUniformi("colorTexture", in.Targets[0]->GetTextureUnit());
      prog->SetUniformi("positionTexture", in.Targets[1]->GetTextureUnit());
      prog->SetUniform4f("window", window);
      const float bg[3] = { static_cast<float>(this->Background[0]), static_cast<float>(this->Background[1]),
        static_cast<float>(this->Background[2]) };
      prog->SetUniform3f("background", bg);
      prog->SetUniformMatrix("frustum", this->FrustumMatrix);
      const float fc[3] = { 0.93f, 0.93f, 0.93f };
      prog->SetUniform3f("frustumColor", fc);
      const int count = static_cast<int>(std::min<std::size_t>(this->Markers.size(), 16));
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
          in.Display->Render();
        }
      }
      in.Targets[1]->Deactivate();
      in.Targets[0]->Deactivate();
      ostate->vtkglEnable(GL_DEPTH_TEST);
    }
  }
}

double vtkPanoramaPass::GetDisplayScale() const
{
  const int W = this->GetWidth(), H = this->GetHeight();
  const int* v = this->Internal->ViewportSize;
  if (W <= 0 || H <= 0 || v[0] <= 0 || v[1] <= 0)
    return 1.0;
  return std::min(static_cast<double>(v[0]) / W, static_cast<double>(v[1]) / H) * this->DisplayZoom;
}

bool vtkPanoramaPass::DisplayToPanorama(double x, double y, double& px, double& py) const
{
  const int W = this->GetWidth(), H = this->GetHeight();
  const int* v = this->Internal->ViewportSize;
  if (W <= 0 || v[0] <= 0)
    return false;
  const double scale = this->GetDisplayScale();
  const double cx = this->DisplayCenterValid ? this->DisplayCenter[0] : 0.5 * W;
  const double cy = this->DisplayCenterValid ? this->DisplayCenter[1] : 0.5 * H;
  px = cx + (x - 0.5 * v[0]) / scale;
  py = cy + (y - 0.5 * v[1]) / scale;
  return px >= 0 && py >= 0 && px < W && py < H;
}

void vtkPanoramaPass::SetDisplayCenter(double x, double y)
{
  this->DisplayCenter[0] = x;
  this->DisplayCenter[1] = y;
  this->DisplayCenterValid = true;
}

void vtkPanoramaPass::ResetDisplay()
{
  this->DisplayZoom = 1.0;
  this->DisplayCenterValid = false;
}

void vtkPanoramaPass::GetDisplayCenter(double c[2]) const
{
  c[0] = this->DisplayCenterValid ? this->DisplayCenter[0] : 0.5 * this->GetWidth();
  c[1] = this->DisplayCenterValid ? this->DisplayCenter[1] : 0.5 * this->GetHeight();
}

void vtkPanoramaPass::SetFrustum(vtkMatrix4x4* worldToClip)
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

void vtkPanoramaPass::SetThematic(int width, int height, int layers, const std::vector<float>& values,
  const std::vector<float>& frames)
{
  Internals& in = *this->Internal;
  in.ThematicOn = true;
  in.ThematicMode = 1;
  in.ThematicDirty = true;
  in.ThematicSize[0] = std::max(1, width);
  in.ThematicSize[1] = std::max(1, height);
  in.ThematicSize[2] = std::max(1, layers);
  in.ThematicValues = values;
  in.ThematicValues.resize(static_cast<std::size_t>(in.ThematicSize[0]) * in.ThematicSize[1] * in.ThematicSize[2],
    std::numeric_limits<float>::quiet_NaN());
  in.ThematicFrames = frames;
  in.Rendered = false;
}

void vtkPanoramaPass::SetThematicArray(const std::string& name)
{
  Internals& in = *this->Internal;
  in.ThematicOn = true;
  in.ThematicMode = 2;
  in.ThematicArray = name;
  in.ThematicDirty = true;
  in.Rendered = false;
}

bool vtkPanoramaPass::SetPanoramaRaster(int width, int height, const std::vector<float>& values)
{
  Internals& in = *this->Internal;
  if (width != this->GetWidth() || height != this->GetHeight() ||
    values.size() != static_cast<std::size_t>(width) * height)
  {
    vtkErrorMacro(<< "panorama raster of " << width << " x " << height << " pixels: the panorama is "
                  << this->GetWidth() << " x " << this->GetHeight());
    return false;
  }
  in.ThematicOn = true;
  in.ThematicMode = 3;
  in.PanoramaRaster = values;
  in.PanoramaRasterSize[0] = width;
  in.PanoramaRasterSize[1] = height;
  in.PanoramaRasterTexture = nullptr; // re-uploaded at the next Render
  in.ThematicDirty = true;
  in.Rendered = false;
  return true;
}

void vtkPanoramaPass::ClearThematic()
{
  this->Internal->ThematicOn = false;
  this->Internal->Rendered = false;
}

bool vtkPanoramaPass::GetThematic() const
{
  return this->Internal->ThematicOn;
}

void vtkPanoramaPass::SetColorTable(const unsigned char rgba[256 * 4])
{
  std::copy(rgba, rgba + 256 * 4, this->Internal->ColorTable);
  this->Internal->ThematicDirty = true;
  this->Internal->Rendered = false;
}

void vtkPanoramaPass::SetThematicRange(double minimum, double maximum)
{
  this->Internal->ThematicRange[0] = minimum;
  this->Internal->ThematicRange[1] = maximum > minimum ? maximum : minimum + 1e-12;
  this->Internal->Rendered = false;
}

void vtkPanoramaPass::Invalidate()
{
  this->Internal->Rendered = false;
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
    if (!a || a->GetNumberOfComponents() != comps || a->GetNumberOfTuples() != static_cast<vtkIdType>(n))
    {
      vtkNew<T> fresh;
      fresh->SetName(name);
      fresh->SetNumberOfComponents(comps);
      fresh->SetNumberOfTuples(static_cast<vtkIdType>(n));
      pd->AddArray(fresh);
      a = fresh;
    }
    a->Modified();
    return a;
  };
  vtkUnsignedCharArray* color = array(static_cast<vtkUnsignedCharArray*>(nullptr), "Color", 4);
  vtkFloatArray* position = array(static_cast<vtkFloatArray*>(nullptr), "WorldPosition", 3);
  vtkIntArray* camera = array(static_cast<vtkIntArray*>(nullptr), "CameraId", 1);
  vtkFloatArray* normal = array(static_cast<vtkFloatArray*>(nullptr), "Normal", 3);
  vtkFloatArray* depth = array(static_cast<vtkFloatArray*>(nullptr), "Depth", 1);
  pd->SetActiveScalars("Color");
  image->Modified();

  // The float targets come back as they are and are split into their arrays.
  std::vector<float>& rgba = in.Staging;
  rgba.resize(n * 4);
  vtkOpenGLState* ostate = win->GetState();
  ostate->PushReadFramebufferBinding();
  in.FBO->Bind(GL_READ_FRAMEBUFFER);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  in.FBO->ActivateReadBuffer(0);
  glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, color->GetPointer(0));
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
  read(1);
  {
    float* __restrict xyz = position->GetPointer(0);
    int* __restrict cam = camera->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool covered = rgba8[4 * i + 3] != 0;
      xyz[3 * i] = covered ? src[4 * i] : nan;
      xyz[3 * i + 1] = covered ? src[4 * i + 1] : nan;
      xyz[3 * i + 2] = covered ? src[4 * i + 2] : nan;
      // Camera ids are exact small integers (converted only where defined).
      cam[i] = covered ? static_cast<int>(src[4 * i + 3]) : -1;
    }
  }
  read(2);
  {
    float* __restrict nrm = normal->GetPointer(0);
    float* __restrict d = depth->GetPointer(0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool covered = rgba8[4 * i + 3] != 0;
      nrm[3 * i] = covered ? src[4 * i] : 0.0f;
      nrm[3 * i + 1] = covered ? src[4 * i + 1] : 0.0f;
      nrm[3 * i + 2] = covered ? src[4 * i + 2] : 0.0f;
      d[i] = covered ? src[4 * i + 3] : nan;
    }
  }
  ostate->PopReadFramebufferBinding();
  auto t1 = std::chrono::steady_clock::now();
  this->LastReadBackTime = std::chrono::duration<double, std::milli>(t1 - t0).count();
  return true;
}

void vtkPanoramaPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CameraRig: " << this->CameraRig << "\n";
  os << indent << "SlabCulling: " << (this->SlabCulling ? "On" : "Off") << "\n";
  os << indent << "HiddenCulling: " << (this->HiddenCulling ? "On" : "Off") << "\n";
  os << indent << "UseTextures: " << (this->UseTextures ? "On" : "Off") << "\n";
  os << indent << "DisplayColor: " << (this->DisplayColor ? "On" : "Off") << "\n";
  os << indent << "Background: " << this->Background[0] << " " << this->Background[1] << " "
     << this->Background[2] << "\n";
  os << indent << "Size: " << this->GetWidth() << " x " << this->GetHeight() << "\n";
  os << indent << "LastSetupTime: " << this->LastSetupTime << " ms\n";
  os << indent << "LastSynthesisTime: " << this->LastSynthesisTime << " ms\n";
  os << indent << "LastReadBackTime: " << this->LastReadBackTime << " ms\n";
  os << indent << "LastTriangleCount: " << this->LastTriangleCount << "\n";
}
