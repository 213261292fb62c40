// SPDX-License-Identifier: MIT
// kit/editor2d.js: editable lists of 2D points on a canvas (control polygons, paths, pins,
// keys on a plot), on top of kit/handles.js, with undo.
//
// editor2d(canvas, { view, lists, onChange, willChange, onSelect, onHover, onDragEnd, undo,
//                    hitRadius, touchEditsAll })
//   view() -> { toScreen([x, y]) -> [sx, sy], toWorld(sx, sy) -> [x, y] } or null: the
//     canvas's world (or data) view, read on every event (kit/canvas.js fitView, or a
//     kit/plot.js result wrapped).
//   lists: one entry per kind of handle; each list's handles have ids `${prefix}${index}`.
//     prefix           the id prefix ('p', 'q', ...)
//     points()         the rows, edited in place (rows may carry more than (x, y))
//     get(row, i)      -> [x, y] where the handle of row i sits (default: row[0], row[1])
//     set(row, p, i)   -> the row with its handle at p (default: (x, y) replaced, the rest kept)
//     active()         whether the list is shown and editable now (default true)
//     canAdd()         whether a press on empty canvas adds to it (default true)
//     insert           'polygon' (after the nearest edge, kit/polygon.js), 'end', or
//                      (rows, p) -> index, or null to refuse (default 'polygon')
//     closed()         for 'polygon': whether the polygon is closed
//     newRow(p)        -> the row added at world point p
//     clamp(p, i, rows) -> p kept where row i may go (rows holds it in place already)
//     min, max         row counts Delete and add keep to; onFull() when an add is refused by max
//     remove(rows, i)  -> false to refuse: a Delete other than splicing the row out
//     minStep          world units an arrow press moves at least (default 0.1)
//   A press on empty canvas adds to the first active list that canAdd().
//   willChange(kind, id): before an edit; onChange(kind, id): after it (kind 'add' | 'move'
//     | 'nudge' | 'delete').
//   undo: a kit/undo.js stack; the editor commits after an add, a drag, a nudge, a delete.
// Returns { handles, select(id), selected, hovered, dragging, destroy(), find(id) -> { list, i } }.
// Keys and touch: as kit/handles.js (arrows nudge by a pixel, Shift by 10; Delete; [ ];
// on touch a swipe from empty canvas scrolls, a touch on a handle drags, a tap adds).
import { dragHandles } from './handles.js';
import { insertionIndex } from './polygon.js';

const xy = (row) => [row[0], row[1]];
const withXY = (row, p) => (row.length > 2 ? [p[0], p[1], ...row.slice(2)] : [p[0], p[1]]);

function spliceOut(list) {
  return (rows, i) => {
    if (rows.length <= list.min) return false;
    rows.splice(i, 1);
    return true;
  };
}

function normalise(l) {
  const list = {
    get: xy, set: withXY, active: () => true, canAdd: () => true, insert: 'polygon', closed: () => false,
    newRow: (p) => p, min: 0, max: Infinity, clamp: (p) => p, onFull: () => {}, minStep: 0.1, ...l,
  };
  if (!list.remove) list.remove = spliceOut(list);
  return list;
}

// One arrow press along one axis: the world move of d screen pixels, at least minStep.
function stepAxis(from, to, d, minStep) {
  if (d === 0) return from;
  const delta = to - from;
  if (Math.abs(delta) >= minStep) return to;
  return from + (delta === 0 ? Math.sign(d) : Math.sign(delta)) * minStep;
}

export function editor2d(canvas, opts) {
  const {
    view, lists, onChange = () => {}, willChange = () => {}, onSelect = () => {}, onHover = () => {},
    onDragEnd = () => {}, undo = null, hitRadius, touchEditsAll,
  } = opts;
  const norm = lists.map(normalise);

  function find(id) {
    for (const list of norm) {
      if (!id.startsWith(list.prefix)) continue;
      const rest = id.slice(list.prefix.length);
      if (!/^\d+$/.test(rest)) continue;
      const i = Number(rest);
      if (list.active() && i < list.points().length) return { list, i };
    }
    return null;
  }

  function handles() {
    const v = view();
    if (!v) return [];
    const out = [];
    for (const list of norm) {
      if (!list.active()) continue;
      list.points().forEach((row, i) => {
        const [x, y] = v.toScreen(list.get(row, i));
        out.push({ id: `${list.prefix}${i}`, x, y });
      });
    }
    return out;
  }

  function insertAt(list, rows, p, sx, sy, v) {
    if (typeof list.insert === 'function') return list.insert(rows, p);
    if (list.insert === 'end') return rows.length;
    return insertionIndex(rows.map((r, i) => v.toScreen(list.get(r, i))), [sx, sy], list.closed());
  }

  function add(sx, sy) {
    const v = view();
    const list = norm.find((l) => l.active() && l.canAdd());
    if (!v || !list) return null;
    const rows = list.points();
    if (rows.length >= list.max) {
      list.onFull();
      return null;
    }
    const p = v.toWorld(sx, sy);
    const at = insertAt(list, rows, p, sx, sy, v);
    if (at === null || at === undefined || at < 0) return null;
    const id = `${list.prefix}${at}`;
    willChange('add', id);
    rows.splice(at, 0, list.newRow(p));
    rows[at] = list.set(rows[at], list.clamp(list.get(rows[at], at), at, rows), at);
    onChange('add', id);
    return id;
  }

  function place(f, p) {
    const rows = f.list.points();
    rows[f.i] = f.list.set(rows[f.i], f.list.clamp(p, f.i, rows), f.i);
  }

  function move(id, sx, sy) {
    const f = find(id);
    const v = view();
    if (!f || !v) return;
    willChange('move', id);
    place(f, v.toWorld(sx, sy));
    onChange('move', id);
  }

  // Arrow keys: dx, dy screen pixels, at least the list's minStep per axis.
  function nudge(id, dx, dy) {
    const f = find(id);
    const v = view();
    if (!f || !v) return;
    const [x, y] = f.list.get(f.list.points()[f.i], f.i);
    const [sx, sy] = v.toScreen([x, y]);
    const [tx, ty] = v.toWorld(sx + dx, sy + dy);
    willChange('nudge', id);
    place(f, [stepAxis(x, tx, dx, f.list.minStep), stepAxis(y, ty, dy, f.list.minStep)]);
    onChange('nudge', id);
    undo?.commit();
  }

  function remove(id) {
    const f = find(id);
    if (!f) return;
    willChange('delete', id);
    if (f.list.remove(f.list.points(), f.i) === false) return;
    onChange('delete', id);
    undo?.commit();
  }

  const h = dragHandles(canvas, {
    handles,
    onAdd: add,
    onMove: move,
    onNudge: nudge,
    onDelete: remove,
    onSelect,
    onHover,
    onDragEnd: (id) => {
      onDragEnd(id);
      undo?.commit();
    },
    ...(hitRadius ? { hitRadius } : {}),
    ...(touchEditsAll ? { touchEditsAll } : {}),
  });
  return {
    handles,
    find,
    select: (id) => h.select(id),
    get selected() { return h.selected; },
    get hovered() { return h.hovered; },
    get dragging() { return h.dragging; },
    destroy: () => h.destroy(),
  };
}
