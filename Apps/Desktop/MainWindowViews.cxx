// SPDX-License-Identifier: BSD-3-Clause
// MainWindow's two views: their VTK renderers and actors, the mouse in each
// (what a click, hover or drag does in each mode), the overview's layout
// marks and the legends' strips.
#include "MainWindow.h"

#include "DetailStyle.h"
#include "OverviewLabels.h"
#include "OverviewStyle.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor2D.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellPicker.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkLookupTable.h"
#include "vtkPanoramaViewport.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkUrbanLensPalette.h"

#include <QAction>
#include <QLabel>
#include <QSplitter>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

void MainWindow::BuildViews()
{
  this->DetailWidget = new QVTKOpenGLNativeWidget(this);
  this->OverviewWidget = new QVTKOpenGLNativeWidget(this);
  this->DetailWidget->setRenderWindow(this->DetailWindow);
  this->OverviewWidget->setRenderWindow(this->OverviewWindow);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  splitter->addWidget(this->DetailWidget);
  splitter->addWidget(this->OverviewWidget);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  this->setCentralWidget(splitter);

  // No multisampling: VTK asks for 8 samples by default, which on a
  // software rasterizer (llvmpipe) costs several times the frame itself.
  this->DetailWindow->SetMultiSamples(0);
  this->OverviewWindow->SetMultiSamples(0);
  this->DetailRenderer->SetBackground(0.92, 0.94, 0.97);
  this->DetailWindow->AddRenderer(this->DetailRenderer);
  this->DetailRenderer->AddActor(this->SelectedActor);
  this->DetailRenderer->AddActor(this->NeighbourActor);
  this->SelectedActor->SetMapper(this->SelectedMapper);
  this->NeighbourActor->SetMapper(this->NeighbourMapper);
  // Neighbours dimmed by a pale grey, opaque: translucency would cost a
  // second (translucent) pass every frame.
  this->NeighbourActor->GetProperty()->SetColor(0.82, 0.83, 0.85);
  // (Not the reader's active cell scalars: surface type codes as colours.)
  this->NeighbourMapper->ScalarVisibilityOff();
  this->NeighbourActor->GetProperty()->SetAmbient(0.5);
  this->NeighbourActor->GetProperty()->SetDiffuse(0.5);
  // Neighbours in front of the façade looked at: translucent (the second
  // pass only while some are), seen through but still there for orientation,
  // and never picked, so that clicks reach the façade behind them.
  this->Flights->Attach();
  // Surface types in the overview's colours (the one palette of every view).
  vtkNew<vtkLookupTable> types;
  types->SetNumberOfTableValues(vtkUrbanLensPalette::NumberOfSurfaceTypes);
  for (int i = 0; i < vtkUrbanLensPalette::NumberOfSurfaceTypes; ++i)
  {
    double rgb[3];
    vtkUrbanLensPalette::GetSurfaceColor(i, rgb);
    types->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  types->SetTableRange(0, vtkUrbanLensPalette::NumberOfSurfaceTypes - 1);
  types->Build();
  this->SelectedMapper->SetLookupTable(types);
  this->SelectedMapper->SetScalarModeToUseCellFieldData();
  this->SelectedMapper->SelectColorArray("SurfaceType");
  this->SelectedMapper->SetScalarRange(0, vtkUrbanLensPalette::NumberOfSurfaceTypes - 1);
  this->SelectedMapper->SetColorModeToMapScalars();
  this->SelectedMapper->ScalarVisibilityOn();
  vtkNew<DetailStyle> detailStyle;
  detailStyle->SetDefaultRenderer(this->DetailRenderer);
  detailStyle->Click = [this](int x, int y) { this->DetailClick(x, y); };
  detailStyle->Hover = [this](int x, int y) { this->DetailHover(x, y); };
  this->DetailWidget->interactor()->SetInteractorStyle(detailStyle);
  // The user moving the detail camera himself leaves the façade view: the
  // neighbours come back.
  detailStyle->AddObserver(
    vtkCommand::StartInteractionEvent, this->Flights.get(), &FlightController::RestoreNeighbours);
  this->Picker->SetTolerance(0.0005);
  // Measurements, drawn in the detail view (and as overlays on the overview).
  this->Measures->Attach();

  this->OverviewRenderer->SetPass(this->Pass);
  this->OverviewRenderer->AddActor(this->OverviewActor);
  this->OverviewActor->SetMapper(this->OverviewMapper);
  this->OverviewWindow->AddRenderer(this->OverviewRenderer);
  this->Pass->SetBackground(0.97, 0.97, 0.97);
  // Before a file is open the pass clears to the renderer's background
  // (black by default): the panorama's, and a hint how to open one.
  this->OverviewRenderer->SetBackground(0.97, 0.97, 0.97);
  this->OverviewHint->SetInput("Open a city model: File > Open (Ctrl+O) or drop a file here");
  this->OverviewHint->PickableOff();
  vtkTextProperty* hint = this->OverviewHint->GetTextProperty();
  hint->SetFontFamilyToArial();
  hint->SetFontSize(15);
  hint->SetColor(0.35, 0.35, 0.35);
  hint->SetJustificationToCentered();
  hint->SetVerticalJustificationToCentered();
  this->OverviewLabelRenderer->AddActor2D(this->OverviewHint);
  this->Style = vtkSmartPointer<OverviewStyle>::New();
  this->Style->Pass = this->Pass;
  this->Style->SetDefaultRenderer(this->OverviewRenderer);
  this->Style->Changed = [this]() { this->OverviewWindow->Render(); };
  this->Style->Click = [this](double px, double py) {
    if (this->CurrentMode == Measure)
    {
      double p[3], n[3];
      if (this->Navigation->Pick(px, py, p, n))
        this->Measures->MeasureAt(p, px, py, this->OverviewMetresPerPixel());
      return;
    }
    double p[3], n[3];
    if (this->Navigation->Pick(px, py, p, n))
      this->Identify(p, this->Building); // the overview draws the building's own surfaces
    // Navigate frames the façade: its window height fills HoverCamFill of the view.
    vtkPanoramaNavigation::Pose pose;
    this->Navigation->SetViewAngle(this->DetailRenderer->GetActiveCamera()->GetViewAngle());
    if (this->Navigation->NavigateView(px, py, pose))
    {
      this->Flights->ClearViewTo(pose);
      this->Flights->FlyTo(pose);
    }
  };
  this->Style->Hover = [this](double px, double py) {
    this->ShowStatus(px, py);
    if (this->CurrentMode == HoverCam)
    {
      vtkPanoramaNavigation::Pose pose;
      this->Navigation->SetViewAngle(this->DetailRenderer->GetActiveCamera()->GetViewAngle());
      if (this->Navigation->HoverCamView(px, py, pose))
      {
        this->Flights->ClearViewTo(pose, true);
        vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
        this->DetailRenderer->ResetCameraClippingRange();
        this->DetailWindow->Render(); // its end renders the overview with the new frustum
      }
    }
  };
  this->Style->Drag = [this](double px, double py, bool shift) {
    // Both drags are drawn while they last (the overlay's temporary segments).
    const double* press = this->Style->GetPressPixel();
    if (this->CurrentMode == Sketch)
    {
      if (this->SketchPixels.empty() && press[0] >= 0)
        this->SketchPixels.push_back({ { press[0], press[1] } });
      this->SketchPixels.push_back({ { px, py } });
      this->Measures->UpdateMarkers(FlightController::SketchOutline(this->SketchPixels));
      this->OverviewWindow->Render();
    }
    else if (this->CurrentMode == Measure && shift)
      this->Measures->DragArea(press, px, py);
  };
  this->Style->Release = [this](double px, double py, bool) {
    if (this->CurrentMode == Sketch && !this->SketchPixels.empty())
    {
      this->Flights->FlyPath(this->Navigation->SketchPath(this->SketchPixels));
      this->SketchPixels.clear();
      this->Measures->UpdateMarkers();
    }
    else if (this->CurrentMode == Measure)
      this->Measures->ReleaseArea(px, py);
  };
  this->OverviewWidget->interactor()->SetInteractorStyle(this->Style);

  // The overview's measurement labels follow its pan and zoom.
  this->OverviewWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::LayoutOverview);
  this->OverviewWindow->AddObserver(
    vtkCommand::StartEvent, this->Measures.get(), &MeasurementController::PlaceOverviewLabels);
  this->OverviewWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::PlaceLayoutMarks);
  this->DetailWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::LayoutDetail);
  this->DetailWindow->AddObserver(
    vtkCommand::StartEvent, this->Measures.get(), &MeasurementController::PlaceDetailLabels);
  // Every detail frame updates the overview's frustum highlight.
  this->DetailWindow->AddObserver(vtkCommand::EndEvent, this, &MainWindow::UpdateFrustum);
}

