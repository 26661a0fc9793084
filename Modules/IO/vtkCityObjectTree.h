// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkCityObjectTree
 * @brief   One building's objects as a tree: building › parts › surfaces › openings.
 *
 * Built from vtkCityGMLBuildingReader's output (cell arrays BuildingIndex,
 * BuildingPartId, SurfaceId, SurfaceType, RingIndex): node 0 is the
 * building, then one node per BuildingPart (by BuildingPartId), one per
 * thematic surface (SurfaceId) under its part (or the building), and each
 * opening (Window, Door surface) under the wall it is set in. The reader
 * keeps no link from an opening to its wall, so it is found from the
 * geometry: the wall (same part) one of whose holes (RingIndex > 0) holds
 * the opening's centre within OpeningTolerance in its bounding box, else
 * the wall whose exterior ring's plane passes within OpeningTolerance of
 * that centre, inside its bounding box; an opening with neither stays
 * under its part. Children come in file order.
 */
#ifndef vtkCityObjectTree_h
#define vtkCityObjectTree_h

#include "UrbanLensIOModule.h"
#include "vtkObject.h"

#include <string>
#include <vector>

class vtkPolyData;

class URBANLENSIO_EXPORT vtkCityObjectTree : public vtkObject
{
public:
  static vtkCityObjectTree* New();
  vtkTypeMacro(vtkCityObjectTree, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Kinds
  {
    Building = 0,
    Part = 1,
    Surface = 2,
    Opening = 3
  };

  struct Node
  {
    int Kind = Building;
    std::string Id; ///< BuildingId, BuildingPartId or SurfaceId
    std::string
      Type; ///< the surface type's name ("Wall", "Window", ...); empty for buildings and parts
    int Parent = -1;
    std::vector<int> Children;
  };

  ///@{
  /** How far an opening's centre may lie from its wall's hole or plane, metres (default 0.3). */
  vtkSetClampMacro(OpeningTolerance, double, 0.0, 100.0);
  vtkGetMacro(OpeningTolerance, double);
  ///@}

  /** The tree of building `buildingIndex` of the reader's output `polygons`; false where it has no
   * cells. */
  bool Build(vtkPolyData* polygons, int buildingIndex);

  const std::vector<Node>& GetNodes() const { return this->Nodes; }

  /** The SurfaceIds of node `node` and of every node below it. */
  std::vector<std::string> GetSurfaceIds(int node) const;

protected:
  vtkCityObjectTree() = default;
  ~vtkCityObjectTree() override = default;

private:
  vtkCityObjectTree(const vtkCityObjectTree&) = delete;
  void operator=(const vtkCityObjectTree&) = delete;

  double OpeningTolerance = 0.3;
  std::vector<Node> Nodes;
};

#endif
