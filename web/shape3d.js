// SPDX-License-Identifier: MIT
// shape3d.js: the Shape 3D demo (method text Figs. 114-124).
//
// Two objects of different topology (the shared generators plus star shapes, a vase and a
// simple character) are morphed by one of three methods of the package:
// `ib.starInterpolator` (both sampled along the same rays from their kernel points),
// `ib.axialInterpolator` (slices perpendicular to each object's axis, rays or contours) and
// `ib.sphereMapInterpolator` (both mapped onto the sphere, edges overlaid into one merged
// mesh, whose topology the right-hand view draws: A's edges orange, B's blue). A t slider
// and Play drive the morph; a wireframe toggle shows the in-between mesh's triangles.
// The sphere map of each object (central projection, spherical relaxation, or the
// front/back split of Fig. 123 for shapes like the bent tube) is automatic or forced by the
// Sphere map control. Objects A and B are drawn beside the in-between. A method/object pair
// that cannot work (a vase or a torus for the star method, a torus for the sphere method) is
// greyed out in the selects, with the reason as the option's tooltip; the library's own test
// decides (starKernel, the mesh's Euler characteristic). A pair that still fails (a URL)
// keeps the last good in-between on screen and says why. State is in the URL.
import * as THREE from 'three';
import { load, loadWorker } from 'inbetween';
import { setupView3d, renderViewport, labelledViewport, orbitControl, disposeObject } from './kit/view3d.js';
import { slider, select, toggle } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { describeError } from './kit/status.js';
import { createPage } from './kit/page.js';
import { codePanel } from './kit/code.js';
import { code } from './shape3d/code.js';
import { chordLines, edgeLines } from './shape3d/lines.js';
import { workerApi, latest, progress, track, nextTask } from './kit/offthread.js';

// ---- constants ----------------------------------------------------------------------

const OBJECTS = [
  { value: 'cube', label: 'Cube (4 x 4 per face)' },
  { value: 'sphere', label: 'UV sphere' },
  { value: 'star', label: 'Star shape (6 spikes)' },
  { value: 'spiky', label: 'Spiky ball (14 spikes)' },
  { value: 'character', label: 'Simple character' },
  { value: 'vase', label: 'Vase (not star-shaped)' },
  { value: 'bent', label: 'Bent tube (270°, not star-shaped)' },
  { value: 'cylinder', label: 'Cylinder' },
  { value: 'torus', label: 'Torus (genus 1)' },
];
const METHODS = [
  { value: 'star', label: 'Star-shaped: rays from the kernel (Figs. 114-115)' },
  { value: 'axial', label: 'Axial slices (Figs. 116-119)' },
  { value: 'sphere', label: 'Sphere mapping, merged topology (Figs. 120-124)' },
];
const MAPPINGS = [
  { value: 'auto', label: 'Automatic (central, relaxation, split)' },
  { value: 'central', label: 'Central projection (star-shaped only)' },
  { value: 'relaxation', label: 'Spherical relaxation' },
  { value: 'split', label: 'Front/back split, Tutte disks (Fig. 123)' },
];
const ABOUT = {
  star: 'Each object must be star-shaped: a linear program finds the point farthest inside all face planes (the kernel). Rays from it along the vertices of a geodesic icosphere sample both objects; the radii and the centres are interpolated and the icosphere\'s triangles make the in-between mesh.',
  axial: 'Each object gets a central axis (its principal axis through the centroid); slices perpendicular to it are sampled along rays from the axis (star-shaped polygons, Fig. 117) or as plane contours at equal arc length (Fig. 119). Points are interpolated in the axis frames and the slices rebuilt as a tube with caps.',
  sphere: 'Both genus-0 objects are mapped onto the unit sphere without fold-overs: star-shaped ones by projection from their kernel points, others by spherical relaxation (the vase) or, where that cannot untangle them (the bent tube), by splitting them into a front and a back disk along a loop of edges (Fig. 123), embedding each disk in a circle by Tutte\'s barycentric method with the loop placed by normalized arc length (Fig. 124), and lifting the disks onto the two sides of the sphere. Their edges are overlaid (each edge\'s intersection list, Fig. 121), the merged faces triangulated (Fig. 122), and every merged vertex located in both objects: the merged mesh is exactly A at t = 0 and exactly B at t = 1.',
};
const COLOR_A = new THREE.Color(0xd0763a);
const COLOR_B = new THREE.Color(0x3f6fc1);

