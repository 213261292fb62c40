// SPDX-License-Identifier: MIT
// ib.surfacePath / ib.downhillPath through the package. Checked without the walker: every
// point on the mesh (distance to its face computed here) and in the plane, consecutive points
// in a shared face, the ends at from / to; downhill heights never increase and known shapes
// end where they must (a tilted plane in a straight line, a bowl at its lowest vertex).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { checkNoLeaks, ib } from './helpers.mjs';

checkNoLeaks();

const pt = (a, i) => [a[3 * i], a[3 * i + 1], a[3 * i + 2]];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

// Distance from p to triangle f of a mesh {positions, triangles} (flat arrays): the plane foot
// when it falls inside, else the nearest side.
function distFace(mesh, f, p) {
  const [a, b, c] = [0, 1, 2].map((k) => pt(mesh.positions, mesh.triangles[3 * f + k]));
  const seg = (u, v) => {
    const e = sub(v, u);
    const t = Math.min(1, Math.max(0, dot(sub(p, u), e) / dot(e, e)));
    return Math.hypot(...sub(p, [u[0] + t * e[0], u[1] + t * e[1], u[2] + t * e[2]]));
  };
  let best = Math.min(seg(a, b), seg(b, c), seg(c, a));
  const n = cross(sub(b, a), sub(c, a)), l = Math.hypot(...n);
  if (l > 0) {
    const h = dot(sub(p, a), n) / l;
    const q = [p[0] - h * n[0] / l, p[1] - h * n[1] / l, p[2] - h * n[2] / l];
    const inside = [[a, b], [b, c], [c, a]].every(([u, v]) => dot(cross(sub(v, u), sub(q, u)), n) >= 0);
    if (inside) best = Math.min(best, Math.abs(h));
  }
  return best;
}

function checkPath(mesh, r, tol) {
  const n = r.points.length / 3;
  assert.equal(r.faces.length, n);
  for (let i = 0; i < n; i++) {
    assert.ok(r.points.slice(3 * i, 3 * i + 3).every(Number.isFinite));
    assert.ok(distFace(mesh, r.faces[i], pt(r.points, i)) <= tol, `point ${i} off its face`);
    if (i + 1 < n) assert.ok(distFace(mesh, r.faces[i], pt(r.points, i + 1)) <= tol, `points ${i}, ${i + 1} share no face`);
  }
}

test('surfacePath on a terrain Mesh: on the mesh, in the plane, from -> to', () => {
  const t = ib.terrain({ size: 10, resolution: 48, seed: 4 });
  try {
    const inFace = (f, u, v) => {
      const [a, b, c] = [0, 1, 2].map((k) => pt(t.positions, t.triangles[3 * f + k]));
      return [0, 1, 2].map((k) => u * a[k] + v * b[k] + (1 - u - v) * c[k]);
    };
    for (const [fa, fb] of [[10, 4000], [2222, 37], [900, 901], [4607, 0]]) {
      const from = inFace(fa, 0.2, 0.3), to = inFace(fb, 0.3, 0.3);
      const r = ib.surfacePath(t, from, to);
      assert.equal(r.reason, 'reached');
      checkPath(t, r, 1e-9);
      assert.ok(Math.hypot(...sub(pt(r.points, 0), from)) < 1e-12);
      assert.ok(Math.hypot(...sub(pt(r.points, r.points.length / 3 - 1), to)) < 1e-12);
      for (let i = 0; i < r.points.length / 3; i++)
        assert.ok(Math.abs(dot(r.plane.normal, sub(pt(r.points, i), r.plane.point))) < 1e-9);
      assert.ok(Math.abs(dot(r.plane.normal, sub(to, from))) < 1e-9);
      assert.ok(r.length >= Math.hypot(...sub(to, from)) - 1e-12);
    }
    // a given plane normal (its part along to - from removed) and maxSteps
    const from = inFace(10, 0.2, 0.3), to = inFace(4000, 0.3, 0.3);
    const r = ib.surfacePath(t, from, to, { normal: [0, 0, 1], maxSteps: 3 });
    assert.equal(r.reason, 'maxSteps');
    assert.equal(r.steps, 3);
    checkPath(t, r, 1e-9);
  } finally {
    t.dispose();
  }
});

