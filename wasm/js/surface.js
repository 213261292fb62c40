// SPDX-License-Identifier: MIT
// surface (inbetween/surface.hpp): paths on a triangle mesh. surfacePath cuts the mesh with a
// plane through two surface points (Fig. 74); downhillPath follows gravity projected onto the
// faces (Fig. 75). Both take a Mesh (fast: its spatial index is built once and kept) or plain
// { positions, triangles } (indexed per call), and return the points, the face of each point
// and why the walk stopped.
import { finite, integer, options } from './args.js';
import { meshHandle, point3 } from './mesh.js';

// maxSteps: undefined -> 0 (the core's default), else an integer >= 1.
function steps(fn, v) {
  if (v === undefined) return 0;
  integer(fn, 'options.maxSteps', v, 1);
  return v;
}

function result(r) {
  return Object.freeze({
    points: r.points,
    faces: r.faces,
    reason: r.reason,
    steps: r.steps,
    length: r.length,
    ...(r.planeNormal && { plane: Object.freeze({ point: r.planePoint, normal: r.planeNormal }) }),
  });
}

export function surfaceApi(m) {
  const run = (fn, mesh, call) => {
    const { handle, temporary } = meshHandle(m, fn, 'mesh', mesh);
    try {
      return call(handle);
    } finally {
      if (temporary) handle.delete();
    }
  };

  return {
    surfacePath(mesh, from, to, opts) {
      const fn = 'surfacePath';
      const o = options(fn, opts, { normal: undefined, tolerance: 1e-5, maxSteps: undefined });
      const a = point3(fn, 'from', from), b = point3(fn, 'to', to);
      const n = o.normal === undefined ? new Float64Array(0) : point3(fn, 'options.normal', o.normal);
      const tol = finite(fn, 'options.tolerance', o.tolerance);
      const max = steps(fn, o.maxSteps);
      return run(fn, mesh, (h) => result(m.surfacePath(h, a, b, n, tol, max)));
    },

    downhillPath(mesh, from, opts) {
      const fn = 'downhillPath';
      const o = options(fn, opts, { gravity: [0, -1, 0], tolerance: 1e-5, maxSteps: 100000 });
      const a = point3(fn, 'from', from);
      const g = point3(fn, 'options.gravity', o.gravity);
      const tol = finite(fn, 'options.tolerance', o.tolerance);
      const max = steps(fn, o.maxSteps);
      return run(fn, mesh, (h) => {
        const r = m.surfaceDownhillPath(h, a, g, tol, max);
        return Object.freeze({ points: r.points, faces: r.faces, reason: r.reason, steps: r.steps, length: r.length });
      });
    },
  };
}
