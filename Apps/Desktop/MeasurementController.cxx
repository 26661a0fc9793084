// SPDX-License-Identifier: BSD-3-Clause
#include "MeasurementController.h"

#include "AppView.h"
#include "OverviewLabels.h"

#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkPanoramaDisplayPass.h"
#include "vtkPanoramaViewport.h"
#include "vtkPoints.h"
#include "vtkProperty.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUrbanLensCRS.h"

#include <QListWidget>

#include <algorithm>
#include <cmath>

MeasurementController::MeasurementController(AppView& view, QObject* parent)
  : QObject(parent)
  , V(view)
{}

void MeasurementController::Attach()
{
  // Drawn in the detail view (and as overlays on the overview).
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(this->Lines);
  this->LineActor->SetMapper(mapper);
  this->LineActor->GetProperty()->SetColor(0.85, 0.1, 0.1);
  this->LineActor->GetProperty()->SetLineWidth(3);
  this->LineActor->GetProperty()->SetLighting(false);
  this->LineActor->PickableOff();
  this->V.DetailRenderer->AddActor(this->LineActor);
}

MeasurementController::~MeasurementController() = default;

void MeasurementController::RemoveLabels(const Shown& m)
{
  this->V.DetailRenderer->RemoveActor2D(m.DetailLabel);
  if (m.OverviewLabel)
    this->V.OverviewLabelRenderer->RemoveActor2D(m.OverviewLabel);
}

void MeasurementController::Clear()
{
  for (const Shown& m : this->ShownNow)
    this->RemoveLabels(m);
  this->ShownNow.clear();
  if (this->HavePoint) // its prompt goes with it
    this->V.ShowMessage(QString(), 0);
  this->HavePoint = false;
  this->Refresh();
  if (this->V.Building >= 0)
    this->V.RenderAll();
}

void MeasurementController::Stash()
{
  if (this->HavePoint) // a first point waits on its own building only, and its prompt with it
    this->V.ShowMessage(QString(), 0);
  this->HavePoint = false;
  if (this->V.Building < 0)
    return;
  for (const Shown& m : this->ShownNow)
    this->RemoveLabels(m);
  this->ShownElsewhere[this->V.Building] = std::move(this->ShownNow);
  this->ShownNow.clear();
  this->Refresh();
}

void MeasurementController::Restore(int index)
{
  const auto kept = this->ShownElsewhere.find(index);
  if (kept == this->ShownElsewhere.end())
    return;
  this->ShownNow = std::move(kept->second);
  this->ShownElsewhere.erase(kept);
  for (const Shown& m : this->ShownNow)
  {
    this->V.DetailRenderer->AddActor2D(m.DetailLabel);
    if (m.OverviewLabel)
      this->V.OverviewLabelRenderer->AddActor2D(m.OverviewLabel);
  }
  this->Refresh();
}

bool MeasurementController::Remove(int index)
{
  if (index < 0 || index >= static_cast<int>(this->ShownNow.size()))
    return false;
  this->RemoveLabels(this->ShownNow[static_cast<std::size_t>(index)]);
  this->ShownNow.erase(this->ShownNow.begin() + index);
  this->Refresh();
  // The row below (or the new last one) is the selection: Delete again goes on.
  if (this->List)
    this->List->setCurrentRow(std::min(index, this->List->count() - 1));
  if (this->V.Building >= 0)
    this->V.RenderAll();
  return true;
}

void MeasurementController::Refresh()
{
  if (this->List)
    this->List->clear();
  this->Distances.clear();
  this->Areas.clear();
  this->Measurements.clear();
  this->MarkerSegments.clear();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (const Shown& m : this->ShownNow)
  {
    (m.Data.Area ? this->Areas : this->Distances).push_back(m.Data.Value);
    this->Measurements.push_back(m.Data);
    if (this->List)
      this->List->addItem((m.Data.Area ? "area " : "distance ") + m.Text);
    this->MarkerSegments.insert(this->MarkerSegments.end(), m.Markers.begin(), m.Markers.end());
    if (!m.Data.Area && m.Data.Points.size() == 2)
    {
      const vtkIdType ids[2] = { pts->InsertNextPoint(m.Data.Points[0].data()),
        pts->InsertNextPoint(m.Data.Points[1].data()) };
      lines->InsertNextCell(2, ids);
    }
    else if (m.Data.Area && m.Data.Points.size() >= 2)
    {
      // An area's outline through its corners on the model, closed.
      std::vector<vtkIdType> ids;
      for (const auto& p : m.Data.Points)
        ids.push_back(pts->InsertNextPoint(p.data()));
      ids.push_back(ids.front());
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    }
  }
  this->Lines->Initialize();
  this->Lines->SetPoints(pts);
  this->Lines->SetLines(lines);
  this->Lines->Modified();
  this->UpdateMarkers();
}

