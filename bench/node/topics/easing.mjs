// SPDX-License-Identifier: MIT
// bench/node/topics/easing.mjs: batch easing of 1M samples (six eases), the accuracy of
// cubic-bezier() against a double-double reference, and the CSS linear() export: the WASM
// package beside native (bench/native/topics/easing.cpp), bezier-easing and d3-ease.
//
//   node bench/node/topics/easing.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench_easing --out FILE.jsonl (same data sets).
import { performance } from 'node:perf_hooks';

import BezierEasing from 'bezier-easing';
import { easeCubicInOut, easeSinInOut, easeElasticOut, easeBounceOut } from 'd3-ease';
import { quick, settle, per, createTable, fmt, fmtE, pad, padL, start, version, intro, maxDiff, have, finish } from '../common.mjs';
import {
  EASE_SAMPLES, ACCURACY_GRID, easeTimes, accuracyTimes, referenceCubicBezier, hostileClosedForm, parseCssLinear, evalCssLinear,
} from '../data.mjs';

const { native, jsonOut, startLoad, results, ib } = await start({ ease: {}, easeAccuracy: {}, cssLinear: [] });
let sink = 0; // results feed this so that no work can be optimised away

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
  // A strong overshoot with a vertical tangent at 0: ~11000 stops at 1e-7 (limit 20000),
  // the cost of an export near its limits.
  ['cubic-bezier(0, -7.6, 0.18, -7.6)', () => ib.cubicBezierEase(0, -7.6, 0.18, -7.6), [1e-4, 1e-7], 'overshoot'],
];
const LINEAR_TOLERANCES = [1e-2, 1e-3, 1e-4];
const LINEAR_GRID = 200_000;
if (hasEase) {
  // Measured independently of the exporter: parse the css string (CSS Easing 2 rules), and
  // compare with at(t) on 200,001 even t plus the midpoint of every piece.
  const grid = new Float64Array(LINEAR_GRID + 1);
  for (let i = 0; i <= LINEAR_GRID; i++) grid[i] = i / LINEAR_GRID;
  for (const [label, make, tolerances = LINEAR_TOLERANCES, nativeKey] of LINEAR_CASES) {
    const ease = make();
    const exact = grid.map((t) => ease.at(t));
    for (const tolerance of tolerances) {
      const row = { label, tolerance, native: nativeKey && native[`cssLinear:${nativeKey}:${Math.round(-Math.log10(tolerance))}`] };
      try {
        // cold: the first export at this tolerance; warm: the median of 3 more.
        const t0 = performance.now();
        const r = ease.toCssLinear({ tolerance });
        row.ms = performance.now() - t0;
        const warm = [];
        for (let k = 0; k < 3; k++) {
          const t1 = performance.now();
          ease.toCssLinear({ tolerance });
          warm.push(performance.now() - t1);
        }
        row.msWarm = warm.sort((a, b) => a - b)[1];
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

// ---- the table ---------------------------------------------------------------------------
const table = createTable();
const { say, row, head, target } = table;
intro(say, 'inbetween bench: easing', startLoad, `bezier-easing ${version('bezier-easing')}  d3-ease ${version('d3-ease')}`);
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
say(`  ${pad('', 34)} ${padL('tolerance', 9)} ${padL('stops', 6)} ${padL('reported', 9)} ${padL('measured', 9)} ${padL('(at t)', 8)} ${padL('chars', 6)} ${padL('ms cold', 8)} ${padL('ms warm', 8)}`);
if (!results.cssLinear.length) say('  (not run)');
for (const r of results.cssLinear) {
  if (r.error) { say(`  ${pad(r.label, 34)} ${padL(fmtE(r.tolerance), 9)}  failed: ${r.error}`); continue; }
  const flags = [];
  if (r.parsedStops !== r.stops) flags.push(`css has ${r.parsedStops} stops`);
  if (r.measured > r.tolerance * (1 + 1e-6)) flags.push('ABOVE tolerance');
  if (r.measured > r.reported * 1.01 + 1e-12) flags.push('measured > reported');
  say(`  ${pad(r.label, 34)} ${padL(fmtE(r.tolerance), 9)} ${padL(r.stops, 6)} ${padL(fmtE(r.reported), 9)} ${padL(fmtE(r.measured), 9)} ${padL(fmt(r.measuredAtT, 3), 8)} ${padL(r.chars, 6)} ${padL(fmt(r.ms, 2), 8)} ${padL(fmt(r.msWarm, 2), 8)}${flags.length ? `  ${flags.join('; ')}` : ''}`);
  if (r.native) say(`  ${pad('  native toCssLinear', 34)} ${padL(fmtE(r.tolerance), 9)} ${padL(r.native.stops, 6)} ${padL('', 9)} ${padL('', 9)} ${padL('', 8)} ${padL('', 6)} ${padL(fmt(r.native.msCold, 2), 8)} ${padL(fmt(r.native.msWarm, 2), 8)}  wasm/native warm ${fmt(r.msWarm / r.native.msWarm, 2)}x`);
}
say();

// ---- targets -----------------------------------------------------------------------------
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
finish(table, { notes: results.notes, jsonOut, native, results, sink });
