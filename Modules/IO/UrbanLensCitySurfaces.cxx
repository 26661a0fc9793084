// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensCitySurfaces.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>
#include <unordered_map>

namespace urbanlens_io
{
int SurfaceTypeOfName(const char* local)
{
  if (!std::strcmp(local, "WallSurface"))
    return vtkCityModelReader::WallSurface;
  if (!std::strcmp(local, "RoofSurface"))
    return vtkCityModelReader::RoofSurface;
  if (!std::strcmp(local, "GroundSurface"))
    return vtkCityModelReader::GroundSurface;
  if (!std::strcmp(local, "ClosureSurface"))
    return vtkCityModelReader::ClosureSurface;
  if (!std::strcmp(local, "OuterCeilingSurface"))
    return vtkCityModelReader::OuterCeilingSurface;
  if (!std::strcmp(local, "OuterFloorSurface"))
    return vtkCityModelReader::OuterFloorSurface;
  if (!std::strcmp(local, "Window") || !std::strcmp(local, "WindowSurface"))
    return vtkCityModelReader::WindowSurface;
  if (!std::strcmp(local, "Door") || !std::strcmp(local, "DoorSurface"))
    return vtkCityModelReader::DoorSurface;
  if (!std::strcmp(local, "FloorSurface") || !std::strcmp(local, "CeilingSurface") ||
    !std::strcmp(local, "InteriorWallSurface"))
    return vtkCityModelReader::OtherSurface;
  return -1;
}

std::array<double, 3> NewellNormal(const std::vector<double>& c)
{
  std::array<double, 3> n{ { 0, 0, 0 } };
  const std::size_t m = c.size() / 3;
  for (std::size_t i = 0; i < m; ++i)
  {
    const double* a = &c[3 * i];
    const double* b = &c[3 * ((i + 1) % m)];
    n[0] += (a[1] - b[1]) * (a[2] + b[2]);
    n[1] += (a[2] - b[2]) * (a[0] + b[0]);
    n[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return n;
}

double SignedVolume6(const std::vector<double>& c)
{
  double v = 0;
  const std::size_t m = c.size() / 3;
  for (std::size_t i = 1; i + 1 < m; ++i)
  {
    const double* a = &c[0];
    const double* b = &c[3 * i];
    const double* d = &c[3 * (i + 1)];
    v += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) +
      a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  return v;
}

void ResolveSurfaceReferences(ParsedCity& city)
{
  std::unordered_map<std::string, int> byId;
  for (const Reference& r : city.References)
  {
    byId.emplace(r.PolygonId, r.Surface);
  }
  for (Polygon& p : city.Polygons)
  {
    if (p.Surface < 0 && !p.Id.empty())
    {
      auto it = byId.find(p.Id);
      if (it != byId.end())
      {
        p.Surface = it->second;
        p.SurfaceType = city.Surfaces[it->second].Type;
      }
    }
  }
}

// A repeated gml:id on different geometry is invalid, but FME writes it.
// lod2Solid comes before boundedBy in CityGML 2.0: the copy in the thematic
// surface gives the kept one its semantics.
void DropRepeatedPolygons(std::vector<Polygon>& polys)
{
  std::unordered_map<std::string_view, std::size_t> first;
  std::unordered_multimap<std::string_view, std::size_t> more; // same id, other geometry
  first.reserve(polys.size());
  std::vector<char> drop(polys.size(), 0);
  for (std::size_t i = 0; i < polys.size(); ++i)
  {
    Polygon& p = polys[i];
    if (p.Id.empty())
      continue;
    const std::string_view id(p.Id);
    auto it = first.emplace(id, i);
    if (it.second)
      continue;
    auto same = [&](std::size_t j) {
      if (polys[j].Rings[0].Coords != p.Rings[0].Coords)
        return false;
      if (polys[j].Surface < 0 && p.Surface >= 0)
      {
        polys[j].Surface = p.Surface;
        polys[j].SurfaceType = p.SurfaceType;
      }
      return true;
    };
    bool duplicate = same(it.first->second);
    for (auto r = more.equal_range(id); !duplicate && r.first != r.second; ++r.first)
      duplicate = same(r.first->second);
    if (duplicate)
      drop[i] = 1;
    else
      more.emplace(id, i);
  }
  first.clear();
  more.clear();
  std::size_t w = 0;
  for (std::size_t i = 0; i < polys.size(); ++i)
  {
    if (drop[i])
      continue;
    if (w != i)
      polys[w] = std::move(polys[i]);
    ++w;
  }
  polys.resize(w);
}

// Buildings (or parts) whose geometry at the chosen LoD has no thematic
// surface at all (LoD1 blocks, a bare LoD2 gml:Solid): each polygon becomes
// its own wall, roof or ground surface by its normal, flagged as derived.
// Returns the number of such buildings.
int ClassifyUnthematicPolygons(std::vector<Polygon>& polys)
{
  std::map<std::pair<int, std::string>, std::vector<Polygon*>> units;
  std::vector<Polygon*>* unit = nullptr; // the previous polygon's: units come in runs
  for (Polygon& p : polys)
  {
    if (!unit || unit->back()->Building != p.Building || unit->back()->PartId != p.PartId)
      unit = &units[{ p.Building, p.PartId }];
    unit->push_back(&p);
  }
  int classified = 0;
  for (auto& u : units)
  {
    std::vector<Polygon*>& members = u.second;
    if (std::any_of(
          members.begin(), members.end(), [](const Polygon* p) { return p->Surface >= 0; }))
    {
      continue;
    }
    members.erase(std::remove_if(members.begin(), members.end(),
                    [](const Polygon* p) { return p->Installation; }),
      members.end());
    if (members.empty())
    {
      continue;
    }
    ++classified;
    if (members.front()->LOD == 0)
    {
      for (Polygon* p : members)
      {
        if (p->LodHint >= 0)
        {
          p->SurfaceType = p->LodHint;
          p->Derived = true;
        }
      }
      continue;
    }
    // A shell written inside out (all rings clockwise) would swap roofs and
    // grounds: its signed volume tells.
    double volume = 0, zmin = std::numeric_limits<double>::max();
    for (const Polygon* p : members)
    {
      for (const Ring& r : p->Rings)
      {
        volume += SignedVolume6(r.Coords);
        for (std::size_t i = 2; i < r.Coords.size(); i += 3)
          zmin = std::min(zmin, r.Coords[i]);
      }
    }
    const double orientation = volume < 0 ? -1.0 : 1.0;
    for (Polygon* p : members)
    {
      const std::vector<double>& c = p->Rings[0].Coords;
      const std::array<double, 3> n = NewellNormal(c);
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (len == 0)
      {
        continue;
      }
      double pzmin = std::numeric_limits<double>::max();
      for (std::size_t i = 2; i < c.size(); i += 3)
        pzmin = std::min(pzmin, c[i]);
      p->SurfaceType = vtkCityModelReader::ClassifyByNormal(orientation * n[2] / len, pzmin, zmin);
      p->Derived = true;
    }
  }
  return classified;
}

// One SurfaceId per thematic-surface element: its gml:id, made unique with a
// "~N" suffix where the file repeats it, or "OWNER/Type[k]" (k-th surface of
// that type in its building or part, file order) where it has none. Polygons
// outside thematic surfaces are surfaces of their own ("OWNER/Polygon[k]"
// where they have no gml:id). Returns how many surfaces repeat an id.
int AssignSurfaceIds(ParsedCity& parser)
{
  std::vector<Polygon>& polys = parser.Polygons;
  int repeats = 0;
  std::unordered_map<std::string, int> uses;
  uses.reserve(parser.Surfaces.size());
  std::map<std::pair<std::string, int>, int> ordinal;
  for (Surface& s : parser.Surfaces)
  {
    if (s.GmlId.empty())
    {
      const int k = ++ordinal[{ s.Owner, s.Type }];
      s.Id = s.Owner + "/" + vtkCityModelReader::GetSurfaceTypeName(s.Type) + "[" +
        std::to_string(k) + "]";
    }
    else
    {
      const int n = ++uses[s.GmlId];
      s.Id = n == 1 ? s.GmlId : s.GmlId + "~" + std::to_string(n);
      repeats += n > 1;
    }
  }
  std::map<std::string, int> loose;
  for (Polygon& p : polys)
  {
    if (p.Surface >= 0)
    {
      p.SurfaceId = parser.Surfaces[p.Surface].Id;
    }
    else if (!p.Id.empty())
    {
      p.SurfaceId = p.Id;
    }
    else
    {
      const std::string& owner = p.PartId.empty() ? parser.BuildingIds[p.Building] : p.PartId;
      p.SurfaceId = owner + "/Polygon[" + std::to_string(++loose[owner]) + "]";
    }
  }
  return repeats;
}
}

int vtkCityModelReader::ClassifyByNormal(double nz, double polygonMinZ, double buildingMinZ)
{
  if (nz > WallNormalLimit)
  {
    return RoofSurface;
  }
  if (nz < -WallNormalLimit)
  {
    return polygonMinZ <= buildingMinZ + GroundHeightTolerance ? GroundSurface
                                                               : OuterCeilingSurface;
  }
  return WallSurface;
}

const char* vtkCityModelReader::GetSurfaceTypeName(int type)
{
  switch (type)
  {
    case WallSurface:
      return "Wall";
    case RoofSurface:
      return "Roof";
    case GroundSurface:
      return "Ground";
    case ClosureSurface:
      return "Closure";
    case OuterCeilingSurface:
      return "OuterCeiling";
    case OuterFloorSurface:
      return "OuterFloor";
    case WindowSurface:
      return "Window";
    case DoorSurface:
      return "Door";
    default:
      return "Other";
  }
}