void MeasurementController::AddShown(Shown m)
{
  // A label with the value in each view: dark blue on white, unlike the
  // red measurement lines and any colour map's end.
  auto style = [](vtkTextProperty* t) {
    t->SetFontSize(13);
    t->BoldOn();
    t->SetColor(0.05, 0.1, 0.45);
    t->SetBackgroundColor(1, 1, 1);
    t->SetBackgroundOpacity(0.85);
    t->SetJustificationToCentered();
    t->SetVerticalJustificationToCentered();
  };
  // 2D text over each view (never hidden by the model), placed before
  // every frame just above the measurement's middle.
  m.DetailLabel = vtkSmartPointer<vtkTextActor>::New();
  m.DetailLabel->SetInput(m.Text.toUtf8().constData());
  m.DetailLabel->PickableOff();
  style(m.DetailLabel->GetTextProperty());
  this->V.DetailRenderer->AddActor2D(m.DetailLabel);
  if (m.Pixel[0] >= 0)
  {
    m.OverviewLabel = vtkSmartPointer<vtkTextActor>::New();
    m.OverviewLabel->SetInput(m.Text.toUtf8().constData());
    style(m.OverviewLabel->GetTextProperty());
    m.OverviewLabel->PickableOff();
    this->V.OverviewLabelRenderer->AddActor2D(m.OverviewLabel);
  }
  this->ShownNow.push_back(m);
  this->Refresh();
  this->V.RenderAll(); // each window places its labels as it starts (StartEvent)
}

void MeasurementController::PlaceOverviewLabels()
{
  for (const Shown& m : this->ShownNow)
    if (m.OverviewLabel)
    {
      double x = 0, y = 0;
      this->V.Pass->GetViewport()->PanoramaToDisplay(m.Pixel[0], m.Pixel[1], x, y);
      // The panorama's part of the overview (left of the legend's strip):
      // a value whose measurement is out of view is not shown, one by an
      // edge is shifted in whole.
      const int* size = this->V.OverviewRenderer->GetSize();
      const bool inView = x >= 0 && y >= 0 && x <= size[0] && y <= size[1];
      m.OverviewLabel->SetVisibility(inView);
      m.OverviewLabel->SetDisplayPosition(
        static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)) + LabelOffset);
      if (inView)
        OverviewLabels::KeepInside(
          m.OverviewLabel, this->V.OverviewLabelRenderer, size[0], size[1]);
    }
}

void MeasurementController::PlaceDetailLabels()
{
  vtkRenderer* renderer = this->V.DetailRenderer;
  if (!this->ShownNow.empty())
  {
    std::vector<vtkPolyData*> surfaces;
    if (this->V.SelectedActor->GetVisibility())
      surfaces.push_back(this->V.SelectedMapper->GetInput());
    if (this->V.NeighbourActor->GetVisibility())
      surfaces.push_back(vtkPolyData::SafeDownCast(this->V.NeighbourMapper->GetInput()));
    this->Occlusion->SetSurfaces(surfaces);
  }
  for (const Shown& m : this->ShownNow)
  {
    renderer->SetWorldPoint(m.Anchor[0], m.Anchor[1], m.Anchor[2], 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    // Behind the camera, or every measured point hidden from it by the
    // model: not shown (a distance across the building has its middle
    // inside it, yet is seen while one of its ends is). The occlusion is a
    // ray cast against the drawn opaque geometry (the building and the
    // opaque neighbours; vtkLabelOcclusion, vtkCellLocator), not a z-buffer
    // read: it is known before the frame that draws the label.
    bool hidden = !m.Data.Points.empty();
    for (const auto& q : m.Data.Points)
      if (!this->Occlusion->IsOccluded(renderer->GetActiveCamera(), q.data()))
      {
        hidden = false;
        break;
      }
    m.DetailLabel->SetVisibility(d[2] >= 0 && d[2] <= 1 && !hidden);
    m.DetailLabel->SetDisplayPosition(
      static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1])) + LabelOffset);
  }
}

