// SPDX-License-Identifier: MIT
// morph.js: the Morph demo (method text Figs. 104-113, EQ 73).
//
// Two images (procedurally drawn faces by default, or the user's own through the file pickers
// or drag and drop), morphed by the package: `ib.featureMorph` (Beier-Neely feature lines:
// drag a line in A, then its match in B) or `ib.meshMorph` (two-pass mesh warp: drag grid
// points in either image). The t slider / Play drive A warped, B warped and the dissolved
// result side by side; a frame exports as PNG, the whole morph as WebM (MediaRecorder).
// Coordinates in the URL are normalized to [0, 1] so they survive a change of working size.
import { load, loadWorker } from 'inbetween';
import { slider, select } from './kit/controls.js';
import { field, readState, defaults, urlWriter } from './kit/urlstate.js';
import { statusLine, describeError } from './kit/status.js';
import { R3 } from './kit/units.js';
import { isTouchDevice } from './kit/page.js';
import { undoStack, undoButtons } from './kit/undo.js';
import { drawCat, drawFox, drawnImage, coverImage } from './morph/images.js';
import { idle } from './kit/offthread.js';
import { poolMorph } from './morph/pool.js';
import { download, recordWebm, webmType } from './morph/export.js';
import { codePanel } from './kit/code.js';
import { code } from './morph/code.js';
import { editPointer } from './morph/editor.js';
import { drawLock } from './kit/drawlock.js';
import { frameTimes } from './morph/frametimes.js';

// ---- state ---------------------------------------------------------------------------------

// Line pairs (A x1 y1 x2 y2, B x1 y1 x2 y2), normalized: eyes, nose, mouth, cheeks, chin,
// ears and brow of the cat (A) and the fox (B) drawn below.
const DEFAULT_LINES = [
  [0.33, 0.5, 0.43, 0.5, 0.35, 0.46, 0.45, 0.44],
  [0.57, 0.5, 0.67, 0.5, 0.55, 0.44, 0.65, 0.46],
  [0.47, 0.615, 0.53, 0.615, 0.47, 0.72, 0.53, 0.72],
  [0.44, 0.705, 0.56, 0.705, 0.45, 0.785, 0.55, 0.785],
  [0.2, 0.47, 0.3, 0.76, 0.19, 0.44, 0.4, 0.8],
  [0.8, 0.47, 0.7, 0.76, 0.81, 0.44, 0.6, 0.8],
  [0.42, 0.85, 0.58, 0.85, 0.46, 0.865, 0.54, 0.865],
  [0.24, 0.36, 0.27, 0.13, 0.27, 0.33, 0.25, 0.06],
  [0.76, 0.36, 0.73, 0.13, 0.73, 0.33, 0.75, 0.06],
  [0.4, 0.28, 0.6, 0.28, 0.41, 0.27, 0.59, 0.27],
];
const unit = [0, 1];
const SCHEMA = {
  m: field.choice('lines', ['lines', 'mesh']),
  t: field.number(0.5, { min: 0, max: 1, digits: 3 }),
  a: field.number(1, { min: 0.05, max: 20, digits: 2 }),
  b: field.number(2, { min: 0, max: 4, digits: 2 }),
  p: field.number(0.5, { min: 0, max: 1, digits: 2 }),
  mode: field.choice('absolute', ['absolute', 'relative']),
  interp: field.choice('endpoints', ['endpoints', 'centerAngleLength']),
  size: field.numberChoice(256, [128, 256, 384, 512, 1024]),
  L: field.tuples(DEFAULT_LINES, { arity: 8, minCount: 0, maxCount: 40, digits: 3, ranges: Array(8).fill(unit) }),
  gc: field.number(5, { min: 2, max: 12, integer: true }),
  gr: field.number(5, { min: 2, max: 12, integer: true }),
  ga: field.tuples([], { arity: 2, minCount: 0, maxCount: 144, digits: 3, ranges: [unit, unit] }),
  gb: field.tuples([], { arity: 2, minCount: 0, maxCount: 144, digits: 3, ranges: [unit, unit] }),
  dur: field.number(3, { min: 0.5, max: 20, digits: 1 }),
};
const SIZES = SCHEMA.size.values;
const ABOUT = {
  lines: 'Beier-Neely (Figs. 110-113): each pixel of the in-between image finds its place relative to every in-between line (along it, and its distance from it), the same place relative to the line in A and in B gives the two source points, weighted per line by (length^p / (a + distance))^b (EQ 73). Both warps are dissolved.',
  mesh: 'Two-pass mesh warp (Figs. 104-108): the grids are interpolated to t; each image is resampled along its rows onto an auxiliary grid (x from the in-between grid, y from its own), then along the columns, with monotone splines through the grid lines and area averaging over the covered pixels; then dissolved.',
};
const COLORS = ['#d1493f', '#3f6fc1', '#3a9a4c', '#e08a2e', '#8a4fbf', '#2b8f93', '#c2417e', '#6b7a1f', '#b5651d', '#4a5a8c'];

