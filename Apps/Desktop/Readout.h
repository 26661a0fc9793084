// SPDX-License-Identifier: BSD-3-Clause
// The status bar's permanent readout: where the mouse is (in the file's CRS,
// and latitude/longitude beside local metres for geographic files) and which
// surface it is on. The surface is looked up from the picked point in the
// triangulated model, so a roof pixel of the overview names the roof, not
// the wall whose camera saw it.
#ifndef Readout_h
#define Readout_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QString>

class vtkCityModelReader;
class vtkDataSet;
class vtkPolyData;
class vtkStaticCellLocator;
class vtkUrbanLensLocalFrame;

class Readout
{
public:
  Readout();
  ~Readout();

  /** The open model: its reader (for the CRS) and its triangles (for the surfaces). */
  void SetModel(vtkCityModelReader* reader, vtkPolyData* triangles);

  /** "CRS x y z  lat .. lon .." (projected) or "lat .. lon .. h ..  local E .. N .. U .. m"
   * (geographic). */
  QString Position(const double local[3]) const;

  /**
   * The triangle of the model nearest to `local` (within 5 cm), or -1. With
   * `building` >= 0, one of that building's within CoplanarTolerance of the
   * nearest wins: a party wall's point lies on both houses' walls, and the
   * panorama of `building` draws its own there (vtkPanoramaSceneBuilder).
   */
  vtkIdType SurfaceCellAt(const double local[3], int building = -1) const;
  static constexpr double CoplanarTolerance = 0.01;

  /** "Roof DEB_123_roof" for a cell of `cells` (a dataset with the reader's cell arrays). */
  static QString Surface(vtkDataSet* cells, vtkIdType cell);

  vtkPolyData* GetTriangles() const { return this->Triangles; }
  const vtkUrbanLensLocalFrame* GetFrame() const { return this->Frame; }

private:
  vtkNew<vtkUrbanLensLocalFrame> Frame;
  vtkNew<vtkStaticCellLocator> Locator;
  vtkSmartPointer<vtkPolyData> Triangles;
};

#endif
