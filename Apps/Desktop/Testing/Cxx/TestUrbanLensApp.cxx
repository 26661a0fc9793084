// SPDX-License-Identifier: BSD-3-Clause
// The real desktop app under Xvfb, driven with Qt mouse events: click-to-
// navigate, HoverCam, sketched paths, measurement, bookmarks, and a
// screenshot regression of the main window.
#include "MainWindow.h"
#include "vtkMCOPCameraRig.h"

#include "CityWindow.h"
#include "ErrorReporter.h"
#include "HostileCorpus.h"
#include "IdentifyPanel.h"
#include "MenuController.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkBookmarkStore.h"
#include "vtkCamera.h"
#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkCellLocator.h"
#include "vtkCellPicker.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkDataArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPanoramaDisplayPass.h"
#include "vtkPanoramaNavigation.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaViewport.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkSolarExposure.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensCRS.h"
#include <cstring>

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCommand.h"
#include "vtkFacadeRasters.h"
#include "vtkInteractorObserver.h"
#include "vtkLookupTable.h"
#include "vtkMapper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTexture.h"
#include "vtkThematicColorMap.h"
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QHelpEvent>
#include <QImage>
#include <QInputDialog>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QProgressDialog>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTest>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QUrl>
#include <chrono>
#include <set>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sys/stat.h>

namespace
{
std::unique_ptr<MainWindow> Window;

void Send(QWidget* w, QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons buttons)
{
  QMouseEvent e(type, p, w->mapToGlobal(p), button, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

void WaitForFlight()
{
  // Generous: a flight's frames come slowly under the sanitizers.
  for (int i = 0; i < 1500 && Window->IsAnimating(); ++i)
    QTest::qWait(20);
  ASSERT_FALSE(Window->IsAnimating());
}

// Key shortcuts reach only the active window. Without a window manager
// (Xvfb) activateWindow() may not be granted in time under load, so Qt's
// own notion of the active window is set as well, and the wait is checked.
void ActivateWindow()
{
  Window->activateWindow();
  QApplication::setActiveWindow(Window.get());
  ASSERT_TRUE(QTest::qWaitForWindowActive(Window.get(), 20000));
}

// The panorama pixel the app picks for a Qt click at `p` in the overview.
bool PixelAt(QPoint p, double& px, double& py)
{
  const int h = Window->GetOverviewWidget()->renderWindow()->GetSize()[1];
  return Window->GetPanoramaPass()->DisplayToPanorama(p.x() + 0.5, h - 1 - p.y() + 0.5, px, py);
}

// Compares the whole window with a baseline PNG (URBANLENS_UPDATE_BASELINES=1
// rewrites it and skips the comparison, which would be of a shot with
// itself): mean absolute difference per channel below one level, and no
// more than 0.05 % of the pixels off by more than 8 levels (a mean alone
// misses a local change, e.g. a marker or a legend drawn wrong).
void ExpectWindowMatches(const char* name)
{
  // The same tab whatever earlier tests clicked (a click raises Identify).
  for (QDockWidget* dock : Window->findChildren<QDockWidget*>())
    if (dock->windowTitle() == "Measurements")
      dock->raise();
  QApplication::processEvents();
  QImage shot = Window->grab().toImage().convertToFormat(QImage::Format_RGB32);
  const QString baseline = QString(URBANLENS_BASELINE_DIR) + "/" + name + ".png";
  shot.save(QString(URBANLENS_TEMP_DIR) + "/" + name + ".png");
  if (std::getenv("URBANLENS_UPDATE_BASELINES"))
  {
    shot.save(baseline);
    GTEST_SKIP() << "baseline rewritten: " << baseline.toStdString();
  }
  QImage base = QImage(baseline).convertToFormat(QImage::Format_RGB32);
  ASSERT_FALSE(base.isNull()) << "missing baseline " << baseline.toStdString();
  ASSERT_EQ(base.size(), shot.size());
  double diff = 0;
  long off = 0;
  for (int y = 0; y < shot.height(); ++y)
    for (int x = 0; x < shot.width(); ++x)
    {
      const QRgb a = shot.pixel(x, y), b = base.pixel(x, y);
      const int dr = std::abs(qRed(a) - qRed(b)), dg = std::abs(qGreen(a) - qGreen(b)),
                db = std::abs(qBlue(a) - qBlue(b));
      diff += dr + dg + db;
      off += std::max({ dr, dg, db }) > 8;
    }
  const double pixels = static_cast<double>(shot.width()) * shot.height();
  EXPECT_LT(diff / (3.0 * pixels), 1.0) << "against " << baseline.toStdString();
  EXPECT_LE(off, 0.0005 * pixels) << off << " pixels off by more than 8 levels against "
                                  << baseline.toStdString();
}

// A left-button press at panorama pixel (x0, y) of the overview and a drag in
// `steps` moves along the row to x1 (button still down); the last point.
QPoint PressAndDragAlong(double x0, double x1, double y, int steps)
{
  QWidget* ov = Window->GetOverviewWidget();
  QPoint last = Window->OverviewPointOf(x0, y);
  Send(ov, QEvent::MouseButtonPress, last, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= steps; ++i)
  {
    last = Window->OverviewPointOf(x0 + (x1 - x0) * i / steps, y);
    Send(ov, QEvent::MouseMove, last, Qt::NoButton, Qt::LeftButton);
  }
  return last;
}

class App : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
    Window->SetMode(MainWindow::Navigate);
    // The measuring tests here compare with the G-buffer's own points:
    // snapping, which moves them, has its own tests (AppMeasure).
    Window->SetSnapPixels(0);
    QTest::qWait(50);
  }
  void TearDown() override { Window->SetSnapPixels(8); } // the default, for the tests after
  double Rig(const char* col, vtkIdType row, int comp = 0)
  {
    return vtkDataArray::SafeDownCast(Window->GetNavigation()->GetRig()->GetColumnByName(col))
      ->GetComponent(row, comp);
  }
};

TEST_F(App, ClickMovesTheDetailCameraToAnOrthogonalView)
{
  const int h = Window->GetPanoramaPass()->GetHeight();
  const double tx = 0.5 * (Rig("ViewportX0", 2) + Rig("ViewportX1", 2)), ty = h / 3.0;
  const QPoint q = Window->OverviewPointOf(tx, ty);
  double px, py;
  ASSERT_TRUE(PixelAt(q, px, py));
  QWidget* ov = Window->GetOverviewWidget();
  Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
  Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(Window->IsAnimating()) << "a short animated transition";
  WaitForFlight();
  double p[3], n[3];
  int cam;
  ASSERT_TRUE(Window->GetNavigation()->Pick(px, py, p, n, &cam));
  vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
  double f[3], dop[3];
  camera->GetFocalPoint(f);
  camera->GetDirectionOfProjection(dop);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_NEAR(f[k], p[k], 0.01) << "focal point = the pixel's G-buffer position";
    EXPECT_NEAR(dop[k], -n[k], 1e-6) << "looking against the façade normal";
  }
}

TEST_F(App, HoverCamKeepsTheDistanceAcrossACorner)
{
  Window->SetMode(MainWindow::HoverCam);
  QWidget* ov = Window->GetOverviewWidget();
  const double corner = Rig("ViewportX1", 1);
  const double y = Window->GetPanoramaPass()->GetHeight() * 0.3;
  std::vector<int> cams;
  for (double x = corner - 30; x <= corner + 30; x += 3)
  {
    const QPoint q = Window->OverviewPointOf(x, y);
    Send(ov, QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
    double px, py, p[3], n[3];
    int cam;
    if (!PixelAt(q, px, py) || !Window->GetNavigation()->Pick(px, py, p, n, &cam))
      continue;
    cams.push_back(cam);
    vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
    double pos[3];
    camera->GetPosition(pos);
    // The distance of the façade window's height (the same window for every façade).
    double f[3];
    camera->GetFocalPoint(f);
    EXPECT_NEAR(vtkPanoramaNavigation::Distance3D(pos, f),
      Window->GetNavigation()->HoverCamDistance(cams.front()), 1e-6);
  }
  ASSERT_GT(cams.size(), 10u);
  EXPECT_NE(cams.front(), cams.back()) << "the sweep crosses the corner";
}

// The settings box sets the share; hovering then frames the façade
// window's height in that share of the detail view, measured by projecting
// its top and bottom with the detail camera's own matrix.
TEST_F(App, HoverCamFramesTheFacadeAsTheSettingSays)
{
  auto* box = Window->findChild<QDoubleSpinBox*>("HoverCamFill");
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->value(), 67, 0.5) << "two thirds by default";
  EXPECT_NEAR(Window->GetHoverCamFill(), 2.0 / 3.0, 1e-9);
  Window->SetMode(MainWindow::HoverCam);
  QWidget* ov = Window->GetOverviewWidget();
  for (const double percent : { 60.0, 45.0 })
  {
    box->setValue(percent);
    EXPECT_NEAR(Window->GetHoverCamFill(), percent / 100.0, 1e-9);
    const double x = 0.5 * (Rig("ViewportX0", 1) + Rig("ViewportX1", 1));
    const QPoint q = Window->OverviewPointOf(x, Window->GetPanoramaPass()->GetHeight() * 0.3);
    Send(ov, QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
    double px, py, p[3], n[3];
    int cam;
    ASSERT_TRUE(PixelAt(q, px, py) && Window->GetNavigation()->Pick(px, py, p, n, &cam));
    vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
    const int* size = Window->GetDetailWidget()->renderWindow()->GetSize();
    const double aspect = static_cast<double>(size[0]) / size[1];
    const double h = Rig("WindowHeight", cam), zMid = Rig("FocalPoint", cam, 2);
    double ndc[2];
    for (int e = 0; e < 2; ++e)
    {
      const double world[4] = { p[0], p[1], zMid + (e ? 0.5 : -0.5) * h, 1 };
      double clip[4];
      camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1)->MultiplyPoint(world, clip);
      ndc[e] = clip[1] / clip[3];
    }
    EXPECT_NEAR((ndc[1] - ndc[0]) / 2.0, percent / 100.0, 0.005) << percent << " %";
  }
  Window->SetHoverCamFill(2.0 / 3.0);
}

// History: a standard view and a Navigate flight are entries, HoverCam
// moves are not; Alt+Left goes back, the toolbar's Forward comes back.
TEST_F(App, HistoryStepsThroughCompletedViewsOnly)
{
  auto pose = []() {
    return vtkPanoramaNavigation::FromCamera(Window->GetDetailRenderer()->GetActiveCamera());
  };
  auto expectAt = [](const vtkPanoramaNavigation::Pose& a, const vtkPanoramaNavigation::Pose& b,
                    const char* what) {
    EXPECT_LT(vtkPanoramaNavigation::Distance3D(a.Position.data(), b.Position.data()), 1e-6)
      << what;
    EXPECT_LT(vtkPanoramaNavigation::Distance3D(a.FocalPoint.data(), b.FocalPoint.data()), 1e-6)
      << what;
  };
  EXPECT_EQ(Window->GetHistory()->GetNumberOfEntries(), 1) << "the opening view";
  EXPECT_FALSE(Window->GetBackAction()->isEnabled());
  Window->ViewFrom(90, 20);
  const auto north = pose();
  const QPoint q = Window->OverviewPointOf(0.5 * (Rig("ViewportX0", 2) + Rig("ViewportX1", 2)),
    Window->GetPanoramaPass()->GetHeight() / 3.0);
  QWidget* ov = Window->GetOverviewWidget();
  Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
  Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  WaitForFlight();
  const auto facade = pose();
  EXPECT_EQ(Window->GetHistory()->GetNumberOfEntries(), 3);
  Window->SetMode(MainWindow::HoverCam);
  for (int dx = 0; dx < 30; dx += 5)
    Send(ov, QEvent::MouseMove, q + QPoint(dx, 0), Qt::NoButton, Qt::NoButton);
  EXPECT_EQ(Window->GetHistory()->GetNumberOfEntries(), 3) << "no entry per mouse move";
  Window->SetMode(MainWindow::Navigate);

  ActivateWindow();
  const auto start = Window->GetBookmarks()->Find("start");
  ASSERT_TRUE(start);
  // Back from where HoverCam left the camera: the entry before the current
  // one (the façade), i.e. north; then the opening view.
  QTest::keyClick(Window.get(), Qt::Key_Left, Qt::AltModifier);
  WaitForFlight();
  expectAt(pose(), north, "Alt+Left");
  QTest::keyClick(Window.get(), Qt::Key_Left, Qt::AltModifier);
  WaitForFlight();
  vtkPanoramaNavigation::Pose opening;
  opening.Position = start->Position;
  opening.FocalPoint = start->FocalPoint;
  expectAt(pose(), opening, "Alt+Left again: the opening view");
  EXPECT_EQ(Window->GetHistory()->GetCurrentIndex(), 0);
  EXPECT_FALSE(Window->GetBackAction()->isEnabled());
  auto* bar = Window->findChild<QToolBar*>("ModeToolBar");
  ASSERT_TRUE(bar);
  auto* forward = qobject_cast<QToolButton*>(bar->widgetForAction(Window->GetForwardAction()));
  ASSERT_TRUE(forward);
  QTest::mouseClick(forward, Qt::LeftButton);
  WaitForFlight();
  expectAt(pose(), north, "the toolbar's Forward");
  QTest::mouseClick(forward, Qt::LeftButton);
  WaitForFlight();
  expectAt(pose(), facade, "forward again");
  EXPECT_FALSE(Window->GetForwardAction()->isEnabled());
  EXPECT_EQ(Window->GetHistory()->GetNumberOfEntries(), 3) << "stepping adds no entries";
}

TEST_F(App, SketchedPathIsFlownThroughTheSketchedPoints)
{
  Window->SetMode(MainWindow::Sketch);
  QWidget* ov = Window->GetOverviewWidget();
  const double y = Window->GetPanoramaPass()->GetHeight() * 0.4;
  const double x0 = Rig("ViewportX0", 0) + 10, x1 = Rig("ViewportX1", 3) - 10;
  const QPoint last = PressAndDragAlong(x0, x1, y, 20);
  Send(ov, QEvent::MouseButtonRelease, last, Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(Window->IsAnimating());
  WaitForFlight();
  double px, py, p[3], n[3];
  ASSERT_TRUE(PixelAt(last, px, py));
  ASSERT_TRUE(Window->GetNavigation()->Pick(px, py, p, n));
  double f[3];
  Window->GetDetailRenderer()->GetActiveCamera()->GetFocalPoint(f);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(f[k], p[k], 0.01) << "the flight ends at the last sketched point";
}

TEST_F(App, DistanceMeasurementMatchesTheGBufferPoints)
{
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  const QPoint a = Window->OverviewPointOf(Rig("ViewportX0", 0) + 15, h * 0.2);
  const QPoint b = Window->OverviewPointOf(Rig("ViewportX0", 4) + 15, h * 0.6);
  for (QPoint q : { a, b })
  {
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  }
  ASSERT_FALSE(Window->GetDistances().empty());
  double pa[2], pb[2], A[3], B[3], n[3];
  ASSERT_TRUE(PixelAt(a, pa[0], pa[1]) && PixelAt(b, pb[0], pb[1]));
  ASSERT_TRUE(Window->GetNavigation()->Pick(pa[0], pa[1], A, n) &&
    Window->GetNavigation()->Pick(pb[0], pb[1], B, n));
  EXPECT_NEAR(Window->GetDistances().back(), vtkPanoramaNavigation::Distance3D(A, B), 1e-9);
}

TEST_F(App, MeasurementsAreDrawnInBothViews)
{
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  for (double x : { Rig("ViewportX0", 1) + 5, Rig("ViewportX0", 3) + 5 })
  {
    const QPoint q = Window->OverviewPointOf(x, h * 0.5);
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  }
  ASSERT_EQ(Window->GetDistances().size(), 1u);
  // The overview draws the segment over the panorama: pixels on its line turn red.
  QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  const QPoint mid =
    Window->OverviewPointOf(0.5 * (Rig("ViewportX0", 1) + Rig("ViewportX0", 3)) + 5, h * 0.5);
  int red = 0;
  for (int dy = -2; dy <= 2; ++dy)
  {
    const QRgb c = img.pixel(mid.x(), mid.y() + dy);
    red += qRed(c) > 180 && qGreen(c) < 80 && qBlue(c) < 80;
  }
  EXPECT_GT(red, 0) << "the measurement line is drawn on the overview";
}

TEST(AppDistrict, PickingABuildingInTheDetailViewSelectsIt)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  Window->SetMode(MainWindow::Navigate);
  vtkRenderer* ren = Window->GetDetailRenderer();
  // Look straight down at the district so that neighbours are visible.
  vtkCamera* cam = ren->GetActiveCamera();
  double b[6];
  ren->ComputeVisiblePropBounds(b);
  cam->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4]);
  cam->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[5] + 600);
  cam->SetViewUp(0, 1, 0);
  ren->ResetCameraClippingRange();
  Window->RenderAll();
  // Click at the display position of some other building's roof centre.
  QWidget* dw = Window->GetDetailWidget();
  const int before = Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  bool changed = false;
  for (int gx = 1; gx < 8 && !changed; ++gx)
    for (int gy = 1; gy < 8 && !changed; ++gy)
    {
      const QPoint q(dw->width() * gx / 8, dw->height() * gy / 8);
      Send(dw, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
      Send(dw, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
      changed =
        Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt() != before;
    }
  EXPECT_TRUE(changed) << "a click on another building selects it (and rebuilds its panorama)";
}

// Navigate on the Berlin block: clicks on façades spread over the overview.
// After each flight the ray through the middle of the detail view (the
// façade's clicked point) meets no opaque neighbour: the ones in front are
// see-through, and come back when the user orbits or changes mode.
TEST(AppDistrict, NavigateSeesThroughTheNeighboursInFront)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  Window->SetMode(MainWindow::Navigate);
  vtkTable* rig = Window->GetNavigation()->GetRig();
  const int selected = rig->GetValueByName(0, "BuildingIndex").ToInt();
  const vtkIdType cameras = rig->GetNumberOfRows();
  QWidget* ov = Window->GetOverviewWidget();
  QWidget* dw = Window->GetDetailWidget();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0);
  int clicks = 0, seeThrough = 0;
  for (vtkIdType c = 0; c < cameras; c += std::max<vtkIdType>(1, cameras / 12))
  {
    const double x0 = rig->GetValueByName(c, "ViewportX0").ToDouble(),
                 x1 = rig->GetValueByName(c, "ViewportX1").ToDouble();
    if (x1 - x0 < 6)
      continue;
    const double y = Window->GetPanoramaPass()->GetHeight() * 0.15;
    const QPoint q = Window->OverviewPointOf(0.5 * (x0 + x1), y);
    double px, py, p[3], n[3];
    if (!PixelAt(q, px, py) || !Window->GetNavigation()->Pick(px, py, p, n))
      continue;
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
    WaitForFlight();
    ++clicks;
    seeThrough += !Window->GetSeeThroughNeighbours().empty();
    const int* size = Window->GetDetailWidget()->renderWindow()->GetSize();
    ASSERT_TRUE(picker->Pick(size[0] / 2.0, size[1] / 2.0, 0, Window->GetDetailRenderer()));
    ASSERT_TRUE(picker->GetDataSet());
    vtkDataArray* ids = picker->GetDataSet()->GetCellData()->GetArray("BuildingIndex");
    ASSERT_TRUE(ids);
    EXPECT_EQ(static_cast<int>(ids->GetTuple1(picker->GetCellId())), selected)
      << "camera " << c << ": the view's middle shows the clicked façade, not a neighbour";
  }
  std::cout << "Navigate on the Berlin block: " << clicks << " clicks, " << seeThrough
            << " with neighbours made see-through\n";
  EXPECT_GE(clicks, 6);
  ASSERT_GT(seeThrough, 0) << "some façades of the block lie behind neighbours";
  // Orbiting by hand leaves the façade view: the neighbours come back.
  for (vtkIdType c = 0; c < cameras && Window->GetSeeThroughNeighbours().empty(); ++c)
  {
    const double x = 0.5 *
      (rig->GetValueByName(c, "ViewportX0").ToDouble() +
        rig->GetValueByName(c, "ViewportX1").ToDouble());
    const QPoint q = Window->OverviewPointOf(x, Window->GetPanoramaPass()->GetHeight() * 0.15);
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
    WaitForFlight();
  }
  ASSERT_FALSE(Window->GetSeeThroughNeighbours().empty());
  QPoint at(dw->width() / 2, dw->height() / 2);
  Send(dw, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  for (int i = 0; i < 5; ++i)
  {
    at += QPoint(10, 0);
    Send(dw, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
  }
  Send(dw, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(Window->GetSeeThroughNeighbours().empty()) << "orbiting brings the neighbours back";
}

// HoverCam on the Berlin block: where neighbours stand in front of the
// hovered façade they are left out (not drawn translucent: frame rate), the
// view's middle shows the façade, and a change of mode brings them back.
TEST(AppDistrict, HoverCamLeavesTheNeighboursInFrontOut)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  Window->SetMode(MainWindow::HoverCam);
  vtkTable* rig = Window->GetNavigation()->GetRig();
  const int selected = rig->GetValueByName(0, "BuildingIndex").ToInt();
  QWidget* ov = Window->GetOverviewWidget();
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0);
  int blocked = 0;
  for (vtkIdType c = 0; c < rig->GetNumberOfRows() && blocked < 3; ++c)
  {
    const double x = 0.5 *
      (rig->GetValueByName(c, "ViewportX0").ToDouble() +
        rig->GetValueByName(c, "ViewportX1").ToDouble());
    const QPoint q = Window->OverviewPointOf(x, Window->GetPanoramaPass()->GetHeight() * 0.15);
    double px, py, p[3], n[3];
    if (!PixelAt(q, px, py) || !Window->GetNavigation()->Pick(px, py, p, n))
      continue;
    Send(ov, QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
    if (Window->GetSeeThroughNeighbours().empty())
      continue;
    ++blocked;
    EXPECT_FALSE(Window->AreSeeThroughNeighboursDrawn()) << "camera " << c;
    const int* size = Window->GetDetailWidget()->renderWindow()->GetSize();
    ASSERT_TRUE(picker->Pick(size[0] / 2.0, size[1] / 2.0, 0, Window->GetDetailRenderer()));
    ASSERT_TRUE(picker->GetDataSet());
    EXPECT_EQ(static_cast<int>(picker->GetDataSet()
                                 ->GetCellData()
                                 ->GetArray("BuildingIndex")
                                 ->GetTuple1(picker->GetCellId())),
      selected)
      << "camera " << c;
  }
  ASSERT_GT(blocked, 0) << "some hovered façades lie behind neighbours";
  Window->SetMode(MainWindow::Navigate);
  EXPECT_TRUE(Window->GetSeeThroughNeighbours().empty()) << "another mode brings them back";
}

// One action each way between the panorama of a building and the city mode.
TEST(AppDistrict, CityViewOfThisFileAndBack)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  CityWindow* city = Window->ShowCityView();
  ASSERT_TRUE(city);
  EXPECT_EQ(city->Foci(), std::vector<std::string>{ "BLDG_0003000f001c079c" });
  // The city's "panorama of the selected building" opens that building here.
  emit city->PanoramaRequested(
    QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml", "BLDG_0003000e002837ee");
  const int shown = Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  vtkTable* buildings = Window->GetBuildingTable();
  EXPECT_EQ(buildings->GetValueByName(shown, "BuildingId").ToString(), "BLDG_0003000e002837ee");
  city->close();
}

// Neighbours are context, in a pale grey: not coloured by whatever cell
// array the reader made active (its surface types are codes 1..6, which as
// direct colours are black).
TEST(AppDistrict, NeighboursArePaleGreyNotBlack)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  vtkRenderer* ren = Window->GetDetailRenderer();
  vtkCamera* cam = ren->GetActiveCamera();
  double b[6];
  ren->ComputeVisiblePropBounds(b);
  cam->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4]);
  cam->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]) - 300, b[5] + 400);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCameraClippingRange();
  Window->RenderAll();
  QImage img = Window->GetDetailWidget()->grabFramebuffer();
  long dark = 0, pale = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
    {
      const QRgb c = img.pixel(x, y);
      dark += qRed(c) < 40 && qGreen(c) < 40 && qBlue(c) < 40;
      pale += std::abs(qRed(c) - qBlue(c)) < 12 && qRed(c) > 120 && qRed(c) < 225;
    }
  const long all = static_cast<long>(img.width()) * img.height();
  EXPECT_LT(dark, all / 100) << dark << " of " << all << " pixels are black";
  EXPECT_GT(pale, all / 20) << "the neighbours fill a good part of the view";
}

