// SPDX-License-Identifier: BSD-3-Clause
#include "CityWindow.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkBuildingQuery.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCellPicker.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCityViewSetup.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkIntArray.h"
#include "vtkInteractorStyleTerrain.h"
#include "vtkMapper.h"
#include "vtkMultiStylePass.h"
#include "vtkPolyData.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"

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

CityWindow::CityWindow(QWidget* parent)
  : QMainWindow(parent)
{
  this->setWindowTitle("UrbanLens - city view");
  this->Widget = new QVTKOpenGLNativeWidget(this);
  this->Widget->setRenderWindow(this->RenderWindow);
  this->RenderWindow->AddRenderer(this->Renderer);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  // Turntable rotation: the city never rolls over.
  vtkNew<vtkInteractorStyleTerrain> style;
  this->RenderWindow->GetInteractor()->SetInteractorStyle(style);
  this->Widget->installEventFilter(new ClickFilter(this));
  this->setCentralWidget(this->Widget);

  this->View->SetInputConnection(this->Triangles->GetOutputPort());
  this->Picker->PickFromListOn();
  this->Picker->AddPickList(this->View->GetBuildingActor());
  this->Picker->SetTolerance(0.0005);

  this->Animation.setInterval(16);
  connect(&this->Animation, &QTimer::timeout, this, [this]() { this->AnimationStep(); });
  this->BuildPanel();
  this->resize(1200, 800);
}

CityWindow::~CityWindow() = default;

