// SPDX-License-Identifier: BSD-3-Clause
// The city window's panel: its widgets, and the settings they make.
#include "CityWindow.h"
#include "QVTKOpenGLNativeWidget.h"
#include "ReadingLog.h"
#include "vtkActor.h"
#include "vtkBuildingQuery.h"
#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkCameraHabits.h"
#include "vtkCellData.h"
#include "vtkCellPicker.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityJSONBuildingReader.h"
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
  this->ShowLegend = new QCheckBox("zone legend", panel);
  this->ShowLegend->setChecked(true);
  form->addRow(this->ShowLegend);
  this->ImportanceLod = new QCheckBox("coarse buildings in the line zone (importance LoD)", panel);
  this->ImportanceLod->setObjectName("ImportanceLod");
  this->ImportanceLod->setToolTip("Buildings wholly in the line zone drawn from their LoD1, or a "
                                  "block from the footprint where the file has none");
  form->addRow(this->ImportanceLod);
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
  connect(this->ShowLegend, &QCheckBox::toggled, this, apply);
  connect(this->ImportanceLod, &QCheckBox::toggled, this, apply);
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

  // One quit for the whole process: Ctrl+Q closes every window (each saves
  // its settings as it closes), Ctrl+W this one.
  QMenu* fileMenu = this->menuBar()->addMenu("&File");
  fileMenu->addAction("&Close window", this, &QWidget::close, QKeySequence::Close);
  fileMenu->addAction(
    "&Quit", this, []() { QApplication::closeAllWindows(); }, QKeySequence::Quit);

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
  view->addAction(
    "&Reset camera", this, [this]() { this->ResetCamera(); }, QKeySequence("R"));
  // What reading left out, as the panorama window shows it (one piece of code).
  this->Reading = new ReadingLog(this);
  view->addAction(this->Reading->GetAction());
  view->addAction(
    "&Panorama of the selected building", this,
    [this]() {
      if (!this->Selected.empty())
        emit this->PanoramaRequested(this->FileName, QString::fromStdString(this->Selected));
    },
    QKeySequence("P"));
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
  // Metres mean nothing under the rank metric, buildings nothing under the others.
  const bool rank = this->Metric->currentIndex() == vtkFocusStyleWeights::BuildingRank;
  for (int k = 0; k < 3; ++k)
  {
    this->Zone[k]->setEnabled(!rank);
    this->RankZone[k]->setEnabled(rank);
  }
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
  this->View->SetImportanceLOD(this->ImportanceLod->isChecked());
  if (this->ShowLegend->isChecked())
    this->Legend->Install(this->RenderWindow); // rebuilt from the settings just made
  else
    this->Legend->Uninstall(this->RenderWindow);
  this->Render();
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
