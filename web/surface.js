// SPDX-License-Identifier: MIT
// surface.js: the Paths on surfaces demo (method text Figs. 74-75).
//
// A terrain from `ib.terrain({ size, resolution, seed, height, octaves })` is drawn shaded
// by height. Clicking it (a raycast) places the start or end of the plane path or the drop
// point of the downhill path. The page asks the package for `ib.surfacePath(mesh, from, to,
// { normal })` (the plane's normal tilted about the from-to line by the Tilt slider; 0 is the
// library's own choice) and `ib.downhillPath(mesh, drop)`, draws both slightly above the
// surface and the cutting plane as a translucent quad, and lists why each walk ended.
// Points are stored as (x, z); y is the mesh's height there. State is in the URL.
import * as THREE from 'three';
import { load, loadWorker } from 'inbetween';
import { setupView3d, orbitControl, tube, disposeObject, bakeLambert } from './kit/view3d.js';
import { slider, toggle } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { describeError } from './kit/status.js';
import { createPage } from './kit/page.js';
import { frameLoop } from './kit/loop.js';
import { workerApi, latest, progress, track, nextTask } from './kit/offthread.js';
import { boot } from './kit/boot.js';
import { codePanel } from './kit/code.js';
import { code } from './surface/code.js';

// ---- constants ----------------------------------------------------------------------

const SIZE = 10;        // the terrain spans [-5, 5] in x and z
const LIMIT = 6;        // URL points may lie a little outside (the library then says so)
const LIFT = 0.035;     // paths float this far above the surface (along the face normal)
const R2 = (v) => Math.round(v * 100) / 100;
const COLORS = { plane: 0xe08a2e, down: 0x2f6fd0, from: 0x2b9348, to: 0xc2412d, drop: 0x2f6fd0, quad: 0xe08a2e };
const PICKS = [
  { key: 'a', label: 'Start', color: '#2b9348' },
  { key: 'b', label: 'End', color: '#c2412d' },
  { key: 'd', label: 'Drop', color: '#2f6fd0' },
];

const xz = (def) => field.tuples([def], { arity: 2, minCount: 1, maxCount: 1, digits: 2, ranges: [[-LIMIT, LIMIT], [-LIMIT, LIMIT]] });
const SCHEMA = {
  seed: field.number(7, { min: 0, max: 60, integer: true }),
  res: field.number(96, { min: 8, max: 256, integer: true, step: 8 }),
  h: field.number(2.2, { min: 0.2, max: 4, digits: 2 }),
  oct: field.number(4, { min: 1, max: 8, integer: true }),
  a: xz([-3.6, -2.4]),
  b: xz([3.4, 2.2]),
  d: xz([-1.2, 2.8]),
  tilt: field.number(0, { min: -80, max: 80, digits: 1 }),
  plane: field.boolean(true),
  pick: field.choice('a', ['a', 'b', 'd']),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__surfaceReady', name: '__surface' });
const state = page.state;
const url = page.url;
const status = page.status;

let ib = null;
// The terrain and its paths are computed in a worker (the page keeps drawing meanwhile).
const worker = workerApi(loadWorker);
let held = null;          // { key, mesh (a worker proxy), normals, faceNormals }: the worker's terrain
let terrain = null;       // the terrain on screen: held's, once its model is shown
let terrainKey = '';      // the key of the terrain on screen
let model = null;         // { from, to, drop, plane, down } of the last build
let view = null;
let orbit = null;
let controls = [];
let dirty = true;
let builtOnce = false;
const loop = frameLoop(frame);

// ---- the scene ------------------------------------------------------------------------

const scene = new THREE.Scene();
const LIGHTS = {
  hemisphere: { sky: 0xffffff, ground: 0x8d8577, intensity: 1.6 },
  sun: { direction: [-6, 10, 4], color: 0xffffff, intensity: 2.2 },
};
scene.add(new THREE.HemisphereLight(LIGHTS.hemisphere.sky, LIGHTS.hemisphere.ground, LIGHTS.hemisphere.intensity));
const sun = new THREE.DirectionalLight(LIGHTS.sun.color, LIGHTS.sun.intensity);
sun.position.set(...LIGHTS.sun.direction);
scene.add(sun);
const camera = new THREE.PerspectiveCamera(40, 16 / 10, 0.1, 200);

// The terrain's lighting is baked into its vertex colours (the lights do not move): no
// lighting per pixel for the largest thing on screen.
const terrainMaterial = new THREE.MeshBasicMaterial({ vertexColors: true });
const grid = terrainGrid(terrainMaterial);
const terrainObj = new THREE.Mesh(new THREE.BufferGeometry(), terrainMaterial);
scene.add(terrainObj);
const pathGroup = new THREE.Group();
scene.add(pathGroup);
const quad = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({
  color: COLORS.quad, transparent: true, opacity: 0.16, side: THREE.DoubleSide, depthWrite: false,
}));
scene.add(quad);
const quadEdge = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: COLORS.quad, transparent: true, opacity: 0.6 }));
scene.add(quadEdge);
const markers = {};
for (const p of PICKS) {
  const m = new THREE.Mesh(new THREE.SphereGeometry(0.12, 20, 14), new THREE.MeshLambertMaterial({ color: p.color }));
  const stem = new THREE.Mesh(new THREE.CylinderGeometry(0.018, 0.018, 0.6, 8), new THREE.MeshLambertMaterial({ color: p.color }));
  stem.position.y = -0.3;
  m.add(stem);
  m.renderOrder = 2;
  markers[p.key] = m;
  scene.add(m);
}

