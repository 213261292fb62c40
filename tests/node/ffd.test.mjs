// SPDX-License-Identifier: MIT
// Free-form deformation through the package: identity at rest for every degree, EQ 72
// against a plain Bernstein sum, affine maps, the cylinder, a C1 join measured from both
// sides, sequential / hierarchical / moving / key-framed FFDs, and bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing } from './helpers.mjs';
import { rng } from './random.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}


const frame = { origin: [-1, 0.5, 2], s: [2, 0.3, -0.1], t: [0.4, 1.5, 0.2], u: [-0.3, 0.1, 1.2] };
const at = (s, t, u) => [0, 1, 2].map((c) => frame.origin[c] + s * frame.s[c] + t * frame.t[c] + u * frame.u[c]);
function pointsIn(n, r, lo = 0, hi = 1) {
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) out.set(at(lo + (hi - lo) * r(), lo + (hi - lo) * r(), lo + (hi - lo) * r()), 3 * i);
  return out;
}
const binom = (n, k) => { let r = 1; for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i; return r; };
const bern = (n, i, x) => binom(n, i) * (1 - x) ** (n - i) * x ** i;

// column-major affine matrix: a rotation about z, a shear and a translation
const A = [0.8, 0.6, 0, 0, -0.6, 0.8, 0.3, 0, 0.1, 0, 1.5, 0, 0.3, -1.2, 2, 1];
const applyA = (p) => [0, 1, 2].map((r) => A[r] * p[0] + A[4 + r] * p[1] + A[8 + r] * p[2] + A[12 + r]);

