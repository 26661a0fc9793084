// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensCityInput.h"

#include "vtkAlgorithm.h"
#include "vtkAppendPolyData.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"

#include <algorithm>

namespace urbanlens_pv
{
vtkSmartPointer<vtkPolyData> CityPolyData(vtkDataObject* input)
{
  if (auto* poly = vtkPolyData::SafeDownCast(input))
    return poly;
  auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(input);
  if (!collection)
    return nullptr;
  vtkNew<vtkAppendPolyData> append;
  vtkPolyData* first = nullptr;
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(collection->NewTreeIterator());
  it->SkipEmptyNodesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
  {
    auto* piece = vtkPolyData::SafeDownCast(it->GetCurrentDataObject());
    // An empty piece (a building of another rank, or none read at the LoD)
    // would make vtkAppendPolyData drop the arrays the others have.
    if (!piece || piece->GetNumberOfCells() == 0)
      continue;
    append->AddInputData(piece);
    first = first ? first : piece;
  }
  vtkSmartPointer<vtkPolyData> city = vtkSmartPointer<vtkPolyData>::New();
  if (first)
  {
    append->Update();
    city->ShallowCopy(append->GetOutput());
  }
  // Every piece carries the reader's field data (georeference, BuildingIds);
  // the collection too, for a rank that holds no building.
  city->GetFieldData()->ShallowCopy(first ? first->GetFieldData() : collection->GetFieldData());
  return city;
}

vtkSmartPointer<vtkPolyData> CityInput(vtkAlgorithm* filter, vtkInformationVector** inputVector)
{
  vtkInformation* info = inputVector[0]->GetInformationObject(0);
  vtkSmartPointer<vtkPolyData> city =
    CityPolyData(info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr);
  if (!city)
    vtkErrorWithObjectMacro(
      filter, << "the input is not an UrbanLens city (polydata or partitions)");
  return city;
}

int FindBuilding(vtkPolyData* city, const std::string& id, std::string& error)
{
  auto* ids = city
    ? vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"))
    : nullptr;
  if (!ids || ids->GetNumberOfValues() == 0)
  {
    error = "the input has no buildings (field array BuildingIds): connect an UrbanLens reader";
    return -1;
  }
  if (id.empty())
  {
    if (ids->GetNumberOfValues() == 1)
      return 0;
    error = "the input has " + std::to_string(ids->GetNumberOfValues()) +
      " buildings: set BuildingId (e.g. " + ids->GetValue(0) + ")";
    return -1;
  }
  for (vtkIdType b = 0; b < ids->GetNumberOfValues(); ++b)
    if (ids->GetValue(b) == id)
      return static_cast<int>(b);
  error = "no building '" + id + "' (e.g. ";
  for (vtkIdType b = 0; b < ids->GetNumberOfValues() && b < 3; ++b)
    error += (b ? ", " : "") + ids->GetValue(b);
  error += ")";
  return -1;
}

int RequestedPieces(vtkInformation* outInfo)
{
  if (!outInfo || !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()))
    return 1;
  return std::max(1, outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()));
}
}
