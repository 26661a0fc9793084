// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBuildingStyleGeometry
 * @brief   Building surfaces ready for vtkMultiStylePass: each point knows its building.
 *
 * The pass blends styles per vertex from the vertex's position and its
 * building (for landmarks and per-building composition), read from a point
 * attribute because the GPU cannot look up cell data per vertex. This filter
 * passes the input's polygons and adds the point array `StyleBuildingIndex`
 * (float: exact for indices below 2^24), taken from the cell array
 * `BuildingIndex`; a point used by cells of several buildings is duplicated,
 * one copy per building, so that the value is never ambiguous. The reader's
 * rings keep their own points, so on its output nothing is duplicated.
 * Point data is copied to the duplicates; cell data is passed.
 */
#ifndef vtkBuildingStyleGeometry_h
#define vtkBuildingStyleGeometry_h

#include "UrbanLensCityViewModule.h"
#include "vtkPolyDataAlgorithm.h"

class URBANLENSCITYVIEW_EXPORT vtkBuildingStyleGeometry : public vtkPolyDataAlgorithm
{
public:
  static vtkBuildingStyleGeometry* New();
  vtkTypeMacro(vtkBuildingStyleGeometry, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Points duplicated by the last update. */
  vtkGetMacro(DuplicatedPoints, vtkIdType);

protected:
  vtkBuildingStyleGeometry() = default;
  ~vtkBuildingStyleGeometry() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBuildingStyleGeometry(const vtkBuildingStyleGeometry&) = delete;
  void operator=(const vtkBuildingStyleGeometry&) = delete;

  vtkIdType DuplicatedPoints = 0;
};

#endif
