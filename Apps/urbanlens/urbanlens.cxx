// urbanlens: the headless command-line front end of UrbanLens.
#include "CityLoader.h"
#include "Commands.h"
#include "Display.h"

#include <iostream>
#include <string>
#include <vector>

namespace
{
const char* Help = R"(urbanlens - explore CityGML buildings

usage: urbanlens COMMAND [options]

commands:
  info FILE [--building ID] [--json] [--keep-going]
      CityGML version, CRS, local origin and, per building, surfaces by
      type, facade count, footprint area and height. --facades adds the
      facade table (centre, normal, width, heights, footprint arc).
      --generalize M [--max-size PIXELS]: per building, the panorama's
      cameras before/after generalizing and its pixels per metre.
  panorama FILE [--building ID | --all] [-o OUT.png|DIR] [--gbuffer OUT.exr|DIR]
           [--max-size PIXELS] [--layout rows|strip] [--aspect RATIO]
           [--facade-numbers] [--generalize M] [--near M] [--far M] [--json]
           [--keep-going]
      The multi-perspective panorama of a building's facades (one
      orthographic camera per facade) as PNG, and its
      G-buffers (position, camera id, normal, depth) as OpenEXR. With --all,
      OUT and --gbuffer are directories (one file per building).
      --layout rows (default): the outer ring wrapped into rows near
      --aspect (width:height, default 3), each courtyard in rows of its own,
      facade boundaries marked (--facade-numbers: numbered); strip: one row.
      --generalize M: facades within M m of one line share a camera.
      --near: metres kept in front of each facade (default 1);
      --far: metres behind it (default auto: the building's depth + 1).
      --thematic INDEX.json | --thematic-array NAME | --panorama-raster FILE
      [--colormap NAME] [--range MIN MAX]: colour the facades by their
      thematic rasters (see Documentation/thematic.md), by a point or cell
      array of the geometry, or by one raster in panorama space (colour
      maps: viridis, inferno, plasma, cividis, coolwarm, grey; NaN = no
      data, grey stripes).

  solar FILE [--building ID] [--resolution M] [--step MINUTES] [--no-shadows] -o DIR [--json]
      Annual direct solar irradiation of every facade (clear sky, NOAA sun
      positions, shadows of all buildings by ray casting), as EXR rasters
      with an index.json that `panorama --thematic` reads.
  city FILE --focus ID [--focus ID ...] [--focus-point X,Y[,Z]] [--landmark ID ...]
       [--landmarks FILE.json] [--metric 3d|ground|cityblock|rank] [--zones D0,D1,D2]
       [--rank-zones N0,N1,N2] [--composition point|building] [--multi-focus nearest|inverse]
       [--size WxH] [--view AZIMUTH,ELEVATION,DISTANCE] [--zone-view] [--no-lines]
       [--feature-angle DEG] -o OUT.png [--json]
      The perception-motivated city view (Pan et al. 2013) of the whole file:
      Phong near the focus buildings or points, Gooch shading around them,
      line drawing far away, blended by distance (zones in metres, or
      buildings per zone for the rank metric); landmarks always Phong
      (ids, a JSON list, FILE.landmarks.json beside the data, or a generic
      attribute "landmark"). See Documentation/cityview.md.
  bench [--quick] [--repeat N] [--json] [--markdown FILE]
      Benchmarks: panorama stages (the paper's Table 1) against stock VTK
      (one render per facade) and a single-camera render; scaling with
      cameras and pixels; the reader against VTK's vtkCityGMLReader.
      Data from the source tree's Data/ (or $URBANLENS_DATA).

reader options (info, panorama, solar):
  --lod 0-4      read this LoD (default: the highest each building has)
  --crs EPSG:N   use this CRS instead of the file's srsName (any EPSG code,
                 URN or name such as CH1903)
  FILE may be CityGML (.gml, .xml, .citygml, also .gz) or CityJSON (.json).

exit codes: 0 ok, 2 bad command line, 3 bad input file, 4 rendering/writing failed.
)";
}

int main(int argc, char* argv[])
{
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help")
  {
    std::cout << Help;
    return args.empty() ? ExitUsage : ExitOk;
  }
  InstallCliOutputWindow();
  const std::string command = args[0];
  args.erase(args.begin());
  if (command == "info")
  {
    return CommandInfo(args);
  }
  if (command == "panorama")
  {
    if (!EnsureDisplay(argc, argv))
      return ExitFailure;
    return CommandPanorama(args);
  }
  if (command == "bench")
  {
    if (!EnsureDisplay(argc, argv))
      return ExitFailure;
    return CommandBench(args, "/proc/self/exe");
  }
  if (command == "city")
  {
    if (!EnsureDisplay(argc, argv))
      return ExitFailure;
    return CommandCity(args);
  }
  if (command == "solar")
  {
    return CommandSolar(args);
  }
  if (command == "bench-read") // internal: one reader measurement in a fresh process
  {
    return CommandBenchRead(args);
  }
  std::cerr << "urbanlens: error: unknown command '" << command << "' (try urbanlens --help)\n";
  return ExitUsage;
}
