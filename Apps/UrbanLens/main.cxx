// UrbanLens FILE [--building ID] [--screenshot OUT.png] [--bookmarks FILE]
// UrbanLens FILE --city [--focus ID ...] [--screenshot OUT.png]
#include "CityWindow.h"
#include "FpsBenchmark.h"
#include "MainWindow.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QApplication>
#include <QFile>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <iostream>
#include <memory>

int main(int argc, char* argv[])
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QString file, building, screenshot, bookmarks, fpsMarkdown;
  bool fps = false, city = false;
  QStringList focus;
  const QStringList args = app.arguments();
  for (int i = 1; i < args.size(); ++i)
  {
    if (args[i] == "--building" && i + 1 < args.size())
      building = args[++i];
    else if (args[i] == "--screenshot" && i + 1 < args.size())
      screenshot = args[++i];
    else if (args[i] == "--bookmarks" && i + 1 < args.size())
      bookmarks = args[++i];
    else if (args[i] == "--city")
      city = true;
    else if (args[i] == "--focus" && i + 1 < args.size())
      focus << args[++i];
    else if (args[i] == "--fps-benchmark")
      fps = true;
    else if (args[i] == "--append-markdown" && i + 1 < args.size())
      fpsMarkdown = args[++i];
    else if (!args[i].startsWith("-") && file.isEmpty())
      file = args[i];
    else
    {
      std::cerr << "UrbanLens: error: unexpected argument '" << args[i].toStdString()
                << "'\nusage: UrbanLens FILE [--building ID] [--screenshot OUT.png] [--bookmarks FILE]"
                   " [--fps-benchmark [--append-markdown FILE]]\n"
                   "       UrbanLens FILE --city [--focus ID ...] [--screenshot OUT.png]\n";
      return 2;
    }
  }
  if (city)
  {
    // The city mode; "panorama of the selected building" opens the
    // detail+overview window for it.
    CityWindow cityWindow;
    std::unique_ptr<MainWindow> panorama;
    QObject::connect(&cityWindow, &CityWindow::PanoramaRequested, [&](const QString& f, const QString& b) {
      if (!panorama)
        panorama.reset(new MainWindow);
      panorama->show();
      panorama->OpenFile(f, b);
    });
    cityWindow.show();
    if (!file.isEmpty() && !cityWindow.OpenFile(file, !screenshot.isEmpty()))
    {
      std::cerr << "UrbanLens: error: cannot open " << file.toStdString() << "\n";
      if (!screenshot.isEmpty())
        return 3;
    }
    for (const QString& id : focus)
      if (!(focus.size() == 1 ? cityWindow.FocusOn(id.toStdString(), false) : cityWindow.ToggleFocus(id.toStdString())))
      {
        std::cerr << "UrbanLens: error: no building with gml:id '" << id.toStdString() << "'\n";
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
  window.show();
  if (!file.isEmpty() && !window.OpenFile(file, building))
  {
    std::cerr << "UrbanLens: error: cannot open " << file.toStdString() << "\n";
    if (!screenshot.isEmpty())
      return 3;
  }
  if (!bookmarks.isEmpty() && QFileInfo::exists(bookmarks))
    window.LoadBookmarks(bookmarks);
  if (fps)
  {
    QTimer::singleShot(300, &window, [&]() {
      const QString md = RunFpsBenchmark(window, 1280, 720, 120);
      std::cout << md.toStdString();
      if (!fpsMarkdown.isEmpty())
      {
        QFile out(fpsMarkdown);
        if (out.open(QIODevice::Append | QIODevice::Text))
          out.write(("\n" + md).toUtf8());
      }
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
