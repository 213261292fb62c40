// SPDX-License-Identifier: MIT
// Meshes as plain data, shared by every topic that takes or returns one (surface, deform,
// ffd, shape3d). A mesh argument is anything with `positions` and `triangles`:
//   positions: Float64Array / number[] of 3n numbers, or an array of [x, y, z]
//   triangles: Uint32Array / number[] of 3m indices, or an array of [a, b, c]
// (a Mesh from ib.mesh() or a generator has both as properties). meshArrays() checks the
// types and lengths and returns { positions: Float64Array, triangles: Uint32Array } ready for
// the bindings (wasm/bindings/mesh_io.hpp); the index ranges and finiteness are the core's
// checks (makeMesh), arriving as RangeErrors. Inputs are never modified.
import { describe, isArrayOf, isTypedArray, pointsOfDim } from './args.js';

function indices(fn, name, triangles) {
  if (isArrayOf(triangles, Uint32Array)) {
    if (triangles.length % 3 !== 0)
      throw new RangeError(`${fn}: ${name} has ${triangles.length} indices, not a multiple of 3`);
    return triangles;
  }
  const nested = Array.isArray(triangles) && triangles.length > 0 && typeof triangles[0] !== 'number';
  if (!nested && !Array.isArray(triangles) && !isTypedArray(triangles))
    throw new TypeError(`${fn}: ${name} must be a Uint32Array, an array of indices or an array of [a, b, c] (got ${describe(triangles)})`);
  const n = nested ? triangles.length * 3 : triangles.length;
  if (n % 3 !== 0) throw new RangeError(`${fn}: ${name} has ${n} indices, not a multiple of 3`);
  const out = new Uint32Array(n);
  for (let i = 0; i < n; i++) {
    let v;
    if (nested) {
      const t = triangles[(i / 3) | 0];
      if ((!Array.isArray(t) && !isTypedArray(t)) || t.length !== 3)
        throw new TypeError(`${fn}: ${name}[${(i / 3) | 0}] must be an [a, b, c] array of 3 indices (got ${describe(t)})`);
      v = t[i % 3];
    } else {
      v = triangles[i];
    }
    if (typeof v !== 'number' || !Number.isInteger(v) || v < 0 || v > 0xffffffff)
      throw new RangeError(`${fn}: ${name} index ${i} must be an integer in [0, 2^32) (got ${typeof v === 'number' ? v : describe(v)})`);
    out[i] = v;
  }
  return out;
}

/** { positions: Float64Array (3n), triangles: Uint32Array (3m) } from a mesh argument. */
export function meshArrays(fn, name, mesh) {
  if (mesh === null || typeof mesh !== 'object' || !('positions' in mesh) || !('triangles' in mesh))
    throw new TypeError(`${fn}: ${name} must be a mesh: an object with positions and triangles (got ${describe(mesh)})`);
  const positions = pointsOfDim(fn, `${name}.positions`, mesh.positions, 3);
  return { positions, triangles: indices(fn, `${name}.triangles`, mesh.triangles) };
}
