// SPDX-License-Identifier: BSD-3-Clause
// The menus and the mode toolbar of a main window: every entry, shortcut and
// checkable state, each entry a signal the window connects to what it does
// (the wiring stays in MainWindow). Builds into any QMainWindow, so that a
// test can drive it without the app's window.
#ifndef MenuController_h
#define MenuController_h

#include "AppEnums.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;

class MenuController : public QObject
{
  Q_OBJECT
public:
  /** Builds the menu bar and the "ModeToolBar" of `window`; `style` is the overview's stylization
   * ticked at first. */
  MenuController(QMainWindow* window, int style);

  /** The File > Open Recent entries and the Bookmarks > Go to names, asked for as the menus open.
   */
  std::function<QStringList()> RecentFiles = []() { return QStringList(); };
  std::function<QStringList()> BookmarkNames = []() { return QStringList(); };

  QAction* GetModeAction(AppEnums::Mode mode) { return this->ModeActions[mode]; }
  /** Ticks `mode`'s entry (the others are unticked: one group). */
  void ShowMode(AppEnums::Mode mode);
  QAction* GetParallelAction() { return this->ParallelAction; }
  QAction* GetBackAction() { return this->BackAction; }
  QAction* GetForwardAction() { return this->ForwardAction; }
  QAction* GetRowsAction() { return this->RowsAction; }
  QAction* GetFacadeNumbersAction() { return this->FacadeNumbersAction; }
  /** The stylization entries, indexed by vtkPanoramaStylization::Styles. */
  const std::vector<QAction*>& GetStyleActions() const { return this->StyleActions; }

  /**
   * Help > Keyboard and mouse: every shortcut of `window`'s menus and
   * toolbars, read from their actions as they are now (so that it cannot
   * go stale), then the mouse in each view (DetailStyle::MouseBindings,
   * OverviewStyle::MouseBindings). Rich text: one table row each.
   */
  static QString KeyboardAndMouse(QMainWindow* window);
  /** Shows KeyboardAndMouse() of the window in a dialog, scrolled where the screen is too low. */
  void ShowKeyboardAndMouse();

signals:
  void OpenRequested();
  void OpenRecentRequested(const QString& file);
  void ExportMeasurementsRequested();
  void ScreenshotRequested();
  void ShowViewsRequested(AppEnums::ShownViews views);
  void ResetViewRequested();
  void ZoomToFitRequested();
  void ViewFromRequested(double azimuth, double elevation);
  void ParallelProjectionToggled(bool parallel);
  /** Rows or one strip: the overview's layout changed. */
  void PanoramaLayoutToggled(bool rows);
  void ZoomToRowRequested();
  void CityViewRequested();
  void StylizationRequested(int style);
  void FacadeNumbersToggled(bool on);
  void DetailScreenshotRequested();
  void OverviewScreenshotRequested();
  void ModeRequested(AppEnums::Mode mode);
  void HistoryStepRequested(bool back);
  void DeleteMeasurementRequested();
  void ClearMeasurementsRequested();
  void AddBookmarkRequested();
  void BookmarkRequested(const QString& name);
  /** Bookmarks > Rename / Delete: the bookmark chosen (not "start", each opening's own view). */
  void RenameBookmarkRequested(const QString& name);
  void DeleteBookmarkRequested(const QString& name);
  void AboutRequested();

private:
  void BuildFile(QMainWindow* window);
  void BuildView(QMainWindow* window, int style);
  void BuildMode(QMainWindow* window);
  void BuildBookmarks(QMainWindow* window);

  QActionGroup* ModeGroup = nullptr;
  QAction* ModeActions[AppEnums::NumberOfModes] = { nullptr, nullptr, nullptr, nullptr };
  QAction* ParallelAction = nullptr;
  QAction* BackAction = nullptr;
  QAction* ForwardAction = nullptr;
  QAction* RowsAction = nullptr;
  QAction* FacadeNumbersAction = nullptr;
  QMenu* ViewMenu = nullptr;
  QMainWindow* Window = nullptr;
  std::vector<QAction*> StyleActions;
};

#endif