// The terrain's triangle edges (grid rows u, columns w, and each cell's diagonal u + w, see
// meshHeight) drawn by the terrain's own fragment shader as faint one-pixel lines: the look of
// a 7 % opaque wireframe over the surface, without ~28k line primitives (a software rasterizer
// pays for each). The mix happens after the output colour conversion, as blending would.
function terrainGrid(material) {
  const uniforms = {
    gridScale: { value: 1 },
    gridOffset: { value: SIZE / 2 },
    gridAlpha: { value: 0 },
    gridColor: { value: new THREE.Vector3(0x1d / 255, 0x24 / 255, 0x30 / 255) },  // #1d2430 as sRGB
  };
  material.onBeforeCompile = (shader) => {
    Object.assign(shader.uniforms, uniforms);
    shader.vertexShader = shader.vertexShader
      .replace('#include <common>', '#include <common>\nuniform float gridScale;\nuniform float gridOffset;\nvarying vec2 vGrid;')
      .replace('#include <begin_vertex>', '#include <begin_vertex>\nvGrid = (position.xz + gridOffset) * gridScale;');
    shader.fragmentShader = shader.fragmentShader
      .replace('#include <common>', `#include <common>
uniform float gridAlpha;
uniform vec3 gridColor;
varying vec2 vGrid;
float gridLine(float f) { return max(0.0, 1.0 - abs(fract(f - 0.5) - 0.5) / max(fwidth(f), 1e-6)); }`)
      .replace('#include <colorspace_fragment>', `#include <colorspace_fragment>
float onGrid = max(max(gridLine(vGrid.x), gridLine(vGrid.y)), gridLine(vGrid.x + vGrid.y));
gl_FragColor.rgb = mix(gl_FragColor.rgb, gridColor, gridAlpha * onGrid);`);
  };
  return uniforms;
}

// Height colour ramp: deep teal, meadow green, olive, sand, near white.
const RAMP = [[0.0, [0.16, 0.42, 0.45]], [0.3, [0.36, 0.6, 0.38]], [0.55, [0.62, 0.66, 0.4]], [0.8, [0.8, 0.72, 0.55]], [1.0, [0.96, 0.95, 0.92]]];
// The ramp's colour at t in [0, 1], written to out[at..at+2].
function ramp(t, out, at) {
  let i = 1;
  while (i < RAMP.length - 1 && t > RAMP[i][0]) i++;
  const [t0, c0] = RAMP[i - 1], [t1, c1] = RAMP[i];
  const s = Math.min(1, Math.max(0, (t - t0) / (t1 - t0)));
  for (let k = 0; k < 3; k++) out[at + k] = c0[k] + (c1[k] - c0[k]) * s;
}

// ---- model ------------------------------------------------------------------------------

function disposeTerrain() {
  held?.mesh.dispose().catch(() => {});
  held = terrain = null;
  terrainKey = '';
}

const terrainKeyOf = (c) => `${c.seed}/${c.res}/${c.h}/${c.oct}`;

// The worker's terrain for choice c: the one held while its parameters stay, else a new one
// (with its spatial index and normals, made once per terrain).
async function terrainFor(c) {
  const key = terrainKeyOf(c);
  if (held?.key === key) return held;
  const w = await worker();
  held?.mesh.dispose().catch(() => {});
  held = null;
  const mesh = await w.terrain({ size: SIZE, resolution: c.res, seed: c.seed, height: c.h, octaves: c.oct });
  await mesh.prepare();
  held = { key, res: c.res, seed: c.seed, h: c.h, oct: c.oct, mesh, normals: await mesh.vertexNormals(), faceNormals: await mesh.faceNormals() };
  return held;
}