// The paper's use: thematic data (here the computed solar exposure) in the
// overview, the photographs in the detail view; a screenshot regression.
TEST(AppThematic, SolarOverviewAndPhotoDetailScreenshot)
{
  ASSERT_TRUE(Window->OpenFile(
    QString(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml"));
  ASSERT_TRUE(Window->ComputeSolar(1.0));
  Window->SetColorMap("inferno");
  Window->SetColoring(MainWindow::ThematicColors, MainWindow::PhotoColors);
  EXPECT_TRUE(Window->GetPanoramaPass()->GetThematic());
  // The legend in absolute units: 0 to the building's maximum, computed
  // here again straight from the modules (the rasters hold value / maximum).
  {
    const std::string file =
      std::string(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml";
    vtkNew<vtkCityGMLBuildingReader> reader;
    reader->SetFileName(file.c_str());
    vtkNew<vtkFacadeExtractor> extractor;
    extractor->SetInputConnection(reader->GetOutputPort());
    vtkNew<vtkCityGMLTriangulator> triangulator;
    triangulator->SetInputConnection(reader->GetOutputPort());
    extractor->Update();
    triangulator->Update();
    vtkNew<vtkSolarExposure> solar;
    solar->SetInputConnection(triangulator->GetOutputPort());
    solar->SetFacadesConnection(extractor->GetOutputPort(1));
    solar->SetBuildingIndex(0);
    solar->SetResolution(1.0);
    ASSERT_TRUE(solar->UpdatePiece(0, 1, 0));
    ASSERT_GT(solar->GetMaximum(), 100.0);
    const double* range = Window->GetOverviewLegend()->GetLookupTable()->GetRange();
    EXPECT_EQ(range[0], 0.0);
    EXPECT_NEAR(range[1], solar->GetMaximum(), 1e-9 * solar->GetMaximum());
    EXPECT_NE(
      std::string(Window->GetOverviewLegend()->GetTitle()).find("kWh/m"), std::string::npos);
    EXPECT_STREQ(Window->GetOverviewLegend()->GetLabelFormat(), "%.0f");
  }
  Window->statusBar()->showMessage("solar exposure computed");
  Window->RenderAll();
  QTest::qWait(100);
  ExpectWindowMatches("TestUrbanLensAppThematic");
  // Switching the overview back to surface colours needs no new file or rasters.
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::ThematicColors);
  EXPECT_FALSE(Window->GetPanoramaPass()->GetThematic());
}

TEST_F(App, BookmarksRoundTripThroughTheirFile)
{
  vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
  camera->SetPosition(3, -40, 12);
  camera->SetFocalPoint(1, 2, 3);
  Window->AddBookmark("south");
  const QString file = QString(URBANLENS_TEMP_DIR) + "/app_bookmarks.json";
  ASSERT_TRUE(Window->SaveBookmarks(file));
  Window->GetBookmarks()->Remove("south");
  ASSERT_TRUE(Window->LoadBookmarks(file));
  camera->SetPosition(50, 50, 50);
  ASSERT_TRUE(Window->GoToBookmark("south", false));
  double p[3];
  camera->GetPosition(p);
  EXPECT_NEAR(p[0], 3, 1e-9);
  EXPECT_NEAR(p[1], -40, 1e-9);
  EXPECT_NEAR(p[2], 12, 1e-9);
  EXPECT_NE(Window->GetBookmarks()->Find("start"), nullptr) << "the initial view is a bookmark";
}

TEST_F(App, MainWindowScreenshot)
{
  ASSERT_TRUE(Window->GoToBookmark("start", false));
  Window->GetPanoramaPass()->ResetDisplay();
  // A message without a timeout: the shot shows the message area beside
  // the readout whatever the machine's speed.
  Window->statusBar()->showMessage("mode: navigate");
  Window->RenderAll();
  QTest::qWait(100);
  ExpectWindowMatches("TestUrbanLensAppMainWindow");
}
}

namespace
{
// ---- Thematic range, value readout and solar cancel, on gradient rasters
// written here: façade-table row r's raster is nx x ny cells of value
// 100 r + 10 j + i (column i from the façade's left end, row j from its
// bottom), so the value under any point is known from its place alone.
constexpr int GradientNX = 3, GradientNY = 4;

double NowMilliseconds()
{
  return std::chrono::duration<double, std::milli>(
    std::chrono::steady_clock::now().time_since_epoch())
    .count();
}

// The error boxes the reporter opened and that are still shown; closes them.
QStringList TakeErrorBoxes()
{
  QStringList texts;
  for (QWidget* w : QApplication::topLevelWidgets())
    if (auto* box = qobject_cast<QMessageBox*>(w))
      if (box->objectName() == "UrbanLensError" && box->isVisible())
      {
        texts << box->text();
        box->close();
      }
  QApplication::processEvents();
  return texts;
}

double GradientValue(vtkIdType row, int i, int j)
{
  return 100.0 * row + 10.0 * j + i;
}

QString WriteGradientRasters()
{
  const QString dir = QString(URBANLENS_TEMP_DIR) + "/gradient_rasters";
  QDir().mkpath(dir);
  vtkNew<vtkCityGMLBuildingReader> reader;
  const std::string file = Window->GetFileName().toStdString();
  reader->SetFileName(file.c_str());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  vtkTable* ft = extractor->GetFacadeTable();
  QJsonArray entries;
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
  {
    vtkFacadeRasters::Raster raster;
    raster.Width = GradientNX;
    raster.Height = GradientNY;
    for (int j = 0; j < GradientNY; ++j)
      for (int i = 0; i < GradientNX; ++i)
        raster.Values.push_back(static_cast<float>(GradientValue(r, i, j)));
    const QString name = QString("f%1.exr").arg(r);
    std::string error;
    EXPECT_TRUE(vtkFacadeRasters::WriteRaster((dir + "/" + name).toStdString(), raster, error))
      << error;
    QJsonObject e;
    e["building"] = QString::fromStdString(ft->GetValueByName(r, "BuildingId").ToString());
    e["facade"] = ft->GetValueByName(r, "FacadeIndex").ToInt();
    e["file"] = name;
    entries.append(e);
  }
  QJsonObject root;
  root["rasters"] = entries;
  QFile index(dir + "/index.json");
  EXPECT_TRUE(index.open(QIODevice::WriteOnly));
  index.write(QJsonDocument(root).toJson());
  return index.fileName();
}

// A panorama pixel on a façade with its expected raster value, found from
// the G-buffer point's place on the façade: its height above the façade's
// Bottom (z) and its horizontal distance from the façade's left end, not
// through the façade's (u, v) frame.
struct Sample
{
  double Px, Py;
  double Point[3];
  vtkIdType Row;
  double Value;
  QPoint At; // the overview widget's point of the pixel
};

// The gradient's value at point p of façade-table row `row`; false where p
// is not on that wall or lies within 10 % of a cell of its border.
bool GradientAt(vtkTable* facades, vtkIdType row, const double p[3], double& value)
{
  auto col = [facades](
               const char* n) { return vtkDataArray::SafeDownCast(facades->GetColumnByName(n)); };
  double centre[3], right[3], normal[3];
  col("Centre")->GetTuple(row, centre);
  col("Right")->GetTuple(row, right);
  col("Normal")->GetTuple(row, normal);
  const double w = col("Width")->GetTuple1(row), height = col("Height")->GetTuple1(row),
               bottom = col("Bottom")->GetTuple1(row);
  // On the wall (not a roof or the ground seen by its camera).
  double off = 0;
  for (int k = 0; k < 3; ++k)
    off += (p[k] - centre[k]) * normal[k];
  if (std::fabs(off) > 0.02)
    return false;
  const double left[2] = { centre[0] - 0.5 * w * right[0], centre[1] - 0.5 * w * right[1] };
  const double along = std::hypot(p[0] - left[0], p[1] - left[1]) / w * GradientNX;
  const double up = (p[2] - bottom) / height * GradientNY;
  // Clear of the cells' borders.
  if (along - std::floor(along) < 0.1 || along - std::floor(along) > 0.9 ||
    up - std::floor(up) < 0.1 || up - std::floor(up) > 0.9 || along >= GradientNX ||
    up >= GradientNY || up < 0)
    return false;
  value = GradientValue(row, static_cast<int>(along), static_cast<int>(up));
  return true;
}

std::vector<Sample> GradientSamples(vtkTable* facades)
{
  std::vector<Sample> samples;
  vtkTable* rig = Window->GetNavigation()->GetRig();
  const int h = Window->GetPanoramaPass()->GetHeight();
  for (vtkIdType c = 0; c < rig->GetNumberOfRows(); ++c)
  {
    const double x0 = rig->GetValueByName(c, "ViewportX0").ToDouble(),
                 x1 = rig->GetValueByName(c, "ViewportX1").ToDouble();
    for (double fx : { 0.17, 0.5, 0.83 })
      for (double fy : { 0.12, 0.37, 0.62, 0.87 })
      {
        const QPoint q = Window->OverviewPointOf(x0 + fx * (x1 - x0), fy * h);
        Sample s;
        s.At = q;
        double n[3];
        int cam;
        if (!PixelAt(q, s.Px, s.Py) ||
          !Window->GetNavigation()->Pick(s.Px, s.Py, s.Point, n, &cam) || cam != c)
          continue;
        s.Row = static_cast<vtkIdType>(rig->GetValueByName(c, "FacadeRow").ToDouble());
        if (!GradientAt(facades, s.Row, s.Point, s.Value))
          continue;
        samples.push_back(s);
      }
  }
  return samples;
}

vtkTable* FacadeTableOfTheOpenFile(vtkFacadeExtractor* extractor, vtkCityGMLBuildingReader* reader)
{
  const std::string file = Window->GetFileName().toStdString();
  reader->SetFileName(file.c_str());
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  return extractor->GetFacadeTable();
}

double ReadoutValue()
{
  const QRegularExpression value("value (-?[0-9.]+)");
  const auto m = value.match(Window->GetReadout()->text());
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

// The overview's colour of panorama pixel (px, py), as the pass drew it.
std::array<int, 3> OverviewColor(double px, double py)
{
  Window->GetOverviewWidget()->makeCurrent();
  vtkNew<vtkImageData> image;
  EXPECT_TRUE(Window->GetPanoramaPass()->ReadBack(
    vtkOpenGLRenderWindow::SafeDownCast(Window->GetOverviewWidget()->renderWindow()), image));
  vtkDataArray* color = image->GetPointData()->GetArray("Color");
  const vtkIdType id =
    static_cast<vtkIdType>(std::floor(py)) * Window->GetPanoramaPass()->GetWidth() +
    static_cast<vtkIdType>(std::floor(px));
  return { { static_cast<int>(color->GetComponent(id, 0)),
    static_cast<int>(color->GetComponent(id, 1)), static_cast<int>(color->GetComponent(id, 2)) } };
}

// The colour map's entry for value v in [lo, hi]: the nearest of its 256
// entries (ties may round either way in the shader's float arithmetic).
bool IsEntryOf(
  const std::array<int, 3>& c, const unsigned char* table, double v, double lo, double hi)
{
  const double t = std::min(1.0, std::max(0.0, (v - lo) / (hi - lo))) * 255.0;
  for (int e : { static_cast<int>(std::floor(t)), static_cast<int>(std::ceil(t)) })
    if (c[0] == table[4 * e] && c[1] == table[4 * e + 1] && c[2] == table[4 * e + 2])
      return true;
  return false;
}

class AppGradient : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
    Window->SetMode(MainWindow::Navigate);
    Window->SetColorMap("viridis");
    ASSERT_TRUE(Window->LoadRasters(WriteGradientRasters()));
    Window->SetThematicRangeAuto();
    Window->SetColoring(MainWindow::ThematicColors, MainWindow::ThematicColors);
    ASSERT_TRUE(vtkThematicColorMap::GetTable("viridis", this->Table));
    this->Facades = FacadeTableOfTheOpenFile(this->Extractor, this->Reader);
    this->Samples = GradientSamples(this->Facades);
    ASSERT_GE(this->Samples.size(), 12u) << "façade pixels clear of the cells' borders";
    std::sort(this->Samples.begin(), this->Samples.end(),
      [](const Sample& a, const Sample& b) { return a.Value < b.Value; });
  }
  void TearDown() override
  {
    Window->SetThematicRangeAuto();
    Window->SetColoring(MainWindow::SurfaceColors, MainWindow::SurfaceColors);
  }
  unsigned char Table[1024];
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkTable* Facades = nullptr;
  std::vector<Sample> Samples;
};

// The user's range, set in the Colouring panel, reaches both legends, the
// overview's mapping and the detail view's atlas; "auto" brings back the
// data's range.
TEST_F(AppGradient, UserRangeRecoloursBothViewsAndTheLegends)
{
  const Sample& low = this->Samples[this->Samples.size() / 4];
  const Sample& high = this->Samples[3 * this->Samples.size() / 4];
  ASSERT_LT(low.Value, high.Value);
  auto* automatic = Window->findChild<QCheckBox*>("ThematicRangeAuto");
  auto* minimum = Window->findChild<QDoubleSpinBox*>("ThematicMinimum");
  auto* maximum = Window->findChild<QDoubleSpinBox*>("ThematicMaximum");
  ASSERT_TRUE(automatic && minimum && maximum);
  EXPECT_TRUE(automatic->isChecked());
  EXPECT_FALSE(minimum->isEnabled());
  // Auto: the rasters' nominal [0, 1]; every gradient value is above it.
  EXPECT_EQ(Window->GetOverviewLegend()->GetLookupTable()->GetRange()[1], 1.0);
  EXPECT_TRUE(IsEntryOf(OverviewColor(low.Px, low.Py), this->Table, 1.0, 0.0, 1.0));
  automatic->setChecked(false);
  EXPECT_TRUE(minimum->isEnabled());
  minimum->setValue(low.Value);
  maximum->setValue(high.Value);
  EXPECT_FALSE(Window->IsThematicRangeAuto());
  Window->RenderAll();
  for (vtkScalarBarActor* legend : { Window->GetOverviewLegend(), Window->GetDetailLegend() })
  {
    const double* r = legend->GetLookupTable()->GetRange();
    EXPECT_EQ(r[0], low.Value);
    EXPECT_EQ(r[1], high.Value);
    // The labels: five from the range's ends, whole numbers for a range of tens.
    EXPECT_EQ(legend->GetNumberOfLabels(), 5);
    EXPECT_STREQ(legend->GetLabelFormat(), high.Value - low.Value >= 10 ? "%.0f" : "%.2f");
  }
  // Every sample's overview colour is its value's entry in the new range.
  int checked = 0;
  for (const Sample& s : this->Samples)
  {
    const auto c = OverviewColor(s.Px, s.Py);
    EXPECT_TRUE(IsEntryOf(c, this->Table, s.Value, low.Value, high.Value))
      << "value " << s.Value << " at (" << s.Px << ", " << s.Py << "): " << c[0] << " " << c[1]
      << " " << c[2];
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(this->Samples.size()));
  // The detail view's atlas: every pixel of every façade's tile is its
  // cell's value through the same range.
  vtkTexture* texture = Window->GetDetailThematicActor()->GetTexture();
  ASSERT_TRUE(texture);
  vtkImageData* atlas = vtkImageData::SafeDownCast(texture->GetInput());
  ASSERT_TRUE(atlas);
  int dims[3];
  atlas->GetDimensions(dims);
  std::vector<vtkIdType> rows;
  const int building =
    Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  for (vtkIdType r = 0; r < this->Facades->GetNumberOfRows(); ++r)
    if (this->Facades->GetValueByName(r, "BuildingIndex").ToInt() == building)
      rows.push_back(r);
  ASSERT_FALSE(rows.empty());
  const int grid = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(rows.size()))));
  const int tile = dims[0] / grid;
  long wrong = 0, pixels = 0;
  vtkDataArray* rgba = atlas->GetPointData()->GetScalars();
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int j = 0; j < tile; ++j)
      for (int i = 0; i < tile; ++i)
      {
        const int x = static_cast<int>(k % grid) * tile + i,
                  y = static_cast<int>(k / grid) * tile + j;
        const vtkIdType id = static_cast<vtkIdType>(y) * dims[0] + x;
        const std::array<int, 3> c{ { static_cast<int>(rgba->GetComponent(id, 0)),
          static_cast<int>(rgba->GetComponent(id, 1)),
          static_cast<int>(rgba->GetComponent(id, 2)) } };
        const double v = GradientValue(rows[k], i * GradientNX / tile, j * GradientNY / tile);
        wrong += !IsEntryOf(c, this->Table, v, low.Value, high.Value);
        ++pixels;
      }
  EXPECT_EQ(wrong, 0) << "of " << pixels << " atlas pixels";
  EXPECT_EQ(pixels, static_cast<long>(rows.size()) * tile * tile);
  // Auto again: the data's range, in the boxes too.
  automatic->setChecked(true);
  EXPECT_TRUE(Window->IsThematicRangeAuto());
  EXPECT_EQ(Window->GetOverviewLegend()->GetLookupTable()->GetRange()[1], 1.0);
  EXPECT_EQ(maximum->value(), 1.0);
  EXPECT_TRUE(IsEntryOf(OverviewColor(low.Px, low.Py), this->Table, 1.0, 0.0, 1.0));
}

