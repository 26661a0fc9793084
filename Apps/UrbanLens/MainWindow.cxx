#include "MainWindow.h"

#include "CityWindow.h"

#include "DetailStyle.h"
#include "OverviewStyle.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkBookmarkStore.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkPoints.h"
#include "vtkPolyDataMapper.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkLookupTable.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPCameraTable.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPanoramaPass.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkThreshold.h"
#include "vtkGeometryFilter.h"
#include "vtkUrbanLensCRS.h"
#include "vtkFloatArray.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkScalarBarActor.h"
#include "vtkSolarExposure.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkThematicColorMap.h"
#include "vtkFacadeAtlas.h"
#include "vtkPanoramaAppearance.h"
#include "vtkPanoramaViewport.h"
#include "vtkUrbanLensPalette.h"

#include <QAction>
#include <QApplication>
#include <QProgressBar>
#include <QComboBox>
#include <QPushButton>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QSizePolicy>
#include <QVariant>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>

namespace
{
double NowMs()
{
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

// The cells whose integer cell array `name` equals (or, inverted, does not
// equal) `value`, as polydata.
vtkSmartPointer<vtkPolyData> CellsWith(vtkPolyData* all, const char* name, int value, bool invert)
{
  vtkNew<vtkThreshold> t;
  t->SetInputData(all);
  t->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
  t->SetLowerThreshold(value - 0.5);
  t->SetUpperThreshold(value + 0.5);
  t->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  t->SetInvert(invert);
  vtkNew<vtkGeometryFilter> g;
  g->SetInputConnection(t->GetOutputPort());
  g->Update();
  return g->GetOutput();
}
}

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("UrbanLens");
  this->setAcceptDrops(true);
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
  this->Picker->SetTolerance(0.0005);
  // Measurements, drawn in the detail view (and as overlays on the overview).
  vtkNew<vtkPolyDataMapper> measurementMapper;
  measurementMapper->SetInputData(this->MeasurementLines);
  this->MeasurementActor->SetMapper(measurementMapper);
  this->MeasurementActor->GetProperty()->SetColor(0.85, 0.1, 0.1);
  this->MeasurementActor->GetProperty()->SetLineWidth(3);
  this->MeasurementActor->GetProperty()->SetLighting(false);
  this->MeasurementActor->PickableOff();
  this->DetailRenderer->AddActor(this->MeasurementActor);

  this->OverviewRenderer->SetPass(this->Pass);
  this->OverviewRenderer->AddActor(this->OverviewActor);
  this->OverviewActor->SetMapper(this->OverviewMapper);
  this->OverviewWindow->AddRenderer(this->OverviewRenderer);
  this->Pass->SetBackground(0.97, 0.97, 0.97);
  this->Style = vtkSmartPointer<OverviewStyle>::New();
  this->Style->Pass = this->Pass;
  this->Style->SetDefaultRenderer(this->OverviewRenderer);
  this->Style->Changed = [this]() { this->OverviewWindow->Render(); };
  this->Style->Click = [this](double px, double py) {
    if (this->CurrentMode == Measure)
    {
      double p[3], n[3];
      if (this->Navigation->Pick(px, py, p, n))
        this->MeasureAt(p, px, py);
      return;
    }
    vtkPanoramaNavigation::Pose pose;
    if (this->Navigation->OrthogonalView(px, py, pose, this->DetailRenderer->GetActiveCamera()->GetDistance()))
      this->FlyTo(pose);
  };
  this->Style->Hover = [this](double px, double py) {
    this->ShowStatus(px, py);
    if (this->CurrentMode == HoverCam)
    {
      vtkPanoramaNavigation::Pose pose;
      if (this->Navigation->OrthogonalView(px, py, pose))
      {
        vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
        this->DetailRenderer->ResetCameraClippingRange();
        this->DetailWindow->Render(); // its end renders the overview with the new frustum
      }
    }
  };
  this->Style->Drag = [this](double px, double py, bool shift) {
    if (this->CurrentMode == Sketch)
      this->SketchPixels.push_back({ { px, py } });
    else if (this->CurrentMode == Measure && shift && this->RectangleStart[0] < 0)
      this->RectangleStart = { { px, py } };
  };
  this->Style->Release = [this](double px, double py, bool) {
    if (this->CurrentMode == Sketch && !this->SketchPixels.empty())
    {
      this->FlyPath(this->Navigation->SketchPath(this->SketchPixels));
      this->SketchPixels.clear();
    }
    else if (this->CurrentMode == Measure && this->RectangleStart[0] >= 0)
    {
      const double a = this->Navigation->RectangleArea(this->RectangleStart[0], this->RectangleStart[1], px, py);
      this->AddArea(this->RectangleStart[0], this->RectangleStart[1], px, py, a);
      this->RectangleStart = { { -1, -1 } };
    }
  };
  this->OverviewWidget->interactor()->SetInteractorStyle(this->Style);

  // Every detail frame updates the overview's frustum highlight.
  this->DetailWindow->AddObserver(vtkCommand::EndEvent, this, &MainWindow::UpdateFrustum);

