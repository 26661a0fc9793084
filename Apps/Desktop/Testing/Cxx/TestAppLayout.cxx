// SPDX-License-Identifier: BSD-3-Clause
// The main window's layout (issue 27 item 15), each test on a window of its
// own at the size it needs: Identify values, Home in the maximised overview,
// the docks at 800x600 and 1366x768, labels kept inside the overview, the
// legend beside its colour bar and following the building, the empty
// overview. Part of TestUrbanLensApp (its main() makes the QApplication).
#include "IdentifyPanel.h"
#include "MainWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCoordinate.h"
#include "vtkFacadeExtractor.h"
#include "vtkPanoramaDisplayPass.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaViewport.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"
#include "vtkScalarBarActor.h"
#include "vtkScalarsToColors.h"
#include "vtkSolarExposure.h"
#include "vtkTable.h"
#include "vtkTextActor.h"

#include <QAbstractButton>
#include <QAbstractItemView>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QImage>
#include <QMainWindow>
#include <QMenuBar>
#include <QMouseEvent>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QTabBar>
#include <QTest>
#include <QTreeWidgetItemIterator>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace
{
QString Data(const char* name)
{
  return QString(URBANLENS_DATA_DIR) + "/" + name;
}

// The Berlin courtyard building: two rings in five rows, the longest ids
// and ring labels of the shared files (the Reichstag's stand-in: the
// Berlin tile with BLDG_1140001 is not among them).
const char* const Courtyard = "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b";

std::unique_ptr<MainWindow> NewWindow(int width, int height)
{
  std::unique_ptr<MainWindow> w(new MainWindow);
  w->resize(width, height);
  w->show();
  EXPECT_TRUE(QTest::qWaitForWindowExposed(w.get()));
  QApplication::processEvents();
  return w;
}

void Settle(MainWindow& w)
{
  for (int i = 0; i < 5; ++i)
  {
    QApplication::processEvents();
    QTest::qWait(20);
  }
  w.RenderAll();
  QApplication::processEvents();
}

QAction* ActionNamed(QMainWindow& w, const QString& text)
{
  for (QAction* a : w.findChildren<QAction*>())
    if (QString(a->text()).remove('&') == text)
      return a;
  return nullptr;
}

// The overview's renderer holding `prop` (the label layer, the legend's strip).
vtkRenderer* RendererWith(MainWindow& w, vtkProp* prop)
{
  vtkRendererCollection* all = w.GetOverviewWidget()->renderWindow()->GetRenderers();
  all->InitTraversal();
  while (vtkRenderer* r = all->GetNextItem())
    if (r->HasViewProp(prop))
      return r;
  return nullptr;
}

void Click(QWidget* w, QPoint p)
{
  for (auto type : { QEvent::MouseButtonPress, QEvent::MouseButtonRelease })
  {
    QMouseEvent e(type, p, w->mapToGlobal(p), Qt::LeftButton,
      type == QEvent::MouseButtonPress ? Qt::LeftButton : Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(w, &e);
  }
}

// Every label shown on the overview lies inside the panorama's part of it
// (left of the legend's strip); the offending ones described in `bad`.
int LabelsOutside(MainWindow& w, std::vector<vtkTextActor*> labels, std::string& bad)
{
  const int* size = w.GetPanoramaPass()->GetViewport()->GetViewportSize();
  int outside = 0;
  for (vtkTextActor* t : labels)
  {
    if (!t || !t->GetVisibility())
      continue;
    vtkRenderer* layer = RendererWith(w, t);
    if (!layer)
      continue;
    double b[4];
    // The text's box is relative to the label's display position.
    t->GetBoundingBox(layer, b);
    const double* at = t->GetPositionCoordinate()->GetValue();
    b[0] += at[0];
    b[1] += at[0];
    b[2] += at[1];
    b[3] += at[1];
    if (b[0] < 0 || b[2] < 0 || b[1] > size[0] || b[3] > size[1])
    {
      ++outside;
      bad += std::string(" '") + t->GetInput() + "' at x " + std::to_string(b[0]) + ".." +
        std::to_string(b[1]) + " y " + std::to_string(b[2]) + ".." + std::to_string(b[3]) + " of " +
        std::to_string(size[0]) + " x " + std::to_string(size[1]) + ";";
    }
  }
  return outside;
}

// Qt's composite widgets lay out their own parts; the app's are checked.
bool OwnParts(QWidget* w)
{
  return qobject_cast<QAbstractSpinBox*>(w) || qobject_cast<QComboBox*>(w) ||
    qobject_cast<QAbstractButton*>(w) || qobject_cast<QAbstractItemView*>(w) ||
    qobject_cast<QScrollBar*>(w) || qobject_cast<QTabBar*>(w) || qobject_cast<QMenuBar*>(w) ||
    qobject_cast<QVTKOpenGLNativeWidget*>(w);
}

QString Name(QWidget* w)
{
  QString name = w->metaObject()->className();
  if (!w->objectName().isEmpty())
    name += " " + w->objectName();
  if (auto* b = qobject_cast<QAbstractButton*>(w))
    name += " '" + b->text() + "'";
  if (auto* d = qobject_cast<QDockWidget*>(w))
    name += " '" + d->windowTitle() + "'";
  return name;
}

// Under `w`: each visible child inside its parent (inside a scroll area's
// viewport: reachable by its scroll bars) and no two visible siblings
// overlapping.
void CheckLayout(QWidget* w, QStringList& problems)
{
  if (OwnParts(w))
    return;
  std::vector<QWidget*> children;
  for (QObject* o : w->children())
  {
    auto* c = qobject_cast<QWidget*>(o);
    if (!c || !c->isVisible() || c->isWindow())
      continue;
    // A dock tabbed behind another is parked out of the window by Qt.
    auto* dock = qobject_cast<QDockWidget*>(c);
    auto* main = qobject_cast<QMainWindow*>(w);
    if (dock && main && !main->tabifiedDockWidgets(dock).isEmpty() &&
      !w->rect().intersects(c->geometry()))
      continue;
    children.push_back(c);
  }
  auto* area = w->parentWidget() ? qobject_cast<QScrollArea*>(w->parentWidget()) : nullptr;
  const bool viewport = area && area->viewport() == w;
  for (QWidget* c : children)
  {
    const QRect g = c->geometry();
    if (viewport)
    {
      if (g.height() > w->height() + area->verticalScrollBar()->maximum() ||
        g.width() > w->width() + area->horizontalScrollBar()->maximum())
        problems << Name(c) + " beyond the scroll range of " + Name(area);
    }
    else if (!w->rect().contains(g))
      problems << QString("%1 (%2,%3 %4x%5) outside %6 (%7x%8)")
                    .arg(Name(c))
                    .arg(g.x())
                    .arg(g.y())
                    .arg(g.width())
                    .arg(g.height())
                    .arg(Name(w))
                    .arg(w->width())
                    .arg(w->height());
  }
  for (std::size_t i = 0; i < children.size(); ++i)
    for (std::size_t j = i + 1; j < children.size(); ++j)
      if (children[i]->geometry().intersects(children[j]->geometry()))
        problems << Name(children[i]) + " overlaps " + Name(children[j]) + " in " + Name(w);
  for (QWidget* c : children)
    CheckLayout(c, problems);
}

// The solar exposure's maximum of building `index` of `file`, straight
// from the modules (the app's oracle).
double SolarMaximum(const QString& file, int index)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.toStdString().c_str());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  triangulator->Update();
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(triangulator->GetOutputPort());
  solar->SetFacadesConnection(extractor->GetOutputPort(1));
  solar->SetBuildingIndex(index);
  solar->SetResolution(1.0);
  return solar->UpdatePiece(0, 1, 0) ? solar->GetMaximum() : -1.0;
}
}

