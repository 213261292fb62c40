#!/usr/bin/env bash
# scripts/fuzz.sh: build the libFuzzer targets of tests/fuzz and run them for a bounded time.
#
#   scripts/fuzz.sh                  every target, INBETWEEN_FUZZ_SECONDS (default 20) each,
#                                    INBETWEEN_FUZZ_JOBS (default 2) at a time
#   scripts/fuzz.sh curves 600       one target (or several) for 600 s each
#   scripts/fuzz.sh --list           the target names
#
# Build: build-fuzz/ (clang++-19, ASan + UBSan + libFuzzer; tests/fuzz/CMakeLists.txt).
# Corpora: each target reads the seeds in tests/fuzz/corpus/NAME/ and writes what it finds to
# build-fuzz/corpus/NAME/ (kept between local runs, never committed). A finding (crash,
# sanitizer report, other exception than InvalidArgument, failed check, timeout of one
# input, too much memory) fails the run and leaves the input at build-fuzz/artifacts/NAME-*;
# replay it with `build-fuzz/fuzz_NAME build-fuzz/artifacts/NAME-crash-...`.
# INBETWEEN_FUZZ_NUMBERS=moderate keeps numbers to magnitudes in [1e-12, 1e6] (tests/fuzz/fuzz.hpp).
#
# Two phases per target:
#   replay   every input of tests/fuzz/corpus/NAME/ once (the seeds and every past finding):
#            deterministic, and a failure always fails the run.
#   explore  libFuzzer mutating from there for the time budget. Its path depends on timing and
#            on addresses (ASLR), so two runs never see the same inputs. A finding fails the
#            run, except with INBETWEEN_FUZZ_EXPLORE=advisory (npm test sets it): then it is
#            printed, its input kept, and listed in build-fuzz/advisory.txt, so a random
#            discovery is reported without turning CI red on a change that did not cause it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$INBETWEEN_ROOT"

CXX_FUZZ="${INBETWEEN_FUZZ_CXX:-clang++-19}"
BUILD=build-fuzz
SECONDS_EACH="${INBETWEEN_FUZZ_SECONDS:-20}"
PARALLEL="${INBETWEEN_FUZZ_JOBS:-2}"

all_targets() {
  local f
  for f in tests/fuzz/fuzz_*.cpp; do f="${f##*/fuzz_}"; printf '%s\n' "${f%.cpp}"; done
}

if [ "${1:-}" = --list ]; then all_targets; exit 0; fi

targets=()
if [ $# -ge 1 ]; then
  targets=("$1")
  [ $# -ge 2 ] && SECONDS_EACH="$2"
  [ -f "tests/fuzz/fuzz_$1.cpp" ] || die "no fuzz target '$1' (scripts/fuzz.sh --list)"
else
  mapfile -t targets < <(all_targets)
fi

command -v "$CXX_FUZZ" >/dev/null 2>&1 || die "$CXX_FUZZ is missing (apt-get install clang-19 libfuzzer-19-dev)"
cmake -S tests/fuzz -B "$BUILD" -DCMAKE_CXX_COMPILER="$CXX_FUZZ" >/dev/null
mkdir -p "$BUILD"
build_targets=()
for t in "${targets[@]}"; do build_targets+=(--target "fuzz_$t"); done
t0=$SECONDS
cmake --build "$BUILD" -j"${INBETWEEN_JOBS:-2}" "${build_targets[@]}" > "$BUILD/build.log" 2>&1 \
  || { cat "$BUILD/build.log"; die "the fuzz targets did not build"; }
say "fuzz: built in $((SECONDS - t0))s"

mkdir -p "$BUILD/artifacts" "$BUILD/logs"
EXPLORE="${INBETWEEN_FUZZ_EXPLORE:-gate}"
case "$EXPLORE" in gate|advisory) ;; *) die "INBETWEEN_FUZZ_EXPLORE must be gate or advisory, not '$EXPLORE'";; esac
rm -f "$BUILD/advisory.txt"
# Leaks are findings where LeakSanitizer works (not under ptrace); test.sh's asan stage
# checks that, here libFuzzer's own check decides.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:detect_stack_use_after_return=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"

