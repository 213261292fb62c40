// SPDX-License-Identifier: MIT
// Deformations through the package: warp against EQ 64 at hop counts found here by a
// breadth-first search of the triangles, taper / twist / bend against their closed forms
// (Barr's bend: the axis on a circle, its length kept, continuous at the region's limits),
// chains equal to steps in sequence, the grid deformer against EQ 65's worked example and
// affine reproduction, the polyline deformer reproducing and carrying rigid motions, and
// bad input (types, shapes, degenerate set-ups) with its messages.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

const at3 = (flat, i) => Array.from(flat.subarray(3 * i, 3 * i + 3));
const dist = (a, b) => Math.hypot(...a.map((v, i) => v - b[i]));

// A strip of 2 x (m + 1) vertices along x, two triangles per square.
function strip(m) {
  const positions = [], triangles = [];
  for (let i = 0; i <= m; i++) positions.push([i, 0, 0], [i, 1, 0]);
  for (let i = 0; i < m; i++) triangles.push([2 * i, 2 * i + 2, 2 * i + 1], [2 * i + 2, 2 * i + 3, 2 * i + 1]);
  return { positions, triangles };
}

function hopsFrom(mesh, seed) {
  const n = mesh.positions.length;
  const adj = Array.from({ length: n }, () => new Set());
  for (const t of mesh.triangles) for (let e = 0; e < 3; e++) { adj[t[e]].add(t[(e + 1) % 3]); adj[t[(e + 1) % 3]].add(t[e]); }
  const h = new Array(n).fill(-1);
  h[seed] = 0;
  const queue = [seed];
  while (queue.length) { const v = queue.shift(); for (const w of adj[v]) if (h[w] < 0) { h[w] = h[v] + 1; queue.push(w); } }
  return h;
}

const S = (x, k) => (k >= 0 ? 1 - x ** (k + 1) : (1 - x) ** (1 - k));

describe('warp (Fig. 82, EQ 64)', () => {
  test('hops: each vertex moves by S(i / (n + 1)) of the displacement', () => {
    const mesh = strip(8);
    const seed = 8;  // (4, 0)
    const h = hopsFrom(mesh, seed);
    const before = JSON.stringify(mesh);
    for (const [n, k] of [[2, 0], [3, 1.5], [3, -2], [0, 0]]) {
      const out = ib.warp(mesh, seed, [0, 0, 2], { hops: n, k });
      const w = ib.warpWeights(mesh, seed, { hops: n, k });
      assert.ok(out instanceof Float64Array && out.length === 3 * mesh.positions.length);
      mesh.positions.forEach((p, i) => {
        const s = h[i] > n ? 0 : S(h[i] / (n + 1), k);
        close(w[i], s, 1e-14, `n ${n} k ${k} weight ${i}`);
        close(at3(out, i), [p[0], p[1], p[2] + 2 * s], 1e-14, `n ${n} k ${k} vertex ${i}`);
      });
    }
    assert.equal(JSON.stringify(mesh), before, 'input untouched');
  });

  test('radius: S(d / r), euclidean (bare points too) and along edges', () => {
    const mesh = strip(6);
    const seed = 0, r = 2.5;
    const w = ib.warpWeights(mesh, seed, { radius: r, k: -1 });
    const wp = ib.warpWeights(new Float64Array(mesh.positions.flat()), seed, { radius: r, k: -1 });
    mesh.positions.forEach((p, i) => {
      const d = dist(p, mesh.positions[seed]);
      close(w[i], d < r ? S(d / r, -1) : 0, 1e-14, `weight ${i}`);
      close(wp[i], w[i], 0, `points ${i}`);
    });
    // Along edges from (1, 0) (vertex 2): the diagonals run from (i + 1, 0) to (i, 1), so
    // (0, 1) is sqrt 2 away, (2, 1) is 2 (two sides) and (3, 1) is 3 > r.
    const we = ib.warpWeights(mesh, 2, { radius: r, metric: 'edges' });
    close(we[1], 1 - Math.SQRT2 / r, 1e-14, 'edges (0, 1)');
    close(we[5], 1 - 2 / r, 1e-14, 'edges (2, 1)');
    close(we[4], 1 - 1 / r, 1e-14, 'edges (2, 0)');
    assert.equal(we[7], 0, '(3, 1) is 3 > r along edges');
    assert.ok(ib.warpWeights(mesh, 2, { radius: r })[7] > 0, '(3, 1) is sqrt 5 < r in space');
  });

  test('warpAttenuation is EQ 64 with the exponent 1 - k for k < 0', () => {
    close(ib.warpAttenuation(0.5, 1), 0.75, 1e-15);
    close(ib.warpAttenuation(0.5, -1), 0.25, 1e-15);
    close(ib.warpAttenuation(0.3, 0), 0.7, 1e-15);
    close(ib.warpAttenuation(0.3, -1e-12), 0.7, 1e-10);  // continuous in k
    close(ib.warpAttenuation(1.7, 2), 0, 0);
  });
});

