// SPDX-License-Identifier: MIT
// bench/node/topics/smoothing.mjs: Gaussian smoothing (EQ 63) of 1M samples: native (from
// bench/native/topics/smoothing.cpp's JSON lines), the WASM package, and a plain JS loop
// applying the same kernel (the same truncated-Gaussian step weights, taken once from
// ib.smoothingWeights, with the clamp edge rule as index clamping, which is exactly what
// 'clamp' means for uniform samples). The plain loop writes into a reused array, so its
// like-for-like WASM peer is the call with `out`; the row without `out` adds allocating (and
// first touching) a fresh 8 MB result per call.
//
//   node bench/node/topics/smoothing.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]

import { load } from 'inbetween';
import { option, quick, settle, per, readNative, createTable, mulberry32, finish } from '../common.mjs';

const SAMPLES = 1000000;
const WIDTH = 8; // half-width: sigma = 8/3 samples, 17 taps
const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();

// The data set of the native bench: a slow sine plus uniform noise, and jittered times.
const rng = mulberry32(5969);
const signal = new Float64Array(SAMPLES), times = new Float64Array(SAMPLES);
{
  let t = 0;
  for (let i = 0; i < SAMPLES; i++) {
    signal[i] = Math.sin(i * 1e-3) + (rng() - 0.5);
    times[i] = t;
    t += 0.5 + rng();
  }
}
const sum = (a) => { let s = 0; for (let i = 0; i < a.length; i++) s += a[i]; return s; };
let sink = 0;

// Plain JS: out[i] = sum_t w[t] f[clamp(i + t - K)], interior without the clamp.
const { weights } = ib.smoothingWeights(SAMPLES, SAMPLES >> 1, { kernel: 'gaussian', width: WIDTH });
const taps = Float64Array.from(weights), K = (taps.length - 1) >> 1;
function plainGaussian(f, out) {
  const n = f.length, T = taps.length;
  for (let i = 0; i < n; i++) {
    let acc = 0;
    if (i >= K && i + K < n) {
      const base = i - K;
      for (let t = 0; t < T; t++) acc += taps[t] * f[base + t];
    } else {
      for (let t = 0; t < T; t++) {
        const j = Math.min(n - 1, Math.max(0, i + t - K));
        acc += taps[t] * f[j];
      }
    }
    out[i] = acc;
  }
  return out;
}

const results = {};
const unit = SAMPLES * 1e-9; // seconds per ns/sample
{
  let out;
  results.wasm = per(settle(() => { out = ib.smoothConvolve(signal, { dim: 1, kernel: 'gaussian', width: WIDTH }); sink += out[7]; }), unit);
  results.wasm.checksum = sum(out);
  const buf = new Float64Array(SAMPLES);
  results.wasmOut = per(settle(() => { ib.smoothConvolve(signal, { dim: 1, kernel: 'gaussian', width: WIDTH }, buf); sink += buf[7]; }), unit);
  results.wasmOut.checksum = sum(buf);
  results.js = per(settle(() => { plainGaussian(signal, buf); sink += buf[7]; }), unit);
  results.js.checksum = sum(buf);
  results.wasmTimes = per(settle(() => {
    out = ib.smoothConvolve(signal, { dim: 1, kernel: 'gaussian', width: WIDTH, times });
    sink += out[7];
  }, { budget: quick ? 1 : 3 }), unit);
  results.wasmTimes.checksum = sum(out);
}

const nU = native['smoothing:uniform'], nT = native['smoothing:times'];
const { lines, say, head, row, target, printTargets } = createTable();
say(`Smoothing: Gaussian (EQ 63) of ${SAMPLES / 1e6}M samples, width ${WIDTH} (sigma ${(WIDTH / 3).toFixed(2)}, ${taps.length} taps); Node ${process.version}${quick ? ' (quick)' : ''}`);
head('ns/sample');
row('uniform: native (C++)', nU);
row('uniform: WASM, into options.out', results.wasmOut, nU, 'native');
row('uniform: WASM, fresh result array', results.wasm, nU, 'native');
row('uniform: plain JS, same weights', results.js, results.wasmOut, 'WASM out');
row('non-uniform times: native', nT);
row('non-uniform times: WASM', results.wasmTimes, nT, 'native');
const agree = (a, b) => a !== undefined && b !== undefined && Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));
target('WASM result = native (checksum)', 'rel 1e-9', nU ? `${results.wasm.checksum} vs ${nU.checksum}` : '', agree(results.wasm.checksum, nU?.checksum));
target('plain JS result = WASM (checksum)', 'rel 1e-9', `${results.js.checksum} vs ${results.wasm.checksum}`, agree(results.js.checksum, results.wasm.checksum));
target('non-uniform: WASM = native (checksum)', 'rel 1e-9', nT ? `${results.wasmTimes.checksum} vs ${nT.checksum}` : '', agree(results.wasmTimes.checksum, nT?.checksum));
finish({ lines, say, printTargets }, { jsonOut, native, results, sink });
