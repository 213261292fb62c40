// SPDX-License-Identifier: MIT
// camera.js: the Camera path demo (method text EQ 56-58, Figs. 58-61).
//
// The user edits a 3D path (Catmull-Rom or B-spline of points dragged over a ground plane,
// Shift-drag for height); the page asks for frames along it (`ib.frames(curve, us, { method })`):
// Frenet, rotation-minimizing or center of interest (a draggable point looked at). Tripods
// show the frames (tangent blue, normal green, binormal red); the spans where the Frenet frame
// is undefined (straight runs, inflections) are drawn orange on the path. The second view
// looks through a camera riding the path: forward, up, right = the frame's tangent, normal,
// binormal (center of interest: view direction, up, right; the subtitle says which). URL state.
import * as THREE from 'three';
import { load } from 'inbetween';
import { setupView3d, renderViewport, orbitControl, makeLines, setLine, tube, disposeObject, bakeLambert } from './kit/view3d.js';
import { slider, select, toggle } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { createPage } from './kit/page.js';
import { drag3d, screenOf, horizontalPlane, verticalPlane } from './kit/drag3d.js';
import { frameLoop, playClock, onSpace } from './kit/loop.js';
import { boot } from './kit/boot.js';
import { R3 } from './kit/units.js';
import { codeCard } from './camera/code.js';

// ---- constants ----------------------------------------------------------------------

const MAX_POINTS = 16;
const SAMPLES = 480; // frames per build; tripods are every few of them
const R2 = (v) => Math.round(v * 100) / 100;
const EXTENT = 10; // the ground spans [-EXTENT, EXTENT] in x and z
const MAX_H = 6;

const METHODS = [
  { value: 'frenet', label: 'Frenet (EQ 56)' },
  { value: 'rotationMinimizing', label: 'Rotation-minimizing (double reflection)' },
  { value: 'centerOfInterest', label: 'Center of interest (EQ 57)' },
];
const ABOUT = {
  frenet: 'Tangent along P′, binormal along P′ × P″, normal towards the centre of curvature. Where P′ × P″ vanishes (the straight run, inflection points) the frame is undefined: the library fills it by turning the neighbouring frames about the tangent (orange spans). Across an inflection the textbook frame flips 180°; the library keeps the sign closest to the previous frame instead, so after an inflection the normal points away from the centre of curvature.',
  rotationMinimizing: 'Carried along the path by double reflection (Wang et al. 2008): no spin about the tangent from one sample to the next, so straight runs and inflections are calm. Bank leans the normal into the turns; closed paths can spread the leftover twist so the frame closes.',
  centerOfInterest: 'The camera looks at the centre of interest (the orange ball: drag it too), its right vector is view × up and its up is right × view (EQ 57), so the horizon stays level.',
};
// What the ride-along camera's axes are, per method (its subtitle), and the legend's words
// for the three rods.
const RIDE = {
  frenet: 'forward = tangent, up = normal (towards the centre of curvature)',
  rotationMinimizing: 'forward = tangent, up = the carried normal (no spin about the tangent)',
  centerOfInterest: 'forward = towards the centre of interest, up = right × forward (level horizon, EQ 57)',
};
const AXIS_WORDS = {
  frenet: ['tangent (forward)', 'normal (camera up)', 'binormal (right)'],
  rotationMinimizing: ['tangent (forward)', 'carried normal (camera up)', 'binormal (right)'],
  centerOfInterest: ['view direction (forward, to the centre)', 'camera up', 'right (view × up)'],
};
const COLORS = { tangent: 0x3f6fc1, normal: 0x3a9a4c, binormal: 0xd1493f, path: 0x1d2430, filled: 0xe08a2e, handle: 0xffffff, selected: 0x2b6f75, center: 0xe08a2e };

const DEFAULT_POINTS = [
  [-7, 1.2, -4], [-4, 1.2, -4], [-1, 1.2, -4], [2, 1.2, -4],
  [6, 2.2, -1.5], [4.5, 3, 3.5], [0, 1.6, 2], [-3.5, 2.6, 5], [-7, 1.8, 2],
];