void CityWindow::BuildPanel()
{
  auto* dock = new QDockWidget("City view", this);
  dock->setObjectName("CityPanel");
  auto* panel = new QWidget(dock);
  auto* form = new QFormLayout(panel);
  this->FocusLabel = new QLabel("no focus: click a building", panel);
  this->FocusLabel->setWordWrap(true);
  form->addRow("Focus", this->FocusLabel);
  this->Where = new QLineEdit(panel);
  this->Where->setObjectName("FocusWhere");
  this->Where->setPlaceholderText("roofType=2100; measuredHeight>20");
  this->Where->setToolTip("Every building whose attribute matches is a focus (Enter applies)");
  form->addRow("Focus where", this->Where);
  this->Metric = new QComboBox(panel);
  this->Metric->setObjectName("Metric");
  this->Metric->addItems({ "3D Euclidean", "2D ground", "2D city block", "per-building rank" });
  this->Metric->setCurrentIndex(vtkFocusStyleWeights::Ground2D);
  form->addRow("Distance", this->Metric);
  this->Composition = new QComboBox(panel);
  this->Composition->addItems({ "per point", "per building" });
  form->addRow("Composition", this->Composition);
  this->MultiFocus = new QComboBox(panel);
  this->MultiFocus->setObjectName("MultiFocus");
  this->MultiFocus->addItems({ "nearest focus", "inverse distance", "paper (Eq. 3)" });
  form->addRow("Several foci", this->MultiFocus);
  const int defaults[3] = { 30, 90, 200 };
  for (int k = 0; k < 3; ++k)
  {
    this->Zone[k] = new QSlider(Qt::Horizontal, panel);
    this->Zone[k]->setRange(k, 998 + k); // room for d0 < d1 < d2 at both ends
    this->Zone[k]->setValue(defaults[k]);
    form->addRow(QString("d%1 (m)").arg(k), this->Zone[k]);
  }
  this->ZoneLabel = new QLabel(panel);
  form->addRow("", this->ZoneLabel);
  const int rankDefaults[3] = { 3, 10, 30 };
  for (int k = 0; k < 3; ++k)
  {
    this->RankZone[k] = new QSpinBox(panel);
    this->RankZone[k]->setRange(1, 100000);
    this->RankZone[k]->setValue(rankDefaults[k]);
    form->addRow(QString("n%1 (buildings)").arg(k), this->RankZone[k]);
  }
  this->ZoneView = new QCheckBox("show zones (distance field on the ground)", panel);
  form->addRow(this->ZoneView);
  this->Lines = new QCheckBox("crease lines", panel);
  this->Lines->setChecked(true);
  form->addRow(this->Lines);
  this->Landmarks = new QListWidget(panel);
  this->Landmarks->setMaximumHeight(90);
  form->addRow("Landmarks", this->Landmarks);
  auto* landmarkButtons = new QHBoxLayout;
  auto* addLandmark = new QPushButton("Tag selected", panel);
  auto* removeLandmark = new QPushButton("Untag", panel);
  landmarkButtons->addWidget(addLandmark);
  landmarkButtons->addWidget(removeLandmark);
  form->addRow(landmarkButtons);
  auto* panorama = new QPushButton("Panorama of the selected building", panel);
  form->addRow(panorama);
  dock->setWidget(panel);
  this->addDockWidget(Qt::RightDockWidgetArea, dock);

  auto apply = [this]() { this->ApplySettings(); };
  connect(this->Metric, QOverload<int>::of(&QComboBox::currentIndexChanged), this, apply);
  connect(this->Composition, QOverload<int>::of(&QComboBox::currentIndexChanged), this, apply);
  connect(this->MultiFocus, QOverload<int>::of(&QComboBox::currentIndexChanged), this, apply);
  for (int k = 0; k < 3; ++k)
  {
    // Keep d0 < d1 < d2 while a slider moves.
    connect(this->Zone[k], &QSlider::valueChanged, this, [this, k](int v) {
      for (int j = k + 1; j < 3; ++j)
        if (this->Zone[j]->value() <= v + (j - k) - 1)
          this->Zone[j]->setValue(v + (j - k));
      for (int j = k - 1; j >= 0; --j)
        if (this->Zone[j]->value() >= v - (k - j) + 1)
          this->Zone[j]->setValue(v - (k - j));
      this->ApplySettings();
    });
    connect(this->RankZone[k], QOverload<int>::of(&QSpinBox::valueChanged), this, apply);
  }
  connect(this->Where, &QLineEdit::returnPressed, this,
    [this]() { this->FocusWhere(this->Where->text()); });
  connect(this->ZoneView, &QCheckBox::toggled, this, apply);
  connect(this->Lines, &QCheckBox::toggled, this, apply);
  connect(addLandmark, &QPushButton::clicked, this, [this]() {
    if (!this->Selected.empty() &&
      this->Landmarks->findItems(QString::fromStdString(this->Selected), Qt::MatchExactly)
        .isEmpty())
      this->Landmarks->addItem(QString::fromStdString(this->Selected));
    this->ApplySettings();
  });
  connect(removeLandmark, &QPushButton::clicked, this, [this]() {
    delete this->Landmarks->currentItem();
    this->ApplySettings();
  });
  connect(panorama, &QPushButton::clicked, this, [this]() {
    if (!this->Selected.empty())
      emit this->PanoramaRequested(this->FileName, QString::fromStdString(this->Selected));
    else
      this->statusBar()->showMessage("Select a building first (click it)", 4000);
  });

  QMenu* setup = this->menuBar()->addMenu("&Setup");
  setup->addAction("&Open focus setup...", this, [this]() {
    const QString path =
      QFileDialog::getOpenFileName(this, "Open focus setup", QString(), "Setups (*.json)");
    QString error;
    if (!path.isEmpty() && !this->OpenSetup(path, &error))
      QMessageBox::warning(this, "Focus setup", error);
  });
  setup->addAction("&Save focus setup...", this, [this]() {
    const QString path =
      QFileDialog::getSaveFileName(this, "Save focus setup", QString(), "Setups (*.json)");
    QString error;
    if (!path.isEmpty() && !this->SaveSetup(path, &error))
      QMessageBox::warning(this, "Focus setup", error);
  });

  QMenu* view = this->menuBar()->addMenu("&View");
  view->addAction("&Reset camera", this, [this]() {
    this->Renderer->ResetCamera();
    this->Render();
  });
  view->addAction(
    "&Panorama of the selected building", this,
    [this]() {
      if (!this->Selected.empty())
        emit this->PanoramaRequested(this->FileName, QString::fromStdString(this->Selected));
    },
    QKeySequence("P"));
}

