// SPDX-License-Identifier: MIT
// speed/stage.js: drawing the path canvas: control polygon or pins, time ticks, fit residuals, the object and its velocity.
import { fitView } from '../kit/canvas.js';
import { strokeCurve, pointHandle } from '../kit/draw2d.js';
import { WORLD } from '../kit/units.js';
import { app, state } from './app.js';
import { COLORS } from './schema.js';

// ---- drawing: the path -----------------------------------------------------------------

export function label(ctx, x, y, text, color, align = 'left') {
  ctx.font = '600 11px system-ui, sans-serif';
  ctx.textAlign = align;
  ctx.textBaseline = 'middle';
  ctx.lineWidth = 3;
  ctx.strokeStyle = 'rgba(253,253,251,0.92)';
  ctx.strokeText(text, x, y);
  ctx.fillStyle = color;
  ctx.fillText(text, x, y);
}

export function arrow(ctx, x0, y0, x1, y1, color, width = 2) {
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 2) return;
  const ux = (x1 - x0) / len;
  const uy = (y1 - y0) / len;
  ctx.strokeStyle = color;
  ctx.fillStyle = color;
  ctx.lineWidth = width;
  ctx.beginPath();
  ctx.moveTo(x0, y0);
  ctx.lineTo(x1 - ux * 6, y1 - uy * 6);
  ctx.stroke();
  ctx.beginPath();
  ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - ux * 9 - uy * 4.5, y1 - uy * 9 + ux * 4.5);
  ctx.lineTo(x1 - ux * 9 + uy * 4.5, y1 - uy * 9 - ux * 4.5);
  ctx.closePath();
  ctx.fill();
}

// The path canvas, back to front: grid, control polygon (or the fit's), the path, time ticks,
// fit residuals, control points or pins, the object at time t, a hint on an empty canvas.
export function drawStage(ctx, { width, height }) {
  app.view = fitView(WORLD, width, height, 14);
  const k = Math.max(0.7, Math.min(1, width / 760));
  const sel = app.handles ? app.handles.selected : null;
  const hov = app.handles ? app.handles.hovered : null;
  const m = app.model;
  drawGrid(ctx);
  if (state.src === 'editor' && state.p.length > 1) drawControlPolygon(ctx);
  if (state.src === 'pins' && m?.fit?.controlPoints.length) drawFitPolygon(ctx, m.fit.controlPoints);
  if (m?.samples) drawPath(ctx, m.samples);
  if (m?.ticks) drawTimeTicks(ctx, m.ticks, k);
  if (state.src === 'pins' && m?.fit) drawResiduals(ctx, m.fit);
  if (state.src === 'editor') drawControlPoints(ctx, m, sel, hov, k);
  else drawPins(ctx, sel, hov, k);
  app.dotScreen = app.motion ? drawObject(ctx, width, k) : null;
  if (!m?.samples) drawEmptyHint(ctx, width, height);
}