// Hovering a façade pixel of either view shows the raster's value there.
TEST_F(AppGradient, ReadoutShowsTheValueUnderTheMouseInBothViews)
{
  QWidget* ov = Window->GetOverviewWidget();
  int shown = 0;
  std::set<vtkIdType> facades;
  for (const Sample& s : this->Samples)
  {
    Send(ov, QEvent::MouseMove, s.At, Qt::NoButton, Qt::NoButton);
    EXPECT_EQ(ReadoutValue(), s.Value) << Window->GetReadout()->text().toStdString();
    shown += ReadoutValue() == s.Value;
    facades.insert(s.Row);
  }
  EXPECT_EQ(shown, static_cast<int>(this->Samples.size()));
  EXPECT_GE(facades.size(), 3u);
  // The detail view: the same points where the detail camera sees them.
  vtkRenderer* ren = Window->GetDetailRenderer();
  QWidget* dw = Window->GetDetailWidget();
  const int hd = Window->GetDetailWidget()->renderWindow()->GetSize()[1];
  const double ratio = dw->devicePixelRatioF();
  // The app's own picking (a cell picker of tolerance 0.0005): near a
  // silhouette it may pick the edge of the façade in front.
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.0005);
  int detail = 0;
  for (const Sample& s : this->Samples)
  {
    ren->SetWorldPoint(s.Point[0], s.Point[1], s.Point[2], 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    const QPoint q(static_cast<int>(d[0] / ratio), static_cast<int>((hd - 1 - d[1]) / ratio));
    if (!picker->Pick(q.x() * ratio, hd - 1 - q.y() * ratio, 0, ren))
      continue;
    double hit[3];
    picker->GetPickPosition(hit);
    double expected;
    if (vtkMath::Distance2BetweenPoints(hit, s.Point) > 0.05 * 0.05 ||
      !GradientAt(this->Facades, s.Row, hit, expected))
      continue; // hidden in the detail view, or the point seen there is near a border
    Send(dw, QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
    EXPECT_EQ(ReadoutValue(), expected) << Window->GetReadout()->text().toStdString();
    ++detail;
  }
  EXPECT_GE(detail, 3) << "sample points seen by the detail camera";
  // Surface colours: no value.
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::SurfaceColors);
  Send(ov, QEvent::MouseMove, this->Samples.front().At, Qt::NoButton, Qt::NoButton);
  EXPECT_TRUE(std::isnan(ReadoutValue())) << Window->GetReadout()->text().toStdString();
}

// Cancel in the solar computation's progress dialog, once it has shown some
// progress: ComputeSolar returns at once and the gradient rasters, legend
// and colours stay.
TEST_F(AppGradient, CancellingTheSolarComputationKeepsThePreviousState)
{
  const Sample& s = this->Samples[this->Samples.size() / 2];
  Window->SetThematicRange(this->Samples.front().Value, this->Samples.back().Value);
  const auto before = OverviewColor(s.Px, s.Py);
  const std::string title = Window->GetOverviewLegend()->GetTitle();
  double cancelledAt = 0;
  int progressSeen = 0;
  QTimer poll;
  poll.setInterval(5);
  QObject::connect(&poll, &QTimer::timeout, [&]() {
    auto* dialog = Window->findChild<QProgressDialog*>("SolarProgress");
    if (!dialog || !dialog->isVisible() || cancelledAt > 0)
      return;
    progressSeen = std::max(progressSeen, dialog->value());
    if (dialog->value() < 1)
      return;
    auto* cancel = dialog->findChild<QPushButton*>();
    ASSERT_TRUE(cancel);
    cancelledAt = NowMilliseconds();
    QTest::mouseClick(cancel, Qt::LeftButton);
  });
  poll.start();
  const double start = NowMilliseconds();
  EXPECT_FALSE(Window->ComputeSolar(0.25));
  const double end = NowMilliseconds();
  poll.stop();
  ASSERT_GT(cancelledAt, 0) << "the dialog showed progress";
  EXPECT_TRUE(Window->GetSolarCancelled());
  std::cout << "solar exposure cancelled " << cancelledAt - start
            << " ms after its start, returned " << end - cancelledAt << " ms after the cancel\n";
  EXPECT_LT(end - cancelledAt, 1000) << "the cancel takes effect within a raster row";
  EXPECT_TRUE(TakeErrorBoxes().isEmpty()) << "a cancel is no error";
  EXPECT_EQ(std::string(Window->GetOverviewLegend()->GetTitle()), title);
  EXPECT_EQ(
    Window->GetOverviewLegend()->GetLookupTable()->GetRange()[1], this->Samples.back().Value);
  EXPECT_TRUE(Window->GetPanoramaPass()->GetThematic());
  Window->RenderAll();
  EXPECT_EQ(OverviewColor(s.Px, s.Py), before) << "the same colours";
  Send(Window->GetOverviewWidget(), QEvent::MouseMove, s.At, Qt::NoButton, Qt::NoButton);
  EXPECT_EQ(ReadoutValue(), s.Value) << "the same rasters";
  // Not cancelled, the computation replaces them.
  ASSERT_TRUE(Window->ComputeSolar(1.0));
  EXPECT_FALSE(Window->GetSolarCancelled());
  Window->SetColoring(MainWindow::ThematicColors, MainWindow::ThematicColors); // as the button does
  EXPECT_NE(std::string(Window->GetOverviewLegend()->GetTitle()), title);
}
}

