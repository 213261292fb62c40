// SPDX-License-Identifier: MIT
// shapes/draw.js: the Shapes page's picture: the correspondence lines, the key shapes with
// their original (filled) and inserted (hollow) vertices, the in-between at t, and the pins
// with their paths over t. drawShapes(ctx, size, scene) draws scene { view (kit/canvas.js
// fitView), state (the page's), keys (its key point lists), shown (the last good build,
// shapes/build.js, or null), frame (the in-between shown), selected (the selected handle) }.
import { WORLD } from '../kit/units.js';

// Drawing a long outline costs the page's thread more than the eye can tell apart: at most
// this many of its vertices are drawn (every k-th), for resampled keys at most one
// correspondence line per LINE_SPACING px of canvas width (and MAX_LINES), and vertex dots
// only up to MAX_DOTS vertices.
const MAX_DRAWN = 1500;
const MAX_LINES = 240;
const LINE_SPACING = 3.5;
const MAX_DOTS = 600;
export const KEY_COLORS = ['#2563eb', '#d97706', '#059669', '#9333ea'];
export const COLORS = {
  bg: '#fdfdfb', grid: '#e6e3da', line: 'rgba(95, 107, 122, 0.45)', ink: '#1d2430',
  fill: 'rgba(43, 111, 117, 0.13)', pin: '#b8612c', trail: 'rgba(184, 97, 44, 0.55)',
};

// Draws at most MAX_DRAWN of the vertices (every k-th, the last one always).
function outline(ctx, view, flatOrPts, closed) {
  const get = ArrayBuffer.isView(flatOrPts) ? (i) => [flatOrPts[2 * i], flatOrPts[2 * i + 1]] : (i) => flatOrPts[i];
  const n = ArrayBuffer.isView(flatOrPts) ? flatOrPts.length / 2 : flatOrPts.length;
  const step = Math.ceil(n / MAX_DRAWN);
  ctx.beginPath();
  for (let i = 0; i < n; i = i === n - 1 ? n : Math.min(i + step, n - 1)) {
    const [x, y] = view.toScreen(get(i));
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  if (closed) ctx.closePath();
}

export function drawShapes(ctx, { width, height }, { view, state, keys: ks, shown, frame, selected: sel }) {
  const path = (flatOrPts, closed) => outline(ctx, view, flatOrPts, closed);
  ctx.fillStyle = COLORS.bg;
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = COLORS.grid;
  for (let x = WORLD[0]; x <= WORLD[2]; x += 10)
    for (let y = WORLD[1]; y <= WORLD[3]; y += 10) {
      const [px, py] = view.toScreen([x, y]);
      ctx.fillRect(px - 1, py - 1, 2, 2);
    }
  const corr = shown?.corr;

  // Correspondence lines between consecutive keys (Fig. 124's association); of resampled
  // keys a few hundred, evenly spread.
  if (corr && state.ln) {
    ctx.strokeStyle = COLORS.line;
    ctx.lineWidth = 1;
    ctx.beginPath();
    const step = shown.resampled ? Math.ceil(corr.count / Math.min(MAX_LINES, width / LINE_SPACING)) : 1;
    for (let k = 0; k + 1 < corr.keys.length; k++)
      for (let i = 0; i < corr.count; i += step) {
        const [ax, ay] = view.toScreen([corr.keys[k][2 * i], corr.keys[k][2 * i + 1]]);
        const [bx, by] = view.toScreen([corr.keys[k + 1][2 * i], corr.keys[k + 1][2 * i + 1]]);
        ctx.moveTo(ax, ay);
        ctx.lineTo(bx, by);
      }
    ctx.stroke();
  }

  // Key shapes: outline, original vertices filled, inserted ones hollow (for keys as drawn, of
  // up to MAX_DOTS common vertices); vertex 0 marked.
  const hollow = corr && !shown.resampled && corr.count <= MAX_DOTS;
  if (state.sk)
    ks.forEach((pts, k) => {
      const color = KEY_COLORS[k];
      ctx.strokeStyle = color;
      ctx.globalAlpha = 0.75;
      ctx.lineWidth = 1.5;
      path(pts, state.cl);
      ctx.stroke();
      ctx.globalAlpha = 1;
      if (hollow && k < corr.keys.length)
        for (let i = 0; i < corr.count; i++) {
          if (corr.original[k][i] >= 0) continue;
          const [x, y] = view.toScreen([corr.keys[k][2 * i], corr.keys[k][2 * i + 1]]);
          ctx.beginPath();
          ctx.arc(x, y, 2.6, 0, 2 * Math.PI);
          ctx.strokeStyle = color;
          ctx.lineWidth = 1.2;
          ctx.fillStyle = COLORS.bg;
          ctx.fill();
          ctx.stroke();
        }
      pts.forEach((p, j) => {
        const [x, y] = view.toScreen(p);
        const id = `k${k}:${j}`;
        ctx.beginPath();
        ctx.arc(x, y, id === sel ? 6.5 : j === 0 ? 5 : 4, 0, 2 * Math.PI);
        ctx.fillStyle = color;
        ctx.fill();
        if (j === 0 || id === sel) {
          ctx.strokeStyle = COLORS.ink;
          ctx.lineWidth = id === sel ? 2 : 1;
          ctx.stroke();
        }
      });
    });

  // The in-between at t.
  if (frame) {
    path(frame, state.cl);
    if (state.cl) {
      ctx.fillStyle = COLORS.fill;
      ctx.fill();
    }
    ctx.strokeStyle = COLORS.ink;
    ctx.lineWidth = 2.5;
    ctx.lineJoin = 'round';
    ctx.stroke();
    ctx.fillStyle = COLORS.ink;
    for (let i = 0; i < frame.length / 2 && frame.length <= 2 * MAX_DOTS; i++) {
      const [x, y] = view.toScreen([frame[2 * i], frame[2 * i + 1]]);
      ctx.fillRect(x - 1.5, y - 1.5, 3, 3);
    }
  }

  // Pins: the pinned vertex's path over t, its keys (squares), where it is now.
  if (shown && frame) {
    const { si, trails } = shown;
    shown.pins.forEach((p, q) => {
      ctx.strokeStyle = COLORS.trail;
      ctx.setLineDash([5, 4]);
      ctx.lineWidth = 1.5;
      path(trails[q], false);
      ctx.stroke();
      ctx.setLineDash([]);
      const [x, y] = view.toScreen([frame[2 * p.index], frame[2 * p.index + 1]]);
      ctx.beginPath();
      ctx.arc(x, y, 6, 0, 2 * Math.PI);
      ctx.strokeStyle = COLORS.pin;
      ctx.lineWidth = 2.5;
      ctx.stroke();
    });
    state.pins.forEach(([i, t, px, py], r) => {
      if (i >= si.vertexCount) return;
      const [x, y] = view.toScreen([px, py]);
      const id = `p${r}`;
      const s = id === sel ? 7 : 5;
      ctx.fillStyle = COLORS.pin;
      ctx.fillRect(x - s, y - s, 2 * s, 2 * s);
      ctx.fillStyle = COLORS.ink;
      ctx.font = '11px system-ui, sans-serif';
      ctx.fillText(`t=${t.toFixed(2)}`, x + 8, y - 6);
    });
  }
}
