// SPDX-License-Identifier: MIT
// shapes/build.js: the Shapes page's builds, in a worker (kit/offthread.js). A build is
// every key's resampling (when the page asks for a vertex count per key), the interpolator,
// its correspondence, the pins and their paths over t, and the in-between at the page's t.
//
// shapeBuilder({ worker, progress }) -> { request(choice), log }
//   request(choice) resolves to a build, { warn } / { error } (no interpolator), or undefined
//   when a newer request overtook it (the newest request wins; an overtaken build stops
//   between its steps and what it made is disposed). A build is { si (a proxy of the
//   ShapeInterpolator held in the worker; the caller disposes it), corr, pins, trails (per
//   pin: its vertex's positions at t = 0, 0.01, ..., 1), frame (the in-between at t), t,
//   counts, resampled, ms, atMs (the build's and the in-between's round trips), entry, warn }. progress (kit/offthread.js progress()) gets step(done, total).
//   log: the last 50 builds that started, { vk, steps, done, outcome: 'running' | 'stopped'
//   (overtaken) | 'built' | 'shown' (set by the page) | 'failed', ms }.
// choice: { keys (arrays of [x, y]), nk, cl, vk (vertices per key, 0 = as drawn), sp, as,
//   rot, rev, pr, pins (rows [index, t, x, y]), t }.
import { latest } from '../kit/offthread.js';
import { transfer } from 'inbetween';

const TRAIL_SAMPLES = 101;
const LOG_LENGTH = 50;

// Pins as rows (index, t, x, y) -> paths: rows with the same index form one path, sorted by
// t (a repeated t keeps its first row); rows naming a vertex >= N are left out.
export function pinList(N, rows) {
  const by = new Map();
  for (const [i, t, x, y] of rows) {
    if (i >= N) continue;
    if (!by.has(i)) by.set(i, []);
    by.get(i).push([t, x, y]);
  }
  return [...by].map(([index, path]) => ({
    index,
    path: path.sort((a, b) => a[0] - b[0]).filter((k, j, arr) => j === 0 || k[0] > arr[j - 1][0]),
  }));
}

// Key `pts` as n vertices at equal arc length along its outline (the polygon through its
// vertices, closed or open), in the worker: x, y interleaved.
async function resampleKey(w, pts, closed, n) {
  const outline = await w.bspline(pts, { degree: 1, closed });
  try {
    const table = await outline.arcLength();
    try {
      // A closed outline's last spaced point is its first again.
      const even = await table.spacedPoints(closed ? n + 1 : n);
      return closed ? even.subarray(0, 2 * n) : even;
    } finally {
      table.dispose().catch(() => {});
    }
  } finally {
    outline.dispose().catch(() => {});
  }
}

// Each pin's vertex at TRAIL_SAMPLES times, one in-between at a time (one buffer, moved to
// the worker and back); null if stopped.
async function pinTrails(si, pins, stopped) {
  const trails = pins.map(() => new Float64Array(2 * TRAIL_SAMPLES));
  let buf = new Float64Array(2 * si.vertexCount);
  for (let j = 0; j < TRAIL_SAMPLES && pins.length; j++) {
    if (stopped()) return null;
    buf = await si.at(j / (TRAIL_SAMPLES - 1), transfer(buf, [buf.buffer]));
    pins.forEach((p, q) => {
      trails[q][2 * j] = buf[2 * p.index];
      trails[q][2 * j + 1] = buf[2 * p.index + 1];
    });
  }
  return trails;
}

export function shapeBuilder({ worker, progress }) {
  const log = [];

  // long function: one build's steps in order, each followed by the check that stops it
  async function build(choice, stale) {
    const { cl, nk, vk } = choice;
    const need = cl ? 3 : 2;
    const short = choice.keys.findIndex((p) => p.length < need);
    if (short >= 0)
      return { warn: `Key ${short + 1} has ${choice.keys[short].length} vertices: a ${cl ? 'closed' : 'open'} shape needs at least ${need}. Click to add vertices.` };
    const w = await worker();
    const t0 = performance.now();
    const steps = (vk ? nk : 0) + 3;
    const entry = { vk, steps, done: 0, outcome: 'running' };
    log.push(entry);
    if (log.length > LOG_LENGTH) log.shift();
    const step = () => progress.step(++entry.done, steps);
    // Whether a newer request overtook this build (it then stops where it is).
    const stopped = () => {
      if (stale()) entry.outcome = 'stopped';
      return stale();
    };
    let si = null;
    try {
      const used = [];
      for (let k = 0; k < nk; k++) {
        if (stopped()) return null;
        used.push(vk ? await resampleKey(w, choice.keys[k], cl, vk) : choice.keys[k]);
        if (vk) step();
      }
      if (stopped()) return null;
      // The resampled keys move to the worker (no copy on this thread).
      si = await w.shapeInterpolator(vk ? transfer(used, used.map((p) => p.buffer)) : used, {
        closed: cl, spline: choice.sp, association: choice.as, rotate: choice.rot, reverse: choice.rev, pinRadius: choice.pr,
      });
      step();
      if (stopped()) return { si };
      const corr = await si.correspondence();
      step();
      const N = si.vertexCount;
      const dropped = choice.pins.filter(([i]) => i >= N).length;
      await si.setPins(pinList(N, choice.pins));
      const pins = await si.pins;
      const trails = await pinTrails(si, pins, stopped);
      if (!trails) return { si };
      const t1 = performance.now();
      const frame = await si.at(choice.t);
      const atMs = performance.now() - t1;
      step();
      entry.outcome = 'built';
      entry.ms = performance.now() - t0;
      return {
        si, corr, pins, trails, frame, t: choice.t, ms: entry.ms, atMs, entry,
        counts: choice.keys.map((p) => p.length), resampled: vk,
        warn: dropped ? `${dropped} pin key(s) refer to vertices beyond the ${N} common vertices and are ignored.` : '',
      };
    } catch (err) {
      si?.dispose().catch(() => {});
      entry.outcome = 'failed';
      return { error: err };
    }
  }

  return { request: latest(build, { drop: (r) => r?.si?.dispose().catch(() => {}) }), log };
}
