// SPDX-License-Identifier: MIT
// speed/editing.js: editing: path points, pins, keys, and scrubbing the plots.
import { insertionIndex } from '../kit/polygon.js';
import { R3, ROUND, WORLD } from '../kit/units.js';
import { app, changed, clock, controls, loop, state, status, url } from './app.js';
import { bezierHandles, keyRows, plotInfo } from './plots.js';
import { MAX_KEYS, MAX_POINTS } from './schema.js';
import { setPlaying, setTime } from './time.js';

// ---- editing: points and pins ---------------------------------------------------------------

export const clampWorld = (p) => [
  ROUND(Math.min(WORLD[2], Math.max(WORLD[0], p[0]))),
  ROUND(Math.min(WORLD[3], Math.max(WORLD[1], p[1]))),
];

export function addHandle(x, y) {
  const w = clampWorld(app.view.toWorld(x, y));
  if (state.src === 'pins') {
    if (state.pins.length >= MAX_POINTS) return null;
    state.pins.push([state.pt, w[0], w[1]]);
    changed();
    return `q${state.pins.length - 1}`;
  }
  if (state.p.length >= MAX_POINTS) {
    status.warn(`At most ${MAX_POINTS} points; delete one first.`);
    return null;
  }
  const pts = state.p;
  const scr = pts.map((p) => app.view.toScreen(p));
  const at = insertionIndex(scr, [x, y], state.closed);
  pts.splice(at, 0, w);
  changed();
  return `p${at}`;
}

export function moveHandle(id, x, y) {
  const i = Number(id.slice(1));
  const w = clampWorld(app.view.toWorld(x, y));
  if (id[0] === 'p' && i < state.p.length) state.p[i] = w;
  else if (id[0] === 'q' && i < state.pins.length) state.pins[i] = [state.pins[i][0], w[0], w[1]];
  else return;
  changed();
}

export function nudgeHandle(id, dx, dy) {
  const i = Number(id.slice(1));
  const list = id[0] === 'p' ? state.p : state.pins;
  if (i >= list.length) return;
  const k = 1 / app.view.scale;
  const step = (v, d) => (d === 0 ? v : ROUND(v + Math.sign(d) * Math.max(0.1, Math.abs(d) * k)));
  if (id[0] === 'p') state.p[i] = clampWorld([step(state.p[i][0], dx), step(state.p[i][1], dy)]);
  else {
    const [t, x, y] = state.pins[i];
    const w = clampWorld([step(x, dx), step(y, dy)]);
    state.pins[i] = [t, w[0], w[1]];
  }
  changed();
}

export function deleteHandle(id) {
  const i = Number(id.slice(1));
  if (id[0] === 'p' && i < state.p.length) state.p.splice(i, 1);
  else if (id[0] === 'q' && i < state.pins.length) state.pins.splice(i, 1);
  else return;
  changed();
}

export function selectHandle(id) {
  if (id && id[0] === 'q') {
    const i = Number(id.slice(1));
    if (i < state.pins.length) {
      state.pt = state.pins[i][0];
      controls.find((c) => c.key === 'pt')?.refresh();
    }
  }
  loop.request();
}

// ---- editing: keys ------------------------------------------------------------------------

export function keyLimits(rows, i) {
  const vel = state.e === 'velocity';
  if (vel && i === 0) return [0, 0];
  if (vel && i === rows.length - 1) return [1, 1];
  const lo = i > 0 ? rows[i - 1][0] + 0.01 : 0;
  const hi = i < rows.length - 1 ? rows[i + 1][0] - 0.01 : 1;
  return [lo, hi];
}

export function clampKeyValue(v) {
  return state.e === 'velocity' ? Math.min(6, Math.max(-3, v)) : Math.min(2, Math.max(-1, v));
}

export function setKeys(rows) {
  if (state.e === 'velocity') state.vk = rows;
  else state.dk = rows;
}

export function addKey(x, y) {
  if (!app.keysInfo) return null;
  const rows = keyRows().map((r) => r.slice());
  if (rows.length >= MAX_KEYS) return null;
  const [t, v] = app.keysInfo.toData(x, y);
  if (!(t > 0 && t < 1)) return null;
  const tt = R3(t);
  if (rows.some((r) => Math.abs(r[0] - tt) < 0.01)) return null;
  let at = rows.findIndex((r) => r[0] > tt);
  if (at < 0) at = rows.length;
  rows.splice(at, 0, [tt, R3(clampKeyValue(v))]);
  setKeys(rows);
  changed();
  return `k${at}`;
}

