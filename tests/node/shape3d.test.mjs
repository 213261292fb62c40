// SPDX-License-Identifier: MIT
// 3D shape interpolation through the package (Figs. 114-124). Expected values: a box's
// largest inscribed ball (the kernel LP's optimum), the cube's faces (|coordinate| = 1/2 at
// t = 0), a convex polytope's face planes (on B's surface at t = 1: max signed plane distance
// 0), divergence-theorem volumes (a refinement keeps the volume), and edge counting for the
// Euler characteristic, all computed here independently of the library.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { checkNoLeaks, ib } from './helpers.mjs';

checkNoLeaks();

// Disposed when the test ends (Node 20 has no `using`).
function keep(t, obj) {
  t.after(() => obj.dispose());
  return obj;
}

function volume({ positions: p, triangles: t }) {
  let v = 0;
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i] * 3, t[i + 1] * 3, t[i + 2] * 3];
    v += p[a] * (p[b + 1] * p[c + 2] - p[b + 2] * p[c + 1]) - p[a + 1] * (p[b] * p[c + 2] - p[b + 2] * p[c]) +
      p[a + 2] * (p[b] * p[c + 1] - p[b + 1] * p[c]);
  }
  return v / 6;
}

// V - E + F, closed (every edge used once each way) and no zero-area triangle.
function topology({ positions: p, triangles: t }) {
  const directed = new Set();
  let minArea = Infinity;
  for (let i = 0; i < t.length; i += 3) {
    for (let k = 0; k < 3; k++) directed.add(`${t[i + k]},${t[i + (k + 1) % 3]}`);
    const [a, b, c] = [t[i] * 3, t[i + 1] * 3, t[i + 2] * 3];
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    minArea = Math.min(minArea, Math.hypot(u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]) / 2);
  }
  let closed = directed.size === t.length;
  for (const e of directed) {
    const [a, b] = e.split(',');
    if (!directed.has(`${b},${a}`)) closed = false;
  }
  const used = new Set(t);
  return { closed, euler: used.size - directed.size / 2 + t.length / 3, minArea };
}

// Total spherical area of a sphere map's triangles, each required positive (no fold-over):
// 4 pi when they tile the sphere once (Van Oosterom-Strackee excess).
function sphereCover(u, tris) {
  let total = 0;
  for (let i = 0; i < tris.length; i += 3) {
    const [a, b, c] = [tris[i] * 3, tris[i + 1] * 3, tris[i + 2] * 3];
    const det = u[a] * (u[b + 1] * u[c + 2] - u[b + 2] * u[c + 1]) - u[a + 1] * (u[b] * u[c + 2] - u[b + 2] * u[c]) +
      u[a + 2] * (u[b] * u[c + 1] - u[b + 1] * u[c]);
    assert.ok(det > 0, `triangle ${i / 3} flipped`);
    const dot = (x, y) => u[x] * u[y] + u[x + 1] * u[y + 1] + u[x + 2] * u[y + 2];
    total += 2 * Math.atan2(det, 1 + dot(a, b) + dot(b, c) + dot(c, a));
  }
  return total;
}

// A tube bent through 270 degrees (a thick C): genus 0, far from star-shaped.
function bentTube() {
  const bent = ib.cylinder({ radius: 0.25, height: 4, segments: 16, stacks: 24 });
  const bp = Float64Array.from(bent.positions);
  for (let i = 0; i < bp.length; i += 3) {
    const a = (bp[i + 1] / 4) * 1.5 * Math.PI, r = 1 + bp[i];
    bp[i] = r * Math.cos(a);
    bp[i + 1] = r * Math.sin(a);
  }
  const mesh = { positions: bp, triangles: Uint32Array.from(bent.triangles) };
  bent.dispose();
  return mesh;
}

// A convex polytope's outward face planes (unit normal, offset).
function planes({ positions: p, triangles: t }) {
  const out = [];
  for (let i = 0; i < t.length; i += 3) {
    const [a, b, c] = [t[i] * 3, t[i + 1] * 3, t[i + 2] * 3];
    const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
    const w = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
    const n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
    const l = Math.hypot(...n);
    if (l < 1e-14) continue;
    out.push([n[0] / l, n[1] / l, n[2] / l, (n[0] * p[a] + n[1] * p[a + 1] + n[2] * p[a + 2]) / l]);
  }
  return out;
}
// On a convex polytope's surface: the largest signed plane distance is 0.
function offSurface(positions, pl) {
  let worst = 0;
  for (let i = 0; i < positions.length; i += 3) {
    let m = -Infinity;
    for (const [nx, ny, nz, d] of pl) m = Math.max(m, nx * positions[i] + ny * positions[i + 1] + nz * positions[i + 2] - d);
    worst = Math.max(worst, Math.abs(m));
  }
  return worst;
}

