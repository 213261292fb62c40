// SPDX-License-Identifier: MIT
// The argument module (wasm/js/args.js) that every topic module uses: its helpers' messages,
// and that no topic module carries a copy of them.
import test from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { choice, describe, isFlatNumbers, isTypedArray, pointsOfDim, vector } from '../../wasm/js/args.js';

const JS_DIR = fileURLToPath(new URL('../../wasm/js/', import.meta.url));

test('describe: how a bad argument is shown', () => {
  assert.equal(describe(null), 'null');
  assert.equal(describe([1]), 'an array');
  assert.equal(describe(new Float32Array(2)), 'a Float32Array');
  assert.equal(describe({}), 'an object');
  assert.equal(describe('1'), 'string "1"');
  assert.equal(describe(undefined), 'undefined');
  assert.equal(describe(2), 'number "2"');
});

test('isTypedArray / isFlatNumbers', () => {
  assert.equal(isTypedArray(new Uint8Array(1)), true);
  assert.equal(isTypedArray(new DataView(new ArrayBuffer(8))), false);
  assert.equal(isTypedArray([1, 2]), false);
  assert.equal(isFlatNumbers([1, 2]), true);
  assert.equal(isFlatNumbers([[1, 2]]), false);
  assert.equal(isFlatNumbers([]), false);
  assert.equal(isFlatNumbers(new Float64Array(0)), true);
});

test('choice: the index, TypeError for a non-string, RangeError for another string', () => {
  assert.equal(choice('f', 'options.kind', 'cylinder', ['box', 'cylinder']), 1);
  assert.throws(() => choice('f', 'options.kind', 1, ['box', 'cylinder']),
    { name: 'TypeError', message: `f: options.kind must be one of 'box', 'cylinder' (got number "1")` });
  assert.throws(() => choice('f', 'options.kind', 'sphere', ['box', 'cylinder']),
    { name: 'RangeError', message: `f: options.kind must be one of 'box', 'cylinder' (got 'sphere')` });
});

test('vector and pointsOfDim: lengths and dimensions named', () => {
  assert.deepEqual(vector('f', 'p', new Float32Array([1, 2, 3]), 3), [1, 2, 3]);
  assert.throws(() => vector('f', 'p', [1, 2], 3), { name: 'RangeError', message: 'f: p must have 3 numbers [x, y, z] (got 2)' });
  assert.throws(() => vector('f', 'p', [1, NaN, 2], 3), { name: 'RangeError', message: 'f: p[1] must be finite (got NaN)' });
  assert.deepEqual(Array.from(pointsOfDim('f', 'v', [[1, 2, 3]], 3)), [1, 2, 3]);
  assert.deepEqual(Array.from(pointsOfDim('f', 'v', [1, 2, 3, 4, 5, 6], 3)), [1, 2, 3, 4, 5, 6]);
  assert.throws(() => pointsOfDim('f', 'v', [[1, 2]], 3), { name: 'RangeError', message: 'f: v must be 3D points (got 2 coordinates)' });
});

test('no topic module defines its own describe, choice or typed-array check', () => {
  const own = /\b(function\s+(describe|choice|isTyped\w*|isNumberArray|isFlat\w*)\b|const\s+(describe|choice|isTyped\w*|isNumberArray|isFlat\w*)\s*=)/;
  const copies = readdirSync(JS_DIR)
    .filter((f) => f.endsWith('.js') && f !== 'args.js')
    .filter((f) => own.test(readFileSync(JS_DIR + f, 'utf8')));
  assert.deepEqual(copies, []);
});