const SCHEMA = {
  a: field.choice('cube', OBJECTS.map((o) => o.value)),
  b: field.choice('star', OBJECTS.map((o) => o.value)),
  m: field.choice('sphere', METHODS.map((o) => o.value)),
  t: field.number(0.5, { min: 0, max: 1, digits: 3 }),
  dir: field.number(2562, { min: 12, max: 10242, integer: true, step: 10 }),
  sl: field.number(32, { min: 2, max: 128, integer: true }),
  ry: field.number(48, { min: 3, max: 128, integer: true }),
  smp: field.choice('rays', ['rays', 'contours']),
  smap: field.choice('auto', MAPPINGS.map((o) => o.value)),
  wf: field.boolean(false),
  mg: field.boolean(true),
  dur: field.number(4, { min: 1, max: 30 }),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__shape3dReady', name: '__shape3d' });
const state = page.state;
const url = page.url;
const status = page.status;

let ib = null;
// The builds (object meshes, their traits, the interpolator) and the in-between's positions
// run in a worker: the interpolator is a proxy of one held there.
const worker = workerApi(loadWorker);
let interp = null;       // the current interpolator (a worker proxy; disposed when replaced)
let model = null;        // what the panel and the tests read
let objects = null;      // { a, b }: plain meshes of the chosen objects
let view = null;
let orbit = null;
let playing = false;
let clockStart = 0;
let controls = [];
let needsBuild = true;
let needsGeometry = true; // the in-between's positions are behind state.t or the interpolator
let pending = false;
let shownPair = null;     // { a, b, m } of the interpolator on screen
let traits = {};          // object name -> { starShaped, genus0 } (see objectTraits)
let positionsInFlight = false;  // one positionsAt request at a time; the newest t follows it
let builtOnce = false;    // the first build (or its failure) is done: the page is ready
let drawWanted = true;    // the next frame draws (a frame that only starts a build does not)

// ---- scene --------------------------------------------------------------------------

function lights(scene) {
  scene.add(new THREE.HemisphereLight(0xffffff, 0xc9c2b4, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, 5, 4);
  scene.add(sun);
}
const scene = new THREE.Scene();
lights(scene);
const sphereScene = new THREE.Scene();
lights(sphereScene);
const keyScenes = { a: new THREE.Scene(), b: new THREE.Scene() };
lights(keyScenes.a);
lights(keyScenes.b);
const keyMeshes = { a: null, b: null };
const camera = new THREE.PerspectiveCamera(38, 1, 0.05, 100);

const solidMaterial = new THREE.MeshLambertMaterial({
  color: 0xffffff, side: THREE.DoubleSide,
  polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
});
const wireMaterial = new THREE.MeshBasicMaterial({ color: 0x1d2430, wireframe: true, transparent: true, opacity: 0.35 });
let geometry = null;
let solid = null;
let wire = null;
let sphereGroup = new THREE.Group();
sphereScene.add(sphereGroup);

// ---- objects ------------------------------------------------------------------------

// A plain { positions, triangles } copy of a generator's mesh made in the worker (its
// fields arrive as copies; the mesh there is disposed).
async function plain(made) {
  const m = await made;
  const out = { positions: Float64Array.from(m.positions), triangles: Uint32Array.from(m.triangles) };
  if (typeof m.dispose === 'function') await m.dispose();
  return out;
}

function makeObject(name, w) {
  switch (name) {
    case 'cube': return plain(w.cube({ size: 1.4, subdivisions: 4 }));
    case 'sphere': return plain(w.uvSphere({ radius: 0.9, segments: 32, rings: 16 }));
    case 'star': return plain(w.starShape({ radius: 0.6, spikes: 6, spike: 0.8, directions: 642 }));
    case 'spiky': return plain(w.starShape({ radius: 0.55, spikes: 14, spike: 1.0, directions: 2562 }));
    case 'character': return plain(w.character({ height: 2, directions: 2562 }));
    case 'vase': return plain(w.vase({ height: 2, segments: 48, stacks: 48 }));
    case 'cylinder': return plain(w.cylinder({ radius: 0.5, height: 1.8, segments: 32, stacks: 6 }));
    case 'bent': return bentTube(w);
    case 'torus': return plain(w.torus({ majorRadius: 0.7, minorRadius: 0.25, radial: 32, tubular: 16 }));
    default: throw new RangeError(`unknown object ${name}`);
  }
}

// A thick C: a capped cylinder bent through 270 degrees (not star-shaped, and spherical
// relaxation cannot untangle it: the sphere method maps it by the front/back split).
async function bentTube(w) {
  const m = await plain(w.cylinder({ radius: 0.22, height: 4, segments: 24, stacks: 40 }));
  const p = m.positions;
  for (let i = 0; i < p.length; i += 3) {
    const a = (p[i + 1] / 4) * 1.5 * Math.PI, r = 0.75 + p[i];
    p[i] = r * Math.cos(a);
    p[i + 1] = r * Math.sin(a);
  }
  return m;
}

function disposeInterp() {
  interp?.dispose().catch(() => {});
  interp = null;
}

// What each method needs of an object, from the library: star-shaped (a kernel point sees
// the whole surface) and genus 0 (closed, manifold, one piece, Euler characteristic 2).
async function objectTraits(name, data, w) {
  if (traits[name]) return traits[name];
  const kernel = await w.starKernel(data);
  const mesh = await w.mesh(data.positions, data.triangles);
  const topo = await mesh.topology();
  await mesh.dispose();
  const genus0 = topo.closed && topo.manifold && topo.components === 1 && topo.eulerCharacteristic === 2;
  traits[name] = { starShaped: kernel.starShaped, genus0 };
  return traits[name];
}

// 'Cube (4 x 4 per face)' -> 'cube', 'UV sphere' stays as it is.
const labelOf = (name) => {
  const l = OBJECTS.find((o) => o.value === name).label.replace(/ \(.*\)$/, '');
  return /^[A-Z][a-z]/.test(l) ? l[0].toLowerCase() + l.slice(1) : l;
};

// Why method m (with sphere map smap) cannot morph objects a and b, in UI words, or null.
function pairProblem(m, smap, a, b) {
  for (const name of [a, b]) {
    const t = traits[name];
    if (!t) continue;
    if (m === 'star' && !t.starShaped)
      return `The ${labelOf(name)} is not star-shaped: no point inside it sees its whole surface, so rays from a kernel point cannot sample it. Use axial slices or sphere mapping.`;
    if (m === 'sphere' && !t.genus0)
      return `The ${labelOf(name)} has a hole (genus 1): sphere mapping needs objects without holes. Use axial slices.`;
    if (m === 'sphere' && smap === 'central' && !t.starShaped)
      return `Central projection needs a star-shaped object; the ${labelOf(name)} is not. Use the automatic sphere map.`;
  }
  return null;
}

// Greys out the select options that would make a pair that cannot work, with the reason.
function markImpossible() {
  const mark = (control, problemOf) => {
    for (const opt of control.el.querySelector('select').options) {
      const why = problemOf(opt.value);
      opt.disabled = !!why && opt.value !== state[control.key];
      opt.title = why || '';
      opt.classList.toggle('cannot', !!why);
    }
  };
  mark(controls.byKey.a, (v) => pairProblem(state.m, state.smap, v, state.b));
  mark(controls.byKey.b, (v) => pairProblem(state.m, state.smap, state.a, v));
  mark(controls.byKey.m, (v) => pairProblem(v, state.smap, state.a, state.b));
  mark(controls.byKey.smap, (v) => pairProblem(state.m, v, state.a, state.b));
}

function setKeyMesh(which, data, color) {
  if (keyMeshes[which]) {
    keyScenes[which].remove(keyMeshes[which]);
    keyMeshes[which].geometry.dispose();
    keyMeshes[which].material.dispose();
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(data.positions), 3));
  g.setIndex(new THREE.BufferAttribute(data.triangles, 1));
  g.computeVertexNormals();
  keyMeshes[which] = new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color, side: THREE.DoubleSide }));
  keyScenes[which].add(keyMeshes[which]);
}

