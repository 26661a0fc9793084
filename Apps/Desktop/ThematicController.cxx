// SPDX-License-Identifier: BSD-3-Clause
#include "ThematicController.h"

#include "AppCells.h"
#include "AppView.h"
#include "SolarJob.h"

#include "vtkCellData.h"
#include "vtkFacadeAtlas.h"
#include "vtkFacadeRasterReader.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkPointData.h"
#include "vtkProperty.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkThematicColorMap.h"
#include "vtkUrbanLensImageReader.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileInfo>
#include <QProgressDialog>
#include <QSignalBlocker>

#include <algorithm>
#include <cmath>

ThematicController::ThematicController(AppView& view, QObject* parent)
  : QObject(parent)
  , V(view)
{
  for (vtkScalarBarActor* bar :
    { this->DetailLegend.GetPointer(), this->OverviewLegend.GetPointer() })
  {
    bar->SetVisibility(false);
    bar->SetNumberOfLabels(5);
    bar->SetMaximumWidthInPixels(110);
    bar->SetTextPositionToSucceedScalarBar();
    bar->SetBarRatio(0.3);
    bar->UnconstrainedFontSizeOn();
    bar->GetLabelTextProperty()->SetFontSize(12);
    bar->GetTitleTextProperty()->SetFontSize(12);
    bar->SetMaximumHeightInPixels(300);
    bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    // Upright, unshadowed numbers a few pixels off the bar: VTK's italic
    // shadowed ones leaned into it.
    for (vtkTextProperty* text : { bar->GetLabelTextProperty(), bar->GetTitleTextProperty() })
    {
      text->ItalicOff();
      text->ShadowOff();
    }
    bar->SetTextPad(4);
    // Each legend has a strip of its own (MainWindow's LayoutOverview,
    // LayoutDetail): the bar fills it.
    bar->SetPosition(0.08, 0.06);
    bar->SetWidth(0.84);
    bar->SetHeight(0.88);
  }
  this->ThematicActor->SetVisibility(false);
}

ThematicController::~ThematicController() = default;

void ThematicController::Attach(const Widgets& widgets, QWidget* dialogParent)
{
  this->W = widgets;
  this->DialogParent = dialogParent;
  this->V.DetailRenderer->AddActor(this->ThematicActor);
}

void ThematicController::FollowBuilding()
{
  vtkTable* facades = this->V.Extractor ? this->V.Extractor->GetFacadeTable() : nullptr;
  if (this->SolarFacades != facades)
  {
    // Another file (the window has dropped its rasters).
    this->SolarByBuilding.clear();
    this->SolarData = false;
    this->SolarBuilding = -1;
    this->SolarFacades = facades;
  }
  if (!this->SolarData || this->SolarBuilding == this->V.Building || this->V.Building < 0 ||
    this->SolarRunning)
    return;
  const auto kept = this->SolarByBuilding.find(this->V.Building);
  if (kept != this->SolarByBuilding.end())
  {
    this->Rasters = kept->second.Rasters;
    this->RasterScale = kept->second.Maximum > 0 ? kept->second.Maximum : 1.0;
    this->HaveRasters = true;
    this->SolarBuilding = this->V.Building;
    return;
  }
  const bool thematic = this->OverviewColoring == AppEnums::ThematicColors ||
    this->DetailColoring == AppEnums::ThematicColors;
  if (thematic && this->ComputeSolar(this->SolarResolution))
    return;
  // Not computed for this building (or cancelled): no thematic data shown for it.
  this->Rasters = vtkSmartPointer<vtkFacadeRasters>::New();
  this->HaveRasters = false;
  this->RasterScale = 1.0;
  this->SolarBuilding = this->V.Building;
}

