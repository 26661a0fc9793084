// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMultiStylePass
 * @brief   Render pass of the perception-motivated city view: Phong, Gooch and crease lines blended
 * by focus distance.
 *
 * Pan et al. 2013 (§4–§5): every vertex gets the proportions (f_p, f_n, f_l)
 * of the three styles from its distance to the focus points (Eq. 2, 3); the
 * surfaces are shaded I = f_p·Phong + f_n·Gooch + f_l·paper, and the crease
 * lines are drawn on top, each fragment weighted by f_l and by its partial
 * visibility: a Gaussian-weighted share of the scene depth samples in a
 * (2·VisibilityRadius+1)² neighbourhood that do not hide it.
 *
 * Use it as a renderer's pass (it renders the scene through its delegate,
 * by default a vtkRenderStepsPass). Two stages into an own framebuffer
 * (colour + 32-bit float depth texture): the geometry stage draws every
 * visible prop except the line prop, and into the mappers whose input has
 * the point array `StyleBuildingIndex` (vtkBuildingStyleGeometry) it
 * injects the style blend through vtkOpenGLRenderPass's shader hooks, so
 * VTK's own lighting, colouring and textures stay what they are and other
 * props are drawn as usual; then the line prop (vtkCreaseLines) is drawn
 * with blending, reading the depth texture. A full-screen quad
 * (vtkOpenGLQuadHelper) copies colour and depth into the target, so the
 * pass works with multisampled windows and further passes.
 *
 * By default (CreaseLineMode LinesInSurfaces) the crease lines are not
 * line primitives: mappers whose input has the point array
 * `StyleCreaseEdge` (vtkCreaseLines' port 1) draw them inside their own
 * triangles from barycentric edge distances, visible where the surface is,
 * and the pass draws the scene straight into the target: one stage, no own
 * framebuffer, no copy. The line prop then only says whether lines are
 * shown (its visibility); LinePrimitives draws it as described above.
 *
 * The weights are computed on the GPU from uniforms (focus points, metric,
 * zones, composition) and a small per-building table (f_p, f_n, f_l,
 * landmark per building, from vtkFocusStyleWeights' BuildingStyleWeights),
 * so a new focus or new zones upload a few uniforms and that table, never
 * the geometry. Mappers of styled geometry must not shift and scale their
 * vertex buffer (PrepareMapper does what is needed), because the distances
 * are computed from the model coordinates.
 */
#ifndef vtkMultiStylePass_h
#define vtkMultiStylePass_h

#include "UrbanLensCityViewModule.h"
#include "vtkOpenGLRenderPass.h"

#include <memory>

class vtkFocusStyleWeights;
class vtkOpenGLFramebufferObject;
class vtkPolyDataMapper;
class vtkProp;
class vtkLight;
class vtkRenderer;
class vtkRenderPass;
class vtkTextureObject;
class vtkWindow;

class URBANLENSCITYVIEW_EXPORT vtkMultiStylePass : public vtkOpenGLRenderPass
{
public:
  static vtkMultiStylePass* New();
  vtkTypeMacro(vtkMultiStylePass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* VAO = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;

  /** Maps the StyleBuildingIndex attribute and turns off the vertex shift/scale. */
  static void PrepareMapper(vtkPolyDataMapper* mapper);

  ///@{
  /** The pass that renders the scene (default: an internal vtkRenderStepsPass). */
  void SetDelegatePass(vtkRenderPass* pass);
  vtkGetObjectMacro(DelegatePass, vtkRenderPass);
  ///@}

  ///@{
  /**
   * The source of the focus: its settings (metric, zones, composition,
   * multi-focus mode) and its output's per-building table. The pass updates
   * it before each frame; turn its ComputePointWeights off for speed.
   */
  void SetFocusWeights(vtkFocusStyleWeights* weights);
  vtkGetObjectMacro(FocusWeights, vtkFocusStyleWeights);
  ///@}

  ///@{
  /** The prop of the crease lines, drawn after the surfaces (none: no lines). */
  void SetLineProp(vtkProp* prop);
  vtkGetObjectMacro(LineProp, vtkProp);
  ///@}

  enum CreaseLineModes
  {
    LinesInSurfaces = 0, ///< inside the surfaces' triangles, from StyleCreaseEdge (default)
    LinePrimitives = 1   ///< the line prop drawn on top with partial visibility
  };

  ///@{
  /**
   * How the crease lines are drawn (default LinesInSurfaces; see the class
   * description). LinePrimitives keeps the paper's Gaussian partial
   * visibility (VisibilityRadius, VisibilitySigma, DepthTolerance,
   * DepthOffset), at the cost of a line primitive each and a copy.
   */
  void SetCreaseLineMode(int mode);
  vtkGetMacro(CreaseLineMode, int);
  void SetCreaseLineModeToLinesInSurfaces() { this->SetCreaseLineMode(LinesInSurfaces); }
  void SetCreaseLineModeToLinePrimitives() { this->SetCreaseLineMode(LinePrimitives); }
  ///@}

  ///@{
  /**
   * Width (pixels) of a line drawn inside the surfaces on each face of its
   * edge (default 0.75: 1.5 pixels across a crease between two visible
   * faces, 0.75 along a silhouette, where the far face is hidden).
   */
  vtkSetClampMacro(CreaseLineWidth, double, 0.25, 8.0);
  vtkGetMacro(CreaseLineWidth, double);
  ///@}

  ///@{
  /** Gooch's cool and warm colours (default blue (0, 0, 0.55), yellow (0.45, 0.45, 0)). */
  vtkSetVector3Macro(CoolColor, double);
  vtkGetVector3Macro(CoolColor, double);
  vtkSetVector3Macro(WarmColor, double);
  vtkGetVector3Macro(WarmColor, double);
  ///@}

  ///@{
  /** Shares of the object colour in the cool and warm tones (Gooch's alpha and beta; default 0.25,
   * 0.5). */
  vtkSetClampMacro(GoochAlpha, double, 0.0, 1.0);
  vtkGetMacro(GoochAlpha, double);
  vtkSetClampMacro(GoochBeta, double, 0.0, 1.0);
  vtkGetMacro(GoochBeta, double);
  ///@}

  /**
   * Direction towards the light of Gooch's shading in view coordinates, as
   * of the last frame: the key light of Phong's lights (the renderer's
   * brightest switched-on light, e.g. vtkLightKit's key light), so that the
   * transition zone does not mix two light directions; a headlight (0, 0, 1)
   * when no light is on.
   */
  const double* GetGoochLightDirection() const VTK_SIZEHINT(3) { return this->GoochLightDirection; }

  ///@{
  /** Colour of surfaces in the line style (default near white) and of the lines (default dark
   * grey). */
  vtkSetVector3Macro(PaperColor, double);
  vtkGetVector3Macro(PaperColor, double);
  vtkSetVector3Macro(LineColor, double);
  vtkGetVector3Macro(LineColor, double);
  ///@}

  ///@{
  /** Radius (pixels) of the line-visibility neighbourhood and its Gaussian's sigma (default
   * 2, 1.2). */
  vtkSetClampMacro(VisibilityRadius, int, 0, 8);
  vtkGetMacro(VisibilityRadius, int);
  vtkSetClampMacro(VisibilitySigma, double, 0.1, 16.0);
  vtkGetMacro(VisibilitySigma, double);
  ///@}

  ///@{
  /**
   * A line counts as in front of a depth sample when it is at most
   * DepthTolerance × its eye distance + DepthOffset (m) behind it
   * (defaults 0.004 and 0.1 m): the lines lie on the surfaces' edges.
   */
  vtkSetClampMacro(DepthTolerance, double, 0.0, 0.1);
  vtkGetMacro(DepthTolerance, double);
  vtkSetClampMacro(DepthOffset, double, 0.0, 10.0);
  vtkGetMacro(DepthOffset, double);
  ///@}

  ///@{
  /**
   * A smooth focus change (the camera flight's 0.7 s): BeginFocusTransition
   * keeps the focus settings of the last frame drawn (points, metric, zones,
   * multi-focus rule and the per-building table) and sets the fraction to 0;
   * then change the weights' focus, and raise TransitionFraction towards 1
   * frame by frame: each fragment's weights are (1 - t) times those of the
   * old settings plus t times the new ones. No geometry is uploaded; the new
   * table goes into a texture of its own. EndFocusTransition (or a fraction
   * of 1) drops the old settings. Without a frame drawn before,
   * BeginFocusTransition does nothing.
   */
  void BeginFocusTransition();
  void EndFocusTransition();
  bool InFocusTransition() const;
  vtkSetClampMacro(TransitionFraction, double, 0.0, 1.0);
  vtkGetMacro(TransitionFraction, double);
  ///@}

  /**
   * The colour of a style's zone under ZoneView: 0 Phong, 1 Gooch, 2 lines
   * (the legend shows the same).
   */
  static void GetZoneColor(int style, double rgb[3]);

  ///@{
  /** Show the zones (red Phong, blue Gooch, yellow lines, blended) instead of the styles: paper
   * Fig. 4's distance field. */
  vtkSetMacro(ZoneView, bool);
  vtkGetMacro(ZoneView, bool);
  vtkBooleanMacro(ZoneView, bool);
  ///@}

  ///@{
  /**
   * One style mix everywhere instead of the focus weights, e.g. (1, 0, 0)
   * for Phong only, (0, 1, 0) Gooch only, (0, 0, 1) lines only (the
   * paper's Fig. 3). The weights are normalised to sum to 1.
   */
  void SetFixedWeights(double phong, double gooch, double line);
  void ClearFixedWeights();
  bool GetUseFixedWeights() const { return this->UseFixedWeights; }
  const double* GetFixedWeights() const VTK_SIZEHINT(3) { return this->FixedWeights; }
  ///@}

  ///@{
  /**
   * Time each stage on the CPU between glFinish fences instead of with GPU
   * timer queries (default off: the fences stall the pipeline). For
   * benchmarks on drivers whose timer queries say little, as llvmpipe's.
   */
  vtkSetMacro(FenceStages, bool);
  vtkGetMacro(FenceStages, bool);
  vtkBooleanMacro(FenceStages, bool);
  ///@}

  ///@{
  /**
   * Time (ms) of the last measured frame's geometry, lines and copy stages
   * (-1 until known; lines and copy 0 with LinesInSurfaces, which has one
   * stage).
   */
  double GetGeometryTime() const { return this->StageTimes[0]; }
  double GetLinesTime() const { return this->StageTimes[1]; }
  double GetCopyTime() const { return this->StageTimes[2]; }
  ///@}

  /** How often the per-building table was uploaded (a new focus uploads it, never the geometry). */
  vtkGetMacro(TableUploads, int);

  /**
   * The light Phong and Gooch share: the renderer's brightest switched-on
   * light, or null. GetTowardsKeyLight gives the world vector (not
   * normalised) from the focal point towards it, camera lights placed as
   * VTK places them, towards the camera for a headlight or none.
   */
  static vtkLight* FindKeyLight(vtkRenderer* renderer);
  static void GetTowardsKeyLight(vtkRenderer* renderer, double towards[3]);

protected:
  vtkMultiStylePass();
  ~vtkMultiStylePass() override;

private:
  vtkMultiStylePass(const vtkMultiStylePass&) = delete;
  void operator=(const vtkMultiStylePass&) = delete;

  void BeginStage(int stage);
  void UpdateGoochLight(vtkRenderer* renderer);
  void EndStage(int stage);

  struct Internals;
  std::unique_ptr<Internals> Internal;

  vtkRenderPass* DelegatePass = nullptr;
  vtkFocusStyleWeights* FocusWeights = nullptr;
  vtkProp* LineProp = nullptr;
  double CoolColor[3] = { 0.0, 0.0, 0.55 };
  double WarmColor[3] = { 0.45, 0.45, 0.0 };
  double GoochAlpha = 0.25;
  double GoochBeta = 0.5;
  double GoochLightDirection[3] = { 0.0, 0.0, 1.0 };
  double PaperColor[3] = { 0.97, 0.97, 0.95 };
  double LineColor[3] = { 0.12, 0.12, 0.14 };
  int CreaseLineMode = LinesInSurfaces;
  double CreaseLineWidth = 0.75;
  int VisibilityRadius = 2;
  double VisibilitySigma = 1.2;
  double DepthTolerance = 0.004;
  double DepthOffset = 0.1;
  bool ZoneView = false;
  double TransitionFraction = 1.0;
  bool UseFixedWeights = false;
  bool FenceStages = false;
  double FixedWeights[3] = { 1.0, 0.0, 0.0 };
  double StageTimes[3] = { -1.0, -1.0, -1.0 };
  int TableUploads = 0;
};

#endif
