// SPDX-License-Identifier: BSD-3-Clause
#include "MainWindow.h"

#include "CityWindow.h"

#include "DetailStyle.h"
#include "ErrorReporter.h"
#include "IdentifyPanel.h"
#include "OverviewStyle.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkActor2D.h"
#include "vtkAlgorithm.h"
#include "vtkBookmarkStore.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraHabits.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityObjectInfo.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFacadeAtlas.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasterReader.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkGeometryFilter.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkLookupTable.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPCameraTable.h"
#include "vtkMath.h"
#include "vtkOpenGLRenderer.h"
#include "vtkPanoramaAppearance.h"
#include "vtkPanoramaDisplayPass.h"
#include "vtkPanoramaLayoutOverlay.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaViewport.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty.h"
#include "vtkProperty2D.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkScalarBarActor.h"
#include "vtkSolarExposure.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTexture.h"
#include "vtkThematicColorMap.h"
#include "vtkThreshold.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensCRS.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkUrbanLensMessages.h"
#include "vtkUrbanLensPalette.h"
#include "vtkVersionMacros.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalBlocker>
#include <QSizePolicy>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QToolBar>
#include <QTreeWidget>
#include <QTreeWidgetItemIterator>
#include <QVBoxLayout>
#include <QVariant>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>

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

// The cells of building `building` of the triangulated model whose SurfaceId
// `keep` accepts (the model's own cells: threshold's output loses the
// string ids).
vtkSmartPointer<vtkPolyData> SurfacesWhere(
  vtkPolyData* model, int building, const std::function<bool(const std::string&)>& keep)
{
  auto* surface = vtkStringArray::SafeDownCast(model->GetCellData()->GetAbstractArray("SurfaceId"));
  vtkDataArray* buildings = model->GetCellData()->GetArray("BuildingIndex");
  vtkNew<vtkPolyData> marked;
  marked->ShallowCopy(model);
  vtkNew<vtkIntArray> mask;
  mask->SetName("Kept");
  mask->SetNumberOfValues(model->GetNumberOfCells());
  for (vtkIdType c = 0; c < model->GetNumberOfCells(); ++c)
    mask->SetValue(c,
      surface && buildings && static_cast<int>(buildings->GetTuple1(c)) == building &&
        keep(surface->GetValue(c)));
  marked->GetCellData()->AddArray(mask);
  return CellsWith(marked, "Kept", 1, false);
}

// An algorithm's first error (one line) for the message box, not the
// terminal; the executive's "returned failure" dump after it only repeats it.
class AlgorithmError
{
public:
  explicit AlgorithmError(vtkAlgorithm* algorithm)
  {
    this->OnError->SetClientData(&this->Message);
    this->OnError->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
      auto* text = static_cast<std::string*>(client);
      if (text->empty() && data)
        *text = vtkUrbanLensMessages::MessageOf(static_cast<const char*>(data));
    });
    algorithm->AddObserver(vtkCommand::ErrorEvent, this->OnError);
    algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, this->Quiet);
  }
  /** The error, or `otherwise` where the algorithm reported none. */
  QString Text(const char* otherwise) const
  {
    return QString::fromStdString(this->Message.empty() ? otherwise : this->Message);
  }

