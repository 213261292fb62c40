// SPDX-License-Identifier: MIT
// bench/node/topics/arclength.mjs: the length of 1000 cubics (100 near-cusp) and 1M
// parameter(s) queries on one cubic: the WASM package beside native
// (bench/native/topics/arclength.cpp), bezier-js and three.js, with errors against the
// independent reference of bench/node/data.mjs.
//
//   node bench/node/topics/arclength.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench_arclength --out FILE.jsonl (same data sets).
import { performance } from 'node:perf_hooks';

import { Bezier } from 'bezier-js';
import { CubicBezierCurve, Vector2, REVISION } from 'three';
import { BUDGET, settle, alternate, per, stats, createTable, fmt, fmtE, ratio, start, version, intro, have, finish } from '../common.mjs';
import {
  LENGTH_CURVES, QUERIES, QUERY_SEED, PARAM_CUBIC, isNearCusp, lengthSet, mulberry32, referenceLength, referenceDistance,
} from '../data.mjs';

const { native, jsonOut, startLoad, results, ib } = await start({ length: {}, parameter: {} });
let sink = 0; // results feed this so that no work can be optimised away

// ---- 2. arc length of 1000 cubics --------------------------------------------------------
{
  const set = lengthSet();
  const ref = set.map((c) => referenceLength(c));
  const refSum = ref.reduce((a, b) => a + b, 0);
  let refSelf = 0;
  set.forEach((c, i) => {
    refSelf = Math.max(refSelf, Math.abs(referenceLength(c, 4) - ref[i]) / ref[i]);
  });
  results.length.reference = { refSum, refSelfCheck: refSelf };
  if (native.length && Math.abs(native.length.refSum - refSum) > 1e-12 * refSum) {
    results.notes.push(`native and JS data sets differ: reference sums ${native.length.refSum} vs ${refSum}`);
  }
  const errors = (got) => {
    const all = [], cusp = [], mid = [], off = [];
    got.forEach((g, i) => {
      const e = Math.abs(g - ref[i]) / ref[i];
      all.push(e);
      if (isNearCusp(i)) {
        cusp.push(e);
        (Math.floor(i / 10) % 2 === 1 ? off : mid).push(e);
      }
    });
    const a = stats(all), c = stats(cusp);
    return { errMax: a.max, errMedian: a.median, cuspErrMax: c.max, cuspErrMedian: c.median,
      cuspMidErrMax: stats(mid).max, cuspOffErrMax: stats(off).max };
  };

  // WASM and bezier-js in alternation (target 2a is their ratio), bezier-js alone without WASM.
  const beziers = set.map((c) => new Bezier(...c.flat()));
  const gotB = new Float64Array(set.length);
  const runB = () => {
    for (let i = 0; i < beziers.length; i++) gotB[i] = beziers[i].length();
    sink += gotB[0];
  };
  if (ib) {
    const curves = set.map((c) => ib.bezier(c));
    const got = new Float64Array(set.length);
    const [tw, tb] = alternate(() => {
      for (let i = 0; i < curves.length; i++) got[i] = curves[i].length();
      sink += got[0];
    }, runB);
    results.length.wasm = { ...per(tw, LENGTH_CURVES * 1e-6), ...errors(got) };
    results.length.bezierjs = { ...per(tb, LENGTH_CURVES * 1e-6), ...errors(gotB) };
    for (const c of curves) c.dispose();
  } else {
    results.length.bezierjs = { ...per(settle(runB), LENGTH_CURVES * 1e-6), ...errors(gotB) };
  }
}

