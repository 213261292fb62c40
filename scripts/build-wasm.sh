#!/usr/bin/env bash
# Builds core/src/*.cpp + wasm/bindings/*.cpp into dist/inbetween.mjs (one ES module with the
# WASM inlined, loadable by Node and browsers alike).
#
#   scripts/build-wasm.sh            skip when dist/inbetween.mjs is newer than every source
#   scripts/build-wasm.sh --force    rebuild (objects are still reused when up to date)
#
# Objects go to build-wasm/obj/ and are compiled two at a time by make, which tracks header
# dependencies (-MMD), so a rebuild recompiles only what changed, then links.
set -euo pipefail

cd "$(dirname "$0")/.."
root=$PWD
script=scripts/build-wasm.sh
out=dist/inbetween.mjs
force=0
for arg in "$@"; do
  case $arg in
    --force) force=1 ;;
    *) echo "build-wasm: unknown argument '$arg' (expected --force)" >&2; exit 2 ;;
  esac
done

# Debian's emcc runs its JS optimizer with the system Node, which finds acorn only here.
export NODE_PATH=/usr/share/nodejs

# One build at a time (test and start scripts may call this concurrently): the later caller
# waits, then usually finds the module up to date.
mkdir -p build-wasm
exec 9>build-wasm/.lock
flock 9

if [[ $force == 0 && -f $out ]] &&
   [[ -z $(find core wasm/bindings "$script" -newer "$out" -print -quit) ]]; then
  echo "build-wasm: $out is up to date (use --force to rebuild)"
  exit 0
fi

command -v em++ >/dev/null || { echo "build-wasm: em++ not found (run scripts/setup.sh)" >&2; exit 1; }

# Never -I/usr/include (glibc headers break emcc): a folder holding only a glm link.
mkdir -p build-wasm/include build-wasm/obj dist
ln -sfn /usr/include/glm build-wasm/include/glm

# Compile flags must match on every object; -fwasm-exceptions at compile and link time.
cxxflags="-std=c++17 -O3 -msimd128 -fwasm-exceptions -Wall -Wextra \
-I$root/core/include -isystem $root/build-wasm/include"
# -sENVIRONMENT=web is deliberate: with SINGLE_FILE the module needs no fetch/fs, so the web
# loader also works in Node 20; ENVIRONMENT=node or the default 'web,node' emit __dirname/
# require code that breaks an ES module in Node on emcc 3.1.6. FILESYSTEM=0: the core does no
# I/O. _malloc/_free and HEAPF64 are not needed: the bindings copy through typed arrays.
# stackSave/stackRestore: wasm/js/index.js resets the C stack after a failed call (a JS
# exception unwinding WASM frames does not pop them).
ldflags="-O3 -msimd128 -fwasm-exceptions --bind -sALLOW_MEMORY_GROWTH=1 -sMODULARIZE=1 \
-sEXPORT_ES6=1 -sSINGLE_FILE=1 -sENVIRONMENT=web -sFILESYSTEM=0 -sEXPORT_NAME=createInbetween \
-sEXPORTED_RUNTIME_METHODS=stackSave,stackRestore"

srcs=()
objs=()
for s in core/src/*.cpp wasm/bindings/*.cpp; do
  [[ -f $s ]] || continue
  srcs+=("$s")
  objs+=("build-wasm/obj/$(dirname "$s" | tr / _)_$(basename "${s%.cpp}").o")
done

# A make file: each object depends on its source, the headers it includes (.d files from
# -MMD) and this script (the flags live here); the module depends on the objects.
{
  echo ".SUFFIXES:"
  echo "all: $out"
  for i in "${!srcs[@]}"; do
    s=${srcs[$i]} o=${objs[$i]}
    echo "$o: $s $script"
    # The object is stamped with the time its compile STARTED: a source or header edited while
    # em++ runs is then newer than the object and is compiled again next time (with the
    # finish time, such an edit would look built).
    printf '\t@echo >> build-wasm/.compiled; t0=$$(date +%%s.%%N); em++ %s -MMD -MP -c %s -o %s && touch -d "@$$t0" %s\n' "$cxxflags" "$s" "$o" "$o"
    echo "-include ${o%.o}.d"
  done
  echo "$out: ${objs[*]} $script"
  # Link to a temporary name and rename: readers (tests running meanwhile) never see half a file.
  printf '\tem++ %s %s -o %s.tmp.mjs && mv -f %s.tmp.mjs %s\n' "$ldflags" "${objs[*]}" "${out%.mjs}" "${out%.mjs}" "$out"
} > build-wasm/Makefile

start=$(date +%s%N)
log=build-wasm/build.log
rm -f build-wasm/.compiled
[[ $force == 1 ]] && touch -c "${objs[@]:0:1}"  # --force relinks; objects are reused when up to date
if ! make -j2 -f build-wasm/Makefile >"$log" 2>&1; then
  cat "$log" >&2
  echo "build-wasm: FAILED (log above, also in $log)" >&2
  exit 1
fi
touch "$out"  # newer than every source even when make had nothing to do
compiled=0
[[ -f build-wasm/.compiled ]] && compiled=$(wc -l < build-wasm/.compiled)
rm -f build-wasm/.compiled
ms=$(( ($(date +%s%N) - start) / 1000000 ))
size=$(( $(stat -c %s "$out") / 1024 ))
printf 'build-wasm: compiled %d of %d objects, linked %s (%d KiB) in %d.%01ds\n' \
  "$compiled" "${#objs[@]}" "$out" "$size" $((ms / 1000)) $((ms % 1000 / 100))
