// SPDX-License-Identifier: BSD-3-Clause
#include "FlightController.h"

#include "AppCells.h"
#include "AppView.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIntArray.h"
#include "vtkProperty.h"
#include "vtkTable.h"

#include <QAction>
#include <QFileInfo>
#include <QLabel>

#include <algorithm>

FlightController::FlightController(AppView& view, QObject* parent)
  : QObject(parent)
  , V(view)
{
  this->Animation.setInterval(16);
  connect(&this->Animation, &QTimer::timeout, this, &FlightController::AnimationStep);
  this->Obstruction->SetBuildingArrayName("BuildingIndex");
}

FlightController::~FlightController()
{
  this->Animation.stop();
}

void FlightController::Attach()
{
  // Neighbours in front of the façade looked at: translucent (the second
  // pass only while some are), seen through but still there for orientation,
  // and never picked, so that clicks reach the façade behind them.
  this->V.DetailRenderer->AddActor(this->SeeThroughActor);
  this->SeeThroughActor->SetMapper(this->SeeThroughMapper);
  this->SeeThroughMapper->ScalarVisibilityOff();
  vtkNew<vtkProperty> seeThrough;
  seeThrough->DeepCopy(this->V.NeighbourActor->GetProperty());
  seeThrough->SetOpacity(0.15);
  this->SeeThroughActor->SetProperty(seeThrough);
  this->SeeThroughActor->PickableOff();
  this->SeeThroughActor->SetVisibility(false);
}

void FlightController::SetHistoryActions(QAction* back, QAction* forward)
{
  this->BackAction = back;
  this->ForwardAction = forward;
  this->UpdateHistoryActions();
}

void FlightController::FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds)
{
  // A flight replacing one from the history is a new step; StepHistory marks its own after this.
  this->FlightFromHistory = false;
  this->FlightPath = { vtkPanoramaNavigation::FromCamera(this->V.DetailRenderer->GetActiveCamera()),
    target };
  this->FlightDuration = milliseconds;
  this->FlightStart = AppCells::NowMs();
  this->Animation.start();
}

void FlightController::FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path)
{
  if (path.empty())
    return;
  // The path ends facing a façade, perhaps across a neighbour's roof or
  // from inside the next house of the row.
  this->ClearViewOfBuilding(path.back());
  this->FlightFromHistory = false;
  // The paper delays the flight a moment after the sketch ends, so the user
  // sees the sketch before the view moves.
  this->FlightPath = { vtkPanoramaNavigation::FromCamera(
    this->V.DetailRenderer->GetActiveCamera()) };
  this->FlightPath.insert(this->FlightPath.end(), path.begin(), path.end());
  this->FlightDuration = std::min(6000.0, 150.0 * static_cast<double>(path.size()));
  this->FlightStart = AppCells::NowMs() + 300;
  this->Animation.start();
}

void FlightController::AnimationStep()
{
  const double t = (AppCells::NowMs() - this->FlightStart) / this->FlightDuration;
  if (t < 0 || this->FlightPath.size() < 2)
    return;
  const double segments = static_cast<double>(this->FlightPath.size() - 1);
  const double u = std::min(1.0, t) * segments;
  const std::size_t i = std::min(static_cast<std::size_t>(u), this->FlightPath.size() - 2);
  const auto pose =
    vtkPanoramaNavigation::Interpolate(this->FlightPath[i], this->FlightPath[i + 1], u - i);
  vtkPanoramaNavigation::Apply(pose, this->V.DetailRenderer->GetActiveCamera());
  this->V.DetailRenderer->ResetCameraClippingRange();
  this->V.DetailWindow->Render();
  if (t >= 1.0)
  {
    this->Animation.stop();
    if (!this->FlightFromHistory)
      this->RecordView();
    this->FlightFromHistory = false;
  }
}

std::vector<std::array<double, 4>> FlightController::SketchOutline(
  const std::vector<std::array<double, 2>>& pixels)
{
  // At most 12 segments, every k-th sketched point: enough for a path.
  std::vector<std::array<double, 4>> segments;
  if (pixels.size() < 2)
    return segments;
  const std::size_t step = (pixels.size() - 2) / 12 + 1;
  std::size_t last = 0;
  for (std::size_t i = step; last + 1 < pixels.size(); i += step)
  {
    const std::size_t j = std::min(i, pixels.size() - 1);
    segments.push_back({ { pixels[last][0], pixels[last][1], pixels[j][0], pixels[j][1] } });
    last = j;
  }
  return segments;
}

void FlightController::RecordView()
{
  this->History->Push(vtkPanoramaNavigation::FromCamera(this->V.DetailRenderer->GetActiveCamera()));
  this->UpdateHistoryActions();
}

void FlightController::ClearHistory()
{
  this->History->Clear();
  this->UpdateHistoryActions();
}

void FlightController::UpdateHistoryActions()
{
  if (this->BackAction)
    this->BackAction->setEnabled(this->History->CanGoBack());
  if (this->ForwardAction)
    this->ForwardAction->setEnabled(this->History->CanGoForward());
}