// ---- 3. 1M parameter(s) queries ----------------------------------------------------------
{
  const sref = referenceDistance(PARAM_CUBIC, 4096);
  const Lref = referenceLength(PARAM_CUBIC);
  const queryErrors = (us, ss) => {
    const e = new Float64Array(us.length);
    for (let i = 0; i < us.length; i++) e[i] = Math.abs(sref(us[i]) - ss[i]);
    const s = stats(e);
    return { errMax: s.max, errMedian: s.median };
  };

  // s uniform in [0, L]: L is the table's length (the reference length if WASM is missing).
  let table, curve, buildUs, L = Lref;
  if (ib) {
    curve = ib.bezier(PARAM_CUBIC);
    // Build time: the median of 21 builds (the first ones also pay for compiling the WASM).
    const builds = [];
    for (let i = 0; i < 21; i++) {
      const b0 = performance.now();
      const once = curve.arcLength();
      builds.push((performance.now() - b0) * 1e3);
      once.dispose();
    }
    buildUs = stats(builds).median;
    table = curve.arcLength();
    L = table.length;
  }
  results.parameter.reference = { length: Lref, selfCheck: Math.abs(sref(1) - Lref) };
  const r = mulberry32(QUERY_SEED);
  const ss = new Float64Array(QUERIES);
  for (let i = 0; i < QUERIES; i++) ss[i] = r() * L;
  if (ib) {
    let us;
    const tw = settle(() => {
      us = table.parameters(ss);
      sink += us[0];
    });
    const chunks = [];
    for (let k = 0; k < QUERIES; k += 10_000) chunks.push(ss.subarray(k, k + 10_000));
    const tc = settle(() => {
      for (const c of chunks) sink += table.parameters(c)[0];
    });
    results.parameter.wasmChunked = per(tc, QUERIES * 1e-9);
    // Zero copy: ss and out as Float64Buffers in the WASM heap, as native's arrays.
    const ssBuf = ib.float64Buffer(ss), outBuf = ib.float64Buffer(QUERIES);
    const th = settle(() => {
      table.parameters(ssBuf, outBuf);
      sink += outBuf.array[0];
    });
    results.parameter.wasmHeap = { ...per(th, QUERIES * 1e-9), ...queryErrors(outBuf.slice(), ss) };
    ssBuf.dispose();
    outBuf.dispose();
    results.parameter.wasm = {
      ...per(tw, QUERIES * 1e-9), ...queryErrors(us, ss), length: L, refLength: Lref,
      tableBuildUs: buildUs, refSelfCheck: Math.abs(sref(1) - Lref),
    };

    // One-off calls through the binding, on a 100k subset, for comparison.
    const SUB = 100_000;
    const usOne = new Float64Array(SUB);
    const to = settle(() => {
      for (let i = 0; i < SUB; i++) usOne[i] = table.parameter(ss[i]);
      sink += usOne[0];
    }, { budget: BUDGET / 2 });
    results.parameter.wasmOneOff = { ...per(to, SUB * 1e-9), ...queryErrors(usOne, ss.subarray(0, SUB)) };
    table.dispose();
    curve.dispose();
  }

  const c3 = new CubicBezierCurve(...PARAM_CUBIC.map(([x, y]) => new Vector2(x, y)));
  const L3 = c3.getLength(); // chord sum over arcLengthDivisions = 200, cached
  const us3 = new Float64Array(QUERIES);
  const tt = settle(() => {
    for (let i = 0; i < QUERIES; i++) {
      // three returns NaN for a distance beyond its own (chord-sum) length: clamp, as a
      // caller must.
      const s = ss[i];
      us3[i] = c3.getUtoTmapping(0, s < L3 ? s : L3);
    }
    sink += us3[0];
  });
  results.parameter.three = {
    ...per(tt, QUERIES * 1e-9), ...queryErrors(us3, ss), length: L3,
    divisions: c3.arcLengthDivisions,
  };
}

// ---- the table ---------------------------------------------------------------------------
const table = createTable();
const { say, row, head, target } = table;
intro(say, 'inbetween bench: arc length', startLoad, `three r${REVISION}  bezier-js ${version('bezier-js')}`);
const Lr = results.length, nL = native.length;
say(`2. Arc length of ${LENGTH_CURVES} cubics (100 near-cusp: P2 moved 1e-8..1e-2 off an exact cusp, the near-cusp at t = 1/2 in 50, at random t in 50), tolerance 1e-10`);
say(`   reference: graded composite 20-point Gauss-Legendre split at the speed extrema; self-check ${fmtE(Lr.reference.refSelfCheck)}` +
  (nL ? `, native/JS data sets ${Math.abs(nL.refSum - Lr.reference.refSum) <= 1e-12 * Lr.reference.refSum ? 'identical' : 'DIFFER'}` : ''));
