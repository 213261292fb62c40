#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/start.sh (npm start): set up, rebuild the WASM module if its sources changed, serve
# the playground on 127.0.0.1 (PORT, default 8080).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
cd "$INBETWEEN_ROOT"

bash scripts/setup.sh
bash scripts/build-wasm.sh  # CMake rebuilds only what changed
exec node scripts/serve.mjs
