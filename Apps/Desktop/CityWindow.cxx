// SPDX-License-Identifier: BSD-3-Clause
#include "CityWindow.h"

#include "OpenJob.h"
#include "QVTKOpenGLNativeWidget.h"
#include "ReadingLog.h"
#include "vtkActor.h"
#include "vtkBuildingLevelOfDetail.h"
#include "vtkBuildingQuery.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraHabits.h"
#include "vtkCellData.h"
#include "vtkCellPicker.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCityViewLegend.h"
#include "vtkCityViewSetup.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkIntArray.h"
#include "vtkInteractorStyleTerrain.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMultiStylePass.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace
{
// Left clicks (press and release within a few pixels) on the render widget.
class ClickFilter : public QObject
{
public:
  explicit ClickFilter(CityWindow* w)
    : QObject(w)
    , Window(w)
  {}
  bool eventFilter(QObject*, QEvent* e) override
  {
    if (e->type() == QEvent::MouseButtonPress)
    {
      auto* m = static_cast<QMouseEvent*>(e);
      if (m->button() == Qt::LeftButton)
        this->Press = m->pos();
    }
    else if (e->type() == QEvent::MouseButtonRelease)
    {
      auto* m = static_cast<QMouseEvent*>(e);
      if (m->button() == Qt::LeftButton && (m->pos() - this->Press).manhattanLength() <= 4)
        this->Window->ClickAt(m->pos(), m->modifiers() & Qt::ControlModifier);
    }
    return false;
  }

private:
  CityWindow* Window;
  QPoint Press;
};
}

// Turntable rotation (the city never rolls over) with a gentler right-drag
// dolly: the terrain style's motion factor of 10 zooms a city block out of
// view in a short drag.
class GentleTerrainStyle : public vtkInteractorStyleTerrain
{
public:
  static GentleTerrainStyle* New();
  vtkTypeMacro(GentleTerrainStyle, vtkInteractorStyleTerrain);

protected:
  GentleTerrainStyle() { this->MotionFactor = 4.0; }
};
vtkStandardNewMacro(GentleTerrainStyle);

CityWindow::CityWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("UrbanLens - city view");
  this->Widget = new QVTKOpenGLNativeWidget(this);
  this->Widget->setRenderWindow(this->RenderWindow);
  this->RenderWindow->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  vtkNew<GentleTerrainStyle> style;
  this->RenderWindow->GetInteractor()->SetInteractorStyle(style);
  // The wheel zooms towards what is under the cursor (the terrain style
  // ignores the wheel); the observer takes the event before the style.
  vtkNew<vtkCallbackCommand> wheel;
  wheel->SetClientData(this);
  wheel->SetCallback([](vtkObject* caller, unsigned long event, void* self, void*) {
    auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
    const int* p = interactor->GetEventPosition();
    static_cast<CityWindow*>(self)->WheelAt(
      p[0], p[1], event == vtkCommand::MouseWheelForwardEvent ? 1 : -1);
  });
  this->RenderWindow->GetInteractor()->AddObserver(
    vtkCommand::MouseWheelForwardEvent, wheel, 10.0f);
  this->RenderWindow->GetInteractor()->AddObserver(
    vtkCommand::MouseWheelBackwardEvent, wheel, 10.0f);
  this->WheelCommand = wheel;
  this->Widget->installEventFilter(new ClickFilter(this));
  this->setCentralWidget(this->Widget);

  this->Triangles = vtkSmartPointer<vtkCityGMLTriangulator>::New(); // empty until a file opens
  this->DetailSource->SetOutput(this->Detailed);
  this->CoarseSource->SetOutput(this->Coarse);
  this->View->SetInputConnection(this->DetailSource->GetOutputPort());
  this->View->SetCoarseInputConnection(this->CoarseSource->GetOutputPort());
  this->Legend->SetWeights(this->View->GetWeights());
  this->Legend->SetPass(this->View->GetPass());
  this->Picker->PickFromListOn();
  this->Picker->AddPickList(this->View->GetBuildingActor());
  this->Picker->SetTolerance(0.0005);

  this->Animation.setInterval(16);
  connect(&this->Animation, &QTimer::timeout, this, [this]() { this->AnimationStep(); });
  this->BuildPanel();
  this->resize(1200, 800);
}

CityWindow::~CityWindow() = default;

QStringList CityWindow::ReadingMessages() const
{
  return this->Reading->GetMessages();
}

