// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaPass
 * @brief   Synthesises every camera of an MCOP rig into one set of render targets, in one draw
 * call.
 *
 * The render pass behind the multi-perspective panorama (Pasewaldt et al.
 * 2013, sec. 5): given the camera table of vtkMCOPCameraRig, it renders the
 * opaque vtkActors of the renderer (vtkPolyDataMapper inputs, triangles or
 * convex polygons) once per camera, each camera into its own column range
 * of one framebuffer with three colour attachments:
 *
 * - 0: colour, RGBA 8 bits per channel (all PNG needs; alpha 0 on background),
 * - 1: world position (xyz, the data's local frame) + camera id (w), 32-bit float,
 * - 2: unit normal facing the camera (xyz) + depth along the camera's view
 *   direction (w, m), 32-bit float.
 *
 * Its job is the synthesis: the targets, the one draw, the read-back and
 * the GPU timing (vtkOpenGLRenderTimer). The work around it lives in
 * classes of their own: vtkPanoramaSceneBuilder (CPU: actors to clipped,
 * culled triangles per camera), vtkPanoramaAppearance (the colour rule,
 * vtkUrbanLensPalette, and the photo layers) and vtkPanoramaDisplayPass
 * (the on-screen display, placed by a vtkPanoramaViewport). The shaders
 * are the glsl/ files of this module.
 *
 * Why one draw call: VTK's usual path costs a full pass through the
 * pipeline per renderer/viewport, so N cameras cost N renders. Here each
 * triangle is clipped once, on the CPU, to the box (window x depth range)
 * of every camera, and what is left is emitted for that camera with its
 * camera id as a vertex attribute: edge-on triangles, slivers under a
 * pixel and pieces that a conservative software depth buffer of the
 * camera's viewport finds hidden at every pixel are left out, and the rest
 * goes near first (early depth test). The vertex shader applies the camera's orthographic
 * view-projection (fetched from a float texture) and squeezes the result
 * into the camera's viewport columns. The cost is one pass over the
 * (assigned) geometry plus the pixels, whatever the number of cameras.
 * For comparison, HiddenCulling off keeps the hidden pieces (the very same
 * picture, to the bit: tested on every building of the Berlin district),
 * and SlabCulling off assigns every triangle to every camera and lets the
 * GPU clip (gl_ClipDistance): the same surfaces, though a pixel on a
 * window's edge may fall to another one, as the GPU cuts triangles
 * elsewhere.
 *
 * Only colour and depth are cleared per synthesis: a background pixel is
 * one of alpha 0, and its float targets are undefined on the GPU (ReadBack
 * and the display mask them).
 *
 * Colour (vtkPanoramaAppearance): photographs where the polydata carries
 * CityGML texture coordinates and its images can be read, and X3DMaterial
 * colours (the reader's MaterialColor) elsewhere (UseTextures); otherwise
 * an actor whose polydata has the reader's `SurfaceType` cell array gets
 * the palette's colour of each surface type; otherwise the actor's diffuse
 * colour is used. Lambert shading with a head light along each camera's
 * view direction plus a fixed sky light from the south-west, so that
 * façades of different orientation differ in shade.
 *
 * After rendering, the colour is also drawn into the renderer's viewport
 * (DisplayColor, by vtkPanoramaDisplayPass), so the pass can serve an
 * on-screen overview and vtkRegressionTestImage. ReadBack() copies the
 * three targets to the CPU exactly (no quantisation beyond the 8-bit colour).
 */
#ifndef vtkPanoramaPass_h
#define vtkPanoramaPass_h

#include "UrbanLensRenderingModule.h"
#include "vtkRenderPass.h"

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkImageData;
class vtkMatrix4x4;
class vtkOpenGLRenderWindow;
class vtkPanoramaDisplayPass;
class vtkPanoramaSceneBuilder;
class vtkPanoramaStylization;
class vtkPanoramaViewport;
class vtkShaderProgram;
class vtkTable;

class URBANLENSRENDERING_EXPORT vtkPanoramaPass : public vtkRenderPass
{
public:
  static vtkPanoramaPass* New();
  vtkTypeMacro(vtkPanoramaPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  ///@{
  /** The camera table of vtkMCOPCameraRig (with its PanoramaSize field data). */
  void SetCameraRig(vtkTable* rig);
  vtkGetObjectMacro(CameraRig, vtkTable);
  ///@}

  ///@{
  /**
   * Clip and cull on the CPU: triangles go only to the cameras whose box
   * they reach and that can see them (default on).
   */
  vtkSetMacro(SlabCulling, bool);
  vtkGetMacro(SlabCulling, bool);
  vtkBooleanMacro(SlabCulling, bool);
  ///@}

  ///@{
  /**
   * With SlabCulling: also leave out the pieces that a conservative
   * software depth buffer finds hidden at every pixel of their camera
   * (default on). Off, for comparison: the same picture, more work.
   */
  vtkSetMacro(HiddenCulling, bool);
  vtkGetMacro(HiddenCulling, bool);
  vtkBooleanMacro(HiddenCulling, bool);
  ///@}

  ///@{
  /**
   * Show photo textures where the geometry has them (the reader's
   * TextureFiles field array, TextureIndex cell array and TCoords; default
   * on). Each image is resampled to a 512 x 512 layer of one array texture.
   */
  vtkSetMacro(UseTextures, bool);
  vtkGetMacro(UseTextures, bool);
  vtkBooleanMacro(UseTextures, bool);
  ///@}

  ///@{
  /** Draw the colour target into the renderer's viewport after rendering (default on). */
  vtkSetMacro(DisplayColor, bool);
  vtkGetMacro(DisplayColor, bool);
  vtkBooleanMacro(DisplayColor, bool);
  ///@}

  ///@{
  /** Background colour of the colour target (default white). */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  ///@{
  /**
   * The on-screen display (DisplayColor): zoom (1 = the panorama fits the
   * viewport) and the panorama pixel shown at the viewport's centre.
   * Changing them needs no new synthesis: the next Render() only redraws
   * the display. These forward to GetViewport().
   */
  void SetDisplayZoom(double zoom);
  double GetDisplayZoom() const;
  void SetDisplayCenter(double x, double y);
  void GetDisplayCenter(double c[2]) const;
  void ResetDisplay();
  /** Screen pixels per panorama pixel in the last displayed viewport. */
  double GetDisplayScale() const;
  /**
   * Panorama pixel (continuous, origin bottom left) under the viewport
   * position (x, y) (pixels from the viewport's bottom-left corner) in the
   * last display. Returns false outside the panorama.
   */
  bool DisplayToPanorama(double x, double y, double& px, double& py) const;
  /** Where the panorama lies on screen (both ways), its size kept to the rig's. */
  vtkPanoramaViewport* GetViewport() const;
  ///@}

  /**
   * Frustum overlay: show, every frame and on the GPU, which panorama
   * pixels have their G-buffer position inside the frustum given by this
   * world-to-clip matrix (e.g. a detail camera's composite projection):
   * covered pixels outside it are washed out, those inside keep their true
   * colours. nullptr switches the overlay off. No new synthesis is needed
   * (unless GBuffers is off: the first frame with the overlay draws them).
   */
  void SetFrustum(vtkMatrix4x4* worldToClip);
  bool GetShowFrustum() const;

  /**
   * Overlay segments (x0, y0, x1, y1 in panorama pixels; a point is a
   * segment of length 0), drawn over the display, e.g. measurements. At
   * most vtkPanoramaDisplayPass::MaximumMarkers (256) are shown.
   */
  void SetMarkers(const std::vector<std::array<double, 4>>& segments);

  /** The display of DisplayColor (zoom, pan, frustum, markers). */
  vtkPanoramaDisplayPass* GetDisplayPass() { return this->DisplayPass; }
  /** The CPU side of the synthesis (cameras, triangles, appearance). */
  vtkPanoramaSceneBuilder* GetSceneBuilder() { return this->SceneBuilder; }
  /**
   * The post-process stage after synthesis (style None by default). When a
   * style is set, the display and ReadBack()'s Color show its output; a
   * change of its settings re-runs it at the next Render() without a new
   * synthesis.
   */
  vtkPanoramaStylization* GetStylization() { return this->Stylization; }

  ///@{
  /**
   * Thematic mapping in the colour target: per-façade rasters as layers of
   * a width x height x layers float array (rows bottom up, NaN = no data)
   * and one UrbanLensMCOPCameraTable::FacadeFrame (16 floats) per camera, as
   * vtkFacadeRasters::BuildTextures makes them: where a
   * pixel lies on its camera's façade (within the frame's tolerance, at
   * least 5 cm, of its plane), its colour
   * is the raster value at its (u, v), nearest sample, normalised by the
   * range and looked up in the 256-entry colour table; NaN shows grey
   * stripes. G-buffers are unaffected.
   */
  void SetThematic(int width, int height, int layers, const std::vector<float>& values,
    const std::vector<float>& frames);
  /**
   * Thematic values from a point or cell array of the geometry (first
   * component; point values are interpolated), e.g. a user's own analysis.
   */
  void SetThematicArray(const std::string& name);
  /**
   * One raster in panorama space (rows bottom up), pixel for pixel; its size
   * must equal the panorama's (an error otherwise).
   */
  bool SetPanoramaRaster(int width, int height, const std::vector<float>& values);
  void ClearThematic();
  bool GetThematic() const;
  void SetColorTable(const unsigned char rgba[256 * 4]);
  void SetThematicRange(double minimum, double maximum);
  ///@}

  /** Panorama size in pixels (from the rig); 0 before a rig is set. */
  int GetWidth() const;
  int GetHeight() const;

  /**
   * The render targets' size: kept from panorama to panorama while they
   * fit (the panorama is drawn into the bottom-left part), grown when one
   * does not; 0 x 0 before the first render.
   */
  void GetTargetCapacity(int capacity[2]) const;

  /** Bytes the render targets hold on the GPU (or in llvmpipe's memory), depth buffer included. */
  long long GetTargetBytes() const;

  ///@{
  /**
   * Keep the targets for panoramas that fit them (default on); off makes
   * them anew at every change of size (what a pass did before: less memory
   * held after a large panorama, the benchmark's baseline).
   */
  vtkSetMacro(KeepTargets, bool);
  vtkGetMacro(KeepTargets, bool);
  vtkBooleanMacro(KeepTargets, bool);
  ///@}

  ///@{
  /**
   * Keep the G-buffers (world position + camera id, normal + depth) beside
   * the colour (default on). Off, a synthesis writes the colour alone, into
   * a fifth of the memory (4 bytes a pixel, with the depth test's 4, instead
   * of 40): a fresh panorama wanted as a picture only does not wait for
   * 32-bit float targets it never reads. ReadBack() then gives the Color
   * array only. The stylization and the frustum overlay read the G-buffers:
   * while either is on they are drawn regardless.
   */
  vtkSetMacro(GBuffers, bool);
  vtkGetMacro(GBuffers, bool);
  vtkBooleanMacro(GBuffers, bool);
  ///@}

  /** Whether the last synthesis drew the G-buffers (GBuffers, or needed by a stage). */
  bool GetDrewGBuffers() const;

  ///@{
  /**
   * Render one tile of the panorama only: the rectangle of `width` x
   * `height` pixels whose bottom-left pixel is (x0, y0) (panorama pixels,
   * origin bottom left), so that a panorama larger than the GL target
   * limit can be made tile by tile (Pasewaldt et al. 2013, sec. 7). The
   * targets, ReadBack() and the stylization are then of the tile's size;
   * the cameras, the scene and its culling stay those of the whole
   * panorama (a new tile needs a new synthesis, no new setup). Part of a
   * tile may lie outside the panorama (an apron at its border): it shows
   * background. A size of 0 (default) renders the whole panorama.
   * A panorama-space raster (SetPanoramaRaster) needs the whole panorama.
   */
  void SetTile(int x0, int y0, int width, int height);
  void ClearTile() { this->SetTile(0, 0, 0, 0); }
  /** The tile rendered (x0, y0, width, height); the whole panorama when no tile is set. */
  void GetTile(int tile[4]) const;
  ///@}

  /**
   * Copies the targets of the last Render() into `image` (W x H x 1) as
   * point arrays Color (uchar RGBA), WorldPosition (float 3), CameraId
   * (int, -1 on background), Normal (float 3), Depth (float, NaN on
   * background). Needs the render window's context (call right after
   * rendering). Returns false if nothing was rendered.
   */
  bool ReadBack(vtkOpenGLRenderWindow* window, vtkImageData* image);

  /** Forces a new synthesis at the next Render() even if nothing changed. */
  void Invalidate();

  /** Whether the last Render() drew the panorama anew (false: display only). */
  bool GetLastRenderSynthesized() const { return this->LastRenderSynthesized; }

  ///@{
  /**
   * Statistics of the last synthesis: GPU time of its clears and draw
   * (vtkOpenGLRenderTimer; known once the GPU is done, i.e. after ReadBack()
   * or at the next Render()), GPU time of the last stylization (0 when
   * none ran), geometry setup time (CPU), read-back time (CPU, of the last
   * ReadBack()), triangles emitted.
   */
  double GetLastSynthesisTime() const { return this->LastSynthesisTime; }
  double GetLastStylizationTime() const { return this->LastStylizationTime; }
  double GetLastSetupTime() const { return this->LastSetupTime; }
  double GetLastReadBackTime() const { return this->LastReadBackTime; }
  long long GetLastTriangleCount() const { return this->LastTriangleCount; }
  ///@}

  /** Largest panorama side the current context supports (GL_MAX_TEXTURE_SIZE); 0 before rendering.
   */
  int GetMaximumSize() const { return this->MaximumSize; }

protected:
  vtkPanoramaPass();
  ~vtkPanoramaPass() override;

private:
  vtkPanoramaPass(const vtkPanoramaPass&) = delete;
  void operator=(const vtkPanoramaPass&) = delete;

  vtkTable* CameraRig = nullptr;
  bool SlabCulling = true;
  bool HiddenCulling = true;
  bool DisplayColor = true;
  bool UseTextures = true;
  double Background[3] = { 1.0, 1.0, 1.0 };
  double LastSynthesisTime = 0;
  double LastStylizationTime = 0;
  double LastSetupTime = 0;
  double LastReadBackTime = 0;
  long long LastTriangleCount = 0;
  int MaximumSize = 0;
  bool KeepTargets = true;
  bool GBuffers = true;
  int Tile[4] = { 0, 0, 0, 0 };
  bool LastRenderSynthesized = false;
  vtkPanoramaSceneBuilder* SceneBuilder;
  vtkPanoramaDisplayPass* DisplayPass;
  vtkPanoramaStylization* Stylization;

  ///@{
  /** The steps of Render(): scene upload, targets, shader variant, the one draw, its timing. */
  bool UploadScene(const vtkRenderState* s, vtkOpenGLRenderWindow* win, int culling,
    const std::vector<std::pair<const vtkObject*, vtkMTimeType>>& stamp);
  bool UpdateTargets(
    vtkOpenGLRenderWindow* win, int width, int height, bool gbuffers, bool surfaces);
  bool NeedsGBuffers()
    const; // GBuffers, or a stage that reads them (every style, surfaces included)
  bool NeedsSurfaces() const; // the edge style reads the surface target
  vtkShaderProgram* ReadyProgram(vtkOpenGLRenderWindow* win, bool rebuilt);
  void Synthesize(vtkOpenGLRenderWindow* win, vtkShaderProgram* program, const int tile[4]);
  void SynthesisTimeFromTimer(bool wait);
  bool Stylize(vtkOpenGLRenderWindow* win, bool synthesized);
  ///@}

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
