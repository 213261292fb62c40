// SPDX-License-Identifier: MIT
// Geometry in the user's Float32Arrays: every batch call that takes or returns coordinates
// accepts a Float32Array (or Float32Buffer) as input and as `out`. The core computes in
// doubles, so the Float32 result must be exactly the Float64 path's result on the same
// inputs (a float widens to a double exactly) rounded to float (Math.fround: round to
// nearest, what TypedArray.set and a C++ static_cast<float> do).
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { Float32Buffer } from 'inbetween';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

const f32 = (xs) => Float32Array.from(xs);
const rounded = (xs) => Array.from(xs, Math.fround);
const lcg = (seed) => () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);

// `call(input, out)` with a Float32Array input and out, then with Float32Buffers, each against
// `call(Float64Array.from(input))` rounded. `outLength`: numbers the call writes. `bufferIn`:
// the input may be a heap buffer too (not for warp, whose input is a mesh or points).
function checkFloat32(what, input32, outLength, call, bufferIn = true) {
  const ref = call(Float64Array.from(input32), undefined);
  assert.ok(ref instanceof Float64Array, `${what}: without out, a Float64Array`);
  assert.equal(ref.length, outLength, `${what}: result length`);
  const out = new Float32Array(outLength + 2).fill(-7);
  assert.equal(call(input32, out), out, `${what}: returns out`);
  assert.deepEqual(Array.from(out.subarray(0, outLength)), rounded(ref), `${what}: Float32Array in and out`);
  assert.deepEqual(Array.from(out.subarray(outLength)), [-7, -7], `${what}: the rest of out untouched`);
  // Float32 input into a Float64 out: the same doubles as the Float64 input.
  const out64 = new Float64Array(outLength);
  call(input32, out64);
  assert.deepEqual(Array.from(out64), Array.from(ref), `${what}: Float32Array in, Float64Array out`);
  const inBuf = bufferIn ? ib.float32Buffer(input32) : input32, outBuf = ib.float32Buffer(outLength);
  try {
    assert.equal(call(inBuf, outBuf), outBuf, `${what}: returns the Float32Buffer`);
    assert.deepEqual(Array.from(outBuf.array), rounded(ref), `${what}: Float32Buffers`);
    const out2 = new Float32Array(outLength);
    call(inBuf, out2);
    assert.deepEqual(Array.from(out2), rounded(ref), `${what}: Float32Buffer in, Float32Array out`);
  } finally {
    if (bufferIn) inBuf.dispose();
    outBuf.dispose();
  }
}

