// SPDX-License-Identifier: MIT
// orientation.js: the Orientation demo (method text EQ 53-55, Figs. 50-56).
//
// Key orientations (yaw, pitch, roll in degrees, three.js's YXZ order) are turned into unit
// quaternions with `ib.fromEuler`; four views show one asymmetric object (a small plane: red
// right wing = body x, green fin = body y, blue nose = body z) driven by four methods at the
// same time: Euler-angle lerp, piecewise slerp, the Bezier quaternion curve and squad
// (`ib.quaternionCurve`). Each view draws the path of one body axis on the unit sphere; the
// plot below shows the angular speed |omega(u)| of each. The q / -q section negates one key and
// can turn off the closer() fix for piecewise slerp, with the dot products at each key pair.
// All state is in the query string.
import * as THREE from 'three';
import { load } from 'inbetween';
import { setupCanvas } from './kit/canvas.js';
import { setupView3d, renderViewport, labelledViewport, orbitControl, arcball, arcballRotation, makeLines, setLine } from './kit/view3d.js';
import { makePlane, makeSphereGuide } from './orientation/models.js';
import { angularSpeedPlot } from './orientation/speedplot.js';
import { slider, select, toggle } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { createPage } from './kit/page.js';
import { frameLoop, playClock, onSpace } from './kit/loop.js';
import { boot } from './kit/boot.js';
import { R3 } from './kit/units.js';
import { codePanel } from './kit/code.js';
import { code } from './orientation/code.js';

// ---- constants ----------------------------------------------------------------------

const MAX_KEYS = 8;
const PER_SEGMENT = 64; // samples per segment for the traces and the speed plot
const DEG = Math.PI / 180;
const R1 = (v) => Math.round(v * 10) / 10;
const ORDER = 'YXZ';

const METHODS = [
  { key: 'euler', label: 'Euler angles', sub: 'lerp of yaw, pitch, roll', color: '#b8612c' },
  { key: 'slerp', label: 'Slerp', sub: 'piecewise, great arcs', color: '#8a63c9' },
  { key: 'bezier', label: 'Bezier quaternion', sub: 'de Casteljau with slerps', color: '#2b6f75' },
  { key: 'squad', label: 'Squad', sub: 'Shoemake', color: '#3f6fc1' },
];
const AXIS_COLORS = { x: '#d1493f', y: '#3a9a4c', z: '#3f6fc1' };

const DEFAULT_KEYS = [
  [0, 0, 0],
  [100, 35, 20],
  [170, -25, 120],
  [-80, 50, -30],
  [-10, 10, 60],
];

