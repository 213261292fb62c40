// SPDX-License-Identifier: MIT
// deform3d.js: the Deform 3D demo (method text Figs. 90-103, EQ 66-72).
//
// A procedural mesh (the shared generators: ib.cylinder, ib.uvSphere, ib.cube, ib.torus) is
// tapered, twisted and bent by Barr's global deformations (ib.taper / ib.twist / ib.bend
// about the y axis), then deformed by a free-form deformation lattice (ib.lattice, box or
// cylindrical, any divisions and degree) whose control points the user drags in the view.
// The animation plays one of three animated FFDs: the deformed lattice moving through the
// object (Fig. 100), the object passing through the fixed deformed space (Fig. 101), or the
// edit key-framed over time (ib.latticeKeys: rest, edit, rest; Figs. 102-103).
// State is in the URL; the control point edits are stored as offsets from rest (`cp`).
import * as THREE from 'three';
import { load } from 'inbetween';
import { setupView3d, renderViewport, orbitControl, makeLines, setLine, disposeObject } from './kit/view3d.js';
import { drag3d, screenOf } from './kit/drag3d.js';
import { slider, select, toggle } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { createPage } from './kit/page.js';
import { frameLoop, playClock, onSpace } from './kit/loop.js';
import { boot } from './kit/boot.js';
import { R3 } from './kit/units.js';
import { makeMesh, bounds, barr, latticeOptions, edges } from './deform3d/geometry.js';
import { codePanel } from './kit/code.js';
import { code } from './deform3d/code.js';

// ---- constants ----------------------------------------------------------------------

const MESHES = [
  { value: 'cylinder', label: 'Cylinder (capped)' },
  { value: 'sphere', label: 'UV sphere' },
  { value: 'cube', label: 'Cube' },
  { value: 'torus', label: 'Torus' },
];
const ANIMS = [
  { value: 'tool', label: 'Lattice moves through the object (Fig. 100)' },
  { value: 'object', label: 'Object passes through the space (Fig. 101)' },
  { value: 'keys', label: 'Edit key-framed: rest, edit, rest (Figs. 102-103)' },
];
const COLORS = { mesh: 0x8fb8bd, wire: 0x1d2430, lattice: 0xb8612c, handle: 0xffffff, selected: 0x2b6f75, rest: 0xc9c5bb };

// The opening edit (box, 3 divisions): a bulge at j = 2 and the top middle raised, using only
// the inner planes across x (i = 1, 2), so that the deformation stays continuous where the
// animations carry the lattice's x faces through the object.
function defaultEdit() {
  const out = [];
  for (const i of [1, 2])
    for (let k = 0; k <= 3; k++) {
      const dx = i === 1 ? -0.4 : 0.4;
      const dz = k === 0 ? -0.4 : k === 3 ? 0.4 : 0;
      out.push([i, 2, k, dx, 0, dz]);
      if (k === 1 || k === 2) out.push([i, 3, k, 0, 0.45, 0]);
    }
  return out;
}