describe('Float32 in and out', () => {
  test('curve.points and curve.derivatives (2D and 3D)', () => {
    const r = lcg(3);
    const us = f32(Array.from({ length: 101 }, () => 3 * r()));
    for (const pts of [[[0, 0], [1, 2], [3, 1], [4, 4]], [[0, 0, 0], [1, 2, 1], [3, 1, -1], [4, 4, 2]]]) {
      const c = ib.catmullRom(pts, { alpha: 0.5 });
      try {
        checkFloat32(`${c.dim}D points`, us, c.dim * us.length, (u, o) => c.points(u, o));
        for (const order of [1, 2])
          checkFloat32(`${c.dim}D derivatives(${order})`, us, c.dim * us.length, (u, o) => c.derivatives(u, order, o));
      } finally {
        c.dispose();
      }
    }
  });

  test('mixed heap buffers: Float64Buffer in, Float32Buffer out and the reverse', () => {
    const c = ib.catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]);
    const us = f32([0, 0.25, 1.5, 2.75, 3]);
    const ref = c.points(Float64Array.from(us));
    const u64 = ib.float64Buffer(us), u32 = ib.float32Buffer(us);
    const o32 = ib.float32Buffer(ref.length), o64 = ib.float64Buffer(ref.length);
    try {
      assert.deepEqual(Array.from(c.points(u64, o32).array), rounded(ref), 'Float64Buffer in, Float32Buffer out');
      assert.deepEqual(Array.from(c.points(u32, o64).array), Array.from(ref), 'Float32Buffer in, Float64Buffer out');
    } finally {
      [c, u64, u32, o32, o64].forEach((x) => x.dispose());
    }
  });

  test('table.parameters, ease.sample, motion.sample, quaternionCurve.sample', () => {
    const r = lcg(5);
    const c = ib.naturalCubic([[0, 0], [1, 2], [3, 1], [4, 4]]);
    const table = c.arcLength();
    const ease = ib.cubicBezierEase(0.42, 0, 0.58, 1);
    const motion = ib.motion(c, ease);
    const q = ib.quaternionCurve([[0, 0, 0, 1], [0, Math.SQRT1_2, 0, Math.SQRT1_2], [Math.SQRT1_2, 0, 0, Math.SQRT1_2]], { method: 'squad' });
    try {
      const ss = f32(Array.from({ length: 64 }, () => table.length * r()));
      checkFloat32('parameters', ss, ss.length, (s, o) => table.parameters(s, o));
      const ts = f32(Array.from({ length: 64 }, r));
      checkFloat32('ease.sample', ts, ts.length, (t, o) => ease.sample(t, o));
      checkFloat32('motion.sample', ts, 2 * ts.length, (t, o) => motion.sample(t, o));
      const us = f32(Array.from({ length: 64 }, () => 2 * r()));
      checkFloat32('quaternionCurve.sample', us, 4 * us.length, (u, o) => q.sample(u, o));
    } finally {
      [q, motion, ease, table, c].forEach((x) => x.dispose());
    }
  });

  test('slerpBatch: Float32 quaternions and parameters', () => {
    const r = lcg(11);
    const n = 50;
    const unit = () => {
      const v = [r() - 0.5, r() - 0.5, r() - 0.5, r() - 0.5];
      const len = Math.hypot(...v);
      return v.map((x) => x / len);
    };
    const a = f32(Array.from({ length: n }, unit).flat());
    const b = f32(Array.from({ length: n }, unit).flat());
    const us = f32(Array.from({ length: n }, r));
    // The input under test is `us`; the quaternions ride along as Float32Arrays / buffers too.
    const qa = ib.float32Buffer(a), qb = ib.float32Buffer(b);
    try {
      checkFloat32('slerpBatch', us, 4 * n, (u, o) => {
        const buffers = u instanceof Float32Array || u instanceof Float64Array ? [u === us ? a : Float64Array.from(a), u === us ? b : Float64Array.from(b)] : [qa, qb];
        return ib.slerpBatch(buffers[0], buffers[1], u, o);
      });
    } finally {
      qa.dispose();
      qb.dispose();
    }
  });

  test('lattice.deform: Float32 copying path, the float kernel, a transform', () => {
    const r = lcg(7);
    const L = ib.lattice({ origin: [0, 0, 0], s: [2, 0, 0], t: [0, 2, 0], u: [0, 0, 2], divisions: 3, degree: [3, 2, 3] });
    try {
      L.setControlPoint(1, 2, 1, [0.9, 1.6, 0.5]);
      L.setControlPoint(2, 1, 2, [1.5, 0.4, 1.7]);
      // More points than one block of the float kernel (512), some outside the lattice.
      const v = f32(Array.from({ length: 3 * 1500 }, () => 2.2 * r() - 0.1));
      checkFloat32('lattice.deform', v, v.length, (x, o) => L.deform(x, undefined, o));
      const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, -0.05, 0, 1];
      checkFloat32('lattice.deform with a transform', v, v.length, (x, o) => L.deform(x, { transform: m }, o));
      // The float kernel names the index of a bad vertex in the whole batch, not in its block.
      const bad = ib.float32Buffer(v), out = ib.float32Buffer(v.length);
      try {
        bad.array[3 * 1000 + 1] = NaN;
        assert.throws(() => L.deform(bad, undefined, out), (e) => e instanceof RangeError && /1000/.test(e.message));
        throwsExactly(() => L.deform(bad, undefined, bad), RangeError, /^Lattice.deform: out must not overlap vertices/);
      } finally {
        bad.dispose();
        out.dispose();
      }
    } finally {
      L.dispose();
    }
  });

  test("Barr's taper, twist, bend, deformChain, warp", () => {
    const r = lcg(13);
    const v = f32(Array.from({ length: 3 * 80 }, () => 2 * r() - 1));
    const taper = { axis: 'z', profile: [[-1, 1], [1, 0.4]] };
    checkFloat32('taper', v, v.length, (x, o) => ib.taper(x, taper, o));
    checkFloat32('twist', v, v.length, (x, o) => ib.twist(x, { axis: [0, 1, 1], rate: 0.8 }, o));
    checkFloat32('bend', v, v.length, (x, o) => ib.bend(x, { axis: 'y', rate: 0.5, center: 0.1 }, o));
    checkFloat32('deformChain', v, v.length, (x, o) => ib.deformChain(x, [{ type: 'taper', ...taper }, { type: 'twist', rate: 1 }], o));
    checkFloat32('warp (points, euclidean)', v, v.length, (x, o) => ib.warp(x, 3, [0.1, 0.2, 0.3], { radius: 0.7 }, o), false);
    const cube = ib.cube({ subdivisions: 2 });
    try {
      const positions = f32(cube.positions);
      const ref = ib.warp({ positions: Float64Array.from(positions), triangles: cube.triangles }, 5, [0, 0, 0.25], { hops: 2 });
      const out = new Float32Array(positions.length);
      ib.warp({ positions, triangles: cube.triangles }, 5, [0, 0, 0.25], { hops: 2 }, out);
      assert.deepEqual(Array.from(out), rounded(ref), 'warp of a mesh with Float32 positions');
    } finally {
      cube.dispose();
    }
  });

  test('grid and polyline deformers', () => {
    const r = lcg(17);
    const p = f32(Array.from({ length: 2 * 60 }, r));
    const grid = ib.gridDeformer({ cells: [3, 2] });
    const poly = ib.polylineDeformer([[0, 0.5], [0.5, 0.5], [1, 0.5]]);
    try {
      grid.setVertex(1, 1, [0.4, 0.6]);
      checkFloat32('grid.deform', p, p.length, (x, o) => grid.deform(x, o));
      checkFloat32('polyline.deform', p, p.length, (x, o) => poly.deform(x, [[0, 0.5], [0.5, 0.8], [1, 0.4]], o));
    } finally {
      grid.dispose();
      poly.dispose();
    }
  });

  test('shape frames and 3D in-between positions into Float32 outs; meshes from Float32 positions', () => {
    const square = [[0, 0], [1, 0], [1, 1], [0, 1]];
    const tri = [[0, 0], [2, 0], [1, 1.5]];
    const shapes = ib.shapeInterpolator([{ points: square, closed: true }, { points: tri, closed: true }]);
    const a = ib.starShape({ spikes: 3, directions: 162 }), b = ib.starShape({ spikes: 5, directions: 162 });
    const star = ib.starInterpolator(a, b, { directions: 162 });
    try {
      for (const t of [0, 0.37, 1]) {
        const ref = shapes.at(t);
        const out = new Float32Array(ref.length);
        assert.equal(shapes.at(t, out), out);
        assert.deepEqual(Array.from(out), rounded(ref), `shape at ${t}`);
        const ref3 = star.positionsAt(t);
        const buf = ib.float32Buffer(ref3.length);
        try {
          assert.equal(star.positionsAt(t, buf), buf);
          assert.deepEqual(Array.from(buf.array), rounded(ref3), `star positions at ${t}`);
        } finally {
          buf.dispose();
        }
      }
      const positions = f32(a.positions);
      const m32 = ib.mesh(positions, a.triangles), m64 = ib.mesh(Float64Array.from(positions), a.triangles);
      try {
        assert.deepEqual(Array.from(m32.positions), Array.from(m64.positions), 'a Mesh from Float32 positions');
      } finally {
        m32.dispose();
        m64.dispose();
      }
    } finally {
      shapes.dispose();
      star.dispose();
    }
  });

  test('path frames: out holds the position, tangent, normal and binormal blocks', () => {
    const helix = ib.catmullRom([[1, 0, 0], [0, 1, 0.5], [-1, 0, 1], [0, -1, 1.5], [1, 0, 2]]);
    const us = f32([0, 0.3, 1.1, 2.5, 4]);
    const n3 = 3 * us.length;
    const blocks = ['position', 'tangent', 'normal', 'binormal'];
    try {
      for (const opts of [undefined, { method: 'rotationMinimizing' }, { method: 'centerOfInterest', center: [0, 0, 1] }]) {
        const what = opts?.method ?? 'frenet';
        const ref = ib.frames(helix, Float64Array.from(us), opts);
        // The four arrays one after the other: what out must hold.
        const flat = (r) => blocks.flatMap((key) => Array.from(r[key]));
        // A call's blocks as one array: out itself when given (after checking the result's
        // arrays are views of it), else the four arrays joined.
        checkFloat32(`frames ${what}`, us, 4 * n3, (u, o) => {
          const r = ib.frames(helix, u, opts, o);
          assert.equal(r.closingTwist, ref.closingTwist);
          assert.deepEqual(r.filled, ref.filled);
          if (o === undefined) return Float64Array.from(flat(r));
          const a = o.array ?? o;
          blocks.forEach((key, k) => {
            assert.equal(r[key].buffer, a.buffer, `${what}: ${key} is a view of out`);
            assert.equal(r[key].byteOffset, a.byteOffset + k * n3 * a.BYTES_PER_ELEMENT, `${what}: ${key} is block ${k}`);
            assert.equal(r[key].length, n3);
          });
          return o;
        });
        assert.deepEqual(flat(ref).length, 4 * n3);
      }
      throwsExactly(() => ib.frames(helix, us, undefined, new Float32Array(4 * n3 - 1)), RangeError, /^frames: out holds 59 numbers, needs 60$/);
      throwsExactly(() => ib.frames(helix, us, undefined, [0]), TypeError, /^frames: out must be a Float64Array or a Float32Array \(got an array\)$/);
      throwsExactly(() => ib.frames(helix, us, new Float32Array(4 * n3)), TypeError, /^frames: options must be an object \(got a Float32Array\); out is the last argument/);
      throwsExactly(() => ib.frames(helix, us, { out: new Float32Array(4 * n3) }), TypeError, /^frames: out is not an option: pass it as the last argument$/);
      const small = ib.float32Buffer(4 * n3 - 3);
      try {
        throwsExactly(() => ib.frames(helix, us, undefined, small), RangeError, /^frames: out holds 57 numbers, needs 60$/);
      } finally {
        small.dispose();
      }
      throwsExactly(() => ib.frames(helix, us, undefined, small), Error, /^frames: out is a disposed Float32Buffer$/);
    } finally {
      helix.dispose();
    }
  });

  test('Float32Buffer: contents, rounding, dispose', () => {
    const b = ib.float32Buffer([0.1, 2, -3.5]);
    assert.ok(b instanceof Float32Buffer);
    assert.deepEqual(Array.from(b.array), [Math.fround(0.1), 2, -3.5]);
    assert.ok(b.slice() instanceof Float32Array);
    b.dispose();
    assert.equal(b.disposed, true);
    throwsExactly(() => b.array, Error, /^Float32Buffer.array: this Float32Buffer has been disposed/);
    const c = ib.catmullRom([[0, 0], [1, 1], [2, 0]]);
    try {
      throwsExactly(() => c.points(b, new Float32Array(4)), Error, /^Curve.points: us is a disposed Float32Buffer/);
    } finally {
      c.dispose();
    }
    throwsExactly(() => ib.float32Buffer(0), RangeError, /^float32Buffer: length must be an integer >= 1/);
    throwsExactly(() => ib.float32Buffer('3'), TypeError, /^float32Buffer: expected a length or an array of numbers/);
  });
});

