// SPDX-License-Identifier: BSD-3-Clause
// The city window's semantic foci and focus setups (vtkBuildingQuery, vtkCityViewSetup).
#include "CityWindow.h"
#include "QVTKOpenGLNativeWidget.h"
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
  s.ImportanceLOD = this->ImportanceLod->isChecked();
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
  this->ImportanceLod->setChecked(s.ImportanceLOD);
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
