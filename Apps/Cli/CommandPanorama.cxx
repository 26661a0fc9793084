// SPDX-License-Identifier: BSD-3-Clause
// `urbanlens panorama FILE [--building ID | --all] [-o OUT] [--gbuffer OUT.exr]
//  [--max-size PIXELS] [--layout rows|strip] [--aspect W:H] [--facade-numbers]
//  [--generalize M] [--near M] [--far M] [--style none|edges|xdog] [style parameters]
//  [--json] [--keep-going]`
#include "CityLoader.h"
#include "CommandLine.h"
#include "Commands.h"
#include "JsonWriter.h"
#include "OutputFiles.h"
#include "Ranks.h"
#include "TempFiles.h"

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
#include "vtkMCOPCameraTable.h"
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

bool ParseNumber(const std::string& text, double& value)
{
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end && *end == '\0' && !text.empty() && std::isfinite(value);
}

// The stylization's options: --style and its parameters, each checked
// against the setting's range (the class would clamp silently).
struct StyleParameter
{
  const char* Option;
  double Minimum, Maximum;
  void (vtkPanoramaStylization::*Set)(double);
  const char* Style; // the --style it applies to: given with another it would do nothing
};
const StyleParameter StyleParameters[] = {
  { "--edge-depth", 0.0, 1.0e6, &vtkPanoramaStylization::SetDepthThreshold, "edges" },
  { "--edge-angle", 0.0, 180.0, &vtkPanoramaStylization::SetNormalAngle, "edges" },
  { "--xdog-sigma", 0.3, 10.0, &vtkPanoramaStylization::SetSigma, "xdog" },
  { "--xdog-k", 1.01, 5.0, &vtkPanoramaStylization::SetK, "xdog" },
  { "--xdog-p", 0.0, 200.0, &vtkPanoramaStylization::SetSharpness, "xdog" },
  { "--xdog-epsilon", -1.0, 2.0, &vtkPanoramaStylization::SetEpsilon, "xdog" },
  { "--xdog-phi", 0.0, 1000.0, &vtkPanoramaStylization::SetPhi, "xdog" },
  { "--xdog-color", 0.0, 1.0, &vtkPanoramaStylization::SetColorMix, "xdog" },
};

// The colour maps by name, for the help and the unknown-name error.
std::string ColorMapNames()
{
  std::string names;
  for (const std::string& name : vtkThematicColorMap::GetPresetNames())
    names += (names.empty() ? "" : ", ") + name;
  return names;
}

const StyleParameter* FindStyleParameter(const std::string& option)
{
  for (const StyleParameter& p : StyleParameters)
    if (option == p.Option)
      return &p;
  return nullptr;
}

// --tile WIDTHxHEIGHT, each side a whole number of pixels in the tile writer's range.
CLI::Validator TileSize()
{
  return CLI::Validator(
    [](std::string& v) {
      const std::size_t x = v.find('x');
      const double low = vtkPanoramaTileWriter::MinimumTileSize,
                   high = vtkPanoramaTileWriter::TargetSizeLimit;
      double tw = 0, th = 0;
      if (x != std::string::npos && ParseNumber(v.substr(0, x), tw) &&
        ParseNumber(v.substr(x + 1), th) && tw == std::floor(tw) && th == std::floor(th) &&
        tw >= low && th >= low && tw <= high && th <= high)
        return std::string();
      std::ostringstream why;
      why << "must be WIDTHxHEIGHT, each " << low << " to " << high << " pixels, not '" << v << "'";
      return why.str();
    },
    "WxH");
}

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

int LayoutRowCount(vtkTable* rig)
{
  auto* rows = vtkIntArray::SafeDownCast(rig->GetFieldData()->GetArray("LayoutRows"));
  return rows ? static_cast<int>(rows->GetNumberOfTuples()) : 1;
}

const char* RingKindName(int kind)
{
  return kind == 1 ? "courtyard" : kind == 2 ? "part" : "outer";
}

