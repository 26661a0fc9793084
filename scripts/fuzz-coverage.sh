#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Line coverage of the readers and the façade code (Modules/IO,
# Modules/Facades) reached by the fuzz corpora: a clang build of its own in
# ./build-cov with -fprofile-instr-generate -fcoverage-mapping and no
# sanitizers (only the fuzz targets named are built), each target run once
# over its corpus (-runs=0), the profiles merged (llvm-profdata-14) and
# reported per file (llvm-cov-14). Not part of CI.
#   bash scripts/fuzz-coverage.sh [TARGET...]          # also: scripts/fuzz.sh --coverage
#   bash scripts/fuzz-coverage.sh --build [TARGET...]  # build only
# Corpora: the kept one (Testing/Fuzz/corpus/TARGET), the generated seeds and
# the grown one of a long run where URBANLENS_FUZZ_CORPUS names it (as for
# scripts/fuzz.sh). Writes build-cov/coverage/report.txt (the table) and
# build-cov/coverage/merged.profdata.
set -euo pipefail
cd "$(dirname "$0")/.."
build_only=0
if [ "${1:-}" = "--build" ]; then
  build_only=1
  shift
fi
targets=("$@")
# The two targets whose input is a model: the others read a fixed model once
# (FuzzRasters, FuzzCitySetup: constant coverage here) or need the rendering
# modules and the whole CLI built a second time (FuzzCommandLine).
[ ${#targets[@]} -gt 0 ] || targets=(FuzzCityGML FuzzCityJSON)
launcher=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
flags="-g -fprofile-instr-generate -fcoverage-mapping"
cmake -S . -B build-cov -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fprofile-instr-generate" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fprofile-instr-generate" \
  -DURBANLENS_FUZZ=ON -DURBANLENS_BUILD_TESTING=OFF -DURBANLENS_BUILD_BENCHMARKS=OFF \
  -DURBANLENS_WRAP_PYTHON=OFF "${launcher[@]}" >/dev/null
ninja -C build-cov -j "${URBANLENS_JOBS:-2}" MakeFuzzSeeds "${targets[@]}"
[ "$build_only" = 1 ] && exit 0

bin="$PWD/build-cov/bin"
out="$PWD/build-cov/coverage"
rm -rf "$out"
mkdir -p "$out/profiles"
seeds="$out/seeds"
# Instrumented too: its profile goes aside (not in the report).
LLVM_PROFILE_FILE="$out/MakeFuzzSeeds.profraw" "$bin/MakeFuzzSeeds" "$seeds"
# The samples scripts/fuzz.sh seeds with (the same selection).
find Data Testing/Data -maxdepth 2 \( -name '*.gml' -o -name '*.citygml' -o -name '*.xml' \) -size -200k \
  -exec cp {} "$seeds/citygml/" \;
mkdir -p "$seeds/cityjson"
find Data -maxdepth 1 -name '*.json' -size -200k -exec cp {} "$seeds/cityjson/" \;
declare -A seedOf=([FuzzCityGML]=citygml [FuzzCityJSON]=cityjson [FuzzCommandLine]=cli
  [FuzzRasters]=rasters [FuzzBookmarks]=bookmarks [FuzzCitySetup]=citysetup)
objects=()
for t in "${targets[@]}"; do
  dirs=()
  for d in "Testing/Fuzz/corpus/$t" "$seeds/${seedOf[$t]}" \
    ${URBANLENS_FUZZ_CORPUS:+"$URBANLENS_FUZZ_CORPUS/$t"}; do
    [ -d "$d" ] && dirs+=("$(cd "$d" && pwd)")
  done
  echo "coverage: $t over ${dirs[*]}"
  # %m: one file per instrumented binary (each module library has its own
  # counters); %p: one per process.
  (cd "$out" && LLVM_PROFILE_FILE="$out/profiles/$t-%p-%m.profraw" \
    "$bin/$t" -runs=0 -timeout=60 -rss_limit_mb=4096 -max_len=262144 "${dirs[@]}" \
    >"$out/$t.log" 2>&1) || { echo "coverage: $t failed (see $out/$t.log)"; exit 1; }
  objects+=(-object "$bin/$t")
done
llvm-profdata-14 merge -sparse "$out"/profiles/*.profraw -o "$out/merged.profdata"
for lib in build-cov/lib/libUrbanLens*.so; do
  objects+=(-object "$lib")
done
# Only Modules/IO and Modules/Facades (their headers' inline code included):
# the file names are recorded as the compiler saw them (build-cov/../), so
# the other folders are left out by name.
llvm-cov-14 report "${objects[@]:1}" -instr-profile="$out/merged.profdata" \
  -ignore-filename-regex='(^/usr/|/Testing/|/build-cov/[^.]|/Modules/(Core|Thematic|CityView|Rendering|Interaction|Session)/)' \
  | tee "$out/report.txt"
