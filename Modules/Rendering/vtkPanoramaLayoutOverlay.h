// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaLayoutOverlay
 * @brief   The row layout's marks (façade boundaries, ring labels, façade numbers) as screen
 * overlay geometry.
 *
 * What vtkPanoramaLayoutMarks draws into a panorama's gaps, kept apart from
 * the pixels so that an on-screen display can draw it at any zoom and pan:
 * Build() reads the camera table of a rig laid out in rows (vtkMCOPCameraRig
 * Layout Rows, its `LayoutRows` field data) and keeps, in panorama pixels
 * (continuous, origin bottom left), one tick at every camera boundary in
 * the gap below each row (x = ViewportX0 and ViewportX1 of the row's
 * cameras, each once), each ring's label where its first row begins and
 * each camera's façade number ("a-b" for a generalized camera). Rows
 * without a gap (a strip) get no marks, as in vtkPanoramaLayoutMarks.
 *
 * Place() maps them through a vtkPanoramaViewport to viewport positions:
 * the ticks as line cells of a polydata (points in display pixels) and the
 * labels that fit the gap and their camera at that zoom, each with its
 * top-left corner and a font size in screen pixels.
 */
#ifndef vtkPanoramaLayoutOverlay_h
#define vtkPanoramaLayoutOverlay_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkPanoramaViewport;
class vtkPolyData;
class vtkTable;

class URBANLENSRENDERING_EXPORT vtkPanoramaLayoutOverlay : public vtkObject
{
public:
  static vtkPanoramaLayoutOverlay* New();
  vtkTypeMacro(vtkPanoramaLayoutOverlay, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A tick at a camera boundary: x, from Top (the row's bottom edge) down to Bottom, panorama
   * pixels. */
  struct Tick
  {
    double X = 0;
    double Top = 0;
    double Bottom = 0;
    double GapBottom = 0; // the gap's lower end (the next row's top, or 0)
    int Row = -1;         // index into LayoutRows
    int Camera = -1;      // the camera whose left edge it is (or, at a row's end, its right edge)
  };

  /** A label: its text, the left end of its room at height Top (panorama pixels), and the room's
   * width. */
  struct Label
  {
    std::string Text;
    bool Ring = false; // a ring's label, else a façade number
    double X0 = 0;     // the room: [X0, X1) at the top of the gap
    double X1 = 0;
    double Top = 0;
    double Gap = 0;       // the gap's height below Top, panorama pixels
    double RowHeight = 0; // the row's, panorama pixels
    int Row = -1;
    int Camera = -1;
  };

  /** A label as placed on screen: top-left corner (display pixels) and font size. */
  struct Placed
  {
    std::string Text;
    bool Ring = false;
    int Camera = -1;
    double X = 0;
    double Y = 0;
    int FontSize = 0;
  };

  /** Reads the rig's layout; false (and no marks) where the table lacks one. */
  bool Build(vtkTable* rig);
  void Clear();

  const std::vector<Tick>& GetTicks() const { return this->Ticks; }
  const std::vector<Label>& GetLabels() const { return this->Labels; }

  ///@{
  /** Show façade numbers (default off) and ring labels (default on) in Place(). */
  vtkSetMacro(FacadeNumbers, bool);
  vtkGetMacro(FacadeNumbers, bool);
  vtkBooleanMacro(FacadeNumbers, bool);
  vtkSetMacro(RingLabels, bool);
  vtkGetMacro(RingLabels, bool);
  vtkBooleanMacro(RingLabels, bool);
  ///@}

  ///@{
  /**
   * Font sizes in screen pixels: a label takes the gap's height on screen
   * within [MinimumFontSize, MaximumFontSize] (below the minimum it reaches
   * over the next row's top, which its background keeps legible); labels
   * of rows less than three minimum font sizes high on screen are left out.
   */
  vtkSetClampMacro(MaximumFontSize, int, 4, 200);
  vtkGetMacro(MaximumFontSize, int);
  vtkSetClampMacro(MinimumFontSize, int, 4, 200);
  vtkGetMacro(MinimumFontSize, int);
  ///@}

  ///@{
  /** A tick is at least this long on screen (display pixels, default 4), though never longer than
   * its gap. */
  vtkSetClampMacro(MinimumTickLength, double, 0.0, 100.0);
  vtkGetMacro(MinimumTickLength, double);
  ///@}

  /**
   * The ticks mapped through `viewport` into `ticks` (two points and one
   * line cell each, z 0, display pixels, the first at the row's edge; those
   * wholly outside the viewport left out; drawn down to Bottom, or
   * MinimumTickLength where that is longer and the gap has room) and the
   * labels shown at that zoom into `labels`: a façade number only where
   * its camera is wide enough on screen for about 0.6 of the font size
   * per character, and clear of its row's ring label. False before Build() or before the viewport
   * knows its sizes.
   */
  bool Place(vtkPanoramaViewport* viewport, vtkPolyData* ticks, std::vector<Placed>& labels) const;

protected:
  vtkPanoramaLayoutOverlay() = default;
  ~vtkPanoramaLayoutOverlay() override = default;

private:
  vtkPanoramaLayoutOverlay(const vtkPanoramaLayoutOverlay&) = delete;
  void operator=(const vtkPanoramaLayoutOverlay&) = delete;

  std::vector<Tick> Ticks;
  std::vector<Label> Labels;
  bool FacadeNumbers = false;
  bool RingLabels = true;
  int MaximumFontSize = 13;
  int MinimumFontSize = 9;
  double MinimumTickLength = 4;
};

#endif
