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
#include "vtkSMPTools.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

vtkStandardNewMacro(vtkCreaseLines);

vtkCreaseLines::vtkCreaseLines()
{
  this->SetNumberOfOutputPorts(2);
}

namespace
{
// One use of an edge by a polygon: the edge from the polygon's corner K to
// corner K + 1, keyed by its two merged vertices (lower first). Sorted by
// key, the uses of one edge are one run, in the polygons' order: the first
// use is the first polygon's. 16 bytes: at 100 000 buildings there are ~5 M
// uses, where a hash map of edges held ~3x as much in small heap blocks.
struct EdgeUse
{
  unsigned long long Key;
  std::uint32_t Poly; // index among the polygons
  std::uint32_t K;    // the corner, and in the top bit: traversed from the lower merged id
  std::uint32_t Corner() const { return this->K & 0x7fffffffu; }
  bool Forward() const { return (this->K >> 31) != 0; }
  bool operator<(const EdgeUse& o) const
  {
    return Key != o.Key ? Key < o.Key : (Poly != o.Poly ? Poly < o.Poly : Corner() < o.Corner());
  }
};

// A kept edge for the joined lines of port 0.
struct Kept
{
  vtkIdType A, B;           // merged ids
  vtkIdType PointA, PointB; // an original point at each
  int Building;
  bool Done = false;
};

// The polygons' connectivity as flat offsets and ids, without a copy where
// the cell array already stores 64-bit ids.
struct FlatPolygons
{
  const vtkIdType* Offsets = nullptr;
  const vtkIdType* Ids = nullptr;
  vtkIdType Count = 0;
  std::vector<vtkIdType> OwnOffsets, OwnIds;
  explicit FlatPolygons(vtkCellArray* polys)
  {
    static_assert(sizeof(vtkIdType) == sizeof(vtkTypeInt64), "64-bit ids");
    this->Count = polys->GetNumberOfCells();
    if (polys->IsStorage64Bit())
    {
      this->Offsets = reinterpret_cast<const vtkIdType*>(polys->GetOffsetsArray64()->GetPointer(0));
      this->Ids =
        reinterpret_cast<const vtkIdType*>(polys->GetConnectivityArray64()->GetPointer(0));
      return;
    }
    auto* offsets = polys->GetOffsetsArray32();
    auto* ids = polys->GetConnectivityArray32();
    this->OwnOffsets.assign(offsets->GetPointer(0), offsets->GetPointer(0) + this->Count + 1);
    this->OwnIds.assign(ids->GetPointer(0), ids->GetPointer(0) + ids->GetNumberOfValues());
    this->Offsets = this->OwnOffsets.data();
    this->Ids = this->OwnIds.data();
  }
  vtkIdType Size(vtkIdType poly) const { return this->Offsets[poly + 1] - this->Offsets[poly]; }
  const vtkIdType* Cell(vtkIdType poly) const { return this->Ids + this->Offsets[poly]; }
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

// Vertices merged on a grid of the given step: rings of neighbouring
// polygons share corners. Ids are the ranks of the distinct grid cells.
std::vector<vtkIdType> MergeOnGrid(vtkPoints* points, double step)
{
  const vtkIdType np = points->GetNumberOfPoints();
  struct Cell
  {
    long long X, Y, Z;
    vtkIdType Point;
    bool operator<(const Cell& o) const
    {
      return X != o.X ? X < o.X : (Y != o.Y ? Y < o.Y : (Z != o.Z ? Z < o.Z : Point < o.Point));
    }
  };
  std::vector<Cell> cells(static_cast<std::size_t>(np));
  const double inv = 1.0 / step;
  vtkSMPTools::For(0, np, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType p = begin; p < end; ++p)
    {
      double x[3];
      points->GetPoint(p, x);
      cells[p] = { std::llround(x[0] * inv), std::llround(x[1] * inv), std::llround(x[2] * inv),
        p };
    }
  });
  vtkSMPTools::Sort(cells.begin(), cells.end());
  std::vector<vtkIdType> merged(static_cast<std::size_t>(np));
  vtkIdType next = -1;
  for (std::size_t i = 0; i < cells.size(); ++i)
  {
    if (i == 0 || cells[i].X != cells[i - 1].X || cells[i].Y != cells[i - 1].Y ||
      cells[i].Z != cells[i - 1].Z)
      ++next;
    merged[cells[i].Point] = next;
  }
  return merged;
}

