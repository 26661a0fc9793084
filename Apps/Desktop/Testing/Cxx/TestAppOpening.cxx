// SPDX-License-Identifier: BSD-3-Clause
// Opening a file in the panorama window and the city window (issue 27):
// a generated city of 6000 LoD2 buildings (MakeCity) opens with a progress
// dialog whose values rise to the end, Cancel at the first report leaves
// the model shown before, the last message leaves the status bar when an
// open starts, and what reading left out (Berlin's 12 polygons) is counted
// in the status bar and listed under View > Reading messages. Part of
// TestUrbanLensApp (its main() makes the QApplication).
#include "CityWindow.h"
#include "ErrorReporter.h"
#include "MainWindow.h"
#include "MakeCity.h"
#include "OpenJob.h"
#include "ReadingLog.h"

#include "vtkActor.h"
#include "vtkCityView.h"
#include "vtkDataSet.h"
#include "vtkMapper.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QGuiApplication>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPixmap>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <QToolButton>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
const QString Small = QString(URBANLENS_DATA_DIR) + "/CityGML_v2.gml";
const QString Berlin = QString(URBANLENS_DATA_DIR) + "/berlin_open_data_sample_data.citygml";

// MakeCity's 6000 buildings (22 MB), written once per test process.
QString BigCity()
{
  const QString path = QString(URBANLENS_TEMP_DIR) + "/TestAppOpening-city6000.gml";
  if (!QFileInfo::exists(path))
  {
    const QString part = path + ".part";
    std::FILE* out = std::fopen(part.toLocal8Bit().constData(), "wb");
    const bool written = out && urbanlens::CityMaker(24).Write(out, 6000);
    if (out)
      std::fclose(out);
    if (!written || std::rename(part.toLocal8Bit().constData(), path.toLocal8Bit().constData()))
      return QString();
  }
  return path;
}

// Watches `window`'s open progress dialog from the moment it exists: every
// value its bar takes, whether and when it was shown, the status bar's
// message at the first report, and (with CancelAtFirst) a click on Cancel
// at the first report above 0.
struct OpenWatch
{
  QMainWindow* Window;
  bool CancelAtFirst = false;
  std::vector<int> Values;
  std::vector<qint64> Times; // of each value, from Start()
  QString StatusAtFirst = "(no report)";
  qint64 ShownAfter = -1;
  qint64 CancelledAfter = -1;
  QString ScreenshotPath;
  QElapsedTimer Clock;
  QTimer Poll;
  QProgressDialog* Seen = nullptr;

  explicit OpenWatch(QMainWindow* window)
    : Window(window)
  {
    this->Poll.setInterval(1);
    QObject::connect(&this->Poll, &QTimer::timeout, [this]() { this->Look(); });
  }
  void Start()
  {
    this->Clock.start();
    this->Poll.start();
  }
  // When the values first reached `share` of the steps (the end of the reading stage).
  qint64 Reached(double share) const
  {
    for (std::size_t i = 0; i < this->Values.size(); ++i)
      if (this->Values[i] >= share * OpenJob::Steps)
        return this->Times[i];
    return -1;
  }
  void Look()
  {
    auto* dialog = this->Window->findChild<QProgressDialog*>("OpenProgress");
    if (!dialog)
      return;
    if (dialog != this->Seen)
    {
      this->Seen = dialog;
      auto* bar = dialog->findChild<QProgressBar*>();
      QObject::connect(bar, &QProgressBar::valueChanged, [this, dialog](int value) {
        if (value <= 0 || this->CancelledAfter >= 0)
          return;
        if (this->Values.empty())
          this->StatusAtFirst = this->Window->statusBar()->currentMessage();
        this->Values.push_back(value);
        this->Times.push_back(this->Clock.elapsed());
        if (this->CancelAtFirst)
        {
          this->CancelledAfter = this->Clock.elapsed();
          dialog->findChild<QPushButton*>()->click();
        }
      });
    }
    if (dialog->isVisible() && this->ShownAfter < 0)
    {
      this->ShownAfter = this->Clock.elapsed();
      if (!this->ScreenshotPath.isEmpty())
      {
        QTest::qWait(50); // the dialog painted
        QGuiApplication::primaryScreen()->grabWindow(0).save(this->ScreenshotPath);
      }
    }
  }
};

QAction* ViewMenuEntry(QMainWindow* window, const QString& text)
{
  for (QAction* menu : window->menuBar()->actions())
    if (menu->menu() && menu->text() == "&View")
      for (QAction* a : menu->menu()->actions())
        if (a->text() == text)
          return a;
  return nullptr;
}

QStringList ListedLines(QMainWindow* window)
{
  QStringList lines;
  auto* dialog = window->findChild<QDialog*>("ReadingMessagesDialog");
  if (!dialog || !dialog->isVisible())
    return lines;
  auto* list = dialog->findChild<QListWidget*>("ReadingMessagesList");
  for (int i = 0; list && i < list->count(); ++i)
    lines << list->item(i)->text();
  return lines;
}
}

