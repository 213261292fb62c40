// SPDX-License-Identifier: MIT
// Frames along paths through the package: orthonormal right-handed frames for every method,
// Frenet filled spans on a straight run, a center of interest looked at, a rotation-minimizing
// frame that closes with closeTwist, and bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing, range } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const at = (flat, i) => Array.from(flat.subarray(3 * i, 3 * i + 3));
const sub = (a, b) => a.map((v, i) => v - b[i]);
const unit = (a) => { const l = Math.hypot(...a); return a.map((v) => v / l); };

// A helix through points (a smooth 3D curve with non-zero curvature everywhere).
const helix = () => ib.catmullRom(range(13, 0, 4 * Math.PI).map((t) => [3 * Math.cos(t), 3 * Math.sin(t), t]));
// A closed non-planar loop.
// (A symmetric loop such as z = sin 3t closes with no twist at all: this one leaves ~0.3 rad.)
const loop = () => ib.catmullRom([[0, 0, 0], [4, 0, 1], [4, 4, 3], [0, 4, 0], [-1, 2, -2]], { closed: true });
// A straight run (segment 0) then a turn.
const straightThenTurn = () => ib.bezier([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [5, 1, 0], [5, 2, 1]]);

function checkOrthonormal(f, n, what) {
  for (const k of ['position', 'tangent', 'normal', 'binormal']) {
    assert.ok(f[k] instanceof Float64Array, `${what}: ${k} is a Float64Array`);
    assert.equal(f[k].length, 3 * n, `${what}: ${k} has 3 per u`);
    assert.ok(f[k].every(Number.isFinite), `${what}: ${k} finite`);
  }
  for (let i = 0; i < n; i++) {
    const t = at(f.tangent, i), nn = at(f.normal, i), b = at(f.binormal, i);
    close([dot(t, t), dot(nn, nn), dot(b, b)], [1, 1, 1], 1e-9, `${what} unit ${i}`);
    close([dot(t, nn), dot(t, b), dot(nn, b)], [0, 0, 0], 1e-9, `${what} orthogonal ${i}`);
    close(cross(t, nn), b, 1e-9, `${what} right-handed ${i}`);
  }
}