let state = readState(SCHEMA);
const url = urlWriter(SCHEMA, 250);
const status = statusLine(document.getElementById('status'));
let ib;

// Working data: lines as { a: [[x, y], [x, y]] | null, b: ... | null } normalized; grids as
// arrays of normalized points.
let pairs = linesFromState(state.L);
let sel = -1;
let grids = null;
const images = { A: null, B: null, custom: { A: null, B: null } };  // ImageData at state.size
let morph = null;  // { kind, obj } for the current images
// From this working size on (~55 ms a frame on one core) a worker pool draws (morph/pool.js).
const POOL_SIZE = 1024;
const morphPool = poolMorph(loadWorker);
let playing = false;
let lastMs = 0;
let lastCold = false;  // the last frame's time includes building the morph (or the first call)
let framesDrawn = 0;
let lastError = '';
const touchFirst = isTouchDevice();
let undo = null;  // the undo stack of the lines and grids (kit/undo.js)
let draw = { on: false };  // touch: a finger draws lines only while the Draw button is on (kit/drawlock.js)

function linesFromState(L) {
  return L.map((r) => ({ a: [[r[0], r[1]], [r[2], r[3]]], b: [[r[4], r[5]], [r[6], r[7]]] }));
}
const clamp01 = (v) => Math.min(1, Math.max(0, v));

function syncLinesToState() {
  state.L = pairs.filter((p) => p.a && p.b).map((p) => [...p.a[0], ...p.a[1], ...p.b[0], ...p.b[1]].map(R3));
}

function makeImages() {
  const s = state.size;
  images.A = images.custom.A ? coverImage(images.custom.A, s) : drawnImage(drawCat, s);
  images.B = images.custom.B ? coverImage(images.custom.B, s) : drawnImage(drawFox, s);
  disposeMorph();
}

// ---- grids ---------------------------------------------------------------------------------

function regular(c, r) {
  const pts = [];
  for (let i = 0; i < r; i++) for (let j = 0; j < c; j++) pts.push([j / (c - 1), i / (r - 1)]);
  return pts;
}

// Where a point of A goes in B under the feature lines (Beier-Neely with A's lines as the
// destination): the default grid B follows the default features.
function followLines(pt) {
  const full = pairs.filter((p) => p.a && p.b);
  if (!full.length) return pt;
  let sx = 0, sy = 0, ws = 0;
  for (const { a: [p1, p2], b: [q1, q2] } of full) {
    const vx = p2[0] - p1[0], vy = p2[1] - p1[1], L = Math.hypot(vx, vy);
    if (L < 1e-9) continue;
    const wx = pt[0] - p1[0], wy = pt[1] - p1[1];
    const u = (wx * vx + wy * vy) / (L * L), perp = (wx * vy - wy * vx) / L;
    const tx = q2[0] - q1[0], ty = q2[1] - q1[1], LT = Math.hypot(tx, ty) || 1;
    const qx = q1[0] + u * tx + (perp / LT) * ty, qy = q1[1] + u * ty - (perp / LT) * tx;
    const d = u < 0 ? Math.hypot(wx, wy) : u > 1 ? Math.hypot(pt[0] - p2[0], pt[1] - p2[1]) : Math.abs(perp);
    const w = (Math.sqrt(L) / (0.004 + d)) ** 2;
    sx += w * qx; sy += w * qy; ws += w;
  }
  return ws > 0 ? [sx / ws, sy / ws] : pt;
}

function monotone(pts, c, r) {
  for (let i = 0; i < r; i++)
    for (let j = 1; j < c; j++) if (!(pts[i * c + j][0] > pts[i * c + j - 1][0])) return false;
  for (let j = 0; j < c; j++)
    for (let i = 1; i < r; i++) if (!(pts[i * c + j][1] > pts[(i - 1) * c + j][1])) return false;
  return true;
}