const SCHEMA = {
  k: field.tuples(DEFAULT_KEYS, {
    arity: 3, minCount: 2, maxCount: MAX_KEYS, digits: 1,
    ranges: [[-180, 180], [-90, 90], [-180, 180]],
  }),
  sel: field.number(1, { min: 0, max: MAX_KEYS - 1, integer: true }),
  u: field.number(0, { min: 0, max: 1, digits: 3 }),
  bk: field.number(1 / 3, { min: 0.05, max: 1, digits: 3 }),
  ax: field.choice('z', ['x', 'y', 'z']),
  neg: field.number(-1, { min: -1, max: MAX_KEYS - 1, integer: true }),
  fix: field.boolean(true),
  dur: field.number(8, { min: 1, max: 30, step: 0.5 }),
  tr: field.boolean(true),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__orientationReady', name: '__orientation' });
const state = page.state;
const url = page.url;
const status = page.status;
let undo = null;  // the undo stack of the key edits

function clampState() {
  if (state.sel >= state.k.length) state.sel = state.k.length - 1;
  if (state.neg >= state.k.length) state.neg = -1;
}
clampState();

let ib = null;
let curves = { bezier: null, squad: null };
let model = null;
let dirty = true;
let view = null;
let speedCanvas = null;
const speedPlot = angularSpeedPlot(METHODS);
let controls = [];
let keyControls = [];

// ---- quaternion helpers (the maths is the library's; three.js only composes for display) --

const toArr = (q) => [q[0], q[1], q[2], q[3]];
const keyQuat = (e) => toArr(ib.quaternion.fromEuler([e[0] * DEG, e[1] * DEG, e[2] * DEG], ORDER));
const neg4 = (q) => [-q[0], -q[1], -q[2], -q[3]];

function disposeCurves() {
  curves.bezier?.dispose();
  curves.squad?.dispose();
  curves = { bezier: null, squad: null };
}

// Piecewise slerp between the keys as given: with the fix, the library's shortest arc; without,
// the raw keys (slerp(q1, q2, u, false)) so that a negated key sends it the long way round.
function slerpAt(qs, u) {
  const segs = qs.length - 1;
  const i = Math.min(segs - 1, Math.max(0, Math.floor(u)));
  const t = Math.min(1, Math.max(0, u - i));
  return toArr(ib.slerp(qs[i], qs[i + 1], t, { shortest: state.fix }));
}

function eulerAt(u) {
  const ks = state.k;
  const segs = ks.length - 1;
  const i = Math.min(segs - 1, Math.max(0, Math.floor(u)));
  const t = Math.min(1, Math.max(0, u - i));
  const a = ks[i];
  const b = ks[i + 1];
  return keyQuat([0, 1, 2].map((j) => a[j] + t * (b[j] - a[j])));
}

function angleBetween(a, b) {
  const d = Math.min(1, Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]));
  return 2 * Math.acos(d);
}

// ---- building -------------------------------------------------------------------------

function build() {
  disposeCurves();
  model = null;
  const segs = state.k.length - 1;
  const raw = state.k.map(keyQuat);
  const qs = raw.map((q, i) => (i === state.neg ? neg4(q) : q));
  const n = segs * PER_SEGMENT + 1;
  const us = new Float64Array(n);
  for (let j = 0; j < n; j++) us[j] = j / PER_SEGMENT;
  const samples = {};
  try {
    curves.bezier = ib.quaternionCurve(qs, { method: 'bezier', k: state.bk });
    curves.squad = ib.quaternionCurve(qs, { method: 'squad' });
    samples.bezier = curves.bezier.sample(us);
    samples.squad = curves.squad.sample(us);
    samples.euler = new Float64Array(4 * n);
    samples.slerp = new Float64Array(4 * n);
    for (let j = 0; j < n; j++) {
      samples.euler.set(eulerAt(us[j]), 4 * j);
      samples.slerp.set(slerpAt(qs, us[j]), 4 * j);
    }
  } catch (err) {
    status.error(err);
    disposeCurves();
    return;
  }
  // Angular speed: the curves' own angular velocity; finite differences of the samples for
  // Euler lerp and slerp (each interval lies inside one segment, so the kinks stay sharp).
  const speed = {};
  for (const m of ['bezier', 'squad']) {
    const ys = new Float64Array(n);
    for (let j = 0; j < n; j++) {
      const w = curves[m].angularVelocity(us[j]);
      ys[j] = Math.hypot(w[0], w[1], w[2]);
    }
    speed[m] = { xs: us, ys };
  }
  for (const m of ['euler', 'slerp']) {
    const xs = [];
    const ys = [];
    const s = samples[m];
    for (let j = 0; j + 1 < n; j++) {
      const a = s.subarray(4 * j, 4 * j + 4);
      const b = s.subarray(4 * j + 4, 4 * j + 8);
      const v = angleBetween(a, b) * PER_SEGMENT;
      // Step plot within a segment: one value at each end of the interval.
      xs.push(us[j], us[j + 1]);
      ys.push(v, v);
    }
    speed[m] = { xs, ys };
  }
  const pairs = [];
  for (let i = 0; i < segs; i++) {
    const d = ib.quaternion.dot(qs[i], qs[i + 1]);
    const c = ib.quaternion.closer(qs[i], qs[i + 1]);
    pairs.push({ i, dot: d, fixed: ib.quaternion.dot(qs[i], c), angle: 2 * Math.acos(Math.min(1, Math.abs(d))) });
  }
  model = { segs, qs, us, samples, speed, pairs, usedKeys: curves.bezier.keys() };
}

