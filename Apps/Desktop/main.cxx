// SPDX-License-Identifier: BSD-3-Clause
// The desktop app's entry point; AppOptions.h has the command line.
#include "AppOptions.h"
#include "CityWindow.h"
#include "ErrorReporter.h"
#include "FpsBenchmark.h"
#include "MainWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkUrbanLensOutputWindow.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

int main(int argc, char* argv[])
{
  // Parsed before QApplication: --help and argument errors need no display.
  AppOptions options;
  std::string error;
  if (!ParseAppOptions(std::vector<std::string>(argv, argv + argc), options, error))
  {
    std::cerr << "UrbanLens: error: " << error << "\n" << AppHelp();
    return 2;
  }
  if (options.Help)
  {
    std::cout << AppHelp();
    return 0;
  }
  // VTK's messages nobody observes (a reader's warnings) as one clean line
  // each, "UrbanLens: warning: ...", as the CLI prints them.
  vtkUrbanLensOutputWindow::Install("UrbanLens");
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  app.setApplicationName("UrbanLens");
  app.setOrganizationName("UrbanLens");
  const QString file = QString::fromLocal8Bit(options.File.c_str());
  const QString building = QString::fromStdString(options.Building);
  const QString screenshot = QString::fromLocal8Bit(options.Screenshot.c_str());
  const QString bookmarks = QString::fromLocal8Bit(options.Bookmarks.c_str());
  const QString fpsMarkdown = QString::fromLocal8Bit(options.FpsMarkdown.c_str());
  const bool fps = options.Fps, city = options.City;
  // A benchmark's table: printed, and appended to --append-markdown's file.
  auto report = [&fpsMarkdown](const QString& md) {
    std::cout << md.toStdString();
    if (fpsMarkdown.isEmpty() || md.isEmpty())
      return;
    QFile out(fpsMarkdown);
    if (out.open(QIODevice::Append | QIODevice::Text))
      out.write(("\n" + md).toUtf8());
  };
  if (city)
  {
    // The city mode; "panorama of the selected building" opens the
    // detail+overview window for it.
    CityWindow cityWindow;
    std::unique_ptr<MainWindow> panorama;
    QObject::connect(
      &cityWindow, &CityWindow::PanoramaRequested, [&](const QString& f, const QString& b) {
        if (!panorama)
        {
          // The same settings store as the panorama window opened alone:
          // restored now, saved when it closes.
          panorama.reset(new MainWindow);
          panorama->RestoreLayout();
        }
        panorama->show();
        panorama->OpenFile(f, b);
      });
    cityWindow.show();
    if (fps)
    {
      // The open itself is measured: it runs inside the benchmark.
      QTimer::singleShot(300, &cityWindow, [&]() {
        const QString md = RunCityFpsBenchmark(cityWindow, file, options.Focus, 1920, 1080, 60);
        report(md);
        app.exit(md.isEmpty() ? 3 : 0);
      });
      return app.exec();
    }
    if (!file.isEmpty() && !cityWindow.OpenFile(file, !screenshot.isEmpty()))
    {
      std::cerr << "UrbanLens: error: cannot open " << file.toStdString() << "\n";
      if (!screenshot.isEmpty())
        return 3;
    }
    const std::string unknown = cityWindow.FocusOnAll(options.Focus);
    if (!unknown.empty())
    {
      std::cerr << "UrbanLens: error: no building with gml:id '" << unknown << "'\n";
      return 2;
    }
    if (!screenshot.isEmpty())
    {
      QTimer::singleShot(300, &cityWindow, [&]() {
        cityWindow.Render();
        app.processEvents();
        app.exit(cityWindow.grab().save(screenshot) ? 0 : 4);
      });
    }
    return app.exec();
  }
  MainWindow window;
  window.SetReaderOptions(options.Lod, QString::fromStdString(options.Crs));
  // Scripted runs (screenshots, the benchmark) keep the default layout.
  if (screenshot.isEmpty() && !fps)
    window.RestoreLayout();
  window.show();
  // A failure is shown in the window (message box, status bar) and on stderr;
  // scripted runs (screenshot, benchmark) end with an exit status instead.
  if (!file.isEmpty() && !window.OpenFile(file, building))
  {
    std::cerr << "UrbanLens: error: " << window.GetErrorReporter()->GetLastMessage().toStdString()
              << "\n";
    if (!screenshot.isEmpty() || fps)
      return 3;
  }
  if (!bookmarks.isEmpty() && QFileInfo::exists(bookmarks))
    window.LoadBookmarks(bookmarks);
  if (fps)
  {
    QTimer::singleShot(300, &window, [&]() {
      report(RunFpsBenchmark(window, 1280, 720, 120));
      app.exit(0);
    });
  }
  else if (!screenshot.isEmpty())
  {
    QTimer::singleShot(300, &window, [&]() {
      window.RenderAll();
      app.processEvents();
      const bool ok = window.grab().save(screenshot);
      if (!bookmarks.isEmpty())
        window.SaveBookmarks(bookmarks);
      app.exit(ok ? 0 : 4);
    });
  }
  return app.exec();
}
