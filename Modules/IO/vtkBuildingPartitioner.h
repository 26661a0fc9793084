// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkBuildingPartitioner
 * @brief   Splits the reader's polygons into one partition per building.
 *
 * Input: polygons with a `BuildingIndex` cell array (the output of
 * vtkCityGMLBuildingReader or vtkCityJSONBuildingReader, or the triangles
 * of vtkCityGMLTriangulator). Output: a vtkPartitionedDataSetCollection with
 * one vtkPartitionedDataSet per building index 0..n-1 (n from the input's
 * `BuildingIds` field array, else the largest index + 1), each holding one
 * vtkPolyData with that building's cells, their points and every point and
 * cell array; the collection's metadata names each by its `BuildingIds`
 * entry (vtkCompositeDataSet::NAME()). Every piece carries the input's field
 * data (georeference, attribute tables) so that it stands on its own once
 * written. A building without cells (none read at the chosen LoD) is an
 * empty polydata, so indices stay those of the input.
 */
#ifndef vtkBuildingPartitioner_h
#define vtkBuildingPartitioner_h

#include "UrbanLensIOModule.h"
#include "vtkPartitionedDataSetCollectionAlgorithm.h"

class URBANLENSIO_EXPORT vtkBuildingPartitioner : public vtkPartitionedDataSetCollectionAlgorithm
{
public:
  static vtkBuildingPartitioner* New();
  vtkTypeMacro(vtkBuildingPartitioner, vtkPartitionedDataSetCollectionAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkBuildingPartitioner() = default;
  ~vtkBuildingPartitioner() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkBuildingPartitioner(const vtkBuildingPartitioner&) = delete;
  void operator=(const vtkBuildingPartitioner&) = delete;
};

#endif
