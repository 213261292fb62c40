// SPDX-License-Identifier: MIT
// deform2d.js: the Deform 2D demo (method text Figs. 84-89, EQ 65).
//
// A figure (strokes in a 160 x 100 world, y down) is deformed two ways with the package:
// - grid: `ib.gridDeformer({ origin, size, cells })` over a rectangle around the figure; the
//   figure's points are embedded once (`embed`), the grid's vertices are dragged
//   (`setVertex`) and the figure follows by bilinear interpolation in its cell (EQ 65);
// - polyline: `ib.polylineDeformer(rest)` for a polyline drawn through the figure; the
//   regions of its segments (bisectors at interior vertices, perpendiculars at the ends,
//   Fig. 87-88) are drawn faintly, the figure's points are embedded once and rebuilt against
//   the dragged copy of the polyline (`deformed(newPolyline)`, Fig. 89).
// The user can draw a new figure with the mouse (or a finger). All state is in the URL.
import { load } from 'inbetween';
import { setupCanvas, fitView } from './kit/canvas.js';
import { dragHandles } from './kit/handles.js';
import { insertionIndex } from './kit/polygon.js';
import { slider, select, toggle, button } from './kit/controls.js';
import { field } from './kit/urlstate.js';
import { describeError } from './kit/status.js';
import { boot } from './kit/boot.js';
import { createPage } from './kit/page.js';
import { WORLD, ROUND } from './kit/units.js';
import { codePanel } from './kit/code.js';
import { code } from './deform2d/code.js';

// ---- constants ----------------------------------------------------------------------

const STEP = 1;                 // resampling step of the strokes (world units)
const MAX_STROKES = 24;
const MAX_STROKE_POINTS = 240;
const MAX_POLY = 12;
const GRID_ORIGIN = [44, 8];    // the rest grid's rectangle
const GRID_SIZE = [72, 84];

function circle(cx, cy, r, n) {
  return Array.from({ length: n + 1 }, (_, i) => {
    const a = (2 * Math.PI * i) / n;
    return [ROUND(cx + r * Math.cos(a)), ROUND(cy + r * Math.sin(a))];
  });
}

// A small character: head, smile, eyes, body, arms and legs.
const DEFAULT_FIGURE = [
  circle(80, 22, 9, 24),
  [[75.5, 24.5], [78, 26.5], [80, 27], [82, 26.5], [84.5, 24.5]],
  [[76.5, 19], [77.5, 19]],
  [[82.5, 19], [83.5, 19]],
  [[80, 31], [80, 62]],
  [[60, 52], [68, 42], [80, 38], [92, 42], [100, 52]],
  [[66, 88], [73, 75], [80, 62], [87, 75], [94, 88]],
  [[70, 55], [90, 55]],
];
const DEFAULT_GRID_MOVES = [[2, 1, 72, 30], [2, 2, 91, 50], [2, 3, 75, 71]];
const DEFAULT_REST = [[78, 10], [81, 36], [80, 62], [77, 90]];
const DEFAULT_DEFORMED = [[78, 10], [88, 35], [80, 62], [62, 85]];

// Strokes as "x,y;x,y|x,y;...": every stroke at least 2 points, numbers in range.
function strokesField(def) {
  const pts = field.points([], { minCount: 2, maxCount: MAX_STROKE_POINTS, lo: -1000, hi: 1000, digits: 1 });
  return {
    def,
    parse(s) {
      if (s === '') return [];
      const parts = s.split('|');
      if (parts.length > MAX_STROKES) return undefined;
      const out = [];
      for (const p of parts) {
        const v = pts.parse(p);
        if (v === undefined) return undefined;
        out.push(v);
      }
      return out;
    },
    format: (strokes) => strokes.map((st) => pts.format(st)).join('|'),
  };
}

