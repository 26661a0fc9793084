// SPDX-License-Identifier: BSD-3-Clause
// Where the detail camera goes: animated flights (to a pose, along a
// sketched path), the view history (Back / Forward), the bookmarks, and the
// neighbours made see-through because they stand in front of the façade
// flown to. Works on an AppView.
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
  /** Bookmarks of the detail and overview views, with their building. */
  void AddBookmark(const std::string& name);
  bool GoToBookmark(const std::string& name, bool animate = true);
  bool SaveBookmarks(const QString& file);
  bool LoadBookmarks(const QString& file);
  vtkBookmarkStore* GetBookmarks() { return this->Bookmarks; }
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
  void SetSeeThrough(const std::vector<int>& buildings, bool hide = false);
  void RestoreNeighbours() { this->SetSeeThrough({}); }
  void ShowSeeThrough();
  const std::vector<int>& GetSeeThrough() const { return this->SeeThrough; }
  bool AreSeeThroughNeighboursDrawn() const;
  void SetSeeThroughOpacity(double opacity);
  ///@}

private:
  void AnimationStep();
  void UpdateHistoryActions();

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
};

#endif