# Phase 1: replay the checked-in corpus, one process per target (-runs=0: load, run, stop).
say "fuzz: replaying tests/fuzz/corpus/ (${#targets[@]} target(s))"
replay_failed=()
for t in "${targets[@]}"; do
  seeds="tests/fuzz/corpus/$t"
  [ -d "$seeds" ] || continue
  if ! "$BUILD/fuzz_$t" -runs=0 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
      -artifact_prefix="$BUILD/artifacts/$t-replay-" "$seeds" > "$BUILD/logs/$t-replay.log" 2>&1; then
    say "  $t: FAILED on a checked-in input, log $BUILD/logs/$t-replay.log:"
    grep -aE 'FUZZ FINDING|ERROR: |SUMMARY: |runtime error|Test unit written' "$BUILD/logs/$t-replay.log" | head -8 | sed 's/^/    /'
    replay_failed+=("$t")
  fi
done
[ ${#replay_failed[@]} -eq 0 ] || die "fuzz: checked-in inputs fail in: ${replay_failed[*]}"
say "  every checked-in input passes ($(find tests/fuzz/corpus -type f | wc -l) files)"

run_one() {
  local t="$1" corpus="$BUILD/corpus/$1" seeds="tests/fuzz/corpus/$1"
  mkdir -p "$corpus" "$seeds"
  # -timeout: one input may take 10 s at most; memory: 2 GB in all, 512 MB per allocation.
  # -seed (INBETWEEN_FUZZ_SEED, default 1): the mutation seed; it does not make a run repeatable
  # (see the header), but a different seed explores differently.
  "$BUILD/fuzz_$t" "$corpus" "$seeds" -seed="${INBETWEEN_FUZZ_SEED:-1}" -max_total_time="$SECONDS_EACH" -timeout=10 \
    -rss_limit_mb=2048 -malloc_limit_mb=512 -max_len=4096 -print_final_stats=1 \
    -artifact_prefix="$BUILD/artifacts/$t-" > "$BUILD/logs/$t.log" 2>&1
}

say "fuzz: exploring, ${#targets[@]} target(s), ${SECONDS_EACH}s each, $PARALLEL at a time ($EXPLORE)"
failed=()
declare -A running=()  # pid -> target
report() {  # target, exit code
  local t="$1" rc="$2" runs
  runs="$(grep -ao 'stat::number_of_executed_units: *[0-9]*' "$BUILD/logs/$t.log" | grep -o '[0-9]*$' | tail -1 || echo '?')"
  if [ "$rc" -eq 0 ]; then
    say "  $t: ok ($runs inputs, corpus $(find "$BUILD/corpus/$t" -type f | wc -l) files)"
  else
    say "  $t: FINDING (exit $rc), log $BUILD/logs/$t.log:"
    grep -aE 'FUZZ FINDING|ERROR: |SUMMARY: |runtime error|Test unit written' "$BUILD/logs/$t.log" | head -8 | sed 's/^/    /'
    failed+=("$t")
  fi
}
wait_one() {
  local pid rc=0
  wait -n -p pid "${!running[@]}" || rc=$?
  report "${running[$pid]}" "$rc"
  unset "running[$pid]"
}
for t in "${targets[@]}"; do
  [ ${#running[@]} -ge "$PARALLEL" ] && wait_one
  run_one "$t" &
  running[$!]="$t"
done
while [ ${#running[@]} -gt 0 ]; do wait_one; done

[ ${#failed[@]} -eq 0 ] && exit 0
if [ "$EXPLORE" = advisory ]; then
  printf '%s\n' "${failed[@]}" > "$BUILD/advisory.txt"
  say "fuzz: exploration findings (advisory) in: ${failed[*]}: inputs in $BUILD/artifacts/;"
  say "      fix, then add each input to tests/fuzz/corpus/NAME/ so the replay guards it"
  exit 0
fi
die "fuzz findings in: ${failed[*]} (inputs in $BUILD/artifacts/)"
