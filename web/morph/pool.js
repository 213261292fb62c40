// SPDX-License-Identifier: MIT
// morph/pool.js: the Morph page's frames drawn by a pool of workers (the package's
// loadWorker({ threads }), one worker per core): a feature morph's frame is split by bands of
// rows across them, a mesh morph's by bands of columns (docs/threads.md); the warps beside a
// frame (a paused page only) run whole in one worker. The pool holds one morph, for the images
// and method of the last frame.
//
// poolMorph(loadWorker) -> { threads, frame(job), forget(kind?), liveInstances() }
// job: { m: 'lines' | 'mesh', t, A, B (ImageData), lines, opts, ga, gb, withWarps, firstFrame }
// frame(job) resolves to { frame, warpA?, warpB? (Uint8ClampedArrays), ms (the frame's time),
// built (the morph was made for it), dissolve (no line pair: a cross-dissolve) }; frames asked
// for while one is drawn wait, the newest only (kit/offthread.js's latest()).
import { workerApi, latest } from '../kit/offthread.js';

export function poolMorph(loadWorker) {
  const threads = Math.max(1, Math.min(64, navigator.hardwareConcurrency || 1));
  const pool = workerApi(loadWorker, { threads });
  let remote = null;  // { kind, A, B, obj (a pool proxy), setup }
  // Two frames' buffers, taken in turn as a split frame's out (the pool joins the bands into
  // it), so a playing page allocates no frames: the page draws each frame (putImageData
  // copies it) as soon as it arrives, before the frame after next is joined.
  const outs = [null, null];
  let turn = 0;
  const nextOut = (n) => {
    turn ^= 1;
    if (outs[turn]?.length !== n) outs[turn] = new Uint8ClampedArray(n);
    return outs[turn];
  };

  const forget = (kind) => {
    if (!remote || (kind && remote.kind !== kind)) return;
    remote.obj.dispose().catch(() => {});
    remote = null;
  };

  // The pool's morph for job: the one held when its images and method are the same (changed
  // to job's lines and options, or grids, if those differ), else a new one.
  async function morphFor(job, w) {
    const setup = JSON.stringify(job.m === 'lines' ? [job.lines, job.opts] : [job.ga, job.gb]);
    if (remote && remote.kind === job.m && remote.A === job.A && remote.B === job.B) {
      if (remote.setup !== setup) {
        if (job.m === 'lines') {
          await remote.obj.setLines(job.lines);
          await remote.obj.setOptions(job.opts);
        } else {
          await remote.obj.setGrids(job.ga, job.gb);
        }
        remote.setup = setup;
      }
      return false;
    }
    forget();
    const obj = job.m === 'lines' ? await w.featureMorph(job.A, job.B, job.lines, job.opts) : await w.meshMorph(job.A, job.B, job.ga, job.gb);
    remote = { kind: job.m, A: job.A, B: job.B, obj, setup };
    return true;
  }

  // One frame: split across the workers; the warps (unsplit) only for a paused page, and not
  // when a newer frame is already waiting.
  async function poolFrame(job, stale) {
    const w = await pool();
    const t0 = performance.now();
    if (job.m === 'lines' && !job.lines.length) {
      const f = await w.crossDissolve(job.A, job.B, job.t);
      return { frame: f.data, warpA: job.A.data, warpB: job.B.data, ms: performance.now() - t0, built: false, dissolve: true };
    }
    const built = await morphFor(job, w);
    if (job.withWarps && job.firstFrame) {
      const all = await remote.obj.frameAndWarps(job.t);
      return { frame: all.frame.data, warpA: all.warpA.data, warpB: all.warpB.data, ms: performance.now() - t0, built };
    }
    // One worker posts its frame back whole: an out would only be copied there and back.
    const frame = (await (threads > 1 ? remote.obj.frame(job.t, nextOut(4 * job.A.width * job.A.height)) : remote.obj.frame(job.t))).data;
    const ms = performance.now() - t0;
    const warps = job.withWarps && !stale() ? await remote.obj.frameAndWarps(job.t) : null;
    return { frame, warpA: warps?.warpA.data, warpB: warps?.warpB.data, ms, built };
  }

  return {
    threads,
    // An animation shows the newest finished frame, even when a newer one is waiting.
    frame: latest(poolFrame, { keepOvertaken: true }),
    forget,
    liveInstances: async () => (remote ? (await pool()).liveInstances() : 0),
  };
}
