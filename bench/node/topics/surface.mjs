// SPDX-License-Identifier: MIT
// bench/node/topics/surface.mjs: paths on a 1M-triangle terrain (Figs. 74-75): native (from
// bench/native/topics/surface.cpp's JSON lines) beside the WASM package, with a Mesh (its
// spatial index built once) and with plain { positions, triangles } (indexed per call: what
// caching saves).
//
//   node bench/node/topics/surface.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
import os from 'node:os';

import { load } from 'inbetween';
import { option, quick, settle, per, readNative, createTable, mulberry32, finish } from '../common.mjs';

const RES = 708; // 2 * 708^2 = 1,002,528 triangles
const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();
const opts = { size: 10, resolution: RES, seed: 5969 };

const results = {};
let sink = 0;
let mesh;
results.terrain = per(settle(() => { mesh?.dispose(); mesh = ib.terrain(opts); }, { budget: quick ? 0.5 : 2, minRuns: 2, extra: 2, maxRuns: 5 }), 1e-3);
const t0 = performance.now();
mesh.prepare();
results.index = { cold: performance.now() - t0, settled: performance.now() - t0, best: performance.now() - t0, runs: 1, isSettled: false };

const row = RES + 1;
const vtx = (i, j) => Array.from(mesh.positions.subarray(3 * (j * row + i), 3 * (j * row + i) + 3));
const pairs = [[vtx(40, 60), vtx(660, 640)], [vtx(690, 30), vtx(25, 700)], [vtx(10, 354), vtx(700, 360)], [vtx(300, 5), vtx(420, 703)]];
let lengths = 0, faces = 0;
results.plane = per(settle(() => {
  lengths = 0;
  faces = 0;
  for (const [a, b] of pairs) {
    const r = ib.surfacePath(mesh, a, b);
    lengths += r.length;
    faces += r.steps;
  }
  sink += lengths;
}), pairs.length * 1e-3);
results.plane.checksum = lengths;
results.plane.faces = faces / pairs.length;

const starts = [];
for (let k = 0; k < 64; k++) starts.push(vtx(20 + (k % 8) * 85, 20 + Math.floor(k / 8) * 85));
let dl = 0, moves = 0;
results.downhill = per(settle(() => {
  dl = 0;
  moves = 0;
  for (const s of starts) {
    const r = ib.downhillPath(mesh, s);
    dl += r.length;
    moves += r.steps;
  }
  sink += dl;
}), starts.length * 1e-6);
results.downhill.checksum = dl;

const rng = mulberry32(74);
const q = [];
for (let i = 0; i < 10000; i++) {
  const x = -5 + 10 * rng(), z = -5 + 10 * rng();
  q.push([x, ib.terrainHeight(opts, x, z) + 0.01 * (rng() - 0.5), z]);
}
let dsum = 0;
results.closest = per(settle(() => {
  dsum = 0;
  for (const p of q) dsum += mesh.closestPoint(p).distance;
  sink += dsum;
}), q.length * 1e-6);
results.closest.checksum = dsum;

// Plain data: the mesh crosses into WASM and is indexed on every call.
const plain = { positions: mesh.positions, triangles: mesh.triangles };
results.plainPlane = per(settle(() => { sink += ib.surfacePath(plain, pairs[0][0], pairs[0][1]).length; },
  { budget: quick ? 1 : 4, minRuns: 2, extra: 2, maxRuns: 6 }), 1e-3);
mesh.dispose();

const n = (k) => native[`surface:${k}`];
const { lines, say, head, row: line, target, printTargets } = createTable();
say(`Paths on surfaces: terrain of ${(2 * RES * RES).toLocaleString('en')} triangles; Node ${process.version}${quick ? ' (quick)' : ''}; load ${os.loadavg()[0].toFixed(1)}`);
head('ms');
line('terrain: native', n('terrain'));
line('terrain: WASM ib.terrain', results.terrain, n('terrain'), 'native');
line('index (topology + grid): native', n('index'));
line('index: WASM mesh.prepare() (once)', results.index, n('index'), 'native');
head('ms/path');
line(`plane path (~${Math.round(results.plane.faces)} faces): native`, n('plane'));
line('plane path: WASM, Mesh', results.plane, n('plane'), 'native');
line('plane path: WASM, plain data', results.plainPlane, results.plane, 'Mesh');
head('us/path');
line(`downhill (~${Math.round(moves / starts.length)} moves): native`, n('downhill'));
line('downhill: WASM, Mesh', results.downhill, n('downhill'), 'native');
head('us/query');
line('closest point: native', n('closest'));
line('closest point: WASM Mesh.closestPoint', results.closest, n('closest'), 'native');
const agree = (a, b) => a !== undefined && b !== undefined && Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));
target('plane path on 1M triangles (WASM, Mesh)', '< 5 ms/path', `${results.plane.settled.toFixed(3)} ms`, results.plane.settled < 5);
target('Mesh faster than plain data per call', '> 10x', `${(results.plainPlane.best / results.plane.best).toFixed(0)}x`, results.plainPlane.best / results.plane.best > 10);
target('WASM within 3x of native (plane path)', '<= 3x', n('plane') ? `${(results.plane.best / n('plane').best).toFixed(2)}x` : '', n('plane') && results.plane.best / n('plane').best <= 3);
target('plane paths: WASM = native (lengths)', 'rel 1e-9', n('plane') ? `${lengths} vs ${n('plane').checksum}` : '', agree(lengths, n('plane')?.checksum));
target('downhill paths: WASM = native (lengths)', 'rel 1e-9', n('downhill') ? `${dl} vs ${n('downhill').checksum}` : '', agree(dl, n('downhill')?.checksum));
finish({ lines, say, printTargets }, { jsonOut, native, results, sink });
