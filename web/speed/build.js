// SPDX-License-Identifier: MIT
// speed/build.js: the library objects of the current state: path, ease, motion, plots data, CSS exports.
import { describeError } from '../kit/status.js';
import { roundedLinear } from './cssround.js';
import { app, page, state } from './app.js';
import { GALLERY, PLOT_SAMPLES } from './schema.js';

// ---- building --------------------------------------------------------------------------

export function disposeAll() {
  app.motion?.dispose();
  app.userEase?.dispose();
  app.ease?.dispose();
  app.curve?.dispose();
  app.motion = app.userEase = app.ease = app.curve = app.fit = null;
}

export function usablePoints() {
  const pts = state.p;
  const n = pts.length;
  const f = state.pf;
  if (f === 'bezier') {
    if (state.closed) {
      const use = n - (n % 3);
      if (use < 3) return { pts: [], note: `A closed Bezier path needs 3n control points; you have ${n}. Add ${3 - n} more.` };
      return { pts: pts.slice(0, use), note: use < n ? `A closed Bezier path needs 3n control points: the last ${n - use} not used yet.` : '' };
    }
    const use = n < 4 ? 0 : n - ((n - 1) % 3);
    if (use < 4) return { pts: [], note: `An open Bezier path needs 3n + 1 control points (4, 7, 10, …); you have ${n}. Add ${4 - n} more.` };
    return { pts: pts.slice(0, use), note: use < n ? `An open Bezier path needs 3n + 1 control points: the last ${n - use} not used yet; add ${3 - ((n - 1) % 3)} more for another segment.` : '' };
  }
  const min = f === 'bspline' ? 4 : state.closed ? 3 : 2;
  if (n < min) return { pts: [], note: `This path needs at least ${min} points; you have ${n}. Click on the canvas to add ${min - n} more.` };
  return { pts, note: '' };
}

export function makePath(pts) {
  const closed = state.closed;
  switch (state.pf) {
    case 'catmullRom': return app.ib.catmullRom(pts, { alpha: 0.5, closed });
    case 'naturalCubic': return app.ib.naturalCubic(pts, { closed });
    case 'bspline': return app.ib.bspline(pts, { degree: 3, clamped: true, closed });
    case 'bezier': return app.ib.bezier(pts, { closed });
    case 'polyline': return app.ib.bspline(pts, { degree: 1, clamped: true, closed });
    default: throw new RangeError(`unknown path family ${state.pf}`);
  }
}

export function velocityKeys() {
  const fixedUpTo = state.norm === 'adjustEnd' ? Math.min(state.vfix, state.vk.length) : 0;
  return state.vk.map(([t, v], i) => ({ t, v, ...(i < fixedUpTo ? { fixed: true } : {}) }));
}

// The ease of a state (the page's, or a gallery entry's settings over the defaults).
export function makeEase(s = state) {
  switch (s.e) {
    case 'sine': return app.ib.easeSine();
    case 'sineConstant': return app.ib.easeSineConstant({ k1: s.k1, k2: s.k2 });
    case 'constAccel': return app.ib.easeConstantAcceleration({ t1: s.t1, t2: s.t2 });
    case 'cubicBezier': return app.ib.cubicBezierEase(s.x1, s.y1, s.x2, s.y2);
    case 'steps': return app.ib.steps(s.n, s.jump);
    case 'penner': return app.ib.penner(s.pn);
    case 'keys': return app.ib.distanceTimeFromKeys(s.dk.map(([t, v]) => ({ t, s: v })), { monotone: s.mono });
    case 'velocity': return app.ib.distanceTimeFromVelocity(velocityKeys(), { normalize: s.norm, interpolation: s.vi });
    case 'spring': return s.sm === 'physical'
      ? app.ib.spring({ mass: s.smass, stiffness: s.sk, damping: s.sc, velocity: s.sv })
      : app.ib.spring({ duration: s.sd, bounce: s.sb });
    default: throw new RangeError(`unknown ease ${s.e}`);
  }
}

export const linspace = (n) => {
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = i / (n - 1);
  out[n - 1] = 1;
  return out;
};

export function curveSamples(c) {
  const breaks = Array.from(c.breakpoints());
  const us = [];
  const per = c.degree === 1 ? 1 : 40;
  for (let i = 0; i + 1 < breaks.length; i++) {
    for (let k = 0; k < per; k++) us.push(breaks[i] + ((breaks[i + 1] - breaks[i]) * k) / per);
  }
  us.push(breaks[breaks.length - 1]);
  return c.points(Float64Array.from(us));
}

export function buildPath(m) {
  if (state.src === 'editor') {
    const { pts, note } = usablePoints();
    if (note) m.notes.push(note);
    if (!pts.length) return;
    app.curve = makePath(pts);
    m.usedPoints = pts.length;
  } else {
    const pins = state.pins;
    if (pins.length < Math.max(2, state.deg + 1)) {
      m.notes.push(`A degree-${state.deg} fit needs at least ${state.deg + 1} pins; you have ${pins.length}. Click on the canvas to place a pin at t = ${state.pt.toFixed(2)}.`);
      return;
    }
    if (state.cp > pins.length) {
      m.notes.push(`${state.cp} control points need at least ${state.cp} pins (distinct times); you have ${pins.length}.`);
      return;
    }
    const opts = { degree: state.deg, ...(state.cp > 0 ? { controlPoints: Math.max(state.cp, state.deg + 1) } : {}) };
    app.fit = app.ib.fitPositionTime(pins.map(([t, x, y]) => ({ t, position: [x, y] })), opts);
    app.curve = app.fit.curve;
    m.fit = {
      residuals: Array.from(app.fit.residuals),
      rms: app.fit.rms,
      exact: app.fit.exact,
      controlPoints: Array.from(app.fit.controlPoints),
      onCurve: app.curve.points(Float64Array.from(pins.map((p) => p[0]))),
    };
  }
  m.samples = curveSamples(app.curve);
}

