// SPDX-License-Identifier: BSD-3-Clause
#include "vtkCityObjectTree.h"

#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkCityObjectTree);

namespace
{
struct Ring
{
  std::array<double, 6> Bounds{ { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX } };
  double Centre[3] = { 0, 0, 0 };
  double Normal[3] = { 0, 0, 0 }; // Newell, unit
  bool Hole = false;
};

Ring Describe(vtkPolyData* pd, vtkIdType cell, bool hole)
{
  Ring r;
  r.Hole = hole;
  vtkIdType n;
  const vtkIdType* ids;
  pd->GetCellPoints(cell, n, ids);
  for (vtkIdType k = 0; k < n; ++k)
  {
    double a[3], b[3];
    pd->GetPoint(ids[k], a);
    pd->GetPoint(ids[(k + 1) % n], b);
    for (int d = 0; d < 3; ++d)
    {
      r.Bounds[2 * d] = std::min(r.Bounds[2 * d], a[d]);
      r.Bounds[2 * d + 1] = std::max(r.Bounds[2 * d + 1], a[d]);
      r.Centre[d] += a[d] / n;
    }
    r.Normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    r.Normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    r.Normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  vtkMath::Normalize(r.Normal);
  return r;
}

bool Inside(const std::array<double, 6>& b, const double p[3], double tolerance)
{
  for (int d = 0; d < 3; ++d)
    if (p[d] < b[2 * d] - tolerance || p[d] > b[2 * d + 1] + tolerance)
      return false;
  return true;
}
}

bool vtkCityObjectTree::Build(vtkPolyData* polygons, int buildingIndex)
{
  this->Nodes.clear();
  vtkCellData* cd = polygons ? polygons->GetCellData() : nullptr;
  vtkDataArray* building = cd ? cd->GetArray("BuildingIndex") : nullptr;
  vtkDataArray* type = cd ? cd->GetArray("SurfaceType") : nullptr;
  vtkDataArray* ring = cd ? cd->GetArray("RingIndex") : nullptr;
  auto* surface = cd ? vtkStringArray::SafeDownCast(cd->GetAbstractArray("SurfaceId")) : nullptr;
  auto* part = cd ? vtkStringArray::SafeDownCast(cd->GetAbstractArray("BuildingPartId")) : nullptr;
  auto* buildingId =
    cd ? vtkStringArray::SafeDownCast(cd->GetAbstractArray("BuildingId")) : nullptr;
  if (!building || !type || !ring || !surface)
    return false;
  std::map<std::string, int> parts, surfaces;
  std::map<int, std::vector<Ring>> rings; // node -> its rings
  for (vtkIdType c = 0; c < polygons->GetNumberOfCells(); ++c)
  {
    if (static_cast<int>(building->GetTuple1(c)) != buildingIndex)
      continue;
    if (this->Nodes.empty())
    {
      Node b;
      b.Kind = Building;
      b.Id = buildingId ? buildingId->GetValue(c) : std::to_string(buildingIndex);
      this->Nodes.push_back(b);
    }
    int parent = 0;
    const std::string partId = part ? part->GetValue(c) : std::string();
    if (!partId.empty())
    {
      auto it = parts.find(partId);
      if (it == parts.end())
      {
        Node p;
        p.Kind = Part;
        p.Id = partId;
        p.Parent = 0;
        this->Nodes.push_back(p);
        it = parts.emplace(partId, static_cast<int>(this->Nodes.size()) - 1).first;
        this->Nodes[0].Children.push_back(it->second);
      }
      parent = it->second;
    }
    const std::string id = surface->GetValue(c);
    auto it = surfaces.find(id);
    if (it == surfaces.end())
    {
      const int t = static_cast<int>(type->GetTuple1(c));
      Node s;
      s.Kind =
        t == vtkCityGMLBuildingReader::WindowSurface || t == vtkCityGMLBuildingReader::DoorSurface
        ? Opening
        : Surface;
      s.Id = id;
      s.Type = vtkCityGMLBuildingReader::GetSurfaceTypeName(t);
      s.Parent = parent;
      this->Nodes.push_back(s);
      it = surfaces.emplace(id, static_cast<int>(this->Nodes.size()) - 1).first;
    }
    rings[it->second].push_back(Describe(polygons, c, ring->GetTuple1(c) > 0));
  }
  if (this->Nodes.empty())
    return false;
  // Openings into their walls: a hole holding the centre, else the plane.
  const double tol = this->OpeningTolerance;
  for (auto& kv : surfaces)
  {
    Node& o = this->Nodes[kv.second];
    if (o.Kind != Opening || rings[kv.second].empty())
      continue;
    double centre[3] = { 0, 0, 0 };
    for (const Ring& r : rings[kv.second])
      if (!r.Hole)
        for (int d = 0; d < 3; ++d)
          centre[d] = 0.5 * (r.Bounds[2 * d] + r.Bounds[2 * d + 1]);
    int byHole = -1, byPlane = -1;
    double nearest = tol;
    for (auto& w : surfaces)
    {
      const Node& wall = this->Nodes[w.second];
      if (wall.Kind != Surface || wall.Type != "Wall" || wall.Parent != o.Parent)
        continue;
      for (const Ring& r : rings[w.second])
      {
        if (r.Hole && Inside(r.Bounds, centre, tol) && byHole < 0)
          byHole = w.second;
        if (!r.Hole && Inside(r.Bounds, centre, tol))
        {
          const double d[3] = { centre[0] - r.Centre[0], centre[1] - r.Centre[1],
            centre[2] - r.Centre[2] };
          const double off = std::fabs(vtkMath::Dot(d, r.Normal));
          if (off <= nearest)
          {
            nearest = off;
            byPlane = w.second;
          }
        }
      }
    }
    const int wall = byHole >= 0 ? byHole : byPlane;
    if (wall >= 0)
      o.Parent = wall;
  }
  // Children in file order (node order is the order of first cells).
  for (int i = 1; i < static_cast<int>(this->Nodes.size()); ++i)
    if (this->Nodes[i].Kind != Part)
      this->Nodes[this->Nodes[i].Parent].Children.push_back(i);
  return true;
}

std::vector<std::string> vtkCityObjectTree::GetSurfaceIds(int node) const
{
  std::vector<std::string> ids;
  if (node < 0 || node >= static_cast<int>(this->Nodes.size()))
    return ids;
  std::vector<int> todo{ node };
  while (!todo.empty())
  {
    const int n = todo.back();
    todo.pop_back();
    if (this->Nodes[n].Kind == Surface || this->Nodes[n].Kind == Opening)
      ids.push_back(this->Nodes[n].Id);
    todo.insert(todo.end(), this->Nodes[n].Children.begin(), this->Nodes[n].Children.end());
  }
  return ids;
}

void vtkCityObjectTree::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpeningTolerance: " << this->OpeningTolerance << " m\n";
  os << indent << "Nodes: " << this->Nodes.size() << "\n";
}
