// SPDX-License-Identifier: BSD-3-Clause
// The app's city mode under Xvfb: clicks set the focus (ctrl adds and
// removes), the zoom animation ends on the building, a bad file leaves the
// city shown, and the focus reaches the rendered picture.
#include "CityWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkBuildingLevelOfDetail.h"
#include "vtkCamera.h"
#include "vtkCellPicker.h"
#include "vtkCityView.h"
#include "vtkCityViewLegend.h"
#include "vtkCityViewSetup.h"
#include "vtkFocusStyleWeights.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMultiStylePass.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QMainWindow>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QSurfaceFormat>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <vector>

namespace
{
const char* Berlin = URBANLENS_DATA_DIR "/berlin_open_data_sample_data.citygml";
std::unique_ptr<CityWindow> Window;

void WaitForFlight()
{
  for (int i = 0; i < 300 && Window->IsAnimating(); ++i)
    QTest::qWait(20);
  ASSERT_FALSE(Window->IsAnimating());
}

// A grid of widget points that hit a building, with the building hit.
std::vector<std::pair<QPoint, std::string>> Hits()
{
  std::vector<std::pair<QPoint, std::string>> hits;
  const QSize s = Window->GetWidget()->size();
  for (int y = s.height() / 6; y < s.height(); y += s.height() / 6)
    for (int x = s.width() / 8; x < s.width(); x += s.width() / 8)
    {
      const std::string id = Window->BuildingAt(QPoint(x, y));
      if (!id.empty())
        hits.emplace_back(QPoint(x, y), id);
    }
  return hits;
}
}

TEST(CityWindow, ClicksSetAndToggleTheFocus)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  Window->Render();
  auto hits = Hits();
  ASSERT_GE(hits.size(), 4u);
  // A plain click: that building alone, and the camera flies to it.
  Window->ClickAt(hits[0].first, false);
  EXPECT_EQ(Window->Foci(), std::vector<std::string>{ hits[0].second });
  EXPECT_TRUE(Window->IsAnimating());
  WaitForFlight();
  vtkNew<vtkCamera> expected;
  ASSERT_TRUE(Window->GetView()->FocusCamera(
    hits[0].second, Window->GetRenderer()->GetActiveCamera(), expected));
  double f[3], e[3];
  Window->GetRenderer()->GetActiveCamera()->GetFocalPoint(f);
  expected->GetFocalPoint(e);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(f[k], e[k], 1e-6);

  // Ctrl-click on another building adds it; again removes it.
  hits = Hits();
  std::string other;
  QPoint at;
  for (const auto& h : hits)
    if (h.second != Window->Foci()[0])
    {
      other = h.second;
      at = h.first;
      break;
    }
  ASSERT_FALSE(other.empty());
  Window->ClickAt(at, true);
  EXPECT_EQ(Window->Foci().size(), 2u);
  EXPECT_FALSE(Window->IsAnimating());
  Window->ClickAt(at, true);
  EXPECT_EQ(Window->Foci().size(), 1u);
}

TEST(CityWindow, AFocusChangeChangesThePicture)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  ASSERT_TRUE(Window->FocusOn("BLDG_0003000e002837ee", false));
  auto grab = [] {
    Window->Render();
    vtkNew<vtkUnsignedCharArray> px;
    vtkRenderWindow* w = Window->GetWidget()->renderWindow();
    w->GetPixelData(0, 0, w->GetSize()[0] - 1, w->GetSize()[1] - 1, 0, px);
    return std::vector<unsigned char>(
      px->GetPointer(0), px->GetPointer(0) + px->GetNumberOfValues());
  };
  const auto before = grab();
  const int uploads = Window->GetView()->GetPass()->GetTableUploads();
  Window->GetView()->GetWeights()->SetZones(1, 2, 3); // nearly all lines
  const auto after = grab();
  EXPECT_EQ(Window->GetView()->GetPass()->GetTableUploads(), uploads + 1);
  long differing = 0;
  for (std::size_t i = 0; i < before.size(); ++i)
    differing += before[i] != after[i];
  EXPECT_GT(differing, 10000);
}

