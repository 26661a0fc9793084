// SPDX-License-Identifier: BSD-3-Clause
// Reads a CityGML file with the installed UrbanLens::IO and builds the
// installed UrbanLens::Rendering's palette: exits 0 only when the reader
// gives buildings with a local origin and walls and roofs differ in colour.
#include "vtkCityGMLBuildingReader.h"
#include "vtkUrbanLensPalette.h"

#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 2)
  {
    std::cerr << "usage: consumer FILE.gml\n";
    return 2;
  }
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update();
  const vtkIdType cells = reader->GetOutput()->GetNumberOfCells();
  const double* origin = reader->GetLocalOrigin();
  unsigned char wall[3], roof[3];
  vtkUrbanLensPalette::GetSurfaceColor(vtkCityGMLBuildingReader::WallSurface, wall);
  vtkUrbanLensPalette::GetSurfaceColor(vtkCityGMLBuildingReader::RoofSurface, roof);
  std::cout << "UrbanLens " << URBANLENS_VERSION << ": " << cells << " polygons, origin "
            << origin[0] << " " << origin[1] << " " << origin[2] << "\n";
  if (cells <= 0 || !(std::fabs(origin[0]) + std::fabs(origin[1]) > 0))
    return 1;
  return (wall[0] != roof[0] || wall[1] != roof[1] || wall[2] != roof[2]) ? 0 : 1;
}