function defaultGrids() {
  const c = state.gc, r = state.gr, A = regular(c, r);
  const B = A.map((p, k) => {
    const i = Math.floor(k / c), j = k % c;
    if (i === 0 || j === 0 || i === r - 1 || j === c - 1) return [...p];
    const q = followLines(p);
    return [clamp01(q[0]), clamp01(q[1])];
  });
  return { A, B: monotone(B, c, r) ? B : regular(c, r) };
}

function gridsFromState() {
  const n = state.gc * state.gr;
  if (state.ga.length === n && state.gb.length === n) return { A: state.ga.map((p) => [...p]), B: state.gb.map((p) => [...p]) };
  return defaultGrids();
}

function syncGridsToState() {
  const d = defaultGrids();
  const same = (u, v) => u.every((p, i) => Math.abs(p[0] - v[i][0]) < 5e-4 && Math.abs(p[1] - v[i][1]) < 5e-4);
  if (same(grids.A, d.A) && same(grids.B, d.B)) {
    state.ga = [];
    state.gb = [];
  } else {
    state.ga = grids.A.map((p) => p.map(R3));
    state.gb = grids.B.map((p) => p.map(R3));
  }
}

// ---- the morph -----------------------------------------------------------------------------

function disposeMorph() {
  morph?.obj.dispose();
  morph = null;
  morphPool.forget();
}

const px = (pt) => [pt[0] * (state.size - 1), pt[1] * (state.size - 1)];

function featureLines() {
  return pairs.filter((p) => p.a && p.b).map((p) => [[px(p.a[0]), px(p.a[1])], [px(p.b[0]), px(p.b[1])]]);
}
const featureOptions = () => ({ a: state.a, b: state.b, p: state.p, mode: state.mode, interpolation: state.interp });
const gridOf = (pts) => ({ cols: state.gc, rows: state.gr, points: pts.map(px) });

const views = {};
const buffers = {};
const pictures = {};  // the ImageData over buffers[id], made again only when the buffer changes
// Draws data (4 * size^2 bytes) on canvas id. keep: data is the page's to hold (a frame that
// came from the pool), drawn without a copy; else it is copied into the canvas's own buffer.
function putFrame(id, data, { keep = false } = {}) {
  const v = views[id];
  if (v.canvas.width !== state.size) {
    v.canvas.width = v.canvas.height = state.size;
  }
  const n = 4 * state.size * state.size;
  if (keep && data.length === n) buffers[id] = data;
  else {
    if (!buffers[id] || buffers[id].length !== n) buffers[id] = new Uint8ClampedArray(n);
    if (data !== buffers[id]) buffers[id].set(data);
  }
  if (pictures[id]?.data !== buffers[id]) pictures[id] = new ImageData(buffers[id], state.size, state.size);
  v.ctx.putImageData(pictures[id], 0, 0);
}

// Frame times while playing (morph/frametimes.js), shown under the result.
const frameLog = frameTimes({ window: 30 });
const threadsNow = () => (state.size >= POOL_SIZE ? morphPool.threads : 1);
// The line under the three pictures: "1024 x 1024 on 2 threads: frame 24.1 ms · draw 0.3 ms ·
// 31 fps" while playing, hidden otherwise.
function showFrameTimes() {
  const el = document.getElementById('frame-times'), text = playing ? frameLog.text() : '';
  el.hidden = !text;
  const n = threadsNow();
  el.textContent = text && `${state.size} x ${state.size} on ${n} thread${n > 1 ? 's' : ''}: ${text}`;
}

