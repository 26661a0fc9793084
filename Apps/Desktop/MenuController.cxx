// SPDX-License-Identifier: BSD-3-Clause
#include "MenuController.h"

#include "DetailStyle.h"
#include "OverviewStyle.h"

#include "vtkPanoramaStylization.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QGuiApplication>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QScreen>
#include <QTextBrowser>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <utility>

MenuController::MenuController(QMainWindow* window, int style)
  : QObject(window)
  , Window(window)
{
  this->BuildFile(window);
  this->BuildView(window, style);
  this->BuildMode(window);
  this->BuildBookmarks(window);
  QMenu* help = window->menuBar()->addMenu("&Help");
  help->addAction(
    "&Keyboard and mouse", this, &MenuController::ShowKeyboardAndMouse, QKeySequence::HelpContents);
  help->addAction("&About UrbanLens", this, &MenuController::AboutRequested);
}

namespace
{
QString Plain(QString text)
{
  // "&Zoom to fit" and "Save &Screenshot...": the accelerator marks go, a literal "&&" stays one.
  return text.replace("&&", "\x01").remove('&').replace('\x01', '&').toHtmlEscaped();
}

// Every action with a shortcut reached from `menu`, under "Menu › Submenu".
void CollectShortcuts(QMenu* menu, const QString& path, QList<QAction*>& seen, QString& rows)
{
  for (QAction* a : menu->actions())
  {
    if (a->menu())
    {
      CollectShortcuts(a->menu(), path + " › " + Plain(a->menu()->title()), seen, rows);
      continue;
    }
    if (a->shortcuts().isEmpty() || seen.contains(a))
      continue;
    seen << a;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts())
      keys << k.toString(QKeySequence::NativeText).toHtmlEscaped();
    rows += QString("<tr><td><b>%1</b></td><td>%2 › %3</td></tr>")
              .arg(keys.join(", "), path, Plain(a->text()));
  }
}

QString MouseRows(const std::vector<std::pair<const char*, const char*>>& bindings)
{
  QString rows;
  for (const auto& b : bindings)
    rows += QString("<tr><td><b>%1</b></td><td>%2</td></tr>")
              .arg(QString::fromUtf8(b.first).toHtmlEscaped(),
                QString::fromUtf8(b.second).toHtmlEscaped());
  return rows;
}
}

QString MenuController::KeyboardAndMouse(QMainWindow* window)
{
  QList<QAction*> seen;
  QString keys;
  for (QAction* m : window->menuBar()->actions())
    if (m->menu())
      CollectShortcuts(m->menu(), Plain(m->menu()->title()), seen, keys);
  // Toolbar entries not in a menu, and shortcuts of the window itself.
  for (QToolBar* bar : window->findChildren<QToolBar*>(QString(), Qt::FindDirectChildrenOnly))
  {
    QMenu toolbar(Plain(bar->windowTitle()));
    toolbar.addActions(bar->actions());
    CollectShortcuts(&toolbar, Plain(bar->windowTitle()) + " toolbar", seen, keys);
  }
  QMenu own("window");
  own.addActions(window->actions());
  CollectShortcuts(&own, "Window", seen, keys);
  return QString("<h3>Keyboard</h3><table cellspacing=\"4\">%1</table>"
                 "<h3>Mouse in the detail view (3D)</h3><table cellspacing=\"4\">%2</table>"
                 "<h3>Mouse in the overview (panorama)</h3><table cellspacing=\"4\">%3</table>")
    .arg(keys, MouseRows(DetailStyle::MouseBindings()), MouseRows(OverviewStyle::MouseBindings()));
}

void MenuController::ShowKeyboardAndMouse()
{
  QDialog dialog(this->Window);
  dialog.setObjectName("KeyboardAndMouse");
  dialog.setWindowTitle("Keyboard and mouse");
  auto* layout = new QVBoxLayout(&dialog);
  auto* text = new QTextBrowser(&dialog);
  text->setHtml(MenuController::KeyboardAndMouse(this->Window));
  layout->addWidget(text);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, &dialog);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  layout->addWidget(buttons);
  // As tall as the text where the screen has room (it is over 1000 pixels),
  // scrolled where not: an 800 x 600 screen.
  const int width = 560;
  text->document()->setTextWidth(width - 40);
  const QScreen* screen =
    this->Window->screen() ? this->Window->screen() : QGuiApplication::primaryScreen();
  const int room = screen ? screen->availableGeometry().height() * 9 / 10 : 600;
  dialog.resize(width, std::min(room, static_cast<int>(text->document()->size().height()) + 90));
  dialog.exec();
}

