// SPDX-License-Identifier: MIT
// kit/plot.js: a tiny 2D line/dot plot with axes, for canvases set up by kit/canvas.js.
//
// plot(ctx, { x, y, width, height }, {
//   xRange: [x0, x1], yRange: [y0, y1], xLabel, yLabel, xTicks, yTicks (values),
//   series: [{ xs, ys, color, width, dash, dots: radius }]   xs, ys: arrays of numbers
//   vlines: [{ x, color, dash }]
//   yDown: true draws y increasing downwards (a canvas's y, to match a picture above it)
// }) draws in CSS pixels and returns { toScreen(x, y), toData(px, py), area } for overlays
// and pointer input (area: the plotting rectangle { left, top, width, height }).

const fmt = (v) => {
  const a = Math.abs(v);
  if (a === 0) return '0';
  if (a >= 100) return v.toFixed(0);
  if (a >= 10) return v.toFixed(1).replace(/\.0$/, '');
  return v.toFixed(2).replace(/\.?0+$/, '');
};

export function niceTicks(lo, hi, count = 5) {
  if (!(hi > lo)) return [lo];
  const raw = (hi - lo) / count;
  const mag = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * mag).find((s) => s >= raw) || raw;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + step * 1e-9; v += step) out.push(+v.toFixed(12));
  return out;
}

export function plot(ctx, box, spec) {
  const { x, y, width, height } = box;
  const {
    xRange, yRange, xLabel = '', yLabel = '', series = [], vlines = [],
    ink = '#475467', grid = '#eceae4', font = '11px system-ui, sans-serif',
  } = spec;
  const padL = 50, padR = 10, padT = 10, padB = 30;
  const w = Math.max(10, width - padL - padR);
  const h = Math.max(10, height - padT - padB);
  const [x0, x1] = xRange;
  const [y0, y1] = yRange;
  const sx = (v) => x + padL + ((v - x0) / (x1 - x0 || 1)) * w;
  const down = !!spec.yDown;
  const sy = (v) => (down ? y + padT + ((v - y0) / (y1 - y0 || 1)) * h : y + padT + h - ((v - y0) / (y1 - y0 || 1)) * h);

  ctx.save();
  ctx.font = font;
  ctx.lineWidth = 1;
  const xTicks = spec.xTicks || niceTicks(x0, x1, Math.max(2, Math.floor(w / 60)));
  const yTicks = spec.yTicks || niceTicks(y0, y1, Math.max(2, Math.floor(h / 36)));
  ctx.strokeStyle = grid;
  ctx.fillStyle = ink;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  for (const t of xTicks) {
    const px = Math.round(sx(t)) + 0.5;
    ctx.beginPath();
    ctx.moveTo(px, y + padT);
    ctx.lineTo(px, y + padT + h);
    ctx.stroke();
    ctx.fillText(fmt(t), px, y + padT + h + 4);
  }
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  for (const t of yTicks) {
    const py = Math.round(sy(t)) + 0.5;
    ctx.beginPath();
    ctx.moveTo(x + padL, py);
    ctx.lineTo(x + padL + w, py);
    ctx.stroke();
    ctx.fillText(fmt(t), x + padL - 5, py);
  }
  ctx.strokeStyle = ink;
  ctx.beginPath();
  ctx.moveTo(x + padL + 0.5, y + padT);
  ctx.lineTo(x + padL + 0.5, y + padT + h + 0.5);
  ctx.lineTo(x + padL + w, y + padT + h + 0.5);
  ctx.stroke();
  ctx.textAlign = 'center';
  ctx.textBaseline = 'bottom';
  if (xLabel) ctx.fillText(xLabel, x + padL + w / 2, y + height);
  if (yLabel) {
    ctx.save();
    ctx.translate(x + 7, y + padT + h / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(yLabel, 0, 0);
    ctx.restore();
  }

  ctx.save();
  ctx.beginPath();
  ctx.rect(x + padL, y + padT - 4, w + 4, h + 8);
  ctx.clip();
  for (const v of vlines) {
    ctx.strokeStyle = v.color || grid;
    ctx.setLineDash(v.dash || [3, 3]);
    ctx.beginPath();
    ctx.moveTo(Math.round(sx(v.x)) + 0.5, y + padT);
    ctx.lineTo(Math.round(sx(v.x)) + 0.5, y + padT + h);
    ctx.stroke();
  }
  for (const s of series) {
    const n = Math.min(s.xs.length, s.ys.length);
    if (s.width !== 0) {
      ctx.strokeStyle = s.color || ink;
      ctx.lineWidth = s.width || 1.5;
      ctx.setLineDash(s.dash || []);
      ctx.beginPath();
      for (let i = 0; i < n; i++) {
        const px = sx(s.xs[i]);
        const py = sy(s.ys[i]);
        if (i === 0) ctx.moveTo(px, py);
        else ctx.lineTo(px, py);
      }
      ctx.stroke();
    }
    if (s.dots) {
      ctx.fillStyle = s.color || ink;
      for (let i = 0; i < n; i++) {
        ctx.beginPath();
        ctx.arc(sx(s.xs[i]), sy(s.ys[i]), s.dots, 0, 2 * Math.PI);
        ctx.fill();
      }
    }
  }
  ctx.restore();
  ctx.restore();
  return {
    toScreen: (vx, vy) => [sx(vx), sy(vy)],
    // The inverse, for pointer input: CSS pixels -> data values.
    toData: (px, py) => [x0 + ((px - x - padL) / w) * (x1 - x0), y0 + ((down ? py - y - padT : y + padT + h - py) / h) * (y1 - y0)],
    // The plotting area in CSS pixels.
    area: { left: x + padL, top: y + padT, width: w, height: h },
  };
}
