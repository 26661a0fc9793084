// SPDX-License-Identifier: BSD-3-Clause
// MainWindow's docks (buildings, measurements, identify, objects, panorama
// settings, colouring, the status bar) and what each menu entry does.
#include "MainWindow.h"

#include "ErrorReporter.h"
#include "IdentifyPanel.h"
#include "ReadingLog.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor2D.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkThematicColorMap.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSizePolicy>
#include <QSpinBox>
#include <QStatusBar>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace
{
// A long panel scrolls inside its dock instead of setting the window's
// minimum height (the left column was 812 px tall: at 768 px screens the
// Solar exposure button was cut off, at 800x600 the docks overlapped).
QScrollArea* Scrolled(QWidget* panel)
{
  auto* area = new QScrollArea(panel->parentWidget());
  area->setWidget(panel);
  area->setWidgetResizable(true);
  area->setFrameShape(QFrame::NoFrame);
  // As wide as its content and the vertical scroll bar: it scrolls up and
  // down only.
  area->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  area->setMinimumWidth(
    panel->minimumSizeHint().width() + area->verticalScrollBar()->sizeHint().width());
  return area;
}
}

void MainWindow::BuildPanels()
{
  // Side panels: buildings, measurements, settings.
  this->BuildingList = new QListWidget(this);
  auto* dock = new QDockWidget("Buildings", this);
  dock->setObjectName("BuildingsDock");
  dock->setWidget(this->BuildingList);
  this->addDockWidget(Qt::LeftDockWidgetArea, dock);
  connect(this->BuildingList, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != this->Building)
      this->SelectBuilding(row);
  });
  this->MeasurementList = new QListWidget(this);
  auto* mdock = new QDockWidget("Measurements", this);
  mdock->setObjectName("MeasurementsDock");
  mdock->setWidget(this->MeasurementList);
  this->Measures->SetList(this->MeasurementList);
  this->addDockWidget(Qt::LeftDockWidgetArea, mdock);
  this->Identification = new IdentifyPanel(this);
  auto* idock = new QDockWidget("Identify", this);
  idock->setObjectName("IdentifyDock");
  idock->setWidget(this->Identification);
  // A tab beside the measurements: the two views keep their width.
  this->addDockWidget(Qt::LeftDockWidgetArea, idock);
  this->tabifyDockWidget(mdock, idock);
  mdock->raise();
  // Objects: the shown building's tree, with hide / isolate.
  auto* objects = new QWidget(this);
  auto* olayout = new QVBoxLayout(objects);
  olayout->setContentsMargins(0, 0, 0, 0);
  this->ObjectTree = new QTreeWidget(objects);
  this->ObjectTree->setObjectName("ObjectTree");
  this->ObjectTree->setHeaderHidden(true);
  olayout->addWidget(this->ObjectTree);
  auto* obuttons = new QHBoxLayout();
  auto* isolate = new QPushButton("Isolate", objects);
  auto* hide = new QPushButton("Hide", objects);
  auto* showAll = new QPushButton("Show all", objects);
  isolate->setObjectName("IsolateObject");
  hide->setObjectName("HideObject");
  showAll->setObjectName("ShowAllObjects");
  for (QPushButton* b : { isolate, hide, showAll })
    obuttons->addWidget(b);
  olayout->addLayout(obuttons);
  auto* odock = new QDockWidget("Objects", this);
  odock->setObjectName("ObjectsDock");
  odock->setWidget(objects);
  this->addDockWidget(Qt::LeftDockWidgetArea, odock);
  this->tabifyDockWidget(idock, odock);
  mdock->raise();
  auto current = [this]() {
    QTreeWidgetItem* item = this->ObjectTree->currentItem();
    return item ? item->data(0, Qt::UserRole).toInt() : -1;
  };
  connect(this->ObjectTree, &QTreeWidget::currentItemChanged, this,
    [this, current]() { this->SelectObject(current()); });
  connect(
    isolate, &QPushButton::clicked, this, [this, current]() { this->IsolateObject(current()); });
  connect(hide, &QPushButton::clicked, this, [this, current]() { this->HideObject(current()); });
  connect(showAll, &QPushButton::clicked, this, [this]() { this->ShowAllObjects(); });
  // The selected object's surfaces drawn over the building in a highlight colour.
  this->Tree->Attach(this->ObjectTree, this->Identification);
  auto* settings = new QWidget(this);
  auto* form = new QFormLayout(settings);
  this->SizeBox = new QSpinBox(settings);
  this->SizeBox->setRange(64, 16384);
  this->SizeBox->setValue(2048);
  this->NearBox = new QDoubleSpinBox(settings);
  this->NearBox->setRange(0.01, 1000);
  this->NearBox->setValue(1.0);
  this->FarBox = new QDoubleSpinBox(settings);
  this->FarBox->setRange(-1, 10000);
  this->FarBox->setValue(-1);
  this->FarBox->setSpecialValueText("auto");
  form->addRow("panorama size (px)", this->SizeBox);
  form->addRow("near (m in front)", this->NearBox);
  form->addRow("far (m behind)", this->FarBox);
  this->HoverFillBox = new QDoubleSpinBox(settings);
  this->HoverFillBox->setObjectName("HoverCamFill");
  this->HoverFillBox->setRange(5, 100);
  this->HoverFillBox->setDecimals(0);
  this->HoverFillBox->setSuffix(" %");
  this->HoverFillBox->setValue(100.0 * this->Navigation->GetHoverCamFill());
  this->HoverFillBox->setToolTip(
    "HoverCam: share of the detail view's height the façade fills; the distance follows");
  form->addRow("HoverCam façade height", this->HoverFillBox);
  connect(this->HoverFillBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double percent) { this->Navigation->SetHoverCamFill(percent / 100.0); });
  this->SnapBox = new QSpinBox(settings);
  this->SnapBox->setObjectName("SnapPixels");
  this->SnapBox->setRange(0, 50);
  this->SnapBox->setValue(8);
  this->SnapBox->setSuffix(" px");
  this->SnapBox->setSpecialValueText("off");
  this->SnapBox->setToolTip("Measure: clicks snap to the nearest corner (else edge) of the clicked "
                            "polygon within this distance");
  connect(this->SnapBox, QOverload<int>::of(&QSpinBox::valueChanged), this->Measures.get(),
    &MeasurementController::SetSnapPixels);
  form->addRow("measure: snap within", this->SnapBox);
  auto* sdock = new QDockWidget("Panorama", this);
  sdock->setObjectName("PanoramaDock");
  sdock->setWidget(Scrolled(settings));
  this->addDockWidget(Qt::LeftDockWidgetArea, sdock);
  for (QAbstractSpinBox* b :
    std::initializer_list<QAbstractSpinBox*>{ this->SizeBox, this->NearBox, this->FarBox })
    connect(b, &QAbstractSpinBox::editingFinished, this, [this]() { this->RebuildPanorama(); });

  // Colouring: each view has its own mapping.
  auto* colouring = new QWidget(this);
  auto* cform = new QFormLayout(colouring);
  ThematicController::Widgets boxes;
  boxes.OverviewColoring = new QComboBox(colouring);
  boxes.DetailColoring = new QComboBox(colouring);
  for (QComboBox* box : { boxes.OverviewColoring, boxes.DetailColoring })
    box->addItems({ "surface types", "photographs", "thematic" });
  boxes.ColorMap = new QComboBox(colouring);
  for (const std::string& n : vtkThematicColorMap::GetPresetNames())
    boxes.ColorMap->addItem(QString::fromStdString(n));
  auto* load = new QPushButton("Load rasters...", colouring);
  auto* solar = new QPushButton("Solar exposure", colouring);
  cform->addRow("overview", boxes.OverviewColoring);
  cform->addRow("detail view", boxes.DetailColoring);
  cform->addRow("colour map", boxes.ColorMap);
  // The legend's range, in its units: automatic (the data's) or the user's.
  QCheckBox* rangeAuto = boxes.RangeAuto = new QCheckBox("auto (the data's range)", colouring);
  rangeAuto->setObjectName("ThematicRangeAuto");
  rangeAuto->setChecked(true);
  QDoubleSpinBox* rangeMin = boxes.RangeMinimum = new QDoubleSpinBox(colouring);
  QDoubleSpinBox* rangeMax = boxes.RangeMaximum = new QDoubleSpinBox(colouring);
  rangeMin->setObjectName("ThematicMinimum");
  rangeMax->setObjectName("ThematicMaximum");
  for (QDoubleSpinBox* box : { rangeMin, rangeMax })
  {
    box->setRange(-1e9, 1e9);
    box->setDecimals(2);
    box->setKeyboardTracking(false);
    box->setEnabled(false);
  }
  cform->addRow("legend range", rangeAuto);
  cform->addRow("  minimum", rangeMin);
  cform->addRow("  maximum", rangeMax);
  connect(rangeAuto, &QCheckBox::toggled, this, [this, rangeMin, rangeMax](bool automatic) {
    if (automatic)
      this->SetThematicRangeAuto();
    else
      this->SetThematicRange(rangeMin->value(), rangeMax->value());
  });
  for (QDoubleSpinBox* box : { rangeMin, rangeMax })
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
      [this, rangeAuto, rangeMin, rangeMax](double) {
        if (!rangeAuto->isChecked())
          this->SetThematicRange(rangeMin->value(), rangeMax->value());
      });
  cform->addRow(load);
  cform->addRow(solar);
  auto* cdock = new QDockWidget("Colouring", this);
  cdock->setObjectName("ColouringDock");
  cdock->setWidget(Scrolled(colouring));
  this->addDockWidget(Qt::LeftDockWidgetArea, cdock);
  // The panels their whole height where the window has it, the lists the rest.
  this->resizeDocks({ dock, mdock, sdock, cdock },
    { 100, 100, settings->sizeHint().height(), colouring->sizeHint().height() }, Qt::Vertical);
  auto apply = [this, boxes]() {
    this->SetColoring(static_cast<Coloring>(boxes.OverviewColoring->currentIndex()),
      static_cast<Coloring>(boxes.DetailColoring->currentIndex()));
  };
  connect(boxes.OverviewColoring, QOverload<int>::of(&QComboBox::activated), this, apply);
  connect(boxes.DetailColoring, QOverload<int>::of(&QComboBox::activated), this, apply);
  connect(boxes.ColorMap, QOverload<int>::of(&QComboBox::activated), this,
    [this, boxes](int) { this->SetColorMap(boxes.ColorMap->currentText().toStdString()); });
  connect(load, &QPushButton::clicked, this, [this]() {
    const QString f =
      QFileDialog::getOpenFileName(this, "Raster index", QString(), "JSON (*.json)");
    if (!f.isEmpty() && this->LoadRasters(f))
      this->SetColoring(ThematicColors, this->Thematic->GetDetailColoring());
  });
  connect(solar, &QPushButton::clicked, this, [this]() {
    if (this->ComputeSolar())
      this->SetColoring(ThematicColors, this->Thematic->GetDetailColoring());
  });
  // Legends: a scalar bar in each view (the overview's in a strip beside the panorama).
  this->OverviewWindow->SetNumberOfLayers(2);
  // Its own strip beside the panorama (LayoutOverview), cleared to the
  // panorama's background.
  this->OverviewLegendRenderer->SetLayer(0);
  this->OverviewLegendRenderer->SetBackground(0.97, 0.97, 0.97);
  this->OverviewLegendRenderer->InteractiveOff();
  this->OverviewLegendRenderer->AddActor2D(this->Thematic->GetOverviewLegend());
  this->OverviewWindow->AddRenderer(this->OverviewLegendRenderer);
  // Measurement labels over the whole overview, above the panorama.
  this->OverviewLabelRenderer->SetLayer(1);
  this->OverviewLabelRenderer->InteractiveOff();
  this->OverviewWindow->AddRenderer(this->OverviewLabelRenderer);
  // The layout's marks (façade boundaries, ring labels) over the panorama's
  // gaps, in display pixels: placed again before every frame.
  vtkNew<vtkPolyDataMapper2D> tickMapper;
  tickMapper->SetInputData(this->LayoutTicks);
  this->LayoutTickActor->SetMapper(tickMapper);
  this->LayoutTickActor->GetProperty()->SetColor(60 / 255.0, 60 / 255.0, 60 / 255.0);
  this->LayoutTickActor->GetProperty()->SetLineWidth(1);
  this->LayoutTickActor->PickableOff();
  this->OverviewLabelRenderer->AddActor2D(this->LayoutTickActor);
  // The detail view's legend, likewise in a strip of its own (LayoutDetail)
  // beside the model's part of the view, so that it never covers the model.
  this->DetailLegendRenderer->SetBackground(0.92, 0.94, 0.97);
  this->DetailLegendRenderer->InteractiveOff();
  this->DetailLegendRenderer->SetDraw(false);
  this->DetailLegendRenderer->SetViewport(1.0, 0, 1, 1);
  this->DetailLegendRenderer->AddActor2D(this->Thematic->GetDetailLegend());
  this->DetailWindow->AddRenderer(this->DetailLegendRenderer);
  this->Thematic->Attach(boxes, this);

  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 0); // indeterminate: the steps have no known length
  this->Progress->setMaximumWidth(160);
  this->Progress->setVisible(false);
  this->statusBar()->addWidget(this->Progress);
  // Says while neighbours are see-through (FlightController); hidden otherwise.
  auto* seeThrough = new QLabel(this);
  seeThrough->setObjectName("SeeThroughNote");
  this->statusBar()->addPermanentWidget(seeThrough, 0);
  this->Flights->SetIndicator(seeThrough);
  this->Status = new ReadoutLabel(this);
  this->Status->setObjectName("Readout");
  // A status text that changes with every mouse move must not ask for a
  // new layout (which would resize the render windows): its size hint does
  // not follow the text (ReadoutLabel), at most 620 px leaves the rest of
  // the bar to the messages (errors, modes, prompts), and in a narrow window
  // it gives way to the bar's other widgets, its text elided.
  this->Status->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
  this->Status->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  this->statusBar()->addPermanentWidget(this->Status, 0);
}

