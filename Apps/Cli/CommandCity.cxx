// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens city FILE --focus ID ... -o OUT.png`: the perception-motivated
// city view (Pan et al. 2013) of a whole file, rendered once.
#include "BenchmarkStatistics.h" // Ms: the report times its stages as the bench does
#include "CityLoader.h"
#include "CityViewOptions.h"
#include "CommandLine.h"
#include "Commands.h"
#include "OutputFiles.h"
#include "Ranks.h"
#include "TempFiles.h"

#include "UrbanLensJson.h"
#include "vtkBuildingLevelOfDetail.h"
#include "vtkBuildingQuery.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCityViewLegend.h"
#include "vtkCityViewSetup.h"
#include "vtkCreaseLines.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMultiStylePass.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtkUrbanLensHugePages.h"
#include "vtkWindowToImageFilter.h"
#include "vtksys/SystemTools.hxx"

#include <json/json.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace
{
const char* Usage =
  "usage: urbanlens city FILE --focus ID [--focus ID ...] [--focus-point X,Y[,Z]] "
  "[--focus-where NAME=VALUE|NAME>N|NAME<N ...] [--setup FILE.json] [--save-setup FILE.json] "
  "[--landmark ID "
  "...] "
  "[--landmarks FILE.json] [--metric 3d|ground|cityblock|rank] [--zones D0,D1,D2] [--rank-zones "
  "N0,N1,N2] "
  "[--composition point|building] [--multi-focus nearest|inverse|paper] [--size WxH] "
  "[--view AZIMUTH,ELEVATION,DISTANCE] [--zone-view] [--legend] [--no-lines] [--line-primitives] "
  "[--feature-angle DEG] [--importance-lod|--no-importance-lod] "
  "[--lod N] "
  "[--crs EPSG:N] -o OUT.png [--json] [--keep-going]";

using Clock = urbanlens::BenchClock;
using urbanlens::Ms;

struct CityOptions
{
  std::string File, Output, Size, View, FeatureAngle, SaveSetup;
  CityViewOptions Focus;
  bool Json = false, KeepGoing = false, ZoneView = false, NoLines = false, Legend = false,
       LinePrimitives = false;
  // --importance-lod counts up, --no-importance-lod down: 0 keeps the setup's value.
  int ImportanceLod = 0;
  ReaderOptions Reader;
};

int RunCity(CityOptions& options)
{
  const std::string file = options.File, out = options.Output;
  CityViewFocus focusSetup;
  if (int code = ParseCityViewOptions(options.Focus, focusSetup))
    return code;
  std::vector<double> view;
  int width = 1280, height = 960;
  double featureAngle = 30.0;
  const bool json = options.Json, keepGoing = options.KeepGoing, zoneView = options.ZoneView;
  const bool lines = !options.NoLines;
  const bool importanceLod =
    options.ImportanceLod != 0 ? options.ImportanceLod > 0 : focusSetup.ImportanceLOD;
  if (!CheckReaderOptions(options.Reader))
    return ExitUsage;
  ReaderOptions readerOptions = options.Reader;
  // The coarse forms come from the same read as the detail: every LoD is
  // read once and split below; a focus change never reads again.
  const int detailLod = readerOptions.Lod;
  if (importanceLod)
    readerOptions.Lod = vtkCityModelReader::AllLODs;
  if (const std::string& v = options.Size; !v.empty())
  {
    int w = 0, h = 0;
    char x = 0, rest = 0;
    if (std::sscanf(v.c_str(), "%d%c%d%c", &w, &x, &h, &rest) != 3 || x != 'x' || w < 16 ||
      h < 16 || w > 8192 || h > 8192)
      return Fail("--size needs WxH, 16 to 8192 pixels each, not '" + v + "'", ExitUsage);
    width = w;
    height = h;
  }
  if (const std::string& v = options.View; !v.empty())
  {
    if (!ParseList(v, view, 3) || view[1] < -90 || view[1] > 90)
      return Fail("--view needs AZIMUTH,ELEVATION,DISTANCE (degrees, degrees in -90..90, metres; "
                  "distance 0 fits the city), not '" +
          v + "'",
        ExitUsage);
  }
  if (const std::string& v = options.FeatureAngle; !v.empty())
  {
    char* end = nullptr;
    featureAngle = std::strtod(v.c_str(), &end);
    if (!end || end == v.c_str() || *end || !(featureAngle >= 0 && featureAngle <= 180))
      return Fail("--feature-angle needs degrees in 0..180, not '" + v + "'", ExitUsage);
  }
  if (file.empty() || out.empty())
    return Fail(
      std::string(file.empty() ? "no input file" : "no output (-o OUT.png)") + "\n" + Usage,
      ExitUsage);
  if (int code = CheckCityViewFoci(focusSetup))
    return code;
  if (vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(out)) != ".png")
    return Fail(out + ": the city view is written as PNG (give OUT.png)", ExitUsage);

  const auto start = Clock::now();
  if (int code = ReadCityViewLandmarks(options.Focus, file, focusSetup))
    return code;

  // Read going on after errors: whether the view can be drawn is judged on the triangles below.
  LoadedCity loaded;
  loaded.Options = readerOptions;
  // The view needs no per-polygon strings (ids, by index and field data
  // here); at 100 000 buildings they were 3.5 M strings at the reader's
  // peak, and the triangulator would copy them to every triangle.
  loaded.CellIdArrays = false;
  if (!ReadCity(file, "", true, loaded) && !loaded.Reader) // refused unread
  {
    PrintMessages(loaded.Messages);
    return ExitBadInput;
  }
  MessageCollector& messages = loaded.Messages;
  vtkCitySessionReader* reader = loaded.Reader;
  vtkNew<vtkCityGMLTriangulator> triangles;
  messages.Watch(triangles);
  {
    // The reader's output is released: the triangulator's input is the only
    // holder of the polygons.
    vtkNew<vtkPolyData> polygons;
    polygons->ShallowCopy(reader->GetOutput());
    reader->GetOutput()->Initialize();
    triangles->SetInputData(polygons);
  }
  triangles->Update();
  // The triangles go on from a producer of their own, so that the polygons
  // (the triangulator's input, its only holder now) can go.
  vtkNew<vtkPolyData> triangulated;
  triangulated->ShallowCopy(triangles->GetOutput());
  vtkNew<vtkTrivialProducer> triangleSource;
  triangleSource->SetOutput(triangulated);
  triangles->RemoveAllInputs();
  // The parse's millions of small blocks are freed by now but still
  // resident inside the heap; the stages below would reuse only part of it.
  vtkUrbanLensHugePages::ReleaseFreeHeap();
  vtkPolyData* city = triangulated;
  vtkAlgorithmOutput* cityPort = triangleSource->GetOutputPort();
  vtkNew<vtkPolyData> detailed, coarse;
  vtkNew<vtkTrivialProducer> detailSource, coarseSource;
  if (importanceLod)
  {
    const int missing = vtkBuildingLevelOfDetail::SplitLevels(city, detailLod, 1, detailed, coarse);
    if (missing)
      messages.Warnings.push_back(file + ": " + std::to_string(missing) + " buildings have no LoD" +
        std::to_string(detailLod) + " geometry and are left out");
    detailSource->SetOutput(detailed);
    coarseSource->SetOutput(coarse);
    city = detailed;
    cityPort = detailSource->GetOutputPort();
  }
  const bool fatal = city->GetNumberOfCells() == 0;
  if (fatal || (!keepGoing && !messages.Errors.empty()))
  {
    PrintMessages(messages);
    if (fatal && messages.Errors.empty())
      std::cerr << "urbanlens: error: " << file << ": no building surfaces to show\n";
    return ExitBadInput;
  }
  const auto read = Clock::now();

  const double* origin = reader->GetLocalOrigin();
  if (int code = ResolveCityViewFocus(file, city, origin, focusSetup))
    return code;
  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  const std::vector<std::string>& focus = focusSetup.Focus;

  vtkNew<vtkCityView> cityView;
  cityView->SetInputConnection(cityPort);
  if (importanceLod)
  {
    cityView->SetCoarseInputConnection(coarseSource->GetOutputPort());
    cityView->SetImportanceLOD(true);
  }
  cityView->GetCreaseLines()->SetFeatureAngle(featureAngle);
  cityView->SetLinesVisible(lines);
  if (options.LinePrimitives)
    cityView->SetCreaseLineMode(vtkMultiStylePass::LinePrimitives);
  // The weights on the CPU (the report's zone counts), timed as the paper's
  // first stage: the view's own filter, which the pass reads each frame (one
  // geometry cache, no per-point weights: the GPU weighs every fragment).
  vtkFocusStyleWeights* weights = cityView->GetWeights();
  focusSetup.Configure(weights);
  messages.Watch(weights);
  const std::size_t readErrors = messages.Errors.size();
  const auto weightsStart = Clock::now();
  weights->Update();
  const auto weightsEnd = Clock::now();
  if (messages.Errors.size() > readErrors)
  {
    PrintMessages(messages);
    return ExitUsage;
  }
  const auto linesStart = Clock::now();
  cityView->GetCreaseLines()->Update();
  const auto linesEnd = Clock::now();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(true);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(renderer);
  cityView->Install(renderer);
  cityView->GetPass()->SetZoneView(zoneView);
  cityView->SetGroundVisible(zoneView);
  vtkNew<vtkCityViewLegend> legend;
  if (options.Legend)
  {
    legend->SetWeights(cityView->GetWeights());
    legend->SetPass(cityView->GetPass());
    legend->Install(window);
  }
  const auto& centres = weights->GetFocusPoints();
  PlaceCityViewCamera(cityView, renderer, focusSetup, centres, origin, view);
  const auto renderStart = Clock::now();
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  const auto renderEnd = Clock::now();

  // Written beside the target and renamed when complete; a signal removes the temporary.
  const std::string folder = vtksys::SystemTools::GetFilenamePath(out);
  RemoveTemporariesOnSignal(folder.empty() ? std::string(".") : folder);
  std::string writeError;
  if (!WritePNGAtomically(grab->GetOutput(), out, writeError))
    return Fail(writeError, ExitFailure);
  if (!options.SaveSetup.empty())
  {
    // What was used, the camera included: loading it gives the same picture.
    vtkCityViewSetup::Settings used;
    used.FocusIds = focusSetup.NamedFocus;
    used.FocusPoints = focusSetup.FocusPoints;
    used.FocusWhere = focusSetup.Where;
    used.Landmarks = focusSetup.Landmarks;
    used.Metric = focusSetup.Metric;
    used.Composition = focusSetup.Composition;
    used.MultiFocus = focusSetup.MultiFocus;
    used.ImportanceLOD = importanceLod;
    for (int k = 0; k < 3; ++k)
    {
      used.Zones[k] = focusSetup.Zones[k];
      used.RankZones[k] = static_cast<int>(focusSetup.RankZones[k]);
    }
    vtkCamera* c = renderer->GetActiveCamera();
    used.View.Valid = true;
    c->GetPosition(used.View.Position);
    c->GetFocalPoint(used.View.FocalPoint);
    c->GetViewUp(used.View.ViewUp);
    used.View.ViewAngle = c->GetViewAngle();
    for (int k = 0; k < 3; ++k)
    {
      used.View.Position[k] += origin[k];
      used.View.FocalPoint[k] += origin[k];
    }
    vtkNew<vtkCityViewSetup> save;
    save->SetSettings(used);
    std::string error;
    if (!save->Write(options.SaveSetup, error))
      return Fail(error, ExitFailure);
  }
  const auto end = Clock::now();
  PrintMessages(messages);

  if (json)
  {
    vtkPolyData* weighted = weights->GetOutput();
    auto* counts =
      vtkIntArray::SafeDownCast(weighted->GetFieldData()->GetArray("ZoneBuildingCounts"));
    using urbanlens::json::Text;
    auto texts = [](const std::vector<std::string>& list) {
      Json::Value a(Json::arrayValue);
      for (const std::string& t : list)
        a.append(Text(t));
      return a;
    };
    Json::Value root;
    root["file"] = Text(file);
    root["output"] = Text(out);
    root["buildings"] = static_cast<Json::Int64>(ids ? ids->GetNumberOfValues() : 0);
    root["triangles"] = static_cast<Json::Int64>(city->GetNumberOfPolys());
    root["crease_lines"] =
      static_cast<Json::Int64>(cityView->GetCreaseLines()->GetNumberOfCreaseLines());
    root["metric"] = vtkFocusStyleWeights::GetMetricName(focusSetup.Metric);
    root["composition"] =
      focusSetup.Composition == vtkFocusStyleWeights::PerPoint ? "point" : "building";
    root["multi_focus"] = vtkFocusStyleWeights::GetMultiFocusName(focusSetup.MultiFocus);
    root["zones"] = urbanlens::json::Numbers(weights->GetEffectiveZones(), 3);
    if (importanceLod)
    {
      // What was drawn: the buildings in the line zone from their coarse form.
      vtkBuildingLevelOfDetail* lod = cityView->GetLevelOfDetail();
      Json::Value& l = root["importance_lod"];
      l["coarse_buildings"] = lod->GetNumberOfCoarseBuildings();
      l["lod1_buildings"] = lod->GetNumberOfFileCoarseBuildings();
      l["block_buildings"] = lod->GetNumberOfBlockBuildings();
      l["triangles_drawn"] = static_cast<Json::Int64>(lod->GetOutput()->GetNumberOfPolys());
    }
    Json::Value& f = root["focus"];
    f["ids"] = texts(focus);
    f["where"] = Json::Value(Json::arrayValue);
    for (std::size_t q = 0; q < focusSetup.Where.size(); ++q)
    {
      Json::Value w;
      w["query"] = Text(focusSetup.Where[q]);
      w["ids"] = texts(focusSetup.Matched[q]);
      f["where"].append(w);
    }
    f["points"] = Json::Value(Json::arrayValue);
    for (const auto& c : centres)
    {
      const double crs[3] = { c[0] + origin[0], c[1] + origin[1], c[2] + origin[2] };
      f["points"].append(urbanlens::json::Numbers(crs, 3));
    }
    root["landmarks"] = texts(focusSetup.Landmarks);
    Json::Value& zones = root["zone_buildings"];
    zones["pr"] = counts ? counts->GetValue(0) : 0;
    zones["npr"] = counts ? counts->GetValue(1) : 0;
    zones["line"] = counts ? counts->GetValue(2) : 0;
    root["size"].append(width);
    root["size"].append(height);
    Json::Value& t = root["timings_ms"];
    t["read"] = urbanlens::json::Number(Ms(start, read));
    t["weights"] = urbanlens::json::Number(Ms(weightsStart, weightsEnd));
    t["lines"] = urbanlens::json::Number(Ms(linesStart, linesEnd));
    t["render"] = urbanlens::json::Number(Ms(renderStart, renderEnd));
    t["total"] = urbanlens::json::Number(Ms(start, end));
    std::cout << urbanlens::json::Compact(root) << "\n";
  }
  return ExitOk;
}
}

