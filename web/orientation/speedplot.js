// SPDX-License-Identifier: MIT
// orientation/speedplot.js: the Orientation page's angular speed plot, |omega(u)| of each
// method against u with the keys as dashed lines and a cursor at the current u.
//
// angularSpeedPlot(methods) -> { draw(ctx, { width, height, dpr }, model, u), toData(px, py),
//   drawn }. The plot without its cursor is drawn into an offscreen canvas once per model and
//   size; each frame (every frame while playing) copies it and draws the cursor over it.
import { plot } from '../kit/plot.js';

export function angularSpeedPlot(methods) {
  let cache = null;  // { model, key, canvas, axes }

  function drawAxes(model, width, height, dpr) {
    const canvas = document.createElement('canvas');
    canvas.width = Math.max(1, Math.round(width * dpr));
    canvas.height = Math.max(1, Math.round(height * dpr));
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const segs = model.segs;
    let ymax = 0;
    for (const m of methods) for (const y of model.speed[m.key].ys) if (Number.isFinite(y)) ymax = Math.max(ymax, y);
    ymax = Math.max(0.5, Math.min(ymax * 1.08, 40));
    const vlines = [];
    for (let i = 1; i < segs; i++) vlines.push({ x: i, color: '#d6d3ca', dash: [2, 3] });
    const axes = plot(ctx, { x: 0, y: 0, width, height }, {
      xRange: [0, segs],
      yRange: [0, ymax],
      xLabel: 'u (keys at integers)',
      yLabel: '|ω|  rad per unit u',
      xTicks: Array.from({ length: segs + 1 }, (_, i) => i),
      vlines,
      series: methods.map((m) => ({
        xs: model.speed[m.key].xs,
        ys: model.speed[m.key].ys,
        color: m.color,
        width: m.key === 'euler' ? 1.4 : 2,
        dash: m.key === 'squad' ? [6, 3] : [],
      })),
    });
    return { canvas, axes };
  }

  return {
    draw(ctx, { width, height, dpr }, model, u) {
      const key = `${width}x${height}@${dpr}`;
      if (cache?.model !== model || cache.key !== key) cache = { model, key, ...drawAxes(model, width, height, dpr) };
      ctx.drawImage(cache.canvas, 0, 0, width, height);
      const { area } = cache.axes;
      const x = Math.round(cache.axes.toScreen(u * model.segs, 0)[0]) + 0.5;
      ctx.strokeStyle = '#1d2430';
      ctx.beginPath();
      ctx.moveTo(x, area.top);
      ctx.lineTo(x, area.top + area.height);
      ctx.stroke();
    },
    toData: (px, py) => cache.axes.toData(px, py),
    get drawn() { return cache !== null; },
  };
}
