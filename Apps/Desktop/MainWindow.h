// SPDX-License-Identifier: BSD-3-Clause
// The UrbanLens desktop window: a 3D perspective detail view and the
// panorama overview of the selected building, linked both ways. Widgets and
// wiring only: each feature is a controller (measurements, thematic and
// solar, object tree and identify, flights/history/bookmarks, menus) over
// the shared AppView, and the algorithms live in the UrbanLens modules.
// MainWindow.cxx builds and opens, MainWindowViews.cxx sets up the two views
// and their mouse, MainWindowPanels.cxx the docks and the menus' wiring.
#ifndef MainWindow_h
#define MainWindow_h

#include "AppEnums.h"
#include "AppView.h"
#include "FlightController.h"
#include "MeasurementController.h"
#include "MenuController.h"
#include "ObjectController.h"
#include "ReadoutLabel.h"
#include "ThematicController.h"

#include "vtkCellPicker.h"
#include "vtkCitySession.h"
#include "vtkImageData.h"
#include "vtkMCOPCameraRig.h"
#include "vtkPanoramaLayoutOverlay.h"
#include "vtkPanoramaStylization.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"

#include <QMainWindow>

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QListWidget;
class QLabel;
class QProgressBar;
class QTreeWidget;
class QSpinBox;
class QDoubleSpinBox;
class QVTKOpenGLNativeWidget;
class ErrorReporter;
class ReadingLog;
class IdentifyPanel;
class CityWindow;
class OverviewStyle;
class vtkActor2D;
class vtkTable;
class vtkTextActor;