export function moveKey(id, x, y) {
  if (!app.keysInfo) return;
  const i = Number(id.slice(1));
  const rows = keyRows().map((r) => r.slice());
  if (i >= rows.length) return;
  const [t, v] = app.keysInfo.toData(x, y);
  const [lo, hi] = keyLimits(rows, i);
  rows[i] = [R3(Math.min(hi, Math.max(lo, t))), R3(clampKeyValue(v))];
  setKeys(rows);
  changed();
}

export function nudgeKey(id, dx, dy) {
  const i = Number(id.slice(1));
  const rows = keyRows();
  if (i >= rows.length || !app.keysInfo) return;
  const [x, y] = app.keysInfo.toScreen(rows[i][0], rows[i][1]);
  moveKey(id, x + dx, y + dy);
}

export function deleteKey(id) {
  const i = Number(id.slice(1));
  const rows = keyRows().map((r) => r.slice());
  const vel = state.e === 'velocity';
  if (rows.length <= 2 || i >= rows.length) return;
  if (vel && (i === 0 || i === rows.length - 1)) return;
  rows.splice(i, 1);
  setKeys(rows);
  changed();
}

// ---- plots: scrubbing -----------------------------------------------------------------------

// The cubic-bezier handle (0 or 1) within reach of a press on the s plot, or -1.
function bezierHandleAt(canvas, clientX, clientY, touch) {
  const bz = bezierHandles();
  const info = plotInfo.s;
  if (!bz || !info) return -1;
  const r = canvas.getBoundingClientRect();
  const reach = touch ? 24 : 12;
  let best = -1;
  let bestD = reach;
  bz.forEach((p, i) => {
    const [hx, hy] = info.toScreen(p[0], p[1]);
    const d = Math.hypot(hx - (clientX - r.left), hy - (clientY - r.top));
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  });
  return best;
}

// Dragging a handle sets (x1, y1) or (x2, y2): x is time, kept in [0, 1]; y in [-1, 2].
function moveBezierHandle(canvas, i, ev) {
  const r = canvas.getBoundingClientRect();
  const [x, y] = plotInfo.s.toData(ev.clientX - r.left, ev.clientY - r.top);
  state[i === 0 ? 'x1' : 'x2'] = R3(Math.min(1, Math.max(0, x)));
  state[i === 0 ? 'y1' : 'y2'] = R3(Math.min(2, Math.max(-1, y)));
  for (const c of controls) if (['x1', 'y1', 'x2', 'y2', 'bz'].includes(c.key)) c.refresh();
  changed();
}

// Pointer on a plot: drag to scrub time; on the s plot, a press on a cubic-bezier handle
// drags the handle. Touch: a vertical swipe scrolls the page (touch-action: pan-y), except
// from a handle.
export function scrubbable(canvas, which) {
  let active = null;
  let resume = false;
  let handle = -1;
  canvas.style.touchAction = 'pan-y pinch-zoom';
  const toT = (ev) => {
    const info = plotInfo[which];
    const r = canvas.getBoundingClientRect();
    if (!info) return state.t;
    return info.toData(ev.clientX - r.left, ev.clientY - r.top)[0];
  };
  canvas.addEventListener('touchstart', (ev) => {
    const t = ev.touches[0];
    if (which === 's' && ev.touches.length === 1 && bezierHandleAt(canvas, t.clientX, t.clientY, true) >= 0) ev.preventDefault();
  }, { passive: false });
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.button !== undefined && ev.button !== 0) return;
    ev.preventDefault();
    handle = which === 's' ? bezierHandleAt(canvas, ev.clientX, ev.clientY, ev.pointerType === 'touch') : -1;
    if (handle >= 0) {
      active = ev.pointerId;
      app.plotDrag = true;
      try {
        canvas.setPointerCapture(ev.pointerId);
      } catch {
        /* synthetic events */
      }
      return;
    }
    active = ev.pointerId;
    resume = clock.playing;
    setPlaying(false);
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events */
    }
    setTime(toT(ev));
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (ev.pointerId !== active) return;
    ev.preventDefault();
    if (handle >= 0) moveBezierHandle(canvas, handle, ev);
    else setTime(toT(ev));
  });
  const end = (ev) => {
    if (ev.pointerId !== active) return;
    active = null;
    if (handle >= 0) {
      handle = -1;
      app.plotDrag = false;
      url.flush(state);
      app.undo?.commit();
      return;
    }
    state.t = R3(state.t);
    url.write(state);
    if (resume) setPlaying(true);
    else setTime(state.t);
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}
