// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens info FILE [--building ID] [--json] [--keep-going]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "JsonWriter.h"
#include "Ranks.h"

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

#include <cmath>
#include <iomanip>
#include <iostream>
#include <set>

namespace
{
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
CameraPath CameraPathOf(vtkMCOPCameraRig* rig, int building)
{
  CameraPath path;
  rig->SetBuildingIndex(building);
  rig->Update();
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
void WriteAttributes(JsonWriter& w, vtkFieldData* fd, vtkIdType building)
{
  auto* index = vtkIntArray::SafeDownCast(fd->GetArray("BuildingAttributeIndex"));
  auto* name = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeName"));
  auto* value = vtkStringArray::SafeDownCast(fd->GetAbstractArray("BuildingAttributeValue"));
  w.BeginArray("attributes");
  for (vtkIdType i = 0; index && name && value && i < index->GetNumberOfValues(); ++i)
  {
    if (index->GetValue(i) == building)
      w.BeginObject()
        .Value("name", name->GetValue(i))
        .Value("value", value->GetValue(i))
        .EndObject();
  }
  w.EndArray();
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
void WriteFacades(JsonWriter& w, vtkTable* ft, vtkIdType building)
{
  w.BeginArray("facade_table");
  for (vtkIdType r = 0; r < ft->GetNumberOfRows(); ++r)
  {
    if (ft->GetValueByName(r, "BuildingIndex").ToInt() != building)
      continue;
    w.BeginObject();
    w.Value("index", ft->GetValueByName(r, "FacadeIndex").ToInt());
    w.Value("walls", ft->GetValueByName(r, "WallIds").ToString());
    w.Value("ring", ft->GetValueByName(r, "Ring").ToInt());
    w.Value("on_footprint", ft->GetValueByName(r, "OnFootprint").ToInt() != 0);
    for (const char* v : { "Centre", "Normal" })
    {
      double t[3];
      vtkDataArray::SafeDownCast(ft->GetColumnByName(v))->GetTuple(r, t);
      w.Array(v[0] == 'C' ? "centre" : "normal", t, 3);
    }
    w.Value("width", ft->GetValueByName(r, "Width").ToDouble());
    w.Value("bottom", ft->GetValueByName(r, "Bottom").ToDouble());
    w.Value("top", ft->GetValueByName(r, "Top").ToDouble());
    w.Value("arc_start", ft->GetValueByName(r, "ArcStart").ToDouble());
    w.Value("arc_end", ft->GetValueByName(r, "ArcEnd").ToDouble());
    w.EndObject();
  }
  w.EndArray();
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
  vtkSmartPointer<vtkMCOPCameraRig> rig;
  if (generalize >= 0)
  {
    rig = vtkSmartPointer<vtkMCOPCameraRig>::New();
    rig->SetInputConnection(city.Extractor->GetOutputPort(1));
    rig->SetGeneralizeTolerance(generalize);
    rig->SetMaximumSize(static_cast<int>(maxSize));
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
    JsonWriter w(std::cout);
    w.BeginObject();
    w.Value("file", file);
    w.Value("version", reader->GetCityGMLVersion());
    w.BeginObject("crs")
      .Value("srs_name", FieldString(fd, "SrsName"))
      .Value("epsg", crs->GetEPSG())
      .Value("vertical_epsg", crs->GetVerticalEPSG())
      .Value("kind", vtkUrbanLensCRS::KindToString(crs->GetKind()))
      .Value("description", crs->GetDescription())
      .Value("unit", crs->GetUnitName())
      .Value("unit_factor", crs->GetUnitFactor())
      .Value("vertical_unit_factor", crs->GetVerticalUnitFactor())
      .EndObject();
    w.BeginObject("origin").Array("crs", origin, 3);
    w.Value("lat", llh[0]).Value("lon", llh[1]).Value("height", llh[2]);
    w.Value("local_frame", FieldString(fd, "LocalFrame")).EndObject();
    // Accepted-but-broken input, counted (each kind also warned once on stderr).
    w.BeginObject("geometry_warnings")
      .Value("skipped_polygons", reader->GetNumberOfSkippedPolygons())
      .Value("unclosed_rings", reader->GetNumberOfUnclosedRings())
      .Value("self_intersecting_rings", reader->GetNumberOfSelfIntersectingRings())
      .Value("implausible_buildings", reader->GetNumberOfImplausibleBuildings())
      .Value("duplicate_surface_ids", reader->GetNumberOfDuplicateSurfaceIds())
      .EndObject();
    w.BeginArray("buildings");
    for (vtkIdType b = 0; b < nb; ++b)
    {
      w.BeginObject();
      w.Value("id", col("BuildingId")->GetVariantValue(b).ToString());
      w.BeginObject("surfaces")
        .Value("wall", col("Walls")->GetVariantValue(b).ToInt())
        .Value("roof", col("Roofs")->GetVariantValue(b).ToInt())
        .Value("ground", col("Grounds")->GetVariantValue(b).ToInt())
        .Value("closure", col("Closures")->GetVariantValue(b).ToInt())
        .Value("window", sources[b].Windows)
        .Value("door", sources[b].Doors)
        .EndObject();
      w.Value("lod", sources[b].Lod);
      WriteAttributes(w, fd, b);
      w.Value("surfaces_derived", sources[b].Derived);
      w.Value("facades", col("Facades")->GetVariantValue(b).ToInt());
      w.Value("footprint_area", col("FootprintArea")->GetVariantValue(b).ToDouble());
      w.Value("footprint_derived", col("FootprintDerived")->GetVariantValue(b).ToInt() != 0);
      w.Value("height", col("Height")->GetVariantValue(b).ToDouble());
      if (facades)
        WriteFacades(w, city.Extractor->GetFacadeTable(), b);
      if (rig && col("Facades")->GetVariantValue(b).ToInt() > 0)
      {
        const CameraPath path = CameraPathOf(rig, static_cast<int>(b));
        w.BeginObject("camera_path")
          .Value("generalize_m", generalize)
          .Value("cameras_before", path.Before)
          .Value("cameras", path.After)
          .Value("pixels_per_m", path.PixelsPerMetre)
          .EndObject();
      }
      w.EndObject();
    }
    w.EndArray();
    w.EndObject();
    w.Finish();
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
      const CameraPath path = CameraPathOf(rig, static_cast<int>(b));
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
