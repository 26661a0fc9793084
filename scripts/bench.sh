#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs every benchmark and regenerates Documentation/benchmarks.md: the
# panorama, scaling and reader tables of `urbanlens bench`, then the desktop
# app's interactive rate on the Berlin district's building with most walls.
# Run it on an otherwise idle machine; it takes a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
# --help: what the script does and the options it hands to `urbanlens bench`,
# without building, measuring or touching Documentation/benchmarks.md.
for arg in "$@"; do
  if [[ "$arg" == "--help" || "$arg" == "-h" ]]; then
    echo "usage: bash scripts/bench.sh [urbanlens bench options]"
    echo "builds (with the bench), runs every benchmark, rewrites Documentation/benchmarks.md"
    if [[ -x build/bin/urbanlens ]]; then
      echo
      ./build/bin/urbanlens bench --help
    fi
    exit 0
  fi
done
bash scripts/build.sh -DURBANLENS_BUILD_BENCHMARKS=ON # a folder configured without the bench gets it
out=Documentation/benchmarks.md
xvfb-run -a -s "-screen 0 2400x1800x24 -noreset" ./build/bin/urbanlens bench --markdown "$out" "$@"
xvfb-run -a -s "-screen 0 2400x1800x24 -noreset" ./build/bin/UrbanLens Data/berlin_open_data_sample_data.citygml \
  --building BLDG_0003000f001c079c --fps-benchmark --append-markdown "$out"
# The city window at city scale: a generated 100 000-building LoD2 city
# (Testing/Tools/MakeCity.h, 381 MB), opened, focused and orbited at 1920x1080.
./build/bin/MakeCity 100000 build/bench-city100k.gml
xvfb-run -a -s "-screen 0 2400x1800x24 -noreset" ./build/bin/UrbanLens build/bench-city100k.gml \
  --city --focus BLDG_0050158 --fps-benchmark --append-markdown "$out"
rm -f build/bench-city100k.gml
# Solar exposure of the whole Berlin district (61 buildings, 1 m cells).
solar=$(./build/bin/urbanlens solar Data/berlin_open_data_sample_data.citygml --resolution 1 -o build/solar_berlin --json)
{
  echo
  echo "## Solar exposure: the Berlin district"
  echo
  echo "\`urbanlens solar Data/berlin_open_data_sample_data.citygml --resolution 1\` (all 61 buildings, 1 m cells, hourly sun on the 21st of each month, shadows by ray casting):"
  echo
  echo '```'
  echo "$solar"
  echo '```'
} >> "$out"
echo "wrote $out"