// Identify in the left dock: the property column is the user's to resize
// (and stays so on the next click), the value column keeps most of the
// width, long values are elided in the middle (ids differ at their ends)
// and every cell's tooltip holds its whole text.
TEST(AppLayout, IdentifyValuesElideInTheMiddleInAResizableColumn)
{
  auto w = NewWindow(1366, 768);
  ASSERT_TRUE(w->OpenFile(Data("berlin_open_data_sample_data.citygml"), Courtyard));
  Settle(*w);
  IdentifyPanel* panel = w->GetIdentifyPanel();
  for (QDockWidget* d : w->findChildren<QDockWidget*>())
    if (d->widget() == panel)
      d->raise();
  vtkTable* rig = w->GetNavigation()->GetRig();
  const double px = 0.5 *
    (rig->GetValueByName(0, "ViewportX0").ToDouble() +
      rig->GetValueByName(0, "ViewportX1").ToDouble());
  const double py = 0.5 *
    (rig->GetValueByName(0, "ViewportY0").ToDouble() +
      rig->GetValueByName(0, "ViewportY1").ToDouble());
  double p[3], n[3];
  ASSERT_TRUE(w->GetNavigation()->Pick(px, py, p, n));
  w->Identify(p, rig->GetValueByName(0, "BuildingIndex").ToInt());
  Settle(*w);
  const QString id = panel->ValueOf("gml:id");
  ASSERT_TRUE(id.startsWith("DEB_LOD2_UUID_c35a998b")) << id.toStdString();
  EXPECT_EQ(panel->textElideMode(), Qt::ElideMiddle);
  EXPECT_EQ(panel->header()->sectionResizeMode(0), QHeaderView::Interactive)
    << "the property column can be resized";
  const int width = panel->viewport()->width();
  int cells = 0;
  for (QTreeWidgetItemIterator it(panel); *it; ++it)
  {
    QTreeWidgetItem* item = *it;
    for (int c = 0; c < 2; ++c)
      if (!item->text(c).isEmpty())
      {
        ++cells;
        EXPECT_EQ(item->toolTip(c).toStdString(), item->text(c).toStdString())
          << "column " << c << " of row " << item->text(0).toStdString();
      }
    if (item->text(0) == "gml:id")
      EXPECT_GE(
        panel->visualItemRect(item).right() - panel->header()->sectionPosition(1), 0.45 * width)
        << "the value column keeps at least 45 % of the " << width << " px";
  }
  EXPECT_GT(cells, 15);
  panel->header()->resizeSection(0, 77);
  w->Identify(p, rig->GetValueByName(0, "BuildingIndex").ToInt());
  EXPECT_EQ(panel->header()->sectionSize(0), 77) << "the user's width stays on the next click";
}

