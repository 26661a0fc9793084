#!/usr/bin/env bash
# README command 1: install, build, and run the main job on the bundled sample data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
./build/bin/urbanlens info Data/CityGML_v2.gml