// The layout of the rig's table: its rows, its rings and where every
// camera went (all read from the camera table, the one place that has it).
void WriteLayout(JsonWriter& w, vtkTable* rig)
{
  vtkFieldData* fd = rig->GetFieldData();
  auto* layout = vtkIntArray::SafeDownCast(fd->GetArray("Layout"));
  auto* rows = vtkIntArray::SafeDownCast(fd->GetArray("LayoutRows"));
  auto number = [fd](const char* name) {
    auto* a = vtkDataArray::SafeDownCast(fd->GetArray(name));
    return a ? a->GetTuple1(0) : NAN;
  };
  std::vector<vtkMCOPCameraTable::Camera> cameras;
  std::string error;
  if (!layout || !rows || !vtkMCOPCameraTable::Read(rig, cameras, error))
    return;
  const bool strip = layout->GetValue(0) == vtkMCOPCameraRig::Strip;
  w.Value("layout", strip ? "strip" : "rows");
  w.Value("generalize_m", number("GeneralizeTolerance"));
  w.Value("cameras_before_generalize", static_cast<long long>(number("FacadesSelected")));
  w.BeginArray("rows");
  for (vtkIdType r = 0; r < rows->GetNumberOfTuples(); ++r)
  {
    int row[6];
    rows->GetTypedTuple(r, row);
    w.BeginObject()
      .Value("ring", row[0])
      .Value("kind", row[1] < 0 ? "strip" : RingKindName(row[1]));
    w.Value("y0", row[2])
      .Value("y1", row[3])
      .Value("first_camera", row[4])
      .Value("last_camera", row[5]);
    w.EndObject();
  }
  w.EndArray();
  // Rings in the order of their rows (a strip mixes them in one row).
  struct Ring
  {
    int Index, Kind, Facades = 0, Cameras = 0;
    std::vector<int> Rows;
  };
  std::vector<Ring> rings;
  for (const vtkMCOPCameraTable::Camera& c : cameras)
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
  w.BeginArray("rings");
  std::map<int, int> ofKind;
  for (const Ring& g : rings)
  {
    w.BeginObject().Value("ring", g.Index).Value("kind", RingKindName(g.Kind));
    w.Value("label", vtkPanoramaLayoutMarks::RingLabel(g.Kind, ++ofKind[g.Kind]));
    w.Value("facades", g.Facades).Value("cameras", g.Cameras);
    std::vector<double> r(g.Rows.begin(), g.Rows.end());
    w.Array("rows", r.data(), static_cast<int>(r.size()));
    w.EndObject();
  }
  w.EndArray();
  w.BeginArray("camera_places");
  for (const vtkMCOPCameraTable::Camera& c : cameras)
  {
    w.BeginObject()
      .Value("facade", c.FacadeIndex)
      .Value("facades", c.FacadeCount)
      .Value("ring", c.Ring);
    w.Value("row", c.LayoutRow).Value("x0", c.ViewportX0).Value("y0", c.ViewportY0);
    w.Value("x1", c.ViewportX1).Value("y1", c.ViewportY1);
    w.EndObject();
  }
  w.EndArray();
}

// DIR/index.json of a batch on several ranks: the file, the number of ranks
// and one entry per building (its outputs and rank), written complete or not at all.
bool WriteBatchIndex(const std::string& path, const std::string& file, int ranks,
  const std::vector<std::string>& entries, std::string& error)
{
  std::string document = "{\"file\": " + JsonWriter::Escape(file) +
    ", \"ranks\": " + std::to_string(ranks) + ", \"buildings\": [";
  for (std::size_t k = 0; k < entries.size(); ++k)
    document += (k ? ",\n  " : "\n  ") + entries[k];
  document += "\n]}\n";
  return WriteTextAtomically(path, document, error);
}

