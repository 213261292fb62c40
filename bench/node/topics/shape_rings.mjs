// SPDX-License-Identifier: MIT
// bench/node/topics/shape_rings.mjs: set-up of key shapes of several rings against flubber 0.4.2.
//
// Key A: 10 wobbly blobs of 1 000 vertices each on a 5 x 2 grid, of different sizes; key B: 10
// five-lobed stars of 1 000 vertices each, on the same grid shuffled and moved (fixed seed).
// Equal counts: ours `ib.shapeInterpolator([A, B], { closed: true })` (roles, Hungarian
// assignment of the rings by centre and size, every pair associated with its FFT start
// search) against `flubber.interpolateAll(A, B, { string: false, maxSegmentLength: false })`
// (pairs ring i with ring i, then adds points and tries every start offset per pair: O(n^2)).
// Different counts: 10 rings to one (a 1 000-vertex blob around them all): ours (9 rings
// shrink to points inside the one ring) against `flubber.combine(A, one, { string: false,
// maxSegmentLength: false, single: true })` (triangulates the one ring and cuts it into 10
// pieces of equal area, then pairs each piece with a ring). Set-up only, each side creating
// the interpolator and reading one frame; cold = the first run in the process (WASM baseline
// code / unoptimized JS), settled and best as in every table.
//
//   node bench/node/topics/shape_rings.mjs [--json OUT.json] [--quick]
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';

import { load } from 'inbetween';
import flubber from 'flubber';
import { option, quick, settle, per, createTable, mulberry32 } from '../common.mjs';

const RINGS = 10, N = 1000;
const jsonOut = option('--json');
const ib = await load();
const rnd = mulberry32(19);

const blob = (cx, cy, s, n) => Array.from({ length: n }, (_, i) => {
  const a = (2 * Math.PI * i) / n, r = s * (1 + 0.3 * Math.cos(3 * a) + 0.15 * Math.sin(5 * a));
  return [cx + r * Math.cos(a), cy + r * Math.sin(a)];
});
const star = (cx, cy, s, n) => Array.from({ length: n }, (_, i) => {
  const a = 0.7 + (2 * Math.PI * i) / n, r = s * (1 + 0.35 * Math.cos(5 * a));
  return [cx + r * Math.cos(a), cy + r * Math.sin(a)];
});
const cell = (i) => [100 * (i % 5), 100 * Math.floor(i / 5)];
const A = Array.from({ length: RINGS }, (_, i) => blob(...cell(i), 20 + 2 * i, N));
const order = Array.from({ length: RINGS }, (_, i) => i).sort(() => rnd() - 0.5);
const B = order.map((j, i) => {
  const [x, y] = cell(j);
  return star(x + 10 * rnd(), y + 10 * rnd(), 18 + 2 * i, N);
});
const one = blob(200, 50, 260, N);

let sink = 0;
const results = {};
const { lines, say, head, row, target, printTargets } = createTable();
const load0 = os.loadavg()[0];
say(`Shapes of several rings: set-up of ${RINGS} rings x ${N} vertices, ours (WASM) vs flubber 0.4.2; Node ${process.version}; load avg ${load0.toFixed(2)}${quick ? ' (quick)' : ''}`);
if (load0 > os.cpus().length) say(`WARNING: load average above ${os.cpus().length}: timings are noisy`);

const budget = quick ? 1 : 4;
const flubberOpts = { string: false, maxSegmentLength: false };
const ours = (keys) => () => {
  const si = ib.shapeInterpolator(keys, { closed: true });
  sink += si.at(0.5)[1];
  si.dispose();
};
results.equal = {
  ours: per(settle(ours([A, B]), { budget }), 1e-3),
  flubber: per(settle(() => { sink += flubber.interpolateAll(A, B, flubberOpts)[0](0.5)[0][0]; },
    { budget, minRuns: 3, extra: 3 }), 1e-3),
};
results.fewer = {
  ours: per(settle(ours([A, [one]]), { budget }), 1e-3),
  flubber: per(settle(() => { sink += flubber.combine(A, one, { ...flubberOpts, single: true })(0.5).length; },
    { budget, minRuns: 3, extra: 3 }), 1e-3),
};
{
  const si = ib.shapeInterpolator([A, B], { closed: true });
  results.equal.ringCount = si.ringCount;
  results.equal.vertices = si.vertexCount;
  results.equal.paired = si.tracks.every((t) => t.rings[1] === order.indexOf(t.rings[0]));
  si.dispose();
}

say('');
say(`${RINGS} rings to ${RINGS} (ours: ${results.equal.vertices} vertices, rings paired by the assignment: ${results.equal.paired ? 'yes' : 'NO'}; flubber pairs by index)`);
head('set-up ms');
row('WASM ib.shapeInterpolator', results.equal.ours);
row('flubber.interpolateAll', results.equal.flubber, results.equal.ours, 'WASM');
say('');
say(`${RINGS} rings to 1 (ours: 9 rings shrink to points; flubber cuts the one ring into ${RINGS} pieces)`);
head('set-up ms');
row('WASM ib.shapeInterpolator', results.fewer.ours);
row('flubber.combine (single)', results.fewer.flubber, results.fewer.ours, 'WASM');
say('');

for (const [key, name] of [['equal', 'interpolateAll'], ['fewer', 'combine']]) {
  const r = results[key];
  const warm = r.flubber.best / r.ours.best, cold = r.flubber.cold / r.ours.cold;
  r.warmRatio = warm;
  r.coldRatio = cold;
  target(`set-up vs flubber.${name}, warm`, '>= 50x faster', `${warm.toFixed(1)}x (${r.ours.best.toFixed(2)} ms vs ${r.flubber.best.toFixed(1)} ms)`, warm >= 50);
  target(`set-up vs flubber.${name}, cold`, '>= 50x faster', `${cold.toFixed(1)}x (${r.ours.cold.toFixed(2)} ms vs ${r.flubber.cold.toFixed(1)} ms)`, cold >= 50);
}
printTargets();
console.log(lines.join('\n'));
if (sink === 42) console.log('');

if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ topic: 'shape_rings', node: process.version, cpus: os.cpus().length, loadavg: os.loadavg(), quick, results }, null, 2));
}