namespace
{
QString Temp(const QString& name)
{
  return QString(URBANLENS_TEMP_DIR) + "/" + name;
}

// The bad inputs of one route: each is made where it is used, so that a
// recent-files entry can first be a good file and then turn bad.
struct BadInput
{
  const char* Name;
  const char* Expect; // part of the one-line message besides the file name
  std::function<void(const std::string&)> Make;
  bool Pickable = true; // a file dialog can choose it (not a directory or a missing file)
};

std::vector<BadInput> BadInputs()
{
  const std::string boxes = hostile::Boxes({ "B0" });
  return {
    { "empty.gml", "", [](const std::string& f) { hostile::Write(f, ""); } },
    { "truncated.gml", "",
      [boxes](const std::string& f) { hostile::Write(f, boxes.substr(0, boxes.size() / 2)); } },
    { "nobuildings.gml", "",
      [](const std::string& f) {
        hostile::Write(f,
          "<?xml version=\"1.0\"?><core:CityModel "
          "xmlns:core=\"http://www.opengis.net/citygml/2.0\"/>");
      } },
    { "image.gml", "", [](const std::string& f) { hostile::Write(f, hostile::PNG(8, 8)); } },
    { "wrong.json", "",
      [](const std::string& f) {
        hostile::Write(f, "{\"type\": \"CityJSON\", \"CityObjects\": 3}");
      } },
    { "directory.gml", "regular",
      [](const std::string& f) { QDir().mkpath(QString::fromStdString(f)); }, false },
    { "fifo.gml", "regular", [](const std::string& f) { ::mkfifo(f.c_str(), 0600); } },
    { "missing.gml", "", [](const std::string&) {}, false },
  };
}

// After a failed open: the previous file is still the one shown, and what
// crashed before (a panorama change, then the solar exposure) works on it.
void ExpectPreviousFileUsable(const QString& previous, int buildings)
{
  EXPECT_EQ(Window->GetFileName(), previous);
  // Selecting a building runs the whole pipeline again (rig, panorama):
  // it must still run on the previous file.
  EXPECT_TRUE(Window->SelectBuilding(0));
  EXPECT_EQ(Window->GetBuildingTable()->GetNumberOfRows(), buildings);
  EXPECT_GT(Window->GetNavigation()->GetRig()->GetNumberOfRows(), 0);
  const int h = Window->GetPanoramaPass()->GetHeight();
  double p[3], n[3];
  EXPECT_TRUE(
    Window->GetNavigation()->Pick(0.5 * Window->GetPanoramaPass()->GetWidth(), 0.5 * h, p, n) ||
    Window->GetNavigation()->Pick(10, 0.5 * h, p, n))
    << "the panorama still picks";
}

enum class Route
{
  CommandLine,
  Dialog,
  Drop,
  Recent
};

bool OpenBy(Route route, const QString& file)
{
  switch (route)
  {
    case Route::CommandLine:
      return Window->OpenFile(file);
    case Route::Dialog:
    {
      // The dialog is modal: answered from a timer inside its event loop.
      QTimer::singleShot(300, [file]() {
        for (QWidget* w : QApplication::topLevelWidgets())
          if (auto* d = qobject_cast<QFileDialog*>(w))
            if (d->isVisible())
            {
              // Typed as a user would: selectFile() waits for the dialog's
              // asynchronous directory listing.
              d->setDirectory(QFileInfo(file).path());
              if (auto* edit = d->findChild<QLineEdit*>("fileNameEdit"))
                edit->setText(file);
              static_cast<QDialog*>(d)->accept(); // QFileDialog's override is protected
              if (d->isVisible())
              {
                ADD_FAILURE() << "the dialog did not take " << file.toStdString();
                d->reject();
              }
            }
      });
      const QString before = Window->GetFileName();
      Window->OpenDialog();
      return Window->GetFileName() != before;
    }
    case Route::Drop:
    {
      QMimeData data;
      data.setUrls({ QUrl::fromLocalFile(file) });
      QDragEnterEvent enter(QPoint(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
      QApplication::sendEvent(Window.get(), &enter);
      EXPECT_TRUE(enter.isAccepted()) << "a local file is accepted, the reader judges it";
      QDropEvent drop(QPointF(10, 10), Qt::CopyAction, &data, Qt::LeftButton, Qt::NoModifier);
      const QString before = Window->GetFileName();
      QApplication::sendEvent(Window.get(), &drop);
      return Window->GetFileName() != before;
    }
    case Route::Recent:
    {
      for (QMenu* menu : Window->findChildren<QMenu*>())
        if (menu->title() == "Open &Recent")
        {
          emit menu->aboutToShow();
          for (QAction* a : menu->actions())
            if (a->text() == file)
            {
              const QString before = Window->GetFileName();
              a->trigger();
              return Window->GetFileName() != before;
            }
        }
      ADD_FAILURE() << file.toStdString() << " is not in Open Recent";
      return false;
    }
  }
  return false;
}

class AppErrors : public ::testing::TestWithParam<Route>
{};

TEST_P(AppErrors, BadFileIsShownInABoxAndThePreviousFileStaysUsable)
{
  const QString good = QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";
  const std::string dir =
    Temp("bad_route_" + QString::number(static_cast<int>(GetParam()))).toStdString();
  QDir(QString::fromStdString(dir)).removeRecursively();
  QDir().mkpath(QString::fromStdString(dir));
  for (const BadInput& bad : BadInputs())
  {
    SCOPED_TRACE(bad.Name);
    if (GetParam() == Route::Dialog && !bad.Pickable)
      continue;
    ASSERT_TRUE(Window->OpenFile(good));
    TakeErrorBoxes();
    const int buildings = static_cast<int>(Window->GetBuildingTable()->GetNumberOfRows());
    const std::string path = dir + "/" + bad.Name;
    if (GetParam() == Route::Recent)
    {
      // A recent entry is a file that opened once and has gone bad since.
      // (of the format its name says: the reader is chosen by extension)
      const QString json = QString(URBANLENS_DATA_DIR) + "/rotterdam_subset.json";
      QFile::copy(QString(bad.Name).endsWith(".json") ? json : good, QString::fromStdString(path));
      ASSERT_TRUE(Window->OpenFile(QString::fromStdString(path)));
      QFile::remove(QString::fromStdString(path));
      ASSERT_TRUE(Window->OpenFile(good));
    }
    bad.Make(path);
    const QString file = QString::fromStdString(path);
    const int reports = Window->GetErrorReporter()->GetNumberOfReports();
    EXPECT_FALSE(OpenBy(GetParam(), file));
    ASSERT_EQ(Window->GetErrorReporter()->GetNumberOfReports(), reports + 1)
      << "one error reported";
    const QString message = Window->GetErrorReporter()->GetLastMessage();
    EXPECT_TRUE(message.contains(file)) << message.toStdString() << ": names the file";
    EXPECT_TRUE(message.contains(bad.Expect)) << message.toStdString();
    EXPECT_FALSE(message.contains('\n')) << "one line";
    EXPECT_EQ(TakeErrorBoxes(), QStringList{ message }) << "shown in a message box";
    EXPECT_EQ(Window->statusBar()->currentMessage(), message)
      << "and in the status bar's message area";
    ExpectPreviousFileUsable(good, buildings);
  }
  // What crashed before: a panorama change and the solar exposure after a failed open.
  Window->SelectBuilding(0);
  EXPECT_TRUE(Window->ComputeSolar(4.0));
  Window->SetColoring(MainWindow::ThematicColors, MainWindow::ThematicColors);
  Window->RenderAll();
  EXPECT_TRUE(Window->GetPanoramaPass()->GetThematic());
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::SurfaceColors);
}

std::string RouteName(const ::testing::TestParamInfo<Route>& i)
{
  static const char* names[] = { "CommandLine", "Dialog", "Drop", "Recent" };
  return names[static_cast<int>(i.param)];
}

INSTANTIATE_TEST_SUITE_P(Routes, AppErrors,
  ::testing::Values(Route::CommandLine, Route::Dialog, Route::Drop, Route::Recent), RouteName);

TEST(AppErrorsFirst, FailedFirstOpenLeavesAnEmptyWindowThatDoesNotCrash)
{
  MainWindow fresh;
  fresh.show();
  const QString file = Temp("first_empty.gml");
  hostile::Write(file.toStdString(), "");
  EXPECT_FALSE(fresh.OpenFile(file));
  EXPECT_TRUE(fresh.GetFileName().isEmpty());
  EXPECT_FALSE(fresh.ComputeSolar(4.0));
  fresh.SetColoring(MainWindow::ThematicColors, MainWindow::SurfaceColors);
  fresh.RenderAll();
  EXPECT_FALSE(fresh.GetPanoramaPass()->GetThematic());
  TakeErrorBoxes();
}

TEST(AppErrorsFirst, UnknownBuildingIsAnErrorNotAnotherBuilding)
{
  const QString good = QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";
  ASSERT_TRUE(Window->OpenFile(good));
  const QString berlin = QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml";
  EXPECT_FALSE(Window->OpenFile(berlin, "BLDG_NO_SUCH_ID"));
  const QString message = Window->GetErrorReporter()->GetLastMessage();
  EXPECT_TRUE(message.contains("BLDG_NO_SUCH_ID") && message.contains(berlin))
    << message.toStdString();
  EXPECT_EQ(TakeErrorBoxes().size(), 1);
  EXPECT_EQ(Window->GetFileName(), good);
}

TEST(AppErrorsFirst, CityJSONOpensThroughTheCLIsReaderChoice)
{
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/rotterdam_subset.json"));
  EXPECT_GT(Window->GetBuildingTable()->GetNumberOfRows(), 1);
  EXPECT_GT(Window->GetPanoramaPass()->GetWidth(), 0);
}

// The status bar's message area keeps room next to the readout (which
// once stretched over the whole bar and hid every message).
TEST(AppStatus, MessagesHaveRoomBesideTheReadout)
{
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
  Window->GetReadout()->setText(QString("facade 12  CRS %1").arg(QString(200, 'x')));
  Window->statusBar()->showMessage("mode: measure");
  QApplication::processEvents();
  const QRect readout = Window->GetReadout()->geometry();
  EXPECT_GE(readout.left(), Window->statusBar()->width() / 3)
    << "the message area (left of the readout) is at least a third of the bar";
  EXPECT_EQ(Window->statusBar()->currentMessage(), "mode: measure");
}

TEST(AppModes, ModesAreExclusiveAndTheStartModeIsTicked)
{
  MainWindow fresh;
  auto ticked = [&]() {
    std::vector<int> on;
    for (int m = MainWindow::Navigate; m <= MainWindow::Measure; ++m)
      if (fresh.GetModeAction(static_cast<MainWindow::Mode>(m))->isChecked())
        on.push_back(m);
    return on;
  };
  EXPECT_EQ(ticked(), std::vector<int>{ MainWindow::Navigate }) << "the start mode is ticked";
  fresh.GetModeAction(MainWindow::HoverCam)->trigger();
  EXPECT_EQ(fresh.GetMode(), MainWindow::HoverCam);
  EXPECT_EQ(ticked(), std::vector<int>{ MainWindow::HoverCam });
  fresh.GetModeAction(MainWindow::Navigate)->trigger();
  EXPECT_EQ(ticked(), std::vector<int>{ MainWindow::Navigate });
  fresh.SetMode(MainWindow::Measure);
  EXPECT_EQ(ticked(), std::vector<int>{ MainWindow::Measure }) << "SetMode ticks its action too";
  EXPECT_EQ(fresh.GetModeAction(MainWindow::Sketch)->shortcut(), QKeySequence("3"));
}

TEST(AppBookmarks, ReloadedOnReopenAndMergedOnSave)
{
  // A copy of a sample: its bookmark file lives beside it.
  const QString model = Temp("bookmarked.gml");
  QFile::remove(model);
  ASSERT_TRUE(QFile::copy(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml", model));
  QFile::remove(model + ".bookmarks.json");
  ASSERT_TRUE(Window->OpenFile(model));
  vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
  camera->SetPosition(7, -30, 9);
  Window->AddBookmark("first session");
  ASSERT_TRUE(Window->SaveBookmarks(Window->BookmarkFile()));

  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
  EXPECT_EQ(Window->GetBookmarks()->Find("first session"), nullptr)
    << "another file, other bookmarks";
  ASSERT_TRUE(Window->OpenFile(model));
  const auto* again = Window->GetBookmarks()->Find("first session");
  ASSERT_NE(again, nullptr) << "reloaded on reopening the file";
  EXPECT_NEAR(again->Position[0], 7, 1e-9);
  EXPECT_NEAR(again->Position[1], -30, 1e-9);

  // Another session adds to the file meanwhile; saving here keeps it.
  vtkNew<vtkBookmarkStore> other;
  ASSERT_TRUE(other->Load(Window->BookmarkFile().toStdString()));
  vtkBookmarkStore::Bookmark theirs;
  theirs.Name = "other session";
  other->Set(theirs);
  ASSERT_TRUE(other->Save(Window->BookmarkFile().toStdString()));
  Window->AddBookmark("second session");
  ASSERT_TRUE(Window->SaveBookmarks(Window->BookmarkFile()));
  vtkNew<vtkBookmarkStore> saved;
  ASSERT_TRUE(saved->Load(Window->BookmarkFile().toStdString()));
  for (const char* name : { "first session", "second session", "other session", "start" })
    EXPECT_NE(saved->Find(name), nullptr) << name << " is in the saved file";

  // A file that is not a bookmark file is not overwritten.
  hostile::Write(Window->BookmarkFile().toStdString(), "{\"bookmarks\": 5}");
  EXPECT_FALSE(Window->SaveBookmarks(Window->BookmarkFile()));
  EXPECT_EQ(TakeErrorBoxes().size(), 1);
  QFile f(Window->BookmarkFile());
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  EXPECT_EQ(f.readAll(), QByteArray("{\"bookmarks\": 5}"));
}
}

namespace
{
// The file's own triangles, read here again: the oracle for which surface
// lies under a point (brute force over every triangle, no locator).
struct Surfaces
{
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkCityGMLTriangulator> Triangles;
  explicit Surfaces(const QString& file)
  {
    this->Reader->SetFileName(file.toLocal8Bit().constData());
    this->Triangles->SetInputConnection(this->Reader->GetOutputPort());
    this->Triangles->Update();
  }
  // The surface nearest to p (brute force), its type, and the distance to
  // the nearest triangle of any other surface.
  double Nearest(const double p[3], std::string& id, int& type, double& other)
  {
    vtkPolyData* t = this->Triangles->GetOutput();
    auto* ids = vtkStringArray::SafeDownCast(t->GetCellData()->GetAbstractArray("SurfaceId"));
    vtkDataArray* types = t->GetCellData()->GetArray("SurfaceType");
    std::map<std::string, double> distance;
    std::map<std::string, int> typeOf;
    for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
    {
      double closest[3], pc[3], w[3], d2;
      int sub;
      t->GetCell(c)->EvaluatePosition(p, closest, sub, pc, d2, w);
      auto it = distance.emplace(ids->GetValue(c), d2).first;
      it->second = std::min(it->second, d2);
      typeOf[ids->GetValue(c)] = static_cast<int>(types->GetTuple1(c));
    }
    double best = 1e30;
    other = 1e30;
    for (const auto& d : distance)
      if (d.second < best)
      {
        other = best;
        best = d.second;
        id = d.first;
      }
      else
        other = std::min(other, d.second);
    type = typeOf[id];
    other = std::sqrt(other);
    return std::sqrt(best);
  }
};

// Hovers the overview at panorama pixels (a coarse grid) until one whose
// point lies, by the oracle, on a surface of `wanted` type and at least
// 10 cm from any other surface; returns the readout and that surface's id.
bool HoverOverviewOn(Surfaces& oracle, int wanted, QString& text, std::string& id)
{
  QWidget* ov = Window->GetOverviewWidget();
  const int w = Window->GetPanoramaPass()->GetWidth(), h = Window->GetPanoramaPass()->GetHeight();
  for (int y = 3; y < h; y += 17)
    for (int x = 3; x < w; x += 29)
    {
      const QPoint q = Window->OverviewPointOf(x, y);
      double px, py, p[3], n[3], other;
      int type;
      if (!PixelAt(q, px, py) || !Window->GetNavigation()->Pick(px, py, p, n))
        continue;
      if (oracle.Nearest(p, id, type, other) > 0.02 || type != wanted || other < 0.1)
        continue;
      Send(ov, QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
      text = Window->GetReadout()->text();
      return true;
    }
  return false;
}

std::string SurfaceNamed(const QString& text, const QString& type)
{
  const int at = text.indexOf(type + " ");
  return at < 0 ? std::string() : text.mid(at + type.size() + 1).section(' ', 0, 0).toStdString();
}

TEST(AppReadout, OverviewNamesTheRoofOrWallUnderTheMouse)
{
  // The KIT house: its roof overhangs the walls, so the wall cameras see it.
  const QString file = QString(URBANLENS_DATA_DIR) + "/FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml";
  ASSERT_TRUE(Window->OpenFile(file));
  Window->SetMode(MainWindow::Navigate);
  Surfaces oracle(file);
  QString text;
  std::string id;
  ASSERT_TRUE(HoverOverviewOn(oracle, vtkCityGMLBuildingReader::RoofSurface, text, id))
    << "a roof in the panorama";
  EXPECT_EQ(SurfaceNamed(text, "Roof"), id) << text.toStdString();
  ASSERT_TRUE(HoverOverviewOn(oracle, vtkCityGMLBuildingReader::WallSurface, text, id))
    << "a wall in the panorama";
  EXPECT_EQ(SurfaceNamed(text, "Wall"), id) << text.toStdString();
}

// A geographic file: latitude/longitude as the file writes them, local
// metres beside them (adding metres to degrees gave "CRS 35.68 139.8").
TEST(AppReadout, GeographicFileShowsLatLonAndLocalMetresApart)
{
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_TEST_DATA_DIR) + "/latlon_box.gml"));
  Window->SetMode(MainWindow::Navigate);
  QWidget* dw = Window->GetDetailWidget();
  Send(
    dw, QEvent::MouseMove, QPoint(dw->width() / 2, dw->height() / 2), Qt::NoButton, Qt::NoButton);
  const QString text = Window->GetReadout()->text();
  const QStringList f = text.split(' ', Qt::SkipEmptyParts);
  ASSERT_GE(f.size(), 12) << text.toStdString();
  ASSERT_EQ(f[0], "lat") << text.toStdString();
  ASSERT_EQ(f[2], "lon");
  // The box's corners (the file): latitude 35.681..35.6811803, longitude 139.767..139.7671105.
  EXPECT_GE(f[1].toDouble(), 35.681 - 1e-7);
  EXPECT_LE(f[1].toDouble(), 35.6811803 + 1e-7);
  EXPECT_GE(f[3].toDouble(), 139.767 - 1e-7);
  EXPECT_LE(f[3].toDouble(), 139.7671105 + 1e-7);
  EXPECT_TRUE(text.contains("local E")) << text.toStdString();
  EXPECT_FALSE(text.contains("CRS")) << text.toStdString();
  EXPECT_TRUE(text.contains(QRegularExpression("(Wall|Roof|Ground) [WRG]0")))
    << "surface type and id: " << text.toStdString();
}
}

namespace
{
// The widest rectangular wall of CityGML_v2.gml, from the file's text: its
// gml:id, area (base length x height, a vertical rectangle) and outward
// azimuth (perpendicular to the base, away from the building's centre).
struct FileWall
{
  std::string Id;
  double Area = 0, Azimuth = 0;
};

FileWall WidestRectangularWall(const QString& file)
{
  QFile f(file);
  f.open(QIODevice::ReadOnly);
  const QString text = QString::fromUtf8(f.readAll());
  QRegularExpression wall("WallSurface gml:id=\"([^\"]+)\".*?<gml:posList>([^<]+)</gml:posList>",
    QRegularExpression::DotMatchesEverythingOption);
  QRegularExpression any("<gml:posList>([^<]+)</gml:posList>");
  // The building's centre: the mean of all its points (one building in the file).
  double cx = 0, cy = 0;
  int count = 0;
  for (auto it = any.globalMatch(text); it.hasNext();)
  {
    const QStringList v =
      it.next().captured(1).split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
    for (int i = 0; i + 2 < v.size(); i += 3, ++count)
    {
      cx += v[i].toDouble();
      cy += v[i + 1].toDouble();
    }
  }
  cx /= count;
  cy /= count;
  FileWall best;
  for (auto it = wall.globalMatch(text); it.hasNext();)
  {
    const auto m = it.next();
    const QStringList v = m.captured(2).split(QRegularExpression("\\s+"), Qt::SkipEmptyParts);
    if (v.size() != 15)
      continue; // four corners and the closing point
    double x0 = v[0].toDouble(), y0 = v[1].toDouble(), x1 = x0, y1 = y0, z0 = 1e30, z1 = -1e30;
    for (int i = 0; i < 15; i += 3)
    {
      z0 = std::min(z0, v[i + 2].toDouble());
      z1 = std::max(z1, v[i + 2].toDouble());
      if (std::hypot(v[i].toDouble() - x0, v[i + 1].toDouble() - y0) > 0.01)
      {
        x1 = v[i].toDouble();
        y1 = v[i + 1].toDouble();
      }
    }
    const double area = std::hypot(x1 - x0, y1 - y0) * (z1 - z0);
    if (area <= best.Area)
      continue;
    // The two perpendiculars of the base; outward is the one away from the centre.
    double nx = y1 - y0, ny = -(x1 - x0);
    if (nx * (0.5 * (x0 + x1) - cx) + ny * (0.5 * (y0 + y1) - cy) < 0)
    {
      nx = -nx;
      ny = -ny;
    }
    double az = std::atan2(nx, ny) * 180.0 / M_PI;
    best = { m.captured(1).toStdString(), area, az < 0 ? az + 360 : az };
  }
  return best;
}

TEST(AppIdentify, PanelShowsTheClickedWallOfAShippedFile)
{
  const QString file = QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";
  const FileWall expected = WidestRectangularWall(file);
  ASSERT_FALSE(expected.Id.empty());
  ASSERT_TRUE(Window->OpenFile(file));
  Window->SetMode(MainWindow::Navigate);
  Surfaces oracle(file);
  // A pixel of that wall in the overview (by the oracle), clicked.
  QWidget* ov = Window->GetOverviewWidget();
  const int w = Window->GetPanoramaPass()->GetWidth(), h = Window->GetPanoramaPass()->GetHeight();
  bool clicked = false;
  for (int y = 5; y < h && !clicked; y += 11)
    for (int x = 5; x < w && !clicked; x += 11)
    {
      const QPoint q = Window->OverviewPointOf(x, y);
      double px, py, p[3], n[3], other;
      int type;
      std::string id;
      if (!PixelAt(q, px, py) || !Window->GetNavigation()->Pick(px, py, p, n) ||
        oracle.Nearest(p, id, type, other) > 0.02 || id != expected.Id || other < 0.1)
        continue;
      Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
      Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
      clicked = true;
    }
  ASSERT_TRUE(clicked) << expected.Id << " is in the overview";
  WaitForFlight();
  IdentifyPanel* panel = Window->GetIdentifyPanel();
  EXPECT_EQ(panel->ValueOf("gml:id").toStdString(), expected.Id);
  EXPECT_EQ(panel->ValueOf("type"), "Wall");
  EXPECT_EQ(panel->ValueOf("building"), "DEBY_LOD2_5744682");
  EXPECT_EQ(panel->ValueOf("part"), "(none)");
  EXPECT_NEAR(panel->ValueOf("area (m²)").toDouble(), expected.Area, 0.01);
  EXPECT_NEAR(panel->ValueOf("azimuth (°)").toDouble(), expected.Azimuth, 0.1);
  EXPECT_NEAR(panel->ValueOf("tilt (°)").toDouble(), 90.0, 0.5);
  // The building's attributes as the file writes them.
  EXPECT_EQ(panel->ValueOf("function"), "31001_9998");
  EXPECT_EQ(panel->ValueOf("roofType"), "3100");
  EXPECT_EQ(panel->ValueOf("name"), "DEBY_LOD2_5744682");
}
}

namespace
{
// The camera's roll: the z component of its right vector (0 for a level horizon).
double Roll(vtkCamera* camera)
{
  double d[3], up[3], right[3];
  camera->GetDirectionOfProjection(d);
  camera->GetViewUp(up);
  vtkMath::Cross(d, up, right);
  vtkMath::Normalize(right);
  return right[2];
}

TEST(AppCamera, RotationIsATurntableWithoutRollNorUpsideDown)
{
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
  Window->SetMode(MainWindow::Navigate);
  vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
  double d0[3];
  camera->GetDirectionOfProjection(d0);
  QWidget* dw = Window->GetDetailWidget();
  QPoint at(dw->width() / 2, dw->height() / 2);
  Send(dw, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  // Diagonal drags (a trackball rolls), then far down and up (a trackball
  // goes over the pole and turns the building upside down).
  std::vector<QPoint> steps(40, QPoint(9, 6));
  steps.insert(steps.end(), 60, QPoint(0, 25));
  steps.insert(steps.end(), 120, QPoint(-3, -25));
  double worstRoll = 0, lowestUp = 1;
  for (const QPoint& step : steps)
  {
    at += step;
    Send(dw, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton);
    double up[3];
    camera->GetViewUp(up);
    worstRoll = std::max(worstRoll, std::abs(Roll(camera)));
    lowestUp = std::min(lowestUp, up[2]);
  }
  Send(dw, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
  EXPECT_LT(worstRoll, 1e-6) << "the horizon stays level";
  EXPECT_GT(lowestUp, 0.0) << "up stays up";
  double d1[3];
  camera->GetDirectionOfProjection(d1);
  EXPECT_GT(std::acos(std::min(1.0, vtkMath::Dot(d0, d1))), vtkMath::RadiansFromDegrees(10.0))
    << "the drags rotated";
}

TEST(AppCamera, StandardViewsFrameTheWholeBuilding)
{
  const QString file = QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";
  ASSERT_TRUE(Window->OpenFile(file));
  Surfaces oracle(file); // one building: its triangles' bounds
  double b[6];
  oracle.Triangles->GetOutput()->GetBounds(b);
  vtkRenderer* ren = Window->GetDetailRenderer();
  vtkCamera* camera = ren->GetActiveCamera();
  const int* size = Window->GetDetailWidget()->renderWindow()->GetSize();
  const double views[][2] = { { 90, 20 }, { 0, 20 }, { 270, 20 }, { 180, 20 }, { 0, 90 } };
  for (const auto& v : views)
  {
    SCOPED_TRACE(v[0]);
    Window->ViewFrom(v[0], v[1]);
    double d[3];
    camera->GetDirectionOfProjection(d);
    const double az = vtkMath::RadiansFromDegrees(v[0]), el = vtkMath::RadiansFromDegrees(v[1]);
    EXPECT_NEAR(d[0], -std::cos(el) * std::cos(az), 1e-9);
    EXPECT_NEAR(d[1], -std::cos(el) * std::sin(az), 1e-9);
    EXPECT_NEAR(d[2], -std::sin(el), 1e-9);
    double minX = 1e30, maxX = -1e30, minY = 1e30, maxY = -1e30;
    for (int c = 0; c < 8; ++c)
    {
      ren->SetWorldPoint(b[c & 1], b[2 + ((c >> 1) & 1)], b[4 + ((c >> 2) & 1)], 1.0);
      ren->WorldToDisplay();
      const double* q = ren->GetDisplayPoint();
      minX = std::min(minX, q[0]);
      maxX = std::max(maxX, q[0]);
      minY = std::min(minY, q[1]);
      maxY = std::max(maxY, q[1]);
    }
    EXPECT_GE(minX, 0);
    EXPECT_LE(maxX, size[0]);
    EXPECT_GE(minY, 0);
    EXPECT_LE(maxY, size[1]);
    EXPECT_GT(std::max((maxX - minX) / size[0], (maxY - minY) / size[1]), 0.4)
      << "fitted, not tiny";
  }
  // Orthographic and back: what lies at the focal plane keeps its size.
  Window->ViewFrom(270, 20);
  double f[3], right[3], up[3], dop[3];
  camera->GetFocalPoint(f);
  camera->GetViewUp(up);
  camera->GetDirectionOfProjection(dop);
  vtkMath::Cross(dop, up, right);
  auto screenX = [&]() {
    ren->SetWorldPoint(f[0] + 5 * right[0], f[1] + 5 * right[1], f[2] + 5 * right[2], 1.0);
    ren->WorldToDisplay();
    return ren->GetDisplayPoint()[0];
  };
  const double perspective = screenX();
  Window->SetParallelProjection(true);
  EXPECT_TRUE(camera->GetParallelProjection());
  EXPECT_NEAR(screenX(), perspective, 0.5);
  Window->SetParallelProjection(false);
  EXPECT_FALSE(camera->GetParallelProjection());
}
}

namespace
{
void SendShift(
  QWidget* w, QEvent::Type type, QPoint p, Qt::MouseButton button, Qt::MouseButtons buttons)
{
  QMouseEvent e(type, p, w->mapToGlobal(p), button, buttons, Qt::ShiftModifier);
  QApplication::sendEvent(w, &e);
}

// Red overlay pixels within 2 pixels of the overview point q.
int RedNear(const QImage& img, QPoint q)
{
  int red = 0;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
    {
      const QRgb c = img.pixel(q.x() + dx, q.y() + dy);
      red += qRed(c) > 180 && qGreen(c) < 80 && qBlue(c) < 80;
    }
  return red;
}

TEST_F(App, AreaStartsAtThePressAndIsOutlinedWhileDragging)
{
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  const double x0 = Rig("ViewportX0", 0) + 10, y0 = h * 0.25, x1 = Rig("ViewportX1", 0) - 10,
               y1 = h * 0.7;
  const QPoint a = Window->OverviewPointOf(x0, y0), b = Window->OverviewPointOf(x1, y1);
  SendShift(ov, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 10; ++i)
    SendShift(ov, QEvent::MouseMove, a + (b - a) * i / 10, Qt::NoButton, Qt::LeftButton);
  // Before the release: the rectangle is on the overview and its area in the message area.
  Window->GetOverviewWidget()->renderWindow()->Render();
  const QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  EXPECT_GT(RedNear(img, QPoint((a.x() + b.x()) / 2, a.y())), 0) << "top edge drawn while dragging";
  EXPECT_GT(RedNear(img, QPoint(b.x(), (a.y() + b.y()) / 2)), 0)
    << "right edge drawn while dragging";
  EXPECT_TRUE(Window->statusBar()->currentMessage().startsWith("area "))
    << Window->statusBar()->currentMessage().toStdString();
  SendShift(ov, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
  ASSERT_FALSE(Window->GetAreas().empty());
  double pa[2], pb[2];
  ASSERT_TRUE(PixelAt(a, pa[0], pa[1]) && PixelAt(b, pb[0], pb[1]));
  EXPECT_NEAR(Window->GetAreas().back(),
    Window->GetNavigation()->RectangleArea(pa[0], pa[1], pb[0], pb[1]), 1e-9)
    << "from the press, not from the first motion";
}

// Six areas: every one keeps its outline on the overview (the overlay held
// 16 segments: a fifth area took the first one's) and in the detail view.
TEST_F(App, EveryAreaIsOutlinedInBothViews)
{
  Window->ClearMeasurements();
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  const double x0 = Rig("ViewportX0", 0) + 5, x1 = Rig("ViewportX1", 0) - 5;
  std::vector<std::pair<QPoint, QPoint>> corners;
  for (int k = 0; k < 6; ++k)
  {
    const double ya = h * (0.15 + 0.12 * k), yb = ya + h * 0.08;
    const QPoint a = Window->OverviewPointOf(x0, ya), b = Window->OverviewPointOf(x1, yb);
    SendShift(ov, QEvent::MouseButtonPress, a, Qt::LeftButton, Qt::LeftButton);
    for (int i = 1; i <= 4; ++i)
      SendShift(ov, QEvent::MouseMove, a + (b - a) * i / 4, Qt::NoButton, Qt::LeftButton);
    SendShift(ov, QEvent::MouseButtonRelease, b, Qt::LeftButton, Qt::NoButton);
    corners.emplace_back(a, b);
  }
  ASSERT_EQ(Window->GetAreas().size(), 6u);
  EXPECT_EQ(Window->GetPanoramaPass()->GetDisplayPass()->GetMarkers().size(), 24u);
  Window->GetOverviewWidget()->renderWindow()->Render();
  const QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  int outlined = 0;
  for (const auto& c : corners)
    outlined += RedNear(img, QPoint(c.first.x(), (c.first.y() + c.second.y()) / 2)) > 0;
  EXPECT_EQ(outlined, 6) << "every rectangle's left edge is on the overview";
  vtkPolyData* lines = Window->GetMeasurementLines();
  EXPECT_EQ(lines->GetNumberOfLines(), 6) << "an outline per area in the detail view";
  Window->ClearMeasurements();
  Window->SetMode(MainWindow::Navigate);
}

TEST_F(App, SketchIsDrawnWhileDragging)
{
  Window->SetMode(MainWindow::Sketch);
  QWidget* ov = Window->GetOverviewWidget();
  const double y = Window->GetPanoramaPass()->GetHeight() * 0.4;
  const double x0 = Rig("ViewportX0", 0) + 10, x1 = Rig("ViewportX1", 2) - 10;
  const QPoint last = PressAndDragAlong(x0, x1, y, 40);
  Window->GetOverviewWidget()->renderWindow()->Render();
  const QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  int drawn = 0;
  for (int i = 1; i < 10; ++i)
    drawn += RedNear(img, Window->OverviewPointOf(x0 + (x1 - x0) * i / 10.0, y)) > 0;
  EXPECT_EQ(drawn, 9) << "the sketched path is on the overview along its whole length";
  Send(ov, QEvent::MouseButtonRelease, last, Qt::LeftButton, Qt::NoButton);
  WaitForFlight();
}
}

namespace
{
TEST_F(App, MeasurementsExportInCRSCoordinatesAndClear)
{
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  const QPoint a = Window->OverviewPointOf(Rig("ViewportX0", 0) + 15, h * 0.3);
  const QPoint b = Window->OverviewPointOf(Rig("ViewportX0", 3) + 15, h * 0.6);
  for (QPoint q : { a, b })
  {
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  }
  const QPoint r0 = Window->OverviewPointOf(Rig("ViewportX0", 1) + 5, h * 0.3);
  const QPoint r1 = Window->OverviewPointOf(Rig("ViewportX1", 1) - 5, h * 0.7);
  SendShift(ov, QEvent::MouseButtonPress, r0, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 5; ++i)
    SendShift(ov, QEvent::MouseMove, r0 + (r1 - r0) * i / 5, Qt::NoButton, Qt::LeftButton);
  SendShift(ov, QEvent::MouseButtonRelease, r1, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(Window->GetDistances().size(), 1u);
  ASSERT_EQ(Window->GetAreas().size(), 1u);

  // The oracle: the G-buffer points plus the reader's origin (Gauss-Krüger metres).
  Surfaces oracle(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml");
  const double* origin = oracle.Reader->GetLocalOrigin();
  double pa[2], pb[2], A[3], B[3], n[3];
  ASSERT_TRUE(PixelAt(a, pa[0], pa[1]) && PixelAt(b, pb[0], pb[1]));
  ASSERT_TRUE(Window->GetNavigation()->Pick(pa[0], pa[1], A, n) &&
    Window->GetNavigation()->Pick(pb[0], pb[1], B, n));
  const QString csv = Temp("measurements.csv"), geojson = Temp("measurements.geojson");
  ASSERT_TRUE(Window->ExportMeasurements(csv));
  ASSERT_TRUE(Window->ExportMeasurements(geojson));

  QFile c(csv);
  ASSERT_TRUE(c.open(QIODevice::ReadOnly));
  const QStringList rows = QString::fromUtf8(c.readAll()).split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(rows.size(), 1 + 2 + 4) << "header, two distance vertices, four area corners";
  EXPECT_EQ(rows[0], "measurement,kind,value,unit,vertex,x,y,z");
  double ends[2][3];
  for (int v = 0; v < 2; ++v)
  {
    const QStringList f = rows[1 + v].split(',');
    ASSERT_EQ(f.size(), 8);
    EXPECT_EQ(f[1], "distance");
    EXPECT_NEAR(f[2].toDouble(), Window->GetDistances()[0], 1e-3);
    const double* P = v == 0 ? A : B;
    for (int k = 0; k < 3; ++k)
    {
      ends[v][k] = f[5 + k].toDouble();
      EXPECT_NEAR(ends[v][k], origin[k] + P[k], 1e-3) << "vertex " << v << " axis " << k;
    }
  }
  EXPECT_NEAR(vtkPanoramaNavigation::Distance3D(ends[0], ends[1]), Window->GetDistances()[0], 2e-3)
    << "the distance between the exported CRS points";
  for (int v = 0; v < 4; ++v)
  {
    const QStringList f = rows[3 + v].split(',');
    EXPECT_EQ(f[1], "area");
    EXPECT_NEAR(f[2].toDouble(), Window->GetAreas()[0], 1e-3);
    EXPECT_GT(f[6].toDouble(), 5.0e6) << "a Gauss-Krüger northing, not local metres";
  }

  QFile g(geojson);
  ASSERT_TRUE(g.open(QIODevice::ReadOnly));
  QJsonParseError parseError;
  const QJsonObject doc = QJsonDocument::fromJson(g.readAll(), &parseError).object();
  ASSERT_EQ(parseError.error, QJsonParseError::NoError) << parseError.errorString().toStdString();
  EXPECT_EQ(doc["crs"].toObject()["properties"].toObject()["name"].toString().toStdString(),
    oracle.Reader->GetCRS()->GetSrsName());
  const QJsonArray features = doc["features"].toArray();
  ASSERT_EQ(features.size(), 2);
  const QJsonObject line = features[0].toObject()["geometry"].toObject();
  EXPECT_EQ(line["type"].toString(), "LineString");
  for (int v = 0; v < 2; ++v)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(line["coordinates"].toArray()[v].toArray()[k].toDouble(), ends[v][k], 1e-3);
  const QJsonObject polygon = features[1].toObject()["geometry"].toObject();
  EXPECT_EQ(polygon["type"].toString(), "Polygon");
  const QJsonArray ring = polygon["coordinates"].toArray()[0].toArray();
  ASSERT_EQ(ring.size(), 5);
  EXPECT_EQ(ring[0], ring[4]) << "a closed ring";
  EXPECT_NEAR(features[1].toObject()["properties"].toObject()["value"].toDouble(),
    Window->GetAreas()[0], 1e-3);

  // Clear: the list, the numbers and the overlay.
  Window->ClearMeasurements();
  EXPECT_TRUE(Window->GetDistances().empty());
  EXPECT_TRUE(Window->GetAreas().empty());
  Window->GetOverviewWidget()->renderWindow()->Render();
  const QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  EXPECT_EQ(RedNear(img, QPoint((r0.x() + r1.x()) / 2, r0.y())), 0)
    << "no rectangle left on the overview";
  ASSERT_TRUE(Window->ExportMeasurements(csv));
  QFile empty(csv);
  ASSERT_TRUE(empty.open(QIODevice::ReadOnly));
  EXPECT_EQ(QString::fromUtf8(empty.readAll()).split('\n', Qt::SkipEmptyParts).size(), 1);
}
}

namespace
{
QAction* MenuAction(MainWindow& w, const QString& menuTitle, const QString& text)
{
  for (QMenu* menu : w.findChildren<QMenu*>())
    if (menu->title() == menuTitle)
    {
      emit menu->aboutToShow();
      for (QAction* a : menu->actions())
        if (a->text() == text)
          return a;
    }
  return nullptr;
}

// The overview in rows: the layout's marks (vtkPanoramaLayoutOverlay) are
// overlay geometry placed before every frame. At two zoom/pan states the
// tick of a camera boundary named by the camera table must lie where the
// viewport's definition (zoom 1 fits with the aspect kept, the centre at
// the middle) puts that boundary, and the grabbed overview must show the
// tick's ink there.
class AppRows : public App
{
protected:
  void SetUp() override
  {
    Window->SetPanoramaLayout(vtkMCOPCameraRig::Rows);
    App::SetUp();
  }
  void TearDown() override
  {
    Window->SetFacadeNumbers(false);
    Window->SetOverviewStylization(vtkPanoramaStylization::None);
    Window->GetPanoramaPass()->ResetDisplay();
    Window->SetPanoramaLayout(vtkMCOPCameraRig::Strip);
    App::TearDown();
  }
  // The overview as drawn, top row first (Qt's order).
  QImage Overview()
  {
    Window->RenderAll();
    QTest::qWait(50);
    return Window->GetOverviewWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  }
};

TEST_F(AppRows, LayoutMarksStayOnTheFacadeBoundariesAtEveryZoomAndPan)
{
  vtkPanoramaPass* pass = Window->GetPanoramaPass();
  const int W = pass->GetWidth(), H = pass->GetHeight();
  ASSERT_GT(Window->GetNavigation()->GetRig()->GetNumberOfRows(), 3);
  // The right edge of camera 2 (the left edge of camera 3), hanging from its row's bottom.
  const double bx = Rig("ViewportX1", 2), by = Rig("ViewportY0", 2);
  ASSERT_GT(by, 2) << "rows have a gap below them";
  struct State
  {
    double Zoom, Cx, Cy;
  };
  for (const State& s :
    { State{ 1.0, 0.5 * W, 0.5 * H }, State{ 2.5, bx - 0.1 * W, by + 0.05 * H } })
  {
    SCOPED_TRACE(s.Zoom);
    pass->SetDisplayZoom(s.Zoom);
    pass->SetDisplayCenter(s.Cx, s.Cy);
    const QImage shot = this->Overview();
    const int* view = pass->GetViewport()->GetViewportSize();
    const double scale =
      std::min(static_cast<double>(view[0]) / W, static_cast<double>(view[1]) / H) * s.Zoom;
    const double x = 0.5 * view[0] + (bx - s.Cx) * scale, y = 0.5 * view[1] + (by - s.Cy) * scale;
    ASSERT_GT(x, 10);
    ASSERT_LT(x, view[0] - 10);
    vtkPolyData* ticks = Window->GetLayoutTicks();
    int found = -1;
    for (vtkIdType p = 0; p + 1 < ticks->GetNumberOfPoints(); p += 2)
      if (std::fabs(ticks->GetPoint(p)[0] - x) < 1e-6 &&
        std::fabs(ticks->GetPoint(p)[1] - y) < 1e-6)
        found = static_cast<int>(p);
    ASSERT_GE(found, 0) << "no tick at the boundary's screen position " << x << ", " << y;
    const double bottom = ticks->GetPoint(found + 1)[1];
    EXPECT_LT(bottom, y - 1) << "the tick reaches down into the gap";
    EXPECT_NEAR(ticks->GetPoint(found + 1)[0], x, 1e-6) << "and stands upright";
    // The drawn ink: in the tick's column (a line on a pixel border may take either side).
    const int row = shot.height() - 1 - static_cast<int>(std::floor(0.5 * (y + bottom)));
    int ink = 0;
    for (int dx = -1; dx <= 0; ++dx)
    {
      const QRgb c = shot.pixel(static_cast<int>(std::floor(x)) + dx, row);
      ink += qRed(c) == 60 && qGreen(c) == 60 && qBlue(c) == 60;
    }
    EXPECT_GE(ink, 1) << "the overview shows the tick at column " << x << ", Qt row " << row;
    // ... and not half way to the next boundary, in the same gap.
    const double mid =
      0.5 * view[0] + (0.5 * (Rig("ViewportX0", 3) + Rig("ViewportX1", 3)) - s.Cx) * scale;
    const QRgb gap = shot.pixel(static_cast<int>(std::floor(mid)), row);
    EXPECT_FALSE(qRed(gap) == 60 && qGreen(gap) == 60 && qBlue(gap) == 60);
  }
  // The ring's label is shown.
  std::vector<vtkTextActor*> labels = Window->GetLayoutLabels();
  ASSERT_FALSE(labels.empty());
  EXPECT_STREQ(labels.front()->GetInput(), "outer ring");
  Window->SetFacadeNumbers(true);
  this->Overview();
  EXPECT_GT(Window->GetLayoutLabels().size(), labels.size())
    << "façade numbers join the ring's label";
}

TEST_F(AppRows, LayoutMarksScreenshot)
{
  ASSERT_TRUE(Window->GoToBookmark("start", false));
  Window->SetFacadeNumbers(true);
  // The first row's left part and the gap below it: ticks, the ring's label, façade numbers.
  vtkPanoramaPass* pass = Window->GetPanoramaPass();
  pass->SetDisplayZoom(4);
  pass->SetDisplayCenter(0.25 * pass->GetWidth(), Rig("ViewportY0", 0) + 100);
  Window->statusBar()->showMessage("mode: navigate");
  Window->RenderAll();
  QTest::qWait(100);
  ExpectWindowMatches("TestUrbanLensAppLayoutMarks");
}

// The overview's stylization toggle, driven through the View menu: Edges
// changes the overview exactly at the screen pixels whose panorama pixel
// the pass's read-back shows changed (to the edge colour), and None brings
// back the first picture bit for bit.
TEST_F(AppRows, StylizationToggleChangesTheOverviewWhereTheReadBackSays)
{
  vtkPanoramaPass* pass = Window->GetPanoramaPass();
  pass->ResetDisplay();
  QAction* none = MenuAction(*Window, "Overview &stylization", "&None");
  QAction* edges = MenuAction(*Window, "Overview &stylization", "&Edges (depth, normal, camera)");
  ASSERT_NE(none, nullptr);
  ASSERT_NE(edges, nullptr);
  auto readBack = [&](vtkImageData* image) {
    Window->GetOverviewWidget()->makeCurrent();
    ASSERT_TRUE(pass->ReadBack(
      vtkOpenGLRenderWindow::SafeDownCast(Window->GetOverviewWidget()->renderWindow()), image));
  };
  none->trigger();
  const QImage before = this->Overview();
  vtkNew<vtkImageData> plain;
  readBack(plain);
  edges->trigger();
  EXPECT_EQ(Window->GetOverviewStylization(), 1);
  EXPECT_TRUE(edges->isChecked());
  const QImage styled = this->Overview();
  vtkNew<vtkImageData> outlined;
  readBack(outlined);
  auto* a = vtkUnsignedCharArray::SafeDownCast(plain->GetPointData()->GetArray("Color"));
  auto* b = vtkUnsignedCharArray::SafeDownCast(outlined->GetPointData()->GetArray("Color"));
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  const int W = pass->GetWidth();
  double edge[3];
  pass->GetStylization()->GetEdgeColor(edge);
  long changedPanorama = 0;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i)
    if (std::memcmp(a->GetPointer(4 * i), b->GetPointer(4 * i), 4) != 0)
    {
      ++changedPanorama;
      for (int k = 0; k < 3; ++k)
        ASSERT_EQ(b->GetValue(4 * i + k), static_cast<int>(std::lround(255 * edge[k])))
          << "a changed pixel takes the edge colour";
    }
  ASSERT_GT(changedPanorama, 200);
  // Every screen pixel of the panorama's part, unless its centre lies on a panorama pixel's border.
  const int* view = pass->GetViewport()->GetViewportSize();
  long compared = 0, changedScreen = 0, wrong = 0, underTicks = 0;
  for (int j = 0; j < before.height(); ++j)
    for (int i = 0; i < view[0] && i < before.width(); ++i)
    {
      double px, py;
      if (!pass->GetViewport()->DisplayToPanorama(i + 0.5, before.height() - 1 - j + 0.5, px, py))
        continue;
      const double fx = px - std::floor(px), fy = py - std::floor(py);
      if (fx < 0.02 || fx > 0.98 || fy < 0.02 || fy > 0.98)
        continue;
      const vtkIdType p =
        static_cast<vtkIdType>(std::floor(py)) * W + static_cast<vtkIdType>(std::floor(px));
      const bool should = std::memcmp(a->GetPointer(4 * p), b->GetPointer(4 * p), 4) != 0;
      const bool did = before.pixel(i, j) != styled.pixel(i, j);
      // The layout's ticks, drawn over both pictures, may cover a row's edge pixel.
      if (!did && before.pixel(i, j) == qRgb(60, 60, 60))
      {
        ++underTicks;
        continue;
      }
      ++compared;
      changedScreen += did;
      wrong += should != did;
    }
  EXPECT_EQ(wrong, 0) << "of " << compared << " screen pixels, " << changedScreen << " changed";
  EXPECT_GT(changedScreen, 100);
  EXPECT_GT(compared, view[0] * view[1] / 4);
  EXPECT_LT(underTicks, compared / 100);
  none->trigger();
  EXPECT_EQ(Window->GetOverviewStylization(), 0);
  EXPECT_TRUE(this->Overview() == before) << "None restores the first picture bit for bit";
}

TEST(AppWindow, AboutNamesTheVersionAndTheDataCredits)
{
  QString text;
  QTimer::singleShot(300, [&text]() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w))
        if (box->isVisible() && box->windowTitle() == "About UrbanLens")
        {
          text = box->text();
          box->accept();
        }
  });
  QAction* about = MenuAction(*Window, "&Help", "&About UrbanLens");
  ASSERT_NE(about, nullptr);
  about->trigger();
  EXPECT_TRUE(text.contains("UrbanLens 0.1.0")) << text.toStdString();
  EXPECT_TRUE(text.contains("SOURCES.md")) << text.toStdString();
}

TEST(AppWindow, ClosedPanelsReopenFromTheViewMenu)
{
  QDockWidget* identify = Window->findChild<QDockWidget*>("IdentifyDock");
  ASSERT_NE(identify, nullptr);
  identify->close();
  EXPECT_FALSE(identify->isVisible());
  QAction* reopen = MenuAction(*Window, "&Panels", "Identify");
  ASSERT_NE(reopen, nullptr);
  reopen->trigger();
  EXPECT_TRUE(identify->isVisible());
}

TEST(AppWindow, LayoutAndSettingsComeBackOnRestart)
{
  {
    MainWindow first;
    first.RestoreLayout();
    first.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&first));
    first.findChild<QDockWidget*>("PanoramaDock")->close();
    first.SetColorMap("inferno");
    first.SetHoverCamFill(0.5);
    first.SetThematicRange(120, 480);
    // The overview's stylization and façade numbers, through the View menu.
    QAction* edges = MenuAction(first, "Overview &stylization", "&Edges (depth, normal, camera)");
    QAction* numbers = MenuAction(first, "&View", "Overview: façade &numbers");
    ASSERT_NE(edges, nullptr);
    ASSERT_NE(numbers, nullptr);
    edges->trigger();
    numbers->trigger();
    ASSERT_EQ(first.GetOverviewStylization(), 1);
    ASSERT_TRUE(first.GetFacadeNumbers());
    first.close();
  }
  MainWindow second;
  second.RestoreLayout();
  second.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&second));
  EXPECT_FALSE(second.findChild<QDockWidget*>("PanoramaDock")->isVisible())
    << "the closed panel stays closed";
  EXPECT_TRUE(second.findChild<QDockWidget*>("BuildingsDock")->isVisible());
  auto boxes = second.findChildren<QComboBox*>();
  EXPECT_TRUE(std::any_of(
    boxes.begin(), boxes.end(), [](QComboBox* b) { return b->currentText() == "inferno"; }))
    << "the colour map is the last one chosen";
  EXPECT_NEAR(second.GetHoverCamFill(), 0.5, 1e-9) << "the HoverCam setting comes back";
  EXPECT_FALSE(second.IsThematicRangeAuto()) << "the user's legend range comes back";
  double range[2];
  second.GetThematicRange(range);
  EXPECT_EQ(range[0], 120.0);
  EXPECT_EQ(range[1], 480.0);
  EXPECT_EQ(second.findChild<QDoubleSpinBox*>("ThematicMaximum")->value(), 480.0);
  EXPECT_EQ(second.GetOverviewStylization(), 1) << "the overview's stylization comes back";
  EXPECT_EQ(second.GetPanoramaPass()->GetStylization()->GetStyle(), 1);
  QAction* edges = MenuAction(second, "Overview &stylization", "&Edges (depth, normal, camera)");
  ASSERT_NE(edges, nullptr);
  EXPECT_TRUE(edges->isChecked()) << "and its menu entry is ticked";
  EXPECT_TRUE(second.GetFacadeNumbers()) << "the façade numbers come back";
  EXPECT_TRUE(MenuAction(second, "&View", "Overview: façade &numbers")->isChecked());
  // A window that was not asked to restore leaves the settings alone.
  MainWindow third;
  third.show();
  EXPECT_TRUE(third.findChild<QDockWidget*>("PanoramaDock")->isVisible());
  second.findChild<QDockWidget*>("PanoramaDock")->show();
  second.SetColorMap("viridis");
  second.SetHoverCamFill(2.0 / 3.0);
  second.SetThematicRangeAuto();
  second.SetOverviewStylization(vtkPanoramaStylization::None);
  second.SetFacadeNumbers(false);
  second.close();
}
}