test('surfacePath on plain data through vertices; a hole ends it at the boundary', () => {
  const g = ib.planeGrid({ width: 2, depth: 2, nx: 4, nz: 4 });
  const plain = { positions: Array.from(g.positions), triangles: Array.from(g.triangles) };
  g.dispose();
  const r = ib.surfacePath(plain, [-1, 0, -1], [1, 0, 1]);  // along the diagonal edges
  assert.equal(r.reason, 'reached');
  assert.ok(Math.abs(r.length - 2 * Math.SQRT2) < 1e-12);
  checkPath({ positions: Float64Array.from(plain.positions), triangles: Uint32Array.from(plain.triangles) }, r, 1e-12);
  // drop the triangles whose centroid has |x| < 0.4: a gap across the middle
  const keep = [];
  for (let f = 0; f < plain.triangles.length / 3; f++) {
    const cx = [0, 1, 2].reduce((s, k) => s + plain.positions[3 * plain.triangles[3 * f + k]], 0) / 3;
    if (Math.abs(cx) > 0.4) keep.push(plain.triangles.slice(3 * f, 3 * f + 3));
  }
  const holed = { positions: plain.positions, triangles: keep };
  const b = ib.surfacePath(holed, [-0.9, 0, 0.1], [0.9, 0, 0.1]);
  assert.equal(b.reason, 'boundary');
  assert.ok(Math.abs(b.points[b.points.length - 3] + 0.5) < 1e-12);
});

test('surfacePath: a torus cut through its axis loops around the tube', () => {
  const t = ib.torus({ majorRadius: 1, minorRadius: 0.3, radial: 24, tubular: 16 });
  try {
    const r = ib.surfacePath(t, [1.3, 0, 0], [-1.3, 0, 0], { normal: [0, 0, 1] });
    assert.equal(r.reason, 'loop');
    assert.ok(Math.abs(r.length - 16 * 2 * 0.3 * Math.sin(Math.PI / 16)) < 1e-9);
  } finally {
    t.dispose();
  }
});

test('downhillPath: never climbs; a tilted plane runs straight to its edge, a bowl to its bottom', () => {
  const t = ib.terrain({ resolution: 40, seed: 8 });
  try {
    const reasons = new Set();
    for (let i = 0; i < 20; i++) {
      const x = -4.5 + (i * 9) / 19, z = 4 * Math.sin(i);
      const start = t.closestPoint([x, 0, z]).point;
      const r = ib.downhillPath(t, start);
      reasons.add(r.reason);
      checkPath(t, r, 1e-9);
      for (let k = 1; k < r.points.length / 3; k++) assert.ok(r.points[3 * k + 1] <= r.points[3 * k - 2] + 1e-12);
    }
    for (const why of reasons) assert.ok(['minimum', 'boundary'].includes(why), why);
  } finally {
    t.dispose();
  }
  const tilted = ib.planeGrid({ width: 2, depth: 2, nx: 5, nz: 5 });
  const bowl = ib.planeGrid({ width: 2, depth: 2, nx: 8, nz: 8 });
  try {
    const p = Float64Array.from(tilted.positions);
    for (let i = 0; i < p.length; i += 3) p[i + 1] = -0.5 * p[i];
    const r = ib.downhillPath({ positions: p, triangles: tilted.triangles }, [-0.7, 0.35, 0.2]);
    assert.equal(r.reason, 'boundary');
    for (let k = 0; k < r.points.length / 3; k++) assert.ok(Math.abs(r.points[3 * k + 2] - 0.2) < 1e-12);
    assert.ok(Math.abs(r.points[r.points.length - 3] - 1) < 1e-12);
    const up = ib.downhillPath({ positions: p, triangles: tilted.triangles }, [-0.7, 0.35, 0.2], { gravity: [0, 2, 0] });
    assert.ok(Math.abs(up.points[up.points.length - 3] + 1) < 1e-12);
    const q = Float64Array.from(bowl.positions);
    for (let i = 0; i < q.length; i += 3) q[i + 1] = q[i] ** 2 + q[i + 2] ** 2;
    const bowlMesh = ib.mesh(q, bowl.triangles);
    const b = ib.downhillPath(bowlMesh, bowlMesh.closestPoint([0.8, 2, 0.3]).point);
    bowlMesh.dispose();
    assert.equal(b.reason, 'minimum');
    assert.deepEqual(Array.from(b.points.slice(-3)), [0, 0, 0]);
    const flat = ib.downhillPath(bowl, [0.1, 0, 0.1]);
    assert.equal(flat.reason, 'flat');
    assert.equal(flat.points.length, 3);
  } finally {
    tilted.dispose();
    bowl.dispose();
  }
});

