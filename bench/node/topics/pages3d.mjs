// bench/node/topics/pages3d.mjs: frame rate of the playground's 3D pages against a bare
// three.js scene, in one headless Chromium (Debian's /usr/bin/chromium, SwiftShader WebGL2)
// and one run.
//
// For each 3D page (Orientation, Camera, Surface, Deform 3D, Shape 3D), at 1280x800 and
// devicePixelRatio 1:
//   idle    frames that issued a WebGL draw call per second while nobody touches the page
//           (render on change: should be 0)
//   play    frames drawn per second while the page's own animation plays (its Play button),
//           where it has one
//   orbit   frames drawn per second while the wheel zooms the view on every animation frame
//           (the camera changes each frame: the page re-renders without rebuilding its model)
//   draws   WebGL draw calls per drawn frame
// and, right after each page, a bare scene: the same number of canvases at the same CSS
// sizes, each a WebGLRenderer with the pages' options (kit/view3d.js: multisampled below 2
// device pixels per CSS pixel unless the renderer is a software one, pixel ratio at most 2)
// drawing one lit, rotating torus knot on every animation frame. ratio = page fps / bare fps (goal >= 0.8).
//
// A frame counts when a draw call ran since the previous animation frame; the counters wrap
// the WebGL2 draw functions before any page script runs. Headless Chromium paces animation
// frames at 60 Hz at most, so both columns top out near 60.
//
//   node bench/node/topics/pages3d.mjs [--quick] [--json OUT.json]   (or npm run bench -- pages3d)
// Needs dist/ (npm run build) and /usr/bin/chromium (CHROMIUM to use another);
// INBETWEEN_SERVE_ROOT serves another checkout's web/ (e.g. to compare with main in one run).
import { writeFileSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { tmpdir } from 'node:os';
import { chromium } from 'playwright-core';
import { startServer } from '../../../scripts/serve.mjs';
import { option, quick } from '../common.mjs';

const SECONDS = quick ? 1.5 : 4;
const IDLE_SECONDS = quick ? 1 : 2;
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

const PAGES = [
  { name: 'Orientation', path: 'web/orientation.html', ready: '__orientationReady', hook: '__orientation', canvas: 'views' },
  { name: 'Camera', path: 'web/camera.html', ready: '__cameraReady', hook: '__camera', canvas: 'editor' },
  { name: 'Surface', path: 'web/surface.html', ready: '__surfaceReady', hook: '__surface', canvas: 'view' },
  { name: 'Deform 3D', path: 'web/deform3d.html', ready: '__deform3dReady', hook: '__deform3d', canvas: 'view' },
  { name: 'Shape 3D', path: 'web/shape3d.html', ready: '__shape3dReady', hook: '__shape3d', canvas: 'view' },
];

// Runs in every page before its scripts: counts draw calls and the animation frames that drew.
const COUNTERS = `(() => {
  const c = window.__benchCounters = { draws: 0, frames: 0, drew: false };
  for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const f = WebGL2RenderingContext.prototype[name];
    if (!f) continue;
    WebGL2RenderingContext.prototype[name] = function (...args) { c.draws++; c.drew = true; return f.apply(this, args); };
  }
  const tick = () => { if (c.drew) { c.frames++; c.drew = false; } requestAnimationFrame(tick); };
  requestAnimationFrame(tick);
})();`;

// The bare scene: one canvas per size in ?s=WxH,WxH..., a torus knot turning on every frame.
const BARE = `<!doctype html><meta charset="utf-8"><title>bare three.js scene</title>
<style>body { margin: 0; } canvas { display: block; }</style>
<script type="importmap">{ "imports": { "three": "/node_modules/three/build/three.module.js" } }</script>
<script type="module">
import * as THREE from 'three';
import { wantsAntialias } from '/web/kit/view3d.js';
const sizes = new URLSearchParams(location.search).get('s').split(',').map((s) => s.split('x').map(Number));
const views = sizes.map(([w, h]) => {
  const canvas = document.createElement('canvas');
  canvas.style.width = w + 'px';
  canvas.style.height = h + 'px';
  document.body.append(canvas);
  // The pages' renderer options (kit/view3d.js): pixel ratio at most 2, multisampled below 2
  // unless the renderer is a software one.
  const ratio = Math.min(2, window.devicePixelRatio || 1);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: wantsAntialias() });
  renderer.setPixelRatio(ratio);
  renderer.setSize(w, h, false);
  renderer.setClearColor(0xfdfdfb, 1);
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0xb9b4a8, 2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, 4, 3);
  scene.add(sun);
  const knot = new THREE.Mesh(new THREE.TorusKnotGeometry(1, 0.3, 128, 16), new THREE.MeshStandardMaterial({ color: 0x3f6fc1, roughness: 0.5 }));
  scene.add(knot);
  const camera = new THREE.PerspectiveCamera(40, w / h, 0.1, 50);
  camera.position.set(0, 0, 6);
  return { renderer, scene, camera, knot };
});
const frame = (now) => {
  for (const v of views) {
    v.knot.rotation.set(now * 0.0007, now * 0.001, 0);
    v.renderer.render(v.scene, v.camera);
  }
  requestAnimationFrame(frame);
};
requestAnimationFrame(frame);
window.__bareReady = true;
</script>`;

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function measure(page, seconds) {
  await page.evaluate(() => Object.assign(window.__benchCounters, { draws: 0, frames: 0, drew: false }));
  const t0 = Date.now();
  await sleep(seconds * 1000);
  const c = await page.evaluate(() => ({ ...window.__benchCounters }));
  const s = (Date.now() - t0) / 1000;
  return { fps: c.frames / s, drawsPerFrame: c.frames ? c.draws / c.frames : 0 };
}

// The wheel on the page's main 3D canvas on every animation frame, alternating in and out.
const startWheel = (page, id) => page.evaluate((i) => {
  const el = document.getElementById(i);
  const r = el.getBoundingClientRect();
  let k = 0;
  window.__benchWheel = true;
  const tick = () => {
    if (!window.__benchWheel) return;
    el.dispatchEvent(new WheelEvent('wheel', {
      deltaY: (k++ % 2 ? 1 : -1) * 40, clientX: r.left + r.width / 2, clientY: r.top + r.height / 2, bubbles: true, cancelable: true,
    }));
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}, id);
const stopWheel = (page) => page.evaluate(() => { window.__benchWheel = false; });

async function benchPage(context, url, p) {
  const page = await context.newPage();
  await page.goto(url(p.path));
  await page.waitForFunction((f) => window[f] === true, p.ready, { timeout: 60000 });
  await sleep(600);
  const row = { page: p.name };
  row.idle = (await measure(page, IDLE_SECONDS)).fps;
  if (await page.evaluate((h) => typeof window[h]?.play === 'function', p.hook)) {
    await page.evaluate((h) => window[h].play(), p.hook);
    await sleep(300);
    row.play = await measure(page, SECONDS);
    await page.evaluate((h) => window[h].pause(), p.hook);
    await sleep(300);
  }
  await startWheel(page, p.canvas);
  await sleep(300);
  row.orbit = await measure(page, SECONDS);
  await stopWheel(page);
  row.canvases = await page.evaluate(() => [...document.querySelectorAll('canvas.gl')]
    .map((c) => c.getBoundingClientRect()).filter((r) => r.width > 0 && r.height > 0)
    .map((r) => `${Math.round(r.width)}x${Math.round(r.height)}`));
  await page.close();

  const bare = await context.newPage();
  await bare.goto(url(`web/__bare3d.html?s=${row.canvases.join(',')}`));
  await bare.waitForFunction(() => window.__bareReady === true, null, { timeout: 60000 });
  await sleep(600);
  row.bare = await measure(bare, SECONDS);
  await bare.close();
  return row;
}

export async function benchPages3d() {
  const root = process.env.INBETWEEN_SERVE_ROOT;
  const server = await startServer({ port: 0, ...(root ? { root } : {}) });
  const url = (path) => `${server.url}${path}`;
  const userDataDir = mkdtempSync(join(tmpdir(), 'inbetween-bench3d-'));
  const context = await chromium.launchPersistentContext(userDataDir, {
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 1,
  });
  await context.addInitScript(COUNTERS);
  await context.route('**/web/__bare3d.html*', (route) => route.fulfill({ contentType: 'text/html', body: BARE }));
  const rows = [];
  try {
    for (const p of PAGES) rows.push(await benchPage(context, url, p));
  } finally {
    await context.close();
    await server.close();
    rmSync(userDataDir, { recursive: true, force: true });
  }
  return rows;
}

const f1 = (x) => (x === undefined ? '-' : x.toFixed(1));
const ratio = (a, b) => (a === undefined || !b ? '-' : (a / b).toFixed(2));

export function formatPages3d(rows) {
  const head = ['page', 'canvases', 'idle fps', 'play fps', 'draws', 'orbit fps', 'draws', 'bare fps', 'play/bare', 'orbit/bare'];
  const lines = [head];
  for (const r of rows) {
    lines.push([r.page, r.canvases.join(' + '), f1(r.idle), f1(r.play?.fps), r.play ? r.play.drawsPerFrame.toFixed(0) : '-',
      f1(r.orbit.fps), r.orbit.drawsPerFrame.toFixed(0), f1(r.bare.fps), ratio(r.play?.fps, r.bare.fps), ratio(r.orbit.fps, r.bare.fps)]);
  }
  const widths = head.map((_, j) => Math.max(...lines.map((l) => String(l[j]).length)));
  return lines.map((l) => l.map((v, j) => (j < 2 ? String(v).padEnd(widths[j]) : String(v).padStart(widths[j]))).join('  ')).join('\n');
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const rows = await benchPages3d();
  console.log(`## pages3d: 3D pages against a bare three.js scene, headless Chromium (SwiftShader), 1280x800, ${SECONDS} s per measurement`);
  console.log(formatPages3d(rows));
  console.log('goal: play/bare and orbit/bare >= 0.80; idle fps 0 (render on change)');
  const out = option('--json');
  if (out) {
    mkdirSync(dirname(out), { recursive: true });
    writeFileSync(out, JSON.stringify(rows, null, 2));
  }
}
