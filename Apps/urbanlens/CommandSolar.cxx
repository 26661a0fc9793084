// `urbanlens solar FILE [--building ID] [--resolution M] [--step MINUTES]
//  [--no-shadows] -o DIR [--json]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "Ranks.h"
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

struct SolarOptions
{
  std::string File, Building, Output, Resolution, Step, ProgressMode;
  bool NoShadows = false, Json = false;
  ReaderOptions Reader;
};

// A number in [lo, hi] from `text`; false for anything else.
bool NumberIn(const std::string& text, double& value, double lo, double hi)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end && *end == '\0' && std::isfinite(value) && value >= lo && value <= hi;
}

int RunSolar(SolarOptions& options)
{
  const std::string file = options.File, building = options.Building, out = options.Output;
  double resolution = 1.0, step = 60.0;
  const bool shadows = !options.NoShadows, json = options.Json;
  if (!options.Resolution.empty() && !NumberIn(options.Resolution, resolution, 0.05, 100))
  {
    std::cerr << "urbanlens: error: --resolution must be 0.05..100 m\n";
    return ExitUsage;
  }
  if (!options.Step.empty() && !NumberIn(options.Step, step, 1, 240))
  {
    std::cerr << "urbanlens: error: --step must be 1..240 minutes\n";
    return ExitUsage;
  }
  Progress::Mode progressMode;
  if (!CheckReaderAndProgress(options.Reader, options.ProgressMode, progressMode))
    return ExitUsage;
  const ReaderOptions readerOptions = options.Reader;
  Progress progress(progressMode);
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
  city.ProgressOutput = &progress;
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
  progress.Watch(solar, "solar");
  const auto t0 = std::chrono::steady_clock::now();
  if (!solar->Compute())
  {
    std::cerr << "urbanlens: error: " << file << ": " << solar->GetErrorMessage() << "\n";
    return ExitBadInput;
  }
  progress.EndLine();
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
}

Command AddSolarCommand(CLI::App& cli)
{
  auto options = std::make_shared<SolarOptions>();
  CLI::App* app = NewCommand(cli, "solar", "annual direct solar irradiation of every facade",
    "Annual direct solar irradiation of every facade (clear sky, NOAA sun\n"
    "positions, shadows of all buildings by ray casting), as EXR rasters with\n"
    "an index.json that `panorama --thematic` reads.");
  app->add_option("FILE", options->File, "CityGML or CityJSON model");
  app->add_option("-o,--output", options->Output, "output directory (rasters and index.json)")->type_name("DIR");
  app->add_option("--building", options->Building, "only this building's facades (gml:id)")->type_name("ID");
  app->add_option("--resolution", options->Resolution, "raster cell size, 0.05..100 m (default 1)")->type_name("M");
  app->add_option("--step", options->Step, "time step, 1..240 minutes (default 60)")->type_name("MINUTES");
  app->add_flag("--no-shadows", options->NoShadows, "leave out the shadows of the other buildings");
  app->add_flag("--json", options->Json, "a JSON summary on stdout");
  AddProgressOption(*app, options->ProgressMode);
  AddReaderOptions(*app, options->Reader);
  return { app, [options](const Ranks&) { return RunSolar(*options); }, false };
}