namespace
{
// ---- Measurement snapping, value labels and single delete.
void ClickOverview(QPoint q)
{
  QWidget* ov = Window->GetOverviewWidget();
  Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
  Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
}

// A wall vertex of the shown building as the reader gives it, the widget
// point of the panorama pixel nearest it, and a click a few screen pixels
// off it that still lands on the same wall, away from the vertex.
struct Corner
{
  double Vertex[3];
  QPoint Click;
  double Missed; // metres between the click's point and the vertex
};

std::vector<Corner> WallCorners(vtkCityGMLBuildingReader* reader, int offset)
{
  std::vector<Corner> corners;
  vtkPolyData* rings = reader->GetOutput();
  vtkDataArray* type = rings->GetCellData()->GetArray("SurfaceType");
  vtkDataArray* building = rings->GetCellData()->GetArray("BuildingIndex");
  const int shown = Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  vtkImageData* g = Window->GetNavigation()->GetGBuffers();
  vtkDataArray* pos = g->GetPointData()->GetArray("WorldPosition");
  vtkDataArray* cam = g->GetPointData()->GetArray("CameraId");
  int dims[3];
  g->GetDimensions(dims);
  for (vtkIdType c = 0; c < rings->GetNumberOfCells(); ++c)
  {
    if (type->GetTuple1(c) != vtkCityGMLBuildingReader::WallSurface ||
      building->GetTuple1(c) != shown)
      continue;
    vtkIdType n;
    const vtkIdType* ids;
    rings->GetCellPoints(c, n, ids);
    // The wall's plane (Newell's normal), to tell a click on this wall.
    double normal[3] = { 0, 0, 0 }, a[3], b[3];
    for (vtkIdType k = 0; k < n; ++k)
    {
      rings->GetPoint(ids[k], a);
      rings->GetPoint(ids[(k + 1) % n], b);
      normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
      normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
      normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    vtkMath::Normalize(normal);
    for (vtkIdType k = 0; k < n; ++k)
    {
      Corner corner;
      rings->GetPoint(ids[k], corner.Vertex);
      double best = 0.1 * 0.1;
      vtkIdType found = -1;
      for (vtkIdType id = 0; id < pos->GetNumberOfTuples(); ++id)
      {
        if (cam->GetTuple1(id) < 0)
          continue;
        double q[3];
        pos->GetTuple(id, q);
        const double d2 = vtkMath::Distance2BetweenPoints(q, corner.Vertex);
        if (d2 < best)
        {
          best = d2;
          found = id;
        }
      }
      if (found < 0)
        continue;
      const QPoint at = Window->OverviewPointOf(found % dims[0] + 0.5, found / dims[0] + 0.5);
      for (const QPoint d : { QPoint(offset, offset), QPoint(-offset, offset),
             QPoint(offset, -offset), QPoint(-offset, -offset) })
      {
        double px, py, p[3], nn[3];
        if (!PixelAt(at + d, px, py) || !Window->GetNavigation()->Pick(px, py, p, nn))
          continue;
        const double off[3] = { p[0] - corner.Vertex[0], p[1] - corner.Vertex[1],
          p[2] - corner.Vertex[2] };
        corner.Missed = std::sqrt(vtkMath::Dot(off, off));
        if (std::fabs(vtkMath::Dot(off, normal)) < 0.01 && corner.Missed > 0.05)
        {
          corner.Click = at + d;
          corners.push_back(corner);
          break;
        }
      }
    }
  }
  return corners;
}

// App's file, measuring with snapping on (the default), and the file's own
// polygons to compare with.
class AppMeasure : public App
{
protected:
  void SetUp() override
  {
    App::SetUp();
    Window->SetMode(MainWindow::Measure);
    Window->SetSnapPixels(8);
    this->Reader->SetFileName(URBANLENS_DATA_DIR "/CityGML_v2.gml");
    this->Reader->Update();
  }
  void TearDown() override
  {
    App::TearDown();
    Window->SetMode(MainWindow::Navigate);
  }
  vtkNew<vtkCityGMLBuildingReader> Reader;
};

// Two clicks 3 screen pixels (diagonally) off two wall corners: the
// measurement runs between the corners exactly, as the file gives them;
// with snapping off the same clicks measure the clicked points.
TEST_F(AppMeasure, ClicksNearACornerSnapToItExactly)
{
  const std::vector<Corner> corners = WallCorners(this->Reader, 3);
  ASSERT_GE(corners.size(), 4u) << "wall corners seen by the panorama";
  const Corner& a = corners.front();
  const Corner* b = nullptr;
  for (const Corner& c : corners)
    if (vtkMath::Distance2BetweenPoints(c.Vertex, a.Vertex) > 1.0)
    {
      b = &c;
      break;
    }
  ASSERT_TRUE(b);
  ClickOverview(a.Click);
  ClickOverview(b->Click);
  ASSERT_EQ(Window->GetMeasurements().size(), 1u);
  const auto& m = Window->GetMeasurements().back();
  ASSERT_EQ(m.Points.size(), 2u);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_EQ(m.Points[0][k], a.Vertex[k])
      << "axis " << k << ", the click was " << a.Missed << " m off";
    EXPECT_EQ(m.Points[1][k], b->Vertex[k])
      << "axis " << k << ", the click was " << b->Missed << " m off";
  }
  EXPECT_EQ(m.Value, std::sqrt(vtkMath::Distance2BetweenPoints(a.Vertex, b->Vertex)));
  std::cout << "snapping: clicks " << a.Missed << " m and " << b->Missed
            << " m (3 px diagonally) off the corners\n";
  // Off: the clicked points themselves.
  Window->SetSnapPixels(0);
  ClickOverview(a.Click);
  ClickOverview(b->Click);
  ASSERT_EQ(Window->GetMeasurements().size(), 2u);
  EXPECT_GT(std::sqrt(vtkMath::Distance2BetweenPoints(
              Window->GetMeasurements().back().Points[0].data(), a.Vertex)),
    0.05);
  // Every corner found snaps, not only the first two.
  Window->SetSnapPixels(8);
  int snapped = 0;
  for (const Corner& c : corners)
  {
    ClickOverview(c.Click);
    ClickOverview(b->Click);
    const auto& p = Window->GetMeasurements().back().Points[0];
    snapped += p[0] == c.Vertex[0] && p[1] == c.Vertex[1] && p[2] == c.Vertex[2];
  }
  EXPECT_EQ(snapped, static_cast<int>(corners.size()));
  // 12 pixels off is beyond the 8-pixel setting: no snap.
  const std::vector<Corner> far = WallCorners(this->Reader, 9);
  ASSERT_FALSE(far.empty());
  ClickOverview(far.front().Click);
  ClickOverview(b->Click);
  const auto& p = Window->GetMeasurements().back().Points[0];
  EXPECT_FALSE(
    p[0] == far.front().Vertex[0] && p[1] == far.front().Vertex[1] && p[2] == far.front().Vertex[2])
    << "snapped from " << far.front().Missed << " m";
}

// Label-coloured pixels (dark blue text on white) in a box around q.
int LabelPixelsNear(const QImage& img, QPoint q, int dx = 40, int dy = 7)
{
  q.ry() -= MainWindow::LabelOffset; // drawn above the point
  int n = 0;
  for (int y = std::max(0, q.y() - dy); y <= std::min(img.height() - 1, q.y() + dy); ++y)
    for (int x = std::max(0, q.x() - dx); x <= std::min(img.width() - 1, q.x() + dx); ++x)
    {
      const QRgb c = img.pixel(x, y);
      n += qBlue(c) > 70 && qBlue(c) > qRed(c) + 40 && qBlue(c) > qGreen(c) + 25 && qRed(c) < 90;
    }
  return n;
}

QPoint DetailPointOf(const std::array<double, 3>& p)
{
  vtkRenderer* ren = Window->GetDetailRenderer();
  ren->SetWorldPoint(p[0], p[1], p[2], 1.0);
  ren->WorldToDisplay();
  double d[3];
  ren->GetDisplayPoint(d);
  const int h = Window->GetDetailWidget()->renderWindow()->GetSize()[1];
  const double ratio = Window->GetDetailWidget()->devicePixelRatioF();
  return QPoint(static_cast<int>(d[0] / ratio), static_cast<int>((h - 1 - d[1]) / ratio));
}

// Three distances: each has its value as a label in both views (at the
// segment's middle); Delete on the selected one takes it alone out of the
// list, the numbers, the export, the lines and the labels.
TEST_F(AppMeasure, LabelsInBothViewsAndDeleteOfTheSelectedOne)
{
  Window->SetSnapPixels(0);
  const int h = Window->GetPanoramaPass()->GetHeight();
  auto rig = [](const char* col, vtkIdType row) {
    return Window->GetNavigation()->GetRig()->GetValueByName(row, col).ToDouble();
  };
  const double ys[3] = { 0.35 * h, 0.5 * h, 0.65 * h };
  const double x0 = rig("ViewportX0", 1) + 20, x1 = rig("ViewportX0", 3) + 20;
  Window->RenderAll();
  const QImage emptyOverview = Window->GetOverviewWidget()->grabFramebuffer();
  for (double y : ys)
  {
    ClickOverview(Window->OverviewPointOf(x0, y));
    ClickOverview(Window->OverviewPointOf(x1, y));
  }
  ASSERT_EQ(Window->GetDistances().size(), 3u);
  // A view the labels' points face: from the south-east, above (the opening view).
  ASSERT_TRUE(Window->GoToBookmark("start", false));
  Window->RenderAll();
  const QImage overview = Window->GetOverviewWidget()->grabFramebuffer();
  const QImage detail = Window->GetDetailWidget()->grabFramebuffer();
  overview.save(QString(URBANLENS_TEMP_DIR) + "/measure_labels_overview.png");
  detail.save(QString(URBANLENS_TEMP_DIR) + "/measure_labels_detail.png");
  std::vector<QPoint> at;
  for (int i = 0; i < 3; ++i)
  {
    const auto& m = Window->GetMeasurements()[i];
    const QString text = QString("%1 m").arg(Window->GetDistances()[i], 0, 'f', 2);
    vtkTextActor* o = Window->GetOverviewLabel(i);
    vtkTextActor* d = Window->GetDetailLabel(i);
    ASSERT_TRUE(o && d);
    EXPECT_EQ(QString(o->GetInput()), text);
    EXPECT_EQ(QString(d->GetInput()), text);
    const QPoint q = Window->OverviewPointOf(0.5 * (x0 + x1), ys[i]);
    at.push_back(q);
    EXPECT_EQ(LabelPixelsNear(emptyOverview, q), 0);
    EXPECT_GT(LabelPixelsNear(overview, q), 20)
      << "label " << i << " drawn on the overview at its segment's middle";
    const std::array<double, 3> mid{ { 0.5 * (m.Points[0][0] + m.Points[1][0]),
      0.5 * (m.Points[0][1] + m.Points[1][1]), 0.5 * (m.Points[0][2] + m.Points[1][2]) } };
    EXPECT_GT(LabelPixelsNear(detail, DetailPointOf(mid)), 20)
      << "label " << i << " drawn in the detail view at its segment's middle";
  }
  // Delete the middle one: select it in the list and press Delete.
  const auto first = Window->GetMeasurements()[0], last = Window->GetMeasurements()[2];
  const double d0 = Window->GetDistances()[0], d2 = Window->GetDistances()[2];
  QListWidget* list = Window->GetMeasurementList();
  for (QDockWidget* dock : Window->findChildren<QDockWidget*>())
    if (dock->windowTitle() == "Measurements")
      dock->raise();
  ActivateWindow();
  list->setCurrentRow(1);
  list->setFocus();
  QTest::keyClick(list, Qt::Key_Delete);
  ASSERT_EQ(Window->GetDistances().size(), 2u) << "one measurement deleted, not all";
  EXPECT_EQ(Window->GetDistances()[0], d0);
  EXPECT_EQ(Window->GetDistances()[1], d2);
  ASSERT_EQ(list->count(), 2);
  EXPECT_EQ(Window->GetMeasurements()[0].Points, first.Points);
  EXPECT_EQ(Window->GetMeasurements()[1].Points, last.Points);
  EXPECT_EQ(Window->GetOverviewLabel(2), nullptr);
  Window->RenderAll();
  const QImage after = Window->GetOverviewWidget()->grabFramebuffer();
  EXPECT_EQ(LabelPixelsNear(after, at[1]), 0) << "its label is gone from the overview";
  EXPECT_EQ(RedNear(after, Window->OverviewPointOf(0.75 * x0 + 0.25 * x1, ys[1])), 0)
    << "and its line";
  EXPECT_GT(RedNear(after, Window->OverviewPointOf(0.75 * x0 + 0.25 * x1, ys[0])), 0)
    << "the others stay";
  EXPECT_GT(LabelPixelsNear(after, at[0]), 20);
  EXPECT_GT(LabelPixelsNear(after, at[2]), 20);
  const QImage detailAfter = Window->GetDetailWidget()->grabFramebuffer();
  EXPECT_GT(LabelPixelsNear(detailAfter,
              DetailPointOf({ { 0.5 * (first.Points[0][0] + first.Points[1][0]),
                0.5 * (first.Points[0][1] + first.Points[1][1]),
                0.5 * (first.Points[0][2] + first.Points[1][2]) } })),
    20);
  EXPECT_EQ(list->currentRow(), 1) << "the next one is selected";
  // Delete again takes the last; Shift+Delete clears.
  QTest::keyClick(list, Qt::Key_Delete);
  EXPECT_EQ(Window->GetDistances(), std::vector<double>{ d0 });
  QTest::keyClick(list, Qt::Key_Delete, Qt::ShiftModifier);
  EXPECT_TRUE(Window->GetDistances().empty());
}
}

