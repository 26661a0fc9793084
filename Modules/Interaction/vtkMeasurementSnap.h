// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeasurementSnap
 * @brief   Snaps a measuring click to the nearest vertex (or edge) of the polygon it hit.
 *
 * The polygons are those of vtkCityGMLBuildingReader: one cell per ring,
 * the rings of a polygon sharing the cell array `PolygonIndex`. A picked
 * point on polygon P is moved to the nearest vertex of any of P's rings
 * when that vertex lies within Tolerance (metres, the app's "snap within N
 * pixels" at the click's scale); otherwise, when SnapToEdges is on, to the
 * nearest point of a ring edge within Tolerance; otherwise it stays. A
 * snapped vertex is the ring's point itself, bit for bit.
 */
#ifndef vtkMeasurementSnap_h
#define vtkMeasurementSnap_h

#include "UrbanLensInteractionModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

class vtkCamera;
class vtkPolyData;

class URBANLENSINTERACTION_EXPORT vtkMeasurementSnap : public vtkObject
{
public:
  static vtkMeasurementSnap* New();
  vtkTypeMacro(vtkMeasurementSnap, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Result
  {
    None = 0,   ///< nothing within the tolerance: the point stays
    Vertex = 1, ///< moved onto a ring vertex
    Edge = 2    ///< moved onto a ring edge
  };

  ///@{
  /** The reader's ring polygons (cell array PolygonIndex). */
  void SetPolygons(vtkPolyData* rings);
  vtkPolyData* GetPolygons();
  ///@}

  ///@{
  /** Snapping distance in metres (default 0.25; 0: no snapping). */
  vtkSetClampMacro(Tolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(Tolerance, double);
  ///@}

  ///@{
  /** Whether a point with no vertex near it may snap to an edge (default on). */
  vtkSetMacro(SnapToEdges, bool);
  vtkGetMacro(SnapToEdges, bool);
  vtkBooleanMacro(SnapToEdges, bool);
  ///@}

  /**
   * Snaps `p` on polygon `polygon` (its PolygonIndex): `snapped` is the
   * result (p itself for None).
   */
  int Snap(vtkIdType polygon, const double p[3], double snapped[3]);

  /**
   * Metres that one screen pixel spans at world point p seen by `camera`
   * in a view `heightPixels` high (perspective or parallel projection).
   */
  static double MetresPerPixel(vtkCamera* camera, const double p[3], int heightPixels);

protected:
  vtkMeasurementSnap() = default;
  ~vtkMeasurementSnap() override = default;

private:
  vtkMeasurementSnap(const vtkMeasurementSnap&) = delete;
  void operator=(const vtkMeasurementSnap&) = delete;

  vtkSmartPointer<vtkPolyData> Polygons;
  double Tolerance = 0.25;
  bool SnapToEdges = true;
};

#endif
