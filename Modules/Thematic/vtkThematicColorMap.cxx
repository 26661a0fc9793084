// SPDX-License-Identifier: BSD-3-Clause
#include "vtkThematicColorMap.h"

#include "vtkColorTransferFunction.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"

// data/ColorMaps.txt compiled in (matplotlib's published tables).
#include "vtkThematicColorMapsData.h"

#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkThematicColorMap);

namespace
{
using Table = std::array<unsigned char, 256 * 4>;

// The listed maps are data, parsed once: "map NAME" then 256 "r g b" lines.
const std::map<std::string, Table>& ListedMaps()
{
  static const std::map<std::string, Table> maps = [] {
    std::map<std::string, Table> result;
    std::istringstream in(vtkThematicColorMapsData);
    std::string line;
    Table* current = nullptr;
    int entry = 0;
    while (std::getline(in, line))
    {
      if (line.empty() || line[0] == '#')
        continue;
      if (line.compare(0, 4, "map ") == 0)
      {
        current = &result[line.substr(4)];
        entry = 0;
        continue;
      }
      double rgb[3];
      std::istringstream values(line);
      if (!current || entry >= 256 || !(values >> rgb[0] >> rgb[1] >> rgb[2]))
        continue; // the data file is checked by the test; nothing to recover here
      for (int c = 0; c < 3; ++c)
        (*current)[4 * entry + c] = static_cast<unsigned char>(std::lround(rgb[c] * 255.0));
      (*current)[4 * entry + 3] = 255;
      ++entry;
    }
    return result;
  }();
  return maps;
}

// Moreland's cool to warm: VTK's diverging colour space between his end
// points is his construction (interpolation through Msh with a white-ish
// middle), so the 256 entries follow from it rather than from a table.
void CoolWarm(unsigned char rgba[256 * 4])
{
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0.0, 0.230, 0.299, 0.754);
  ctf->AddRGBPoint(1.0, 0.706, 0.016, 0.150);
  for (int i = 0; i < 256; ++i)
  {
    double rgb[3];
    ctf->GetColor(i / 255.0, rgb);
    for (int c = 0; c < 3; ++c)
      rgba[4 * i + c] = static_cast<unsigned char>(std::lround(rgb[c] * 255.0));
    rgba[4 * i + 3] = 255;
  }
}

void Grey(unsigned char rgba[256 * 4])
{
  for (int i = 0; i < 256; ++i)
  {
    rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = static_cast<unsigned char>(i);
    rgba[4 * i + 3] = 255;
  }
}
}

std::vector<std::string> vtkThematicColorMap::GetPresetNames()
{
  return { "viridis", "inferno", "plasma", "magma", "cividis", "coolwarm", "grey" };
}

bool vtkThematicColorMap::GetTable(const std::string& name, unsigned char rgba[256 * 4])
{
  if (name == "coolwarm")
  {
    CoolWarm(rgba);
    return true;
  }
  if (name == "grey")
  {
    Grey(rgba);
    return true;
  }
  const auto& maps = ListedMaps();
  const auto found = maps.find(name);
  if (found == maps.end())
    return false;
  std::memcpy(rgba, found->second.data(), found->second.size());
  return true;
}

void vtkThematicColorMap::GetNoDataColor(double rgb[3])
{
  rgb[0] = rgb[1] = rgb[2] = 0.42;
}

vtkLookupTable* vtkThematicColorMap::NewLookupTable(
  const std::string& name, double minimum, double maximum)
{
  unsigned char table[256 * 4];
  if (!GetTable(name, table))
    return nullptr;
  vtkLookupTable* lut = vtkLookupTable::New();
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i)
    lut->SetTableValue(
      i, table[4 * i] / 255.0, table[4 * i + 1] / 255.0, table[4 * i + 2] / 255.0, 1.0);
  lut->SetTableRange(minimum, maximum);
  double nan[3];
  GetNoDataColor(nan);
  lut->SetNanColor(nan[0], nan[1], nan[2], 1.0);
  lut->Build();
  return lut;
}

void vtkThematicColorMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (const std::string& n : GetPresetNames())
    os << indent << "preset: " << n << "\n";
}