void MainWindow::ShowStatus(double px, double py)
{
  double p[3], n[3];
  int cam = -1;
  if (!this->Navigation->Pick(px, py, p, n, &cam))
  {
    this->Status->setText("");
    return;
  }
  // The surface is the one under the point: a façade camera also sees
  // roofs and ground, which are not its wall.
  const int facade = static_cast<int>(
    vtkDataArray::SafeDownCast(this->Navigation->GetRig()->GetColumnByName("FacadeIndex"))
      ->GetTuple1(cam));
  QString text = QString("facade %1  %2").arg(facade).arg(this->Where.Position(p));
  const QString surface =
    Readout::Surface(this->Where.GetTriangles(), this->Where.SurfaceCellAt(p, this->Building));
  if (!surface.isEmpty())
    text += "  " + surface;
  if (this->Thematic->GetOverviewColoring() == ThematicColors)
    text += this->Thematic->ThematicValueText(p);
  this->Status->setText(text);
}

void MainWindow::DetailClick(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0, this->DetailRenderer) || !this->Picker->GetDataSet())
    return;
  double p[3];
  this->Picker->GetPickPosition(p);
  if (this->CurrentMode == Measure)
  {
    this->Measures->MeasureAt(p, -1, -1, // not on the panorama: no overlay segment
      vtkMeasurementSnap::MetresPerPixel(
        this->DetailRenderer->GetActiveCamera(), p, this->DetailWindow->GetSize()[1]));
    return;
  }
  // Picking a building in the detail view selects it.
  vtkDataArray* b = this->Picker->GetDataSet()->GetCellData()->GetArray("BuildingIndex");
  this->Identify(p,
    b && this->Picker->GetCellId() >= 0 ? static_cast<int>(b->GetTuple1(this->Picker->GetCellId()))
                                        : this->Building);
  if (b && this->Picker->GetCellId() >= 0)
  {
    const int index = static_cast<int>(b->GetTuple1(this->Picker->GetCellId()));
    if (index != this->Building)
      this->SelectBuilding(index);
  }
}

