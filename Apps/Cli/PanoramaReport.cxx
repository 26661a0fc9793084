// SPDX-License-Identifier: BSD-3-Clause
#include "PanoramaReport.h"

#include "OutputFiles.h"

#include "UrbanLensJson.h"
#include "UrbanLensMCOPCameraTable.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <sstream>

namespace
{
using urbanlens::json::Number;
using urbanlens::json::Text;

const char* RingKindName(int kind)
{
  return kind == 1 ? "courtyard" : kind == 2 ? "part" : "outer";
}

// The layout of the rig's table: its rows, its rings and where every
// camera went (all read from the camera table, the one place that has it).
void AddLayout(Json::Value& report, vtkTable* rig)
{
  vtkFieldData* fd = rig->GetFieldData();
  auto* layout = vtkIntArray::SafeDownCast(fd->GetArray("Layout"));
  auto* rows = vtkIntArray::SafeDownCast(fd->GetArray("LayoutRows"));
  auto number = [fd](const char* name) {
    auto* a = vtkDataArray::SafeDownCast(fd->GetArray(name));
    return a ? a->GetTuple1(0) : NAN;
  };
  std::vector<UrbanLensMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!layout || !rows || !UrbanLensMCOPCameraTable::Read(rig, cameras, error))
    return;
  const bool strip = layout->GetValue(0) == vtkMCOPCameraRig::Strip;
  report["layout"] = strip ? "strip" : "rows";
  report["generalize_m"] = Number(number("GeneralizeTolerance"));
  report["cameras_before_generalize"] =
    static_cast<Json::Int64>(static_cast<long long>(number("FacadesSelected")));
  Json::Value& rowList = report["rows"] = Json::Value(Json::arrayValue);
  for (vtkIdType r = 0; r < rows->GetNumberOfTuples(); ++r)
  {
    int row[6];
    rows->GetTypedTuple(r, row);
    Json::Value e;
    e["ring"] = row[0];
    e["kind"] = row[1] < 0 ? "strip" : RingKindName(row[1]);
    e["y0"] = row[2];
    e["y1"] = row[3];
    e["first_camera"] = row[4];
    e["last_camera"] = row[5];
    rowList.append(e);
  }
  // Rings in the order of their rows (a strip mixes them in one row).
  struct Ring
  {
    int Index, Kind, Facades = 0, Cameras = 0;
    std::vector<int> Rows;
  };
  std::vector<Ring> rings;
  for (const UrbanLensMCOPCameraTable::Camera& c : cameras)
  {
    auto it =
      std::find_if(rings.begin(), rings.end(), [&c](const Ring& g) { return g.Index == c.Ring; });
    if (it == rings.end())
    {
      auto* kinds = vtkIntArray::SafeDownCast(fd->GetArray("RingKinds"));
      const int kind = kinds && c.Ring < kinds->GetNumberOfValues() ? kinds->GetValue(c.Ring) : 0;
      rings.push_back({ c.Ring, kind });
      it = rings.end() - 1;
    }
    it->Facades += c.FacadeCount;
    ++it->Cameras;
    if (std::find(it->Rows.begin(), it->Rows.end(), c.LayoutRow) == it->Rows.end())
      it->Rows.push_back(c.LayoutRow);
  }
  Json::Value& ringList = report["rings"] = Json::Value(Json::arrayValue);
  std::map<int, int> ofKind;
  for (const Ring& g : rings)
  {
    Json::Value e;
    e["ring"] = g.Index;
    e["kind"] = RingKindName(g.Kind);
    e["label"] = Text(vtkPanoramaLayoutMarks::RingLabel(g.Kind, ++ofKind[g.Kind]));
    e["facades"] = g.Facades;
    e["cameras"] = g.Cameras;
    e["rows"] = Json::Value(Json::arrayValue);
    for (int r : g.Rows)
      e["rows"].append(r);
    ringList.append(e);
  }
  Json::Value& places = report["camera_places"] = Json::Value(Json::arrayValue);
  for (const UrbanLensMCOPCameraTable::Camera& c : cameras)
  {
    Json::Value e;
    e["facade"] = c.FacadeIndex;
    e["facades"] = c.FacadeCount;
    e["ring"] = c.Ring;
    e["row"] = c.LayoutRow;
    e["x0"] = c.ViewportX0;
    e["y0"] = c.ViewportY0;
    e["x1"] = c.ViewportX1;
    e["y1"] = c.ViewportY1;
    places.append(e);
  }
}

