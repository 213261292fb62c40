// SPDX-License-Identifier: MIT
// Float64Buffer: arrays in the WASM heap, the zero-copy path of the batch calls. Results must be
// exactly those of the copying path; misuse gets errors naming the call and the rule.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { Float64Buffer } from 'inbetween';
import { ib, checkNoLeaks, disposing, range } from './helpers.mjs';

checkNoLeaks();

const P2 = [[0, 0], [1, 2], [3, 3], [4, 1], [6, 2]];
const P3 = [[0, 0, 0], [1, 2, 1], [3, 3, -1], [4, 1, 0.5], [6, 2, 2]];

function withBuffer(arg, f) {
  const b = ib.float64Buffer(arg);
  try {
    return f(b);
  } finally {
    b.dispose();
  }
}

describe('float64Buffer', () => {
  test('zeros of a length, or a copy of values', () => {
    withBuffer(5, (b) => {
      assert.ok(b instanceof Float64Buffer);
      assert.equal(b.length, 5);
      assert.deepEqual(Array.from(b.array), [0, 0, 0, 0, 0]);
      b.set([1, 2], 3);
      assert.deepEqual(Array.from(b.slice()), [0, 0, 0, 1, 2]);
    });
    withBuffer(new Float32Array([0.5, 1.5]), (b) => assert.deepEqual(Array.from(b.array), [0.5, 1.5]));
    withBuffer([3, 4, 5], (b) => assert.deepEqual(Array.from(b.array), [3, 4, 5]));
  });

  test('bad arguments', () => {
    assert.throws(() => ib.float64Buffer(0), /float64Buffer: length must be an integer >= 1 \(got 0\)/);
    assert.throws(() => ib.float64Buffer(2.5), RangeError);
    assert.throws(() => ib.float64Buffer(-3), RangeError);
    assert.throws(() => ib.float64Buffer([]), /at least 1 number/);
    assert.throws(() => ib.float64Buffer('12'), TypeError);
    assert.throws(() => ib.float64Buffer([1, 'a']), /values\[1\] must be a number/);
    assert.throws(() => ib.float64Buffer(new BigInt64Array(2)), TypeError);
  });

  test('the view follows memory growth; dispose frees and is idempotent', () => {
    const b = ib.float64Buffer([1, 2, 3]);
    const before = b.array;
    // 64 MB more than the heap holds now makes WASM memory grow, which detaches old views
    // (a shared memory, the threaded module's, never detaches: an old view stays valid)
    const big = ib.float64Buffer(8 << 20);
    if (ib.threads === 1) assert.equal(before.length, 0, 'the old view is detached by the growth');
    else assert.deepEqual(Array.from(before), [1, 2, 3], 'the old view of the shared memory still reads the buffer');
    assert.notEqual(b.array.buffer, before.buffer, 'a new view on the grown memory');
    assert.deepEqual(Array.from(b.array), [1, 2, 3]);
    big.dispose();
    b.dispose();
    b.dispose();
    assert.equal(b.disposed, true);
    assert.throws(() => b.array, /Float64Buffer.array: this Float64Buffer has been disposed/);
  });
});