// Maximise overview, then Home: whatever the overview's zoom and pan were
// and whatever its new size, the whole panorama lies in the overview, and
// fills it in one direction.
TEST(AppLayout, HomeFitsTheWholePanoramaIntoTheMaximisedOverview)
{
  auto w = NewWindow(1366, 768);
  w->SetPanoramaLayout(vtkMCOPCameraRig::Rows);
  ASSERT_TRUE(w->OpenFile(Data("berlin_open_data_sample_data.citygml"), Courtyard));
  Settle(*w);
  // Another panorama of the same building, of another size (the Panorama
  // panel's size): the start view's centre is of the first one.
  QSpinBox* sizeBox = nullptr;
  for (QSpinBox* b : w->findChildren<QSpinBox*>())
    if (b->value() == 2048)
      sizeBox = b;
  ASSERT_TRUE(sizeBox);
  sizeBox->setValue(1024);
  emit sizeBox->editingFinished();
  Settle(*w);
  ASSERT_EQ(w->GetPanoramaPass()->GetWidth(), 1024);
  vtkPanoramaPass* pass = w->GetPanoramaPass();
  pass->SetDisplayZoom(3.0);
  pass->SetDisplayCenter(0.1 * pass->GetWidth(), 0.8 * pass->GetHeight());
  Settle(*w);
  QAction* maximise = ActionNamed(*w, "Maximise overview");
  QAction* home = ActionNamed(*w, "Reset view");
  ASSERT_TRUE(maximise && home);
  maximise->trigger();
  Settle(*w);
  ASSERT_FALSE(w->GetDetailWidget()->isVisible());
  w->grab().save(QString(URBANLENS_TEMP_DIR) + "/AppLayout-maximised.png");
  home->trigger();
  Settle(*w);
  w->grab().save(QString(URBANLENS_TEMP_DIR) + "/AppLayout-maximised-home.png");
  vtkPanoramaViewport* v = pass->GetViewport();
  const int* size = v->GetViewportSize();
  EXPECT_EQ(size[1], w->GetOverviewWidget()->renderWindow()->GetSize()[1])
    << "the overview's mapping is that of its size now";
  EXPECT_GT(size[1], 500) << "maximised";
  double x0, y0, x1, y1;
  ASSERT_TRUE(v->PanoramaToDisplay(0, 0, x0, y0));
  ASSERT_TRUE(v->PanoramaToDisplay(pass->GetWidth(), pass->GetHeight(), x1, y1));
  EXPECT_GE(x0, -0.5);
  EXPECT_GE(y0, -0.5);
  EXPECT_LE(x1, size[0] + 0.5);
  EXPECT_LE(y1, size[1] + 0.5);
  EXPECT_TRUE(std::fabs((x1 - x0) - size[0]) < 1.5 || std::fabs((y1 - y0) - size[1]) < 1.5)
    << "fits: " << x1 - x0 << " x " << y1 - y0 << " in " << size[0] << " x " << size[1];
  ActionNamed(*w, "Both views")->trigger();
}