bool CityWindow::OpenFile(const QString& file, bool quiet)
{
  if (OpenJob::IsRunningOver(this))
    return false;                    // one open at a time
  this->statusBar()->clearMessage(); // the last open's message is not this one's
  // CityGML or CityJSON, by the file's extension or content (the session's
  // choice), read and triangulated off the GUI thread with a progress
  // dialog. The reader's and the triangulation's errors and warnings go to
  // the window (message box, status bar, View > Reading messages), not the
  // terminal. Nothing shown is touched until the file has been read.
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.toLocal8Bit().constData());
  session->KeepGoingOn(); // what could be read is shown; only an empty file fails
  // Every LoD: the importance LoD's coarse forms switch on without reading again.
  session->SetLOD(vtkCitySessionReader::AllLODs);
  OpenJob job(session, false);
  job.Run(this, file, this->FileName); // a cancel is said in the status bar
  if (job.Cancelled())
    return false;
  if (!job.Succeeded())
  {
    const std::string why =
      session->GetErrorMessages().empty() ? "no building surfaces" : session->GetErrorMessages()[0];
    if (!quiet)
      QMessageBox::warning(
        this, "UrbanLens", QString::fromStdString(file.toStdString() + ": " + why));
    this->statusBar()->showMessage(QString::fromStdString(why));
    return false; // the file shown before stays
  }
  // What is left runs on the GUI thread (the view's colours, its actors on
  // the GPU): said in the status bar, under the wait cursor.
  this->statusBar()->showMessage("preparing the city view...");
  QApplication::setOverrideCursor(Qt::WaitCursor);
  QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  this->Session = session;
  this->Reader = session->GetReader();
  this->Triangles = job.GetTriangulator(); // triangulated already, off the GUI thread
  vtkBuildingLevelOfDetail::SplitLevels(
    this->Triangles->GetOutput(), -1, 1, this->Detailed, this->Coarse);
  // Installed with the first file (nothing to draw before it), again for
  // every file: its photographs get their actors.
  this->View->Install(this->Renderer);
  // Photo-textured surfaces are drawn by their own actors: pickable too.
  this->Picker->InitializePickList();
  this->Picker->AddPickList(this->View->GetBuildingActor());
  for (int i = 0; i < this->View->GetNumberOfPhotoActors(); ++i)
    this->Picker->AddPickList(this->View->GetPhotoActor(i));
  this->FileName = file;
  this->View->GetWeights()->RemoveAllFocusBuildings();
  this->View->GetWeights()->RemoveAllFocusPoints();
  this->Landmarks->clear();
  this->Selected.clear();
  // No focus yet: the whole city in the middle zone's style would say
  // nothing, so the centre of the city is the focus until one is clicked.
  double b[6];
  this->Triangles->GetOutput()->GetBounds(b);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4] };
  this->View->GetWeights()->AddFocusPoint(centre[0], centre[1], centre[2]);
  this->ResetCamera();
  this->setWindowTitle("UrbanLens - city view - " + QFileInfo(file).fileName());
  // What was left out is said in the window, the details one click away.
  this->Reading->Set(file, job.GetMessages());
  this->ApplySettings();
  this->UpdateFocusLabel();
  QApplication::restoreOverrideCursor();
  if (this->Reading->GetMessages().isEmpty())
    this->statusBar()->clearMessage();
  return true;
}

void CityWindow::ResetCamera()
{
  // As the CLI frames it when the file opens: the foci's centre (the city's
  // centre before a focus is chosen) in the middle, the outer zone d2 in
  // view, from the south-south-west at 45 degrees; under the rank metric
  // the whole city.
  vtkPolyData* city = this->Triangles->GetOutput();
  if (!city || city->GetNumberOfPoints() == 0)
    return;
  double b[6];
  city->GetBounds(b);
  double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4] };
  vtkFocusStyleWeights* w = this->View->GetWeights();
  w->Update();
  const auto& foci = w->GetFocusPoints();
  if (!foci.empty())
  {
    centre[0] = centre[1] = centre[2] = 0.0;
    for (const auto& f : foci)
      for (int k = 0; k < 3; ++k)
        centre[k] += f[k] / foci.size();
  }
  double radius = 0.0;
  for (const auto& f : foci)
    radius = std::max(
      radius, w->GetZones()[2] + std::sqrt(vtkMath::Distance2BetweenPoints(f.data(), centre)));
  if (w->GetMetric() == vtkFocusStyleWeights::BuildingRank || radius <= 0.0)
    this->View->LookAt(this->Renderer, centre, 200.0, 45.0, 0.0);
  else
    this->View->FrameZone(this->Renderer, centre, radius, 200.0, 45.0);
  this->Render();
}

void CityWindow::WheelAt(int x, int y, int direction)
{
  // The world point under the cursor: a building, else the ground plane at
  // the city's foot, else the focal point.
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  double target[3];
  camera->GetFocalPoint(target);
  if (this->Picker->Pick(x, y, 0.0, this->Renderer))
    this->Picker->GetPickPosition(target);
  else
  {
    double ends[2][3];
    for (int k = 0; k < 2; ++k)
    {
      double w[4];
      this->Renderer->SetDisplayPoint(x, y, k);
      this->Renderer->DisplayToWorld();
      this->Renderer->GetWorldPoint(w);
      for (int i = 0; i < 3; ++i)
        ends[k][i] = w[i] / w[3];
    }
    double b[6];
    this->Triangles->GetOutput()->GetBounds(b);
    const double dz = ends[1][2] - ends[0][2];
    const double t = dz != 0.0 ? (b[4] - ends[0][2]) / dz : -1.0;
    if (t > 0.0 && t < 1.0)
      for (int i = 0; i < 3; ++i)
        target[i] = ends[0][i] + t * (ends[1][i] - ends[0][i]);
  }
  vtkCameraHabits::ZoomTowards(camera, target, direction > 0 ? 1.15 : 1.0 / 1.15);
  this->Renderer->ResetCameraClippingRange();
  this->Render();
  this->WheelCommand->SetAbortFlag(1); // the style must not zoom again
}