// Vertices coloured per task: a 256 x 256 terrain (66,049 vertices) in five tasks.
const COLOR_SLICE = 16384;

// The terrain on screen: its geometry, shaded by height; the colours are computed in slices,
// a task each (kit/offthread.js nextTask), so the page keeps drawing frames meanwhile.
async function showTerrain(t) {
  const p = t.mesh.positions;
  const normals = t.normals;
  let lo = Infinity, hi = -Infinity;
  for (let i = 1; i < p.length; i += 3) { lo = Math.min(lo, p[i]); hi = Math.max(hi, p[i]); }
  const lit = new Float32Array(p.length);
  for (let v0 = 0; v0 < p.length / 3; v0 += COLOR_SLICE) {
    const a = 3 * v0, b = Math.min(p.length, 3 * (v0 + COLOR_SLICE));
    const colors = new Float32Array(b - a);
    for (let i = a; i < b; i += 3) ramp((p[i + 1] - lo) / (hi - lo || 1), colors, i - a);
    lit.set(bakeLambert(normals.subarray(a, b), colors, LIGHTS), a);
    await nextTask();
  }
  terrain = t;
  terrainKey = t.key;
  // Positions and the baked colours only: the material is unlit, and a software renderer
  // pays for every byte uploaded (a 256 x 256 terrain's normals are 0.8 MB).
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(p), 3));
  g.setAttribute('color', new THREE.BufferAttribute(lit, 3));
  g.setIndex(new THREE.BufferAttribute(t.mesh.triangles, 1));
  // The terrain spans the SIZE x SIZE square and heights lo..hi: the sphere around that box
  // holds it (a loop over 66k vertices would find a slightly smaller one).
  g.boundingSphere = new THREE.Sphere(new THREE.Vector3(0, (lo + hi) / 2, 0), Math.hypot(SIZE / 2, SIZE / 2, (hi - lo) / 2));
  terrainObj.geometry.dispose();
  terrainObj.geometry = g;
  grid.gridScale.value = t.res / SIZE;
  grid.gridAlpha.value = t.res <= 128 ? 0.07 : 0;  // finer grids would only darken the surface
}

// The mesh's own height at (x, z): the grid cell's triangle, interpolated linearly (the
// terrain's triangles are (v00, v01, v10) and (v10, v01, v11) per cell). Outside the square:
// the smooth height function, so the library reports the point as off the mesh.
function meshHeight(x, z, t = terrain) {
  const n = t.res, hcell = SIZE / n;
  const u = (x + SIZE / 2) / hcell, w = (z + SIZE / 2) / hcell;
  if (!(u >= 0 && u <= n && w >= 0 && w <= n))
    return ib.terrainHeight({ size: SIZE, resolution: n, seed: t.seed, height: t.h, octaves: t.oct }, x, z);
  const i = Math.min(n - 1, Math.floor(u)), j = Math.min(n - 1, Math.floor(w));
  const fu = u - i, fw = w - j, p = t.mesh.positions, row = n + 1;
  const y = (a, b) => p[3 * ((j + b) * row + i + a) + 1];
  if (fu + fw <= 1) return y(0, 0) + fu * (y(1, 0) - y(0, 0)) + fw * (y(0, 1) - y(0, 0));
  return y(1, 1) + (1 - fu) * (y(0, 1) - y(1, 1)) + (1 - fw) * (y(1, 0) - y(1, 1));
}

const at = ([x, z], t = terrain) => [x, meshHeight(x, z, t), z];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => { const l = Math.hypot(...a); return l > 0 ? a.map((v) => v / l) : a; };

// Rodrigues: v turned by angle about the unit axis k.
function rotate(v, k, angle) {
  const c = Math.cos(angle), s = Math.sin(angle), kv = cross(k, v), d = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
  return [0, 1, 2].map((i) => v[i] * c + kv[i] * s + k[i] * d * (1 - c));
}