describe('global deformations (Barr 1984, Figs. 90-92, EQ 66)', () => {
  const box = [];
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) for (let k = 0; k < 4; k++) box.push([i / 3 - 0.5, j - 1, k / 2 - 0.25]);

  test('taper: linear profile, flat input, any axis', () => {
    const out = ib.taper(box, { profile: [[-0.25, 1], [1.25, 0.25]] });
    box.forEach((p, i) => {
      const f = 1 + ((p[2] + 0.25) / 1.5) * (0.25 - 1);
      close(at3(out, i), [f * p[0], f * p[1], p[2]], 1e-14, `taper ${i}`);
    });
    const flat = Float64Array.from(box.flat());
    close(ib.taper(flat, { profile: [[-0.25, 1], [1.25, 0.25]] }), out, 0, 'flat input');
    assert.deepEqual(Array.from(flat), box.flat(), 'input untouched');
    // Along x through (0, 1, 0): the same taper with coordinates permuted (z, x, y) -> (x, y, z).
    const perm = box.map(([x, y, z]) => [z, x + 1, y]);
    const px = ib.taper(perm, { axis: 'x', origin: [0, 1, 0], profile: [[-0.25, 1], [1.25, 0.25]] });
    box.forEach((p, i) => {
      const o = at3(out, i);
      close(at3(px, i), [o[2], o[0] + 1, o[1]], 1e-14, `axis x ${i}`);
    });
    // Smooth: through the keys, no overshoot.
    const sm = ib.taper([[1, 0, 0.5], [1, 0, 1], [1, 0, 1.5]], { profile: [[0, 1], [1, 0.5], [2, 0.4]], interpolation: 'smooth' });
    close(sm[3], 0.5, 1e-15, 'key');
    assert.ok(sm[0] < 1 && sm[0] > 0.5 && sm[6] < 0.5 && sm[6] > 0.4, 'monotone between keys');
  });

  test('twist: rotation by rate * a about the axis', () => {
    const out = ib.twist(box, { rate: 1.1 });
    box.forEach(([x, y, z], i) => {
      const t = 1.1 * z;
      close(at3(out, i), [x * Math.cos(t) - y * Math.sin(t), x * Math.sin(t) + y * Math.cos(t), z], 1e-14, `twist ${i}`);
    });
    // About -z the turn is the other way.
    const back = ib.twist(box, { rate: 1.1, axis: [0, 0, -1] });
    box.forEach(([x, y, z], i) => {
      const t = 1.1 * z;
      close(at3(back, i), [x * Math.cos(t) - y * Math.sin(t), x * Math.sin(t) + y * Math.cos(t), z], 1e-14, `twist -z ${i}`);
    });
  });

  test('bend: the axis on a circle of radius 1/k, its length kept, C0 and C1 at the limits', () => {
    const k = 1.2, y0 = 0.3, region = [-0.5, 1.5];
    const N = 4000;
    const axis = Array.from({ length: N + 1 }, (_, i) => [0, -2 + (5 * i) / N, 0]);
    const out = ib.bend(axis, { rate: k, center: y0, region });
    let L = 0;
    for (let i = 0; i < N; i++) L += dist(at3(out, i + 1), at3(out, i));
    // Chords under-measure the arc by L (k h)^2 / 24 ~ 2e-7 at this step h = 5 / N.
    close(L, 5, 5e-7, 'length');
    axis.forEach(([, y], i) => {
      if (y < region[0] || y > region[1]) return;
      const t = k * (y - y0);
      close(at3(out, i), [0, Math.sin(t) / k + y0, (1 - Math.cos(t)) / k], 1e-13, `circle ${i}`);
    });
    const h = 1e-6;
    for (const lim of region) {
      const [a, b, c] = [lim - h, lim, lim + h].map((y) => at3(ib.bend([[0, y, 0]], { rate: k, center: y0, region }), 0));
      close(a, b, 2e-6, 'C0 below');
      close(c, b, 2e-6, 'C0 above');
      close(b.map((v, i) => (v - a[i]) / h), c.map((v, i) => (v - b[i]) / h), 1e-5, 'C1');
    }
    // Bending along x towards +y with a tilted direction (made perpendicular).
    const bx = ib.bend([[1, 0, 0]], { axis: 'x', direction: [1, 1, 0], rate: Math.PI / 2, region: [0, 1] });
    close(bx, [2 / Math.PI, 2 / Math.PI, 0], 1e-14, 'quarter circle about x');
    close(ib.bend(box, {}), Float64Array.from(box.flat()), 0, 'rate 0 is the identity');
  });

  test('deformChain equals the steps in sequence', () => {
    const steps = [
      { type: 'taper', axis: 'y', profile: [[-1, 1], [2, 0.5]] },
      { type: 'twist', axis: 'y', rate: 0.7 },
      { type: 'bend', rate: 0.8, region: [-1, 1] },
    ];
    const seq = ib.bend(ib.twist(ib.taper(box, { axis: 'y', profile: [[-1, 1], [2, 0.5]] }), { axis: 'y', rate: 0.7 }), { rate: 0.8, region: [-1, 1] });
    close(ib.deformChain(box, steps), seq, 1e-15, 'chain');
    close(ib.deformChain(box, []), Float64Array.from(box.flat()), 0, 'empty chain');
  });
});

