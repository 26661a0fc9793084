#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs the libFuzzer targets (built by scripts/sanitize.sh --build, with
# ASan + UBSan on) for SECONDS each (default 36: CI's short run, five
# targets in the three minutes that three took at 60 s).
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
# Targets: FuzzCityGML (reader + façades), FuzzCityJSON (reader, façades,
# triangles), FuzzCommandLine (every command's options; info and export
# run), FuzzRasters, FuzzBookmarks.
# A long local run, e.g. ten minutes each, two processes at a time, keeping
# the grown corpus between runs (about 1 M executions in all on 2 cores):
#   URBANLENS_FUZZ_CORPUS=$HOME/urbanlens-corpus URBANLENS_FUZZ_FORK=2 \
#     bash scripts/fuzz.sh 600
# and to bring what it found into the kept corpus, minimised (libFuzzer
# keeps the smallest inputs that cover the same edges):
#   (with the UBSAN_OPTIONS set below)
#   build-asan/bin/FuzzCityJSON -merge=1 Testing/Fuzz/corpus/FuzzCityJSON \
#     $HOME/urbanlens-corpus/FuzzCityJSON
# URBANLENS_FUZZ_FORK=N runs N fuzzing processes at once (libFuzzer's
# -fork; executions are then counted on its "#N" lines).
# Seeds: the kept, minimised corpus Testing/Fuzz/corpus/TARGET (provenance
# in its README.md), generated ones (MakeFuzzSeeds) and the project's own
# samples in Data/ and Testing/Data/ (licences in Data/SOURCES.md). A crash
# leaves its input as build-asan/fuzz/crash-* and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-36}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(FuzzCityGML FuzzCityJSON FuzzCommandLine FuzzRasters FuzzBookmarks FuzzCitySetup)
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
mkdir -p "$seeds/cityjson" "$seeds/cli"
find Data -maxdepth 1 -name '*.json' -size -200k -exec cp {} "$seeds/cityjson/" \;
cp Data/appearance/*.jpg "$seeds/rasters/" 2>/dev/null || true
# The raster target reads its first byte as the format: 3 is JPEG.
for f in "$seeds"/rasters/*.jpg; do
  [ -e "$f" ] || continue
  { printf '\003'; cat "$f"; } >"$f.seed" && rm "$f"
done
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="suppressions=$PWD/Testing/Sanitizers/ubsan.supp:print_stacktrace=1:halt_on_error=1"
declare -A seedOf=([FuzzCityGML]=citygml [FuzzCityJSON]=cityjson [FuzzCommandLine]=cli
  [FuzzRasters]=rasters [FuzzBookmarks]=bookmarks [FuzzCitySetup]=citysetup)
# One target's run; its log is $work/TARGET.log, its status the run's.
run_target() {
  local t=$1 log="$work/$1.log" kept=()
  mkdir -p "$corpus/$t"
  # The kept corpus is read, never written (new inputs go to $corpus).
  [ -d "$PWD/Testing/Fuzz/corpus/$t" ] && kept=("$PWD/Testing/Fuzz/corpus/$t")
  echo "fuzz: $t for ${seconds}s"
  # -rss_limit_mb / -timeout: an input needing > 2 GB or > 20 s is a finding.
  # -artifact_prefix: FuzzCommandLine works in its scratch folder.
  if ! (cd "$work" && ${URBANLENS_FUZZ_NICE:+nice -n "$URBANLENS_FUZZ_NICE"} "$bin/$t" \
        -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
        -artifact_prefix="$work/$t-" \
        -max_len=262144 -print_final_stats=1 ${URBANLENS_FUZZ_FORK:+-fork=$URBANLENS_FUZZ_FORK} \
        "$corpus/$t" "$seeds/${seedOf[$t]}" ${kept[@]+"${kept[@]}"} >"$log" 2>&1); then
    echo "fuzz: $t FAILED (see $log):"
    grep -m 5 -E "ERROR|SUMMARY|Test unit written" "$log" || tail -20 "$log"
    grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/fuzz: $t /" || true
    return 1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$log" | sed "s/^/fuzz: $t /" || true
}
# URBANLENS_FUZZ_JOBS=N: N targets at once (each its own process and log).
jobs_at_once="${URBANLENS_FUZZ_JOBS:-1}"
status=0
running=0
for t in "${targets[@]}"; do
  if [ "$jobs_at_once" -le 1 ]; then
    run_target "$t" || status=1
    continue
  fi
  if [ "$running" -ge "$jobs_at_once" ]; then
    wait -n || status=1
    running=$((running - 1))
  fi
  run_target "$t" &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do
  wait -n || status=1
  running=$((running - 1))
done
exit $status