class MainWindow
  : public QMainWindow
  , public AppEnums
  , protected AppView
{
  Q_OBJECT
public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /** The overview's layout (vtkMCOPCameraRig::Rows or Strip), rebuilt at once when a building is
   * shown. */
  void SetPanoramaLayout(vtkMCOPCameraRig::Layouts layout);

  /** Zooms the overview so that one row of façades fills its height, centred on panorama pixel (px,
   * py). */
  void ZoomToRow(double px, double py);

  /**
   * Opens a CityGML or CityJSON file (the CLI's reader choice), showing
   * `building` (a gml:id; empty: the first building with walls). False on
   * failure, reported through GetErrorReporter(); the file shown before
   * then stays loaded and usable.
   */
  bool OpenFile(const QString& file, const QString& building = QString());
  /** The reader settings of the CLI: LoD (-1: highest) and a CRS overriding the file's. */
  void SetReaderOptions(int lod, const QString& crs);
  const QString& GetFileName() const { return this->FileName; }
  ErrorReporter* GetErrorReporter() { return this->Errors; }
  /** What reading the open file left out: the status bar's count, View > Reading messages. */
  ReadingLog* GetReadingLog() { return this->Reading; }
  /** The File > Open Recent entries, newest first. */
  QStringList GetRecentFiles() const;
  ///@{
  /**
   * The Objects panel: the shown building's tree (building › parts ›
   * surfaces › openings, vtkCityObjectTree). Selecting a node highlights
   * its surfaces in the detail view and shows a surface in the Identify
   * panel; Hide leaves its surfaces out of the detail view, Isolate shows
   * only them (no neighbours), Show all undoes both. Node numbers are the
   * tree's (GetObjects()->GetNodes()).
   */
  QTreeWidget* GetObjectTree() { return this->ObjectTree; }
  vtkCityObjectTree* GetObjects() { return this->Tree->GetObjects(); }
  bool SelectObject(int node) { return this->Tree->SelectObject(node); }
  void HideObject(int node) { this->Tree->HideObject(node); }
  void IsolateObject(int node) { this->Tree->IsolateObject(node); }
  void ShowAllObjects() { this->Tree->ShowAllObjects(); }
  /** The selected building's triangles drawn in the detail view now. */
  vtkPolyData* GetDetailBuilding() { return this->SelectedMapper->GetInput(); }
  vtkActor* GetHighlightActor() { return this->Tree->GetHighlightActor(); }
  vtkActor* GetNeighbourActor() { return this->NeighbourActor; }
  ///@}

  /** The status bar's permanent readout (coordinates, ids under the mouse), elided in the middle.
   */
  ReadoutLabel* GetReadout() { return this->Status; }
  QAction* GetModeAction(Mode mode) { return this->Menus->GetModeAction(mode); }
  /** Where the bookmarks of the open file live: FILE.bookmarks.json. */
  QString BookmarkFile() const;
  bool SelectBuilding(int index);
  /** Opens the city mode on this file, the building shown here as its focus. */
  CityWindow* ShowCityView();
  /** The façade extractor's building table of the open file. */
  vtkTable* GetBuildingTable();
  void SetMode(Mode mode);
  Mode GetMode() const { return this->CurrentMode; }

  ///@{
  /** Bookmarks: the start view is added on opening a file as "start". */
  void AddBookmark(const std::string& name) { this->Flights->AddBookmark(name); }
  bool GoToBookmark(const std::string& name, bool animate = true)
  {
    return this->Flights->GoToBookmark(name, animate);
  }
  bool SaveBookmarks(const QString& file) { return this->Flights->SaveBookmarks(file); }
  bool LoadBookmarks(const QString& file) { return this->Flights->LoadBookmarks(file); }
  vtkBookmarkStore* GetBookmarks() { return this->Flights->GetBookmarks(); }
  ///@}

  /**
   * Shows the surface under local point p in the Identify panel (cleared
   * where none); where surfaces coincide there, one of building `preferred`'s.
   */
  void Identify(const double p[3], int preferred = -1) { this->Tree->Identify(p, preferred); }
  IdentifyPanel* GetIdentifyPanel() { return this->Identification; }

  ///@{
  /**
   * Camera habits of the detail view: the selected building framed from an
   * azimuth (degrees counter-clockwise from east: 90 from the north) and
   * elevation (90: the top view), framed from the current direction, and
   * the projection.
   */
  void ViewFrom(double azimuth, double elevation);
  void ZoomToFit();
  void SetParallelProjection(bool parallel);
  ///@}

  /**
   * Neighbours made transparent in the detail view because they stand
   * between the detail camera and the façade it flies to (translucent) or
   * hovers over in HoverCam (left out), or hide part of the building after
   * any other camera move that ends on it: the start view, zoom-fit, a
   * standard view, a sketched flight, a bookmark or history step
   * (translucent); building indices, ascending. The status bar says so
   * while there are some. Cleared when the user moves the detail camera
   * himself or changes mode.
   */
  const std::vector<int>& GetSeeThroughNeighbours() const { return this->Flights->GetSeeThrough(); }
  /** Whether those neighbours are drawn (translucent) rather than left out. */
  bool AreSeeThroughNeighboursDrawn() const
  {
    return this->Flights->AreSeeThroughNeighboursDrawn();
  }
  /** Opacity of those neighbours (default 0.15; 0 hides them). */
  void SetSeeThroughOpacity(double opacity) { this->Flights->SetSeeThroughOpacity(opacity); }

  ///@{
  /** HoverCam: share of the view's height the façade fills (0.05 to 1, default 2/3), kept in
   * QSettings. */
  void SetHoverCamFill(double fill);
  double GetHoverCamFill() const { return this->Navigation->GetHoverCamFill(); }
  ///@}

  ///@{
  /**
   * View history of the detail camera (Alt+Left / Alt+Right, View menu and
   * toolbar): one entry per completed flight, standard view or zoom-fit.
   */
  bool StepHistory(bool back) { return this->Flights->StepHistory(back); }
  bool GoBack() { return this->StepHistory(true); }
  bool GoForward() { return this->StepHistory(false); }
  vtkViewHistory* GetHistory() { return this->Flights->GetHistory(); }
  QAction* GetBackAction() { return this->Menus->GetBackAction(); }
  QAction* GetForwardAction() { return this->Menus->GetForwardAction(); }
  ///@}

  /** Render both views now. */
  void RenderAll();

  // For tests and automation.
  QVTKOpenGLNativeWidget* GetDetailWidget() { return this->DetailWidget; }
  QVTKOpenGLNativeWidget* GetOverviewWidget() { return this->OverviewWidget; }
  vtkRenderer* GetDetailRenderer() { return this->DetailRenderer; }
  vtkPanoramaPass* GetPanoramaPass() { return this->Pass; }
  /** The thematic legends (tests read their range and title). */
  vtkScalarBarActor* GetOverviewLegend() { return this->Thematic->GetOverviewLegend(); }
  vtkScalarBarActor* GetDetailLegend() { return this->Thematic->GetDetailLegend(); }
  /** The detail view's thematic façades (textured with the atlas). */
  vtkActor* GetDetailThematicActor() { return this->Thematic->GetThematicActor(); }
  vtkPanoramaNavigation* GetNavigation() { return this->Navigation; }
  /**
   * The overview's layout marks (vtkPanoramaLayoutOverlay): a tick at every
   * façade boundary and each ring's label in the gaps between the rows,
   * placed before every overview frame; façade numbers while on (the View
   * menu, kept in QSettings; default off).
   */
  void SetFacadeNumbers(bool on);
  bool GetFacadeNumbers() const;
  vtkPanoramaLayoutOverlay* GetLayoutOverlay() { return this->LayoutOverlay; }
  /** The ticks as last placed: line cells, points in the overview's display pixels. */
  vtkPolyData* GetLayoutTicks() { return this->LayoutTicks; }
  /** The labels shown in the last overview frame (ring labels, façade numbers). */
  std::vector<vtkTextActor*> GetLayoutLabels() const;
  /** The hint shown on the empty overview (before a file is open). */
  vtkTextActor* GetOverviewHint() { return this->OverviewHint; }
  /** The overview's stylization (vtkPanoramaStylization::None, Edges or XDoG; the View menu), kept
   * in QSettings. */
  void SetOverviewStylization(vtkPanoramaStylization::Styles style);
  vtkPanoramaStylization::Styles GetOverviewStylization() const;
  bool IsAnimating() const { return this->Flights->IsAnimating(); }
  const std::vector<double>& GetDistances() const { return this->Measures->GetDistances(); }
  const std::vector<double>& GetAreas() const { return this->Measures->GetAreas(); }
  /** Removes every measurement from the list and both views. */
  void ClearMeasurements() { this->Measures->Clear(); }
  /** Removes measurement `index` (the list's row) from the list, both views and the export. */
  bool RemoveMeasurement(int index) { return this->Measures->Remove(index); }
  /** The measurements in the export's form (points in local coordinates), in the list's order. */
  const std::vector<vtkMeasurementWriter::Measurement>& GetMeasurements() const
  {
    return this->Measures->GetMeasurements();
  }
  QListWidget* GetMeasurementList() { return this->MeasurementList; }
  /** The measurements' lines in the detail view (distances, areas' outlines). */
  vtkPolyData* GetMeasurementLines() { return this->Measures->GetLines(); }
  ///@{
  /**
   * Measuring clicks snap to the nearest vertex (else edge) of the clicked
   * polygon within this many screen pixels (0: off; default 8), kept in QSettings.
   */
  void SetSnapPixels(int pixels);
  int GetSnapPixels() const;
  ///@}
  ///@{
  /**
   * The value labels of measurement `index`, drawn just above its middle
   * (LabelOffset pixels): in the detail view and on the overview (nullptr
   * there if the panorama does not show it).
   */
  vtkTextActor* GetDetailLabel(int index) { return this->Measures->GetDetailLabel(index); }
  static constexpr int LabelOffset = MeasurementController::LabelOffset;
  /** Width in screen pixels of the overview's legend strip (while the legend is shown). */
  static constexpr int OverviewLegendWidth = 120;
  /** Width in screen pixels of the detail view's legend strip (while the detail view is thematic).
   */
  static constexpr int DetailLegendWidth = 120;
  /** The detail view's legend strip renderer (tests read its viewport). */
  vtkRenderer* GetDetailLegendRenderer() { return this->DetailLegendRenderer; }
  vtkTextActor* GetOverviewLabel(int index) { return this->Measures->GetOverviewLabel(index); }
  ///@}
  /** The measurement list as CSV or GeoJSON (by the extension: .csv, else GeoJSON) in CRS
   * coordinates. */
  bool ExportMeasurements(const QString& file);
  /** Widget coordinates (Qt, top-left origin) of a panorama pixel in the overview. */
  QPoint OverviewPointOf(double px, double py) const;

  /** Each view has its own mapping (e.g. thematic overview, photographs in the detail view). */
  void SetColoring(Coloring overview, Coloring detail)
  {
    this->Thematic->SetColoring(overview, detail);
  }
  bool LoadRasters(const QString& indexFile) { return this->Thematic->LoadRasters(indexFile); }
  /**
   * Computes the selected building's solar exposure off the GUI thread
   * with a progress dialog whose Cancel stops it (false then,
   * GetSolarCancelled() true, and the rasters, legend and colouring shown
   * before stay as they were).
   */
  bool ComputeSolar(double resolution = 1.0) { return this->Thematic->ComputeSolar(resolution); }
  bool GetSolarCancelled() const { return this->Thematic->GetSolarCancelled(); }
  void SetColorMap(const std::string& name) { this->Thematic->SetColorMap(name); }

  ///@{
  /**
   * The thematic legend's range in its units (e.g. kWh/m²/yr), used by the
   * legends of both views, the overview's colour mapping and the detail
   * view's atlas: set by the user (the Colouring panel, kept in QSettings)
   * or automatic, the range of the data (0 to the solar maximum, 0 to 1
   * for loaded rasters).
   */
  void SetThematicRange(double minimum, double maximum)
  {
    this->Thematic->SetThematicRange(minimum, maximum);
  }
  void SetThematicRangeAuto() { this->Thematic->SetThematicRangeAuto(); }
  bool IsThematicRangeAuto() const { return this->Thematic->IsThematicRangeAuto(); }
  /** The range in use now, in the legend's units. */
  void GetThematicRange(double range[2]) const { this->Thematic->GetThematicRange(range); }
  ///@}

  /** Restores the window layout and last settings (QSettings) and saves them on close; main() asks
   * for it, tests do not. */
  void RestoreLayout();

public slots:
  void OpenDialog();
  void ShowAbout();
  void SaveScreenshot();

protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;
  void closeEvent(QCloseEvent* e) override;

private:
  /** The two views' widgets, renderers, actors and mouse handling (MainWindowViews.cxx). */
  void BuildViews();
  /** The docks: buildings, measurements, identify, objects, panorama settings, colouring. */
  void BuildPanels();
  /** The menus and what each entry does (MainWindowPanels.cxx). */
  void BuildMenus();
  /** Reports `message` and returns false, for OpenFile's failure paths. */
  bool Fail(const QString& message);
  void RebuildPanorama();
  void UpdateFrustum();
  void ShowStatus(double px, double py);
  void DetailClick(int x, int y);
  void DetailHover(int x, int y);
  /** Metres that a screen pixel of the overview spans at panorama pixel (px, py). */
  double OverviewMetresPerPixel() const;
  /** The layout marks' ticks and labels for the overview's zoom and pan now (before each frame). */
  void PlaceLayoutMarks();
  /** The overview's renderers: the legend's strip (while shown) and the panorama's part beside it.
   */
  void LayoutOverview();
  /** The detail view's renderers: the legend's strip (while the detail view is thematic) and the
   * model's part beside it. */
  void LayoutDetail();
  /** Width over height of the model's part of the detail view. */
  double DetailAspect();
  void Maximise(ShownViews which);
  // Shows the busy indicator while `work` runs (GL work stays on this thread).
  template<typename F>
  void Busy(const QString& what, F work);

  // The features, each over this window's AppView (declared first: the
  // references below are into them).
  std::unique_ptr<MeasurementController> Measures;
  std::unique_ptr<ThematicController> Thematic;
  std::unique_ptr<ObjectController> Tree;
  std::unique_ptr<FlightController> Flights;
  MenuController* Menus = nullptr; // a child of this window, as its menus
  // The controllers' state under the names OpenFile uses, so that it reads
  // as before (issue 23's city session replaces it in parallel).
  bool& HavePoint;
  std::map<int, std::vector<MeasurementController::Shown>>& ShownElsewhere;
  vtkSmartPointer<vtkFacadeRasters>& Rasters;
  bool& HaveRasters;
  std::map<std::string, vtkSmartPointer<vtkTexture>>& PhotoTextures;
  vtkBookmarkStore* const Bookmarks;

  QVTKOpenGLNativeWidget* DetailWidget;
  QVTKOpenGLNativeWidget* OverviewWidget;
  QListWidget* BuildingList;
  QListWidget* MeasurementList;
  ReadoutLabel* Status;
  IdentifyPanel* Identification;
  ErrorReporter* Errors;
  ReadingLog* Reading = nullptr;
  QProgressBar* Progress;
  QSpinBox* SizeBox;
  QDoubleSpinBox* NearBox;
  QDoubleSpinBox* FarBox;
  QDoubleSpinBox* HoverFillBox;
  QSpinBox* SnapBox;
  QTreeWidget* ObjectTree;
  bool KeepLayout = false;
  int Lod = -1;
  QString Crs;
  vtkSmartPointer<vtkCitySession> Session; // the open file; Reader and Extractor are its

  vtkNew<vtkPolyDataMapper> OverviewMapper;
  vtkNew<vtkActor> OverviewActor;
  vtkNew<vtkImageData> GBuffers;
  vtkNew<vtkCellPicker> Picker;
  vtkSmartPointer<OverviewStyle> Style;
  CityWindow* City = nullptr;
  Mode CurrentMode = Navigate;
  std::vector<std::array<double, 2>> SketchPixels;
  vtkNew<vtkRenderer> OverviewLegendRenderer;
  vtkNew<vtkRenderer> DetailLegendRenderer;
  vtkNew<vtkPanoramaLayoutOverlay> LayoutOverlay;
  vtkNew<vtkPolyData> LayoutTicks;
  vtkNew<vtkActor2D> LayoutTickActor;
  std::vector<vtkSmartPointer<vtkTextActor>> LayoutLabels;
  vtkNew<vtkTextActor> OverviewHint;
};

#endif
