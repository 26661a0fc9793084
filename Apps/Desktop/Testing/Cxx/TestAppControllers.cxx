// SPDX-License-Identifier: BSD-3-Clause
// The main window's controllers driven alone, each over an AppView of its
// own (no MainWindow, no GL context: their Render() calls do nothing), the
// solar worker against the synchronous computation, and the command line.
// Part of TestUrbanLensApp (its main() makes the QApplication).
#include "AppCells.h"
#include "AppOptions.h"
#include "AppView.h"
#include "FlightController.h"
#include "IdentifyPanel.h"
#include "MeasurementController.h"
#include "MenuController.h"
#include "ObjectController.h"
#include "SolarJob.h"
#include "ThematicController.h"

#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkMapper.h"
#include "vtkPanoramaStylization.h"
#include "vtkPolyData.h"
#include "vtkSolarExposure.h"
#include "vtkTable.h"

#include <QAction>
#include <QApplication>
#include <QEventLoop>
#include <QListWidget>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QTreeWidget>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
// The open file's pipeline as MainWindow::OpenFile leaves it, on `view`;
// the first building with walls shown. False where the file has none.
bool Open(AppView& view, const std::string& name)
{
  const std::string file = std::string(URBANLENS_DATA_DIR) + "/" + name;
  view.Reader->SetFileName(file.c_str());
  view.Extractor->SetInputConnection(view.Reader->GetOutputPort());
  view.Triangulator->SetInputConnection(view.Reader->GetOutputPort());
  view.Extractor->Update();
  view.Triangulator->Update();
  view.Where.SetModel(view.Reader, view.Triangulator->GetOutput());
  vtkTable* bt = view.Extractor->GetBuildingTable();
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
    if (bt->GetValueByName(b, "Facades").ToInt() > 0)
    {
      view.Building = static_cast<int>(b);
      return true;
    }
  return false;
}

const char* const Thematic = "DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml";

std::vector<std::string> Rows(QListWidget& list)
{
  std::vector<std::string> rows;
  for (int i = 0; i < list.count(); ++i)
    rows.push_back(list.item(i)->text().toStdString());
  return rows;
}
}

// Distances and areas go to the list, the lines and the export in order;
// another building's are put away and come back with it.
TEST(AppControllers, MeasurementsListLinesAndPerBuildingStash)
{
  AppView view;
  view.Building = 0;
  QListWidget list;
  MeasurementController m(view);
  m.Attach();
  m.SetList(&list);
  m.AddMeasurement({ { 0, 0, 0 } }, { { 3, 4, 0 } }, 5.0, { { 10, 10 } }, { { 20, 10 } });
  m.AddArea(0, 0, 10, 10, 12.5); // no panorama: no corner on the model
  EXPECT_EQ(Rows(list), (std::vector<std::string>{ "distance 5.00 m", "area 12.50 m²" }));
  EXPECT_EQ(m.GetDistances(), std::vector<double>{ 5.0 });
  EXPECT_EQ(m.GetAreas(), std::vector<double>{ 12.5 });
  ASSERT_EQ(m.GetMeasurements().size(), 2u);
  EXPECT_FALSE(m.GetMeasurements()[0].Area);
  EXPECT_TRUE(m.GetMeasurements()[1].Area);
  EXPECT_EQ(m.GetLines()->GetNumberOfLines(), 1) << "the distance; the area has no corners";
  EXPECT_TRUE(m.GetOverviewLabel(0)) << "both ends on the panorama: a label there";
  EXPECT_EQ(m.GetDetailLabel(2), nullptr);

  // Building 1 shown: building 0's measurements wait.
  m.Stash();
  view.Building = 1;
  EXPECT_EQ(list.count(), 0);
  EXPECT_EQ(m.GetLines()->GetNumberOfLines(), 0);
  ASSERT_EQ(m.ShownElsewhere.count(0), 1u);
  m.AddMeasurement({ { 0, 0, 0 } }, { { 0, 0, 2 } }, 2.0, { { -1, -1 } }, { { -1, -1 } });
  EXPECT_EQ(Rows(list), std::vector<std::string>{ "distance 2.00 m" });
  m.Stash();
  m.Restore(0);
  view.Building = 0;
  EXPECT_EQ(Rows(list), (std::vector<std::string>{ "distance 5.00 m", "area 12.50 m²" }));
  EXPECT_EQ(m.ShownElsewhere.count(1), 1u);

  // Two measuring clicks (no model: nothing to snap to) make a distance.
  m.MeasureAt(std::array<double, 3>{ { 1, 1, 1 } }.data(), -1, -1, 0.1);
  EXPECT_TRUE(m.HavePoint);
  m.MeasureAt(std::array<double, 3>{ { 1, 1, 3 } }.data(), -1, -1, 0.1);
  EXPECT_FALSE(m.HavePoint);
  ASSERT_EQ(m.GetDistances().size(), 2u);
  EXPECT_DOUBLE_EQ(m.GetDistances()[1], 2.0);

  EXPECT_TRUE(m.Remove(0));
  EXPECT_EQ(Rows(list), (std::vector<std::string>{ "area 12.50 m²", "distance 2.00 m" }));
  EXPECT_EQ(list.currentRow(), 0) << "the row below is selected";
  EXPECT_FALSE(m.Remove(5));
  m.Clear();
  EXPECT_EQ(list.count(), 0);
  EXPECT_TRUE(m.GetMeasurements().empty());
}

