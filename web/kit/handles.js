// SPDX-License-Identifier: MIT
// kit/handles.js: draggable points on a canvas, for mouse, pen and touch (pointer events).
//
// dragHandles(canvas, options) listens on the canvas and reports through callbacks; the
// caller owns the points and draws them.
//   handles()             -> [{ id, x, y }] in CSS pixels, topmost last
//   onAdd(x, y)           -> id of a new handle (or null): a press on empty canvas; the new
//                            handle is dragged at once
//   onMove(id, x, y)      drag to (x, y) (CSS pixels; the grab offset is kept)
//   onNudge(id, dx, dy)   arrow keys on the selected handle (1 px, Shift: 10 px)
//   onDelete(id)          Delete / Backspace on the selected handle
//   onSelect(id | null), onHover(id | null), onDragEnd(id)
// Hit radius: hitRadius CSS px (default 24) for mouse/pen, at least 32 for touch.
// Keys (canvas must be focused; it gets tabindex=0): arrows nudge, Delete removes,
// [ and ] select the previous / next handle, Escape clears the selection.
//
// Touch: a one-finger swipe that starts away from every handle scrolls the page (the canvas
// has touch-action: pan-y pinch-zoom), so reading a page on a phone never edits it. Edits
// are explicit: a touch that starts on a handle drags it (its touchstart is cancelled, so
// the page does not scroll), and a tap (press and release within 10 px, no scroll) on empty
// canvas adds a point. touchEditsAll() -> true (optional) makes every one-finger touch an
// edit, for a mode the user switched on (drawing).
//
// touchGate(canvas, { hits, editsAll }) is the touch rule alone, for a canvas with its own
// pointer handling.

const TAP_SLOP = 10;  // CSS px a touch may move and still be a tap

export function dragHandles(canvas, options) {
  // The shared state of the listeners below: the options (with defaults), the selected and
  // hovered handle ids, the drag under way ({ id, pointerId, dx, dy }) and a touch on empty
  // canvas that may become a tap ({ pointerId, x, y }).
  const s = { canvas, o: withDefaults(options), selected: null, hovered: null, drag: null, tap: null };
  if (!canvas.hasAttribute('tabindex')) canvas.tabIndex = 0;
  const gate = touchGate(canvas, {
    editsAll: () => s.o.touchEditsAll(),
    hits: (x, y) => !!hit(s, x, y, Math.max(32, s.o.hitRadius)),
  });
  const listeners = [
    ['pointerdown', (ev) => press(s, ev)],
    ['pointermove', (ev) => move(s, ev)],
    ['pointerup', (ev) => release(s, ev)],
    ['pointercancel', (ev) => release(s, ev)],
    ['pointerleave', () => leave(s)],
    ['keydown', (ev) => key(s, ev)],
  ];
  for (const [type, fn, opts] of listeners) canvas.addEventListener(type, fn, opts);
  return {
    get selected() { return s.selected; },
    get hovered() { return s.hovered; },
    get dragging() { return s.drag ? s.drag.id : null; },
    select: (id) => select(s, id),
    destroy() {
      gate.destroy();
      for (const [type, fn] of listeners) canvas.removeEventListener(type, fn);
    },
  };
}

function withDefaults(options) {
  const {
    handles,
    onAdd = () => null,
    onMove = () => {},
    onNudge = () => {},
    onDelete = () => {},
    onSelect = () => {},
    onHover = () => {},
    onDragEnd = () => {},
    hitRadius = 24,
    touchEditsAll = () => false,
  } = options;
  return { handles, onAdd, onMove, onNudge, onDelete, onSelect, onHover, onDragEnd, hitRadius, touchEditsAll };
}

function local(canvas, ev) {
  const r = canvas.getBoundingClientRect();
  return [ev.clientX - r.left, ev.clientY - r.top];
}

// The handle nearest to (x, y) within radius, or null.
function hit(s, x, y, radius) {
  let best = null;
  let bestD = radius;
  const list = s.o.handles();
  // Topmost last: iterate backwards so that ties go to the top one.
  for (let i = list.length - 1; i >= 0; i--) {
    const h = list[i];
    const d = Math.hypot(h.x - x, h.y - y);
    if (d < bestD) {
      bestD = d;
      best = h;
    }
  }
  return best;
}

function select(s, id) {
  if (s.selected === id) return;
  s.selected = id;
  s.o.onSelect(id);
}

function setHover(s, id) {
  if (s.hovered === id) return;
  s.hovered = id;
  s.o.onHover(id);
}

