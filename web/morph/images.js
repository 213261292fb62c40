// SPDX-License-Identifier: MIT
// morph/images.js: the Morph page's default images, a cat (A) and a fox (B) drawn with canvas
// 2D, and a user image scaled to the working size. Each returns ImageData of s x s pixels.

// A filled polygon with corners given in unit coordinates of an s x s image.
export function fillPolygon(ctx, s, pts, fill) {
  ctx.beginPath();
  ctx.moveTo(pts[0][0] * s, pts[0][1] * s);
  for (const [x, y] of pts.slice(1)) ctx.lineTo(x * s, y * s);
  ctx.closePath();
  ctx.fillStyle = fill;
  ctx.fill();
}

export function drawCat(ctx, s) {
  const P = (x, y) => [x * s, y * s];
  const g = ctx.createRadialGradient(0.5 * s, 0.45 * s, 0.1 * s, 0.5 * s, 0.5 * s, 0.75 * s);
  g.addColorStop(0, '#d8ebf5');
  g.addColorStop(1, '#8fb9d3');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, s, s);
  const tri = (pts, fill) => fillPolygon(ctx, s, pts, fill);
  tri([[0.2, 0.42], [0.27, 0.12], [0.43, 0.3]], '#e8913a');
  tri([[0.8, 0.42], [0.73, 0.12], [0.57, 0.3]], '#e8913a');
  tri([[0.25, 0.36], [0.28, 0.19], [0.37, 0.3]], '#f4b7b0');
  tri([[0.75, 0.36], [0.72, 0.19], [0.63, 0.3]], '#f4b7b0');
  ctx.beginPath();
  ctx.ellipse(0.5 * s, 0.56 * s, 0.31 * s, 0.29 * s, 0, 0, 2 * Math.PI);
  ctx.fillStyle = '#f0a04b';
  ctx.fill();
  // Brow stripes.
  ctx.strokeStyle = '#c8742a';
  ctx.lineWidth = 0.018 * s;
  ctx.lineCap = 'round';
  for (const dx of [-0.06, 0, 0.06]) {
    ctx.beginPath();
    ctx.moveTo(...P(0.5 + dx, 0.29));
    ctx.lineTo(...P(0.5 + dx * 0.8, 0.37));
    ctx.stroke();
  }
  // Muzzle.
  ctx.beginPath();
  ctx.ellipse(0.5 * s, 0.69 * s, 0.13 * s, 0.09 * s, 0, 0, 2 * Math.PI);
  ctx.fillStyle = '#fbe3c4';
  ctx.fill();
  for (const cx of [0.38, 0.62]) {
    ctx.beginPath();
    ctx.ellipse(cx * s, 0.5 * s, 0.055 * s, 0.042 * s, 0, 0, 2 * Math.PI);
    ctx.fillStyle = '#b9dc6a';
    ctx.fill();
    ctx.lineWidth = 0.008 * s;
    ctx.strokeStyle = '#3b2a1a';
    ctx.stroke();
    ctx.beginPath();
    ctx.ellipse(cx * s, 0.5 * s, 0.013 * s, 0.036 * s, 0, 0, 2 * Math.PI);
    ctx.fillStyle = '#1b1410';
    ctx.fill();
  }
  tri([[0.47, 0.61], [0.53, 0.61], [0.5, 0.645]], '#e07a86');
  ctx.strokeStyle = '#3b2a1a';
  ctx.lineWidth = 0.01 * s;
  ctx.beginPath();
  ctx.moveTo(...P(0.5, 0.645));
  ctx.lineTo(...P(0.5, 0.675));
  ctx.quadraticCurveTo(...P(0.47, 0.715), ...P(0.44, 0.7));
  ctx.moveTo(...P(0.5, 0.675));
  ctx.quadraticCurveTo(...P(0.53, 0.715), ...P(0.56, 0.7));
  ctx.stroke();
  ctx.lineWidth = 0.006 * s;
  ctx.strokeStyle = '#fff8ee';
  for (const side of [-1, 1])
    for (const dy of [-0.02, 0.01, 0.04]) {
      ctx.beginPath();
      ctx.moveTo(...P(0.5 + side * 0.08, 0.66 + dy * 0.5));
      ctx.lineTo(...P(0.5 + side * 0.3, 0.64 + dy * 1.6));
      ctx.stroke();
    }
}