private:
  std::string Message;
  vtkNew<vtkCallbackCommand> OnError, Quiet;
};
}

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , Reader(vtkSmartPointer<vtkCityGMLBuildingReader>::New())
  , Extractor(vtkSmartPointer<vtkFacadeExtractor>::New())
  , Triangulator(vtkSmartPointer<vtkCityGMLTriangulator>::New())
{
  this->setWindowTitle("UrbanLens");
  this->Errors = new ErrorReporter(this);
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
  // Neighbours in front of the façade looked at: translucent (the second
  // pass only while some are), seen through but still there for orientation,
  // and never picked, so that clicks reach the façade behind them.
  this->DetailRenderer->AddActor(this->SeeThroughActor);
  this->SeeThroughActor->SetMapper(this->SeeThroughMapper);
  this->SeeThroughMapper->ScalarVisibilityOff();
  vtkNew<vtkProperty> seeThrough;
  seeThrough->DeepCopy(this->NeighbourActor->GetProperty());
  seeThrough->SetOpacity(0.15);
  this->SeeThroughActor->SetProperty(seeThrough);
  this->SeeThroughActor->PickableOff();
  this->SeeThroughActor->SetVisibility(false);
  this->Obstruction->SetBuildingArrayName("BuildingIndex");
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
  detailStyle->AddObserver(vtkCommand::StartInteractionEvent, this, &MainWindow::RestoreNeighbours);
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
        this->MeasureAt(p, px, py, this->OverviewMetresPerPixel());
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
      this->ClearViewTo(pose);
      this->FlyTo(pose);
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
        this->ClearViewTo(pose, true);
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
      this->UpdateMarkers(SketchOutline(this->SketchPixels));
      this->OverviewWindow->Render();
    }
    else if (this->CurrentMode == Measure && shift)
    {
      if (this->RectangleStart[0] < 0)
        this->RectangleStart = { { press[0] >= 0 ? press[0] : px, press[1] >= 0 ? press[1] : py } };
      const double x0 = this->RectangleStart[0], y0 = this->RectangleStart[1];
      this->UpdateMarkers({ { { x0, y0, px, y0 } }, { { px, y0, px, py } }, { { px, py, x0, py } },
        { { x0, py, x0, y0 } } });
      this->statusBar()->showMessage(
        QString("area %1 m²").arg(this->Navigation->RectangleArea(x0, y0, px, py), 0, 'f', 2));
      this->OverviewWindow->Render();
    }
  };
  this->Style->Release = [this](double px, double py, bool) {
    if (this->CurrentMode == Sketch && !this->SketchPixels.empty())
    {
      this->FlyPath(this->Navigation->SketchPath(this->SketchPixels));
      this->SketchPixels.clear();
      this->UpdateMarkers();
    }
    else if (this->CurrentMode == Measure && this->RectangleStart[0] >= 0)
    {
      const double a =
        this->Navigation->RectangleArea(this->RectangleStart[0], this->RectangleStart[1], px, py);
      this->AddArea(this->RectangleStart[0], this->RectangleStart[1], px, py, a);
      this->RectangleStart = { { -1, -1 } };
    }
  };
  this->OverviewWidget->interactor()->SetInteractorStyle(this->Style);

  // The overview's measurement labels follow its pan and zoom.
  this->OverviewWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::LayoutOverview);
  this->OverviewWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::PlaceOverviewLabels);
  this->OverviewWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::PlaceLayoutMarks);
  this->DetailWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::LayoutDetail);
  this->DetailWindow->AddObserver(vtkCommand::StartEvent, this, &MainWindow::PlaceDetailLabels);
  // Every detail frame updates the overview's frustum highlight.
  this->DetailWindow->AddObserver(vtkCommand::EndEvent, this, &MainWindow::UpdateFrustum);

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
  this->HighlightActor->SetMapper(this->HighlightMapper);
  this->HighlightMapper->ScalarVisibilityOff();
  this->HighlightMapper->SetResolveCoincidentTopologyToPolygonOffset();
  this->HighlightMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2, -2);
  this->HighlightActor->GetProperty()->SetColor(1.0, 0.8, 0.0);
  this->HighlightActor->GetProperty()->SetLighting(false);
  this->HighlightActor->PickableOff();
  this->HighlightActor->SetVisibility(false);
  this->DetailRenderer->AddActor(this->HighlightActor);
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
  form->addRow("measure: snap within", this->SnapBox);
  auto* sdock = new QDockWidget("Panorama", this);
  sdock->setObjectName("PanoramaDock");
  sdock->setWidget(settings);
  this->addDockWidget(Qt::LeftDockWidgetArea, sdock);
  for (QAbstractSpinBox* b :
    std::initializer_list<QAbstractSpinBox*>{ this->SizeBox, this->NearBox, this->FarBox })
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
  // The legend's range, in its units: automatic (the data's) or the user's.
  this->RangeAutoBox = new QCheckBox("auto (the data's range)", colouring);
  this->RangeAutoBox->setObjectName("ThematicRangeAuto");
  this->RangeAutoBox->setChecked(true);
  this->RangeMinBox = new QDoubleSpinBox(colouring);
  this->RangeMaxBox = new QDoubleSpinBox(colouring);
  this->RangeMinBox->setObjectName("ThematicMinimum");
  this->RangeMaxBox->setObjectName("ThematicMaximum");
  for (QDoubleSpinBox* box : { this->RangeMinBox, this->RangeMaxBox })
  {
    box->setRange(-1e9, 1e9);
    box->setDecimals(2);
    box->setKeyboardTracking(false);
    box->setEnabled(false);
  }
  cform->addRow("legend range", this->RangeAutoBox);
  cform->addRow("  minimum", this->RangeMinBox);
  cform->addRow("  maximum", this->RangeMaxBox);
  connect(this->RangeAutoBox, &QCheckBox::toggled, this, [this](bool automatic) {
    if (automatic)
      this->SetThematicRangeAuto();
    else
      this->SetThematicRange(this->RangeMinBox->value(), this->RangeMaxBox->value());
  });
  for (QDoubleSpinBox* box : { this->RangeMinBox, this->RangeMaxBox })
    connect(box, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this, [this](double) {
      if (!this->RangeAutoBox->isChecked())
        this->SetThematicRange(this->RangeMinBox->value(), this->RangeMaxBox->value());
    });
  cform->addRow(load);
  cform->addRow(solar);
  auto* cdock = new QDockWidget("Colouring", this);
  cdock->setObjectName("ColouringDock");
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
    const QString f =
      QFileDialog::getOpenFileName(this, "Raster index", QString(), "JSON (*.json)");
    if (!f.isEmpty() && this->LoadRasters(f))
      this->SetColoring(ThematicColors, this->DetailColoring);
  });
  connect(solar, &QPushButton::clicked, this, [this]() {
    if (this->ComputeSolar())
      this->SetColoring(ThematicColors, this->DetailColoring);
  });
  // Legends: a scalar bar in each view (the overview's in a strip beside the panorama).
  this->OverviewWindow->SetNumberOfLayers(2);
  // Its own strip beside the panorama (LayoutOverview), cleared to the
  // panorama's background.
  this->OverviewLegendRenderer->SetLayer(0);
  this->OverviewLegendRenderer->SetBackground(0.97, 0.97, 0.97);
  this->OverviewLegendRenderer->InteractiveOff();
  this->OverviewLegendRenderer->AddActor2D(this->OverviewLegend);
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
  this->DetailLegendRenderer->AddActor2D(this->DetailLegend);
  this->DetailWindow->AddRenderer(this->DetailLegendRenderer);
  for (vtkScalarBarActor* bar :
    { this->DetailLegend.GetPointer(), this->OverviewLegend.GetPointer() })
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
    // Each legend has a strip of its own (LayoutOverview, LayoutDetail):
    // the bar fills it.
    bar->SetPosition(0.08, 0.06);
    bar->SetWidth(0.84);
    bar->SetHeight(0.88);
  }
  this->DetailRenderer->AddActor(this->ThematicActor);
  this->ThematicActor->SetVisibility(false);

  this->Progress = new QProgressBar(this);
  this->Progress->setRange(0, 0); // indeterminate: the steps have no known length
  this->Progress->setMaximumWidth(160);
  this->Progress->setVisible(false);
  this->statusBar()->addWidget(this->Progress);
  this->Status = new QLabel(this);
  this->Status->setObjectName("Readout");
  // A status text that changes with every mouse move must not ask for a
  // new layout (which would resize the render windows); its fixed width
  // leaves the rest of the bar to the messages (errors, modes, prompts),
  // which a stretching readout pushed out of sight.
  this->Status->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed);
  this->Status->setFixedWidth(620);
  this->Status->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  this->statusBar()->addPermanentWidget(this->Status, 0);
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
    for (const QString& f : this->GetRecentFiles())
      recent->addAction(f, this, [this, f]() { this->OpenFile(f); });
  });
  file->addAction("&Export measurements...", this, [this]() {
    const QString f = QFileDialog::getSaveFileName(this, "Export measurements",
      "measurements.geojson", "GeoJSON (*.geojson *.json);;CSV (*.csv)");
    if (!f.isEmpty())
      this->ExportMeasurements(f);
  });
  file->addAction("Save &Screenshot...", this, &MainWindow::SaveScreenshot);
  file->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = this->menuBar()->addMenu("&View");
  view->addAction("Maximise &detail view", this, [this]() { this->Maximise(0); });
  view->addAction("Maximise &overview", this, [this]() { this->Maximise(1); });
  view->addAction("&Both views", this, [this]() { this->Maximise(2); });
  view->addSeparator();
  view->addAction(
    "&Reset view", this, [this]() { this->GoToBookmark("start"); }, QKeySequence(Qt::Key_Home));
  view->addAction(
    "&Zoom to fit", this, [this]() { this->ZoomToFit(); }, QKeySequence("F"));
  const std::pair<const char*, std::array<double, 3>> standard[] = {
    { "&Top view", { { 0, 90, Qt::Key_T } } }, { "From the &north", { { 90, 20, Qt::Key_N } } },
    { "From the &east", { { 0, 20, Qt::Key_E } } },
    { "From the &south", { { 270, 20, Qt::Key_S } } },
    { "From the &west", { { 180, 20, Qt::Key_W } } }
  };
  for (const auto& v : standard)
  {
    const double azimuth = v.second[0], elevation = v.second[1];
    view->addAction(
      v.first, this, [this, azimuth, elevation]() { this->ViewFrom(azimuth, elevation); },
      QKeySequence(static_cast<int>(v.second[2])));
  }
  this->ParallelAction = view->addAction(
    "&Orthographic projection", this, [this](bool on) { this->SetParallelProjection(on); },
    QKeySequence("O"));
  this->ParallelAction->setCheckable(true);
  view->addSeparator();
  // Closed panels come back from here.
  QMenu* panels = view->addMenu("&Panels");
  connect(panels, &QMenu::aboutToShow, this, [this, panels]() {
    panels->clear();
    for (QDockWidget* d : this->findChildren<QDockWidget*>())
      panels->addAction(d->toggleViewAction());
    panels->addAction(this->findChild<QToolBar*>("ModeToolBar")->toggleViewAction());
  });
  // Rows (courtyards apart) unless one strip is asked for; a menu entry, so
  // that the settings dock keeps its size.
  this->RowsAction = view->addAction("Overview in &rows, courtyards apart");
  this->RowsAction->setCheckable(true);
  this->RowsAction->setChecked(true);
  connect(this->RowsAction, &QAction::toggled, this, [this]() { this->RebuildPanorama(); });
  view->addAction(
    "Overview: zoom to one &row", this,
    [this]() {
      double c[2];
      this->Pass->GetDisplayCenter(c);
      this->ZoomToRow(c[0], c[1]);
    },
    QKeySequence("Ctrl+R"));
  // The city mode of the same file; its "panorama of the selected building"
  // comes back here: one action each way.
  view->addAction(
    "&City view of this file", this, [this]() { this->ShowCityView(); }, QKeySequence("C"));
  // The overview's stylization (the paper's sec. 5.2): re-runs only the
  // post-process stage, not the synthesis.
  QMenu* stylization = view->addMenu("Overview &stylization");
  QActionGroup* styles = new QActionGroup(stylization);
  for (int s :
    { vtkPanoramaStylization::None, vtkPanoramaStylization::Edges, vtkPanoramaStylization::XDoG })
  {
    static const char* const labels[] = { "&None", "&Edges (depth, normal, camera)", "&XDoG" };
    QAction* a =
      stylization->addAction(labels[s], this, [this, s]() { this->SetOverviewStylization(s); });
    a->setCheckable(true);
    a->setChecked(s == this->Pass->GetStylization()->GetStyle());
    styles->addAction(a);
    this->StyleActions.push_back(a);
  }
  // Façade numbers under the cameras, in the gaps with the boundaries' ticks.
  this->FacadeNumbersAction = view->addAction("Overview: façade &numbers");
  this->FacadeNumbersAction->setCheckable(true);
  connect(this->FacadeNumbersAction, &QAction::toggled, this, [this](bool on) {
    this->LayoutOverlay->SetFacadeNumbers(on);
    this->OverviewWindow->Render();
  });
  view->addAction("Save detail view screenshot...", this, [this]() {
    const QString f =
      QFileDialog::getSaveFileName(this, "Save detail view", "detail.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->DetailWidget->grabFramebuffer().save(f);
  });
  view->addAction("Save overview screenshot...", this, [this]() {
    const QString f =
      QFileDialog::getSaveFileName(this, "Save overview", "overview.png", "PNG (*.png)");
    if (!f.isEmpty())
      this->OverviewWidget->grabFramebuffer().save(f);
  });

  // The modes exclude each other: one group, ticked by SetMode, also on a toolbar.
  QMenu* mode = this->menuBar()->addMenu("&Mode");
  QToolBar* modeBar = this->addToolBar("Modes");
  modeBar->setObjectName("ModeToolBar");
  this->ModeGroup = new QActionGroup(this);
  this->ModeGroup->setExclusive(true);
  const std::pair<const char*, Mode> modes[] = { { "&Navigate (click)", Navigate },
    { "&HoverCam", HoverCam }, { "&Sketch path", Sketch },
    { "&Measure (click twice; shift-drag: area)", Measure } };
  const char* shortNames[] = { "Navigate", "HoverCam", "Sketch", "Measure" };
  for (const auto& m : modes)
  {
    QAction* a = mode->addAction(m.first, this, [this, m]() { this->SetMode(m.second); });
    a->setCheckable(true);
    a->setShortcut(QKeySequence(QString::number(m.second + 1)));
    a->setIconText(shortNames[m.second]);
    a->setToolTip(QString("%1 (%2)").arg(QString(m.first).remove('&')).arg(m.second + 1));
    this->ModeGroup->addAction(a);
    this->ModeActions[m.second] = a;
    modeBar->addAction(a);
  }
  this->ModeActions[this->CurrentMode]->setChecked(true);
  // History beside the modes: one toolbar, the keys of a browser.
  modeBar->addSeparator();
  this->BackAction = view->addAction(
    "&Back", this, [this]() { this->StepHistory(true); }, QKeySequence(Qt::ALT | Qt::Key_Left));
  this->ForwardAction = view->addAction(
    "For&ward", this, [this]() { this->StepHistory(false); },
    QKeySequence(Qt::ALT | Qt::Key_Right));
  this->BackAction->setIconText("Back");
  this->ForwardAction->setIconText("Forward");
  this->BackAction->setToolTip("Previous view of the detail camera (Alt+Left)");
  this->ForwardAction->setToolTip("Next view of the detail camera (Alt+Right)");
  modeBar->addAction(this->BackAction);
  modeBar->addAction(this->ForwardAction);
  this->BackAction->setEnabled(false);
  this->ForwardAction->setEnabled(false);
  mode->addSeparator();
  mode->addAction(
    "&Delete selected measurement", this,
    [this]() { this->RemoveMeasurement(this->MeasurementList->currentRow()); },
    QKeySequence::Delete);
  mode->addAction(
    "&Clear measurements", this, [this]() { this->ClearMeasurements(); },
    QKeySequence("Shift+Del"));

  QMenu* marks = this->menuBar()->addMenu("&Bookmarks");
  marks->addAction("&Add bookmark...", this, [this]() {
    bool ok = false;
    const QString name =
      QInputDialog::getText(this, "Bookmark", "Name:", QLineEdit::Normal, "", &ok);
    if (ok && !name.isEmpty())
    {
      this->AddBookmark(name.toStdString());
      this->SaveBookmarks(this->BookmarkFile());
    }
  });
  QMenu* go = marks->addMenu("&Go to");
  connect(go, &QMenu::aboutToShow, this, [this, go]() {
    go->clear();
    for (const auto& b : this->Bookmarks->GetBookmarks())
    {
      const std::string name = b.Name;
      go->addAction(
        QString::fromStdString(name), this, [this, name]() { this->GoToBookmark(name); });
    }
  });

  QMenu* help = this->menuBar()->addMenu("&Help");
  help->addAction("&About UrbanLens", this, &MainWindow::ShowAbout);
}

