// SPDX-License-Identifier: MIT
// Where a click adds a point to an editable control polygon, in screen space: shared by the
// 2D editors (Curves, Speed) so clicking works the same on every page.

/** Distance from point p to the segment a-b (all [x, y]). */
export function distToSegment(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const l2 = dx * dx + dy * dy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

/**
 * The index at which a click at [x, y] inserts a new point into the polygon whose vertices
 * are `screen` (screen coordinates): after the nearest edge within `radius` px, else at the
 * nearer end of an open polygon, else at the end.
 */
export function insertionIndex(screen, [x, y], closed, radius = 14) {
  const n = screen.length;
  let at = n;
  let best = radius;
  const edges = n - 1 + (closed && n > 2 ? 1 : 0);
  for (let i = 0; i < edges; i++) {
    const d = distToSegment([x, y], screen[i], screen[(i + 1) % n]);
    if (d < best) {
      best = d;
      at = i + 1;
    }
  }
  if (at === n && n > 1 && !closed) {
    const d0 = Math.hypot(x - screen[0][0], y - screen[0][1]);
    const d1 = Math.hypot(x - screen[n - 1][0], y - screen[n - 1][1]);
    if (d0 < d1) at = 0;
  }
  return at;
}
