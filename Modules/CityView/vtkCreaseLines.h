// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCreaseLines
 * @brief   Crease and border lines of building surfaces, each with its building.
 *
 * Input: triangles or polygons with the cell array `BuildingIndex` (the
 * reader's or vtkCityGMLTriangulator's output). Output: one line cell per
 * edge that is a crease — the normals of two faces that share it differ by
 * more than FeatureAngle — or a border (an edge of one face only, such as
 * the eaves of a model without closure surfaces). Every line has its own two
 * points, so the point array `StyleBuildingIndex` (float, for the GPU) and
 * the cell array `BuildingIndex` name its building exactly.
 *
 * CityGML rings keep their own points and their winding is not always
 * consistent, so vtkFeatureEdges does not serve as it is: it needs shared
 * points (vtkCleanPolyData first) and consistent orientation, and counts two
 * coplanar faces of opposite winding as a 180° crease. Here vertices are
 * merged on a grid of MergeTolerance; then the faces are oriented
 * consistently (across every edge of exactly two faces of one building) and
 * outward (each connected piece by its signed volume), and the angle is
 * taken between the oriented normals, 0 to 180°: a steep roof's ridge and an
 * acute plan corner are creases, and feature angles of 90° and more work.
 * Edges of three or more faces (party walls) compare the unoriented normals
 * of each later face with the first's. Edges shared by faces of different
 * buildings belong to the building of the first face.
 * Lines that the triangulation adds inside a planar polygon are never
 * creases. Collinear runs of edges become one line (MergeCollinear).
 *
 * With GenerateSurfaceEdges, output port 1 holds the input's polygons as
 * triangles (polygons fanned from their first point), each with its own
 * three points, point and cell data copied, and the point array
 * `StyleCreaseEdge` (1 float): the corner's index c in its triangle (0, 1,
 * 2) plus 4 m, where bit k of m says that the triangle's edge from corner k
 * to corner k + 1 is a crease or a kept border (never a triangulation's
 * diagonal or a flat joint). vtkMultiStylePass's vertex shader expands it
 * to three edge values: for a marked edge k, 1 at the opposite corner and 0
 * at the edge's two, so that interpolated it is the fragment's barycentric
 * distance to that edge; 1 at all three corners for an unmarked one. The
 * lines are then drawn inside the surfaces (no line primitives).
 */
#ifndef vtkCreaseLines_h
#define vtkCreaseLines_h

#include "UrbanLensCityViewModule.h"
#include "vtkPolyDataAlgorithm.h"

class URBANLENSCITYVIEW_EXPORT vtkCreaseLines : public vtkPolyDataAlgorithm
{
public:
  static vtkCreaseLines* New();
  vtkTypeMacro(vtkCreaseLines, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Smallest angle (degrees) between oriented face normals that makes a crease (default 30). */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /** Also emit border edges (used by one face only; default on). */
  vtkSetMacro(BorderEdges, bool);
  vtkGetMacro(BorderEdges, bool);
  vtkBooleanMacro(BorderEdges, bool);
  ///@}

  ///@{
  /** Grid (m) on which vertices are merged before edges are compared (default 0.001). */
  vtkSetClampMacro(MergeTolerance, double, 1e-6, 1.0);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /**
   * Join runs of collinear edges of one building into one line (default
   * on): rings split straight edges at their neighbours' vertices, and each
   * line is a primitive the GPU sets up.
   */
  vtkSetMacro(MergeCollinear, bool);
  vtkGetMacro(MergeCollinear, bool);
  vtkBooleanMacro(MergeCollinear, bool);
  ///@}

  ///@{
  /**
   * Also write output port 1, the triangles with their crease edges marked
   * (default off: the port stays empty).
   */
  vtkSetMacro(GenerateSurfaceEdges, bool);
  vtkGetMacro(GenerateSurfaceEdges, bool);
  vtkBooleanMacro(GenerateSurfaceEdges, bool);
  ///@}

  ///@{
  /**
   * Write the line cells of output port 0 (default on). Off, port 0 stays
   * empty; the joined runs are still counted (NumberOfCreaseLines).
   */
  vtkSetMacro(GenerateLines, bool);
  vtkGetMacro(GenerateLines, bool);
  vtkBooleanMacro(GenerateLines, bool);
  ///@}

  /** Edges the last update saved by joining collinear runs. */
  vtkGetMacro(MergedEdges, vtkIdType);

  /**
   * The line cells port 0 holds, or would hold with GenerateLines off (the
   * runs are counted either way), after the last update.
   */
  vtkGetMacro(NumberOfCreaseLines, vtkIdType);

protected:
  vtkCreaseLines();
  ~vtkCreaseLines() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkCreaseLines(const vtkCreaseLines&) = delete;
  void operator=(const vtkCreaseLines&) = delete;

  double FeatureAngle = 30.0;
  bool BorderEdges = true;
  double MergeTolerance = 0.001;
  bool MergeCollinear = true;
  bool GenerateSurfaceEdges = false;
  bool GenerateLines = true;
  vtkIdType MergedEdges = 0;
  vtkIdType NumberOfCreaseLines = 0;
};

#endif