const SCHEMA = {
  mesh: field.choice('cylinder', MESHES.map((m) => m.value)),
  res: field.number(24, { min: 4, max: 64, integer: true }),
  wire: field.boolean(false),
  taper: field.number(0, { min: -0.9, max: 0.9, digits: 2 }),
  twist: field.number(0, { min: -3, max: 3, digits: 2 }),
  bend: field.number(0, { min: -1.5, max: 1.5, digits: 2 }),
  kind: field.choice('box', ['box', 'cylinder']),
  div: field.number(3, { min: 1, max: 6, integer: true }),
  around: field.number(8, { min: 3, max: 16, integer: true }),
  deg: field.number(0, { min: 0, max: 6, integer: true }),  // 0: classic, degree = divisions
  out: field.choice('keep', ['keep', 'extrapolate']),
  cp: field.tuples(defaultEdit(), {
    arity: 6, maxCount: 400, digits: 3,
    ranges: [[0, 64], [0, 64], [0, 64], [-5, 5], [-5, 5], [-5, 5]],
    check: (rows) => rows.every((r) => Number.isInteger(r[0]) && Number.isInteger(r[1]) && Number.isInteger(r[2])),
  }),
  anim: field.boolean(false),
  am: field.choice('tool', ANIMS.map((a) => a.value)),
  t: field.number(0.3, { min: 0, max: 1, digits: 3 }),
  dur: field.number(6, { min: 2, max: 30 }),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__deform3dReady', name: '__deform3d' });
const state = page.state;
const url = page.url;
const status = page.status;

let ib = null;
let view = null;
let orbit = null;
let controls = [];
let lattice = null;       // the edited lattice (rest frame around the Barr-deformed mesh)
let keys = null;          // LatticeKeys for the 'keys' animation
let model = null;         // { base, barr, triangles, frame, counts, rest }
let shown = null;         // what is drawn: { positions, control }
let dirty = { mesh: true, lattice: true };
let selected = null;      // [i, j, k] or null
let undo = null;          // the undo stack of the lattice edits
let lastDeformMs = 0;

// ---- the scene ------------------------------------------------------------------------

const scene = new THREE.Scene();
scene.add(new THREE.HemisphereLight(0xffffff, 0xc9c2b4, 2.0));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(4, 7, 5);
scene.add(sun);
const grid = new THREE.GridHelper(8, 16, 0xc9c5bb, 0xe2dfd6);
grid.position.y = -1.6;
scene.add(grid);

const meshGeom = new THREE.BufferGeometry();
const meshMat = new THREE.MeshLambertMaterial({ color: COLORS.mesh, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 });
const meshObj = new THREE.Mesh(meshGeom, meshMat);
scene.add(meshObj);
const wireObj = new THREE.Mesh(meshGeom, new THREE.MeshBasicMaterial({ color: COLORS.wire, wireframe: true, transparent: true, opacity: 0.35 }));
scene.add(wireObj);
const latticeLines = makeLines('segments', { vertexColors: false, color: COLORS.lattice, opacity: 0.85 });
scene.add(latticeLines);
const restLines = makeLines('segments', { vertexColors: false, color: COLORS.rest, opacity: 0.45 });
scene.add(restLines);
// 12 x 8 facets: a handle is a dozen pixels across, where more would only add triangles.
const handleGeom = new THREE.SphereGeometry(1, 12, 8);
const handleMat = new THREE.MeshLambertMaterial({ color: 0xffffff });
let handles = new THREE.InstancedMesh(handleGeom, handleMat, 1);
scene.add(handles);
const camera = new THREE.PerspectiveCamera(38, 1, 0.05, 100);

// ---- building ---------------------------------------------------------------------------

function disposeLattice() {
  lattice?.dispose();
  keys?.dispose();
  lattice = null;
  keys = null;
}

function applyEdits(L) {
  const [ci, cj, ck] = L.counts;
  const rest = L.restPoints();
  const kept = [];
  for (const [i, j, k, dx, dy, dz] of state.cp) {
    if (i >= ci || j >= cj || k >= ck) continue;  // an edit of a finer lattice: dropped
    const n = L.index(i, j, k);
    L.setControlPoint(i, j, k, [rest[3 * n] + dx, rest[3 * n + 1] + dy, rest[3 * n + 2] + dz]);
    kept.push([i, j, k, dx, dy, dz]);
  }
  return kept;
}

function build() {
  if (dirty.mesh) {
    model = null;
    const base = makeMesh(ib, state);
    model = { base: base.positions, triangles: base.triangles };
    meshGeom.setIndex(new THREE.BufferAttribute(base.triangles, 1));
  }
  disposeLattice();
  model.barr = barr(ib, state, model.base);
  const opts = latticeOptions(state, model.barr);
  model.frame = opts;
  lattice = ib.lattice(opts);
  applyEdits(lattice);
  model.counts = lattice.counts;
  model.rest = lattice.restPoints();
  const rest = ib.lattice(opts);
  try {
    keys = ib.latticeKeys([0, 0.5, 1], [rest, lattice, rest]);
  } finally {
    rest.dispose();
  }
  dirty = { mesh: false, lattice: false };
}

// The animation's displacement of the tool / the object: across the whole lattice width.
function sweep(t) {
  const w = model.frame.kind === 'box' ? model.frame.s[0] : 2 * model.frame.s[0];
  return (2 * t - 1) * 1.1 * w;
}

function deformNow() {
  const t = state.t;
  const t0 = performance.now();
  let positions, control, restShown = model.rest;
  if (!state.anim) {
    positions = lattice.deform(model.barr);
    control = lattice.controlPoints();
  } else if (state.am === 'tool') {
    const d = sweep(t);
    const moved = lattice.translated([d, 0, 0]);
    try {
      positions = moved.deform(model.barr);
      control = moved.controlPoints();
      restShown = moved.restPoints();
    } finally {
      moved.dispose();
    }
  } else if (state.am === 'object') {
    const d = -sweep(t);
    positions = lattice.deform(model.barr, { transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, d, 0, 0, 1] });
    control = lattice.controlPoints();
  } else {
    const L = keys.at(t);
    try {
      positions = L.deform(model.barr);
      control = L.controlPoints();
    } finally {
      L.dispose();
    }
  }
  lastDeformMs = performance.now() - t0;
  shown = { positions, control, rest: restShown };
}