export function buildEase(m) {
  if (state.src === 'pins') {
    app.ease = app.ib.impliedDistanceTime(app.curve);
    return;
  }
  app.ease = makeEase();
  if (state.e === 'velocity') {
    m.report = app.ease.normalization;
    app.userEase = app.ib.distanceTimeFromVelocity(velocityKeys(), { normalize: 'none', interpolation: state.vi });
  }
  if (state.e === 'spring') {
    const kind = app.ease.dampingRatio < 1 ? 'under-damped' : app.ease.dampingRatio === 1 ? 'critically damped' : 'over-damped';
    m.springInfo = (`Spring: stiffness ${app.ease.stiffness.toFixed(1)}, damping ${app.ease.damping.toFixed(2)}, damping ratio ${app.ease.dampingRatio.toFixed(3)} (${kind}); `
      + `t = 1 is ${app.ease.duration.toFixed(3)} s of the spring, settled within 0.001 after ${app.ease.settleTime.toFixed(3)} s.`);
  }
}

export function build() {
  disposeAll();
  const m = { notes: [], samples: null, plots: null, ticks: null, exports: null, fit: null, report: null, usedPoints: 0, springInfo: null };
  app.model = m;
  try {
    buildPath(m);
  } catch (err) {
    disposeAll();
    m.error = describeError(err);
    return;
  }
  if (!app.curve) return;
  try {
    buildEase(m);
    app.motion = app.ib.motion(app.curve, app.ease);
  } catch (err) {
    app.motion?.dispose();
    app.motion = null;
    m.error = describeError(err);
    return;
  }
  const ts = linspace(PLOT_SAMPLES);
  const s = app.ease.sample(ts);
  const v = new Float64Array(PLOT_SAMPLES);
  const a = new Float64Array(PLOT_SAMPLES);
  for (let i = 0; i < PLOT_SAMPLES; i++) {
    v[i] = app.ease.velocity(ts[i]);
    a[i] = app.ease.acceleration(ts[i]);
  }
  m.plots = { ts, s, v, a };
  if (state.cmp !== 'none' && state.src !== 'pins') {
    // The ease to compare with, drawn dashed in the s and v plots.
    const g = GALLERY.find((x) => x.id === state.cmp);
    const other = makeEase({ ...page.defaults(), ...g.set });
    try {
      const cv = new Float64Array(PLOT_SAMPLES);
      for (let i = 0; i < PLOT_SAMPLES; i++) cv[i] = other.velocity(ts[i]);
      m.plots.cmpS = other.sample(ts);
      m.plots.cmpV = cv;
      m.plots.cmpLabel = g.label;
    } finally {
      other.dispose();
    }
  }
  if (app.userEase) {
    const uv = new Float64Array(PLOT_SAMPLES);
    for (let i = 0; i < PLOT_SAMPLES; i++) uv[i] = app.userEase.velocity(ts[i]);
    m.plots.userV = uv;
    m.plots.userS = app.userEase.sample(ts);
  }
  const tt = linspace(state.ticks);
  m.ticks = { ts: tt, pos: app.motion.sample(tt), s: app.ease.sample(tt), dir: [] };
  for (let i = 0; i < tt.length; i++) {
    const d = app.motion.velocity(tt[i]);
    let len = Math.hypot(d[0], d[1]);
    if (len < 1e-9) {
      // At rest (ends of an ease-in/out): the direction of the path at that parameter.
      const du = app.curve.derivative(app.motion.parameter(tt[i]), 1);
      len = Math.hypot(du[0], du[1]);
      m.ticks.dir.push(len > 1e-12 ? [du[0] / len, du[1] / len] : null);
    } else {
      m.ticks.dir.push([d[0] / len, d[1] / len]);
    }
  }
  m.length = app.motion.length;
  buildExports(m);
}

export function buildExports(m) {
  const tol = Number(state.tol);
  const out = { linear: null, bezier: null, keyframes: null, errors: {} };
  try {
    const lib = app.ease.toCssLinear({ tolerance: tol });
    // As few digits as the tolerance needs (the library prints 6 significant digits).
    const short = roundedLinear(lib.stops, app.ease, tol);
    out.linear = short
      ? { css: short.css, stops: lib.stops, maxError: Math.max(short.maxError, lib.maxError), digits: short.digits, libraryChars: lib.css.length }
      : { ...lib, digits: null, libraryChars: lib.css.length };
  } catch (err) {
    out.errors.linear = describeError(err);
  }
  try {
    out.bezier = app.ease.toCssCubicBezier();
  } catch (err) {
    out.errors.bezier = describeError(err);
  }
  let mode = state.km;
  try {
    out.keyframes = app.motion.toKeyframes(mode === 'offset-path' ? { mode, tolerance: tol } : { mode });
  } catch (err) {
    // offset-path needs a 2D curve of degree <= 3: fall back to sampled transforms.
    out.errors.keyframes = describeError(err);
    mode = 'transform';
    try {
      out.keyframes = app.motion.toKeyframes({ mode });
    } catch (err2) {
      out.errors.keyframes = describeError(err2);
    }
  }
  out.mode = mode;
  m.exports = out;
}