// sphere: { merged, maps } of a sphere-map interpolator (fetched with it), or null.
function buildSphereView(sphere) {
  disposeObject(sphereGroup);
  sphereScene.remove(sphereGroup);
  sphereGroup = new THREE.Group();
  sphereScene.add(sphereGroup);
  if (!sphere) return;
  const { merged, maps } = sphere;
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(merged.positions), 3));
  g.setIndex(new THREE.BufferAttribute(merged.triangles, 1));
  g.computeVertexNormals();
  sphereGroup.add(new THREE.Mesh(g, new THREE.MeshLambertMaterial({
    color: 0xf4f1ea, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
  })));
  sphereGroup.add(chordLines(merged.triangles, merged.positions, 0x9aa3ad, 0.45));
  sphereGroup.add(edgeLines(objects.a.triangles, maps.a, COLOR_A, 1.003));
  sphereGroup.add(edgeLines(objects.b.triangles, maps.b, COLOR_B, 1.004));
}

// Everything the library computes for one choice of objects and method, in the worker:
// { objects, next (the interpolator proxy, or null), problem, sphere, triangles, ms }. A newer
// request overtakes it (kit/offthread.js): it stops between steps, and what it made is dropped.
async function buildInWorker(choice, stale) {
  const w = await worker();
  const t0 = performance.now();
  let next = null, problem = null, sphere = null, triangles = null, objects = null;
  try {
    objects = { a: await makeObject(choice.a, w), b: await makeObject(choice.b, w) };
    for (const o of OBJECTS) {
      if (stale()) return { objects, next: null, stale: true };
      const data = o.value === choice.a ? objects.a : o.value === choice.b ? objects.b : traits[o.value] ? null : await makeObject(o.value, w);
      if (data) await objectTraits(o.value, data, w);
    }
    problem = pairProblem(choice.m, choice.smap, choice.a, choice.b);
    if (!problem && !stale()) {
      if (choice.m === 'star') next = await w.starInterpolator(objects.a, objects.b, { directions: choice.dir });
      else if (choice.m === 'axial') next = await w.axialInterpolator(objects.a, objects.b, { slices: choice.sl, rays: choice.ry, sampling: choice.smp });
      else next = await w.sphereMapInterpolator(objects.a, objects.b, { mapping: choice.smap });
      triangles = await next.triangles();
      if (choice.m === 'sphere') sphere = { merged: await next.merged(), maps: await next.sphereMaps() };
    }
  } catch (err) {
    next?.dispose().catch(() => {});
    next = null;
    problem = `This method could not morph these objects. Details: ${describeError(err)}`;
  }
  return { objects, next, problem, sphere, triangles, ms: performance.now() - t0 };
}

