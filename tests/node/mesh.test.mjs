// SPDX-License-Identifier: MIT
// ib.mesh and the generators through the package: topology counts from closed forms
// (V - E + F = 2 for cube / sphere / capped cylinder, 0 for a torus, 1 for a grid; grid
// boundary 2 (nx + nz)), normals against cross products computed here, terrainHeight against
// the terrain's vertices, the duck-typed mesh data path, errors and lifetime.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { Mesh } from 'inbetween';
import { checkNoLeaks, ib } from './helpers.mjs';
import { meshArrays } from '../../wasm/js/meshdata.js';

checkNoLeaks();

const using = (mesh, f) => { try { return f(mesh); } finally { mesh.dispose(); } };

test('closed generators: Euler characteristic, closed and manifold, normals sum to zero', () => {
  const cases = [
    [() => ib.cube({ size: 2, subdivisions: 3 }), 2],
    [() => ib.uvSphere({ radius: 1, segments: 12, rings: 6 }), 2],
    [() => ib.cylinder({ radius: 0.5, height: 1, segments: 10, stacks: 2 }), 2],
    [() => ib.torus({ majorRadius: 1, minorRadius: 0.3, radial: 12, tubular: 8 }), 0],
  ];
  for (const [make, euler] of cases) using(make(), (m) => {
    assert.ok(m instanceof Mesh);
    const t = m.topology();
    assert.equal(t.eulerCharacteristic, euler);
    assert.equal(t.closed, true);
    assert.equal(t.manifold, true);
    assert.equal(t.components, 1);
    assert.equal(t.boundaryEdges, 0);
    assert.equal(2 * t.edges, 3 * m.triangleCount);
    // sum of (b - a) x (c - a) over a closed surface is 0; each face normal matches it
    const p = m.positions, tr = m.triangles, fn = m.faceNormals();
    const s = [0, 0, 0];
    let area = 0;
    for (let i = 0; i < m.triangleCount; i++) {
      const [a, b, c] = [tr[3 * i], tr[3 * i + 1], tr[3 * i + 2]].map((v) => [p[3 * v], p[3 * v + 1], p[3 * v + 2]]);
      const u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
      const l = Math.hypot(...n);
      area += l / 2;
      for (let k = 0; k < 3; k++) {
        s[k] += n[k];
        assert.ok(Math.abs(fn[3 * i + k] - n[k] / l) < 1e-12);
      }
    }
    assert.ok(Math.hypot(...s) < 1e-12 * area);
  });
});

test('plane grid and terrain: boundary, Euler 1, heights from terrainHeight', () => {
  using(ib.planeGrid({ width: 3, depth: 2, nx: 4, nz: 5 }), (g) => {
    assert.equal(g.vertexCount, 30);
    assert.equal(g.triangleCount, 40);
    const t = g.topology();
    assert.equal(t.boundaryEdges, 18);
    assert.equal(t.eulerCharacteristic, 1);
    assert.equal(t.closed, false);
    assert.deepEqual(g.bounds(), { min: [-1.5, 0, -1], max: [1.5, 0, 1] });
    for (const v of g.vertexNormals().filter((_, i) => i % 3 === 1)) assert.equal(v, 1);
  });
  const opts = { size: 6, resolution: 12, seed: 42 };
  using(ib.terrain(opts), (m) => {
    assert.equal(m.vertexCount, 13 * 13);
    assert.equal(m.topology().boundaryEdges, 48);
    for (let i = 0; i < m.vertexCount; i++) {
      const [x, y, z] = m.positions.subarray(3 * i, 3 * i + 3);
      assert.equal(y, ib.terrainHeight(opts, x, z));
      assert.ok(Math.abs(y) <= 0.75);
    }
    const again = ib.terrain(opts);
    assert.deepEqual(again.positions, m.positions);
    again.dispose();
  });
  assert.notEqual(ib.terrainHeight({ seed: 1 }, 0.3, 0.7), ib.terrainHeight({ seed: 2 }, 0.3, 0.7));
});

test('ib.mesh: nested or flat input, copies, neighbours symmetric, closestPoint, duck typing', () => {
  const positions = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]];
  const triangles = [[0, 1, 2], [0, 2, 3]];
  using(ib.mesh(positions, triangles), (m) => {
    assert.deepEqual(Array.from(m.positions), positions.flat());
    assert.deepEqual(Array.from(m.triangles), triangles.flat());
    assert.deepEqual(Array.from(m.neighbours()), [-1, -1, 1, 0, -1, -1]);
    const c = m.closestPoint([0.25, 0.75, 2]);
    // The projection onto the triangle's plane, to round-off (the plane-frame solve rounds).
    [0.25, 0.75, 0].forEach((v, k) => assert.ok(Math.abs(c.point[k] - v) <= 1e-15, `point[${k}] = ${c.point[k]}`));
    assert.equal(c.triangle, 1);
    assert.equal(c.distance, 2);
    assert.equal(m.prepare(), m);
    const a = meshArrays('x', 'mesh', m);  // a Mesh passes as plain mesh data
    assert.equal(a.positions.length, 12);
    assert.equal(a.triangles.length, 6);
    positions[0][0] = 9;  // inputs were copied
    assert.equal(m.positions[0], 0);
  });
  using(ib.mesh(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0, 1]), new Uint32Array([0, 2, 1])), (m) => {
    assert.deepEqual(Array.from(m.faceNormals()), [0, 1, 0]);
  });
});

test('bad meshes and options throw with messages', () => {
  assert.throws(() => ib.mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 5]]), { name: 'RangeError', message: /mesh: triangles\[0\] has index 5 \(only 3 positions\)/ });
  assert.throws(() => ib.mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], []), { name: 'RangeError', message: /mesh: triangles must hold at least one triangle/ });
  assert.throws(() => ib.mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 1]]), /must use three distinct vertices/);
  assert.throws(() => ib.mesh([[0, 0, NaN], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]]), { name: 'RangeError', message: /must be finite/ });
  assert.throws(() => ib.mesh('x', [[0, 1, 2]]), { name: 'TypeError' });
  assert.throws(() => ib.terrain({ resolution: 0 }), { name: 'RangeError', message: /terrain: resolution must be an integer in 1\.\.2048 \(got 0\)/ });
  assert.throws(() => ib.terrain({ resolutoin: 8 }), { name: 'TypeError', message: /terrain: unknown option 'resolutoin'/ });
  assert.throws(() => ib.terrain({ seed: -1 }), { name: 'RangeError', message: /options\.seed must be an integer in \[0, 2\^32\) \(got -1\)/ });
  assert.throws(() => ib.terrainHeight({}, 'a', 0), { name: 'TypeError', message: /terrainHeight: x must be a number/ });
  assert.throws(() => ib.uvSphere({ segments: 2 }), /uvSphere: segments must be an integer in 3\.\.4096 \(got 2\)/);
  assert.throws(() => ib.torus({ majorRadius: 0.2 }), /torus: majorRadius must be finite and > minorRadius/);
  assert.throws(() => ib.cylinder({ capped: 1 }), { name: 'TypeError', message: /cylinder: options\.capped must be a boolean/ });
  assert.throws(() => ib.cube({ size: 0 }), /cube: size must be a finite number > 0 \(got 0\)/);
  assert.throws(() => ib.planeGrid({ nx: 1.5 }), /planeGrid: options\.nx must be an integer/);
  const m = ib.cube();
  m.dispose();
  assert.equal(m.disposed, true);
  assert.throws(() => m.topology(), { name: 'Error', message: 'Mesh.topology: this Mesh has been disposed' });
  m.dispose();
});