function render() {
  if (!images.A) return;
  if (state.size >= POOL_SIZE) {
    renderInPool();
    return;
  }
  const t = state.t, n = 4 * state.size * state.size;
  const out = (id) => {
    if (!buffers[id] || buffers[id].length !== n) buffers[id] = new Uint8ClampedArray(n);
    return buffers[id];
  };
  const t0 = performance.now();
  let built = framesDrawn === 0;
  lastError = '';
  try {
    if (state.m === 'lines') {
      const lines = featureLines();
      if (!lines.length) {
        disposeMorph();
        putFrame('warpA', images.A.data);
        putFrame('warpB', images.B.data);
        putFrame('result', ib.crossDissolve(images.A, images.B, t).data);
        status.info('No complete line pair yet: drag a line in A, then its match in B (the result is a plain cross-dissolve).');
        lastMs = performance.now() - t0;
        return;
      }
      if (morph?.kind !== 'lines') {
        disposeMorph();
        morph = { kind: 'lines', obj: ib.featureMorph(images.A, images.B, lines, featureOptions()) };
        built = true;
      } else {
        morph.obj.setLines(lines);
        morph.obj.setOptions(featureOptions());
      }
    } else {
      const ga = gridOf(grids.A), gb = gridOf(grids.B);
      if (morph?.kind !== 'mesh') {
        disposeMorph();
        morph = { kind: 'mesh', obj: ib.meshMorph(images.A, images.B, ga, gb) };
        built = true;
      } else {
        morph.obj.setGrids(ga, gb);
      }
    }
    const all = morph.obj.frameAndWarps(t, { frame: out('result'), warpA: out('warpA'), warpB: out('warpB') });
    const tDraw = performance.now();
    putFrame('warpA', all.warpA.data);
    putFrame('warpB', all.warpB.data);
    putFrame('result', all.frame.data);
    if (playing) frameLog.add(tDraw - t0, performance.now() - tDraw);
    const pending = state.m === 'lines' ? pairs.filter((p) => !(p.a && p.b)).length : 0;
    if (pending) status.info(pending === 1 && pairs.some((p) => p.a && !p.b) ? 'Now drag the matching line in B.' : 'Now drag the matching line in A.');
    else status.clear();
  } catch (err) {
    lastError = describeError(err);
    status.error(err);
    if (morph && morph.kind === 'lines' && /lines/.test(lastError)) disposeMorph();
  }
  lastMs = performance.now() - t0;
  lastCold = built;
  framesDrawn++;
  // A frame that built the morph (or the page's first) is cold: say so, it is not the cost
  // of the next frames.
  document.getElementById('subR').textContent = `t = ${t.toFixed(2)} · ${lastMs.toFixed(1)} ms` +
    (built ? ' (cold: includes building the morph)' : '');
  showFrameTimes();
}

function renderInPool() {
  const job = { m: state.m, t: state.t, A: images.A, B: images.B, lines: featureLines(), opts: featureOptions(), ga: grids && gridOf(grids.A),
    gb: grids && gridOf(grids.B), withWarps: !playing && !recording, firstFrame: framesDrawn === 0 };
  morphPool.frame(job).then((r) => {
    if (r === undefined) return;  // overtaken before it started
    lastError = '';
    const tDraw = performance.now();
    putFrame('result', r.frame, { keep: !r.dissolve });
    const drawMs = performance.now() - tDraw;
    for (const [id, data] of [['warpA', r.warpA], ['warpB', r.warpB]]) if (data) putFrame(id, data, { keep: !r.dissolve });
    if (playing) frameLog.add(r.ms, drawMs);
    [lastMs, lastCold] = [r.ms, r.built];
    framesDrawn++;
    if (r.dissolve) status.info('No complete line pair yet: drag a line in A, then its match in B (the result is a plain cross-dissolve).');
    else if (!recording) status.clear();
    const n = morphPool.threads, how = job.m === 'lines' ? `${n} thread${n > 1 ? 's' : ''}` : 'in a worker';
    document.getElementById('subR').textContent = `t = ${job.t.toFixed(2)} · ${r.ms.toFixed(1)} ms · ${how}` +
      (r.built ? ' (cold: includes building the morph)' : '');
    showFrameTimes();
  }, (err) => {
    lastError = describeError(err);
    status.error(err);
    if (/lines/.test(lastError)) morphPool.forget('lines');
  });
}

// ---- editors -------------------------------------------------------------------------------

// What the editor canvases edit (morph/editor.js).
const editing = {
  mode: () => state.m,
  pairs: () => pairs,
  grid: () => grids && { A: grids.A, B: grids.B, cols: state.gc, rows: state.gr },
  select: (i) => { sel = i; },
  drawLock: () => draw.on,
  redraw: () => drawEditors(),
  changed: () => changed(),
  commit: () => undo?.commit(),
};