function orientationOf(method, u) {
  if (!model) return [0, 0, 0, 1];
  const segs = model.segs;
  const uc = Math.min(segs, Math.max(0, u * segs));
  if (method === 'euler') return eulerAt(uc);
  if (method === 'slerp') return slerpAt(model.qs, uc);
  return toArr(curves[method].at(uc));
}

// ---- the 3D scene -----------------------------------------------------------------------

const BODY_AXES = { x: new THREE.Vector3(1, 0, 0), y: new THREE.Vector3(0, 1, 0), z: new THREE.Vector3(0, 0, 1) };

const camera = new THREE.PerspectiveCamera(34, 1, 0.1, 50);
const scenes = METHODS.map((m) => {
  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0xb9b4a8, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, 4, 3);
  scene.add(sun);
  scene.add(makeSphereGuide());
  const plane = makePlane();
  scene.add(plane);
  const trace = makeLines('strip', { vertexColors: false, color: new THREE.Color(m.color) });
  trace.renderOrder = 2;
  scene.add(trace);
  // The key dots: one instanced mesh (one draw call), colour and size per instance.
  const keyDots = new THREE.InstancedMesh(new THREE.SphereGeometry(0.035, 14, 10), new THREE.MeshBasicMaterial(), MAX_KEYS);
  keyDots.count = 0;
  scene.add(keyDots);
  const tip = new THREE.Mesh(new THREE.SphereGeometry(0.05, 16, 12), new THREE.MeshBasicMaterial({ color: new THREE.Color(m.color) }));
  scene.add(tip);
  const axisLine = makeLines('segments', { vertexColors: false, color: new THREE.Color(m.color) });
  scene.add(axisLine);
  return { method: m.key, scene, plane, trace, keyDots, tip, axisLine };
});

function updateSceneGeometry() {
  if (!model) return;
  const axis = BODY_AXES[state.ax];
  const q = new THREE.Quaternion();
  const v = new THREE.Vector3();
  const m4 = new THREE.Matrix4();
  const one = new THREE.Quaternion();
  const colorOf = (selected) => new THREE.Color(selected ? 0x1d2430 : 0x5f6b7a);
  for (const s of scenes) {
    const samples = model.samples[s.method];
    const n = samples.length / 4;
    const pos = new Float32Array(3 * n);
    for (let j = 0; j < n; j++) {
      q.fromArray(samples, 4 * j);
      v.copy(axis).applyQuaternion(q).multiplyScalar(1.004);
      pos.set([v.x, v.y, v.z], 3 * j);
    }
    setLine(s.trace, pos);
    s.trace.visible = state.tr;
    // Key dots: the axis at each key as the method sees it.
    for (let i = 0; i < model.qs.length; i++) {
      q.fromArray(model.qs[i]);
      v.copy(axis).applyQuaternion(q);
      const selected = i === state.sel;
      const size = selected ? 1.5 : 1;
      s.keyDots.setMatrixAt(i, m4.compose(v, one, new THREE.Vector3(size, size, size)));
      s.keyDots.setColorAt(i, colorOf(selected));
    }
    s.keyDots.count = model.qs.length;
    s.keyDots.instanceMatrix.needsUpdate = true;
    s.keyDots.instanceColor.needsUpdate = true;
    s.keyDots.computeBoundingSphere();
  }
}

function updateObjects() {
  const axis = BODY_AXES[state.ax];
  const q = new THREE.Quaternion();
  for (const s of scenes) {
    const o = orientationOf(s.method, state.u);
    q.set(o[0], o[1], o[2], o[3]);
    s.plane.quaternion.copy(q);
    const tip = axis.clone().applyQuaternion(q);
    s.tip.position.copy(tip);
    setLine(s.axisLine, [0, 0, 0, tip.x, tip.y, tip.z]);
  }
}