// touchGate(canvas, { hits(x, y) -> bool, editsAll() -> bool }): the touch rule of an editor
// canvas that does its own pointer handling. A one-finger swipe scrolls the page (touch-action
// pan-y pinch-zoom) unless it starts where hits(x, y) (CSS px inside the canvas) says there is
// something to drag, or editsAll() (a drawing mode the user switched on): then its touchstart
// is cancelled, so the browser does not scroll and the pointer events that follow edit.
// Returns { destroy() }.
export function touchGate(canvas, { hits, editsAll = () => false }) {
  canvas.style.touchAction = 'pan-y pinch-zoom';
  const onTouch = (ev) => {
    if (ev.touches.length !== 1) return;
    if (editsAll()) {
      ev.preventDefault();
      return;
    }
    const t = ev.touches[0];
    const r = canvas.getBoundingClientRect();
    if (hits(t.clientX - r.left, t.clientY - r.top)) ev.preventDefault();
  };
  canvas.addEventListener('touchstart', onTouch, { passive: false });
  return { destroy: () => canvas.removeEventListener('touchstart', onTouch) };
}

// pointerdown: grab the handle under the pointer, or add one (a touch on empty canvas waits
// to see whether it is a tap).
function press(s, ev) {
  if (ev.button !== undefined && ev.button !== 0) return;
  if (s.drag) return;
  const { canvas, o } = s;
  const [x, y] = local(canvas, ev);
  const touch = ev.pointerType === 'touch';
  const radius = touch ? Math.max(32, o.hitRadius) : o.hitRadius;
  let h = hit(s, x, y, radius);
  if (!h && touch && !o.touchEditsAll()) {
    s.tap = { pointerId: ev.pointerId, x, y };  // a tap adds on release; a swipe scrolls
    return;
  }
  if (!h) {
    const id = o.onAdd(x, y);
    if (id === null || id === undefined) {
      select(s, null);
      return;
    }
    h = { id, x, y };
  }
  ev.preventDefault();
  canvas.focus({ preventScroll: true });
  select(s, h.id);
  s.drag = { id: h.id, pointerId: ev.pointerId, dx: h.x - x, dy: h.y - y };
  try {
    canvas.setPointerCapture(ev.pointerId);
  } catch {
    /* synthetic events may have no active pointer */
  }
  canvas.style.cursor = 'grabbing';
}

// pointermove: drag, or (mouse and pen) hover.
function move(s, ev) {
  const [x, y] = local(s.canvas, ev);
  const { tap, drag } = s;
  if (tap && ev.pointerId === tap.pointerId && Math.hypot(x - tap.x, y - tap.y) > TAP_SLOP) s.tap = null;
  if (drag && ev.pointerId === drag.pointerId) {
    ev.preventDefault();
    s.o.onMove(drag.id, x + drag.dx, y + drag.dy);
    return;
  }
  if (ev.pointerType === 'touch') return;
  const h = hit(s, x, y, s.o.hitRadius);
  setHover(s, h ? h.id : null);
  s.canvas.style.cursor = h ? 'grab' : 'crosshair';
}

// pointerup / pointercancel: a tap adds a point; a drag ends.
function release(s, ev) {
  const { o, tap, drag } = s;
  if (tap && ev.pointerId === tap.pointerId) {
    s.tap = null;
    if (ev.type !== 'pointerup') return;  // cancelled: the browser scrolled
    const id = o.onAdd(tap.x, tap.y);
    if (id === null || id === undefined) {
      select(s, null);
      return;
    }
    select(s, id);
    o.onDragEnd(id);
    return;
  }
  if (!drag || ev.pointerId !== drag.pointerId) return;
  s.drag = null;
  try {
    s.canvas.releasePointerCapture(ev.pointerId);
  } catch {
    /* already released */
  }
  s.canvas.style.cursor = 'grab';
  o.onDragEnd(drag.id);
}

function leave(s) {
  if (!s.drag) setHover(s, null);
}

// keydown: [ ] step the selection, Escape clears it, arrows nudge, Delete removes.
function key(s, ev) {
  if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
  const list = s.o.handles();
  if (ev.key === '[' || ev.key === ']') {
    if (!list.length) return;
    let i = list.findIndex((h) => h.id === s.selected);
    if (i < 0) i = ev.key === ']' ? -1 : 0;
    i = (i + (ev.key === ']' ? 1 : -1) + list.length) % list.length;
    select(s, list[i].id);
    ev.preventDefault();
    return;
  }
  if (ev.key === 'Escape') {
    select(s, null);
    return;
  }
  if (s.selected === null) return;
  const step = ev.shiftKey ? 10 : 1;
  const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
  if (moves[ev.key]) {
    ev.preventDefault();
    s.o.onNudge(s.selected, ...moves[ev.key]);
  } else if (ev.key === 'Delete' || ev.key === 'Backspace') {
    ev.preventDefault();
    const id = s.selected;
    select(s, null);
    s.o.onDelete(id);
  }
}
