// SPDX-License-Identifier: MIT
// bench/node/topics/curves.mjs: batch evaluation of 1M points on a 4-segment 2D cubic
// Bezier: the WASM package (imported as a user does) in its call shapes, beside native
// (bench/native/topics/curves.cpp), bezier-js and three.js.
//
//   node bench/node/topics/curves.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench_curves --out FILE.jsonl (same data sets).
import { Bezier } from 'bezier-js';
import { CubicBezierCurve, Vector2, REVISION } from 'three';
import { settle, per, createTable, fmtE, ratio, start, version, intro, maxDiff, have, finish } from '../common.mjs';
import { EVAL_POINTS, EVAL_CONTROL } from '../data.mjs';

const { native, jsonOut, startLoad, results, ib } = await start({ eval: {} });
let sink = 0; // results feed this so that no work can be optimised away

// ---- 1. batch evaluation of 1M points ----------------------------------------------------
{
  const segs = (EVAL_CONTROL.length - 1) / 3;
  const us = new Float64Array(EVAL_POINTS);
  for (let i = 0; i < EVAL_POINTS; i++) us[i] = (segs * i) / (EVAL_POINTS - 1);
  let last;
  if (ib) {
    const curve = ib.bezier(EVAL_CONTROL);
    if (curve.segments !== segs) throw new Error(`bezier: expected ${segs} segments, got ${curve.segments}`);
    const tw = settle(() => {
      last = curve.points(us);
      let s = 0;
      for (let k = 0; k < last.length; k += 4096) s += last[k];
      sink += s;
    });
    let checksum = 0;
    for (let k = 0; k < last.length; k++) checksum += last[k];
    results.eval.wasm = { ...per(tw, EVAL_POINTS * 1e-9), checksum };
    // The call shape native uses: the caller's output buffer reused (points(us, out)).
    const out = new Float64Array(2 * EVAL_POINTS);
    const to = settle(() => {
      curve.points(us, out);
      sink += out[4096];
    });
    results.eval.wasmOut = per(to, EVAL_POINTS * 1e-9);
    // Zero copy: us and out are Float64Buffers in the WASM heap, read and written in place,
    // the same memory traffic as native's arrays (the user fills us.array, reads out.array).
    const usBuf = ib.float64Buffer(us), outBuf = ib.float64Buffer(2 * EVAL_POINTS);
    const tz = settle(() => {
      curve.points(usBuf, outBuf);
      sink += outBuf.array[4096];
    });
    const zeroCopy = outBuf.array;
    let zmax = 0;
    for (let k = 0; k < zeroCopy.length; k++) zmax = Math.max(zmax, Math.abs(zeroCopy[k] - last[k]));
    results.eval.wasmHeap = { ...per(tz, EVAL_POINTS * 1e-9), maxDiff: zmax };
    usBuf.dispose();
    outBuf.dispose();
    // The same 1M points in 100 calls of 10k: small outputs, so what remains is the
    // evaluation plus the per-call binding cost (no 16 MB allocation per call).
    const chunks = [];
    for (let k = 0; k < EVAL_POINTS; k += 10_000) chunks.push(us.subarray(k, k + 10_000));
    const tc = settle(() => {
      for (const c of chunks) sink += curve.points(c)[0];
    });
    results.eval.wasmChunked = per(tc, EVAL_POINTS * 1e-9);
    curve.dispose();
  }

  // Context for the WASM row: what copying the 16 MB result out of the heap costs by itself
  // (a fresh Float64Array: allocation, page faults, copy).
  {
    const src = new Float64Array(2 * EVAL_POINTS).fill(1);
    const tc = settle(() => {
      const c = src.slice();
      sink += c[EVAL_POINTS];
    });
    results.eval.copyOut = per(tc, EVAL_POINTS * 1e-9);
  }

  const beziers = [];
  for (let i = 0; i < segs; i++) {
    const p = EVAL_CONTROL.slice(3 * i, 3 * i + 4).flat();
    beziers.push(new Bezier(...p));
  }
  const out = new Float64Array(2 * EVAL_POINTS);
  const tb = settle(() => {
    for (let i = 0; i < EVAL_POINTS; i++) {
      const u = us[i];
      const k = Math.min(Math.floor(u), segs - 1);
      const p = beziers[k].get(u - k);
      out[2 * i] = p.x;
      out[2 * i + 1] = p.y;
    }
    sink += out[2 * (EVAL_POINTS >> 1)];
  });
  results.eval.bezierjs = { ...per(tb, EVAL_POINTS * 1e-9), maxDiff: maxDiff(out, last) };

  const threeSegs = [];
  for (let i = 0; i < segs; i++) {
    const v = EVAL_CONTROL.slice(3 * i, 3 * i + 4).map(([x, y]) => new Vector2(x, y));
    threeSegs.push(new CubicBezierCurve(...v));
  }
  const target = new Vector2();
  out.fill(0);
  const tt = settle(() => {
    for (let i = 0; i < EVAL_POINTS; i++) {
      const u = us[i];
      const k = Math.min(Math.floor(u), segs - 1);
      threeSegs[k].getPoint(u - k, target);
      out[2 * i] = target.x;
      out[2 * i + 1] = target.y;
    }
    sink += out[2 * (EVAL_POINTS >> 1)];
  });
  results.eval.three = { ...per(tt, EVAL_POINTS * 1e-9), maxDiff: maxDiff(out, last) };
}

