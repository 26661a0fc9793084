// SPDX-License-Identifier: BSD-3-Clause
#include "PanoramaOptions.h"

#include "CommandLine.h"
#include "OutputFiles.h"

#include "vtkPanoramaTileWriter.h"
#include "vtkThematicColorMap.h"

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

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

// --tile WIDTHxHEIGHT, each side a whole number of pixels in the tile
// writer's range: parsed once, here, into `tile`.
CLI::Validator TileSize(int* tile)
{
  return CLI::Validator(
    [tile](std::string& v) {
      const std::size_t x = v.find('x');
      const double low = vtkPanoramaTileWriter::MinimumTileSize,
                   high = vtkPanoramaTileWriter::TargetSizeLimit;
      double tw = 0, th = 0;
      if (x != std::string::npos && ParseNumber(v.substr(0, x), tw) &&
        ParseNumber(v.substr(x + 1), th) && tw == std::floor(tw) && th == std::floor(th) &&
        tw >= low && th >= low && tw <= high && th <= high)
      {
        tile[0] = static_cast<int>(tw);
        tile[1] = static_cast<int>(th);
        return std::string();
      }
      std::ostringstream why;
      why << "must be WIDTHxHEIGHT, each " << low << " to " << high << " pixels, not '" << v << "'";
      return why.str();
    },
    "WxH");
}

// --far M or auto (-1: the building's depth + 1), parsed once, here, into `distance`.
CLI::Validator FarDistance(double* distance)
{
  return CLI::Validator(
    [distance](std::string& v) {
      double m = 0;
      if (v == "auto")
        *distance = -1.0;
      else if (ParseNumber(v, m) && m >= 0)
        *distance = m;
      else
        return "must be a distance >= 0 m or 'auto', not '" + v + "'";
      return std::string();
    },
    "M|auto");
}

std::string Shortest(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}
}

CLI::Option* AddPanoramaOptions(CLI::App& cli, const std::shared_ptr<PanoramaOptions>& options)
{
  CLI::App* app = &cli;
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
    ->add_option("--tile",
      "render and write in tiles of this size (default 4096x256 where needed): PNG and a tiled "
      "OpenEXR")
    ->type_name("WxH")
    ->check(TileSize(options->Tile));
  app->add_option("--near", options->Near, "metres kept in front of each facade (default 1)")
    ->type_name("M")
    ->check(CLI::Validator(
      [](std::string& v) {
        double m = 0;
        return ParseNumber(v, m) && m > 0 ? std::string()
                                          : "must be a distance > 0 m, not '" + v + "'";
      },
      "M > 0"));
  app->add_option("--far", "metres behind it (default auto: the building's depth + 1)")
    ->type_name("M|auto")
    ->check(FarDistance(&options->Far));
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
  return colormap;
}

bool CheckPanoramaOptions(PanoramaOptions& options, Progress::Mode& progressMode)
{
  const std::string styleName = vtkPanoramaStylization::GetStyleName(options.Style);
  for (const auto& given : options.StyleValues)
  {
    const StyleParameter* sp = FindStyleParameter(given.first);
    if (styleName != sp->Style)
    {
      std::cerr << "urbanlens: error: " << given.first << " applies to --style " << sp->Style
                << " only (the style is " << styleName << ")\n";
      return false;
    }
  }
  if (options.NoSurfaceEdges && styleName != "edges")
  {
    std::cerr << "urbanlens: error: --no-surface-edges applies to --style edges only (the style is "
              << styleName << ")\n";
    return false;
  }
  if ((options.ColormapGiven || !options.Range.empty()) && options.Thematic.empty() &&
    options.ThematicArray.empty() && options.PanoramaRaster.empty())
  {
    std::cerr << "urbanlens: error: " << (options.ColormapGiven ? "--colormap" : "--range")
              << " colours a thematic value: give --thematic, --thematic-array or "
                 "--panorama-raster\n";
    return false;
  }
  if (!CheckReaderAndProgress(options.Reader, options.ProgressMode, progressMode))
    return false;
  // One building: OUT.png, OUT.vti (the image with every G-buffer array) or,
  // as before, a name without extension (PNG); anything else is refused.
  // With --all both name folders (a building's PNG and EXR differ by extension).
  if (std::string error; !options.All &&
      !CheckOutputs({ { "-o", options.Output }, { "--gbuffer", options.GBuffer } },
        { { ".png", ".vti", "" }, { ".exr" } }, error))
  {
    std::cerr << "urbanlens: error: " << error << "\n";
    return false;
  }
  if (options.Generalize > 0 && !options.Thematic.empty())
  {
    // A merged camera has one façade frame: the others' rasters would be missing.
    std::cerr
      << "urbanlens: error: --generalize and --thematic exclude each other (a merged camera shows "
         "one façade raster)\n";
    return false;
  }
  return true;
}

void ApplyStyleOptions(const PanoramaOptions& options, vtkPanoramaStylization* style)
{
  style->SetStyle(options.Style);
  style->SetSurfaceEdges(!options.NoSurfaceEdges);
  for (const auto& given : options.StyleValues)
    (style->*(FindStyleParameter(given.first)->Set))(given.second);
}
