// The UrbanLens desktop window: a 3D perspective detail view and the
// panorama overview of the selected building, linked both ways. Widgets and
// wiring only: the algorithms live in the UrbanLens modules.
#ifndef MainWindow_h
#define MainWindow_h

#include "vtkCellPicker.h"
#include "vtkFacadeRasters.h"
#include "vtkScalarBarActor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPanoramaNavigation.h"
#include "vtkSmartPointer.h"

#include <QMainWindow>
#include <QTimer>

#include <array>
#include <string>
#include <vector>

class QAction;
class QComboBox;
class QLabel;
class QProgressBar;
class QListWidget;
class QSpinBox;
class QDoubleSpinBox;
class QVTKOpenGLNativeWidget;
class vtkActor;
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
class vtkPolyDataMapper;
class vtkRenderer;
class vtkTable;
class OverviewStyle;
class CityWindow;

class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  enum Mode
  {
    Navigate,   ///< click: fly to an orthogonal view
    HoverCam,   ///< mouse move: the detail camera follows along the façades
    Sketch,     ///< drag: sketch a camera path, flown after release
    Measure     ///< two clicks: distance; shift-drag: area
  };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /** The overview's layout (vtkMCOPCameraRig::Rows or Strip), rebuilt at once when a building is shown. */
  void SetPanoramaLayout(int layout);

  /** Zooms the overview so that one row of façades fills its height, centred on panorama pixel (px, py). */
  void ZoomToRow(double px, double py);

  /** Opens a CityGML file; false (with the message in the status bar) on failure. */
  bool OpenFile(const QString& file, const QString& building = QString());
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

  /** Render both views now. */
  void RenderAll();

  // For tests and automation.
  QVTKOpenGLNativeWidget* GetDetailWidget() { return this->DetailWidget; }
  QVTKOpenGLNativeWidget* GetOverviewWidget() { return this->OverviewWidget; }
  vtkRenderer* GetDetailRenderer();
  vtkPanoramaPass* GetPanoramaPass() { return this->Pass; }
  vtkPanoramaNavigation* GetNavigation() { return this->Navigation; }
  bool IsAnimating() const { return this->Animation.isActive(); }
  const std::vector<double>& GetDistances() const { return this->Distances; }
  const std::vector<double>& GetAreas() const { return this->Areas; }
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
  bool ComputeSolar(double resolution = 1.0);
  void SetColorMap(const std::string& name);

public slots:
  void OpenDialog();
  void SaveScreenshot();

protected:
  void dragEnterEvent(QDragEnterEvent* e) override;
  void dropEvent(QDropEvent* e) override;

private:
  void BuildMenus();
  void RebuildPanorama();
  void FlyTo(const vtkPanoramaNavigation::Pose& target, int milliseconds = 500);
  void FlyPath(const std::vector<vtkPanoramaNavigation::Pose>& path);
  void UpdateFrustum();
  void ShowStatus(double px, double py);
  void AnimationStep();
  void DetailClick(int x, int y);
  void DetailHover(int x, int y);
  /** A measuring click at world point p (panorama pixel px, py; -1 from the detail view). */
  void MeasureAt(const double p[3], double px, double py);
  void AddMeasurement(const std::array<double, 3>& a, const std::array<double, 3>& b, double distance);
  void AddArea(double x0, double y0, double x1, double y1, double area);
  void UpdateMarkers();
  void Maximise(int which); // 0 detail, 1 overview, 2 both
  void BuildDetailPhotos();
  void BuildDetailThematic();

  QVTKOpenGLNativeWidget* DetailWidget;
  QVTKOpenGLNativeWidget* OverviewWidget;
  QListWidget* BuildingList;
  QListWidget* MeasurementList;
  QLabel* Status;
  QProgressBar* Progress;
  // Shows the busy indicator while `work` runs (GL work stays on this thread).
  template <typename F>
  void Busy(const QString& what, F work);
  QSpinBox* SizeBox;
  QAction* RowsAction;
  QDoubleSpinBox* NearBox;
  QDoubleSpinBox* FarBox;

  vtkNew<vtkGenericOpenGLRenderWindow> DetailWindow;
  vtkNew<vtkGenericOpenGLRenderWindow> OverviewWindow;
  vtkNew<vtkRenderer> DetailRenderer;
  vtkNew<vtkOpenGLRenderer> OverviewRenderer;
  vtkNew<vtkPanoramaPass> Pass;
  vtkNew<vtkCityGMLBuildingReader> Reader;
  vtkNew<vtkFacadeExtractor> Extractor;
  vtkNew<vtkCityGMLTriangulator> Triangulator;
  vtkNew<vtkMCOPCameraRig> Rig;
  vtkNew<vtkPolyDataMapper> SelectedMapper;
  vtkNew<vtkPolyDataMapper> NeighbourMapper;
  vtkNew<vtkPolyDataMapper> OverviewMapper;
  vtkNew<vtkActor> SelectedActor;
  vtkNew<vtkActor> NeighbourActor;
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
  std::vector<std::array<double, 4>> MarkerSegments; // panorama pixels
  std::array<double, 2> FirstPixel{ { -1, -1 } };
  vtkNew<vtkPolyData> MeasurementLines;
  vtkNew<vtkActor> MeasurementActor;
  vtkNew<vtkCellPicker> Picker;
  vtkNew<vtkFacadeRasters> Rasters;
  bool HaveRasters = false;
  QString RasterTitle;
  std::string ColorMap = "viridis";
  Coloring OverviewColoring = SurfaceColors, DetailColoring = SurfaceColors;
  QComboBox* OverviewColoringBox;
  QComboBox* DetailColoringBox;
  QComboBox* ColorMapBox;
  std::vector<vtkSmartPointer<vtkActor>> PhotoActors;
  vtkNew<vtkActor> ThematicActor;
  vtkNew<vtkRenderer> OverviewLegendRenderer;
  vtkNew<vtkScalarBarActor> DetailLegend;
  vtkNew<vtkScalarBarActor> OverviewLegend;
};

#endif