function updateScene() {
  if (!shown) return;
  // The deformed positions go into the same buffer while the vertex count stays (every
  // animation frame); a new mesh gets a new one.
  let attr = meshGeom.getAttribute('position');
  if (attr && attr.array.length === shown.positions.length) {
    attr.array.set(shown.positions);
    attr.needsUpdate = true;
  } else {
    meshGeom.dispose();
    attr = new THREE.BufferAttribute(new Float32Array(shown.positions), 3);
    attr.setUsage(THREE.DynamicDrawUsage);
    meshGeom.setAttribute('position', attr);
    meshGeom.deleteAttribute('normal');
  }
  meshGeom.computeVertexNormals();
  meshGeom.computeBoundingSphere();
  wireObj.visible = state.wire;
  const cyl = model.frame.kind === 'cylinder';
  setLine(latticeLines, edges(shown.control, model.counts, cyl));
  setLine(restLines, state.anim && state.am === 'keys' ? [] : edges(shown.rest, model.counts, cyl));
  const n = shown.control.length / 3;
  if (handles.count !== n || handles.instanceMatrix.count < n) {
    scene.remove(handles);
    handles.dispose();
    handles = new THREE.InstancedMesh(handleGeom, handleMat, Math.max(1, n));
    scene.add(handles);
  }
  const r = 0.034 * Math.max(1.5, Math.hypot(...model.frame.s, ...model.frame.t, ...model.frame.u) / 1.7);
  const m4 = new THREE.Matrix4();
  const col = new THREE.Color();
  const sel = selected ? lattice.index(...selected) : -1;
  for (let q = 0; q < n; q++) {
    const s = q === sel ? 1.35 * r : r;
    m4.makeScale(s, s, s).setPosition(shown.control[3 * q], shown.control[3 * q + 1], shown.control[3 * q + 2]);
    handles.setMatrixAt(q, m4);
    handles.setColorAt(q, col.set(q === sel ? COLORS.selected : COLORS.handle));
  }
  handles.count = n;
  handles.instanceMatrix.needsUpdate = true;
  if (handles.instanceColor) handles.instanceColor.needsUpdate = true;
  handles.computeBoundingSphere();
}

function renderStats() {
  const dl = document.getElementById('stats');
  if (!model || !lattice) {
    dl.innerHTML = '';
    return;
  }
  const [a, b, c] = model.counts;
  const inside = countInside();
  dl.innerHTML = `<dt>control points</dt><dd>${a} × ${b} × ${c} = ${a * b * c}</dd>` +
    `<dt>degree</dt><dd id="stat-degree">${lattice.degree.join(', ')}</dd>` +
    `<dt>basis</dt><dd>${basisLabel()}</dd>` +
    `<dt>vertices</dt><dd>${model.barr.length / 3} (${inside} inside)</dd>` +
    `<dt>edited points</dt><dd id="stat-edits">${state.cp.length}</dd>` +
    `<dt>deform</dt><dd>${lastDeformMs.toFixed(2)} ms</dd>`;
  const sub = `${model.frame.kind === 'cylinder' ? 'cylindrical' : 'box'} lattice, degree ${lattice.degree.join('/')}`;
  document.getElementById('view-sub').textContent = sub;
}

function basisLabel() {
  const cyl = model.frame.kind === 'cylinder';
  const classic = lattice.degree.every((d, i) => (cyl && i === 1) || d === lattice.divisions[i]);
  const radial = classic ? 'Bernstein (EQ 72)' : 'B-spline';
  return cyl ? `${radial} in r, z; periodic B-spline around` : classic ? radial : 'B-spline per axis';
}

function countInside() {
  let n = 0;
  const p = model.barr;
  for (let i = 0; i < p.length; i += 3) if (lattice.contains([p[i], p[i + 1], p[i + 2]])) n++;
  return n;
}