const inRange = (p) => Math.abs(p[0]) <= EXTENT && Math.abs(p[2]) <= EXTENT && p[1] >= 0 && p[1] <= MAX_H;
const SCHEMA = {
  p: field.tuples(DEFAULT_POINTS, {
    arity: 3, minCount: 4, maxCount: MAX_POINTS, digits: 2,
    ranges: [[-EXTENT, EXTENT], [0, MAX_H], [-EXTENT, EXTENT]],
  }),
  f: field.choice('catmullRom', ['catmullRom', 'bspline']),
  closed: field.boolean(false),
  m: field.choice('frenet', METHODS.map((m) => m.value)),
  c: field.tuples([[0, 0.8, 0]], { arity: 3, minCount: 1, maxCount: 1, digits: 2, check: (l) => l.every(inRange) }),
  n: field.number(32, { min: 4, max: 120, integer: true }),
  bank: field.number(0, { min: -2, max: 2, digits: 2 }),
  twist: field.boolean(false),
  u: field.number(0.3, { min: 0, max: 1, digits: 3 }),
  dur: field.number(12, { min: 2, max: 60 }),
  sel: field.number(-1, { min: -1, max: MAX_POINTS - 1, integer: true }),
  len: field.number(0.7, { min: 0.2, max: 2, digits: 2 }),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__cameraReady', name: '__camera' });
const state = page.state;
if (state.sel >= state.p.length) state.sel = -1;
const url = page.url;
const status = page.status;

let ib = null;
let curve = null;
let model = null;
let dirty = true;
let editorView = null;
let throughView = null;
let orbit = null;
let controls = [];
let heightControl = null;
let undo = null;          // the undo stack of the path edits

// ---- the scene ------------------------------------------------------------------------

const scene = new THREE.Scene();
scene.fog = new THREE.Fog(0xfdfdfb, 26, 60);
const LIGHTS = {
  hemisphere: { sky: 0xffffff, ground: 0xc9c2b4, intensity: 2.0 },
  sun: { direction: [6, 12, 5], color: 0xffffff, intensity: 1.8 },
};
scene.add(new THREE.HemisphereLight(LIGHTS.hemisphere.sky, LIGHTS.hemisphere.ground, LIGHTS.hemisphere.intensity));
const sun = new THREE.DirectionalLight(LIGHTS.sun.color, LIGHTS.sun.intensity);
sun.position.set(...LIGHTS.sun.direction);
scene.add(sun);

// The ground's (flat, fixed) lighting baked into one colour: it fills most of both views.
const groundAlbedo = new THREE.Color(0xf1efe8);
const groundLit = bakeLambert([0, 1, 0], [groundAlbedo.r, groundAlbedo.g, groundAlbedo.b], LIGHTS);
const ground = new THREE.Mesh(new THREE.PlaneGeometry(2 * EXTENT + 4, 2 * EXTENT + 4),
  new THREE.MeshBasicMaterial({ color: new THREE.Color(groundLit[0], groundLit[1], groundLit[2]) }));
ground.rotation.x = -Math.PI / 2;
ground.position.y = -0.002;
scene.add(ground);
const grid = new THREE.GridHelper(2 * EXTENT, 20, 0xc9c5bb, 0xe2dfd6);
scene.add(grid);

// Landmarks so that the view through the camera shows where it is going.
const landmarkGroup = new THREE.Group();
[
  [[-8.5, 0, -7.5], [0.9, 2.6, 0.9], 0x2b6f75], [[8, 0, -7], [1.2, 1.4, 1.2], 0xb8612c],
  [[8.5, 0, 6.5], [0.8, 3.4, 0.8], 0x8a63c9], [[-8, 0, 7.5], [1.6, 1, 1.6], 0x3f6fc1],
  [[0, 0, -8.5], [3, 0.7, 0.7], 0xa88a12], [[-0.5, 0, 8.5], [0.7, 2, 0.7], 0xd1493f],
  [[9, 0, 0], [0.7, 1.8, 2.4], 0x3a9a4c], [[-9, 0, -1], [0.7, 2.2, 0.7], 0x5f6b7a],
].forEach(([p, s, c]) => {
  const m = new THREE.Mesh(new THREE.BoxGeometry(...s), new THREE.MeshLambertMaterial({ color: c }));
  m.position.set(p[0], s[1] / 2, p[2]);
  landmarkGroup.add(m);
});
const cone = new THREE.Mesh(new THREE.ConeGeometry(0.7, 1.8, 24), new THREE.MeshLambertMaterial({ color: 0xe7e4dc }));
cone.position.set(2.5, 0.9, 0.5);
landmarkGroup.add(cone);
scene.add(landmarkGroup);

// Editor-only objects (hidden in the view through the camera).
const editorOnly = new THREE.Group();
scene.add(editorOnly);
const polygon = makeLines('strip', { vertexColors: false, color: 0xa3abb6, opacity: 0.9 });
editorOnly.add(polygon);
const drops = makeLines('segments', { vertexColors: false, color: 0xb9bec6, opacity: 0.8 });
editorOnly.add(drops);
const rodGeom = new THREE.CylinderGeometry(0.022, 0.022, 1, 6);
const rods = [COLORS.tangent, COLORS.normal, COLORS.binormal].map((c) => {
  const r = new THREE.InstancedMesh(rodGeom, new THREE.MeshLambertMaterial({ color: c }), 3 * 121);
  r.count = 0;
  r.frustumCulled = false;
  editorOnly.add(r);
  return r;
});
// The control-point handles and their ground shadows: two instanced meshes (two draw calls
// for all of them), the selected handle coloured per instance.
const handles = new THREE.InstancedMesh(new THREE.SphereGeometry(0.26, 16, 10),
  new THREE.MeshLambertMaterial({ color: 0xffffff }), MAX_POINTS);
const shadows = new THREE.InstancedMesh(new THREE.CircleGeometry(0.24, 20).rotateX(-Math.PI / 2),
  new THREE.MeshBasicMaterial({ color: 0x98a2b0, transparent: true, opacity: 0.45 }), MAX_POINTS);
handles.count = shadows.count = 0;
editorOnly.add(handles, shadows);
const centerHandle = new THREE.Mesh(new THREE.SphereGeometry(0.28, 24, 16), new THREE.MeshLambertMaterial({ color: COLORS.center }));
editorOnly.add(centerHandle);
const lookLine = makeLines('segments', { vertexColors: false, color: COLORS.center, opacity: 0.7 });
editorOnly.add(lookLine);
let pathMeshes = new THREE.Group();
scene.add(pathMeshes);

// The camera glyph: a small frustum drawn in the frame at u.
const glyph = new THREE.Group();
{
  const w = 0.32, h = 0.2, d = 0.5;
  const pts = [0, 0, 0, -w, -h, -d, 0, 0, 0, w, -h, -d, 0, 0, 0, w, h, -d, 0, 0, 0, -w, h, -d,
    -w, -h, -d, w, -h, -d, w, -h, -d, w, h, -d, w, h, -d, -w, h, -d, -w, h, -d, -w, -h, -d,
    -0.12, h + 0.04, -d, 0, h + 0.16, -d, 0, h + 0.16, -d, 0.12, h + 0.04, -d];
  const l = makeLines('segments', { vertexColors: false, color: 0x1d2430 });
  setLine(l, pts);
  const body = new THREE.Mesh(new THREE.BoxGeometry(0.22, 0.22, 0.3), new THREE.MeshLambertMaterial({ color: 0x1d2430 }));
  body.position.z = 0.15;
  glyph.add(l, body);
  glyph.scale.setScalar(1.4);
}
editorOnly.add(glyph);

const editorCamera = new THREE.PerspectiveCamera(40, 1, 0.1, 200);
const rideCamera = new THREE.PerspectiveCamera(62, 1, 0.05, 200);

// ---- building ---------------------------------------------------------------------------

function disposeCurve() {
  curve?.dispose();
  curve = null;
}

function makeCurve() {
  const pts = state.p;
  if (state.f === 'bspline') return ib.bspline(pts, { degree: 3, closed: state.closed });
  return ib.catmullRom(pts, { alpha: 0.5, closed: state.closed });
}

function frameOptions(method) {
  if (method === 'centerOfInterest') return { method, center: state.c[0], up: [0, 1, 0] };
  if (method === 'rotationMinimizing') return { method, bank: state.bank, closeTwist: state.closed && state.twist };
  return { method };
}

function build() {
  disposeCurve();
  model = null;
  try {
    curve = makeCurve();
    const [u0, u1] = curve.domain;
    const us = new Float64Array(SAMPLES + 1);
    for (let j = 0; j <= SAMPLES; j++) us[j] = u0 + ((u1 - u0) * j) / SAMPLES;
    const fr = ib.frames(curve, us, frameOptions(state.m));
    const frenet = state.m === 'frenet' ? fr : ib.frames(curve, us, { method: 'frenet' });
    const filled = (frenet.filled || []).map((s) => [s[0], s[1]]);
    model = { us, domain: [u0, u1], frames: fr, filled, closingTwist: fr.closingTwist || 0, length: curve.length() };
    status.clear();
  } catch (err) {
    status.error(err);
    disposeCurve();
  }
}

// The frame at time t in [0, 1]: neighbouring samples blended, then re-orthonormalized.
function frameAt(t) {
  const f = model.frames;
  const x = Math.min(1, Math.max(0, t)) * SAMPLES;
  const j = Math.min(SAMPLES - 1, Math.floor(x));
  const a = x - j;
  const v = (arr) => new THREE.Vector3(
    arr[3 * j] * (1 - a) + arr[3 * j + 3] * a,
    arr[3 * j + 1] * (1 - a) + arr[3 * j + 4] * a,
    arr[3 * j + 2] * (1 - a) + arr[3 * j + 5] * a,
  );
  const position = v(f.position);
  const tangent = v(f.tangent).normalize();
  const normal = v(f.normal);
  normal.addScaledVector(tangent, -normal.dot(tangent)).normalize();
  const binormal = new THREE.Vector3().crossVectors(tangent, normal);
  return { position, tangent, normal, binormal };
}

function placeInFrame(obj, fr) {
  // Camera convention: x right = binormal, y up = normal, z back = -tangent.
  const m = new THREE.Matrix4().makeBasis(fr.binormal, fr.normal, fr.tangent.clone().negate());
  obj.quaternion.setFromRotationMatrix(m);
  obj.position.copy(fr.position);
}

function updateGeometry() {
  // Handles and their drop lines.
  const dropPts = [];
  const place = new THREE.Matrix4();
  const white = new THREE.Color(COLORS.handle);
  const teal = new THREE.Color(COLORS.selected);
  state.p.forEach((p, i) => {
    handles.setMatrixAt(i, place.makeTranslation(p[0], p[1], p[2]));
    handles.setColorAt(i, i === state.sel ? teal : white);
    shadows.setMatrixAt(i, place.makeTranslation(p[0], 0.01, p[2]));
    dropPts.push(p[0], 0, p[2], p[0], p[1], p[2]);
  });
  handles.count = shadows.count = state.p.length;
  for (const im of [handles, shadows]) {
    im.instanceMatrix.needsUpdate = true;
    im.computeBoundingSphere();
  }
  handles.instanceColor.needsUpdate = true;
  const c = state.c[0];
  centerHandle.position.set(...c);
  centerHandle.visible = state.m === 'centerOfInterest';
  dropPts.push(c[0], 0, c[2], c[0], c[1], c[2]);
  setLine(drops, dropPts);
  const poly = state.p.flat();
  if (state.closed) poly.push(...state.p[0]);
  setLine(polygon, poly);

  // Path tube and the filled (undefined Frenet) spans.
  scene.remove(pathMeshes);
  disposeObject(pathMeshes);
  pathMeshes = new THREE.Group();
  scene.add(pathMeshes);
  if (!model) {
    for (const r of rods) r.count = 0;
    return;
  }
  const f = model.frames;
  const pts = [];
  for (let j = 0; j <= SAMPLES; j++) pts.push([f.position[3 * j], f.position[3 * j + 1], f.position[3 * j + 2]]);
  pathMeshes.add(tube(pts, 0.035, COLORS.path));
  const [u0, u1] = model.domain;
  for (const [a, b] of model.filled) {
    const ja = Math.max(0, Math.floor(((a - u0) / (u1 - u0)) * SAMPLES));
    const jb = Math.min(SAMPLES, Math.ceil(((b - u0) / (u1 - u0)) * SAMPLES));
    const span = pts.slice(ja, Math.max(jb, ja + 1) + 1);
    if (span.length < 2) {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.14, 16, 10), new THREE.MeshLambertMaterial({ color: COLORS.filled }));
      m.position.set(...pts[ja]);
      pathMeshes.add(m);
    } else {
      const t = tube(span, 0.1, COLORS.filled);
      t.material.transparent = true;
      t.material.opacity = 0.8;
      pathMeshes.add(t);
    }
  }

  // Tripods: n frames at equal steps of u, as thin instanced rods (WebGL lines are 1 px).
  const L = state.len;
  const Y = new THREE.Vector3(0, 1, 0);
  const m4 = new THREE.Matrix4();
  const q = new THREE.Quaternion();
  const d = new THREE.Vector3();
  const pos = new THREE.Vector3();
  const count = [0, 0, 0];
  for (let k = 0; k < state.n; k++) {
    const j = Math.round((k * SAMPLES) / (state.closed ? state.n : state.n - 1));
    if (j > SAMPLES) continue;
    [f.tangent, f.normal, f.binormal].forEach((arr, a) => {
      const len = a === 2 ? L * 0.8 : L;
      d.set(arr[3 * j], arr[3 * j + 1], arr[3 * j + 2]);
      q.setFromUnitVectors(Y, d);
      pos.set(f.position[3 * j], f.position[3 * j + 1], f.position[3 * j + 2]).addScaledVector(d, len / 2);
      m4.compose(pos, q, new THREE.Vector3(1, len, 1));
      rods[a].setMatrixAt(count[a]++, m4);
    });
  }
  rods.forEach((r, a) => {
    r.count = count[a];
    r.instanceMatrix.needsUpdate = true;
    r.computeBoundingSphere();
  });
}