void MainWindow::ShowAbout()
{
  QMessageBox::about(this, "About UrbanLens",
    QString(
      "<b>UrbanLens %1</b><p>Exploring 3D CityGML and CityJSON building models: a perspective "
      "detail view linked to a multi-perspective panorama of the building's façades.</p>"
      "<p>Built with VTK %2 and Qt %3.</p>"
      "<p>Sample data: the files in Data/ come from public CityGML and CityJSON sources "
      "(Berlin, Potsdam, Bavaria, NRW, KIT, TU Delft, Rotterdam, Zürich, 3DCityDB); "
      "Data/SOURCES.md names each source and its licence.</p>")
      .arg(URBANLENS_VERSION)
      .arg(VTK_VERSION)
      .arg(QT_VERSION_STR));
}

void MainWindow::RestoreLayout()
{
  this->KeepLayout = true;
  QSettings settings("UrbanLens", "UrbanLens");
  this->restoreGeometry(settings.value("window/geometry").toByteArray());
  this->restoreState(settings.value("window/state").toByteArray());
  if (settings.contains("panorama/size"))
    this->SizeBox->setValue(settings.value("panorama/size").toInt());
  if (settings.contains("colour/map"))
    this->SetColorMap(settings.value("colour/map").toString().toStdString());
  if (settings.contains("hovercam/fill"))
    this->SetHoverCamFill(settings.value("hovercam/fill").toDouble());
  if (settings.contains("measure/snap"))
    this->SetSnapPixels(settings.value("measure/snap").toInt());
  if (settings.contains("overview/facadeNumbers"))
    this->SetFacadeNumbers(settings.value("overview/facadeNumbers").toBool());
  if (settings.contains("overview/stylization"))
    this->SetOverviewStylization(settings.value("overview/stylization").toInt());
  if (settings.value("thematic/auto", true).toBool())
    this->SetThematicRangeAuto();
  else
    this->SetThematicRange(
      settings.value("thematic/minimum").toDouble(), settings.value("thematic/maximum").toDouble());
}

void MainWindow::RecordView()
{
  this->History->Push(vtkPanoramaNavigation::FromCamera(this->DetailRenderer->GetActiveCamera()));
  this->UpdateHistoryActions();
}

void MainWindow::UpdateHistoryActions()
{
  this->BackAction->setEnabled(this->History->CanGoBack());
  this->ForwardAction->setEnabled(this->History->CanGoForward());
}

bool MainWindow::StepHistory(bool back)
{
  vtkPanoramaNavigation::Pose pose;
  if (!(back ? this->History->Back(pose) : this->History->Forward(pose)))
    return false;
  this->UpdateHistoryActions();
  this->SetSeeThrough({});
  this->FlyTo(pose, 300);
  this->FlightFromHistory = true;
  return true;
}

void MainWindow::SetHoverCamFill(double fill)
{
  this->Navigation->SetHoverCamFill(fill);
  this->HoverFillBox->setValue(100.0 * this->Navigation->GetHoverCamFill());
}

// Drawn translucent while some neighbours are see-through, unless hidden
// (HoverCam) or fully transparent.
void MainWindow::ShowSeeThrough()
{
  this->SeeThroughActor->SetVisibility(!this->SeeThrough.empty() && !this->SeeThroughHidden &&
    this->SeeThroughActor->GetProperty()->GetOpacity() > 0 && this->IsolatedSurfaces.empty());
}

bool MainWindow::AreSeeThroughNeighboursDrawn() const
{
  return this->SeeThroughActor->GetVisibility() != 0;
}

void MainWindow::SetSeeThroughOpacity(double opacity)
{
  this->SeeThroughActor->GetProperty()->SetOpacity(opacity);
  this->ShowSeeThrough();
}

void MainWindow::ClearViewTo(const vtkPanoramaNavigation::Pose& target, bool hide)
{
  if (!this->Neighbours)
    return;
  vtkNew<vtkCamera> camera;
  camera->DeepCopy(this->DetailRenderer->GetActiveCamera());
  vtkPanoramaNavigation::Apply(target, camera);
  this->SetSeeThrough(this->Obstruction->Find(camera, this->DetailAspect()), hide);
}

void MainWindow::SetSeeThrough(const std::vector<int>& buildings, bool hide)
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
    this->NeighbourMapper->SetInputData(this->Neighbours);
    this->SeeThroughActor->SetVisibility(false);
    if (this->DetailWidget->isVisible())
      this->DetailWindow->Render();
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
  this->NeighbourMapper->SetInputData(CellsWith(marked, "SeeThrough", 1, true));
  this->SeeThroughMapper->SetInputData(CellsWith(marked, "SeeThrough", 1, false));
  this->ShowSeeThrough();
}

void MainWindow::closeEvent(QCloseEvent* e)
{
  if (this->KeepLayout)
  {
    QSettings settings("UrbanLens", "UrbanLens");
    settings.setValue("window/geometry", this->saveGeometry());
    settings.setValue("window/state", this->saveState());
    settings.setValue("panorama/size", this->SizeBox->value());
    settings.setValue("colour/map", QString::fromStdString(this->ColorMap));
    settings.setValue("hovercam/fill", this->Navigation->GetHoverCamFill());
    settings.setValue("measure/snap", this->SnapBox->value());
    settings.setValue("thematic/auto", this->RangeAuto);
    settings.setValue("overview/facadeNumbers", this->GetFacadeNumbers());
    settings.setValue("overview/stylization", this->GetOverviewStylization());
    settings.setValue("thematic/minimum", this->RangeUser[0]);
    settings.setValue("thematic/maximum", this->RangeUser[1]);
  }
  this->QMainWindow::closeEvent(e);
}

void MainWindow::SetMode(Mode mode)
{
  this->CurrentMode = mode;
  this->SetSeeThrough({});
  this->ModeActions[mode]->setChecked(true);
  this->Style->PanWithLeftButton = mode == Navigate || mode == HoverCam;
  this->HavePoint = false;
  static const char* names[] = { "navigate", "HoverCam", "sketch", "measure" };
  this->statusBar()->showMessage(QString("mode: %1").arg(names[mode]), 3000);
}