// A click's flight blends the styles too: during it the pass is in a focus
// transition whose fraction grows, at its end the new focus alone is drawn,
// and no geometry was uploaded.
TEST(CityWindow, TheStylesBlendToTheNewFocusOverTheFlight)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  ASSERT_TRUE(Window->FocusOn("BLDG_0003000e002837ee", false));
  Window->Render();
  vtkMultiStylePass* pass = Window->GetView()->GetPass();
  EXPECT_FALSE(pass->InFocusTransition());
  vtkPolyData* geometry =
    vtkPolyData::SafeDownCast(Window->GetView()->GetBuildingActor()->GetMapper()->GetInput());
  ASSERT_NE(geometry, nullptr);
  const vtkMTimeType geometryTime = geometry->GetMTime();
  ASSERT_TRUE(Window->FocusOn("BLDG_0003000f001c079c", true));
  EXPECT_TRUE(pass->InFocusTransition());
  EXPECT_EQ(pass->GetTransitionFraction(), 0.0) << "the flight starts at the old focus";
  // The fraction follows the flight's clock; under load one frame may take
  // the whole 0.7 s, so it is checked to grow only where frames were seen.
  std::vector<double> seen;
  for (int i = 0; i < 300 && Window->IsAnimating(); ++i)
  {
    QTest::qWait(20);
    if (Window->IsAnimating())
      seen.push_back(pass->GetTransitionFraction());
  }
  ASSERT_FALSE(Window->IsAnimating());
  for (std::size_t i = 1; i < seen.size(); ++i)
    EXPECT_GE(seen[i], seen[i - 1]);
  if (seen.size() >= 3)
    EXPECT_GT(seen.back(), seen.front()) << "the fraction never moved during the flight";
  EXPECT_FALSE(pass->InFocusTransition());
  EXPECT_EQ(pass->GetTransitionFraction(), 1.0);
  EXPECT_EQ(geometry->GetMTime(), geometryTime);
}

// The legend beside the city follows the panel's zones and metric, and the
// panel's check box takes it away.
TEST(CityWindow, TheLegendFollowsThePanel)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  vtkCityViewLegend* legend = Window->GetLegend();
  vtkRenderWindow* w = Window->GetWidget()->renderWindow();
  EXPECT_TRUE(w->HasRenderer(legend->GetRenderer()));
  const auto sliders = Window->findChildren<QSlider*>();
  ASSERT_GE(sliders.size(), 3);
  sliders[2]->setValue(sliders[2]->value() + 10);
  const std::string row3 = legend->GetRowText(3);
  EXPECT_EQ(row3, "Lines: beyond " + std::to_string(sliders[2]->value()) + " m");
  auto* metric = Window->findChild<QComboBox*>("Metric");
  ASSERT_NE(metric, nullptr);
  metric->setCurrentIndex(vtkFocusStyleWeights::BuildingRank);
  EXPECT_EQ(legend->GetTitle(), "Buildings by rank of distance from a focus");
  metric->setCurrentIndex(vtkFocusStyleWeights::Ground2D);
  for (QCheckBox* box : Window->findChildren<QCheckBox*>())
    if (box->text() == "zone legend")
      box->setChecked(false);
  EXPECT_FALSE(w->HasRenderer(legend->GetRenderer()));
  for (QCheckBox* box : Window->findChildren<QCheckBox*>())
    if (box->text() == "zone legend")
      box->setChecked(true);
  EXPECT_TRUE(w->HasRenderer(legend->GetRenderer()));
}