function viewports(width, height) {
  const w = Math.floor(width / 2);
  const h = Math.floor(height / 2);
  return [
    { x: 0, y: 0, width: w, height: h },
    { x: w, y: 0, width: width - w, height: h },
    { x: 0, y: h, width: w, height: height - h },
    { x: w, y: h, width: width - w, height: height - h },
  ];
}

// Each view is drawn under its label (the labels never cover the objects, also on phones).
function drawViews(renderer, { width, height }) {
  const vps = viewports(width, height);
  const labels = document.getElementById('view-labels').children;
  scenes.forEach((s, i) => renderViewport(renderer, s.scene, camera, labelledViewport(labels[i], vps[i])));
}

// ---- the angular speed plot ---------------------------------------------------------------

function drawSpeed(ctx, size) {
  if (model) speedPlot.draw(ctx, size, model, state.u);
}

// ---- panel ---------------------------------------------------------------------------------

function renderLegend() {
  const el = document.getElementById('legend');
  el.innerHTML = '';
  for (const m of METHODS) {
    const item = document.createElement('span');
    item.className = 'item';
    item.innerHTML = `<span class="swatch" style="background:${m.color}"></span>${m.label}`;
    el.append(item);
  }
  const ax = document.createElement('span');
  ax.className = 'item';
  ax.innerHTML = `body axes: <b style="color:${AXIS_COLORS.x}">x right wing</b> · <b style="color:${AXIS_COLORS.y}">y fin</b> · <b style="color:${AXIS_COLORS.z}">z nose</b>`;
  el.append(ax);
  const labels = document.getElementById('view-labels');
  labels.innerHTML = '';
  for (const m of METHODS) {
    const d = document.createElement('div');
    d.dataset.method = m.key;
    d.innerHTML = `<span class="sw" style="background:${m.color}"></span>${m.label} <span class="sub">${m.sub}</span>`;
    labels.append(d);
  }
}

function renderKeys() {
  const el = document.getElementById('keys');
  el.innerHTML = '';
  state.k.forEach((_, i) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = `q${i + 1}`;
    b.dataset.key = String(i);
    b.className = (i === state.sel ? 'on ' : '') + (i === state.neg ? 'neg' : '');
    b.title = i === state.neg ? 'this key is negated (−q)' : `select key ${i + 1}`;
    b.addEventListener('click', () => selectKey(i));
    el.append(b);
  });
  document.getElementById('remove-key').disabled = state.k.length <= 2;
  document.getElementById('add-key').disabled = state.k.length >= MAX_KEYS;
  for (const c of keyControls) c.refresh();
  const negSel = document.querySelector('select[data-key="neg"]');
  if (negSel) {
    negSel.innerHTML = '';
    const opts = [{ value: -1, label: 'none' }, ...state.k.map((_, i) => ({ value: i, label: `q${i + 1} → −q${i + 1}` }))];
    for (const o of opts) {
      const opt = document.createElement('option');
      opt.value = String(o.value);
      opt.textContent = o.label;
      negSel.append(opt);
    }
    negSel.value = String(state.neg);
  }
}

function renderDots() {
  const t = document.getElementById('dots');
  if (!model) {
    t.innerHTML = '';
    return;
  }
  const rows = model.pairs.map((p) => {
    const bad = p.dot < 0;
    const slerpAngle = !state.fix && bad ? 360 - p.angle / DEG : p.angle / DEG;
    return `<tr><td>q${p.i + 1} · q${p.i + 2}</td><td class="${bad ? 'bad' : ''}">${p.dot.toFixed(3)}</td>` +
      `<td>${p.fixed.toFixed(3)}</td><td class="${!state.fix && bad ? 'bad' : ''}">${slerpAngle.toFixed(1)}°</td></tr>`;
  });
  t.innerHTML = '<thead><tr><th>pair</th><th>q·q</th><th>closer()</th><th>slerp turns</th></tr></thead>' +
    `<tbody>${rows.join('')}</tbody>`;
  const bad = model.pairs.some((p) => p.dot < 0);
  const about = document.getElementById('flip-about');
  about.dataset.long = String(!state.fix && bad);
  if (!state.fix && bad) {
    status.warn('Piecewise slerp without closer(): a pair with q·q < 0 turns the long way round (see the purple path and its speed). The quaternion curves fix the signs themselves.');
  } else if (status.kind === 'warn') {
    status.clear();
  }
}

