// inbetween Node benchmark: the WASM package (imported as a user does) against bezier-js,
// three.js, bezier-easing, d3-ease and gl-matrix, merged with the native results into one table (bench/README.md).
//
//   node bench/node/bench.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench --out FILE.jsonl (same data sets).
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';
import { performance } from 'node:perf_hooks';

import { load } from 'inbetween';
import { BUDGET, quick, option, settle, alternate, per, stats, readNative, createTable, fmt, fmtE, ratio, pad, padL } from './common.mjs';
import { Bezier } from 'bezier-js';
import { CubicBezierCurve, Vector2, REVISION, Quaternion, CatmullRomCurve3, Vector3 } from 'three';
import { quat } from 'gl-matrix';
import BezierEasing from 'bezier-easing';
import { easeCubicInOut, easeSinInOut, easeElasticOut, easeBounceOut } from 'd3-ease';

import {
  EVAL_POINTS, LENGTH_CURVES, QUERIES, QUERY_SEED, EVAL_CONTROL, PARAM_CUBIC,
  isNearCusp, lengthSet, mulberry32, referenceLength, referenceDistance,
  EASE_SAMPLES, ACCURACY_GRID, easeTimes, accuracyTimes, referenceCubicBezier, hostileClosedForm,
  parseCssLinear, evalCssLinear, SLERP_PAIRS, FRAME_SAMPLES, slerpSet, framePoints,
} from './data.mjs';

// ---- arguments ---------------------------------------------------------------------------
const nativeFile = option('--native');
const jsonOut = option('--json');

const startLoad = os.loadavg()[0]; // timings on a busy machine are not worth much
let sink = 0; // results feed this so that no work can be optimised away

// ---- native results ----------------------------------------------------------------------
const native = readNative(nativeFile);

const results = { eval: {}, length: {}, parameter: {}, ease: {}, easeAccuracy: {}, cssLinear: [], slerp: {}, frames: {}, notes: [] };
const version = (pkg) => JSON.parse(readFileSync(new URL(`../../node_modules/${pkg}/package.json`, import.meta.url), 'utf8')).version;
let ib = null;
{
  // Emscripten prints its own abort text on a failed instantiation: keep it out of the table.
  const warn = console.warn, error = console.error;
  console.warn = console.error = () => {};
  try {
    ib = await load();
  } catch (e) {
    results.notes.push(`the WASM package failed to load, its rows are missing: ${String(e.message ?? e).slice(0, 200)}`);
  } finally {
    console.warn = warn;
    console.error = error;
  }
}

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