describe('grid deformer (Figs. 84-86, EQ 65)', () => {
  test('EQ 65 example, rest grid reproduces, affine maps reproduced, embed', () => {
    disposing(ib.gridDeformer({ cells: [1, 1] }), (g) => {
      const P = { '00': [0.1, -0.2], 10: [2, 0.3], '01': [-0.5, 1.5], 11: [1.7, 2.2] };
      g.setVertex(0, 0, P['00']); g.setVertex(1, 0, P[10]); g.setVertex(0, 1, P['01']); g.setVertex(1, 1, P[11]);
      const e = [0, 1].map((c) => 0.6 * 0.7 * P['00'][c] + 0.6 * 0.3 * P['01'][c] + 0.4 * 0.7 * P[10][c] + 0.4 * 0.3 * P[11][c]);
      close(g.deform([[0.4, 0.3]]), e, 1e-15, 'EQ 65');
      assert.deepEqual(g.vertex(1, 1), P[11]);
      assert.deepEqual(g.restVertex(1, 1), [1, 1]);
    });
    disposing(ib.gridDeformer({ origin: [-2, 1], size: [4, 2], cells: [4, 2] }), (g) => {
      assert.deepEqual(g.cells, [4, 2]);
      assert.equal(g.vertices().length, 2 * 5 * 3);
      const pts = Array.from({ length: 30 }, (_, i) => [-2 + 4 * ((i * 0.37) % 1), 1 + 2 * ((i * 0.61) % 1)]);
      close(g.deform(pts), pts.flat(), 1e-14, 'rest');
      const A = ([x, y]) => [1.3 * x - 0.2 * y + 1, 0.4 * x + 0.9 * y - 2];
      const v = g.vertices();
      const moved = [];
      for (let i = 0; i < v.length; i += 2) moved.push(...A([v[i], v[i + 1]]));
      g.setVertices(new Float64Array(moved));
      assert.equal(g.embed(pts), 30);
      close(g.deformed(), pts.flatMap(A), 1e-13, 'affine');
      close(g.deform([[-3, 0]]), [-3, 0], 0, 'outside kept');
      g.reset();
      close(g.deformed(), pts.flat(), 1e-14, 'reset');
    });
    disposing(ib.gridDeformer({ cells: [1, 1], outside: 'extrapolate' }), (g) => {
      g.setVertex(1, 0, [2, 0]); g.setVertex(1, 1, [2, 1]);  // stretched 2x in x
      close(g.deform([[1.5, 0.5], [-1, 0.5]]), [3, 0.5, -2, 0.5], 1e-15, 'extrapolated');
      assert.equal(g.outside, 'extrapolate');
    });
  });
});