// The legend's range and the fallback without data, then a solar run whose
// legend reaches the maximum the module computes itself.
TEST(AppControllers, ThematicRangeFallbackAndSolarScale)
{
  AppView view;
  ASSERT_TRUE(Open(view, Thematic));
  QStringList messages;
  view.ShowMessage = [&messages](const QString& text, int) { messages << text; };
  ThematicController t(view);
  t.SetColoring(AppEnums::ThematicColors, AppEnums::PhotoColors);
  EXPECT_EQ(t.GetOverviewColoring(), AppEnums::SurfaceColors) << "no rasters yet";
  EXPECT_EQ(t.GetDetailColoring(), AppEnums::PhotoColors);
  ASSERT_FALSE(messages.isEmpty());
  EXPECT_TRUE(messages.back().contains("thematic colours need data"));
  double range[2];
  t.SetThematicRange(5, 5); // empty: widened, never a division by zero
  t.GetThematicRange(range);
  EXPECT_EQ(range[0], 5.0);
  EXPECT_GT(range[1], 5.0);
  EXPECT_LT(range[1], 5.001);
  EXPECT_FALSE(t.IsThematicRangeAuto());
  t.SetThematicRangeAuto();
  t.GetThematicRange(range);
  EXPECT_EQ(range[1], 1.0) << "no rasters: the unit range";

  ASSERT_TRUE(t.ComputeSolar(4.0));
  EXPECT_FALSE(t.GetSolarCancelled());
  EXPECT_TRUE(t.HaveRasters);
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(view.Triangulator->GetOutputPort());
  solar->SetFacadesConnection(view.Extractor->GetOutputPort(1));
  solar->SetBuildingIndex(view.Building);
  solar->SetResolution(4.0);
  solar->Update();
  ASSERT_GT(solar->GetMaximum(), 0);
  t.GetThematicRange(range);
  EXPECT_EQ(range[0], 0.0);
  EXPECT_EQ(range[1], solar->GetMaximum()) << "the legend in kWh/m²/yr up to the maximum";
}