Json::Value Outputs(const PanoramaBuildingReport& r)
{
  Json::Value outputs;
  outputs[r.Vti ? "vti" : "png"] = Text(r.Picture);
  if (!r.Exr.empty())
    outputs["exr"] = Text(r.Exr);
  return outputs;
}
}

Json::Value PanoramaReportJson(const PanoramaBuildingReport& r)
{
  Json::Value report;
  report["building"] = Text(r.Id);
  report["facades"] = r.Facades;
  report["cameras"] = static_cast<Json::Int64>(r.Cameras);
  report["width"] = r.Size[0];
  report["height"] = r.Size[1];
  report["pixel_size_m"] = Number(r.PixelSize);
  report["pixels_per_m"] = Number(1.0 / r.PixelSize);
  if (r.Rig)
    AddLayout(report, r.Rig);
  report["triangles"] = static_cast<Json::Int64>(r.Triangles);
  Json::Value& timings = report["timings_ms"];
  timings["setup"] = Number(r.SetupMs);
  if (r.Tiles > 0)
  {
    report["tiles"] = r.Tiles;
    report["tile_size"].append(r.TileSize[0]);
    report["tile_size"].append(r.TileSize[1]);
    // Rendering and writing interleave tile by tile: one figure for both.
    timings["tiles"] = Number(r.TilesMs);
  }
  else
  {
    timings["synthesis"] = Number(r.SynthesisMs);
    timings["stylization"] = Number(r.StylizationMs);
    timings["readback"] = Number(r.ReadBackMs);
    timings["render"] = Number(r.RenderMs);
    timings[r.Vti ? "vti" : "png"] = Number(r.PictureMs);
    timings["exr"] = Number(r.ExrMs);
  }
  timings["total"] = Number(r.TotalMs);
  report["outputs"] = Outputs(r);
  report["rank"] = r.Rank;
  return report;
}

std::string PanoramaReportLine(const PanoramaBuildingReport& r, bool generalized)
{
  vtkFieldData* fd = r.Rig->GetFieldData();
  auto field = [fd](const char* name) {
    auto* a = vtkDataArray::SafeDownCast(fd->GetArray(name));
    return a ? a->GetTuple1(0) : NAN;
  };
  std::ostringstream line;
  line << r.Id << ": " << r.Cameras << " cameras";
  if (generalized)
    line << " (" << field("FacadesSelected") << " before generalizing)";
  line << ", " << r.Size[0] << " x " << r.Size[1] << " px, " << LayoutRowCount(r.Rig) << " rows, "
       << r.PixelSize << " m/px, ";
  if (r.Tiles > 0)
    line << r.Tiles << " tiles of " << r.TileSize[0] << " x " << r.TileSize[1] << " in "
         << r.TilesMs << " ms";
  else
    line << "synthesis " << r.SynthesisMs << " ms, read-back " << r.ReadBackMs << " ms";
  line << " -> " << r.Picture << (r.Exr.empty() ? "" : " + " + r.Exr) << "\n";
  return line.str();
}

Json::Value PanoramaIndexEntry(const PanoramaBuildingReport& r)
{
  Json::Value entry = Outputs(r);
  entry["building"] = Text(r.Id);
  entry["rank"] = r.Rank;
  return entry;
}

int LayoutRowCount(vtkTable* rig)
{
  auto* rows = vtkIntArray::SafeDownCast(rig->GetFieldData()->GetArray("LayoutRows"));
  return rows ? static_cast<int>(rows->GetNumberOfTuples()) : 1;
}

bool WriteBatchIndex(const std::string& path, const std::string& file, int ranks,
  const std::vector<std::string>& entries, std::string& error)
{
  Json::Value index;
  index["file"] = Text(file);
  index["ranks"] = ranks;
  Json::Value& buildings = index["buildings"] = Json::Value(Json::arrayValue);
  Json::CharReaderBuilder builder;
  const std::unique_ptr<Json::CharReader> reader(builder.newCharReader());
  for (const std::string& text : entries)
  {
    // Each came from PanoramaIndexEntry on some rank, as text through MPI.
    Json::Value entry;
    std::string why;
    if (!reader->parse(text.data(), text.data() + text.size(), &entry, &why))
    {
      error = path + ": a rank's index entry is not JSON (" + why + ")";
      return false;
    }
    buildings.append(entry);
  }
  return WriteTextAtomically(path, urbanlens::json::Indented(index), error);
}
