// SPDX-License-Identifier: BSD-3-Clause
#include "vtkUrbanLensPalette.h"

#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkUrbanLensPalette);

namespace
{
// Bytes, not doubles: the panorama's colour target is 8-bit, and these are
// the values its regression images were made with.
const unsigned char Surface[vtkUrbanLensPalette::NumberOfSurfaceTypes][3] = {
  { 200, 200, 200 }, // other
  { 236, 226, 204 }, // wall: light stone
  { 184, 78, 58 },   // roof: tile red
  { 115, 115, 115 }, // ground
  { 150, 190, 230 }, // closure: light blue
  { 200, 170, 120 }, // outer ceiling
  { 170, 200, 150 }, // outer floor
  { 96, 128, 160 },  // window: dark glass
  { 130, 92, 60 },   // door: wood
};

int Clamped(int surfaceType)
{
  return surfaceType >= 0 && surfaceType < vtkUrbanLensPalette::NumberOfSurfaceTypes ? surfaceType
                                                                                     : 0;
}
}

void vtkUrbanLensPalette::GetSurfaceColor(int surfaceType, unsigned char rgb[3])
{
  const int t = Clamped(surfaceType);
  for (int k = 0; k < 3; ++k)
    rgb[k] = Surface[t][k];
}

void vtkUrbanLensPalette::GetSurfaceColor(int surfaceType, double rgb[3])
{
  const int t = Clamped(surfaceType);
  for (int k = 0; k < 3; ++k)
    rgb[k] = Surface[t][k] / 255.0;
}

void vtkUrbanLensPalette::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  for (int t = 0; t < NumberOfSurfaceTypes; ++t)
  {
    os << indent << "SurfaceType " << t << ": " << static_cast<int>(Surface[t][0]) << " "
       << static_cast<int>(Surface[t][1]) << " " << static_cast<int>(Surface[t][2]) << "\n";
  }
}
