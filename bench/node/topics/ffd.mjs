// SPDX-License-Identifier: MIT
// bench/node/topics/ffd.mjs: free-form deformation (EQ 72) of 1M vertices: native (from
// bench/native/topics/ffd.cpp's JSON lines), the WASM package, and a plain JS implementation
// of the same Bernstein evaluation (written here: per vertex the 4 cubic Bernstein values per
// axis, then the 64-term sum contracted k first).
// The data set is the native bench's (same Mulberry32 seed and draw order): 1M vertices
// uniform in the unit lattice, control points jittered by +-0.15.
//
//   node bench/node/topics/ffd.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]

import { load } from 'inbetween';
import { option, quick, settle, per, readNative, createTable, mulberry32, finish } from '../common.mjs';

const VERTICES = 1000000;
const native = readNative(option('--native'));
const jsonOut = option('--json');
const ib = await load();

const rng = mulberry32(5969);
const vertices = new Float64Array(3 * VERTICES);
for (let i = 0; i < vertices.length; i++) vertices[i] = rng();
const sum = (a) => { let s = 0; for (let i = 0; i < a.length; i++) s += a[i]; return s; };
let sink = 0;

function jittered(opts) {
  const L = ib.lattice(opts);
  const cp = L.controlPoints();
  for (let i = 0; i < cp.length; i++) cp[i] += (rng() - 0.5) * 0.3;
  L.setControlPoints(cp);
  return L;
}

// Plain JS: the unit-box degree-3 Bernstein lattice (EQ 72), control points P[(i*4+j)*4+k].
function plainFfd(P, src, out) {
  const bs = new Float64Array(4), bt = new Float64Array(4), bu = new Float64Array(4);
  const bern = (b, x) => {
    const y = 1 - x;
    b[0] = y * y * y; b[1] = 3 * x * y * y; b[2] = 3 * x * x * y; b[3] = x * x * x;
  };
  for (let v = 0; v < src.length; v += 3) {
    const s = src[v], t = src[v + 1], u = src[v + 2];
    if (!(s >= 0 && s <= 1 && t >= 0 && t <= 1 && u >= 0 && u <= 1)) {
      out[v] = s; out[v + 1] = t; out[v + 2] = u;
      continue;
    }
    bern(bs, s); bern(bt, t); bern(bu, u);
    let x = 0, y = 0, z = 0;
    for (let i = 0; i < 4; i++) {
      let xi = 0, yi = 0, zi = 0;
      for (let j = 0; j < 4; j++) {
        const base = 3 * ((i * 4 + j) * 4);
        let xj = 0, yj = 0, zj = 0;
        for (let k = 0; k < 4; k++) {
          const w = bu[k], q = base + 3 * k;
          xj += w * P[q]; yj += w * P[q + 1]; zj += w * P[q + 2];
        }
        const w = bt[j];
        xi += w * xj; yi += w * yj; zi += w * zj;
      }
      const w = bs[i];
      x += w * xi; y += w * yi; z += w * zi;
    }
    out[v] = x; out[v + 1] = y; out[v + 2] = z;
  }
  return out;
}

