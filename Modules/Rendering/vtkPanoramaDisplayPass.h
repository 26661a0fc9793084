// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaDisplayPass
 * @brief   Shows a synthesised panorama in the renderer's viewport: zoom, pan, frustum, markers.
 *
 * Draws the colour target of vtkPanoramaPass (set with SetColorTexture,
 * its world positions with SetPositionTexture) into the renderer's
 * viewport as its vtkPanoramaViewport places it, aspect kept, background
 * around it. On the GPU it can wash out the covered pixels whose position
 * lies outside a frustum (a detail camera's, SetFrustum) and draw overlay
 * segments (SetMarkers, e.g. measurements). None of it needs a new
 * synthesis. Only the panorama's rectangle on screen runs the shader; the
 * rest of the viewport is cleared.
 */
#ifndef vtkPanoramaDisplayPass_h
#define vtkPanoramaDisplayPass_h

#include "UrbanLensRenderingModule.h"
#include "vtkRenderPass.h"

#include <array>
#include <memory>
#include <vector>

class vtkMatrix4x4;
class vtkPanoramaViewport;
class vtkTextureObject;

class URBANLENSRENDERING_EXPORT vtkPanoramaDisplayPass : public vtkRenderPass
{
public:
  static vtkPanoramaDisplayPass* New();
  vtkTypeMacro(vtkPanoramaDisplayPass, vtkRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /** Where the panorama lies on screen; its ViewportSize follows each Render(). */
  vtkPanoramaViewport* GetViewport() { return this->Viewport; }

  ///@{
  /**
   * The panorama's colour (RGBA, alpha 0 on background) and world positions
   * (xyz; read only for the frustum overlay).
   */
  void SetColorTexture(vtkTextureObject* texture);
  void SetPositionTexture(vtkTextureObject* texture);
  ///@}

  ///@{
  /** Colour around the panorama (default white). */
  vtkSetVector3Macro(Background, double);
  vtkGetVector3Macro(Background, double);
  ///@}

  /**
   * Frustum overlay: covered pixels whose position lies outside this
   * world-to-clip matrix's frustum are washed out. nullptr: no overlay.
   */
  void SetFrustum(vtkMatrix4x4* worldToClip);
  bool GetShowFrustum() const { return this->ShowFrustum; }

  /** Overlay segments (x0, y0, x1, y1 in panorama pixels); the first MaximumMarkers are shown. */
  void SetMarkers(const std::vector<std::array<double, 4>>& segments) { this->Markers = segments; }
  const std::vector<std::array<double, 4>>& GetMarkers() const { return this->Markers; }
  static constexpr int MaximumMarkers = 256;

protected:
  vtkPanoramaDisplayPass();
  ~vtkPanoramaDisplayPass() override;

private:
  vtkPanoramaDisplayPass(const vtkPanoramaDisplayPass&) = delete;
  void operator=(const vtkPanoramaDisplayPass&) = delete;

  vtkPanoramaViewport* Viewport;
  vtkTextureObject* ColorTexture = nullptr;
  vtkTextureObject* PositionTexture = nullptr;
  double Background[3] = { 1.0, 1.0, 1.0 };
  bool ShowFrustum = false;
  vtkMatrix4x4* FrustumMatrix; // transposed for GLSL
  std::vector<std::array<double, 4>> Markers;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