void MenuController::BuildFile(QMainWindow* window)
{
  QMenu* file = window->menuBar()->addMenu("&File");
  file->addAction("&Open...", this, &MenuController::OpenRequested, QKeySequence::Open);
  QMenu* recent = file->addMenu("Open &Recent");
  connect(recent, &QMenu::aboutToShow, this, [this, recent]() {
    recent->clear();
    for (const QString& f : this->RecentFiles())
      recent->addAction(f, this, [this, f]() { emit this->OpenRecentRequested(f); });
  });
  file->addAction("&Export measurements...", this, &MenuController::ExportMeasurementsRequested);
  file->addAction("Save &Screenshot...", this, &MenuController::ScreenshotRequested);
  // One quit for the process: with the city window open too, Ctrl+Q used
  // to hide this window and leave the process running.
  file->addAction(
    "&Quit", window, []() { QApplication::closeAllWindows(); }, QKeySequence::Quit);
  file->addAction("&Close window", window, &QWidget::close, QKeySequence::Close);
}

void MenuController::BuildView(QMainWindow* window, int style)
{
  QMenu* view = window->menuBar()->addMenu("&View");
  this->ViewMenu = view;
  using Views = AppEnums::ShownViews;
  view->addAction(
    "Maximise &detail view", this, [this]() { emit this->ShowViewsRequested(Views::Detail); });
  view->addAction(
    "Maximise &overview", this, [this]() { emit this->ShowViewsRequested(Views::Overview); });
  view->addAction("&Both views", this, [this]() { emit this->ShowViewsRequested(Views::Both); });
  view->addSeparator();
  view->addAction(
    "&Reset view", this, &MenuController::ResetViewRequested, QKeySequence(Qt::Key_Home));
  view->addAction("&Zoom to fit", this, &MenuController::ZoomToFitRequested, QKeySequence("F"));
  const std::pair<const char*, std::array<double, 3>> standard[] = {
    { "&Top view", { { 0, 90, Qt::Key_T } } }, { "From the &north", { { 90, 20, Qt::Key_N } } },
    { "From the &east", { { 0, 20, Qt::Key_E } } },
    { "From the &south", { { 270, 20, Qt::Key_S } } },
    { "From the &west", { { 180, 20, Qt::Key_W } } }
  };
  for (const auto& v : standard)
  {
    const double azimuth = v.second[0], elevation = v.second[1];
    view->addAction(
      v.first, this,
      [this, azimuth, elevation]() { emit this->ViewFromRequested(azimuth, elevation); },
      QKeySequence(static_cast<int>(v.second[2])));
  }
  this->ParallelAction = view->addAction("&Orthographic projection", this,
    &MenuController::ParallelProjectionToggled, QKeySequence("O"));
  this->ParallelAction->setCheckable(true);
  view->addSeparator();
  // Closed panels come back from here.
  QMenu* panels = view->addMenu("&Panels");
  connect(panels, &QMenu::aboutToShow, this, [window, panels]() {
    panels->clear();
    for (QDockWidget* d : window->findChildren<QDockWidget*>())
      panels->addAction(d->toggleViewAction());
    if (auto* bar = window->findChild<QToolBar*>("ModeToolBar"))
      panels->addAction(bar->toggleViewAction());
  });
  // Rows (courtyards apart) unless one strip is asked for; a menu entry, so
  // that the settings dock keeps its size.
  this->RowsAction = view->addAction("Overview in &rows, courtyards apart");
  this->RowsAction->setCheckable(true);
  this->RowsAction->setChecked(true);
  connect(this->RowsAction, &QAction::toggled, this, &MenuController::PanoramaLayoutToggled);
  view->addAction("Overview: zoom to one &row", this, &MenuController::ZoomToRowRequested,
    QKeySequence("Ctrl+R"));
  // The city mode of the same file; its "panorama of the selected building"
  // comes back here: one action each way.
  view->addAction(
    "&City view of this file", this, &MenuController::CityViewRequested, QKeySequence("C"));
  // The overview's stylization (the paper's sec. 5.2): re-runs only the
  // post-process stage, not the synthesis.
  QMenu* stylization = view->addMenu("Overview &stylization");
  QActionGroup* styles = new QActionGroup(stylization);
  for (int s :
    { vtkPanoramaStylization::None, vtkPanoramaStylization::Edges, vtkPanoramaStylization::XDoG })
  {
    static const char* const labels[] = { "&None", "&Edges (depth, normal, camera)", "&XDoG" };
    QAction* a =
      stylization->addAction(labels[s], this, [this, s]() { emit this->StylizationRequested(s); });
    a->setCheckable(true);
    a->setChecked(s == style);
    styles->addAction(a);
    this->StyleActions.push_back(a);
  }
  // Façade numbers under the cameras, in the gaps with the boundaries' ticks.
  this->FacadeNumbersAction = view->addAction("Overview: façade &numbers");
  this->FacadeNumbersAction->setCheckable(true);
  connect(
    this->FacadeNumbersAction, &QAction::toggled, this, &MenuController::FacadeNumbersToggled);
  view->addAction(
    "Save detail view screenshot...", this, &MenuController::DetailScreenshotRequested);
  view->addAction(
    "Save overview screenshot...", this, &MenuController::OverviewScreenshotRequested);
}