const SCHEMA = {
  m: field.choice('grid', ['grid', 'polyline']),
  fig: strokesField(DEFAULT_FIGURE),
  nx: field.number(4, { min: 1, max: 12, integer: true }),
  ny: field.number(4, { min: 1, max: 12, integer: true }),
  gv: field.tuples(DEFAULT_GRID_MOVES, { arity: 4, maxCount: 169, ranges: [[0, 12], [0, 12], [-1000, 1000], [-1000, 1000]], digits: 1,
    check: (rows) => rows.every((r) => Number.isInteger(r[0]) && Number.isInteger(r[1])) }),
  out: field.choice('keep', ['keep', 'extrapolate']),
  rg: field.boolean(true),
  pl: field.points(DEFAULT_REST, { minCount: 2, maxCount: MAX_POLY, lo: -1000, hi: 1000, digits: 1 }),
  pd: field.points(DEFAULT_DEFORMED, { minCount: 2, maxCount: MAX_POLY, lo: -1000, hi: 1000, digits: 1 }),
  edit: field.boolean(false),
  reg: field.boolean(true),
  ghost: field.boolean(true),
};

// ---- state --------------------------------------------------------------------------

const page = createPage({ schema: SCHEMA, hook: '__deform2dReady', name: '__deform2d' });
const { state, url, status } = page;
if (state.pd.length !== state.pl.length) state.pd = state.pl.map((p) => [...p]);

let ib = null;
let stage = null;
let handles = null;
let view = fitView(WORLD, 800, 500);
let grid = null;        // GridDeformer
let poly = null;        // PolylineDeformer of the rest polyline
let drawing = false;    // draw-a-figure mode
let stroke = null;      // the stroke being drawn
const controls = [];
let model = { count: 0, rest: new Float64Array(0), deformed: new Float64Array(0), starts: [], segment: null,
  restBoundaries: null, newBoundaries: null, error: null };

// ---- figure -------------------------------------------------------------------------

// Strokes resampled every STEP units: one flat array and the first point of each stroke.
function resample(strokes) {
  const flat = [];
  const starts = [];
  for (const st of strokes) {
    starts.push(flat.length / 2);
    for (let i = 0; i < st.length; i++) {
      const [x, y] = st[i];
      if (i > 0) {
        const [px, py] = st[i - 1];
        const n = Math.max(1, Math.ceil(Math.hypot(x - px, y - py) / STEP));
        for (let k = 1; k < n; k++) flat.push(px + ((x - px) * k) / n, py + ((y - py) * k) / n);
      }
      flat.push(x, y);
    }
  }
  starts.push(flat.length / 2);
  return { rest: new Float64Array(flat), starts };
}

// ---- library objects ----------------------------------------------------------------

function disposeAll() {
  grid?.dispose();
  poly?.dispose();
  grid = null;
  poly = null;
}

// Rebuilds the deformer for the mode and the figure's embedding; then computes the images.
function rebuild() {
  disposeAll();
  const { rest, starts } = resample(state.fig);
  model = { ...model, rest, starts, count: rest.length / 2, segment: null, restBoundaries: null, newBoundaries: null, error: null };
  if (!ib) return;
  try {
    if (state.m === 'grid') {
      grid = ib.gridDeformer({ origin: GRID_ORIGIN, size: GRID_SIZE, cells: [state.nx, state.ny], outside: state.out });
      for (const [i, j, x, y] of state.gv) if (i <= state.nx && j <= state.ny) grid.setVertex(i, j, [x, y]);
      grid.embed(rest);
    } else {
      poly = ib.polylineDeformer(state.pl);
      poly.embed(rest);
      model.restBoundaries = poly.boundaries();
      model.segment = rest.length ? poly.regions(rest).segment : new Int32Array(0);
    }
  } catch (err) {
    model.error = err;
  }
  update();
}

// The figure's image under the current grid / deformed polyline (cheap: embedded once).
function update() {
  model.deformed = model.rest;
  model.newBoundaries = null;
  if (model.error) {
    status.error(model.error);
    return;
  }
  try {
    if (state.m === 'grid' && grid) {
      model.deformed = grid.deformed();
    } else if (poly) {
      const pd = state.edit ? state.pl : state.pd;
      model.deformed = poly.deformed(pd);
      // The deformed polyline's own regions, for drawing (also checks it: a doubled-back
      // vertex has no bisector).
      const d = ib.polylineDeformer(pd);
      model.newBoundaries = d.boundaries();
      d.dispose();
    }
    status.clear();
  } catch (err) {
    status.error(err);
  }
}

