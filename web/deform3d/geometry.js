// SPDX-License-Identifier: MIT
// deform3d/geometry.js: the Deform 3D page's geometry, without the scene: the procedural mesh
// for the page's state, Barr's deformations of it, the lattice frame around it and the
// lattice's edges as line segments. `ib` is the loaded library, `state` the page's URL state.

// The mesh chosen in state (positions and triangles copied out of the library).
export function makeMesh(ib, state) {
  const r = state.res;
  const m = state.mesh === 'sphere' ? ib.uvSphere({ radius: 0.95, segments: 2 * r, rings: r })
    : state.mesh === 'cube' ? ib.cube({ size: 1.5, subdivisions: Math.max(1, Math.round(r / 2)) })
      : state.mesh === 'torus' ? ib.torus({ majorRadius: 0.75, minorRadius: 0.3, radial: 2 * r, tubular: r })
        : ib.cylinder({ radius: 0.55, height: 2.2, segments: 2 * r, stacks: r, capped: true });
  try {
    return { positions: Float64Array.from(m.positions), triangles: Uint32Array.from(m.triangles) };
  } finally {
    m.dispose?.();
  }
}

export function bounds(p) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i += 3)
    for (let c = 0; c < 3; c++) {
      lo[c] = Math.min(lo[c], p[i + c]);
      hi[c] = Math.max(hi[c], p[i + c]);
    }
  return { lo, hi };
}

// Barr's deformations about the y axis: taper (scale 1 at the bottom to 1 - taper at the
// top), twist (radians per unit of y), bend (towards +x, over the mesh's height).
export function barr(ib, state, base) {
  let p = base;
  const { lo, hi } = bounds(base);
  if (state.taper !== 0) p = ib.taper(p, { axis: 'y', profile: [[lo[1], 1], [hi[1], 1 - state.taper]] });
  if (state.twist !== 0) p = ib.twist(p, { axis: 'y', rate: state.twist });
  if (state.bend !== 0) p = ib.bend(p, { axis: 'y', direction: 'x', rate: state.bend, center: 0, region: [lo[1], hi[1]] });
  return p;
}

// The lattice around the points p: a box, or a cylinder about the y axis, padded by 6% of
// the largest extent.
export function latticeOptions(state, p) {
  const { lo, hi } = bounds(p);
  const size = [0, 1, 2].map((c) => hi[c] - lo[c]);
  const pad = 0.06 * Math.max(...size);
  const d = state.div;
  const outside = state.out;
  if (state.kind === 'cylinder') {
    const cx = (lo[0] + hi[0]) / 2, cz = (lo[2] + hi[2]) / 2;
    let R = 0;
    for (let i = 0; i < p.length; i += 3) R = Math.max(R, Math.hypot(p[i] - cx, p[i + 2] - cz));
    R = R * 1.06 + 1e-6;
    const m = state.around;
    const degree = state.deg === 0 ? [d, Math.min(3, m - 1), d] : [state.deg, Math.min(state.deg, m - 1), state.deg];
    return { kind: 'cylinder', origin: [cx, lo[1] - pad, cz], s: [R, 0, 0], t: [0, 0, -R], u: [0, size[1] + 2 * pad, 0], divisions: [d, m, d], degree, outside };
  }
  const degree = state.deg === 0 ? d : state.deg;
  return {
    kind: 'box', origin: lo.map((v) => v - pad), s: [size[0] + 2 * pad, 0, 0], t: [0, size[1] + 2 * pad, 0],
    u: [0, 0, size[2] + 2 * pad], divisions: d, degree, outside,
  };
}

// Lattice edges: neighbours along i, j, k (around a cylinder j wraps).
export function edges(points, counts, periodicJ) {
  const [a, b, c] = counts;
  const idx = (i, j, k) => (i * b + j) * c + k;
  const out = [];
  const push = (p, q) => out.push(points[3 * p], points[3 * p + 1], points[3 * p + 2], points[3 * q], points[3 * q + 1], points[3 * q + 2]);
  for (let i = 0; i < a; i++)
    for (let j = 0; j < b; j++)
      for (let k = 0; k < c; k++) {
        if (i + 1 < a) push(idx(i, j, k), idx(i + 1, j, k));
        if (j + 1 < b) push(idx(i, j, k), idx(i, j + 1, k));
        else if (periodicJ && b > 2) push(idx(i, j, k), idx(i, 0, k));
        if (k + 1 < c) push(idx(i, j, k), idx(i, j, k + 1));
      }
  return out;
}
