// SPDX-License-Identifier: BSD-3-Clause
// The UrbanLens desktop window: a 3D perspective detail view and the
// panorama overview of the selected building, linked both ways. Widgets and
// wiring only: the algorithms live in the UrbanLens modules.
#ifndef MainWindow_h
#define MainWindow_h

#include "vtkCellPicker.h"
#include "vtkCityObjectTree.h"
#include "vtkCitySession.h" // vtkCitySessionReader
#include "vtkFacadeRasters.h"
#include "vtkLabelOcclusion.h"
#include "vtkMeasurementSnap.h"
#include "vtkMeasurementWriter.h"
#include "vtkNew.h"
#include "vtkPanoramaNavigation.h"
#include "vtkPolyData.h"
#include "vtkScalarBarActor.h"
#include "vtkSmartPointer.h"
#include "vtkViewHistory.h"
#include "vtkViewObstruction.h"

#include "Readout.h"

#include <QMainWindow>
#include <QTimer>

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

class QActionGroup;
class QAction;
class QCheckBox;
class QComboBox;
class ErrorReporter;
class QLabel;
class QProgressBar;
class QListWidget;
class QTreeWidget;
class QSpinBox;
class QDoubleSpinBox;
class QVTKOpenGLNativeWidget;
class vtkActor;
class vtkTextActor;
class vtkTexture;
class vtkCellPicker;
class vtkPolyData;
class vtkBookmarkStore;
class vtkCityGMLBuildingReader;
class vtkCityGMLTriangulator;
class vtkFacadeExtractor;
class vtkGenericOpenGLRenderWindow;
class vtkImageData;
class vtkMCOPCameraRig;
class vtkOpenGLRenderer;
class vtkPanoramaPass;
class vtkPanoramaLayoutOverlay;
class vtkActor2D;
class vtkPolyDataMapper;
class vtkRenderer;
class vtkTable;
class OverviewStyle;
class IdentifyPanel;
class CityWindow;

