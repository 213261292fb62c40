#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/start.sh (npm start): set up, rebuild the WASM module if its sources changed, serve
# the playground on 127.0.0.1 (PORT, default 8080). It says what it is doing: the first build
# takes minutes (emcc compiles every core file), so a line every 20 s tells that it is still
# at work, and the build's own [NN%] lines show how far it is.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$INBETWEEN_ROOT"

say "npm start: checking the toolchain and node_modules ..."
bash scripts/setup.sh
if [ -f dist/inbetween.mjs ]; then
  say "npm start: rebuilding what changed in the WebAssembly module (dist/) ..."
else
  say "npm start: first build of the WebAssembly module (dist/): a few minutes on 2 cores ..."
fi
start=$SECONDS
bash scripts/build-wasm.sh &  # CMake rebuilds only what changed
build=$!
trap 'kill "$build" 2>/dev/null' INT TERM
while kill -0 "$build" 2>/dev/null; do
  for _ in $(seq 20); do
    kill -0 "$build" 2>/dev/null || break
    sleep 1
  done
  kill -0 "$build" 2>/dev/null && say "npm start: ... still building ($((SECONDS - start)) s)"
done
wait "$build"
trap - INT TERM
say "npm start: WebAssembly module ready ($((SECONDS - start)) s); starting the server ..."
exec node scripts/serve.mjs