// At 800x600 and 1366x768 the window takes that size (its minimum fits)
// and nothing in it is clipped or overlaps: every visible widget lies
// inside its parent (long panels scroll) and no two siblings overlap; the
// Solar exposure button can be reached whole.
TEST(AppLayout, NoOverlapNorClippingAt800x600And1366x768)
{
  auto w = NewWindow(1366, 768);
  ASSERT_TRUE(w->OpenFile(Data("berlin_open_data_sample_data.citygml")));
  for (const QSize size : { QSize(1366, 768), QSize(800, 600) })
  {
    w->resize(size);
    Settle(*w);
    EXPECT_EQ(w->size().width(), size.width());
    EXPECT_EQ(w->size().height(), size.height())
      << "the window's minimum height is " << w->minimumSizeHint().height();
    QStringList problems;
    CheckLayout(w.get(), problems);
    EXPECT_TRUE(problems.isEmpty()) << "at " << size.width() << "x" << size.height() << ":\n"
                                    << problems.join("\n").toStdString();
    QPushButton* solar = nullptr;
    for (QPushButton* b : w->findChildren<QPushButton*>())
      if (b->text() == "Solar exposure")
        solar = b;
    ASSERT_TRUE(solar);
    ASSERT_TRUE(solar->isVisible());
    // Scrolled to, it is shown whole inside the window.
    for (QScrollArea* a : w->findChildren<QScrollArea*>())
      if (a->widget() && a->widget()->isAncestorOf(solar))
        a->ensureWidgetVisible(solar, 0, 0);
    Settle(*w);
    const QRect shown(solar->mapTo(w.get(), QPoint(0, 0)), solar->size());
    EXPECT_TRUE(w->rect().contains(shown))
      << "the button at " << shown.y() << ".." << shown.bottom() << " of " << w->height();
    QWidget* clip = solar->parentWidget();
    while (clip && !qobject_cast<QScrollArea*>(clip->parentWidget()) && clip != w.get())
      clip = clip->parentWidget();
    if (clip && clip != w.get())
      EXPECT_TRUE(QRect(QPoint(0, 0), clip->size())
                    .contains(QRect(solar->mapTo(clip, QPoint(0, 0)), solar->size())))
        << "inside its scroll area's view";
  }
}

