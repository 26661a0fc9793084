#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# README command 2 (and CI): install, build, and run the whole test suite.
# Rendering tests need an X server: Debian's VTK has no OSMesa/EGL, so the
# suite runs under a virtual framebuffer. -noreset: an X server resets when its
# last client leaves, and a test connecting during that reset would fail.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
  ctest --test-dir build --output-on-failure -j 2 --timeout 600