bool CityWindow::OpenFile(const QString& file, bool quiet)
{
  // CityGML or CityJSON, by the file's extension or content (the session's choice).
  vtkNew<vtkCitySession> session;
  session->SetFileName(file.toLocal8Bit().constData());
  session->KeepGoingOn(); // what could be read is shown; only an empty file fails
  // The errors go to the message box, not the terminal (a process-wide switch).
  vtkObject::GlobalWarningDisplayOff();
  const bool read = session->Open();
  vtkObject::GlobalWarningDisplayOn();
  if (!read || session->GetReader()->GetOutput()->GetNumberOfCells() == 0)
  {
    const std::string why =
      session->GetErrorMessages().empty() ? "no building surfaces" : session->GetErrorMessages()[0];
    if (!quiet)
      QMessageBox::warning(
        this, "UrbanLens", QString::fromStdString(file.toStdString() + ": " + why));
    this->statusBar()->showMessage(QString::fromStdString(why));
    return false; // the file shown before stays
  }
  this->Session = session;
  this->Reader = session->GetReader();
  this->Triangles->SetInputConnection(this->Reader->GetOutputPort());
  this->Triangles->Update();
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
  this->View->LookAt(this->Renderer, centre, 200.0, 35.0, 0.0);
  this->setWindowTitle("UrbanLens - city view - " + QFileInfo(file).fileName());
  this->ApplySettings();
  this->UpdateFocusLabel();
  return true;
}

void CityWindow::ApplySettings()
{
  vtkFocusStyleWeights* w = this->View->GetWeights();
  w->SetMetric(this->Metric->currentIndex());
  w->SetComposition(this->Composition->currentIndex());
  w->SetMultiFocus(this->MultiFocus->currentIndex());
  w->SetZones(this->Zone[0]->value(), this->Zone[1]->value(), this->Zone[2]->value());
  w->SetRankZones(
    this->RankZone[0]->value(), this->RankZone[1]->value(), this->RankZone[2]->value());
  w->RemoveAllLandmarks();
  for (int i = 0; i < this->Landmarks->count(); ++i)
    w->AddLandmark(this->Landmarks->item(i)->text().toStdString());
  this->ZoneLabel->setText(QString("zones %1 / %2 / %3 m")
                             .arg(this->Zone[0]->value())
                             .arg(this->Zone[1]->value())
                             .arg(this->Zone[2]->value()));
  this->View->GetPass()->SetZoneView(this->ZoneView->isChecked());
  this->View->SetGroundVisible(this->ZoneView->isChecked());
  this->View->SetLinesVisible(this->Lines->isChecked());
  this->Render();
}

std::vector<std::string> CityWindow::Foci() const
{
  return this->View->GetWeights()->GetFocusBuildings();
}