function selectKey(i) {
  state.sel = i;
  setPlaying(false);
  state.u = model ? i / model.segs : 0;
  renderKeys();
  changed({ structural: true });
}

function buildControls() {
  const keyBox = document.getElementById('key-controls');
  const kc = (j, label, min, max) => {
    const proxy = {
      get value() { return state.k[state.sel][j]; },
      set value(v) { state.k[state.sel][j] = v; },
    };
    const obj = {};
    Object.defineProperty(obj, 'v', { get: () => proxy.value, set: (v) => { proxy.value = v; } });
    return slider(obj, 'v', {
      label, min, max, step: 0.5, format: (v) => `${v.toFixed(1)}°`,
      onChange: () => {
        changed({ structural: true });
        undo?.commit();
      },
    });
  };
  keyControls = [kc(0, 'Yaw (about y)', -180, 180), kc(1, 'Pitch (about x)', -90, 90), kc(2, 'Roll (about z)', -180, 180)];
  keyControls.forEach((c, j) => {
    c.el.querySelector('input').dataset.key = ['yaw', 'pitch', 'roll'][j];
    keyBox.append(c.el);
  });

  const mBox = document.getElementById('method-controls');
  const bk = slider(state, 'bk', {
    label: 'Bezier k (EQ 55)', min: 0.05, max: 1, step: 0.01, format: (v) => v.toFixed(2),
    onChange: () => changed({ structural: true }),
  });
  const ax = select(state, 'ax', {
    label: 'Traced body axis',
    options: [{ value: 'z', label: 'z: nose (blue)' }, { value: 'x', label: 'x: right wing (red)' }, { value: 'y', label: 'y: fin (green)' }],
    onChange: () => changed({ structural: true }),
  });
  const tr = toggle(state, 'tr', { label: 'Show the traces', onChange: () => changed({ structural: true }) });
  const dur = slider(state, 'dur', { label: 'Duration', min: 1, max: 30, step: 0.5, format: (v) => `${v} s`, onChange: () => changed() });
  mBox.append(bk.el, ax.el, tr.el, dur.el);

  const fBox = document.getElementById('flip-controls');
  const negState = {
    get neg() { return String(state.neg); },
    set neg(v) { state.neg = Number(v); },
  };
  const neg = select(negState, 'neg', {
    label: 'Negate a key',
    options: [{ value: '-1', label: 'none' }],
    onChange: () => {
      renderKeys();
      changed({ structural: true });
      undo?.commit();
    },
  });
  const fix = toggle(state, 'fix', { label: 'Slerp uses closer() (shortest arc)', onChange: () => changed({ structural: true }) });
  fBox.append(neg.el, fix.el);
  controls = [bk, ax, tr, dur, neg, fix];
}

// ---- trackball on the views ------------------------------------------------------------------