bool FlightController::StepHistory(bool back)
{
  vtkPanoramaNavigation::Pose pose;
  if (!(back ? this->History->Back(pose) : this->History->Forward(pose)))
    return false;
  this->UpdateHistoryActions();
  this->ClearViewOfBuilding(pose);
  this->FlyTo(pose, 300);
  this->FlightFromHistory = true;
  return true;
}

void FlightController::AddBookmark(const std::string& name)
{
  vtkBookmarkStore::Bookmark b;
  b.Name = name;
  vtkCamera* camera = this->V.DetailRenderer->GetActiveCamera();
  auto pose = vtkPanoramaNavigation::FromCamera(camera);
  b.Position = pose.Position;
  b.FocalPoint = pose.FocalPoint;
  b.ViewUp = pose.ViewUp;
  b.ViewAngle = camera->GetViewAngle();
  b.OverviewZoom = this->V.Pass->GetDisplayZoom();
  this->V.Pass->GetDisplayCenter(b.OverviewCenter.data());
  if (this->V.Building >= 0)
    b.Building = this->V.Extractor->GetBuildingTable()
                   ->GetValueByName(this->V.Building, "BuildingId")
                   .ToString();
  this->Bookmarks->Set(b);
}

bool FlightController::GoToBookmark(const std::string& name, bool animate)
{
  const auto* found = this->Bookmarks->Find(name);
  if (!found)
    return false;
  // A copy: selecting the building sets its "start" bookmark.
  const vtkBookmarkStore::Bookmark bookmark = *found;
  const auto* b = &bookmark;
  // Its building first: the overview's zoom and centre are of its panorama.
  if (!b->Building.empty() && this->V.Extractor)
  {
    vtkTable* bt = this->V.Extractor->GetBuildingTable();
    int index = -1;
    for (vtkIdType r = 0; r < bt->GetNumberOfRows() && index < 0; ++r)
      if (bt->GetValueByName(r, "BuildingId").ToString() == b->Building)
        index = static_cast<int>(r);
    if (index < 0)
      return this->V.Report(QString::fromStdString(
        "bookmark '" + name + "': no building '" + b->Building + "' in this file"));
    if (index != this->V.Building && !this->SelectBuilding(index))
      return false;
  }
  vtkPanoramaNavigation::Pose pose;
  pose.Position = b->Position;
  pose.FocalPoint = b->FocalPoint;
  pose.ViewUp = b->ViewUp;
  this->V.DetailRenderer->GetActiveCamera()->SetViewAngle(b->ViewAngle);
  this->V.Pass->SetDisplayZoom(b->OverviewZoom);
  this->V.Pass->SetDisplayCenter(b->OverviewCenter[0], b->OverviewCenter[1]);
  this->ClearViewOfBuilding(pose); // after the view angle: the volume looked through
  if (animate)
  {
    this->FlyTo(pose);
  }
  else
  {
    vtkPanoramaNavigation::Apply(pose, this->V.DetailRenderer->GetActiveCamera());
    this->V.DetailRenderer->ResetCameraClippingRange();
    this->V.RenderAll();
    this->RecordView();
  }
  return true;
}