void MenuController::BuildMode(QMainWindow* window)
{
  // The modes exclude each other: one group, ticked by ShowMode, also on a toolbar.
  QMenu* mode = window->menuBar()->addMenu("&Mode");
  QToolBar* modeBar = window->addToolBar("Modes");
  modeBar->setObjectName("ModeToolBar");
  this->ModeGroup = new QActionGroup(this);
  this->ModeGroup->setExclusive(true);
  using M = AppEnums::Mode;
  const std::pair<const char*, M> modes[] = { { "&Navigate (click)", AppEnums::Navigate },
    { "&HoverCam", AppEnums::HoverCam }, { "&Sketch path", AppEnums::Sketch },
    { "&Measure (click twice; shift-drag: area)", AppEnums::Measure } };
  const char* shortNames[] = { "Navigate", "HoverCam", "Sketch", "Measure" };
  for (const auto& m : modes)
  {
    QAction* a =
      mode->addAction(m.first, this, [this, m]() { emit this->ModeRequested(m.second); });
    a->setCheckable(true);
    a->setShortcut(QKeySequence(QString::number(m.second + 1)));
    a->setIconText(shortNames[m.second]);
    a->setToolTip(QString("%1 (%2)").arg(QString(m.first).remove('&')).arg(m.second + 1));
    this->ModeGroup->addAction(a);
    this->ModeActions[m.second] = a;
    modeBar->addAction(a);
  }
  this->ModeActions[AppEnums::Navigate]->setChecked(true);
  // History beside the modes: one toolbar, the keys of a browser.
  modeBar->addSeparator();
  this->BackAction = this->ViewMenu->addAction(
    "&Back", this, [this]() { emit this->HistoryStepRequested(true); },
    QKeySequence(Qt::ALT | Qt::Key_Left));
  this->ForwardAction = this->ViewMenu->addAction(
    "For&ward", this, [this]() { emit this->HistoryStepRequested(false); },
    QKeySequence(Qt::ALT | Qt::Key_Right));
  this->BackAction->setIconText("Back");
  this->ForwardAction->setIconText("Forward");
  this->BackAction->setToolTip("Previous view of the detail camera (Alt+Left)");
  this->ForwardAction->setToolTip("Next view of the detail camera (Alt+Right)");
  modeBar->addAction(this->BackAction);
  modeBar->addAction(this->ForwardAction);
  this->BackAction->setEnabled(false);
  this->ForwardAction->setEnabled(false);
  mode->addSeparator();
  mode->addAction("&Delete selected measurement", this, &MenuController::DeleteMeasurementRequested,
    QKeySequence::Delete);
  mode->addAction("&Clear measurements", this, &MenuController::ClearMeasurementsRequested,
    QKeySequence("Shift+Del"));
}

void MenuController::BuildBookmarks(QMainWindow* window)
{
  QMenu* marks = window->menuBar()->addMenu("&Bookmarks");
  marks->addAction("&Add bookmark...", this, &MenuController::AddBookmarkRequested);
  QMenu* go = marks->addMenu("&Go to");
  connect(go, &QMenu::aboutToShow, this, [this, go]() {
    go->clear();
    for (const QString& name : this->BookmarkNames())
      go->addAction(name, this, [this, name]() { emit this->BookmarkRequested(name); });
  });
  // "start" is each opening's view (Home goes there), made again for
  // every building shown: neither renamed nor deleted here.
  QMenu* rename = marks->addMenu("&Rename");
  connect(rename, &QMenu::aboutToShow, this, [this, rename]() {
    rename->clear();
    for (const QString& name : this->BookmarkNames())
      if (name != "start")
        rename->addAction(name, this, [this, name]() { emit this->RenameBookmarkRequested(name); });
  });
  QMenu* remove = marks->addMenu("&Delete");
  connect(remove, &QMenu::aboutToShow, this, [this, remove]() {
    remove->clear();
    for (const QString& name : this->BookmarkNames())
      if (name != "start")
        remove->addAction(name, this, [this, name]() { emit this->DeleteBookmarkRequested(name); });
  });
}

void MenuController::ShowMode(AppEnums::Mode mode)
{
  this->ModeActions[mode]->setChecked(true);
}