  // Side panels: buildings, measurements, settings.
  this->BuildingList = new QListWidget(this);
  auto* dock = new QDockWidget("Buildings", this);
  dock->setWidget(this->BuildingList);
  this->addDockWidget(Qt::LeftDockWidgetArea, dock);
  connect(this->BuildingList, &QListWidget::currentRowChanged, this, [this](int row) {
    if (row >= 0 && row != this->Building)
      this->SelectBuilding(row);
  });
  this->MeasurementList = new QListWidget(this);
  auto* mdock = new QDockWidget("Measurements", this);
  mdock->setWidget(this->MeasurementList);
  this->addDockWidget(Qt::LeftDockWidgetArea, mdock);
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
  auto* sdock = new QDockWidget("Panorama", this);
  sdock->setWidget(settings);
  this->addDockWidget(Qt::LeftDockWidgetArea, sdock);
  for (QAbstractSpinBox* b : std::initializer_list<QAbstractSpinBox*>{ this->SizeBox, this->NearBox, this->FarBox })
    connect(b, &QAbstractSpinBox::editingFinished, this, [this]() { this->RebuildPanorama(); });

  // Colouring: each view has its own mapping.
  auto* colouring = new QWidget(this);
  auto* cform = new QFormLayout(colouring);
  this->OverviewColoringBox = new QComboBox(colouring);
  this->DetailColoringBox = new QComboBox(colouring);
  for (QComboBox* box : { this->OverviewColoringBox, this->DetailColoringBox })
    box->addItems({ "surface types", "photographs", "thematic" });
  this->ColorMapBox = new QComboBox(colouring);
  for (const std::string& n : vtkThematicColorMap::GetPresetNames())
    this->ColorMapBox->addItem(QString::fromStdString(n));
  auto* load = new QPushButton("Load rasters...", colouring);
  auto* solar = new QPushButton("Solar exposure", colouring);
  cform->addRow("overview", this->OverviewColoringBox);
  cform->addRow("detail view", this->DetailColoringBox);
  cform->addRow("colour map", this->ColorMapBox);
  cform->addRow(load);
  cform->addRow(solar);
  auto* cdock = new QDockWidget("Colouring", this);
  cdock->setWidget(colouring);
  this->addDockWidget(Qt::LeftDockWidgetArea, cdock);
  auto apply = [this]() {
    this->SetColoring(static_cast<Coloring>(this->OverviewColoringBox->currentIndex()),
      static_cast<Coloring>(this->DetailColoringBox->currentIndex()));
  };
  connect(this->OverviewColoringBox, QOverload<int>::of(&QComboBox::activated), this, apply);
  connect(this->DetailColoringBox, QOverload<int>::of(&QComboBox::activated), this, apply);
  connect(this->ColorMapBox, QOverload<int>::of(&QComboBox::activated), this,
    [this](int) { this->SetColorMap(this->ColorMapBox->currentText().toStdString()); });
  connect(load, &QPushButton::clicked, this, [this]() {
    const QString f = QFileDialog::getOpenFileName(this, "Raster index", QString(), "JSON (*.json)");
    if (!f.isEmpty() && this->LoadRasters(f))
      this->SetColoring(ThematicColors, this->DetailColoring);
  });
  connect(solar, &QPushButton::clicked, this, [this]() {
    if (this->ComputeSolar())
      this->SetColoring(ThematicColors, this->DetailColoring);
  });
  // Legends: a scalar bar in each view (the overview's on a layer above the panorama).
  this->OverviewWindow->SetNumberOfLayers(2);
  this->OverviewLegendRenderer->SetLayer(1);
  this->OverviewLegendRenderer->InteractiveOff();
  this->OverviewLegendRenderer->AddActor2D(this->OverviewLegend);
  this->OverviewWindow->AddRenderer(this->OverviewLegendRenderer);
  this->DetailRenderer->AddActor2D(this->DetailLegend);
  for (vtkScalarBarActor* bar : { this->DetailLegend.GetPointer(), this->OverviewLegend.GetPointer() })
  {
    bar->SetVisibility(false);
    bar->SetNumberOfLabels(5);
    bar->SetMaximumWidthInPixels(110);
    bar->SetTextPositionToPrecedeScalarBar();
    bar->UnconstrainedFontSizeOn();
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->GetTitleTextProperty()->SetFontSize(12);
    bar->SetMaximumHeightInPixels(300);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->SetPosition(0.86, 0.08);
    bar->SetWidth(0.12);
    bar->SetHeight(0.84);
  }
  this->DetailRenderer->AddActor(this->ThematicActor);
  this->ThematicActor->SetVisibility(false);

  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 0); // indeterminate: the steps have no known length
  this->Progress->setMaximumWidth(160);
  this->Progress->setVisible(false);
  this->statusBar()->addWidget(this->Progress);
  this->Status = new QLabel(this);
  // A status text that changes with every mouse move must not ask for a
  // new layout (which would resize the render windows).
  this->Status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  this->statusBar()->addPermanentWidget(this->Status, 1);
  this->Animation.setInterval(16);
  connect(&this->Animation, &QTimer::timeout, this, &MainWindow::AnimationStep);
  this->BuildMenus();
  this->resize(1280, 900);
}

