// SPDX-License-Identifier: BSD-3-Clause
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
  if (!building || building->GetNumberOfTuples() < input->GetNumberOfCells())
  {
    vtkErrorMacro("input has no BuildingIndex cell array with a value for every cell");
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
      const GridKey key{ std::llround(x[0] * inv), std::llround(x[1] * inv),
        std::llround(x[2] * inv) };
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
      EdgeUse& use =
        edges[(static_cast<unsigned long long>(ma) << 32) | static_cast<unsigned long long>(mb)];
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

  // The kept edges, by merged vertex.
  struct Kept
  {
    vtkIdType A, B; // merged ids
    int Building;
    bool Done = false;
  };
  std::vector<Kept> kept;
  std::vector<vtkIdType> corner(np, -1); // merged id -> an original point there
  for (const auto& entry : edges)
  {
    const EdgeUse& use = entry.second;
    const bool border = use.Count == 1 && this->BorderEdges;
    if (!use.Crease && !border)
      continue;
    const vtkIdType ma = merged[use.FirstA], mb = merged[use.FirstB];
    corner[ma] = use.FirstA;
    corner[mb] = use.FirstB;
    kept.push_back({ ma, mb, building->GetValue(use.FirstCell) });
  }
  // Collinear runs: CityGML rings often split one straight edge at vertices
  // of neighbouring polygons. A vertex where exactly two edges of one
  // building meet in a straight line joins them, so a run is one line.
  std::unordered_map<unsigned long long, std::vector<std::size_t>> incident;
  auto key = [](vtkIdType v, int b) {
    return (static_cast<unsigned long long>(v) << 24) ^
      static_cast<unsigned long long>(b & 0xffffff);
  };
  for (std::size_t e = 0; e < kept.size(); ++e)
  {
    incident[key(kept[e].A, kept[e].Building)].push_back(e);
    incident[key(kept[e].B, kept[e].Building)].push_back(e);
  }
  auto point = [&](vtkIdType m, double x[3]) { points->GetPoint(corner[m], x); };
  // The other edge through v when v joins two collinear edges, else -1.
  auto through = [&](vtkIdType v, std::size_t e) -> long long {
    if (!this->MergeCollinear)
      return -1;
    const auto& list = incident[key(v, kept[e].Building)];
    if (list.size() != 2)
      return -1;
    const std::size_t f = list[0] == e ? list[1] : list[0];
    double pv[3], pe[3], pf[3];
    point(v, pv);
    point(kept[e].A == v ? kept[e].B : kept[e].A, pe);
    point(kept[f].A == v ? kept[f].B : kept[f].A, pf);
    double u[3], w[3];
    vtkMath::Subtract(pe, pv, u);
    vtkMath::Subtract(pf, pv, w);
    const double nu = vtkMath::Norm(u), nw = vtkMath::Norm(w);
    if (nu <= 0.0 || nw <= 0.0)
      return -1;
    // Opposite directions within about half a degree.
    return vtkMath::Dot(u, w) / (nu * nw) < -0.99996 ? static_cast<long long>(f) : -1;
  };

  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToFloat();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> lineBuilding;
  lineBuilding->SetName("BuildingIndex");
  vtkNew<vtkFloatArray> pointBuilding;
  pointBuilding->SetName("StyleBuildingIndex");
  for (std::size_t e = 0; e < kept.size(); ++e)
  {
    if (kept[e].Done)
      continue;
    kept[e].Done = true;
    // Walk to both ends of the run.
    vtkIdType ends[2] = { kept[e].A, kept[e].B };
    for (int side = 0; side < 2; ++side)
    {
      std::size_t current = e;
      long long next;
      while ((next = through(ends[side], current)) >= 0 && !kept[next].Done)
      {
        kept[next].Done = true;
        ends[side] = kept[next].A == ends[side] ? kept[next].B : kept[next].A;
        current = static_cast<std::size_t>(next);
      }
    }
    const int b = kept[e].Building;
    const vtkIdType ids[2] = { outPoints->InsertNextPoint(points->GetPoint(corner[ends[0]])),
      outPoints->InsertNextPoint(points->GetPoint(corner[ends[1]])) };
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
  this->MergedEdges = static_cast<vtkIdType>(kept.size()) - lines->GetNumberOfCells();
  return 1;
}

void vtkCreaseLines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "BorderEdges: " << this->BorderEdges << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "MergeCollinear: " << this->MergeCollinear << "\n";
  os << indent << "MergedEdges (last update): " << this->MergedEdges << "\n";
}
