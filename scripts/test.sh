#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/test.sh (npm test, .ci/run): every suite, in order, failing on the first failure.
#
#   native    Release build in build/, Catch2 suite through ctest
#   asan      ASan + UBSan (+ LeakSanitizer) Debug -O1 build in build-asan/, same suite
#   consumer  cmake --install build, then tests/consumer built against the install prefix
#   fuzz      scripts/fuzz.sh: the libFuzzer targets of tests/fuzz (clang++-19, ASan + UBSan)
#             built in build-fuzz/; replays tests/fuzz/corpus/ (fails on any finding), then
#             explores INBETWEEN_FUZZ_SECONDS (12 here, scripts/fuzz.sh's own default 20) each, two at a time, its findings
#             reported as warnings (moderate numbers unless INBETWEEN_FUZZ_NUMBERS=full); one
#             target longer: `scripts/fuzz.sh curves 600` (tests/fuzz/README.md)
#   wasm      scripts/build-wasm.sh (CMake, wasm/CMakeLists.txt) -> dist/inbetween.mjs, .wasm, the eases'
#             and the threaded modules (dist/inbetween-easing.*, dist/inbetween-threads.*), dist/js/
#   types     tsc --noEmit --strict over the hand-written .d.ts and tests/types; the size
#             rules of scripts/code-size.mjs
#   node      node --test tests/node/
#   browser   node --test tests/browser/ (playwright-core + /usr/bin/chromium)
#   pack      npm pack, install the tarball into an empty project, import it as a user;
#             bundle it with esbuild and vite, run those, a worker and an import-map page in Chromium
#
# Local iteration: INBETWEEN_SKIP_<STAGE>=1 skips a stage (e.g. INBETWEEN_SKIP_ASAN=1,
# INBETWEEN_SKIP_BROWSER=1). By default everything runs; skipped stages show in the summary.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$INBETWEEN_ROOT"

JOBS="${INBETWEEN_JOBS:-2}"
TMP_ROOT="$(mktemp -d "${TMPDIR:-/tmp}/inbetween-test.XXXXXX")"
SUMMARY=()
CURRENT=""
T_START=$SECONDS

finish() {
  local rc=$?
  rm -rf "$TMP_ROOT"
  banner "summary"
  local line
  for line in "${SUMMARY[@]}"; do say "  $line"; done
  if [ $rc -ne 0 ]; then
    say "  ${CURRENT:-setup}: FAILED (exit $rc)"
    say "test.sh: FAILED in stage '${CURRENT:-setup}' after $((SECONDS - T_START))s"
  else
    say "test.sh: all suites passed in $((SECONDS - T_START))s"
  fi
  exit $rc
}
trap finish EXIT

# stage NAME FUNCTION: runs FUNCTION under set -e (a failing command ends the whole run).
stage() {
  local name="$1" fn="$2" var
  var="INBETWEEN_SKIP_$(printf '%s' "$name" | tr '[:lower:]' '[:upper:]')"
  if [ "${!var:-0}" = 1 ]; then
    SUMMARY+=("$name: SKIPPED ($var=1)")
    return 0
  fi
  banner "$name"
  CURRENT="$name"
  local t0=$SECONDS
  "$fn"
  SUMMARY+=("$name: ok ($((SECONDS - t0))s)")
  CURRENT=""
}

# Node's test runner exits 0 on a folder with no test files: refuse that here.
require_tests() {
  local dir="$1" n
  [ -d "$dir" ] || die "$dir does not exist"
  n="$(find "$dir" -type f \( -name '*.test.*js' -o -name '*-test.*js' -o -name '*_test.*js' \
        -o -name 'test-*.*js' \) | wc -l)"
  [ "$n" -gt 0 ] || die "$dir holds no test files (*.test.mjs / *.test.js)"
}

# ---- stages ----------------------------------------------------------------------------

native() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DINBETWEEN_SANITIZE=OFF
  cmake --build build -j"$JOBS"
  ctest --test-dir build --output-on-failure -j"$JOBS"
}

asan() {
  # Make sure LeakSanitizer really reports leaks here (it cannot run under ptrace, e.g. in
  # some containers): a canary that leaks on purpose must be caught.
  local dir="$TMP_ROOT/lsan" leaks=1
  mkdir -p "$dir"
  printf '#include <cstdlib>\nint main() { void* volatile p = std::malloc(64); p = nullptr; return 0; }\n' \
    > "$dir/leak.cpp"
  g++ -fsanitize=address -g "$dir/leak.cpp" -o "$dir/leak"
  if ASAN_OPTIONS=detect_leaks=1 "$dir/leak" > "$dir/out" 2>&1 \
     || ! grep -q 'LeakSanitizer: detected memory leaks' "$dir/out"; then
    warn "LeakSanitizer does not work in this environment: leak checks are OFF for this run"
    leaks=0
  fi
  # Every report is fatal: ASan aborts at the first error, UBSan is built with
  # -fno-sanitize-recover=all (CMakeLists.txt) and halts too.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=$leaks:abort_on_error=0:print_stacktrace=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  export LSAN_OPTIONS="print_suppressions=0"
  # Debug for assertions, -O1 so the suite runs in reasonable time under ASan.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g -O1" \
    -DINBETWEEN_SANITIZE=ON -DINBETWEEN_BUILD_BENCH=OFF
  cmake --build build-asan -j"$JOBS"
  ctest --test-dir build-asan --output-on-failure -j"$JOBS"
  [ $leaks = 1 ] || SUMMARY+=("asan: WARNING LeakSanitizer unavailable, leaks not checked")
}

