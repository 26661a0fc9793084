// SPDX-License-Identifier: BSD-3-Clause
#include "FpsBenchmark.h"

#include "BenchmarkStatistics.h"

#include "CityWindow.h"
#include "MainWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkPanoramaPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"

#include <QApplication>
#include <QFileInfo>
#include <QMouseEvent>
#include <QOpenGLContext>

#include <algorithm>
#include <chrono>
#include <vector>

using urbanlens::Median;

QString RunFpsBenchmark(MainWindow& window, int width, int height, int frames)
{
  window.GetDetailWidget()->setFixedSize(width, height);
  window.GetOverviewWidget()->setFixedSize(width, height);
  window.adjustSize();
  for (int i = 0; i < 10; ++i)
    QApplication::processEvents();
  window.RenderAll();
  using Clock = std::chrono::steady_clock;

  // Orbit: each frame renders the detail view, whose end updates the
  // overview's frustum overlay and renders the overview too.
  std::vector<double> orbit;
  vtkCamera* camera = window.GetDetailRenderer()->GetActiveCamera();
  for (int i = 0; i < frames; ++i)
  {
    camera->Azimuth(360.0 / frames);
    window.GetDetailRenderer()->ResetCameraClippingRange();
    const auto t0 = Clock::now();
    window.GetDetailWidget()->renderWindow()->Render();
    orbit.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }

  // HoverCam: mouse moves along the overview's middle row.
  window.SetMode(MainWindow::HoverCam);
  std::vector<double> hover;
  QWidget* ov = window.GetOverviewWidget();
  const int W = window.GetPanoramaPass()->GetWidth(), H = window.GetPanoramaPass()->GetHeight();
  for (int i = 0; i < frames; ++i)
  {
    const QPoint p = window.OverviewPointOf((i + 0.5) * W / frames, 0.4 * H);
    QMouseEvent e(
      QEvent::MouseMove, p, ov->mapToGlobal(p), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    const auto t0 = Clock::now();
    QApplication::sendEvent(ov, &e);
    hover.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  window.SetMode(MainWindow::Navigate);

  std::vector<double> overviewOnly;
  for (int i = 0; i < frames / 4; ++i)
  {
    const auto t0 = Clock::now();
    window.GetOverviewWidget()->renderWindow()->Render();
    overviewOnly.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  const double mv = Median(overviewOnly);
  const double mo = Median(orbit), mh = Median(hover);
  QString md;
  md += QString(
    "## Desktop app: interactive rate\n\n"
    "Each view %1 x %2 pixels; median of %3 frames; a frame renders the detail view and the "
    "overview (display with the GPU frustum overlay; the panorama itself is not re-synthesized). "
    "Produced by `scripts/bench.sh`.\n\n")
          .arg(width)
          .arg(height)
          .arg(frames);
  md += "| interaction | ms / frame | fps | goal >= 30 fps |\n|---|---:|---:|---|\n";
  md += QString("| orbit the detail view | %1 | %2 | %3 |\n")
          .arg(mo, 0, 'f', 1)
          .arg(1000.0 / mo, 0, 'f', 1)
          .arg(1000.0 / mo >= 30 ? "met" : "missed");
  md += QString("| HoverCam over the overview | %1 | %2 | %3 |\n")
          .arg(mh, 0, 'f', 1)
          .arg(1000.0 / mh, 0, 'f', 1)
          .arg(1000.0 / mh >= 30 ? "met" : "missed");
  md += QString("\nOf a frame, the overview alone (display + frustum overlay + Qt's composition) "
                "takes %1 ms.\n")
          .arg(mv, 0, 'f', 1);
  return md;
}

QString RunCityFpsBenchmark(CityWindow& window, const QString& file,
  const std::vector<std::string>& focus, int width, int height, int frames)
{
  window.GetWidget()->setFixedSize(width, height);
  window.adjustSize();
  for (int i = 0; i < 10; ++i)
    QApplication::processEvents();
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const auto start = Clock::now();
  if (!window.OpenFile(file, true))
    return QString();
  const auto opened = Clock::now();
  if (!window.FocusOnAll(focus).empty())
    return QString();
  vtkRenderWindow* rw = window.GetWidget()->renderWindow();
  window.Render();
  rw->WaitForCompletion();
  const auto first = Clock::now();

  std::vector<double> orbit;
  vtkCamera* camera = window.GetRenderer()->GetActiveCamera();
  for (int i = 0; i < frames; ++i)
  {
    camera->Azimuth(360.0 / frames);
    window.GetRenderer()->ResetCameraClippingRange();
    const auto t0 = Clock::now();
    rw->Render();
    rw->WaitForCompletion();
    orbit.push_back(ms(t0, Clock::now()));
  }
  const double mo = Median(orbit);
  std::string ids;
  for (const std::string& id : focus)
    ids += (ids.empty() ? std::string() : std::string(" --focus ")) + id;
  QString md;
  md += QString("## Desktop app: the city window at city scale\n\n"
                "`UrbanLens %1 --city --focus %2 --fps-benchmark`, the view %3 x %4 pixels: "
                "*open* = File > Open until the file is read, triangulated and the view set "
                "up (the progress dialog's time), *first frame* = the focus and the first "
                "render after it, *orbit* = median of %5 frames of a turn about the focus. "
                "Produced by `scripts/bench.sh`.\n\n")
          .arg(QFileInfo(file).fileName())
          .arg(QString::fromStdString(ids))
          .arg(width)
          .arg(height)
          .arg(frames);
  md += "| open ms | first frame ms | open to first frame ms | orbit ms / frame | orbit fps |\n"
        "|---:|---:|---:|---:|---:|\n";
  md += QString("| %1 | %2 | %3 | %4 | %5 |\n")
          .arg(ms(start, opened), 0, 'f', 0)
          .arg(ms(opened, first), 0, 'f', 0)
          .arg(ms(start, first), 0, 'f', 0)
          .arg(mo, 0, 'f', 1)
          .arg(1000.0 / mo, 0, 'f', 1);
  return md;
}
