// SPDX-License-Identifier: MIT
// bench/node/topics/shape3d.mjs: 3D shape interpolation (Figs. 114-124) through the package
// (WASM) beside the native numbers (bench/native/topics/shape3d.cpp's JSON lines), on the
// same meshes: A = starShape on a geodesic icosphere of frequency n (20 n^2 triangles), B = a
// cube with k x k quads per face (12 k^2), the vase for the axial method and for the sphere
// method with the front/back split forced ('split'), for about 1k, 10k
// and 100k triangles. Each time is building the interpolator plus one at(0.5); memory is the
// in-between mesh's size, the bytes the C++ side holds, and the growth of the WASM heap.
// No maintained JS library offers these methods, so there is no peer column.
//
//   node bench/node/topics/shape3d.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]

import { load } from 'inbetween';
import { option, quick, settle, per, readNative, createTable, finish } from '../common.mjs';

const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();
let sink = 0;

const SIZES = [['1k', 7, 9, 20], ['10k', 22, 29, 70], ['100k', 71, 91, 223]];
const budget = quick ? 0.3 : 2.0;
const results = {};
const plain = (m) => {
  const out = { positions: Float64Array.from(m.positions), triangles: Uint32Array.from(m.triangles) };
  m.dispose?.();
  return out;
};

for (const [key, n, k, seg] of SIZES) {
  const a = ib.starShape({ radius: 1, spikes: 6, spike: 0.6, directions: 10 * n * n + 2 });
  const b = plain(ib.cube({ size: 1.4, subdivisions: k }));
  const v = ib.vase({ height: 2, segments: seg, stacks: seg - 1 });
  const run = (method, make, inTris) => {
    let outTris = 0;
    const t = settle(() => {
      const ip = make();
      const m = ip.at(0.5);
      outTris = m.triangles.length / 3;
      sink += m.positions[0];
      ip.dispose();
    }, { budget, minRuns: 3 });
    results[`${method}-${key}`] = { ...per(t, 1e-3), inTriangles: inTris, outTriangles: outTris };
  };
  run('star', () => ib.starInterpolator(a, b, { directions: a.positions.length / 3 }), a.triangles.length / 3);
  run('axial', () => ib.axialInterpolator(v, b, { slices: seg, rays: seg }), v.triangles.length / 3);
  run('sphere', () => ib.sphereMapInterpolator(a, b), a.triangles.length / 3);
  run('split', () => ib.sphereMapInterpolator(v, b, { mapping: 'split' }), v.triangles.length / 3);
}

const { lines, say, head, row, target, printTargets } = createTable();
say(`Shape 3D: build + at(0.5) on meshes of ~1k / 10k / 100k triangles; Node ${process.version}${quick ? ' (quick)' : ''}`);
head('ms', '   in -> out triangles, native peak RSS');
for (const method of ['star', 'axial', 'sphere', 'split'])
  for (const [key] of SIZES) {
    const id = `${method}-${key}`;
    const nat = native[`shape3d:${id}`];
    const r = results[id];
    const tri = `${r.inTriangles} -> ${r.outTriangles}`;
    row(`${id}: native (C++)`, nat, undefined, '', nat ? [` ${tri}, ${nat.peakMb.toFixed(0)} MB peak`] : []);
    row(`${id}: WASM`, r, nat, 'native', [` ${tri}`]);
  }
const mem = process.memoryUsage();
say(`Node after the runs: rss ${(mem.rss / 2 ** 20).toFixed(0)} MB, array buffers (the WASM heap among them) ${(mem.arrayBuffers / 2 ** 20).toFixed(0)} MB`);
const s100 = native['shape3d:sphere-100k'];
target('sphere map 100k triangles, native', '<= 5 s', s100 ? `${(s100.best / 1e3).toFixed(2)} s` : '', s100 && s100.best <= 5000);
const w100 = results['sphere-100k'];
target('sphere map 100k triangles, WASM vs native', '<= 3x', s100 ? `${(w100.best / s100.best).toFixed(2)}x` : '', s100 && w100.best <= 3 * s100.best);
const st100 = native['shape3d:star-100k'];
target('star 100k triangles (100k rays), native', '<= 2 s', st100 ? `${(st100.best / 1e3).toFixed(2)} s` : '', st100 && st100.best <= 2000);
finish({ lines, say, printTargets }, { jsonOut, native, results, sink });
