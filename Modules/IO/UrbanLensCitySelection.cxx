// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensCitySelection.h"

#include "vtkCityModelReader.h"
#include "vtkNew.h"
#include "vtkUrbanLensCRS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace urbanlens_io
{
void GrowBox(const Polygon& p, double box[4])
{
  for (const Ring& r : p.Rings)
    for (std::size_t i = 0; i < r.Coords.size(); i += 3)
    {
      box[0] = std::min(box[0], r.Coords[i]);
      box[1] = std::max(box[1], r.Coords[i]);
      box[2] = std::min(box[2], r.Coords[i + 1]);
      box[3] = std::max(box[3], r.Coords[i + 1]);
    }
}

void EmptyBox(double box[4])
{
  box[0] = box[2] = std::numeric_limits<double>::infinity();
  box[1] = box[3] = -std::numeric_limits<double>::infinity();
}

bool BoxesMeet(const double a[4], const double b[4])
{
  return a[0] <= b[1] && a[1] >= b[0] && a[2] <= b[3] && a[3] >= b[2];
}

double NeighbourhoodGrowth(const std::string& srsName, double radius)
{
  vtkNew<vtkUrbanLensCRS> crs;
  crs->SetSrsName(srsName.c_str());
  if (crs->IsGeographic())
  {
    // A degree of longitude at 80° latitude: no shorter one is met by city
    // data, so the box grows at least the radius in either axis order.
    return radius / (111320.0 * std::cos(80.0 * 3.14159265358979323846 / 180.0));
  }
  return crs->GetUnitFactor() > 0 ? radius / crs->GetUnitFactor() : radius;
}

bool SelectBuildings(ParsedCity& city, const std::vector<std::string>& asked, double radius,
  const std::string& srsName, const std::string& file, std::string& error)
{
  if (asked.empty())
    return true;
  std::vector<Polygon>& polys = city.Polygons;
  std::set<std::string> wanted(asked.begin(), asked.end());
  std::set<std::string> found;
  for (const std::string& id : city.BuildingIds)
  {
    if (wanted.count(id))
      found.insert(id);
  }
  for (const Polygon& p : polys)
  {
    if (wanted.count(p.PartId))
      found.insert(p.PartId);
  }
  for (const std::string& id : asked)
  {
    if (!found.count(id))
    {
      std::ostringstream s;
      s << file << ": no building or building part with gml:id '" << id << "' ("
        << city.BuildingIds.size() << " buildings";
      for (std::size_t i = 0; i < city.BuildingIds.size() && i < 5; ++i)
      {
        s << (i ? ", " : "; e.g. ") << city.BuildingIds[i];
      }
      s << ")";
      error = s.str();
      return false;
    }
  }
  auto isWanted = [&](const Polygon& p) {
    return wanted.count(city.BuildingIds[p.Building]) || wanted.count(p.PartId);
  };
  // Other buildings stay where their box meets the asked ones' grown box
  // (the CityGML parser already kept only those; CityJSON holds all).
  std::vector<char> neighbour(city.BuildingIds.size(), 0);
  if (radius >= 0)
  {
    double region[4];
    NeighbourhoodOf(polys, isWanted, NeighbourhoodGrowth(srsName, radius), region);
    std::vector<std::array<double, 4>> boxes(city.BuildingIds.size());
    for (auto& b : boxes)
      EmptyBox(b.data());
    for (const Polygon& p : polys)
      if (!isWanted(p))
        GrowBox(p, boxes[p.Building].data());
    for (std::size_t b = 0; b < boxes.size(); ++b)
      neighbour[b] = BoxesMeet(boxes[b].data(), region);
  }
  polys.erase(std::remove_if(polys.begin(), polys.end(),
                [&](const Polygon& p) { return !isWanted(p) && !neighbour[p.Building]; }),
    polys.end());
  return true;
}

std::size_t SelectLevelOfDetail(
  ParsedCity& city, int lod, const std::string& file, std::vector<std::string>& warnings)
{
  std::vector<Polygon>& polys = city.Polygons;
  if (lod == vtkCityModelReader::AllLODs)
  {
    std::set<std::pair<int, std::string>> units;
    for (const Polygon& p : polys)
      units.insert({ p.Building, p.PartId });
    return units.size();
  }
  std::map<std::pair<int, std::string>, int> unitLod;
  std::map<std::pair<int, std::string>, std::set<int>> lodsOf;
  // A unit's polygons come one after another: the last unit's entry serves
  // the next polygon without a look-up (a city has millions).
  const Polygon* last = nullptr;
  std::set<int>* lastLods = nullptr;
  for (const Polygon& p : polys)
  {
    if (!last || last->Building != p.Building || last->PartId != p.PartId)
      lastLods = &lodsOf[{ p.Building, p.PartId }];
    last = &p;
    lastLods->insert(p.LOD);
  }
  int missing = 0;
  std::string example;
  for (const auto& u : lodsOf)
  {
    if (lod < 0)
    {
      unitLod[u.first] = *u.second.rbegin();
    }
    else if (u.second.count(lod))
    {
      unitLod[u.first] = lod;
    }
    else
    {
      unitLod[u.first] = -1;
      if (missing++ == 0)
      {
        example = u.first.second.empty() ? city.BuildingIds[u.first.first] : u.first.second;
        example += " has LoD";
        for (int l : u.second)
          example += " " + std::to_string(l);
      }
    }
  }
  if (missing)
  {
    warnings.push_back(file + ": " + std::to_string(missing) + " of " +
      std::to_string(lodsOf.size()) + " buildings have no LoD" + std::to_string(lod) +
      " geometry and are left out (e.g. " + example + ")");
  }
  int lastBuilding = -2, lastUnitLod = -1;
  std::string lastPart;
  polys.erase(std::remove_if(polys.begin(), polys.end(),
                [&](const Polygon& p) {
                  if (p.Building != lastBuilding || p.PartId != lastPart)
                  {
                    lastBuilding = p.Building;
                    lastPart = p.PartId;
                    lastUnitLod = unitLod[{ p.Building, p.PartId }];
                  }
                  return lastUnitLod != p.LOD;
                }),
    polys.end());
  return unitLod.size();
}
}
