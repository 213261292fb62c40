// SPDX-License-Identifier: MIT
// speed/plots.js: drawing the s / v / a plots and the key editor.
import { plot } from '../kit/plot.js';
import { app, state } from './app.js';
import { COLORS } from './schema.js';

// ---- drawing: the three plots ------------------------------------------------------------

export const plotInfo = { s: null, v: null, a: null }; // last plot() result per canvas, for pointer input

// The cubic-bezier() ease's two inner control points [[x1, y1], [x2, y2]] when they can be
// dragged on the s plot (the cubicBezier family on the path editor), else null.
export function bezierHandles() {
  if (state.e !== 'cubicBezier' || state.src === 'pins') return null;
  return [[state.x1, state.y1], [state.x2, state.y2]];
}

// As cubic-bezier.com draws them: a line from each end of the curve to its handle.
function drawBezierHandles(ctx, info, bz) {
  const ends = [[0, 0], [1, 1]];
  ctx.save();
  for (let i = 0; i < 2; i++) {
    const [ax, ay] = info.toScreen(...ends[i]);
    const [hx, hy] = info.toScreen(...bz[i]);
    ctx.strokeStyle = COLORS.user;
    ctx.lineWidth = 1.5;
    ctx.beginPath();
    ctx.moveTo(ax, ay);
    ctx.lineTo(hx, hy);
    ctx.stroke();
    ctx.fillStyle = '#fff';
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(hx, hy, 6, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }
  ctx.restore();
}

export function range(arrays, lo, hi, pad = 0.08) {
  let a = lo;
  let b = hi;
  for (const arr of arrays) {
    if (!arr) continue;
    for (const v of arr) {
      if (Number.isFinite(v)) {
        if (v < a) a = v;
        if (v > b) b = v;
      }
    }
  }
  if (!(b > a)) b = a + 1;
  const p = (b - a) * pad;
  return [a - (a < lo ? p : 0), b + p];
}

export function valueText(v) {
  if (!Number.isFinite(v)) return String(v);
  const a = Math.abs(v);
  return a >= 100 ? v.toFixed(0) : a >= 10 ? v.toFixed(1) : v.toFixed(3);
}

export function drawPlot(which) {
  return (ctx, { width, height }) => {
    const m = app.model;
    if (!m?.plots) {
      plotInfo[which] = null;
      if (which === 's') {
        ctx.fillStyle = '#98a2b0';
        ctx.font = '13px system-ui, sans-serif';
        ctx.textAlign = 'center';
        ctx.textBaseline = 'middle';
        ctx.fillText('no motion', width / 2, height / 2);
      }
      return;
    }
    const { ts, s, v, a, userV, userS, cmpS, cmpV } = m.plots;
    const bz = bezierHandles();
    const xs = ts;
    const t = state.t;
    let spec;
    let cur;
    if (which === 's') {
      cur = app.ease.at(t);
      spec = {
        // Autoscaled to everything drawn: overshooting eases (back, elastic, springs) and the
        // cubic-bezier handles stay inside.
        yRange: range([s, userS, cmpS, bz ? [bz[0][1], bz[1][1]] : null], 0, 1),
        yLabel: 's / L',
        series: [
          { xs: [0, 1], ys: [0, 1], color: '#d6d2c6', dash: [4, 4], width: 1 },
          ...(cmpS ? [{ xs, ys: cmpS, color: COLORS.cmp, dash: [6, 4], width: 1.6 }] : []),
          ...(userS ? [{ xs, ys: userS, color: COLORS.user, dash: [5, 4], width: 1.3 }] : []),
          { xs, ys: s, color: COLORS.s, width: 2 },
          { xs: m.ticks.ts, ys: m.ticks.s, color: COLORS.tick, width: 0, dots: 2.6 },
        ],
      };
    } else if (which === 'v') {
      cur = app.ease.velocity(t);
      spec = {
        yRange: range([v, userV, cmpV], 0, 1),
        yLabel: 'v = ds/dt',
        series: [
          ...(cmpV ? [{ xs, ys: cmpV, color: COLORS.cmp, dash: [6, 4], width: 1.6 }] : []),
          ...(userV ? [{ xs, ys: userV, color: COLORS.user, dash: [5, 4], width: 1.3 }] : []),
          { xs, ys: v, color: COLORS.v, width: 2 },
        ],
      };
    } else {
      cur = app.ease.acceleration(t);
      spec = {
        yRange: range([a], 0, 0.5),
        yLabel: 'a = d²s/dt²',
        xLabel: 't (normalized time)',
        series: [{ xs, ys: a, color: COLORS.a, width: 2 }],
      };
    }
    const color = which === 's' ? COLORS.s : which === 'v' ? COLORS.v : COLORS.a;
    const zero = spec.yRange[0] < 0 && spec.yRange[1] > 0;
    const info = plot(ctx, { x: 0, y: 0, width, height }, {
      xRange: [0, 1],
      ...spec,
      vlines: [{ x: t, color: COLORS.dot, dash: [] }],
    });
    if (zero) {
      const [, zy] = info.toScreen(0, 0);
      ctx.strokeStyle = '#c9c5b9';
      ctx.lineWidth = 1;
      ctx.beginPath();
      ctx.moveTo(info.area.left, Math.round(zy) + 0.5);
      ctx.lineTo(info.area.left + info.area.width, Math.round(zy) + 0.5);
      ctx.stroke();
    }
    if (which === 's' && bz) drawBezierHandles(ctx, info, bz);
    const [cx, cy] = info.toScreen(t, cur);
    const inside = cy >= info.area.top - 4 && cy <= info.area.top + info.area.height + 4;
    if (inside) {
      ctx.fillStyle = color;
      ctx.strokeStyle = '#fff';
      ctx.lineWidth = 2;
      ctx.beginPath();
      ctx.arc(cx, cy, 4.5, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
    // Cursor handle on the top edge and the value read-out.
    ctx.fillStyle = COLORS.dot;
    ctx.beginPath();
    ctx.moveTo(cx - 5, info.area.top - 6);
    ctx.lineTo(cx + 5, info.area.top - 6);
    ctx.lineTo(cx, info.area.top);
    ctx.closePath();
    ctx.fill();
    // The value at the cursor sits beside the plot, never on its curves.
    const out = document.getElementById(`readout-${which}`);
    if (out) {
      out.textContent = `${which}(${t.toFixed(2)}) = ${valueText(cur)}`;
      out.style.color = color;
    }
    plotInfo[which] = { ...info, cursorX: info.toScreen(t, 0)[0] };
  };
}

// ---- drawing: the key editor -------------------------------------------------------------


export function keyRows() {
  return state.e === 'velocity' ? state.vk : state.dk;
}

export function drawKeys(ctx, { width, height }) {
  app.keysInfo = null;
  const vel = state.e === 'velocity';
  const rows = keyRows();
  const m = app.model;
  const series = [];
  let ys = [rows.map((r) => r[1])];
  if (m?.plots) {
    if (vel) {
      if (m.plots.userV) series.push({ xs: m.plots.ts, ys: m.plots.userV, color: COLORS.user, dash: [5, 4], width: 1.5 });
      series.push({ xs: m.plots.ts, ys: m.plots.v, color: COLORS.v, width: 2 });
      ys.push(m.plots.v, m.plots.userV);
      if (m.report) {
        const nv = Array.from(m.report.velocities);
        series.push({ xs: rows.map((r) => r[0]), ys: nv, color: COLORS.v, width: 0, dots: 3 });
        ys.push(nv);
      }
    } else {
      series.push({ xs: m.plots.ts, ys: m.plots.s, color: COLORS.s, width: 2 });
      ys.push(m.plots.s);
    }
  }
  const yRange = range(ys, vel ? 0 : 0, vel ? 1 : 1, 0.12);
  const info = plot(ctx, { x: 0, y: 0, width, height }, {
    xRange: [0, 1],
    yRange,
    xLabel: 't',
    yLabel: vel ? 'v (drag the keys)' : 's (drag the keys)',
    series,
  });
  app.keysInfo = info;
  const sel = app.keyHandles ? app.keyHandles.selected : null;
  const fixedUpTo = vel && state.norm === 'adjustEnd' ? Math.min(state.vfix, rows.length) : 0;
  rows.forEach(([t, v], i) => {
    const [x, y] = info.toScreen(t, v);
    const id = `k${i}`;
    if (id === sel) {
      ctx.fillStyle = 'rgba(184,97,44,0.18)';
      ctx.beginPath();
      ctx.arc(x, y, 13, 0, 2 * Math.PI);
      ctx.fill();
    }
    ctx.lineWidth = 2;
    ctx.strokeStyle = COLORS.user;
    ctx.fillStyle = id === sel ? COLORS.user : '#fff';
    ctx.beginPath();
    if (i < fixedUpTo) ctx.rect(x - 5, y - 5, 10, 10);
    else ctx.arc(x, y, 5.5, 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  });
}
