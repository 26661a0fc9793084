// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the CityJSON reader (jsoncpp, vertex indices, transform,
// nested boundaries, semantics), then what info and panorama build on it:
// the façades (the CGAL footprint union) and the triangles drawn (ear
// clipping, or the constrained Delaunay path for big polygons).
#include "FuzzCommon.h"

#include "vtkCityGMLTriangulator.h"
#include "vtkCityJSONBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzz::WriteInput("input.json", data, size);
  vtkNew<vtkCityJSONBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
    return 0;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(reader->GetOutputPort());
  triangulator->Update();
  return 0;
}