bool FlightController::SaveBookmarks(const QString& file)
{
  // Merged with what the file holds: another window's or an earlier
  // session's bookmarks stay.
  const bool ok = this->Bookmarks->SaveMerged(file.toStdString());
  if (!ok)
    this->V.Report(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

bool FlightController::AddAndSaveBookmark(const std::string& name, const QString& file)
{
  const bool replaced = this->Bookmarks->Find(name) != nullptr;
  this->AddBookmark(name);
  if (!this->SaveBookmarks(file))
    return false;
  this->V.ShowMessage(QString("bookmark '%1' %2, saved to %3")
                        .arg(QString::fromStdString(name))
                        .arg(replaced ? "replaced" : "added")
                        .arg(QFileInfo(file).fileName()),
    5000);
  return true;
}

bool FlightController::RenameBookmark(
  const std::string& from, const std::string& to, const QString& file)
{
  const QString old = QString::fromStdString(from), name = QString::fromStdString(to);
  QString why;
  if (!this->Bookmarks->Find(from))
    why = QString("no bookmark '%1'").arg(old);
  else if (to.empty())
    why = "a bookmark needs a name";
  else if (to != from && this->Bookmarks->Find(to))
    why = QString("a bookmark '%1' exists already").arg(name);
  if (!why.isEmpty())
  {
    this->V.ShowMessage(QString("bookmark '%1' not renamed: %2").arg(old).arg(why), 5000);
    return false;
  }
  if (to == from)
    return true;
  this->Bookmarks->Rename(from, to);
  if (!this->SaveBookmarks(file))
    return false;
  this->V.ShowMessage(QString("bookmark '%1' renamed to '%2'").arg(old).arg(name), 5000);
  return true;
}

bool FlightController::DeleteBookmark(const std::string& name, const QString& file)
{
  const QString shown = QString::fromStdString(name);
  if (!this->Bookmarks->Remove(name))
  {
    this->V.ShowMessage(QString("no bookmark '%1' to delete").arg(shown), 5000);
    return false;
  }
  if (!this->SaveBookmarks(file))
    return false;
  this->V.ShowMessage(QString("bookmark '%1' deleted").arg(shown), 5000);
  return true;
}

bool FlightController::LoadBookmarks(const QString& file)
{
  const bool ok = this->Bookmarks->Load(file.toStdString());
  if (!ok)
    this->V.Report(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

void FlightController::SetNeighbours(vtkSmartPointer<vtkPolyData> neighbours)
{
  this->SeeThrough.clear();
  this->SeeThroughActor->SetVisibility(false);
  this->Neighbours = neighbours;
  this->V.NeighbourMapper->SetInputData(neighbours);
  this->Obstruction->SetInputData(neighbours);
  this->UpdateIndicator();
}

// Drawn translucent while some neighbours are see-through, unless hidden
// (HoverCam) or fully transparent.
void FlightController::ShowSeeThrough()
{
  this->SeeThroughActor->SetVisibility(!this->SeeThrough.empty() && !this->SeeThroughHidden &&
    this->SeeThroughActor->GetProperty()->GetOpacity() > 0 && !this->ObjectsIsolated());
  this->UpdateIndicator();
}

void FlightController::SetIndicator(QLabel* label)
{
  this->Indicator = label;
  this->UpdateIndicator();
}

void FlightController::UpdateIndicator()
{
  if (!this->Indicator)
    return;
  // Isolated objects show no neighbours at all: nothing to say then.
  const std::size_t n = this->SeeThrough.size();
  const bool shown = n > 0 && !this->ObjectsIsolated();
  if (shown)
    this->Indicator->setText(
      QString("%1 %2 in front: %3")
        .arg(n)
        .arg(n == 1 ? "neighbour" : "neighbours")
        .arg(this->AreSeeThroughNeighboursDrawn() ? "see-through" : "left out"));
  else
    this->Indicator->clear();
  this->Indicator->setVisible(shown);
}

bool FlightController::AreSeeThroughNeighboursDrawn() const
{
  return this->SeeThroughActor->GetVisibility() != 0;
}

void FlightController::SetSeeThroughOpacity(double opacity)
{
  this->SeeThroughActor->GetProperty()->SetOpacity(opacity);
  this->ShowSeeThrough();
}

void FlightController::ClearViewTo(const vtkPanoramaNavigation::Pose& target, bool hide)
{
  if (!this->Neighbours)
    return;
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(this->V.DetailRenderer->GetActiveCamera());
  vtkPanoramaNavigation::Apply(target, camera);
  this->SetSeeThrough(this->Obstruction->Find(camera, this->DetailAspect()), hide);
}

void FlightController::ClearViewOfBuilding()
{
  this->ClearViewOfBuilding(
    vtkPanoramaNavigation::FromCamera(this->V.DetailRenderer->GetActiveCamera()));
}

void FlightController::ClearViewOfBuilding(const vtkPanoramaNavigation::Pose& target)
{
  if (!this->Neighbours || !this->V.SelectedMapper->GetInput())
    return;
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(this->V.DetailRenderer->GetActiveCamera());
  vtkPanoramaNavigation::Apply(target, camera);
  this->SetSeeThrough(this->Obstruction->FindOccluders(
    camera, this->DetailAspect(), this->V.SelectedMapper->GetInput()));
}

void FlightController::SetSeeThrough(const std::vector<int>& buildings, bool hide)
{
  if (!this->Neighbours)
    return;
  if (buildings == this->SeeThrough)
  {
    this->SeeThroughHidden = hide;
    this->ShowSeeThrough();
    return;
  }
  this->SeeThrough = buildings;
  this->SeeThroughHidden = hide;
  if (buildings.empty())
  {
    this->V.NeighbourMapper->SetInputData(this->Neighbours);
    this->SeeThroughActor->SetVisibility(false);
    this->UpdateIndicator();
    if (this->DetailShown())
      this->V.DetailWindow->Render();
    return;
  }
  // One pass over the neighbours' cells: a 0/1 mask split by threshold.
  vtkNew<vtkPolyData> marked;
  marked->ShallowCopy(this->Neighbours);
  vtkDataArray* ids = this->Neighbours->GetCellData()->GetArray("BuildingIndex");
  vtkNew<vtkIntArray> mask;
  mask->SetName("SeeThrough");
  mask->SetNumberOfValues(marked->GetNumberOfCells());
  for (vtkIdType c = 0; c < marked->GetNumberOfCells(); ++c)
    mask->SetValue(c,
      std::binary_search(buildings.begin(), buildings.end(), static_cast<int>(ids->GetTuple1(c))));
  marked->GetCellData()->AddArray(mask);
  this->V.NeighbourMapper->SetInputData(AppCells::CellsWith(marked, "SeeThrough", 1, true));
  this->SeeThroughMapper->SetInputData(AppCells::CellsWith(marked, "SeeThrough", 1, false));
  this->ShowSeeThrough();
}
