// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the CityGML reader, then the façade extraction (the
// CGAL footprint union included) on whatever the reader accepted. Every
// input is read twice, in one pass and in two halves on two threads
// (ParallelBytes 1): the two outputs must be the same, point for point.
#include "FuzzCommon.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string file = fuzz::WriteInput("input.gml", data, size);
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName(file.c_str());
  reader->SetParallelBytes(0);
  reader->Update();
  vtkNew<vtkCityGMLBuildingReader> halves;
  halves->SetFileName(file.c_str());
  halves->SetParallelBytes(1);
  halves->Update();
  vtkPolyData* a = reader->GetOutput();
  vtkPolyData* b = halves->GetOutput();
  if (a->GetNumberOfCells() != b->GetNumberOfCells() ||
    a->GetNumberOfPoints() != b->GetNumberOfPoints())
    std::abort();
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    if (x[0] != y[0] || x[1] != y[1] || x[2] != y[2]) // (no NaN leaves the reader)
      std::abort();
  }
  if (a->GetNumberOfCells() == 0)
    return 0;
  vtkNew<vtkFacadeExtractor> extractor;
  extractor->SetInputConnection(reader->GetOutputPort());
  extractor->Update();
  return 0;
}
