// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaStylization
 * @brief   Post-process stage of the panorama: edge enhancement from the G-buffers, or XDoG on the
 * colour.
 *
 * Orthographic cameras at one distance from every façade remove the depth
 * cues a perspective view has; the MCOP paper (Pasewaldt et al. 2013,
 * sec. 5.2) gives them back by stylizing the synthesised panorama, and
 * times that as a stage of its own (Table 1). This class is that stage: it
 * reads the three targets of vtkPanoramaPass (colour, position + camera
 * id, normal + depth) and writes a stylized RGBA8 colour texture of the
 * same size with vtkOpenGLQuadHelper. The G-buffers are left as they are.
 *
 * Styles:
 * - None: no work; the pass shows and reads back its own colour.
 * - Edges: a covered pixel becomes EdgeColor where one of its four
 *   neighbours (inside the panorama) is background, belongs to another
 *   camera, lies more than DepthThreshold metres away along the view, or
 *   has a normal more than NormalAngle degrees off. Both sides of a
 *   discontinuity are marked, so a line is two pixels wide. With
 *   SurfaceEdges (default on) a neighbour of another thematic surface is
 *   an edge too, read from the pass's surface target: coplanar surfaces
 *   that meet (a window flush with its wall, two façades of one plane),
 *   whose depth and normal agree. Where such a boundary runs through the
 *   middle of pixels, a tile of a tiled panorama (whose triangles are
 *   mapped onto the tile, not drawn where they were) may put it one pixel
 *   off the whole panorama's; the other criteria match to the bit.
 * - XDoG (Winnemöller, Kyprianidis and Olsen 2012, "XDoG: An eXtended
 *   difference-of-Gaussians compendium", eq. 5 and 7): on the luminance L
 *   of the colour, S = (1 + p) G_sigma(L) - p G_{k sigma}(L), then
 *   T = 1 where S >= epsilon, 1 + tanh(phi (S - epsilon)) elsewhere.
 *   Both Gaussians are separable (two passes, radius 3 k sigma, clamped at
 *   the panorama's border). The output is T as grey, or mixed towards the
 *   colour times T by ColorMix.
 *
 * Background pixels (alpha 0) keep their colour and alpha in every style,
 * so read-back and display still tell them apart.
 */
#ifndef vtkPanoramaStylization_h
#define vtkPanoramaStylization_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"

#include <memory>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

class URBANLENSRENDERING_EXPORT vtkPanoramaStylization : public vtkObject
{
public:
  static vtkPanoramaStylization* New();
  vtkTypeMacro(vtkPanoramaStylization, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Styles
  {
    None = 0,
    Edges = 1,
    XDoG = 2
  };

  ///@{
  /** The style (default None). */
  vtkSetClampMacro(Style, int, None, XDoG);
  vtkGetMacro(Style, int);
  void SetStyleToNone() { this->SetStyle(None); }
  void SetStyleToEdges() { this->SetStyle(Edges); }
  void SetStyleToXDoG() { this->SetStyle(XDoG); }
  static const char* GetStyleName(int style);
  /** "none", "edges" or "xdog" to a style; false (style untouched) for any other name. */
  static bool StyleFromName(const char* name, int& style);
  ///@}

  ///@{
  /** Edges: a depth step above this many metres along the view is an edge (default 0.5). */
  vtkSetClampMacro(DepthThreshold, double, 0.0, 1.0e6);
  vtkGetMacro(DepthThreshold, double);
  ///@}

  ///@{
  /** Edges: normals more than this many degrees apart make an edge (default 30). */
  vtkSetClampMacro(NormalAngle, double, 0.0, 180.0);
  vtkGetMacro(NormalAngle, double);
  ///@}

  ///@{
  /** Edges: where one thematic surface meets another, an edge too (default on). */
  vtkSetMacro(SurfaceEdges, bool);
  vtkGetMacro(SurfaceEdges, bool);
  vtkBooleanMacro(SurfaceEdges, bool);
  ///@}

  ///@{
  /** Edges: colour of edge pixels (default black). */
  vtkSetVector3Macro(EdgeColor, double);
  vtkGetVector3Macro(EdgeColor, double);
  ///@}

  ///@{
  /** XDoG: sigma of the smaller Gaussian, in pixels (default 1). */
  vtkSetClampMacro(Sigma, double, 0.3, 10.0);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /** XDoG: ratio of the two Gaussians' sigmas (default 1.6). */
  vtkSetClampMacro(K, double, 1.01, 5.0);
  vtkGetMacro(K, double);
  ///@}

  ///@{
  /** XDoG: sharpening p (default 20). */
  vtkSetClampMacro(Sharpness, double, 0.0, 200.0);
  vtkGetMacro(Sharpness, double);
  ///@}

  ///@{
  /** XDoG: threshold epsilon on S, luminance in [0, 1] (default 0.3). */
  vtkSetClampMacro(Epsilon, double, -1.0, 2.0);
  vtkGetMacro(Epsilon, double);
  ///@}

  ///@{
  /** XDoG: steepness phi of the soft threshold (default 10). */
  vtkSetClampMacro(Phi, double, 0.0, 1000.0);
  vtkGetMacro(Phi, double);
  ///@}

  ///@{
  /** XDoG: 0 = grey T (the paper's look), 1 = the colour times T (default 0). */
  vtkSetClampMacro(ColorMix, double, 0.0, 1.0);
  vtkGetMacro(ColorMix, double);
  ///@}

  /**
   * Runs the style on the targets of a W x H panorama (colour RGBA8,
   * position + camera id, normal + depth; for Edges optionally the surface
   * numbers, R32F) into GetOutput(). Needs the window's context current.
   * False (with an error) if a shader did not compile or the style is None.
   */
  bool Apply(vtkOpenGLRenderWindow* window, vtkTextureObject* color, vtkTextureObject* position,
    vtkTextureObject* normal, int width, int height, vtkTextureObject* surface = nullptr);

  /**
   * How many pixels around an output pixel the style reads (0 for None, 1
   * for the edges' neighbours, the blur radius for XDoG): a tile rendered
   * with this much more on each side (clamped at the panorama's border)
   * stylizes its inner part exactly as the whole panorama would.
   */
  int GetApron() const;

  /** The stylized colour of the last Apply(), and the framebuffer it is attached to (read-back). */
  vtkTextureObject* GetOutput() const;
  vtkOpenGLFramebufferObject* GetFramebuffer() const;

  /**
   * GPU time of the last Apply() in ms (vtkOpenGLRenderTimer), known once
   * the GPU is done with it; `wait` blocks until then.
   */
  double GetLastTime(bool wait);

  void ReleaseGraphicsResources(vtkWindow* w);

protected:
  vtkPanoramaStylization();
  ~vtkPanoramaStylization() override;

private:
  vtkPanoramaStylization(const vtkPanoramaStylization&) = delete;
  void operator=(const vtkPanoramaStylization&) = delete;

  int Style = None;
  double DepthThreshold = 0.5;
  double NormalAngle = 30.0;
  bool SurfaceEdges = true;
  double EdgeColor[3] = { 0.0, 0.0, 0.0 };
  double Sigma = 1.0;
  double K = 1.6;
  double Sharpness = 20.0;
  double Epsilon = 0.3;
  double Phi = 10.0;
  double ColorMix = 0.0;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