function updateCamera() {
  if (!model) return;
  const fr = frameAt(state.u);
  placeInFrame(glyph, fr);
  placeInFrame(rideCamera, fr);
  rideCamera.updateMatrixWorld();
  if (state.m === 'centerOfInterest') {
    const c = state.c[0];
    setLine(lookLine, [fr.position.x, fr.position.y, fr.position.z, c[0], c[1], c[2]]);
  } else {
    setLine(lookLine, []);
  }
}

function drawEditor(renderer, { width, height }) {
  editorOnly.visible = true;
  renderViewport(renderer, scene, editorCamera, { x: 0, y: 0, width, height });
}

function drawThrough(renderer, { width, height }) {
  editorOnly.visible = false;
  const showGlyph = glyph.visible;
  renderViewport(renderer, scene, rideCamera, { x: 0, y: 0, width, height });
  editorOnly.visible = true;
  glyph.visible = showGlyph;
}

// ---- editing in the view ---------------------------------------------------------------------

const getPoint = (id) => (id === 'c' ? state.c[0] : state.p[id]);
function setPoint(id, p) {
  const q = [R2(Math.max(-EXTENT, Math.min(EXTENT, p[0]))), R2(Math.max(0, Math.min(MAX_H, p[1]))), R2(Math.max(-EXTENT, Math.min(EXTENT, p[2])))];
  if (id === 'c') state.c = [q];
  else state.p[id] = q;
}

