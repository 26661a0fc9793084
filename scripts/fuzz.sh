#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Runs the libFuzzer targets (built by scripts/sanitize.sh --build, with
# ASan + UBSan on) for SECONDS each (default 30: CI's short run, six
# targets in the three minutes that three took at 60 s).
#   bash scripts/fuzz.sh [SECONDS] [TARGET...]
#   bash scripts/fuzz.sh --coverage [TARGET...]   # line coverage, see below
# Targets: FuzzCityGML (reader + façades), FuzzCityJSON (reader, façades,
# triangles), FuzzCommandLine (every command's options; info and export
# run), FuzzRasters, FuzzBookmarks, FuzzCitySetup (focus setups and
# --focus-where queries applied to a real model).
# Settings: URBANLENS_FUZZ_JOBS=N runs N targets at once (each its own
# process and log); URBANLENS_FUZZ_FORK=N gives one target N processes
# (libFuzzer's -fork; executions are then counted on its "#N" lines, and no
# final stats); URBANLENS_FUZZ_NICE=N runs the targets under nice -n N;
# URBANLENS_FUZZ_TIMEOUT=S (default 20) is the wall-clock time one input may
# take; URBANLENS_FUZZ_CORPUS=DIR keeps the grown corpus there.
# The long local run (Documentation/testing.md has its figures): ten minutes
# each, two targets at a time, niced on a shared machine, the grown corpus
# kept between runs:
#   URBANLENS_FUZZ_CORPUS=$HOME/urbanlens-corpus URBANLENS_FUZZ_JOBS=2 \
#     URBANLENS_FUZZ_NICE=5 URBANLENS_FUZZ_TIMEOUT=120 bash scripts/fuzz.sh 600
# and to bring what it found into the kept corpus, minimised (libFuzzer
# keeps the smallest inputs that cover the same edges; with the
# UBSAN_OPTIONS set below):
#   mkdir new && build-asan/bin/FuzzCityJSON -merge=1 new \
#     Testing/Fuzz/corpus/FuzzCityJSON $HOME/urbanlens-corpus/FuzzCityJSON
#   (then new/ replaces Testing/Fuzz/corpus/FuzzCityJSON; record its
#   provenance in Testing/Fuzz/corpus/README.md)
# Coverage: --coverage runs scripts/fuzz-coverage.sh: a clang build of its
# own (build-cov/, -fprofile-instr-generate -fcoverage-mapping, no
# sanitizers), each target once over its corpora (-runs=0), and
# llvm-cov-14's line coverage of Modules/IO and Modules/Facades per file.
# Not part of CI.
# Seeds: the kept, minimised corpus Testing/Fuzz/corpus/TARGET (provenance
# in its README.md), generated ones (MakeFuzzSeeds) and the project's own
# samples in Data/ and Testing/Data/ (licences in Data/SOURCES.md). A crash
# leaves its input as build-asan/fuzz/TARGET-crash-* (or -timeout-*,
# -oom-*, -leak-*) and fails the script.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--coverage" ]; then
  shift
  exec bash scripts/fuzz-coverage.sh "$@"
fi
seconds="${1:-30}"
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
  # -rss_limit_mb / -timeout: an input needing > 2 GB or > 20 s is a finding
  # (the timeout is wall-clock: URBANLENS_FUZZ_TIMEOUT raises it on a busy machine).
  # -artifact_prefix: FuzzCommandLine works in its scratch folder.
  if ! (cd "$work" && ${URBANLENS_FUZZ_NICE:+nice -n "$URBANLENS_FUZZ_NICE"} "$bin/$t" \
        -max_total_time="$seconds" -timeout="${URBANLENS_FUZZ_TIMEOUT:-20}" -rss_limit_mb=2048 \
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