const unit = 1e-3 * (VERTICES / 1e6); // seconds per ms/1M
const results = {};
const cases = [
  ['bernstein3', {}],
  ['bspline8', { divisions: 7, degree: 3 }],
  ['cylinder', { kind: 'cylinder', origin: [0.5, 0.5, 0], s: [0.6, 0, 0], t: [0, 0.6, 0], divisions: [2, 8, 3], degree: [2, 3, 3] }],
];
const out = new Float64Array(3 * VERTICES);
for (const [key, opts] of cases) {
  const L = jittered(opts);
  results[key] = per(settle(() => { L.deform(vertices, undefined, out); sink += out[5]; }), unit);
  results[key].checksum = sum(out);
  if (key === 'bernstein3') {
    let fresh;
    results.fresh = per(settle(() => { fresh = L.deform(vertices); sink += fresh[5]; }), unit);
    // Zero copy: vertices and out as Float64Buffers in the WASM heap, as native's arrays.
    const vBuf = ib.float64Buffer(vertices), oBuf = ib.float64Buffer(3 * VERTICES);
    results.heap = per(settle(() => { L.deform(vBuf, undefined, oBuf); sink += oBuf.array[5]; }), unit);
    results.heap.checksum = sum(oBuf.array);
    vBuf.dispose();
    oBuf.dispose();
    // Float32 geometry (three.js / WebGL): the same vertices rounded to float, into a
    // Float32Array (copied in and out by the binding) and between Float32Buffers (the
    // binding's float kernel). Both must equal the Float64 path on those floats, rounded.
    const v32 = Float32Array.from(vertices), out32 = new Float32Array(3 * VERTICES);
    results.f32 = per(settle(() => { L.deform(v32, undefined, out32); sink += out32[5]; }), unit);
    const v32Buf = ib.float32Buffer(v32), o32Buf = ib.float32Buffer(3 * VERTICES);
    results.f32heap = per(settle(() => { L.deform(v32Buf, undefined, o32Buf); sink += o32Buf.array[5]; }), unit);
    const ref32 = L.deform(Float64Array.from(v32));
    const o32 = o32Buf.array;
    let mismatches = 0;
    for (let i = 0; i < ref32.length; i++) if (out32[i] !== Math.fround(ref32[i]) || o32[i] !== out32[i]) mismatches++;
    results.f32.mismatches = mismatches;
    v32Buf.dispose();
    o32Buf.dispose();
    const P = L.controlPoints();
    const buf = new Float64Array(3 * VERTICES);
    results.js = per(settle(() => { plainFfd(P, vertices, buf); sink += buf[5]; }), unit);
    results.js.checksum = sum(buf);
  }
  L.dispose();
}

const n = (k) => native[`ffd:${k}`];
const { lines, say, head, row, target, printTargets } = createTable();
say(`FFD: ${VERTICES / 1e6}M vertices inside the lattice; Node ${process.version}${quick ? ' (quick)' : ''}`);
head('ms/1M vertices');
row('degree 3, 4x4x4: native (C++)', n('bernstein3'));
row('degree 3, 4x4x4: WASM (vBuf, oBuf)', results.heap, n('bernstein3'), 'native', [' Float64Buffers: zero copy']);
row('degree 3, 4x4x4: WASM (v, out)', results.bernstein3, n('bernstein3'), 'native', [' copy in, copy out']);
row('degree 3, 4x4x4: WASM f32 buffers', results.f32heap, results.heap, 'f64 buf', [' Float32Buffers: float kernel, zero copy']);
row('degree 3, 4x4x4: WASM f32 (v, out)', results.f32, results.bernstein3, '(v, out)', [' Float32Arrays: copy in, copy out']);
row('degree 3, 4x4x4: WASM deform(v) (new)', results.fresh, n('bernstein3'), 'native');
row('degree 3, 4x4x4: plain JS Bernstein', results.js, results.bernstein3, 'WASM');
row('B-spline 3, 8x8x8: native', n('bspline8'));
row('B-spline 3, 8x8x8: WASM', results.bspline8, n('bspline8'), 'native');
row('cylinder 3x8x4: native', n('cylinder'));
row('cylinder 3x8x4: WASM', results.cylinder, n('cylinder'), 'native');
const agree = (a, b) => a !== undefined && b !== undefined && Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));
const nb = n('bernstein3');
target('FFD 1M vertices, native', '<= 30 ms', nb ? `${nb.best.toFixed(1)} ms` : '', nb && nb.best <= 30);
target('FFD 1M vertices, WASM vs native', '<= 1.5x', nb ? `${(results.heap.best / nb.best).toFixed(2)}x zero copy (copying: ${(results.bernstein3.best / nb.best).toFixed(2)}x)` : '', nb && results.heap.best <= 1.5 * nb.best);
target('WASM result = native (checksum)', 'rel 1e-9', nb ? `${results.bernstein3.checksum} vs ${nb.checksum}` : '', agree(results.bernstein3.checksum, nb?.checksum));
target('plain JS result = WASM (checksum)', 'rel 1e-9', `${results.js.checksum} vs ${results.bernstein3.checksum}`, agree(results.js.checksum, results.bernstein3.checksum));
target('Float32 result = Float64 path rounded to float', '0 mismatches', `${results.f32.mismatches} of ${3 * VERTICES}`, results.f32.mismatches === 0);
finish({ lines, say, printTargets }, { jsonOut, native, results, sink });