describe('ffd', () => {
  test('the undeformed lattice reproduces every point to 1e-12, every degree', () => {
    const r = rng(7);
    for (let div = 1; div <= 6; div++)
      for (let deg = 1; deg <= div; deg++)
        disposing(ib.lattice({ ...frame, divisions: [div, 3, div], degree: [deg, 3, 1] }), (L) => {
          const p = pointsIn(100, r);
          close(L.deform(p), p, 1e-12, `divisions ${div} degree ${deg}`);
        });
    disposing(ib.lattice({ kind: 'cylinder', divisions: [3, 10, 2], degree: [2, 3, 2] }), (C) => {
      assert.deepEqual(C.counts, [4, 10, 3]);
      const p = new Float64Array(300);
      for (let i = 0; i < 100; i++) {
        const rr = 0.99 * r(), th = 2 * Math.PI * r();
        p.set([rr * Math.cos(th), rr * Math.sin(th), r()], 3 * i);
      }
      close(C.deform(p), p, 1e-12, 'cylinder at rest');
    });
  });

  test('degree = divisions is EQ 72; rest points are EQ 71', () => {
    const r = rng(3);
    disposing(ib.lattice({ ...frame, divisions: [2, 3, 2] }), (L) => {
      assert.deepEqual(L.degree, [2, 3, 2]);
      close(L.controlPoint(1, 2, 2), at(0.5, 2 / 3, 1), 1e-14, 'EQ 71');
      const cp = L.controlPoints().map((v) => v + (r() - 0.5) * 0.6);
      L.setControlPoints(cp);
      for (let n = 0; n < 20; n++) {
        const [s, t, u] = [r(), r(), r()];
        const ref = [0, 0, 0];
        for (let i = 0; i <= 2; i++)
          for (let j = 0; j <= 3; j++)
            for (let k = 0; k <= 2; k++) {
              const w = bern(2, i, s) * bern(3, j, t) * bern(2, k, u);
              const q = L.index(i, j, k);
              for (let c = 0; c < 3; c++) ref[c] += w * cp[3 * q + c];
            }
        close(L.deform(at(s, t, u)), ref, 1e-12, 'EQ 72');
        close(L.localCoordinates(at(s, t, u)), [s, t, u], 1e-13, 'EQ 67-69');
      }
    });
  });

  test('a lattice moved by an affine map moves points by that map (inside, extrapolated outside)', () => {
    const r = rng(5);
    for (const degree of [1, 2, 3]) {
      disposing(ib.lattice({ ...frame, divisions: 4, degree: [degree, degree, 4], outside: 'extrapolate' }), (L) => {
        const cp = L.controlPoints();
        const moved = new Float64Array(cp.length);
        for (let i = 0; i < cp.length; i += 3) moved.set(applyA(cp.subarray(i, i + 3)), i);
        L.setControlPoints(moved);
        for (const [lo, hi, tol] of [[0, 1, 1e-12], [1.1, 1.6, 1e-11]]) {
          const p = pointsIn(50, r, lo, hi);
          const got = L.deform(p);
          for (let i = 0; i < 50; i++) close(got.subarray(3 * i, 3 * i + 3), applyA(p.subarray(3 * i, 3 * i + 3)), tol, `degree ${degree} [${lo}, ${hi}]`);
        }
      });
    }
  });

  test('points outside are left alone with keep; deform into out and with a transform', () => {
    disposing(ib.lattice({ ...frame }), (L) => {
      L.setControlPoint(3, 3, 3, [5, 5, 5]);
      const outside = at(1.5, 0.5, 0.5);
      assert.deepEqual(Array.from(L.deform(outside)), outside);
      assert.deepEqual(L.jacobian(outside), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]);
      assert.equal(L.contains(outside), false);
      assert.equal(L.contains(at(1, 0.3, 0.3)), true);
      const out = new Float64Array(6);
      const inside = [...at(0.9, 0.9, 0.9), ...at(0.2, 0.3, 0.4)];
      assert.equal(L.deform(inside, undefined, out), out);
      close(out, L.deform(inside), 0, 'out');
      // An object passing through the space (Fig. 101): deform(M x) = deform(x, { transform: M })
      const T = [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.1, 0.2, -0.1, 1];
      const moved = inside.map((v, i) => v + T[12 + (i % 3)]);
      close(L.deform(inside, { transform: T }), L.deform(moved), 1e-15, 'transform');
      // A Float64Array input is not modified.
      const f = new Float64Array(inside);
      L.deform(f);
      assert.deepEqual(Array.from(f), inside);
    });
  });

  test('cylinder: a translation of the control points translates points; continuous across theta = 0', () => {
    disposing(ib.lattice({ kind: 'cylinder', origin: [1, 2, 3], s: [2, 0, 0], t: [0, 2, 0], u: [0, 0, 3], divisions: [2, 8, 3] }), (C) => {
      assert.deepEqual(C.degree, [2, 3, 3]);
      close(C.controlPoint(2, 2, 0), [1, 4, 3], 1e-14, 'ring 2 at 90 degrees');
      close(C.localCoordinates([1 + Math.cos(1), 2 + Math.sin(1), 4.5]), [0.5, 1 / (2 * Math.PI), 0.5], 1e-14, 'r theta z');
      const cp = C.controlPoints().map((v, i) => v + [0.3, -0.2, 0.1][i % 3]);
      C.setControlPoints(cp);
      close(C.deform([1.5, 2.5, 4]), [1.8, 2.3, 4.1], 1e-12, 'translated');
      C.reset();
      C.setControlPoint(2, 0, 1, [4, 2, 4]);
      const e = 1e-9;
      const p = (th) => [1 + 1.6 * Math.cos(th), 2 + 1.6 * Math.sin(th), 4];
      close(C.deform(p(-e)), C.deform(p(e)), 1e-8, 'periodic');
      assert.ok(Math.hypot(...C.deform(p(0)).map((v, i) => v - p(0)[i])) > 0.05, 'the edit shows');
    });
  });

  test('joinLattices makes two adjacent lattices C1, measured on both sides', () => {
    const r = rng(11);
    for (const [face, keepA] of [['s', false], ['t', true], ['u', false]]) {
      const ax = { s: frame.s, t: frame.t, u: frame.u }[face];
      const bOpts = { ...frame, origin: frame.origin.map((v, i) => v + ax[i]), [face]: ax.map((v) => 0.5 * v), divisions: 3 };
      const a = ib.lattice({ ...frame, divisions: 3 });
      const b = ib.lattice({ ...bOpts, degree: face === 't' ? [3, 2, 3] : 3 });
      try {
        a.setControlPoints(a.controlPoints().map((v) => v + (r() - 0.5) * 0.4));
        b.setControlPoints(b.controlPoints().map((v) => v + (r() - 0.5) * 0.4));
        assert.equal(ib.latticeContinuity(a, b, { face }).continuity, 'none');
        const aBefore = a.controlPoints();
        const rep = ib.joinLattices(a, b, { face, keepA, samples: 5 });
        assert.equal(rep.continuity, 'C1', `face ${face}: ${JSON.stringify(rep)}`);
        assert.equal(rep.samples, 25);
        if (keepA) assert.deepEqual(a.controlPoints(), aBefore);
        // One-sided differences from each side, normal to the face.
        const n = ax.map((v) => v / Math.hypot(...ax));
        const h = 1e-6;
        for (let i = 0; i < 5; i++) {
          const [v1, v2] = [r(), r()];
          const x = { s: at(1, v1, v2), t: at(v1, 1, v2), u: at(v1, v2, 1) }[face];
          const fa = a.deform(x), fb = b.deform(x);
          close(fa, fb, 1e-12, 'C0');
          const da = fa.map((v, c) => (v - a.deform(x.map((y, k) => y - h * n[k]))[c]) / h);
          const db = fb.map((v, c) => (b.deform(x.map((y, k) => y + h * n[k]))[c] - v) / h);
          close(da, db, 1e-4 * Math.max(1, Math.hypot(...da)), `C1 face ${face}`);
        }
      } finally {
        a.dispose();
        b.dispose();
      }
    }
  });

  test('sequential, hierarchical, a moving tool and key-framed lattices', () => {
    const r = rng(13);
    const a = ib.lattice({ ...frame });
    const b = ib.lattice({ ...frame, divisions: 2 });
    const child = ib.lattice({ origin: at(0.3, 0.3, 0.3), s: frame.s.map((v) => 0.4 * v), t: frame.t.map((v) => 0.4 * v), u: frame.u.map((v) => 0.4 * v), divisions: 2 });
    const made = [];
    try {
      a.setControlPoints(a.controlPoints().map((v) => v + (r() - 0.5) * 0.3));
      b.setControlPoints(b.controlPoints().map((v) => v + (r() - 0.5) * 0.3));
      const p = pointsIn(40, r);
      close(ib.deformSequential([a, b], p), b.deform(a.deform(p)), 1e-15, 'sequential');
      close(ib.deformSequential([], p), p, 0, 'no lattices');
      // hierarchical under an affine parent: parent(child(x)) inside the child, parent(x) elsewhere
      const parent = ib.lattice({ ...frame });
      made.push(parent);
      const cp = parent.controlPoints();
      const moved = new Float64Array(cp.length);
      for (let i = 0; i < cp.length; i += 3) moved.set(applyA(cp.subarray(i, i + 3)), i);
      parent.setControlPoints(moved);
      child.setControlPoint(1, 1, 1, child.controlPoint(1, 1, 1).map((v) => v + 0.1));
      const h = ib.deformHierarchical(parent, [child], p);
      let inside = 0;
      for (let i = 0; i < 40; i++) {
        const x = Array.from(p.subarray(3 * i, 3 * i + 3));
        const inChild = child.contains(x);
        inside += inChild;
        const expect = inChild ? parent.deform(child.deform(x)) : parent.deform(x);
        close(h.subarray(3 * i, 3 * i + 3), expect, 1e-12, `hierarchical ${i}`);
      }
      const carried = child.deformedBy(parent);
      made.push(carried);
      const centre = at(0.5, 0.5, 0.5);
      close(carried.deform(centre), parent.deform(child.deform(centre)), 1e-12, 'deformedBy');
      // the tool moved by d: x -> a(x - d) + d
      const moving = a.translated([0.2, -0.1, 0.3]);
      made.push(moving);
      close(moving.origin, [-0.8, 0.4, 2.3], 1e-15, 'moved origin');
      const x = at(0.4, 0.6, 0.5).map((v, i) => v + [0.2, -0.1, 0.3][i]);
      close(moving.deform(x), a.deform(x.map((v, i) => v - [0.2, -0.1, 0.3][i])).map((v, i) => v + [0.2, -0.1, 0.3][i]), 1e-12, 'moving tool');
      // key frames
      const rest = ib.lattice({ ...frame });
      made.push(rest);
      const keys = ib.latticeKeys([0, 2], [rest, a]);
      made.push(keys);
      assert.deepEqual(keys.times, [0, 2]);
      const mid = keys.at(0.5);
      made.push(mid);
      close(mid.controlPoints(), rest.controlPoints().map((v, i) => 0.75 * v + 0.25 * a.controlPoints()[i]), 1e-14, 'linear between two keys');
      close(keys.deform(2, p), a.deform(p), 1e-15, 'at the last key');
      close(keys.deform(9, p), a.deform(p), 1e-15, 'clamped');
    } finally {
      for (const o of [a, b, child, ...made]) o.dispose();
    }
  });

  test('bad input: zero volume, degree < 1, options, shapes, disposed', () => {
    throwsExactly(() => ib.lattice({ s: [1, 0, 0], t: [0, 1, 0], u: [1, 1, 0] }), RangeError, /^lattice: s, t, u must span a volume/);
    throwsExactly(() => ib.lattice({ t: [0, 0, 0] }), RangeError, /^lattice: s, t, u must span a volume/);
    throwsExactly(() => ib.lattice({ degree: 0 }), RangeError, /^lattice: degree\[0\] must be >= 1 \(got 0\)/);
    throwsExactly(() => ib.lattice({ divisions: 2, degree: [2, 3, 2] }), RangeError, /^lattice: degree\[1\] must be <= divisions \(2\) \(got 3\)/);
    throwsExactly(() => ib.lattice({ divisions: [1.5, 2, 2] }), RangeError, /^lattice: options.divisions\[0\] must be an integer/);
    throwsExactly(() => ib.lattice({ kind: 'sphere' }), RangeError, /^lattice: options.kind must be one of 'box', 'cylinder'/);
    throwsExactly(() => ib.lattice({ degre: 2 }), TypeError, /^lattice: unknown option 'degre'/);
    throwsExactly(() => ib.lattice({ origin: [0, NaN, 0] }), RangeError, /^lattice: options.origin\[1\] must be finite/);
    throwsExactly(() => ib.lattice({ kind: 'cylinder', divisions: [2, 2, 2] }), RangeError, /^lattice: divisions\[1\] must be an integer in \[3, 64\]/);
    const L = ib.lattice();
    const other = ib.lattice({ origin: [5, 0, 0] });
    try {
      throwsExactly(() => L.deform([1, 2]), RangeError, /^Lattice.deform: vertices has 2 numbers, not a multiple of (dim = )?3/);
      throwsExactly(() => L.deform(new Float64Array([0, 0, 0, 0, NaN, 0])), RangeError, /^Lattice.deform: vertices\[1\] must be finite/);
      throwsExactly(() => L.deform('abc'), TypeError, /^Lattice.deform: vertices must be/);
      throwsExactly(() => L.deform([0, 0, 0], undefined, new Float64Array(2)), RangeError, /^Lattice.deform: out holds 2 numbers, needs 3/);
      throwsExactly(() => L.deform([0, 0, 0], { out: new Float64Array(3) }), TypeError, /^Lattice.deform: out is not an option: pass it as the last argument$/);
      throwsExactly(() => L.deform([0, 0, 0], new Float64Array(3)), TypeError, /^Lattice.deform: options must be an object \(got a Float64Array\); out is the last argument/);
      throwsExactly(() => L.setControlPoint(0, 4, 0, [0, 0, 0]), RangeError, /^Lattice.setControlPoint: j must be in \[0, 3\] \(got 4\)/);
      throwsExactly(() => L.index(0, 0, -1), RangeError, /^Lattice.index: k must be in \[0, 3\] \(got -1\)/);
      throwsExactly(() => L.setControlPoints([[0, 0, 0]]), RangeError, /^Lattice.setControlPoints: points must hold 64 control points \(got 1\)/);
      throwsExactly(() => L.transformed([1, 0, 0, 1, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]), RangeError, /^Lattice.transformed: matrix must be affine/);
      throwsExactly(() => L.transformed([1, 2, 3]), RangeError, /^Lattice.transformed: matrix must have 16 numbers/);
      throwsExactly(() => ib.joinLattices(L, other), RangeError, /^joinLattices: b's origin must be a's origin \+ a.s/);
      throwsExactly(() => ib.joinLattices(L, {}), TypeError, /^joinLattices: b must be a Lattice/);
      throwsExactly(() => ib.joinLattices(L, other, { face: 'w' }), RangeError, /^joinLattices: options.face must be one of 's', 't', 'u'/);
      throwsExactly(() => ib.latticeKeys([0], [L]), RangeError, /^latticeKeys: lattices needs at least 2 keys \(got 1\)/);
      throwsExactly(() => ib.latticeKeys([0, 1], [L, other]), RangeError, /^latticeKeys: lattices\[1\] must have the frame/);
      throwsExactly(() => ib.deformSequential([L, 3], [0, 0, 0]), TypeError, /^deformSequential: lattices\[1\] must be a Lattice/);
    } finally {
      L.dispose();
      other.dispose();
    }
    throwsExactly(() => L.deform([0, 0, 0]), Error, /^Lattice.deform: this Lattice has been disposed/);
    // A failed call leaves the module usable.
    for (let i = 0; i < 200; i++) assert.throws(() => ib.lattice({ degree: 0 }));
    disposing(ib.lattice(), (M) => close(M.deform([0.5, 0.5, 0.5]), [0.5, 0.5, 0.5], 1e-15, 'still works'));
  });
});