namespace
{
// The overview's legend stands beside the panorama: the panorama's last
// columns show on screen what the pass drew there (not the legend), and
// the legend's bar is drawn right of the panorama's right edge.
TEST(AppLegend, BesideThePanoramaNotOverIt)
{
  ASSERT_TRUE(Window->OpenFile(
    QString(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml"));
  ASSERT_TRUE(Window->ComputeSolar(1.0));
  Window->SetColorMap("inferno");
  Window->SetThematicRangeAuto();
  Window->SetColoring(MainWindow::ThematicColors, MainWindow::SurfaceColors);
  Window->GetPanoramaPass()->ResetDisplay();
  Window->RenderAll();
  const QImage img = Window->GetOverviewWidget()->grabFramebuffer();
  const int W = Window->GetPanoramaPass()->GetWidth(), H = Window->GetPanoramaPass()->GetHeight();
  // A grid over the whole panorama (every 6th pixel both ways): where the
  // pass drew a façade in a uniform 5 x 5 neighbourhood, the screen shows
  // that colour, i.e. no legend (or anything else) covers it.
  Window->GetOverviewWidget()->makeCurrent();
  vtkNew<vtkImageData> drawn;
  ASSERT_TRUE(Window->GetPanoramaPass()->ReadBack(
    vtkOpenGLRenderWindow::SafeDownCast(Window->GetOverviewWidget()->renderWindow()), drawn));
  vtkDataArray* color = drawn->GetPointData()->GetArray("Color");
  auto at = [&](int x, int y, int k) {
    return static_cast<int>(color->GetComponent(static_cast<vtkIdType>(y) * W + x, k));
  };
  int compared = 0, same = 0, rightmost = 0;
  for (int py = 3; py < H - 3; py += 6)
    for (int px = 3; px < W - 3; px += 6)
    {
      double p[3], n[3];
      if (!Window->GetNavigation()->Pick(px + 0.5, py + 0.5, p, n))
        continue;
      bool uniform = true;
      for (int dy = -2; dy <= 2 && uniform; ++dy)
        for (int dx = -2; dx <= 2 && uniform; ++dx)
          for (int k = 0; k < 3; ++k)
            uniform = uniform && at(px + dx, py + dy, k) == at(px, py, k);
      if (!uniform)
        continue;
      const QPoint q = Window->OverviewPointOf(px + 0.5, py + 0.5);
      ASSERT_TRUE(img.rect().contains(q));
      const QRgb c = img.pixel(q);
      ++compared;
      const bool ok = std::abs(qRed(c) - at(px, py, 0)) <= 8 &&
        std::abs(qGreen(c) - at(px, py, 1)) <= 8 && std::abs(qBlue(c) - at(px, py, 2)) <= 8;
      same += ok;
      rightmost = ok ? std::max(rightmost, px) : rightmost;
    }
  ASSERT_GT(compared, 500);
  EXPECT_EQ(same, compared) << "panorama pixels covered on screen";
  EXPECT_GT(rightmost, W - 12) << "the panorama's right end is visible";
  // The legend: the colour map's colours right of the panorama.
  unsigned char table[1024];
  ASSERT_TRUE(vtkThematicColorMap::GetTable("inferno", table));
  const int right = Window->OverviewPointOf(W, H / 2.0).x();
  int legend = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = right + 1; x < img.width(); ++x)
    {
      const QRgb c = img.pixel(x, y);
      if (std::max({ qRed(c), qGreen(c), qBlue(c) }) - std::min({ qRed(c), qGreen(c), qBlue(c) }) <
        40)
        continue; // the background, text and greys
      for (int e = 0; e < 256; ++e)
        if (std::abs(qRed(c) - table[4 * e]) <= 3 && std::abs(qGreen(c) - table[4 * e + 1]) <= 3 &&
          std::abs(qBlue(c) - table[4 * e + 2]) <= 3)
        {
          ++legend;
          break;
        }
    }
  EXPECT_GT(legend, 1000) << "the legend's bar is drawn beside the panorama";
  EXPECT_LT(right, img.width() - 100) << "room for the legend";
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::SurfaceColors);
}
}

namespace
{
// ---- The Objects panel, on the LoD3 sample: its tree against the CityGML
// text, and select / hide / isolate against an independent triangulation.
std::string FileText(const QString& file)
{
  QFile f(file);
  f.open(QIODevice::ReadOnly);
  return f.readAll().toStdString();
}

int Elements(const std::string& text, const std::string& element)
{
  int n = 0;
  for (std::size_t at = text.find(element); at != std::string::npos;
       at = text.find(element, at + 1))
    n += text[at + element.size()] == ' ' || text[at + element.size()] == '>';
  return n;
}

QTreeWidgetItem* ItemStarting(QTreeWidget* tree, const QString& prefix, int skip = 0)
{
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    if ((*it)->text(0).startsWith(prefix) && skip-- == 0)
      return *it;
  return nullptr;
}

// Triangles of the oracle's building 0 whose SurfaceId is in `ids` (all when empty).
vtkIdType Triangles(vtkPolyData* t, const std::set<std::string>& ids)
{
  auto* s = vtkStringArray::SafeDownCast(t->GetCellData()->GetAbstractArray("SurfaceId"));
  vtkDataArray* b = t->GetCellData()->GetArray("BuildingIndex");
  vtkIdType n = 0;
  for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
    n += b->GetTuple1(c) == 0 && (ids.empty() || ids.count(s->GetValue(c)));
  return n;
}

// Total area and bounds of the triangles of `t` (of building 0 with SurfaceId
// in `ids` where given): what the drawn pieces are compared by, as they lose
// the string ids.
std::array<double, 7> AreaAndBounds(vtkPolyData* t, const std::set<std::string>* ids = nullptr)
{
  auto* s = vtkStringArray::SafeDownCast(t->GetCellData()->GetAbstractArray("SurfaceId"));
  vtkDataArray* b = t->GetCellData()->GetArray("BuildingIndex");
  std::array<double, 7> r{ { 0, 1e30, -1e30, 1e30, -1e30, 1e30, -1e30 } };
  for (vtkIdType c = 0; c < t->GetNumberOfCells(); ++c)
  {
    if (ids && (b->GetTuple1(c) != 0 || !ids->count(s->GetValue(c))))
      continue;
    vtkIdType n;
    const vtkIdType* p;
    t->GetCellPoints(c, n, p);
    double a[3], bb[3], cc[3];
    t->GetPoint(p[0], a);
    t->GetPoint(p[1], bb);
    t->GetPoint(p[2], cc);
    const double u[3] = { bb[0] - a[0], bb[1] - a[1], bb[2] - a[2] },
                 v[3] = { cc[0] - a[0], cc[1] - a[1], cc[2] - a[2] };
    double x[3];
    vtkMath::Cross(u, v, x);
    r[0] += 0.5 * vtkMath::Norm(x);
    for (const double* q : { a, bb, cc })
      for (int k = 0; k < 3; ++k)
      {
        r[1 + 2 * k] = std::min(r[1 + 2 * k], q[k]);
        r[2 + 2 * k] = std::max(r[2 + 2 * k], q[k]);
      }
  }
  return r;
}

void ExpectSameTriangles(
  const std::array<double, 7>& a, const std::array<double, 7>& b, const char* what)
{
  for (int k = 0; k < 7; ++k)
    EXPECT_NEAR(a[k], b[k], 1e-4) << what << " [" << k << "]";
}

TEST(AppObjects, TreeSelectHideAndIsolate)
{
  const QString file = QString(URBANLENS_DATA_DIR) + "/Building_LOD3-EPSG25832.gml";
  ASSERT_TRUE(Window->OpenFile(file));
  const std::string text = FileText(file);
  QTreeWidget* tree = Window->GetObjectTree();
  ASSERT_EQ(tree->topLevelItemCount(), 1);
  EXPECT_TRUE(tree->topLevelItem(0)->text(0).startsWith("Building "));
  // One item per thematic surface and opening of the file.
  std::map<std::string, int> kinds;
  for (QTreeWidgetItemIterator it(tree); *it; ++it)
    ++kinds[(*it)->text(0).section(' ', 0, 0).toStdString()];
  EXPECT_EQ(kinds["Wall"], Elements(text, "<bldg:WallSurface"));
  EXPECT_EQ(kinds["Roof"], Elements(text, "<bldg:RoofSurface"));
  EXPECT_EQ(kinds["Ground"], Elements(text, "<bldg:GroundSurface"));
  EXPECT_EQ(kinds["Window"], Elements(text, "<bldg:Window"));
  EXPECT_EQ(kinds["Door"], Elements(text, "<bldg:Door"));
  // The first window of the text, under the first wall (the file nests it there).
  const std::string tag = "<bldg:Window gml:id=\"";
  const std::size_t q = text.find(tag) + tag.size();
  const std::string windowId = text.substr(q, text.find('"', q) - q);
  QTreeWidgetItem* window = ItemStarting(tree, QString::fromStdString("Window " + windowId));
  ASSERT_TRUE(window);
  ASSERT_TRUE(window->parent());
  EXPECT_EQ(window->parent(), ItemStarting(tree, "Wall ")) << "under the first wall";
  Surfaces oracle(file);
  vtkPolyData* all = oracle.Triangles->GetOutput();
  const vtkIdType total = Triangles(all, {});
  EXPECT_EQ(Window->GetDetailBuilding()->GetNumberOfCells(), total);

  // Select: the window highlighted (its triangles), and identified.
  tree->setCurrentItem(window);
  ASSERT_TRUE(Window->GetHighlightActor()->GetVisibility());
  vtkPolyData* lit =
    vtkPolyData::SafeDownCast(Window->GetHighlightActor()->GetMapper()->GetInput());
  ASSERT_TRUE(lit);
  EXPECT_EQ(lit->GetNumberOfCells(), Triangles(all, { windowId }));
  const std::set<std::string> windowOnly{ windowId };
  ExpectSameTriangles(
    AreaAndBounds(lit), AreaAndBounds(all, &windowOnly), "the highlight is the window");
  EXPECT_EQ(Window->GetIdentifyPanel()->ValueOf("gml:id").toStdString(), windowId);
  EXPECT_EQ(Window->GetIdentifyPanel()->ValueOf("type"), "Window");
  Window->RenderAll();
  const QImage img = Window->GetDetailWidget()->grabFramebuffer();
  long yellow = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x)
    {
      const QRgb c = img.pixel(x, y);
      yellow += qRed(c) > 240 && qGreen(c) > 190 && qGreen(c) < 220 && qBlue(c) < 20;
    }
  EXPECT_GT(yellow, 50) << "the highlight is drawn";