function setupTrackball(canvas) {
  let drag = null;
  canvas.addEventListener('contextmenu', (ev) => ev.preventDefault());
  canvas.addEventListener('pointerdown', (ev) => {
    if (!model || ev.button !== 0 || ev.shiftKey || drag) return;
    const r = canvas.getBoundingClientRect();
    const x = ev.clientX - r.left;
    const y = ev.clientY - r.top;
    const vp = viewports(r.width, r.height).find((v) => x >= v.x && x < v.x + v.width && y >= v.y && y < v.y + v.height);
    if (!vp) return;
    ev.preventDefault();
    ev.stopImmediatePropagation();
    canvas.focus({ preventScroll: true });
    setPlaying(false);
    state.u = state.sel / model.segs;
    const cx = vp.x + vp.width / 2;
    const cy = vp.y + vp.height / 2;
    const radius = 0.42 * Math.min(vp.width, vp.height);
    const start = keyQuat(state.k[state.sel]);
    drag = { id: ev.pointerId, cx, cy, radius, a: arcball(x, y, cx, cy, radius), start };
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events */
    }
    canvas.style.cursor = 'grabbing';
  }, { capture: true });
  canvas.addEventListener('pointermove', (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    ev.preventDefault();
    ev.stopImmediatePropagation();
    const r = canvas.getBoundingClientRect();
    const b = arcball(ev.clientX - r.left, ev.clientY - r.top, drag.cx, drag.cy, drag.radius);
    const { axis, angle } = arcballRotation(drag.a, b);
    const worldAxis = new THREE.Vector3(...axis).applyQuaternion(camera.quaternion).normalize();
    const Q = ib.quaternion;
    const turn = Q.fromAxisAngle([worldAxis.x, worldAxis.y, worldAxis.z], angle);
    const q = Q.normalize(Q.multiply(turn, drag.start));
    const e = Q.toEuler(q, ORDER);
    state.k[state.sel] = [R1(e[0] / DEG), R1(Math.max(-90, Math.min(90, e[1] / DEG))), R1(e[2] / DEG)].map((v) => (Object.is(v, -0) ? 0 : v));
    for (const c of keyControls) c.refresh();
    changed({ structural: true });
  }, { capture: true });
  const end = (ev) => {
    if (!drag || ev.pointerId !== drag.id) return;
    drag = null;
    canvas.style.cursor = '';
    url.flush(state);
    undo?.commit();
  };
  canvas.addEventListener('pointerup', end, { capture: true });
  canvas.addEventListener('pointercancel', end, { capture: true });
  canvas.addEventListener('keydown', (ev) => {
    if (ev.key === '[' || ev.key === ']') {
      const n = state.k.length;
      selectKey((state.sel + (ev.key === ']' ? 1 : -1) + n) % n);
      ev.preventDefault();
    }
  });
}

// ---- time -----------------------------------------------------------------------------------

const clock = playClock({ durationMs: () => state.dur * 1000, button: document.getElementById('play') });
const loop = frameLoop(frame);

function setTime(u, { writeUrl = true } = {}) {
  state.u = Math.min(1, Math.max(0, u));
  clock.seek(state.u);
  if (writeUrl && !clock.playing) url.write({ ...state, u: R3(state.u) });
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

// ---- frame loop -----------------------------------------------------------------------------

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
    updateSceneGeometry();
    renderKeys();
    renderDots();
    document.getElementById('live').textContent = `live C++ objects: ${ib.liveInstances()}`;
  }
  updateObjects();
  view.drawNow();
  speedCanvas.drawNow();
  const slider = document.getElementById('time');
  if (document.activeElement !== slider || clock.playing) slider.value = state.u;
  const segs = model ? model.segs : 1;
  document.getElementById('time-out').textContent = `u ${(state.u * segs).toFixed(2)} / ${segs}`;
  if (clock.playing) loop.request();
  page.ready();
}

// ---- keys: add, remove, reset ------------------------------------------------------------

function addKey() {
  if (state.k.length >= MAX_KEYS) return;
  const i = state.sel;
  const a = state.k[i];
  const b = state.k[i + 1];
  const k = b ? a.map((v, j) => R1((v + b[j]) / 2)) : [R1(Math.max(-180, Math.min(180, a[0] + 60))), a[1], a[2]];
  state.k.splice(i + 1, 0, k);
  if (state.neg > i) state.neg++;
  state.sel = i + 1;
  renderKeys();
  changed({ structural: true });
  undo?.commit();
}

function removeKey() {
  if (state.k.length <= 2) return;
  const i = state.sel;
  state.k.splice(i, 1);
  if (state.neg === i) state.neg = -1;
  else if (state.neg > i) state.neg--;
  state.sel = Math.min(i, state.k.length - 1);
  renderKeys();
  changed({ structural: true });
  undo?.commit();
}

