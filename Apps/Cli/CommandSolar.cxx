// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens solar FILE [--building ID] [--resolution M] [--step MINUTES]
//  [--no-shadows] -o DIR [--json]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "Ranks.h"
#include "TempFiles.h"

#include "UrbanLensJson.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasters.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkSolarExposure.h"
#include "vtkSolarExposureWriter.h"
#include "vtkTable.h"
#include "vtkUrbanLensImageReader.h"

#include <json/json.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <sys/stat.h>

namespace
{

struct SolarOptions
{
  std::string File, Building, Output, ProgressMode;
  double Resolution = 1.0, Step = 60.0; // m, minutes: in the ranges CLI11 checks
  bool NoShadows = false, Json = false;
  ReaderOptions Reader;
};

int RunSolar(SolarOptions& options, const Ranks& ranks)
{
  const std::string file = options.File, building = options.Building, out = options.Output;
  const double resolution = options.Resolution, step = options.Step;
  const bool shadows = !options.NoShadows, json = options.Json;
  Progress::Mode progressMode;
  if (!CheckReaderAndProgress(options.Reader, options.ProgressMode, progressMode))
    return ExitUsage;
  const ReaderOptions readerOptions = options.Reader;
  Progress progress(progressMode);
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
  // The analysis' errors name no file: collected apart, printed with it.
  MessageCollector solarMessages;
  solarMessages.Watch(solar);
  solar->SetInputConnection(triangles->GetOutputPort());
  solar->SetFacadesConnection(city.Extractor->GetOutputPort(1));
  solar->SetBuildingIndex(index);
  solar->SetResolution(resolution);
  solar->SetTimeStepMinutes(step);
  solar->SetShadows(shadows);
  progress.Watch(solar, "solar");
  const auto t0 = std::chrono::steady_clock::now();
  // Every step below is collective: a rank that fails still takes part, so
  // that none waits for it forever, and the run's code is the worst one.
  int code = ExitOk;
  // Under mpirun every rank asks for its piece, its share of the façades
  // (round robin); alone, the one piece is all of them.
  if (!solar->UpdatePiece(ranks.Rank(), ranks.Size(), 0))
  {
    if (solarMessages.Errors.empty())
      solarMessages.Errors.push_back("solar exposure failed");
    for (const std::string& e : solarMessages.Errors)
      std::cerr << "urbanlens: error: " << file << ": " << e << "\n";
    code = ExitBadInput;
  }
  progress.EndLine();
  if ((code = ranks.WorstCode(code)) != ExitOk)
    return code;
  // One scale for every rank's rasters: the largest of their maxima.
  solar->SetNormalisation(ranks.Maximum(solar->GetMaximum()));
  const double ms =
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ::mkdir(out.c_str(), 0755);
  RemoveTemporariesOnSignal(out); // a killed run leaves no *.part* raster
  // One set across the ranks: each stages its rasters; only when all have
  // does any move them into place, and rank 0 the index of all last.
  // The output as this rank's update left it: the writer updates nothing.
  vtkNew<vtkSolarExposureWriter> writer;
  writer->SetInputData(solar->GetOutput());
  writer->SetDirectoryName(out.c_str());
  std::vector<std::string> entries;
  if (!writer->StageRasters(entries))
  {
    std::cerr << "urbanlens: error: " << writer->GetErrorMessage() << "\n";
    code = ExitFailure;
  }
  const std::vector<std::string> all = ranks.GatherToRoot(entries);
  const std::vector<std::string> shares = ranks.GatherToRoot({ std::to_string(entries.size()) });
  if (code == ExitOk && ranks.Rank() == 0 && !writer->StageIndex(all))
  {
    std::cerr << "urbanlens: error: " << writer->GetErrorMessage() << "\n";
    code = ExitFailure;
  }
  if ((code = ranks.WorstCode(code)) != ExitOk)
  {
    writer->DiscardStaged();
    return code;
  }
  if (!writer->CommitRasters())
  {
    std::cerr << "urbanlens: error: " << writer->GetErrorMessage() << "\n";
    code = ExitFailure;
  }
  if ((code = ranks.WorstCode(code)) != ExitOk)
  {
    writer->DiscardStaged();
    return code;
  }
  if (ranks.Rank() == 0 && !writer->CommitIndex())
  {
    std::cerr << "urbanlens: error: " << writer->GetErrorMessage() << "\n";
    code = ExitFailure;
  }
  if ((code = ranks.WorstCode(code)) != ExitOk || ranks.Rank() != 0)
    return code;
  const long long rays = ranks.Size() > 1 ? -1 : solar->GetRayCount();
  if (json)
  {
    Json::Value root;
    root["file"] = urbanlens::json::Text(file);
    root["facades"] = static_cast<int>(all.size());
    root["maximum_kwh_m2"] = urbanlens::json::Number(solar->GetNormalisation());
    root["ranks"] = ranks.Size();
    root["facades_per_rank"] = Json::Value(Json::arrayValue);
    for (const std::string& share : shares)
      root["facades_per_rank"].append(std::stoi(share));
    if (rays >= 0)
      root["rays"] = static_cast<Json::Int64>(rays);
    root["time_ms"] = urbanlens::json::Number(ms);
    root["index"] = urbanlens::json::Text(out + "/index.json");
    std::cout << urbanlens::json::Compact(root) << "\n";
  }
  else
  {
    std::cout << all.size() << " façade rasters, maximum " << solar->GetNormalisation()
              << " kWh/m2 per year, ";
    if (rays >= 0)
      std::cout << rays << " shadow rays, ";
    else
      std::cout << ranks.Size() << " ranks, ";
    std::cout << ms << " ms -> " << out << "/index.json\n";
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
  app->add_option("FILE", options->File, "CityGML or CityJSON model")->required();
  app->add_option("-o,--output", options->Output, "output directory (rasters and index.json)")
    ->type_name("DIR")
    ->required();
  app->add_option("--building", options->Building, "only this building's facades (gml:id)")
    ->type_name("ID");
  app->add_option("--resolution", options->Resolution, "raster cell size, 0.05..100 m (default 1)")
    ->type_name("M")
    ->check(CLI::Range(0.05, 100.0));
  app->add_option("--step", options->Step, "time step, 1..240 minutes (default 60)")
    ->type_name("MINUTES")
    ->check(CLI::Range(1.0, 240.0));
  app->add_flag("--no-shadows", options->NoShadows, "leave out the shadows of the other buildings");
  app->add_flag("--json", options->Json, "a JSON summary on stdout");
  AddProgressOption(*app, options->ProgressMode);
  AddReaderOptions(*app, options->Reader);
  return { app, [options](const Ranks& ranks) { return RunSolar(*options, ranks); }, false };
}