describe('polyline deformer (Figs. 87-89)', () => {
  const line = [[0, 0], [2, 0.5], [3, 2], [5, 2.5]];
  const figure = Array.from({ length: 40 }, (_, i) => [0.2 + 4.6 * ((i * 0.29) % 1), 1.2 + 1.6 * (((i * 0.53) % 1) - 0.5)]);

  test('the rest polyline reproduces; a rigid motion moves the figure rigidly', () => {
    disposing(ib.polylineDeformer(line), (d) => {
      assert.equal(d.vertexCount, 4);
      close(d.polyline(), line.flat(), 0, 'polyline');
      close(d.deform(figure, line), figure.flat(), 1e-11, 'reproduction');
      const c = Math.cos(1.1), s = Math.sin(1.1);
      const R = ([x, y]) => [c * x - s * y - 1, s * x + c * y + 3];
      close(d.deform(figure, line.map(R)), figure.flatMap(R), 1e-10, 'rigid');
      assert.equal(d.embed(figure), 40);
      close(d.deformed(line.map(R)), figure.flatMap(R), 1e-10, 'embedded');
      const r = d.regions([[1, 0.25], [1, -1]]);
      assert.ok(r.segment instanceof Int32Array);
      assert.deepEqual(Array.from(r.segment), [0, 0]);
      close(r.offset[0], 0, 1e-15, 'on the segment');
      const b = d.boundaries();
      close([b[0], b[1]], [-0.5 / Math.hypot(2, 0.5), 2 / Math.hypot(2, 0.5)], 1e-15, 'end perpendicular');
    });
  });

  test('a straight segment stretched: along scales, offset kept', () => {
    disposing(ib.polylineDeformer([[0, 0], [1, 0]]), (d) => {
      close(d.deform([[0.25, 0.5], [1.5, -1]], [[0, 0], [0, 3]]), [-0.5, 0.75, 1, 4.5], 1e-15, 'stretched and turned');
    });
  });
});

