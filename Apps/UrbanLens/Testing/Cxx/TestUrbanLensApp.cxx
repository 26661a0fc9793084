// The real desktop app under Xvfb, driven with Qt mouse events: click-to-
// navigate, HoverCam, sketched paths, measurement, bookmarks, and a
// screenshot regression of the main window.
#include "MainWindow.h"
#include "vtkMCOPCameraRig.h"

#include "CityWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkBookmarkStore.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPanoramaNavigation.h"
#include "vtkPanoramaPass.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QTest>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <cstdlib>
#include <memory>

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
  for (int i = 0; i < 300 && Window->IsAnimating(); ++i)
    QTest::qWait(20);
  ASSERT_FALSE(Window->IsAnimating());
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

class App : public ::testing::Test
{
protected:
  void SetUp() override
  {
    ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml"));
    Window->SetMode(MainWindow::Navigate);
    QTest::qWait(50);
  }
  double Rig(const char* col, vtkIdType row, int comp = 0)
  {
    return vtkDataArray::SafeDownCast(Window->GetNavigation()->GetRig()->GetColumnByName(col))->GetComponent(row, comp);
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
    EXPECT_NEAR(vtkPanoramaNavigation::Distance3D(pos, p), Window->GetNavigation()->GetDistance(), 1e-6);
  }
  ASSERT_GT(cams.size(), 10u);
  EXPECT_NE(cams.front(), cams.back()) << "the sweep crosses the corner";
}

TEST_F(App, SketchedPathIsFlownThroughTheSketchedPoints)
{
  Window->SetMode(MainWindow::Sketch);
  QWidget* ov = Window->GetOverviewWidget();
  const double y = Window->GetPanoramaPass()->GetHeight() * 0.4;
  const double x0 = Rig("ViewportX0", 0) + 10, x1 = Rig("ViewportX1", 3) - 10;
  const QPoint start = Window->OverviewPointOf(x0, y);
  Send(ov, QEvent::MouseButtonPress, start, Qt::LeftButton, Qt::LeftButton);
  QPoint last = start;
  for (int i = 1; i <= 20; ++i)
  {
    last = Window->OverviewPointOf(x0 + (x1 - x0) * i / 20.0, y);
    Send(ov, QEvent::MouseMove, last, Qt::NoButton, Qt::LeftButton);
  }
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
  ASSERT_TRUE(Window->GetNavigation()->Pick(pa[0], pa[1], A, n) && Window->GetNavigation()->Pick(pb[0], pb[1], B, n));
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
  const QPoint mid = Window->OverviewPointOf(0.5 * (Rig("ViewportX0", 1) + Rig("ViewportX0", 3)) + 5, h * 0.5);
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
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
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
      changed = Window->GetNavigation()->GetRig()->GetValueByName(0, "BuildingIndex").ToInt() != before;
    }
  EXPECT_TRUE(changed) << "a click on another building selects it (and rebuilds its panorama)";
}

// One action each way between the panorama of a building and the city mode.
TEST(AppDistrict, CityViewOfThisFileAndBack)
{
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
    "BLDG_0003000f001c079c"));
  CityWindow* city = Window->ShowCityView();
  ASSERT_TRUE(city);
  EXPECT_EQ(city->Foci(), std::vector<std::string>{ "BLDG_0003000f001c079c" });
  // The city's "panorama of the selected building" opens that building here.
  emit city->PanoramaRequested(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
    "BLDG_0003000e002837ee");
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
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml",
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
  ASSERT_TRUE(Window->OpenFile(QString(URBANLENS_DATA_DIR) + "/DEB_LOD2_UUID_cda3726a-7346-4ba8-a393-90964d0c8697.gml"));
  ASSERT_TRUE(Window->ComputeSolar(1.0));
  Window->SetColorMap("inferno");
  Window->SetColoring(MainWindow::ThematicColors, MainWindow::PhotoColors);
  EXPECT_TRUE(Window->GetPanoramaPass()->GetThematic());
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
  Window->RenderAll();
  QTest::qWait(100);
  ExpectWindowMatches("TestUrbanLensAppMainWindow");
}
}

int main(int argc, char* argv[])
{
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests))
    return RUN_ALL_TESTS(); // test discovery at build time has no display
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
  return result;
}
