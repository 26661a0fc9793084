#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Configures and builds UrbanLens in ./build (Release, Ninja).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache (when installed) lets rebuilds and other checkouts reuse objects.
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" "$@" >/dev/null
# Two jobs: CGAL translation units need ~1.5 GB each; the machine has 2 cores.
ninja -C build -j "${URBANLENS_JOBS:-2}"