vtkTextActor* MeasurementController::GetDetailLabel(int index)
{
  return index >= 0 && index < static_cast<int>(this->ShownNow.size())
    ? this->ShownNow[index].DetailLabel.GetPointer()
    : nullptr;
}

vtkTextActor* MeasurementController::GetOverviewLabel(int index)
{
  return index >= 0 && index < static_cast<int>(this->ShownNow.size())
    ? this->ShownNow[index].OverviewLabel.GetPointer()
    : nullptr;
}

bool MeasurementController::Export(const QString& file, const std::string& srsName)
{
  std::string error;
  const bool ok = file.endsWith(".csv", Qt::CaseInsensitive)
    ? vtkMeasurementWriter::WriteCSV(
        file.toLocal8Bit().constData(), this->Measurements, this->V.Where.GetFrame(), error)
    : vtkMeasurementWriter::WriteGeoJSON(file.toLocal8Bit().constData(), this->Measurements,
        this->V.Where.GetFrame(), srsName, error);
  if (!ok)
    return this->V.Report(QString::fromStdString(error));
  this->V.ShowMessage(
    QString("%1 measurements written to %2").arg(this->Measurements.size()).arg(file), 5000);
  return true;
}

void MeasurementController::AddMeasurement(const std::array<double, 3>& a,
  const std::array<double, 3>& b, double distance, const std::array<double, 2>& pixelA,
  const std::array<double, 2>& pixelB)
{
  Shown m;
  m.Data = { false, distance, { a, b } };
  m.Text = QString("%1 m").arg(distance, 0, 'f', 2);
  for (int k = 0; k < 3; ++k)
    m.Anchor[k] = 0.5 * (a[k] + b[k]);
  // Where both ends lie on the panorama the segment is drawn over it, the
  // label at its middle; else the label where the panorama shows the
  // segment's middle (or its second end).
  if (pixelA[0] >= 0 && pixelB[0] >= 0)
  {
    m.Markers.push_back({ { pixelA[0], pixelA[1], pixelB[0], pixelB[1] } });
    m.Pixel = { { 0.5 * (pixelA[0] + pixelB[0]), 0.5 * (pixelA[1] + pixelB[1]) } };
  }
  else if (!this->V.Navigation->PixelOf(m.Anchor.data(), m.Pixel[0], m.Pixel[1]) &&
    !this->V.Navigation->PixelOf(b.data(), m.Pixel[0], m.Pixel[1]))
    m.Pixel = { { -1, -1 } };
  this->AddShown(m);
}

void MeasurementController::AddArea(double x0, double y0, double x1, double y1, double area)
{
  Shown m;
  // The outline for the export: the rectangle's corners where they lie on the model.
  m.Data = { true, area, {} };
  for (const auto& corner :
    { std::array<double, 2>{ { x0, y0 } }, std::array<double, 2>{ { x1, y0 } },
      std::array<double, 2>{ { x1, y1 } }, std::array<double, 2>{ { x0, y1 } } })
  {
    double p[3], n[3];
    if (this->V.Navigation->Pick(corner[0], corner[1], p, n))
      m.Data.Points.push_back({ { p[0], p[1], p[2] } });
  }
  m.Text = QString("%1 m²").arg(area, 0, 'f', 2);
  m.Markers = { { { x0, y0, x1, y0 } }, { { x1, y0, x1, y1 } }, { { x1, y1, x0, y1 } },
    { { x0, y1, x0, y0 } } };
  m.Pixel = { { 0.5 * (x0 + x1), 0.5 * (y0 + y1) } };
  double p[3], n[3];
  if (this->V.Navigation->Pick(m.Pixel[0], m.Pixel[1], p, n))
    m.Anchor = { { p[0], p[1], p[2] } };
  else if (!m.Data.Points.empty())
    m.Anchor = m.Data.Points.front();
  this->AddShown(m);
}

