// SPDX-License-Identifier: BSD-3-Clause
#include "BenchCity.h"

#include "BenchmarkStatistics.h"
#include "JsonWriter.h"
// By path: the generator lives with the tests (Testing/Tools) and is one header.
#include "../../Testing/Tools/MakeCity.h"

#include "vtkActor.h"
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
#include "vtkPoints.h"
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
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace
{
using Clock = urbanlens::BenchClock;
using urbanlens::Ms;
// A negative figure is one not measured here, as NaN is.
std::string F(double v, int digits = 1)
{
  return v < 0 ? std::string("-") : urbanlens::Fixed(v, digits);
}

// The city copied nx x ny times on a grid (buildings renumbered, ids made
// unique): a real district at the size of the paper's campus model.
vtkSmartPointer<vtkPolyData> Replicate(vtkPolyData* city, int nx, int ny)
{
  double b[6];
  city->GetBounds(b);
  const double dx = (b[1] - b[0]) * 1.1, dy = (b[3] - b[2]) * 1.1;
  auto* ids = vtkStringArray::SafeDownCast(city->GetFieldData()->GetAbstractArray("BuildingIds"));
  auto* building = vtkIntArray::SafeDownCast(city->GetCellData()->GetArray("BuildingIndex"));
  const vtkIdType nb = ids->GetNumberOfValues(), np = city->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->Allocate(np * nx * ny);
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkStringArray> outIds;
  outIds->SetName("BuildingIds");
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->GetCellData()->CopyAllocate(city->GetCellData(), city->GetNumberOfCells() * nx * ny);
  vtkIdType cellOut = 0;
  vtkNew<vtkIdList> cell;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
    {
      const vtkIdType offset = points->GetNumberOfPoints();
      const int copy = i * ny + j;
      for (vtkIdType p = 0; p < np; ++p)
      {
        double x[3];
        city->GetPoint(p, x);
        points->InsertNextPoint(x[0] + i * dx, x[1] + j * dy, x[2]);
      }
      for (vtkIdType c = 0; c < city->GetNumberOfCells(); ++c)
      {
        city->GetCellPoints(c, cell);
        for (vtkIdType k = 0; k < cell->GetNumberOfIds(); ++k)
          cell->SetId(k, cell->GetId(k) + offset);
        polys->InsertNextCell(cell);
        out->GetCellData()->CopyData(city->GetCellData(), c, cellOut++);
      }
      for (vtkIdType k = 0; k < nb; ++k)
        outIds->InsertNextValue(ids->GetValue(k) + "#" + std::to_string(copy));
    }
  out->SetPoints(points);
  out->SetPolys(polys);
  auto* outBuilding = vtkIntArray::SafeDownCast(out->GetCellData()->GetArray("BuildingIndex"));
  for (vtkIdType c = 0; c < cellOut; ++c)
    outBuilding->SetValue(c,
      building->GetValue(c % city->GetNumberOfCells()) +
        static_cast<int>((c / city->GetNumberOfCells()) * nb));
  out->GetFieldData()->AddArray(outIds);
  return out;
}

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
// memory is counted. The file lives in a scratch folder removed after.
bool CityScaleRow(CityBenchRow& row)
{
  char scratch[] = "/tmp/urbanlens-bench-city-XXXXXX";
  if (!::mkdtemp(scratch))
    return false;
  const std::string folder = scratch, file = folder + "/city100k.gml",
                    picture = folder + "/city.png", report = folder + "/city.json";
  const long long buildings = 100000;
  std::cerr << "urbanlens bench: writing a " << buildings << "-building city into " << folder
            << "\n";
  bool ok = false;
  if (std::FILE* out = std::fopen(file.c_str(), "wb"))
  {
    urbanlens::CityMaker maker(24);
    ok = maker.Write(out, buildings);
    ok = std::fclose(out) == 0 && ok;
  }
  struct stat st;
  if (ok && ::stat(file.c_str(), &st) == 0)
  {
    // The focus in the middle of the grid: a full d2 zone of neighbours.
    const std::string focus = urbanlens::CityMaker::BuildingId(buildings / 2 + 158);
    std::cerr << "urbanlens bench: urbanlens city on " << st.st_size / 1e6 << " MB\n";
    const pid_t pid = ::fork();
    if (pid == 0)
    {
      const int fd = ::open(report.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0 || ::dup2(fd, 1) < 0)
        ::_exit(127);
      ::execl("/proc/self/exe", "urbanlens", "city", file.c_str(), "--focus", focus.c_str(), "-o",
        picture.c_str(), "--json", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    struct rusage usage;
    ok = pid > 0 && ::wait4(pid, &status, 0, &usage) == pid && WIFEXITED(status) &&
      WEXITSTATUS(status) == 0;
    std::ifstream in(report);
    std::stringstream text;
    text << in.rdbuf();
    const std::string json = text.str();
    if (ok)
    {
      row.Model = "generated LoD2 city (Testing/Tools/MakeCity.h, seed 24)";
      row.Buildings = static_cast<long long>(ReportNumber(json, "buildings"));
      row.Triangles = static_cast<long long>(ReportNumber(json, "triangles"));
      row.CreaseLines = static_cast<long long>(ReportNumber(json, "crease_lines"));
      row.Width = 1280;
      row.Height = 960;
      row.FileMb = st.st_size / 1e6;
      row.ReadMs = ReportNumber(json, "read");
      row.WeightsMs = ReportNumber(json, "weights");
      row.LinesMs = ReportNumber(json, "lines");
      row.RenderMs = ReportNumber(json, "render");
      row.TotalMs = ReportNumber(json, "total");
      row.RssMb = usage.ru_maxrss * 1024.0 / 1e6; // KiB on Linux; MB as the file's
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

  const std::string model = "Berlin district x 25 (5 x 5 grid)";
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

    // The plain render: stock mapper, Phong, the same colours and lights.
    view->GetStyleGeometry()->Update();
    vtkNew<vtkPolyDataMapper> plainMapper;
    plainMapper->SetInputConnection(
      view->GetBuildingActor()->GetMapper()->GetInputConnection(0, 0));
    plainMapper->SetScalarModeToUseCellFieldData();
    plainMapper->SelectColorArray("StyleColor");
    plainMapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> plainActor;
    plainActor->SetMapper(plainMapper);
    plainActor->GetProperty()->DeepCopy(view->GetBuildingActor()->GetProperty());

    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(true);
    window->SetMultiSamples(0);
    vtkNew<vtkRenderer> styled, plain;
    styled->SetBackground(1, 1, 1);
    plain->SetBackground(1, 1, 1);
    view->Install(styled);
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
      row.CreaseLines = view->GetCreaseLines()->GetOutput()->GetNumberOfLines();
      row.Width = size.first;
      row.Height = size.second;
      window->SetSize(size.first, size.second);
      std::vector<double> ours, stock, change;
      window->AddRenderer(styled);
      row.FirstFrame = rows.empty() ? Frame(window) : -1; // shaders, upload: once per process
      Frame(window);
      window->RemoveRenderer(styled);
      window->AddRenderer(plain);
      Frame(window);
      window->RemoveRenderer(plain);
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
      }
      row.MultiStyle = urbanlens::Median(ours);
      row.PlainVtk = urbanlens::Median(stock);
      row.FocusChange = urbanlens::Median(change);
      // One more frame with fenced stages: where the time goes.
      window->AddRenderer(styled);
      view->GetPass()->FenceStagesOn();
      Frame(window);
      view->GetPass()->FenceStagesOff();
      window->RemoveRenderer(styled);
      row.GpuGeometry = view->GetPass()->GetGeometryTime();
      row.GpuLines = view->GetPass()->GetLinesTime();
      row.GpuCopy = view->GetPass()->GetCopyTime();
      rows.push_back(row);
    }
  }

  const std::string weightsModel = "weights, 20 000 buildings";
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

  const std::string scaleModel = "city scale, 100 000 buildings";
  if (!quick && wanted(scaleModel))
  {
    CityBenchRow row;
    if (CityScaleRow(row))
      rows.push_back(row);
  }
  return true;
}

void CityBenchMarkdown(std::ostream& md, const std::vector<CityBenchRow>& rows,
  const std::vector<CityWeightsRow>& weights)
{
  if (rows.empty() && weights.empty())
    return;
  md << "\n## The perception-motivated city view (Pan et al. 2013, Table 1)\n\n"
     << "The paper's campus model had about 100 K faces and 40 K lines (30.1 / 78.4 / 92.6 fps at "
        "1920x1080 / "
        "1024x768 / 800x600 on a GTX 280). No single real file here is that large, so the Berlin "
        "district "
        "(61 real buildings) is copied 25 times on a 5 x 5 grid. *multi-style* = a warm frame of "
        "vtkMultiStylePass (Phong, Gooch and crease lines blended, partial line visibility, "
        "weights on the GPU), "
        "*plain VTK* = the same polydata with a stock vtkPolyDataMapper, Phong, same colours, "
        "lights and window, "
        "*focus change* = the frame after a new focus building (CPU weights per building, table "
        "upload, no "
        "geometry upload), *first frame* = the first multi-style frame of the process (shaders "
        "compiled, "
        "geometry uploaded). Wall-clock per frame, `WaitForCompletion`-fenced; stage times from "
        "one more frame with "
        "glFinish fences between the stages (llvmpipe's timer queries say little).\n\n"
     << "| model | buildings | triangles | crease lines | size | multi-style ms | fps | plain VTK "
        "ms | "
        "multi-style / plain | focus change ms | first frame ms | stages: geometry / lines / copy "
        "ms |\n"
        "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|\n";
  urbanlens::Goal ratioGoal, changeGoal;
  for (const CityBenchRow& r : rows)
  {
    if (r.IsScale())
      continue;
    md << "| " << r.Model << " | " << r.Buildings << " | " << r.Triangles << " | " << r.CreaseLines
       << " | " << r.Width << "x" << r.Height << " | " << F(r.MultiStyle) << " | "
       << F(1000.0 / r.MultiStyle) << " | " << F(r.PlainVtk) << " | "
       << F(r.MultiStyle / r.PlainVtk, 2) << " | " << F(r.FocusChange) << " | " << F(r.FirstFrame)
       << " | " << F(r.GpuGeometry) << " / " << F(r.GpuLines) << " / " << F(r.GpuCopy) << " |\n";
    ratioGoal.Add(r.MultiStyle <= 1.5 * r.PlainVtk);
    changeGoal.Add(r.FocusChange - r.MultiStyle <= r.MultiStyle);
  }
  if (!weights.empty())
  {
    md << "\n*cold* = a new vtkFocusStyleWeights (bounding boxes from every point, R-tree built), "
          "*focus change* = "
          "the same filter after a new focus building (geometry cached: what a click costs).\n\n"
          "| weights | buildings | points | cold, ground ms | cold, rank (R-tree) ms | focus "
          "change, ground ms | "
          "focus change, rank ms | per point on the CPU (reports) ms "
          "|\n|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const CityWeightsRow& w : weights)
      md << "| Berlin district x 324 | " << w.Buildings << " | " << w.Points << " | "
         << F(w.PerBuilding, 2) << " | " << F(w.Rank, 2) << " | " << F(w.PerBuildingWarm, 2)
         << " | " << F(w.RankWarm, 2) << " | " << F(w.PerPoint, 2) << " |\n";
  }
  for (const CityBenchRow& r : rows)
  {
    if (!r.IsScale())
      continue;
    md
      << "\n*city scale* = `urbanlens city FILE --focus ID -o OUT.png --json` in a fresh process "
         "on "
         "a generated LoD2 city (Testing/Tools/MakeCity.h): the command's own stage timings "
         "(*read* = parse and triangulate, *lines* = crease lines) and its peak RSS from the "
         "kernel.\n\n"
         "| model | buildings | triangles | crease lines | file MB | read ms | read MB/s | weights "
         "ms | lines ms | render ms | total ms | RSS MB | RSS / file |\n"
         "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
      << "| " << r.Model << " | " << r.Buildings << " | " << r.Triangles << " | " << r.CreaseLines
      << " | " << F(r.FileMb) << " | " << F(r.ReadMs, 0) << " | "
      << F(r.FileMb / (r.ReadMs / 1000.0)) << " | " << F(r.WeightsMs, 0) << " | " << F(r.LinesMs, 0)
      << " | " << F(r.RenderMs, 0) << " | " << F(r.TotalMs, 0) << " | " << F(r.RssMb, 0) << " | "
      << F(r.RssMb / r.FileMb, 2) << " |\n";
  }
  md << "\n| goal | verdict |\n|---|---|\n";
  if (std::any_of(rows.begin(), rows.end(), [](const CityBenchRow& r) { return !r.IsScale(); }))
  {
    md << "| multi-style frame <= 1.5x the plain VTK frame | " << ratioGoal.Verdict() << " |\n"
       << "| a focus change costs at most one more frame | " << changeGoal.Verdict() << " |\n";
  }
  for (const CityBenchRow& r : rows)
    if (r.IsScale())
    {
      const double mbs = r.FileMb / (r.ReadMs / 1000.0);
      md << "| city scale: read >= 150 MB/s | " << (mbs >= 150 ? "met" : "missed") << " (" << F(mbs)
         << " MB/s) |\n"
         << "| city scale: RSS <= 2x the file | " << (r.RssMb <= 2 * r.FileMb ? "met" : "missed")
         << " (" << F(r.RssMb / r.FileMb, 2) << "x) |\n"
         << "| city scale: `urbanlens city` end to end <= 5 s | "
         << (r.TotalMs <= 5000 ? "met" : "missed") << " (" << F(r.TotalMs / 1000.0, 2) << " s) |\n";
    }
  for (const CityWeightsRow& w : weights)
    md << "| weights + R-tree for 20 000 buildings <= 50 ms (cold: boxes and tree built) | "
       << (std::max(w.PerBuilding, w.Rank) <= 50 ? "met" : "missed") << " ("
       << F(std::max(w.PerBuilding, w.Rank)) << " ms) |\n"
       << "| the same on a focus change (geometry cached) | "
       << (std::max(w.PerBuildingWarm, w.RankWarm) <= 50 ? "met" : "missed") << " ("
       << F(std::max(w.PerBuildingWarm, w.RankWarm)) << " ms) |\n";
}

void CityBenchJson(
  JsonWriter& w, const std::vector<CityBenchRow>& rows, const std::vector<CityWeightsRow>& weights)
{
  for (const CityBenchRow& r : rows)
  {
    if (r.IsScale())
    {
      w.BeginObject()
        .Value("model", r.Model)
        .Value("buildings", r.Buildings)
        .Value("triangles", r.Triangles)
        .Value("crease_lines", r.CreaseLines)
        .Value("width", r.Width)
        .Value("height", r.Height)
        .Value("file_mb", r.FileMb)
        .Value("read_ms", r.ReadMs)
        .Value("weights_ms", r.WeightsMs)
        .Value("lines_ms", r.LinesMs)
        .Value("render_ms", r.RenderMs)
        .Value("total_ms", r.TotalMs)
        .Value("rss_mb", r.RssMb)
        .EndObject();
      continue;
    }
    w.BeginObject()
      .Value("model", r.Model)
      .Value("buildings", r.Buildings)
      .Value("triangles", r.Triangles)
      .Value("crease_lines", r.CreaseLines)
      .Value("width", r.Width)
      .Value("height", r.Height)
      .Value("multistyle_ms", r.MultiStyle)
      .Value("plain_vtk_ms", r.PlainVtk)
      .Value("focus_change_ms", r.FocusChange)
      .Value("first_frame_ms", r.FirstFrame)
      .Value("gpu_geometry_ms", r.GpuGeometry)
      .Value("gpu_lines_ms", r.GpuLines)
      .Value("gpu_copy_ms", r.GpuCopy)
      .EndObject();
  }
  for (const CityWeightsRow& r : weights)
    w.BeginObject()
      .Value("model", "weights, 20 000 buildings")
      .Value("buildings", r.Buildings)
      .Value("points", r.Points)
      .Value("weights_per_building_ms", r.PerBuilding)
      .Value("weights_rank_ms", r.Rank)
      .Value("weights_per_point_ms", r.PerPoint)
      .Value("weights_focus_change_ms", r.PerBuildingWarm)
      .Value("weights_rank_focus_change_ms", r.RankWarm)
      .EndObject();
}
