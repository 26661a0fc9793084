#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# ASan + UBSan build of UrbanLens in ./build-asan (clang), with the libFuzzer
# targets, then the test suite under the sanitizers (CI runs this).
#   bash scripts/sanitize.sh            # build + the sanitizer suite
#   bash scripts/sanitize.sh --build    # build only (scripts/fuzz.sh needs it)
# Any sanitizer report fails the test that triggered it. UBSan suppresses
# only CGAL's known vptr reports (Testing/Sanitizers/ubsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
# No Python wrapping: its extension modules would load ASan-instrumented
# libraries into an uninstrumented interpreter, and they cost minutes of build.
# fuzzer-no-link: coverage instrumentation in the modules for the fuzz
# targets; the tests ignore it. -fno-sanitize-recover: a UBSan report aborts.
flags="-g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DURBANLENS_FUZZ=ON -DURBANLENS_WRAP_PYTHON=OFF "${launcher[@]}" >/dev/null
ninja -C build-asan -j "${URBANLENS_JOBS:-2}"
[ "${1:-}" = "--build" ] && exit 0
# Leaks: Mesa, Qt and VTK's singletons "leak" at exit by design; the fuzz
# targets (scripts/fuzz.sh) run with leak detection on. No
# strict_string_checks: libxkbcommon-x11 (under Qt) strndup()s buffers that
# are not NUL-terminated, legal but reported under that option.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/ubsan.supp:print_stacktrace=1:halt_on_error=1"
# Every test but one: the bit-exact culling check on the whole Berlin
# district takes 755 s under ASan on the 2-core CI machine (the rest of the
# suite about 5 min) and runs the same code as the culling checks on the
# smaller files. URBANLENS_SANITIZE_CTEST_ARGS="" runs it too.
ctest_args="${URBANLENS_SANITIZE_CTEST_ARGS--E HiddenCullingChangesNotOneBitOnTheBerlinDistrict}"
xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" \
  ctest --test-dir build-asan --output-on-failure -j 2 --timeout 1200 $ctest_args
