// SPDX-License-Identifier: MIT
// tests/node/cssround.test.mjs: the Speed page's shortened linear() (web/speed/cssround.js).
//
// For eases of every kind (smooth, overshooting, a jump) and three tolerances: the rounded
// string parses back to stops in order, is never longer than the library's, and evaluated
// as CSS does (piecewise linear) on a grid offset from the one the rounding was checked on
// stays within the tolerance of the ease (1.1 x: between its check points the error can grow
// by at most the slope difference times half a grid step, 2.5e-5 here).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { load } from '../../wasm/js/index.js';
import { roundedLinear, parseLinear, evaluateLinear } from '../../web/speed/cssround.js';

const ib = await load();
const N = 20000;
const offset = Float64Array.from({ length: N }, (_, i) => (i + 0.5) / N);

const cases = [
  ['sine', () => ib.easeSine()],
  ['easeOutBack', () => ib.penner('easeOutBack')],
  ['easeOutElastic', () => ib.penner('easeOutElastic')],
  ['spring', () => ib.spring({ duration: 0.8, bounce: 0.25 })],
  ['cubic-bezier', () => ib.cubicBezierEase(0.68, -0.55, 0.27, 1.55)],
];

for (const [name, make] of cases) {
  for (const tol of [0.01, 0.001, 0.0001]) {
    test(`${name}, tolerance ${tol}: fewer characters, still within the tolerance`, () => {
      const ease = make();
      try {
        const lib = ease.toCssLinear({ tolerance: tol });
        const r = roundedLinear(lib.stops, ease, tol);
        assert.ok(r, 'a rounding within the tolerance exists');
        assert.equal(r.chars, r.css.length);
        assert.ok(r.css.length <= lib.css.length, `${r.css.length} <= ${lib.css.length}`);
        const stops = parseLinear(r.css);
        assert.equal(stops.length, lib.stops.length);
        for (let i = 1; i < stops.length; i++) assert.ok(stops[i].t >= stops[i - 1].t, 'positions in order');
        const exact = ease.sample(offset);
        const lin = evaluateLinear(stops, offset);
        let err = 0;
        for (let i = 0; i < N; i++) err = Math.max(err, Math.abs(exact[i] - lin[i]));
        assert.ok(err <= 1.1 * tol, `max error ${err} vs tolerance ${tol}`);
      } finally {
        ease.dispose();
      }
    });
  }
}

test('steps(4, end): the jumps stay jumps', () => {
  const ease = ib.steps(4, 'end');
  try {
    const lib = ease.toCssLinear({ tolerance: 0.001 });
    const r = roundedLinear(lib.stops, ease, 0.001);
    assert.ok(r);
    const stops = parseLinear(r.css);
    const jumps = stops.filter((p, i) => i > 0 && p.t === stops[i - 1].t).length;
    assert.equal(jumps, 4);
  } finally {
    ease.dispose();
  }
});
