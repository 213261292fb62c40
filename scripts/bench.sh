#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# npm run bench: builds the native benchmarks (Release, build/) and the WASM package, then runs
# every topic: its native bench, then its Node bench, which prints its table (bench/README.md).
#   bash scripts/bench.sh [--quick] [TOPIC...]
#     --quick   shorter timing budgets (a smoke run)
#     TOPIC     only these topics (names of bench/node/topics/*.mjs, e.g. easing arclength)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

QUICK=()
TOPICS=()
for a in "$@"; do
  case "$a" in
    --quick) QUICK=(--quick) ;;
    -*) echo "usage: bash scripts/bench.sh [--quick] [TOPIC...]" >&2; exit 2 ;;
    *)
      [ -f "bench/node/topics/$a.mjs" ] || { echo "bench: no topic '$a' (bench/node/topics/$a.mjs)" >&2; exit 2; }
      TOPICS+=("bench/node/topics/$a.mjs") ;;
  esac
done
[ ${#TOPICS[@]} -gt 0 ] || TOPICS=(bench/node/topics/*.mjs)

# The bench wants an optimised, uninstrumented build. build/ is shared with other scripts:
# use it when it is (or can become) a plain Release build; otherwise (another build type,
# sanitizers, or a configure that fails, e.g. on the test suite) a private build-bench/
# with the tests off.
BUILD=build
if [ -f build/CMakeCache.txt ]; then
  if ! grep -q '^CMAKE_BUILD_TYPE:STRING=Release$' build/CMakeCache.txt ||
     grep -q '^INBETWEEN_SANITIZE:BOOL=ON$' build/CMakeCache.txt; then
    BUILD=build-bench
  fi
fi
configure() {
  if [ "$1" = build ]; then
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DINBETWEEN_BUILD_BENCH=ON
  else
    cmake -S . -B "$1" -DCMAKE_BUILD_TYPE=Release -DINBETWEEN_BUILD_BENCH=ON -DINBETWEEN_BUILD_TESTS=OFF
  fi
}
mkdir -p build
if [ "$BUILD" = build ] && ! configure build >build/.bench-configure.log 2>&1; then
  echo "bench: configuring build/ failed (see build/.bench-configure.log); using build-bench/" >&2
  BUILD=build-bench
fi
[ "$BUILD" = build ] || configure "$BUILD" >/dev/null
echo "== native build ($BUILD, Release, target inbetween_benches)" >&2
cmake --build "$BUILD" --target inbetween_benches -j2 >&2

echo "== wasm build" >&2
bash scripts/build-wasm.sh >&2

for p in bezier-js three bezier-easing d3-ease gl-matrix; do
  [ -d "node_modules/$p" ] || { npm install --no-audit --no-fund >&2; break; }
done

mkdir -p build/bench
# One section per topic: bench/native/topics/NAME.cpp (optional) writes build/bench/NAME.jsonl,
# bench/node/topics/NAME.mjs reads it and prints its table with its peers.
for js in "${TOPICS[@]}"; do
  [ -f "$js" ] || continue
  name=$(basename "$js" .mjs)
  echo "== $name" >&2
  nativeArgs=()
  if [ -x "$BUILD/inbetween_bench_$name" ]; then
    "$BUILD/inbetween_bench_$name" --out "build/bench/$name.jsonl" "${QUICK[@]}"
    nativeArgs=(--native "build/bench/$name.jsonl")
  fi
  echo
  node "$js" "${nativeArgs[@]}" --json "build/bench/$name.json" "${QUICK[@]}"
done