// The control points (ids 0, 1, ...) and the centre of interest ('c') as handles
// (kit/drag3d.js): dragged over the horizontal plane at their height, or with Shift up and
// down in the vertical plane facing the camera; a press on empty space orbits.
function pathHandles() {
  const list = state.p.map((p, i) => ({ id: i, position: p }));
  if (state.m === 'centerOfInterest') list.push({ id: 'c', position: state.c[0] });
  return list;
}

function setupEditing(canvas) {
  const editor = drag3d(canvas, {
    camera: editorCamera,
    handles: pathHandles,
    enabled: () => !!(model || curve || state.p.length),
    plane: (p, ev, cam) => (ev.shiftKey ? verticalPlane(p, ev, cam) : horizontalPlane(p)),
    onPress(id) {
      if (id !== 'c') selectPoint(id);
    },
    onDrag(id, hit, ev) {
      const p = getPoint(id);
      setPoint(id, ev.shiftKey ? [p[0], hit[1], p[2]] : [hit[0], p[1], hit[2]]);
      heightControl?.refresh();
      changed({ structural: true });
    },
    onRelease() {
      url.flush(state);
      undo?.commit();
    },
  });
  canvas.addEventListener('keydown', (ev) => {
    const n = state.p.length;
    if (ev.key === '[' || ev.key === ']') {
      const cur = state.sel < 0 ? (ev.key === ']' ? -1 : 0) : state.sel;
      selectPoint((cur + (ev.key === ']' ? 1 : -1) + n) % n);
      ev.preventDefault();
    } else if ((ev.key === 'Delete' || ev.key === 'Backspace') && state.sel >= 0) {
      removePoint();
      ev.preventDefault();
    } else if (ev.key === 'Escape') {
      selectPoint(-1);
    }
  });
  return editor;
}

