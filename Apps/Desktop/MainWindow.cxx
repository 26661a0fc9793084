// SPDX-License-Identifier: BSD-3-Clause
#include "MainWindow.h"

#include "AppCells.h"
#include "CityWindow.h"
#include "ErrorReporter.h"
#include "IdentifyPanel.h"
#include "OpenJob.h"
#include "OverviewStyle.h"
#include "ReadingLog.h"

#include "QVTKOpenGLNativeWidget.h"
#include "UrbanLensMCOPCameraTable.h"
#include "vtkCamera.h"
#include "vtkCameraHabits.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkPanoramaAppearance.h"
#include "vtkPanoramaViewport.h"
#include "vtkTable.h"
#include "vtkUrbanLensCRS.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkVersionMacros.h"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QVariant>

#include <algorithm>
#include <cmath>

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , Measures(new MeasurementController(*this))
  , Thematic(new ThematicController(*this))
  , Tree(new ObjectController(*this))
  , Flights(new FlightController(*this))
  , HavePoint(Measures->HavePoint)
  , ShownElsewhere(Measures->ShownElsewhere)
  , Rasters(Thematic->Rasters)
  , HaveRasters(Thematic->HaveRasters)
  , PhotoTextures(Thematic->PhotoTextures)
  , Bookmarks(Flights->GetBookmarks())
{
  this->setWindowTitle("UrbanLens");
  this->Errors = new ErrorReporter(this);
  this->ShowMessage = [this](
                        const QString& text, int ms) { this->statusBar()->showMessage(text, ms); };
  this->Report = [this](const QString& text) { return this->Fail(text); };
  this->setAcceptDrops(true);
  // What one feature asks of another goes through the window.
  this->Thematic->ObjectsFiltered = [this]() { return this->Tree->IsFiltered(); };
  this->Tree->VisibilityChanged = [this]() {
    this->Flights->ShowSeeThrough();
    this->Thematic->BuildDetailPhotos();
    this->Thematic->ShowThematicAtlas();
  };
  this->Flights->SelectBuilding = [this](int index) { return this->SelectBuilding(index); };
  this->Flights->DetailAspect = [this]() { return this->DetailAspect(); };
  this->Flights->ObjectsIsolated = [this]() { return this->Tree->IsIsolated(); };
  this->Flights->DetailShown = [this]() { return this->DetailWidget->isVisible(); };
  this->BuildViews();
  this->BuildPanels();
  this->BuildMenus();
  this->Flights->SetHistoryActions(this->Menus->GetBackAction(), this->Menus->GetForwardAction());
  this->resize(1280, 900);
}

MainWindow::~MainWindow()
{
  this->Flights->Stop();
  this->Pass->ReleaseGraphicsResources(this->OverviewWindow);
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
  const int style = settings.value("overview/stylization", -1).toInt();
  if (style >= vtkPanoramaStylization::None && style <= vtkPanoramaStylization::XDoG)
    this->SetOverviewStylization(static_cast<vtkPanoramaStylization::Styles>(style));
  if (settings.value("thematic/auto", true).toBool())
    this->SetThematicRangeAuto();
  else
    this->SetThematicRange(
      settings.value("thematic/minimum").toDouble(), settings.value("thematic/maximum").toDouble());
}

void MainWindow::SetHoverCamFill(double fill)
{
  this->Navigation->SetHoverCamFill(fill);
  this->HoverFillBox->setValue(100.0 * this->Navigation->GetHoverCamFill());
}

void MainWindow::closeEvent(QCloseEvent* e)
{
  if (this->KeepLayout)
  {
    QSettings settings("UrbanLens", "UrbanLens");
    settings.setValue("window/geometry", this->saveGeometry());
    settings.setValue("window/state", this->saveState());
    settings.setValue("panorama/size", this->SizeBox->value());
    settings.setValue("colour/map", QString::fromStdString(this->Thematic->GetColorMap()));
    settings.setValue("hovercam/fill", this->Navigation->GetHoverCamFill());
    settings.setValue("measure/snap", this->SnapBox->value());
    settings.setValue("thematic/auto", this->Thematic->IsThematicRangeAuto());
    settings.setValue("overview/facadeNumbers", this->GetFacadeNumbers());
    settings.setValue("overview/stylization", static_cast<int>(this->GetOverviewStylization()));
    settings.setValue("thematic/minimum", this->Thematic->GetUserRange()[0]);
    settings.setValue("thematic/maximum", this->Thematic->GetUserRange()[1]);
  }
  this->QMainWindow::closeEvent(e);
}

