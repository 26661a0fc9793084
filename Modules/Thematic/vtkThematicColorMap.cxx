#include "vtkThematicColorMap.h"

#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(vtkThematicColorMap);

namespace
{
struct Preset
{
  const char* Name;
  std::vector<unsigned int> Keys; // 0xRRGGBB, evenly spaced
};

const std::vector<Preset>& Presets()
{
  static const std::vector<Preset> presets = {
    { "viridis", { 0x440154, 0x3b528b, 0x21918c, 0x5ec962, 0xfde725 } },
    { "inferno", { 0x000004, 0x420a68, 0x932667, 0xdd513a, 0xfca50a, 0xfcffa4 } },
    { "plasma", { 0x0d0887, 0x6a00a8, 0xb12a90, 0xe16462, 0xfca636, 0xf0f921 } },
    { "cividis", { 0x00204d, 0x414d6b, 0x7c7b78, 0xbcaf6f, 0xffea46 } },
    { "coolwarm", { 0x3b4cc0, 0xdddddd, 0xb40426 } },
    { "grey", { 0x000000, 0xffffff } },
  };
  return presets;
}
}

std::vector<std::string> vtkThematicColorMap::GetPresetNames()
{
  std::vector<std::string> names;
  for (const Preset& p : Presets())
    names.emplace_back(p.Name);
  return names;
}

bool vtkThematicColorMap::GetTable(const std::string& name, unsigned char rgba[256 * 4])
{
  for (const Preset& p : Presets())
  {
    if (name != p.Name)
      continue;
    const int segments = static_cast<int>(p.Keys.size()) - 1;
    for (int i = 0; i < 256; ++i)
    {
      const double t = i / 255.0 * segments;
      const int k = std::min(static_cast<int>(t), segments - 1);
      const double f = t - k;
      for (int c = 0; c < 3; ++c)
      {
        const int shift = 16 - 8 * c;
        const double a = (p.Keys[k] >> shift) & 0xff, b = (p.Keys[k + 1] >> shift) & 0xff;
        rgba[4 * i + c] = static_cast<unsigned char>(std::lround(a + f * (b - a)));
      }
      rgba[4 * i + 3] = 255;
    }
    return true;
  }
  return false;
}

void vtkThematicColorMap::GetNoDataColor(double rgb[3])
{
  rgb[0] = rgb[1] = rgb[2] = 0.42;
}

vtkLookupTable* vtkThematicColorMap::NewLookupTable(const std::string& name, double minimum, double maximum)
{
  unsigned char table[256 * 4];
  if (!GetTable(name, table))
    return nullptr;
  vtkLookupTable* lut = vtkLookupTable::New();
  lut->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i)
    lut->SetTableValue(i, table[4 * i] / 255.0, table[4 * i + 1] / 255.0, table[4 * i + 2] / 255.0, 1.0);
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
