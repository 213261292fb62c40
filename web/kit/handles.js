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
  } = options;
  let selected = null;
  let hovered = null;
  let drag = null; // { id, pointerId, dx, dy }

  if (!canvas.hasAttribute('tabindex')) canvas.tabIndex = 0;
  canvas.style.touchAction = 'none';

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

  function down(ev) {
    if (ev.button !== undefined && ev.button !== 0) return;
    if (drag) return;
    const [x, y] = local(ev);
    const radius = ev.pointerType === 'touch' ? Math.max(32, hitRadius) : hitRadius;
    let h = hit(x, y, radius);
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
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
      canvas.removeEventListener('pointerleave', leave);
      canvas.removeEventListener('keydown', key);
    },
  };
}