void ThematicController::SetColoring(Coloring overview, Coloring detail)
{
  this->FollowBuilding();
  if (!this->HaveRasters)
  {
    if (overview == AppEnums::ThematicColors || detail == AppEnums::ThematicColors)
      this->V.ShowMessage(
        "thematic colours need data: load rasters or compute the solar exposure first", 8000);
    overview = overview == AppEnums::ThematicColors ? AppEnums::SurfaceColors : overview;
    detail = detail == AppEnums::ThematicColors ? AppEnums::SurfaceColors : detail;
  }
  this->OverviewColoring = overview;
  this->DetailColoring = detail;
  if (this->W.OverviewColoring)
    this->W.OverviewColoring->setCurrentIndex(overview);
  if (this->W.DetailColoring)
    this->W.DetailColoring->setCurrentIndex(detail);
  double range[2];
  this->GetThematicRange(range);
  vtkSmartPointer<vtkLookupTable> lut;
  lut.TakeReference(vtkThematicColorMap::NewLookupTable(this->ColorMap, range[0], range[1]));
  this->ShowThematicRange();

  // Overview: the pass's own mappings.
  vtkPanoramaPass* pass = this->V.Pass;
  pass->SetUseTextures(overview == AppEnums::PhotoColors);
  if (overview == AppEnums::ThematicColors)
  {
    std::vector<float> layers, frames;
    int w, h, n;
    this->Rasters->BuildTextures(
      this->V.Navigation->GetRig(), this->V.Extractor->GetFacadeTable(), layers, w, h, n, frames);
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(this->ColorMap, table);
    pass->SetColorTable(table);
    // The rasters hold legend values / RasterScale.
    pass->SetThematicRange(range[0] / this->RasterScale, range[1] / this->RasterScale);
    pass->SetThematic(w, h, n, layers, frames);
  }
  else
  {
    pass->ClearThematic();
  }
  // Whole units where the values are large (kWh), two decimals in [0, 1].
  for (vtkScalarBarActor* bar :
    { this->DetailLegend.GetPointer(), this->OverviewLegend.GetPointer() })
    bar->SetLabelFormat(range[1] - range[0] >= 10 ? "%.0f" : "%.2f");
  this->OverviewLegend->SetLookupTable(lut);
  this->OverviewLegend->SetTitle(this->RasterTitle.toUtf8().constData());
  this->OverviewLegend->SetVisibility(overview == AppEnums::ThematicColors);

  // Detail view: photographs as textured actors (material colours on the
  // rest), thematic as an atlas texture.
  for (auto& a : this->PhotoActors)
    a->SetVisibility(detail == AppEnums::PhotoColors);
  if (detail == AppEnums::PhotoColors)
  {
    this->V.SelectedMapper->SelectColorArray("AppearanceColor");
    this->V.SelectedMapper->SetColorModeToDirectScalars();
  }
  else
  {
    this->V.SelectedMapper->SelectColorArray("SurfaceType");
    this->V.SelectedMapper->SetColorModeToMapScalars();
  }
  if (detail == AppEnums::ThematicColors)
    this->BuildDetailThematic();
  this->ShowThematicAtlas();
  this->DetailLegend->SetLookupTable(lut);
  this->DetailLegend->SetTitle(this->RasterTitle.toUtf8().constData());
  this->DetailLegend->SetVisibility(detail == AppEnums::ThematicColors);
  if (this->V.Building >= 0)
  {
    this->V.OverviewWindow->Render();
    this->V.DetailWindow->Render();
  }
}

bool ThematicController::LoadRasters(const QString& indexFile)
{
  if (this->V.Building < 0)
    return this->V.Report(indexFile + ": open a city model before its rasters");
  vtkNew<vtkFacadeRasterReader> reader;
  reader->SetFileName(indexFile.toStdString().c_str());
  reader->SetFacadesConnection(this->V.Extractor->GetOutputPort(1));
  AlgorithmError error(reader);
  // A failed read leaves the rasters and colouring shown before.
  if (!reader->UpdatePiece(0, 1, 0))
    return this->V.Report(error.Text("cannot read the raster index"));
  this->Rasters = reader->GetRasters();
  this->HaveRasters = true;
  this->SolarData = false; // the file's rasters, whichever building is shown
  this->SolarByBuilding.clear();
  this->RasterTitle = QFileInfo(indexFile).completeBaseName();
  this->RasterScale = 1.0;
  return true;
}

