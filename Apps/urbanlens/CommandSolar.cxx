// `urbanlens solar FILE [--building ID] [--resolution M] [--step MINUTES]
//  [--no-shadows] -o DIR [--json]`
#include "CityLoader.h"
#include "Commands.h"
#include "JsonWriter.h"
#include "TempFiles.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkFacadeRasters.h"
#include "vtkSolarExposure.h"
#include "vtkTable.h"
#include "vtkUrbanLensImageReader.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <sys/stat.h>

namespace
{
const char* Usage = "usage: urbanlens solar FILE [--building ID] [--resolution M] [--step MINUTES] "
                    "[--no-shadows] -o DIR [--json]";
}

int CommandSolar(const std::vector<std::string>& args)
{
  std::string file, building, out;
  double resolution = 1.0, step = 60.0;
  bool shadows = true, json = false;
  ReaderOptions readerOptions;
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto number = [&](double& v, double lo, double hi) {
      char* end = nullptr;
      if (i + 1 >= args.size())
        return false;
      v = std::strtod(args[++i].c_str(), &end);
      return end && *end == '\0' && std::isfinite(v) && v >= lo && v <= hi;
    };
    if (a == "--building" && i + 1 < args.size())
      building = args[++i];
    else if ((a == "-o" || a == "--output") && i + 1 < args.size())
      out = args[++i];
    else if (a == "--resolution")
    {
      if (!number(resolution, 0.05, 100))
      {
        std::cerr << "urbanlens: error: --resolution must be 0.05..100 m\n";
        return ExitUsage;
      }
    }
    else if (a == "--step")
    {
      if (!number(step, 1, 240))
      {
        std::cerr << "urbanlens: error: --step must be 1..240 minutes\n";
        return ExitUsage;
      }
    }
    else if (a == "--no-shadows")
      shadows = false;
    else if (a == "--json")
      json = true;
    else if (int r = ParseReaderOption(args, i, readerOptions))
    {
      if (r < 0)
        return ExitUsage;
    }
    else if (!a.empty() && a[0] != '-' && file.empty())
      file = a;
    else
    {
      std::cerr << "urbanlens: error: unexpected argument '" << a << "'\n" << Usage << "\n";
      return ExitUsage;
    }
  }
  if (file.empty() || out.empty())
  {
    std::cerr << "urbanlens: error: " << (file.empty() ? "no input file" : "no output directory (-o DIR)") << "\n"
              << Usage << "\n";
    return ExitUsage;
  }
  // By type before the reader opens it: a FIFO would block forever.
  if (!CheckModelFile(file))
    return ExitBadInput;
  LoadedCity city;
  city.Options = readerOptions;
  if (!LoadCity(file, "", false, city))
  {
    PrintMessages(city.Messages);
    return ExitBadInput;
  }
  vtkTable* bt = city.Extractor->GetBuildingTable();
  int index = -1;
  if (!building.empty())
  {
    for (vtkIdType b = 0; b < bt->GetNumberOfRows(); ++b)
      if (bt->GetValueByName(b, "BuildingId").ToString() == building)
        index = static_cast<int>(b);
    if (index < 0)
    {
      std::cerr << "urbanlens: error: " << file << ": no building '" << building << "'\n";
      return ExitBadInput;
    }
  }
  vtkNew<vtkCityGMLTriangulator> triangles;
  city.Messages.Watch(triangles);
  triangles->SetInputConnection(city.Reader->GetOutputPort());
  triangles->Update();
  PrintMessages(city.Messages);
  vtkNew<vtkSolarExposure> solar;
  solar->SetGeometry(triangles->GetOutput());
  solar->SetFacades(city.Extractor->GetFacadeTable());
  solar->SetBuildingIndex(index);
  solar->SetResolution(resolution);
  solar->SetTimeStepMinutes(step);
  solar->SetShadows(shadows);
  const auto t0 = std::chrono::steady_clock::now();
  if (!solar->Compute())
  {
    std::cerr << "urbanlens: error: " << file << ": " << solar->GetErrorMessage() << "\n";
    return ExitBadInput;
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ::mkdir(out.c_str(), 0755);
  RemoveTemporariesOnSignal(out); // a killed run leaves no *.part* raster
  if (!solar->Write(out))
  {
    std::cerr << "urbanlens: error: " << solar->GetErrorMessage() << "\n";
    return ExitFailure;
  }
  if (json)
  {
    JsonWriter w(std::cout);
    w.BeginObject()
      .Value("file", file)
      .Value("facades", solar->GetRasters()->GetNumberOfRasters())
      .Value("maximum_kwh_m2", solar->GetMaximum())
      .Value("rays", solar->GetRayCount())
      .Value("time_ms", ms)
      .Value("index", out + "/index.json")
      .EndObject();
    w.Finish();
  }
  else
  {
    std::cout << solar->GetRasters()->GetNumberOfRasters() << " façade rasters, maximum " << solar->GetMaximum()
              << " kWh/m2 per year, " << solar->GetRayCount() << " shadow rays, " << ms << " ms -> " << out
              << "/index.json\n";
  }
  return ExitOk;
}
