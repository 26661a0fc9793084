// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBuildingLevelOfDetail
 * @brief   Importance-driven level of detail: buildings wholly in the line zone drawn from a
 * coarser form.
 *
 * The paper's §7 asks for "simplifying the geometry model of low importance
 * and transiting between different levels of details". This filter
 * produces what the city view draws: per building, its detailed triangles,
 * or, where the building is wholly in the line zone, a coarser form of it.
 *
 * Inputs (all triangles of vtkCityGMLTriangulator, one building numbering:
 * cell array `BuildingIndex`, field array `BuildingIds`):
 * - port 0: the detailed form (what the view draws without this filter);
 * - port 1 (optional): the coarse forms the file has, e.g. its LoD1 read in
 *   the same pass as the detail (vtkCityModelReader::AllLODs, split with
 *   SplitLevels);
 * - port 2: the per-building zones, vtkFocusStyleWeights' output (its field
 *   array `BuildingStyleWeights`). A building is wholly in the line zone
 *   when its row is (0, 0, 1): Eq. 2/3 at the distance of its bounding box
 *   (or its rank) gives lines only — the one definition of a building's
 *   zone that vtkFocusStyleWeights documents — so, under the point metrics,
 *   every point of the building is beyond d2 and nothing but its lines is
 *   drawn. Landmarks are never coarse.
 *
 * The coarse form of a building is its cells on port 1 where it has any;
 * otherwise, where its detailed form is finer than LoD1 (cell array `LOD`
 * above 1, or no such array), a block: the footprint extruded from the
 * building's lowest point to its highest. The footprint is the union of the
 * building's GroundSurface triangles (vertices matched on a 1 mm grid, so
 * that ground polygons sharing an edge make one outline, courtyards
 * included); where the building has none, the convex hull of its points on
 * the ground plane. The block is the footprint's triangles as floor and
 * roof and one quad (two triangles) per outline edge: an n-gon footprint
 * gives 2(n - 2) + 2n triangles. Floor, walls and roof get the SurfaceType
 * of a ground, a wall and a roof, the exact outward `Normal` and LOD 1, so
 * that every later stage (colours, vtkCreaseLines, the pass) treats them as
 * any other building's surfaces. Buildings already at LoD1 or coarser stay
 * as they are.
 *
 * Output: the chosen cells (their points, point data and cell data; cell
 * arrays of port 0, filled from port 1 by name where it has them, else
 * zero — TextureIndex -1), field data of port 0, and the cell array
 * `LevelOfDetailForm` (0 detailed, 1 the file's coarse form, 2 a block).
 * The blocks and the per-building cell lists are made once per input and
 * kept; a new focus re-runs only the choice and the copy.
 */
#ifndef vtkBuildingLevelOfDetail_h
#define vtkBuildingLevelOfDetail_h

#include "UrbanLensCityViewModule.h"
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h"

#include <vector>

class vtkPolyData;

class URBANLENSCITYVIEW_EXPORT vtkBuildingLevelOfDetail : public vtkPolyDataAlgorithm
{
public:
  static vtkBuildingLevelOfDetail* New();
  vtkTypeMacro(vtkBuildingLevelOfDetail, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Forms
  {
    Detailed = 0,
    FileCoarse = 1,
    Block = 2
  };

  /** Port 1 and port 2 by connection. */
  void SetCoarseConnection(vtkAlgorithmOutput* coarse) { this->SetInputConnection(1, coarse); }
  void SetZonesConnection(vtkAlgorithmOutput* zones) { this->SetInputConnection(2, zones); }

  ///@{
  /** The LoD the file's coarse form is, and at or below which a building is not made coarser
   * (default 1). */
  vtkSetClampMacro(CoarseLOD, int, 0, 4);
  vtkGetMacro(CoarseLOD, int);
  ///@}

  ///@{
  /** Results of the last update. */
  vtkGetMacro(NumberOfFileCoarseBuildings, int);
  vtkGetMacro(NumberOfBlockBuildings, int);
  int GetNumberOfCoarseBuildings() const
  {
    return this->NumberOfFileCoarseBuildings + this->NumberOfBlockBuildings;
  }
  /** Per building (BuildingIndex), the form drawn (Forms). */
  const std::vector<int>& GetBuildingForms() const { return this->BuildingForms; }
  ///@}

  /**
   * Splits triangles read with every LoD (vtkCityModelReader::AllLODs) into
   * the detailed form — per building the cells of LoD `lod`, or of its
   * highest LoD where `lod` < 0 — and the coarse form, its cells of
   * `coarseLod` where the detailed LoD is finer. Both keep the input's
   * points and field data. Returns the number of buildings without LoD
   * `lod` (left out of both).
   */
  static int SplitLevels(
    vtkPolyData* all, int lod, int coarseLod, vtkPolyData* detailed, vtkPolyData* coarse);

protected:
  vtkBuildingLevelOfDetail();
  ~vtkBuildingLevelOfDetail() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBuildingLevelOfDetail(const vtkBuildingLevelOfDetail&) = delete;
  void operator=(const vtkBuildingLevelOfDetail&) = delete;

  void UpdateCache(vtkPolyData* detailed, vtkPolyData* coarse, int buildings);

  int CoarseLOD = 1;
  int NumberOfFileCoarseBuildings = 0;
  int NumberOfBlockBuildings = 0;
  std::vector<int> BuildingForms;

  // What depends on the geometry only, kept while the inputs are unmodified.
  vtkMTimeType CachedDetailed = 0, CachedCoarse = 0;
  vtkPolyData* CachedDetailedInput = nullptr;
  vtkPolyData* CachedCoarseInput = nullptr;
  int CachedCoarseLOD = -1;
  std::vector<int> CoarseForm;            // per building: Detailed, FileCoarse or Block
  vtkSmartPointer<vtkPolyData> Blocks;    // every block, BuildingIndex per cell
  std::vector<vtkIdType> BlockCellStart;  // per building, its first cell in Blocks (size + 1)
  std::vector<vtkIdType> CoarseCellStart; // the same over port 1's cells sorted by building
  std::vector<vtkIdType> CoarseCellOrder; // port 1's cells by building
};

#endif