void MainWindow::SetReaderOptions(int lod, const QString& crs)
{
  this->Lod = lod;
  this->Crs = crs;
}

QStringList MainWindow::GetRecentFiles() const
{
  return QSettings("UrbanLens", "UrbanLens").value("recent").toStringList();
}

QString MainWindow::BookmarkFile() const
{
  return this->FileName + ".bookmarks.json";
}

bool MainWindow::Fail(const QString& message)
{
  this->Errors->Report(message);
  return false;
}

bool MainWindow::OpenFile(const QString& file, const QString& building)
{
  // Everything is read into a new session first; the open file's session
  // and triangulator are replaced only once the new file has a building to
  // show, so that a failed open leaves a working window.
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.toLocal8Bit().constData());
  session->SetLOD(this->Lod);
  session->SetSrsNameOverride(this->Crs.toUtf8().constData());
  session->KeepGoingOn(); // what could be read is shown; only an empty file fails
  // The reader's errors go to the message box, not the terminal (a
  // process-wide switch, restored on every path).
  const int display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  const bool read = session->Open();
  vtkObject::SetGlobalWarningDisplay(display);
  vtkCitySessionReader* reader = session->GetReader();
  if (!read || reader->GetOutput()->GetNumberOfCells() == 0)
  {
    const auto& errors = session->GetErrorMessages();
    const QString reason =
      errors.empty() ? file + ": no building surfaces" : QString::fromStdString(errors.front());
    // The reader's messages name the file; the fallback names it here.
    return this->Fail(reason.contains(file) ? reason : file + ": " + reason);
  }
  vtkFacadeExtractor* extractor = session->GetFacades();
  vtkTable* bt = extractor->GetBuildingTable();
  auto walls = [bt](vtkIdType b) { return bt->GetValueByName(b, "Facades").ToInt() > 0; };
  int chosen = -1;
  if (!building.isEmpty())
  {
    chosen = static_cast<int>(session->FindBuilding(building.toStdString()));
    if (chosen >= 0 && !walls(chosen))
      return this->Fail(file + ": building '" + building + "' has no walls to show in a panorama");
  }
  for (vtkIdType b = 0; building.isEmpty() && b < bt->GetNumberOfRows() && chosen < 0; ++b)
    if (walls(b))
      chosen = static_cast<int>(b);
  if (chosen < 0)
    return this->Fail(building.isEmpty() ? file + ": no building has walls to show in a panorama"
                                         : file + ": no building with gml:id '" + building + "'");
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->Update();

  this->Session = session;
  this->Reader = reader;
  this->PhotoTextures.clear(); // another file's photographs
  this->Extractor = extractor;
  this->Triangulator = triangulator;
  this->Where.SetModel(reader, triangulator->GetOutput());
  this->Snapper->SetPolygons(reader->GetOutput());
  this->Identification->ClearSurface();
  this->Rig->SetInputConnection(this->Extractor->GetOutputPort(1));
  this->FileName = file;
  this->ShownElsewhere.clear(); // another file's buildings
  this->ClearMeasurements();
  this->Status->clear();
  this->HavePoint = false;
  this->HaveRasters = false;
  this->Rasters->Clear();
  QSettings settings("UrbanLens", "UrbanLens");
  QStringList recent = settings.value("recent").toStringList();
  // Absolute and canonical: reopened from any working folder, one entry
  // however it was named.
  const QString canonical = QFileInfo(file).canonicalFilePath();
  const QString entry = canonical.isEmpty() ? QFileInfo(file).absoluteFilePath() : canonical;
  recent.removeAll(entry);
  recent.removeAll(file);
  recent.prepend(entry);
  settings.setValue("recent", QVariant(recent.mid(0, 8)));

  this->BuildingList->blockSignals(true);
  this->BuildingList->clear();
  for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
  {
    const QString id = QString::fromStdString(bt->GetValueByName(b, "BuildingId").ToString());
    this->BuildingList->addItem(QString("%1  (%2 walls, %3 m)")
                                  .arg(id)
                                  .arg(bt->GetValueByName(b, "Walls").ToInt())
                                  .arg(bt->GetValueByName(b, "Height").ToDouble(), 0, 'f', 1));
  }
  this->BuildingList->blockSignals(false);
  this->setWindowTitle("UrbanLens - " + QFileInfo(file).fileName());
  // The file's own bookmarks come back with it (a broken bookmark file is
  // reported, the model still opens); "start" is this opening's view.
  this->Bookmarks->Clear();
  if (QFileInfo::exists(this->BookmarkFile()))
    this->LoadBookmarks(this->BookmarkFile());
  this->Building = -1;
  return this->SelectBuilding(chosen);
}

bool MainWindow::SelectBuilding(int index)
{
  vtkTable* bt = this->Extractor->GetBuildingTable();
  if (index < 0 || index >= bt->GetNumberOfRows() ||
    bt->GetValueByName(index, "Facades").ToInt() == 0)
  {
    this->statusBar()->showMessage("this building has no walls to show in a panorama");
    // The list shows the building still on display.
    this->BuildingList->blockSignals(true);
    this->BuildingList->setCurrentRow(this->Building);
    this->BuildingList->blockSignals(false);
    return false;
  }
  if (index != this->Building)
  {
    this->StashMeasurements();
    this->Building = index;
    this->RestoreMeasurements(index);
  }
  this->BuildingList->blockSignals(true);
  this->BuildingList->setCurrentRow(index);
  this->BuildingList->blockSignals(false);
  vtkPolyData* all = this->Triangulator->GetOutput();
  vtkSmartPointer<vtkPolyData> selected = CellsWith(all, "BuildingIndex", index, false);
  // Appearance colours for the photograph mapping: the panorama's rule
  // (X3DMaterial where the file has one, the surface type's colour elsewhere).
  selected->GetCellData()->AddArray(vtkPanoramaAppearance::NewAppearanceColors(selected));
  this->SelectedMapper->SetInputData(selected);
  this->SelectedAll = selected;
  this->HiddenSurfaces.clear();
  this->IsolatedSurfaces.clear();
  this->NeighbourActor->SetVisibility(true);
  this->FillObjectTree();
  this->SeeThrough.clear();
  this->SeeThroughActor->SetVisibility(false);
  this->Neighbours = CellsWith(all, "BuildingIndex", index, true);
  this->NeighbourMapper->SetInputData(this->Neighbours);
  this->Obstruction->SetInputData(this->Neighbours);
  this->OverviewMapper->SetInputData(all);
  this->RebuildPanorama();

  // Initial configuration: the building framed at a moderate distance from
  // the south-east and above; the overview fits the panorama.
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  double b[6];
  this->SelectedMapper->GetInput()->GetBounds(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double r = 0.5 *
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
      (b[5] - b[4]) * (b[5] - b[4]));
  cam->SetFocalPoint(c);
  // About 4 radii away: the whole building fits the 30° view with a margin.
  cam->SetPosition(c[0] + 2.1 * r, c[1] - 2.9 * r, c[2] + 1.8 * r);
  cam->SetViewUp(0, 0, 1);
  cam->SetViewAngle(30);
  this->DetailRenderer->ResetCameraClippingRange();
  this->Pass->ResetDisplay();
  this->Navigation->SetDistance(std::max(5.0, r));
  // Each building has its own history, starting from its first view.
  this->Animation.stop();
  this->History->Clear();
  this->RecordView();
  this->BuildDetailPhotos();
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
  this->AddBookmark("start");
  this->RenderAll();
  return true;
}

template<typename F>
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
  this->Rig->SetLayout(
    this->RowsAction->isChecked() ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip);
  this->Rig->SetNearDistance(this->NearBox->value());
  this->Rig->SetFarDistance(this->FarBox->value() < 0 ? -1 : this->FarBox->value());
  this->Busy("building the panorama...", [this]() { this->Rig->Update(); });
  vtkNew<vtkTable> rig;
  rig->DeepCopy(this->Rig->GetOutput());
  this->Pass->SetCameraRig(rig);
  this->LayoutOverlay->Build(rig);
  this->OverviewWindow->Render();
  // The G-buffers come back once per panorama, for picking on the CPU.
  this->OverviewWidget->makeCurrent();
  this->Pass->ReadBack(this->OverviewWindow, this->GBuffers);
  this->Navigation->SetPanorama(this->GBuffers, rig);
  this->statusBar()->showMessage(
    QString("panorama: %1 cameras, %2 x %3 px, %4 m/px")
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
  const double rowFit =
    static_cast<double>(view[1]) / std::max(1, cameras[c].ViewportY1 - cameras[c].ViewportY0);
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
  const double aspect = this->DetailAspect();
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
  return QPoint(static_cast<int>(std::floor(x) / ratio),
    static_cast<int>((size[1] - 1 - std::floor(y)) / ratio));
}