test('starKernel: a box gives its largest inscribed ball; the vase is not star-shaped', (t) => {
  const cube = keep(t, ib.cube({ size: 1, subdivisions: 2 }));
  const k = ib.starKernel(cube);
  assert.equal(k.starShaped, true);
  assert.ok(Math.abs(k.clearance - 0.5) < 1e-9);
  assert.ok(Math.hypot(...k.point) < 1e-9);
  assert.ok(Object.isFrozen(k));
  assert.equal(ib.starKernel(ib.vase()).starShaped, false);
  assert.equal(ib.starKernel(ib.starShape({ spikes: 8, spike: 1.5 })).starShaped, true);
  assert.equal(ib.starKernel(ib.character({ directions: 642 })).starShaped, true);
});

test('starInterpolator: on A at 0 and on B at 1 along the same rays', (t) => {
  const cube = keep(t, ib.cube({ size: 1, subdivisions: 3 }));
  const sphere = keep(t, ib.uvSphere({ radius: 0.8, segments: 16, rings: 8 }));
  const s = keep(t, ib.starInterpolator(cube, sphere, { directions: 642 }));
  assert.equal(s.vertexCount, 642);
  assert.equal(s.triangleCount, 1280);
  const m0 = s.at(0), m1 = s.at(1);
  assert.ok(m0.positions instanceof Float64Array && m0.triangles instanceof Uint32Array);
  for (let i = 0; i < m0.positions.length; i += 3) {
    const c = Math.max(Math.abs(m0.positions[i]), Math.abs(m0.positions[i + 1]), Math.abs(m0.positions[i + 2]));
    assert.ok(Math.abs(c - 0.5) < 1e-9, `vertex ${i / 3} off the cube: ${c}`);
  }
  assert.ok(offSurface(m1.positions, planes(sphere)) < 1e-9);
  const half = s.positionsAt(0.5, new Float64Array(642 * 3));
  for (let i = 0; i < half.length; i++) assert.ok(Math.abs(half[i] - (m0.positions[i] + m1.positions[i]) / 2) < 1e-12);
  const top = topology(s.at(0.3));
  assert.equal(top.closed, true);
  assert.equal(top.euler, 2);
  assert.ok(volume(s.at(0.7)) > 0);
  assert.throws(() => s.at(2), { name: 'RangeError', message: /t must lie in \[0, 1\]/ });
  assert.throws(() => s.at(1 + 1e-11), { name: 'RangeError', message: /t must lie in \[0, 1\]/ });
  // Round-off past an end is the end (the domain rule of docs/js-api.md#errors).
  assert.deepEqual(s.at(1 + 5e-13).positions, m1.positions);
  assert.deepEqual(s.positionsAt(-5e-13), m0.positions);
});

test('axialInterpolator: slices at even heights on both objects, rays and contours', (t) => {
  const cyl = keep(t, ib.cylinder({ radius: 0.5, height: 2, segments: 32, stacks: 4 }));
  const vase = ib.vase({ height: 2, segments: 24, stacks: 24 });
  for (const sampling of ['rays', 'contours']) {
    const ax = keep(t, ib.axialInterpolator(cyl, vase, { slices: 10, rays: 16, sampling }));
    assert.equal(ax.vertexCount, 162);
    assert.ok(Math.abs(Math.abs(ax.frameA.z[1]) - 1) < 1e-9);
    const m0 = ax.at(0);
    for (let i = 0; i < 10; i++)
      for (let j = 0; j < 16; j++) {
        const v = (1 + i * 16 + j) * 3;
        assert.ok(Math.abs(m0.positions[v + 1] - (-1 + ((i + 0.5) * 2) / 10)) < 1e-9);
        const r = Math.hypot(m0.positions[v], m0.positions[v + 2]);
        // On the 32-gon prism: between its inradius and circumradius.
        assert.ok(r >= 0.5 * Math.cos(Math.PI / 32) - 1e-9 && r <= 0.5 + 1e-9, `radius ${r}`);
      }
    const top = topology(ax.at(0.5));
    assert.equal(top.closed, true);
    assert.equal(top.euler, 2);
  }
  assert.throws(() => ib.axialInterpolator(cyl, vase, { sampling: 'slices' }), { name: 'RangeError', message: /^axialInterpolator: options.sampling must be one of 'rays', 'contours' \(got 'slices'\)$/ });
  assert.throws(() => ib.axialInterpolator(cyl, vase, { slice: 4 }), { name: 'TypeError', message: /unknown option 'slice'/ });
  assert.throws(() => ib.axialInterpolator(cyl, vase, { axisA: [0, 0, 0] }), { name: 'RangeError', message: /axis must be a finite non-zero vector/ });
});

