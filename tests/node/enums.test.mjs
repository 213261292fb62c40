// SPDX-License-Identifier: MIT
// Enums cross the JS/WASM boundary by name: the JS API takes the documented strings (a number,
// e.g. an old index code, is a TypeError naming the option), and the bindings themselves take
// the names too, so a number handed to a binding is a TypeError and an unknown name a
// RangeError listing the names, never an index cast into the enum (a silent default).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

const { default: create } = await import('../../dist/inbetween.mjs');
const raw = await create({ wasmBinary: readFileSync(new URL('../../dist/inbetween.wasm', import.meta.url)) });
const f64 = (v) => new Float64Array(v);
const latticeRaw = (kind, outside) => raw.lattice(kind, f64([0, 0, 0]), f64([1, 0, 0]), f64([0, 1, 0]), f64([0, 0, 1]), 2, 2, 2, 2, 2, 2, outside);
const typeError = (re) => (e) => e instanceof TypeError && re.test(e.message);
const rangeError = (re) => (e) => e instanceof RangeError && re.test(e.message);

describe('enums by name', () => {
  test('the JS API refuses index codes with a TypeError naming the option', () => {
    assert.throws(() => ib.lattice({ kind: 1 }), typeError(/^lattice: options\.kind must be one of 'box', 'cylinder' \(got number "1"\)/));
    assert.throws(() => ib.lattice({ outside: 0 }), typeError(/^lattice: options\.outside must be one of 'keep', 'extrapolate'/));
    assert.throws(() => ib.smoothConvolve([1, 2, 3], { kernel: 2, dim: 1 }), typeError(/^smoothConvolve: options\.kernel must be one of 'box', 'tent', 'gaussian'/));
    assert.throws(() => ib.smoothCubic([1, 2, 3, 4], { ends: 1, dim: 1 }), typeError(/^smoothCubic: options\.ends must be one of/));
    assert.throws(() => ib.smoothingKernel(0, 1), typeError(/^smoothingKernel: kernel must be one of/));
  });

  test('the bindings take names: a number is a TypeError, an unknown name a RangeError', () => {
    assert.throws(() => latticeRaw(0, 'keep'), typeError(/^lattice: options\.kind must be one of 'box', 'cylinder' \(got a number\)/));
    assert.throws(() => latticeRaw('box', 1), typeError(/^lattice: options\.outside must be one of 'keep', 'extrapolate' \(got a number\)/));
    assert.throws(() => latticeRaw('sphere', 'keep'), rangeError(/^lattice: options\.kind must be one of 'box', 'cylinder' \(got 'sphere'\)/));
    const a = latticeRaw('box', 'keep');
    try {
      assert.deepEqual(Array.from(a.counts()), [3, 3, 3], 'built as a box of 2 divisions per axis');
      assert.throws(() => raw.latticeContinuity(a, a, 0, 9), typeError(/^latticeContinuity: options\.face must be one of 's', 't', 'u'/));
    } finally {
      a.delete();
    }
    assert.throws(() => raw.smoothingKernel(2, 1, f64([0]), false), typeError(/^smoothingKernel: kernel must be one of 'box', 'tent', 'gaussian'/));
    assert.throws(() => raw.smoothingKernel('triangle', 1, f64([0]), false), rangeError(/^smoothingKernel: kernel must be one of .* \(got 'triangle'\)/));
    assert.throws(() => raw.quatFromEuler(f64([0.1, 0.2, 0.3]), 5), typeError(/order must be one of 'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX' \(got a number\)/));
    assert.throws(() => raw.quaternionCurve(f64([0, 0, 0, 1, 0, 0, 1, 0]), 1, 0.5, false), typeError(/options\.method must be one of 'bezier', 'squad', 'catmullRom'/));
    assert.throws(() => raw.morphInterpolateLines([[1, 1, 6, 1, 1, 2, 6, 2]], 0.5, 1), typeError(/options\.interpolation must be one of 'endpoints', 'centerAngleLength'/));
    assert.throws(() => raw.shape3dSphereMap(f64([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]), new Uint32Array([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3]), 1),
      typeError(/options\.mapping must be one of 'auto', 'central', 'relaxation', 'split' \(got a number\)/));
    // The names give what the codes gave: a tent of width 2 at 1 is 1/4 (height 1/w, halfway down).
    assert.ok(Math.abs(raw.smoothingKernel('tent', 2, f64([1]), false)[0] - 0.25) < 1e-15);
  });

  test('results carry names too: lattice continuity is C1 / C0 / none', () => {
    const a = ib.lattice({ divisions: 2 }), b = ib.lattice({ origin: [1, 0, 0], divisions: 2 });
    try {
      assert.equal(ib.latticeContinuity(a, b).continuity, 'C1');  // two rest lattices side by side: the identity
      b.setControlPoint(0, 1, 1, [1.2, 0.5, 0.5]);
      assert.equal(ib.latticeContinuity(a, b).continuity, 'none');  // the shared face no longer matches
    } finally {
      a.dispose();
      b.dispose();
    }
  });
  test('arc-length, easing, warp and shape bindings take names too', () => {
    // A number where a name belongs is a TypeError; an unknown name a RangeError; the names work.
    assert.throws(() => raw.steps(4, 1), typeError(/^steps: jump must be one of 'start', 'end', 'none', 'both' \(got a number\)/));
    assert.throws(() => raw.steps(4, 'middle'), rangeError(/^steps: jump must be one of .* \(got 'middle'\)/));
    const s = raw.steps(4, 'start');
    try {
      assert.equal(s.at(0.1), 0.25, "steps(4, 'start') jumps at t = 0");
    } finally {
      s.delete();
    }
    const f1 = f64([0, 1]), v1 = f64([1, 1]), x1 = f64([0, 0]);
    assert.throws(() => raw.distanceTimeFromVelocity(f1, v1, x1, 0, 'scale', {}), typeError(/options\.interpolation must be one of 'linear', 'spline' \(got a number\)/));
    assert.throws(() => raw.distanceTimeFromVelocity(f1, v1, x1, 'linear', 2, {}), typeError(/options\.normalize must be one of 'none', 'scale', 'adjustEnd' \(got a number\)/));
    const square = [f64([0, 0, 1, 0, 1, 1, 0, 1])];
    assert.throws(() => raw.associateShapes(square.concat(square), [true, true], 0, false, false, 0), typeError(/options\.association must be one of 'auto', 'arcLength', 'index' \(got a number\)/));
    assert.throws(() => raw.ringRoles(square, [true], 1), typeError(/options\.fillRule must be one of 'nonzero', 'evenodd' \(got a number\)/));
    assert.deepEqual(Array.from(raw.ringRoles(square, [true], 'evenodd')), [0], 'one square: an outer ring');
  });
});
