// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens info FILE [--building ID] [--json] [--keep-going]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "Ranks.h"

#include "UrbanLensJson.h"
#include "vtkCityGMLBuildingReader.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUrbanLensCRS.h"

#include "vtkCellData.h"
#include "vtkUnsignedCharArray.h"

#include <json/json.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <set>

namespace
{
using urbanlens::json::Number;
using urbanlens::json::Text;

std::string FieldString(vtkFieldData* fd, const char* name)
{
  auto* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : std::string();
}

// The camera path of a building's panorama (rows layout): cameras with and
// without generalizing, and the pixels a metre at that size.
struct CameraPath
{
  int Before = 0, After = 0;
  double PixelsPerMetre = 0;
};
CameraPath CameraPathOf(vtkCitySession* session, int building)
{
  CameraPath path;
  vtkMCOPCameraRig* rig = session->GetCameraRig(building);
  if (!rig)
    return path;
  vtkFieldData* fd = rig->GetOutput()->GetFieldData();
  path.After = static_cast<int>(rig->GetOutput()->GetNumberOfRows());
  if (auto* a = vtkDataArray::SafeDownCast(fd->GetArray("FacadesSelected")))
    path.Before = static_cast<int>(a->GetTuple1(0));
  if (auto* a = vtkDataArray::SafeDownCast(fd->GetArray("PixelSize")))
    path.PixelsPerMetre = 1.0 / a->GetTuple1(0);
  return path;
}

// What the façade table does not say: the LoD a building was read from, its
// openings, and whether its surface types were derived from normals.
struct BuildingSource
{
  int Lod = -1;
  int Windows = 0, Doors = 0;
  bool Derived = false;
};

// The building's CityGML attributes (the reader's BuildingAttribute* field arrays), file order.
Json::Value AttributesJson(vtkFieldData* fd, vtkIdType building)
{
  auto* index = vtkIntArray::SafeDownCast(fd->GetArray("BuildingAttributeIndex"));
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName"));
  auto* value = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue"));
  Json::Value attributes(Json::arrayValue);
  for (vtkIdType i = 0; index && name && value && i < index->GetNumberOfValues(); ++i)
  {
    if (index->GetValue(i) == building)
    {
      Json::Value a;
      a["name"] = Text(name->GetValue(i));
      a["value"] = Text(value->GetValue(i));
      attributes.append(a);
    }
  }
  return attributes;
}

std::vector<BuildingSource> SourcesOf(vtkPolyData* pd, vtkIdType nb)
{
  std::vector<BuildingSource> out(static_cast<std::size_t>(nb));
  if (auto* lod = vtkIntArray::SafeDownCast(pd->GetFieldData()->GetArray("BuildingLOD")))
    for (vtkIdType b = 0; b < nb && b < lod->GetNumberOfValues(); ++b)
      out[b].Lod = lod->GetValue(b);
  vtkCellData* cd = pd->GetCellData();
  auto* type = vtkUnsignedCharArray::SafeDownCast(cd->GetArray("SurfaceType"));
  auto* derived = vtkUnsignedCharArray::SafeDownCast(cd->GetArray("SurfaceDerived"));
  auto* index = vtkIntArray::SafeDownCast(cd->GetArray("BuildingIndex"));
  auto* sid = vtkStringArray::SafeDownCast(cd->GetAbstractArray("SurfaceId"));
  if (!type || !index || !sid)
    return out;
  std::vector<std::set<std::string>> windows(out.size()), doors(out.size());
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
  {
    const int b = index->GetValue(c);
    if (b < 0 || b >= nb)
      continue;
    if (type->GetValue(c) == vtkCityGMLBuildingReader::WindowSurface)
      windows[b].insert(sid->GetValue(c));
    else if (type->GetValue(c) == vtkCityGMLBuildingReader::DoorSurface)
      doors[b].insert(sid->GetValue(c));
    if (derived && derived->GetValue(c))
      out[b].Derived = true;
  }
  for (std::size_t b = 0; b < out.size(); ++b)
  {
    out[b].Windows = static_cast<int>(windows[b].size());
    out[b].Doors = static_cast<int>(doors[b].size());
  }
  return out;
}

// One JSON object per façade row: what the MCOP rig and users build on.
Json::Value FacadesJson(vtkTable* ft, vtkIdType building)
{
  Json::Value facades(Json::arrayValue);
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
  {
    if (ft->GetValueByName(r, "BuildingIndex").ToInt() != building)
      continue;
    Json::Value f;
    f["index"] = ft->GetValueByName(r, "FacadeIndex").ToInt();
    f["walls"] = Text(ft->GetValueByName(r, "WallIds").ToString());
    f["ring"] = ft->GetValueByName(r, "Ring").ToInt();
    f["on_footprint"] = ft->GetValueByName(r, "OnFootprint").ToInt() != 0;
    for (const char* v : { "Centre", "Normal" })
    {
      double t[3];
      vtkDataArray::SafeDownCast(ft->GetColumnByName(v))->GetTuple(r, t);
      f[v[0] == 'C' ? "centre" : "normal"] = urbanlens::json::Numbers(t, 3);
    }
    f["width"] = Number(ft->GetValueByName(r, "Width").ToDouble());
    f["bottom"] = Number(ft->GetValueByName(r, "Bottom").ToDouble());
    f["top"] = Number(ft->GetValueByName(r, "Top").ToDouble());
    f["arc_start"] = Number(ft->GetValueByName(r, "ArcStart").ToDouble());
    f["arc_end"] = Number(ft->GetValueByName(r, "ArcEnd").ToDouble());
    facades.append(f);
  }
  return facades;
}

struct InfoOptions
{
  std::string File, Building;
  double Generalize = -1; // not asked for
  int MaxSize = 2048;
  bool Json = false, KeepGoing = false, Facades = false;
  ReaderOptions Reader;
};

int RunInfo(InfoOptions& options)
{
  const std::string file = options.File, building = options.Building;
  const bool json = options.Json, keepGoing = options.KeepGoing, facades = options.Facades;
  if (!CheckReaderOptions(options.Reader))
    return ExitUsage;
  const ReaderOptions readerOptions = options.Reader;
  const double generalize = options.Generalize, maxSize = options.MaxSize; // < 0: not asked

  LoadedCity city;
  city.Options = readerOptions;
  const bool ok = LoadCity(file, building, keepGoing, city);
  PrintMessages(city.Messages);
  if (!ok)
  {
    return ExitBadInput;
  }
  vtkCitySessionReader* reader = city.Reader;
  // --generalize: each building's camera path as its panorama would have it.
  // The session makes each building's rig with these settings (and keeps it).
  const bool rig = generalize >= 0;
  if (rig)
  {
    vtkMCOPCameraRig* settings = city.Session->GetCameraRigSettings();
    settings->SetGeneralizeTolerance(generalize);
    settings->SetMaximumSize(static_cast<int>(maxSize));
  }
  vtkFieldData* fd = reader->GetOutput()->GetFieldData();
  vtkUrbanLensCRS* crs = reader->GetCRS();
  const double* origin = reader->GetLocalOrigin();
  double llh[3] = { NAN, NAN, NAN };
  if (auto* a = vtkDoubleArray::SafeDownCast(fd->GetArray("OriginLatLonHeight")))
    a->GetTuple(0, llh);
  vtkTable* bt = city.Extractor->GetBuildingTable();
  const vtkIdType nb = bt->GetNumberOfRows();
  auto col = [bt](const char* name) { return bt->GetColumnByName(name); };
  const std::vector<BuildingSource> sources = SourcesOf(reader->GetOutput(), nb);

  if (json)
  {
    Json::Value root;
    root["file"] = Text(file);
    root["version"] = Text(reader->GetCityGMLVersion());
    Json::Value& c = root["crs"];
    c["srs_name"] = Text(FieldString(fd, "SrsName"));
    c["epsg"] = crs->GetEPSG();
    c["vertical_epsg"] = crs->GetVerticalEPSG();
    c["kind"] = vtkUrbanLensCRS::KindToString(crs->GetKind());
    c["description"] = Text(crs->GetDescription());
    c["unit"] = Text(crs->GetUnitName());
    c["unit_factor"] = Number(crs->GetUnitFactor());
    c["vertical_unit_factor"] = Number(crs->GetVerticalUnitFactor());
    Json::Value& o = root["origin"];
    o["crs"] = urbanlens::json::Numbers(origin, 3);
    o["lat"] = Number(llh[0]);
    o["lon"] = Number(llh[1]);
    o["height"] = Number(llh[2]);
    o["local_frame"] = Text(FieldString(fd, "LocalFrame"));
    // Accepted-but-broken input, counted (each kind also warned once on stderr).
    Json::Value& g = root["geometry_warnings"];
    g["skipped_polygons"] = reader->GetNumberOfSkippedPolygons();
    g["unclosed_rings"] = reader->GetNumberOfUnclosedRings();
    g["self_intersecting_rings"] = reader->GetNumberOfSelfIntersectingRings();
    g["implausible_buildings"] = reader->GetNumberOfImplausibleBuildings();
    g["duplicate_surface_ids"] = reader->GetNumberOfDuplicateSurfaceIds();
    Json::Value& buildings = root["buildings"] = Json::Value(Json::arrayValue);
    for (vtkIdType b = 0; b < nb; ++b)
    {
      Json::Value e;
      e["id"] = Text(col("BuildingId")->GetVariantValue(b).ToString());
      Json::Value& surfaces = e["surfaces"];
      surfaces["wall"] = col("Walls")->GetVariantValue(b).ToInt();
      surfaces["roof"] = col("Roofs")->GetVariantValue(b).ToInt();
      surfaces["ground"] = col("Grounds")->GetVariantValue(b).ToInt();
      surfaces["closure"] = col("Closures")->GetVariantValue(b).ToInt();
      surfaces["window"] = sources[b].Windows;
      surfaces["door"] = sources[b].Doors;
      e["lod"] = sources[b].Lod;
      e["attributes"] = AttributesJson(fd, b);
      e["surfaces_derived"] = sources[b].Derived;
      e["facades"] = col("Facades")->GetVariantValue(b).ToInt();
      e["footprint_area"] = Number(col("FootprintArea")->GetVariantValue(b).ToDouble());
      e["footprint_derived"] = col("FootprintDerived")->GetVariantValue(b).ToInt() != 0;
      e["height"] = Number(col("Height")->GetVariantValue(b).ToDouble());
      if (facades)
        e["facade_table"] = FacadesJson(city.Extractor->GetFacadeTable(), b);
      if (rig && col("Facades")->GetVariantValue(b).ToInt() > 0)
      {
        const CameraPath path = CameraPathOf(city.Session, static_cast<int>(b));
        Json::Value& p = e["camera_path"];
        p["generalize_m"] = Number(generalize);
        p["cameras_before"] = path.Before;
        p["cameras"] = path.After;
        p["pixels_per_m"] = Number(path.PixelsPerMetre);
      }
      buildings.append(e);
    }
    std::cout << urbanlens::json::Compact(root) << "\n";
    return ExitOk;
  }

  std::cout << "file:      " << file << "\n"
            << "CityGML:   " << reader->GetCityGMLVersion() << "\n"
            << "CRS:       " << FieldString(fd, "SrsName") << "\n"
            << "           " << crs->GetDescription() << "\n"
            << std::fixed << std::setprecision(3) << "origin:    " << origin[0] << " " << origin[1]
            << " " << origin[2] << " (" << FieldString(fd, "LocalFrame") << " local frame)\n";
  if (std::isfinite(llh[0]))
  {
    std::cout << std::setprecision(7) << "lat/lon:   " << llh[0] << " " << llh[1] << "\n";
  }
  std::cout << "buildings: " << nb << "\n";
  std::cout << "warnings:  " << reader->GetNumberOfSkippedPolygons() << " polygons skipped, "
            << reader->GetNumberOfUnclosedRings() << " unclosed rings, "
            << reader->GetNumberOfSelfIntersectingRings() << " self-intersecting rings, "
            << reader->GetNumberOfImplausibleBuildings() << " implausible buildings, "
            << reader->GetNumberOfDuplicateSurfaceIds() << " duplicate surface ids\n\n";
  std::cout << std::left << std::setw(44) << "id" << std::right << std::setw(6) << "walls"
            << std::setw(6) << "roofs" << std::setw(7) << "ground" << std::setw(8) << "closure"
            << std::setw(8) << "facades" << std::setw(12) << "area m2" << std::setw(9) << "height"
            << std::setw(5) << "lod" << (rig ? "  cameras (before)   px/m" : "") << "\n";
  std::cout << std::setprecision(2);
  for (vtkIdType b = 0; b < nb; ++b)
  {
    std::cout << std::left << std::setw(44) << col("BuildingId")->GetVariantValue(b).ToString()
              << std::right << std::setw(6) << col("Walls")->GetVariantValue(b).ToInt()
              << std::setw(6) << col("Roofs")->GetVariantValue(b).ToInt() << std::setw(7)
              << col("Grounds")->GetVariantValue(b).ToInt() << std::setw(8)
              << col("Closures")->GetVariantValue(b).ToInt() << std::setw(8)
              << col("Facades")->GetVariantValue(b).ToInt() << std::setw(12)
              << col("FootprintArea")->GetVariantValue(b).ToDouble()
              << (col("FootprintDerived")->GetVariantValue(b).ToInt() ? "*" : " ") << std::setw(8)
              << col("Height")->GetVariantValue(b).ToDouble() << std::setw(4) << sources[b].Lod
              << (sources[b].Derived ? "d" : "");
    if (rig && col("Facades")->GetVariantValue(b).ToInt() > 0)
    {
      const CameraPath path = CameraPathOf(city.Session, static_cast<int>(b));
      std::cout << std::setw(9) << path.After << " (" << std::setw(6) << path.Before << ")"
                << std::setw(7) << path.PixelsPerMetre;
    }
    std::cout << "\n";
  }
  return ExitOk;
}
}

Command AddInfoCommand(CLI::App& cli)
{
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app = NewCommand(cli, "info", "what a model holds, per building",
    "CityGML version, CRS, local origin and, per building, surfaces by type,\n"
    "facade count, footprint area and height. --facades adds the facade table\n"
    "(centre, normal, width, heights, footprint arc).");
  app->add_option("FILE", options->File, "CityGML or CityJSON model")->required();
  app->add_option("--building", options->Building, "only this building (gml:id)")->type_name("ID");
  app->add_flag("--facades", options->Facades, "add the facade table of each building");
  CLI::Option* generalize =
    app
      ->add_option("--generalize", options->Generalize,
        "per building, the panorama's cameras before/after generalizing with this tolerance and "
        "its pixels per metre")
      ->type_name("M")
      ->check(CLI::Range(0.0, 1000.0));
  AddMaxSizeOption(*app, options->MaxSize, "the panorama size for --generalize (default 2048)")
    ->needs(generalize);
  app->add_flag("--json", options->Json, "one JSON document on stdout");
  app->add_flag("--keep-going", options->KeepGoing, "report the valid rest of a file with errors");
  AddReaderOptions(*app, options->Reader);
  return { app, [options](const Ranks&) { return RunInfo(*options); }, false };
}