function setupEditor(id, which) {
  const canvas = document.getElementById(id);
  views[id] = { canvas, ctx: canvas.getContext('2d'), which };
  editPointer(canvas, which, editing);
  canvas.addEventListener('keydown', (ev) => {
    if ((ev.key === 'Delete' || ev.key === 'Backspace') && sel >= 0 && state.m === 'lines') {
      deleteSelected();
      ev.preventDefault();
    } else if (ev.key === ' ') {
      setPlaying(!playing);
      ev.preventDefault();
    }
  });
  // Drag and drop of an image file.
  canvas.addEventListener('dragover', (ev) => { ev.preventDefault(); canvas.classList.add('drop'); });
  canvas.addEventListener('dragleave', () => canvas.classList.remove('drop'));
  canvas.addEventListener('drop', (ev) => {
    ev.preventDefault();
    canvas.classList.remove('drop');
    const file = ev.dataTransfer?.files?.[0];
    if (file) loadFile(which, file);
  });
}

const imageCanvases = {};
function drawEditors() {
  for (const id of ['editA', 'editB']) {
    const v = views[id], which = v.which, img = images[which];
    const dpr = window.devicePixelRatio || 1, cssW = v.canvas.clientWidth || 300;
    const W = Math.round(cssW * dpr);
    if (v.canvas.width !== W) v.canvas.width = v.canvas.height = W;
    const ctx = v.ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = '#fdfdfb';
    ctx.fillRect(0, 0, W, W);
    if (img) {
      let ic = imageCanvases[which];
      if (!ic || ic.width !== img.width || ic.img !== img) {
        ic = imageCanvases[which] = document.createElement('canvas');
        ic.width = img.width;
        ic.height = img.height;
        ic.getContext('2d').putImageData(img, 0, 0);
        ic.img = img;
      }
      ctx.drawImage(ic, 0, 0, W, W);
    }
    const S = (q) => [q[0] * W, q[1] * W];
    if (state.m === 'lines') {
      pairs.forEach((pr, i) => {
        const s = pr[which === 'A' ? 'a' : 'b'], ghost = pr[which === 'A' ? 'b' : 'a'];
        const col = COLORS[i % COLORS.length];
        if (!s && ghost) {  // the other image's line as a hint where to draw
          ctx.setLineDash([5 * dpr, 5 * dpr]);
          ctx.strokeStyle = col;
          ctx.lineWidth = 1.5 * dpr;
          ctx.beginPath();
          ctx.moveTo(...S(ghost[0]));
          ctx.lineTo(...S(ghost[1]));
          ctx.stroke();
          ctx.setLineDash([]);
          return;
        }
        if (!s) return;
        ctx.strokeStyle = 'rgba(255,255,255,0.85)';
        ctx.lineWidth = (i === sel ? 6 : 4.5) * dpr;
        ctx.lineCap = 'round';
        ctx.beginPath();
        ctx.moveTo(...S(s[0]));
        ctx.lineTo(...S(s[1]));
        ctx.stroke();
        ctx.strokeStyle = col;
        ctx.lineWidth = (i === sel ? 3.5 : 2.2) * dpr;
        ctx.stroke();
        // Direction: a filled start, an arrowhead at the end.
        const [x1, y1] = S(s[0]), [x2, y2] = S(s[1]);
        ctx.fillStyle = col;
        ctx.beginPath();
        ctx.arc(x1, y1, 3.5 * dpr, 0, 2 * Math.PI);
        ctx.fill();
        const ang = Math.atan2(y2 - y1, x2 - x1), h = 8 * dpr;
        ctx.beginPath();
        ctx.moveTo(x2, y2);
        ctx.lineTo(x2 - h * Math.cos(ang - 0.45), y2 - h * Math.sin(ang - 0.45));
        ctx.lineTo(x2 - h * Math.cos(ang + 0.45), y2 - h * Math.sin(ang + 0.45));
        ctx.closePath();
        ctx.fill();
        ctx.font = `${11 * dpr}px system-ui, sans-serif`;
        ctx.fillText(String(i + 1), x1 + 5 * dpr, y1 - 5 * dpr);
      });
    } else if (grids) {
      const pts = grids[which], c = state.gc, r = state.gr;
      ctx.strokeStyle = 'rgba(43,111,117,0.9)';
      ctx.lineWidth = 1.3 * dpr;
      ctx.beginPath();
      for (let i = 0; i < r; i++) for (let j = 0; j < c; j++) {
        const q = S(pts[i * c + j]);
        if (j > 0) { ctx.moveTo(...S(pts[i * c + j - 1])); ctx.lineTo(...q); }
        if (i > 0) { ctx.moveTo(...S(pts[(i - 1) * c + j])); ctx.lineTo(...q); }
      }
      ctx.stroke();
      for (const q of pts) {
        const [x, y] = S(q);
        ctx.beginPath();
        ctx.arc(x, y, 4 * dpr, 0, 2 * Math.PI);
        ctx.fillStyle = '#fff';
        ctx.fill();
        ctx.strokeStyle = '#2b6f75';
        ctx.stroke();
      }
    }
  }
  const full = pairs.filter((p) => p.a && p.b).length;
  document.getElementById('subA').textContent = state.m === 'lines' ? `${pairs.filter((p) => p.a).length} lines` : `${state.gc} x ${state.gr} grid`;
  document.getElementById('subB').textContent = state.m === 'lines' ? `${full} matched` : '';
}