function selectPoint(i) {
  state.sel = i;
  heightControl?.refresh();
  heightControl?.enable(i >= 0);
  changed({ structural: true });
}

function addPoint() {
  if (state.p.length >= MAX_POINTS) return;
  const i = state.sel >= 0 ? state.sel : state.p.length - 1;
  const a = state.p[i];
  const b = state.p[i + 1] || (state.closed ? state.p[0] : null);
  const q = b ? a.map((v, j) => R2((v + b[j]) / 2)) : [R2(Math.max(-EXTENT, Math.min(EXTENT, a[0] + 2))), a[1], a[2]];
  state.p.splice(i + 1, 0, q);
  selectPoint(i + 1);
  undo?.commit();
}

function removePoint() {
  if (state.p.length <= 4) {
    status.warn('The path keeps at least 4 control points.');
    return;
  }
  const i = state.sel >= 0 ? state.sel : state.p.length - 1;
  state.p.splice(i, 1);
  selectPoint(-1);
  undo?.commit();
}

// What undo steps through: the path (points, centre of interest, curve, closed).
const EDITED = ['p', 'c', 'f', 'closed'];
const pathEdit = () => Object.fromEntries(EDITED.map((k) => [k, state[k]]));
function restorePath(s) {
  Object.assign(state, s);
  if (state.sel >= state.p.length) state.sel = -1;
  for (const c of controls) c.refresh();
  updateVisibility();
  changed({ structural: true });
}

