// SPDX-License-Identifier: MIT
// kit/canvas.js: a canvas that fills its CSS box at the device's pixel ratio.
//
// setupCanvas(canvas, draw) sizes the backing store to CSS size x devicePixelRatio, keeps it
// right when the box or the ratio changes (ResizeObserver + a resolution media query), and
// calls draw(ctx, { width, height, dpr }) with the context already scaled so that the
// drawing code works in CSS pixels. redraw() coalesces requests into one animation frame.

export function setupCanvas(canvas, draw) {
  const ctx = canvas.getContext('2d');
  let width = 0;
  let height = 0;
  let dpr = 1;
  let pending = false;
  let frames = 0;

  function resize() {
    const rect = canvas.getBoundingClientRect();
    dpr = window.devicePixelRatio || 1;
    width = Math.max(1, rect.width);
    height = Math.max(1, rect.height);
    const w = Math.max(1, Math.round(width * dpr));
    const h = Math.max(1, Math.round(height * dpr));
    if (canvas.width !== w) canvas.width = w;
    if (canvas.height !== h) canvas.height = h;
  }

  function drawNow() {
    pending = false;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    // save/restore: every frame starts from the default state (line caps, dashes, ...),
    // so that a picture does not depend on how many frames came before it.
    ctx.save();
    try {
      draw(ctx, { width, height, dpr });
    } finally {
      ctx.restore();
    }
    frames++;
  }

  function redraw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(drawNow);
  }

  const observer = new ResizeObserver(() => {
    resize();
    redraw();
  });
  observer.observe(canvas);

  let media = null;
  const watchRatio = () => {
    media?.removeEventListener('change', onRatio);
    media = window.matchMedia(`(resolution: ${window.devicePixelRatio || 1}dppx)`);
    media.addEventListener('change', onRatio);
  };
  function onRatio() {
    resize();
    redraw();
    watchRatio();
  }
  watchRatio();
  resize();

  return {
    canvas,
    ctx,
    get width() { return width; },
    get height() { return height; },
    get dpr() { return dpr; },
    get frames() { return frames; },
    redraw,
    drawNow() { resize(); drawNow(); },
    destroy() {
      observer.disconnect();
      media?.removeEventListener('change', onRatio);
    },
  };
}

// A uniform fit of a world rectangle into the canvas (aspect kept, centred, with margin):
// toScreen([x, y]) -> [px, py] in CSS pixels, toWorld(px, py) -> [x, y].
export function fitView(world, width, height, margin = 16) {
  const [x0, y0, x1, y1] = world;
  const sx = (width - 2 * margin) / (x1 - x0);
  const sy = (height - 2 * margin) / (y1 - y0);
  const scale = Math.max(1e-9, Math.min(sx, sy));
  const ox = (width - scale * (x1 - x0)) / 2 - scale * x0;
  const oy = (height - scale * (y1 - y0)) / 2 - scale * y0;
  return {
    scale,
    toScreen: (p) => [ox + scale * p[0], oy + scale * p[1]],
    toWorld: (px, py) => [(px - ox) / scale, (py - oy) / scale],
  };
}