const ABOUT = {
  box: 'Sederberg-Parry lattice: points are located by EQ 67-69 and mapped by the trivariate Bernstein sum of the control points (EQ 72). Degree = divisions (Classic) is one polynomial over the box; a lower degree makes each axis a clamped B-spline, so a point moves only its neighbourhood. At rest the lattice reproduces the mesh exactly.',
  cylinder: 'Cylindrical lattice (Fig. 96): control points in rings (r), around the axis (theta, a periodic B-spline) and along it (z). The mesh moves by the displacement of the control points from rest. The points of the innermost ring sit on the axis: move them together or the deformation tears there.',
};

// ---- editing -----------------------------------------------------------------------------

function controlOf(ijk) {
  const n = lattice.index(...ijk);
  return Array.from(shown.control.subarray(3 * n, 3 * n + 3));
}

function setEdit(ijk, p) {
  const n = lattice.index(...ijk);
  const off = [0, 1, 2].map((c) => R3(Math.max(-5, Math.min(5, p[c] - model.rest[3 * n + c]))));
  const e = state.cp.find((r) => r[0] === ijk[0] && r[1] === ijk[1] && r[2] === ijk[2]);
  if (e) e.splice(3, 3, ...off);
  else state.cp.push([...ijk, ...off]);
  state.cp = state.cp.filter((r) => r[3] || r[4] || r[5]);
  lattice.setControlPoint(...ijk, [0, 1, 2].map((c) => model.rest[3 * n + c] + off[c]));
}

// The lattice's control points as handles: ids "i,j,k", dragged in the plane through the
// point that faces the camera (kit/drag3d.js); a press on empty space orbits.
function latticeHandles() {
  if (!shown || !lattice) return [];
  const out = [];
  const [a, b, c] = model.counts;
  for (let i = 0; i < a; i++)
    for (let j = 0; j < b; j++)
      for (let k = 0; k < c; k++) out.push({ id: `${i},${j},${k}`, position: controlOf([i, j, k]) });
  return out;
}
const ijkOf = (id) => id.split(',').map(Number);

function setupEditing(canvas) {
  const editor = drag3d(canvas, {
    camera,
    handles: latticeHandles,
    enabled: () => !!lattice,
    onPress(id) {
      if (state.anim) {
        status.info('Choose Animation: None to edit the lattice.');
        return false;
      }
      selected = ijkOf(id);
      changed({ redraw: true, writeUrl: false });
      return true;
    },
    onDrag(id, point) {
      try {
        setEdit(ijkOf(id), point);
        status.clear();
      } catch (err) {
        status.error(err);
      }
      changed({ redraw: true });
    },
    onRelease() {
      url.write(state);
      undo?.commit();
      loop.request();
    },
  });
  canvas.addEventListener('keydown', (ev) => {
    if (ev.key === 'Escape') resetLattice();
  });
  return editor;
}

function resetLattice() {
  state.cp = [];
  selected = null;
  changed({ structural: true });
  undo?.commit();
}

// What undo steps through: the lattice edits with the lattice they are on (a change of kind
// or divisions clears the edits, and undoing it brings both back).
const EDITED = ['cp', 'kind', 'div', 'deg', 'around', 'out'];
const latticeEdit = () => Object.fromEntries(EDITED.map((k) => [k, state[k]]));
function restoreEdit(s) {
  setPlaying(false);
  Object.assign(state, s);
  selected = null;
  for (const c of controls) c.refresh();
  updateVisibility();
  changed({ structural: true });
}

// ---- controls ------------------------------------------------------------------------------