// ---- panel ---------------------------------------------------------------------------------

function buildControls() {
  const fBox = document.getElementById('frame-controls');
  const m = select(state, 'm', { label: 'Frame', options: METHODS, onChange: () => { updateVisibility(); changed({ structural: true }); } });
  const bank = slider(state, 'bank', { label: 'Bank (rad per unit curvature)', min: -2, max: 2, step: 0.05, format: (v) => v.toFixed(2), onChange: () => changed({ structural: true }) });
  const twist = toggle(state, 'twist', { label: 'Close the twist (closed path)', onChange: () => changed({ structural: true }) });
  const n = slider(state, 'n', { label: 'Tripods', min: 4, max: 120, step: 1, onChange: () => changed({ structural: true }) });
  const len = slider(state, 'len', { label: 'Tripod size', min: 0.2, max: 2, step: 0.05, format: (v) => v.toFixed(2), onChange: () => changed({ structural: true }) });
  const dur = slider(state, 'dur', { label: 'Duration', min: 2, max: 60, step: 1, format: (v) => `${v} s`, onChange: () => changed() });
  fBox.append(m.el, bank.el, twist.el, n.el, len.el, dur.el);

  const pBox = document.getElementById('path-controls');
  const f = select(state, 'f', {
    label: 'Curve',
    options: [{ value: 'catmullRom', label: 'Catmull-Rom (centripetal), through the points' }, { value: 'bspline', label: 'Cubic B-spline, near the points' }],
    onChange: () => { changed({ structural: true }); undo?.commit(); },
  });
  const closed = toggle(state, 'closed', { label: 'Closed', onChange: () => { updateVisibility(); changed({ structural: true }); undo?.commit(); } });
  const hState = {
    get h() { return state.sel >= 0 ? state.p[state.sel][1] : 0; },
    set h(v) { if (state.sel >= 0) state.p[state.sel][1] = v; },
  };
  heightControl = slider(hState, 'h', { label: 'Height of the selected point', min: 0, max: MAX_H, step: 0.05, format: (v) => v.toFixed(2), onChange: () => { changed({ structural: true }); undo?.commit(); } });
  heightControl.el.querySelector('input').dataset.key = 'height';
  pBox.append(f.el, closed.el, heightControl.el);
  controls = [m, bank, twist, n, len, dur, f, closed, heightControl];
  controls.updateVisibility = () => {
    bank.show(state.m === 'rotationMinimizing');
    twist.show(state.m === 'rotationMinimizing');
    twist.enable(state.closed);
  };
  updateVisibility();
}