// The panorama window: the previous error leaves the status bar when the
// next open starts; the dialog's values rise, report while the file is
// parsed (not only at the end) and reach the end; the dialog shows only
// once the open has taken ShowAfterMs, and a small file does not flash it.
TEST(AppOpening, PanoramaOpenShowsProgressRisingToTheEnd)
{
  const QString big = BigCity();
  ASSERT_FALSE(big.isEmpty());
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_FALSE(window.OpenFile(QString(URBANLENS_TEMP_DIR) + "/no-such-city.gml"));
  ASSERT_FALSE(window.statusBar()->currentMessage().isEmpty()) << "the error is shown";
  OpenWatch watch(&window);
  watch.ScreenshotPath = QString(URBANLENS_TEMP_DIR) + "/TestAppOpening-progress.png";
  watch.Start();
  ASSERT_TRUE(window.OpenFile(big));
  const qint64 took = watch.Clock.elapsed();
  std::printf("opening 6000 buildings took %lld ms, the dialog shown after %lld ms, %zu values\n",
    static_cast<long long>(took), static_cast<long long>(watch.ShownAfter), watch.Values.size());
  EXPECT_EQ(watch.StatusAtFirst, QString()) << "the previous error stays while opening";
  ASSERT_FALSE(watch.Values.empty());
  EXPECT_TRUE(std::is_sorted(watch.Values.begin(), watch.Values.end()));
  EXPECT_EQ(watch.Values.back(), OpenJob::Steps) << "the progress reaches the end";
  const auto reading = std::count_if(
    watch.Values.begin(), watch.Values.end(), [](int v) { return v < OpenJob::Steps / 2; });
  EXPECT_GE(reading, 3) << "reports while the file is parsed";
  // Qt shows it once the open has taken ShowAfterMs, or earlier where its
  // estimate from the values so far says the open will take longer.
  if (took > OpenJob::ShowAfterMs + 500)
    EXPECT_GE(watch.ShownAfter, 0) << "a long open shows the dialog";
  EXPECT_EQ(window.GetBuildingTable()->GetNumberOfRows(), 6000);
  EXPECT_EQ(window.windowTitle(), "UrbanLens - TestAppOpening-city6000.gml");

  OpenWatch small(&window);
  small.Start();
  ASSERT_TRUE(window.OpenFile(Small));
  if (small.Clock.elapsed() < OpenJob::ShowAfterMs - 100)
    EXPECT_LT(small.ShownAfter, 0) << "a quick open does not flash the dialog";
}

// Cancel at the first report: OpenFile returns soon after, with no error,
// and the file shown before stays as it was (title, buildings, recent
// files, reading messages) and usable; the next open goes through.
TEST(AppOpening, PanoramaCancelKeepsTheOpenModel)
{
  const QString big = BigCity();
  ASSERT_FALSE(big.isEmpty());
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenFile(Berlin));
  const QString title = window.windowTitle();
  vtkTable* buildings = window.GetBuildingTable();
  const vtkIdType rows = buildings->GetNumberOfRows();
  const QStringList recent = window.GetRecentFiles();
  const QStringList messages = window.GetReadingLog()->GetMessages();
  const vtkIdType detail = window.GetDetailBuilding()->GetNumberOfCells();
  const int errors = window.GetErrorReporter()->GetNumberOfReports();
  OpenWatch watch(&window);
  watch.CancelAtFirst = true;
  watch.Start();
  EXPECT_FALSE(window.OpenFile(big));
  const qint64 returned = watch.Clock.elapsed();
  ASSERT_GE(watch.CancelledAfter, 0) << "a progress report came";
  std::printf("cancelled %lld ms after the start, returned %lld ms after the cancel\n",
    static_cast<long long>(watch.CancelledAfter),
    static_cast<long long>(returned - watch.CancelledAfter));

  EXPECT_EQ(window.GetErrorReporter()->GetNumberOfReports(), errors) << "a cancel is no error";
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("cancelled"))
    << window.statusBar()->currentMessage().toStdString();
  EXPECT_EQ(window.windowTitle(), title);
  EXPECT_EQ(window.GetFileName(), Berlin);
  EXPECT_EQ(window.GetBuildingTable(), buildings);
  EXPECT_EQ(window.GetBuildingTable()->GetNumberOfRows(), rows);
  EXPECT_EQ(window.GetRecentFiles(), recent) << "the cancelled file is not a recent one";
  EXPECT_EQ(window.GetReadingLog()->GetMessages(), messages);
  EXPECT_EQ(window.GetDetailBuilding()->GetNumberOfCells(), detail);
  // Usable: another building of the same file, then the whole big file.
  int other = 1;
  while (other < rows && !window.SelectBuilding(other))
    ++other;
  ASSERT_LT(other, rows);
  window.RenderAll();
  EXPECT_GT(window.GetDetailBuilding()->GetNumberOfCells(), 0);
  OpenWatch whole(&window);
  whole.Start();
  ASSERT_TRUE(window.OpenFile(big));
  EXPECT_EQ(window.GetBuildingTable()->GetNumberOfRows(), 6000);
  // The read stops at its next check (a 256 KiB block of 88), not at the
  // end of the reading stage.
  const qint64 reading = whole.Reached(0.6);
  std::printf("the whole open's reading took %lld ms\n", static_cast<long long>(reading));
  EXPECT_LT(returned - watch.CancelledAfter, reading / 2);
}