void CityWindow::UpdateFocusLabel()
{
  const auto foci = this->Foci();
  QString text;
  for (const auto& id : foci)
    text += (text.isEmpty() ? "" : ", ") + QString::fromStdString(id);
  this->FocusLabel->setText(
    text.isEmpty() ? "the city's centre (click a building; ctrl-click adds)" : text);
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
  if (!this->View->FocusCamera(id, this->Renderer->GetActiveCamera(), this->To))
    return false;
  w->RemoveAllFocusPoints();
  w->RemoveAllFocusBuildings();
  w->AddFocusBuilding(id);
  this->Selected = id;
  this->UpdateFocusLabel();
  if (animate)
  {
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

bool CityWindow::FocusWhere(const QString& queries, QString* error)
{
  auto fail = [&](const std::string& why) {
    this->statusBar()->showMessage(QString::fromStdString(why));
    if (error)
      *error = QString::fromStdString(why);
    return false;
  };
  vtkPolyData* city = this->Triangles->GetOutput();
  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  if (this->FileName.isEmpty() || !ids)
    return fail("no city open");
  std::vector<std::string> foci;
  for (const QString& text : queries.split(';', Qt::SkipEmptyParts))
  {
    if (text.trimmed().isEmpty())
      continue;
    vtkNew<vtkBuildingQuery> query;
    std::string why;
    std::vector<int> buildings;
    if (!query->SetQuery(text.trimmed().toStdString(), why) ||
      !query->Match(
        city->GetFieldData(), static_cast<int>(ids->GetNumberOfValues()), buildings, why))
      return fail(text.trimmed().toStdString() + ": " + why);
    for (int b : buildings)
      if (std::find(foci.begin(), foci.end(), ids->GetValue(b)) == foci.end())
        foci.push_back(ids->GetValue(b));
  }
  if (foci.empty())
    return fail("no query (NAME=VALUE, NAME>N or NAME<N; several separated by ;)");
  if (static_cast<int>(foci.size()) > vtkFocusStyleWeights::MaximumFocusPoints)
    return fail(std::to_string(foci.size()) + " buildings match; at most " +
      std::to_string(vtkFocusStyleWeights::MaximumFocusPoints) + " foci");
  vtkFocusStyleWeights* w = this->View->GetWeights();
  w->RemoveAllFocusPoints();
  w->RemoveAllFocusBuildings();
  for (const auto& id : foci)
    w->AddFocusBuilding(id);
  this->statusBar()->showMessage(QString("%1 buildings match").arg(foci.size()));
  this->UpdateFocusLabel();
  this->Render();
  return true;
}

bool CityWindow::SaveSetup(const QString& path, QString* error)
{
  if (this->FileName.isEmpty() || !this->Reader)
  {
    if (error)
      *error = "no city open";
    return false;
  }
  const double* origin = this->Reader->GetLocalOrigin();
  vtkFocusStyleWeights* w = this->View->GetWeights();
  vtkCityViewSetup::Settings s;
  s.FocusIds = w->GetFocusBuildings();
  for (const auto& p : w->GetFocusPoints())
    if (s.FocusIds.empty()) // the city's centre stands in for no focus
      s.FocusPoints.push_back({ p[0] + origin[0], p[1] + origin[1], p[2] + origin[2] });
  for (int i = 0; i < this->Landmarks->count(); ++i)
    s.Landmarks.push_back(this->Landmarks->item(i)->text().toStdString());
  s.Metric = this->Metric->currentIndex();
  s.Composition = this->Composition->currentIndex();
  s.MultiFocus = this->MultiFocus->currentIndex();
  for (int k = 0; k < 3; ++k)
  {
    s.Zones[k] = this->Zone[k]->value();
    s.RankZones[k] = this->RankZone[k]->value();
  }
  vtkCamera* c = this->Renderer->GetActiveCamera();
  s.View.Valid = true;
  c->GetPosition(s.View.Position);
  c->GetFocalPoint(s.View.FocalPoint);
  c->GetViewUp(s.View.ViewUp);
  s.View.ViewAngle = c->GetViewAngle();
  for (int k = 0; k < 3; ++k)
  {
    s.View.Position[k] += origin[k];
    s.View.FocalPoint[k] += origin[k];
  }
  vtkNew<vtkCityViewSetup> setup;
  setup->SetSettings(s);
  std::string why;
  if (!setup->Write(path.toStdString(), why))
  {
    if (error)
      *error = QString::fromStdString(why);
    return false;
  }
  this->statusBar()->showMessage("saved " + path, 4000);
  return true;
}

bool CityWindow::OpenSetup(const QString& path, QString* error)
{
  const std::string file = path.toStdString();
  auto fail = [&](const std::string& why) {
    if (error)
      *error = QString::fromStdString(why);
    return false;
  };
  if (this->FileName.isEmpty() || !this->Reader)
    return fail("no city open");
  vtkNew<vtkCityViewSetup> setup;
  std::string why;
  if (!setup->Read(file, why))
    return fail(why);
  const vtkCityViewSetup::Settings& s = setup->GetSettings();
  for (int k = 0; k < 3; ++k)
  {
    if (s.Zones[k] != std::floor(s.Zones[k]) || s.Zones[k] < this->Zone[k]->minimum() ||
      s.Zones[k] > this->Zone[k]->maximum())
      return fail(file + ": key 'zones': the panel holds whole metres up to 1000");
    if (s.RankZones[k] > this->RankZone[k]->maximum())
      return fail(file + ": key 'rank_zones': the panel holds at most 100000 buildings a zone");
  }
  vtkPolyData* city = this->Triangles->GetOutput();
  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  std::vector<std::string> foci = s.FocusIds;
  for (const std::string& id : s.FocusIds)
    if (!ids || ids->LookupValue(id) < 0)
      return fail(file + ": key 'focus.ids': no building '" + id + "' in this city");
  for (const std::string& id : s.Landmarks)
    if (!ids || ids->LookupValue(id) < 0)
      return fail(file + ": key 'landmarks': no building '" + id + "' in this city");
  for (const std::string& text : s.FocusWhere)
  {
    vtkNew<vtkBuildingQuery> query;
    std::vector<int> buildings;
    if (!query->SetQuery(text, why) ||
      !query->Match(
        city->GetFieldData(), static_cast<int>(ids ? ids->GetNumberOfValues() : 0), buildings, why))
      return fail(file + ": key 'focus.where': " + text + ": " + why);
    for (int b : buildings)
      if (std::find(foci.begin(), foci.end(), ids->GetValue(b)) == foci.end())
        foci.push_back(ids->GetValue(b));
  }
  if (foci.size() + s.FocusPoints.size() >
    static_cast<std::size_t>(vtkFocusStyleWeights::MaximumFocusPoints))
    return fail(file + ": key 'focus': more than " +
      std::to_string(vtkFocusStyleWeights::MaximumFocusPoints) + " foci");

  // Valid: the panel takes the values (each change re-applies), then the foci and the camera.
  this->Animation.stop();
  this->Metric->setCurrentIndex(s.Metric);
  this->Composition->setCurrentIndex(s.Composition);
  this->MultiFocus->setCurrentIndex(s.MultiFocus);
  // From d2 down: each value is below those set before, so the sliders' pushes
  // (d0 < d1 < d2) reach only sliders set afterwards.
  for (int k = 2; k >= 0; --k)
    this->Zone[k]->setValue(static_cast<int>(s.Zones[k]));
  for (int k = 0; k < 3; ++k)
    this->RankZone[k]->setValue(s.RankZones[k]);
  this->Landmarks->clear();
  for (const std::string& id : s.Landmarks)
    this->Landmarks->addItem(QString::fromStdString(id));
  const double* origin = this->Reader->GetLocalOrigin();
  vtkFocusStyleWeights* w = this->View->GetWeights();
  w->RemoveAllFocusPoints();
  w->RemoveAllFocusBuildings();
  for (const auto& id : foci)
    w->AddFocusBuilding(id);
  for (const auto& p : s.FocusPoints)
    w->AddFocusPoint(p[0] - origin[0], p[1] - origin[1], p.size() > 2 ? p[2] - origin[2] : 0.0);
  if (foci.empty() && s.FocusPoints.empty())
  {
    double b[6];
    city->GetBounds(b);
    w->AddFocusPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), b[4]);
  }
  if (s.View.Valid)
  {
    vtkCamera* c = this->Renderer->GetActiveCamera();
    c->SetPosition(s.View.Position[0] - origin[0], s.View.Position[1] - origin[1],
      s.View.Position[2] - origin[2]);
    c->SetFocalPoint(s.View.FocalPoint[0] - origin[0], s.View.FocalPoint[1] - origin[1],
      s.View.FocalPoint[2] - origin[2]);
    c->SetViewUp(s.View.ViewUp);
    c->SetViewAngle(s.View.ViewAngle);
    this->Renderer->ResetCameraClippingRange();
  }
  this->ApplySettings();
  this->UpdateFocusLabel();
  this->statusBar()->showMessage("opened " + path, 4000);
  return true;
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
  if (t >= 1.0)
    this->Animation.stop();
  this->Render();
}

void CityWindow::Render()
{
  this->RenderWindow->Render();
  this->Widget->update();
}
