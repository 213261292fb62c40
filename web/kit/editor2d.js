// SPDX-License-Identifier: MIT
// kit/editor2d.js: editable lists of 2D points on a canvas (control polygons, paths, pins),
// on top of kit/handles.js, with undo.
//
// editor2d(canvas, { view, lists, onChange, onSelect, onHover, onDragEnd, undo, hitRadius })
//   view() -> { toScreen([x, y]) -> [sx, sy], toWorld(sx, sy) -> [x, y], scale }: the
//     canvas's world view (kit/canvas.js fitView), read on every event.
//   lists: [{ prefix, points() -> [[x, y] | row], get?(row) -> [x, y], set?(row, [x, y]) ->
//     row, active?() -> bool, canAdd?() -> bool, insert?: 'polygon' | 'end', closed?() ->
//     bool, newRow?([x, y]) -> row, min?: n, max?: n, clamp?([x, y]) -> [x, y],
//     onFull?() }]: each list's handles have ids `${prefix}${index}`; rows may carry more
//     than (x, y) (a pin's time), get / set read and write the point of a row. A press on
//     empty canvas adds to the first active list that canAdd(): after the nearest edge
//     ('polygon', kit/polygon.js) or at the end.
//   onChange(kind, id): after every edit (kind 'add' | 'move' | 'nudge' | 'delete').
//   undo: a kit/undo.js stack; the editor commits after an add, a drag, a nudge, a delete.
// Returns { handles, select(id), selected, dragging, destroy(), find(id) -> { list, i } }.
// Keys and touch: as kit/handles.js (arrows nudge by a pixel, Shift by 10; Delete; [ ]).
import { dragHandles } from './handles.js';
import { insertionIndex } from './polygon.js';

const xy = (row) => [row[0], row[1]];
const withXY = (row, p) => (row.length > 2 ? [p[0], p[1], ...row.slice(2)] : [p[0], p[1]]);

export function editor2d(canvas, opts) {
  const {
    view, lists, onChange = () => {}, onSelect = () => {}, onHover = () => {}, onDragEnd = () => {},
    undo = null, hitRadius, touchEditsAll,
  } = opts;
  const norm = lists.map((l) => ({
    get: xy, set: withXY, active: () => true, canAdd: () => true, insert: 'polygon', closed: () => false,
    newRow: (p) => p, min: 0, max: Infinity, clamp: (p) => p, onFull: () => {}, ...l,
  }));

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
        const [x, y] = v.toScreen(list.get(row));
        out.push({ id: `${list.prefix}${i}`, x, y });
      });
    }
    return out;
  }

  function add(sx, sy) {
    const v = view();
    const list = norm.find((l) => l.active() && l.canAdd());
    if (!v || !list) return null;
    const pts = list.points();
    if (pts.length >= list.max) {
      list.onFull();
      return null;
    }
    const p = list.clamp(v.toWorld(sx, sy));
    const at = list.insert === 'polygon'
      ? insertionIndex(pts.map((r) => v.toScreen(list.get(r))), [sx, sy], list.closed())
      : pts.length;
    pts.splice(at, 0, list.newRow(p));
    const id = `${list.prefix}${at}`;
    onChange('add', id);
    return id;
  }

  function move(id, sx, sy) {
    const f = find(id);
    const v = view();
    if (!f || !v) return;
    const pts = f.list.points();
    pts[f.i] = f.list.set(pts[f.i], f.list.clamp(v.toWorld(sx, sy)));
    onChange('move', id);
  }

  // Arrow keys: dx, dy CSS pixels, at least 0.1 world units per press.
  function nudge(id, dx, dy) {
    const f = find(id);
    const v = view();
    if (!f || !v) return;
    const k = 1 / v.scale;
    const step = (a, d) => (d === 0 ? a : a + Math.sign(d) * Math.max(0.1, Math.abs(d) * k));
    const pts = f.list.points();
    const [x, y] = f.list.get(pts[f.i]);
    pts[f.i] = f.list.set(pts[f.i], f.list.clamp([step(x, dx), step(y, dy)]));
    onChange('nudge', id);
    undo?.commit();
  }

  function remove(id) {
    const f = find(id);
    if (!f) return;
    const pts = f.list.points();
    if (pts.length <= f.list.min) return;
    pts.splice(f.i, 1);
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
