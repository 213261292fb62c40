// SPDX-License-Identifier: MIT
// Failing constructions free what they allocated: the factories and wrapper constructors that
// build an object owning C++ state, each made to fail many times (in the core, after the
// handle exists, or in the wrapper after the handle was made), leave the live-instance count
// and the bytes malloc has in use exactly where they were.
//
// The measure: mallinfo().uordblks (heapInUse, a test-only binding): the bytes handed out and
// not taken back. The memory's size is no measure: it grows in 64 KiB pages, never shrinks,
// and a leak of a few hundred bytes per call hides in a free page for a long time. One warm-up
// round first, so storage made once (exception machinery, message strings) is not counted.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { curvesApi } from '../../wasm/js/curves.js';
import { easingApi } from '../../wasm/js/easing.js';
import { springApi } from '../../wasm/js/spring.js';
import { quaternionApi } from '../../wasm/js/quaternion.js';
import { meshApi } from '../../wasm/js/mesh.js';
import { shapesApi } from '../../wasm/js/shapes.js';
import { deformApi } from '../../wasm/js/deform.js';
import { ffdApi } from '../../wasm/js/ffd.js';
import { morphApi } from '../../wasm/js/morph.js';
import { shape3dApi } from '../../wasm/js/shape3d.js';
import { svgPathApi } from '../../wasm/js/svgpath.js';

const { default: create } = await import('../../dist/inbetween.mjs');
// A module of its own (the topic APIs on it), so the test can read its heap counter.
const m = await create({ wasmBinary: readFileSync(new URL('../../dist/inbetween.wasm', import.meta.url)) });
const api = {
  ...curvesApi(m), ...easingApi(m), ...springApi(m), ...quaternionApi(m), ...meshApi(m), ...shapesApi(m),
  ...deformApi(m), ...ffdApi(m), ...morphApi(m), ...shape3dApi(m), ...svgPathApi(m),
};

const image = (w, h) => ({ width: w, height: h, data: new Uint8ClampedArray(4 * w * h).map((_, i) => (i * 37) % 256) });
const grid = (c, r, bump = 0) => {
  const points = [];
  for (let j = 0; j < r; j++) for (let i = 0; i < c; i++) points.push([(i * 7) / (c - 1), (j * 7) / (r - 1) + (i === 1 && j === 1 ? bump : 0)]);
  return { cols: c, rows: r, points };
};
const ring = (n, r) => Array.from({ length: n }, (_, i) => [r * Math.cos((2 * Math.PI * i) / n), r * Math.sin((2 * Math.PI * i) / n)]);
const P = [[0, 0], [1, 2], [3, 3], [4, 1], [5, 0]];

// Each makes something that owns C++ state (or parses a string argument) and fails.
const FAILING = {
  'catmullRom: one point': () => api.catmullRom([[0, 0]]),
  'bspline: degree above the limit': () => api.bspline(P, { degree: 200 }),
  'fromSvgPath: a path that stops mid-command': () => api.fromSvgPath('M 0 0 C 1 1 2'),
  'easeFromSvgPath: a path that is no function of x': () => api.easeFromSvgPath('M 0 0 L 1 1 L 0.5 2'),
  'parseSvgPath: an unknown command': () => api.parseSvgPath('M 0 0 X 1 1'),
  'twist: a zero axis (the core fails inside the chain binding)': () => api.twist([[0, 0, 0], [1, 1, 1]], { axis: [0, 0, 0], rate: 1 }),
  'penner: an unknown name': () => api.penner('easeInSideways'),
  'cubicBezierEase: x outside [0, 1]': () => api.cubicBezierEase(2, 0, 0.5, 1),
  'easeSineConstant: k1 > k2': () => api.easeSineConstant({ k1: 0.9, k2: 0.1 }),
  'spring: negative mass': () => api.spring({ mass: -1, stiffness: 100, damping: 10 }),
  'quaternionCurve: one key': () => api.quaternionCurve([[0, 0, 0, 1]]),
  'mesh: a triangle repeating a vertex': () => api.mesh({ positions: [0, 0, 0, 1, 0, 0, 0, 1, 0], triangles: [0, 0, 1] }),
  'lattice: coplanar axes': () => api.lattice({ s: [1, 0, 0], t: [0, 1, 0], u: [1, 1, 0] }),
  'gridDeformer: no cells': () => api.gridDeformer({ cells: [0, 0] }),
  // The handle exists, then the wrapper's own call fails (pins checked after construction).
  'shapeInterpolator: a pin on a vertex that does not exist': () =>
    api.shapeInterpolator([ring(5, 1), ring(7, 2)], { pins: [{ shape: 0, vertex: 99, path: [[0, 0, 0]] }] }),
  'featureMorph: a line of zero length': () =>
    api.featureMorph(image(8, 8), image(8, 8), [[[[1, 1], [1, 1]], [[1, 2], [6, 2]]]]),
  'meshMorph: grids of different sizes': () => api.meshMorph(image(8, 8), image(8, 8), grid(3, 3), grid(4, 3)),
};

test('failing constructions leave no instance and no heap bytes behind', () => {
  const runAll = (times) => {
    for (const [name, make] of Object.entries(FAILING))
      for (let i = 0; i < times; i++) {
        let made;
        try {
          made = make();
        } catch (e) {
          if (!(e instanceof RangeError || e instanceof TypeError)) throw new Error(`${name}: threw ${e}`, { cause: e });
          continue;
        }
        made.dispose?.();
        throw new Error(`${name}: did not fail, so it checks nothing`);
      }
  };
  runAll(2);  // warm-up
  const live = m.liveInstances(), bytes = m.heapInUse();
  runAll(200);
  assert.equal(m.liveInstances(), live, 'live instances');
  assert.equal(m.heapInUse(), bytes, 'bytes in use by malloc');
});

test('the measure sees a leak: one undisposed curve per round is counted', () => {
  const bytes = m.heapInUse();
  const kept = Array.from({ length: 20 }, () => api.catmullRom(P));
  assert.ok(m.heapInUse() > bytes, 'a kept curve grows the bytes in use');
  for (const c of kept) c.dispose();
  assert.equal(m.heapInUse(), bytes, 'and disposing gives them back');
});