const buildProgress = progress(status, 'Building the in-between in a worker');
const requestBuild = latest(buildInWorker, { drop: (r) => r?.next?.dispose().catch(() => {}) });

function build() {
  needsBuild = false;
  const choice = { a: state.a, b: state.b, m: state.m, smap: state.smap, dir: state.dir, sl: state.sl, ry: state.ry, smp: state.smp };
  buildProgress.show();
  requestBuild(choice).then((r) => {
    if (r === undefined) return;  // overtaken by a newer request
    buildProgress.hide();
    showBuild(choice, r);
  }, (err) => {
    buildProgress.hide();
    status.error(err);
  }).finally(() => {
    builtOnce = true;
    schedule();
  });
}

// A finished build on screen: the key objects, and the in-between if there is one.
function showBuild(choice, r) {
  const t0 = performance.now();
  applyBuild(choice, r);
  if (model) model.showMs = performance.now() - t0;
}
function applyBuild(choice, { objects: made, next, problem, sphere, triangles, ms }) {
  needsGeometry = true;
  if (made?.a && made?.b) {
    objects = made;
    setKeyMesh('a', objects.a, COLOR_A);
    setKeyMesh('b', objects.b, COLOR_B);
  }
  markImpossible();
  if (!next) {
    // The last good in-between stays on screen; the panel says what it shows.
    status.error(interp ? `${problem} Still showing the last good in-between (A: ${shownPair.a}, B: ${shownPair.b}).` : problem);
    renderStats();
    showLive();
    return;
  }
  status.clear();
  disposeInterp();
  interp = next;
  shownPair = { a: choice.a, b: choice.b, m: choice.m };
  if (solid) {
    scene.remove(solid, wire);
    geometry.dispose();
    solid = wire = geometry = null;
  }
  geometry = new THREE.BufferGeometry();
  const position = new THREE.BufferAttribute(new Float32Array(interp.vertexCount * 3), 3);
  position.setUsage(THREE.DynamicDrawUsage);
  geometry.setAttribute('position', position);
  geometry.setIndex(new THREE.BufferAttribute(triangles, 1));
  solid = new THREE.Mesh(geometry, solidMaterial);
  wire = new THREE.Mesh(geometry, wireMaterial);
  solid.visible = wire.visible = false;  // until its first positions arrive
  scene.add(solid, wire);
  model = {
    method: choice.m,
    pair: { ...shownPair },
    vertexCount: interp.vertexCount,
    triangleCount: interp.triangleCount,
    buildMs: ms,
    ...(choice.m === 'sphere' ? {
      intersections: interp.intersections, steinerPoints: interp.steinerPoints, perturbation: interp.perturbation,
      mappingA: interp.mappingA, mappingB: interp.mappingB,
    } : {}),
    ...(choice.m === 'star' ? { kernelA: interp.kernelA, kernelB: interp.kernelB } : {}),
  };
  // The merged topology's view (its mesh and the objects' edges on their sphere maps) in a
  // task of its own: the in-between is drawn first, and neither step is one long task.
  buildSphereView(null);
  if (sphere) {
    const shown = interp;
    track(nextTask().then(() => {
      if (interp !== shown) return;
      const t0 = performance.now();
      buildSphereView(sphere);
      if (model) model.showMs += performance.now() - t0;
      schedule();
    }));
  }
  renderStats();
  showLive();
}