describe('Curve.points / derivatives with buffers', () => {
  for (const [pts, dim] of [[P2, 2], [P3, 3]]) {
    for (const make of [(p) => ib.catmullRom(p), (p) => ib.catmullRom(p, { closed: true }), (p) => ib.bspline(p, { degree: 3 })]) {
      test(`${dim}D ${make.toString().slice(7, 60)}: exactly the copying path, odd and even counts`, () => {
        disposing(make(pts), (c) => {
          for (const n of [1, 2, 7, 64]) {
            const us = new Float64Array((n === 1 ? [0.3 * c.domain[1]] : range(n, ...c.domain)).map((u, i) => (i % 3 === 1 ? c.domain[1] - u + c.domain[0] : u)));
            const ref = c.points(us), ref2 = c.derivatives(us, 2);
            withBuffer(us, (ub) => withBuffer(n * dim, (ob) => {
              assert.equal(c.points(ub, ob), ob, 'returns out');
              assert.deepEqual(Array.from(ob.array), Array.from(ref));
              c.derivatives(ub, 2, ob);
              assert.deepEqual(Array.from(ob.array), Array.from(ref2));
              // one side a buffer: copied through, same numbers
              assert.deepEqual(Array.from(c.points(ub)), Array.from(ref));
              const plain = new Float64Array(n * dim);
              assert.equal(c.points(ub, plain), plain);
              assert.deepEqual(Array.from(plain), Array.from(ref));
              ob.array.fill(0);
              c.points(us, ob);
              assert.deepEqual(Array.from(ob.array), Array.from(ref));
            }));
          }
        });
      });
    }
  }

  test('out must not be the input buffer (a 1D curve, where the lengths match)', () => {
    const fit = ib.fitPositionTime([0, 0.5, 1, 1.5].map((t) => ({ t, position: t * t })), { degree: 2, controlPoints: 3 });
    disposing(fit.curve, (c) => {
      assert.equal(c.dim, 1);
      withBuffer([0.25, 0.5, 1], (ub) => {
        const ref = c.points(ub.slice());
        assert.throws(() => c.points(ub, ub), /Curve.points: out must not overlap us/);
        withBuffer(3, (ob) => assert.deepEqual(Array.from(c.points(ub, ob).array), Array.from(ref)));
      });
    });
  });

  test('misuse: short out, overlap, disposed, u outside the domain', () => {
    disposing(ib.catmullRom(P2), (c) => {
      withBuffer([0, 1, 2], (ub) => {
        withBuffer(5, (ob) => assert.throws(() => c.points(ub, ob), /Curve.points: out holds 5 numbers, needs 6/));
        assert.throws(() => c.points(ub, ub), /Curve.points: out holds 3 numbers, needs 6/);
        const ob = ib.float64Buffer(6);
        ob.dispose();
        assert.throws(() => c.points(ub, ob), /Curve.points: out is a disposed Float64Buffer/);
      });
      withBuffer([0, 1, NaN, 2], (ub) => withBuffer(8, (ob) =>
        assert.throws(() => c.points(ub, ob), (e) => e instanceof RangeError && /us\[2\]/.test(e.message))));
      withBuffer([0, 1, 2, 99], (ub) => withBuffer(8, (ob) =>
        assert.throws(() => c.points(ub, ob), (e) => e instanceof RangeError && /us\[3\]/.test(e.message))));
    });
  });
});

describe('other batch calls with buffers', () => {
  test('Ease.sample: exactly the copying path; a t outside [0, 1] still throws naming it', () => {
    for (const ease of [ib.cubicBezierEase(0.42, 0, 0.58, 1), ib.penner('easeOutBounce'), ib.easeSine()]) {
      disposing(ease, (e) => {
        const ts = new Float64Array(range(101, 0, 1).map((t) => t ** 1.7));
        const ref = e.sample(ts);
        withBuffer(ts, (tb) => withBuffer(101, (ob) => {
          assert.equal(e.sample(tb, ob), ob);
          assert.deepEqual(Array.from(ob.array), Array.from(ref));
          assert.deepEqual(Array.from(e.sample(tb)), Array.from(ref));
        }));
        withBuffer([0, 0.5, 1.5], (tb) => withBuffer(3, (ob) =>
          assert.throws(() => e.sample(tb, ob), (err) => err instanceof RangeError && /ts\[2\]/.test(err.message))));
      });
    }
  });

  test('ArcLengthTable.parameters: exactly the copying path', () => {
    disposing(ib.catmullRom(P2), (c) => {
      const table = c.arcLength();
      try {
        const ss = new Float64Array(range(57, 0, table.length));
        const ref = table.parameters(ss);
        withBuffer(ss, (sb) => withBuffer(57, (ob) => {
          table.parameters(sb, ob);
          assert.deepEqual(Array.from(ob.array), Array.from(ref));
        }));
      } finally {
        table.dispose();
      }
    });
  });

  test('slerpBatch: exactly the copying path; lengths and unit norms checked', () => {
    const n = 33;
    const q1s = new Float64Array(4 * n), q2s = new Float64Array(4 * n), us = new Float64Array(n);
    for (let i = 0; i < n; i++) {
      const a = 0.1 * i, b = 2 - 0.07 * i;
      q1s.set([Math.sin(a), 0, 0, Math.cos(a)], 4 * i);
      q2s.set([0, Math.sin(b) * 0.6, Math.sin(b) * 0.8, Math.cos(b)], 4 * i);
      us[i] = i / (n - 1);
    }
    const ref = ib.slerpBatch(q1s, q2s, us);
    withBuffer(q1s, (a) => withBuffer(q2s, (b) => withBuffer(us, (u) => withBuffer(4 * n, (o) => {
      assert.equal(ib.slerpBatch(a, b, u, o), o);
      assert.deepEqual(Array.from(o.array), Array.from(ref));
      assert.deepEqual(Array.from(ib.slerpBatch(a, q2s, u)), Array.from(ref), 'mixed: copied through');
      withBuffer(4 * n - 1, (short) =>
        assert.throws(() => ib.slerpBatch(a, b, u, short), /slerpBatch: out holds 131 numbers, needs 132/));
      withBuffer(n - 1, (u2) =>
        assert.throws(() => ib.slerpBatch(a, b, u2, o), /slerpBatch: q1s has 132 numbers, expected 4 \* us.length = 128/));
      const bad = a.slice();
      bad[4 * 5] = 2;  // q1s[5] no longer a unit quaternion
      withBuffer(bad, (a2) => assert.throws(() => ib.slerpBatch(a2, b, u, o), /slerpBatch: q1s\[5\] must be a unit quaternion/));
    }))));
  });
});

