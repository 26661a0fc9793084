// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityViewLegend
 * @brief   The zone legend of the city view: the three styles and the zone bounds.
 *
 * A reader of the city view cannot tell from the picture where Phong turns
 * into Gooch or Gooch into lines, nor how far that is. The legend lists the
 * four bands of Eq. 2 (Pan et al. 2013): Phong within d0, Phong to Gooch up
 * to d1, Gooch to lines up to d2, lines beyond; with metres for the point
 * metrics and buildings for the rank metric (n0, n1, n2). Each band has a
 * swatch: under ZoneView the zone colours the pass draws (one definition,
 * vtkMultiStylePass::GetZoneColor), otherwise samples of the styles (the
 * pass's Gooch colours and paper and line colours).
 *
 * It draws in a renderer of its own on layer 1 of the window, so the city's
 * render pass (which owns layer 0) neither styles it nor draws crease lines
 * over it. Call Update after changing the weights' zones or metric; the
 * layout follows the window's size on each render.
 */
#ifndef vtkCityViewLegend_h
#define vtkCityViewLegend_h

#include "UrbanLensCityViewModule.h"
#include "vtkObject.h"

#include <string>

class vtkFocusStyleWeights;
class vtkMultiStylePass;
class vtkRenderWindow;
class vtkRenderer;

class URBANLENSCITYVIEW_EXPORT vtkCityViewLegend : public vtkObject
{
public:
  static vtkCityViewLegend* New();
  vtkTypeMacro(vtkCityViewLegend, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Where the metric and zones come from (not owned; must outlive the legend's renders). */
  void SetWeights(vtkFocusStyleWeights* weights);
  /** Where the colours come from (Gooch, paper, line; ZoneView). */
  void SetPass(vtkMultiStylePass* pass);

  ///@{
  /** Text size in points (default 13). */
  vtkSetClampMacro(FontSize, int, 6, 96);
  vtkGetMacro(FontSize, int);
  ///@}

  ///@{
  /** Margin from the lower left corner of the window, in pixels (default 12). */
  vtkSetClampMacro(Margin, int, 0, 1000);
  vtkGetMacro(Margin, int);
  ///@}

  /** Adds the legend's renderer to the window (layer 1; the window gets two layers). */
  void Install(vtkRenderWindow* window);
  void Uninstall(vtkRenderWindow* window);
  vtkRenderer* GetRenderer();

  /** Rebuilds the rows from the weights and the pass. */
  void Update();

  /** The title and the four rows' texts after Update (row 0 to 3: Phong to lines). */
  std::string GetTitle() const;
  std::string GetRowText(int row) const;
  /** The two colours of a row's swatch, left and right (equal for a pure style). */
  void GetSwatchColors(int row, double left[3], double right[3]) const;
  /** The legend's box on the window, in pixels: x0, y0, x1, y1 (after a render). */
  void GetBox(int box[4]) const;

protected:
  vtkCityViewLegend();
  ~vtkCityViewLegend() override;

private:
  vtkCityViewLegend(const vtkCityViewLegend&) = delete;
  void operator=(const vtkCityViewLegend&) = delete;

  void Layout();

  int FontSize = 13;
  int Margin = 12;
  struct Internals;
  Internals* Internal;
};

#endif