function maxDiff(a, b) {
  if (!b) return NaN;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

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

// ---- 4. batch easing of 1M samples -------------------------------------------------------
// The easing API (wasm/js/easing.js); older builds of the package do not have it.
const hasEase = !!ib && typeof ib.cubicBezierEase === 'function';
if (ib && !hasEase) results.notes.push('the WASM package has no easing API (ib.cubicBezierEase): its rows in 4-6 are missing');
const EASE_BUDGET = quick ? 0.5 : 2.0; // per measurement: 6 eases x 3 rows, keep the total short
const SPEED_CASES = [
  { key: 'cbInOut', label: 'cubic-bezier(0.42, 0, 0.58, 1)', make: () => ib.cubicBezierEase(0.42, 0, 0.58, 1),
    peer: 'bezier-easing fn(t) per sample', peerFn: BezierEasing(0.42, 0, 0.58, 1) },
  { key: 'cbHostile', label: 'cubic-bezier(1, 0, 0, 1), Newton-hostile', make: () => ib.cubicBezierEase(1, 0, 0, 1),
    peer: 'bezier-easing fn(t) per sample', peerFn: BezierEasing(1, 0, 0, 1) },
  { key: 'inOutCubic', label: 'penner("easeInOutCubic")', make: () => ib.penner('easeInOutCubic'),
    peer: 'd3 easeCubicInOut per sample', peerFn: easeCubicInOut },
  { key: 'sine', label: 'easeSine() (EQ 44)', make: () => ib.easeSine(),
    peer: 'd3 easeSinInOut per sample', peerFn: easeSinInOut },
  { key: 'outElastic', label: 'penner("easeOutElastic")', make: () => ib.penner('easeOutElastic'),
    peer: 'd3 easeElasticOut per sample', peerFn: easeElasticOut },
  { key: 'outBounce', label: 'penner("easeOutBounce")', make: () => ib.penner('easeOutBounce'),
    peer: 'd3 easeBounceOut per sample', peerFn: easeBounceOut },
];
{
  const ts = easeTimes();
  for (const c of SPEED_CASES) {
    const r = (results.ease[c.key] = {});
    let ours;
    if (hasEase) {
      const ease = c.make();
      const out = new Float64Array(EASE_SAMPLES);
      const to = settle(() => {
        ease.sample(ts, out);
        sink += out[EASE_SAMPLES >> 1];
      }, { budget: EASE_BUDGET });
      let checksum = 0;
      for (let i = 0; i < EASE_SAMPLES; i++) checksum += out[i];
      r.wasmOut = { ...per(to, EASE_SAMPLES * 1e-9), checksum };
      const tf = settle(() => {
        ours = ease.sample(ts);
        sink += ours[EASE_SAMPLES >> 1];
      }, { budget: EASE_BUDGET });
      r.wasm = per(tf, EASE_SAMPLES * 1e-9);
      r.wasmOutMatchesFresh = maxDiff(out, ours) === 0;
      // Zero copy: ts and out in the WASM heap (Float64Buffers), as native's arrays.
      const tsBuf = ib.float64Buffer(ts), outBuf = ib.float64Buffer(EASE_SAMPLES);
      const th = settle(() => {
        ease.sample(tsBuf, outBuf);
        sink += outBuf.array[EASE_SAMPLES >> 1];
      }, { budget: EASE_BUDGET });
      r.wasmHeap = { ...per(th, EASE_SAMPLES * 1e-9), maxDiff: maxDiff(outBuf.array, ours) };
      tsBuf.dispose();
      outBuf.dispose();
      ease.dispose();
    }
    // One loop per peer, compiled from its own source text, so that each call site sees one
    // function (a loop shared by six peers would go megamorphic and not inline them).
    const loop = new Function('fn', 'ts', 'out', `return function ${c.key}Loop() {
      for (let i = 0; i < ts.length; i++) out[i] = fn(ts[i]);
      return out[ts.length >> 1];
    };`)(c.peerFn, ts, new Float64Array(EASE_SAMPLES));
    const peerOut = new Float64Array(EASE_SAMPLES);
    const tp = settle(() => { sink += loop(); }, { budget: EASE_BUDGET });
    for (let i = 0; i < EASE_SAMPLES; i++) peerOut[i] = c.peerFn(ts[i]);
    r.peer = { ...per(tp, EASE_SAMPLES * 1e-9), maxDiff: maxDiff(peerOut, ours) };
  }
}

// ---- 5. cubic-bezier accuracy ------------------------------------------------------------
const ACCURACY_CURVES = [
  { key: 'cbEase', c: [0.25, 0.1, 0.25, 1] },
  { key: 'cbInOut', c: [0.42, 0, 0.58, 1] },
  { key: 'cbBack', c: [0.68, -0.55, 0.265, 1.55] },
  { key: 'cbHostile', c: [1, 0, 0, 1] },
];
{
  const ts = accuracyTimes();
  const err = (got, ref) => {
    let errMax = 0, errAtT = NaN, errMaxGrid = 0;
    for (let i = 0; i < ts.length; i++) {
      const e = Math.abs(got[i] - ref[i]);
      if (i <= ACCURACY_GRID) errMaxGrid = Math.max(errMaxGrid, Number.isNaN(e) ? Infinity : e);
      if (e > errMax || Number.isNaN(e)) { errMax = Number.isNaN(e) ? Infinity : e; errAtT = ts[i]; }
    }
    return { errMax, errAtT, errMaxGrid };
  };
  for (const { key, c } of ACCURACY_CURVES) {
    const f = referenceCubicBezier(...c);
    const ref = ts.map(f);
    let refSum = 0;
    for (const y of ref) refSum += y;
    const r = (results.easeAccuracy[key] = { curve: c, points: ts.length, refSum });
    if (key === 'cbHostile') {
      let self = 0;
      for (let i = 0; i < ts.length; i++) self = Math.max(self, Math.abs(hostileClosedForm(ts[i]) - ref[i]));
      r.refSelfCheck = self;
    }
    if (hasEase) {
      const ease = ib.cubicBezierEase(...c);
      const got = ease.sample(ts);
      let atVsSample = 0;
      for (let i = 0; i < ts.length; i++) atVsSample = Math.max(atVsSample, Math.abs(ease.at(ts[i]) - got[i]));
      r.wasm = { ...err(got, ref), atVsSample };
      ease.dispose();
    }
    const be = BezierEasing(...c);
    r.bezierEasing = err(ts.map(be), ref);
  }
}

// ---- 6. linear() export ------------------------------------------------------------------
const LINEAR_CASES = [
  ['easeSine() (EQ 44)', () => ib.easeSine()],
  ['penner("easeInOutCubic")', () => ib.penner('easeInOutCubic')],
  ['penner("easeOutElastic")', () => ib.penner('easeOutElastic')],
  ['penner("easeOutBounce")', () => ib.penner('easeOutBounce')],
  ['cubic-bezier(0.42, 0, 0.58, 1)', () => ib.cubicBezierEase(0.42, 0, 0.58, 1)],
  ['cubic-bezier(1, 0, 0, 1)', () => ib.cubicBezierEase(1, 0, 0, 1)],
];
const LINEAR_TOLERANCES = [1e-2, 1e-3, 1e-4];
const LINEAR_GRID = 200_000;
if (hasEase) {
  // Measured independently of the exporter: parse the css string (CSS Easing 2 rules), and
  // compare with at(t) on 200,001 even t plus the midpoint of every piece.
  const grid = new Float64Array(LINEAR_GRID + 1);
  for (let i = 0; i <= LINEAR_GRID; i++) grid[i] = i / LINEAR_GRID;
  for (const [label, make] of LINEAR_CASES) {
    const ease = make();
    const exact = grid.map((t) => ease.at(t));
    for (const tolerance of LINEAR_TOLERANCES) {
      const row = { label, tolerance };
      try {
        const t0 = performance.now();
        const r = ease.toCssLinear({ tolerance });
        row.ms = performance.now() - t0;
        row.stops = r.stops.length;
        row.reported = r.maxError;
        row.chars = r.css.length;
        const pts = parseCssLinear(r.css);
        row.parsedStops = pts.length;
        let m = 0, mt = 0;
        for (let i = 0; i <= LINEAR_GRID; i++) {
          const e = Math.abs(evalCssLinear(pts, grid[i]) - exact[i]);
          if (e > m) { m = e; mt = grid[i]; }
        }
        for (let k = 0; k + 1 < pts.length; k++) {
          const t = 0.5 * (pts[k][0] + pts[k + 1][0]);
          const e = Math.abs(evalCssLinear(pts, t) - ease.at(t));
          if (e > m) { m = e; mt = t; }
        }
        row.measured = m;
        row.measuredAtT = mt;
      } catch (e) {
        row.error = String(e.message ?? e).slice(0, 120);
      }
      results.cssLinear.push(row);
    }
    ease.dispose();
  }
}

// ---- 7. batch slerp of 1M pairs ----------------------------------------------------------
// The orientation API (wasm/js/quaternion.js, frames.js); older builds of the package lack it.
const hasSlerp = !!ib && typeof ib.slerpBatch === 'function';
const hasFrames = !!ib && typeof ib.frames === 'function';
if (ib && !hasSlerp) results.notes.push('the WASM package has no ib.slerpBatch: its rows in 7 are missing');
if (ib && !hasFrames) results.notes.push('the WASM package has no ib.frames: its rows in 8 are missing');
const ORIENT_BUDGET = quick ? 0.5 : 2.5; // per measurement: 4 rows in 7, 3 in 8
// Largest component difference, modulo sign per quaternion (q and -q are the same rotation).
function maxDiffQuat(a, b, skip) {
  if (!a || !b || a.length !== b.length) return NaN;
  let m = 0;
  for (let k = 0; k < a.length; k += 4) {
    if (skip && skip[k >> 2]) continue;
    let dp = 0, dm = 0;
    for (let j = k; j < k + 4; j++) {
      dp = Math.max(dp, Math.abs(a[j] - b[j]));
      dm = Math.max(dm, Math.abs(a[j] + b[j]));
    }
    m = Math.max(m, Math.min(dp, dm));
  }
  return m;
}
const absSum = (q) => { let s = 0; for (let k = 0; k < q.length; k++) s += Math.abs(q[k]); return s; };
{
  const N = SLERP_PAIRS;
  const { q1s, q2s, us } = slerpSet();
  let dataSum = 0;
  for (let k = 0; k < q1s.length; k++) dataSum += q1s[k] + q2s[k];
  for (let i = 0; i < N; i++) dataSum += us[i];
  const r = results.slerp;
  r.dataSum = dataSum;
  // three r187 switches to a normalized lerp for |q1 . q2| >= 0.9995 (angles below ~3.6 deg):
  // its difference is also given over the other pairs.
  const near = new Uint8Array(N);
  for (let i = 0, k = 0; i < N; i++, k += 4) {
    near[i] = Math.abs(q1s[k] * q2s[k] + q1s[k + 1] * q2s[k + 1] + q1s[k + 2] * q2s[k + 2] + q1s[k + 3] * q2s[k + 3]) >= 0.9995 ? 1 : 0;
  }
  r.nearPairs = near.reduce((a, b) => a + b, 0);
  // native's whole output (bench.cpp writes it next to its --out file), for max |diff|
  let nat = null;
  if (native.slerp?.outFile) {
    try {
      const b = readFileSync(native.slerp.outFile);
      if (b.length === 32 * N) nat = new Float64Array(b.buffer.slice(b.byteOffset, b.byteOffset + b.length));
    } catch { /* reported as '-' */ }
  }
  let ours;
  if (hasSlerp) {
    const out = new Float64Array(4 * N);
    const to = settle(() => {
      ib.slerpBatch(q1s, q2s, us, out);
      sink += out[2 * N];
    }, { budget: ORIENT_BUDGET });
    r.wasmOut = { ...per(to, N * 1e-9), checksum: absSum(out), maxDiff: maxDiffQuat(out, nat) };
    const tf = settle(() => {
      ours = ib.slerpBatch(q1s, q2s, us);
      sink += ours[2 * N];
    }, { budget: ORIENT_BUDGET });
    r.wasm = per(tf, N * 1e-9);
    r.wasmOutMatchesFresh = maxDiff(out, ours) === 0;
    // Zero copy: the three inputs and out in the WASM heap (Float64Buffers), as native's arrays.
    const aBuf = ib.float64Buffer(q1s), bBuf = ib.float64Buffer(q2s), uBuf = ib.float64Buffer(us);
    const oBuf = ib.float64Buffer(4 * N);
    const th = settle(() => {
      ib.slerpBatch(aBuf, bBuf, uBuf, oBuf);
      sink += oBuf.array[2 * N];
    }, { budget: ORIENT_BUDGET });
    r.wasmHeap = { ...per(th, N * 1e-9), maxDiff: maxDiff(oBuf.array, ours) };
    for (const b of [aBuf, bBuf, uBuf, oBuf]) b.dispose();
  }
  const ref = nat ?? ours; // peers are compared with native's output (wasm's if native is missing)
  r.diffAgainst = nat ? 'native' : ours ? 'wasm' : '';

  // gl-matrix: quat.slerp(out, a, b, t) on three reused Float64Array(4) (quat.create() would
  // give Float32Array), the pair copied in and the result out: faster than a subarray view per
  // pair (an allocation each) and than 3M preallocated quats (~300 MB of small typed arrays).
  const glOut = new Float64Array(4 * N);
  {
    const a = new Float64Array(4), b = new Float64Array(4), o = new Float64Array(4);
    const tg = settle(() => {
      for (let i = 0, k = 0; i < N; i++, k += 4) {
        a[0] = q1s[k]; a[1] = q1s[k + 1]; a[2] = q1s[k + 2]; a[3] = q1s[k + 3];
        b[0] = q2s[k]; b[1] = q2s[k + 1]; b[2] = q2s[k + 2]; b[3] = q2s[k + 3];
        quat.slerp(o, a, b, us[i]);
        glOut[k] = o[0]; glOut[k + 1] = o[1]; glOut[k + 2] = o[2]; glOut[k + 3] = o[3];
      }
      sink += glOut[2 * N];
    }, { budget: ORIENT_BUDGET });
    r.glMatrix = { ...per(tg, N * 1e-9), maxDiff: maxDiffQuat(glOut, ref) };
  }
  // three.js: out.slerpQuaternions(a, b, t) with three reused Quaternion objects.
  {
    const a = new Quaternion(), b = new Quaternion(), o = new Quaternion();
    const thOut = glOut; // reused buffer (gl-matrix's diff is already taken)
    thOut.fill(0);
    const tt = settle(() => {
      for (let i = 0, k = 0; i < N; i++, k += 4) {
        a.set(q1s[k], q1s[k + 1], q1s[k + 2], q1s[k + 3]);
        b.set(q2s[k], q2s[k + 1], q2s[k + 2], q2s[k + 3]);
        o.slerpQuaternions(a, b, us[i]);
        thOut[k] = o.x; thOut[k + 1] = o.y; thOut[k + 2] = o.z; thOut[k + 3] = o.w;
      }
      sink += thOut[2 * N];
    }, { budget: ORIENT_BUDGET });
    r.three = { ...per(tt, N * 1e-9), maxDiff: maxDiffQuat(thOut, ref), maxDiffFar: maxDiffQuat(thOut, ref, near) };
  }
}

// ---- 8. frames at 100k samples along a 3D Catmull-Rom ------------------------------------
{
  const M = FRAME_SAMPLES + 1;
  const pts = framePoints();
  let pointsSum = 0;
  for (const p of pts) pointsSum += p[0] + p[1] + p[2];
  const r = results.frames;
  r.pointsSum = pointsSum;
  const frameSum = (f) => {
    let s = 0;
    for (const k of ['position', 'tangent', 'normal', 'binormal']) for (let i = 0; i < f[k].length; i++) s += f[k][i];
    return s;
  };
  let curve, segs = pts.length - 1;
  if (hasFrames) {
    curve = ib.catmullRom(pts); // centripetal (alpha 0.5), as three's default
    segs = curve.segments;
    const us = new Float64Array(M);
    for (let i = 0; i < M; i++) us[i] = (segs * i) / FRAME_SAMPLES;
    // The method names of the JS contract; the first one the package accepts is used.
    for (const [key, names] of [['frenet', ['frenet']], ['rmf', ['rotationMinimizing', 'rotation-minimizing', 'rmf']]]) {
      let method, last, error;
      for (const name of names) {
        try { ib.frames(curve, us.subarray(0, 3), { method: name }); method = name; break; } catch (e) { error ??= e; }
      }
      if (!method) { results.notes.push(`ib.frames(..., { method: '${names[0]}' }) failed: ${String(error?.message ?? error).slice(0, 120)}`); continue; }
      const t = settle(() => {
        last = ib.frames(curve, us, { method });
        sink += last.normal[3 * (M >> 1)];
      }, { budget: ORIENT_BUDGET });
      r[key] = { ...per(t, M * 1e-9), method, checksum: frameSum(last), count: last.position.length / 3 };
    }
  }
  const c3 = new CatmullRomCurve3(pts.map(([x, y, z]) => new Vector3(x, y, z)), false, 'centripetal');
  let fr;
  const tt = settle(() => {
    fr = c3.computeFrenetFrames(FRAME_SAMPLES, false);
    sink += fr.normals[M >> 1].x;
  }, { budget: ORIENT_BUDGET });
  r.three = per(tt, M * 1e-9);
  // Off the clock: three's frames sit at arc-length-even u (getTangentAt); ours (RMF) at the
  // same points, u = getUtoTmapping(i / n) * segments: position and tangent differences, and
  // the drift of three's normal about the tangent relative to ours (two rotation-minimizing
  // frames differ by a constant angle, so the drift is three's transport error).
  if (hasFrames && r.rmf) {
    const us3 = new Float64Array(M);
    for (let i = 0; i < M; i++) us3[i] = Math.min(segs, c3.getUtoTmapping(i / FRAME_SAMPLES) * segs);
    const f = ib.frames(curve, us3, { method: r.rmf.method });
    const p = new Vector3();
    let posDiff = 0, tanDiff = 0, drift = 0, phi0 = 0;
    for (let i = 0; i < M; i++) {
      const k = 3 * i;
      c3.getPoint(us3[i] / segs, p);
      posDiff = Math.max(posDiff, Math.abs(p.x - f.position[k]), Math.abs(p.y - f.position[k + 1]), Math.abs(p.z - f.position[k + 2]));
      const t = fr.tangents[i], n = fr.normals[i];
      tanDiff = Math.max(tanDiff, Math.abs(t.x - f.tangent[k]), Math.abs(t.y - f.tangent[k + 1]), Math.abs(t.z - f.tangent[k + 2]));
      const phi = Math.atan2(n.x * f.binormal[k] + n.y * f.binormal[k + 1] + n.z * f.binormal[k + 2],
        n.x * f.normal[k] + n.y * f.normal[k + 1] + n.z * f.normal[k + 2]);
      if (i === 0) phi0 = phi;
      let d = Math.abs(phi - phi0);
      if (d > Math.PI) d = 2 * Math.PI - d;
      drift = Math.max(drift, d);
    }
    r.three = { ...r.three, posDiff, tanDiff, drift };
  }
  curve?.dispose?.();
}

// ---- the table ---------------------------------------------------------------------------
const { lines, say, row, head } = createTable();
const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
say(`inbetween bench  ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC  node ${process.version}  ` +
  `${os.cpus().length} cores (${cpu})  load avg ${os.loadavg()[0].toFixed(2)} (start ${startLoad.toFixed(2)})  ` +
  `three r${REVISION}  bezier-js 6.1.4  bezier-easing ${version('bezier-easing')}  d3-ease ${version('d3-ease')}  gl-matrix ${version('gl-matrix')}${quick ? '  QUICK' : ''}`);
if (Math.max(startLoad, os.loadavg()[0]) > os.cpus().length)
  say(`WARNING: load average above ${os.cpus().length} (other processes are running): timings are noisy, rerun on a quiet machine`);
say('times: cold = first run; settled = median of runs after two consecutive runs agreed within 3%; ' +
  'best = fastest settled run; runs! = never settled (median of the last 5)');
say('ratio = this row\'s best time / the (vs) row\'s: < 1 means this row is faster. Ratios and targets use the best settled run,');
say('the estimate least disturbed by other load on the machine (a disturbed run is only ever slower); median beside it.');
say();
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

say(`4. Batch easing: ${EASE_SAMPLES.toLocaleString('en')} samples, t random in [0, 1) (same t native and JS); peers called once per sample, warmed`);
head('ns/sample');
for (const c of SPEED_CASES) {
  const r = results.ease[c.key], n = native[`ease:${c.key}`];
  say(`  ${c.label}`);
  row('  native DistanceTime::sample', n);
  row('  wasm ease.sample(tsBuf, outBuf)', r.wasmHeap, n, 'native', [` Float64Buffers: zero copy, as native's arrays; max |diff| vs copying path ${fmtE(r.wasmHeap?.maxDiff)}`]);
  row('  wasm ease.sample(ts, out)', r.wasmOut, n, 'native', [' output reused: copy in, copy out' +
    (r.wasmOut && n ? `; checksum ${Math.abs(r.wasmOut.checksum - n.checksum) <= 1e-9 * Math.abs(n.checksum) ? 'agrees with' : 'DIFFERS from'} native` : '')]);
  row('  wasm ease.sample(ts)', r.wasm, n, 'native', [' a fresh 8 MB Float64Array per call']);
  row(`  ${c.peer}`, r.peer, r.wasmHeap ?? r.wasmOut, 'wasm', [` max |diff| ${fmtE(r.peer.maxDiff)}`]);
}
say('   ratio of a peer row = peer time / wasm ease.sample(tsBuf, outBuf) time: 10x means the peer takes 10 times as long');
say('   d3 easeElasticOut is not Penner\'s formula exactly: d3 rescales 2^(-10t) to reach 0 at t = 1 (max |diff| ~1e-3)');
say();
const nAcc = (k) => native[`easeAccuracy:${k}`];
const A = results.easeAccuracy;
const acc0 = A[ACCURACY_CURVES[0].key];
say(`5. Cubic-bezier accuracy: max |y(t) - y_ref(t)| over ${acc0.points.toLocaleString('en')} t (${(ACCURACY_GRID + 1).toLocaleString('en')} even, plus t = 2^-k, 1 - 2^-k, 1/2 +- 2^-k for k = 2..60)`);
{
  const hostile = A.cbHostile, nh = nAcc('cbHostile');
  const same = ACCURACY_CURVES.every(({ key }) => nAcc(key) && nAcc(key).refSum === A[key].refSum);
  say(`   reference: bisection on x(u) = t to adjacent doubles, x(u) - t and y in double-double (~106 bits); self-check on (1, 0, 0, 1) ` +
    `vs its closed form ${fmtE(hostile.refSelfCheck)}${nh ? `, native/JS references ${same ? 'identical' : 'DIFFER'}` : ''}`);
}
say(`  ${pad('', 40)} ${padL('native', 28)} ${padL('wasm', 28)} ${padL('bezier-easing', 28)}`);
say(`  ${pad('', 40)} ${padL('max (at t) | even t only', 28)} ${padL('max (at t) | even t only', 28)} ${padL('max (at t) | even t only', 28)}`);
const accCol = (r) => padL(r ? `${fmtE(r.errMax)} (${fmt(r.errAtT, 4)}) | ${fmtE(r.errMaxGrid)}` : '(not run)', 28);
for (const { key, c } of ACCURACY_CURVES) {
  say(`  ${pad(`cubic-bezier(${c.join(', ')})`, 40)} ${accCol(nAcc(key))} ${accCol(A[key].wasm)} ${accCol(A[key].bezierEasing)}`);
}
if (Object.values(A).some((r) => r.wasm && r.wasm.atVsSample !== 0)) say('   note: wasm at(t) and sample(ts) disagree: max ' +
  fmtE(Math.max(...Object.values(A).map((r) => r.wasm?.atVsSample ?? 0))));
say();
say(`6. CSS linear() export: ease.toCssLinear({ tolerance }); measured = max |linear(t) - at(t)| with linear() parsed back from the css string, at ${(LINEAR_GRID + 1).toLocaleString('en')} even t + each piece's midpoint`);
say(`  ${pad('', 34)} ${padL('tolerance', 9)} ${padL('stops', 6)} ${padL('reported', 9)} ${padL('measured', 9)} ${padL('(at t)', 8)} ${padL('chars', 6)} ${padL('ms', 6)}`);
if (!results.cssLinear.length) say('  (not run)');
for (const r of results.cssLinear) {
  if (r.error) { say(`  ${pad(r.label, 34)} ${padL(fmtE(r.tolerance), 9)}  failed: ${r.error}`); continue; }
  const flags = [];
  if (r.parsedStops !== r.stops) flags.push(`css has ${r.parsedStops} stops`);
  if (r.measured > r.tolerance * (1 + 1e-6)) flags.push('ABOVE tolerance');
  if (r.measured > r.reported * 1.01 + 1e-12) flags.push('measured > reported');
  say(`  ${pad(r.label, 34)} ${padL(fmtE(r.tolerance), 9)} ${padL(r.stops, 6)} ${padL(fmtE(r.reported), 9)} ${padL(fmtE(r.measured), 9)} ${padL(fmt(r.measuredAtT, 3), 8)} ${padL(r.chars, 6)} ${padL(fmt(r.ms, 2), 6)}${flags.length ? `  ${flags.join('; ')}` : ''}`);
}
say();

const S = results.slerp, nS = native.slerp;
say(`7. Batch slerp: ${SLERP_PAIRS.toLocaleString('en')} pairs of random unit quaternions, u random in [0, 1) (same data native and JS); peers called once per pair, warmed`);
say(`   data: uniform on S^3 (rejection in the 4-ball), independent pairs (half need the sign flip of the shorter arc)` +
  (nS ? `; native/JS data sets ${nS.dataSum === S.dataSum ? 'identical' : 'DIFFER'}` : ''));
head('ns/pair');
const qd = (r) => [` max |diff| vs ${S.diffAgainst || '-'} ${fmtE(r?.maxDiff)}`];
row('native slerpBatch', nS, undefined, '', nS ? [` max | |q| - 1 | ${fmtE(nS.normErr)}`] : []);
row('wasm slerpBatch(bufs..., outBuf)', S.wasmHeap, nS, 'native', [` Float64Buffers: zero copy, as native's arrays; max |diff| vs copying path ${fmtE(S.wasmHeap?.maxDiff)}`]);
row('wasm slerpBatch(q1s, q2s, us, out)', S.wasmOut, nS, 'native', [' output reused' + (S.wasmOut && nS ? `; checksum ${Math.abs(S.wasmOut.checksum - nS.checksum) <= 1e-9 * nS.checksum ? 'agrees with' : 'DIFFERS from'} native` : '') + `; max |diff| vs native ${fmtE(S.wasmOut?.maxDiff)}`]);
row('wasm slerpBatch(q1s, q2s, us)', S.wasm, nS, 'native', [' a fresh 32 MB Float64Array per call']);
row('gl-matrix quat.slerp per pair', S.glMatrix, S.wasmHeap ?? S.wasmOut, 'wasm', qd(S.glMatrix));
row('three slerpQuaternions per pair', S.three, S.wasmHeap ?? S.wasmOut, 'wasm', [`${qd(S.three)[0]} (${fmtE(S.three.maxDiffFar)} without the ${S.nearPairs} pairs with |q1.q2| >= 0.9995)`]);
say('   ratio of a peer row = peer time / wasm slerpBatch(bufs..., outBuf) time; max |diff| = largest component difference, modulo the sign of each quaternion');
say('   three r187 slerp() is a normalized lerp, not a slerp, for |q1.q2| >= 0.9995 (rotations within ~3.6 deg): hence its ~1e-7');
say();
const F = results.frames, nFf = native['frames:frenet'], nFr = native['frames:rmf'];
say(`8. Frames: ${(FRAME_SAMPLES + 1).toLocaleString('en')} frames along a 16-point 3D centripetal Catmull-Rom (15 segments; ours at even u, three at even arc length)` +
  (nFf ? `; native/JS points ${nFf.pointsSum === F.pointsSum ? 'identical' : 'DIFFER'}` : ''));
head('ns/frame');
const fsum = (r, n) => (r && n ? `; checksum ${Math.abs(r.checksum - n.checksum) <= 1e-9 * Math.abs(n.checksum) ? 'agrees with' : 'DIFFERS from'} native` : '');
row('native frames(Frenet)', nFf, undefined, '', nFf ? [` filled spans ${nFf.filledSpans}, orthonormality err ${fmtE(nFf.orthoErr)}`] : []);
row('native frames(RotationMinimizing)', nFr, undefined, '', nFr ? [` orthonormality err ${fmtE(nFr.orthoErr)}`] : []);
row('wasm ib.frames(Frenet)', F.frenet, nFf, 'native', F.frenet ? [` method '${F.frenet.method}', ${F.frenet.count} frames${fsum(F.frenet, nFf)}`] : []);
row('wasm ib.frames(RMF)', F.rmf, nFr, 'native', F.rmf ? [` method '${F.rmf.method}', ${F.rmf.count} frames${fsum(F.rmf, nFr)}`] : []);
row('three computeFrenetFrames(1e5)', F.three, F.rmf, 'wasm rmf', F.three.drift !== undefined
  ? [` vs ours at its points: pos ${fmtE(F.three.posDiff)}, tangent ${fmtE(F.three.tanDiff)}, normal drift ${fmtE(F.three.drift)} rad`] : []);
say('   three computeFrenetFrames is not Frenet: tangents by finite differences (getTangentAt, +-1e-4 in t) at even arc length,');
say('   normals parallel-transported (rotated by the angle between consecutive tangents), i.e. a discrete rotation-minimizing frame;');
say('   its ratio is against wasm RMF (the same kind of frame); "normal drift" = max change of the angle between its normal and ours');
say();

// ---- targets -----------------------------------------------------------------------------
const targets = [];
// pass(): a missing measurement (a row that did not run) is a MISS, never a PASS.
const target = (name, goal, value, pass) => targets.push({ name, goal, value: value || 'not measured', pass: !!pass });
const have = (...rs) => rs.every((r) => r && Number.isFinite(r.best));
// 1a/1b time the call shape native uses: the caller's arrays read and written in place, i.e.
// Float64Buffers (zero copy); the copying rows (out reused / fresh array) are above and beside.
target('1a WASM batch eval vs native', '<= 1.5x native',
  have(E.wasmHeap, nE) && `${ratio(E.wasmHeap.best, nE.best)} native (copying in/out: ${have(E.wasmOut) ? ratio(E.wasmOut.best, nE.best) : '?'})`,
  have(E.wasmHeap, nE) && E.wasmHeap.best <= 1.5 * nE.best);
target('1b WASM batch eval vs bezier-js get()', '>= 10x faster',
  have(E.wasmHeap, E.bezierjs) && `${(E.bezierjs.best / E.wasmHeap.best).toFixed(1)}x faster (copying: ${have(E.wasmOut) ? (E.bezierjs.best / E.wasmOut.best).toFixed(1) : '?'}x)`,
  have(E.wasmHeap, E.bezierjs) && E.bezierjs.best >= 10 * E.wasmHeap.best);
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
{
  // 4: the call shape native uses (arrays read and written in place: Float64Buffers), on both
  // cubic-bezier curves; the copying call (out reused) beside it.
  const ins = results.ease.cbInOut, hos = results.ease.cbHostile;
  const ok = have(ins.wasmHeap, ins.peer, hos.wasmHeap, hos.peer);
  const x = (r, w = r.wasmHeap) => (have(w) ? (r.peer.best / w.best).toFixed(1) : '?');
  target('4  WASM batch easing vs bezier-easing', '>= 5x faster/sample',
    ok && `${x(ins)}x faster (0.42, 0, 0.58, 1), ${x(hos)}x (1, 0, 0, 1); copying: ${x(ins, ins.wasmOut)}x, ${x(hos, hos.wasmOut)}x`,
    ok && ins.peer.best >= 5 * ins.wasmHeap.best && hos.peer.best >= 5 * hos.wasmHeap.best);
  const wasmMax = Math.max(...ACCURACY_CURVES.map(({ key }) => A[key].wasm?.errMax ?? NaN));
  const nativeMax = Math.max(...ACCURACY_CURVES.map(({ key }) => nAcc(key)?.errMax ?? NaN));
  const beMax = Math.max(...ACCURACY_CURVES.map(({ key }) => A[key].bezierEasing.errMax));
  target('5  cubic-bezier accuracy (ours)', '<= 1e-7 max abs',
    Number.isFinite(wasmMax) && `max ${fmtE(wasmMax)} (native ${fmtE(nativeMax)}, bezier-easing ${fmtE(beMax)})`,
    Number.isFinite(wasmMax) && wasmMax <= 1e-7);
}
{
  // 7: the call shape native uses (Float64Buffers, zero copy; the copying call beside it);
  // 8: the like-for-like frame (RMF), Frenet beside.
  const w = S.wasmHeap, c = S.wasmOut;
  const vs = (peer) => `${(peer.best / w.best).toFixed(2)}x faster (copying: ${have(c) ? (peer.best / c.best).toFixed(2) : '?'}x)`;
  target('7a WASM slerpBatch vs gl-matrix quat.slerp', '>= 3x faster/pair',
    have(w, S.glMatrix) && vs(S.glMatrix), have(w, S.glMatrix) && S.glMatrix.best >= 3 * w.best);
  target('7b WASM slerpBatch vs three.js slerp', '>= 3x faster/pair',
    have(w, S.three) && vs(S.three), have(w, S.three) && S.three.best >= 3 * w.best);
  target('8  WASM frames vs three FrenetFrames', '>= 3x faster/frame',
    have(F.rmf, F.three) && `${(F.three.best / F.rmf.best).toFixed(2)}x faster (RMF)` +
      (have(F.frenet) ? `, Frenet ${(F.three.best / F.frenet.best).toFixed(2)}x` : ''),
    have(F.rmf, F.three) && F.three.best >= 3 * F.rmf.best);
}
say('Targets');
for (const t of targets) say(`  ${t.pass ? 'PASS' : 'MISS'}  ${pad(t.name, 42)} ${pad(t.goal, 20)} ${t.value}`);
for (const n of results.notes) say(`note: ${n}`);
if (sink === 42.4242) say('');

console.log(lines.join('\n'));
if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ date: new Date().toISOString(), node: process.version,
    cores: os.cpus().length, cpu, native, results, targets, table: lines }, null, 2));
}