MainWindow::~MainWindow()
{
  this->Animation.stop();
  this->Pass->ReleaseGraphicsResources(this->OverviewWindow);
}

vtkRenderer* MainWindow::GetDetailRenderer()
{
  return this->DetailRenderer;
}

void MainWindow::BuildMenus()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  file->addAction("&Open...", this, &MainWindow::OpenDialog, QKeySequence::Open);
  QMenu* recent = file->addMenu("Open &Recent");
  connect(recent, &QMenu::aboutToShow, this, [this, recent]() {
    recent->clear();
    for (const QString& f : QSettings("UrbanLens", "UrbanLens").value("recent").toStringList())
      recent->addAction(f, this, [this, f]() { this->OpenFile(f); });
  });
  file->addAction("Save &Screenshot...", this, &MainWindow::SaveScreenshot);
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = this->menuBar()->addMenu("&View");
  view->addAction("Maximise &detail view", this, [this]() { this->Maximise(0); });
  view->addAction("Maximise &overview", this, [this]() { this->Maximise(1); });
  view->addAction("&Both views", this, [this]() { this->Maximise(2); });
  // Rows (courtyards apart) unless one strip is asked for; a menu entry, so
  // that the settings dock keeps its size.
  this->RowsAction = view->addAction("Overview in &rows, courtyards apart");
  this->RowsAction->setCheckable(true);
  this->RowsAction->setChecked(true);
  connect(this->RowsAction, &QAction::toggled, this, [this]() { this->RebuildPanorama(); });
  view->addAction("Overview: zoom to one &row", this, [this]() {
    double c[2];
    this->Pass->GetDisplayCenter(c);
    this->ZoomToRow(c[0], c[1]);
  }, QKeySequence("Ctrl+R"));
  // The city mode of the same file; its "panorama of the selected building"
  // comes back here: one action each way.
  view->addAction("&City view of this file", this, [this]() { this->ShowCityView(); }, QKeySequence("C"));
  view->addAction("Save detail view screenshot...", this, [this]() {
    const QString f = QFileDialog::getSaveFileName(this, "Save detail view", "detail.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->DetailWidget->grabFramebuffer().save(f);
  });
  view->addAction("Save overview screenshot...", this, [this]() {
    const QString f = QFileDialog::getSaveFileName(this, "Save overview", "overview.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->OverviewWidget->grabFramebuffer().save(f);
  });

  QMenu* mode = this->menuBar()->addMenu("&Mode");
  const std::pair<const char*, Mode> modes[] = { { "&Navigate (click)", Navigate }, { "&HoverCam", HoverCam },
    { "&Sketch path", Sketch }, { "&Measure (click twice; shift-drag: area)", Measure } };
  for (const auto& m : modes)
  {
    QAction* a = mode->addAction(m.first, this, [this, m]() { this->SetMode(m.second); });
    a->setCheckable(true);
  }

  QMenu* marks = this->menuBar()->addMenu("&Bookmarks");
  marks->addAction("&Add bookmark...", this, [this]() {
    bool ok = false;
    const QString name = QInputDialog::getText(this, "Bookmark", "Name:", QLineEdit::Normal, "", &ok);
    if (ok && !name.isEmpty())
    {
      this->AddBookmark(name.toStdString());
      this->SaveBookmarks(this->FileName + ".bookmarks.json");
    }
  });
  QMenu* go = marks->addMenu("&Go to");
  connect(go, &QMenu::aboutToShow, this, [this, go]() {
    go->clear();
    for (const auto& b : this->Bookmarks->GetBookmarks())
    {
      const std::string name = b.Name;
      go->addAction(QString::fromStdString(name), this, [this, name]() { this->GoToBookmark(name); });
    }
  });
}

void MainWindow::SetMode(Mode mode)
{
  this->CurrentMode = mode;
  this->Style->PanWithLeftButton = mode == Navigate || mode == HoverCam;
  this->HavePoint = false;
  static const char* names[] = { "navigate", "HoverCam", "sketch", "measure" };
  this->statusBar()->showMessage(QString("mode: %1").arg(names[mode]), 3000);
}

bool MainWindow::OpenFile(const QString& file, const QString& building)
{
  this->Reader->SetFileName(file.toLocal8Bit().constData());
  this->Reader->Update();
  if (this->Reader->GetOutput()->GetNumberOfCells() == 0)
  {
    const auto& errors = this->Reader->GetErrorMessages();
    this->statusBar()->showMessage(errors.empty() ? file + ": no buildings" : QString::fromStdString(errors.back()));
    return false;
  }
  this->FileName = file;
  this->MeasurementList->clear();
  this->Distances.clear();
  this->Areas.clear();
  this->MarkerSegments.clear();
  this->MeasurementLines->Initialize();
  this->UpdateMarkers();
  this->Status->clear();
  this->HavePoint = false;
  this->HaveRasters = false;
  this->Rasters->Clear();
  QSettings settings("UrbanLens", "UrbanLens");
  QStringList recent = settings.value("recent").toStringList();
  recent.removeAll(file);
  recent.prepend(file);
  settings.setValue("recent", QVariant(recent.mid(0, 8)));

  this->Extractor->SetInputConnection(this->Reader->GetOutputPort());
  this->Triangulator->SetInputConnection(this->Reader->GetOutputPort());
  this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
  this->Extractor->Update();
  this->Triangulator->Update();
  vtkTable* bt = this->Extractor->GetBuildingTable();
  this->BuildingList->blockSignals(true);
  this->BuildingList->clear();
  int chosen = 0;
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
  {
    const QString id = QString::fromStdString(bt->GetValueByName(b, "BuildingId").ToString());
    this->BuildingList->addItem(QString("%1  (%2 walls, %3 m)")
                                  .arg(id)
                                  .arg(bt->GetValueByName(b, "Walls").ToInt())
                                  .arg(bt->GetValueByName(b, "Height").ToDouble(), 0, 'f', 1));
    if (id == building)
      chosen = static_cast<int>(b);
  }
  this->BuildingList->blockSignals(false);
  this->setWindowTitle("UrbanLens - " + QFileInfo(file).fileName());
  this->Building = -1;
  return this->SelectBuilding(chosen);
}

bool MainWindow::SelectBuilding(int index)
{
  vtkTable* bt = this->Extractor->GetBuildingTable();
  if (index < 0 || index >= bt->GetNumberOfRows() || bt->GetValueByName(index, "Facades").ToInt() == 0)
  {
    this->statusBar()->showMessage("this building has no walls to show in a panorama");
    return false;
  }
  this->Building = index;
  this->BuildingList->blockSignals(true);
  this->BuildingList->setCurrentRow(index);
  this->BuildingList->blockSignals(false);
  vtkPolyData* all = this->Triangulator->GetOutput();
  vtkSmartPointer<vtkPolyData> selected = CellsWith(all, "BuildingIndex", index, false);
  // Appearance colours for the photograph mapping: the panorama's rule
  // (X3DMaterial where the file has one, the surface type's colour elsewhere).
  selected->GetCellData()->AddArray(vtkPanoramaAppearance::NewAppearanceColors(selected));
  this->SelectedMapper->SetInputData(selected);
  this->NeighbourMapper->SetInputData(CellsWith(all, "BuildingIndex", index, true));
  this->OverviewMapper->SetInputData(all);
  this->RebuildPanorama();

  // Initial configuration: the building framed at a moderate distance from
  // the south-east and above; the overview fits the panorama.
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  double b[6];
  this->SelectedMapper->GetInput()->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  cam->SetFocalPoint(c);
  // About 4 radii away: the whole building fits the 30° view with a margin.
  cam->SetPosition(c[0] + 2.1 * r, c[1] - 2.9 * r, c[2] + 1.8 * r);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  this->DetailRenderer->ResetCameraClippingRange();
  this->Pass->ResetDisplay();
  this->Navigation->SetDistance(std::max(5.0, r));
  this->BuildDetailPhotos();
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
  this->AddBookmark("start");
  this->RenderAll();
  return true;
}

template <typename F>
void MainWindow::Busy(const QString& what, F work)
{
  this->statusBar()->showMessage(what);
  this->Progress->setVisible(true);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  work();
  QApplication::restoreOverrideCursor();
  this->Progress->setVisible(false);
}

void MainWindow::RebuildPanorama()
{
  if (this->Building < 0)
    return;
  this->Rig->SetBuildingIndex(this->Building);
  this->Rig->SetMaximumSize(this->SizeBox->value());
  this->Rig->SetLayout(this->RowsAction->isChecked() ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip);
  this->Rig->SetNearDistance(this->NearBox->value());
  this->Rig->SetFarDistance(this->FarBox->value() < 0 ? -1 : this->FarBox->value());
  this->Busy("building the panorama...", [this]() { this->Rig->Update(); });
  vtkNew<vtkTable> rig;
  rig->DeepCopy(this->Rig->GetOutput());
  this->Pass->SetCameraRig(rig);
  this->OverviewWindow->Render();
  // The G-buffers come back once per panorama, for picking on the CPU.
  this->OverviewWidget->makeCurrent();
  this->Pass->ReadBack(this->OverviewWindow, this->GBuffers);
  this->Navigation->SetPanorama(this->GBuffers, rig);
  this->statusBar()->showMessage(QString("panorama: %1 cameras, %2 x %3 px, %4 m/px")
                                   .arg(rig->GetNumberOfRows())
                                   .arg(this->Pass->GetWidth())
                                   .arg(this->Pass->GetHeight())
                                   .arg(rig->GetFieldData()->GetArray("PixelSize")->GetTuple1(0), 0, 'f', 3),
    5000);
}

void MainWindow::SetPanoramaLayout(int layout)
{
  this->RowsAction->setChecked(layout != vtkMCOPCameraRig::Strip);
}

void MainWindow::ZoomToRow(double px, double py)
{
  vtkTable* rig = this->Navigation->GetRig();
  std::vector<vtkMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!rig || !vtkMCOPCameraTable::Read(rig, cameras, error))
    return;
  int c = vtkMCOPCameraTable::CameraAt(cameras, px, py);
  if (c < 0)
    c = 0;
  // Zoom 1 fits the whole panorama; a row's height then fills the view.
  const int W = this->Pass->GetWidth(), H = this->Pass->GetHeight();
  const int* view = this->OverviewWindow->GetSize();
  const double fit = std::min(static_cast<double>(view[0]) / W, static_cast<double>(view[1]) / H);
  const double rowFit = static_cast<double>(view[1]) / std::max(1, cameras[c].ViewportY1 - cameras[c].ViewportY0);
  this->Pass->SetDisplayZoom(rowFit / fit);
  this->Pass->SetDisplayCenter(px, 0.5 * (cameras[c].ViewportY0 + cameras[c].ViewportY1));
  this->OverviewWindow->Render();
}