// Live C++ objects on this thread and in the worker.
function showLive() {
  worker().then((w) => w.liveInstances()).then((n) => {
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances() + n} (${n} in the worker)`;
  }, () => {});
}

// Positions and normals at state.t, from the worker into the same buffers (only when t or
// the mesh changed; one request at a time, the newest t after it).
function updateGeometry() {
  if (wire) wire.visible = state.wf && solid.visible;
  if (!interp || !needsGeometry || positionsInFlight) return;
  needsGeometry = false;
  positionsInFlight = true;
  const shown = interp, t = state.t, g = geometry;
  track(shown.positionsAt(t)).then((p) => {
    if (shown !== interp) return;
    const attr = g.getAttribute('position');
    attr.array.set(p);
    attr.needsUpdate = true;
    g.computeVertexNormals();
    g.computeBoundingSphere();
    solidMaterial.color.copy(COLOR_A).lerp(COLOR_B, t);
    solid.visible = true;
    wire.visible = state.wf;
  }, () => {}).finally(() => {
    positionsInFlight = false;
    schedule();
  });
}

function renderStats() {
  const dl = document.getElementById('stats');
  document.getElementById('about').textContent = ABOUT[state.m];
  if (!model) {
    dl.innerHTML = '';
    return;
  }
  const pairShown = shownPair && (shownPair.a !== state.a || shownPair.b !== state.b || shownPair.m !== state.m);
  document.getElementById('sub-left').textContent = pairShown ? `last good: ${shownPair.a} → ${shownPair.b}` : `t = ${state.t.toFixed(2)}`;
  document.getElementById('sub-a').textContent = labelOf(state.a);
  document.getElementById('sub-b').textContent = labelOf(state.b);
  const fmt = (p) => `(${p.map((v) => (Math.abs(v) < 0.005 ? 0 : v).toFixed(2)).join(', ')})`;
  let html = `<dt>in-between mesh</dt><dd id="counts">${model.vertexCount} vertices, ${model.triangleCount} triangles</dd>` +
    `<dt>built in</dt><dd>${model.buildMs.toFixed(0)} ms</dd>`;
  if (model.kernelA) html += `<dt>kernel points</dt><dd>A ${fmt(model.kernelA.point)}, B ${fmt(model.kernelB.point)}</dd>`;
  if (state.m === 'sphere')
    html += `<dt>sphere maps</dt><dd id="mappings">A ${model.mappingA}, B ${model.mappingB}</dd>` +
      `<dt>edge crossings</dt><dd id="crossings">${model.intersections}</dd><dt>face centres added</dt><dd>${model.steinerPoints}</dd>` +
      (model.perturbation ? `<dt>B's map turned</dt><dd>${model.perturbation} step(s) (coinciding vertices)</dd>` : '');
  dl.innerHTML = html;
  document.getElementById('sub-right').textContent = 'A orange, B blue';
}

// ---- drawing --------------------------------------------------------------------------

const showMerged = () => state.m === 'sphere' && state.mg && !!interp;

// The in-between (and the merged topology beside it) on top, objects A and B below; each
// view is drawn under its label.
function layout(width, height) {
  const split = showMerged();
  const top = Math.round(height * 0.66);
  const half = Math.floor(width / 2);
  return {
    main: { x: 0, y: 0, width: split ? half : width, height: top },
    merged: split ? { x: half, y: 0, width: width - half, height: top } : null,
    a: { x: 0, y: top, width: half, height: height - top },
    b: { x: half, y: top, width: width - half, height: height - top },
  };
}

const label = (id) => document.getElementById(id);

function draw(renderer, { width, height }) {
  const cells = layout(width, height);
  label('label-right').hidden = !cells.merged;
  renderViewport(renderer, scene, camera, labelledViewport(label('label-left'), cells.main));
  if (cells.merged) renderViewport(renderer, sphereScene, camera, labelledViewport(label('label-right'), cells.merged));
  renderViewport(renderer, keyScenes.a, camera, labelledViewport(label('label-a'), cells.a));
  renderViewport(renderer, keyScenes.b, camera, labelledViewport(label('label-b'), cells.b));
}

function frame(now) {
  pending = false;
  if (playing) {
    const d = state.dur * 1000;
    const phase = ((now - clockStart) % (2 * d)) / d;  // there and back
    state.t = phase <= 1 ? phase : 2 - phase;
    needsGeometry = true;
  }
  if (needsBuild) build();
  updateGeometry();
  if (drawWanted || playing) view.drawNow();
  drawWanted = false;
  const time = document.getElementById('time');
  if (document.activeElement !== time || playing) time.value = state.t;
  document.getElementById('time-out').textContent = `t ${state.t.toFixed(3)}`;
  if (!pairShownDiffers()) document.getElementById('sub-left').textContent = `t = ${state.t.toFixed(2)}`;
  if (playing) schedule();
  // Ready once the first build is on screen (or has failed).
  if (builtOnce) page.ready();
}

const pairShownDiffers = () => !!shownPair && (shownPair.a !== state.a || shownPair.b !== state.b || shownPair.m !== state.m);

// draw: false for a frame that only starts a build (the picture changes when it arrives).
function schedule({ draw = true } = {}) {
  if (draw) drawWanted = true;
  if (pending) return;
  pending = true;
  requestAnimationFrame(frame);
}

function changed({ rebuild = false, writeUrl = true } = {}) {
  if (rebuild) needsBuild = true;
  updateVisibility();
  if (writeUrl) url.write(state);
  schedule({ draw: !rebuild });
}

function setPlaying(on) {
  playing = on;
  const b = document.getElementById('play');
  b.textContent = on ? 'Pause' : 'Play';
  b.setAttribute('aria-label', on ? 'Pause' : 'Play');
  if (on) {
    // Continue from the current t (on the way there).
    clockStart = performance.now() - state.t * state.dur * 1000;
  } else {
    url.write(state);
  }
  schedule();
}

function setTime(t) {
  state.t = Math.min(1, Math.max(0, t));
  needsGeometry = true;
  url.write(state);
  schedule();
}

// ---- panel ------------------------------------------------------------------------------

function updateVisibility() {
  controls.updateVisibility?.();
}

function buildControls() {
  const mBox = document.getElementById('method-controls');
  const m = select(state, 'm', { label: 'Method', options: METHODS, onChange: () => changed({ rebuild: true }) });
  const dir = slider(state, 'dir', { label: 'Rays (icosphere vertices)', min: 12, max: 10242, step: 10, onChange: () => changed({ rebuild: true }) });
  const sl = slider(state, 'sl', { label: 'Slices', min: 2, max: 128, step: 1, onChange: () => changed({ rebuild: true }) });
  const ry = slider(state, 'ry', { label: 'Points per slice', min: 3, max: 128, step: 1, onChange: () => changed({ rebuild: true }) });
  const smp = select(state, 'smp', {
    label: 'Slice sampling',
    options: [{ value: 'rays', label: 'Rays from the axis (Fig. 117)' }, { value: 'contours', label: 'Contours by arc length (Fig. 119)' }],
    onChange: () => changed({ rebuild: true }),
  });
  const smap = select(state, 'smap', { label: 'Sphere map', options: MAPPINGS, onChange: () => changed({ rebuild: true }) });
  mBox.append(m.el, dir.el, sl.el, ry.el, smp.el, smap.el);
  const oBox = document.getElementById('object-controls');
  const a = select(state, 'a', { label: 'Object A (t = 0)', options: OBJECTS, onChange: () => changed({ rebuild: true }) });
  const b = select(state, 'b', { label: 'Object B (t = 1)', options: OBJECTS, onChange: () => changed({ rebuild: true }) });
  oBox.append(a.el, b.el);
  const vBox = document.getElementById('view-controls');
  const wf = toggle(state, 'wf', { label: 'Wireframe', onChange: () => changed() });
  const mg = toggle(state, 'mg', { label: 'Show the merged topology (sphere method)', onChange: () => changed() });
  const dur = slider(state, 'dur', { label: 'Duration (one way)', min: 1, max: 30, step: 1, format: (v) => `${v} s`, onChange: () => changed() });
  vBox.append(wf.el, mg.el, dur.el);
  controls = [m, dir, sl, ry, smp, smap, a, b, wf, mg, dur];
  controls.byKey = { m, smap, a, b };
  controls.updateVisibility = () => {
    dir.show(state.m === 'star');
    sl.show(state.m === 'axial');
    ry.show(state.m === 'axial');
    smp.show(state.m === 'axial');
    mg.show(state.m === 'sphere');
    smap.show(state.m === 'sphere');
  };
  updateVisibility();
}

function reset() {
  setPlaying(false);
  Object.assign(state, page.defaults());
  for (const c of controls) c.refresh();
  url.flush(state);
  changed({ rebuild: true, writeUrl: false });
}

// ---- start --------------------------------------------------------------------------------

async function main() {
  buildControls();
  const canvas = document.getElementById('view');
  try {
    view = setupView3d(canvas, draw);
  } catch (err) {
    status.error(`WebGL2 is not available: ${describeError(err)}`);
    document.body.dataset.ready = 'error';
    return;
  }
  try {
    ib = await load();
  } catch (err) {
    status.error(`Could not load the inbetween library: ${describeError(err)}`);
    document.body.dataset.ready = 'error';
    return;
  }
  codePanel(() => code(state));
  if (typeof ib.sphereMapInterpolator !== 'function') {
    status.error('This build of the inbetween package has no shape3d API yet (rebuild dist/ with npm run build).');
    document.body.dataset.ready = 'error';
    return;
  }
  orbit = orbitControl(canvas, {
    camera, target: new THREE.Vector3(0, 0, 0), yaw: 0.6, pitch: 0.35, distance: 5.2,
    minDistance: 1.5, maxDistance: 20, onChange: () => schedule(),
  });
  document.getElementById('play').addEventListener('click', () => setPlaying(!playing));
  const time = document.getElementById('time');
  time.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(time.value));
  });
  document.getElementById('reset').addEventListener('click', reset);
  document.addEventListener('keydown', (ev) => {
    if (ev.key !== ' ' || ev.target.closest?.('input, select, button, textarea')) return;
    ev.preventDefault();
    setPlaying(!playing);
  });
  page.expose({
    get model() { return model ? JSON.parse(JSON.stringify(model)) : null; },
    get playing() { return playing; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (t) => setTime(t),
    // The in-between mesh's positions at the current t (a plain array, for tests).
    positions: async () => (interp ? Array.from(await interp.positionsAt(state.t)) : null),
    // Why the method / object option cannot be chosen now ('' when it can): the tooltip.
    optionTitle: (key, value) => controls.byKey[key].el.querySelector(`option[value="${value}"]`).title,
    optionDisabled: (key, value) => controls.byKey[key].el.querySelector(`option[value="${value}"]`).disabled,
    shownPair: () => (shownPair ? { ...shownPair } : null),
    keyVertexCounts: () => ({ a: keyMeshes.a?.geometry.attributes.position.count ?? 0, b: keyMeshes.b?.geometry.attributes.position.count ?? 0 }),
    // Canvas-relative rectangles of the views (CSS pixels), for tests.
    cells: () => { const r = canvas.getBoundingClientRect(); return layout(r.width, r.height); },
    status: () => status.text,
    webgl2: () => view.gl instanceof WebGL2RenderingContext,
    liveInstances: async () => ib.liveInstances() + await (await worker()).liveInstances(),
  });
  page.onDispose(disposeInterp);
  schedule();
}

main();