// City navigation: a wheel step over a building zooms towards it (the
// building stays under the cursor and comes nearer), Reset camera (R)
// returns to the opening view, and the panel greys out what the metric
// does not use.
TEST(CityWindow, TheWheelZoomsTowardsTheCursorAndRResets)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  Window->Render();
  vtkCamera* camera = Window->GetRenderer()->GetActiveCamera();
  vtkNew<vtkCamera> opening;
  opening->DeepCopy(camera);
  auto hits = Hits();
  ASSERT_FALSE(hits.empty());
  // A hit away from the view's centre: zooming to the centre would move it.
  const QSize size = Window->GetWidget()->size();
  std::pair<QPoint, std::string> hit = hits[0];
  for (const auto& h : hits)
    if ((h.first - QPoint(size.width() / 2, size.height() / 2)).manhattanLength() >
      (hit.first - QPoint(size.width() / 2, size.height() / 2)).manhattanLength())
      hit = h;
  vtkNew<vtkCellPicker> picker;
  const double ratio = Window->GetWidget()->devicePixelRatioF();
  const int h = Window->GetWidget()->renderWindow()->GetSize()[1];
  ASSERT_TRUE(
    picker->Pick(hit.first.x() * ratio, h - 1 - hit.first.y() * ratio, 0.0, Window->GetRenderer()));
  double target[3], eye[3];
  picker->GetPickPosition(target);
  camera->GetPosition(eye);
  const double before = std::sqrt(vtkMath::Distance2BetweenPoints(eye, target));
  QWheelEvent wheel(QPointF(hit.first), QPointF(Window->GetWidget()->mapToGlobal(hit.first)),
    QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(Window->GetWidget(), &wheel);
  camera->GetPosition(eye);
  const double after = std::sqrt(vtkMath::Distance2BetweenPoints(eye, target));
  EXPECT_LT(after, before * 0.95) << "the wheel did not zoom in";
  EXPECT_GT(after, before * 0.6) << "one wheel step zoomed too far";
  Window->Render();
  EXPECT_EQ(Window->BuildingAt(hit.first), hit.second) << "the building left the cursor";

  QAction* reset = nullptr;
  for (QAction* a : Window->findChildren<QAction*>())
    if (a->text() == "&Reset camera")
      reset = a;
  ASSERT_NE(reset, nullptr);
  EXPECT_EQ(reset->shortcut(), QKeySequence("R"));
  reset->trigger();
  double p[3], q[3];
  camera->GetPosition(p);
  opening->GetPosition(q);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(p[k], q[k], 1e-6);

  auto* metric = Window->findChild<QComboBox*>("Metric");
  ASSERT_NE(metric, nullptr);
  const auto sliders = Window->findChildren<QSlider*>();
  const auto spins = Window->findChildren<QSpinBox*>();
  ASSERT_GE(sliders.size(), 3);
  ASSERT_GE(spins.size(), 3);
  metric->setCurrentIndex(vtkFocusStyleWeights::BuildingRank);
  EXPECT_FALSE(sliders[0]->isEnabled());
  EXPECT_TRUE(spins[0]->isEnabled());
  metric->setCurrentIndex(vtkFocusStyleWeights::Ground2D);
  EXPECT_TRUE(sliders[0]->isEnabled());
  EXPECT_FALSE(spins[0]->isEnabled());
}

// The city window has a File menu: Close window (Ctrl+W) and Quit (Ctrl+Q),
// which closes every window of the process, not just this one.
TEST(CityWindow, QuitClosesEveryWindow)
{
  QAction* quit = nullptr;
  QAction* close = nullptr;
  for (QAction* a : Window->findChildren<QAction*>())
  {
    if (a->text() == "&Quit")
      quit = a;
    if (a->text() == "&Close window")
      close = a;
  }
  ASSERT_NE(quit, nullptr);
  ASSERT_NE(close, nullptr);
  EXPECT_EQ(quit->shortcut(), QKeySequence(QKeySequence::Quit));
  EXPECT_EQ(close->shortcut(), QKeySequence(QKeySequence::Close));
  QMainWindow other;
  other.show();
  Window->show();
  ASSERT_TRUE(other.isVisible());
  quit->trigger();
  EXPECT_FALSE(other.isVisible()) << "Quit left another window open";
  EXPECT_FALSE(Window->isVisible());
  Window->show();
  close->trigger();
  EXPECT_FALSE(Window->isVisible());
  Window->show();
}