void MainWindow::RenderAll()
{
  this->DetailWindow->Render();
  this->OverviewWindow->Render();
}

void MainWindow::UpdateFrustum()
{
  int* size = this->DetailWindow->GetSize();
  const double aspect = size[1] > 0 ? static_cast<double>(size[0]) / size[1] : 1.0;
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  this->Pass->SetFrustum(cam->GetCompositeProjectionTransformMatrix(aspect, -1, 1));
  this->OverviewWindow->Render();
}

QPoint MainWindow::OverviewPointOf(double px, double py) const
{
  double x = 0, y = 0;
  this->Pass->GetViewport()->PanoramaToDisplay(px, py, x, y);
  // VTK's event y is flipped: y_vtk = height - 1 - y_qt.
  const int* size = this->OverviewWindow->GetSize();
  const double ratio = this->OverviewWidget->devicePixelRatioF();
  return QPoint(static_cast<int>(std::floor(x) / ratio), static_cast<int>((size[1] - 1 - std::floor(y)) / ratio));
}

void MainWindow::FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds)
{
  this->FlightPath = { vtkPanoramaNavigation::FromCamera(this->DetailRenderer->GetActiveCamera()), target };
  this->FlightDuration = milliseconds;
  this->FlightStart = NowMs();
  this->Animation.start();
}

