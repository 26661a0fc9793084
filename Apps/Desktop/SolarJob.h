// SPDX-License-Identifier: BSD-3-Clause
// The solar exposure of one building, computed off the GUI thread
// (QtConcurrent): progress comes back as a queued signal, Cancel() stops it
// at the next raster row (vtkSolarExposure's AbortExecute). The inputs are
// shallow copies taken at construction, so the worker's pipeline shares no
// algorithm with the views the GUI thread keeps drawing.
#ifndef SolarJob_h
#define SolarJob_h

#include "AppCells.h"

#include "vtkNew.h"
#include "vtkSolarExposure.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <memory>

class vtkPolyData;
class vtkTable;

class SolarJob : public QObject
{
  Q_OBJECT
public:
  SolarJob(vtkPolyData* triangles, vtkTable* facades, int building, double resolution,
    QObject* parent = nullptr);
  /** Cancels a run still going and waits for it. */
  ~SolarJob() override;

  /** Starts the computation on the thread pool (once). */
  void Start();
  /** Asks the computation to stop (any thread); Finished() still comes. */
  void Cancel() { this->CancelRequested = true; }
  bool IsRunning() const { return this->Started && this->Watcher.isRunning(); }
  /** Blocks until the computation is over (tests; the window runs an event loop instead). */
  void Wait()
  {
    if (this->Started)
      this->Watcher.waitForFinished();
  }

  ///@{
  /** After Finished(): a complete run, a cancelled one, and the error of a failed one. */
  bool Succeeded() const;
  bool Cancelled() const { return this->Solar->GetAborted(); }
  QString Error() const { return this->Errors->Text("solar exposure failed"); }
  /** The computation's results (rasters, maximum) after a complete run. */
  vtkSolarExposure* GetSolar() { return this->Solar; }
  ///@}

signals:
  /** The fraction done, at most every 30 ms (queued to the receiver's thread). */
  void Progress(double fraction);
  /** The run is over (complete, cancelled or failed), in the thread that owns the job. */
  void Finished();

private:
  bool Run();

  vtkNew<vtkSolarExposure> Solar;
  std::unique_ptr<AlgorithmError> Errors;
  vtkNew<vtkCallbackCommand> OnProgress;
  std::atomic<bool> CancelRequested{ false };
  double LastProgress = -1e9; // the worker's own
  bool Started = false;
  QFutureWatcher<bool> Watcher;
};

#endif