// What reading left out is said in the window: Berlin's 12 polygons that
// cannot be triangulated are counted in the status bar and listed under
// View > Reading messages, without VTK's file and line noise.
TEST(CityWindow, WhatReadingLeftOutIsShownInTheWindow)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  const QStringList messages = Window->ReadingMessages();
  ASSERT_FALSE(messages.isEmpty());
  bool triangulation = false;
  for (const QString& m : messages)
  {
    EXPECT_FALSE(m.contains(".cxx, line")) << m.toStdString();
    triangulation = triangulation || m.contains("12 polygon(s) could not be triangulated");
  }
  EXPECT_TRUE(triangulation) << messages.join(" | ").toStdString();
  EXPECT_TRUE(Window->statusBar()->currentMessage().contains(
    QString("%1 warning(s) while reading").arg(messages.size())))
    << Window->statusBar()->currentMessage().toStdString();
  // A clean file: no messages, nothing in the status bar.
  ASSERT_TRUE(
    Window->OpenFile(URBANLENS_DATA_DIR "/FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml", true));
  EXPECT_TRUE(Window->ReadingMessages().isEmpty())
    << Window->ReadingMessages().join(" | ").toStdString();
}

namespace
{
// Whether the ground circle of `radius` around `centre` (at the city's foot
// and top) lies in the view, by the renderer's own world-to-view mapping.
bool CircleInView(
  vtkRenderer* renderer, const double centre[3], double radius, double z0, double z1)
{
  for (int k = 0; k < 64; ++k)
    for (double z : { z0, z1 })
    {
      const double t = 2.0 * vtkMath::Pi() * k / 64;
      renderer->SetWorldPoint(
        centre[0] + radius * std::cos(t), centre[1] + radius * std::sin(t), z, 1.0);
      renderer->WorldToView();
      double v[3];
      renderer->GetViewPoint(v);
      if (std::abs(v[0]) > 1.001 || std::abs(v[1]) > 1.001)
        return false;
    }
  return true;
}
}

// The app frames as the CLI does: on opening the city's centre at the
// middle of the view with the outer zone d2 around it in view (or the
// city, where it is smaller), and after a focus change the building's
// centre at the middle, its d2 zone in view, seen from 45 degrees.
TEST(CityWindow, TheViewFramesTheFocusAndItsOuterZone)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  Window->Render();
  vtkRenderer* renderer = Window->GetRenderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  double b[6];
  Window->GetView()->GetBuildingActor()->GetMapper()->GetInput()->GetBounds(b);
  double f[3], eye[3];
  camera->GetFocalPoint(f);
  EXPECT_NEAR(f[0], 0.5 * (b[0] + b[1]), 1e-6);
  EXPECT_NEAR(f[1], 0.5 * (b[2] + b[3]), 1e-6);
  const double cityRadius = 0.5 * std::hypot(b[1] - b[0], b[3] - b[2]);
  EXPECT_TRUE(CircleInView(renderer, f, std::min(200.0, cityRadius), b[4], b[5]));
  ASSERT_TRUE(Window->FocusOn("BLDG_0003000e002837ee", false));
  Window->Render();
  vtkNew<vtkCamera> building;
  ASSERT_TRUE(Window->GetView()->FocusCamera("BLDG_0003000e002837ee", camera, building));
  double c[3];
  building->GetFocalPoint(c);
  camera->GetFocalPoint(f);
  camera->GetPosition(eye);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(f[k], c[k], 1e-6) << "the focus is not at the middle of the view";
  const double elevation = vtkMath::DegreesFromRadians(
    std::atan2(eye[2] - f[2], std::hypot(eye[0] - f[0], eye[1] - f[1])));
  EXPECT_NEAR(elevation, 45.0, 0.5);
  // The zone around the focus, clipped to the city's extent from it.
  double reach = 0.0;
  for (int i = 0; i < 4; ++i)
    reach = std::max(reach, std::hypot(b[i & 1] - c[0], b[2 + ((i >> 1) & 1)] - c[1]));
  EXPECT_TRUE(CircleInView(renderer, c, std::min(200.0, reach), b[4], b[5]))
    << "the outer zone is not in view";
  // ... and not a tiny city in a big frame: a circle twice as large is not.
  EXPECT_FALSE(CircleInView(renderer, c, 2.0 * std::min(200.0, reach), b[4], b[5]));
}

