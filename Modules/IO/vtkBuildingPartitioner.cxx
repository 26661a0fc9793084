// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBuildingPartitioner.h"

#include "vtkCellData.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkBuildingPartitioner);

int vtkBuildingPartitioner::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkBuildingPartitioner::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPartitionedDataSetCollection* output = vtkPartitionedDataSetCollection::GetData(outputVector);
  vtkDataArray* index = input ? input->GetCellData()->GetArray("BuildingIndex") : nullptr;
  if (!index)
  {
    vtkErrorMacro(<< "the input has no BuildingIndex cell array (connect a building reader)");
    return 0;
  }
  auto* ids = vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BuildingIds"));
  vtkIdType buildings = ids ? ids->GetNumberOfValues() : 0;
  const vtkIdType cells = input->GetNumberOfCells();
  for (vtkIdType c = 0; c < cells; ++c)
    buildings = std::max<vtkIdType>(buildings, static_cast<vtkIdType>(index->GetTuple1(c)) + 1);

  // One pass sorts the cell ids by building; a negative index (no building)
  // belongs to none and is left out, as no partition could name it.
  std::vector<vtkSmartPointer<vtkIdList>> members(static_cast<std::size_t>(buildings));
  for (auto& list : members)
    list = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < cells; ++c)
  {
    const vtkIdType b = static_cast<vtkIdType>(index->GetTuple1(c));
    if (b >= 0)
      members[static_cast<std::size_t>(b)]->InsertNextId(c);
  }
  output->SetNumberOfPartitionedDataSets(static_cast<unsigned int>(buildings));
  for (vtkIdType b = 0; b < buildings; ++b)
  {
    vtkNew<vtkPolyData> piece;
    // CopyCells copies point and cell data only into arrays laid out first.
    vtkIdList* cellIds = members[static_cast<std::size_t>(b)];
    piece->AllocateCopy(input);
    piece->GetPointData()->CopyAllocate(input->GetPointData());
    piece->GetCellData()->CopyAllocate(input->GetCellData(), cellIds->GetNumberOfIds());
    piece->CopyCells(input, cellIds);
    piece->GetFieldData()->ShallowCopy(input->GetFieldData());
    vtkNew<vtkPartitionedDataSet> partitions;
    partitions->SetPartition(0, piece);
    output->SetPartitionedDataSet(static_cast<unsigned int>(b), partitions);
    if (ids && b < ids->GetNumberOfValues())
      output->GetMetaData(static_cast<unsigned int>(b))
        ->Set(vtkCompositeDataSet::NAME(), ids->GetValue(b).c_str());
    this->UpdateProgress(static_cast<double>(b + 1) / static_cast<double>(buildings));
  }
  return 1;
}

void vtkBuildingPartitioner::PrintSelf(ostream& os, vtkIndent indent)
{
  // No settings: the partition follows the input's BuildingIndex alone.
  this->Superclass::PrintSelf(os, indent);
}
