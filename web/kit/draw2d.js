// SPDX-License-Identifier: MIT
// Drawing shared by the 2D editors (Curves, Speed): a curve through its samples and a point
// handle with its selection halo, in one style on every page.

// The curve through flat x, y samples, mapped to the screen by toScreen([x, y]).
export function strokeCurve(ctx, samples, toScreen, color) {
  ctx.strokeStyle = color;
  ctx.lineWidth = 2.6;
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  ctx.beginPath();
  for (let i = 0; i < samples.length / 2; i++) {
    const [x, y] = toScreen([samples[2 * i], samples[2 * i + 1]]);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  }
  ctx.stroke();
}

// A round point handle at screen (x, y), with a halo while selected or hovered.
export function pointHandle(ctx, x, y, { selected, hovered, radius, stroke, fill }) {
  if (selected || hovered) {
    ctx.fillStyle = selected ? 'rgba(43,111,117,0.18)' : 'rgba(29,36,48,0.08)';
    ctx.beginPath();
    ctx.arc(x, y, 15, 0, 2 * Math.PI);
    ctx.fill();
  }
  ctx.lineWidth = 1.8;
  ctx.strokeStyle = stroke;
  ctx.fillStyle = fill;
  ctx.beginPath();
  ctx.arc(x, y, radius, 0, 2 * Math.PI);
  ctx.fill();
  ctx.stroke();
}