void MainWindow::FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds)
{
  // A flight replacing one from the history is a new step; StepHistory marks its own after this.
  this->FlightFromHistory = false;
  this->FlightPath = { vtkPanoramaNavigation::FromCamera(this->DetailRenderer->GetActiveCamera()),
    target };
  this->FlightDuration = milliseconds;
  this->FlightStart = NowMs();
  this->Animation.start();
}

void MainWindow::FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path)
{
  if (path.empty())
    return;
  this->FlightFromHistory = false;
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
  const auto pose =
    vtkPanoramaNavigation::Interpolate(this->FlightPath[i], this->FlightPath[i + 1], u - i);
  vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
  this->DetailRenderer->ResetCameraClippingRange();
  this->DetailWindow->Render();
  if (t >= 1.0)
  {
    this->Animation.stop();
    if (!this->FlightFromHistory)
      this->RecordView();
    this->FlightFromHistory = false;
  }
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
  if (this->OverviewColoring == ThematicColors)
    text += this->ThematicValueText(p);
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
  if (this->Building >= 0)
    b.Building =
      this->Extractor->GetBuildingTable()->GetValueByName(this->Building, "BuildingId").ToString();
  this->Bookmarks->Set(b);
}

bool MainWindow::GoToBookmark(const std::string& name, bool animate)
{
  const auto* found = this->Bookmarks->Find(name);
  if (!found)
    return false;
  // A copy: selecting the building sets its "start" bookmark.
  const vtkBookmarkStore::Bookmark bookmark = *found;
  const auto* b = &bookmark;
  // Its building first: the overview's zoom and centre are of its panorama.
  if (!b->Building.empty() && this->Extractor)
  {
    vtkTable* bt = this->Extractor->GetBuildingTable();
    int index = -1;
    for (vtkIdType r = 0; r < bt->GetNumberOfRows() && index < 0; ++r)
      if (bt->GetValueByName(r, "BuildingId").ToString() == b->Building)
        index = static_cast<int>(r);
    if (index < 0)
      return this->Fail(QString::fromStdString(
        "bookmark '" + name + "': no building '" + b->Building + "' in this file"));
    if (index != this->Building && !this->SelectBuilding(index))
      return false;
  }
  vtkPanoramaNavigation::Pose pose;
  pose.Position = b->Position;
  pose.FocalPoint = b->FocalPoint;
  pose.ViewUp = b->ViewUp;
  this->DetailRenderer->GetActiveCamera()->SetViewAngle(b->ViewAngle);
  this->Pass->SetDisplayZoom(b->OverviewZoom);
  this->Pass->SetDisplayCenter(b->OverviewCenter[0], b->OverviewCenter[1]);
  this->SetSeeThrough({});
  if (animate)
  {
    this->FlyTo(pose);
  }
  else
  {
    vtkPanoramaNavigation::Apply(pose, this->DetailRenderer->GetActiveCamera());
    this->DetailRenderer->ResetCameraClippingRange();
    this->RenderAll();
    this->RecordView();
  }
  return true;
}