void MainWindow::BuildMenus()
{
  MenuController* m = this->Menus =
    new MenuController(this, this->Pass->GetStylization()->GetStyle());
  m->RecentFiles = [this]() { return this->GetRecentFiles(); };
  m->BookmarkNames = [this]() {
    QStringList names;
    for (const auto& b : this->GetBookmarks()->GetBookmarks())
      names << QString::fromStdString(b.Name);
    return names;
  };
  using M = MenuController;
  connect(m, &M::OpenRequested, this, &MainWindow::OpenDialog);
  connect(m, &M::OpenRecentRequested, this, [this](const QString& f) { this->OpenFile(f); });
  connect(m, &M::ExportMeasurementsRequested, this, [this]() {
    const QString f = QFileDialog::getSaveFileName(this, "Export measurements",
      "measurements.geojson", "GeoJSON (*.geojson *.json);;CSV (*.csv)");
    if (!f.isEmpty())
      this->ExportMeasurements(f);
  });
  connect(m, &M::ScreenshotRequested, this, &MainWindow::SaveScreenshot);
  connect(m, &M::ShowViewsRequested, this, &MainWindow::Maximise);
  connect(m, &M::ResetViewRequested, this, [this]() {
    this->GoToBookmark("start");
    // The whole panorama in the overview whatever its size now (the start
    // view's zoom and centre are of the panorama and overview of then).
    this->Pass->ResetDisplay();
    this->OverviewWindow->Render();
  });
  connect(m, &M::ZoomToFitRequested, this, &MainWindow::ZoomToFit);
  connect(m, &M::ViewFromRequested, this, &MainWindow::ViewFrom);
  connect(m, &M::ParallelProjectionToggled, this, &MainWindow::SetParallelProjection);
  connect(m, &M::PanoramaLayoutToggled, this, [this]() { this->RebuildPanorama(); });
  connect(m, &M::ZoomToRowRequested, this, [this]() {
    double c[2];
    this->Pass->GetDisplayCenter(c);
    this->ZoomToRow(c[0], c[1]);
  });
  connect(m, &M::CityViewRequested, this, [this]() { this->ShowCityView(); });
  connect(m, &M::StylizationRequested, this, [this](int s) {
    this->SetOverviewStylization(static_cast<vtkPanoramaStylization::Styles>(s));
  });
  connect(m, &M::FacadeNumbersToggled, this, [this](bool on) {
    this->LayoutOverlay->SetFacadeNumbers(on);
    this->OverviewWindow->Render();
  });
  connect(m, &M::DetailScreenshotRequested, this, [this]() {
    const QString f =
      QFileDialog::getSaveFileName(this, "Save detail view", "detail.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->DetailWidget->grabFramebuffer().save(f);
  });
  connect(m, &M::OverviewScreenshotRequested, this, [this]() {
    const QString f =
      QFileDialog::getSaveFileName(this, "Save overview", "overview.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->OverviewWidget->grabFramebuffer().save(f);
  });
  connect(m, &M::ModeRequested, this, &MainWindow::SetMode);
  connect(m, &M::HistoryStepRequested, this, &MainWindow::StepHistory);
  connect(m, &M::DeleteMeasurementRequested, this,
    [this]() { this->RemoveMeasurement(this->MeasurementList->currentRow()); });
  connect(m, &M::ClearMeasurementsRequested, this, &MainWindow::ClearMeasurements);
  connect(m, &M::AddBookmarkRequested, this, [this]() {
    bool ok = false;
    const QString name =
      QInputDialog::getText(this, "Bookmark", "Name:", QLineEdit::Normal, "", &ok);
    if (ok && !name.isEmpty())
      this->Flights->AddAndSaveBookmark(name.toStdString(), this->BookmarkFile());
  });
  connect(m, &M::RenameBookmarkRequested, this, [this](const QString& from) {
    bool ok = false;
    const QString to =
      QInputDialog::getText(this, "Rename bookmark", "New name:", QLineEdit::Normal, from, &ok);
    if (ok)
      this->Flights->RenameBookmark(from.toStdString(), to.toStdString(), this->BookmarkFile());
  });
  connect(m, &M::DeleteBookmarkRequested, this, [this](const QString& name) {
    if (QMessageBox::question(this, "Delete bookmark", QString("Delete bookmark '%1'?").arg(name),
          QMessageBox::Yes | QMessageBox::No, QMessageBox::No) == QMessageBox::Yes)
      this->Flights->DeleteBookmark(name.toStdString(), this->BookmarkFile());
  });
  connect(m, &M::BookmarkRequested, this,
    [this](const QString& name) { this->GoToBookmark(name.toStdString()); });
  connect(m, &M::AboutRequested, this, &MainWindow::ShowAbout);
  // What reading left out, as the city window shows it (one piece of code).
  this->Reading = new ReadingLog(this);
  for (QAction* menu : this->menuBar()->actions())
    if (menu->menu() && menu->text() == "&View")
      menu->menu()->addAction(this->Reading->GetAction());
}
