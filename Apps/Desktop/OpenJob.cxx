// SPDX-License-Identifier: BSD-3-Clause
#include "OpenJob.h"

#include "AppCells.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkOutputWindow.h"
#include "vtkPolyData.h"
#include "vtkUrbanLensHugePages.h"
#include "vtkUrbanLensMessages.h"

#include <QApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QMainWindow>
#include <QProgressDialog>
#include <QStatusBar>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace
{
struct StageShare
{
  const char* Name;
  double From, To; // of the whole open
};
// The shares measured on MakeCity's 20 000 buildings (76 MB): the panorama
// window's open read 4.7 s, found the façades in 1.5 s and triangulated in
// 1.75 s; the city window's read 3.8 s and triangulated in 1.3 s.
const StageShare WithFacades[] = { { "reading", 0.0, 0.6 }, { "finding the façades", 0.6, 0.8 },
  { "triangulating", 0.8, 1.0 } };
const StageShare WithoutFacades[] = { { "reading", 0.0, 0.75 }, { "triangulating", 0.75, 1.0 } };
}

OpenJob::OpenJob(vtkCitySession* session, bool facades, QObject* parent)
  : QObject(parent)
  , Session(session)
  , Facades(facades)
{
  this->Observer->SetClientData(this);
  this->Observer->SetCallback(&OpenJob::OnEvent);
  for (vtkObject* part :
    { static_cast<vtkObject*>(session), static_cast<vtkObject*>(this->Triangulator.Get()) })
    for (unsigned long e :
      { vtkCommand::ProgressEvent, vtkCommand::WarningEvent, vtkCommand::ErrorEvent })
      part->AddObserver(e, this->Observer);
  this->Triangulator->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Quiet);
  connect(&this->Watcher, &QFutureWatcher<bool>::finished, this, &OpenJob::Finished);
}

OpenJob::~OpenJob()
{
  this->Cancel();
  this->Watcher.waitForFinished();
  this->Session->RemoveObserver(this->Observer);
  this->Triangulator->RemoveObserver(this->Observer);
}

void OpenJob::OnEvent(vtkObject* caller, unsigned long event, void* self, void* data)
{
  auto* job = static_cast<OpenJob*>(self);
  if (event != vtkCommand::ProgressEvent)
  {
    const char* text = static_cast<const char*>(data);
    job->Messages << QString::fromStdString(vtkUrbanLensMessages::MessageOf(text));
    if (caller == job->Triangulator.Get())
      job->TriangulationTexts.emplace_back(event, text ? text : "");
    return;
  }
  if (job->CancelRequested)
  {
    // Asked again at every report: the session clears a request when a part starts.
    job->Session->Cancel();
    job->Triangulator->AbortExecuteOn();
    return;
  }
  // The executive's "returned failure" only repeats the reader's error,
  // which the window shows: taken off the terminal, from the reader's first
  // report on (the pipeline's, before its RequestData).
  vtkAlgorithm* reader = job->Session->GetReader();
  if (caller == job->Session.Get() && job->Stage == 0 && reader && !job->ReaderQuiet)
  {
    job->ReaderQuiet = true;
    reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, job->Quiet);
  }
  const StageShare& share = (job->Facades ? WithFacades : WithoutFacades)[job->Stage];
  const double fraction = *static_cast<double*>(data);
  const double now = AppCells::NowMs();
  if (now - job->LastProgress >= 30 || fraction >= 1.0)
  {
    job->LastProgress = now;
    emit job->Progress(
      share.From + (share.To - share.From) * fraction, QString::fromUtf8(share.Name));
  }
}

bool OpenJob::RunStages()
{
  this->Stage = 0;
  if (!this->Session->Open() || this->Session->GetReader()->GetOutput()->GetNumberOfCells() == 0)
    return false;
  if (this->Facades)
  {
    this->Stage = 1;
    if (this->CancelRequested || !this->Session->GetFacades())
      return false;
  }
  this->Stage = this->Facades ? 2 : 1;
  if (this->CancelRequested)
    return false;
  this->Triangulator->SetInputConnection(this->Session->GetReader()->GetOutputPort());
  this->Triangulator->Update();
  // The parse's freed blocks back to the kernel: an analyst's session keeps
  // the model open for hours, and these were hundreds of MB of a big city.
  vtkUrbanLensHugePages::ReleaseFreeHeap();
  this->Done = !this->Triangulator->GetAbortExecute();
  return this->Done;
}

bool OpenJob::IsRunningOver(QWidget* parent)
{
  return parent->findChild<QProgressDialog*>("OpenProgress", Qt::FindDirectChildrenOnly) != nullptr;
}

void OpenJob::Run(QMainWindow* window, const QString& file, const QString& shown)
{
  const QString label = "Opening " + QFileInfo(file).fileName();
  QProgressDialog progress(label, "Cancel", 0, Steps, window);
  progress.setObjectName("OpenProgress");
  progress.setWindowTitle("UrbanLens");
  progress.setWindowModality(Qt::WindowModal);
  progress.setAutoReset(false);
  progress.setAutoClose(false);
  progress.setMinimumDuration(ShowAfterMs);
  progress.setValue(0); // starts the ShowAfterMs timer
  QEventLoop wait;
  connect(
    this, &OpenJob::Progress, &progress, [&progress, label](double fraction, const QString& stage) {
      if (progress.wasCanceled())
        return;
      progress.setLabelText(label + "\n" + stage + "...");
      progress.setValue(static_cast<int>(std::lround(Steps * fraction)));
    });
  const auto cancel = connect(&progress, &QProgressDialog::canceled, this, [this, &progress]() {
    this->Cancel();
    progress.setLabelText("Cancelling...");
  });
  connect(this, &OpenJob::Finished, &wait, &QEventLoop::quit);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  this->Watcher.setFuture(QtConcurrent::run([this]() { return this->RunStages(); }));
  wait.exec();
  QApplication::restoreOverrideCursor();
  disconnect(cancel); // closing the dialog says "canceled" too
  progress.close();
  if (this->CancelRequested)
    window->statusBar()->showMessage("opening " + QFileInfo(file).fileName() + " cancelled" +
        (shown.isEmpty() ? QString() : ": " + QFileInfo(shown).fileName() + " stays open"),
      8000);
}

void OpenJob::ShowTriangulationMessages() const
{
  if (!vtkObject::GetGlobalWarningDisplay())
    return;
  for (const auto& m : this->TriangulationTexts)
    if (m.first == vtkCommand::ErrorEvent)
      vtkOutputWindowDisplayErrorText(m.second.c_str());
    else
      vtkOutputWindowDisplayWarningText(m.second.c_str());
}
