#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# README command 1: install, build, and run the main job on the bundled sample
# data: the multi-perspective panorama of a Bavarian building (PNG + G-buffer EXR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bin/urbanlens info Data/CityGML_v2.gml
# urbanlens starts a virtual X display itself when there is none.
./build/bin/urbanlens panorama Data/CityGML_v2.gml -o panorama.png --gbuffer panorama.exr --json
echo "wrote panorama.png and panorama.exr"
