#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs the libFuzzer targets (built by scripts/sanitize.sh --build, with
# ASan + UBSan on) for SECONDS each (default 60; CI's short run).
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
# Long runs, e.g. an hour each, keeping the grown corpus between runs:
#   URBANLENS_FUZZ_CORPUS=$HOME/urbanlens-corpus bash scripts/fuzz.sh 3600
# On an idle machine URBANLENS_FUZZ_FORK=N runs N fuzzing processes at once
# (libFuzzer's -fork; executions are then counted on its "#N" lines).
# Seeds: generated ones (MakeFuzzSeeds) and the project's own samples in
# Data/ and Testing/Data/ (licences in Data/SOURCES.md). A crash leaves its
# input as build-asan/fuzz/crash-* and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(FuzzCityGML FuzzRasters FuzzBookmarks)
bin="$PWD/build-asan/bin"
[ -x "$bin/FuzzCityGML" ] || bash scripts/sanitize.sh --build
work="$PWD/build-asan/fuzz"
corpus="${URBANLENS_FUZZ_CORPUS:-$work/corpus}"
mkdir -p "$work" "$corpus"
seeds="$work/seeds"
rm -rf "$seeds"
"$bin/MakeFuzzSeeds" "$seeds"
find Data Testing/Data -maxdepth 2 \( -name '*.gml' -o -name '*.citygml' -o -name '*.xml' \) -size -200k \
  -exec cp {} "$seeds/citygml/" \;
cp Data/appearance/*.jpg "$seeds/rasters/" 2>/dev/null || true
# The raster target reads its first byte as the format: 3 is JPEG.
for f in "$seeds"/rasters/*.jpg; do
  [ -e "$f" ] || continue
  { printf '\003'; cat "$f"; } >"$f.seed" && rm "$f"
done
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/ubsan.supp:print_stacktrace=1:halt_on_error=1"
declare -A seedOf=([FuzzCityGML]=citygml [FuzzRasters]=rasters [FuzzBookmarks]=bookmarks)
status=0
for t in "${targets[@]}"; do
  mkdir -p "$corpus/$t"
  log="$work/$t.log"
  echo "fuzz: $t for ${seconds}s"
  # -rss_limit_mb / -timeout: an input needing > 2 GB or > 20 s is a finding.
  if ! (cd "$work" && "$bin/$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
        -max_len=262144 -print_final_stats=1 ${URBANLENS_FUZZ_FORK:+-fork=$URBANLENS_FUZZ_FORK} \
        "$corpus/$t" "$seeds/${seedOf[$t]}" >"$log" 2>&1); then
    status=1
    echo "fuzz: $t FAILED (see $log):"
    grep -m 5 -E "ERROR|SUMMARY|Test unit written" "$log" || tail -20 "$log"
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/fuzz: $t /" || true
done
exit $status
