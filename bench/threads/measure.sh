#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The measurement behind docs/threads.md's choice: the same two kernels on 1 and 2 threads,
# (a) WASM pthreads sharing one memory (pthreads_probe.cpp, built here with -pthread) and
# (b) a pool of worker_threads each holding its own package instance (pool_probe.mjs).
# Run it under the heavy lock:  flock /work/coord/heavy.lock bash bench/threads/measure.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
out=build-threads-probe
mkdir -p "$out"
# The probe is a CommonJS Node program (emcc's pthread glue for Node); the package is "type": "module".
echo '{"type":"commonjs"}' > "$out/package.json"
glm=$(dirname "$(dirname "$(find /usr/include /usr/local/include -maxdepth 2 -name glm.hpp -path '*glm/*' | head -1)")")
[ -d "$out/include/glm" ] || { mkdir -p "$out/include"; ln -sfn "$glm/glm" "$out/include/glm"; }
if [ ! -f "$out/probe.js" ] || [ bench/threads/pthreads_probe.cpp -nt "$out/probe.js" ]; then
  NODE_PATH=/usr/share/nodejs em++ -std=c++17 -O3 -msimd128 -fwasm-exceptions -pthread -DNDEBUG \
    -Icore/include -isystem "$out/include" \
    bench/threads/pthreads_probe.cpp core/src/ffd.cpp core/src/ffd_batch.cpp core/src/morph.cpp core/src/morph_feature.cpp core/src/parallel.cpp \
    -sPTHREAD_POOL_SIZE=2 -sINITIAL_MEMORY=268435456 -sENVIRONMENT=node,worker -sEXIT_RUNTIME=1 \
    -o "$out/probe.js"
fi
uptime
echo "# (a) WASM pthreads"
# emcc 3.1.6 fetches the .wasm when fetch exists (Node 18+), which cannot read a file path.
node --no-experimental-fetch "$out/probe.js"
echo "# (b) pool of workers, one instance each"
node bench/threads/pool_probe.mjs
