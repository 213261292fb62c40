// SPDX-License-Identifier: MIT
// curves/extras.js: the Curves page's teaching extras (toggles in the "At a point u" card):
// the tangent P'(u) and acceleration P''(u) at the chosen u, a curvature comb, the de
// Casteljau construction of the segment holding u, and the family's basis functions plotted
// under the curve with u marked. The maths is in curves/pointu.js.
import { slider, toggle } from '../kit/controls.js';
import { plot } from '../kit/plot.js';
import { basisFunctions, curvatureComb, deCasteljau, familyMaker, paramOf, pointAt } from './pointu.js';

export const EXTRA_COLORS = { tangent: '#2b6f75', accel: '#b8612c', comb: '#6a4c93', dc: ['#3f6fc1', '#2f8a57', '#a88a12', '#c2413b', '#8a63c9', '#2b8a8f', '#5f6b7a'] };
const BASIS_COLORS = ['#3f6fc1', '#c2413b', '#2f8a57', '#d97a26', '#8a63c9', '#2b8a8f', '#a88a12', '#c2417e', '#5f6b7a', '#6b7a1f'];

export const anyExtra = (s) => s.tv || s.comb || s.dc || s.basis;

// What the extras draw for the curve built from pts (null parts when their toggle is off).
export function computeExtras(ib, curve, state, pts) {
  if (!anyExtra(state)) return null;
  const u = paramOf(curve, state.at);
  return {
    at: pointAt(curve, u),
    comb: state.comb ? curvatureComb(curve, state.cs) : null,
    dc: state.dc ? deCasteljau(curve, u) : null,
    basis: state.basis ? basisFunctions(familyMaker(ib, state), pts.length, {
      domain: curve.domain, hermite: state.f === 'hermite', uniform: state.f === 'catmullRom' && state.alpha !== 0,
    }) : null,
  };
}

function arrow(ctx, a, b, color, width) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const len = Math.hypot(dx, dy);
  if (len < 1) return;
  ctx.strokeStyle = ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
  const ux = dx / len, uy = dy / len, h = Math.min(10, len / 2);
  ctx.beginPath();
  ctx.moveTo(b[0], b[1]);
  ctx.lineTo(b[0] - h * ux + 0.5 * h * uy, b[1] - h * uy - 0.5 * h * ux);
  ctx.lineTo(b[0] - h * ux - 0.5 * h * uy, b[1] - h * uy + 0.5 * h * ux);
  ctx.closePath();
  ctx.fill();
}

function drawComb(ctx, toScreen, comb, k) {
  const { base, tip } = comb;
  const n = base.length / 2;
  ctx.strokeStyle = EXTRA_COLORS.comb;
  ctx.globalAlpha = 0.55;
  ctx.lineWidth = 1 * k;
  ctx.beginPath();
  for (let i = 0; i < n; i++) {
    ctx.moveTo(...toScreen([base[2 * i], base[2 * i + 1]]));
    ctx.lineTo(...toScreen([tip[2 * i], tip[2 * i + 1]]));
  }
  ctx.stroke();
  ctx.globalAlpha = 1;
  ctx.lineWidth = 1.4 * k;
  ctx.beginPath();
  for (let i = 0; i < n; i++) ctx[i ? 'lineTo' : 'moveTo'](...toScreen([tip[2 * i], tip[2 * i + 1]]));
  ctx.stroke();
}

