// SPDX-License-Identifier: BSD-3-Clause
// The city mode of the app: a whole file in the perception-motivated city
// view (vtkCityView), the focus set by clicking buildings, its settings in a
// panel. Widgets and wiring only; the algorithms are UrbanLens::CityView's.
#ifndef CityWindow_h
#define CityWindow_h

#include "vtkCitySession.h" // vtkCitySessionReader
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QMainWindow>
#include <QStringList>
#include <QTimer>

#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QSlider;
class QSpinBox;
class QVTKOpenGLNativeWidget;
class ReadingLog;
class vtkCamera;
class vtkCellPicker;
class vtkCityModelReader;
class vtkCityGMLTriangulator;
class vtkCityView;
class vtkCityViewLegend;
class vtkCommand;
class vtkGenericOpenGLRenderWindow;
class vtkPolyData;
class vtkTrivialProducer;
class vtkRenderer;

class CityWindow : public QMainWindow
{
  Q_OBJECT
public:
  explicit CityWindow(QWidget* parent = nullptr);
  ~CityWindow() override;

  /** Opens a file; false with a message box (unless quiet) when nothing can be shown. */
  bool OpenFile(const QString& file, bool quiet = false);
  /** Makes `id` the only focus and flies to it (animate) or jumps. False for an unknown id. */
  bool FocusOn(const std::string& id, bool animate = true);
  /**
   * The buildings matching any of the `;`-separated attribute queries
   * (NAME=VALUE, NAME>N, NAME<N, as the CLI's --focus-where) become the foci.
   * False with a one-line reason in `error` (and the status bar), the foci
   * unchanged, for a bad query, an attribute no building has, no match, or
   * more foci than the pass holds.
   */
  bool FocusWhere(const QString& queries, QString* error = nullptr);
  ///@{
  /**
   * The focus setup (vtkCityViewSetup's document, as the CLI's --setup and
   * --save-setup): foci, landmarks, metric, zones, composition, multi-focus
   * rule and camera. Open refuses, with one line naming the file and the key
   * and nothing changed, a bad document and values the panel cannot hold
   * (zones not whole metres up to 1000, more than 100000 buildings a zone).
   */
  bool SaveSetup(const QString& path, QString* error = nullptr);
  bool OpenSetup(const QString& path, QString* error = nullptr);
  ///@}
  /** Adds `id` to the foci or removes it. */
  bool ToggleFocus(const std::string& id);
  /**
   * The command line's foci: one is FocusOn (no flight), several are added
   * in turn. Returns the first unknown id, empty when every one is known.
   */
  std::string FocusOnAll(const std::vector<std::string>& ids);
  /** The building under widget point p (Qt coordinates), empty if none. */
  std::string BuildingAt(const QPoint& p);
  /** A click at p: focus there (ctrl: add or remove the focus). */
  void ClickAt(const QPoint& p, bool ctrl);

  std::vector<std::string> Foci() const;
  vtkCityView* GetView() { return this->View; }
  vtkCityViewLegend* GetLegend() { return this->Legend; }
  QVTKOpenGLNativeWidget* GetWidget() { return this->Widget; }
  vtkRenderer* GetRenderer() { return this->Renderer; }
  bool IsAnimating() const { return this->Animation.isActive(); }
  /** The warnings and errors of reading the file shown (reader and triangulation). */
  QStringList ReadingMessages() const;
  /** The status bar's count and the list of those messages (shared with the panorama window). */
  ReadingLog* GetReadingLog() { return this->Reading; }
  /** The whole city from the south-south-west, as on opening (View > Reset camera, R). */
  void ResetCamera();
  /** A wheel step at display point (x, y) (VTK's, origin lower left): zoom towards what is there.
   */
  void WheelAt(int x, int y, int direction);
  void Render();

signals:
  /** "Panorama of this building": the detail+overview mode for it. */
  void PanoramaRequested(const QString& file, const QString& building);

private:
  void BuildPanel();
  void ApplySettings();
  void UpdateFocusLabel();
  void AnimationStep();

  QVTKOpenGLNativeWidget* Widget;
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkNew<vtkRenderer> Renderer;
  vtkSmartPointer<vtkCitySession> Session; // the open file; Reader is its
  vtkSmartPointer<vtkCitySessionReader> Reader;
  // The open file's triangles: the opening's own triangulator, taken over.
  vtkSmartPointer<vtkCityGMLTriangulator> Triangles;
  // Every LoD is read once; the view draws the detail and, under importance
  // LoD, the LoD1 forms beside it (vtkBuildingLevelOfDetail::SplitLevels).
  vtkNew<vtkPolyData> Detailed;
  vtkNew<vtkPolyData> Coarse;
  vtkNew<vtkTrivialProducer> DetailSource;
  vtkNew<vtkTrivialProducer> CoarseSource;
  vtkNew<vtkCityView> View;
  vtkNew<vtkCityViewLegend> Legend;
  vtkSmartPointer<vtkCommand> WheelCommand;
  vtkNew<vtkCellPicker> Picker;
  QString FileName;
  ReadingLog* Reading;
  std::string Selected;

  QComboBox* Metric;
  QComboBox* Composition;
  QComboBox* MultiFocus;
  QSlider* Zone[3];
  QLabel* ZoneLabel;
  QSpinBox* RankZone[3];
  QCheckBox* ZoneView;
  QCheckBox* Lines;
  QCheckBox* ShowLegend;
  QCheckBox* ImportanceLod;
  QListWidget* Landmarks;
  QLabel* FocusLabel;
  QLineEdit* Where;

  QTimer Animation;
  vtkNew<vtkCamera> From;
  vtkNew<vtkCamera> To;
  double AnimationStart = 0.0;
};

#endif