const errCols = (r) => r ? [` rel err max ${fmtE(r.errMax)} med ${fmtE(r.errMedian)} | near-cusp max ${fmtE(r.cuspErrMax)} med ${fmtE(r.cuspErrMedian)} (max at t=1/2 ${fmtE(r.cuspMidErrMax)}, elsewhere ${fmtE(r.cuspOffErrMax)})`] : [];
say('   wasm and bezier-js timed in alternation (a run of each in turn), so their ratio (2a) sees one machine state');
head('us/curve');
row('native arcLength (length())', nL, undefined, '', errCols(nL));
row('wasm curve.length()', Lr.wasm, nL, 'native', errCols(Lr.wasm));
row('bezier-js length()', Lr.bezierjs, Lr.wasm, 'wasm', errCols(Lr.bezierjs));
say();
const P = results.parameter, nP = native.parameter;
say(`3. ${QUERIES.toLocaleString('en')} parameter(s) queries, s uniform in [0, L], on one cubic segment; error = |s_ref(u) - s| in curve units (L = ${fmt(P.reference.length, 6)})`);
const pCols = (r) => r ? [` abs err max ${fmtE(r.errMax)} med ${fmtE(r.errMedian)}`] : [];
head('ns/query');
row('native table.parameters (batch)', nP, undefined, '', pCols(nP));
row('wasm table.parameters(ssBuf, outBuf)', P.wasmHeap, nP, 'native', pCols(P.wasmHeap));
row('wasm table.parameters(ss) (batch)', P.wasm, nP, 'native', pCols(P.wasm));
row('  (wasm, as 100 calls of 10k)', P.wasmChunked, nP, 'native');
row('wasm table.parameter(s) (100k, 1 by 1)', P.wasmOneOff, P.wasm, 'batch', pCols(P.wasmOneOff));
row('three getUtoTmapping(0, s) (200 div)', P.three, P.wasmHeap ?? P.wasm, 'wasm', pCols(P.three));
say(`   table build (median of 21): wasm ${fmt(P.wasm?.tableBuildUs)} us${nP ? `, native ${fmt(nP.tableBuildUs)} us (${nP.entries} entries)` : ''}; ` +
  `three chord-sum length ${fmt(P.three.length, 10)} vs reference ${fmt(P.reference.length, 10)}`);
say();

// ---- targets -----------------------------------------------------------------------------
target('2a length() time vs bezier-js length()', 'no slower',
  have(Lr.wasm, Lr.bezierjs) && `${(Lr.wasm.best / Lr.bezierjs.best).toFixed(2)}x the time`,
  have(Lr.wasm, Lr.bezierjs) && Lr.wasm.best <= Lr.bezierjs.best);
target('2b length() error on near-cusp', '<= 1e-10 rel',
  have(Lr.wasm) && `max ${fmtE(Lr.wasm.cuspErrMax)} (native ${fmtE(nL?.cuspErrMax)})`,
  have(Lr.wasm) && Lr.wasm.cuspErrMax <= 1e-10);
// 3a: the call shape native uses (Float64Buffers, zero copy), the copying call beside it.
target('3a parameters() vs three getUtoTmapping', '>= 5x faster/query',
  have(P.wasmHeap, P.three) && `${(P.three.best / P.wasmHeap.best).toFixed(2)}x faster (copying: ${have(P.wasm) ? (P.three.best / P.wasm.best).toFixed(2) : '?'}x)`,
  have(P.wasmHeap, P.three) && P.three.best >= 5 * P.wasmHeap.best);
target('3b parameters() error vs three', '>= 1000x smaller',
  have(P.wasm, P.three) && `max ${fmtE(P.three.errMax / P.wasm.errMax)}x, median ${fmtE(P.three.errMedian / P.wasm.errMedian)}x smaller`,
  have(P.wasm, P.three) && P.three.errMax >= 1000 * P.wasm.errMax);
finish(table, { notes: results.notes, jsonOut, native, results, sink });
