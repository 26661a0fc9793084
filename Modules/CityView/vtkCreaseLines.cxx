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

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkCreaseLines);

vtkCreaseLines::vtkCreaseLines()
{
  this->SetNumberOfOutputPorts(2);
}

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
  vtkIdType FirstCell = -1, SecondCell = -1;
  vtkIdType FirstA = -1, FirstB = -1;               // original point ids of the first use
  bool FirstForward = false, SecondForward = false; // traversed from the lower merged id
  int Count = 0;
  bool UnorientedCrease = false; // some later use's plane differs from the first's
  bool Crease = false;
};

// Signed volume (x6) of a polygon's fan against the point c.
double FanVolume(vtkPoints* points, vtkIdType n, const vtkIdType* ids, const double c[3])
{
  double p0[3], p1[3], p2[3], cross[3];
  points->GetPoint(ids[0], p0);
  vtkMath::Subtract(p0, c, p0);
  double volume = 0.0;
  for (vtkIdType k = 1; k + 1 < n; ++k)
  {
    points->GetPoint(ids[k], p1);
    points->GetPoint(ids[k + 1], p2);
    vtkMath::Subtract(p1, c, p1);
    vtkMath::Subtract(p2, c, p2);
    vtkMath::Cross(p1, p2, cross);
    volume += vtkMath::Dot(p0, cross);
  }
  return volume;
}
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
  const vtkIdType numCells = input->GetNumberOfCells();
  std::unordered_map<unsigned long long, EdgeUse> edges;
  std::vector<std::array<double, 3>> normals(numCells, { 0.0, 0.0, 0.0 });
  std::vector<char> valid(numCells, 0);
  vtkCellArray* polys = input->GetPolys();
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  vtkNew<vtkIdList> cell;
  vtkIdType cellId = firstPoly;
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
    valid[cellId] = 1;
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = cell->GetId(k), b = cell->GetId((k + 1) % n);
      vtkIdType ma = merged[a], mb = merged[b];
      if (ma == mb)
        continue;
      const bool forward = ma < mb;
      if (ma > mb)
        std::swap(ma, mb);
      EdgeUse& use =
        edges[(static_cast<unsigned long long>(ma) << 32) | static_cast<unsigned long long>(mb)];
      if (use.Count == 0)
      {
        use.FirstCell = cellId;
        use.FirstA = a;
        use.FirstB = b;
        use.FirstForward = forward;
      }
      else
      {
        if (use.Count == 1)
        {
          use.SecondCell = cellId;
          use.SecondForward = forward;
        }
        const auto& m = normals[use.FirstCell];
        if (std::abs(vtkMath::Dot(m.data(), normal)) < cosLimit)
          use.UnorientedCrease = true;
      }
      ++use.Count;
    }
  }

  // CityGML rings are not wound reliably, so the faces are oriented first,
  // as vtkPolyDataNormals' consistency and auto-orientation do: across each
  // edge of exactly two faces of one building the neighbour is flipped to
  // traverse the edge the other way, then each connected piece is flipped
  // as a whole where its signed volume is negative (inward). The dihedral
  // angle is then the angle between the oriented normals: up to 180°, so a
  // steep roof's ridge or an acute plan corner is one, and a feature angle
  // of 90° or more still finds the sharper edges.
  std::vector<vtkIdType> adjacencyStart(numCells + 1, 0);
  std::vector<std::pair<vtkIdType, bool>> adjacency; // neighbour, flipped relative to me
  {
    std::vector<std::array<vtkIdType, 2>> pairs;
    std::vector<bool> pairFlip;
    for (const auto& entry : edges)
    {
      const EdgeUse& use = entry.second;
      if (use.Count != 2 || use.FirstCell == use.SecondCell ||
        building->GetValue(use.FirstCell) != building->GetValue(use.SecondCell))
        continue;
      pairs.push_back({ use.FirstCell, use.SecondCell });
      // Consistent neighbours traverse a shared edge in opposite directions.
      pairFlip.push_back(use.FirstForward == use.SecondForward);
    }
    for (const auto& pr : pairs)
    {
      ++adjacencyStart[pr[0] + 1];
      ++adjacencyStart[pr[1] + 1];
    }
    for (vtkIdType c = 0; c < numCells; ++c)
      adjacencyStart[c + 1] += adjacencyStart[c];
    adjacency.resize(adjacencyStart[numCells]);
    std::vector<vtkIdType> fill(adjacencyStart.begin(), adjacencyStart.end() - 1);
    for (std::size_t i = 0; i < pairs.size(); ++i)
    {
      adjacency[fill[pairs[i][0]]++] = { pairs[i][1], pairFlip[i] };
      adjacency[fill[pairs[i][1]]++] = { pairs[i][0], pairFlip[i] };
    }
  }
  std::vector<signed char> orientation(numCells, 0);
  std::vector<int> piece(numCells, -1);
  int pieces = 0;
  {
    std::vector<vtkIdType> queue;
    for (vtkIdType c = 0; c < numCells; ++c)
    {
      if (!valid[c] || piece[c] >= 0)
        continue;
      orientation[c] = 1;
      piece[c] = pieces;
      queue.assign(1, c);
      for (std::size_t q = 0; q < queue.size(); ++q)
      {
        const vtkIdType f = queue[q];
        for (vtkIdType k = adjacencyStart[f]; k < adjacencyStart[f + 1]; ++k)
        {
          const vtkIdType g = adjacency[k].first;
          if (piece[g] >= 0)
            continue; // a conflict (non-orientable piece) keeps the first choice
          orientation[g] =
            static_cast<signed char>(adjacency[k].second ? -orientation[f] : orientation[f]);
          piece[g] = pieces;
          queue.push_back(g);
        }
      }
      ++pieces;
    }
  }
  {
    // Outward: the signed volume of each piece against its own centroid
    // (also meaningful for shells left open, e.g. without a ground surface).
    std::vector<std::array<double, 4>> centroid(pieces, { 0.0, 0.0, 0.0, 0.0 });
    cellId = firstPoly;
    for (polys->InitTraversal(); polys->GetNextCell(cell); ++cellId)
    {
      if (!valid[cellId])
        continue;
      auto& c = centroid[piece[cellId]];
      for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
      {
        double x[3];
        points->GetPoint(cell->GetId(k), x);
        c = { c[0] + x[0], c[1] + x[1], c[2] + x[2], c[3] + 1.0 };
      }
    }
    std::vector<double> volume(pieces, 0.0);
    cellId = firstPoly;
    for (polys->InitTraversal(); polys->GetNextCell(cell); ++cellId)
    {
      if (!valid[cellId])
        continue;
      const auto& c = centroid[piece[cellId]];
      const double centre[3] = { c[0] / c[3], c[1] / c[3], c[2] / c[3] };
      volume[piece[cellId]] += orientation[cellId] *
        FanVolume(points, cell->GetNumberOfIds(), cell->GetPointer(0), centre);
    }
    for (vtkIdType c = 0; c < numCells; ++c)
      if (valid[c] && volume[piece[c]] < 0.0)
        orientation[c] = static_cast<signed char>(-orientation[c]);
  }
  for (auto& entry : edges)
  {
    EdgeUse& use = entry.second;
    if (use.Count == 2 && use.FirstCell != use.SecondCell)
    {
      const auto& m = normals[use.FirstCell];
      const auto& o = normals[use.SecondCell];
      use.Crease = orientation[use.FirstCell] * orientation[use.SecondCell] *
          vtkMath::Dot(m.data(), o.data()) <
        cosLimit;
    }
    else if (use.Count > 2)
      // Three or more faces (e.g. a party wall's edge): which two form the
      // surface is not known, so the unoriented test stays.
      use.Crease = use.UnorientedCrease;
  }

  auto isKept = [&](const EdgeUse& use) {
    return use.Crease || (use.Count == 1 && this->BorderEdges);
  };
  if (this->GenerateSurfaceEdges)
  {
    // Port 1: every triangle with its own corners, so that a corner can say
    // 0 for one triangle's crease edge and 1 for its neighbour's diagonal.
    vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
    vtkIdType triangles = 0;
    for (polys->InitTraversal(); polys->GetNextCell(cell);)
      triangles += std::max<vtkIdType>(cell->GetNumberOfIds() - 2, 0);
    vtkNew<vtkPoints> surfacePoints;
    surfacePoints->SetDataType(points->GetDataType());
    surfacePoints->Allocate(3 * triangles);
    vtkNew<vtkCellArray> surfaceTriangles;
    surfaceTriangles->AllocateExact(triangles, 3 * triangles);
    vtkPointData* outPD = surface->GetPointData();
    vtkCellData* outCD = surface->GetCellData();
    outPD->CopyAllocate(input->GetPointData(), 3 * triangles);
    outCD->CopyAllocate(input->GetCellData(), triangles);
    vtkNew<vtkFloatArray> edgeDistance;
    edgeDistance->SetName("StyleCreaseEdge");
    edgeDistance->SetNumberOfComponents(3);
    edgeDistance->SetNumberOfTuples(3 * triangles);
    auto marked = [&](vtkIdType a, vtkIdType b) {
      vtkIdType ma = merged[a], mb = merged[b];
      if (ma == mb)
        return false;
      if (ma > mb)
        std::swap(ma, mb);
      const auto it = edges.find(
        (static_cast<unsigned long long>(ma) << 32) | static_cast<unsigned long long>(mb));
      return it != edges.end() && isKept(it->second);
    };
    vtkIdType outCell = 0;
    cellId = firstPoly;
    for (polys->InitTraversal(); polys->GetNextCell(cell); ++cellId)
    {
      const vtkIdType n = cell->GetNumberOfIds();
      // A fan: only its outer edges (k, k + 1), the first and the last are
      // the polygon's own; the others are diagonals inside the plane.
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        const vtkIdType corner[3] = { cell->GetId(0), cell->GetId(k), cell->GetId(k + 1) };
        const bool own[3] = { k == 1, true, k + 2 == n };
        vtkIdType ids[3];
        for (int c = 0; c < 3; ++c)
        {
          ids[c] = surfacePoints->InsertNextPoint(points->GetPoint(corner[c]));
          outPD->CopyData(input->GetPointData(), corner[c], ids[c]);
        }
        for (int e = 0; e < 3; ++e)
        {
          const bool line = valid[cellId] && own[e] && marked(corner[e], corner[(e + 1) % 3]);
          for (int c = 0; c < 3; ++c)
            edgeDistance->SetTypedComponent(ids[c], e, !line || c == (e + 2) % 3 ? 1.f : 0.f);
        }
        surfaceTriangles->InsertNextCell(3, ids);
        outCD->CopyData(input->GetCellData(), cellId, outCell++);
      }
    }
    surface->SetPoints(surfacePoints);
    surface->SetPolys(surfaceTriangles);
    outPD->AddArray(edgeDistance);
    surface->GetFieldData()->PassData(input->GetFieldData());
  }
  if (!this->GenerateLines)
  {
    output->GetFieldData()->PassData(input->GetFieldData());
    this->MergedEdges = 0;
    return 1;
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
    if (!isKept(use))
      continue;
    const vtkIdType ma = merged[use.FirstA], mb = merged[use.FirstB];
    corner[ma] = use.FirstA;
    corner[mb] = use.FirstB;
    kept.push_back({ ma, mb, building->GetValue(use.FirstCell) });
  }
  // Collinear runs: CityGML rings often split one straight edge at vertices
  // of neighbouring polygons. A vertex where exactly two edges of one
  // building meet in a straight line joins them, so a run is one line.
  // (vertex and building, edge) sorted: the edges at a vertex are one range,
  // in increasing edge order. A hash map of vectors cost one heap block per
  // vertex (1.5 M at 100 000 buildings) and a quarter of the stage's time.
  auto key = [](vtkIdType v, int b) {
    return (static_cast<unsigned long long>(v) << 24) ^
      static_cast<unsigned long long>(b & 0xffffff);
  };
  std::vector<std::pair<unsigned long long, std::size_t>> incident;
  incident.reserve(2 * kept.size());
  for (std::size_t e = 0; e < kept.size(); ++e)
  {
    incident.emplace_back(key(kept[e].A, kept[e].Building), e);
    incident.emplace_back(key(kept[e].B, kept[e].Building), e);
  }
  std::sort(incident.begin(), incident.end());
  auto point = [&](vtkIdType m, double x[3]) { points->GetPoint(corner[m], x); };
  // The other edge through v when v joins two collinear edges, else -1.
  auto through = [&](vtkIdType v, std::size_t e) -> long long {
    if (!this->MergeCollinear)
      return -1;
    const unsigned long long k = key(v, kept[e].Building);
    const auto first =
      std::lower_bound(incident.begin(), incident.end(), std::make_pair(k, std::size_t(0)));
    if (incident.end() - first < 2 || first[0].first != k || first[1].first != k ||
      (incident.end() - first > 2 && first[2].first == k))
      return -1;
    const std::size_t f = first[0].second == e ? first[1].second : first[0].second;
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
  os << indent << "GenerateSurfaceEdges: " << this->GenerateSurfaceEdges << "\n";
  os << indent << "GenerateLines: " << this->GenerateLines << "\n";
  os << indent << "MergedEdges (last update): " << this->MergedEdges << "\n";
}