bool ThematicController::ComputeSolar(double resolution)
{
  if (this->V.Building < 0)
  {
    this->V.ShowMessage("solar exposure: open a file first", 5000);
    return false;
  }
  if (this->SolarRunning)
    return false; // one at a time: the dialog is window-modal, this is a call from code
  SolarJob job(this->V.Triangulator->GetOutput(), this->V.Extractor->GetFacadeTable(),
    this->V.Building, resolution);
  // A progress dialog with Cancel, live because the GUI thread only waits
  // in its event loop. The result is applied only after a complete run,
  // so a cancel leaves the rasters and colouring shown before.
  QProgressDialog progress(
    "Computing the solar exposure...", "Cancel", 0, 1000, this->DialogParent);
  progress.setObjectName("SolarProgress");
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(0);
  progress.setAutoReset(false);
  progress.setAutoClose(false);
  progress.setValue(0);
  QEventLoop wait;
  connect(&job, &SolarJob::Progress, &progress,
    [&progress](double fraction) { progress.setValue(static_cast<int>(1000 * fraction)); });
  connect(&progress, &QProgressDialog::canceled, &job, &SolarJob::Cancel);
  connect(&job, &SolarJob::Finished, &wait, &QEventLoop::quit);
  this->V.ShowMessage("computing the solar exposure...", 0);
  QApplication::setOverrideCursor(Qt::WaitCursor);
  this->SolarRunning = true;
  job.Start();
  wait.exec();
  this->SolarRunning = false;
  QApplication::restoreOverrideCursor();
  progress.close();
  this->SolarCancelled = job.Cancelled();
  if (this->SolarCancelled)
  {
    this->V.ShowMessage("solar exposure cancelled: the colouring shown before stays", 5000);
    return false;
  }
  if (!job.Succeeded())
    return this->V.Report(job.Error());
  vtkSolarExposure* solar = job.GetSolar();
  // A new object: the one shown before may be another building's, kept.
  vtkNew<vtkFacadeRasters> rasters;
  for (vtkIdType r = 0; r < this->V.Extractor->GetFacadeTable()->GetNumberOfRows(); ++r)
    if (const auto* raster = solar->GetRasters()->GetRasterOfFacade(r))
      rasters->SetRaster(r, *raster);
  this->Rasters = rasters;
  this->HaveRasters = true;
  // The legend in absolute units: the rasters hold the value / the maximum.
  this->RasterTitle = QString::fromUtf8("kWh/m\u00b2/yr");
  this->RasterScale = solar->GetMaximum() > 0 ? solar->GetMaximum() : 1.0;
  vtkTable* facades = this->V.Extractor->GetFacadeTable();
  if (this->SolarFacades != facades || !this->SolarData)
    this->SolarByBuilding.clear();
  this->SolarFacades = facades;
  this->SolarData = true;
  this->SolarBuilding = this->V.Building;
  this->SolarResolution = resolution;
  this->SolarByBuilding[this->V.Building] = { this->Rasters, solar->GetMaximum() };
  this->V.ShowMessage(
    QString("solar exposure: up to %1 kWh/m² a year").arg(solar->GetMaximum(), 0, 'f', 0), 5000);
  return true;
}

