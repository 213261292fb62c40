// SPDX-License-Identifier: MIT
// bench/node/topics/quaternion.mjs: batch slerp of 1M pairs of random unit quaternions:
// the WASM package beside native (bench/native/topics/quaternion.cpp), gl-matrix and three.js,
// each peer's output compared with native's.
//
//   node bench/node/topics/quaternion.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench_quaternion --out FILE.jsonl (same data sets).
import { readFileSync } from 'node:fs';

import { quat } from 'gl-matrix';
import { Quaternion, REVISION } from 'three';
import { quick, settle, per, createTable, fmtE, start, version, intro, maxDiff, have, finish } from '../common.mjs';
import { SLERP_PAIRS, slerpSet } from '../data.mjs';

const { native, jsonOut, startLoad, results, ib } = await start({ slerp: {} });
let sink = 0; // results feed this so that no work can be optimised away

// ---- 7. batch slerp of 1M pairs ----------------------------------------------------------
// The orientation API (wasm/js/quaternion.js, frames.js); older builds of the package lack it.
const hasSlerp = !!ib && typeof ib.slerpBatch === 'function';
if (ib && !hasSlerp) results.notes.push('the WASM package has no ib.slerpBatch: its rows in 7 are missing');
const ORIENT_BUDGET = quick ? 0.5 : 2.5; // per measurement (5 rows)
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
  // native's whole output (bench/native/topics/quaternion.cpp writes it next to its --out
  // file), for max |diff|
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

// ---- the table ---------------------------------------------------------------------------
const table = createTable();
const { say, row, head, target } = table;
intro(say, 'inbetween bench: quaternion', startLoad, `three r${REVISION}  gl-matrix ${version('gl-matrix')}`);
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

// ---- targets -----------------------------------------------------------------------------
{
  // The call shape native uses (Float64Buffers, zero copy; the copying call beside it).
  const w = S.wasmHeap, c = S.wasmOut;
  const vs = (peer) => `${(peer.best / w.best).toFixed(2)}x faster (copying: ${have(c) ? (peer.best / c.best).toFixed(2) : '?'}x)`;
  target('7a WASM slerpBatch vs gl-matrix quat.slerp', '>= 3x faster/pair',
    have(w, S.glMatrix) && vs(S.glMatrix), have(w, S.glMatrix) && S.glMatrix.best >= 3 * w.best);
  target('7b WASM slerpBatch vs three.js slerp', '>= 3x faster/pair',
    have(w, S.three) && vs(S.three), have(w, S.three) && S.three.best >= 3 * w.best);
}
finish(table, { notes: results.notes, jsonOut, native, results, sink });