consumer() {
  # Needs the Release build from the native stage.
  [ -f build/CMakeCache.txt ] || die "build/ is not configured: run the native stage first"
  local prefix="$TMP_ROOT/prefix" cbuild="$TMP_ROOT/consumer-build"
  cmake --install build --prefix "$prefix"
  cmake -S tests/consumer -B "$cbuild" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_BUILD_TYPE=Release
  # It must have found the installed package, not the source or build tree.
  grep -q "^inbetween_DIR:PATH=$prefix/" "$cbuild/CMakeCache.txt" \
    || die "consumer did not find inbetween under $prefix"
  cmake --build "$cbuild" -j"$JOBS"
  "$cbuild/consumer"
}

fuzz() {
  # Moderate numbers by default (magnitudes in [1e-12, 1e6]): coordinates near the double
  # range overflow in topics that have no coordinate limit yet; INBETWEEN_FUZZ_NUMBERS=full
  # fuzzes them too.
  # The replay of tests/fuzz/corpus/ gates; exploration findings are reported (advisory):
  # exploration is not repeatable, so it must not fail a change at random (scripts/fuzz.sh).
  # 12 s of exploration per target (13 targets, two at a time: ~80 s) keeps the whole run
  # within its 20-minute budget; longer campaigns are scripts/fuzz.sh's (tests/fuzz/README.md).
  INBETWEEN_FUZZ_NUMBERS="${INBETWEEN_FUZZ_NUMBERS:-moderate}" \
    INBETWEEN_FUZZ_SECONDS="${INBETWEEN_FUZZ_SECONDS:-12}" \
    INBETWEEN_FUZZ_EXPLORE="${INBETWEEN_FUZZ_EXPLORE:-advisory}" bash scripts/fuzz.sh
  if [ -s build-fuzz/advisory.txt ]; then
    SUMMARY+=("fuzz: WARNING exploration findings in $(tr '\n' ' ' < build-fuzz/advisory.txt)(build-fuzz/artifacts/)")
  fi
}

wasm() {
  [ -f scripts/build-wasm.sh ] || die "scripts/build-wasm.sh is missing"
  bash scripts/build-wasm.sh
  local f
  for f in dist/inbetween.mjs dist/inbetween.wasm dist/inbetween-easing.mjs dist/inbetween-easing.wasm \
           dist/inbetween-threads.mjs dist/inbetween-threads.wasm dist/inbetween-threads.worker.js \
           dist/js/index.js dist/js/worker.js dist/js/easing.js; do
    [ -s "$f" ] || die "scripts/build-wasm.sh did not produce $f"
  done
}