void MainWindow::DetailHover(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0, this->DetailRenderer) || !this->Picker->GetDataSet())
  {
    this->Status->setText("");
    return;
  }
  double p[3];
  this->Picker->GetPickPosition(p);
  QString text = this->Where.Position(p);
  // Looked up in the whole model: the drawn pieces lose the string ids.
  const QString surface =
    Readout::Surface(this->Where.GetTriangles(), this->Where.SurfaceCellAt(p));
  if (!surface.isEmpty())
    text += "  " + surface;
  if (this->Thematic->GetDetailColoring() == ThematicColors)
    text += this->Thematic->ThematicValueText(p);
  this->Status->setText(text);
}

double MainWindow::OverviewMetresPerPixel() const
{
  vtkTable* rig = this->Navigation->GetRig();
  vtkDataArray* size = rig ? rig->GetFieldData()->GetArray("PixelSize") : nullptr;
  if (!size)
    return 0.0;
  // Screen pixels per panorama pixel at the display's zoom (one scale everywhere).
  const double scale = this->Pass->GetViewport()->GetScale();
  return scale > 0 ? size->GetTuple1(0) / scale : 0.0;
}

void MainWindow::PlaceLayoutMarks()
{
  // The display's mapping as it will draw this frame: its zoom and centre,
  // the panorama renderer's size now (the pass learns it only while drawing).
  vtkPanoramaViewport* shown = this->Pass->GetViewport();
  vtkNew<vtkPanoramaViewport> viewport;
  viewport->SetPanoramaSize(shown->GetPanoramaSize());
  const int* size = this->OverviewRenderer->GetSize();
  viewport->SetViewportSize(size[0], size[1]);
  viewport->SetZoom(shown->GetZoom());
  double c[2];
  shown->GetCenter(c);
  viewport->SetCenter(c[0], c[1]);
  std::vector<vtkPanoramaLayoutOverlay::Placed> labels;
  this->LayoutOverlay->Place(viewport, this->LayoutTicks, labels);
  while (this->LayoutLabels.size() < labels.size())
  {
    auto t = vtkSmartPointer<vtkTextActor>::New();
    t->PickableOff();
    vtkTextProperty* p = t->GetTextProperty();
    p->SetFontFamilyToArial();
    p->SetColor(60 / 255.0, 60 / 255.0, 60 / 255.0);
    p->SetJustificationToLeft();
    p->SetVerticalJustificationToTop();
    // Legible where a small gap makes it reach over the next row's top.
    p->SetBackgroundColor(0.97, 0.97, 0.97);
    p->SetBackgroundOpacity(0.8);
    this->OverviewLabelRenderer->AddActor2D(t);
    this->LayoutLabels.push_back(t);
  }
  for (std::size_t i = 0; i < this->LayoutLabels.size(); ++i)
  {
    vtkTextActor* t = this->LayoutLabels[i];
    t->SetVisibility(i < labels.size());
    if (i >= labels.size())
      continue;
    t->SetInput(labels[i].Text.c_str());
    t->GetTextProperty()->SetFontSize(labels[i].FontSize);
    t->SetDisplayPosition(
      static_cast<int>(std::lround(labels[i].X)), static_cast<int>(std::lround(labels[i].Y)));
    // Read whole by the view's edges ("outer ring" under the bottom row).
    OverviewLabels::KeepInside(t, this->OverviewLabelRenderer, size[0], size[1]);
  }
  this->OverviewHint->SetVisibility(this->Building < 0);
  this->OverviewHint->SetDisplayPosition(size[0] / 2, size[1] / 2);
}