function updateVisibility() {
  controls.updateVisibility?.();
  heightControl?.enable(state.sel >= 0);
  document.getElementById('frame-about').textContent = ABOUT[state.m];
}

function renderLegend() {
  const el = document.getElementById('legend');
  const item = (color, text, cls = '') => `<span class="item"><span class="swatch ${cls}" style="background:${color}"></span>${text}</span>`;
  const [t, n, b] = AXIS_WORDS[state.m];
  el.innerHTML = item('#3f6fc1', t, 'bar') + item('#3a9a4c', n, 'bar') +
    item('#d1493f', b, 'bar') + item('#e08a2e', 'Frenet frame undefined (filled in)', 'bar');
}

function renderStats() {
  const dl = document.getElementById('stats');
  if (!model) {
    dl.innerHTML = '';
    return;
  }
  const spans = model.filled.map(([a, b]) => (Math.abs(b - a) < 1e-9 ? a.toFixed(2) : `${a.toFixed(2)}–${b.toFixed(2)}`));
  dl.innerHTML = `<dt>path length</dt><dd>${model.length.toFixed(2)}</dd>` +
    `<dt>Frenet undefined at u</dt><dd id="filled-spans">${spans.length ? spans.join(', ') : 'nowhere'}</dd>` +
    (state.m === 'rotationMinimizing' && state.closed && state.twist ? `<dt>closing twist</dt><dd>${((model.closingTwist * 180) / Math.PI).toFixed(1)}°</dd>` : '');
  const sub = METHODS.find((m) => m.value === state.m).label;
  document.getElementById('editor-sub').textContent = sub;
  document.getElementById('through-sub').textContent = `${sub} · ${RIDE[state.m]}`;
  renderLegend();
}

// ---- time -----------------------------------------------------------------------------------

const clock = playClock({ durationMs: () => state.dur * 1000, button: document.getElementById('play') });
const loop = frameLoop(frame);

