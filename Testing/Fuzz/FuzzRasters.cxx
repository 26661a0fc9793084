// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: the raster index and the raster readers. The first
// byte picks what the rest is: a raster index (JSON) over a fixed
// generated box building and its raster files, or a raster image given as
// PNG, OpenEXR, JPEG, TIFF, MetaImage, PNM or BMP.
#include "FuzzCommon.h"

#include "../Cxx/HostileCorpus.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasters.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkUrbanLensImageReader.h"

#include <cmath>
#include <cstdlib>

namespace
{
// The façade table of one generated box; its walls are b0_w0..b0_w3.
vtkTable* Facades()
{
  static vtkSmartPointer<vtkFacadeExtractor> extractor = [] {
    const std::string gml = fuzz::Folder() + "/box.gml";
    hostile::Write(gml, hostile::Boxes({ "Box" }));
    hostile::Write(fuzz::Folder() + "/grey.png", hostile::PNG(4, 3, 1));
    auto reader = vtkSmartPointer<vtkCityGMLBuildingReader>::New();
    reader->SetFileName(gml.c_str());
    auto e = vtkSmartPointer<vtkFacadeExtractor>::New();
    e->SetInputConnection(reader->GetOutputPort());
    e->Update();
    return e;
  }();
  return extractor->GetFacadeTable();
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0)
    return 0;
  static const char* const extensions[] = { ".json", ".png", ".exr", ".jpg", ".tif", ".mha", ".pnm",
    ".bmp" };
  const int mode = data[0] % 8;
  vtkTable* facades = Facades();
  const std::string file =
    fuzz::WriteInput(std::string("input") + extensions[mode], data + 1, size - 1);
  if (mode == 0)
  {
    vtkNew<vtkFacadeRasters> rasters;
    rasters->SetMaximumPixels(1 << 20); // keep one execution fast; the limit itself is under test
    if (!rasters->Load(file, facades) && rasters->GetErrorMessage().empty())
      std::abort(); // a refusal always says why
    return 0;
  }
  vtkFacadeRasters::Raster raster;
  std::string error;
  if (vtkFacadeRasters::ReadRaster(file, "", raster, error, 1 << 20))
  {
    // What a reader accepts is a complete W x H grid.
    if (raster.Width <= 0 || raster.Height <= 0 ||
      raster.Values.size() != static_cast<std::size_t>(raster.Width) * raster.Height)
      std::abort();
  }
  else if (error.rfind(file, 0) != 0) // every refusal names the file
    std::abort();
  vtkNew<vtkImageData> image;
  vtkUrbanLensImageReader::ReadImage(file, image, error, 1 << 20);
  return 0;
}
