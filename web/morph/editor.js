// SPDX-License-Identifier: MIT
// morph/editor.js: pointer editing of the Morph page's two editor canvases: feature lines
// (draw, drag an endpoint or a whole line) and mesh-warp grid points.
//
// editPointer(canvas, which, ed) listens on one editor canvas ('A' or 'B'). ed is the page's
// editing context, read on every event: mode() ('lines' | 'mesh'), pairs() (the line pairs
// { a, b }, each [[x, y], [x, y]] normalized to [0, 1], or null while it waits for its
// match), grid() ({ A, B, cols, rows }), select(i), drawLock(), redraw() (the editors only),
// changed() after every change and commit() when an edit is complete (one undo step).
//
// Mouse and pen: a drag on empty canvas draws a feature line; a press on an endpoint, a
// line or a grid point drags it. Touch (kit/handles.js touchGate): a swipe from empty
// canvas scrolls the page, a touch on an endpoint, a line or a grid point drags it, a tap
// adds a short line; with the Draw lock on, a finger draws lines like the mouse.
import { touchGate } from '../kit/handles.js';

const TAP_LINE = 0.12;  // normalized length of the line a tap adds, centred on the tap
const TAP_SLOP = 10;    // CSS px a touch may move and still be a tap
const MOUSE_REACH = 12; // CSS px from a handle a press grabs it
const TOUCH_REACH = 22;

const clamp01 = (v) => Math.min(1, Math.max(0, v));
const sideKey = (which) => (which === 'A' ? 'a' : 'b');
const otherKey = (which) => (which === 'A' ? 'b' : 'a');

export function distToSeg(p, a, b) {
  const vx = b[0] - a[0], vy = b[1] - a[1], l2 = vx * vx + vy * vy;
  const u = l2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - u * vx, p[1] - a[1] - u * vy);
}

// What a press at normalized point p of editor `which` grabs, within tol: a grid point
// ({ kind: 'grid', i }), a line's endpoint ({ kind: 'end', i, e }) or its body ({ kind:
// 'body', i, from, orig }), or null.
export function grabAt(ed, which, p, tol) {
  if (ed.mode() === 'mesh') {
    let best = -1, bd = tol;
    (ed.grid()?.[which] ?? []).forEach((q, i) => {
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
      if (d < bd) { bd = d; best = i; }
    });
    return best >= 0 ? { kind: 'grid', i: best } : null;
  }
  const key = sideKey(which);
  const pairs = ed.pairs();
  let hit = null;
  pairs.forEach((pr, i) => {
    const s = pr[key];
    if (!s) return;
    for (let e = 0; e < 2; e++) {
      const d = Math.hypot(s[e][0] - p[0], s[e][1] - p[1]);
      if (d < tol && (!hit || d < hit.d)) hit = { kind: 'end', i, e, d };
    }
  });
  if (hit) return hit;
  const i = pairs.findIndex((pr) => pr[key] && distToSeg(p, pr[key][0], pr[key][1]) < tol * 0.7);
  return i < 0 ? null : { kind: 'body', i, from: p, orig: pairs[i][key].map((q) => [...q]) };
}

// A new line in editor `which` from p0 to p1: the match of a pair waiting for this image, or
// a new pair. Selects it and returns its pair index.
function startLine(ed, which, p0, p1) {
  const pairs = ed.pairs();
  const key = sideKey(which), other = otherKey(which);
  let i = pairs.findIndex((pr) => !pr[key] && pr[other]);
  if (i < 0) {
    pairs.push({ a: null, b: null });
    i = pairs.length - 1;
  }
  pairs[i][key] = [[...p0], [...p1]];
  ed.select(i);
  return i;
}