test('bad input: off the mesh, degenerate mesh, bad options', () => {
  const g = ib.planeGrid({ width: 2, depth: 2, nx: 2, nz: 2 });
  try {
    assert.throws(() => ib.surfacePath(g, [0, 0.5, 0], [0.5, 0, 0]), { name: 'RangeError', message: /surfacePath: from is off the mesh: 0\.5 from the closest triangle/ });
    assert.throws(() => ib.downhillPath(g, [5, 0, 0]), { name: 'RangeError', message: /downhillPath: from is off the mesh: 4 from the closest triangle/ });
    assert.throws(() => ib.surfacePath(g, [0, 0, 0], [0.5, 0, 0], { normal: [1, 0, 0] }), /options\.normal must not be parallel to to - from/);
    assert.throws(() => ib.surfacePath(g, [0.1, 0, 0], [0.5, 0, 0.3], { normal: [0, 1, 0] }), /the cutting plane only touches the mesh/);
    assert.throws(() => ib.surfacePath(g, [0, 0, 0], [0.5, 0, 0], { tolerance: 0 }), /surfacePath: tolerance must be in \(0, 0\.1\]/);
    assert.throws(() => ib.surfacePath(g, [0, 0, 0], [0.5, 0, 0], { norml: [0, 1, 0] }), { name: 'TypeError', message: /unknown option 'norml'/ });
    assert.throws(() => ib.surfacePath(g, [0, 0], [0.5, 0, 0]), { name: 'TypeError', message: /surfacePath: from must be an \[x, y, z\] point/ });
    assert.throws(() => ib.surfacePath(g, [0, NaN, 0], [0.5, 0, 0]), { name: 'RangeError', message: /surfacePath: from\[1\] must be finite/ });
    assert.throws(() => ib.downhillPath(g, [0, 0, 0], { gravity: [0, 0, 0] }), /downhillPath: options\.gravity must be non-zero/);
    assert.throws(() => ib.downhillPath(g, [0, 0, 0], { maxSteps: 0 }), /downhillPath: options\.maxSteps must be >= 1/);
    assert.throws(() => ib.surfacePath({ positions: [[0, 0, 0], [1, 0, 0], [2, 0, 0]], triangles: [[0, 1, 2]] }, [0, 0, 0], [1, 0, 0]),
      { name: 'RangeError', message: /surfacePath: mesh is degenerate: every one of its 1 triangles has zero area/ });
    assert.throws(() => ib.surfacePath({ positions: [[0, 0, 0]] }, [0, 0, 0], [1, 0, 0]), { name: 'TypeError', message: /surfacePath: mesh must be a mesh/ });
  } finally {
    g.dispose();
  }
  const d = ib.cube();
  d.dispose();
  assert.throws(() => ib.surfacePath(d, [0.5, 0, 0], [0, 0.5, 0]), { message: 'surfacePath: this Mesh has been disposed' });
});