// A quiet dot grid every 10 units inside the world box, and the box.
function drawGrid(ctx) {
  ctx.fillStyle = COLORS.grid;
  for (let x = WORLD[0]; x <= WORLD[2]; x += 10) {
    for (let y = WORLD[1]; y <= WORLD[3]; y += 10) {
      const [px, py] = app.view.toScreen([x, y]);
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  }
  const [gx0, gy0] = app.view.toScreen([WORLD[0], WORLD[1]]);
  const [gx1, gy1] = app.view.toScreen([WORLD[2], WORLD[3]]);
  ctx.strokeStyle = COLORS.grid;
  ctx.lineWidth = 1;
  ctx.strokeRect(gx0 + 0.5, gy0 + 0.5, gx1 - gx0 - 1, gy1 - gy0 - 1);
}

// The edited curve's control polygon, dashed.
function drawControlPolygon(ctx) {
  ctx.strokeStyle = COLORS.polygon;
  ctx.lineWidth = 1.2;
  ctx.setLineDash([5, 4]);
  ctx.beginPath();
  state.p.forEach((p, i) => {
    const [x, y] = app.view.toScreen(p);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
  if (state.closed && state.p.length > 2) ctx.closePath();
  ctx.stroke();
  ctx.setLineDash([]);
}

// The fitted B-spline's control polygon and points (c: x, y pairs), faint.
function drawFitPolygon(ctx, c) {
  ctx.strokeStyle = '#cfd4da';
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 4]);
  ctx.beginPath();
  for (let i = 0; i < c.length / 2; i++) {
    const [x, y] = app.view.toScreen([c[2 * i], c[2 * i + 1]]);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
  ctx.setLineDash([]);
  ctx.strokeStyle = '#b9c0c8';
  for (let i = 0; i < c.length / 2; i++) {
    const [x, y] = app.view.toScreen([c[2 * i], c[2 * i + 1]]);
    ctx.strokeRect(x - 3, y - 3, 6, 6);
  }
}

// The path through its samples (s: x, y pairs).
function drawPath(ctx, s) {
  strokeCurve(ctx, s, (p) => app.view.toScreen(p), COLORS.curve);
}

// Ticks at equal steps of time (Fig. 40): close together where the object is slow.
function drawTimeTicks(ctx, { pos, dir, ts }, k) {
  let last = [0, -1];
  ctx.strokeStyle = COLORS.tick;
  ctx.lineCap = 'butt';
  for (let i = 0; i < ts.length; i++) {
    const d = dir[i] || last;
    last = d;
    const [x, y] = app.view.toScreen([pos[2 * i], pos[2 * i + 1]]);
    const major = i === 0 || i === ts.length - 1;
    const h = (major ? 9 : 6) * k;
    ctx.lineWidth = major ? 2.4 : 1.8;
    ctx.beginPath();
    ctx.moveTo(x - d[1] * h, y + d[0] * h);
    ctx.lineTo(x + d[1] * h, y - d[0] * h);
    ctx.stroke();
  }
}

// Residuals of the position-time fit: each pin to the fitted point at its time.
function drawResiduals(ctx, fit) {
  const on = fit.onCurve;
  state.pins.forEach(([, x, y], i) => {
    const [px, py] = app.view.toScreen([x, y]);
    const [cx, cy] = app.view.toScreen([on[2 * i], on[2 * i + 1]]);
    const r = fit.residuals[i];
    if (Math.hypot(px - cx, py - cy) > 1.5) {
      ctx.strokeStyle = COLORS.residual;
      ctx.lineWidth = 1.6;
      ctx.setLineDash([3, 3]);
      ctx.beginPath();
      ctx.moveTo(px, py);
      ctx.lineTo(cx, cy);
      ctx.stroke();
      ctx.setLineDash([]);
      ctx.fillStyle = COLORS.residual;
      ctx.beginPath();
      ctx.arc(cx, cy, 2.5, 0, 2 * Math.PI);
      ctx.fill();
    }
    if (r > 0.005) label(ctx, px + 11, py + 3, `Δ ${r.toFixed(2)}`, COLORS.residual);
  });
}

// The edited curve's control points (those the curve does not use yet drawn faint).
function drawControlPoints(ctx, m, sel, hov, k) {
  state.p.forEach((p, i) => {
    const [x, y] = app.view.toScreen(p);
    const id = `p${i}`;
    const unused = m && m.usedPoints ? i >= m.usedPoints : false;
    const anchor = state.pf !== 'bezier' || i % 3 === 0;
    pointHandle(ctx, x, y, {
      selected: id === sel,
      hovered: id === hov,
      radius: (anchor ? 6 : 5) * k,
      stroke: unused ? COLORS.polygon : id === sel ? COLORS.selected : COLORS.pointStroke,
      fill: id === sel ? COLORS.selected : COLORS.point,
    });
  });
}

// The position-time pins: diamonds labelled with their time.
function drawPins(ctx, sel, hov, k) {
  state.pins.forEach(([t, x, y], i) => {
    const [px, py] = app.view.toScreen([x, y]);
    const id = `q${i}`;
    if (id === sel || id === hov) {
      ctx.fillStyle = id === sel ? 'rgba(184,97,44,0.18)' : 'rgba(29,36,48,0.08)';
      ctx.beginPath();
      ctx.arc(px, py, 15, 0, 2 * Math.PI);
      ctx.fill();
    }
    const r = 7 * k;
    ctx.fillStyle = id === sel ? COLORS.pin : '#fff';
    ctx.strokeStyle = COLORS.pin;
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.moveTo(px, py - r);
    ctx.lineTo(px + r, py);
    ctx.lineTo(px, py + r);
    ctx.lineTo(px - r, py);
    ctx.closePath();
    ctx.fill();
    ctx.stroke();
    label(ctx, px + 11, py - 11, `t ${t.toFixed(2)}`, COLORS.pin);
  });
}

// The object at time t with its velocity arrow (capped in length); returns its screen point.
function drawObject(ctx, width, k) {
  const t = state.t;
  const p = app.motion.position(t);
  const vel = app.motion.velocity(t);
  const [x, y] = app.view.toScreen(p);
  const scale = (app.view.scale * 0.12);
  let vx = vel[0] * scale;
  let vy = vel[1] * scale;
  const vl = Math.hypot(vx, vy);
  const cap = Math.min(120, width * 0.14);
  if (vl > cap) {
    vx *= cap / vl;
    vy *= cap / vl;
  }
  arrow(ctx, x, y, x + vx, y + vy, 'rgba(63,111,193,0.85)', 2);
  ctx.fillStyle = 'rgba(184,97,44,0.18)';
  ctx.beginPath();
  ctx.arc(x, y, 15 * k, 0, 2 * Math.PI);
  ctx.fill();
  ctx.fillStyle = COLORS.dot;
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 2.5;
  ctx.beginPath();
  ctx.arc(x, y, 8 * k, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
  return [x, y];
}

// What to do on a canvas with no path yet.
function drawEmptyHint(ctx, width, height) {
  ctx.fillStyle = '#98a2b0';
  ctx.font = '14px system-ui, sans-serif';
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(state.src === 'pins' ? 'place pins: click on the canvas' : 'add points: click on the canvas', width / 2, height / 2);
}
