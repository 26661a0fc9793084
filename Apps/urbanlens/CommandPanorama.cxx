// `urbanlens panorama FILE [--building ID | --all] [-o OUT] [--gbuffer OUT.exr]
//  [--max-size PIXELS] [--layout rows|strip] [--aspect W:H] [--facade-numbers]
//  [--generalize M] [--near M] [--far M] [--style none|edges|xdog] [style parameters]
//  [--json] [--keep-going]`
#include "CityLoader.h"
#include "Commands.h"
#include "JsonWriter.h"
#include "OutputFiles.h"
#include "TempFiles.h"

#include "vtkCityGMLBuildingReader.h"
#include "vtkCityGMLTriangulator.h"
#include "vtkDoubleArray.h"
#include "vtkFacadeExtractor.h"
#include "vtkFieldData.h"
#include "vtkGBufferEXRWriter.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMCOPCameraRig.h"
#include "vtkMCOPPanorama.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPanoramaLayoutMarks.h"
#include "vtkPanoramaPass.h"
#include "vtkPanoramaStylization.h"
#include "vtkMCOPCameraTable.h"
#include "vtkPolyData.h"
#include "vtkTable.h"
#include "vtkUrbanLensImageReader.h"
#include "vtkUnsignedCharArray.h"
#include "vtkFacadeRasters.h"
#include "vtkThematicColorMap.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <algorithm>
#include <map>
#include <set>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
const char* Usage = "usage: urbanlens panorama FILE [--building ID | --all] [-o OUT.png|DIR] "
                    "[--gbuffer OUT.exr|DIR] [--exr-layers color,position,normal,depth,camera|all] "
                    "[--exr-compression none|rle|zips|zip|piz] [--max-size PIXELS] [--layout rows|strip] [--aspect RATIO] "
                    "[--facade-numbers] [--generalize M] [--near M] [--far M] [--thematic INDEX.json | "
                    "--thematic-array NAME | --panorama-raster FILE] [--colormap NAME] [--range MIN MAX] "
                    "[--style none|edges|xdog] [--edge-depth M] [--edge-angle DEG] [--xdog-sigma PX] "
                    "[--xdog-k K] [--xdog-p P] [--xdog-epsilon E] [--xdog-phi PHI] [--xdog-color MIX] [--json] "
                    "[--keep-going]";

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
};
const StyleParameter StyleParameters[] = {
  { "--edge-depth", 0.0, 1.0e6, &vtkPanoramaStylization::SetDepthThreshold },
  { "--edge-angle", 0.0, 180.0, &vtkPanoramaStylization::SetNormalAngle },
  { "--xdog-sigma", 0.3, 10.0, &vtkPanoramaStylization::SetSigma },
  { "--xdog-k", 1.01, 5.0, &vtkPanoramaStylization::SetK },
  { "--xdog-p", 0.0, 200.0, &vtkPanoramaStylization::SetSharpness },
  { "--xdog-epsilon", -1.0, 2.0, &vtkPanoramaStylization::SetEpsilon },
  { "--xdog-phi", 0.0, 1000.0, &vtkPanoramaStylization::SetPhi },
  { "--xdog-color", 0.0, 1.0, &vtkPanoramaStylization::SetColorMix },
};

const StyleParameter* FindStyleParameter(const std::string& option)
{
  for (const StyleParameter& p : StyleParameters)
    if (option == p.Option)
      return &p;
  return nullptr;
}

std::string Sanitize(const std::string& id)
{
  std::string s;
  for (char c : id)
    s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return s.empty() ? std::string("building") : s;
}

bool IsDirectory(const std::string& path)
{
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// Output names of --all: a building's sanitised id, made unique with _2,
// _3, ... when ids repeat or differ only in characters a file name drops.
std::vector<std::string> UniqueNames(const std::vector<std::string>& ids, std::vector<std::string>& warnings)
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
      warnings.push_back("building '" + id + "' has the output name of an earlier building; written as '" + name +
        "'");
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
    w.BeginObject().Value("ring", row[0]).Value("kind", row[1] < 0 ? "strip" : RingKindName(row[1]));
    w.Value("y0", row[2]).Value("y1", row[3]).Value("first_camera", row[4]).Value("last_camera", row[5]);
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
    auto it = std::find_if(rings.begin(), rings.end(), [&c](const Ring& g) { return g.Index == c.Ring; });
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
    w.BeginObject().Value("facade", c.FacadeIndex).Value("facades", c.FacadeCount).Value("ring", c.Ring);
    w.Value("row", c.LayoutRow).Value("x0", c.ViewportX0).Value("y0", c.ViewportY0);
    w.Value("x1", c.ViewportX1).Value("y1", c.ViewportY1);
    w.EndObject();
  }
  w.EndArray();
}
}