void MainWindow::FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path)
{
  if (path.empty())
    return;
  // The paper delays the flight a moment after the sketch ends, so the user
  // sees the sketch before the view moves.
  this->FlightPath = { vtkPanoramaNavigation::FromCamera(this->DetailRenderer->GetActiveCamera()) };
  this->FlightPath.insert(this->FlightPath.end(), path.begin(), path.end());
  this->FlightDuration = std::min(6000.0, 150.0 * static_cast<double>(path.size()));
  this->FlightStart = NowMs() + 300;
  this->Animation.start();
}

void MainWindow::AnimationStep()
{
  const double t = (NowMs() - this->FlightStart) / this->FlightDuration;
  if (t < 0 || this->FlightPath.size() < 2)
    return;
  const double segments = static_cast<double>(this->FlightPath.size() - 1);
  const double u = std::min(1.0, t) * segments;
  const std::size_t i = std::min(static_cast<std::size_t>(u), this->FlightPath.size() - 2);
  const auto pose = vtkPanoramaNavigation::Interpolate(this->FlightPath[i], this->FlightPath[i + 1], u - i);
  vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
  this->DetailRenderer->ResetCameraClippingRange();
  this->DetailWindow->Render();
  if (t >= 1.0)
    this->Animation.stop();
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
  const double* o = this->Reader->GetLocalOrigin();
  const double crs[3] = { o[0] + p[0], o[1] + p[1], o[2] + p[2] };
  double llh[3];
  QString text = QString("facade %1  CRS %2 %3 %4")
                   .arg(vtkDataArray::SafeDownCast(this->Navigation->GetRig()->GetColumnByName("FacadeIndex"))->GetTuple1(cam))
                   .arg(crs[0], 0, 'f', 2)
                   .arg(crs[1], 0, 'f', 2)
                   .arg(crs[2], 0, 'f', 2);
  if (!this->Reader->GetCRS()->IsGeographic() && this->Reader->GetCRS()->ToGeographic(crs, llh))
    text += QString("  lat %1 lon %2").arg(llh[0], 0, 'f', 6).arg(llh[1], 0, 'f', 6);
  const int row = static_cast<int>(vtkDataArray::SafeDownCast(this->Navigation->GetRig()->GetColumnByName("FacadeRow"))->GetTuple1(cam));
  text += "  wall " + QString::fromStdString(this->Extractor->GetFacadeTable()->GetValueByName(row, "WallIds").ToString());
  this->Status->setText(text);
}

