// SPDX-License-Identifier: BSD-3-Clause
#include "vtkBuildingStyleGeometry.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <map>
#include <utility>
#include <vector>

vtkStandardNewMacro(vtkBuildingStyleGeometry);

int vtkBuildingStyleGeometry::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->DuplicatedPoints = 0;
  auto* building = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("BuildingIndex"));
  if (!building || building->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    vtkErrorMacro("input has no BuildingIndex cell array with a value for every cell");
    return 0;
  }
  const vtkIdType np = input->GetNumberOfPoints();
  std::vector<int> owner(np, -1);
  vtkCellArray* in = input->GetPolys();
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  // First pass: each point's building, and whether any point is shared
  // between buildings. Where none is (the crease filter's per-corner
  // triangles, or a file whose buildings share no corner) the points and
  // polygons are passed on as they are instead of copied.
  bool shared = false;
  {
    vtkNew<vtkIdList> cell;
    vtkIdType cellId = firstPoly;
    for (in->InitTraversal(); in->GetNextCell(cell); ++cellId)
    {
      const int b = building->GetValue(cellId);
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        int& o = owner[cell->GetId(k)];
        if (o == -1)
          o = b;
        else if (o != b)
          shared = true;
      }
    }
  }
  std::map<std::pair<vtkIdType, int>, vtkIdType> copies;
  vtkSmartPointer<vtkPoints> points = input->GetPoints();
  vtkSmartPointer<vtkCellArray> polys = in;
  std::vector<vtkIdType> copyOf; // for each added point, its original
  if (shared)
  {
    points = vtkSmartPointer<vtkPoints>::New();
    if (input->GetPoints())
      points->DeepCopy(input->GetPoints());
    polys = vtkSmartPointer<vtkCellArray>::New();
    // Each point stays with its first building (the first pass's owner); a
    // later building's use of it gets a copy.
    vtkNew<vtkIdList> cell;
    vtkIdType cellId = firstPoly;
    for (in->InitTraversal(); in->GetNextCell(cell); ++cellId)
    {
      const int b = building->GetValue(cellId);
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        const vtkIdType p = cell->GetId(k);
        if (owner[p] != b)
        {
          auto it = copies.find({ p, b });
          if (it == copies.end())
          {
            const vtkIdType q = points->InsertNextPoint(points->GetPoint(p));
            copyOf.push_back(p);
            it = copies.emplace(std::make_pair(p, b), q).first;
          }
          cell->SetId(k, it->second);
        }
      }
      polys->InsertNextCell(cell);
    }
  }
  else if (!points)
    points = vtkSmartPointer<vtkPoints>::New();
  this->DuplicatedPoints = static_cast<vtkIdType>(copyOf.size());

  vtkPointData* outPD = output->GetPointData();
  if (copyOf.empty())
    outPD->PassData(input->GetPointData());
  else
  {
    outPD->CopyAllocate(input->GetPointData(), points->GetNumberOfPoints());
    for (vtkIdType p = 0; p < np; ++p)
      outPD->CopyData(input->GetPointData(), p, p);
    for (std::size_t i = 0; i < copyOf.size(); ++i)
      outPD->CopyData(input->GetPointData(), copyOf[i], np + static_cast<vtkIdType>(i));
  }
  vtkNew<vtkFloatArray> index;
  index->SetName("StyleBuildingIndex");
  index->SetNumberOfTuples(np + static_cast<vtkIdType>(copyOf.size()));
  for (vtkIdType p = 0; p < np; ++p)
    index->SetValue(p, static_cast<float>(owner[p]));
  for (const auto& c : copies)
    index->SetValue(c.second, static_cast<float>(c.first.second));
  outPD->AddArray(index);

  output->SetPoints(points);
  output->SetPolys(polys);
  // Only polygons are kept, so the cell ids of the input's polygons shift
  // down when it also has vertices or lines.
  if (input->GetNumberOfVerts() + input->GetNumberOfLines() == 0)
    output->GetCellData()->PassData(input->GetCellData());
  else
  {
    const vtkIdType first = input->GetNumberOfVerts() + input->GetNumberOfLines();
    output->GetCellData()->CopyAllocate(input->GetCellData(), polys->GetNumberOfCells());
    for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c)
      output->GetCellData()->CopyData(input->GetCellData(), first + c, c);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}

void vtkBuildingStyleGeometry::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DuplicatedPoints (last update): " << this->DuplicatedPoints << "\n";
}
