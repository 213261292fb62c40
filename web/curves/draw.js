// SPDX-License-Identifier: MIT
// curves/draw.js: small pure helpers of the Curves page: the tangent a new Hermite point
// gets from its neighbours (a finite difference), and the label pill drawn on the canvas.
import { ROUND } from '../kit/units.js';

export function derivedTangent(pts, i, closed) {
  const n = pts.length;
  if (n < 2) return [0, 0];
  let a, b, k;
  if (closed && n > 2) {
    a = pts[(i - 1 + n) % n];
    b = pts[(i + 1) % n];
    k = 0.5;
  } else if (i === 0) {
    a = pts[0];
    b = pts[1];
    k = 1;
  } else if (i === n - 1) {
    a = pts[n - 2];
    b = pts[n - 1];
    k = 1;
  } else {
    a = pts[i - 1];
    b = pts[i + 1];
    k = 0.5;
  }
  return [ROUND(k * (b[0] - a[0])), ROUND(k * (b[1] - a[1]))];
}

export function pill(ctx, x, y, text, color, k = 1) {
  ctx.font = `600 ${Math.round(11 * Math.max(0.85, k))}px system-ui, sans-serif`;
  const w = ctx.measureText(text).width + 10 * k;
  const h = 17 * k;
  ctx.fillStyle = 'rgba(255,255,255,0.92)';
  ctx.strokeStyle = color;
  ctx.lineWidth = 1.25;
  ctx.beginPath();
  ctx.roundRect(x - w / 2, y - h / 2, w, h, 8);
  ctx.fill();
  ctx.stroke();
  ctx.fillStyle = color;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillText(text, x, y + 0.5);
}