void MainWindow::SetMode(Mode mode)
{
  this->CurrentMode = mode;
  this->Flights->SetSeeThrough({});
  this->Menus->ShowMode(mode);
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
  if (OpenJob::IsRunningOver(this))
    return false; // File > Open from a nested event loop: one open at a time
  // The last open's message (an error stays until the next one) is not this one's.
  this->statusBar()->clearMessage();
  // Everything is read into a new session first, off the GUI thread with a
  // progress dialog; the open file's session and triangulator are replaced
  // only once the new file has a building to show, so that a failed or
  // cancelled open leaves a working window.
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.toLocal8Bit().constData());
  session->SetLOD(this->Lod);
  session->SetSrsNameOverride(this->Crs.toUtf8().constData());
  session->KeepGoingOn(); // what could be read is shown; only an empty file fails
  OpenJob job(session, true);
  job.Run(this, file, this->FileName); // a cancel is said in the status bar
  job.ShowTriangulationMessages();     // on the console, as before the job
  if (job.Cancelled())
    return false;
  vtkCitySessionReader* reader = session->GetReader();
  if (!job.Succeeded() || !reader || reader->GetOutput()->GetNumberOfCells() == 0)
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
  vtkCityGMLTriangulator* triangulator = job.GetTriangulator();

  this->Session = session;
  this->Reader = reader;
  this->PhotoTextures.clear(); // another file's photographs
  this->Extractor = extractor;
  this->Triangulator = triangulator;
  this->Where.SetModel(reader, triangulator->GetOutput());
  this->Snapper->SetPolygons(reader->GetOutput());
  this->Identification->ClearSurface();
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
  const bool shown = this->SelectBuilding(chosen);
  this->Reading->Set(file, job.GetMessages());
  return shown;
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
    this->Measures->Stash();
    this->Building = index;
    this->Measures->Restore(index);
  }
  this->BuildingList->blockSignals(true);
  this->BuildingList->setCurrentRow(index);
  this->BuildingList->blockSignals(false);
  vtkPolyData* all = this->Triangulator->GetOutput();
  vtkSmartPointer<vtkPolyData> selected = AppCells::CellsWith(all, "BuildingIndex", index, false);
  // Appearance colours for the photograph mapping: the panorama's rule
  // (X3DMaterial where the file has one, the surface type's colour elsewhere).
  selected->GetCellData()->AddArray(vtkPanoramaAppearance::NewAppearanceColors(selected));
  this->SelectedMapper->SetInputData(selected);
  this->NeighbourActor->SetVisibility(true);
  this->Tree->ShowBuilding(selected);
  this->Flights->SetNeighbours(AppCells::CellsWith(all, "BuildingIndex", index, true));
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
  this->Flights->Stop();
  this->Flights->ClearHistory();
  this->Flights->RecordView();
  this->Flights->ClearViewOfBuilding(); // in a block the start view looks across neighbours
  this->Thematic->BuildDetailPhotos();
  this->SetColoring(this->Thematic->GetOverviewColoring(), this->Thematic->GetDetailColoring());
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
  // The building's rig from the session: made once per building and kept,
  // made again only where a setting changed.
  if (!this->Session)
    return;
  vtkMCOPCameraRig* settings = this->Session->GetCameraRigSettings();
  settings->SetMaximumSize(this->SizeBox->value());
  settings->SetLayout(
    this->Menus->GetRowsAction()->isChecked() ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip);
  settings->SetNearDistance(this->NearBox->value());
  settings->SetFarDistance(this->FarBox->value() < 0 ? -1 : this->FarBox->value());
  vtkMCOPCameraRig* buildingRig = nullptr;
  this->Busy("building the panorama...",
    [this, &buildingRig]() { buildingRig = this->Session->GetCameraRig(this->Building); });
  if (!buildingRig)
    return;
  vtkNew<vtkTable> rig;
  rig->DeepCopy(buildingRig->GetOutput());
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

void MainWindow::SetPanoramaLayout(vtkMCOPCameraRig::Layouts layout)
{
  this->Menus->GetRowsAction()->setChecked(layout != vtkMCOPCameraRig::Strip);
}

void MainWindow::ZoomToRow(double px, double py)
{
  vtkTable* rig = this->Navigation->GetRig();
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!rig || !UrbanLensMCOPCameraTable::Read(rig, cameras, error))
    return;
  int c = UrbanLensMCOPCameraTable::CameraAt(cameras, px, py);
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
  this->AppView::RenderAll();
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

void MainWindow::Maximise(ShownViews which)
{
  this->DetailWidget->setVisible(which != ShownViews::Overview);
  this->OverviewWidget->setVisible(which != ShownViews::Detail);
}

void MainWindow::ViewFrom(double azimuth, double elevation)
{
  if (this->Building < 0)
    return;
  double b[6];
  this->SelectedMapper->GetInput()->GetBounds(b);
  vtkCamera* cam = this->DetailRenderer->GetActiveCamera();
  vtkCameraHabits::Frame(cam, b, azimuth, elevation, this->DetailAspect());
  this->DetailRenderer->ResetCameraClippingRange();
  this->Flights->ClearViewOfBuilding();
  this->DetailWindow->Render();
  this->Flights->RecordView();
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
  this->Menus->GetParallelAction()->setChecked(parallel);
  this->DetailRenderer->ResetCameraClippingRange();
  this->DetailWindow->Render();
}

bool MainWindow::ExportMeasurements(const QString& file)
{
  return this->Measures->Export(file, this->Reader->GetCRS()->GetSrsName());
}

void MainWindow::SetSnapPixels(int pixels)
{
  this->SnapBox->setValue(pixels);
}

int MainWindow::GetSnapPixels() const
{
  return this->SnapBox->value();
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
