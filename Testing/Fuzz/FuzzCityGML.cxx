// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the CityGML reader, then the façade extraction (the
// CGAL footprint union included) on whatever the reader accepted.
#include "FuzzCommon.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzz::WriteInput("input.gml", data, size);
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  if (reader->GetOutput()->GetNumberOfCells() == 0)
    return 0;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  return 0;
}