describe('bad input', () => {
  test('warp', () => {
    const mesh = strip(2);
    throwsExactly(() => ib.warp(mesh, 6, [0, 0, 1]), RangeError, /^warp: seed must be a vertex index < 6 \(got 6\)/);
    throwsExactly(() => ib.warp(mesh, -1, [0, 0, 1]), RangeError, /^warp: seed must be >= 0/);
    throwsExactly(() => ib.warp({ positions: [], triangles: [] }, 0, [0, 0, 1]), RangeError, /triangles must hold at least one triangle/);
    throwsExactly(() => ib.warp(mesh, 0, [0, 1]), RangeError, /^warp: displacement must have 3 numbers/);
    throwsExactly(() => ib.warp(mesh, 0, [0, 0, 1], { hops: 1, radius: 2 }), TypeError, /give options.hops or options.radius, not both/);
    throwsExactly(() => ib.warp(mesh, 0, [0, 0, 1], { radius: 0 }), RangeError, /^warp: options.radius must be a finite number > 0/);
    throwsExactly(() => ib.warp(mesh, 0, [0, 0, 1], { hop: 1 }), TypeError, /^warp: unknown option 'hop'/);
    throwsExactly(() => ib.warp(mesh.positions, 0, [0, 0, 1], { hops: 2 }), TypeError, /bare points need options.radius/);
    throwsExactly(() => ib.warp({ positions: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 5]] }, 0, [0, 0, 1]), RangeError, /triangles\[0\] has index 5/);
    throwsExactly(() => ib.warpWeights(mesh, 0, { radius: 1, metric: 'geodesic' }), RangeError, /options.metric must be one of 'euclidean', 'edges'/);
  });

  test('global deformations', () => {
    throwsExactly(() => ib.taper([[0, 0], [1, 1]]), RangeError, /^taper: vertices must be 3D points \(got 2 coordinates\)/);
    throwsExactly(() => ib.taper(new Float64Array(4)), RangeError, /^taper: vertices has 4 numbers, not a multiple of dim = 3/);
    throwsExactly(() => ib.taper([[0, 0, NaN]]), RangeError, /^taper: vertices\[0\]\[2\] must be finite/);
    throwsExactly(() => ib.taper([[0, 0, 0]], { profile: [[1, 1], [0, 2]] }), RangeError, /^taper: profile keys must have strictly increasing axis coordinates/);
    throwsExactly(() => ib.taper([[0, 0, 0]], { profile: [] }), RangeError, /^taper: profile needs at least 1 key/);
    throwsExactly(() => ib.taper([[0, 0, 0]], { axis: 'w' }), RangeError, /^taper: options.axis must be 'x', 'y', 'z' or an \[x, y, z\] direction \(got 'w'\)/);
    throwsExactly(() => ib.twist([[0, 0, 0]], { axis: [0, 0, 0] }), RangeError, /^twist: options.axis must be a non-zero direction/);
    throwsExactly(() => ib.twist([[0, 0, 0]], { rate: '1' }), TypeError, /^twist: options.rate must be a number/);
    throwsExactly(() => ib.twist([[0, 0, 0]], { profile: [[0, 1]] }), TypeError, /^twist: unknown option 'profile'/);
    throwsExactly(() => ib.bend([[0, 0, 0]], { direction: 'y' }), RangeError, /^bend: direction must not be parallel to the axis/);
    throwsExactly(() => ib.bend([[0, 0, 0]], { region: [2, 1] }), RangeError, /^bend: region must be \[min, max\] with min <= max \(got \[2, 1\]\)/);
    throwsExactly(() => ib.deformChain([[0, 0, 0]], [{ type: 'squash' }]), RangeError, /^deformChain: steps\[0\].type must be one of 'taper', 'twist', 'bend'/);
    throwsExactly(() => ib.deformChain([[0, 0, 0]], {}), TypeError, /^deformChain: steps must be an array/);
  });

  test('grid and polyline deformers', () => {
    throwsExactly(() => ib.gridDeformer({ size: [0, 1] }), RangeError, /^gridDeformer: size must be finite and > 0/);
    throwsExactly(() => ib.gridDeformer({ cells: [0, 3] }), RangeError, /^gridDeformer: cellsX must be an integer in 1\.\.1024 \(got 0\)/);
    throwsExactly(() => ib.gridDeformer({ cells: [1.5, 3] }), RangeError, /^gridDeformer: options.cells\[0\] must be an integer/);
    throwsExactly(() => ib.gridDeformer({ outside: 'clamp' }), RangeError, /options.outside must be one of 'keep', 'extrapolate'/);
    disposing(ib.gridDeformer({ cells: [2, 2] }), (g) => {
      throwsExactly(() => g.setVertex(3, 0, [0, 0]), RangeError, /^GridDeformer.setVertex: i must be an integer in 0\.\.2 \(got 3\)/);
      throwsExactly(() => g.setVertices([[0, 0]]), RangeError, /vertices must hold \(cellsX \+ 1\) \(cellsY \+ 1\) = 9 points \(got 1\)/);
      throwsExactly(() => g.deform([[0, 0, 0]]), RangeError, /^GridDeformer.deform: points must be 2D points/);
    });
    const g = ib.gridDeformer();
    g.dispose();
    throwsExactly(() => g.deform([[0, 0]]), Error, /GridDeformer.deform: this GridDeformer has been disposed/);
    throwsExactly(() => ib.polylineDeformer([[0, 0]]), RangeError, /^polylineDeformer: polyline needs at least 2 vertices \(got 1\)/);
    throwsExactly(() => ib.polylineDeformer([[0, 0], [0, 0]]), RangeError, /polyline\[0\] and \[1\] must be distinct vertices/);
    throwsExactly(() => ib.polylineDeformer([[0, 0], [1, 0], [0, 0]]), RangeError, /polyline\[1\] turns back by 180 degrees/);
    disposing(ib.polylineDeformer([[0, 0], [1, 0], [2, 1]]), (d) => {
      throwsExactly(() => d.deform([[0, 0]], [[0, 0], [1, 0]]), RangeError, /newPolyline must have the rest polyline's 3 vertices \(got 2\)/);
      throwsExactly(() => d.deform([[0, 0]], 'line'), TypeError, /^PolylineDeformer.deform: newPolyline must be an array/);
    });
  });
});