// The terrain and both paths for choice c, in the worker: { terrain, model }.
async function modelInWorker(c, stale) {
  const t = await terrainFor(c);
  if (stale()) return { terrain: t, model: null };
  const from = at(c.a, t), to = at(c.b, t), drop = at(c.d, t);
  const m = { from, to, drop, plane: null, down: null, errors: [] };
  const w = await worker();
  try {
    let opts;
    if (c.tilt !== 0) {
      // the library's default plane first, then its normal turned about the from-to line
      const base = await w.surfacePath(t.mesh, from, to, { maxSteps: 1 });
      opts = { normal: rotate(base.plane.normal, unit(sub(to, from)), (c.tilt * Math.PI) / 180) };
    }
    m.plane = await w.surfacePath(t.mesh, from, to, opts);
  } catch (err) {
    m.errors.push(describeError(err));
  }
  try {
    m.down = await w.downhillPath(t.mesh, drop);
  } catch (err) {
    m.errors.push(describeError(err));
  }
  return { terrain: t, model: m };
}

const buildProgress = progress(status, 'Computing the terrain and its paths in a worker');
const requestModel = latest(modelInWorker);

function build() {
  const c = { seed: state.seed, res: state.res, h: state.h, oct: state.oct, a: state.a[0], b: state.b[0], d: state.d[0], tilt: state.tilt };
  buildProgress.show();
  requestModel(c).then((r) => {
    if (r === undefined) return undefined;  // overtaken by a newer request
    const id = ++newestResult;
    // One result goes on screen at a time, in tasks of its own; one that a newer result
    // overtook meanwhile is skipped.
    shown = shown.then(() => (id === newestResult ? show(r) : undefined));
    return track(shown);
  }, (err) => {
    buildProgress.hide();
    status.error(describeError(err));
  }).finally(() => {
    builtOnce = true;
    loop.request();
  });
}

let shown = Promise.resolve();
let newestResult = 0;
async function show(r) {
  try {
    if (r.terrain.key !== terrainKey) await showTerrain(r.terrain);
    buildProgress.hide();
    model = r.model;
    status.clear();
    if (model.errors.length) status.error(model.errors.join(' · '));
    updateGeometry();
    panelDirty = true;
    loop.request();
  } catch (err) {
    status.error(describeError(err));
  }
}

// ---- geometry -----------------------------------------------------------------------------

function liftedPoints(r) {
  const fn = terrain.faceNormals;
  const out = [];
  for (let i = 0; i < r.points.length / 3; i++) {
    const f = r.faces[i];
    out.push([0, 1, 2].map((k) => r.points[3 * i + k] + LIFT * fn[3 * f + k]));
  }
  return out;
}

function updateGeometry() {
  for (const c of [...pathGroup.children]) {
    pathGroup.remove(c);
    disposeObject(c);
  }
  quad.visible = false;
  quadEdge.visible = false;
  if (!model) return;
  for (const p of PICKS) {
    const q = p.key === 'a' ? model.from : p.key === 'b' ? model.to : model.drop;
    markers[p.key].position.set(q[0], q[1] + 0.6, q[2]);
  }
  const addPath = (r, color) => {
    if (!r || r.points.length < 6) return;
    const pts = liftedPoints(r);
    pathGroup.add(tube(pts, 0.035, color, { segments: 6 }));
  };
  addPath(model.plane, COLORS.plane);
  addPath(model.down, COLORS.down);
  if (model.down && model.down.points.length >= 3) {
    const e = model.down.points.slice(-3);
    const ring = new THREE.Mesh(new THREE.SphereGeometry(0.08, 16, 12), new THREE.MeshLambertMaterial({ color: COLORS.down }));
    ring.position.set(e[0], e[1] + 0.04, e[2]);
    pathGroup.add(ring);
  }
  if (model.plane && state.plane) {
    // a quad in the plane: along from -> to (plus a margin) and up along the plane
    const { point, normal } = model.plane.plane;
    const along = unit(sub(model.to, model.from));
    const up = unit(cross(normal, along));
    const up2 = up[1] < 0 ? up.map((v) => -v) : up;
    const len = Math.hypot(...sub(model.to, model.from));
    const corners = [[-0.6, -1.4], [len + 0.6, -1.4], [len + 0.6, 2.2], [-0.6, 2.2]].map(([s, t]) =>
      [0, 1, 2].map((k) => point[k] + s * along[k] + t * up2[k]));
    const pos = new Float32Array(corners.flat());
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    g.setIndex([0, 1, 2, 0, 2, 3]);
    quad.geometry.dispose();
    quad.geometry = g;
    const ge = new THREE.BufferGeometry();
    ge.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
    quadEdge.geometry.dispose();
    quadEdge.geometry = ge;
    quad.visible = true;
    quadEdge.visible = true;
  }
}

// ---- panel ------------------------------------------------------------------------------

