// SPDX-License-Identifier: BSD-3-Clause
// Colouring of both views: surface types, photographs, or thematic rasters
// (loaded, or the solar exposure computed off the GUI thread), their colour
// map, the legends and the legend's range. Works on an AppView; the window
// gives it the Colouring panel's widgets.
#ifndef ThematicController_h
#define ThematicController_h

#include "AppEnums.h"

#include "vtkActor.h"
#include "vtkFacadeRasters.h"
#include "vtkNew.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkWeakPointer.h"

#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <string>
#include <vector>

struct AppView;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QWidget;
class vtkTable;

class ThematicController : public QObject
{
  Q_OBJECT
public:
  using Coloring = AppEnums::Coloring;
  ThematicController(AppView& view, QObject* parent = nullptr);
  ~ThematicController() override;

  /** The Colouring panel's widgets (any may be null); they follow the state set here. */
  struct Widgets
  {
    QComboBox* OverviewColoring = nullptr;
    QComboBox* DetailColoring = nullptr;
    QComboBox* ColorMap = nullptr;
    QCheckBox* RangeAuto = nullptr;
    QDoubleSpinBox* RangeMinimum = nullptr;
    QDoubleSpinBox* RangeMaximum = nullptr;
  };
  /**
   * Puts the thematic actor into the detail view (where the actors' order
   * wants it), keeps `widgets` in step, and parents the solar progress
   * dialog to `dialogParent`.
   */
  void Attach(const Widgets& widgets, QWidget* dialogParent);
  /** Whether objects are hidden or isolated (then the atlas, which covers the whole building, is
   * not shown). */
  std::function<bool()> ObjectsFiltered = []() { return false; };

  void SetColoring(Coloring overview, Coloring detail);
  Coloring GetOverviewColoring() const { return this->OverviewColoring; }
  Coloring GetDetailColoring() const { return this->DetailColoring; }
  bool LoadRasters(const QString& indexFile);
  /**
   * The shown building's solar exposure on a worker thread, with a progress
   * dialog whose Cancel stops it; the GUI keeps its event loop meanwhile.
   * False when cancelled (GetSolarCancelled()) or failed; the rasters,
   * legend and colouring shown before then stay.
   */
  bool ComputeSolar(double resolution);
  bool GetSolarCancelled() const { return this->SolarCancelled; }
  void SetColorMap(const std::string& name);
  const std::string& GetColorMap() const { return this->ColorMap; }

  void SetThematicRange(double minimum, double maximum);
  void SetThematicRangeAuto();
  bool IsThematicRangeAuto() const { return this->RangeAuto; }
  void GetThematicRange(double range[2]) const;
  /** The user's range (kept in the settings even while automatic). */
  const double* GetUserRange() const { return this->RangeUser; }

  /** "  value 123.4 kWh/m²/yr" for local point p where thematic colours are shown, else empty. */
  QString ThematicValueText(const double p[3]) const;
  /** The photographs' actors for the building shown now (after a selection or object change). */
  void BuildDetailPhotos();
  /** The detail atlas's visibility, unless objects are hidden or isolated. */
  void ShowThematicAtlas();

  vtkScalarBarActor* GetOverviewLegend() { return this->OverviewLegend; }
  vtkScalarBarActor* GetDetailLegend() { return this->DetailLegend; }
  vtkActor* GetThematicActor() { return this->ThematicActor; }

  // Public for MainWindow::OpenFile, which resets them on a new file.
  /** The shown rasters: computed here, or a raster reader's (LoadRasters). */
  vtkSmartPointer<vtkFacadeRasters> Rasters = vtkSmartPointer<vtkFacadeRasters>::New();
  bool HaveRasters = false;
  std::map<std::string, vtkSmartPointer<vtkTexture>> PhotoTextures; // by file, this file's

private:
  /**
   * Solar exposure is of one building: on showing another, its own (kept
   * from before, else computed where a view is thematic) or none, so that
   * the legend and its range never say another building's values.
   */
  void FollowBuilding();
  void BuildDetailThematic();
  void ShowThematicRange();

  AppView& V;
  Widgets W;
  QWidget* DialogParent = nullptr;
  QString RasterTitle;
  // What a raster value of 1 stands for in the legend's units (the solar
  // computation's normalisation, kWh/m² a year); 1 for rasters given in [0, 1].
  double RasterScale = 1.0;
  std::string ColorMap = "viridis";
  Coloring OverviewColoring = AppEnums::SurfaceColors, DetailColoring = AppEnums::SurfaceColors;
  bool RangeAuto = true;
  double RangeUser[2] = { 0.0, 1.0 };
  bool SolarCancelled = false;
  bool SolarRunning = false;
  // The shown rasters are solar exposures, one building's at a time (not loaded ones).
  bool SolarData = false;
  int SolarBuilding = -1; // whose exposure Rasters hold
  double SolarResolution = 1.0;
  struct Solar
  {
    vtkSmartPointer<vtkFacadeRasters> Rasters;
    double Maximum = 0.0;
  };
  std::map<int, Solar> SolarByBuilding;  // of the open file
  vtkWeakPointer<vtkTable> SolarFacades; // the façade table they are of: another file's are dropped
  std::vector<vtkSmartPointer<vtkActor>> PhotoActors;
  vtkNew<vtkActor> ThematicActor;
  vtkNew<vtkScalarBarActor> DetailLegend;
  vtkNew<vtkScalarBarActor> OverviewLegend;
};

#endif