// ---- controls, transport, export ----------------------------------------------------------

const controls = [];
function buildControls() {
  const add = (parent, c) => { document.getElementById(parent).append(c.el); controls.push(c); return c; };
  add('method-controls', select(state, 'm', {
    label: 'Method', options: [{ value: 'lines', label: 'Feature lines (Beier-Neely)' }, { value: 'mesh', label: 'Mesh warp (two-pass)' }],
    onChange: () => { disposeMorph(); changed(); },
  }));
  add('line-controls', slider(state, 'a', { label: 'a (EQ 73)', min: 0.05, max: 20, step: 0.05, format: (v) => v.toFixed(2), onChange: () => changed() }));
  add('line-controls', slider(state, 'b', { label: 'b', min: 0, max: 4, step: 0.05, format: (v) => v.toFixed(2), onChange: () => changed() }));
  add('line-controls', slider(state, 'p', { label: 'p', min: 0, max: 1, step: 0.05, format: (v) => v.toFixed(2), onChange: () => changed() }));
  add('line-controls', select(state, 'mode', {
    label: 'Distance from a line', options: [{ value: 'absolute', label: 'absolute (Beier-Neely)' }, { value: 'relative', label: 'relative to its length (Fig. 110)' }],
    onChange: () => changed(),
  }));
  add('line-controls', select(state, 'interp', {
    label: 'In-between lines', options: [{ value: 'endpoints', label: 'endpoints' }, { value: 'centerAngleLength', label: 'centre, angle and length' }],
    onChange: () => changed(),
  }));
  const regrid = () => { grids = defaultGrids(); disposeMorph(); changed(); };
  add('mesh-controls', slider(state, 'gc', { label: 'Columns', min: 2, max: 12, step: 1, onChange: regrid }));
  add('mesh-controls', slider(state, 'gr', { label: 'Rows', min: 2, max: 12, step: 1, onChange: regrid }));
  add('image-controls', select(state, 'size', {
    label: 'Working size', options: SIZES.map((s) => ({ value: String(s), label: `${s} x ${s}` })),
    onChange: () => { state.size = Number(state.size); makeImages(); changed(); },
  }));
  add('image-controls', slider(state, 'dur', { label: 'Play / export length (s)', min: 0.5, max: 20, step: 0.5, format: (v) => `${v} s`, onChange: () => changed({ render: false }) }));
  document.getElementById('reset-grid').addEventListener('click', () => {
    grids = { A: regular(state.gc, state.gr), B: regular(state.gc, state.gr) };
    changed();
    undo?.commit();
  });
  document.getElementById('delete-line').addEventListener('click', deleteSelected);
  document.getElementById('clear-lines').addEventListener('click', () => { pairs = []; sel = -1; changed(); undo?.commit(); });
  document.getElementById('default-images').addEventListener('click', () => {
    images.custom.A = images.custom.B = null;
    makeImages();
    changed();
  });
  for (const w of ['A', 'B'])
    document.getElementById(`file${w}`).addEventListener('change', (ev) => {
      const f = ev.target.files?.[0];
      if (f) loadFile(w, f);
    });
  document.getElementById('reset').addEventListener('click', () => {
    state = defaults(SCHEMA);
    pairs = linesFromState(state.L);
    grids = gridsFromState();
    images.custom.A = images.custom.B = null;
    sel = -1;
    for (const c of controls) c.refresh();
    makeImages();
    changed();
    undo?.commit();
  });
  document.getElementById('export-png').addEventListener('click', exportPng);
  document.getElementById('export-webm').addEventListener('click', exportWebm);
  document.getElementById('export-note').textContent = typeof MediaRecorder === 'function'
    ? 'WebM records the result canvas with MediaRecorder while t runs from 0 to 1.'
    : 'This browser has no MediaRecorder: WebM export is not available (PNG works).';
}