types() {
  local tsc=node_modules/.bin/tsc  # not npx: npx would fetch an unrelated 'tsc' package
  [ -x "$tsc" ] || die "$tsc is missing (npm install did not run?)"
  if [ -f tests/types/tsconfig.json ]; then
    "$tsc" -p tests/types/tsconfig.json --noEmit --strict
  else
    shopt -s nullglob
    local files=(wasm/js/*.d.ts tests/types/*.ts)
    shopt -u nullglob
    compgen -G 'wasm/js/*.d.ts' >/dev/null || die "no .d.ts files in wasm/js/"
    compgen -G 'tests/types/*.ts' >/dev/null || die "no type tests in tests/types/"
    "$tsc" --noEmit --strict --module nodenext --moduleResolution nodenext --target es2022 \
      "${files[@]}"
  fi
  # The size rules: no file over 700 lines, no function over 120 without a reason.
  node scripts/code-size.mjs
}

node_suite() {
  require_tests tests/node
  node --test tests/node/
}

browser() {
  require_tests tests/browser
  node --test tests/browser/
}

# Install the packed tarball into an empty project and use it exactly as a user would.
pack() {
  local dir="$TMP_ROOT/pack" app="$TMP_ROOT/app" tarball
  mkdir -p "$dir" "$app"
  npm pack --pack-destination "$dir" --loglevel=error >/dev/null
  tarball="$(ls "$dir"/*.tgz)"
  # List once into a file: `tar | grep -q` would fail under pipefail (SIGPIPE to tar).
  tar -tzf "$tarball" | sort > "$dir/contents"
  say "packed $(basename "$tarball"):"
  sed 's/^/  /' "$dir/contents"

  # Exactly what a user needs: the JS layer (bundled: the entry point; and its sources), its
  # types, the glue, the .wasm, docs.
  local f
  for f in package/package.json package/README.md package/dist/inbetween.mjs \
           package/dist/inbetween.wasm package/dist/js/index.js package/dist/js/worker.js \
           package/dist/inbetween-easing.mjs package/dist/inbetween-easing.wasm package/dist/js/easing.js \
           package/dist/inbetween-threads.mjs package/dist/inbetween-threads.wasm package/dist/inbetween-threads.worker.js \
           package/wasm/js/index.js package/wasm/js/index.d.ts package/wasm/js/easing-entry.d.ts; do
    grep -qx "$f" "$dir/contents" || die "tarball lacks $f"
  done
  local extra
  extra="$(grep -Ev '^package/(package\.json|README\.md|LICENSE[^/]*|dist/inbetween(-easing|-threads)?\.(mjs|wasm)|dist/inbetween-threads\.worker\.js|dist/js/(index|worker|easing)\.js|wasm/js/.+)$' "$dir/contents" || true)"
  [ -z "$extra" ] || die "tarball holds files a user does not need: $extra"
  # What a user downloads (goals: wasm <= 600 KB raw, 200 KB gzip; glue + JS <= 40 KB gzip).
  node scripts/sizes.mjs
  say "tarball: $(( $(stat -c %s "$tarball") / 1000 )) KB"

  printf '{ "name": "inbetween-smoke", "version": "1.0.0", "private": true, "type": "module" }\n' \
    > "$app/package.json"
  # The package has no runtime dependencies, so this reads nothing but the tarball.
  (cd "$app" && npm install --no-audit --no-fund --loglevel=error "$tarball")
  cat > "$app/smoke.mjs" <<'JS'
import assert from 'node:assert/strict';
import { load } from 'inbetween';

const ib = await load();
const keys = [[0, 0], [1, 2], [3, 1], [4, 4]];
const c = ib.catmullRom(keys);
const p = c.point(1);
assert.ok(Math.abs(p[0] - 1) < 1e-9 && Math.abs(p[1] - 2) < 1e-9, `point(1) = ${p}`);
const us = [0, 0.5, 1, 1.5, 2, 2.5, 3];
const pts = c.points(us);
assert.ok(pts instanceof Float64Array, 'points() returns a Float64Array');
assert.equal(pts.length, us.length * 2);
assert.ok(Math.abs(pts[4] - 1) < 1e-9 && Math.abs(pts[5] - 2) < 1e-9, 'points() at u = 1');
c.dispose();
// The subpath: the eases with their own, smaller module; the same numbers as the full package.
const { load: loadEasing } = await import('inbetween/easing');
const eases = await loadEasing();
const full = ib.cubicBezierEase(0.25, 0.1, 0.25, 1), own = eases.cubicBezierEase(0.25, 0.1, 0.25, 1);
assert.deepEqual(Array.from(own.sample(us.map((u) => u / 3))), Array.from(full.sample(us.map((u) => u / 3))));
full.dispose();
own.dispose();
console.log('pack smoke: ok');
JS
  (cd "$app" && node smoke.mjs)
  # load({ threads: 2 }) from the tarball: the threaded module and its worker script are there,
  # its pthreads start in worker_threads, and Node exits by itself when the script ends (the
  # pthreads are unref()'d; `timeout` turns a hang into a failure).
  cat > "$app/threads.mjs" <<'JS'
import assert from 'node:assert/strict';
import { load } from 'inbetween';

const [one, two] = await Promise.all([load({ threads: 1 }), load({ threads: 2 })]);
await two.threadsStarted();
assert.equal(two.threads, 2);
const vertices = new Float64Array(3 * 100000).map((_, i) => (i % 101) / 101);
const deform = (ib) => { const l = ib.lattice(); l.setControlPoint(1, 1, 1, [0.6, 0.5, 0.4]); const r = l.deform(vertices); l.dispose(); return r; };
assert.deepEqual(deform(two), deform(one), 'threads 2 gives the bytes of threads 1');
console.log('pack threads: ok');
JS
  (cd "$app" && timeout 60 node threads.mjs)
  # The same package bundled by esbuild and vite, loaded in a Web Worker, from a plain page
  # with an import map, each run in Chromium (tests/pack/apps.mjs; budget ~2 min).
  node tests/pack/apps.mjs "$app"
}

# ---- run -------------------------------------------------------------------------------

banner "setup"
bash scripts/setup.sh
stage native   native
stage asan     asan
stage consumer consumer
stage fuzz     fuzz
stage wasm     wasm
stage types    types
stage node     node_suite
stage browser  browser
stage pack     pack