// ---- drawing ------------------------------------------------------------------------

const INK = '#1d2430';
const FAINT = '#c9cdd4';
const ACCENT = '#2b6f75';
const WARM = '#b8612c';
const REGION_COLOURS = ['#2b6f75', '#6a4c93', '#2f7d32', '#1f5fa8', '#a33b5c', '#6b6400'];  // not the polyline's orange

function line(ctx, pts, close = false) {
  ctx.beginPath();
  pts.forEach((p, i) => {
    const [x, y] = view.toScreen(p);
    if (i === 0) ctx.moveTo(x, y);
    else ctx.lineTo(x, y);
  });
  if (close) ctx.closePath();
  ctx.stroke();
}

function drawFigure(ctx, flat, colourOf) {
  const { starts } = model;
  for (let s = 0; s + 1 < starts.length; s++) {
    const a = starts[s], b = starts[s + 1];
    if (b - a < 2) continue;
    if (!colourOf) {
      ctx.beginPath();
      for (let k = a; k < b; k++) {
        const [x, y] = view.toScreen([flat[2 * k], flat[2 * k + 1]]);
        if (k === a) ctx.moveTo(x, y);
        else ctx.lineTo(x, y);
      }
      ctx.stroke();
      continue;
    }
    for (let k = a; k + 1 < b; k++) {
      ctx.strokeStyle = colourOf(k);
      ctx.beginPath();
      ctx.moveTo(...view.toScreen([flat[2 * k], flat[2 * k + 1]]));
      ctx.lineTo(...view.toScreen([flat[2 * k + 2], flat[2 * k + 3]]));
      ctx.stroke();
    }
  }
}

function gridVertex(i, j) {
  return grid ? grid.vertex(i, j) : [GRID_ORIGIN[0] + (GRID_SIZE[0] * i) / state.nx, GRID_ORIGIN[1] + (GRID_SIZE[1] * j) / state.ny];
}

function drawGrid(ctx) {
  const { nx, ny } = state;
  // Rest grid, faint and dashed.
  ctx.strokeStyle = FAINT;
  ctx.lineWidth = 1;
  ctx.setLineDash([3, 4]);
  for (let i = 0; i <= nx; i++) line(ctx, [[GRID_ORIGIN[0] + (GRID_SIZE[0] * i) / nx, GRID_ORIGIN[1]], [GRID_ORIGIN[0] + (GRID_SIZE[0] * i) / nx, GRID_ORIGIN[1] + GRID_SIZE[1]]]);
  for (let j = 0; j <= ny; j++) line(ctx, [[GRID_ORIGIN[0], GRID_ORIGIN[1] + (GRID_SIZE[1] * j) / ny], [GRID_ORIGIN[0] + GRID_SIZE[0], GRID_ORIGIN[1] + (GRID_SIZE[1] * j) / ny]]);
  ctx.setLineDash([]);
  if (!grid || drawing) return;
  // The deformed grid: each cell edge stays straight under the bilinear map.
  ctx.strokeStyle = ACCENT;
  ctx.globalAlpha = 0.55;
  ctx.lineWidth = 1.25;
  for (let j = 0; j <= ny; j++) line(ctx, Array.from({ length: nx + 1 }, (_, i) => grid.vertex(i, j)));
  for (let i = 0; i <= nx; i++) line(ctx, Array.from({ length: ny + 1 }, (_, j) => grid.vertex(i, j)));
  ctx.globalAlpha = 1;
}

function drawBoundaries(ctx, pts, dirs, colour) {
  if (!dirs) return;
  const reach = 48;
  ctx.strokeStyle = colour;
  ctx.globalAlpha = 0.45;
  ctx.lineWidth = 1;
  ctx.setLineDash([2, 5]);
  pts.forEach((p, k) => {
    const dx = dirs[2 * k], dy = dirs[2 * k + 1];
    line(ctx, [[p[0] - reach * dx, p[1] - reach * dy], [p[0] + reach * dx, p[1] + reach * dy]]);
  });
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
}