bool MainWindow::SaveBookmarks(const QString& file)
{
  // Merged with what the file holds: another window's or an earlier
  // session's bookmarks stay.
  const bool ok = this->Bookmarks->SaveMerged(file.toStdString());
  if (!ok)
    this->Errors->Report(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

bool MainWindow::LoadBookmarks(const QString& file)
{
  const bool ok = this->Bookmarks->Load(file.toStdString());
  if (!ok)
    this->Errors->Report(QString::fromStdString(this->Bookmarks->GetErrorMessage()));
  return ok;
}

void MainWindow::OpenDialog()
{
  const QString f = QFileDialog::getOpenFileName(this, "Open city model", QString(),
    "City models (*.gml *.xml *.citygml *.json *.gz);;CityGML (*.gml *.xml *.citygml "
    "*.gz);;CityJSON (*.json);;All files (*)");
  if (!f.isEmpty())
    this->OpenFile(f);
}

void MainWindow::SaveScreenshot()
{
  const QString f =
    QFileDialog::getSaveFileName(this, "Save screenshot", "urbanlens.png", "PNG (*.png)");
  if (!f.isEmpty())
    this->grab().save(f);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e)
{
  for (const QUrl& u : e->mimeData()->urls())
  {
    const QString s = u.toLocalFile().toLower();
    // Any local file: what the readers refuse is reported by OpenFile.
    if (u.isLocalFile())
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

void MainWindow::ClearMeasurements()
{
  for (const ShownMeasurement& m : this->Shown)
  {
    this->DetailRenderer->RemoveActor2D(m.DetailLabel);
    if (m.OverviewLabel)
      this->OverviewLabelRenderer->RemoveActor2D(m.OverviewLabel);
  }
  this->Shown.clear();
  this->HavePoint = false;
  this->RefreshMeasurements();
  if (this->Building >= 0)
    this->RenderAll();
}

void MainWindow::StashMeasurements()
{
  this->HavePoint = false; // a first point waits on its own building only
  if (this->Building < 0)
    return;
  for (const ShownMeasurement& m : this->Shown)
  {
    this->DetailRenderer->RemoveActor2D(m.DetailLabel);
    if (m.OverviewLabel)
      this->OverviewLabelRenderer->RemoveActor2D(m.OverviewLabel);
  }
  this->ShownElsewhere[this->Building] = std::move(this->Shown);
  this->Shown.clear();
  this->RefreshMeasurements();
}

void MainWindow::RestoreMeasurements(int index)
{
  const auto kept = this->ShownElsewhere.find(index);
  if (kept == this->ShownElsewhere.end())
    return;
  this->Shown = std::move(kept->second);
  this->ShownElsewhere.erase(kept);
  for (const ShownMeasurement& m : this->Shown)
  {
    this->DetailRenderer->AddActor2D(m.DetailLabel);
    if (m.OverviewLabel)
      this->OverviewLabelRenderer->AddActor2D(m.OverviewLabel);
  }
  this->RefreshMeasurements();
}

bool MainWindow::RemoveMeasurement(int index)
{
  if (index < 0 || index >= static_cast<int>(this->Shown.size()))
    return false;
  const ShownMeasurement& m = this->Shown[static_cast<std::size_t>(index)];
  this->DetailRenderer->RemoveActor2D(m.DetailLabel);
  if (m.OverviewLabel)
    this->OverviewLabelRenderer->RemoveActor2D(m.OverviewLabel);
  this->Shown.erase(this->Shown.begin() + index);
  this->RefreshMeasurements();
  // The row below (or the new last one) is the selection: Delete again goes on.
  this->MeasurementList->setCurrentRow(std::min(index, this->MeasurementList->count() - 1));
  if (this->Building >= 0)
    this->RenderAll();
  return true;
}

void MainWindow::RefreshMeasurements()
{
  this->MeasurementList->clear();
  this->Distances.clear();
  this->Areas.clear();
  this->Measurements.clear();
  this->MarkerSegments.clear();
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  for (const ShownMeasurement& m : this->Shown)
  {
    (m.Data.Area ? this->Areas : this->Distances).push_back(m.Data.Value);
    this->Measurements.push_back(m.Data);
    this->MeasurementList->addItem((m.Data.Area ? "area " : "distance ") + m.Text);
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
  this->MeasurementLines->Initialize();
  this->MeasurementLines->SetPoints(pts);
  this->MeasurementLines->SetLines(lines);
  this->MeasurementLines->Modified();
  this->UpdateMarkers();
}

void MainWindow::AddShown(ShownMeasurement m)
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
  this->DetailRenderer->AddActor2D(m.DetailLabel);
  if (m.Pixel[0] >= 0)
  {
    m.OverviewLabel = vtkSmartPointer<vtkTextActor>::New();
    m.OverviewLabel->SetInput(m.Text.toUtf8().constData());
    style(m.OverviewLabel->GetTextProperty());
    m.OverviewLabel->PickableOff();
    this->OverviewLabelRenderer->AddActor2D(m.OverviewLabel);
  }
  this->Shown.push_back(m);
  this->RefreshMeasurements();
  this->RenderAll(); // each window places its labels as it starts (StartEvent)
}

void MainWindow::PlaceOverviewLabels()
{
  for (const ShownMeasurement& m : this->Shown)
    if (m.OverviewLabel)
    {
      double x = 0, y = 0;
      this->Pass->GetViewport()->PanoramaToDisplay(m.Pixel[0], m.Pixel[1], x, y);
      m.OverviewLabel->SetDisplayPosition(
        static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)) + LabelOffset);
    }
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
  }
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
  this->FacadeNumbersAction->setChecked(on); // toggled: the overlay and a new frame
}

bool MainWindow::GetFacadeNumbers() const
{
  return this->LayoutOverlay->GetFacadeNumbers();
}

void MainWindow::SetOverviewStylization(int style)
{
  if (style < 0 || style >= static_cast<int>(this->StyleActions.size()))
    return;
  this->StyleActions[style]->setChecked(true);
  this->Pass->GetStylization()->SetStyle(style);
  this->OverviewWindow->Render();
}

int MainWindow::GetOverviewStylization() const
{
  return this->Pass->GetStylization()->GetStyle();
}

void MainWindow::PlaceDetailLabels()
{
  if (!this->Shown.empty())
  {
    std::vector<vtkPolyData*> surfaces;
    if (this->SelectedActor->GetVisibility())
      surfaces.push_back(this->SelectedMapper->GetInput());
    if (this->NeighbourActor->GetVisibility())
      surfaces.push_back(vtkPolyData::SafeDownCast(this->NeighbourMapper->GetInput()));
    this->LabelOcclusion->SetSurfaces(surfaces);
  }
  for (const ShownMeasurement& m : this->Shown)
  {
    this->DetailRenderer->SetWorldPoint(m.Anchor[0], m.Anchor[1], m.Anchor[2], 1.0);
    this->DetailRenderer->WorldToDisplay();
    double d[3];
    this->DetailRenderer->GetDisplayPoint(d);
    // Behind the camera, or every measured point hidden from it by the
    // model: not shown (a distance across the building has its middle
    // inside it, yet is seen while one of its ends is). The occlusion is a
    // ray cast against the drawn opaque geometry (the building and the
    // opaque neighbours; vtkLabelOcclusion, vtkCellLocator), not a z-buffer
    // read: it is known before the frame that draws the label.
    bool hidden = !m.Data.Points.empty();
    for (const auto& q : m.Data.Points)
      if (!this->LabelOcclusion->IsOccluded(this->DetailRenderer->GetActiveCamera(), q.data()))
      {
        hidden = false;
        break;
      }
    m.DetailLabel->SetVisibility(d[2] >= 0 && d[2] <= 1 && !hidden);
    m.DetailLabel->SetDisplayPosition(
      static_cast<int>(std::lround(d[0])), static_cast<int>(std::lround(d[1])) + LabelOffset);
  }
}

vtkTextActor* MainWindow::GetDetailLabel(int index)
{
  return index >= 0 && index < static_cast<int>(this->Shown.size())
    ? this->Shown[index].DetailLabel.GetPointer()
    : nullptr;
}

vtkTextActor* MainWindow::GetOverviewLabel(int index)
{
  return index >= 0 && index < static_cast<int>(this->Shown.size())
    ? this->Shown[index].OverviewLabel.GetPointer()
    : nullptr;
}

void MainWindow::SetSnapPixels(int pixels)
{
  this->SnapBox->setValue(pixels);
}

int MainWindow::GetSnapPixels() const
{
  return this->SnapBox->value();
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

bool MainWindow::ExportMeasurements(const QString& file)
{
  std::string error;
  const bool ok = file.endsWith(".csv", Qt::CaseInsensitive)
    ? vtkMeasurementWriter::WriteCSV(
        file.toLocal8Bit().constData(), this->Measurements, this->Where.GetFrame(), error)
    : vtkMeasurementWriter::WriteGeoJSON(file.toLocal8Bit().constData(), this->Measurements,
        this->Where.GetFrame(), this->Reader->GetCRS()->GetSrsName(), error);
  if (!ok)
    return this->Fail(QString::fromStdString(error));
  this->statusBar()->showMessage(
    QString("%1 measurements written to %2").arg(this->Measurements.size()).arg(file), 5000);
  return true;
}

void MainWindow::AddMeasurement(const std::array<double, 3>& a, const std::array<double, 3>& b,
  double distance, const std::array<double, 2>& pixelA, const std::array<double, 2>& pixelB)
{
  ShownMeasurement m;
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
  else if (!this->Navigation->PixelOf(m.Anchor.data(), m.Pixel[0], m.Pixel[1]) &&
    !this->Navigation->PixelOf(b.data(), m.Pixel[0], m.Pixel[1]))
    m.Pixel = { { -1, -1 } };
  this->AddShown(m);
}

void MainWindow::AddArea(double x0, double y0, double x1, double y1, double area)
{
  ShownMeasurement m;
  // The outline for the export: the rectangle's corners where they lie on the model.
  m.Data = { true, area, {} };
  for (const auto& corner :
    { std::array<double, 2>{ { x0, y0 } }, std::array<double, 2>{ { x1, y0 } },
      std::array<double, 2>{ { x1, y1 } }, std::array<double, 2>{ { x0, y1 } } })
  {
    double p[3], n[3];
    if (this->Navigation->Pick(corner[0], corner[1], p, n))
      m.Data.Points.push_back({ { p[0], p[1], p[2] } });
  }
  m.Text = QString("%1 m²").arg(area, 0, 'f', 2);
  m.Markers = { { { x0, y0, x1, y0 } }, { { x1, y0, x1, y1 } }, { { x1, y1, x0, y1 } },
    { { x0, y1, x0, y0 } } };
  m.Pixel = { { 0.5 * (x0 + x1), 0.5 * (y0 + y1) } };
  double p[3], n[3];
  if (this->Navigation->Pick(m.Pixel[0], m.Pixel[1], p, n))
    m.Anchor = { { p[0], p[1], p[2] } };
  else if (!m.Data.Points.empty())
    m.Anchor = m.Data.Points.front();
  this->AddShown(m);
}

void MainWindow::UpdateMarkers(const std::vector<std::array<double, 4>>& live)
{
  // The newest segments that fit the overview's overlay (64 rectangles; it
  // had 16 segments, and a fifth area took the first one's outline); a drag
  // in progress (`live`) comes first.
  std::vector<std::array<double, 4>> all(this->MarkerSegments);
  all.insert(all.end(), live.begin(), live.end());
  const std::size_t n = all.size(), most = vtkPanoramaDisplayPass::MaximumMarkers;
  this->Pass->SetMarkers(std::vector<std::array<double, 4>>(
    all.begin() + static_cast<std::ptrdiff_t>(n > most ? n - most : 0), all.end()));
}

std::vector<std::array<double, 4>> MainWindow::SketchOutline(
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

void MainWindow::MeasureAt(const double picked[3], double px, double py, double metresPerPixel)
{
  // Snapped to the clicked polygon's nearest corner (else edge) within the
  // setting's pixels at this click's scale.
  double p[3] = { picked[0], picked[1], picked[2] };
  vtkPolyData* triangles = this->Where.GetTriangles();
  vtkDataArray* polygon = triangles ? triangles->GetCellData()->GetArray("PolygonIndex") : nullptr;
  const vtkIdType cell = this->Where.SurfaceCellAt(picked, this->Building);
  if (polygon && cell >= 0 && this->SnapBox->value() > 0 && metresPerPixel > 0)
  {
    this->Snapper->SetTolerance(this->SnapBox->value() * metresPerPixel);
    double n[3], q[3], sx = px, sy = py;
    int camera = -1;
    if (this->Snapper->Snap(static_cast<vtkIdType>(polygon->GetTuple1(cell)), picked, p) !=
        vtkMeasurementSnap::None &&
      px >= 0)
    {
      // The marker from the snapped point, among the clicked camera's own
      // pixels: a corner shows in the next camera too, perhaps another row.
      // Where the clicked camera does not show it, no snap.
      if (this->Navigation->Pick(px, py, q, n, &camera) &&
        this->Navigation->PixelOf(p, sx, sy, 0.05 + metresPerPixel, camera))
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
    this->statusBar()->showMessage("measure: click the second point");
    return;
  }
  const double d = vtkPanoramaNavigation::Distance3D(this->FirstPoint.data(), p);
  this->HavePoint = false;
  this->AddMeasurement(
    this->FirstPoint, { { p[0], p[1], p[2] } }, d, this->FirstPixel, { { px, py } });
}

void MainWindow::DetailClick(int x, int y)
{
  if (!this->Picker->Pick(x, y, 0, this->DetailRenderer) || !this->Picker->GetDataSet())
    return;
  double p[3];
  this->Picker->GetPickPosition(p);
  if (this->CurrentMode == Measure)
  {
    this->MeasureAt(p, -1, -1, // not on the panorama: no overlay segment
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
  if (this->DetailColoring == ThematicColors)
    text += this->ThematicValueText(p);
  this->Status->setText(text);
}

void MainWindow::ViewFrom(double azimuth, double elevation)
{
  if (this->Building < 0)
    return;
  double b[6];
  this->SelectedMapper->GetInput()->GetBounds(b);
  this->SetSeeThrough({});
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  vtkCameraHabits::Frame(cam, b, azimuth, elevation, this->DetailAspect());
  this->DetailRenderer->ResetCameraClippingRange();
  this->DetailWindow->Render();
  this->RecordView();
}

void MainWindow::ZoomToFit()
{
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  double d[3];
  cam->GetDirectionOfProjection(d);
  // From where the camera is now: the opposite of its direction of projection.
  this->ViewFrom(vtkMath::DegreesFromRadians(std::atan2(-d[1], -d[0])),
    vtkMath::DegreesFromRadians(std::asin(std::max(-1.0, std::min(1.0, -d[2])))));
}

void MainWindow::SetParallelProjection(bool parallel)
{
  vtkCameraHabits::SetParallel(this->DetailRenderer->GetActiveCamera(), parallel);
  this->ParallelAction->setChecked(parallel);
  this->DetailRenderer->ResetCameraClippingRange();
  this->DetailWindow->Render();
}

void MainWindow::Identify(const double p[3], int preferred)
{
  vtkPolyData* triangles = this->Where.GetTriangles();
  const vtkIdType cell = this->Where.SurfaceCellAt(p, preferred);
  auto* ids = triangles
    ? vtkStringArray::SafeDownCast(triangles->GetCellData()->GetAbstractArray("SurfaceId"))
    : nullptr;
  vtkDataArray* building =
    triangles ? triangles->GetCellData()->GetArray("BuildingIndex") : nullptr;
  vtkCityObjectInfo::Surface surface;
  if (cell < 0 || !ids || !building ||
    !vtkCityObjectInfo::DescribeSurface(this->Reader->GetOutput(),
      static_cast<int>(building->GetTuple1(cell)), ids->GetValue(cell), surface))
  {
    this->Identification->ClearSurface();
    return;
  }
  if (auto* dock = qobject_cast<QDockWidget*>(this->Identification->parentWidget()))
    dock->raise();
  this->Identification->ShowSurface(surface,
    vtkCityObjectInfo::GetBuildingAttributes(
      this->Reader->GetOutput()->GetFieldData(), surface.BuildingIndex),
    this->Where.Position(p));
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
  if (this->Building < 0)
    return this->Fail(indexFile + ": open a city model before its rasters");
  vtkNew<vtkFacadeRasterReader> reader;
  reader->SetFileName(indexFile.toStdString().c_str());
  reader->SetFacadesConnection(this->Extractor->GetOutputPort(1));
  AlgorithmError error(reader);
  // A failed read leaves the rasters and colouring shown before.
  if (!reader->UpdatePiece(0, 1, 0))
    return this->Fail(error.Text("cannot read the raster index"));
  this->Rasters = reader->GetRasters();
  this->HaveRasters = true;
  this->RasterTitle = QFileInfo(indexFile).completeBaseName();
  this->RasterScale = 1.0;
  return true;
}

bool MainWindow::ComputeSolar(double resolution)
{
  if (this->Building < 0)
  {
    this->statusBar()->showMessage("solar exposure: open a file first", 5000);
    return false;
  }
  vtkNew<vtkSolarExposure> solar;
  solar->SetInputConnection(this->Triangulator->GetOutputPort());
  solar->SetFacadesConnection(this->Extractor->GetOutputPort(1));
  solar->SetBuildingIndex(this->Building);
  AlgorithmError error(solar);
  solar->SetResolution(resolution);
  // A progress dialog with Cancel: the computation's ProgressEvent keeps the
  // dialog live (events at most every 30 ms) and a cancel aborts it. The
  // result is applied only after a complete run, so a cancel leaves the
  // rasters and colouring shown before.
  QProgressDialog progress("Computing the solar exposure...", "Cancel", 0, 1000, this);
  progress.setObjectName("SolarProgress");
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  progress.setAutoReset(false);
  progress.setValue(0);
  struct Run
  {
    QProgressDialog* Dialog;
    double Last;
  } run{ &progress, -1e9 };
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&run);
  onProgress->SetCallback([](vtkObject* caller, unsigned long, void* client, void* data) {
    auto* r = static_cast<Run*>(client);
    const double now = NowMs();
    if (now - r->Last >= 30)
    {
      r->Dialog->setValue(static_cast<int>(1000 * *static_cast<double*>(data)));
      QApplication::processEvents();
      r->Last = now;
    }
    if (r->Dialog->wasCanceled())
      static_cast<vtkSolarExposure*>(caller)->AbortExecuteOn();
  });
  solar->AddObserver(vtkCommand::ProgressEvent, onProgress);
  this->statusBar()->showMessage("computing the solar exposure...");
  QApplication::setOverrideCursor(Qt::WaitCursor);
  const bool ok = solar->UpdatePiece(0, 1, 0) != 0;
  QApplication::restoreOverrideCursor();
  progress.close();
  this->SolarCancelled = solar->GetAborted();
  if (this->SolarCancelled)
  {
    this->statusBar()->showMessage(
      "solar exposure cancelled: the colouring shown before stays", 5000);
    return false;
  }
  if (!ok)
    return this->Fail(error.Text("solar exposure failed"));
  this->Rasters->Clear();
  for (vtkIdType r = 0; r < this->Extractor->GetFacadeTable()->GetNumberOfRows(); ++r)
    if (const auto* raster = solar->GetRasters()->GetRasterOfFacade(r))
      this->Rasters->SetRaster(r, *raster);
  this->HaveRasters = true;
  // The legend in absolute units: the rasters hold the value / the maximum.
  this->RasterTitle = QString::fromUtf8("kWh/m\u00b2/yr");
  this->RasterScale = solar->GetMaximum() > 0 ? solar->GetMaximum() : 1.0;
  this->statusBar()->showMessage(
    QString("solar exposure: up to %1 kWh/m² a year").arg(solar->GetMaximum(), 0, 'f', 0), 5000);
  return true;
}

void MainWindow::SetColoring(Coloring overview, Coloring detail)
{
  if (!this->HaveRasters)
  {
    if (overview == ThematicColors || detail == ThematicColors)
      this->statusBar()->showMessage(
        "thematic colours need data: load rasters or compute the solar exposure first", 8000);
    overview = overview == ThematicColors ? SurfaceColors : overview;
    detail = detail == ThematicColors ? SurfaceColors : detail;
  }
  this->OverviewColoring = overview;
  this->DetailColoring = detail;
  this->OverviewColoringBox->setCurrentIndex(overview);
  this->DetailColoringBox->setCurrentIndex(detail);
  double range[2];
  this->GetThematicRange(range);
  vtkSmartPointer<vtkLookupTable> lut;
  lut.TakeReference(vtkThematicColorMap::NewLookupTable(this->ColorMap, range[0], range[1]));
  this->ShowThematicRange();

  // Overview: the pass's own mappings.
  this->Pass->SetUseTextures(overview == PhotoColors);
  if (overview == ThematicColors)
  {
    std::vector<float> layers, frames;
    int w, h, n;
    this->Rasters->BuildTextures(
      this->Navigation->GetRig(), this->Extractor->GetFacadeTable(), layers, w, h, n, frames);
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(this->ColorMap, table);
    this->Pass->SetColorTable(table);
    // The rasters hold legend values / RasterScale.
    this->Pass->SetThematicRange(range[0] / this->RasterScale, range[1] / this->RasterScale);
    this->Pass->SetThematic(w, h, n, layers, frames);
  }
  else
  {
    this->Pass->ClearThematic();
  }
  // Whole units where the values are large (kWh), two decimals in [0, 1].
  for (vtkScalarBarActor* bar :
    { this->DetailLegend.GetPointer(), this->OverviewLegend.GetPointer() })
    bar->SetLabelFormat(range[1] - range[0] >= 10 ? "%.0f" : "%.2f");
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
  this->ShowThematicAtlas();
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
    connect(
      this->City, &CityWindow::PanoramaRequested, this, [this](const QString& f, const QString& b) {
        this->OpenFile(f, b);
        this->raise();
        this->activateWindow();
      });
  }
  this->City->show();
  this->City->OpenFile(this->FileName);
  if (this->Building >= 0)
    this->City->FocusOn(
      this->Extractor->GetBuildingTable()->GetValueByName(this->Building, "BuildingId").ToString(),
      false);
  this->City->raise();
  return this->City;
}

void MainWindow::BuildDetailPhotos()
{
  for (auto& a : this->PhotoActors)
    this->DetailRenderer->RemoveActor(a);
  this->PhotoActors.clear();
  vtkPolyData* building = this->SelectedMapper->GetInput();
  auto* files = vtkStringArray::SafeDownCast(
    this->Reader->GetOutput()->GetFieldData()->GetAbstractArray("TextureFiles"));
  if (!building || !files || !building->GetPointData()->GetTCoords())
    return;
  for (vtkIdType t = 0; t < files->GetNumberOfValues(); ++t)
  {
    vtkSmartPointer<vtkPolyData> part =
      CellsWith(building, "TextureIndex", static_cast<int>(t), false);
    if (part->GetNumberOfCells() == 0)
      continue;
    // Read once per file opened: hiding or isolating objects cuts the
    // parts again, not the photographs.
    vtkSmartPointer<vtkTexture>& texture = this->PhotoTextures[files->GetValue(t)];
    if (!texture)
    {
      // The safe reader: a truncated PNG crashes VTK 9.1's own reader.
      vtkNew<vtkImageData> image;
      std::string error;
      if (!vtkUrbanLensImageReader::ReadImage(files->GetValue(t), image, error))
        continue; // a missing or broken photograph keeps the plain colour (tried again next time)
      texture = vtkSmartPointer<vtkTexture>::New();
      texture->SetInputData(image);
      texture->InterpolateOn();
      texture->RepeatOn();
    }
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
  double range[2];
  this->GetThematicRange(range);
  mapping->SetValueRange(range[0] / this->RasterScale, range[1] / this->RasterScale);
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

void MainWindow::SetThematicRange(double minimum, double maximum)
{
  this->RangeAuto = false;
  this->RangeUser[0] = minimum;
  // An empty or inverted range would divide by zero in the mappings.
  this->RangeUser[1] =
    maximum > minimum ? maximum : minimum + 1e-6 * std::max(1.0, std::fabs(minimum));
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

void MainWindow::SetThematicRangeAuto()
{
  this->RangeAuto = true;
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

void MainWindow::GetThematicRange(double range[2]) const
{
  if (this->RangeAuto)
  {
    // The data's range: the rasters hold values / RasterScale in [0, 1].
    range[0] = 0.0;
    range[1] = this->RasterScale;
    return;
  }
  range[0] = this->RangeUser[0];
  range[1] = this->RangeUser[1];
}

void MainWindow::ShowThematicRange()
{
  double range[2];
  this->GetThematicRange(range);
  const QSignalBlocker a(this->RangeAutoBox), b(this->RangeMinBox), c(this->RangeMaxBox);
  this->RangeAutoBox->setChecked(this->RangeAuto);
  this->RangeMinBox->setEnabled(!this->RangeAuto);
  this->RangeMaxBox->setEnabled(!this->RangeAuto);
  this->RangeMinBox->setValue(range[0]);
  this->RangeMaxBox->setValue(range[1]);
}

QString MainWindow::ThematicValueText(const double p[3]) const
{
  if (!this->HaveRasters || this->Building < 0)
    return QString();
  float v;
  if (this->Rasters->ValueAt(this->Extractor->GetFacadeTable(), this->Building, p, v) < 0)
    return QString();
  if (std::isnan(v))
    return "  value: no data";
  // One decimal more than the legend's labels.
  const double value = v * this->RasterScale;
  return QString("  value %1 %2")
    .arg(value, 0, 'f', this->RasterScale >= 10 ? 1 : 3)
    .arg(this->RasterTitle);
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
        this->OverviewLegend->GetVisibility(), OverviewLegendWidth))
    this->Pass->Invalidate();
}

void MainWindow::LayoutDetail()
{
  // The detail legend is shown while the detail view is thematic.
  LayoutLegendStrip(this->DetailWindow, this->DetailRenderer, this->DetailLegendRenderer,
    this->DetailColoring == ThematicColors, DetailLegendWidth);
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

void MainWindow::FillObjectTree()
{
  const QSignalBlocker block(this->ObjectTree);
  this->ObjectTree->clear();
  this->HighlightActor->SetVisibility(false);
  if (!this->Objects->Build(this->Reader->GetOutput(), this->Building))
    return;
  const auto& nodes = this->Objects->GetNodes();
  std::vector<QTreeWidgetItem*> items(nodes.size(), nullptr);
  // Parents come before their children except openings, which may name a
  // later wall: two passes.
  std::vector<int> order;
  for (int n = 0; n < static_cast<int>(nodes.size()); ++n)
    if (nodes[n].Kind != vtkCityObjectTree::Opening)
      order.push_back(n);
  for (int n = 0; n < static_cast<int>(nodes.size()); ++n)
    if (nodes[n].Kind == vtkCityObjectTree::Opening)
      order.push_back(n);
  for (int n : order)
  {
    const auto& node = nodes[n];
    const QString id = QString::fromStdString(node.Id);
    const QString label = node.Kind == vtkCityObjectTree::Building ? "Building " + id
      : node.Kind == vtkCityObjectTree::Part                       ? "Part " + id
                                             : QString::fromStdString(node.Type) + " " + id;
    QTreeWidgetItem* item = node.Parent < 0 ? new QTreeWidgetItem(this->ObjectTree)
                                            : new QTreeWidgetItem(items[node.Parent]);
    item->setText(0, label);
    item->setData(0, Qt::UserRole, n);
    items[n] = item;
  }
  this->ObjectTree->expandToDepth(1);
}

bool MainWindow::SelectObject(int node)
{
  const auto& nodes = this->Objects->GetNodes();
  if (node < 0 || node >= static_cast<int>(nodes.size()) || !this->SelectedAll)
  {
    this->HighlightActor->SetVisibility(false);
    return false;
  }
  const auto ids = this->Objects->GetSurfaceIds(node);
  const std::set<std::string> lit(ids.begin(), ids.end());
  this->HighlightMapper->SetInputData(SurfacesWhere(this->Triangulator->GetOutput(), this->Building,
    [&lit](const std::string& id) { return lit.count(id) > 0; }));
  this->HighlightActor->SetVisibility(true);
  // The tree shows the selection too (when called from elsewhere).
  for (QTreeWidgetItemIterator it(this->ObjectTree); *it; ++it)
    if ((*it)->data(0, Qt::UserRole).toInt() == node && this->ObjectTree->currentItem() != *it)
    {
      const QSignalBlocker block(this->ObjectTree);
      this->ObjectTree->setCurrentItem(*it);
    }
  vtkCityObjectInfo::Surface surface;
  const auto& n = nodes[static_cast<std::size_t>(node)];
  if ((n.Kind == vtkCityObjectTree::Surface || n.Kind == vtkCityObjectTree::Opening) &&
    vtkCityObjectInfo::DescribeSurface(this->Reader->GetOutput(), this->Building, n.Id, surface))
    this->Identification->ShowSurface(surface,
      vtkCityObjectInfo::GetBuildingAttributes(
        this->Reader->GetOutput()->GetFieldData(), this->Building),
      "(selected in Objects)");
  else
    this->Identification->ClearSurface();
  this->DetailWindow->Render();
  return true;
}

void MainWindow::HideObject(int node)
{
  const auto ids = this->Objects->GetSurfaceIds(node);
  this->HiddenSurfaces.insert(ids.begin(), ids.end());
  this->ApplyObjectVisibility();
}

void MainWindow::IsolateObject(int node)
{
  const auto ids = this->Objects->GetSurfaceIds(node);
  if (ids.empty())
    return;
  this->IsolatedSurfaces = { ids.begin(), ids.end() };
  this->ApplyObjectVisibility();
}

void MainWindow::ShowAllObjects()
{
  this->HiddenSurfaces.clear();
  this->IsolatedSurfaces.clear();
  this->ApplyObjectVisibility();
}

vtkPolyData* MainWindow::GetDetailBuilding()
{
  return this->SelectedMapper->GetInput();
}

void MainWindow::ApplyObjectVisibility()
{
  if (!this->SelectedAll)
    return;
  vtkSmartPointer<vtkPolyData> shown = this->SelectedAll;
  if (!this->IsolatedSurfaces.empty() || !this->HiddenSurfaces.empty())
  {
    shown =
      SurfacesWhere(this->Triangulator->GetOutput(), this->Building, [this](const std::string& id) {
        return (this->IsolatedSurfaces.empty() || this->IsolatedSurfaces.count(id)) &&
          !this->HiddenSurfaces.count(id);
      });
    shown->GetCellData()->AddArray(vtkPanoramaAppearance::NewAppearanceColors(shown));
  }
  this->SelectedMapper->SetInputData(shown);
  // Isolated: the object alone, without the neighbours.
  this->NeighbourActor->SetVisibility(this->IsolatedSurfaces.empty());
  this->ShowSeeThrough();
  this->BuildDetailPhotos();
  // Only the detail view's atlas depends on what is shown: the overview,
  // the legends and the atlas itself stay as they are.
  this->ShowThematicAtlas();
  this->DetailWindow->Render();
}

void MainWindow::ShowThematicAtlas()
{
  // The atlas covers the whole building: not while objects are hidden or isolated.
  this->ThematicActor->SetVisibility(this->DetailColoring == ThematicColors &&
    this->HiddenSurfaces.empty() && this->IsolatedSurfaces.empty());
}