// The worker's rasters are the synchronous computation's, value for value;
// its progress arrives on the GUI thread while the GUI's timers keep firing.
TEST(AppControllers, SolarJobEqualsTheSynchronousRunAndLeavesTheGuiLive)
{
  AppView view;
  ASSERT_TRUE(Open(view, Thematic));
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(view.Triangulator->GetOutputPort());
  solar->SetFacadesConnection(view.Extractor->GetOutputPort(1));
  solar->SetBuildingIndex(view.Building);
  solar->SetResolution(1.0);
  solar->Update();

  SolarJob job(
    view.Triangulator->GetOutput(), view.Extractor->GetFacadeTable(), view.Building, 1.0);
  int progress = 0, ticks = 0;
  bool onGuiThread = true;
  // A receiver on the GUI thread (the job) gets the signal queued, as the window's dialog does.
  QObject::connect(&job, &SolarJob::Progress, &job, [&](double) {
    ++progress;
    onGuiThread = onGuiThread && QThread::currentThread() == qApp->thread();
  });
  QTimer tick;
  tick.setInterval(1);
  QObject::connect(&tick, &QTimer::timeout, [&]() { ticks += job.IsRunning(); });
  QEventLoop wait;
  QObject::connect(&job, &SolarJob::Finished, &wait, &QEventLoop::quit);
  tick.start();
  job.Start();
  wait.exec();
  ASSERT_TRUE(job.Succeeded()) << job.Error().toStdString();
  EXPECT_FALSE(job.Cancelled());
  EXPECT_GT(progress, 0);
  EXPECT_TRUE(onGuiThread);
  EXPECT_GT(ticks, 0) << "the GUI thread ran its timers during the computation";
  EXPECT_EQ(job.GetSolar()->GetMaximum(), solar->GetMaximum());
  int compared = 0;
  for (vtkIdType r = 0; r < view.Extractor->GetFacadeTable()->GetNumberOfRows(); ++r)
  {
    const auto* a = solar->GetRasters()->GetRasterOfFacade(r);
    const auto* b = job.GetSolar()->GetRasters()->GetRasterOfFacade(r);
    ASSERT_EQ(a == nullptr, b == nullptr) << "facade " << r;
    if (!a)
      continue;
    ASSERT_EQ(a->Width, b->Width);
    ASSERT_EQ(a->Height, b->Height);
    for (std::size_t i = 0; i < a->Values.size(); ++i)
      ASSERT_TRUE(
        a->Values[i] == b->Values[i] || (std::isnan(a->Values[i]) && std::isnan(b->Values[i])))
        << "facade " << r << " value " << i;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

// Cancel after the first progress stops the run before its end and keeps
// nothing; a job destroyed while running cancels and waits for itself.
TEST(AppControllers, SolarJobCancelStopsIt)
{
  AppView view;
  ASSERT_TRUE(Open(view, Thematic));
  SolarJob job(
    view.Triangulator->GetOutput(), view.Extractor->GetFacadeTable(), view.Building, 0.25);
  double last = 0;
  QObject::connect(&job, &SolarJob::Progress, &job, [&](double fraction) {
    last = fraction;
    job.Cancel();
  });
  QEventLoop wait;
  QObject::connect(&job, &SolarJob::Finished, &wait, &QEventLoop::quit);
  job.Start();
  wait.exec();
  EXPECT_TRUE(job.Cancelled());
  EXPECT_FALSE(job.Succeeded());
  EXPECT_LT(last, 1.0);
  EXPECT_EQ(job.GetSolar()->GetMaximum(), 0.0) << "an aborted run keeps nothing";
  {
    SolarJob running(
      view.Triangulator->GetOutput(), view.Extractor->GetFacadeTable(), view.Building, 0.25);
    running.Start();
  } // the destructor cancels and waits: no worker outlives its job
}

// The tree of a shipped file's building; hide, isolate and show all change
// what the detail view draws; identify fills the panel.
TEST(AppControllers, ObjectTreeHideIsolateAndIdentify)
{
  AppView view;
  ASSERT_TRUE(Open(view, "CityGML_v2.gml"));
  QTreeWidget tree;
  IdentifyPanel panel;
  ObjectController objects(view);
  objects.Attach(&tree, &panel);
  int changes = 0;
  objects.VisibilityChanged = [&changes]() { ++changes; };
  vtkSmartPointer<vtkPolyData> all =
    AppCells::CellsWith(view.Triangulator->GetOutput(), "BuildingIndex", view.Building, false);
  view.SelectedMapper->SetInputData(all);
  objects.ShowBuilding(all);
  ASSERT_EQ(tree.topLevelItemCount(), 1);
  EXPECT_TRUE(tree.topLevelItem(0)->text(0).startsWith("Building "));
  // The first surface node and its cells.
  const auto& nodes = objects.GetObjects()->GetNodes();
  int surface = -1;
  for (int n = 0; n < static_cast<int>(nodes.size()) && surface < 0; ++n)
    if (nodes[n].Kind == vtkCityObjectTree::Surface)
      surface = n;
  ASSERT_GE(surface, 0);
  const vtkIdType total = all->GetNumberOfCells();
  const vtkIdType its = AppCells::SurfacesWhere(
    view.Triangulator->GetOutput(), view.Building, [&](const std::string& id) {
      return id == nodes[surface].Id;
    })->GetNumberOfCells();
  ASSERT_GT(its, 0);
  objects.HideObject(surface);
  EXPECT_TRUE(objects.IsFiltered());
  EXPECT_EQ(view.SelectedMapper->GetInput()->GetNumberOfCells(), total - its);
  objects.IsolateObject(surface);
  EXPECT_TRUE(objects.IsIsolated());
  EXPECT_FALSE(view.NeighbourActor->GetVisibility()) << "isolated: no neighbours";
  EXPECT_EQ(view.SelectedMapper->GetInput()->GetNumberOfCells(), 0) << "isolated and hidden";
  objects.ShowAllObjects();
  EXPECT_FALSE(objects.IsFiltered());
  EXPECT_TRUE(view.NeighbourActor->GetVisibility());
  EXPECT_EQ(view.SelectedMapper->GetInput()->GetNumberOfCells(), total);
  EXPECT_EQ(changes, 3);

  EXPECT_TRUE(objects.SelectObject(surface));
  EXPECT_TRUE(objects.GetHighlightActor()->GetVisibility());
  const QString selected = panel.ValueOf("gml:id");
  EXPECT_FALSE(selected.isEmpty()) << "the selected surface in the panel";
  // Identify at a point of that surface: the same surface.
  vtkPolyData* lit =
    vtkPolyData::SafeDownCast(objects.GetHighlightActor()->GetMapper()->GetInput());
  ASSERT_TRUE(lit && lit->GetNumberOfCells() > 0);
  double centre[3] = { 0, 0, 0 }, p[3];
  for (vtkIdType k = 0; k < 3; ++k)
  {
    lit->GetPoint(lit->GetCell(0)->GetPointId(k), p);
    for (int c = 0; c < 3; ++c)
      centre[c] += p[c] / 3;
  }
  panel.ClearSurface();
  objects.Identify(centre, view.Building);
  EXPECT_EQ(panel.ValueOf("gml:id"), selected);
  const double far[3] = { 1e7, 1e7, 1e7 };
  objects.Identify(far);
  EXPECT_TRUE(panel.ValueOf("gml:id").isEmpty()) << "nothing there: cleared";
}

// A flight ends at its target and adds one history entry; a step back flies
// to the previous one and adds none; a bookmark restores its camera.
TEST(AppControllers, FlightsHistoryAndBookmarks)
{
  AppView view;
  FlightController flights(view);
  flights.Attach();
  vtkCamera* camera = view.DetailRenderer->GetActiveCamera();
  auto pose = [](double x) {
    vtkPanoramaNavigation::Pose p;
    p.Position = { { x, -20, 5 } };
    p.FocalPoint = { { x, 0, 5 } };
    p.ViewUp = { { 0, 0, 1 } };
    return p;
  };
  auto fly = [&](const vtkPanoramaNavigation::Pose& p) {
    flights.FlyTo(p, 40);
    EXPECT_TRUE(flights.IsAnimating());
    for (int i = 0; i < 500 && flights.IsAnimating(); ++i)
      QTest::qWait(10);
    ASSERT_FALSE(flights.IsAnimating());
  };
  fly(pose(0));
  fly(pose(30));
  EXPECT_NEAR(camera->GetPosition()[0], 30, 1e-9);
  EXPECT_EQ(flights.GetHistory()->GetNumberOfEntries(), 2);
  ASSERT_TRUE(flights.StepHistory(true));
  for (int i = 0; i < 500 && flights.IsAnimating(); ++i)
    QTest::qWait(10);
  EXPECT_NEAR(camera->GetPosition()[0], 0, 1e-9);
  EXPECT_EQ(flights.GetHistory()->GetNumberOfEntries(), 2) << "a step is no new entry";
  EXPECT_FALSE(flights.StepHistory(true)) << "at the oldest";

  flights.AddBookmark("here");
  vtkPanoramaNavigation::Apply(pose(50), camera);
  EXPECT_FALSE(flights.GoToBookmark("elsewhere"));
  ASSERT_TRUE(flights.GoToBookmark("here", false));
  EXPECT_NEAR(camera->GetPosition()[0], 0, 1e-9);

  // The sketch's outline: connected, from the first to the last pixel, at most 12 segments.
  std::vector<std::array<double, 2>> pixels;
  for (int i = 0; i < 40; ++i)
    pixels.push_back({ { 2.0 * i, 100.0 + i } });
  const auto outline = FlightController::SketchOutline(pixels);
  ASSERT_FALSE(outline.empty());
  EXPECT_LE(outline.size(), 12u);
  EXPECT_EQ(outline.front()[0], 0.0);
  EXPECT_EQ(outline.back()[2], 78.0);
  for (std::size_t i = 1; i < outline.size(); ++i)
    EXPECT_EQ(outline[i][0], outline[i - 1][2]);
}

namespace
{
QAction* ActionNamed(QMenuBar* bar, const QString& menu, const QString& text)
{
  for (QAction* m : bar->actions())
    if (m->text() == menu && m->menu())
      for (QAction* a : m->menu()->actions())
        if (a->text() == text)
          return a;
  return nullptr;
}
}

// Every entry is a signal with the right value; the modes are one group;
// the history entries start disabled; Go to lists the bookmarks asked for.
TEST(AppControllers, MenusEmitWhatTheirEntriesSay)
{
  QMainWindow window;
  MenuController menus(&window, vtkPanoramaStylization::Edges);
  QMenuBar* bar = window.menuBar();
  std::vector<AppEnums::ShownViews> views;
  QObject::connect(&menus, &MenuController::ShowViewsRequested,
    [&views](AppEnums::ShownViews v) { views.push_back(v); });
  ActionNamed(bar, "&View", "Maximise &overview")->trigger();
  ActionNamed(bar, "&View", "Maximise &detail view")->trigger();
  ActionNamed(bar, "&View", "&Both views")->trigger();
  EXPECT_EQ(views,
    (std::vector<AppEnums::ShownViews>{
      AppEnums::ShownViews::Overview, AppEnums::ShownViews::Detail, AppEnums::ShownViews::Both }));
  std::vector<double> from;
  QObject::connect(
    &menus, &MenuController::ViewFromRequested, [&from](double azimuth, double elevation) {
      from = { azimuth, elevation };
    });
  ActionNamed(bar, "&View", "From the &north")->trigger();
  EXPECT_EQ(from, (std::vector<double>{ 90, 20 }));
  EXPECT_TRUE(menus.GetStyleActions()[vtkPanoramaStylization::Edges]->isChecked());
  // Quit closes every window of the process (the city window too), Close this one.
  QMainWindow other;
  other.show();
  window.show();
  ActionNamed(bar, "&File", "&Close window")->trigger();
  EXPECT_FALSE(window.isVisible());
  EXPECT_TRUE(other.isVisible());
  window.show();
  ActionNamed(bar, "&File", "&Quit")->trigger();
  EXPECT_FALSE(other.isVisible()) << "Quit left another window open";
  EXPECT_FALSE(window.isVisible());

  std::vector<AppEnums::Mode> modes;
  QObject::connect(
    &menus, &MenuController::ModeRequested, [&modes](AppEnums::Mode m) { modes.push_back(m); });
  QAction* measure = menus.GetModeAction(AppEnums::Measure);
  EXPECT_EQ(measure->shortcut(), QKeySequence("4"));
  measure->trigger();
  EXPECT_EQ(modes, std::vector<AppEnums::Mode>{ AppEnums::Measure });
  menus.ShowMode(AppEnums::HoverCam);
  for (int m = 0; m < AppEnums::NumberOfModes; ++m)
    EXPECT_EQ(
      menus.GetModeAction(static_cast<AppEnums::Mode>(m))->isChecked(), m == AppEnums::HoverCam);
  EXPECT_FALSE(menus.GetBackAction()->isEnabled());
  EXPECT_FALSE(menus.GetForwardAction()->isEnabled());

  menus.BookmarkNames = []() { return QStringList{ "start", "roof" }; };
  QAction* goTo = ActionNamed(bar, "&Bookmarks", "&Go to");
  ASSERT_TRUE(goTo && goTo->menu());
  emit goTo->menu()->aboutToShow();
  ASSERT_EQ(goTo->menu()->actions().size(), 2);
  QString asked;
  QObject::connect(
    &menus, &MenuController::BookmarkRequested, [&asked](const QString& n) { asked = n; });
  goTo->menu()->actions()[1]->trigger();
  EXPECT_EQ(asked.toStdString(), "roof");
  // Rename and Delete offer the bookmarks but "start" (each opening's own view).
  QString renamed, deleted;
  QObject::connect(&menus, &MenuController::RenameBookmarkRequested,
    [&renamed](const QString& n) { renamed = n; });
  QObject::connect(&menus, &MenuController::DeleteBookmarkRequested,
    [&deleted](const QString& n) { deleted = n; });
  for (const char* entry : { "&Rename", "&Delete" })
  {
    QAction* sub = ActionNamed(bar, "&Bookmarks", entry);
    ASSERT_TRUE(sub && sub->menu()) << entry;
    emit sub->menu()->aboutToShow();
    ASSERT_EQ(sub->menu()->actions().size(), 1) << entry;
    EXPECT_EQ(sub->menu()->actions()[0]->text().toStdString(), "roof");
    sub->menu()->actions()[0]->trigger();
  }
  EXPECT_EQ(renamed.toStdString(), "roof");
  EXPECT_EQ(deleted.toStdString(), "roof");
  EXPECT_EQ(ActionNamed(bar, "&Help", "&Keyboard and mouse")->shortcut(),
    QKeySequence(QKeySequence::HelpContents));
}

// The command line: every option, Qt's own, and each error as one line.
TEST(AppControllers, CommandLineOptionsAndErrors)
{
  auto parse = [](std::vector<std::string> args, AppOptions& o, std::string& error) {
    args.insert(args.begin(), "UrbanLens");
    return ParseAppOptions(args, o, error);
  };
  AppOptions o;
  std::string error;
  ASSERT_TRUE(parse({ "city.gml", "--building", "B1", "--lod", "2", "--crs", "EPSG:25832",
                      "--screenshot", "out.png", "--bookmarks", "b.json", "-platform", "offscreen",
                      "--fps-benchmark", "--append-markdown", "fps.md" },
    o, error))
    << error;
  EXPECT_EQ(o.File, "city.gml");
  EXPECT_EQ(o.Building, "B1");
  EXPECT_EQ(o.Lod, 2);
  EXPECT_EQ(o.Crs, "EPSG:25832");
  EXPECT_EQ(o.Screenshot, "out.png");
  EXPECT_EQ(o.Bookmarks, "b.json");
  EXPECT_TRUE(o.Fps);
  EXPECT_EQ(o.FpsMarkdown, "fps.md");
  EXPECT_FALSE(o.City);
  EXPECT_FALSE(o.Help);
  AppOptions c;
  ASSERT_TRUE(parse({ "c.json", "--city", "--focus", "A", "--focus", "B", "-h" }, c, error));
  EXPECT_TRUE(c.City);
  EXPECT_TRUE(c.Help);
  EXPECT_EQ(c.Focus, (std::vector<std::string>{ "A", "B" }));
  EXPECT_EQ(c.Lod, -1) << "the default";

  const std::pair<std::vector<std::string>, std::string> bad[] = {
    { { "--no-such-option" }, "unexpected argument '--no-such-option'" },
    { { "a.gml", "b.gml" }, "unexpected argument 'b.gml'" },
    { { "a.gml", "--lod" }, "--lod needs a value" },
    { { "a.gml", "--lod", "5" }, "--lod must be 0, 1, 2, 3 or 4, not '5'" },
    { { "a.gml", "--lod", "12" }, "--lod must be 0, 1, 2, 3 or 4, not '12'" },
    { { "a.gml", "--focus", "A" }, "--focus needs --city" },
  };
  for (const auto& b : bad)
  {
    AppOptions x;
    error.clear();
    EXPECT_FALSE(parse(b.first, x, error)) << b.second;
    EXPECT_EQ(error, b.second);
  }
  AppOptions x;
  EXPECT_FALSE(parse({ "a.gml", "--crs", "EPSG:99999999" }, x, error));
  EXPECT_EQ(error.rfind("--crs 'EPSG:99999999' is not a CRS PROJ knows", 0), 0u) << error;

  const std::string help = AppHelp();
  EXPECT_EQ(help.rfind("usage: UrbanLens", 0), 0u);
  for (const char* option :
    { "--building ID", "--lod 0-4", "--crs EPSG:N", "--screenshot OUT.png", "--bookmarks FILE",
      "--fps-benchmark", "--append-markdown FILE", "--city", "--focus ID", "-h, --help" })
    EXPECT_NE(help.find(option), std::string::npos) << option;
  EXPECT_EQ(help.find("platform"), std::string::npos) << "Qt's options are not listed";
}
