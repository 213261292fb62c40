// SPDX-License-Identifier: MIT
// The docs' three.js recipe (docs/ffd.md, "FFD on a three.js BufferGeometry"): a lattice
// deforms a BufferGeometry's position attribute every frame, straight into its Float32Array,
// without allocating. Checked here: the attribute keeps its array, every frame's positions are
// the Float64 path's rounded to float, and a frame creates no typed array or ArrayBuffer of
// its own (the constructors and slice are counted while the frames run).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from 'three';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

// Counts the typed arrays that get memory of their own (not views on an existing buffer) and
// the ArrayBuffers made while f runs.
function countAllocations(f) {
  const TypedArray = Object.getPrototypeOf(Int8Array);
  const originals = { Float32Array, Float64Array, ArrayBuffer, slice: TypedArray.prototype.slice };
  let count = 0;
  const counting = (C) => new Proxy(C, {
    construct(target, args, newTarget) {
      if (!(args[0] instanceof originals.ArrayBuffer)) count++;
      return Reflect.construct(target, args, newTarget);
    },
  });
  globalThis.Float32Array = counting(originals.Float32Array);
  globalThis.Float64Array = counting(originals.Float64Array);
  globalThis.ArrayBuffer = new Proxy(originals.ArrayBuffer, {
    construct(target, args, newTarget) {
      count++;
      return Reflect.construct(target, args, newTarget);
    },
  });
  TypedArray.prototype.slice = function (...args) {
    count++;
    return originals.slice.apply(this, args);
  };
  try {
    f();
  } finally {
    globalThis.Float32Array = originals.Float32Array;
    globalThis.Float64Array = originals.Float64Array;
    globalThis.ArrayBuffer = originals.ArrayBuffer;
    TypedArray.prototype.slice = originals.slice;
  }
  return count;
}

test('FFD of a three.js BufferGeometry every frame, into its own Float32Array, no allocation', () => {
  const geometry = new THREE.SphereGeometry(0.4, 48, 24).translate(0.5, 0.5, 0.5);
  const position = geometry.getAttribute('position');
  const rest = position.array.slice();  // the undeformed vertices (Float32Array)
  const lattice = ib.lattice({ origin: [0, 0, 0], divisions: 3 });
  const frame = (t) => {
    lattice.setControlPoint(3, 3, 3, [1 + 0.3 * Math.sin(t), 1, 1 - 0.2 * Math.cos(t)]);
    lattice.deform(rest, undefined, position.array);
    position.needsUpdate = true;
  };
  try {
    const array = position.array;
    frame(0);  // the first call sizes the binding's scratch buffer
    for (let i = 1; i <= 5; i++) {
      const t = i / 10;
      const allocations = countAllocations(() => frame(t));
      assert.equal(allocations, 0, `frame ${i}: no typed array or ArrayBuffer allocated`);
      assert.equal(position.array, array, 'the attribute keeps its array');
      const expected = lattice.deform(Float64Array.from(rest));
      assert.deepEqual(Array.from(position.array), Array.from(expected, Math.fround), `frame ${i}: the Float64 result rounded`);
    }
    assert.ok(position.version >= 6, 'three.js saw every update');
    // The deformation did something: the moved corner pulls the sphere towards +x.
    geometry.computeBoundingBox();
    assert.ok(geometry.boundingBox.max.x > 0.9 + 1e-3);
  } finally {
    lattice.dispose();
    geometry.dispose();
  }
});

test('Float32Buffers under a BufferAttribute: zero copy; the view refreshed after the memory grows', () => {
  const geometry = new THREE.TorusGeometry(0.3, 0.1, 16, 48).translate(0.5, 0.5, 0.5);
  const rest = ib.float32Buffer(geometry.getAttribute('position').array);
  const out = ib.float32Buffer(rest.length);
  const lattice = ib.lattice({ origin: [0, 0, 0], divisions: 2 });
  geometry.setAttribute('position', new THREE.BufferAttribute(out.array, 3));
  const position = geometry.getAttribute('position');
  try {
    for (let i = 0; i < 3; i++) {
      lattice.setControlPoint(1, 2, 1, [0.5, 1 + 0.1 * i, 0.5]);
      lattice.deform(rest, undefined, out);
      if (position.array !== out.array) position.array = out.array;  // the memory grew: a new view
      position.needsUpdate = true;
      const expected = lattice.deform(Float64Array.from(rest.array));
      assert.deepEqual(Array.from(position.array), Array.from(expected, Math.fround));
    }
    // Grow the WASM memory: the old view is detached, out.array is a new view on the same floats.
    const before = out.array;
    const big = ib.float64Buffer(32 * 1024 * 1024);
    big.dispose();
    if (before.length === 0) {
      assert.notEqual(out.array, before);
      position.array = out.array;
    }
    const expected = lattice.deform(Float64Array.from(rest.array));
    assert.deepEqual(Array.from(position.array), Array.from(expected, Math.fround), 'the same floats after the memory grew');
  } finally {
    rest.dispose();
    out.dispose();
    lattice.dispose();
    geometry.dispose();
  }
});