// The overview's labels (ring labels, a measurement's value) are shifted
// into the panorama's part of the view, at the fit and zoomed in at the
// panorama's corners, in rows and in one strip.
TEST(AppLayout, OverviewLabelsStayInsideTheView)
{
  auto w = NewWindow(1366, 768);
  w->SetFacadeNumbers(true); // more labels, by every edge
  struct Case
  {
    vtkMCOPCameraRig::Layouts Layout;
    bool Maximised;
    const char* Building;
  };
  // The file's first building in the window as it opens ("outer ring"
  // under its one row, at the bottom edge), the courtyard building in the
  // maximised overview (tall enough for its rows' ring labels).
  for (const Case& c : { Case{ vtkMCOPCameraRig::Rows, false, "BLDG_0003000e002837e8" },
         Case{ vtkMCOPCameraRig::Strip, true, Courtyard },
         Case{ vtkMCOPCameraRig::Rows, true, Courtyard } })
  {
    const auto layout = c.Layout;
    ActionNamed(*w, c.Maximised ? "Maximise overview" : "Both views")->trigger();
    w->SetPanoramaLayout(layout);
    ASSERT_TRUE(w->OpenFile(Data("berlin_open_data_sample_data.citygml"), c.Building));
    w->SetSnapPixels(0);
    Settle(*w);
    // A distance at the panorama's top right corner: its label above the middle.
    vtkTable* rig = w->GetNavigation()->GetRig();
    vtkIdType corner = 0;
    auto at = [rig](const char* c, vtkIdType r) { return rig->GetValueByName(r, c).ToDouble(); };
    for (vtkIdType r = 0; r < rig->GetNumberOfRows(); ++r)
      if (at("ViewportY1", r) > at("ViewportY1", corner) ||
        (at("ViewportY1", r) == at("ViewportY1", corner) &&
          at("ViewportX1", r) > at("ViewportX1", corner)))
        corner = r;
    w->SetMode(MainWindow::Measure);
    const double x1 = at("ViewportX1", corner), y1 = at("ViewportY1", corner);
    const double span = std::min(40.0, 0.8 * (x1 - at("ViewportX0", corner)));
    const double ym = 0.5 * (at("ViewportY0", corner) + y1);
    Click(w->GetOverviewWidget(), w->OverviewPointOf(x1 - span, ym));
    Click(w->GetOverviewWidget(), w->OverviewPointOf(x1 - 2, ym));
    w->SetMode(MainWindow::Navigate);
    ASSERT_EQ(w->GetDistances().size(), 1u);
    vtkPanoramaPass* pass = w->GetPanoramaPass();
    const double W = pass->GetWidth(), H = pass->GetHeight();
    struct View
    {
      double Zoom, X, Y;
    };
    int shown = 0, rings = 0;
    // Zoom -1: the measurement by an edge (X, Y: 0 left or bottom, 1 right or top).
    for (const View& view : { View{ 1, 0.5, 0.5 }, View{ 3, 0, 0 }, View{ 3, 1, 1 },
           View{ 3, 0, 1 }, View{ 3, 1, 0 }, View{ 6, 0.97, 0.97 }, View{ -1, 1, 0.5 },
           View{ -1, 0, 0.5 }, View{ -1, 0.5, 1 }, View{ -1, 0.5, 0 } })
    {
      if (view.Zoom > 0)
      {
        pass->SetDisplayZoom(view.Zoom);
        pass->SetDisplayCenter(view.X * W, view.Y * H);
        Settle(*w);
      }
      if (view.Zoom < 0)
      {
        // The measurement's middle 3 px inside one edge of the view, at zoom 2.
        const double* m = w->GetPanoramaPass()->GetDisplayPass()->GetMarkers()[0].data();
        const double mx = 0.5 * (m[0] + m[2]), my = 0.5 * (m[1] + m[3]);
        pass->SetDisplayZoom(2);
        Settle(*w);
        const int* vs = pass->GetViewport()->GetViewportSize();
        const double s = pass->GetViewport()->GetScale();
        const double ex = view.X == 0.5 ? 0 : (view.X - 0.5) * vs[0] - (view.X > 0.5 ? 3 : -3);
        const double ey = view.Y == 0.5 ? 0 : (view.Y - 0.5) * vs[1] - (view.Y > 0.5 ? 3 : -3);
        pass->SetDisplayCenter(mx - ex / s, my - ey / s);
        Settle(*w);
      }
      std::vector<vtkTextActor*> labels = w->GetLayoutLabels();
      labels.push_back(w->GetOverviewLabel(0));
      for (vtkTextActor* t : labels)
        shown += t && t->GetVisibility();
      rings += static_cast<int>(w->GetLayoutLabels().size());
      std::string bad;
      EXPECT_EQ(LabelsOutside(*w, labels, bad), 0)
        << (layout == vtkMCOPCameraRig::Rows ? "rows" : "strip") << " " << c.Building << ", zoom "
        << view.Zoom << " at (" << view.X << ", " << view.Y << "):" << bad;
    }
    EXPECT_GE(shown - rings, 5) << "the measurement's value shown at the fit and by each edge";
    if (c.Maximised && layout == vtkMCOPCameraRig::Rows)
      EXPECT_GT(rings, 20) << "ring labels and façade numbers shown";
    w->ClearMeasurements();
    pass->ResetDisplay();
  }
}