std::vector<std::string> CityWindow::Foci() const
{
  return this->View->GetWeights()->GetFocusBuildings();
}

std::string CityWindow::BuildingAt(const QPoint& p)
{
  const double ratio = this->Widget->devicePixelRatioF();
  const int h = this->RenderWindow->GetSize()[1];
  if (!this->Picker->Pick(p.x() * ratio, h - 1 - p.y() * ratio, 0.0, this->Renderer))
    return std::string();
  vtkDataSet* data = this->Picker->GetDataSet();
  auto* index =
    data ? vtkIntArray::SafeDownCast(data->GetCellData()->GetArray("BuildingIndex")) : nullptr;
  auto* ids = data
    ? vtkStringArray::SafeDownCast(data->GetFieldData()->GetAbstractArray("BuildingIds"))
    : nullptr;
  const vtkIdType cell = this->Picker->GetCellId();
  if (!index || !ids || cell < 0 || cell >= index->GetNumberOfTuples())
    return std::string();
  const int b = index->GetValue(cell);
  return b >= 0 && b < ids->GetNumberOfValues() ? ids->GetValue(b) : std::string();
}

void CityWindow::ClickAt(const QPoint& p, bool ctrl)
{
  const std::string id = this->BuildingAt(p);
  if (id.empty())
    return;
  this->Selected = id;
  this->statusBar()->showMessage(QString::fromStdString("building " + id));
  if (ctrl)
    this->ToggleFocus(id);
  else
    this->FocusOn(id, true);
}

bool CityWindow::FocusOn(const std::string& id, bool animate)
{
  vtkFocusStyleWeights* w = this->View->GetWeights();
  vtkCamera* camera = this->Renderer->GetActiveCamera();
  if (!this->View->FocusCamera(id, camera, this->To))
    return false;
  if (w->GetMetric() != vtkFocusStyleWeights::BuildingRank)
  {
    // As the CLI frames it: the building at the centre, its whole outer
    // zone d2 in view, from the current direction at 45 degrees (the
    // paper's figures); the rank metric has no zone in metres.
    double centre[3];
    this->To->GetFocalPoint(centre);
    this->View->ZoneCamera(this->Renderer, centre, w->GetZones()[2],
      vtkCityView::CompassAzimuth(camera), 45.0, this->To);
  }
  w->RemoveAllFocusPoints();
  w->RemoveAllFocusBuildings();
  w->AddFocusBuilding(id);
  this->Selected = id;
  this->UpdateFocusLabel();
  if (animate)
  {
    // The styles follow the eye: the last frame's weights blend into the
    // new focus's over the flight, with no geometry upload.
    this->View->GetPass()->BeginFocusTransition();
    // The paper's zoom animation (§6): the eye follows the new focus.
    this->From->DeepCopy(this->Renderer->GetActiveCamera());
    this->AnimationStart = QDateTime::currentMSecsSinceEpoch();
    this->Animation.start();
  }
  else
  {
    this->Renderer->GetActiveCamera()->DeepCopy(this->To);
    this->Renderer->ResetCameraClippingRange();
  }
  this->Render();
  return true;
}

std::string CityWindow::FocusOnAll(const std::vector<std::string>& ids)
{
  for (const std::string& id : ids)
    if (!(ids.size() == 1 ? this->FocusOn(id, false) : this->ToggleFocus(id)))
      return id;
  return std::string();
}

bool CityWindow::ToggleFocus(const std::string& id)
{
  vtkFocusStyleWeights* w = this->View->GetWeights();
  std::vector<std::string> foci = w->GetFocusBuildings();
  auto it = std::find(foci.begin(), foci.end(), id);
  if (it != foci.end())
    foci.erase(it);
  else if (static_cast<int>(foci.size()) < vtkFocusStyleWeights::MaximumFocusPoints)
    foci.push_back(id);
  w->RemoveAllFocusPoints();
  w->RemoveAllFocusBuildings();
  for (const auto& f : foci)
    w->AddFocusBuilding(f);
  if (foci.empty())
  {
    double b[6];
    this->Triangles->GetOutput()->GetBounds(b);
    w->AddFocusPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4]);
  }
  this->UpdateFocusLabel();
  this->Render();
  return true;
}

void CityWindow::AnimationStep()
{
  const double t = (QDateTime::currentMSecsSinceEpoch() - this->AnimationStart) / 700.0;
  vtkCityView::InterpolateCamera(this->From, this->To, t, this->Renderer->GetActiveCamera());
  this->Renderer->ResetCameraClippingRange();
  this->View->GetPass()->SetTransitionFraction(std::min(t, 1.0));
  if (t >= 1.0)
  {
    this->Animation.stop();
    this->View->GetPass()->EndFocusTransition();
  }
  this->Render();
}

void CityWindow::Render()
{
  this->RenderWindow->Render();
  this->Widget->update();
}
