// SPDX-License-Identifier: BSD-3-Clause
// Opening a city model off the GUI thread (QtConcurrent, as SolarJob): the
// session reads the file, extracts the façades where asked, and the model
// is triangulated, with a progress dialog whose Cancel stops the stage at
// work at its next progress report (vtkCitySession::Cancel, the
// triangulator's AbortExecute). A worker rather than processEvents() from
// the progress observer: between two reports (jsoncpp's one-call parse, a
// large polygon) the window still repaints and Cancel still answers, and
// no event handler runs inside a VTK algorithm. The session and the
// triangulator are the job's own until the window takes them, so a
// cancelled or failed open leaves the model shown as it was. The panorama
// window and the city window share it.
#ifndef OpenJob_h
#define OpenJob_h

#include "vtkCityGMLTriangulator.h"
#include "vtkCitySession.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QFutureWatcher>
#include <QObject>
#include <QStringList>

#include <atomic>
#include <string>
#include <utility>
#include <vector>

class QMainWindow;
class QWidget;
class vtkCallbackCommand;

class OpenJob : public QObject
{
  Q_OBJECT
public:
  /**
   * `session` has its file and reader settings and is not yet open; with
   * `facades` the façade extraction is part of the open (the panorama window).
   */
  OpenJob(vtkCitySession* session, bool facades, QObject* parent = nullptr);
  /** Cancels a run still going and waits for it. */
  ~OpenJob() override;

  /**
   * Runs the open of `file` on the thread pool and waits in an event loop,
   * with a window-modal progress dialog over `window` (object name
   * "OpenProgress", Steps steps) shown once the open has taken ShowAfterMs,
   * so that small files do not flash it. Returns when the open is over; a
   * cancel is said in the window's status bar, with `shown` (the file
   * shown now, if any) staying open.
   */
  void Run(QMainWindow* window, const QString& file, const QString& shown);
  /** Whether `parent` is in Run() now (a second open waits for the first). */
  static bool IsRunningOver(QWidget* parent);
  static constexpr int ShowAfterMs = 400;
  static constexpr int Steps = 1000;

  /** Asks the open to stop (any thread); Finished() still comes. */
  void Cancel() { this->CancelRequested = true; }

  ///@{
  /** After Run(): */
  bool Cancelled() const { return this->CancelRequested; }
  /** Read, façades extracted where asked, triangulated and not cancelled. */
  bool Succeeded() const { return this->Done && !this->CancelRequested; }
  vtkCitySession* GetSession() { return this->Session; }
  vtkCityGMLTriangulator* GetTriangulator() { return this->Triangulator; }
  /** Every warning and error of reading and triangulating, one line each, in order. */
  const QStringList& GetMessages() const { return this->Messages; }
  /**
   * The triangulation's messages to VTK's output window, as the
   * triangulator would have shown them unobserved (the panorama window's
   * console lines).
   */
  void ShowTriangulationMessages() const;
  ///@}

signals:
  /** The fraction of the whole open done, at most every 30 ms and at each stage's end (queued). */
  void Progress(double fraction, const QString& stage);
  /** The open is over (complete, cancelled or failed), in the thread that owns the job. */
  void Finished();

private:
  bool RunStages();
  static void OnEvent(vtkObject* caller, unsigned long event, void* self, void* data);

  vtkSmartPointer<vtkCitySession> Session;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  bool Facades;
  vtkNew<vtkCallbackCommand> Observer;
  vtkNew<vtkCallbackCommand> Quiet; // takes the executives' repeats of an error
  bool ReaderQuiet = false;
  std::atomic<bool> CancelRequested{ false };
  // The worker's own while it runs; read by the GUI thread after Finished().
  int Stage = 0;
  double LastProgress = -1e9;
  bool Done = false;
  QStringList Messages;
  std::vector<std::pair<unsigned long, std::string>> TriangulationTexts;
  QFutureWatcher<bool> Watcher;
};

#endif