describe('frames', () => {
  test('orthonormal and right-handed for every method, 3D and 2D curves', () => {
    for (const make of [helix, loop, straightThenTurn, () => ib.catmullRom([[0, 0], [2, 1], [3, -1], [5, 0]])]) {
      disposing(make(), (c) => {
        const us = range(101, c.domain[0], c.domain[1]);
        for (const method of ['frenet', 'rotationMinimizing', 'centerOfInterest']) {
          const opts = method === 'centerOfInterest' ? { method, center: [0.5, 20, 3] } : { method };
          const f = ib.frames(c, us, opts);
          checkOrthonormal(f, us.length, `${method} dim ${c.dim}`);
          us.forEach((u, i) => close(at(f.position, i), c.dim === 3 ? c.point(u) : [...c.point(u), 0], 1e-12, `position ${i}`));
          if (method !== 'centerOfInterest')
            us.forEach((u, i) => {
              const d = c.derivative(u);
              close(at(f.tangent, i), unit(c.dim === 3 ? d : [...d, 0]), 1e-9, `${method} tangent ${i}`);
            });
          assert.ok(Array.isArray(f.filled));
          assert.equal(typeof f.closingTwist, 'number');
        }
      });
    }
  });

  test('Frenet: binormal along P\' x P\'\', normal towards the centre of curvature (EQ 56)', () => {
    disposing(helix(), (c) => {
      // the interior (an open Catmull-Rom's end segments may hold an inflection)
      const us = range(25, 1.5, c.domain[1] - 1.5);
      const f = ib.frames(c, us);
      assert.deepEqual(f.filled, []);
      us.forEach((u, i) => {
        const b = unit(cross(c.derivative(u), c.derivative(u, 2)));
        close(at(f.binormal, i), b, 1e-9, `binormal ${i}`);
        // d2P has a positive component along the normal
        assert.ok(dot(at(f.normal, i), c.derivative(u, 2)) > 0, `normal towards the centre ${i}`);
      });
    });
  });

  test('Frenet: a straight run is reported as filled, and its frames rotate smoothly about the tangent', () => {
    disposing(straightThenTurn(), (c) => {
      const us = range(81, 0, 2);
      const f = ib.frames(c, us);
      assert.ok(f.filled.length >= 1, 'a filled span');
      const [u0, u1] = f.filled[0];
      assert.ok(u0 <= 0.05 && u1 >= 0.95 && u1 <= 1.05, `span [${u0}, ${u1}] covers the straight segment [0, 1]`);
      checkOrthonormal(f, us.length, 'filled');
      for (let i = 1; i < us.length; i++) {
        const jump = Math.hypot(...sub(at(f.normal, i), at(f.normal, i - 1)));
        assert.ok(jump < 0.5, `no flip at ${us[i]} (${jump})`);
      }
    });
  });

  test('center of interest: the tangent looks at the centre; up is respected; a COI path', () => {
    disposing(helix(), (c) => {
      const us = range(31, 0, c.domain[1]);
      const center = [1, 2, 20];
      const f = ib.frames(c, us, { method: 'centerOfInterest', center, up: [0, 0, 1] });
      checkOrthonormal(f, us.length, 'coi');
      for (let i = 0; i < us.length; i++) {
        close(at(f.tangent, i), unit(sub(center, at(f.position, i))), 1e-9, `looks at the centre ${i}`);
        close(dot(at(f.binormal, i), [0, 0, 1]), 0, 1e-9, `right vector level ${i}`);
        assert.ok(dot(at(f.normal, i), [0, 0, 1]) > 0, `camera up along +z ${i}`);
      }
      disposing(ib.catmullRom(range(13, 0, 12).map((x) => [x, 4 * (x % 2), 15])), (coi) => {  // same domain [0, 12]
        const g = ib.frames(c, us, { method: 'centerOfInterest', center: coi, up: [0, 0, 1] });
        checkOrthonormal(g, us.length, 'coi path');
        us.forEach((u, i) => close(at(g.tangent, i), unit(sub(coi.point(u), at(g.position, i))), 1e-9, `looks at COI(u) ${i}`));
      });
    });
  });

  test('rotation-minimizing: no twist about the tangent; initialNormal; closeTwist closes the loop', () => {
    disposing(loop(), (c) => {
      const us = range(801, c.domain[0], c.domain[1]);
      const open = ib.frames(c, us, { method: 'rotationMinimizing', initialNormal: [0, 0, 1] });
      checkOrthonormal(open, us.length, 'rmf');
      close(open.closingTwist, 0, 0, 'no closeTwist: 0');
      // initial normal: [0, 0, 1] projected normal to the first tangent
      const t0 = at(open.tangent, 0);
      close(at(open.normal, 0), unit(sub([0, 0, 1], t0.map((v) => v * dot(t0, [0, 0, 1])))), 1e-9, 'initial normal');
      for (let i = 1; i < us.length; i++) {
        const twist = dot(at(open.normal, i), at(open.binormal, i - 1));
        assert.ok(Math.abs(twist) < 2e-3, `no rotation about the tangent at ${i} (${twist})`);
      }
      const last = us.length - 1;
      const gap = Math.acos(Math.min(1, dot(at(open.normal, 0), at(open.normal, last))));
      assert.ok(gap > 1e-3, `this loop leaves a twist (${gap})`);

      const closed = ib.frames(c, us, { method: 'rotationMinimizing', initialNormal: [0, 0, 1], closeTwist: true });
      checkOrthonormal(closed, us.length, 'rmf closed');
      assert.ok(Number.isFinite(closed.closingTwist) && Math.abs(closed.closingTwist) > 1e-3, `closingTwist ${closed.closingTwist}`);
      close(Math.abs(closed.closingTwist), gap, 1e-6, 'the twist spread is the gap');
      close(at(closed.normal, last), at(closed.normal, 0), 1e-6, 'normal closes');
      close(at(closed.binormal, last), at(closed.binormal, 0), 1e-6, 'binormal closes');
    });
  });

  test('banking leans the frame into the turn', () => {
    disposing(ib.catmullRom([[0, 0, 0], [5, 0, 0], [10, 5, 0], [10, 10, 0]]), (c) => {
      const us = range(51, 0, c.domain[1]);
      const flat = ib.frames(c, us, { method: 'rotationMinimizing', initialNormal: [0, 0, 1] });
      const banked = ib.frames(c, us, { method: 'rotationMinimizing', initialNormal: [0, 0, 1], bank: 2 });
      checkOrthonormal(banked, us.length, 'banked');
      const i = 25;  // in the turn
      assert.ok(Math.abs(dot(at(banked.normal, i), at(flat.normal, i))) < 1 - 1e-6, 'the normal is rotated');
      close(at(banked.tangent, i), at(flat.tangent, i), 1e-12, 'about the tangent');
    });
  });
});