test('sphereMapInterpolator: merged topology, A at 0 and B at 1', (t) => {
  const cube = keep(t, ib.cube({ size: 1, subdivisions: 2 }));
  const star = ib.starShape({ radius: 0.6, spikes: 5, spike: 0.7, directions: 162 });
  const s = keep(t, ib.sphereMapInterpolator(cube, star));
  const merged = s.merged();
  const top = topology(merged);
  assert.equal(top.closed, true);
  assert.equal(top.euler, 2);
  assert.ok(top.minArea > 0);
  assert.ok(s.intersections > 0);
  assert.ok(s.vertexCount > 26 + 162);
  for (let i = 0; i < merged.positions.length; i += 3)
    assert.ok(Math.abs(Math.hypot(merged.positions[i], merged.positions[i + 1], merged.positions[i + 2]) - 1) < 1e-9);
  const m0 = s.at(0), m1 = s.at(1);
  assert.ok(offSurface(m0.positions, planes(cube)) < 1e-9);  // every merged vertex on the cube
  assert.ok(Math.abs(volume(m0) - 1) < 1e-9);
  assert.ok(Math.abs(volume(m1) - volume(star)) < 1e-9 * volume(star));
  assert.ok(topology(m0).minArea > 0);
  const { a, b } = s.positions();
  assert.deepEqual(Array.from(m1.positions), Array.from(b));
  assert.deepEqual(Array.from(m0.positions), Array.from(a));
});

test('sphereMap: no flipped triangles; bad inputs say why', (t) => {
  const star = ib.starShape({ directions: 162 });
  const map = ib.sphereMap(star);
  assert.equal(map.method, 'central projection');
  const u = map.positions, tris = star.triangles;
  for (let i = 0; i < tris.length; i += 3) {
    const [a, b, c] = [tris[i] * 3, tris[i + 1] * 3, tris[i + 2] * 3];
    const det = u[a] * (u[b + 1] * u[c + 2] - u[b + 2] * u[c + 1]) - u[a + 1] * (u[b] * u[c + 2] - u[b + 2] * u[c]) +
      u[a + 2] * (u[b] * u[c + 1] - u[b + 1] * u[c]);
    assert.ok(det > 0);
  }
  const torus = keep(t, ib.torus({ radial: 16, tubular: 8 }));
  assert.throws(() => ib.sphereMapInterpolator(star, torus), { name: 'RangeError', message: /meshB must be genus 0 .*got 0/ });
  // A tube bent through 270 degrees: not star-shaped, relaxation does not untangle it (forced,
  // it throws: tested natively, 20000 sweeps take seconds here), the front/back split
  // (Fig. 123) maps it: 'auto' ends there.
  const bentMesh = bentTube();
  assert.throws(() => ib.sphereMap(bentMesh, { mapping: 'central' }), { name: 'RangeError', message: /mesh is not star-shaped/ });
  const bentMap = ib.sphereMap(bentMesh);
  assert.equal(bentMap.mapping, 'split');
  assert.equal(bentMap.method, 'front/back split');
  assert.ok(Math.abs(sphereCover(bentMap.positions, bentMesh.triangles) - 4 * Math.PI) < 1e-9);
  const bs = keep(t, ib.sphereMapInterpolator(bentMesh, star));
  assert.equal(bs.mappingA, 'split');
  assert.equal(bs.mappingB, 'central');
  const btop = topology(bs.merged());
  assert.equal(btop.closed, true);
  assert.equal(btop.euler, 2);
  assert.ok(topology(bs.at(0)).minArea > 0);
  assert.ok(Math.abs(volume(bs.at(0)) - volume(bentMesh)) < 1e-9 * volume(bentMesh));
  assert.ok(Math.abs(volume(bs.at(1)) - volume(star)) < 1e-9 * volume(star));
  assert.throws(() => ib.sphereMap(star, { mapping: 'tutte' }), { name: 'RangeError', message: /^sphereMap: options.mapping must be one of 'auto', 'central', 'relaxation', 'split' \(got 'tutte'\)$/ });
  assert.throws(() => ib.sphereMap(star, { mapping: 2 }), { name: 'TypeError', message: /^sphereMap: options.mapping must be one of .* \(got number "2"\)$/ });
  assert.throws(() => ib.sphereMapInterpolator(star, star, { mappings: 'split' }), { name: 'TypeError', message: /unknown option 'mappings'/ });
  // The vase is not star-shaped either, but relaxation maps it.
  const vase = ib.vase({ segments: 24, stacks: 24 });
  assert.equal(ib.sphereMap(vase).method, 'spherical relaxation');
  const vs = keep(t, ib.sphereMapInterpolator(vase, star));
  assert.ok(Math.abs(volume(vs.at(0)) - volume(vase)) < 1e-9 * volume(vase));
  assert.throws(() => ib.starInterpolator(star, ib.vase()), { name: 'RangeError', message: /meshB is not star-shaped/ });
  const grid = keep(t, ib.planeGrid({ nx: 2, nz: 2 }));
  assert.throws(() => ib.starInterpolator(grid, star), { name: 'RangeError', message: /meshA must be a closed mesh \(\d+ boundary edges\)/ });
  assert.throws(() => ib.starInterpolator({ positions: [], triangles: [] }, star), { name: 'RangeError', message: /at least one triangle/ });
  const twoTets = {
    positions: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], [0, -1, 0], [0, 0, -1]],
    triangles: [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3], [0, 1, 4], [0, 5, 1], [0, 4, 5], [1, 5, 4]],
  };
  assert.throws(() => ib.sphereMapInterpolator(twoTets, star), { name: 'RangeError', message: /meshA must be a manifold mesh/ });
  assert.throws(() => ib.starInterpolator(star), { name: 'TypeError', message: /meshB must be a mesh/ });
  assert.throws(() => ib.starInterpolator(star, star, { rays: 3 }), { name: 'TypeError', message: /unknown option 'rays'/ });
});

