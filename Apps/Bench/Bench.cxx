// SPDX-License-Identifier: BSD-3-Clause
// Measures, in one run, the panorama against what a user would do with stock
// VTK and against one single-camera render of the same pixels; the paper's
// Table 1 stages; scaling with camera and pixel counts; the reader against
// VTK's own vtkCityGMLReader; the city view; the grown wall rings. Every
// figure is a median of --repeat runs after one warm-up run.
#include "Bench.h"

#include "BenchCity.h"
#include "BenchModels.h"
#include "BenchPanorama.h"
#include "BenchReader.h"
#include "BenchReport.h"
#include "BenchRings.h"
#include "BenchmarkStatistics.h"
#include "Commands.h"
#include "OutputFiles.h"

#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>

namespace urbanlens
{
namespace bench
{
namespace
{
// The panorama rows: the models of Data/ at each size, the towers, the
// pixel series and building after building.
bool PanoramaRows(const std::string& dataDir, bool quick,
  const std::function<bool(const std::string&)>& wanted, PanoramaRunner& bench, Results& out)
{
  std::cerr << "urbanlens bench: preparing models\n";
  std::vector<Model> models;
  for (const ModelFile& file : PanoramaModels())
    models.push_back(FromFile(file, dataDir));
  const std::vector<double> sizes =
    quick ? std::vector<double>{ 1.07e6 } : std::vector<double>{ 1.07e6, 5.5e6 };
  for (const Model& m : models)
  {
    if (!m.Geometry)
      return false;
    for (double px : sizes)
    {
      if (!wanted(m.Name))
        continue;
      std::cerr << "urbanlens bench: " << m.Name << " at " << px / 1e6 << " MP\n";
      out.Table1.push_back(bench.Measure(m, px, true, m.Name));
    }
  }
  for (int n : TowerWalls(quick))
  {
    if (!wanted(TowerName(n)))
      continue;
    std::cerr << "urbanlens bench: tower of " << n << " walls\n";
    out.Scaling.push_back(bench.Measure(Tower(n), 1.07e6, n <= 320 || !quick, TowerName(n)));
  }
  out.PixelModel = models[2].Name;
  for (double px :
    quick ? std::vector<double>{ 0.25e6, 1e6 } : std::vector<double>{ 0.25e6, 1e6, 4e6, 8e6 })
  {
    if (wanted(models[2].Name))
      out.PixelRows.push_back(bench.Measure(models[2], px, false, models[2].Name));
  }

  // Building after building (panorama --all): targets kept against made
  // anew, alternating so that neither gets the warmer machine.
  if (wanted(models[3].Name) && models[3].Geometry)
  {
    std::cerr << "urbanlens bench: building after building\n";
    std::vector<double> kept, remade;
    int warm = 0;
    bench.Batch(models[3], true, 2048, warm); // shaders compiled, caches warm
    for (int i = 0; i < std::max(1, bench.Repeat / 4); ++i)
    {
      remade.push_back(bench.Batch(models[3], false, 2048, out.Batch.Buildings));
      kept.push_back(bench.Batch(models[3], true, 2048, out.Batch.Buildings));
    }
    out.Batch.Kept = urbanlens::Median(kept);
    out.Batch.Remade = urbanlens::Median(remade);
  }
  return true;
}
}

int Run(const Options& options, const std::string& self)
{
  std::string dataDir = URBANLENS_SOURCE_DATA_DIR;
  if (const char* d = std::getenv("URBANLENS_DATA"))
    dataDir = d;
  // --only: the rows whose model or file name contains TEXT (profiling one
  // case without the rest of the run), judged on the names of this run's
  // rows before a model is read or a window opened.
  const std::string only = options.Only;
  auto wanted = [&only](const std::string& name) {
    return only.empty() || name.find(only) != std::string::npos;
  };
  const std::vector<std::string> names = RowNames(options.Quick);
  if (std::none_of(names.begin(), names.end(), wanted))
  {
    std::cerr << "urbanlens: error: bench: --only '" << only
              << "' matches no row (models such as 'SIG3D house', 'tower, 40 walls', "
                 "'CityGML_v2.gml', 'Berlin district')\n";
    return ExitUsage;
  }

  Results results;
  results.Asked = options;
  PanoramaRunner bench;
  bench.Repeat = options.Repeat;
  bench.OursOnly = options.OursOnly;
  results.Renderer = bench.Renderer();
  char scratch[] = "/tmp/urbanlens-bench-XXXXXX";
  if (!::mkdtemp(scratch))
  {
    std::cerr << "urbanlens: error: cannot create a scratch folder in /tmp: "
              << std::strerror(errno) << "\n";
    return ExitFailure;
  }
  bench.Scratch = scratch;
  // The first frames' files go when the run ends, however it ends here.
  struct RemoveScratch
  {
    std::string Dir;
    // The whole folder, whatever the runs wrote into it.
    ~RemoveScratch() { vtksys::SystemTools::RemoveADirectory(this->Dir); }
  } removeScratch{ scratch };

  if (!PanoramaRows(dataDir, options.Quick, wanted, bench, results))
    return ExitBadInput;
  BenchReaders(
    dataDir, self, options.Repeat, options.Quick, wanted, results.Readers, results.BigReaderRow);
  if (!BenchCity(dataDir, options.Repeat, options.Quick, wanted, results.City, results.Weights))
    return ExitBadInput;
  if (!BenchRings(dataDir, scratch, self, options.Repeat, options.Quick, wanted, results.Rings))
    return ExitBadInput;

  const std::string md = Markdown(results);
  std::cout << (options.Json ? JsonText(results) : md);
  std::string error;
  if (!options.Markdown.empty() && !WriteTextAtomically(options.Markdown, md, error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return ExitFailure;
  }
  return ExitOk;
}
}
}
