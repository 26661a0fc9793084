// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkPanoramaLayoutMarks
 * @brief   Draws where one façade ends and the next begins, and what each row shows, into a
 * panorama's colours.
 *
 * For a panorama laid out in rows (vtkMCOPCameraRig, Layout Rows), the
 * RowGap pixels below every row are free: Draw() puts a thin tick there
 * at every camera boundary, optionally the façade number (FacadeIndex;
 * "a-b" for a generalized camera) under each camera wide enough for it,
 * and at the start of every ring's first row its label ("outer ring",
 * "courtyard 1", "part 2"). Only the Color array changes, and only in the
 * gaps: the G-buffers stay what the cameras saw. A strip (no gaps) is
 * left as it is.
 */
#ifndef vtkPanoramaLayoutMarks_h
#define vtkPanoramaLayoutMarks_h

#include "UrbanLensRenderingModule.h"
#include "vtkObject.h"

#include <string>

class vtkImageData;
class vtkTable;

class URBANLENSRENDERING_EXPORT vtkPanoramaLayoutMarks : public vtkObject
{
public:
  static vtkPanoramaLayoutMarks* New();
  vtkTypeMacro(vtkPanoramaLayoutMarks, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Write façade numbers under the cameras (default off). */
  vtkSetMacro(FacadeNumbers, bool);
  vtkGetMacro(FacadeNumbers, bool);
  vtkBooleanMacro(FacadeNumbers, bool);
  ///@}

  ///@{
  /** Write ring labels (default on). */
  vtkSetMacro(RingLabels, bool);
  vtkGetMacro(RingLabels, bool);
  vtkBooleanMacro(RingLabels, bool);
  ///@}

  /** The label of a ring of kind `kind` (0 outer, 1 courtyard, 2 further piece), `ordinal` counting
   * from 1 per kind. */
  static std::string RingLabel(int kind, int ordinal);

  /**
   * Draws into `image`'s Color array (RGBA) from the camera table `rig`:
   * the whole panorama, or a tile of it placed by its extent (the
   * panorama's pixels; the tiles put together show the whole one's marks,
   * each drawing only what falls inside it). False (and nothing drawn)
   * where the extent lies outside the panorama or the table lacks its
   * layout.
   */
  bool Draw(vtkImageData* image, vtkTable* rig) const;

protected:
  vtkPanoramaLayoutMarks() = default;
  ~vtkPanoramaLayoutMarks() override = default;

private:
  vtkPanoramaLayoutMarks(const vtkPanoramaLayoutMarks&) = delete;
  void operator=(const vtkPanoramaLayoutMarks&) = delete;

  bool FacadeNumbers = false;
  bool RingLabels = true;
};

#endif