int CommandPanorama(const std::vector<std::string>& args)
{
  std::string file, building, out, gbuffer, thematic, thematicArray, panoramaRaster, colormap = "viridis";
  double rangeMin = 0.0, rangeMax = 1.0;
  bool all = false, json = false, keepGoing = false, facadeNumbers = false;
  int exrLayers = vtkGBufferEXRWriter::AllLayers, exrCompression = vtkGBufferEXRWriter::ZIP;
  double maxSize = 2048, nearDistance = 1.0, farDistance = -1.0, aspect = 3.0, generalize = 0.0;
  int layout = vtkMCOPCameraRig::Rows;
  ReaderOptions readerOptions;
  vtkNew<vtkMCOPPanorama> panorama;
  vtkPanoramaStylization* style = panorama->GetStylization();
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (i + 1 >= args.size())
        return false;
      v = args[++i];
      return true;
    };
    std::string v;
    if (a == "--all")
      all = true;
    else if (a == "--json")
      json = true;
    else if (a == "--keep-going")
      keepGoing = true;
    else if (a == "--facade-numbers")
      facadeNumbers = true;
    else if (a == "--layout" && value(v))
    {
      if (v != "rows" && v != "strip")
      {
        std::cerr << "urbanlens: error: --layout must be 'rows' or 'strip', not '" << v << "'\n";
        return ExitUsage;
      }
      layout = v == "rows" ? vtkMCOPCameraRig::Rows : vtkMCOPCameraRig::Strip;
    }
    else if (a == "--aspect" && value(v))
    {
      if (!ParseNumber(v, aspect) || aspect < 0.1 || aspect > 100)
      {
        std::cerr << "urbanlens: error: --aspect must be a width : height ratio from 0.1 to 100, not '" << v
                  << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--generalize" && value(v))
    {
      if (!ParseNumber(v, generalize) || generalize < 0 || generalize > 1000)
      {
        std::cerr << "urbanlens: error: --generalize must be a tolerance from 0 to 1000 m, not '" << v << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--building" && value(building))
      ;
    else if ((a == "-o" || a == "--output") && value(out))
      ;
    else if (a == "--gbuffer" && value(gbuffer))
      ;
    else if (a == "--exr-layers" && value(v))
    {
      if (!vtkGBufferEXRWriter::LayersFromNames(v, exrLayers))
      {
        std::cerr << "urbanlens: error: --exr-layers takes a comma-separated list of color, position, normal, "
                     "depth, camera, or all; not '"
                  << v << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--exr-compression" && value(v))
    {
      if (!vtkGBufferEXRWriter::CompressionFromName(v, exrCompression))
      {
        std::cerr << "urbanlens: error: --exr-compression must be none, rle, zips, zip or piz, not '" << v << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--thematic" && value(thematic))
      ;
    else if (a == "--thematic-array" && value(thematicArray))
      ;
    else if (a == "--panorama-raster" && value(panoramaRaster))
      ;
    else if (a == "--colormap" && value(colormap))
    {
      unsigned char probe[1024];
      if (!vtkThematicColorMap::GetTable(colormap, probe))
      {
        std::cerr << "urbanlens: error: unknown colour map '" << colormap << "' (viridis, inferno, plasma, cividis, coolwarm, grey)\n";
        return ExitUsage;
      }
    }
    else if (a == "--range" && i + 2 < args.size())
    {
      if (!ParseNumber(args[i + 1], rangeMin) || !ParseNumber(args[i + 2], rangeMax) || rangeMax <= rangeMin)
      {
        std::cerr << "urbanlens: error: --range needs MIN MAX with MIN < MAX\n";
        return ExitUsage;
      }
      i += 2;
    }
    else if (a == "--style" && value(v))
    {
      int s = 0;
      if (!vtkPanoramaStylization::StyleFromName(v.c_str(), s))
      {
        std::cerr << "urbanlens: error: --style must be none, edges or xdog, not '" << v << "'\n";
        return ExitUsage;
      }
      style->SetStyle(s);
    }
    else if (const StyleParameter* p = FindStyleParameter(a))
    {
      double number = 0;
      if (!value(v) || !ParseNumber(v, number) || number < p->Minimum || number > p->Maximum)
      {
        std::cerr << "urbanlens: error: " << a << " must be a number in [" << p->Minimum << ", "
                  << p->Maximum << "], not '" << v << "'\n";
        return ExitUsage;
      }
      (style->*(p->Set))(number);
    }
    else if (a == "--max-size" && value(v))
    {
      if (!ParseNumber(v, maxSize) || maxSize < 1 || maxSize != std::floor(maxSize) || maxSize > 1e6)
      {
        std::cerr << "urbanlens: error: --max-size must be a positive whole number of pixels, not '" << v << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--near" && value(v))
    {
      if (!ParseNumber(v, nearDistance) || nearDistance <= 0)
      {
        std::cerr << "urbanlens: error: --near must be a distance > 0 m, not '" << v << "'\n";
        return ExitUsage;
      }
    }
    else if (a == "--far" && value(v))
    {
      if (v == "auto")
        farDistance = -1;
      else if (!ParseNumber(v, farDistance) || farDistance < 0)
      {
        std::cerr << "urbanlens: error: --far must be a distance >= 0 m or 'auto', not '" << v << "'\n";
        return ExitUsage;
      }
    }
    else if (int r = ParseReaderOption(args, i, readerOptions))
    {
      if (r < 0)
        return ExitUsage;
    }
    else if (!a.empty() && a[0] != '-' && file.empty())
      file = a;
    else
    {
      std::cerr << "urbanlens: error: unexpected argument '" << a << "'\n" << Usage << "\n";
      return ExitUsage;
    }
  }
  if (file.empty())
  {
    std::cerr << "urbanlens: error: no input file\n" << Usage << "\n";
    return ExitUsage;
  }
  if (generalize > 0 && !thematic.empty())
  {
    // A merged camera has one façade frame: the others' rasters would be missing.
    std::cerr << "urbanlens: error: --generalize and --thematic exclude each other (a merged camera shows "
                 "one façade raster)\n";
    return ExitUsage;
  }
  if (all && !building.empty())
  {
    std::cerr << "urbanlens: error: --building and --all exclude each other\n";
    return ExitUsage;
  }

  // By type before the reader opens it: a FIFO would block forever.
  if (!CheckModelFile(file))
    return ExitBadInput;
  LoadedCity city;
  city.Options = readerOptions;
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
    std::cerr << "urbanlens: error: " << file << ": gml:id '" << building << "' names " << chosen.size()
              << " buildings; --all writes each under its own name\n";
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
      if (!dir.empty() && !IsDirectory(dir) && ::mkdir(dir.c_str(), 0755) != 0)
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
  rig->SetMaximumSize(static_cast<int>(maxSize));
  rig->SetNearDistance(nearDistance);
  rig->SetFarDistance(farDistance);
  rig->SetLayout(layout);
  rig->SetTargetAspect(aspect);
  rig->SetGeneralizeTolerance(generalize);
  vtkNew<vtkPanoramaLayoutMarks> marks;
  marks->SetFacadeNumbers(facadeNumbers);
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
  if (all && json)
    std::cout << "[" << std::flush;
  // Every exit from here on closes the streamed array: one valid document.
  auto finish = [all, json](int code) {
    if (all && json)
      std::cout << "\n]\n" << std::flush;
    return code;
  };
  for (std::size_t c = 0; c < chosen.size(); ++c)
  {
    const vtkIdType b = chosen[c];
    const std::string id = chosenIds[c];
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
      rasters->BuildTextures(rig->GetOutput(), city.Extractor->GetFacadeTable(), layers, lw, lh, ln, frames);
      panorama->GetPanoramaPass()->SetThematic(lw, lh, ln, layers, frames);
      panorama->Modified();
    }
    if (!panoramaRaster.empty())
    {
      rig->Update();
      panorama->GetPanoramaPass()->SetCameraRig(rig->GetOutput());
      if (!panorama->GetPanoramaPass()->SetPanoramaRaster(panoramaValues.Width, panoramaValues.Height, panoramaValues.Values))
      {
        PrintMessages(city.Messages);
        return finish(ExitBadInput);
      }
      panorama->Modified();
    }
    panorama->Update();
    if (!city.Messages.Errors.empty())
    {
      PrintMessages(city.Messages);
      ++failures;
      continue;
    }
    printWarnings();
    vtkImageData* image = panorama->GetOutput();
    // Marks and labels go into the gaps between rows: the G-buffers stay.
    marks->Draw(image, rig->GetOutput());
    const std::string png = all ? out + "/" + names[c] + ".png" : out;
    std::string exr;
    if (!gbuffer.empty())
      exr = all ? gbuffer + "/" + names[c] + ".exr" : gbuffer;
    // The PNG and the EXR are one set: both are written to temporary names
    // and renamed only when both are complete, so a failure leaves the
    // previous pair (or nothing), never a new PNG beside a stale EXR.
    const std::string pngTemporary = png + TemporarySuffix() + ".png";
    const std::string exrTemporary = exr + TemporarySuffix() + ".exr";
    std::string error;
    const auto writeStart = std::chrono::steady_clock::now();
    if (!WritePNG(image, pngTemporary, png, error))
    {
      std::cerr << "urbanlens: error: " << error << "\n";
      return finish(ExitFailure);
    }
    const auto pngDone = std::chrono::steady_clock::now();
    if (!exr.empty())
    {
      vtkNew<vtkGBufferEXRWriter> writer;
      writer->SetInputData(image);
      writer->SetFileName(exrTemporary.c_str());
      writer->SetLayers(exrLayers);
      writer->SetCompression(exrCompression);
      city.Messages.Watch(writer);
      writer->Write();
      if (*writer->GetLastError())
      {
        std::remove(pngTemporary.c_str());
        std::remove(exrTemporary.c_str());
        PrintMessages(city.Messages);
        return finish(ExitFailure);
      }
    }
    if ((!exr.empty() && std::rename(exrTemporary.c_str(), exr.c_str()) != 0) ||
      std::rename(pngTemporary.c_str(), png.c_str()) != 0)
    {
      std::cerr << "urbanlens: error: " << png << ": cannot write: " << std::strerror(errno) << "\n";
      std::remove(pngTemporary.c_str());
      std::remove(exrTemporary.c_str());
      return finish(ExitFailure);
    }
    const auto end = std::chrono::steady_clock::now();
    const double total = std::chrono::duration<double, std::milli>(end - start).count();
    const double pngMs = std::chrono::duration<double, std::milli>(pngDone - writeStart).count();
    const double exrMs = std::chrono::duration<double, std::milli>(end - pngDone).count();
    vtkFieldData* fd = image->GetFieldData();
    auto field = [fd](const char* name) {
      auto* a = vtkDataArray::SafeDownCast(fd->GetArray(name));
      return a ? a->GetTuple1(0) : NAN;
    };
    int dims[3];
    image->GetDimensions(dims);
    const vtkIdType cameras = rig->GetOutput()->GetNumberOfRows();
    if (json)
    {
      jsonText.str("");
      JsonWriter w(jsonText); // a fresh document per building
      w.BeginObject();
      w.Value("building", id);
      w.Value("facades", buildings->GetValueByName(b, "Facades").ToInt());
      w.Value("cameras", static_cast<long long>(cameras));
      w.Value("width", dims[0]).Value("height", dims[1]);
      w.Value("pixel_size_m", field("PixelSize"));
      w.Value("pixels_per_m", 1.0 / field("PixelSize"));
      WriteLayout(w, rig->GetOutput());
      w.Value("triangles", static_cast<long long>(field("TriangleCount")));
      w.BeginObject("timings_ms")
        .Value("setup", field("SetupTime"))
        .Value("synthesis", field("SynthesisTime"))
        .Value("stylization", field("StylizationTime"))
        .Value("readback", field("ReadBackTime"))
        .Value("png", pngMs)
        .Value("exr", exr.empty() ? NAN : exrMs)
        .Value("total", total)
        .EndObject();
      w.BeginObject("outputs").Value("png", png);
      if (!exr.empty())
        w.Value("exr", exr);
      w.EndObject();
      w.EndObject();
      if (all)
      {
        std::cout << (firstEntry ? "\n" : ",\n") << jsonText.str() << std::flush;
        firstEntry = false;
      }
    }
    else
    {
      std::cout << id << ": " << cameras << " cameras";
      if (generalize > 0)
        std::cout << " (" << field("FacadesSelected") << " before generalizing)";
      std::cout << ", " << dims[0] << " x " << dims[1] << " px, " << LayoutRowCount(rig->GetOutput())
                << " rows, " << field("PixelSize") << " m/px, synthesis " << field("SynthesisTime")
                << " ms, read-back " << field("ReadBackTime") << " ms -> " << png
                << (exr.empty() ? "" : " + " + exr) << "\n";
    }
  }
  if (json && !all)
    std::cout << jsonText.str() << "\n";
  return finish(inputProblem ? ExitBadInput : failures ? ExitFailure : ExitOk);
}