function drawHandles(ctx) {
  const sel = handles?.selected;
  const hov = handles?.hovered;
  for (const h of handleList()) {
    const on = h.id === sel || h.id === hov;
    ctx.beginPath();
    ctx.arc(h.x, h.y, on ? 7 : 5.5, 0, 2 * Math.PI);
    ctx.fillStyle = h.id === sel ? h.colour : '#ffffff';
    ctx.strokeStyle = h.colour;
    ctx.lineWidth = 2;
    ctx.fill();
    ctx.stroke();
  }
}

function drawStage(ctx, { width, height }) {
  view = fitView(WORLD, width, height, 14);
  const polyMode = state.m === 'polyline';
  if (state.m === 'grid') drawGrid(ctx);
  if (polyMode && !drawing) {
    const pd = state.edit ? state.pl : state.pd;
    if (state.rg) {
      drawBoundaries(ctx, state.pl, model.restBoundaries, '#8b94a3');
      if (!state.edit) drawBoundaries(ctx, pd, model.newBoundaries, WARM);
    }
    ctx.strokeStyle = '#98a2b0';
    ctx.lineWidth = 1.5;
    ctx.setLineDash([6, 4]);
    line(ctx, state.pl);
    ctx.setLineDash([]);
    if (!state.edit) {
      ctx.strokeStyle = WARM;
      ctx.lineWidth = 2;
      line(ctx, pd);
    }
  }
  ctx.lineCap = 'round';
  ctx.lineJoin = 'round';
  // The rest figure as a ghost (when deformed), then the deformed figure.
  const showDeformed = !drawing && model.deformed !== model.rest;
  if (state.ghost && showDeformed) {
    ctx.strokeStyle = '#d8dbe0';
    ctx.lineWidth = 1.5;
    drawFigure(ctx, model.rest);
  }
  ctx.lineWidth = 2.75;
  ctx.strokeStyle = INK;
  const seg = model.segment;
  const colourOf = polyMode && state.reg && seg && seg.length === model.count && !drawing
    ? (k) => REGION_COLOURS[seg[k] % REGION_COLOURS.length] : null;
  drawFigure(ctx, drawing ? model.rest : model.deformed, colourOf);
  if (stroke) {
    ctx.strokeStyle = WARM;
    line(ctx, stroke);
  }
  if (!drawing) drawHandles(ctx);
  if (drawing) {
    ctx.fillStyle = WARM;
    ctx.font = '13px system-ui, sans-serif';
    ctx.fillText('Drawing: drag to add a stroke (the rest figure is shown)', 12, 20);
  }
}

// ---- handles --------------------------------------------------------------------------

function handleList() {
  if (!ib || drawing) return [];
  const out = [];
  if (state.m === 'grid') {
    for (let j = 0; j <= state.ny; j++)
      for (let i = 0; i <= state.nx; i++) {
        const [x, y] = view.toScreen(gridVertex(i, j));
        out.push({ id: `g:${i}:${j}`, x, y, colour: ACCENT });
      }
  } else {
    const list = state.edit ? state.pl : state.pd;
    list.forEach((p, k) => {
      const [x, y] = view.toScreen(p);
      out.push({ id: `${state.edit ? 'r' : 'p'}:${k}`, x, y, colour: state.edit ? '#5f6b7a' : WARM });
    });
  }
  return out;
}

function setGridMove(i, j, p) {
  const rest = [GRID_ORIGIN[0] + (GRID_SIZE[0] * i) / state.nx, GRID_ORIGIN[1] + (GRID_SIZE[1] * j) / state.ny];
  const q = [ROUND(p[0]), ROUND(p[1])];
  state.gv = state.gv.filter((r) => !(r[0] === i && r[1] === j));
  if (Math.abs(q[0] - rest[0]) > 1e-9 || Math.abs(q[1] - rest[1]) > 1e-9) state.gv.push([i, j, q[0], q[1]]);
  grid?.setVertex(i, j, q);
}

function moveHandle(id, x, y) {
  const p = view.toWorld(x, y);
  const [kind, a, b] = id.split(':');
  if (kind === 'g') {
    setGridMove(Number(a), Number(b), p);
    changed({ rebuild: false });
  } else if (kind === 'p') {
    state.pd[Number(a)] = [ROUND(p[0]), ROUND(p[1])];
    changed({ rebuild: false });
  } else {
    state.pl[Number(a)] = [ROUND(p[0]), ROUND(p[1])];
    state.pd = state.pl.map((q) => [...q]);  // editing the rest polyline resets the deformation
    changed();
  }
}

