// SPDX-License-Identifier: BSD-3-Clause
#include "UrbanLensParsedCity.h"

#include <algorithm>
#include <iterator>

namespace urbanlens_io
{
void AppendCity(ParsedCity& city, ParsedCity&& later)
{
  const int buildings = static_cast<int>(city.BuildingIds.size());
  const int surfaces = static_cast<int>(city.Surfaces.size());
  auto shift = [](int index, int by) { return index >= 0 ? index + by : index; };

  std::vector<int> image(later.Images.size());
  for (std::size_t i = 0; i < later.Images.size(); ++i)
  {
    const auto it = std::find(city.Images.begin(), city.Images.end(), later.Images[i]);
    image[i] = static_cast<int>(it - city.Images.begin());
    if (it == city.Images.end())
      city.Images.push_back(std::move(later.Images[i]));
  }

  if (city.Version.empty())
    city.Version = std::move(later.Version);
  if (city.SrsName.empty())
    city.SrsName = std::move(later.SrsName);
  city.BuildingIds.insert(city.BuildingIds.end(),
    std::make_move_iterator(later.BuildingIds.begin()),
    std::make_move_iterator(later.BuildingIds.end()));
  city.Polygons.reserve(city.Polygons.size() + later.Polygons.size());
  for (Polygon& p : later.Polygons)
  {
    p.Building = shift(p.Building, buildings);
    p.Surface = shift(p.Surface, surfaces);
    city.Polygons.push_back(std::move(p));
  }
  for (Surface& s : later.Surfaces)
  {
    s.Building = shift(s.Building, buildings);
    city.Surfaces.push_back(std::move(s));
  }
  for (Reference& r : later.References)
  {
    r.Surface = shift(r.Surface, surfaces);
    city.References.push_back(std::move(r));
  }
  for (BuildingAttribute& a : later.Attributes)
  {
    a.Building = shift(a.Building, buildings);
    city.Attributes.push_back(std::move(a));
  }
  for (auto& entry : later.RingTextures)
  {
    entry.second.Image = image[static_cast<std::size_t>(entry.second.Image)];
    city.RingTextures.emplace(entry.first, std::move(entry.second));
  }
  for (const auto& entry : later.Materials)
    city.Materials.emplace(entry.first, entry.second);
  city.Errors.insert(city.Errors.end(), std::make_move_iterator(later.Errors.begin()),
    std::make_move_iterator(later.Errors.end()));
  city.Warnings.insert(city.Warnings.end(), std::make_move_iterator(later.Warnings.begin()),
    std::make_move_iterator(later.Warnings.end()));
  city.Skipped += later.Skipped;
  later = ParsedCity();
}
}