const REASONS = {
  reached: 'at the end point',
  boundary: 'at the terrain\'s edge',
  loop: 'back at the start (the end is on another piece of the cut)',
  maxSteps: 'at the step limit',
  minimum: 'in a pit (a local minimum)',
  flat: 'on a flat face',
};
const fmt = (p) => `(${p.map((v) => v.toFixed(2)).join(', ')})`;

function renderPanel() {
  const chips = document.getElementById('pick-chips');
  for (const b of chips.children) b.setAttribute('aria-pressed', String(b.dataset.key === state.pick));
  document.getElementById('points').innerHTML = model
    ? `<dt>start</dt><dd id="pt-a">${fmt(model.from)}</dd><dt>end</dt><dd id="pt-b">${fmt(model.to)}</dd><dt>drop</dt><dd id="pt-d">${fmt(model.drop)}</dd>`
    : '';
  const stats = (r) => r
    ? `<dt>ended</dt><dd data-reason="${r.reason}"><b>${r.reason}</b>, ${REASONS[r.reason]}</dd><dt>points</dt><dd>${r.points.length / 3}</dd>` +
      `<dt>length</dt><dd>${r.length.toFixed(3)}</dd><dt>steps</dt><dd>${r.steps}</dd>`
    : '<dt>ended</dt><dd>—</dd>';
  document.getElementById('plane-stats').innerHTML = stats(model?.plane) +
    (model?.plane ? `<dt>plane normal</dt><dd>${fmt(model.plane.plane.normal)}</dd>` : '');
  const d = model?.down;
  document.getElementById('down-stats').innerHTML = stats(d) +
    (d ? `<dt>drop</dt><dd>${(d.points[1] - d.points[d.points.length - 2]).toFixed(3)}</dd>` : '');
  document.getElementById('view-sub').textContent = terrain
    ? `${terrain.mesh.triangleCount.toLocaleString('en')} triangles · seed ${terrain.seed}` : '';
  worker().then((w) => w.liveInstances()).then((n) => {
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances() + n} (${n} in the worker)`;
  }, () => {});
}

function renderLegend() {
  const item = (color, text) => `<span class="item"><span class="swatch bar" style="background:${color}"></span>${text}</span>`;
  document.getElementById('legend').innerHTML = item('#e08a2e', 'plane path and cutting plane') +
    item('#2f6fd0', 'downhill path') + item('#2b9348', 'start') + item('#c2412d', 'end');
}

function buildControls() {
  const chips = document.getElementById('pick-chips');
  for (const p of PICKS) {
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.key = p.key;
    b.innerHTML = `<span class="dot" style="background:${p.color}"></span>Place ${p.label.toLowerCase()}`;
    b.addEventListener('click', () => { state.pick = p.key; changed({ rebuild: false }); });
    chips.append(b);
  }
  const onChange = () => changed();
  const pc = document.getElementById('plane-controls');
  const tc = document.getElementById('terrain-controls');
  controls = [
    [pc, slider(state, 'tilt', { label: 'Tilt', min: -80, max: 80, step: 1, format: (v) => `${v}°`, onChange })],
    [pc, toggle(state, 'plane', { label: 'Show the cutting plane', onChange })],
    [tc, slider(state, 'seed', { label: 'Seed', min: 0, max: 60, step: 1, onChange })],
    [tc, slider(state, 'res', { label: 'Resolution', min: 8, max: 256, step: 8, format: (v) => `${v} × ${v}`, onChange })],
    [tc, slider(state, 'h', { label: 'Height', min: 0.2, max: 4, step: 0.1, format: (v) => v.toFixed(1), onChange })],
    [tc, slider(state, 'oct', { label: 'Octaves', min: 1, max: 8, step: 1, onChange })],
  ].map(([parent, c]) => { parent.append(c.el); return c; });
}

// ---- interaction --------------------------------------------------------------------------

const raycaster = new THREE.Raycaster();

// The terrain point under a page position, or null.
function pickAt(clientX, clientY) {
  const r = view.canvas.getBoundingClientRect();
  const ndc = new THREE.Vector2(((clientX - r.left) / r.width) * 2 - 1, -((clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(ndc, camera);
  const hit = raycaster.intersectObject(terrainObj, false)[0];
  return hit ? [hit.point.x, hit.point.y, hit.point.z] : null;
}

function place(key, x, z) {
  state[key] = [[R2(Math.max(-SIZE / 2, Math.min(SIZE / 2, x))), R2(Math.max(-SIZE / 2, Math.min(SIZE / 2, z)))]];
  const order = ['a', 'b', 'd'];
  state.pick = order[(order.indexOf(key) + 1) % 3];
  changed();
  undo?.commit();
}

// What undo steps through: the three placed points.
let undo = null;
const pointsEdit = () => ({ a: state.a, b: state.b, d: state.d });
function restorePoints(s) {
  Object.assign(state, s);
  changed();
}

function setupPicking(canvas) {
  let press = null;
  canvas.addEventListener('pointerdown', (ev) => {
    press = { id: ev.pointerId, x: ev.clientX, y: ev.clientY, multi: false };
  }, true);
  canvas.addEventListener('pointermove', (ev) => {
    if (press && ev.pointerId !== press.id) press.multi = true;
  }, true);
  canvas.addEventListener('pointerup', (ev) => {
    if (!press || ev.pointerId !== press.id) return;
    const moved = Math.hypot(ev.clientX - press.x, ev.clientY - press.y);
    const multi = press.multi;
    press = null;
    if (moved > 6 || multi) return;  // a drag orbits, a tap places
    const p = pickAt(ev.clientX, ev.clientY);
    if (p) place(state.pick, p[0], p[2]);
  });
  canvas.addEventListener('keydown', (ev) => {
    const k = { 1: 'a', 2: 'b', 3: 'd' }[ev.key];
    if (!k) return;
    state.pick = k;
    changed({ rebuild: false });
  });
}

// ---- frame loop ---------------------------------------------------------------------------

// A frame redraws the panel only after a change of state (orbiting redraws the view alone).
let panelDirty = true;
function changed({ rebuild = true } = {}) {
  if (rebuild) dirty = true;
  panelDirty = true;
  url.write(state);
  loop.request();
}

function frame() {
  if (dirty) {
    dirty = false;
    build();
  }
  if (panelDirty) {
    panelDirty = false;
    renderPanel();
  }
  view.drawNow();
  if (builtOnce) page.ready();  // once the first model is on screen (or failed)
}

function draw(renderer, { width, height }) {
  if (camera.aspect !== width / height) {
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
  renderer.render(scene, camera);
}

function reset() {
  Object.assign(state, page.defaults());
  for (const c of controls) c.refresh();
  orbit.set({ yaw: 0.35, pitch: 0.78, distance: 15.5 });
  url.flush(state);
  changed();
  undo?.commit();
}

// ---- start -------------------------------------------------------------------------------

async function main() {
  renderLegend();
  buildControls();
  const canvas = document.getElementById('view');
  const booted = await boot({
    status, load, setup: () => setupView3d(canvas, draw), needs: ['surfacePath', 'terrain'], api: 'surface',
  });
  if (!booted) return;
  ({ ib, views: view } = booted);
  codePanel(() => code(state, { size: SIZE, model }));
  setupPicking(canvas);
  orbit = orbitControl(canvas, {
    camera, target: new THREE.Vector3(0, -0.3, 0), yaw: 0.35, pitch: 0.78, distance: 15.5,
    minDistance: 3, maxDistance: 50, onChange: () => loop.request(),
  });
  document.getElementById('reset').addEventListener('click', reset);
  undo = page.undo({ capture: pointsEdit, restore: restorePoints, into: document.getElementById('point-tools') });
  page.expose({
    get model() {
      if (!model) return null;
      const pick = (r) => r && { reason: r.reason, count: r.points.length / 3, length: r.length, steps: r.steps,
        points: Array.from(r.points), faces: Array.from(r.faces), ...(r.plane && { plane: r.plane }) };
      return { from: model.from, to: model.to, drop: model.drop, plane: pick(model.plane), down: pick(model.down), errors: model.errors };
    },
    // Page position of a world point in the view (for tests that click the terrain).
    screenOf(p) {
      const r = canvas.getBoundingClientRect();
      const v = new THREE.Vector3(...p).project(camera);
      return [r.left + ((v.x + 1) / 2) * r.width, r.top + ((1 - v.y) / 2) * r.height];
    },
    terrainPoint: (x, z) => (terrain ? at([x, z]) : null),
    status: () => ({ text: status.text, kind: status.kind }),
    webgl2: () => view.gl instanceof WebGL2RenderingContext,
    liveInstances: async () => ib.liveInstances() + await (await worker()).liveInstances(),
    get undoSize() { return undo.size; },
  });
  page.onDispose(disposeTerrain);
  dirty = true;
  loop.request();
}

main();