function buildControls() {
  const mBox = document.getElementById('mesh-controls');
  const structural = () => {
    changed({ structural: true });
    undo?.commit();
  };
  const meshSel = select(state, 'mesh', { label: 'Mesh', options: MESHES, onChange: () => changed({ mesh: true }) });
  const res = slider(state, 'res', { label: 'Resolution', min: 4, max: 64, step: 1, onChange: () => changed({ mesh: true }) });
  const taper = slider(state, 'taper', { label: 'Taper (top scale 1 - taper)', min: -0.9, max: 0.9, step: 0.05, format: (v) => v.toFixed(2), onChange: structural });
  const twist = slider(state, 'twist', { label: 'Twist (rad per unit)', min: -3, max: 3, step: 0.05, format: (v) => v.toFixed(2), onChange: structural });
  const bend = slider(state, 'bend', { label: 'Bend (rad per unit)', min: -1.5, max: 1.5, step: 0.05, format: (v) => v.toFixed(2), onChange: structural });
  const wire = toggle(state, 'wire', { label: 'Wireframe', onChange: () => changed({ redraw: true }) });
  mBox.append(meshSel.el, res.el, taper.el, twist.el, bend.el, wire.el);

  const lBox = document.getElementById('lattice-controls');
  const kind = select(state, 'kind', { label: 'Kind', options: [{ value: 'box', label: 'Box (Sederberg-Parry)' }, { value: 'cylinder', label: 'Cylinder (Fig. 96)' }], onChange: () => { state.cp = []; selected = null; updateVisibility(); structural(); } });
  const numState = {
    get div() { return String(state.div); }, set div(v) { state.div = Number(v); },
    get deg() { return String(state.deg); }, set deg(v) { state.deg = Number(v); },
  };
  const div = select(numState, 'div', { label: 'Divisions per axis', options: [1, 2, 3, 4, 5, 6].map((v) => ({ value: String(v), label: `${v} (${v + 1} points)` })), onChange: () => { selected = null; structural(); } });
  const deg = select(numState, 'deg', { label: 'Degree', options: [{ value: '0', label: 'Classic: = divisions (Bernstein)' }, ...[1, 2, 3, 4, 5, 6].map((v) => ({ value: String(v), label: `${v}${v === 3 ? ' (cubic B-spline)' : ''}` }))], onChange: structural });
  const around = slider(state, 'around', { label: 'Control points around', min: 3, max: 16, step: 1, onChange: () => { selected = null; structural(); } });
  const out = select(state, 'out', { label: 'Points outside', options: [{ value: 'keep', label: 'Left alone' }, { value: 'extrapolate', label: 'Extrapolated' }], onChange: structural });
  lBox.append(kind.el, div.el, deg.el, around.el, out.el);

  const aBox = document.getElementById('anim-controls');
  // One control chooses the animation (or none: the lattice is edited); Play plays it.
  const animState = {
    get mode() { return state.anim ? state.am : 'off'; },
    set mode(v) {
      state.anim = v !== 'off';
      if (state.anim) state.am = v;
    },
  };
  const am = select(animState, 'mode', {
    label: 'Animation',
    options: [{ value: 'off', label: 'None: edit the lattice' }, ...ANIMS],
    onChange: () => {
      if (!state.anim) setPlaying(false);
      selected = null;
      changed({ redraw: true });
    },
  });
  am.el.querySelector('select').dataset.key = 'animation';
  const dur = slider(state, 'dur', { label: 'Duration', min: 2, max: 30, step: 1, format: (v) => `${v} s`, onChange: () => changed({ writeUrl: true }) });
  aBox.append(am.el, dur.el);
  controls = [meshSel, res, taper, twist, bend, wire, kind, div, deg, around, out, am, dur];
  const barr = typeof ib?.taper === 'function' && typeof ib?.twist === 'function' && typeof ib?.bend === 'function';
  for (const c of [taper, twist, bend]) c.enable(barr);
  controls.updateVisibility = () => {
    around.show(state.kind === 'cylinder');
    document.getElementById('lattice-about').textContent = ABOUT[state.kind];
  };
  updateVisibility();
}

function updateVisibility() {
  controls.updateVisibility?.();
}

// ---- time and frames -------------------------------------------------------------------------

const clock = playClock({ durationMs: () => state.dur * 1000, button: document.getElementById('play') });
const loop = frameLoop(frame);

function setTime(t) {
  state.t = Math.min(1, Math.max(0, t));
  if (clock.playing) clock.seek(state.t);
  else url.write({ ...state, t: R3(state.t) });
  changed({ redraw: true, writeUrl: false });
}

function setPlaying(on) {
  if (on === clock.playing) return;
  if (on) {
    if (!state.anim) {
      state.anim = true;
      for (const c of controls) c.refresh();
    }
    selected = null;
    clock.play(state.t);
  } else {
    clock.pause();
    state.t = R3(state.t);
    url.write(state);
  }
  changed({ redraw: true, writeUrl: false });
}

let needDeform = true;
function changed({ structural = false, mesh = false, redraw = false, writeUrl = true } = {}) {
  if (mesh) dirty.mesh = true;
  if (mesh || structural) dirty.lattice = true;
  if (mesh || structural || redraw) needDeform = true;
  if (writeUrl) url.write(state);
  loop.request();
}

