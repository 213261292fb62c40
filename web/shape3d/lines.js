// SPDX-License-Identifier: MIT
// shape3d/lines.js: the Shape 3D page's line geometry for the merged-topology view: a
// triangle list's edges once each (uniqueEdges), the merged mesh's edges as chords
// (chordLines) and an object's edges on its sphere map as great arcs (edgeLines), built in
// typed arrays in one pass (the lines of a 12,000-triangle mesh cost a few milliseconds).
import * as THREE from 'three';

// Each edge of a triangle list once, as vertex index pairs [a0, b0, a1, b1, ...] in the order
// of (smaller, larger) index: every side's key a * base + b (exact in a double), sorted, once.
function uniqueEdges(tris) {
  let base = 1;
  for (let i = 0; i < tris.length; i++) if (tris[i] >= base) base = tris[i] + 1;
  const keys = new Float64Array(tris.length);
  for (let i = 0; i < tris.length; i += 3)
    for (let k = 0; k < 3; k++) {
      const a = tris[i + k], b = tris[i + (k + 1) % 3];
      keys[i + k] = a < b ? a * base + b : b * base + a;
    }
  keys.sort();
  const edges = new Uint32Array(2 * keys.length);
  let n = 0;
  for (let i = 0; i < keys.length; i++) {
    if (i > 0 && keys[i] === keys[i - 1]) continue;
    const a = Math.floor(keys[i] / base);
    edges[n++] = a;
    edges[n++] = keys[i] - a * base;
  }
  return edges.subarray(0, n);
}

// The merged mesh's edges as chords (they are its triangles' sides), each once: a wireframe
// material would draw every inner edge twice.
export function chordLines(tris, pos, color, opacity) {
  const edges = uniqueEdges(tris);
  const pts = new Float32Array(3 * edges.length);
  for (let i = 0; i < edges.length; i++) {
    const v = 3 * edges[i];
    pts[3 * i] = pos[v];
    pts[3 * i + 1] = pos[v + 1];
    pts[3 * i + 2] = pos[v + 2];
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pts, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color, transparent: true, opacity }));
}

// An object's edges on its sphere map, drawn as the great arcs they are (a chord would dip
// under the surface), in pieces of at most ARC_STEP: a chord of length L on a sphere of
// radius r sags by about r L^2 / 8 (0.0008 here), less than the 0.003 the arcs float above
// the unit sphere and than the 0.001 between A's and B's arcs, so B stays drawn over A.
const ARC_STEP = 0.08;
export function edgeLines(tris, pos, color, scale) {
  const edges = uniqueEdges(tris);
  const pieces = new Uint32Array(edges.length / 2);
  let total = 0;
  for (let e = 0; e < edges.length; e += 2) {
    const a = 3 * edges[e], b = 3 * edges[e + 1];
    const len = Math.hypot(pos[a] - pos[b], pos[a + 1] - pos[b + 1], pos[a + 2] - pos[b + 2]);
    pieces[e / 2] = Math.max(1, Math.ceil(len / ARC_STEP));
    total += pieces[e / 2];
  }
  // Each piece is a segment from the previous point on the arc to the next one.
  const pts = new Float32Array(6 * total);
  let o = 0;
  for (let e = 0; e < edges.length; e += 2) {
    const a = 3 * edges[e], b = 3 * edges[e + 1], n = pieces[e / 2];
    let px = pos[a] * scale, py = pos[a + 1] * scale, pz = pos[a + 2] * scale;
    for (let j = 1; j <= n; j++) {
      const f = j / n;
      const qx = pos[a] + (pos[b] - pos[a]) * f, qy = pos[a + 1] + (pos[b + 1] - pos[a + 1]) * f, qz = pos[a + 2] + (pos[b + 2] - pos[a + 2]) * f;
      const k = scale / Math.hypot(qx, qy, qz);
      pts[o++] = px; pts[o++] = py; pts[o++] = pz;
      px = qx * k; py = qy * k; pz = qz * k;
      pts[o++] = px; pts[o++] = py; pts[o++] = pz;
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pts, 3));
  return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
}