struct PanoramaOptions
{
  std::string File, Building, Output, GBuffer, Thematic, ThematicArray, PanoramaRaster;
  std::string Colormap = "viridis";
  int MaxSize = 2048;
  double Near = 1.0, Far = -1.0; // Far < 0: auto (the building's depth + 1)
  std::vector<double> Range;     // MIN MAX, MIN < MAX (checked by CLI11)
  std::string ProgressMode;
  int Layout = vtkMCOPCameraRig::Rows, ExrLayers = vtkGBufferEXRWriter::AllLayers,
      ExrCompression = vtkGBufferEXRWriter::PIZ, Style = vtkPanoramaStylization::None;
  double Aspect = 3.0, Generalize = 0.0;
  int Tile[2] = { 0, 0 };                    // 0 x 0: no --tile
  std::map<std::string, double> StyleValues; // --edge-depth etc., each in its range
  bool All = false, Json = false, KeepGoing = false, FacadeNumbers = false, NoSurfaceEdges = false;
  bool ColormapGiven = false; // --colormap on the command line, not its default
  ReaderOptions Reader;
};

// A panorama beyond one render target: vtkPanoramaTileWriter asks the
// panorama for one tile after another and streams them into the PNG and a
// tiled OpenEXR (both or neither); each tile comes with its part of the
// façade marks. Returns the tiles written, 0 after an error.
int WriteTiled(vtkMCOPPanorama& panorama, LoadedCity& city, const std::string& picture,
  const std::string& exr, int exrLayers, int exrCompression, const int tileSize[2])
{
  vtkNew<vtkPanoramaTileWriter> writer;
  writer->SetInputConnection(panorama.GetOutputPort());
  writer->SetFileName(picture.c_str());
  if (!exr.empty())
    writer->SetEXRFileName(exr.c_str());
  writer->SetTileSize(tileSize[0], tileSize[1]);
  writer->SetLayers(exrLayers);
  writer->SetCompression(exrCompression);
  city.Messages.Watch(writer);
  if (!writer->Write())
  {
    PrintMessages(city.Messages);
    return 0;
  }
  return writer->GetLastTileCount();
}