// A tap at p: a short line centred there, along the waiting match's direction (else pointing
// right).
export function tapLine(ed, which, p) {
  const waiting = ed.pairs().find((pr) => !pr[sideKey(which)] && pr[otherKey(which)]);
  let dx = 1, dy = 0;
  if (waiting) {
    const [q0, q1] = waiting[otherKey(which)];
    const len = Math.hypot(q1[0] - q0[0], q1[1] - q0[1]);
    if (len > 0) [dx, dy] = [(q1[0] - q0[0]) / len, (q1[1] - q0[1]) / len];
  }
  const h = TAP_LINE / 2;
  return startLine(ed, which, [clamp01(p[0] - h * dx), clamp01(p[1] - h * dy)], [clamp01(p[0] + h * dx), clamp01(p[1] + h * dy)]);
}

// Moves what `drag` holds to normalized point p.
function dragTo(ed, which, drag, p) {
  if (drag.kind === 'grid') {
    const g = ed.grid();
    const q = g[which][drag.i];
    const i = Math.floor(drag.i / g.cols), j = drag.i % g.cols;
    if (j > 0 && j < g.cols - 1) q[0] = p[0];  // border points slide along their border
    if (i > 0 && i < g.rows - 1) q[1] = p[1];
    return;
  }
  const s = ed.pairs()[drag.i][drag.key ?? sideKey(which)];
  if (drag.kind === 'new') s[1] = p;
  else if (drag.kind === 'end') s[drag.e] = p;
  else {
    const dx = p[0] - drag.from[0], dy = p[1] - drag.from[1];
    for (let e = 0; e < 2; e++) s[e] = [clamp01(drag.orig[e][0] + dx), clamp01(drag.orig[e][1] + dy)];
  }
}

export function editPointer(canvas, which, ed) {
  const width = () => canvas.getBoundingClientRect().width || 1;
  const toNorm = (ev) => {
    const r = canvas.getBoundingClientRect();
    return [clamp01((ev.clientX - r.left) / r.width), clamp01((ev.clientY - r.top) / r.height)];
  };
  const drawing = () => ed.drawLock() && ed.mode() === 'lines';
  touchGate(canvas, {
    editsAll: drawing,
    hits: (x, y) => !!grabAt(ed, which, [x / width(), y / width()], TOUCH_REACH / width()),
  });
  let drag = null;
  let tap = null;  // a touch on empty canvas: a tap if it ends where it began, else a scroll
  canvas.addEventListener('pointerdown', (ev) => {
    if (ev.button !== 0) return;
    const touch = ev.pointerType === 'touch';
    const p = toNorm(ev);
    const hit = grabAt(ed, which, p, (touch ? TOUCH_REACH : MOUSE_REACH) / width());
    if (!hit && touch && !drawing()) {
      tap = { pointerId: ev.pointerId, x: ev.clientX, y: ev.clientY, p };
      return;
    }
    canvas.focus({ preventScroll: true });
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events may have no active pointer */
    }
    if (hit) {
      if (hit.kind !== 'grid') ed.select(hit.i);
      drag = hit;
    } else if (ed.mode() === 'lines') {
      drag = { kind: 'new', i: startLine(ed, which, p, p), key: sideKey(which) };
    }
    ed.redraw();
  });
  canvas.addEventListener('pointermove', (ev) => {
    if (tap && ev.pointerId === tap.pointerId && Math.hypot(ev.clientX - tap.x, ev.clientY - tap.y) > TAP_SLOP) tap = null;
    if (!drag) return;
    dragTo(ed, which, drag, toNorm(ev));
    ed.changed();
  });
  const end = (ev) => {
    if (tap && ev.pointerId === tap.pointerId) {
      const t = tap;
      tap = null;
      if (ev.type !== 'pointerup' || ed.mode() !== 'lines') return;  // cancelled: the page scrolled
      tapLine(ed, which, t.p);
      ed.changed();
      ed.commit();
      return;
    }
    if (!drag) return;
    if (drag.kind === 'new') {
      const pairs = ed.pairs();
      const s = pairs[drag.i][drag.key];
      if (Math.hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]) * width() < 4) {  // a click, not a line
        pairs[drag.i][drag.key] = null;
        if (!pairs[drag.i].a && !pairs[drag.i].b) pairs.splice(drag.i, 1);
        ed.select(-1);
      }
    }
    drag = null;
    ed.changed();
    ed.commit();
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}