function setTime(u) {
  state.u = Math.min(1, Math.max(0, u));
  if (clock.playing) clock.seek(state.u);
  else url.write({ ...state, u: R3(state.u) });
  loop.request();
}

function setPlaying(on) {
  if (on === clock.playing) return;
  if (on) {
    if (state.u >= 1) state.u = 0;
    clock.play(state.u);
  } else {
    clock.pause();
    state.u = R3(state.u);
    url.write(state);
  }
  loop.request();
}

function changed({ structural = false, writeUrl = true } = {}) {
  if (structural) dirty = true;
  if (writeUrl) url.write(state);
  loop.request();
}

function frame(now) {
  if (!ib) return;
  if (clock.playing) state.u = clock.phase(now);
  if (dirty) {
    dirty = false;
    build();
    updateGeometry();
    renderStats();
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances()}`;
  }
  updateCamera();
  editorView.drawNow();
  throughView.drawNow();
  const slider = document.getElementById('time');
  if (document.activeElement !== slider || clock.playing) slider.value = state.u;
  if (model) {
    const [u0, u1] = model.domain;
    document.getElementById('time-out').textContent = `u ${(u0 + state.u * (u1 - u0)).toFixed(2)} / ${u1.toFixed(0)}`;
  }
  if (clock.playing) loop.request();
  page.ready();
}

function reset() {
  setPlaying(false);
  Object.assign(state, page.defaults());
  for (const c of controls) c.refresh();
  updateVisibility();
  orbit.set({ yaw: 0.5, pitch: 0.62, distance: 20 });
  url.flush(state);
  changed({ structural: true, writeUrl: false });
  undo?.commit();
}

// ---- start -------------------------------------------------------------------------------

async function main() {
  renderLegend();
  buildControls();
  const canvas = document.getElementById('editor');
  const booted = await boot({
    status, load, needs: ['frames'], api: 'frames',
    setup: () => [setupView3d(canvas, drawEditor), setupView3d(document.getElementById('through'), drawThrough)],
  });
  if (!booted) return;
  ({ ib, views: [editorView, throughView] } = booted);
  codeCard(state, { samples: SAMPLES });
  const editor = setupEditing(canvas);
  orbit = orbitControl(canvas, {
    camera: editorCamera, target: new THREE.Vector3(0, 1, 0), yaw: 0.5, pitch: 0.62, distance: 20,
    minDistance: 4, maxDistance: 60, onChange: () => loop.request(),
    grabsTouch: editor.grabsTouch,  // a control point: drag it, do not scroll
  });
  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  const time = document.getElementById('time');
  time.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(time.value));
  });
  document.getElementById('add-point').addEventListener('click', addPoint);
  document.getElementById('remove-point').addEventListener('click', removePoint);
  document.getElementById('reset').addEventListener('click', reset);
  onSpace(() => setPlaying(!clock.playing));
  undo = page.undo({ capture: pathEdit, restore: restorePath, into: document.getElementById('point-tools') });
  page.expose({
    get model() {
      if (!model) return null;
      return { filled: model.filled, length: model.length, method: state.m, samples: model.us.length };
    },
    get playing() { return clock.playing; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (u) => setTime(u),
    // Page position of control point i (or 'c', the centre of interest) in the editor view.
    handleScreen(id) {
      const r = canvas.getBoundingClientRect();
      const [x, y] = screenOf(getPoint(id), editorCamera, r.width, r.height);
      return [r.left + x, r.top + y];
    },
    cameraPosition: () => rideCamera.position.toArray(),
    cameraForward: () => rideCamera.getWorldDirection(new THREE.Vector3()).toArray(),
    webgl2: () => editorView.gl instanceof WebGL2RenderingContext && throughView.gl instanceof WebGL2RenderingContext,
    liveInstances: () => ib.liveInstances(),
    get undoSize() { return undo.size; },
  });
  page.onDispose(disposeCurve);
  dirty = true;
  loop.request();
}

main();
