// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens panorama FILE [--building ID | --all] [-o OUT] [--gbuffer OUT.exr]
//  [--max-size PIXELS] [--layout rows|strip] [--aspect W:H] [--facade-numbers]
//  [--generalize M] [--near M] [--far M] [--style none|edges|xdog] [style parameters]
//  [--json] [--keep-going]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "OutputFiles.h"
#include "PanoramaJob.h"
#include "PanoramaOptions.h"
#include "PanoramaReport.h"
#include "Ranks.h"
#include "TempFiles.h"

#include "UrbanLensJson.h"
#include "UrbanLensMCOPCameraTable.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFacadeRasters.h"
#include "vtkFieldData.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkPanoramaTileWriter.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkThematicColorMap.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUrbanLensFileSet.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkXMLImageDataWriter.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace
{

std::string Sanitize(const std::string& id)
{
  std::string s;
  for (char c : id)
    s +=
      (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return s.empty() ? std::string("building") : s;
}

bool IsDirectory(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Output names of --all: a building's sanitised id, made unique with _2,
// _3, ... when ids repeat or differ only in characters a file name drops.
std::vector<std::string> UniqueNames(
  const std::vector<std::string>& ids, std::vector<std::string>& warnings)
{
  std::vector<std::string> names;
  std::set<std::string> used;
  for (const std::string& id : ids)
  {
    const std::string base = Sanitize(id);
    std::string name = base;
    for (int k = 2; used.count(name); ++k)
      name = base + "_" + std::to_string(k);
    if (name != base)
      warnings.push_back("building '" + id +
        "' has the output name of an earlier building; written as '" + name + "'");
    used.insert(name);
    names.push_back(name);
  }
  return names;
}

int RunPanorama(PanoramaOptions& options, const Ranks& ranks)
{
  std::string file = options.File, building = options.Building, out = options.Output,
              gbuffer = options.GBuffer;
  const bool all = options.All, json = options.Json, keepGoing = options.KeepGoing;
  const double nearDistance = options.Near, farDistance = options.Far,
               generalize = options.Generalize;
  Progress::Mode progressMode;
  if (!CheckPanoramaOptions(options, progressMode))
    return ExitUsage;
  vtkNew<vtkMCOPPanorama> panorama;
  ApplyStyleOptions(options, panorama->GetStylization());
  const ReaderOptions readerOptions = options.Reader;
  Progress progress(progressMode);
  const bool vti = !all && LowerExtension(out) == ".vti";
  // A picture alone needs no float targets: a fresh panorama's setup and
  // read-back are then a fraction (the .vti and the EXR carry the G-buffers).
  panorama->SetGBuffers(vti || !gbuffer.empty());

  LoadedCity city;
  city.Options = readerOptions;
  city.ProgressOutput = &progress;
  // One building: its neighbourhood only (what the cameras can see: occluders
  // up to --near in front, the far plane's reach behind, a metre to spare),
  // so a building out of a huge file needs memory for its surroundings only.
  city.NeighbourhoodRadius = std::max(nearDistance, farDistance < 0 ? 1.0 : farDistance) + 1.0;
  const bool ok = LoadCity(file, all ? std::string() : building, keepGoing, city);
  if (!ok)
  {
    PrintMessages(city.Messages);
    return ExitBadInput;
  }
  vtkTable* buildings = city.Extractor->GetBuildingTable();
  const vtkIdType nb = buildings->GetNumberOfRows();
  std::vector<vtkIdType> chosen;
  if (all)
  {
    for (vtkIdType b = 0; b < nb; ++b)
      chosen.push_back(b);
  }
  else if (!building.empty())
  {
    for (vtkIdType b = 0; b < nb; ++b)
      if (buildings->GetValueByName(b, "BuildingId").ToString() == building)
        chosen.push_back(b);
  }
  else if (nb == 1)
  {
    chosen.push_back(0);
  }
  if (chosen.size() > 1 && !all)
  {
    // One output name for several buildings would keep only the last.
    std::cerr << "urbanlens: error: " << file << ": gml:id '" << building << "' names "
              << chosen.size() << " buildings; --all writes each under its own name\n";
    return ExitBadInput;
  }
  if (chosen.empty())
  {
    std::cerr << "urbanlens: error: " << file << ": ";
    if (nb == 0)
      std::cerr << "has no buildings";
    else if (building.empty())
      std::cerr << "has " << nb << " buildings; choose one with --building ID or use --all";
    else
      std::cerr << "no building '" << building << "'";
    for (vtkIdType b = 0; b < nb && b < 5; ++b)
      std::cerr << (b ? ", " : " (e.g. ") << buildings->GetValueByName(b, "BuildingId").ToString();
    std::cerr << (nb ? ")\n" : "\n");
    return ExitBadInput;
  }

  // Output paths: files for one building, directories for --all.
  if (all)
  {
    if (out.empty())
      out = "panoramas";
    for (const std::string& dir : { out, gbuffer })
    {
      // Under mpirun every rank makes it: another rank's folder is no error
      // (a rank leaving here alone would wait for the others' collectives).
      if (!dir.empty() && !IsDirectory(dir) && ::mkdir(dir.c_str(), 0755) != 0 &&
        !(errno == EEXIST && IsDirectory(dir)))
      {
        std::cerr << "urbanlens: error: cannot create output directory '" << dir << "'\n";
        return ExitFailure;
      }
    }
  }
  else if (out.empty())
  {
    out = Sanitize(buildings->GetValueByName(chosen[0], "BuildingId").ToString()) + ".png";
  }
  auto folderOf = [all](const std::string& path) {
    if (all)
      return path;
    const std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
  };
  RemoveTemporariesOnSignal(folderOf(out));
  if (!gbuffer.empty())
    RemoveTemporariesOnSignal(folderOf(gbuffer));
  std::vector<std::string> chosenIds, names, nameWarnings;
  for (vtkIdType b : chosen)
    chosenIds.push_back(buildings->GetValueByName(b, "BuildingId").ToString());
  names = UniqueNames(chosenIds, nameWarnings);
  for (const std::string& warning : nameWarnings)
    std::cerr << "urbanlens: warning: " << file << ": " << warning << "\n";
  // Warnings of the reader and extractor, which a successful run printed nowhere.
  PrintWarnings(city);
  PanoramaJob job(options, city, panorama);
  if (!job.LoadThematic())
    return ExitBadInput;

  // --all streams its report: "[", then one object a line as each building
  // is done, then "]", so an interrupted batch keeps what it finished.
  std::string jsonText;
  bool firstEntry = true;
  int failures = 0;
  bool inputProblem = false;
  // Under mpirun the buildings are dealt out round robin; rank 0 merges the
  // reports (in building order, each with the rank that rendered it) and
  // writes the batch's index. One process streams its report as before.
  const bool streamed = ranks.Size() == 1;
  std::vector<std::string> reports, indexEntries; // "BUILDING-ORDER\tJSON", this rank's
  auto ordered = [](std::size_t c, const std::string& text) {
    char key[24];
    std::snprintf(key, sizeof(key), "%012zu\t", c);
    return key + text;
  };
  if (all && json && streamed)
    std::cout << "[" << std::flush;
  // Every exit from here on is collective and closes the report: one valid
  // document, one index, whichever rank failed.
  auto finish = [&](int code) {
    code = ranks.WorstCode(code);
    std::vector<std::string> merged = ranks.GatherToRoot(reports),
                             index = ranks.GatherToRoot(indexEntries);
    if (all && ranks.Rank() == 0)
    {
      std::sort(merged.begin(), merged.end());
      std::sort(index.begin(), index.end());
      auto text = [](const std::string& entry) { return entry.substr(entry.find('\t') + 1); };
      if (json && !streamed)
      {
        std::cout << "[";
        for (std::size_t k = 0; k < merged.size(); ++k)
          std::cout << (k ? ",\n" : "\n") << text(merged[k]);
      }
      // The index merges what the ranks wrote; one process leaves DIR as before.
      std::vector<std::string> entries;
      for (const std::string& entry : index)
        entries.push_back(text(entry));
      std::string error;
      if (!streamed && !WriteBatchIndex(out + "/index.json", file, ranks.Size(), entries, error))
      {
        std::cerr << "urbanlens: error: " << error << "\n";
        code = std::max(code, static_cast<int>(ExitFailure));
      }
    }
    if (all && json && (streamed || ranks.Rank() == 0))
      std::cout << "\n]\n" << std::flush;
    return code;
  };
  long share = 0, done = 0;
  for (std::size_t c = 0; c < chosen.size(); ++c)
    share += ranks.Owns(c);
  for (std::size_t c = 0; c < chosen.size(); ++c)
  {
    if (!ranks.Owns(c))
      continue;
    const vtkIdType b = chosen[c];
    const std::string id = chosenIds[c];
    // Counted when the building is done with, whichever way the body leaves.
    struct StepWhenDone
    {
      Progress& Output;
      long Done, Total;
      const std::string& Item;
      ~StepWhenDone() { this->Output.Step("panorama", this->Done, this->Total, this->Item); }
    } stepWhenDone{ progress, ++done, share, id };
    const auto start = std::chrono::steady_clock::now();
    city.Messages.Errors.clear();
    if (buildings->GetValueByName(b, "Facades").ToInt() == 0)
    {
      std::cerr << "urbanlens: error: " << file << ": building '" << id
                << "' has no walls, so no façades to show\n";
      inputProblem = true;
      continue;
    }
    const std::string picture = all ? out + "/" + names[c] + ".png" : out;
    std::string exr;
    if (!gbuffer.empty())
      exr = all ? gbuffer + "/" + names[c] + ".exr" : gbuffer;
    PanoramaBuildingReport report;
    report.Id = id;
    report.Rank = ranks.Rank();
    const PanoramaJob::Result result = job.Run(b, picture, exr, start, report);
    if (result == PanoramaJob::Stop)
      return finish(job.GetStopCode());
    if (result == PanoramaJob::NotRendered)
    {
      ++failures;
      continue;
    }
    if (all)
      indexEntries.push_back(ordered(c, urbanlens::json::Compact(PanoramaIndexEntry(report))));
    if (json)
    {
      jsonText = urbanlens::json::Compact(PanoramaReportJson(report)); // one line
      if (all && streamed)
      {
        std::cout << (firstEntry ? "\n" : ",\n") << jsonText << std::flush;
        firstEntry = false;
      }
      else if (all)
        reports.push_back(ordered(c, jsonText));
    }
    else
    {
      progress.EndLine(); // the report starts its own line, not after the bar
      std::cout << PanoramaReportLine(report, generalize > 0);
    }
  }
  if (json && !all)
    std::cout << jsonText << "\n";
  return finish(inputProblem ? ExitBadInput : failures ? ExitFailure : ExitOk);
}
}

Command AddPanoramaCommand(CLI::App& cli)
{
  auto options = std::make_shared<PanoramaOptions>();
  CLI::App* app =
    NewCommand(cli, "panorama", "the multi-perspective panorama of a building's facades",
      "The multi-perspective panorama of a building's facades (one orthographic\n"
      "camera per facade, side by side) as PNG, or as VTK image data (.vti) with\n"
      "the colour and every G-buffer array (WorldPosition, CameraId, Normal,\n"
      "Depth; spacing = the pixel size in metres), and its G-buffers as OpenEXR.\n"
      "With --all, OUT and --gbuffer are directories (one file per building).\n"
      "Thematic colouring (see Documentation/thematic.md): --thematic,\n"
      "--thematic-array or --panorama-raster with --colormap and --range;\n"
      "NaN = no data, grey stripes.");
  CLI::Option* colormap = AddPanoramaOptions(*app, options);
  return { app,
    [options, colormap](const Ranks& ranks) {
      options->ColormapGiven = colormap->count() > 0;
      return RunPanorama(*options, ranks);
    },
    true };
}