function drawDeCasteljau(ctx, toScreen, dc, k) {
  dc.levels.forEach((level, li) => {
    const color = EXTRA_COLORS.dc[li % EXTRA_COLORS.dc.length];
    const sp = level.map(toScreen);
    ctx.strokeStyle = ctx.fillStyle = color;
    ctx.lineWidth = 1.3 * k;
    ctx.setLineDash(li === 0 ? [5, 4] : []);
    ctx.beginPath();
    sp.forEach((p, i) => ctx[i ? 'lineTo' : 'moveTo'](p[0], p[1]));
    ctx.stroke();
    ctx.setLineDash([]);
    for (const p of sp) {
      ctx.beginPath();
      ctx.arc(p[0], p[1], (li === dc.levels.length - 1 ? 5 : 3) * k, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
}

// On the stage, over the curve: the comb, the de Casteljau levels, the point at u and its
// vectors P'(u)/3 and P''(u)/6 (for a cubic segment at its start, B1 - B0 and B0 - 2B1 + B2).
export function drawExtras(ctx, toScreen, extras, state, k) {
  if (!extras) return;
  if (extras.comb) drawComb(ctx, toScreen, extras.comb, k);
  if (extras.dc) drawDeCasteljau(ctx, toScreen, extras.dc, k);
  const { p, d1, d2 } = extras.at;
  const ps = toScreen(p);
  if (state.tv) {
    arrow(ctx, ps, toScreen([p[0] + d2[0] / 6, p[1] + d2[1] / 6]), EXTRA_COLORS.accel, 2.2 * k);
    arrow(ctx, ps, toScreen([p[0] + d1[0] / 3, p[1] + d1[1] / 3]), EXTRA_COLORS.tangent, 2.6 * k);
  }
  ctx.fillStyle = '#1d2430';
  ctx.strokeStyle = '#ffffff';
  ctx.lineWidth = 2;
  ctx.beginPath();
  ctx.arc(ps[0], ps[1], 5.5 * k, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}

// The basis canvas: every point's weight w_i(u) (Hermite: tangent weights dashed), u marked.
export function drawBasis(ctx, { width, height }, extras, domain) {
  const b = extras?.basis;
  if (!b) return;
  const xs = Array.from(b.us);
  let lo = 0, hi = 1;
  for (const w of [...b.points, ...(b.tangents || [])]) for (const v of w) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  const series = b.points.map((w, i) => ({ xs, ys: Array.from(w), color: BASIS_COLORS[i % BASIS_COLORS.length], width: 1.6 }));
  if (b.tangents) b.tangents.forEach((w, i) => series.push({ xs, ys: Array.from(w), color: BASIS_COLORS[i % BASIS_COLORS.length], width: 1.2, dash: [4, 3] }));
  plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: domain, yRange: [lo, hi], xLabel: 'u', yLabel: 'weight',
    vlines: [{ x: extras.at.u, color: '#1d2430', dash: [] }],
    series,
  });
}

// The card's controls: the u slider, the four toggles and the comb's scale.
export function buildExtraControls(parent, state, make, onChange) {
  const n2 = (v) => Number(v).toFixed(2);
  make(parent, slider(state, 'at', { label: 'Point u (share of the domain)', min: 0, max: 1, step: 0.005, format: (v) => Number(v).toFixed(3), onChange }));
  const tg = document.createElement('div');
  tg.className = 'toggles';
  parent.append(tg);
  make(tg, toggle(state, 'tv', { label: 'Tangent and acceleration', title: "P'(u)/3 (teal) and P''(u)/6 (orange) at the point", onChange }));
  make(tg, toggle(state, 'comb', { label: 'Curvature comb', title: 'Normals away from the centre of curvature, scale × curvature long', onChange }));
  make(tg, toggle(state, 'dc', { label: 'de Casteljau', title: "The construction at u on the segment's Bezier control points", onChange }));
  make(tg, toggle(state, 'basis', { label: 'Basis functions', title: 'Each control point\'s weight w_i(u), plotted under the curve', onChange }));
  make(parent, slider(state, 'cs', { label: 'Comb scale', min: 20, max: 2000, step: 10, format: (v) => n2(v).replace(/\.00$/, ''), onChange }));
}

// The read-out under the controls: u, the vectors and the curvature.
export function extrasReadout(el, extras, state) {
  if (!extras) {
    el.textContent = '';
    return;
  }
  const { u, d1, d2, curvature } = extras.at;
  const f = (v) => v.toFixed(2);
  el.textContent = `u = ${u.toFixed(3)} · P′ = (${f(d1[0])}, ${f(d1[1])}) · P″ = (${f(d2[0])}, ${f(d2[1])}) · curvature ${curvature.toExponential(3)}` +
    (extras.dc ? ` · de Casteljau on segment ${extras.dc.segment}, t = ${extras.dc.t.toFixed(3)}` : '') +
    (extras.basis?.uniform ? ' · basis shown for uniform knots (α = 0): with α > 0 the weights depend on the points' : '');
}