function reset() {
  setPlaying(false);
  Object.assign(state, page.defaults());
  for (const c of controls) c.refresh();
  orbit.set({ yaw: 0.65, pitch: 0.42, distance: 4.1 });
  renderKeys();
  url.flush(state);
  changed({ structural: true, writeUrl: false });
  undo?.commit();
}

// What undo steps through: the keys and the negated one.
const keysEdit = () => ({ k: state.k, neg: state.neg });
function restoreKeys(s) {
  Object.assign(state, s);
  state.sel = Math.min(state.sel, state.k.length - 1);
  for (const c of [...controls, ...keyControls]) c.refresh();
  renderKeys();
  changed({ structural: true });
}

// ---- start -------------------------------------------------------------------------------

let orbit = null;

async function main() {
  renderLegend();
  buildControls();
  const canvas = document.getElementById('views');
  const booted = await boot({
    status, load, needs: ['quaternionCurve'], api: 'quaternion',
    setup: () => {
      const v = setupView3d(canvas, drawViews);
      speedCanvas = setupCanvas(document.getElementById('speed'), drawSpeed);
      return v;
    },
  });
  if (!booted) return;
  ({ ib, views: view } = booted);
  setupTrackball(canvas);
  codePanel(() => code(state));
  orbit = orbitControl(canvas, {
    camera, yaw: 0.65, pitch: 0.42, distance: 4.1, minDistance: 2.2, maxDistance: 12,
    accept: (ev) => ev.button === 2 || ev.shiftKey,
    onChange: () => loop.request(),
  });

  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  const time = document.getElementById('time');
  time.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(time.value));
  });
  document.getElementById('add-key').addEventListener('click', addKey);
  document.getElementById('remove-key').addEventListener('click', removeKey);
  document.getElementById('reset').addEventListener('click', reset);
  onSpace(() => setPlaying(!clock.playing));
  // Scrub on the speed plot.
  const sc = document.getElementById('speed');
  let scrub = null;
  const scrubTo = (ev) => {
    if (!speedPlot.drawn || !model) return;
    const r = sc.getBoundingClientRect();
    const [x] = speedPlot.toData(ev.clientX - r.left, ev.clientY - r.top);
    setTime(x / model.segs);
  };
  sc.addEventListener('pointerdown', (ev) => {
    scrub = ev.pointerId;
    setPlaying(false);
    try { sc.setPointerCapture(ev.pointerId); } catch { /* synthetic */ }
    scrubTo(ev);
  });
  sc.addEventListener('pointermove', (ev) => { if (scrub === ev.pointerId) scrubTo(ev); });
  sc.addEventListener('pointerup', () => { scrub = null; });
  sc.addEventListener('pointercancel', () => { scrub = null; });

  undo = page.undo({ capture: keysEdit, restore: restoreKeys, into: document.getElementById('key-tools') });
  page.expose({
    get model() {
      if (!model) return null;
      return {
        segs: model.segs,
        methods: METHODS.map((m) => m.key),
        speed: Object.fromEntries(METHODS.map((m) => [m.key, Array.from(model.speed[m.key].ys)])),
        dots: model.pairs.map((p) => p.dot),
      };
    },
    get playing() { return clock.playing; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (u) => setTime(u),
    orientation: (method, u) => orientationOf(method, u ?? state.u),
    // Page position of viewport i's centre (for trackball drags in tests).
    viewCenter(i) {
      const r = canvas.getBoundingClientRect();
      const v = viewports(r.width, r.height)[i];
      return [r.left + v.x + v.width / 2, r.top + v.y + v.height / 2];
    },
    webgl2: () => view.gl instanceof WebGL2RenderingContext,
    liveInstances: () => ib.liveInstances(),
    get undoSize() { return undo.size; },
  });
  page.onDispose(disposeCurves);
  dirty = true;
  loop.request();
}

main();