function deleteSelected() {
  if (sel < 0 || sel >= pairs.length) return;
  pairs.splice(sel, 1);
  sel = -1;
  changed();
  undo?.commit();
}

async function loadFile(which, file) {
  try {
    const bmp = await createImageBitmap(file);
    images.custom[which] = bmp;
    makeImages();
    changed();
    status.info(`Loaded ${file.name} as image ${which} (scaled to cover ${state.size} x ${state.size}).`);
  } catch (err) {
    status.error(`Could not read ${file.name} as an image: ${describeError(err)}`);
  }
}

function exportPng() {
  views.result.canvas.toBlob((b) => b && download(b, `morph-t${state.t.toFixed(2)}.png`), 'image/png');
}

let recording = false;
async function exportWebm() {
  if (typeof MediaRecorder !== 'function' || recording) return;
  if (!webmType()) return status.warn('This browser cannot record WebM.');
  recording = true;
  setPlaying(false);
  const drawAt = (u) => {
    state.t = u;
    syncTime();
    render();
    return state.size >= POOL_SIZE ? idle() : undefined;  // a pool's frame: drawn when it arrives
  };
  const r = await recordWebm(views.result.canvas, state.dur, drawAt, (u) => status.info(`Recording WebM … ${Math.round(u * 100)} %`));
  recording = false;
  status.clear();
  download(r.blob, 'morph.webm');
  window.__morph.lastExport = { type: r.type, bytes: r.bytes };
}

const timeInput = () => document.getElementById('time');
function syncTime() {
  timeInput().value = state.t;
  document.getElementById('time-out').textContent = `t = ${state.t.toFixed(3)}`;
}

let playStart = 0;
function setPlaying(on) {
  playing = on;
  const b = document.getElementById('play');
  b.textContent = on ? 'Pause' : 'Play';
  b.setAttribute('aria-label', on ? 'Pause' : 'Play');
  if (on) {
    frameLog.clear();
    // Continue the ping-pong from the current t.
    playStart = performance.now() - state.t * state.dur * 1000;
    requestAnimationFrame(tick);
  } else {
    changed({ render: false });
  }
  showFrameTimes();
}
function tick(now) {
  if (!playing) return;
  const period = state.dur * 1000, ph = ((now - playStart) / period) % 2;
  state.t = ph <= 1 ? ph : 2 - ph;
  syncTime();
  render();
  requestAnimationFrame(tick);
}

function changed({ render: doRender = true } = {}) {
  syncLinesToState();
  if (grids) syncGridsToState();
  document.getElementById('sec-lines').hidden = state.m !== 'lines';
  document.getElementById('sec-mesh').hidden = state.m !== 'mesh';
  document.getElementById('about').textContent = ABOUT[state.m];
  document.getElementById('hint').innerHTML = state.m === 'lines'
    ? (touchFirst
      ? 'Tap in <b>A</b> to add a feature line (or turn on <b>Draw</b> and drag one), then its match in <b>B</b> (the dashed hint shows the one waiting). Drag an endpoint or a line to move it; a swipe elsewhere scrolls.'
      : 'Drag in <b>A</b> to draw a feature line, then drag its match in <b>B</b> (the dashed hint shows the one waiting). Drag an endpoint or a line to move it; <kbd>Delete</kbd> removes the selected pair; <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes; <kbd>Space</kbd> plays. Drop image files on A or B.')
    : (touchFirst
      ? 'Drag a grid point in <b>A</b> or <b>B</b> (border points slide along the border); a swipe elsewhere scrolls. Rows must stay left-to-right and columns top-to-bottom.'
      : 'Drag a grid point in <b>A</b> or <b>B</b> (border points slide along the border). Rows must stay left-to-right and columns top-to-bottom. <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes; <kbd>Space</kbd> plays. Drop image files on A or B.');
  document.getElementById('draw-lock').hidden = state.m !== 'lines';
  syncTime();
  drawEditors();
  if (doRender) render();
  if (!playing) url.write(state);
  document.getElementById('live').textContent = `live C++ objects: ${ib ? ib.liveInstances() : 0}`;
}