std::vector<vtkTextActor*> MainWindow::GetLayoutLabels() const
{
  std::vector<vtkTextActor*> shown;
  for (const auto& t : this->LayoutLabels)
    if (t->GetVisibility())
      shown.push_back(t);
  return shown;
}

void MainWindow::SetFacadeNumbers(bool on)
{
  this->Menus->GetFacadeNumbersAction()->setChecked(on); // toggled: the overlay and a new frame
}

bool MainWindow::GetFacadeNumbers() const
{
  return this->LayoutOverlay->GetFacadeNumbers();
}

void MainWindow::SetOverviewStylization(vtkPanoramaStylization::Styles style)
{
  const auto& actions = this->Menus->GetStyleActions();
  if (style < 0 || style >= static_cast<int>(actions.size()))
    return;
  actions[style]->setChecked(true);
  this->Pass->GetStylization()->SetStyle(style);
  this->OverviewWindow->Render();
}

vtkPanoramaStylization::Styles MainWindow::GetOverviewStylization() const
{
  return static_cast<vtkPanoramaStylization::Styles>(this->Pass->GetStylization()->GetStyle());
}

namespace
{
// A legend's strip at the right of `window` while `shown` (at most 0.3 of
// the width), the main renderer the rest: the legend never covers the view.
// Returns whether the main renderer's viewport changed.
bool LayoutLegendStrip(
  vtkRenderWindow* window, vtkRenderer* main, vtkRenderer* legend, bool shown, double width)
{
  const int* size = window->GetSize();
  const double strip = shown && size[0] > 0 ? std::min(0.3, width / size[0]) : 0.0;
  const double* v = main->GetViewport();
  const bool changed = std::fabs(v[2] - (1.0 - strip)) > 1e-12;
  if (changed)
    main->SetViewport(0, 0, 1.0 - strip, 1);
  legend->SetDraw(strip > 0);
  if (strip > 0)
    legend->SetViewport(1.0 - strip, 0, 1, 1);
  return changed;
}
}

void MainWindow::LayoutOverview()
{
  // The panorama is drawn anew into a viewport of another size.
  if (LayoutLegendStrip(this->OverviewWindow, this->OverviewRenderer, this->OverviewLegendRenderer,
        this->Thematic->GetOverviewLegend()->GetVisibility(), OverviewLegendWidth))
    this->Pass->Invalidate();
}

void MainWindow::LayoutDetail()
{
  // The detail legend is shown while the detail view is thematic.
  LayoutLegendStrip(this->DetailWindow, this->DetailRenderer, this->DetailLegendRenderer,
    this->Thematic->GetDetailColoring() == ThematicColors, DetailLegendWidth);
}

double MainWindow::DetailAspect()
{
  // The model's part of the detail view (beside the legend's strip, if any).
  this->LayoutDetail();
  const int* size = this->DetailWindow->GetSize();
  const double* v = this->DetailRenderer->GetViewport();
  const double w = (v[2] - v[0]) * size[0], h = (v[3] - v[1]) * size[1];
  return h > 0 ? w / h : 1.0;
}