test('sphereSplit (Fig. 123): two disks sharing a loop placed by normalized arc length (Fig. 124)', (t) => {
  const cube = keep(t, ib.cube({ size: 1, subdivisions: 3 }));
  for (const mesh of [bentTube(), cube]) {
    const s = ib.sphereSplit(mesh);
    const p = mesh.positions, L = s.loop.length;
    // Each side a disk: V - E + F = 1 over its own triangles, one boundary of L edges.
    for (const side of [0, 1]) {
      const tris = [];
      for (let f = 0; f < s.back.length; f++) if (s.back[f] === side) tris.push(...mesh.triangles.slice(3 * f, 3 * f + 3));
      const directed = new Set();
      for (let i = 0; i < tris.length; i += 3) for (let k = 0; k < 3; k++) directed.add(`${tris[i + k]},${tris[i + (k + 1) % 3]}`);
      let boundary = 0;
      for (const e of directed) {
        const [a, b] = e.split(',');
        if (!directed.has(`${b},${a}`)) boundary++;
      }
      const edges = (directed.size + boundary) / 2;
      assert.equal(new Set(tris).size - edges + tris.length / 3, 1);
      assert.equal(boundary, L);
    }
    // Fig. 124: loop vertex i at angle 2 pi (arc length so far / loop length).
    const len = (i) => { const a = 3 * s.loop[i], b = 3 * s.loop[(i + 1) % L]; return Math.hypot(p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]); };
    let total = 0;
    for (let i = 0; i < L; i++) total += len(i);
    let run = 0;
    for (let i = 0; i < L; i++) {
      assert.ok(Math.abs(s.loopFractions[i] - run / total) < 1e-12);
      const v = s.loop[i], a = 2 * Math.PI * run / total;
      assert.ok(Math.abs(s.plane[2 * v] - Math.cos(a)) < 1e-12 && Math.abs(s.plane[2 * v + 1] - Math.sin(a)) < 1e-12);
      run += len(i);
    }
    const map = ib.sphereMap(mesh, { mapping: 'split' });
    assert.equal(map.mapping, 'split');
    assert.ok(Math.abs(sphereCover(map.positions, mesh.triangles) - 4 * Math.PI) < 1e-9);
  }
  assert.throws(() => ib.sphereSplit(keep(t, ib.torus({ radial: 16, tubular: 8 }))), { name: 'RangeError', message: /sphereSplit: mesh must be genus 0/ });
});

test('associateByDistance: Fig. 124', (t) => {
  const a = [0, 0.15, 0.2, 0.25, 0.4, 0.7, 1].map((x) => [x, 0, 0]);
  const b = [0, 0.3, 0.55, 0.7, 1].map((x) => [x, 1, 0]);
  const r = ib.associateByDistance(a, b);
  const expect = [0, 0.15, 0.2, 0.25, 0.3, 0.4, 0.55, 0.7, 1];
  assert.equal(r.fractions.length, expect.length);
  expect.forEach((f, i) => {
    assert.ok(Math.abs(r.fractions[i] - f) < 1e-12);
    assert.ok(Math.abs(r.a[3 * i] - f) < 1e-12 && Math.abs(r.b[3 * i] - f) < 1e-12);
  });
});

test('disposed interpolators throw', (t) => {
  const cube = keep(t, ib.cube());
  const s = ib.starInterpolator(cube, cube, { directions: 12 });
  s.dispose();
  s.dispose();
  assert.equal(s.disposed, true);
  assert.throws(() => s.at(0), { message: /StarInterpolator.at: this StarInterpolator has been disposed/ });
});