class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  enum Mode
  {
    Navigate, ///< click: fly to an orthogonal view
    HoverCam, ///< mouse move: the detail camera follows along the façades
    Sketch,   ///< drag: sketch a camera path, flown after release
    Measure   ///< two clicks: distance; shift-drag: area
  };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /** The overview's layout (vtkMCOPCameraRig::Rows or Strip), rebuilt at once when a building is
   * shown. */
  void SetPanoramaLayout(int layout);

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
  vtkCityObjectTree* GetObjects() { return this->Objects; }
  bool SelectObject(int node);
  void HideObject(int node);
  void IsolateObject(int node);
  void ShowAllObjects();
  /** The selected building's triangles drawn in the detail view now. */
  vtkPolyData* GetDetailBuilding();
  vtkActor* GetHighlightActor() { return this->HighlightActor; }
  vtkActor* GetNeighbourActor() { return this->NeighbourActor; }
  ///@}

  /** The status bar's permanent readout (coordinates, ids under the mouse). */
  QLabel* GetReadout() { return this->Status; }
  QAction* GetModeAction(Mode mode) { return this->ModeActions[mode]; }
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
  void AddBookmark(const std::string& name);
  bool GoToBookmark(const std::string& name, bool animate = true);
  bool SaveBookmarks(const QString& file);
  bool LoadBookmarks(const QString& file);
  vtkBookmarkStore* GetBookmarks() { return this->Bookmarks; }
  ///@}

  /**
   * Shows the surface under local point p in the Identify panel (cleared
   * where none); where surfaces coincide there, one of building `preferred`'s.
   */
  void Identify(const double p[3], int preferred = -1);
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
   * hovers over in HoverCam (left out) (building indices, ascending). Cleared when the user moves
   * the detail camera himself, changes mode or building, or takes a standard view, bookmark or
   * zoom-fit.
   */
  const std::vector<int>& GetSeeThroughNeighbours() const { return this->SeeThrough; }
  /** Whether those neighbours are drawn (translucent) rather than left out. */
  bool AreSeeThroughNeighboursDrawn() const;
  /** Opacity of those neighbours (default 0.15; 0 hides them). */
  void SetSeeThroughOpacity(double opacity);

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
  bool StepHistory(bool back);
  bool GoBack() { return this->StepHistory(true); }
  bool GoForward() { return this->StepHistory(false); }
  vtkViewHistory* GetHistory() { return this->History; }
  QAction* GetBackAction() { return this->BackAction; }
  QAction* GetForwardAction() { return this->ForwardAction; }
  ///@}

  /** Render both views now. */
  void RenderAll();

  // For tests and automation.
  QVTKOpenGLNativeWidget* GetDetailWidget() { return this->DetailWidget; }
  QVTKOpenGLNativeWidget* GetOverviewWidget() { return this->OverviewWidget; }
  vtkRenderer* GetDetailRenderer();
  vtkPanoramaPass* GetPanoramaPass() { return this->Pass; }
  /** The thematic legends (tests read their range and title). */
  vtkScalarBarActor* GetOverviewLegend() { return this->OverviewLegend; }
  vtkScalarBarActor* GetDetailLegend() { return this->DetailLegend; }
  /** The detail view's thematic façades (textured with the atlas). */
  vtkActor* GetDetailThematicActor() { return this->ThematicActor; }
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
  /** The overview's stylization (vtkPanoramaStylization::None, Edges or XDoG; the View menu), kept
   * in QSettings. */
  void SetOverviewStylization(int style);
  int GetOverviewStylization() const;
  bool IsAnimating() const { return this->Animation.isActive(); }
  const std::vector<double>& GetDistances() const { return this->Distances; }
  const std::vector<double>& GetAreas() const { return this->Areas; }
  /** Removes every measurement from the list and both views. */
  void ClearMeasurements();
  /** Removes measurement `index` (the list's row) from the list, both views and the export. */
  bool RemoveMeasurement(int index);
  /** The measurements in the export's form (points in local coordinates), in the list's order. */
  const std::vector<vtkMeasurementWriter::Measurement>& GetMeasurements() const
  {
    return this->Measurements;
  }
  QListWidget* GetMeasurementList() { return this->MeasurementList; }
  /** The measurements' lines in the detail view (distances, areas' outlines). */
  vtkPolyData* GetMeasurementLines() { return this->MeasurementLines; }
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
  vtkTextActor* GetDetailLabel(int index);
  static constexpr int LabelOffset = 14;
  /** Width in screen pixels of the overview's legend strip (while the legend is shown). */
  static constexpr int OverviewLegendWidth = 120;
  /** Width in screen pixels of the detail view's legend strip (while the detail view is thematic).
   */
  static constexpr int DetailLegendWidth = 120;
  /** The detail view's legend strip renderer (tests read its viewport). */
  vtkRenderer* GetDetailLegendRenderer() { return this->DetailLegendRenderer; }
  vtkTextActor* GetOverviewLabel(int index);
  ///@}
  /** The measurement list as CSV or GeoJSON (by the extension: .csv, else GeoJSON) in CRS
   * coordinates. */
  bool ExportMeasurements(const QString& file);
  /** Widget coordinates (Qt, top-left origin) of a panorama pixel in the overview. */
  QPoint OverviewPointOf(double px, double py) const;

  enum Coloring
  {
    SurfaceColors = 0,
    PhotoColors = 1,
    ThematicColors = 2
  };
  /** Each view has its own mapping (e.g. thematic overview, photographs in the detail view). */
  void SetColoring(Coloring overview, Coloring detail);
  bool LoadRasters(const QString& indexFile);
  /**
   * Computes the selected building's solar exposure with a progress dialog
   * whose Cancel stops it (false then, GetSolarCancelled() true, and the
   * rasters, legend and colouring shown before stay as they were).
   */
  bool ComputeSolar(double resolution = 1.0);
  bool GetSolarCancelled() const { return this->SolarCancelled; }
  void SetColorMap(const std::string& name);

  ///@{
  /**
   * The thematic legend's range in its units (e.g. kWh/m²/yr), used by the
   * legends of both views, the overview's colour mapping and the detail
   * view's atlas: set by the user (the Colouring panel, kept in QSettings)
   * or automatic, the range of the data (0 to the solar maximum, 0 to 1
   * for loaded rasters).
   */
  void SetThematicRange(double minimum, double maximum);
  void SetThematicRangeAuto();
  bool IsThematicRangeAuto() const { return this->RangeAuto; }
  /** The range in use now, in the legend's units. */
  void GetThematicRange(double range[2]) const;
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
  void BuildMenus();
  /** Reports `message` and returns false, for OpenFile's failure paths. */
  bool Fail(const QString& message);
  void RebuildPanorama();
  void FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds = 500);
  /**
   * Makes the neighbours in front of the façade seen from `target`
   * see-through; `hide`: leaves them out instead (HoverCam: the translucent
   * pass would cost a third of its frame rate on software GL).
   */
  void ClearViewTo(const vtkPanoramaNavigation::Pose& target, bool hide = false);
  void SetSeeThrough(const std::vector<int>& buildings, bool hide = false);
  void RestoreNeighbours() { this->SetSeeThrough({}); }
  /** The detail camera's pose as the newest history entry. */
  void RecordView();
  void UpdateHistoryActions();
  void ShowSeeThrough();
  void FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path);
  void UpdateFrustum();
  void ShowStatus(double px, double py);
  void AnimationStep();
  void DetailClick(int x, int y);
  void DetailHover(int x, int y);
  /** A measuring click at world point p (panorama pixel px, py; -1 from the detail view). */
  void MeasureAt(const double p[3], double px, double py, double metresPerPixel);
  /** Metres that a screen pixel of the overview spans at panorama pixel (px, py). */
  double OverviewMetresPerPixel() const;
  void AddMeasurement(const std::array<double, 3>& a, const std::array<double, 3>& b,
    double distance, const std::array<double, 2>& pixelA, const std::array<double, 2>& pixelB);
  void AddArea(double x0, double y0, double x1, double y1, double area);
  struct ShownMeasurement
  {
    vtkMeasurementWriter::Measurement Data;
    QString Text;                                // the label's "12.34 m"
    std::vector<std::array<double, 4>> Markers;  // overview segments, panorama pixels
    std::array<double, 3> Anchor{ { 0, 0, 0 } }; // the detail label's point
    std::array<double, 2> Pixel{ { -1, -1 } };   // the overview label's panorama pixel (-1: none)
    vtkSmartPointer<vtkTextActor> DetailLabel;
    vtkSmartPointer<vtkTextActor> OverviewLabel;
  };
  void AddShown(ShownMeasurement m);
  /** The lists, lines, markers and export entries again from Shown. */
  void RefreshMeasurements();
  /** The labels' display positions for the views' cameras now (before each frame). */
  void PlaceOverviewLabels();
  void PlaceDetailLabels();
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
  void UpdateMarkers(const std::vector<std::array<double, 4>>& live = {});
  static std::vector<std::array<double, 4>> SketchOutline(
    const std::vector<std::array<double, 2>>& pixels);
  void Maximise(int which); // 0 detail, 1 overview, 2 both
  void BuildDetailPhotos();
  void FillObjectTree();
  void ApplyObjectVisibility();
  void ShowThematicAtlas(); // the detail atlas, unless objects are hidden or isolated
  void BuildDetailThematic();
  /** "  value 123.4 kWh/m²/yr" for local point p where thematic colours are shown, else empty. */
  QString ThematicValueText(const double p[3]) const;
  void ShowThematicRange();

  QVTKOpenGLNativeWidget* DetailWidget;
  QVTKOpenGLNativeWidget* OverviewWidget;
  QListWidget* BuildingList;
  QListWidget* MeasurementList;
  QLabel* Status;
  IdentifyPanel* Identification;
  Readout Where; // the text of Status
  ErrorReporter* Errors;
  QActionGroup* ModeGroup = nullptr;
  QAction* ModeActions[4] = { nullptr, nullptr, nullptr, nullptr };
  QAction* ParallelAction = nullptr;
  QAction* BackAction = nullptr;
  QAction* ForwardAction = nullptr;
  vtkNew<vtkViewHistory> History;
  bool FlightFromHistory = false; // its end is no new entry
  bool KeepLayout = false;
  int Lod = -1;
  QString Crs;
  QProgressBar* Progress;
  // Shows the busy indicator while `work` runs (GL work stays on this thread).
  template<typename F>
  void Busy(const QString& what, F work);
  QSpinBox* SizeBox;
  QAction* RowsAction;
  QAction* FacadeNumbersAction;
  std::vector<QAction*> StyleActions;
  QDoubleSpinBox* NearBox;
  QDoubleSpinBox* FarBox;
  QDoubleSpinBox* HoverFillBox;

  vtkNew<vtkGenericOpenGLRenderWindow> DetailWindow;
  vtkNew<vtkGenericOpenGLRenderWindow> OverviewWindow;
  vtkNew<vtkRenderer> DetailRenderer;
  vtkNew<vtkOpenGLRenderer> OverviewRenderer;
  vtkNew<vtkPanoramaPass> Pass;
  // Replaced as a whole by every successful open: a failed one leaves them.
  vtkSmartPointer<vtkCitySession> Session; // the open file; Reader and Extractor are its
  vtkSmartPointer<vtkCitySessionReader> Reader;
  vtkSmartPointer<vtkFacadeExtractor> Extractor;
  vtkSmartPointer<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkPolyDataMapper> SelectedMapper;
  vtkNew<vtkPolyDataMapper> NeighbourMapper;
  vtkNew<vtkPolyDataMapper> OverviewMapper;
  vtkNew<vtkActor> SelectedActor;
  vtkNew<vtkActor> NeighbourActor;
  // The neighbours in front of the façade, apart so that only they turn translucent.
  vtkNew<vtkPolyDataMapper> SeeThroughMapper;
  vtkNew<vtkActor> SeeThroughActor;
  vtkSmartPointer<vtkPolyData> Neighbours;
  std::vector<int> SeeThrough;
  bool SeeThroughHidden = false;
  vtkNew<vtkViewObstruction> Obstruction;
  vtkNew<vtkActor> OverviewActor;
  vtkNew<vtkImageData> GBuffers;
  vtkNew<vtkPanoramaNavigation> Navigation;
  vtkNew<vtkBookmarkStore> Bookmarks;
  vtkSmartPointer<OverviewStyle> Style;

  QString FileName;
  int Building = -1;
  CityWindow* City = nullptr;
  Mode CurrentMode = Navigate;
  QTimer Animation;
  std::vector<vtkPanoramaNavigation::Pose> FlightPath;
  double FlightStart = 0;
  double FlightDuration = 500;
  std::vector<std::array<double, 2>> SketchPixels;
  bool HavePoint = false;
  std::array<double, 3> FirstPoint{ { 0, 0, 0 } };
  std::array<double, 2> RectangleStart{ { -1, -1 } };
  std::vector<double> Distances, Areas;
  std::vector<vtkMeasurementWriter::Measurement> Measurements; // for the export
  std::vector<ShownMeasurement> Shown;
  // The other buildings' measurements, kept while another one is shown:
  // their overview pixels belong to their own panorama.
  std::map<int, std::vector<ShownMeasurement>> ShownElsewhere;
  /** Puts the shown measurements away under the current building / brings back `index`'s. */
  void StashMeasurements();
  void RestoreMeasurements(int index);
  vtkNew<vtkMeasurementSnap> Snapper;
  QSpinBox* SnapBox;
  std::vector<std::array<double, 4>> MarkerSegments; // panorama pixels
  std::array<double, 2> FirstPixel{ { -1, -1 } };
  vtkNew<vtkPolyData> MeasurementLines;
  vtkNew<vtkActor> MeasurementActor;
  vtkNew<vtkCellPicker> Picker;
  // The shown rasters: computed here, or a raster reader's (LoadRasters).
  vtkSmartPointer<vtkFacadeRasters> Rasters = vtkSmartPointer<vtkFacadeRasters>::New();
  bool HaveRasters = false;
  QString RasterTitle;
  // What a raster value of 1 stands for in the legend's units (the solar
  // computation's normalisation, kWh/m² a year); 1 for rasters given in [0, 1].
  double RasterScale = 1.0;
  std::string ColorMap = "viridis";
  Coloring OverviewColoring = SurfaceColors, DetailColoring = SurfaceColors;
  QComboBox* OverviewColoringBox;
  QComboBox* DetailColoringBox;
  QComboBox* ColorMapBox;
  bool RangeAuto = true;
  double RangeUser[2] = { 0.0, 1.0 };
  QCheckBox* RangeAutoBox;
  QDoubleSpinBox* RangeMinBox;
  QDoubleSpinBox* RangeMaxBox;
  bool SolarCancelled = false;
  std::vector<vtkSmartPointer<vtkActor>> PhotoActors;
  std::map<std::string, vtkSmartPointer<vtkTexture>> PhotoTextures; // by file, this file's
  vtkNew<vtkActor> ThematicActor;
  vtkNew<vtkCityObjectTree> Objects;
  QTreeWidget* ObjectTree;
  vtkSmartPointer<vtkPolyData> SelectedAll; // the building's triangles, all of them
  std::set<std::string> HiddenSurfaces, IsolatedSurfaces;
  vtkNew<vtkPolyDataMapper> HighlightMapper;
  vtkNew<vtkActor> HighlightActor;
  vtkNew<vtkRenderer> OverviewLegendRenderer;
  vtkNew<vtkRenderer> DetailLegendRenderer;
  vtkNew<vtkLabelOcclusion> LabelOcclusion; // detail labels of points hidden by the model
  vtkNew<vtkRenderer> OverviewLabelRenderer;
  vtkNew<vtkPanoramaLayoutOverlay> LayoutOverlay;
  vtkNew<vtkPolyData> LayoutTicks;
  vtkNew<vtkActor2D> LayoutTickActor;
  std::vector<vtkSmartPointer<vtkTextActor>> LayoutLabels;
  vtkNew<vtkScalarBarActor> DetailLegend;
  vtkNew<vtkScalarBarActor> OverviewLegend;
};

#endif