  // Hide the first wall: it and its openings leave the detail view.
  QTreeWidgetItem* wall = ItemStarting(tree, "Wall ");
  std::set<std::string> wallAndOpenings{ wall->text(0).section(' ', 1).toStdString() };
  for (int c = 0; c < wall->childCount(); ++c)
    wallAndOpenings.insert(wall->child(c)->text(0).section(' ', 1).toStdString());
  EXPECT_EQ(wallAndOpenings.size(), 3u) << "the wall and its two windows";
  tree->setCurrentItem(wall);
  QTest::mouseClick(Window->findChild<QPushButton*>("HideObject"), Qt::LeftButton);
  vtkPolyData* shown = Window->GetDetailBuilding();
  EXPECT_EQ(shown->GetNumberOfCells(), total - Triangles(all, wallAndOpenings));
  std::set<std::string> others;
  {
    auto* ids = vtkStringArray::SafeDownCast(all->GetCellData()->GetAbstractArray("SurfaceId"));
    for (vtkIdType c = 0; c < all->GetNumberOfCells(); ++c)
      if (!wallAndOpenings.count(ids->GetValue(c)))
        others.insert(ids->GetValue(c));
  }
  const double hiddenArea = AreaAndBounds(all, &wallAndOpenings)[0];
  EXPECT_GT(hiddenArea, 1.0);
  EXPECT_NEAR(AreaAndBounds(shown)[0], AreaAndBounds(all, &others)[0], 1e-3)
    << "all but the wall and its windows";
  // Isolate the door: only its triangles, no neighbours.
  const std::string doorTag = "<bldg:Door gml:id=\"";
  const std::size_t d = text.find(doorTag) + doorTag.size();
  const std::string doorId = text.substr(d, text.find('"', d) - d);
  tree->setCurrentItem(ItemStarting(tree, QString::fromStdString("Door " + doorId)));
  QTest::mouseClick(Window->findChild<QPushButton*>("IsolateObject"), Qt::LeftButton);
  const std::set<std::string> doorOnly{ doorId };
  ExpectSameTriangles(
    AreaAndBounds(Window->GetDetailBuilding()), AreaAndBounds(all, &doorOnly), "the door alone");
  EXPECT_EQ(Window->GetDetailBuilding()->GetNumberOfCells(), Triangles(all, { doorId }));
  EXPECT_FALSE(Window->GetNeighbourActor()->GetVisibility());
  // Show all: the whole building and the neighbours again.
  QTest::mouseClick(Window->findChild<QPushButton*>("ShowAllObjects"), Qt::LeftButton);
  EXPECT_EQ(Window->GetDetailBuilding()->GetNumberOfCells(), total);
  EXPECT_TRUE(Window->GetNeighbourActor()->GetVisibility());
}
}

namespace
{
// The detail view's depth buffer (window pixels, bottom-up) as the GPU left it after its last
// frame.
std::vector<float> DetailDepth(int& w, int& h)
{
  Window->GetDetailWidget()->makeCurrent();
  vtkRenderWindow* rw = Window->GetDetailWidget()->renderWindow();
  w = rw->GetSize()[0];
  h = rw->GetSize()[1];
  std::vector<float> z(static_cast<std::size_t>(w) * h, 1.0f);
  rw->GetZbufferData(0, 0, w - 1, h - 1, z.data());
  return z;
}

// The detail view's thematic legend covers no pixel of the model. Oracle:
// the same view rendered without the legend (the legend actor alone hidden,
// the layout kept): its model pixels are where the GPU's depth buffer holds
// geometry, and the legend's pixels are those that differ from it; the view is
// close enough that the building reaches past the right edge, where the
// legend used to stand over it.
TEST(AppLegend, DetailLegendNeverCoversTheModel)
{
  ASSERT_TRUE(Window->OpenFile(
    QString(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml"));
  ASSERT_TRUE(Window->ComputeSolar(1.0));
  Window->SetColorMap("inferno");
  Window->SetThematicRangeAuto();
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::ThematicColors);
  ASSERT_TRUE(Window->GetDetailLegend()->GetVisibility());
  vtkCamera* cam = Window->GetDetailRenderer()->GetActiveCamera();
  cam->Dolly(2.5);
  Window->GetDetailRenderer()->ResetCameraClippingRange();
  Window->statusBar()->showMessage("detail legend");
  Window->RenderAll();
  const QImage with =
    Window->GetDetailWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  Window->GetDetailLegend()->SetVisibility(false);
  Window->RenderAll();
  const QImage without =
    Window->GetDetailWidget()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  // The depth of the frame without the legend (the scalar bar writes depth 0 where it draws).
  int w = 0, h = 0;
  const std::vector<float> z = DetailDepth(w, h);
  ASSERT_EQ(with.width(), w);
  ASSERT_EQ(with.height(), h);
  Window->GetDetailLegend()->SetVisibility(true);
  long legend = 0, model = 0, overlap = 0, modelRightQuarter = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
    {
      const QRgb a = with.pixel(x, y), b = without.pixel(x, y);
      const bool isLegend = std::max({ std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                              std::abs(qBlue(a) - qBlue(b)) }) > 0;
      const bool isModel = z[static_cast<std::size_t>(h - 1 - y) * w + x] < 1.0f;
      legend += isLegend;
      model += isModel;
      overlap += isLegend && isModel;
      modelRightQuarter += isModel && x > w - w / 4 - MainWindow::DetailLegendWidth;
    }
  EXPECT_GT(legend, 2000) << "the legend is drawn";
  EXPECT_GT(model, w * h / 4) << "the model fills much of the view";
  EXPECT_GT(modelRightQuarter, 1000) << "and reaches towards the legend";
  EXPECT_EQ(overlap, 0) << "legend pixels over the model";
  // The legend's strip: the rightmost DetailLegendWidth pixels, no model there.
  long modelInStrip = 0;
  for (int y = 0; y < h; ++y)
    for (int x = w - MainWindow::DetailLegendWidth + 1; x < w; ++x)
      modelInStrip += z[static_cast<std::size_t>(h - 1 - y) * w + x] < 1.0f;
  EXPECT_EQ(modelInStrip, 0);
  // And no legend pixel inside the model's renderer: a strip that only
  // cleared over the model (hiding it in both frames) fails here.
  const double* v = Window->GetDetailRenderer()->GetViewport();
  const int modelRight = static_cast<int>(std::lround(v[2] * w));
  long legendOverModelRenderer = 0, modelAtEdge = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < modelRight; ++x)
    {
      const QRgb a = with.pixel(x, y), b = without.pixel(x, y);
      legendOverModelRenderer += a != b;
    }
    modelAtEdge += z[static_cast<std::size_t>(h - 1 - y) * w + modelRight - 1] < 1.0f;
  }
  EXPECT_EQ(legendOverModelRenderer, 0);
  EXPECT_LE(modelRight, w - MainWindow::DetailLegendWidth + 1) << "the strip is the legend's";
  EXPECT_GT(modelAtEdge, h / 4)
    << modelAtEdge << " of " << h
    << ": the model runs up to the strip (this view would have had it under the legend)";
  // No whole-window screenshot here: on a loaded machine the thematic cells
  // of the wall seen at a grazing angle came out in one of two ways (2 774
  // pixels apart, the cause not found), and the checks above are exact.
  Window->SetColoring(MainWindow::SurfaceColors, MainWindow::SurfaceColors);
  EXPECT_FALSE(Window->GetDetailLegendRenderer()->GetDraw()) << "no strip without the legend";
}

// A measurement label hides while its point is behind the model: a
// measurement on a wall, seen from in front (label shown) and from behind
// the building (hidden). Oracle: the GPU's depth buffer at the measured
// points' pixels, against the points' own depths.
TEST_F(AppMeasure, LabelHiddenWhileItsPointIsBehindTheModel)
{
  Window->SetSnapPixels(0);
  const int h = Window->GetPanoramaPass()->GetHeight();
  const double x0 =
    Window->GetNavigation()->GetRig()->GetValueByName(1, "ViewportX0").ToDouble() + 20;
  ClickOverview(Window->OverviewPointOf(x0, 0.5 * h));
  ClickOverview(Window->OverviewPointOf(x0 + 25, 0.5 * h));
  ASSERT_EQ(Window->GetMeasurements().size(), 1u);
  const auto& m = Window->GetMeasurements()[0];
  const double mid[3] = { 0.5 * (m.Points[0][0] + m.Points[1][0]),
    0.5 * (m.Points[0][1] + m.Points[1][1]), 0.5 * (m.Points[0][2] + m.Points[1][2]) };
  double p[3], n[3];
  ASSERT_TRUE(Window->GetNavigation()->Pick(x0 + 12.5, 0.5 * h, p, n));
  double b[6];
  Window->GetDetailBuilding()->GetBounds(b);
  const double across = std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]));
  vtkCamera* cam = Window->GetDetailRenderer()->GetActiveCamera();
  auto lookFrom = [&](double distance) {
    cam->SetFocalPoint(mid);
    cam->SetPosition(mid[0] + distance * n[0], mid[1] + distance * n[1], mid[2] + distance * n[2]);
    cam->SetViewUp(0, 0, 1);
    Window->GetDetailRenderer()->ResetCameraClippingRange();
    Window->RenderAll();
  };
  // What the depth buffer says: something nearer than point q at its pixel.
  auto hiddenByDepth = [&](const std::array<double, 3>& q) {
    vtkRenderer* ren = Window->GetDetailRenderer();
    ren->SetWorldPoint(q[0], q[1], q[2], 1.0);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    int w = 0, wh = 0;
    const std::vector<float> z = DetailDepth(w, wh);
    const int x = static_cast<int>(d[0]), y = static_cast<int>(d[1]);
    EXPECT_TRUE(x >= 0 && x < w && y >= 0 && y < wh);
    const float depth = z[static_cast<std::size_t>(y) * w + x];
    EXPECT_LT(depth, 1.0f) << "geometry at the point's pixel";
    return depth < d[2] - 1e-4;
  };
  struct View
  {
    const char* Name;
    double Distance;
    bool Hidden;
  };
  for (const View& v :
    { View{ "in front", 12.0, false }, View{ "behind the building", -2.0 * across, true },
      View{ "in front again", 12.0, false } })
  {
    lookFrom(v.Distance);
    vtkTextActor* label = Window->GetDetailLabel(0);
    ASSERT_TRUE(label);
    // Hidden where both measured points are (the rule: shown while one is seen).
    for (const auto& q : m.Points)
      EXPECT_EQ(hiddenByDepth(q), v.Hidden) << v.Name << ": the oracle's verdict";
    EXPECT_EQ(label->GetVisibility() == 0, v.Hidden) << v.Name;
    const QImage img = Window->GetDetailWidget()->grabFramebuffer();
    const int pixels = LabelPixelsNear(img, DetailPointOf({ { mid[0], mid[1], mid[2] } }));
    if (v.Hidden)
      EXPECT_EQ(pixels, 0) << v.Name << ": no label drawn";
    else
      EXPECT_GT(pixels, 20) << v.Name << ": the label drawn";
  }
}

// Navigate frames the façade: after a click on a shipped building's
// tallest façade, the façade's height (the façade table's Top - Bottom, read
// by a separate extractor) projected by the detail camera fills about two
// thirds (HoverCamFill) of the model's part of the view.
TEST(AppNavigate, FramesTheFacadeAtTheHoverCamFill)
{
  const QString file =
    QString(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml";
  ASSERT_TRUE(Window->OpenFile(file));
  Window->SetMode(MainWindow::Navigate);
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.toUtf8().constData());
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  vtkTable* facades = extractor->GetFacadeTable();
  vtkTable* rig = Window->GetNavigation()->GetRig();
  int best = -1;
  double tallest = 0;
  for (vtkIdType c = 0; c < rig->GetNumberOfRows(); ++c)
  {
    const vtkIdType row = rig->GetValueByName(c, "FacadeRow").ToInt();
    const double height = facades->GetValueByName(row, "Top").ToDouble() -
      facades->GetValueByName(row, "Bottom").ToDouble();
    if (height > tallest)
    {
      tallest = height;
      best = static_cast<int>(c);
    }
  }
  ASSERT_GE(best, 0);
  ASSERT_GT(tallest, 2.0);
  // The first view is farther: the test must see the distance change.
  const double tx = 0.5 *
    (rig->GetValueByName(best, "ViewportX0").ToDouble() +
      rig->GetValueByName(best, "ViewportX1").ToDouble());
  const double ty = 0.5 *
    (rig->GetValueByName(best, "ViewportY0").ToDouble() +
      rig->GetValueByName(best, "ViewportY1").ToDouble());
  for (int round = 0; round < 2; ++round)
  {
    // From the opening view, and again from a view twice as far.
    if (round == 1)
    {
      Window->GetDetailRenderer()->GetActiveCamera()->Dolly(0.5);
      Window->RenderAll();
    }
    const QPoint q = Window->OverviewPointOf(tx, ty);
    double px, py, p[3], n[3];
    ASSERT_TRUE(PixelAt(q, px, py));
    ASSERT_TRUE(Window->GetNavigation()->Pick(px, py, p, n));
    ClickOverview(q);
    WaitForFlight();
    Window->RenderAll();
    vtkRenderer* ren = Window->GetDetailRenderer();
    double ends[2];
    for (int e = 0; e < 2; ++e)
    {
      ren->SetWorldPoint(p[0], p[1], p[2] + e * tallest, 1.0);
      ren->WorldToDisplay();
      double d[3];
      ren->GetDisplayPoint(d);
      ends[e] = d[1];
    }
    const int* size = ren->GetSize(); // the renderer's own pixels
    const double fill = (ends[1] - ends[0]) / size[1];
    EXPECT_GE(fill, 0.6) << "round " << round;
    EXPECT_LE(fill, 0.72) << "round " << round;
    std::cout << "Navigate: the façade fills " << fill << " of the view's height (round " << round
              << ")\n";
  }
}
}

int main(int argc, char* argv[])
{
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests))
    return RUN_ALL_TESTS(); // test discovery at build time has no display
  // Recent files, the saved layout and the view settings go to the build
  // tree, not the user's settings; and to a folder of this process's own:
  // ctest runs each test in a process of its own, and settings one test
  // saves on close (a stylization, façade numbers) must not change what
  // the next one shows (its screenshot was taken from the defaults).
  const QByteArray config = QByteArray(URBANLENS_TEMP_DIR) + "/config-" +
    QByteArray::number(QCoreApplication::applicationPid());
  QDir(QString::fromUtf8(config)).removeRecursively();
  qputenv("XDG_CONFIG_HOME", config);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  Window.reset(new MainWindow);
  // The screenshots and pixel positions here are those of one row.
  Window->SetPanoramaLayout(vtkMCOPCameraRig::Strip);
  Window->resize(1280, 900);
  Window->show();
  if (!QTest::qWaitForWindowExposed(Window.get()))
    std::cerr << "warning: the window was not exposed in time\n";
  const int result = RUN_ALL_TESTS();
  Window.reset();
  QDir(QString::fromUtf8(config)).removeRecursively();
  return result;
}

// Identify on a party wall (Berlin BLDG_0003000e002837e8, façade 0): every
// overview pixel on that wall's plane names the building's own wall, the
// surface the panorama draws there, not the neighbour's coincident one.
TEST(AppDistrict, IdentifyOnAPartyWallNamesTheBuildingsOwnWall)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000e002837e8"));
  Window->RenderAll();
  vtkTable* rig = Window->GetNavigation()->GetRig();
  const int building = rig->GetValueByName(0, "BuildingIndex").ToInt();
  vtkIdType row = -1;
  for (vtkIdType r = 0; r < rig->GetNumberOfRows(); ++r)
    if (rig->GetValueByName(r, "FacadeIndex").ToInt() == 0)
      row = r;
  ASSERT_GE(row, 0);
  auto column = [rig, row](const char* name, int k) {
    return vtkDataArray::SafeDownCast(rig->GetColumnByName(name))->GetComponent(row, k);
  };
  Window->GetOverviewWidget()->makeCurrent();
  vtkNew<vtkImageData> image;
  ASSERT_TRUE(Window->GetPanoramaPass()->ReadBack(
    vtkOpenGLRenderWindow::SafeDownCast(Window->GetOverviewWidget()->renderWindow()), image));
  vtkDataArray* camera = image->GetPointData()->GetArray("CameraId");
  vtkDataArray* position = image->GetPointData()->GetArray("WorldPosition");
  ASSERT_TRUE(camera && position);
  int onWall = 0, own = 0;
  QString other;
  for (vtkIdType i = 0; i < camera->GetNumberOfTuples(); i += 13)
  {
    if (camera->GetTuple1(i) != row)
      continue;
    double p[3], off = 0;
    position->GetTuple(i, p);
    for (int k = 0; k < 3; ++k)
      off += (p[k] - column("FocalPoint", k)) * column("Direction", k);
    if (std::fabs(off) > 0.01)
      continue; // not on the wall's plane (a roof seen above it)
    ++onWall;
    Window->Identify(p, building);
    const QString named = Window->GetIdentifyPanel()->ValueOf("building");
    if (named == "BLDG_0003000e002837e8")
      ++own;
    else
      other = named;
  }
  EXPECT_GT(onWall, 300);
  EXPECT_EQ(own, onWall) << "also named: " << other.toStdString();
}

// A measurement belongs to its building: picking another one shows none of
// it (neither listed nor drawn on the new panorama), and it comes back with
// its building.
TEST(AppDistrict, MeasurementsStayWithTheirBuilding)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  const int first = Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  vtkTable* rig = Window->GetNavigation()->GetRig();
  auto x0 = [rig](vtkIdType r) { return rig->GetValueByName(r, "ViewportX0").ToDouble(); };
  const int h = Window->GetPanoramaPass()->GetHeight();
  for (double x : { x0(1) + 5, x0(3) + 5 })
  {
    const QPoint q = Window->OverviewPointOf(x, h * 0.5);
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  }
  ASSERT_EQ(Window->GetDistances().size(), 1u);
  const double distance = Window->GetDistances()[0];
  EXPECT_FALSE(Window->GetPanoramaPass()->GetDisplayPass()->GetMarkers().empty());
  int other = first == 0 ? 1 : 0;
  while (!Window->SelectBuilding(other))
    ++other;
  EXPECT_TRUE(Window->GetDistances().empty()) << "the first building's distance is not listed";
  EXPECT_EQ(Window->GetMeasurementList()->count(), 0);
  EXPECT_TRUE(Window->GetPanoramaPass()->GetDisplayPass()->GetMarkers().empty())
    << "nor drawn on the other building's panorama";
  ASSERT_TRUE(Window->SelectBuilding(first));
  ASSERT_EQ(Window->GetDistances().size(), 1u) << "it comes back with its building";
  EXPECT_EQ(Window->GetDistances()[0], distance);
  EXPECT_FALSE(Window->GetPanoramaPass()->GetDisplayPass()->GetMarkers().empty());
  Window->ClearMeasurements();
  Window->SetMode(MainWindow::Navigate);
}

// Snapping stays within the clicked camera: a click by a wall's edge snaps
// to the corner, which also shows in the next camera (in the rows layout
// perhaps another row); the measurement's ends are drawn where the clicked
// cameras show them (the Berlin courtyard building: two rings, five rows).
TEST(AppDistrict, SnappingKeepsTheClickedCamerasPixels)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b"));
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  vtkTable* rig = Window->GetNavigation()->GetRig();
  auto value = [rig](
                 const char* name, vtkIdType r) { return rig->GetValueByName(r, name).ToDouble(); };
  int outside = 0, ends = 0;
  for (vtkIdType r = 0; r < rig->GetNumberOfRows(); ++r)
  {
    const double x0 = value("ViewportX0", r), x1 = value("ViewportX1", r);
    const double y0 = value("ViewportY0", r), y1 = value("ViewportY1", r);
    if (x1 - x0 < 8)
      continue;
    Window->ClearMeasurements();
    for (double x : { x0 + 1.5, x1 - 1.5 })
    {
      const QPoint q = Window->OverviewPointOf(x, 0.5 * (y0 + y1));
      Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
      Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
    }
    if (Window->GetDistances().size() != 1)
      continue; // a click on background
    for (const auto& s : Window->GetPanoramaPass()->GetDisplayPass()->GetMarkers())
      for (int e = 0; e < 2; ++e)
      {
        ++ends;
        const double x = s[2 * e], y = s[2 * e + 1];
        outside += x < x0 || x > x1 || y < y0 || y > y1;
      }
  }
  Window->ClearMeasurements();
  Window->SetMode(MainWindow::Navigate);
  EXPECT_GT(ends, 20);
  EXPECT_EQ(outside, 0) << "of " << ends << " measurement ends, outside their camera";
}

// A bookmark selects its building: made on one, recalled while another is
// selected, it shows the first one's panorama and view.
TEST(AppDistrict, ABookmarkSelectsItsBuilding)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000f001c079c"));
  auto selected = []() {
    return Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt();
  };
  const int first = selected();
  vtkCamera* cam = Window->GetDetailRenderer()->GetActiveCamera();
  double f[3];
  cam->GetFocalPoint(f);
  cam->SetPosition(f[0] + 40, f[1] - 30, f[2] + 25);
  Window->AddBookmark("first building");
  double expected[3];
  cam->GetPosition(expected);
  int other = first == 0 ? 1 : 0;
  while (!Window->SelectBuilding(other))
    ++other;
  ASSERT_NE(selected(), first);
  ASSERT_TRUE(Window->GoToBookmark("first building", false));
  EXPECT_EQ(selected(), first) << "the bookmark's building is selected again";
  double p[3];
  cam->GetPosition(p);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k], expected[k], 1e-9);
  Window->GetBookmarks()->Remove("first building");
}