describe('one out convention: the last argument', () => {
  test('{ out } and an out in the options slot are TypeErrors that name the convention', () => {
    const c = ib.catmullRom([[0, 0], [1, 1], [2, 0]]);
    const L = ib.lattice({ origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1] });
    const out = new Float32Array(6);
    try {
      throwsExactly(() => c.points([0, 1, 2], { out }), TypeError, /^Curve.points: out is the array itself, as the last argument, not an \{ out \} option$/);
      throwsExactly(() => ib.slerpBatch([0, 0, 0, 1], [0, 0, 0, 1], [0.5], { out }), TypeError, /^slerpBatch: out is the array itself/);
      throwsExactly(() => L.deform([0.5, 0.5, 0.5], { out }), TypeError, /^Lattice.deform: out is not an option: pass it as the last argument$/);
      throwsExactly(() => L.deform([0.5, 0.5, 0.5], out), TypeError, /^Lattice.deform: options must be an object \(got a Float32Array\); out is the last argument/);
      const buf = ib.float32Buffer(3);
      try {
        throwsExactly(() => ib.taper([0, 0, 0], buf), TypeError, /^taper: options must be an object \(got an object\); out is the last argument/);
      } finally {
        buf.dispose();
      }
      throwsExactly(() => ib.smoothLinear([[0, 0], [1, 1], [2, 0]], { out }), TypeError, /^smoothLinear: out is not an option/);
      throwsExactly(() => c.points([0, 1], new Float32Array(3)), RangeError, /^Curve.points: out holds 3 numbers, needs 4/);
      throwsExactly(() => c.points([0, 1], new Int16Array(4)), TypeError, /^Curve.points: out must be a Float64Array or a Float32Array \(got a Int16Array\)/);
    } finally {
      c.dispose();
      L.dispose();
    }
  });
});
