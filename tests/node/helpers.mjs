// SPDX-License-Identifier: MIT
// Shared by the node:test files (not itself a test: the runner picks *.test.mjs).
import assert from 'node:assert/strict';
import { after } from 'node:test';
import { load } from 'inbetween';
import { staleBundle } from '../../scripts/bundle-js.mjs';

// 'inbetween' is the package's entry point, the bundle dist/js/index.js built from wasm/js/.
const stale = staleBundle();
if (stale) throw new Error(`tests/node: ${stale}`);
export const ib = await load();

// Every test file ends with as many live C++ objects as it started with.
export function checkNoLeaks() {
  const start = ib.liveInstances();
  after(() => assert.equal(ib.liveInstances(), start, 'C++ instances leaked by this file'));
}

export function close(actual, expected, tol, what = '') {
  const a = typeof actual === 'number' ? [actual] : Array.from(actual);
  const e = typeof expected === 'number' ? [expected] : Array.from(expected);
  assert.equal(a.length, e.length, `${what}: length ${a.length} vs ${e.length}`);
  for (let i = 0; i < a.length; i++)
    assert.ok(Math.abs(a[i] - e[i]) <= tol, `${what}[${i}]: ${a[i]} vs ${e[i]} (tol ${tol})`);
}

// Runs f(obj) and disposes obj (a curve or a table), even when f throws.
export function disposing(obj, f) {
  try {
    return f(obj);
  } finally {
    obj.dispose();
  }
}

export const sub = (a, b) => a.map((v, i) => v - b[i]);
export const norm = (a) => Math.hypot(...a);
export const lerp = (a, b, t) => a.map((v, i) => v + (b[i] - v) * t);
export const range = (n, lo, hi) => Array.from({ length: n }, (_, i) => lo + ((hi - lo) * i) / (n - 1));