describe('bad input', () => {
  test('types, methods, options of another method', () => {
    disposing(helix(), (c) => {
      throwsExactly(() => ib.frames([[0, 0, 0]], [0]), TypeError, /^frames: curve must be a Curve/);
      throwsExactly(() => ib.frames(c, 'u'), TypeError, /^frames: us must be an array of numbers/);
      throwsExactly(() => ib.frames(c, [0], { method: 'bishop' }), RangeError, /^frames: options.method must be one of 'frenet', 'rotationMinimizing', 'centerOfInterest'/);
      throwsExactly(() => ib.frames(c, [0], { center: [0, 0, 0] }), TypeError, /^frames: options.center applies to method 'centerOfInterest' only/);
      throwsExactly(() => ib.frames(c, [0], { method: 'centerOfInterest', closeTwist: true }), TypeError, /^frames: options.closeTwist applies to method 'rotationMinimizing'/);
      throwsExactly(() => ib.frames(c, [0], { method: 'centerOfInterest', center: [0, NaN, 0] }), RangeError, /^frames: options.center\[1\] must be finite/);
      throwsExactly(() => ib.frames(c, [0], { method: 'centerOfInterest', up: [0, 1, 0, 0] }), RangeError, /^frames: options.up must have 3 numbers/);
      throwsExactly(() => ib.frames(c, [0], { method: 'centerOfInterest', center: 'origin' }), TypeError, /^frames: options.center must be an \[x, y, z\] array or a Curve/);
      throwsExactly(() => ib.frames(c, [0], { method: 'rotationMinimizing', bank: NaN }), RangeError, /^frames: options.bank must be finite/);
      throwsExactly(() => ib.frames(c, [0], { methd: 'frenet' }), TypeError, /^frames: unknown option 'methd'/);
    });
  });

  test('us out of the domain, NaN, empty, decreasing for rotation-minimizing', () => {
    disposing(helix(), (c) => {
      throwsExactly(() => ib.frames(c, [0, c.domain[1] + 1]), RangeError, /^frames: us\[1\] must lie in \[0, /);
      throwsExactly(() => ib.frames(c, [-1]), RangeError, /^frames: us\[0\] must lie in \[0, /);
      throwsExactly(() => ib.frames(c, [0, NaN]), RangeError, /^frames: us\[1\] must be finite/);
      throwsExactly(() => ib.frames(c, []), RangeError, /^frames: us must not be empty/);
      throwsExactly(() => ib.frames(c, [1, 0.5], { method: 'rotationMinimizing' }), RangeError, /^frames: us must be non-decreasing/);
      const disposed = helix();
      disposed.dispose();
      throwsExactly(() => ib.frames(disposed, [0]), Error, /this Curve has been disposed/);
      throwsExactly(() => ib.frames(c, [0], { method: 'centerOfInterest', center: disposed }), Error, /this Curve has been disposed/);
    });
  });
});
