// SPDX-License-Identifier: MIT
// tests/browser/scenarios.mjs: each playground page's heaviest build or interaction, for the
// long-task watch (tests/browser/longtasks.test.mjs, scripts/longtasks.mjs). run(page) drives
// an opened, ready page and returns when the work and what it scheduled are done. test: false
// leaves a page to scripts/longtasks.mjs alone: Morph at 1024 x 1024 (its frames on the worker
// pool are tests/browser/offthread.test.mjs's), the figure index and a figure view (no build).
import { settle } from './harness.mjs';

const sleep = (page, ms) => page.waitForTimeout(ms);
// Moves a slider through values, one input event per animation frame or two (a drag).
async function sweep(page, key, values) {
  for (const v of values) {
    await page.evaluate(([k, value]) => {
      const input = document.querySelector(`input[data-key="${k}"]`);
      input.value = value;
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
      return new Promise((r) => requestAnimationFrame(() => r()));
    }, [key, String(v)]);
  }
  await settle(page);
}
async function play(page, hook, ms) {
  await page.evaluate((h) => window[h].play(), hook);
  await sleep(page, ms);
  await page.evaluate((h) => window[h].pause(), hook);
  await settle(page);
}
// The wheel on a canvas on every animation frame for ms (the view changes each frame).
async function orbit(page, id, ms) {
  await page.evaluate(([i, t]) => new Promise((done) => {
    const el = document.getElementById(i);
    const r = el.getBoundingClientRect();
    const end = performance.now() + t;
    let k = 0;
    const tick = () => {
      el.dispatchEvent(new WheelEvent('wheel', { deltaY: (k++ % 2 ? 1 : -1) * 40, clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true, cancelable: true }));
      if (performance.now() < end) requestAnimationFrame(tick); else done();
    };
    requestAnimationFrame(tick);
  }), [id, ms]);
  await settle(page);
}

export const SCENARIOS = [
  { key: 'orientation', name: 'Orientation', path: 'web/orientation.html', ready: '__orientationReady', what: 'play 1.5 s, orbit 0.5 s',
    run: async (p) => { await play(p, '__orientation', 1500); await orbit(p, 'views', 500); } },
  { key: 'camera', name: 'Camera', path: 'web/camera.html?n=120', ready: '__cameraReady', what: '120 tripods: play 1.5 s, orbit 0.5 s',
    run: async (p) => { await play(p, '__camera', 1500); await orbit(p, 'editor', 500); } },
  { key: 'surface', name: 'Surface', path: 'web/surface.html', ready: '__surfaceReady', what: 'resolution 96 -> 160 -> 256 (worker), orbit 0.5 s',
    run: async (p) => { await sweep(p, 'res', [160, 256]); await orbit(p, 'view', 500); } },
  { key: 'deform3d', name: 'Deform 3D', path: 'web/deform3d.html?res=64&div=6&anim=1', ready: '__deform3dReady', what: 'res 64, 6^3 lattice: twist sweep, play the animated lattice 1.5 s',
    run: async (p) => { await sweep(p, 'twist', [0.5, 1, 1.5, 2]); await play(p, '__deform3d', 1500); } },
  { key: 'shape3d', name: 'Shape 3D', path: 'web/shape3d.html?a=cube&b=star&m=sphere', ready: '__shape3dReady', what: 'sphere maps cube -> spiky, -> vase (worker), play 1 s',
    run: async (p) => {
      for (const b of ['spiky', 'vase']) await p.selectOption('select[data-key="b"]', b);
      await settle(p);
      await play(p, '__shape3d', 1000);
    } },
  { key: 'curves', name: 'Curves', path: 'web/curves.html?f=bspline&samples=256', ready: '__curvesReady', what: 'B-spline, 256 samples: degree 1..7, dots 2..58',
    run: async (p) => { await sweep(p, 'degree', [1, 3, 5, 7]); await sweep(p, 'n', [2, 20, 40, 58]); } },
  { key: 'speed', name: 'Speed', path: 'web/speed.html', ready: '__speedReady', what: 'play 1 s, ticks sweep',
    run: async (p) => { await play(p, '__speed', 1000); await sweep(p, 'ticks', [2, 20, 40, 61]); } },
  { key: 'smoothing', name: 'Smoothing', path: 'web/smoothing.html?m=convolve', ready: '__smoothingReady', what: 'kernel width 1..40, cubic iterations 0..60',
    run: async (p) => { await sweep(p, 'w', [1, 10, 25, 40]); await p.selectOption('select[data-key="m"]', 'cubic'); await sweep(p, 'it', [0, 20, 40, 60]); } },
  { key: 'deform2d', name: 'Deform 2D', path: 'web/deform2d.html', ready: '__deform2dReady', what: 'grid 4 -> 12 x 12',
    run: async (p) => { await sweep(p, 'nx', [6, 9, 12]); await sweep(p, 'ny', [6, 9, 12]); } },
  { key: 'shapes', name: 'Shapes', path: 'web/shapes.html', ready: '__shapesReady', what: 'time sweep',
    run: async (p) => { await sweep(p, 't', [0, 0.25, 0.5, 0.75, 1]); } },
  { key: 'morph', name: 'Morph', path: 'web/morph.html?size=1024', ready: '__morphReady', test: false, what: '1024^2, play 2 s (worker pool)',
    run: async (p) => { await p.click('#play'); await sleep(p, 2000); await p.click('#play'); await settle(p); } },
  { key: 'figures', name: 'Figures', path: 'web/figures.html', ready: '__figuresReady', test: false, what: 'the index: scroll through',
    run: async (p) => { for (let i = 0; i < 8; i++) { await p.mouse.wheel(0, 800); await sleep(p, 100); } } },
  { key: 'figview', name: 'Figure view', path: 'web/figview.html', ready: '__figviewReady', test: false, what: 'open',
    run: async (p) => { await sleep(p, 500); } },
];