function frame(now) {
  if (!ib) return;
  if (clock.playing) {
    state.t = clock.phase(now);
    needDeform = true;
  }
  if (dirty.mesh || dirty.lattice) {
    try {
      build();
      status.clear();
    } catch (err) {
      status.error(err);
      disposeLattice();
      dirty.lattice = false;
      dirty.mesh = false;
      shown = null;
      needDeform = false;
    }
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances()}`;
  }
  if (needDeform && lattice) {
    needDeform = false;
    try {
      deformNow();
      updateScene();
      renderStats();
    } catch (err) {
      status.error(err);
    }
  }
  meshObj.visible = !!shown;
  wireObj.visible = !!shown && state.wire;
  latticeLines.visible = !!shown && latticeLines.visible;
  handles.visible = !!shown;
  view.drawNow();
  const slider = document.getElementById('time');
  if (document.activeElement !== slider || clock.playing) slider.value = state.t;
  document.getElementById('time-out').textContent = `t ${state.t.toFixed(2)}`;
  if (clock.playing) loop.request();
  page.ready();
}

function draw(renderer, { width, height }) {
  renderViewport(renderer, scene, camera, { x: 0, y: 0, width, height });
}

function reset() {
  setPlaying(false);
  Object.assign(state, page.defaults());
  state.cp = defaultEdit();
  selected = null;
  for (const c of controls) c.refresh();
  updateVisibility();
  orbit.set({ yaw: 0.65, pitch: 0.35, distance: 7.5 });
  url.flush(state);
  changed({ mesh: true, writeUrl: false });
  undo?.commit();
}

// ---- start -------------------------------------------------------------------------------

async function main() {
  const canvas = document.getElementById('view');
  const booted = await boot({
    status, load, setup: () => setupView3d(canvas, draw), needs: ['lattice', 'cylinder'], api: 'FFD or mesh',
  });
  if (!booted) return;
  ({ ib, views: view } = booted);
  codePanel(() => code(state, { frame: model?.frame }));
  buildControls();
  const editor = setupEditing(canvas);
  orbit = orbitControl(canvas, {
    camera, target: new THREE.Vector3(0, 0, 0), yaw: 0.65, pitch: 0.35, distance: 7.5,
    minDistance: 2, maxDistance: 30, onChange: () => loop.request(),
    grabsTouch: editor.grabsTouch,  // a lattice point: drag it, do not scroll
  });
  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  const time = document.getElementById('time');
  time.addEventListener('input', () => {
    setPlaying(false);
    if (!state.anim) {
      state.anim = true;
      for (const c of controls) c.refresh();
    }
    setTime(Number(time.value));
  });
  document.getElementById('reset-lattice').addEventListener('click', resetLattice);
  document.getElementById('reset').addEventListener('click', reset);
  onSpace(() => setPlaying(!clock.playing));
  undo = page.undo({ capture: latticeEdit, restore: restoreEdit, into: document.getElementById('lattice-tools') });
  page.expose({
    get model() {
      if (!model || !lattice || !shown) return null;
      return {
        kind: lattice.kind, counts: [...lattice.counts], degree: [...lattice.degree], vertices: model.barr.length / 3,
        inside: countInside(), deformMs: lastDeformMs,
        // the largest distance a vertex moved under the lattice (after taper / twist / bend)
        maxDisplacement: (() => {
          let m = 0;
          for (let i = 0; i < shown.positions.length; i += 3)
            m = Math.max(m, Math.hypot(shown.positions[i] - model.barr[i], shown.positions[i + 1] - model.barr[i + 1], shown.positions[i + 2] - model.barr[i + 2]));
          return m;
        })(),
        bounds: bounds(shown.positions),
      };
    },
    get playing() { return clock.playing; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (t) => setTime(t),
    // Page position of control point (i, j, k) as drawn.
    handleScreen(i, j, k) {
      const r = canvas.getBoundingClientRect();
      const [x, y] = screenOf(controlOf([i, j, k]), camera, r.width, r.height);
      return [r.left + x, r.top + y];
    },
    controlPoint: (i, j, k) => controlOf([i, j, k]),
    // Test hook: merge values into the state (as the controls would) and rebuild.
    set(values) {
      Object.assign(state, values);
      selected = null;
      for (const c of controls) c.refresh();
      updateVisibility();
      changed({ mesh: true });
    },
    webgl2: () => view.gl instanceof WebGL2RenderingContext,
    liveInstances: () => ib.liveInstances(),
    get undoSize() { return undo.size; },
  });
  page.onDispose(disposeLattice);
  changed({ mesh: true, writeUrl: false });
}

main();