void MainWindow::AddBookmark(const std::string& name)
{
  vtkBookmarkStore::Bookmark b;
  b.Name = name;
  auto pose = vtkPanoramaNavigation::FromCamera(this->DetailRenderer->GetActiveCamera());
  b.Position = pose.Position;
  b.FocalPoint = pose.FocalPoint;
  b.ViewUp = pose.ViewUp;
  b.ViewAngle = this->DetailRenderer->GetActiveCamera()->GetViewAngle();
  b.OverviewZoom = this->Pass->GetDisplayZoom();
  this->Pass->GetDisplayCenter(b.OverviewCenter.data());
  this->Bookmarks->Set(b);
}

bool MainWindow::GoToBookmark(const std::string& name, bool animate)
{
  const auto* b = this->Bookmarks->Find(name);
  if (!b)
    return false;
  vtkPanoramaNavigation::Pose pose;
  pose.Position = b->Position;
  pose.FocalPoint = b->FocalPoint;
  pose.ViewUp = b->ViewUp;
  this->DetailRenderer->GetActiveCamera()->SetViewAngle(b->ViewAngle);
  this->Pass->SetDisplayZoom(b->OverviewZoom);
  this->Pass->SetDisplayCenter(b->OverviewCenter[0], b->OverviewCenter[1]);
  if (animate)
  {
    this->FlyTo(pose);
  }
  else
  {
    vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
    this->DetailRenderer->ResetCameraClippingRange();
    this->RenderAll();
  }
  return true;
}