int RunPanorama(PanoramaOptions& options, const Ranks& ranks)
{
  std::string file = options.File, building = options.Building, out = options.Output,
              gbuffer = options.GBuffer;
  const std::string thematic = options.Thematic, thematicArray = options.ThematicArray,
                    panoramaRaster = options.PanoramaRaster, colormap = options.Colormap;
  const double rangeMin = options.Range.empty() ? 0.0 : options.Range[0],
               rangeMax = options.Range.empty() ? 1.0 : options.Range[1];
  const bool all = options.All, json = options.Json, keepGoing = options.KeepGoing;
  const int maxSize = options.MaxSize, layout = options.Layout, exrLayers = options.ExrLayers,
            exrCompression = options.ExrCompression;
  const double nearDistance = options.Near, farDistance = options.Far, aspect = options.Aspect,
               generalize = options.Generalize;
  const bool facadeNumbers = options.FacadeNumbers;
  vtkNew<vtkMCOPPanorama> panorama;
  vtkPanoramaStylization* style = panorama->GetStylization();
  style->SetStyle(options.Style);
  style->SetSurfaceEdges(!options.NoSurfaceEdges);
  const std::string styleName = vtkPanoramaStylization::GetStyleName(options.Style);
  for (const auto& given : options.StyleValues)
  {
    const StyleParameter* sp = FindStyleParameter(given.first);
    if (styleName != sp->Style)
    {
      std::cerr << "urbanlens: error: " << given.first << " applies to --style " << sp->Style
                << " only (the style is " << styleName << ")\n";
      return ExitUsage;
    }
    (style->*(sp->Set))(given.second);
  }
  if (options.NoSurfaceEdges && styleName != "edges")
  {
    std::cerr << "urbanlens: error: --no-surface-edges applies to --style edges only (the style is "
              << styleName << ")\n";
    return ExitUsage;
  }
  if ((options.ColormapGiven || !options.Range.empty()) && options.Thematic.empty() &&
    options.ThematicArray.empty() && options.PanoramaRaster.empty())
  {
    std::cerr << "urbanlens: error: " << (options.ColormapGiven ? "--colormap" : "--range")
              << " colours a thematic value: give --thematic, --thematic-array or "
                 "--panorama-raster\n";
    return ExitUsage;
  }
  // Tiles: asked for, or needed beyond what one render target surely holds.
  const bool tilesAsked = options.Tile[0] > 0;
  const int tileSize[2] = { tilesAsked ? options.Tile[0] : 4096,
    tilesAsked ? options.Tile[1] : 256 };
  Progress::Mode progressMode;
  if (!CheckReaderAndProgress(options.Reader, options.ProgressMode, progressMode))
    return ExitUsage;
  const ReaderOptions readerOptions = options.Reader;
  Progress progress(progressMode);
  // One building: OUT.png, OUT.vti (the image with every G-buffer array) or,
  // as before, a name without extension (PNG); anything else is refused.
  // With --all both name folders (a building's PNG and EXR differ by extension).
  const std::string format = all ? std::string(".png") : LowerExtension(out);
  if (std::string error; !all &&
      !CheckOutputs(
        { { "-o", out }, { "--gbuffer", gbuffer } }, { { ".png", ".vti", "" }, { ".exr" } }, error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return ExitUsage;
  }
  const bool vti = format == ".vti";
  // A picture alone needs no float targets: a fresh panorama's setup and
  // read-back are then a fraction (the .vti and the EXR carry the G-buffers).
  panorama->SetGBuffers(vti || !gbuffer.empty());
  if (generalize > 0 && !thematic.empty())
  {
    // A merged camera has one façade frame: the others' rasters would be missing.
    std::cerr
      << "urbanlens: error: --generalize and --thematic exclude each other (a merged camera shows "
         "one façade raster)\n";
    return ExitUsage;
  }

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
  auto printWarnings = [&city]() {
    for (const std::string& warning : city.Messages.Warnings)
      std::cerr << "urbanlens: warning: " << warning << "\n";
    city.Messages.Warnings.clear();
  };
  printWarnings();

  vtkNew<vtkCityGMLTriangulator> triangulator;
  triangulator->SetInputConnection(city.Reader->GetOutputPort());
  vtkNew<vtkMCOPCameraRig> rig;
  rig->SetInputConnection(city.Extractor->GetOutputPort(1));
  rig->SetMaximumSize(maxSize);
  rig->SetNearDistance(nearDistance);
  rig->SetFarDistance(farDistance);
  rig->SetLayout(layout);
  rig->SetTargetAspect(aspect);
  rig->SetGeneralizeTolerance(generalize);
  // Ticks, ring labels and façade numbers in the rows' gaps, drawn by the
  // panorama itself so that tiles carry their part of them too.
  vtkNew<vtkPanoramaLayoutMarks> marks;
  marks->SetFacadeNumbers(facadeNumbers);
  panorama->SetLayoutMarks(marks);
  panorama->SetInputConnection(0, triangulator->GetOutputPort());
  panorama->SetCameraRigConnection(rig->GetOutputPort());
  city.Messages.Watch(triangulator);
  city.Messages.Watch(rig);
  city.Messages.Watch(panorama);
  city.Messages.Watch(panorama->GetPanoramaPass());

  // --all streams its report: "[", then one object a line as each building
  // is done, then "]", so an interrupted batch keeps what it finished.
  std::ostringstream jsonText;
  bool firstEntry = true;
  int failures = 0;
  bool inputProblem = false;
  // Loaded directly, not through vtkFacadeRasterReader: the panorama needs
  // the rasters, not the reader's images of them (a copy of every value).
  vtkNew<vtkFacadeRasters> rasters;
  vtkFacadeRasters::Raster panoramaValues;
  if (!panoramaRaster.empty())
  {
    std::string error;
    if (!vtkFacadeRasters::ReadRaster(panoramaRaster, "", panoramaValues, error))
    {
      std::cerr << "urbanlens: error: " << error << "\n";
      return ExitBadInput;
    }
  }
  if (!thematic.empty() || !thematicArray.empty() || !panoramaRaster.empty())
  {
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(colormap, table);
    panorama->GetPanoramaPass()->SetColorTable(table);
    panorama->GetPanoramaPass()->SetThematicRange(rangeMin, rangeMax);
    if (!thematicArray.empty())
      panorama->GetPanoramaPass()->SetThematicArray(thematicArray);
  }
  if (!thematic.empty())
  {
    if (!rasters->Load(thematic, city.Extractor->GetFacadeTable()))
    {
      std::cerr << "urbanlens: error: " << rasters->GetErrorMessage() << "\n";
      return ExitBadInput;
    }
    unsigned char table[1024];
    vtkThematicColorMap::GetTable(colormap, table);
    panorama->GetPanoramaPass()->SetColorTable(table);
    panorama->GetPanoramaPass()->SetThematicRange(rangeMin, rangeMax);
  }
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
    rig->SetBuildingIndex(static_cast<int>(b));
    if (!thematic.empty())
    {
      rig->Update();
      std::vector<float> layers, frames;
      int lw, lh, ln;
      rasters->BuildTextures(
        rig->GetOutput(), city.Extractor->GetFacadeTable(), layers, lw, lh, ln, frames);
      panorama->GetPanoramaPass()->SetThematic(lw, lh, ln, layers, frames);
      panorama->Modified();
    }
    if (!panoramaRaster.empty())
    {
      rig->Update();
      panorama->GetPanoramaPass()->SetCameraRig(rig->GetOutput());
      if (!panorama->GetPanoramaPass()->SetPanoramaRaster(
            panoramaValues.Width, panoramaValues.Height, panoramaValues.Values))
      {
        PrintMessages(city.Messages);
        return finish(ExitBadInput);
      }
      panorama->Modified();
    }
    rig->Update();
    vtkTable* table = rig->GetOutput();
    int size[2] = { 0, 0 };
    vtkMCOPCameraTable::GetPanoramaSize(table, size[0], size[1]);
    const bool tiled =
      tilesAsked || std::max(size[0], size[1]) > vtkPanoramaTileWriter::TargetSizeLimit;
    if (tiled && (vti || !panoramaRaster.empty()))
    {
      std::cerr
        << "urbanlens: error: " << (vti ? out : panoramaRaster) << ": "
        << (vti
               ? "a tiled panorama is written as PNG and OpenEXR, not .vti"
               : "a panorama-space raster needs the whole panorama in one render target, not tiles")
        << "\n";
      return finish(ExitUsage);
    }
    const std::string picture = all ? out + "/" + names[c] + ".png" : out;
    std::string exr;
    if (!gbuffer.empty())
      exr = all ? gbuffer + "/" + names[c] + ".exr" : gbuffer;
    const auto writeStart = std::chrono::steady_clock::now();
    auto renderDone = writeStart, pngDone = writeStart;
    double exrMs = NAN;
    int tiles = 0;
    if (tiled)
    {
      if (!(tiles = WriteTiled(*panorama, city, picture, exr, exrLayers, exrCompression, tileSize)))
        return finish(ExitFailure);
      printWarnings();
    }
    else
    {
      panorama->Update();
      if (!city.Messages.Errors.empty())
      {
        PrintMessages(city.Messages);
        ++failures;
        continue;
      }
      printWarnings();
      vtkImageData* image = panorama->GetOutput();
      // The picture (PNG or VTI) and the EXR are one set: both are written to
      // temporary names and renamed only when both are complete, so a failure
      // leaves the previous pair (or nothing), never a new PNG beside a stale EXR.
      // The EXR moves first; a name taken by a folder is refused here.
      vtkNew<vtkUrbanLensFileSet> files;
      const std::string exrTemporary = exr.empty() ? std::string() : files->Stage(exr, ".exr");
      const std::string imageTemporary = files->Stage(picture, vti ? ".vti" : ".png");
      std::string error = files->GetErrorMessage();
      vtkNew<vtkXMLImageDataWriter> vtiWriter;
      vtiWriter->SetInputData(image);
      vtiWriter->SetDataModeToBinary(); // inline: what ParaView 5.11 reads (cli.md, export)
      vtkNew<vtkGBufferEXRWriter> writer;
      if (!exr.empty())
      {
        writer->SetFileName(exrTemporary.c_str());
        writer->SetLayers(exrLayers);
        writer->SetCompression(exrCompression);
        city.Messages.Watch(writer);
      }
      renderDone = std::chrono::steady_clock::now();
      // The picture here, the EXR on a thread beside it.
      const bool pictureWritten = error.empty() &&
        WritePictureBesideEXR(
          image, exr.empty() ? nullptr : writer.Get(),
          [&] {
            const bool ok = vti ? WriteVTKXML(vtiWriter, imageTemporary, picture, error)
                                : WritePNG(image, imageTemporary, picture, error);
            pngDone = std::chrono::steady_clock::now();
            return ok;
          },
          &exrMs);
      if (!pictureWritten)
      {
        files->Discard(); // before the ranks gather: no temporary waits on them
        std::cerr << "urbanlens: error: " << error << "\n";
        return finish(ExitFailure);
      }
      if (!exr.empty() && *writer->GetLastError())
      {
        for (std::string& message : city.Messages.Errors)
          message = files->NameTargets(message);
        files->Discard();
        PrintMessages(city.Messages);
        return finish(ExitFailure);
      }
      if (!files->Commit())
      {
        std::cerr << "urbanlens: error: " << files->GetErrorMessage() << "\n";
        return finish(ExitFailure);
      }
    }
    const auto end = std::chrono::steady_clock::now();
    const double total = std::chrono::duration<double, std::milli>(end - start).count();
    const double renderMs =
      std::chrono::duration<double, std::milli>(renderDone - writeStart).count();
    const double pngMs = std::chrono::duration<double, std::milli>(pngDone - renderDone).count();
    if (all)
    {
      std::ostringstream entry;
      JsonWriter w(entry);
      w.BeginObject().Value("building", id).Value(vti ? "vti" : "png", picture);
      if (!exr.empty())
        w.Value("exr", exr);
      w.Value("rank", ranks.Rank()).EndObject();
      indexEntries.push_back(ordered(c, entry.str()));
    }
    // The rig's field data: the image's is a copy of it, and a tiled run has no whole image.
    vtkFieldData* fd = table->GetFieldData();
    auto field = [fd](const char* name) {
      auto* a = vtkDataArray::SafeDownCast(fd->GetArray(name));
      return a ? a->GetTuple1(0) : NAN;
    };
    const vtkIdType cameras = table->GetNumberOfRows();
    const double tileSizes[2] = { static_cast<double>(tileSize[0]),
      static_cast<double>(tileSize[1]) };
    if (json)
    {
      jsonText.str("");
      JsonWriter w(jsonText); // a fresh document per building
      w.BeginObject();
      w.Value("building", id);
      w.Value("facades", buildings->GetValueByName(b, "Facades").ToInt());
      w.Value("cameras", static_cast<long long>(cameras));
      w.Value("width", size[0]).Value("height", size[1]);
      w.Value("pixel_size_m", field("PixelSize"));
      w.Value("pixels_per_m", 1.0 / field("PixelSize"));
      WriteLayout(w, table);
      w.Value("triangles", static_cast<long long>(panorama->GetLastTriangleCount()));
      if (tiled)
      {
        w.Value("tiles", tiles).Array("tile_size", tileSizes, 2);
        // Rendering and writing interleave tile by tile: one figure for both.
        w.BeginObject("timings_ms")
          .Value("setup", panorama->GetLastSetupTime())
          .Value("tiles", std::chrono::duration<double, std::milli>(end - writeStart).count());
      }
      else
        w.BeginObject("timings_ms")
          .Value("setup", panorama->GetLastSetupTime())
          .Value("synthesis", panorama->GetLastSynthesisTime())
          .Value("stylization", panorama->GetLastStylizationTime())
          .Value("readback", panorama->GetLastReadBackTime())
          .Value("render", renderMs)
          .Value(vti ? "vti" : "png", pngMs)
          .Value("exr", exrMs);
      w.Value("total", total).EndObject();
      w.BeginObject("outputs").Value(vti ? "vti" : "png", picture);
      if (!exr.empty())
        w.Value("exr", exr);
      w.EndObject();
      w.Value("rank", ranks.Rank());
      w.EndObject();
      if (all && streamed)
      {
        std::cout << (firstEntry ? "\n" : ",\n") << jsonText.str() << std::flush;
        firstEntry = false;
      }
      else if (all)
        reports.push_back(ordered(c, jsonText.str()));
    }
    else
    {
      progress.EndLine(); // the report starts its own line, not after the bar
      std::cout << id << ": " << cameras << " cameras";
      if (generalize > 0)
        std::cout << " (" << field("FacadesSelected") << " before generalizing)";
      std::cout << ", " << size[0] << " x " << size[1] << " px, " << LayoutRowCount(table)
                << " rows, " << field("PixelSize") << " m/px, ";
      if (tiled)
        std::cout << tiles << " tiles of " << tileSize[0] << " x " << tileSize[1] << " in "
                  << std::chrono::duration<double, std::milli>(end - writeStart).count() << " ms";
      else
        std::cout << "synthesis " << panorama->GetLastSynthesisTime() << " ms, read-back "
                  << panorama->GetLastReadBackTime() << " ms";
      std::cout << " -> " << picture << (exr.empty() ? "" : " + " + exr) << "\n";
    }
  }
  if (json && !all)
    std::cout << jsonText.str() << "\n";
  return finish(inputProblem ? ExitBadInput : failures ? ExitFailure : ExitOk);
}
}

