#!/usr/bin/env bash
# Configures and builds UrbanLens in ./build (Release, Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
# Two jobs: CGAL translation units need ~1.5 GB each; the machine has 2 cores.
ninja -C build -j "${URBANLENS_JOBS:-2}"
