// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkViewHistory
 * @brief   Back and forward through the detail camera's completed views.
 *
 * A browser-like history of detail-camera poses: Push() after each
 * completed navigation (a flight's end, a standard view, zoom-fit), not per
 * frame or mouse move, so that Back() undoes one deliberate step. Pushing
 * after Back() drops the forward entries; a pose equal to the current entry
 * (within Tolerance) is not pushed again, so a repeated view costs no step.
 * The oldest entries go once MaximumSize is reached.
 */
#ifndef vtkViewHistory_h
#define vtkViewHistory_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"
#include "vtkPanoramaNavigation.h"

#include <vector>

class URBANLENSINTERACTION_EXPORT vtkViewHistory : public vtkObject
{
public:
  static vtkViewHistory* New();
  vtkTypeMacro(vtkViewHistory, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Pose = vtkPanoramaNavigation::Pose;

  ///@{
  /** Most entries kept (default 100; the oldest are dropped first). */
  vtkSetClampMacro(MaximumSize, int, 2, 100000);
  vtkGetMacro(MaximumSize, int);
  ///@}

  ///@{
  /** Positions and focal points closer than this (m) are the same view (default 1e-3). */
  vtkSetClampMacro(Tolerance, double, 0.0, 1e3);
  vtkGetMacro(Tolerance, double);
  ///@}

  /** Records `pose` as the current view; false where it equals the current entry. */
  bool Push(const Pose& pose);
  bool CanGoBack() const { return this->Current > 0; }
  bool CanGoForward() const { return this->Current + 1 < static_cast<int>(this->Entries.size()); }
  /** Steps back (forward) and gives the pose there; false (pose untouched) at the end. */
  bool Back(Pose& pose);
  bool Forward(Pose& pose);
  void Clear();
  int GetNumberOfEntries() const { return static_cast<int>(this->Entries.size()); }
  /** Index of the current entry (-1 when empty). */
  int GetCurrentIndex() const { return this->Current; }

protected:
  vtkViewHistory();
  ~vtkViewHistory() override;

private:
  vtkViewHistory(const vtkViewHistory&) = delete;
  void operator=(const vtkViewHistory&) = delete;

  std::vector<Pose> Entries;
  int Current = -1;
  int MaximumSize = 100;
  double Tolerance = 1e-3;
};

#endif