// The legend's numbers keep off its colour bar (each row of the bar one
// colour in the overview's pixels), and after switching building the
// legend and the greyed range say the new building's maximum.
TEST(AppLayout, LegendBesideItsBarAndOfTheShownBuilding)
{
  auto w = NewWindow(1366, 768);
  const QString file = Data("3880_5819.gml");
  ASSERT_TRUE(w->OpenFile(file));
  ASSERT_TRUE(w->ComputeSolar(1.0));
  w->SetColoring(MainWindow::ThematicColors, MainWindow::SurfaceColors);
  Settle(*w);
  vtkScalarBarActor* legend = w->GetOverviewLegend();
  vtkRenderer* strip = RendererWith(*w, legend);
  ASSERT_TRUE(strip && legend->GetVisibility());
  int bar[4];
  legend->GetScalarBarRect(bar, strip);
  const int* origin = strip->GetOrigin();
  w->GetOverviewWidget()->makeCurrent();
  const QImage shot =
    w->GetOverviewWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  shot.save(QString(URBANLENS_TEMP_DIR) + "/AppLayout-legend.png");
  const int height = shot.height();
  ASSERT_GT(bar[2], 4);
  ASSERT_GT(bar[3], 40);
  int rows = 0, mixed = 0;
  for (int y = bar[1] + 1; y < bar[1] + bar[3] - 1; ++y)
  {
    const int qy = height - 1 - (origin[1] + y);
    const QRgb first = shot.pixel(origin[0] + bar[0] + 1, qy);
    bool uniform = true;
    for (int x = bar[0] + 1; x < bar[0] + bar[2] - 1; ++x)
    {
      const QRgb c = shot.pixel(origin[0] + x, qy);
      uniform = uniform && std::abs(qRed(c) - qRed(first)) <= 3 &&
        std::abs(qGreen(c) - qGreen(first)) <= 3 && std::abs(qBlue(c) - qBlue(first)) <= 3;
    }
    ++rows;
    mixed += !uniform;
  }
  EXPECT_GT(rows, 40);
  EXPECT_EQ(mixed, 0) << "of " << rows << " rows of the colour bar, drawn over by its numbers";

  const double first = SolarMaximum(file, 0), second = SolarMaximum(file, 1);
  ASSERT_GT(first, 100);
  ASSERT_GT(second, 100);
  ASSERT_GT(std::fabs(first - second), 1.0) << "the two buildings' maxima differ";
  double range[2];
  w->GetThematicRange(range);
  EXPECT_NEAR(range[1], first, 1e-6 * first);
  ASSERT_TRUE(w->SelectBuilding(1));
  Settle(*w);
  w->GetThematicRange(range);
  EXPECT_NEAR(range[1], second, 1e-6 * second) << "the legend of the building shown";
  EXPECT_NEAR(legend->GetLookupTable()->GetRange()[1], second, 1e-6 * second);
  auto* maximum = w->findChild<QDoubleSpinBox*>("ThematicMaximum");
  ASSERT_TRUE(maximum);
  EXPECT_FALSE(maximum->isEnabled()) << "greyed: automatic";
  EXPECT_NEAR(maximum->value(), second, 0.006);
  // And back: the first building's again.
  ASSERT_TRUE(w->SelectBuilding(0));
  w->GetThematicRange(range);
  EXPECT_NEAR(range[1], first, 1e-6 * first);
  EXPECT_NEAR(maximum->value(), first, 0.006);
}

// Before a file is open the overview is not black: the panorama's
// background and a hint how to open one, gone once a file is shown.
TEST(AppLayout, EmptyOverviewHasABackgroundAndAHint)
{
  auto w = NewWindow(1366, 768);
  Settle(*w);
  w->GetOverviewWidget()->makeCurrent();
  const QImage empty =
    w->GetOverviewWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  ASSERT_FALSE(empty.isNull());
  long dark = 0, light = 0;
  for (int y = 0; y < empty.height(); y += 2)
    for (int x = 0; x < empty.width(); x += 2)
    {
      const int v = qGray(empty.pixel(x, y));
      dark += v < 100;
      light += v > 200;
    }
  const long all = static_cast<long>(empty.width() / 2) * (empty.height() / 2);
  EXPECT_GT(light, all * 9 / 10) << "a light background, not black";
  EXPECT_GT(dark, 20) << "a hint's text";
  vtkTextActor* hint = w->GetOverviewHint();
  EXPECT_TRUE(hint->GetVisibility());
  EXPECT_TRUE(QString(hint->GetInput()).contains("File > Open")) << "it says how to open a file";
  ASSERT_TRUE(w->OpenFile(Data("CityGML_v2.gml")));
  Settle(*w);
  EXPECT_FALSE(hint->GetVisibility()) << "no hint over a panorama";
}