// The city window's open: the same progress, and Cancel leaves its city.
TEST(AppOpening, CityViewOpenShowsProgressAndCancelKeepsTheCity)
{
  const QString big = BigCity();
  ASSERT_FALSE(big.isEmpty());
  CityWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  EXPECT_FALSE(window.OpenFile(QString(URBANLENS_TEMP_DIR) + "/no-such-city.gml", true));
  ASSERT_FALSE(window.statusBar()->currentMessage().isEmpty());
  OpenWatch watch(&window);
  watch.ScreenshotPath = QString(URBANLENS_TEMP_DIR) + "/TestAppOpening-city-progress.png";
  watch.Start();
  ASSERT_TRUE(window.OpenFile(big, true));
  EXPECT_EQ(watch.StatusAtFirst, QString()) << "the previous error stays while opening";
  ASSERT_FALSE(watch.Values.empty());
  EXPECT_TRUE(std::is_sorted(watch.Values.begin(), watch.Values.end()));
  EXPECT_EQ(watch.Values.back(), OpenJob::Steps);
  EXPECT_EQ(window.windowTitle(), "UrbanLens - city view - TestAppOpening-city6000.gml");

  ASSERT_TRUE(window.OpenFile(Berlin, true));
  const QString title = window.windowTitle();
  auto drawn = [&window]() {
    return window.GetView()->GetBuildingActor()->GetMapper()->GetInput();
  };
  vtkDataSet* shown = drawn();
  ASSERT_NE(shown, nullptr);
  const vtkIdType cells = shown->GetNumberOfCells();
  const QStringList messages = window.ReadingMessages();
  OpenWatch cancel(&window);
  cancel.CancelAtFirst = true;
  cancel.Start();
  EXPECT_FALSE(window.OpenFile(big, true));
  const qint64 returned = cancel.Clock.elapsed();
  ASSERT_GE(cancel.CancelledAfter, 0);
  EXPECT_EQ(window.windowTitle(), title);
  EXPECT_EQ(drawn(), shown);
  EXPECT_EQ(shown->GetNumberOfCells(), cells);
  EXPECT_EQ(window.ReadingMessages(), messages);
  EXPECT_TRUE(window.statusBar()->currentMessage().contains("cancelled"));
  EXPECT_TRUE(window.FocusOn("BLDG_0003000e002837ee", false)) << "the city is usable";
  window.Render();
  OpenWatch whole(&window);
  whole.Start();
  ASSERT_TRUE(window.OpenFile(big, true));
  EXPECT_LT(returned - cancel.CancelledAfter, whole.Reached(0.75) / 2);
}

// Berlin's polygons that cannot be triangulated, in the panorama window as
// in the city window: counted in the status bar (message and button) and
// listed, one line each, by View > Reading messages and by the button; a
// clean file clears both.
TEST(AppOpening, PanoramaWindowShowsWhatReadingLeftOut)
{
  MainWindow window;
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  ASSERT_TRUE(window.OpenFile(Berlin));
  const QStringList messages = window.GetReadingLog()->GetMessages();
  ASSERT_TRUE(messages.filter("12 polygon(s) could not be triangulated").size() == 1)
    << messages.join(" | ").toStdString();
  for (const QString& m : messages)
    EXPECT_FALSE(m.contains(".cxx, line") || m.contains("(0x")) << m.toStdString();
  const QString count = QString("%1 warning(s) while reading").arg(messages.size());
  EXPECT_TRUE(window.statusBar()->currentMessage().startsWith(count))
    << window.statusBar()->currentMessage().toStdString();
  auto* button = window.statusBar()->findChild<QToolButton*>("ReadingMessagesButton");
  ASSERT_NE(button, nullptr);
  EXPECT_TRUE(button->isVisible());
  EXPECT_EQ(button->text(), count);
  QAction* entry = ViewMenuEntry(&window, "Reading &messages");
  ASSERT_NE(entry, nullptr) << "View > Reading messages";
  entry->trigger();
  EXPECT_EQ(ListedLines(&window), messages);
  window.findChild<QDialog*>("ReadingMessagesDialog")->close();
  QApplication::processEvents();
  EXPECT_TRUE(ListedLines(&window).isEmpty());
  QTest::mouseClick(button, Qt::LeftButton);
  EXPECT_EQ(ListedLines(&window), messages) << "one click on the count";
  ASSERT_TRUE(
    window.OpenFile(QString(URBANLENS_DATA_DIR) + "/FZK-Haus-LoD2-KIT-IAI-KHH-B36-V1__v3.gml"));
  EXPECT_TRUE(window.GetReadingLog()->GetMessages().isEmpty());
  EXPECT_FALSE(button->isVisible());
  EXPECT_TRUE(ListedLines(&window).isEmpty()) << "the open list follows the file";
}