namespace
{
std::string Shortest(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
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
  app->add_option("FILE", options->File, "CityGML or CityJSON model")->required();
  CLI::Option* building =
    app->add_option("--building", options->Building, "the building (gml:id)")->type_name("ID");
  app->add_flag("--all", options->All, "every building, one file each")->excludes(building);
  app
    ->add_option("-o,--output", options->Output,
      "OUT.png or OUT.vti; with --all a directory (default panoramas)")
    ->type_name("OUT");
  CLI::Option* gbuffer =
    app->add_option("--gbuffer", options->GBuffer, "G-buffers as OpenEXR (with --all a directory)")
      ->type_name("OUT.exr|DIR");
  AddMaxSizeOption(*app, options->MaxSize,
    "the panorama's longest side (default 2048; beyond 16384 it is rendered in tiles)");
  app
    ->add_option_function<std::string>(
      "--tile",
      [options](const std::string& v) {
        const std::size_t x = v.find('x');
        options->Tile[0] = std::stoi(v.substr(0, x));
        options->Tile[1] = std::stoi(v.substr(x + 1));
      },
      "render and write in tiles of this size (default 4096x256 where needed): PNG and a tiled "
      "OpenEXR")
    ->type_name("WxH")
    ->check(TileSize());
  app->add_option("--near", options->Near, "metres kept in front of each facade (default 1)")
    ->type_name("M")
    ->check(CLI::Validator(
      [](std::string& v) {
        double m = 0;
        return ParseNumber(v, m) && m > 0 ? std::string()
                                          : "must be a distance > 0 m, not '" + v + "'";
      },
      "M > 0"));
  app
    ->add_option_function<std::string>(
      "--far",
      [options](const std::string& v) { options->Far = v == "auto" ? -1.0 : std::stod(v); },
      "metres behind it (default auto: the building's depth + 1)")
    ->type_name("M|auto")
    ->check(CLI::Validator(
      [](std::string& v) {
        double m = 0;
        return v == "auto" || (ParseNumber(v, m) && m >= 0)
          ? std::string()
          : "must be a distance >= 0 m or 'auto', not '" + v + "'";
      },
      "M|auto"));
  CLI::Option* thematic = app
                            ->add_option("--thematic", options->Thematic,
                              "colour by the rasters of this index (solar's index.json)")
                            ->type_name("INDEX.json");
  CLI::Option* thematicArray = app
                                 ->add_option("--thematic-array", options->ThematicArray,
                                   "colour by a point or cell array of the geometry")
                                 ->type_name("NAME")
                                 ->excludes(thematic);
  app
    ->add_option(
      "--panorama-raster", options->PanoramaRaster, "colour by one raster in panorama space")
    ->type_name("FILE")
    ->excludes(thematic, thematicArray);
  CLI::Option* colormap =
    app
      ->add_option("--colormap", options->Colormap,
        "colour map of the thematic value: " + ColorMapNames() + " (default viridis)")
      ->type_name("NAME")
      ->check(CLI::IsMember(vtkThematicColorMap::GetPresetNames()));
  app
    ->add_option_function<std::vector<double>>(
      "--range",
      [options](const std::vector<double>& v) {
        // CLI11 hands over what was given, one value too (`--range 1`).
        if (v.size() != 2 || !(v[0] < v[1]))
          throw CLI::ValidationError("--range", "needs MIN MAX with MIN < MAX");
        options->Range = v;
      },
      "values mapped to the colour map's ends")
    ->expected(2)
    ->type_name("MIN MAX");
  app
    ->add_option_function<std::string>(
      "--layout",
      [options](const std::string& v) {
        options->Layout = v == "rows" ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip;
      },
      "rows (default): the outer ring wrapped into rows near --aspect, each courtyard in rows of "
      "its own, facade boundaries marked; strip: one row")
    ->type_name("rows|strip")
    ->check(CLI::IsMember({ "rows", "strip" }));
  app
    ->add_option(
      "--aspect", options->Aspect, "target width : height of the rows layout (default 3)")
    ->type_name("RATIO")
    ->check(CLI::Range(0.1, 100.0));
  app->add_flag(
    "--facade-numbers", options->FacadeNumbers, "number the facades below their cameras");
  app
    ->add_option(
      "--generalize", options->Generalize, "facades within M m of one line share a camera")
    ->type_name("M")
    ->check(CLI::Range(0.0, 1000.0));
  app
    ->add_option_function<std::string>(
      "--exr-layers",
      [options](
        const std::string& v) { vtkGBufferEXRWriter::LayersFromNames(v, options->ExrLayers); },
      "G-buffer layers written (default all)")
    ->type_name("color,position,normal,depth,camera|all")
    ->needs(gbuffer)
    ->check(CLI::Validator(
      [](std::string& v) {
        int layers = 0;
        return vtkGBufferEXRWriter::LayersFromNames(v, layers)
          ? std::string()
          : "takes a comma-separated list of color, position, normal, depth, camera, or all; "
            "not '" +
            v + "'";
      },
      "LAYERS"));
  app
    ->add_option_function<std::string>(
      "--exr-compression",
      [options](const std::string& v) {
        vtkGBufferEXRWriter::CompressionFromName(v, options->ExrCompression);
      },
      "EXR compression (default piz)")
    ->type_name("none|rle|zips|zip|piz")
    ->needs(gbuffer)
    ->check(CLI::IsMember({ "none", "rle", "zips", "zip", "piz" }));
  app
    ->add_option_function<std::string>(
      "--style",
      [options](
        const std::string& v) { vtkPanoramaStylization::StyleFromName(v.c_str(), options->Style); },
      "stylization of the colour from the G-buffers (default none)")
    ->type_name("none|edges|xdog")
    ->check(CLI::IsMember({ "none", "edges", "xdog" }));
  for (const StyleParameter& sp : StyleParameters)
  {
    const std::string name = sp.Option;
    app
      ->add_option_function<double>(
        name, [options, name](double v) { options->StyleValues[name] = v; },
        "--style " + std::string(sp.Style) + " parameter (" + Shortest(sp.Minimum) + " to " +
          Shortest(sp.Maximum) + ")")
      ->type_name("X")
      ->check(CLI::Range(sp.Minimum, sp.Maximum));
  }
  app->add_flag("--no-surface-edges", options->NoSurfaceEdges,
    "edges: only depth and normal steps, not where one thematic surface meets another");
  app->add_flag("--json", options->Json,
    "a JSON report on stdout (with --all a JSON array, one building's object a line)");
  app->add_flag("--keep-going", options->KeepGoing, "render the valid rest of a file with errors");
  AddProgressOption(*app, options->ProgressMode);
  AddReaderOptions(*app, options->Reader);
  return { app,
    [options, colormap](const Ranks& ranks) {
      options->ColormapGiven = colormap->count() > 0;
      return RunPanorama(*options, ranks);
    },
    true };
}
