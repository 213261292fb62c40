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

export function dragHandles(canvas, options) {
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
  let selected = null;
  let hovered = null;
  let drag = null; // { id, pointerId, dx, dy }
  let tap = null;  // { pointerId, x, y }: a touch on empty canvas that may become a tap
  const TAP_SLOP = 10;

  if (!canvas.hasAttribute('tabindex')) canvas.tabIndex = 0;
  canvas.style.touchAction = 'pan-y pinch-zoom';

  const local = (ev) => {
    const r = canvas.getBoundingClientRect();
    return [ev.clientX - r.left, ev.clientY - r.top];
  };

  function hit(x, y, radius) {
    let best = null;
    let bestD = radius;
    const list = handles();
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

  function select(id) {
    if (selected === id) return;
    selected = id;
    onSelect(id);
  }

  function setHover(id) {
    if (hovered === id) return;
    hovered = id;
    onHover(id);
  }

  // A touch that starts on a handle (or any touch while touchEditsAll()) edits: cancel its
  // touchstart so the browser does not scroll; the pointer events that follow drag.
  function touchStart(ev) {
    if (ev.touches.length !== 1) return;
    if (touchEditsAll()) {
      ev.preventDefault();
      return;
    }
    const t = ev.touches[0];
    const r = canvas.getBoundingClientRect();
    if (hit(t.clientX - r.left, t.clientY - r.top, Math.max(32, hitRadius))) ev.preventDefault();
  }

  function down(ev) {
    if (ev.button !== undefined && ev.button !== 0) return;
    if (drag) return;
    const [x, y] = local(ev);
    const touch = ev.pointerType === 'touch';
    const radius = touch ? Math.max(32, hitRadius) : hitRadius;
    let h = hit(x, y, radius);
    if (!h && touch && !touchEditsAll()) {
      tap = { pointerId: ev.pointerId, x, y };  // a tap adds on release; a swipe scrolls
      return;
    }
    if (!h) {
      const id = onAdd(x, y);
      if (id === null || id === undefined) {
        select(null);
        return;
      }
      h = { id, x, y };
    }
    ev.preventDefault();
    canvas.focus({ preventScroll: true });
    select(h.id);
    drag = { id: h.id, pointerId: ev.pointerId, dx: h.x - x, dy: h.y - y };
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events may have no active pointer */
    }
    canvas.style.cursor = 'grabbing';
  }

  function move(ev) {
    const [x, y] = local(ev);
    if (tap && ev.pointerId === tap.pointerId && Math.hypot(x - tap.x, y - tap.y) > TAP_SLOP) tap = null;
    if (drag && ev.pointerId === drag.pointerId) {
      ev.preventDefault();
      onMove(drag.id, x + drag.dx, y + drag.dy);
      return;
    }
    if (ev.pointerType === 'touch') return;
    const h = hit(x, y, hitRadius);
    setHover(h ? h.id : null);
    canvas.style.cursor = h ? 'grab' : 'crosshair';
  }

  function up(ev) {
    if (tap && ev.pointerId === tap.pointerId) {
      const t = tap;
      tap = null;
      if (ev.type !== 'pointerup') return;  // cancelled: the browser scrolled
      const id = onAdd(t.x, t.y);
      if (id === null || id === undefined) {
        select(null);
        return;
      }
      select(id);
      onDragEnd(id);
      return;
    }
    if (!drag || ev.pointerId !== drag.pointerId) return;
    const id = drag.id;
    drag = null;
    try {
      canvas.releasePointerCapture(ev.pointerId);
    } catch {
      /* already released */
    }
    canvas.style.cursor = 'grab';
    onDragEnd(id);
  }

  function leave() {
    if (!drag) setHover(null);
  }

  function key(ev) {
    if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
    const list = handles();
    if (ev.key === '[' || ev.key === ']') {
      if (!list.length) return;
      let i = list.findIndex((h) => h.id === selected);
      if (i < 0) i = ev.key === ']' ? -1 : 0;
      i = (i + (ev.key === ']' ? 1 : -1) + list.length) % list.length;
      select(list[i].id);
      ev.preventDefault();
      return;
    }
    if (ev.key === 'Escape') {
      select(null);
      return;
    }
    if (selected === null) return;
    const step = ev.shiftKey ? 10 : 1;
    const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] };
    if (moves[ev.key]) {
      ev.preventDefault();
      onNudge(selected, ...moves[ev.key]);
    } else if (ev.key === 'Delete' || ev.key === 'Backspace') {
      ev.preventDefault();
      const id = selected;
      select(null);
      onDelete(id);
    }
  }

  canvas.addEventListener('touchstart', touchStart, { passive: false });
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('pointerleave', leave);
  canvas.addEventListener('keydown', key);

  return {
    get selected() { return selected; },
    get hovered() { return hovered; },
    get dragging() { return drag ? drag.id : null; },
    select,
    destroy() {
      canvas.removeEventListener('touchstart', touchStart);
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
      canvas.removeEventListener('pointerleave', leave);
      canvas.removeEventListener('keydown', key);
    },
  };
}
