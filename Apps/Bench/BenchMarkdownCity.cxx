// SPDX-License-Identifier: BSD-3-Clause
// The bench's Markdown sections of the city view (Pan et al. 2013) and of
// the grown wall rings (issue 26).
#include "BenchReport.h"

#include "BenchmarkStatistics.h"

#include <algorithm>
#include <cmath>

namespace urbanlens
{
namespace bench
{
namespace
{
// A negative figure is one not measured here, as NaN is.
std::string F(double v, int digits = 1)
{
  return v < 0 ? std::string("-") : urbanlens::Fixed(v, digits);
}
}

void CityMarkdown(std::ostream& md, const Results& run)
{
  const std::vector<CityBenchRow>& rows = run.City;
  const std::vector<CityWeightsRow>& weights = run.Weights;
  if (rows.empty() && weights.empty())
    return;
  md << "\n## The perception-motivated city view (Pan et al. 2013, Table 1)\n\n"
     << "The paper's campus model had about 100 K faces and 40 K lines (30.1 / 78.4 / 92.6 fps at "
        "1920x1080 / "
        "1024x768 / 800x600 on a GTX 280). No single real file here is that large, so the Berlin "
        "district "
        "(61 real buildings) is copied 25 times on a 5 x 5 grid. *multi-style* = a warm frame of "
        "vtkMultiStylePass (Phong, Gooch and crease lines blended, the lines drawn inside the "
        "surfaces, weights on the GPU), "
        "*line primitives* = the same frame with the crease lines drawn as line primitives with "
        "partial visibility (CreaseLineMode LinePrimitives, the old path), "
        "*plain VTK* = the same polydata with a stock vtkPolyDataMapper, Phong, same colours, "
        "lights and window, "
        "*focus change* = the frame after a new focus building (CPU weights per building, table "
        "upload, no "
        "geometry upload), *first frame* = the first multi-style frame of the process (shaders "
        "compiled, "
        "geometry uploaded). Wall-clock per frame, `WaitForCompletion`-fenced; stage times from "
        "one more frame with "
        "glFinish fences between the stages (llvmpipe's timer queries say little). *LoD* = the "
        "same view with importance-driven level of detail (`vtkCityView::SetImportanceLOD`: "
        "buildings wholly in the line zone drawn as blocks from their footprints): triangles "
        "drawn, its frame, and its focus change (the drawn city rebuilt, its crease lines found "
        "and the geometry uploaded again).\n\n"
     << "| model | buildings | triangles | crease lines | size | multi-style ms | fps | plain VTK "
        "ms | "
        "multi-style / plain | focus change ms | first frame ms | stages: geometry / lines / copy "
        "ms | line primitives ms | line primitives / plain | their stages ms | LoD triangles | LoD "
        "multi-style ms | LoD focus change ms |\n"
        "|---|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---|---:|---:|---:|\n";
  urbanlens::Goal ratioGoal, changeGoal;
  for (const CityBenchRow& r : rows)
  {
    if (r.IsScale())
      continue;
    md << "| " << r.Model << " | " << r.Buildings << " | " << r.Triangles << " | " << r.CreaseLines
       << " | " << r.Width << "x" << r.Height << " | " << F(r.MultiStyle) << " | "
       << F(1000.0 / r.MultiStyle) << " | " << F(r.PlainVtk) << " | "
       << F(r.MultiStyle / r.PlainVtk, 2) << " | " << F(r.FocusChange) << " | " << F(r.FirstFrame)
       << " | " << F(r.GpuGeometry) << " / " << F(r.GpuLines) << " / " << F(r.GpuCopy) << " | "
       << F(r.LinePrimitives) << " | "
       << (r.LinePrimitives < 0 ? std::string("-") : F(r.LinePrimitives / r.PlainVtk, 2)) << " | "
       << F(r.LinePrimitiveStages[0]) << " / " << F(r.LinePrimitiveStages[1]) << " / "
       << F(r.LinePrimitiveStages[2]) << " | " << r.LodTriangles << " | " << F(r.LodMultiStyle)
       << " | " << F(r.LodFocusChange) << " |\n";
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
         "a generated LoD2 city (Testing/Tools/MakeCity.h, on disk before the first run): the "
         "command's own stage timings (*read* = parse and triangulate, *lines* = crease lines), "
         "each the median of the runs (--repeat), and the highest peak RSS from the "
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

void RingMarkdown(std::ostream& md, const RingBench& bench)
{
  if (bench.Rows.empty())
    return;
  md << "\n## One wall ring of a real building grown (issue 26)\n\n"
     << "`Data/CityGML_v2.gml` with its longest wall ring grown to *points* positions, every one "
        "written twice in a row (half of them distinct, as reported), on the ring's own edges "
        "or moved up to 0.5 m out of its plane (a bent wall, cut into planar pieces); each stage "
        "a fresh filter: *read* = vtkCityGMLBuildingReader (parse, ring checks), *triangulate* = "
        "vtkCityGMLTriangulator (what the panorama draws), *façades* = vtkFacadeExtractor. "
        "*ear clipping* = the same two stages with every polygon ear-clipped, as before "
        "(LargePolygonPoints at its maximum), on the smallest ring only. *growth* = the total "
        "against the row ten times smaller; n log n would give "
        "10 log(10 n) / log n.\n\n"
     << "| ring | points | distinct | read ms | triangulate ms | façades ms | total ms | "
        "triangles | façades | growth | n log n | ear clipping: triangulate ms | ear clipping: "
        "façades ms |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  urbanlens::Goal growth;
  for (std::size_t i = 0; i < bench.Rows.size(); ++i)
  {
    const RingBenchRow& r = bench.Rows[i];
    std::string ratio = "-", bound = "-";
    if (i > 0 && bench.Rows[i - 1].Kind == r.Kind && bench.Rows[i - 1].Points * 10 == r.Points)
    {
      const RingBenchRow& p = bench.Rows[i - 1];
      const double g = r.Total / p.Total;
      const double n = static_cast<double>(p.Distinct);
      const double nlogn = 10.0 * std::log(10.0 * n) / std::log(n);
      ratio = F(g, 2);
      bound = F(nlogn, 2);
      growth.Add(g <= nlogn);
    }
    md << "| " << r.Kind << " | " << r.Points << " | " << r.Distinct << " | " << F(r.Read) << " | "
       << F(r.Triangulate) << " | " << F(r.FacadesMs) << " | " << F(r.Total) << " | " << r.Triangles
       << " | " << r.Facades << " | " << ratio << " | " << bound << " | " << F(r.EarTriangulate)
       << " | " << F(r.EarFacades) << " |\n";
  }
  md << "\n`urbanlens info` of the bent 200 000-point ring, the whole command in a fresh process: "
     << F(bench.InfoMs) << " ms.\n\n"
     << "| goal | verdict |\n|---|---|\n"
     << "| every stage together grows no faster than n log n per decade of points | "
     << growth.Verdict() << " |\n"
     << "| `info` of the 200 000-point ring in under 2 s | "
     << (bench.InfoMs < 0         ? "not measured"
            : bench.InfoMs < 2000 ? "met"
                                  : "missed")
     << " |\n";
}
}
}
