// SPDX-License-Identifier: BSD-3-Clause
// Where the detail camera goes: animated flights (to a pose, along a
// sketched path), the view history (Back / Forward), the bookmarks, and the
// neighbours made see-through because they stand in front of the façade
// flown to or of the building framed. Works on an AppView.
#ifndef FlightController_h
#define FlightController_h

#include "vtkActor.h"
#include "vtkBookmarkStore.h"
#include "vtkNew.h"
#include "vtkPanoramaNavigation.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkSmartPointer.h"
#include "vtkViewHistory.h"
#include "vtkViewObstruction.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <array>
#include <functional>
#include <string>
#include <vector>

struct AppView;
class QAction;
class QLabel;

class FlightController : public QObject
{
  Q_OBJECT
public:
  FlightController(AppView& view, QObject* parent = nullptr);
  ~FlightController() override;
  /** Puts the see-through actor into the detail view (where the actors' order wants it). */
  void Attach();
  /** Back and Forward, enabled as the history allows (may be null). */
  void SetHistoryActions(QAction* back, QAction* forward);

  ///@{
  /** What the window answers: selecting a building (bookmarks), the detail view's aspect, whether
   * objects are isolated (no see-through then), whether the detail view is shown. */
  std::function<bool(int)> SelectBuilding = [](int) { return false; };
  std::function<double()> DetailAspect = []() { return 1.0; };
  std::function<bool()> ObjectsIsolated = []() { return false; };
  std::function<bool()> DetailShown = []() { return true; };
  ///@}

  void FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds = 500);
  void FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path);
  bool IsAnimating() const { return this->Animation.isActive(); }
  void Stop() { this->Animation.stop(); }
  /** At most 12 segments through the sketched pixels, for the overview's markers. */
  static std::vector<std::array<double, 4>> SketchOutline(
    const std::vector<std::array<double, 2>>& pixels);

  ///@{
  /** The detail camera's pose as the newest history entry; a step back or forward (flown). */
  void RecordView();
  bool StepHistory(bool back);
  void ClearHistory();
  vtkViewHistory* GetHistory() { return this->History; }
  ///@}

  ///@{
  /**
   * Bookmarks of the detail and overview views, with their building. A
   * bookmark recalled, like a history step, ends on its building: the
   * neighbours hiding it from there turn see-through (ClearViewOfBuilding).
   */
  void AddBookmark(const std::string& name);
  bool GoToBookmark(const std::string& name, bool animate = true);
  bool SaveBookmarks(const QString& file);
  bool LoadBookmarks(const QString& file);
  vtkBookmarkStore* GetBookmarks() { return this->Bookmarks; }
  ///@}

  ///@{
  /**
   * The Bookmarks menu's edits, each saved at once to `file` (merged with
   * what it holds; a deleted or renamed bookmark's old name is left out)
   * and confirmed in the status bar. Renaming to an empty name or to one
   * in use, or naming no bookmark, changes nothing and says why.
   */
  bool AddAndSaveBookmark(const std::string& name, const QString& file);
  bool RenameBookmark(const std::string& from, const std::string& to, const QString& file);
  bool DeleteBookmark(const std::string& name, const QString& file);
  ///@}

  ///@{
  /**
   * See-through neighbours: `neighbours` are the buildings around the shown
   * one; those in front of the façade seen from `target` turn translucent
   * (`hide`: left out, HoverCam's way: the translucent pass would cost a
   * third of its frame rate on software GL).
   */
  void SetNeighbours(vtkSmartPointer<vtkPolyData> neighbours);
  void ClearViewTo(const vtkPanoramaNavigation::Pose& target, bool hide = false);
  /**
   * For a camera move that ends on the shown building as a whole (the
   * start view, zoom-fit, the standard views, the end of a sketched
   * flight, a bookmark, a history step): the neighbours that hide any part
   * of the building seen from `target` turn translucent
   * (vtkViewObstruction::FindOccluders); none does where nothing hides
   * it. Without a target, from the detail camera now.
   */
  void ClearViewOfBuilding(const vtkPanoramaNavigation::Pose& target);
  void ClearViewOfBuilding();
  void SetSeeThrough(const std::vector<int>& buildings, bool hide = false);
  void RestoreNeighbours() { this->SetSeeThrough({}); }
  void ShowSeeThrough();
  const std::vector<int>& GetSeeThrough() const { return this->SeeThrough; }
  bool AreSeeThroughNeighboursDrawn() const;
  void SetSeeThroughOpacity(double opacity);
  /**
   * The status bar's note of the see-through neighbours ("2 neighbours in
   * front: see-through", or "left out" in HoverCam), hidden while there
   * are none (may be null).
   */
  void SetIndicator(QLabel* label);
  ///@}

private:
  void AnimationStep();
  void UpdateHistoryActions();
  void UpdateIndicator();

  AppView& V;
  QTimer Animation;
  std::vector<vtkPanoramaNavigation::Pose> FlightPath;
  double FlightStart = 0;
  double FlightDuration = 500;
  bool FlightFromHistory = false; // its end is no new entry
  vtkNew<vtkViewHistory> History;
  QAction* BackAction = nullptr;
  QAction* ForwardAction = nullptr;
  vtkNew<vtkBookmarkStore> Bookmarks;
  // The neighbours in front of the façade, apart so that only they turn translucent.
  vtkNew<vtkPolyDataMapper> SeeThroughMapper;
  vtkNew<vtkActor> SeeThroughActor;
  vtkSmartPointer<vtkPolyData> Neighbours;
  std::vector<int> SeeThrough;
  bool SeeThroughHidden = false;
  vtkNew<vtkViewObstruction> Obstruction;
  QLabel* Indicator = nullptr;
};

#endif