void ThematicController::SetColorMap(const std::string& name)
{
  unsigned char table[1024];
  if (!vtkThematicColorMap::GetTable(name, table))
    return;
  this->ColorMap = name;
  if (this->W.ColorMap)
    this->W.ColorMap->setCurrentText(QString::fromStdString(name));
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

void ThematicController::BuildDetailPhotos()
{
  for (auto& a : this->PhotoActors)
    this->V.DetailRenderer->RemoveActor(a);
  this->PhotoActors.clear();
  vtkPolyData* building = this->V.SelectedMapper->GetInput();
  auto* files = vtkStringArray::SafeDownCast(
    this->V.Reader->GetOutput()->GetFieldData()->GetAbstractArray("TextureFiles"));
  if (!building || !files || !building->GetPointData()->GetTCoords())
    return;
  for (vtkIdType t = 0; t < files->GetNumberOfValues(); ++t)
  {
    vtkSmartPointer<vtkPolyData> part =
      AppCells::CellsWith(building, "TextureIndex", static_cast<int>(t), false);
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
    actor->SetVisibility(this->DetailColoring == AppEnums::PhotoColors);
    this->V.DetailRenderer->AddActor(actor);
    this->PhotoActors.push_back(actor);
  }
}

void ThematicController::BuildDetailThematic()
{
  // The building's façades, each mapped onto its tile of one atlas image.
  vtkNew<vtkFacadeAtlas> mapping;
  mapping->SetInputData(this->V.Extractor->GetOutput(0));
  mapping->SetFacadeTable(this->V.Extractor->GetFacadeTable());
  mapping->SetRasters(this->Rasters);
  mapping->SetBuildingIndex(this->V.Building);
  mapping->SetColorMap(this->ColorMap.c_str());
  double range[2];
  this->GetThematicRange(range);
  mapping->SetValueRange(range[0] / this->RasterScale, range[1] / this->RasterScale);
  mapping->Update();
  vtkNew<vtkTexture> texture;
  texture->SetInputData(mapping->GetAtlas());
  texture->InterpolateOff();
  vtkNew<vtkPolyDataMapper> m;
  m->SetInputData(mapping->GetOutput());
  m->SetResolveCoincidentTopologyToPolygonOffset();
  m->SetRelativeCoincidentTopologyPolygonOffsetParameters(-1, -1);
  this->ThematicActor->SetMapper(m);
  this->ThematicActor->SetTexture(texture);
  this->ThematicActor->GetProperty()->SetLighting(false);
  this->ThematicActor->PickableOff();
}

void ThematicController::ShowThematicAtlas()
{
  // The atlas covers the whole building: not while objects are hidden or isolated.
  this->ThematicActor->SetVisibility(
    this->DetailColoring == AppEnums::ThematicColors && !this->ObjectsFiltered());
}

void ThematicController::SetThematicRange(double minimum, double maximum)
{
  this->RangeAuto = false;
  this->RangeUser[0] = minimum;
  // An empty or inverted range would divide by zero in the mappings.
  this->RangeUser[1] =
    maximum > minimum ? maximum : minimum + 1e-6 * std::max(1.0, std::fabs(minimum));
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

void ThematicController::SetThematicRangeAuto()
{
  this->RangeAuto = true;
  this->SetColoring(this->OverviewColoring, this->DetailColoring);
}

void ThematicController::GetThematicRange(double range[2]) const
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

void ThematicController::ShowThematicRange()
{
  if (!this->W.RangeAuto || !this->W.RangeMinimum || !this->W.RangeMaximum)
    return;
  double range[2];
  this->GetThematicRange(range);
  const QSignalBlocker a(this->W.RangeAuto), b(this->W.RangeMinimum), c(this->W.RangeMaximum);
  this->W.RangeAuto->setChecked(this->RangeAuto);
  this->W.RangeMinimum->setEnabled(!this->RangeAuto);
  this->W.RangeMaximum->setEnabled(!this->RangeAuto);
  this->W.RangeMinimum->setValue(range[0]);
  this->W.RangeMaximum->setValue(range[1]);
}

QString ThematicController::ThematicValueText(const double p[3]) const
{
  if (!this->HaveRasters || this->V.Building < 0)
    return QString();
  float v;
  if (this->Rasters->ValueAt(this->V.Extractor->GetFacadeTable(), this->V.Building, p, v) < 0)
    return QString();
  if (std::isnan(v))
    return "  value: no data";
  // One decimal more than the legend's labels.
  const double value = v * this->RasterScale;
  return QString("  value %1 %2")
    .arg(value, 0, 'f', this->RasterScale >= 10 ? 1 : 3)
    .arg(this->RasterTitle);
}
