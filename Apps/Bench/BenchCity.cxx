// SPDX-License-Identifier: BSD-3-Clause
#include "BenchCity.h"

#include "BenchModels.h"
#include "BenchProbes.h"
#include "BenchmarkStatistics.h"
// By path: the generator lives with the tests (Testing/Tools) and is one header.
#include "../../Testing/Tools/MakeCity.h"

#include "vtkActor.h"
#include "vtkBuildingLevelOfDetail.h"
#include "vtkBuildingStyleGeometry.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkCityView.h"
#include "vtkCreaseLines.h"
#include "vtkFieldData.h"
#include "vtkFocusStyleWeights.h"
#include "vtkIntArray.h"
#include "vtkLightKit.h"
#include "vtkMultiStylePass.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStringArray.h"
#include "vtkTrivialProducer.h"
#include "vtksys/SystemTools.hxx"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <sys/stat.h>
#include <unistd.h>

namespace urbanlens
{
namespace bench
{
namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Ms;
double Frame(vtkRenderWindow* window)
{
  const auto a = Clock::now();
  window->Render();
  window->WaitForCompletion();
  return Ms(a, Clock::now());
}

// The number after "key": in the city command's JSON report (-1 if absent).
double ReportNumber(const std::string& text, const std::string& key)
{
  const std::size_t at = text.find("\"" + key + "\"");
  const std::size_t colon = at == std::string::npos ? at : text.find(':', at);
  if (colon == std::string::npos)
    return -1;
  return std::strtod(text.c_str() + colon + 1, nullptr);
}

// `urbanlens city` of a generated 100 000-building LoD2 city (Testing/Tools/
// MakeCity.h) in a fresh process, as a user runs it: its own stage timings
// and its peak RSS from the kernel (wait4), so nothing of the bench's own
// memory is counted; `repeat` runs, each stage's median and the highest
// peak. The file is on disk before the first run (the kernel's write-back
// of 381 MB would otherwise run beside it), in a scratch folder removed
// after.
bool MeasureCityScale(CityBenchRow& row, int repeat)
{
  char scratch[] = "/tmp/urbanlens-bench-city-XXXXXX";
  if (!::mkdtemp(scratch))
    return false;
  const std::string folder = scratch, file = folder + "/city100k.gml",
                    picture = folder + "/city.png";
  const long long buildings = 100000;
  std::cerr << "urbanlens bench: writing a " << buildings << "-building city into " << folder
            << "\n";
  bool ok = false;
  if (std::FILE* out = std::fopen(file.c_str(), "wb"))
  {
    urbanlens::CityMaker maker(24);
    ok = maker.Write(out, buildings);
    ok = std::fflush(out) == 0 && ::fsync(::fileno(out)) == 0 && ok;
    ok = std::fclose(out) == 0 && ok;
  }
  struct stat st;
  if (ok && ::stat(file.c_str(), &st) == 0)
  {
    // The focus in the middle of the grid: a full d2 zone of neighbours.
    const std::string focus = urbanlens::CityMaker::BuildingId(buildings / 2 + 158);
    std::cerr << "urbanlens bench: urbanlens city on " << st.st_size / 1e6 << " MB, " << repeat
              << " run(s)\n";
    std::vector<double> read, weights, lines, render, total;
    double rss = 0;
    std::string json;
    for (int r = 0; r < repeat && (r == 0 || ok); ++r)
    {
      const ChildRun run = RunChild(
        "/proc/self/exe", { "urbanlens", "city", file, "--focus", focus, "-o", picture, "--json" });
      ok = run.Ok;
      if (!ok)
        break;
      json = run.Out;
      read.push_back(ReportNumber(json, "read"));
      weights.push_back(ReportNumber(json, "weights"));
      lines.push_back(ReportNumber(json, "lines"));
      render.push_back(ReportNumber(json, "render"));
      total.push_back(ReportNumber(json, "total"));
      rss = std::max(rss, run.PeakRssMb);
    }
    if (ok)
    {
      row.Model = "generated LoD2 city (Testing/Tools/MakeCity.h, seed 24)";
      row.Buildings = static_cast<long long>(ReportNumber(json, "buildings"));
      row.Triangles = static_cast<long long>(ReportNumber(json, "triangles"));
      row.CreaseLines = static_cast<long long>(ReportNumber(json, "crease_lines"));
      row.Width = 1280;
      row.Height = 960;
      row.FileMb = st.st_size / 1e6;
      row.ReadMs = urbanlens::Median(read);
      row.WeightsMs = urbanlens::Median(weights);
      row.LinesMs = urbanlens::Median(lines);
      row.RenderMs = urbanlens::Median(render);
      row.TotalMs = urbanlens::Median(total);
      row.RssMb = rss;
      row.MultiStyle = row.PlainVtk = row.FocusChange = -1;
    }
    else
      std::cerr << "urbanlens bench: the city command failed on " << file << "\n";
  }
  vtksys::SystemTools::RemoveADirectory(folder);
  return ok;
}
}

bool BenchCity(const std::string& dataDir, int repeat, bool quick,
  const std::function<bool(const std::string&)>& wanted, std::vector<CityBenchRow>& rows,
  std::vector<CityWeightsRow>& weightRows)
{
  vtkNew<vtkCityGMLBuildingReader> reader;
  reader->SetFileName((dataDir + "/berlin_open_data_sample_data.citygml").c_str());
  vtkNew<vtkCityGMLTriangulator> triangles;
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->Update();
  vtkPolyData* berlin = triangles->GetOutput();
  if (berlin->GetNumberOfCells() == 0)
  {
    std::cerr << "urbanlens: error: bench: the Berlin district could not be read from " << dataDir
              << "\n";
    return false;
  }

  const std::string model = CityViewRow;
  if (wanted(model))
  {
    vtkNew<vtkTrivialProducer> source;
    source->SetOutput(Replicate(berlin, 5, 5));
    vtkPolyData* city = vtkPolyData::SafeDownCast(source->GetOutputDataObject(0));
    vtkNew<vtkCityView> view;
    view->SetInputConnection(source->GetOutputPort());
    auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
    const std::string focusA = "BLDG_0003000e002837ee#12", focusB = "BLDG_0003000f001c079c#6";
    view->GetWeights()->AddFocusBuilding(focusA);
    view->GetCreaseLines()->Update();
    // The same view with the crease lines as line primitives (the old path,
    // CreaseLineMode LinePrimitives), measured in the same run.
    vtkNew<vtkCityView> primitives;
    primitives->SetCreaseLineMode(vtkMultiStylePass::LinePrimitives);
    primitives->SetInputConnection(source->GetOutputPort());
    primitives->GetWeights()->AddFocusBuilding(focusA);
    primitives->GetCreaseLines()->Update();
    // The same city with importance-driven LoD (blocks: the district has LoD2 only).
    vtkNew<vtkCityView> lodView;
    lodView->SetInputConnection(source->GetOutputPort());
    lodView->SetImportanceLOD(true);
    lodView->GetWeights()->AddFocusBuilding(focusA);
    lodView->GetCreaseLines()->Update();
    const long long lodTriangles = lodView->GetLevelOfDetail()->GetOutput()->GetNumberOfPolys();

    // The plain render: stock mapper, Phong, the same colours and lights, of
    // the triangles as they are (the lines-in-surfaces view gives each
    // triangle its own corners; plain VTK would not).
    primitives->GetStyleGeometry()->Update();
    vtkNew<vtkPolyDataMapper> plainMapper;
    plainMapper->SetInputConnection(
      primitives->GetBuildingActor()->GetMapper()->GetInputConnection(0, 0));
    plainMapper->SetScalarModeToUseCellFieldData();
    plainMapper->SelectColorArray("StyleColor");
    plainMapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> plainActor;
    plainActor->SetMapper(plainMapper);
    plainActor->GetProperty()->DeepCopy(view->GetBuildingActor()->GetProperty());

    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(true);
    window->SetMultiSamples(0);
    vtkNew<vtkRenderer> styled, plain, old, lodStyled;
    for (vtkRenderer* ren : { styled.Get(), plain.Get(), old.Get(), lodStyled.Get() })
      ren->SetBackground(1, 1, 1);
    view->Install(styled);
    primitives->Install(old);
    lodView->Install(lodStyled);
    old->SetActiveCamera(styled->GetActiveCamera());
    lodStyled->SetActiveCamera(styled->GetActiveCamera());
    plain->AddActor(plainActor);
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(0.85);
    lights->AddLightsToRenderer(plain);
    plain->SetActiveCamera(styled->GetActiveCamera());
    double b[6];
    city->GetBounds(b);
    const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
    view->LookAt(styled, centre, 200.0, 35.0, 0.0);

    const std::vector<std::pair<int, int>> sizes = quick
      ? std::vector<std::pair<int, int>>{ { 1024, 768 } }
      : std::vector<std::pair<int, int>>{ { 1920, 1080 }, { 1024, 768 }, { 800, 600 } };
    for (const auto& size : sizes)
    {
      std::cerr << "urbanlens bench: city view " << size.first << "x" << size.second << "\n";
      CityBenchRow row;
      row.Model = model;
      row.Buildings = ids->GetNumberOfValues();
      row.Triangles = city->GetNumberOfPolys();
      row.CreaseLines = primitives->GetCreaseLines()->GetOutput()->GetNumberOfLines();
      row.Width = size.first;
      row.Height = size.second;
      window->SetSize(size.first, size.second);
      std::vector<double> ours, stock, change, lines, lodOurs, lodChange;
      window->AddRenderer(styled);
      row.FirstFrame = rows.empty() ? Frame(window) : -1; // shaders, upload: once per process
      Frame(window);
      window->RemoveRenderer(styled);
      for (vtkRenderer* warm : { plain.Get(), old.Get(), lodStyled.Get() })
      {
        window->AddRenderer(warm);
        Frame(window);
        window->RemoveRenderer(warm);
      }
      for (int k = 0; k < repeat; ++k)
      {
        window->AddRenderer(styled);
        ours.push_back(Frame(window));
        // A focus change: new weights on the CPU, the table and uniforms on the GPU.
        view->GetWeights()->RemoveAllFocusBuildings();
        view->GetWeights()->AddFocusBuilding(k % 2 ? focusA : focusB);
        change.push_back(Frame(window));
        window->RemoveRenderer(styled);
        window->AddRenderer(plain);
        stock.push_back(Frame(window));
        window->RemoveRenderer(plain);
        // The old path on the same focus as the frame just measured.
        primitives->GetWeights()->RemoveAllFocusBuildings();
        primitives->GetWeights()->AddFocusBuilding(k % 2 ? focusA : focusB);
        window->AddRenderer(old);
        Frame(window); // its table for the new focus
        lines.push_back(Frame(window));
        window->RemoveRenderer(old);
        // The LoD view: the same foci in the same order.
        window->AddRenderer(lodStyled);
        lodOurs.push_back(Frame(window));
        lodView->GetWeights()->RemoveAllFocusBuildings();
        lodView->GetWeights()->AddFocusBuilding(k % 2 ? focusA : focusB);
        lodChange.push_back(Frame(window));
        window->RemoveRenderer(lodStyled);
      }
      row.MultiStyle = urbanlens::Median(ours);
      row.PlainVtk = urbanlens::Median(stock);
      row.FocusChange = urbanlens::Median(change);
      row.LinePrimitives = urbanlens::Median(lines);
      // One more frame of each with fenced stages: where the time goes.
      auto stages = [&](vtkRenderer* ren, vtkCityView* v, double t[3]) {
        window->AddRenderer(ren);
        v->GetPass()->FenceStagesOn();
        Frame(window);
        v->GetPass()->FenceStagesOff();
        window->RemoveRenderer(ren);
        t[0] = v->GetPass()->GetGeometryTime();
        t[1] = v->GetPass()->GetLinesTime();
        t[2] = v->GetPass()->GetCopyTime();
      };
      double t[3];
      stages(styled, view, t);
      row.GpuGeometry = t[0];
      row.GpuLines = t[1];
      row.GpuCopy = t[2];
      stages(old, primitives, row.LinePrimitiveStages);
      row.LodTriangles = lodTriangles;
      row.LodMultiStyle = urbanlens::Median(lodOurs);
      row.LodFocusChange = urbanlens::Median(lodChange);
      rows.push_back(row);
    }
  }

  const std::string weightsModel = WeightsRow;
  if (wanted(weightsModel))
  {
    std::cerr << "urbanlens bench: weights for 20 000 buildings\n";
    // 18 x 18 copies of the 61 buildings: 19 764 buildings.
    auto city = Replicate(berlin, 18, 18);
    CityWeightsRow row;
    auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
    row.Buildings = ids->GetNumberOfValues();
    row.Points = city->GetNumberOfPoints();
    // Cold: a new filter (boxes of all points, R-tree built); warm: the same
    // filter after a new focus (what the view pays on a click).
    auto time = [&](int metric, bool points, bool warm) {
      std::vector<double> t;
      vtkNew<vtkFocusStyleWeights> kept;
      for (int k = 0; k < std::max(3, repeat / 3); ++k)
      {
        vtkNew<vtkFocusStyleWeights> fresh;
        vtkFocusStyleWeights* w = warm ? kept.Get() : fresh.Get();
        w->SetInputData(city);
        w->RemoveAllFocusBuildings();
        w->AddFocusBuilding(ids->GetValue(9000 + k));
        w->SetMetric(metric);
        w->SetComposition(
          points ? vtkFocusStyleWeights::PerPoint : vtkFocusStyleWeights::PerBuilding);
        w->SetComputePointWeights(points);
        if (warm && k == 0)
          w->Update(); // the first computation fills the cache
        w->RemoveAllFocusBuildings();
        w->AddFocusBuilding(ids->GetValue(9001 + k));
        const auto a = Clock::now();
        w->Update();
        t.push_back(Ms(a, Clock::now()));
      }
      return urbanlens::Median(t);
    };
    time(vtkFocusStyleWeights::Ground2D, false, false); // warm-up: the city's pages touched once
    row.PerBuilding = time(vtkFocusStyleWeights::Ground2D, false, false);
    row.Rank = time(vtkFocusStyleWeights::BuildingRank, false, false);
    row.PerBuildingWarm = time(vtkFocusStyleWeights::Ground2D, false, true);
    row.RankWarm = time(vtkFocusStyleWeights::BuildingRank, false, true);
    row.PerPoint = time(vtkFocusStyleWeights::Ground2D, true, false);
    weightRows.push_back(row);
  }

  const std::string scaleModel = CityScaleRow;
  if (!quick && wanted(scaleModel))
  {
    CityBenchRow row;
    if (MeasureCityScale(row, repeat))
      rows.push_back(row);
  }
  return true;
}
}
}
