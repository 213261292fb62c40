#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# npm run build: core/src + wasm/bindings -> dist/inbetween.wasm + dist/inbetween.mjs through
# CMake, and the JS layer wasm/js/*.js -> dist/js/index.js + dist/js/worker.js (the package's
# entry point, scripts/bundle-js.mjs). The flags and emcc workarounds live in
# wasm/CMakeLists.txt. Configured once; after that CMake decides what is out of date (it
# re-configures itself when a CMakeLists.txt or a globbed folder changes).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f build-wasm/CMakeCache.txt ] || emcmake cmake -B build-wasm
cmake --build build-wasm -j2
node scripts/bundle-js.mjs