void MeasurementController::DragArea(const double press[2], double px, double py)
{
  if (this->RectangleStart[0] < 0)
    this->RectangleStart = { { press[0] >= 0 ? press[0] : px, press[1] >= 0 ? press[1] : py } };
  const double x0 = this->RectangleStart[0], y0 = this->RectangleStart[1];
  this->UpdateMarkers({ { { x0, y0, px, y0 } }, { { px, y0, px, py } }, { { px, py, x0, py } },
    { { x0, py, x0, y0 } } });
  this->V.ShowMessage(
    QString("area %1 m²").arg(this->V.Navigation->RectangleArea(x0, y0, px, py), 0, 'f', 2), 0);
  this->V.OverviewWindow->Render();
}

bool MeasurementController::ReleaseArea(double px, double py)
{
  if (this->RectangleStart[0] < 0)
    return false;
  const double a =
    this->V.Navigation->RectangleArea(this->RectangleStart[0], this->RectangleStart[1], px, py);
  this->AddArea(this->RectangleStart[0], this->RectangleStart[1], px, py, a);
  this->RectangleStart = { { -1, -1 } };
  // The drag's running value (no timeout) gives way to the result's.
  this->V.ShowMessage(QString("area %1 m²").arg(a, 0, 'f', 2), 5000);
  return true;
}

void MeasurementController::UpdateMarkers(const std::vector<std::array<double, 4>>& live)
{
  // The newest segments that fit the overview's overlay (64 rectangles; it
  // had 16 segments, and a fifth area took the first one's outline); a drag
  // in progress (`live`) comes first.
  std::vector<std::array<double, 4>> all(this->MarkerSegments);
  all.insert(all.end(), live.begin(), live.end());
  const std::size_t n = all.size(), most = vtkPanoramaDisplayPass::MaximumMarkers;
  this->V.Pass->SetMarkers(std::vector<std::array<double, 4>>(
    all.begin() + static_cast<std::ptrdiff_t>(n > most ? n - most : 0), all.end()));
}

void MeasurementController::MeasureAt(
  const double picked[3], double px, double py, double metresPerPixel)
{
  // Snapped to the clicked polygon's nearest corner (else edge) within the
  // setting's pixels at this click's scale.
  double p[3] = { picked[0], picked[1], picked[2] };
  vtkPolyData* triangles = this->V.Where.GetTriangles();
  vtkDataArray* polygon = triangles ? triangles->GetCellData()->GetArray("PolygonIndex") : nullptr;
  const vtkIdType cell = this->V.Where.SurfaceCellAt(picked, this->V.Building);
  if (polygon && cell >= 0 && this->SnapPixels > 0 && metresPerPixel > 0)
  {
    this->V.Snapper->SetTolerance(this->SnapPixels * metresPerPixel);
    double n[3], q[3], sx = px, sy = py;
    int camera = -1;
    if (this->V.Snapper->Snap(static_cast<vtkIdType>(polygon->GetTuple1(cell)), picked, p) !=
        vtkMeasurementSnap::None &&
      px >= 0)
    {
      // The marker from the snapped point, among the clicked camera's own
      // pixels: a corner shows in the next camera too, perhaps another row.
      // Where the clicked camera does not show it, no snap.
      if (this->V.Navigation->Pick(px, py, q, n, &camera) &&
        this->V.Navigation->PixelOf(p, sx, sy, 0.05 + metresPerPixel, camera))
      {
        px = sx;
        py = sy;
      }
      else
        std::copy(picked, picked + 3, p);
    }
  }
  // Two clicks, in either view: the first point waits for the second.
  if (!this->HavePoint)
  {
    this->FirstPoint = { { p[0], p[1], p[2] } };
    this->FirstPixel = { { px, py } };
    this->HavePoint = true;
    this->V.ShowMessage("measure: click the second point", 0);
    return;
  }
  const double d = vtkPanoramaNavigation::Distance3D(this->FirstPoint.data(), p);
  this->HavePoint = false;
  // The result replaces the prompt, which would otherwise stay (it has no timeout).
  this->V.ShowMessage(QString("distance %1 m").arg(d, 0, 'f', 2), 5000);
  this->AddMeasurement(
    this->FirstPoint, { { p[0], p[1], p[2] } }, d, this->FirstPixel, { { px, py } });
}