TEST(CityWindow, ABadFileKeepsTheCityShownAndUnknownIdsAreRefused)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  EXPECT_FALSE(Window->OpenFile(URBANLENS_DATA_DIR "/SOURCES.md", true));
  EXPECT_FALSE(Window->FocusOn("no such building", false));
  EXPECT_TRUE(Window->FocusOn("BLDG_0003000f001c079c", false));
  EXPECT_EQ(Window->Foci(), std::vector<std::string>{ "BLDG_0003000f001c079c" });
}

// The panel's "Focus where" field: the foci are the buildings the file's
// text gives the roof type 2100 (no BuildingParts there: each building's
// attributes lie between its start tag and the next one's).
TEST(CityWindow, FocusWhereFocusesTheMatchingBuildings)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  std::ifstream in(Berlin, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string t = text.str(), start = "<bldg:Building gml:id=\"";
  std::set<std::string> expected;
  for (std::size_t at = t.find(start); at != std::string::npos;)
  {
    const std::size_t next = t.find(start, at + 1);
    const std::string part =
      t.substr(at, next == std::string::npos ? std::string::npos : next - at);
    if (part.find("<bldg:roofType>2100<") != std::string::npos)
      expected.insert(part.substr(start.size(), part.find('"', start.size()) - start.size()));
    at = next;
  }
  ASSERT_EQ(expected.size(), 5u);
  auto* where = Window->findChild<QLineEdit*>("FocusWhere");
  ASSERT_NE(where, nullptr);
  where->setText("roofType=2100");
  QTest::keyClick(where, Qt::Key_Return);
  const auto foci = Window->Foci();
  EXPECT_EQ(std::set<std::string>(foci.begin(), foci.end()), expected);
  // Refused: the foci stay.
  QString error;
  EXPECT_FALSE(Window->FocusWhere("roofTyp=2100", &error));
  EXPECT_TRUE(error.contains("'roofTyp'")) << error.toStdString();
  EXPECT_FALSE(Window->FocusWhere("roofType=1000", &error)) << "37 buildings, 16 foci at most";
  EXPECT_EQ(Window->Foci(), foci);
}

namespace
{
std::vector<unsigned char> Picture()
{
  Window->Render();
  vtkNew<vtkUnsignedCharArray> px;
  vtkRenderWindow* w = Window->GetWidget()->renderWindow();
  w->GetPixelData(0, 0, w->GetSize()[0] - 1, w->GetSize()[1] - 1, 0, px);
  return std::vector<unsigned char>(px->GetPointer(0), px->GetPointer(0) + px->GetNumberOfValues());
}
}

// Save, change everything, open: the same settings, foci, camera and picture.
TEST(CityWindow, FocusSetupsRoundTrip)
{
  ASSERT_TRUE(Window->OpenFile(Berlin, true));
  ASSERT_TRUE(Window->FocusOn("BLDG_0003000e002837ee", false));
  ASSERT_TRUE(Window->ToggleFocus("BLDG_0003000f001c079c"));
  QComboBox* metric[3] = { Window->findChild<QComboBox*>("Metric"), nullptr,
    Window->findChild<QComboBox*>("MultiFocus") };
  ASSERT_TRUE(metric[0] && metric[2]);
  metric[0]->setCurrentIndex(vtkFocusStyleWeights::CityBlock2D);
  metric[2]->setCurrentIndex(vtkFocusStyleWeights::InverseDistance);
  vtkCamera* camera = Window->GetRenderer()->GetActiveCamera();
  camera->Azimuth(25.0);
  Window->GetRenderer()->ResetCameraClippingRange();
  const auto foci = Window->Foci();
  const auto before = Picture();
  double position[3];
  camera->GetPosition(position);
  const std::string path = std::string(URBANLENS_TEMP_DIR) + "/citywindow_setup.json";
  QString error;
  ASSERT_TRUE(Window->SaveSetup(QString::fromStdString(path), &error)) << error.toStdString();

  ASSERT_TRUE(Window->FocusOn("BLDG_0003000f001c079c", false));
  metric[0]->setCurrentIndex(vtkFocusStyleWeights::Euclidean3D);
  metric[2]->setCurrentIndex(vtkFocusStyleWeights::NearestFocus);
  ASSERT_NE(Picture(), before);

  ASSERT_TRUE(Window->OpenSetup(QString::fromStdString(path), &error)) << error.toStdString();
  EXPECT_EQ(Window->Foci(), foci);
  EXPECT_EQ(metric[0]->currentIndex(), vtkFocusStyleWeights::CityBlock2D);
  EXPECT_EQ(metric[2]->currentIndex(), vtkFocusStyleWeights::InverseDistance);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(camera->GetPosition()[k], position[k], 1e-6);
  EXPECT_EQ(Picture(), before);

  // A document the panel cannot hold changes nothing and names the key.
  {
    std::ofstream(path) << R"({"zones": [10.5, 20, 30], "metric": "3d"})";
  }
  EXPECT_FALSE(Window->OpenSetup(QString::fromStdString(path), &error));
  EXPECT_TRUE(error.contains("key 'zones'")) << error.toStdString();
  EXPECT_EQ(metric[0]->currentIndex(), vtkFocusStyleWeights::CityBlock2D);
  std::remove(path.c_str());
}

