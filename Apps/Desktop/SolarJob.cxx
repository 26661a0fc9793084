// SPDX-License-Identifier: BSD-3-Clause
#include "SolarJob.h"

#include "vtkPolyData.h"
#include "vtkTable.h"

#include <QtConcurrent/QtConcurrentRun>

SolarJob::SolarJob(
  vtkPolyData* triangles, vtkTable* facades, int building, double resolution, QObject* parent)
  : QObject(parent)
{
  vtkNew<vtkPolyData> geometry;
  geometry->ShallowCopy(triangles);
  vtkNew<vtkTable> table;
  table->ShallowCopy(facades);
  this->Solar->SetInputData(geometry);
  this->Solar->SetFacadesData(table);
  this->Solar->SetBuildingIndex(building);
  this->Solar->SetResolution(resolution);
  this->Errors.reset(new AlgorithmError(this->Solar));
  this->OnProgress->SetClientData(this);
  this->OnProgress->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    auto* job = static_cast<SolarJob*>(client);
    if (job->CancelRequested)
    {
      job->Solar->AbortExecuteOn();
      return;
    }
    const double now = AppCells::NowMs();
    if (now - job->LastProgress >= 30)
    {
      job->LastProgress = now;
      emit job->Progress(*static_cast<double*>(data));
    }
  });
  this->Solar->AddObserver(vtkCommand::ProgressEvent, this->OnProgress);
  connect(&this->Watcher, &QFutureWatcher<bool>::finished, this, &SolarJob::Finished);
}

SolarJob::~SolarJob()
{
  this->Cancel();
  this->Wait();
}

void SolarJob::Start()
{
  if (this->Started)
    return;
  this->Started = true;
  this->Watcher.setFuture(QtConcurrent::run([this]() { return this->Run(); }));
}

bool SolarJob::Run()
{
  return this->Solar->UpdatePiece(0, 1, 0) != 0;
}

bool SolarJob::Succeeded() const
{
  return this->Started && this->Watcher.isFinished() && this->Watcher.future().result() &&
    !this->Cancelled();
}