function nudge(id, dx, dy) {
  const h = handleList().find((q) => q.id === id);
  if (h) moveHandle(id, h.x + dx, h.y + dy);
}

function addHandle(x, y) {
  if (drawing || state.m !== 'polyline' || !state.edit || state.pl.length >= MAX_POLY) return null;
  const screen = state.pl.map((p) => view.toScreen(p));
  const at = insertionIndex(screen, [x, y], false);
  const p = view.toWorld(x, y).map(ROUND);
  state.pl.splice(at, 0, p);
  state.pd = state.pl.map((q) => [...q]);
  changed();
  return `r:${at}`;
}

function removeHandle(id) {
  const [kind, a] = id.split(':');
  if (kind === 'g') {
    const [, i, j] = id.split(':').map(Number);
    state.gv = state.gv.filter((r) => !(r[0] === i && r[1] === j));
    changed();
  } else if (kind === 'r' && state.pl.length > 2) {
    state.pl.splice(Number(a), 1);
    state.pd = state.pl.map((q) => [...q]);
    changed();
  } else if (kind === 'p') {
    state.pd[Number(a)] = [...state.pl[Number(a)]];  // Delete puts a vertex back at rest
    changed({ rebuild: false });
  }
}

// ---- freehand drawing -----------------------------------------------------------------