Command AddCityCommand(CLI::App& cli)
{
  auto options = std::make_shared<CityOptions>();
  CLI::App* app = NewCommand(cli, "city", "the perception-motivated city view of the whole file",
    "The perception-motivated city view (Pan et al. 2013) of the whole file:\n"
    "Phong near the focus buildings or points, Gooch shading around them, line\n"
    "drawing far away, blended by distance (zones in metres, or buildings per\n"
    "zone for the rank metric); landmarks always Phong (ids, a JSON list,\n"
    "FILE.landmarks.json beside the data, or a generic attribute \"landmark\").\n"
    "See Documentation/cityview.md.");
  app->add_option("FILE", options->File, "CityGML or CityJSON model");
  app->add_option("-o,--output", options->Output, "the picture")->type_name("OUT.png");
  AddCityViewOptions(*app, options->Focus);
  app->add_option("--save-setup", options->SaveSetup, "write the setup used, camera included")
    ->type_name("FILE.json");
  app->add_option("--size", options->Size, "picture size (default 1280x960)")->type_name("WxH");
  app->add_option("--view", options->View, "camera (default: fitted)")
    ->type_name("AZIMUTH,ELEVATION,DISTANCE");
  app->add_flag("--zone-view", options->ZoneView, "colour the zones instead of the styles");
  app->add_flag("--legend", options->Legend,
    "draw the zone legend in the lower left corner: the styles and the zone bounds");
  app->add_flag("--no-lines", options->NoLines, "no crease lines");
  app->add_flag("--line-primitives", options->LinePrimitives,
    "crease lines as line primitives with partial visibility (slower; default: drawn inside the "
    "surfaces)");
  app->add_option("--feature-angle", options->FeatureAngle, "crease angle in degrees (default 30)")
    ->type_name("DEG");
  app->add_flag("--importance-lod,!--no-importance-lod", options->ImportanceLod,
    "draw buildings wholly in the line zone from their LoD1, else a block from the footprint "
    "(default off; --no-importance-lod overrides a setup's)");
  app->add_flag("--json", options->Json, "a JSON report on stdout");
  app->add_flag("--keep-going", options->KeepGoing, "render the valid rest of a file with errors");
  AddReaderOptions(*app, options->Reader);
  return { app, [options](const Ranks&) { return RunCity(*options); }, true };
}
