// SPDX-License-Identifier: BSD-3-Clause
// Measurements: distances (two clicks in either view) and areas (a
// rectangle dragged on the overview), their list, lines, overview markers
// and value labels, kept per building, and their export. Works on an
// AppView; the window gives it the list widget.
#ifndef MeasurementController_h
#define MeasurementController_h

#include "vtkActor.h"
#include "vtkLabelOcclusion.h"
#include "vtkMeasurementWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <QObject>
#include <QString>

#include <array>
#include <map>
#include <vector>

struct AppView;
class QListWidget;
class vtkTextActor;

class MeasurementController : public QObject
{
  Q_OBJECT
public:
  MeasurementController(AppView& view, QObject* parent = nullptr);
  ~MeasurementController() override;
  /** Puts the lines into the detail view (the window calls it where the actors' order wants them).
   */
  void Attach();
  /** The list the measurements are shown in (one row each, in order; may be null). */
  void SetList(QListWidget* list) { this->List = list; }

  /** Measuring clicks snap within this many screen pixels (0: off). */
  void SetSnapPixels(int pixels) { this->SnapPixels = pixels; }
  int GetSnapPixels() const { return this->SnapPixels; }

  /**
   * A measuring click at local point p (panorama pixel px, py; -1 from the
   * detail view), snapped to the clicked polygon's corner or edge: the
   * first point waits for the second, which adds a distance.
   */
  void MeasureAt(const double p[3], double px, double py, double metresPerPixel);
  void AddMeasurement(const std::array<double, 3>& a, const std::array<double, 3>& b,
    double distance, const std::array<double, 2>& pixelA, const std::array<double, 2>& pixelB);
  void AddArea(double x0, double y0, double x1, double y1, double area);
  /** A shift-drag on the overview, pressed at `press` (panorama pixels), now at (px, py). */
  void DragArea(const double press[2], double px, double py);
  /** The drag's end: adds the area (true) if a drag was going on. */
  bool ReleaseArea(double px, double py);

  void Clear();
  bool Remove(int index);
  /** Puts the shown measurements away under the current building / brings back `index`'s. */
  void Stash();
  void Restore(int index);

  /** CSV (by the extension .csv) or GeoJSON in CRS coordinates; false after reporting. */
  bool Export(const QString& file, const std::string& srsName);

  /** The overview's markers: the measurements' and a drag's `live` segments (panorama pixels). */
  void UpdateMarkers(const std::vector<std::array<double, 4>>& live = {});
  /** The labels' display positions for the views' cameras now (before each frame). */
  void PlaceOverviewLabels();
  void PlaceDetailLabels();

  const std::vector<double>& GetDistances() const { return this->Distances; }
  const std::vector<double>& GetAreas() const { return this->Areas; }
  const std::vector<vtkMeasurementWriter::Measurement>& GetMeasurements() const
  {
    return this->Measurements;
  }
  vtkPolyData* GetLines() { return this->Lines; }
  vtkTextActor* GetDetailLabel(int index);
  vtkTextActor* GetOverviewLabel(int index);
  /** Pixels between a measurement's middle and its label. */
  static constexpr int LabelOffset = 14;

  struct Shown
  {
    vtkMeasurementWriter::Measurement Data;
    QString Text;                                // the label's "12.34 m"
    std::vector<std::array<double, 4>> Markers;  // overview segments, panorama pixels
    std::array<double, 3> Anchor{ { 0, 0, 0 } }; // the detail label's point
    std::array<double, 2> Pixel{ { -1, -1 } };   // the overview label's panorama pixel (-1: none)
    vtkSmartPointer<vtkTextActor> DetailLabel;
    vtkSmartPointer<vtkTextActor> OverviewLabel;
  };
  // Public for MainWindow::OpenFile, which resets them on a new file.
  /** A first point waits for its second. */
  bool HavePoint = false;
  /** The other buildings' measurements (their overview pixels belong to their own panorama). */
  std::map<int, std::vector<Shown>> ShownElsewhere;

private:
  void AddShown(Shown m);
  /** The lists, lines, markers and export entries again from ShownNow. */
  void Refresh();
  void RemoveLabels(const Shown& m);

  AppView& V;
  QListWidget* List = nullptr;
  int SnapPixels = 8;
  std::vector<Shown> ShownNow;
  std::array<double, 3> FirstPoint{ { 0, 0, 0 } };
  std::array<double, 2> FirstPixel{ { -1, -1 } };
  std::array<double, 2> RectangleStart{ { -1, -1 } };
  std::vector<double> Distances, Areas;
  std::vector<vtkMeasurementWriter::Measurement> Measurements; // for the export
  std::vector<std::array<double, 4>> MarkerSegments;           // panorama pixels
  vtkNew<vtkPolyData> Lines;
  vtkNew<vtkActor> LineActor;
  vtkNew<vtkLabelOcclusion> Occlusion; // detail labels of points hidden by the model
};

#endif