// Open Recent keeps absolute, canonical paths: a file opened by a relative
// name (and through "..") reopens from any other working folder.
TEST(AppRecent, StoresAbsoluteCanonicalPaths)
{
  const QString before = QDir::currentPath();
  const QString data = QFileInfo(QString(URBANLENS_DATA_DIR)).canonicalFilePath();
  ASSERT_TRUE(QDir::setCurrent(data));
  const QString relative = "../" + QFileInfo(data).fileName() + "/CityGML_v2.gml";
  const bool opened = Window->OpenFile(relative);
  QDir::setCurrent(before);
  ASSERT_TRUE(opened);
  const QStringList recent = Window->GetRecentFiles();
  ASSERT_FALSE(recent.isEmpty());
  EXPECT_EQ(recent.front().toStdString(), (data + "/CityGML_v2.gml").toStdString());
  EXPECT_TRUE(QFileInfo(recent.front()).isAbsolute());
  EXPECT_TRUE(QFileInfo::exists(recent.front())) << "found from another working folder";
}

namespace
{
// ---- Issue 27, items 8, 13, 14: the view of a building in a block, the
// status bar's prompt and readout, the bookmarks' edits, the shortcuts.

vtkActor* SelectedBuildingActor()
{
  vtkActorCollection* actors = Window->GetDetailRenderer()->GetActors();
  actors->InitTraversal();
  while (vtkActor* a = actors->GetNextActor())
    if (a->GetMapper() && a->GetMapper()->GetInputDataObject(0, 0) == Window->GetDetailBuilding())
      return a;
  return nullptr;
}

// How much of the selected building the detail view shows: rays through a
// grid over the building's projected box (within the view), picked first
// against the building alone (where it is drawn at all), then as the app
// picks a click (what is drawn opaque: see-through neighbours let clicks
// through), named by the hit cell's building id.
struct Coverage
{
  int Own = 0;       // rays on the building alone
  int Shown = 0;     // of those, first meeting the building's own surfaces
  int Neighbour = 0; // of those, first meeting a neighbour
  double Share() const { return this->Own > 0 ? static_cast<double>(this->Shown) / this->Own : 0; }
};

Coverage BuildingCoverage(int building)
{
  Coverage c;
  vtkRenderer* ren = Window->GetDetailRenderer();
  Window->RenderAll();
  vtkActor* own = SelectedBuildingActor();
  if (!own)
    return c;
  double b[6];
  Window->GetDetailBuilding()->GetBounds(b);
  const int* size = ren->GetSize();
  const int* origin = ren->GetOrigin();
  double x0 = 1e30, x1 = -1e30, y0 = 1e30, y1 = -1e30;
  for (int k = 0; k < 8; ++k)
  {
    ren->SetWorldPoint(b[k & 1], b[2 + ((k >> 1) & 1)], b[4 + ((k >> 2) & 1)], 1.0);
    ren->WorldToDisplay();
    const double* q = ren->GetDisplayPoint();
    x0 = std::min(x0, q[0]);
    x1 = std::max(x1, q[0]);
    y0 = std::min(y0, q[1]);
    y1 = std::max(y1, q[1]);
  }
  x0 = std::max(x0, origin[0] + 0.5);
  y0 = std::max(y0, origin[1] + 0.5);
  x1 = std::min(x1, origin[0] + size[0] - 0.5);
  y1 = std::min(y1, origin[1] + size[1] - 0.5);
  if (x1 <= x0 || y1 <= y0)
    return c;
  // Locators: the pick of every ray tests the cells near it only.
  std::vector<vtkSmartPointer<vtkCellLocator>> locators;
  vtkNew<vtkCellPicker> alone, drawn;
  for (vtkCellPicker* p : { alone.GetPointer(), drawn.GetPointer() })
    p->SetTolerance(0);
  for (vtkActor* a : { own, Window->GetNeighbourActor() })
  {
    auto* data = vtkDataSet::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0));
    if (!data || data->GetNumberOfCells() == 0)
      continue;
    auto l = vtkSmartPointer<vtkCellLocator>::New();
    l->SetDataSet(data);
    l->BuildLocator();
    alone->AddLocator(l);
    drawn->AddLocator(l);
    locators.push_back(l);
  }
  alone->PickFromListOn();
  alone->AddPickList(own);
  const int n = 64;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
    {
      const double x = x0 + (i + 0.5) * (x1 - x0) / n, y = y0 + (j + 0.5) * (y1 - y0) / n;
      if (!alone->Pick(x, y, 0, ren))
        continue;
      ++c.Own;
      if (!drawn->Pick(x, y, 0, ren) || !drawn->GetDataSet() || drawn->GetCellId() < 0)
        continue;
      vtkDataArray* ids = drawn->GetDataSet()->GetCellData()->GetArray("BuildingIndex");
      if (!ids)
        continue;
      const int hit = static_cast<int>(ids->GetTuple1(drawn->GetCellId()));
      c.Shown += hit == building;
      c.Neighbour += hit != building;
    }
  return c;
}

// The user takes the detail camera (what a drag starts): the neighbours come back.
void UserTakesTheCamera()
{
  Window->GetDetailWidget()->interactor()->GetInteractorStyle()->InvokeEvent(
    vtkCommand::StartInteractionEvent);
}
}

// Every camera move that ends on the selected building in a dense block
// (the start view, F, a standard view, the end of a sketched flight) sees
// it through the neighbours that hide it: rays through its projected box
// meet its own surfaces where it is drawn at all, and the status bar says
// so. Taking the camera brings the neighbours back; the same rays then
// meet them (the case this is for) and the note goes.
TEST(AppDistrict, EveryFramingMoveSeesTheBuildingThroughItsNeighbours)
{
  Window->SetMode(MainWindow::Navigate); // a mode change brings the neighbours back
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "BLDG_0003000e002837e8"));
  vtkTable* rig = Window->GetNavigation()->GetRig();
  const int selected = rig->GetValueByName(0, "BuildingIndex").ToInt();
  QLabel* note = Window->findChild<QLabel*>("SeeThroughNote");
  ASSERT_NE(note, nullptr);
  std::map<std::string, double> hiddenBefore;
  auto check = [&](const std::string& move) {
    SCOPED_TRACE(move);
    const Coverage on = BuildingCoverage(selected);
    ASSERT_GT(on.Own, 400) << "the building is in the view";
    EXPECT_GE(on.Share(), 0.97) << on.Neighbour << " of " << on.Own << " rays meet a neighbour";
    const std::size_t seeThrough = Window->GetSeeThroughNeighbours().size();
    const bool some = seeThrough > 0;
    EXPECT_EQ(note->isVisible(), some);
    if (some)
      EXPECT_TRUE(note->text().contains("see-through")) << note->text().toStdString();
    UserTakesTheCamera();
    EXPECT_TRUE(Window->GetSeeThroughNeighbours().empty());
    EXPECT_FALSE(note->isVisible()) << "no note without see-through neighbours";
    const Coverage off = BuildingCoverage(selected);
    hiddenBefore[move] = 1 - off.Share();
    std::cout << move << ": " << on.Own << " rays on the building, shown " << on.Share() << " with "
              << seeThrough << " see-through, " << off.Share() << " with the neighbours opaque\n";
  };
  check("start view");

  // Zoom to fit (F) from the north-east, then the view from the south (S): the keys.
  vtkCamera* cam = Window->GetDetailRenderer()->GetActiveCamera();
  double f[3];
  cam->GetFocalPoint(f);
  cam->SetPosition(f[0] + 60, f[1] + 45, f[2] + 35);
  cam->SetViewUp(0, 0, 1);
  ActivateWindow();
  QTest::keyClick(Window.get(), Qt::Key_F);
  check("zoom to fit (F)");
  QTest::keyClick(
    Window.get(), Qt::Key_F); // again, for the screenshot with the neighbours see-through
  Window->RenderAll();
  QTest::qWait(50);
  const QString shot = QString(URBANLENS_TEMP_DIR) + "/block-see-through-after-F.png";
  EXPECT_TRUE(Window->grab().save(shot));
  std::cout << "screenshot: " << shot.toStdString() << "\n";
  UserTakesTheCamera();
  QTest::keyClick(Window.get(), Qt::Key_S);
  check("from the south (S)");

  // A sketch along the party wall (façade 0): the flight ends facing it
  // from inside the next house of the row.
  Window->SetMode(MainWindow::Sketch);
  vtkIdType row = -1;
  for (vtkIdType r = 0; r < rig->GetNumberOfRows(); ++r)
    if (rig->GetValueByName(r, "FacadeIndex").ToInt() == 0)
      row = r;
  ASSERT_GE(row, 0);
  const double x0 = rig->GetValueByName(row, "ViewportX0").ToDouble(),
               x1 = rig->GetValueByName(row, "ViewportX1").ToDouble();
  const double y = 0.5 *
    (rig->GetValueByName(row, "ViewportY0").ToDouble() +
      rig->GetValueByName(row, "ViewportY1").ToDouble());
  const QPoint last = PressAndDragAlong(x0 + 0.2 * (x1 - x0), x0 + 0.8 * (x1 - x0), y, 12);
  Send(Window->GetOverviewWidget(), QEvent::MouseButtonRelease, last, Qt::LeftButton, Qt::NoButton);
  WaitForFlight();
  check("end of a sketched flight");
  Window->SetMode(MainWindow::Navigate);

  for (const auto& h : hiddenBefore)
    std::cout << h.first << ": " << h.second << " of the building hidden by opaque neighbours\n";
  EXPECT_GT(hiddenBefore["start view"], 0.1) << "the block hides the building from the start view";
  EXPECT_GT(hiddenBefore["end of a sketched flight"], 0.1) << "and from the party wall's camera";
}

// The measuring prompt goes when its measurement is finished (the result
// takes its place) or cleared; it had no timeout and stayed.
TEST_F(App, NoStalePromptOnceAMeasurementIsFinished)
{
  Window->SetMode(MainWindow::Measure);
  QWidget* ov = Window->GetOverviewWidget();
  const int h = Window->GetPanoramaPass()->GetHeight();
  auto click = [ov](double x, double y) {
    const QPoint q = Window->OverviewPointOf(x, y);
    Send(ov, QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton);
    Send(ov, QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton);
  };
  const double xa = 0.5 * (Rig("ViewportX0", 1) + Rig("ViewportX1", 1)),
               xb = 0.5 * (Rig("ViewportX0", 2) + Rig("ViewportX1", 2));
  click(xa, h * 0.4);
  EXPECT_TRUE(Window->statusBar()->currentMessage().contains("second point"));
  click(xb, h * 0.4);
  ASSERT_EQ(Window->GetDistances().size(), 1u);
  const QString after = Window->statusBar()->currentMessage();
  EXPECT_FALSE(after.contains("second point")) << after.toStdString();
  EXPECT_EQ(after, QString("distance %1 m").arg(Window->GetDistances()[0], 0, 'f', 2));
  // A first point, then Clear: no prompt for a point that no longer waits.
  click(xa, h * 0.4);
  ASSERT_TRUE(Window->statusBar()->currentMessage().contains("second point"));
  Window->ClearMeasurements();
  EXPECT_FALSE(Window->statusBar()->currentMessage().contains("second point"));
  Window->SetMode(MainWindow::Navigate);
}

// A readout wider than its label is drawn elided in the middle (the façade
// and position at its start and the surface id at its end stay), the
// whole text its tooltip.
TEST(AppStatus, ReadoutElidedInTheMiddleWithTheWholeTextAsTooltip)
{
  ASSERT_TRUE(
    Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
      "DEB_LOD2_UUID_c35a998b-a396-4642-86bf-b64e3dbf4b5b"));
  Window->SetMode(MainWindow::Navigate);
  ReadoutLabel* readout = Window->GetReadout();
  const int width = readout->contentsRect().width();
  QWidget* ov = Window->GetOverviewWidget();
  QString full;
  for (int gx = 1; gx < 16 && full.isEmpty(); ++gx)
    for (int gy = 1; gy < 8 && full.isEmpty(); ++gy)
    {
      Send(ov, QEvent::MouseMove, QPoint(ov->width() * gx / 16, ov->height() * gy / 8),
        Qt::NoButton, Qt::NoButton);
      if (readout->fontMetrics().horizontalAdvance(readout->text()) > width)
        full = readout->text();
    }
  ASSERT_FALSE(full.isEmpty()) << "a readout wider than the label (" << width << " px)";
  const QString shown = readout->GetShownText();
  EXPECT_LE(readout->fontMetrics().horizontalAdvance(shown), width);
  const int cut = shown.indexOf(QChar(0x2026));
  ASSERT_GT(cut, 0) << shown.toStdString();
  const QString left = shown.left(cut), right = shown.mid(cut + 1);
  EXPECT_TRUE(left.startsWith("facade ")) << shown.toStdString();
  EXPECT_TRUE(full.startsWith(left)) << shown.toStdString();
  EXPECT_GT(right.size(), 10) << shown.toStdString();
  EXPECT_TRUE(full.endsWith(right)) << shown.toStdString();
  EXPECT_GT(std::min(left.size(), right.size()), shown.size() / 4) << "cut in the middle";
  // What is drawn: the elided text, as a plain label of the same font,
  // size and alignment draws it.
  QLabel plain;
  plain.setFont(readout->font());
  plain.setPalette(readout->palette());
  plain.setAlignment(readout->alignment());
  plain.setContentsMargins(readout->contentsMargins());
  plain.setFixedSize(readout->size());
  plain.setText(shown);
  // Both painted onto white (a child of the status bar has no background of its own).
  auto painted = [](QWidget* w) {
    QImage image(w->size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    w->render(&image, QPoint(), QRegion(), QWidget::DrawChildren);
    return image;
  };
  const QImage drawn = painted(readout);
  EXPECT_TRUE(drawn == painted(&plain)) << "the label draws its elided text";
  QImage blank(readout->size(), QImage::Format_ARGB32_Premultiplied);
  blank.fill(Qt::white);
  EXPECT_FALSE(drawn == blank) << "and draws something";
  // The tooltip is the whole text.
  QHelpEvent tip(QEvent::ToolTip, QPoint(5, 5), readout->mapToGlobal(QPoint(5, 5)));
  QApplication::sendEvent(readout, &tip);
  EXPECT_EQ(readout->toolTip().toStdString(), full.toStdString());
}

namespace
{
// Answers the next modal dialog of type T (QInputDialog, QMessageBox) once it is shown.
void AnswerInput(const QString& text)
{
  QTimer::singleShot(200, [text]() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* d = qobject_cast<QInputDialog*>(w))
        if (d->isVisible())
        {
          d->setTextValue(text);
          d->accept();
        }
  });
}

void AnswerYes(const QString& title)
{
  QTimer::singleShot(200, [title]() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(w))
        if (box->isVisible() && box->windowTitle() == title)
          box->button(QMessageBox::Yes)->click();
  });
}

std::set<std::string> BookmarkNamesIn(const QString& file)
{
  vtkNew<vtkBookmarkStore> store;
  std::set<std::string> names;
  if (store->Load(file.toStdString()))
    for (const auto& b : store->GetBookmarks())
      names.insert(b.Name);
  return names;
}
}

// Bookmarks added, renamed and deleted through the menu: each saved at
// once and confirmed in the status bar; the file read by a fresh store
// and the window reopening it have the edits ("start", each opening's own
// view, is offered for neither).
TEST(AppBookmarks, RenameAndDeleteFromTheMenuPersist)
{
  const QString model = Temp("renamed.gml");
  QFile::remove(model);
  ASSERT_TRUE(QFile::copy(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml", model));
  QFile::remove(model + ".bookmarks.json");
  ASSERT_TRUE(Window->OpenFile(model));
  vtkCamera* camera = Window->GetDetailRenderer()->GetActiveCamera();
  for (const char* name : { "gable", "roof" })
  {
    camera->Azimuth(30);
    AnswerInput(name);
    MenuAction(*Window, "&Bookmarks", "&Add bookmark...")->trigger();
    EXPECT_TRUE(
      Window->statusBar()->currentMessage().startsWith(QString("bookmark '%1' added").arg(name)))
      << Window->statusBar()->currentMessage().toStdString();
  }
  const double gable = Window->GetBookmarks()->Find("gable")->Position[0];
  EXPECT_EQ(
    BookmarkNamesIn(Window->BookmarkFile()), (std::set<std::string>{ "start", "gable", "roof" }));
  EXPECT_EQ(MenuAction(*Window, "&Rename", "start"), nullptr);
  EXPECT_EQ(MenuAction(*Window, "&Delete", "start"), nullptr);

  QAction* rename = MenuAction(*Window, "&Rename", "gable");
  ASSERT_NE(rename, nullptr);
  AnswerInput("west gable");
  rename->trigger();
  EXPECT_EQ(Window->statusBar()->currentMessage(), "bookmark 'gable' renamed to 'west gable'");
  // A name in use is refused, and says so.
  AnswerInput("roof");
  MenuAction(*Window, "&Rename", "west gable")->trigger();
  EXPECT_TRUE(Window->statusBar()->currentMessage().contains("exists already"));
  QAction* remove = MenuAction(*Window, "&Delete", "roof");
  ASSERT_NE(remove, nullptr);
  AnswerYes("Delete bookmark");
  remove->trigger();
  EXPECT_EQ(Window->statusBar()->currentMessage(), "bookmark 'roof' deleted");

  EXPECT_EQ(
    BookmarkNamesIn(Window->BookmarkFile()), (std::set<std::string>{ "start", "west gable" }))
    << "a fresh store reads the edits from the file";
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
  ASSERT_TRUE(Window->OpenFile(model));
  EXPECT_EQ(Window->GetBookmarks()->Find("gable"), nullptr);
  EXPECT_EQ(Window->GetBookmarks()->Find("roof"), nullptr);
  ASSERT_NE(Window->GetBookmarks()->Find("west gable"), nullptr);
  EXPECT_EQ(Window->GetBookmarks()->Find("west gable")->Position[0], gable) << "the same view";
}

namespace
{
// Whether `a` is an entry of the main window's own menus or toolbars (not
// the city window's, a child of it too).
bool InTheMainWindowsMenus(QAction* a)
{
  if (Window->actions().contains(a))
    return true;
  for (QWidget* w : a->associatedWidgets())
    for (QWidget* p = w; p; p = p->parentWidget())
    {
      if (p == static_cast<QWidget*>(Window->menuBar()) ||
        (qobject_cast<QToolBar*>(p) && p->parentWidget() == Window.get()))
        return true;
      if (p->isWindow() && !qobject_cast<QMenu*>(p))
        break;
    }
  return false;
}
}

// Help > Keyboard and mouse lists every shortcut of the window's actions
// (enumerated here, not through the menus the text is built from), each
// beside its entry's name, and the mouse in both views.
TEST(AppWindow, KeyboardAndMouseListsEveryShortcutOfTheMenus)
{
  const QString text = MenuController::KeyboardAndMouse(Window.get());
  // Its rows: keys, then where the entry is ("View › Zoom to fit").
  std::vector<std::pair<QStringList, QString>> rows;
  QRegularExpression row("<tr><td><b>(.*?)</b></td><td>(.*?)</td></tr>");
  for (auto it = row.globalMatch(text); it.hasNext();)
  {
    const auto m = it.next();
    rows.emplace_back(m.captured(1).split(", "), m.captured(2));
  }
  int listed = 0;
  for (QAction* a : Window->findChildren<QAction*>())
  {
    if (a->shortcuts().isEmpty() || !InTheMainWindowsMenus(a))
      continue;
    const QString name = QString(a->text()).remove('&').toHtmlEscaped();
    for (const QKeySequence& k : a->shortcuts())
    {
      const QString key = k.toString(QKeySequence::NativeText).toHtmlEscaped();
      const bool found = std::any_of(rows.begin(), rows.end(),
        [&](const auto& r) { return r.first.contains(key) && r.second.endsWith(" › " + name); });
      EXPECT_TRUE(found) << key.toStdString() << " for " << name.toStdString();
    }
    ++listed;
  }
  std::cout << listed << " actions with shortcuts, " << rows.size() << " rows\n";
  EXPECT_GE(listed, 20);
  EXPECT_GE(static_cast<int>(rows.size()), listed) << "and the mouse's";
  for (const char* mouse : { "Wheel", "Left drag", "Shift+left drag", "Hover" })
    EXPECT_TRUE(text.contains(mouse)) << mouse;
  // The Help entry shows that text, within the screen's height.
  QString shown;
  int height = 0;
  QTimer::singleShot(300, [&shown, &height]() {
    for (QWidget* w : QApplication::topLevelWidgets())
      if (auto* dialog = qobject_cast<QDialog*>(w))
        if (dialog->isVisible() && dialog->objectName() == "KeyboardAndMouse")
        {
          if (auto* browser = dialog->findChild<QTextBrowser*>())
            shown = browser->toPlainText();
          height = dialog->frameGeometry().height();
          dialog->reject();
        }
  });
  QAction* help = MenuAction(*Window, "&Help", "&Keyboard and mouse");
  ASSERT_NE(help, nullptr);
  help->trigger();
  QTextDocument expected;
  expected.setHtml(text);
  EXPECT_EQ(shown.toStdString(), expected.toPlainText().toStdString());
  EXPECT_GT(height, 0);
  EXPECT_LE(height, QGuiApplication::primaryScreen()->availableGeometry().height());
}