void WriteSurfaceEdges(vtkPolyData* input, const vtkIdType* offsets, const vtkIdType* ids,
  vtkIdType numPolys, vtkIdType firstPoly, const std::vector<char>& valid,
  const std::vector<char>& marked, vtkPolyData* surface)
{
  // Every triangle with its own corners, so that a corner can say 0 for one
  // triangle's crease edge and 1 for its neighbour's diagonal.
  // Each polygon's first triangle: the polygons are written in parallel.
  std::vector<vtkIdType> firstTriangle(static_cast<std::size_t>(numPolys) + 1, 0);
  // Cell data passed on as it is where the cells are these triangles alone.
  bool allTriangles = firstPoly == 0 && input->GetNumberOfStrips() == 0;
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    const vtkIdType n = offsets[c + 1] - offsets[c];
    firstTriangle[c + 1] = firstTriangle[c] + std::max<vtkIdType>(n - 2, 0);
    allTriangles = allTriangles && n == 3;
  }
  const vtkIdType triangles = firstTriangle[numPolys];
  vtkPoints* points = input->GetPoints();
  vtkNew<vtkPoints> surfacePoints;
  surfacePoints->SetDataType(points->GetDataType());
  surfacePoints->SetNumberOfPoints(3 * triangles);
  // 32-bit ids where they fit: half the memory of the cell array.
  const bool narrow = 3 * triangles < std::numeric_limits<vtkTypeInt32>::max();
  vtkNew<vtkTypeInt32Array> connectivity32, offsets32;
  vtkNew<vtkTypeInt64Array> connectivity64, offsets64;
  if (narrow)
  {
    connectivity32->SetNumberOfValues(3 * triangles);
    offsets32->SetNumberOfValues(triangles + 1);
  }
  else
  {
    connectivity64->SetNumberOfValues(3 * triangles);
    offsets64->SetNumberOfValues(triangles + 1);
  }
  // One float a corner, its index in the triangle plus 4 x the triangle's
  // mask of marked edges: the vertex shader expands it to the three edge
  // distances. Three floats a corner were 58 MB at 100 000 buildings, and
  // the array is held again in the vertex buffer and by the driver.
  vtkNew<vtkFloatArray> edgeDistance;
  edgeDistance->SetName("StyleCreaseEdge");
  edgeDistance->SetNumberOfTuples(3 * triangles);
  // The source of each corner and each triangle, for the point and cell
  // data; copied array by array in blocks (vtkDataSetAttributes' id-list
  // copy), not tuple by tuple through every array.
  std::vector<vtkIdType> cornerSource(static_cast<std::size_t>(3 * triangles));
  std::vector<vtkIdType> triangleSource(allTriangles ? 0 : static_cast<std::size_t>(triangles));
  float* distance = edgeDistance->GetPointer(0);
  vtkTypeInt32* conn32 = narrow ? connectivity32->GetPointer(0) : nullptr;
  vtkTypeInt32* toff32 = narrow ? offsets32->GetPointer(0) : nullptr;
  vtkTypeInt64* conn64 = narrow ? nullptr : connectivity64->GetPointer(0);
  vtkTypeInt64* toff64 = narrow ? nullptr : offsets64->GetPointer(0);
  auto setOffset = [&](vtkIdType i, vtkIdType v) {
    if (narrow)
      toff32[i] = static_cast<vtkTypeInt32>(v);
    else
      toff64[i] = v;
  };
  vtkSMPTools::For(0, numPolys, [&](vtkIdType beginPoly, vtkIdType endPoly) {
    for (vtkIdType c = beginPoly; c < endPoly; ++c)
    {
      const vtkIdType n = offsets[c + 1] - offsets[c];
      const vtkIdType* cell = ids + offsets[c];
      const char* mark = marked.data() + offsets[c];
      vtkIdType t = firstTriangle[c];
      // A fan: only its outer edges (k, k + 1), the first and the last are
      // the polygon's own; the others are diagonals inside the plane.
      for (vtkIdType k = 1; k + 1 < n; ++k, ++t)
      {
        const vtkIdType corner[3] = { cell[0], cell[k], cell[k + 1] };
        // The polygon's edge each triangle edge is: (0,k) is edge 0 for k = 1,
        // (k,k+1) is edge k, (k+1,0) is edge n-1 for k + 2 = n.
        const bool line[3] = { valid[c] && k == 1 && mark[0] != 0, valid[c] && mark[k] != 0,
          valid[c] && k + 2 == n && mark[n - 1] != 0 };
        setOffset(t, 3 * t);
        for (int v = 0; v < 3; ++v)
        {
          const vtkIdType id = 3 * t + v;
          if (narrow)
            conn32[id] = static_cast<vtkTypeInt32>(id);
          else
            conn64[id] = id;
          cornerSource[id] = corner[v];
          double x[3];
          points->GetPoint(corner[v], x); // (the one-argument form is not thread-safe)
          surfacePoints->SetPoint(id, x);
        }
        const int mask = (line[0] ? 1 : 0) | (line[1] ? 2 : 0) | (line[2] ? 4 : 0);
        for (int v = 0; v < 3; ++v)
          distance[3 * t + v] = static_cast<float>(v + 4 * mask);
        if (!allTriangles)
          triangleSource[t] = firstPoly + c;
      }
    }
  });
  setOffset(triangles, 3 * triangles);
  vtkNew<vtkCellArray> surfaceTriangles;
  if (narrow)
    surfaceTriangles->SetData(offsets32, connectivity32);
  else
    surfaceTriangles->SetData(offsets64, connectivity64);

  auto copyBlocks = [](vtkDataSetAttributes* from, vtkDataSetAttributes* to,
                      const std::vector<vtkIdType>& source, vtkIdType count) {
    to->CopyAllocate(from, count);
    if (from->GetNumberOfArrays() == 0)
      return;
    const vtkIdType block = 1 << 16;
    vtkNew<vtkIdList> src, dst;
    for (vtkIdType s = 0; s < count; s += block)
    {
      const vtkIdType m = std::min(block, count - s);
      src->SetNumberOfIds(m);
      dst->SetNumberOfIds(m);
      for (vtkIdType i = 0; i < m; ++i)
      {
        src->SetId(i, source[s + i]);
        dst->SetId(i, s + i);
      }
      to->CopyData(from, src, dst);
    }
  };
  copyBlocks(input->GetPointData(), surface->GetPointData(), cornerSource, 3 * triangles);
  if (allTriangles)
    surface->GetCellData()->PassData(input->GetCellData()); // one triangle a cell, in order
  else
    copyBlocks(input->GetCellData(), surface->GetCellData(), triangleSource, triangles);
  surface->SetPoints(surfacePoints);
  surface->SetPolys(surfaceTriangles);
  surface->GetPointData()->AddArray(edgeDistance);
  surface->GetFieldData()->PassData(input->GetFieldData());
}
}