// ---- undo and the touch draw lock --------------------------------------------------------

// Undo / Redo of the edits: the line pairs (pending halves too) and both grids with their
// size. Ctrl/Cmd+Z, Ctrl+Shift+Z / Ctrl+Y and the buttons beside Play.
function setupUndo() {
  const b = undoButtons();
  document.getElementById('edit-tools').append(b.el);
  undo = undoStack({
    capture: () => ({ pairs, grids, gc: state.gc, gr: state.gr }),
    restore: (snap) => {
      if (snap.gc !== state.gc || snap.gr !== state.gr) disposeMorph();
      pairs = snap.pairs;
      grids = snap.grids;
      state.gc = snap.gc;
      state.gr = snap.gr;
      sel = -1;
      for (const c of controls) c.refresh();
      changed();
    },
    undoButton: b.undo,
    redoButton: b.redo,
  });
}

// ---- start ---------------------------------------------------------------------------------

async function main() {
  setupEditor('editA', 'A');
  setupEditor('editB', 'B');
  for (const id of ['warpA', 'warpB', 'result']) {
    const canvas = document.getElementById(id);
    views[id] = { canvas, ctx: canvas.getContext('2d') };
  }
  try {
    ib = await load();
  } catch (err) {
    status.error(`Could not load the inbetween library: ${describeError(err)}`);
    document.body.dataset.ready = 'error';
    return;
  }
  if (typeof ib.featureMorph !== 'function') {
    status.error('This build of the inbetween package has no morph API yet (rebuild dist/ with npm run build).');
    document.body.dataset.ready = 'error';
    return;
  }
  buildControls();
  makeImages();
  codePanel(() => code(state, { lines: featureLines(), grids: grids && { A: grids.A.map(px), B: grids.B.map(px) } }));
  grids = gridsFromState();
  setupUndo();
  draw = drawLock(document.getElementById('draw-lock'));
  timeInput().addEventListener('input', () => {
    state.t = Number(timeInput().value);
    if (playing) setPlaying(false);
    changed();
  });
  document.getElementById('play').addEventListener('click', () => setPlaying(!playing));
  window.addEventListener('resize', () => drawEditors());
  changed({ render: true });
  document.body.dataset.ready = 'true';
  window.__morphReady = true;
}

window.__morph = {
  get state() { return JSON.parse(JSON.stringify(state)); },
  get model() {
    return { method: state.m, pairs: pairs.length, complete: pairs.filter((p) => p.a && p.b).length, pending: pairs.filter((p) => !(p.a && p.b)).length,
      ms: lastMs, cold: lastCold, error: lastError, size: state.size, grid: grids && { A: grids.A.map((p) => [...p]), B: grids.B.map((p) => [...p]) } };
  },
  get playing() { return playing; },
  // While playing: { frameMs, drawMs (medians of the last 30 frames), fps (frames shown in the
  // last second), frames, threads }.
  get frameStats() { return { ...frameLog.stats(), threads: threadsNow() }; },
  play: () => setPlaying(true),
  pause: () => setPlaying(false),
  // Resolves once the frame at t is drawn (the pool draws it asynchronously).
  setTime(t) { state.t = t; changed(); return idle(); },
  // Page position of a normalized point in editor 'A' or 'B'.
  toScreen(which, [x, y]) {
    const r = document.getElementById(`edit${which}`).getBoundingClientRect();
    return [r.left + x * r.width, r.top + y * r.height];
  },
  pixel(id, x, y) { return Array.from(views[id].ctx.getImageData(x, y, 1, 1).data); },
  bytes: (which) => Array.from(which === 'result' ? buffers.result ?? views.result.ctx.getImageData(0, 0, state.size, state.size).data : images[which].data),
  exportWebm,
  lastExport: null,
  liveInstances: async () => ib.liveInstances() + await morphPool.liveInstances(),
  threads: morphPool.threads,
  flushUrl: () => url.flush(state),
  get undoSize() { return undo ? undo.size : 0; },
  get drawLock() { return draw.on; },
  setDrawLock: (on) => draw.set(on),
};

main();
