#include "vtkCreaseLines.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkCreaseLines);

namespace
{
struct GridKey
{
  long long X, Y, Z;
  bool operator==(const GridKey& o) const { return X == o.X && Y == o.Y && Z == o.Z; }
};
struct GridHash
{
  std::size_t operator()(const GridKey& k) const
  {
    return std::hash<long long>()(k.X * 73856093LL ^ k.Y * 19349663LL ^ k.Z * 83492791LL);
  }
};
struct EdgeUse
{
  vtkIdType FirstCell = -1;
  vtkIdType FirstA = -1, FirstB = -1; // original point ids of the first use
  int Count = 0;
  bool Crease = false;
};
}

int vtkCreaseLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  auto* building = vtkIntArray::SafeDownCast(input->GetCellData()->GetArray("BuildingIndex"));
  if (!building)
  {
    vtkErrorMacro("input has no BuildingIndex cell array");
    return 0;
  }
  vtkPoints* points = input->GetPoints();
  const vtkIdType np = input->GetNumberOfPoints();
  if (!points || np == 0)
    return 1;

  // Vertices merged on a grid: rings of neighbouring polygons share corners.
  std::vector<vtkIdType> merged(np);
  {
    std::unordered_map<GridKey, vtkIdType, GridHash> grid;
    grid.reserve(static_cast<std::size_t>(np));
    const double inv = 1.0 / this->MergeTolerance;
    for (vtkIdType p = 0; p < np; ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      const GridKey key{ std::llround(x[0] * inv), std::llround(x[1] * inv), std::llround(x[2] * inv) };
      merged[p] = grid.emplace(key, static_cast<vtkIdType>(grid.size())).first->second;
    }
  }

  const double cosLimit = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
  std::unordered_map<unsigned long long, EdgeUse> edges;
  std::vector<std::array<double, 3>> normals(input->GetNumberOfCells(), { 0.0, 0.0, 0.0 });
  vtkCellArray* polys = input->GetPolys();
  vtkNew<vtkIdList> cell;
  vtkIdType cellId = input->GetNumberOfVerts() + input->GetNumberOfLines();
  for (polys->InitTraversal(); polys->GetNextCell(cell); ++cellId)
  {
    const vtkIdType n = cell->GetNumberOfIds();
    if (n < 3)
      continue;
    double normal[3];
    vtkPolygon::ComputeNormal(points, static_cast<int>(n), cell->GetPointer(0), normal);
    if (vtkMath::Norm(normal) < 0.5) // degenerate face: its edges say nothing
      continue;
    normals[cellId] = { normal[0], normal[1], normal[2] };
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = cell->GetId(k), b = cell->GetId((k + 1) % n);
      vtkIdType ma = merged[a], mb = merged[b];
      if (ma == mb)
        continue;
      if (ma > mb)
        std::swap(ma, mb);
      EdgeUse& use = edges[(static_cast<unsigned long long>(ma) << 32) | static_cast<unsigned long long>(mb)];
      if (use.Count == 0)
      {
        use.FirstCell = cellId;
        use.FirstA = a;
        use.FirstB = b;
      }
      else
      {
        const auto& m = normals[use.FirstCell];
        // Unoriented normals: the winding of CityGML rings is not reliable.
        if (std::abs(vtkMath::Dot(m.data(), normal)) < cosLimit)
          use.Crease = true;
      }
      ++use.Count;
    }
  }

  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToFloat();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> lineBuilding;
  lineBuilding->SetName("BuildingIndex");
  vtkNew<vtkFloatArray> pointBuilding;
  pointBuilding->SetName("StyleBuildingIndex");
  for (const auto& entry : edges)
  {
    const EdgeUse& use = entry.second;
    const bool border = use.Count == 1 && this->BorderEdges;
    if (!use.Crease && !border)
      continue;
    const int b = building->GetValue(use.FirstCell);
    const vtkIdType ids[2] = { outPoints->InsertNextPoint(points->GetPoint(use.FirstA)),
      outPoints->InsertNextPoint(points->GetPoint(use.FirstB)) };
    lines->InsertNextCell(2, ids);
    lineBuilding->InsertNextValue(b);
    pointBuilding->InsertNextValue(static_cast<float>(b));
    pointBuilding->InsertNextValue(static_cast<float>(b));
  }
  output->SetPoints(outPoints);
  output->SetLines(lines);
  output->GetCellData()->AddArray(lineBuilding);
  output->GetPointData()->AddArray(pointBuilding);
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}

void vtkCreaseLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "BorderEdges: " << this->BorderEdges << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
}