bool MainWindow::SaveBookmarks(const QString& file)
{
  const bool ok = this->Bookmarks->Save(file.toStdString());
  if (!ok)
    this->statusBar()->showMessage(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

bool MainWindow::LoadBookmarks(const QString& file)
{
  const bool ok = this->Bookmarks->Load(file.toStdString());
  if (!ok)
    this->statusBar()->showMessage(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

void MainWindow::OpenDialog()
{
  const QString f = QFileDialog::getOpenFileName(this, "Open CityGML", QString(), "CityGML (*.gml *.xml *.citygml)");
  if (!f.isEmpty())
    this->OpenFile(f);
}

void MainWindow::SaveScreenshot()
{
  const QString f = QFileDialog::getSaveFileName(this, "Save screenshot", "urbanlens.png", "PNG (*.png)");
  if (!f.isEmpty())
    this->grab().save(f);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
  for (const QUrl& u : e->mimeData()->urls())
  {
    const QString s = u.toLocalFile().toLower();
    if (s.endsWith(".gml") || s.endsWith(".xml") || s.endsWith(".citygml"))
    {
      e->acceptProposedAction();
      return;
    }
  }
}

void MainWindow::dropEvent(QDropEvent* e)
{
  const auto urls = e->mimeData()->urls();
  if (!urls.isEmpty())
    this->OpenFile(urls.front().toLocalFile());
}

void MainWindow::Maximise(int which)
{
  this->DetailWidget->setVisible(which != 1);
  this->OverviewWidget->setVisible(which != 0);
}

void MainWindow::AddMeasurement(const std::array<double, 3>& a, const std::array<double, 3>& b, double distance)
{
  this->Distances.push_back(distance);
  this->MeasurementList->addItem(QString("distance %1 m").arg(distance, 0, 'f', 2));
  vtkPoints* pts = this->MeasurementLines->GetPoints();
  if (!pts)
  {
    vtkNew<vtkPoints> fresh;
    this->MeasurementLines->SetPoints(fresh);
    vtkNew<vtkCellArray> lines;
    this->MeasurementLines->SetLines(lines);
    pts = fresh;
  }
  const vtkIdType ids[2] = { pts->InsertNextPoint(a.data()), pts->InsertNextPoint(b.data()) };
  this->MeasurementLines->GetLines()->InsertNextCell(2, ids);
  this->MeasurementLines->Modified();
  this->UpdateMarkers();
  this->RenderAll();
}

void MainWindow::AddArea(double x0, double y0, double x1, double y1, double area)
{
  this->Areas.push_back(area);
  this->MeasurementList->addItem(QString("area %1 m²").arg(area, 0, 'f', 2));
  this->MarkerSegments.push_back({ { x0, y0, x1, y0 } });
  this->MarkerSegments.push_back({ { x1, y0, x1, y1 } });
  this->MarkerSegments.push_back({ { x1, y1, x0, y1 } });
  this->MarkerSegments.push_back({ { x0, y1, x0, y0 } });
  this->UpdateMarkers();
  this->RenderAll();
}

void MainWindow::UpdateMarkers()
{
  // The newest 16 segments fit the overview's overlay.
  const std::size_t n = this->MarkerSegments.size();
  this->Pass->SetMarkers(std::vector<std::array<double, 4>>(
    this->MarkerSegments.begin() + static_cast<std::ptrdiff_t>(n > 16 ? n - 16 : 0), this->MarkerSegments.end()));
}

void MainWindow::MeasureAt(const double p[3], double px, double py)
{
  // Two clicks, in either view: the first point waits for the second. Where
  // both lie on the panorama (px >= 0) the segment is also drawn over it.
  if (!this->HavePoint)
  {
    this->FirstPoint = { { p[0], p[1], p[2] } };
    this->FirstPixel = { { px, py } };
    this->HavePoint = true;
    this->statusBar()->showMessage("measure: click the second point");
    return;
  }
  const double d = vtkPanoramaNavigation::Distance3D(this->FirstPoint.data(), p);
  if (this->FirstPixel[0] >= 0 && px >= 0)
    this->MarkerSegments.push_back({ { this->FirstPixel[0], this->FirstPixel[1], px, py } });
  this->AddMeasurement(this->FirstPoint, { { p[0], p[1], p[2] } }, d);
  this->HavePoint = false;
}

void MainWindow::DetailClick(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0, this->DetailRenderer) || !this->Picker->GetDataSet())
    return;
  double p[3];
  this->Picker->GetPickPosition(p);
  if (this->CurrentMode == Measure)
  {
    this->MeasureAt(p, -1, -1); // not on the panorama: no overlay segment
    return;
  }
  // Picking a building in the detail view selects it.
  vtkDataArray* b = this->Picker->GetDataSet()->GetCellData()->GetArray("BuildingIndex");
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
  const double* o = this->Reader->GetLocalOrigin();
  const double crs[3] = { o[0] + p[0], o[1] + p[1], o[2] + p[2] };
  QString text = QString("CRS %1 %2 %3").arg(crs[0], 0, 'f', 2).arg(crs[1], 0, 'f', 2).arg(crs[2], 0, 'f', 2);
  double llh[3];
  if (!this->Reader->GetCRS()->IsGeographic() && this->Reader->GetCRS()->ToGeographic(crs, llh))
    text += QString("  lat %1 lon %2").arg(llh[0], 0, 'f', 6).arg(llh[1], 0, 'f', 6);
  auto* sid = vtkStringArray::SafeDownCast(this->Picker->GetDataSet()->GetCellData()->GetAbstractArray("SurfaceId"));
  if (sid && this->Picker->GetCellId() >= 0)
    text += "  surface " + QString::fromStdString(sid->GetValue(this->Picker->GetCellId()));
  this->Status->setText(text);
}

void MainWindow::SetColorMap(const std::string& name)
{
  unsigned char table[1024];
  if (!vtkThematicColorMap::GetTable(name, table))
    return;
  this->ColorMap = name;
  this->ColorMapBox->setCurrentText(QString::fromStdString(name));
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

bool MainWindow::LoadRasters(const QString& indexFile)
{
  if (!this->Rasters->Load(indexFile.toStdString(), this->Extractor->GetFacadeTable()))
  {
    this->statusBar()->showMessage(QString::fromStdString(this->Rasters->GetErrorMessage()));
    return false;
  }
  this->HaveRasters = true;
  this->RasterTitle = QFileInfo(indexFile).completeBaseName();
  return true;
}

bool MainWindow::ComputeSolar(double resolution)
{
  if (this->Building < 0)
    return false;
  vtkNew<vtkSolarExposure> solar;
  solar->SetGeometry(this->Triangulator->GetOutput());
  solar->SetFacades(this->Extractor->GetFacadeTable());
  solar->SetBuildingIndex(this->Building);
  solar->SetResolution(resolution);
  bool ok = false;
  this->Busy("computing solar exposure...", [&]() { ok = solar->Compute(); });
  if (!ok)
  {
    this->statusBar()->showMessage(QString::fromStdString(solar->GetErrorMessage()));
    return false;
  }
  this->Rasters->Clear();
  for (vtkIdType r = 0; r < this->Extractor->GetFacadeTable()->GetNumberOfRows(); ++r)
    if (const auto* raster = solar->GetRasters()->GetRasterOfFacade(r))
      this->Rasters->SetRaster(r, *raster);
  this->HaveRasters = true;
  this->RasterTitle = QString("solar, x %1 kWh/m2").arg(solar->GetMaximum(), 0, 'f', 0);
  this->statusBar()->showMessage(QString("solar exposure: up to %1 kWh/m² a year").arg(solar->GetMaximum(), 0, 'f', 0), 5000);
  return true;
}

void MainWindow::SetColoring(Coloring overview, Coloring detail)
{
  if (!this->HaveRasters)
  {
    overview = overview == ThematicColors ? SurfaceColors : overview;
    detail = detail == ThematicColors ? SurfaceColors : detail;
  }
  this->OverviewColoring = overview;
  this->DetailColoring = detail;
  this->OverviewColoringBox->setCurrentIndex(overview);
  this->DetailColoringBox->setCurrentIndex(detail);
  vtkSmartPointer<vtkLookupTable> lut;
  lut.TakeReference(vtkThematicColorMap::NewLookupTable(this->ColorMap, 0.0, 1.0));

  // Overview: the pass's own mappings.
  this->Pass->SetUseTextures(overview == PhotoColors);
  if (overview == ThematicColors)
  {
    std::vector<float> layers, frames;
    int w, h, n;
    this->Rasters->BuildTextures(this->Navigation->GetRig(), this->Extractor->GetFacadeTable(), layers, w, h, n, frames);
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(this->ColorMap, table);
    this->Pass->SetColorTable(table);
    this->Pass->SetThematicRange(0, 1);
    this->Pass->SetThematic(w, h, n, layers, frames);
  }
  else
  {
    this->Pass->ClearThematic();
  }
  this->OverviewLegend->SetLookupTable(lut);
  this->OverviewLegend->SetTitle(this->RasterTitle.toUtf8().constData());
  this->OverviewLegend->SetVisibility(overview == ThematicColors);

  // Detail view: photographs as textured actors (material colours on the
  // rest), thematic as an atlas texture.
  for (auto& a : this->PhotoActors)
    a->SetVisibility(detail == PhotoColors);
  if (detail == PhotoColors)
  {
    this->SelectedMapper->SelectColorArray("AppearanceColor");
    this->SelectedMapper->SetColorModeToDirectScalars();
  }
  else
  {
    this->SelectedMapper->SelectColorArray("SurfaceType");
    this->SelectedMapper->SetColorModeToMapScalars();
  }
  if (detail == ThematicColors)
    this->BuildDetailThematic();
  this->ThematicActor->SetVisibility(detail == ThematicColors);
  this->DetailLegend->SetLookupTable(lut);
  this->DetailLegend->SetTitle(this->RasterTitle.toUtf8().constData());
  this->DetailLegend->SetVisibility(detail == ThematicColors);
  if (this->Building >= 0)
  {
    this->OverviewWindow->Render();
    this->DetailWindow->Render();
  }
}

vtkTable* MainWindow::GetBuildingTable()
{
  return this->Extractor->GetBuildingTable();
}

CityWindow* MainWindow::ShowCityView()
{
  if (this->FileName.isEmpty())
    return nullptr;
  if (!this->City)
  {
    this->City = new CityWindow(this);
    this->City->setWindowFlag(Qt::Window);
    connect(this->City, &CityWindow::PanoramaRequested, this, [this](const QString& f, const QString& b) {
      this->OpenFile(f, b);
      this->raise();
      this->activateWindow();
    });
  }
  this->City->show();
  this->City->OpenFile(this->FileName);
  if (this->Building >= 0)
    this->City->FocusOn(
      this->Extractor->GetBuildingTable()->GetValueByName(this->Building, "BuildingId").ToString(), false);
  this->City->raise();
  return this->City;
}

void MainWindow::BuildDetailPhotos()
{
  for (auto& a : this->PhotoActors)
    this->DetailRenderer->RemoveActor(a);
  this->PhotoActors.clear();
  vtkPolyData* building = this->SelectedMapper->GetInput();
  auto* files = vtkStringArray::SafeDownCast(this->Reader->GetOutput()->GetFieldData()->GetAbstractArray("TextureFiles"));
  if (!building || !files || !building->GetPointData()->GetTCoords())
    return;
  for (vtkIdType t = 0; t < files->GetNumberOfValues(); ++t)
  {
    vtkSmartPointer<vtkPolyData> part = CellsWith(building, "TextureIndex", static_cast<int>(t), false);
    if (part->GetNumberOfCells() == 0)
      continue;
    // The safe reader: a truncated PNG crashes VTK 9.1's own reader.
    vtkNew<vtkImageData> image;
    std::string error;
    if (!vtkUrbanLensImageReader::ReadImage(files->GetValue(t), image, error))
      continue; // a missing or broken photograph keeps the plain colour
    vtkNew<vtkTexture> texture;
    texture->SetInputData(image);
    texture->InterpolateOn();
    texture->RepeatOn();
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputData(part);
    m->ScalarVisibilityOff();
    m->SetResolveCoincidentTopologyToPolygonOffset();
    m->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1, -1);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(m);
    actor->SetTexture(texture);
    actor->GetProperty()->SetAmbient(0.6);
    actor->GetProperty()->SetDiffuse(0.4);
    actor->PickableOff();
    actor->SetVisibility(this->DetailColoring == PhotoColors);
    this->DetailRenderer->AddActor(actor);
    this->PhotoActors.push_back(actor);
  }
}

void MainWindow::BuildDetailThematic()
{
  // The building's façades, each mapped onto its tile of one atlas image.
  vtkNew<vtkFacadeAtlas> mapping;
  mapping->SetInputData(this->Extractor->GetOutput(0));
  mapping->SetFacadeTable(this->Extractor->GetFacadeTable());
  mapping->SetRasters(this->Rasters);
  mapping->SetBuildingIndex(this->Building);
  mapping->SetColorMap(this->ColorMap.c_str());
  mapping->Update();
  vtkPolyData* facades = mapping->GetOutput();
  vtkImageData* atlas = mapping->GetAtlas();
  vtkNew<vtkTexture> texture;
  texture->SetInputData(atlas);
  texture->InterpolateOff();
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(facades);
  m->SetResolveCoincidentTopologyToPolygonOffset();
  m->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1, -1);
  this->ThematicActor->SetMapper(m);
  this->ThematicActor->SetTexture(texture);
  this->ThematicActor->GetProperty()->SetLighting(false);
  this->ThematicActor->PickableOff();
}