export function drawFox(ctx, s) {
  const P = (x, y) => [x * s, y * s];
  const g = ctx.createLinearGradient(0, 0, 0, s);
  g.addColorStop(0, '#f6e7cf');
  g.addColorStop(1, '#d9b98f');
  ctx.fillStyle = g;
  ctx.fillRect(0, 0, s, s);
  const poly = (pts, fill) => fillPolygon(ctx, s, pts, fill);
  poly([[0.2, 0.4], [0.25, 0.05], [0.45, 0.28]], '#d9541e');
  poly([[0.8, 0.4], [0.75, 0.05], [0.55, 0.28]], '#d9541e');
  poly([[0.25, 0.33], [0.26, 0.13], [0.38, 0.28]], '#4a2412');
  poly([[0.75, 0.33], [0.74, 0.13], [0.62, 0.28]], '#4a2412');
  // Head: wide cheeks tapering to the snout.
  ctx.beginPath();
  ctx.moveTo(...P(0.5, 0.23));
  ctx.bezierCurveTo(...P(0.7, 0.23), ...P(0.84, 0.33), ...P(0.83, 0.46));
  ctx.bezierCurveTo(...P(0.8, 0.6), ...P(0.6, 0.75), ...P(0.5, 0.87));
  ctx.bezierCurveTo(...P(0.4, 0.75), ...P(0.2, 0.6), ...P(0.17, 0.46));
  ctx.bezierCurveTo(...P(0.16, 0.33), ...P(0.3, 0.23), ...P(0.5, 0.23));
  ctx.fillStyle = '#e0662a';
  ctx.fill();
  // White cheeks and snout.
  ctx.beginPath();
  ctx.moveTo(...P(0.19, 0.5));
  ctx.quadraticCurveTo(...P(0.36, 0.56), ...P(0.5, 0.58));
  ctx.quadraticCurveTo(...P(0.64, 0.56), ...P(0.81, 0.5));
  ctx.bezierCurveTo(...P(0.76, 0.62), ...P(0.6, 0.76), ...P(0.5, 0.87));
  ctx.bezierCurveTo(...P(0.4, 0.76), ...P(0.24, 0.62), ...P(0.19, 0.5));
  ctx.fillStyle = '#fbf3e8';
  ctx.fill();
  for (const [cx, tilt] of [[0.4, -0.2], [0.6, 0.2]]) {
    ctx.beginPath();
    ctx.ellipse(cx * s, 0.45 * s, 0.055 * s, 0.028 * s, tilt, 0, 2 * Math.PI);
    ctx.fillStyle = '#f2b53a';
    ctx.fill();
    ctx.lineWidth = 0.008 * s;
    ctx.strokeStyle = '#2a160c';
    ctx.stroke();
    ctx.beginPath();
    ctx.arc(cx * s, 0.45 * s, 0.017 * s, 0, 2 * Math.PI);
    ctx.fillStyle = '#1b1410';
    ctx.fill();
  }
  ctx.beginPath();
  ctx.ellipse(0.5 * s, 0.72 * s, 0.035 * s, 0.022 * s, 0, 0, 2 * Math.PI);
  ctx.fillStyle = '#1b1410';
  ctx.fill();
  ctx.strokeStyle = '#2a160c';
  ctx.lineWidth = 0.009 * s;
  ctx.beginPath();
  ctx.moveTo(...P(0.5, 0.74));
  ctx.lineTo(...P(0.5, 0.765));
  ctx.quadraticCurveTo(...P(0.475, 0.795), ...P(0.45, 0.785));
  ctx.moveTo(...P(0.5, 0.765));
  ctx.quadraticCurveTo(...P(0.525, 0.795), ...P(0.55, 0.785));
  ctx.stroke();
}

export function drawnImage(draw, s) {
  const c = document.createElement('canvas');
  c.width = c.height = s;
  const ctx = c.getContext('2d');
  draw(ctx, s);
  return ctx.getImageData(0, 0, s, s);
}

// A user image, scaled to cover the square working size (centre crop).
export function coverImage(source, s) {
  const c = document.createElement('canvas');
  c.width = c.height = s;
  const ctx = c.getContext('2d');
  const w = source.width, h = source.height, k = Math.max(s / w, s / h);
  ctx.fillStyle = '#fdfdfb';
  ctx.fillRect(0, 0, s, s);
  ctx.drawImage(source, (s - w * k) / 2, (s - h * k) / 2, w * k, h * k);
  return ctx.getImageData(0, 0, s, s);
}