int vtkCreaseLines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  this->MergedEdges = 0;
  this->NumberOfCreaseLines = 0;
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
  const FlatPolygons polys(input->GetPolys());
  const vtkIdType numPolys = polys.Count;
  if (numPolys >= (vtkIdType(1) << 31) || polys.Offsets[numPolys] >= (vtkIdType(1) << 31))
  {
    vtkErrorMacro("2^31 polygons or polygon corners or more");
    return 0;
  }
  // Cell ids of the input: polygons come after vertices and lines.
  const vtkIdType firstPoly = input->GetNumberOfVerts() + input->GetNumberOfLines();
  auto buildingOf = [&](vtkIdType poly) { return building->GetValue(firstPoly + poly); };

  std::vector<vtkIdType> merged = MergeOnGrid(points, this->MergeTolerance);
  auto key = [&](vtkIdType a, vtkIdType b) {
    vtkIdType ma = merged[a], mb = merged[b];
    if (ma > mb)
      std::swap(ma, mb);
    return (static_cast<unsigned long long>(ma) << 32) | static_cast<unsigned long long>(mb);
  };

  const double cosLimit = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
  std::vector<std::array<double, 3>> normals(numPolys, { 0.0, 0.0, 0.0 });
  std::vector<char> valid(numPolys, 0);
  vtkSMPTools::For(0, numPolys, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType c = begin; c < end; ++c)
    {
      const vtkIdType n = polys.Size(c);
      if (n < 3)
        continue;
      double normal[3];
      vtkPolygon::ComputeNormal(points, static_cast<int>(n), polys.Cell(c), normal);
      if (vtkMath::Norm(normal) < 0.5) // degenerate face: its edges say nothing
        continue;
      normals[c] = { normal[0], normal[1], normal[2] };
      valid[c] = 1;
    }
  });
  std::vector<EdgeUse> uses;
  {
    std::size_t count = 0;
    for (vtkIdType c = 0; c < numPolys; ++c)
      if (valid[c])
        count += static_cast<std::size_t>(polys.Size(c));
    uses.reserve(count);
  }
  for (vtkIdType c = 0; c < numPolys; ++c)
  {
    if (!valid[c])
      continue;
    const vtkIdType n = polys.Size(c);
    const vtkIdType* cell = polys.Cell(c);
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = cell[k], b = cell[(k + 1) % n];
      if (merged[a] != merged[b])
        uses.push_back({ key(a, b), static_cast<std::uint32_t>(c),
          static_cast<std::uint32_t>(k) | (merged[a] < merged[b] ? 0x80000000u : 0u) });
    }
  }
  vtkSMPTools::Sort(uses.begin(), uses.end());
  auto pointsOf = [&](const EdgeUse& u, vtkIdType& a, vtkIdType& b) {
    const vtkIdType n = polys.Size(u.Poly);
    const vtkIdType* cell = polys.Cell(u.Poly);
    a = cell[u.Corner()];
    b = cell[(u.Corner() + 1) % n];
  };

  // CityGML rings are not wound reliably, so the faces are oriented first,
  // as vtkPolyDataNormals' consistency and auto-orientation do: across each
  // edge of exactly two faces of one building the neighbour is flipped to
  // traverse the edge the other way, then each connected piece is flipped
  // as a whole where its signed volume is negative (inward). The dihedral
  // angle is then the angle between the oriented normals: up to 180°, so a
  // steep roof's ridge or an acute plan corner is one, and a feature angle
  // of 90° or more still finds the sharper edges.
  // Neighbours as one array (CSR), each entry the neighbour << 1 | whether
  // it is flipped relative to me: 4 bytes an entry.
  std::vector<vtkIdType> adjacencyStart(numPolys + 1, 0);
  std::vector<std::uint32_t> adjacency;
  {
    // (polygon, polygon << 1 | flip) of each edge shared by two faces of one building.
    std::vector<std::array<std::uint32_t, 2>> pairs;
    for (std::size_t i = 0; i < uses.size();)
    {
      std::size_t j = i + 1;
      while (j < uses.size() && uses[j].Key == uses[i].Key)
        ++j;
      if (j - i == 2 && uses[i].Poly != uses[i + 1].Poly &&
        buildingOf(uses[i].Poly) == buildingOf(uses[i + 1].Poly))
      {
        // Consistent neighbours traverse a shared edge in opposite directions.
        const std::uint32_t flip = uses[i].Forward() == uses[i + 1].Forward() ? 1u : 0u;
        pairs.push_back({ uses[i].Poly, (uses[i + 1].Poly << 1) | flip });
      }
      i = j;
    }
    for (const auto& pr : pairs)
    {
      ++adjacencyStart[pr[0] + 1];
      ++adjacencyStart[(pr[1] >> 1) + 1];
    }
    for (vtkIdType c = 0; c < numPolys; ++c)
      adjacencyStart[c + 1] += adjacencyStart[c];
    adjacency.resize(static_cast<std::size_t>(adjacencyStart[numPolys]));
    std::vector<vtkIdType> fill(adjacencyStart.begin(), adjacencyStart.end() - 1);
    for (const auto& pr : pairs)
    {
      const std::uint32_t other = pr[1] >> 1, flip = pr[1] & 1u;
      adjacency[fill[pr[0]]++] = pr[1];
      adjacency[fill[other]++] = (pr[0] << 1) | flip;
    }
  }
  std::vector<signed char> orientation(numPolys, 0);
  std::vector<int> piece(numPolys, -1);
  int pieces = 0;
  {
    std::vector<vtkIdType> queue;
    for (vtkIdType c = 0; c < numPolys; ++c)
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
          const vtkIdType g = adjacency[k] >> 1;
          if (piece[g] >= 0)
            continue; // a conflict (non-orientable piece) keeps the first choice
          orientation[g] =
            static_cast<signed char>((adjacency[k] & 1u) ? -orientation[f] : orientation[f]);
          piece[g] = pieces;
          queue.push_back(g);
        }
      }
      ++pieces;
    }
  }
  std::vector<vtkIdType>().swap(adjacencyStart);
  std::vector<std::uint32_t>().swap(adjacency);
  {
    // Outward: the signed volume of each piece against its own centroid
    // (also meaningful for shells left open, e.g. without a ground surface).
    std::vector<std::array<double, 4>> centroid(pieces, { 0.0, 0.0, 0.0, 0.0 });
    for (vtkIdType c = 0; c < numPolys; ++c)
    {
      if (!valid[c])
        continue;
      auto& m = centroid[piece[c]];
      const vtkIdType* cell = polys.Cell(c);
      for (vtkIdType k = 0; k < polys.Size(c); ++k)
      {
        double x[3];
        points->GetPoint(cell[k], x);
        m = { m[0] + x[0], m[1] + x[1], m[2] + x[2], m[3] + 1.0 };
      }
    }
    std::vector<double> volume(pieces, 0.0);
    for (vtkIdType c = 0; c < numPolys; ++c)
    {
      if (!valid[c])
        continue;
      const auto& m = centroid[piece[c]];
      const double centre[3] = { m[0] / m[3], m[1] / m[3], m[2] / m[3] };
      volume[piece[c]] += orientation[c] * FanVolume(points, polys.Size(c), polys.Cell(c), centre);
    }
    for (vtkIdType c = 0; c < numPolys; ++c)
      if (valid[c] && volume[piece[c]] < 0.0)
        orientation[c] = static_cast<signed char>(-orientation[c]);
  }

  // Each edge judged once; a kept edge marks every use of it (for port 1)
  // and is listed once, from its first use (for port 0).
  std::vector<char> marked; // by connectivity position of the edge's first corner
  if (this->GenerateSurfaceEdges)
    marked.assign(static_cast<std::size_t>(polys.Offsets[numPolys]), 0);
  std::vector<Kept> kept;
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].Key == uses[i].Key)
      ++j;
    const EdgeUse& first = uses[i];
    bool crease = false;
    if (j - i == 1)
      crease = this->BorderEdges;
    else if (j - i == 2 && first.Poly != uses[i + 1].Poly)
    {
      const EdgeUse& second = uses[i + 1];
      crease = orientation[first.Poly] * orientation[second.Poly] *
          vtkMath::Dot(normals[first.Poly].data(), normals[second.Poly].data()) <
        cosLimit;
    }
    else if (j - i > 2)
    {
      // Three or more faces (e.g. a party wall's edge): which two form the
      // surface is not known, so each later face's plane is compared,
      // unoriented, with the first's.
      for (std::size_t u = i + 1; u < j && !crease; ++u)
        crease = std::abs(vtkMath::Dot(normals[first.Poly].data(), normals[uses[u].Poly].data())) <
          cosLimit;
    }
    if (crease)
    {
      if (this->GenerateSurfaceEdges)
        for (std::size_t u = i; u < j; ++u)
          marked[static_cast<std::size_t>(polys.Offsets[uses[u].Poly] + uses[u].Corner())] = 1;
      vtkIdType a, b;
      pointsOf(first, a, b);
      kept.push_back({ merged[a], merged[b], a, b, buildingOf(first.Poly) });
    }
    i = j;
  }
  std::vector<EdgeUse>().swap(uses);
  std::vector<std::array<double, 3>>().swap(normals);

  if (this->GenerateSurfaceEdges)
    WriteSurfaceEdges(input, polys.Offsets, polys.Ids, numPolys, firstPoly, valid, marked,
      vtkPolyData::GetData(outputVector, 1));
  std::vector<char>().swap(marked);

  // Collinear runs: CityGML rings often split one straight edge at vertices
  // of neighbouring polygons. A vertex where exactly two edges of one
  // building meet in a straight line joins them, so a run is one line.
  // (vertex and building, edge) sorted: the edges at a vertex are one range,
  // in increasing edge order.
  auto vertexKey = [](vtkIdType v, int b) {
    return (static_cast<unsigned long long>(v) << 24) ^
      static_cast<unsigned long long>(b & 0xffffff);
  };
  std::vector<std::pair<unsigned long long, std::size_t>> incident;
  if (this->MergeCollinear)
  {
    incident.reserve(2 * kept.size());
    for (std::size_t e = 0; e < kept.size(); ++e)
    {
      incident.emplace_back(vertexKey(kept[e].A, kept[e].Building), e);
      incident.emplace_back(vertexKey(kept[e].B, kept[e].Building), e);
    }
    vtkSMPTools::Sort(incident.begin(), incident.end());
  }
  auto pointAt = [&](const Kept& e, vtkIdType m, double x[3]) {
    points->GetPoint(e.A == m ? e.PointA : e.PointB, x);
  };
  // Whether the edges e and f, which meet at v, go on in a straight line.
  auto collinearAt = [&](vtkIdType v, std::size_t e, std::size_t f) {
    double pv[3], pe[3], pf[3];
    pointAt(kept[e], v, pv);
    pointAt(kept[e], kept[e].A == v ? kept[e].B : kept[e].A, pe);
    pointAt(kept[f], kept[f].A == v ? kept[f].B : kept[f].A, pf);
    double u[3], w[3];
    vtkMath::Subtract(pe, pv, u);
    vtkMath::Subtract(pf, pv, w);
    const double nu = vtkMath::Norm(u), nw = vtkMath::Norm(w);
    if (nu <= 0.0 || nw <= 0.0)
      return false;
    // Opposite directions within about half a degree.
    return vtkMath::Dot(u, w) / (nu * nw) < -0.99996;
  };
  // The other edge through v when v joins two collinear edges, else -1.
  auto through = [&](vtkIdType v, std::size_t e) -> long long {
    if (!this->MergeCollinear)
      return -1;
    const unsigned long long k = vertexKey(v, kept[e].Building);
    const auto at =
      std::lower_bound(incident.begin(), incident.end(), std::make_pair(k, std::size_t(0)));
    if (incident.end() - at < 2 || at[0].first != k || at[1].first != k ||
      (incident.end() - at > 2 && at[2].first == k))
      return -1;
    const std::size_t f = at[0].second == e ? at[1].second : at[0].second;
    return collinearAt(v, e, f) ? static_cast<long long>(f) : -1;
  };

  // Without GenerateLines the runs are only counted: each vertex that joins
  // two collinear edges makes one line fewer (a run of collinear edges is
  // never closed), so no walk is needed.
  if (!this->GenerateLines)
  {
    vtkIdType joins = 0;
    for (std::size_t i = 0; this->MergeCollinear && i < incident.size();)
    {
      std::size_t j = i + 1;
      while (j < incident.size() && incident[j].first == incident[i].first)
        ++j;
      if (j - i == 2)
      {
        const std::size_t e = incident[i].second, f = incident[i + 1].second;
        const vtkIdType v =
          incident[i].first == vertexKey(kept[e].A, kept[e].Building) ? kept[e].A : kept[e].B;
        joins += collinearAt(v, e, f);
      }
      i = j;
    }
    this->NumberOfCreaseLines = static_cast<vtkIdType>(kept.size()) - joins;
    this->MergedEdges = joins;
    output->GetFieldData()->PassData(input->GetFieldData());
    return 1;
  }
  vtkNew<vtkPoints> outPoints;
  outPoints->SetDataTypeToFloat();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> lineBuilding;
  lineBuilding->SetName("BuildingIndex");
  vtkNew<vtkFloatArray> pointBuilding;
  pointBuilding->SetName("StyleBuildingIndex");
  vtkIdType runs = 0;
  for (std::size_t e = 0; e < kept.size(); ++e)
  {
    if (kept[e].Done)
      continue;
    kept[e].Done = true;
    ++runs;
    // Walk to both ends of the run, keeping an original point at each end.
    vtkIdType ends[2] = { kept[e].A, kept[e].B };
    vtkIdType endPoints[2] = { kept[e].PointA, kept[e].PointB };
    for (int side = 0; side < 2; ++side)
    {
      std::size_t current = e;
      long long next;
      while ((next = through(ends[side], current)) >= 0 && !kept[next].Done)
      {
        Kept& n = kept[next];
        n.Done = true;
        const bool fromA = n.A == ends[side];
        ends[side] = fromA ? n.B : n.A;
        endPoints[side] = fromA ? n.PointB : n.PointA;
        current = static_cast<std::size_t>(next);
      }
    }
    if (!this->GenerateLines)
      continue;
    const int b = kept[e].Building;
    const vtkIdType ids[2] = { outPoints->InsertNextPoint(points->GetPoint(endPoints[0])),
      outPoints->InsertNextPoint(points->GetPoint(endPoints[1])) };
    lines->InsertNextCell(2, ids);
    lineBuilding->InsertNextValue(b);
    pointBuilding->InsertNextValue(static_cast<float>(b));
    pointBuilding->InsertNextValue(static_cast<float>(b));
  }
  this->NumberOfCreaseLines = runs;
  this->MergedEdges = static_cast<vtkIdType>(kept.size()) - runs;
  if (this->GenerateLines)
  {
    output->SetPoints(outPoints);
    output->SetLines(lines);
    output->GetCellData()->AddArray(lineBuilding);
    output->GetPointData()->AddArray(pointBuilding);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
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
  os << indent << "NumberOfCreaseLines (last update): " << this->NumberOfCreaseLines << "\n";
}