describe('Lattice.deform with buffers', () => {
  test('exactly the copying path; a transform or a short out handled', () => {
    const lattice = ib.lattice({ origin: [0, 0, 0], s: [2, 0, 0], t: [0, 2, 0], u: [0, 0, 2], divisions: 3, degree: 3 });
    try {
      lattice.setControlPoint(1, 2, 1, [0.9, 1.6, 0.5]);
      const v = new Float64Array(3 * 40).map((_, i) => (Math.sin(i * 1.3) + 1) * 0.95);
      const ref = lattice.deform(v);
      withBuffer(v, (vb) => withBuffer(v.length, (ob) => {
        assert.equal(lattice.deform(vb, undefined, ob), ob);
        assert.deepEqual(Array.from(ob.array), Array.from(ref));
        const m = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0, 0, 1];
        assert.deepEqual(Array.from(lattice.deform(vb, { transform: m }, ob).array), Array.from(lattice.deform(v, { transform: m })));
        withBuffer(v.length - 3, (short) => assert.throws(() => lattice.deform(vb, undefined, short), /Lattice.deform: out holds 117 numbers, needs 120/));
      }));
      withBuffer(7, (odd) => withBuffer(7, (ob) => assert.throws(() => lattice.deform(odd, undefined, ob), /not a multiple of 3/)));
    } finally {
      lattice.dispose();
    }
  });
});

describe('buffers of another module instance', () => {
  // A second URL of the sources' index.js is a second module record, so its load()
  // instantiates a second WASM module (heap.js and the classes are shared): the case where a
  // buffer's address would be read in the wrong heap. (The package's entry point is one
  // bundled module: a second copy of it has classes of its own.)
  test('a TypeError naming the call and argument; the buffer still works where it was made', async () => {
    const ib = await (await import('../../wasm/js/index.js')).load();
    const { load } = await import(`../../wasm/js/index.js?instance=second`);
    const other = await load();
    assert.notEqual(other, ib);
    const curve = ib.catmullRom(P2), curveB = other.catmullRom(P2);
    const lattice = ib.lattice({ divisions: 2 });
    const foreign = other.float64Buffer([0, 0.5, 1]), foreignOut = other.float64Buffer(6);
    const foreign32 = other.float32Buffer(9), own32 = ib.float32Buffer(9), own = ib.float64Buffer([0, 0.5, 1]);
    const before = ib.liveInstances();
    try {
      const isForeign = (name) => (e) => e instanceof TypeError &&
        new RegExp(`^Curve\\.points: ${name} is a Float64Buffer of another inbetween module instance`).test(e.message);
      const ownOut = ib.float64Buffer(6);
      assert.throws(() => curve.points(foreign, ownOut), isForeign('us'));
      ownOut.dispose();
      assert.throws(() => curve.points(foreign), isForeign('us'));                      // buffer on one side
      assert.throws(() => curve.points([0, 0.5, 1], foreignOut), isForeign('out'));
      assert.throws(() => curve.points(own, foreignOut), isForeign('out'));
      assert.throws(() => lattice.deform(foreign32, undefined, own32),
        (e) => e instanceof TypeError && /^Lattice\.deform: vertices is a Float32Buffer of another inbetween module instance/.test(e.message));
      assert.throws(() => lattice.deform(own32, undefined, foreign32),
        (e) => e instanceof TypeError && /^Lattice\.deform: out is a Float32Buffer of another inbetween module instance/.test(e.message));
      assert.throws(() => ib.slerpBatch(foreign, foreign, foreign, foreignOut),
        (e) => e instanceof TypeError && /^slerpBatch: q1s is a Float64Buffer of another inbetween module instance/.test(e.message));
      assert.equal(ib.liveInstances(), before);
      // Where it was made, the same buffers give the copying path's numbers.
      assert.deepEqual(Array.from(curveB.points(foreign, foreignOut).array), Array.from(curve.points([0, 0.5, 1])));
    } finally {
      for (const x of [curve, curveB, lattice, foreign, foreignOut, foreign32, own32, own]) x.dispose();
    }
  });
});
