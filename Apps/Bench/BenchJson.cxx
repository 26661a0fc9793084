// SPDX-License-Identifier: BSD-3-Clause
// The bench's rows as JSON: the one place where each kind of row gets its keys.
#include "BenchModels.h"
#include "BenchReport.h"

#include "vtkGBufferEXRWriter.h"

#include <cmath>
#include <vector>

namespace urbanlens
{
namespace bench
{
namespace
{
// A figure not measured (NaN, or < 0 where `negativeIsNone`) is null, as
// scripts read it.
Json::Value Number(double v, bool negativeIsNone = false)
{
  if (!std::isfinite(v) || (negativeIsNone && v < 0))
    return Json::Value(Json::nullValue);
  return Json::Value(v);
}

Json::Value Count(long long v)
{
  return Json::Value(static_cast<Json::Int64>(v));
}

Json::Value RowOf(const std::string& model)
{
  Json::Value row(Json::objectValue);
  row["model"] = model;
  return row;
}

Json::Value ToJson(const PanoramaRow& r)
{
  Json::Value row = RowOf(r.Model);
  row["vertices"] = Count(r.Vertices);
  row["covered"] = Number(r.Covered);
  row["one_camera_covered"] = Number(r.OneCameraCovered);
  row["drawn_triangles"] = Count(r.Triangles);
  row["cameras"] = r.Cameras;
  row["pixels"] = Count(r.Pixels);
  const std::pair<const char*, double> times[] = { { "setup_ms", r.Setup },
    { "synthesis_ms", r.Synthesis }, { "stylization_ms", r.Stylization },
    { "stylization_xdog_ms", r.StylizationXDoG }, { "readback_ms", r.ReadBack },
    { "total_ms", r.Total }, { "stock_ms", r.Stock }, { "stock_no_msaa_ms", r.StockNoAA },
    { "single_ms", r.Single }, { "one_camera_ms", r.OneCamera }, { "stock_cold_ms", r.StockCold },
    { "first_frame_ms", r.FirstFrame }, { "first_frame_exr_ms", r.FirstExr },
    { "exr_float_planes_ms", r.FloatExr }, { "stock_first_ms", r.StockFirst },
    { "first_png_ms", r.FirstPicture }, { "first_png_gbuffers_ms", r.FirstPictureGBuffers },
    { "first_png_render_ms", r.FirstRender }, { "first_png_setup_ms", r.FirstPictureSetup },
    { "first_png_readback_ms", r.FirstPictureReadBack }, { "first_png_write_ms", r.FirstPng },
    { "stock_first_png_write_ms", r.StockFirstPng }, { "png_encode_ours_ms", r.PngOurs },
    { "png_encode_vtk_ms", r.PngVtk }, { "first_setup_ms", r.FirstSetup },
    { "first_readback_ms", r.FirstReadBack }, { "scene_build_rtree_ms", r.BuildIndexed },
    { "scene_build_every_triangle_ms", r.BuildBrute },
    { "scene_build_every_pixel_ms", r.BuildPerPixel },
    { "one_camera_synthesis_ms", r.OneCameraSynthesis } };
  for (const auto& t : times)
    row[t.first] = Number(t.second);
  Json::Value& exr = row["exr_by_compression"] = Json::Value(Json::objectValue);
  for (int c = vtkGBufferEXRWriter::NoCompression; c <= vtkGBufferEXRWriter::PIZ; ++c)
  {
    Json::Value& one = exr[vtkGBufferEXRWriter::GetCompressionName(c)];
    one["ms"] = Number(r.ExrMs[c]);
    one["mb"] = Number(r.ExrMB[c]);
  }
  return row;
}

Json::Value ToJson(const CityBenchRow& r)
{
  Json::Value row = RowOf(r.Model);
  row["buildings"] = Count(r.Buildings);
  row["triangles"] = Count(r.Triangles);
  row["crease_lines"] = Count(r.CreaseLines);
  row["width"] = r.Width;
  row["height"] = r.Height;
  // The city-scale row is `urbanlens city`'s stages; the others are frames.
  const std::vector<std::pair<const char*, double>> figures = r.IsScale()
    ? std::vector<std::pair<const char*, double>>{ { "file_mb", r.FileMb }, { "read_ms", r.ReadMs },
        { "weights_ms", r.WeightsMs }, { "lines_ms", r.LinesMs }, { "render_ms", r.RenderMs },
        { "total_ms", r.TotalMs }, { "rss_mb", r.RssMb } }
    : std::vector<std::pair<const char*, double>>{ { "multistyle_ms", r.MultiStyle },
        { "plain_vtk_ms", r.PlainVtk }, { "focus_change_ms", r.FocusChange },
        { "first_frame_ms", r.FirstFrame }, { "gpu_geometry_ms", r.GpuGeometry },
        { "gpu_lines_ms", r.GpuLines }, { "gpu_copy_ms", r.GpuCopy },
        { "line_primitives_ms", r.LinePrimitives },
        { "line_primitives_geometry_ms", r.LinePrimitiveStages[0] },
        { "line_primitives_lines_ms", r.LinePrimitiveStages[1] },
        { "line_primitives_copy_ms", r.LinePrimitiveStages[2] },
        { "lod_multistyle_ms", r.LodMultiStyle }, { "lod_focus_change_ms", r.LodFocusChange } };
  for (const auto& f : figures)
    row[f.first] = Number(f.second);
  if (!r.IsScale())
    row["lod_triangles"] = Count(r.LodTriangles);
  return row;
}

Json::Value ToJson(const CityWeightsRow& r)
{
  Json::Value row = RowOf(WeightsRow);
  row["buildings"] = Count(r.Buildings);
  row["points"] = Count(r.Points);
  row["weights_per_building_ms"] = Number(r.PerBuilding);
  row["weights_rank_ms"] = Number(r.Rank);
  row["weights_per_point_ms"] = Number(r.PerPoint);
  row["weights_focus_change_ms"] = Number(r.PerBuildingWarm);
  row["weights_rank_focus_change_ms"] = Number(r.RankWarm);
  return row;
}

Json::Value ToJson(const RingBenchRow& r)
{
  Json::Value row = RowOf("ring " + r.Kind);
  row["points"] = Count(r.Points);
  row["distinct"] = Count(r.Distinct);
  row["read_ms"] = Number(r.Read);
  row["triangulate_ms"] = Number(r.Triangulate);
  row["facades_ms"] = Number(r.FacadesMs);
  row["total_ms"] = Number(r.Total);
  row["triangles"] = Count(r.Triangles);
  row["facades"] = Count(r.Facades);
  row["ear_clipping_triangulate_ms"] = Number(r.EarTriangulate, true);
  row["ear_clipping_facades_ms"] = Number(r.EarFacades, true);
  return row;
}

Json::Value ToJson(const BatchRow& b)
{
  Json::Value row = RowOf("building after building");
  row["buildings"] = b.Buildings;
  row["targets_kept_ms"] = Number(b.Kept);
  row["targets_made_anew_ms"] = Number(b.Remade);
  return row;
}
}

Json::Value JsonRows(const Results& results)
{
  Json::Value rows(Json::arrayValue);
  for (const CityBenchRow& r : results.City)
    rows.append(ToJson(r));
  for (const CityWeightsRow& r : results.Weights)
    rows.append(ToJson(r));
  for (const RingBenchRow& r : results.Rings.Rows)
    rows.append(ToJson(r));
  if (results.Rings.InfoMs >= 0)
  {
    Json::Value info = RowOf("info of the 200 000-point ring");
    info["ms"] = results.Rings.InfoMs;
    rows.append(info);
  }
  for (const std::vector<PanoramaRow>* series :
    { &results.Table1, &results.Scaling, &results.PixelRows })
    for (const PanoramaRow& r : *series)
      rows.append(ToJson(r));
  if (results.Batch.Buildings > 0)
    rows.append(ToJson(results.Batch));
  return rows;
}

std::string JsonText(const Results& results)
{
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "";
  // 15 significant digits: a measured time as it was taken (660.135857,
  // not 17 digits' 660.13585699999999), far below what timings resolve.
  builder["precision"] = 15;
  return Json::writeString(builder, JsonRows(results)) + "\n";
}
}
}
