// SPDX-License-Identifier: MIT
// bench/node/topics/shapes.mjs: key-frame shape interpolation against flubber 0.4.2.
//
// Ring A is a wobbly blob of n vertices, ring B a five-lobed star of 3n/4 vertices, offset
// (the data set of bench/native/topics/shapes.cpp), n = 100, 1 000, 10 000. Set-up: ours
// `ib.shapeInterpolator([A, B], { closed: true })` (arc-length association over the union of
// breakpoints, FFT search of the start and direction) against `flubber.interpolate(A, B,
// { string: false, maxSegmentLength: false })` (adds points to the shorter ring, then tries
// every start offset: O(n^2); no extra points for long segments, so both see the same
// vertices). Per frame: ours `si.at(t, out)` (N = the union's vertex count, about 1.75 n)
// and `si.at(t)` (a fresh array), flubber's `interpolator(t)` (n points as [x, y] arrays).
//
//   node bench/node/topics/shapes.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';

import { load } from 'inbetween';
import flubber from 'flubber';
import { option, quick, settle, per, readNative, createTable } from '../common.mjs';

const SIZES = [100, 1000, 10000];
const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();

const blob = (n) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n, r = 100 * (1 + 0.3 * Math.cos(3 * a) + 0.15 * Math.sin(5 * a));
  return [r * Math.cos(a), r * Math.sin(a)];
});
const star = (n) => Array.from({ length: n }, (_, i) => {
  const a = 0.7 + (2 * Math.PI * i) / n, r = 80 * (1 + 0.35 * Math.cos(5 * a));
  return [250 + r * Math.cos(a), 40 + r * Math.sin(a)];
});

let sink = 0;
const results = {};
const { lines, say, head, row, target, printTargets } = createTable();
say(`Shapes: shape interpolation of ring A (n vertices) and ring B (3n/4), ours (WASM) vs flubber 0.4.2; Node ${process.version}${quick ? ' (quick)' : ''}`);

for (const n of SIZES) {
  const A = blob(n), B = star((n * 3) >> 2);
  const budget = quick ? (n >= 10000 ? 2 : 0.5) : (n >= 10000 ? 8 : 3);
  const r = (results[n] = {});
  let N = 0;
  r.setup = per(settle(() => {
    const si = ib.shapeInterpolator([A, B], { closed: true });
    N = si.vertexCount;
    si.dispose();
  }, { budget }), 1e-3);
  r.associate = per(settle(() => { sink += ib.associateShapes([A, B], { closed: true }).count; }, { budget }), 1e-3);
  const flubberOpts = { string: false, maxSegmentLength: false };
  r.flubberSetup = per(settle(() => { sink += flubber.interpolate(A, B, flubberOpts)(0.5).length; }, { budget, minRuns: 3, extra: 3 }), 1e-3);
  // Per frame, 100 frames per timed run.
  const si = ib.shapeInterpolator([A, B], { closed: true });
  const out = new Float64Array(2 * si.vertexCount);
  const FR = n >= 10000 ? 20 : 100;
  r.frameOut = per(settle(() => { for (let f = 0; f < FR; f++) { si.at(f / FR, out); sink += out[3]; } }, { budget }), 1e-6 * FR);
  r.frameNew = per(settle(() => { for (let f = 0; f < FR; f++) sink += si.at(f / FR)[3]; }, { budget }), 1e-6 * FR);
  si.dispose();
  const fi = flubber.interpolate(A, B, flubberOpts);
  r.flubberFrame = per(settle(() => { for (let f = 0; f < FR; f++) sink += fi(f / FR)[1][0]; }, { budget }), 1e-6 * FR);
  r.vertices = N;
  r.flubberVertices = fi(0).length;

  say('');
  say(`n = ${n} (B ${(n * 3) >> 2}): ours ${N} common vertices (every original kept), flubber ${r.flubberVertices}`);
  head('set-up ms');
  const nS = native[`shapes:setup:${n}`];
  row('native ShapeInterpolator', nS);
  row('WASM ib.shapeInterpolator', r.setup, nS, 'native');
  row('WASM ib.associateShapes (+copy out)', r.associate, r.setup, 'interp');
  row('flubber.interpolate', r.flubberSetup, r.setup, 'WASM');
  head('frame µs');
  const nF = native[`shapes:frame:${n}`];
  row('native at(t, out)', nF);
  row('WASM si.at(t, out)', r.frameOut, nF, 'native');
  row('WASM si.at(t) (new array)', r.frameNew, r.frameOut, 'out');
  row('flubber interpolator(t)', r.flubberFrame, r.frameOut, 'WASM');
}

say('');
const s10k = results[10000];
const speedup = s10k.flubberSetup.best / s10k.setup.best;
target('10 000-vertex rings: set-up vs flubber', '>= 100x faster', `${speedup.toFixed(0)}x (${s10k.setup.best.toFixed(2)} ms vs ${s10k.flubberSetup.best.toFixed(0)} ms)`, speedup >= 100);
printTargets();
console.log(lines.join('\n'));
if (sink === 42) console.log('');

if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ topic: 'shapes', node: process.version, cpus: os.cpus().length, quick, results, native }, null, 2));
}
