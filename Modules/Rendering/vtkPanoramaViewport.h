// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaViewport
 * @brief   Where the panorama lies on screen: zoom and centre, mapped both ways.
 *
 * A panorama of W x H pixels shown in a viewport of w x h screen pixels:
 * at zoom 1 it fits the viewport (aspect kept), and the panorama pixel
 * Center lies at the viewport's centre (by default the panorama's centre).
 * Panorama pixels are continuous, origin bottom left; viewport positions
 * are pixels from the viewport's bottom-left corner (VTK's event
 * coordinates within the renderer). DisplayToPanorama and
 * PanoramaToDisplay are inverses of each other; vtkPanoramaDisplayPass
 * draws with GetTextureWindow, which is the same mapping.
 */
#ifndef vtkPanoramaViewport_h
#define vtkPanoramaViewport_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"

class URBANLENSRENDERING_EXPORT vtkPanoramaViewport : public vtkObject
{
public:
  static vtkPanoramaViewport* New();
  vtkTypeMacro(vtkPanoramaViewport, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The panorama's size in pixels. */
  vtkSetVector2Macro(PanoramaSize, int);
  vtkGetVector2Macro(PanoramaSize, int);
  ///@}

  ///@{
  /** The viewport's size in screen pixels (that of the last display). */
  vtkSetVector2Macro(ViewportSize, int);
  vtkGetVector2Macro(ViewportSize, int);
  ///@}

  ///@{
  /** Zoom: 1 fits the panorama to the viewport (default 1). */
  vtkSetClampMacro(Zoom, double, 0.05, 1000.0);
  vtkGetMacro(Zoom, double);
  ///@}

  ///@{
  /** The panorama pixel at the viewport's centre (until set: the panorama's centre). */
  void SetCenter(double x, double y);
  void GetCenter(double c[2]) const;
  ///@}

  /** Zoom 1, centre back to the panorama's centre. */
  void Reset();

  /** Screen pixels per panorama pixel (1 before both sizes are known). */
  double GetScale() const;

  /**
   * Panorama pixel under viewport position (x, y). Returns false where
   * that lies outside the panorama (or before both sizes are known).
   */
  bool DisplayToPanorama(double x, double y, double& px, double& py) const;

  /** Viewport position of panorama pixel (px, py); false before both sizes are known. */
  bool PanoramaToDisplay(double px, double py, double& x, double& y) const;

  /**
   * The mapping as the display shader takes it: texture coordinate
   * window.xy + t * window.zw of the panorama is shown at viewport
   * fraction t in [0, 1]^2.
   */
  void GetTextureWindow(float window[4]) const;

protected:
  vtkPanoramaViewport() = default;
  ~vtkPanoramaViewport() override = default;

private:
  vtkPanoramaViewport(const vtkPanoramaViewport&) = delete;
  void operator=(const vtkPanoramaViewport&) = delete;

  int PanoramaSize[2] = { 0, 0 };
  int ViewportSize[2] = { 0, 0 };
  double Zoom = 1.0;
  double Center[2] = { 0.0, 0.0 };
  bool CenterSet = false;
};

#endif