// The City panel's importance-LoD box: the far buildings of a multi-LoD file
// drawn from their LoD1 (read when the file opened); a setup keeps the box.
TEST(CityWindow, TheImportanceLodBoxDrawsFarBuildingsFromTheirLoD1)
{
  ASSERT_TRUE(Window->OpenFile(URBANLENS_DATA_DIR "/multi_lod.json", true));
  auto* box = Window->findChild<QCheckBox*>("ImportanceLod");
  ASSERT_NE(box, nullptr);
  EXPECT_FALSE(box->isChecked()) << "off by default";
  EXPECT_FALSE(Window->GetView()->GetImportanceLOD());
  ASSERT_TRUE(Window->FocusOn("6751773", false));
  vtkBuildingLevelOfDetail* lod = Window->GetView()->GetLevelOfDetail();
  box->setChecked(true);
  Picture();
  EXPECT_TRUE(Window->GetView()->GetImportanceLOD());
  const int coarse = lod->GetNumberOfFileCoarseBuildings();
  EXPECT_GT(coarse, 0);
  EXPECT_LT(coarse, 10);
  EXPECT_EQ(lod->GetNumberOfBlockBuildings(), 0) << "every building of the file has its LoD1";
  const std::vector<int> forms = lod->GetBuildingForms();
  // Another focus, other far buildings, from the same read.
  ASSERT_TRUE(Window->FocusOn("3194274", false));
  Picture();
  EXPECT_GT(lod->GetNumberOfFileCoarseBuildings(), 0);
  EXPECT_NE(lod->GetBuildingForms(), forms);

  const std::string path = std::string(URBANLENS_TEMP_DIR) + "/citywindow_lod_setup.json";
  QString error;
  ASSERT_TRUE(Window->SaveSetup(QString::fromStdString(path), &error)) << error.toStdString();
  {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    // The document's own reader: the key as saved.
    vtkNew<vtkCityViewSetup> saved;
    std::string why;
    ASSERT_TRUE(saved->Read(path, why)) << why;
    EXPECT_TRUE(saved->GetSettings().ImportanceLOD) << text.str();
  }
  box->setChecked(false);
  EXPECT_FALSE(Window->GetView()->GetImportanceLOD());
  ASSERT_TRUE(Window->OpenSetup(QString::fromStdString(path), &error)) << error.toStdString();
  EXPECT_TRUE(box->isChecked());
  EXPECT_TRUE(Window->GetView()->GetImportanceLOD());
  box->setChecked(false);
  std::remove(path.c_str());
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (::testing::GTEST_FLAG(list_tests))
    return RUN_ALL_TESTS(); // test discovery at build time has no display
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  Window.reset(new CityWindow);
  Window->resize(900, 600);
  Window->show();
  QTest::qWaitForWindowExposed(Window.get());
  const int result = RUN_ALL_TESTS();
  Window.reset();
  return result;
}