// ---- the table ---------------------------------------------------------------------------
const table = createTable();
const { say, row, head, target } = table;
intro(say, 'inbetween bench: curves', startLoad, `three r${REVISION}  bezier-js ${version('bezier-js')}`);
const E = results.eval, nE = native.eval;
say(`1. Batch evaluation: ${EVAL_POINTS.toLocaleString('en')} points on a 4-segment 2D cubic Bezier (same curve, same u)`);
head('ns/point');
row('native Curve::points', nE);
row('wasm curve.points(usBuf, outBuf)', E.wasmHeap, nE, 'native', [` Float64Buffers: zero copy, as native's arrays; max |diff| vs copying path ${fmtE(E.wasmHeap?.maxDiff)}`]);
row('wasm curve.points(us, out)', E.wasmOut, nE, 'native', [' output buffer reused: copy in, copy out']);
row('wasm curve.points(us)', E.wasm, nE, 'native', [' a fresh 16 MB Float64Array per call']);
row('  (wasm, as 100 calls of 10k points)', E.wasmChunked, nE, 'native', [' small outputs: no 16 MB allocation per call']);
row('  (JS 16 MB Float64Array.slice())', E.copyOut, E.wasm, 'wasm', [' the copy-out alone, for context']);
row('bezier-js Bezier.get(t) per point', E.bezierjs, E.wasm, 'wasm', [` max |diff| ${fmtE(E.bezierjs.maxDiff)}`]);
row('three CubicBezierCurve.getPoint', E.three, E.wasm, 'wasm', [` max |diff| ${fmtE(E.three.maxDiff)}`]);
if (E.wasm && nE) say(`   output checksums: wasm ${E.wasm.checksum.toPrecision(15)}, native ${nE.checksum.toPrecision(15)}` +
  ` (${Math.abs(E.wasm.checksum - nE.checksum) <= 1e-9 * Math.abs(nE.checksum) ? 'agree' : 'DIFFER'}); max |diff| = largest coordinate difference from the wasm output`);
say();

// ---- targets -----------------------------------------------------------------------------
// 1a/1b time the call shape native uses: the caller's arrays read and written in place, i.e.
// Float64Buffers (zero copy); the copying rows (out reused / fresh array) are above and beside.
target('1a WASM batch eval vs native', '<= 1.5x native',
  have(E.wasmHeap, nE) && `${ratio(E.wasmHeap.best, nE.best)} native (copying in/out: ${have(E.wasmOut) ? ratio(E.wasmOut.best, nE.best) : '?'})`,
  have(E.wasmHeap, nE) && E.wasmHeap.best <= 1.5 * nE.best);
target('1b WASM batch eval vs bezier-js get()', '>= 10x faster',
  have(E.wasmHeap, E.bezierjs) && `${(E.bezierjs.best / E.wasmHeap.best).toFixed(1)}x faster (copying: ${have(E.wasmOut) ? (E.bezierjs.best / E.wasmOut.best).toFixed(1) : '?'}x)`,
  have(E.wasmHeap, E.bezierjs) && E.bezierjs.best >= 10 * E.wasmHeap.best);
finish(table, { notes: results.notes, jsonOut, native, results, sink });