function installDrawing(canvas) {
  const local = (ev) => {
    const r = canvas.getBoundingClientRect();
    return view.toWorld(ev.clientX - r.left, ev.clientY - r.top).map(ROUND);
  };
  let pointer = null;
  canvas.addEventListener('pointerdown', (ev) => {
    if (!drawing || pointer !== null || (ev.button !== undefined && ev.button !== 0)) return;
    ev.preventDefault();
    pointer = ev.pointerId;
    try { canvas.setPointerCapture(ev.pointerId); } catch { /* synthetic event */ }
    stroke = [local(ev)];
    stage.redraw();
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (ev.pointerId !== pointer || !stroke) return;
    ev.preventDefault();
    const p = local(ev);
    const last = stroke[stroke.length - 1];
    if (Math.hypot(p[0] - last[0], p[1] - last[1]) >= 1.5 && stroke.length < MAX_STROKE_POINTS) stroke.push(p);
    stage.redraw();
  });
  const end = (ev) => {
    if (ev.pointerId !== pointer) return;
    pointer = null;
    if (stroke && stroke.length >= 2 && state.fig.length < MAX_STROKES) {
      state.fig = [...state.fig, stroke];
      stroke = null;
      changed();
    } else {
      stroke = null;
      stage.redraw();
    }
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

// ---- panel ----------------------------------------------------------------------------

const ABOUT = {
  grid: 'The figure\'s points are embedded in the rest grid (dashed) by their cell and (u, v) ' +
    'in it; drag the grid\'s vertices and each point is the bilinear blend of its cell\'s four ' +
    'moved corners (EQ 65). Points outside the grid are kept in place, or follow the border ' +
    'cell\'s map (extrapolate). Delete puts the selected vertex back.',
  polyline: 'Each point is mapped to the region of one segment of the rest polyline (dashed), ' +
    'bounded by the angle bisectors at interior vertices and the perpendiculars at the ends ' +
    '(Fig. 87-88, drawn faintly): it keeps its offset from the segment and its fraction ' +
    'between the region\'s two boundaries, and is rebuilt against the dragged polyline (Fig. 89). ' +
    'Colours show each point\'s segment. Edit the rest polyline to move, add (click near it) or ' +
    'Delete its vertices; that resets the deformation.',
};

function modeChips() {
  const box = document.getElementById('mode-chips');
  box.replaceChildren();
  for (const [m, label] of [['grid', 'Grid (EQ 65)'], ['polyline', 'Polyline (Figs. 87-89)']]) {
    const b = button(label, () => {
      state.m = m;
      handles?.select(null);
      changed();
    });
    b.dataset.mode = m;
    b.setAttribute('aria-pressed', String(state.m === m));
    box.append(b);
  }
}

function buildControls() {
  const box = document.getElementById('mode-controls');
  const onChange = (key) => changed({ rebuild: key !== 'rg' && key !== 'reg' && key !== 'ghost' });
  const add = (c, modes) => {
    c.modes = modes;
    controls.push(c);
    box.append(c.el);
  };
  add(slider(state, 'nx', { label: 'Cells across', min: 1, max: 12, step: 1, onChange: () => { state.gv = state.gv.filter((r) => r[0] <= state.nx); onChange('nx'); } }), ['grid']);
  add(slider(state, 'ny', { label: 'Cells down', min: 1, max: 12, step: 1, onChange: () => { state.gv = state.gv.filter((r) => r[1] <= state.ny); onChange('ny'); } }), ['grid']);
  add(select(state, 'out', { label: 'Points outside the grid', options: [{ value: 'keep', label: 'keep in place' }, { value: 'extrapolate', label: 'extrapolate the border cell' }], onChange }), ['grid']);
  add(toggle(state, 'edit', { label: 'Edit the rest polyline', onChange: () => { state.pd = state.pl.map((q) => [...q]); handles?.select(null); changed({ rebuild: false }); } }), ['polyline']);
  add(toggle(state, 'rg', { label: 'Show the regions (bisectors, end perpendiculars)', onChange }), ['polyline']);
  add(toggle(state, 'reg', { label: 'Colour points by segment', onChange }), ['polyline']);
  add(toggle(state, 'ghost', { label: 'Show the rest figure', onChange }), ['grid', 'polyline']);
  const row = document.createElement('div');
  row.className = 'row';
  row.append(button('Reset deformation', () => {
    if (state.m === 'grid') state.gv = [];
    else state.pd = state.pl.map((q) => [...q]);
    changed();
  }, { className: 'reset-deformation' }));
  box.append(row);

  const fb = document.getElementById('figure-buttons');
  const drawBtn = button('Draw strokes', () => setDrawing(!drawing), { className: 'draw' });
  drawBtn.id = 'draw';
  fb.append(
    drawBtn,
    button('Clear figure', () => { state.fig = []; changed(); }, { className: 'clear' }),
    button('Default figure', () => { state.fig = page.defaults().fig; changed(); }, { className: 'default-figure' }),
  );
}

function setDrawing(on) {
  drawing = on;
  stroke = null;
  const b = document.getElementById('draw');
  b.textContent = on ? 'Done drawing' : 'Draw strokes';
  b.classList.toggle('primary', on);
  document.getElementById('stage').classList.toggle('drawing', on);
  handles?.select(null);
  renderPanel();
  stage.redraw();
}

function renderPanel() {
  for (const b of document.querySelectorAll('#mode-chips button')) b.setAttribute('aria-pressed', String(b.dataset.mode === state.m));
  for (const c of controls) {
    c.refresh();
    c.show(c.modes.includes(state.m));
  }
  document.getElementById('mode-about').textContent = ABOUT[state.m];
  page.hint(document.getElementById('hint'), drawing
    ? { keys: 'Drag on the canvas to draw a stroke; press <em>Done drawing</em> to deform the figure again.' }
    : state.m === 'grid'
      ? { keys: 'Drag a grid vertex (mouse, pen or touch); with the canvas focused <kbd>←</kbd><kbd>→</kbd><kbd>↑</kbd><kbd>↓</kbd> nudge the selected one, <kbd>[</kbd> <kbd>]</kbd> cycle, <kbd>Delete</kbd> puts it back, <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes.',
        touch: 'Drag a grid vertex with your finger; a swipe elsewhere scrolls the page. Undo takes an edit back.' }
      : state.edit
        ? { keys: 'Drag the rest polyline\'s vertices, click near it to add one, <kbd>Delete</kbd> removes the selected one, <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes.',
          touch: 'Drag the rest polyline\'s vertices, tap near it to add one; a swipe elsewhere scrolls the page.' }
        : { keys: 'Drag the orange polyline\'s vertices: the figure follows. <kbd>Delete</kbd> puts the selected vertex back at rest, <kbd>Ctrl</kbd>+<kbd>Z</kbd> undoes.',
          touch: 'Drag the orange polyline\'s vertices with your finger: the figure follows. A swipe elsewhere scrolls the page.' });
  const stats = [
    ['figure points', String(model.count)],
    ['strokes', String(state.fig.length)],
    state.m === 'grid' ? ['grid vertices', `${(state.nx + 1) * (state.ny + 1)} (${state.gv.length} moved)`] : ['polyline', `${state.pl.length} vertices`],
  ];
  if (state.m === 'polyline' && model.segment) {
    const counts = new Array(Math.max(1, state.pl.length - 1)).fill(0);
    for (const s of model.segment) counts[s]++;
    stats.push(['points per segment', counts.join(' / ')]);
  }
  const dl = document.getElementById('stats');
  dl.replaceChildren();
  for (const [k, v] of stats) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dl.append(dt, dd);
  }
  document.getElementById('live').textContent = ib ? `live C++ objects: ${ib.liveInstances()}` : '';
}

function renderLegend() {
  document.getElementById('legend').innerHTML =
    `<span class="item"><span class="swatch" style="background:${INK}"></span>deformed figure</span>` +
    '<span class="item"><span class="swatch" style="background:#d8dbe0"></span>rest figure</span>' +
    `<span class="item"><span class="swatch ring" style="color:${ACCENT}"></span>grid vertex</span>` +
    `<span class="item"><span class="swatch ring" style="color:${WARM}"></span>polyline vertex</span>`;
}

// ---- change pipeline --------------------------------------------------------------------

function changed({ rebuild: full = true, writeUrl = true } = {}) {
  if (full) rebuild();
  else update();
  renderPanel();
  stage?.redraw();
  if (writeUrl) url.write(state);
  if (!handles?.dragging) undo?.commit();
  if (ib) page.ready();
}

// The edited data (what Undo restores); view toggles are not part of it.
const EDITED = ['m', 'fig', 'nx', 'ny', 'gv', 'out', 'pl', 'pd', 'edit'];
let undo = null;

function restore(snapshot) {
  Object.assign(state, snapshot);
  handles?.select(null);
  for (const c of controls) c.refresh();
  changed();
}

function reset() {
  page.resetState();
  if (drawing) setDrawing(false);
  handles?.select(null);
  changed({ writeUrl: false });
}

async function main() {
  renderLegend();
  modeChips();
  buildControls();
  document.getElementById('reset').addEventListener('click', reset);
  const canvas = document.getElementById('stage');
  stage = setupCanvas(canvas, drawStage);
  view = fitView(WORLD, stage.width, stage.height, 14);
  const booted = await boot({ status, load });
  if (!booted) return;
  ib = booted.ib;
  installDrawing(canvas);
  handles = dragHandles(canvas, {
    handles: handleList,
    onAdd: addHandle,
    onMove: moveHandle,
    onNudge: nudge,
    onDelete: removeHandle,
    onSelect: () => stage.redraw(),
    onHover: () => stage.redraw(),
    onDragEnd: () => {
      url.flush(state);
      undo.commit();
    },
    touchEditsAll: () => drawing,
  });
  undo = page.undo({
    capture: () => Object.fromEntries(EDITED.map((k) => [k, state[k]])),
    restore,
    into: document.getElementById('undo-row'),
  });
  page.expose({
    get model() {
      return { count: model.count, deformed: Array.from(model.deformed), segment: model.segment ? Array.from(model.segment) : null, error: model.error ? describeError(model.error) : null };
    },
    get drawing() { return drawing; },
    setDrawing,
    // CSS pixels inside the canvas of a world point; of a handle ('g:i:j', 'p:k', 'r:k').
    toScreen: (p) => view.toScreen(p),
    handleScreen: (id) => {
      const h = handleList().find((q) => q.id === id);
      return h ? [h.x, h.y] : null;
    },
    liveInstances: () => ib.liveInstances(),
    get undoSize() { return undo.size; },
  });
  page.onDispose(disposeAll);
  codePanel(() => code(state, { step: STEP, origin: GRID_ORIGIN, size: GRID_SIZE }));
  changed({ writeUrl: false });
}

main();
