// SPDX-License-Identifier: MIT
// speed/editing.js: editing: path points, pins, keys, and scrubbing the plots.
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

// The path canvas's lists: the editor's points, or the position-time pins (t, x, y) placed
// at the Pin time slider's t.
export function pathLists() {
  return [
    {
      prefix: 'p',
      points: () => state.p,
      active: () => state.src !== 'pins',
      closed: () => state.closed,
      clamp: clampWorld,
      max: MAX_POINTS,
      onFull: () => status.warn(`At most ${MAX_POINTS} points; delete one first.`),
    },
    {
      prefix: 'q',
      points: () => state.pins,
      active: () => state.src === 'pins',
      insert: 'end',
      get: (row) => [row[1], row[2]],
      set: (row, p) => [row[0], p[0], p[1]],
      newRow: (p) => [state.pt, p[0], p[1]],
      clamp: clampWorld,
      max: MAX_POINTS,
    },
  ];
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

// The key editor's view: (t, value) of the plot drawn last.
export function keysView() {
  const info = app.keysInfo;
  if (!info) return null;
  return { toScreen: ([t, v]) => info.toScreen(t, v), toWorld: (x, y) => info.toData(x, y) };
}

// A new key goes where its t sorts, strictly inside (0, 1) and 0.01 from every other key.
function keyInsertion(rows, [t]) {
  if (!(t > 0 && t < 1)) return null;
  const tt = R3(t);
  if (rows.some((r) => Math.abs(r[0] - tt) < 0.01)) return null;
  const at = rows.findIndex((r) => r[0] > tt);
  return at < 0 ? rows.length : at;
}

// The key editor's list: distance keys (t, s) or velocity keys (t, v) whose end keys stay at
// t = 0 and 1 and are never deleted; at least two keys.
export function keyLists() {
  return [{
    prefix: 'k',
    points: keyRows,
    insert: keyInsertion,
    max: MAX_KEYS,
    minStep: 0.001,
    clamp: ([t, v], i, rows) => {
      const [lo, hi] = keyLimits(rows, i);
      return [R3(Math.min(hi, Math.max(lo, t))), R3(clampKeyValue(v))];
    },
    remove: (rows, i) => {
      if (rows.length <= 2) return false;
      if (state.e === 'velocity' && (i === 0 || i === rows.length - 1)) return false;
      rows.splice(i, 1);
      return true;
    },
  }];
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
