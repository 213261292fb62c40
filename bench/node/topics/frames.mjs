// SPDX-License-Identifier: MIT
// bench/node/topics/frames.mjs: Frenet and rotation-minimizing frames at 100k samples along a
// 16-point 3D Catmull-Rom: the WASM package beside native (bench/native/topics/frames.cpp) and
// three.js computeFrenetFrames.
//
//   node bench/node/topics/frames.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
//
// FILE.jsonl is the output of build/inbetween_bench_frames --out FILE.jsonl (same data sets).
import { CatmullRomCurve3, Vector3, REVISION } from 'three';
import { quick, settle, per, createTable, fmtE, start, intro, have, finish } from '../common.mjs';
import { FRAME_SAMPLES, framePoints } from '../data.mjs';

const { native, jsonOut, startLoad, results, ib } = await start({ frames: {} });
let sink = 0; // results feed this so that no work can be optimised away

// The frames API (wasm/js/frames.js).
const hasFrames = !!ib && typeof ib.frames === 'function';
if (ib && !hasFrames) results.notes.push('the WASM package has no ib.frames: its rows are missing');
const ORIENT_BUDGET = quick ? 0.5 : 2.5; // per measurement (3 rows)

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
const table = createTable();
const { say, row, head, target } = table;
intro(say, 'inbetween bench: frames', startLoad, `three r${REVISION}`);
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
// The like-for-like frame (RMF), Frenet beside.
target('8  WASM frames vs three FrenetFrames', '>= 3x faster/frame',
  have(F.rmf, F.three) && `${(F.three.best / F.rmf.best).toFixed(2)}x faster (RMF)` +
    (have(F.frenet) ? `, Frenet ${(F.three.best / F.frenet.best).toFixed(2)}x` : ''),
  have(F.rmf, F.three) && F.three.best >= 3 * F.rmf.best);
finish(table, { notes: results.notes, jsonOut, native, results, sink });
