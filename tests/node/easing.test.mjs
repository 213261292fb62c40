// SPDX-License-Identifier: MIT
// Speed control through the package: every ease family, derivatives against finite
// differences, the CSS exports parsed back, key- and velocity-based eases, bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { Ease } from 'inbetween';
import { ib, checkNoLeaks, close, disposing, range } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

// Every continuous family, made fresh by each call.
const families = () => [
  ['easeSine', () => ib.easeSine()],
  ['easeSineConstant', () => ib.easeSineConstant({ k1: 0.2, k2: 0.7 })],
  ['easeSineConstant defaults', () => ib.easeSineConstant()],
  ['easeSineConstant k1 = 0, k2 = 1', () => ib.easeSineConstant({ k1: 0, k2: 1 })],
  ['easeConstantAcceleration', () => ib.easeConstantAcceleration({ t1: 0.3, t2: 0.6 })],
  ['easeConstantAcceleration t1 = t2', () => ib.easeConstantAcceleration({ t1: 0.5, t2: 0.5 })],
  ['cubicBezierEase ease', () => ib.cubicBezierEase(0.25, 0.1, 0.25, 1)],
  ['cubicBezierEase overshoot', () => ib.cubicBezierEase(0.5, -0.5, 0.5, 1.5)],
  ['cubicBezierEase x1 = 1, x2 = 0', () => ib.cubicBezierEase(1, 0, 0, 1)],
  ['distanceTimeFromKeys', () => ib.distanceTimeFromKeys([[0, 0], [0.3, 0.1], [0.8, 0.9], [1, 1]])],
  ['distanceTimeFromVelocity', () => ib.distanceTimeFromVelocity([[0, 0], [0.5, 3], [1, 0]])],
  ...ib.pennerNames().map((name) => [`penner ${name}`, () => ib.penner(name)]),
];

describe('every family', () => {
  test('pennerNames lists linear and the 30 easeIn/Out/InOut equations', () => {
    const names = ib.pennerNames();
    assert.ok(names.includes('linear'));
    for (const kind of ['Quad', 'Cubic', 'Quart', 'Quint', 'Sine', 'Expo', 'Circ', 'Back', 'Elastic', 'Bounce'])
      for (const dir of ['easeIn', 'easeOut', 'easeInOut']) assert.ok(names.includes(dir + kind), dir + kind);
    assert.equal(names.length, 31);
  });

  for (const [what, make] of families()) {
    test(`${what}: s(0) = 0, s(1) = 1; velocity and acceleration match finite differences`, () => {
      disposing(make(), (e) => {
        assert.ok(e instanceof Ease);
        assert.equal(typeof e.name, 'string');
        assert.ok(e.name.length > 0);
        close(e.at(0), 0, 1e-12, `${e.name} s(0)`);
        close(e.at(1), 1, 1e-12, `${e.name} s(1)`);
        const h = 1e-6;
        for (const t of range(97, 0.003, 0.997)) {
          const fd = (e.at(t + h) - e.at(t - h)) / (2 * h);
          const v = e.velocity(t);
          // A kink in s (Bounce) between t - h and t + h: the one-sided velocities disagree.
          const kink = Math.abs(e.velocity(t + h) - e.velocity(t - h)) > 1e-3 * (1 + Math.abs(v));
          // Where the acceleration jumps (the joint of an easeInOut) the central difference
          // is only first-order accurate: allow h times the jump.
          const aJump = Math.abs(e.acceleration(t + h) - e.acceleration(t - h));
          if (!kink) assert.ok(Math.abs(fd - v) <= 1e-6 * (1 + Math.abs(v)) + h * aJump, `${e.name} velocity(${t}) ${v} vs ${fd}`);
          const afd = (e.velocity(t + h) - e.velocity(t - h)) / (2 * h);
          const a = e.acceleration(t);
          const akink = aJump > 1e-3 * (1 + Math.abs(a));
          if (!akink && !kink) assert.ok(Math.abs(afd - a) <= 1e-4 * (1 + Math.abs(a)), `${e.name} acceleration(${t}) ${a} vs ${afd}`);
        }
        const ts = new Float64Array(range(33, 0, 1));
        const s = e.sample(ts);
        assert.ok(s instanceof Float64Array);
        for (let i = 0; i < ts.length; i++) assert.equal(s[i], e.at(ts[i]), `sample[${i}]`);
        const out = new Float64Array(40);
        assert.equal(e.sample(ts, out), out);
        for (let i = 0; i < ts.length; i++) assert.equal(out[i], s[i]);
        assert.equal(e.discontinuities().length, 0);
      });
    });
  }

  test('t just outside [0, 1] by round-off is clamped', () => {
    disposing(ib.easeSine(), (e) => {
      assert.equal(e.at(-1e-14), e.at(0));
      assert.equal(e.at(1 + 1e-14), e.at(1));
    });
  });
});

describe('the method text (EQ 44-47)', () => {
  test('EQ 44: easeSine = (sin(t pi - pi/2) + 1) / 2', () => {
    disposing(ib.easeSine(), (e) => {
      for (const t of range(21, 0, 1)) close(e.at(t), (Math.sin(t * Math.PI - Math.PI / 2) + 1) / 2, 1e-14, `s(${t})`);
      close(e.velocity(0.5), Math.PI / 2, 1e-12, 'peak velocity');
    });
  });

  test('EQ 45: the constant phase of easeSineConstant has velocity 1 / f', () => {
    const k1 = 0.2, k2 = 0.7;
    const f = (2 * k1) / Math.PI + k2 - k1 + (2 * (1 - k2)) / Math.PI;
    disposing(ib.easeSineConstant({ k1, k2 }), (e) => {
      for (const t of range(11, k1 + 0.01, k2 - 0.01)) {
        close(e.velocity(t), 1 / f, 1e-12, `v(${t})`);
        close(e.acceleration(t), 0, 1e-9, `a(${t})`);
      }
      close(e.at(k1), (2 * k1) / Math.PI / f, 1e-12, 's(k1)');
      close(e.velocity(0), 0, 1e-12, 'v(0)');
      close(e.velocity(1), 0, 1e-12, 'v(1)');
    });
  });

  test('EQ 47: the constant phase velocity is v0 = 2 / (t2 - t1 + 1)', () => {
    for (const [t1, t2] of [[0.3, 0.6], [0.1, 0.9], [0.25, 0.75], [0, 1], [0.5, 0.5]]) {
      disposing(ib.easeConstantAcceleration({ t1, t2 }), (e) => {
        const v0 = 2 / (t2 - t1 + 1);
        close(e.velocity((t1 + t2) / 2), v0, 1e-12, `v0 for t1 = ${t1}, t2 = ${t2}`);
        if (t1 > 0) {
          close(e.acceleration(t1 / 2), v0 / t1, 1e-9, 'acceleration phase');
          close(e.at(t1), (v0 * t1) / 2, 1e-12, 's(t1) (Fig. 45)');
        }
        if (t2 < 1) close(e.acceleration((t2 + 1) / 2), -v0 / (1 - t2), 1e-9, 'deceleration phase');
        close(e.velocity(0), t1 > 0 ? 0 : v0, 1e-12, 'v(0)');
        close(e.velocity(1), t2 < 1 ? 0 : v0, 1e-12, 'v(1)');
      });
    }
  });
});

// An independent cubic-bezier(): bisection on the monotone x(u), then y(u). Where x'(u) = 0
// (x1 = 1, x2 = 0 at t = 1/2) no double-precision solver can pin u down better than
// cbrt(ulp), so the reference is the range of y over every u with |x(u) - t| <= 4 ulp.
function bezierReference(x1, y1, x2, y2, t) {
  const bez = (a, b, u) => 3 * a * u * (1 - u) ** 2 + 3 * b * u * u * (1 - u) + u ** 3;
  const bisect = (below) => {  // the u where x(u) crosses from below(x) to not below(x)
    let lo = 0, hi = 1;
    for (let i = 0; i < 200 && hi - lo > 1e-17; i++) {
      const mid = (lo + hi) / 2;
      if (below(bez(x1, x2, mid))) lo = mid;
      else hi = mid;
    }
    return lo;
  };
  const eps = 4 * Number.EPSILON;
  const uLo = bisect((x) => x < t - eps), uHi = bisect((x) => x <= t + eps);
  const a = bez(y1, y2, uLo), b = bez(y1, y2, uHi);
  return [Math.min(a, b), Math.max(a, b)];
}

describe('CSS families', () => {
  const curves = [
    [0.25, 0.1, 0.25, 1], [0.42, 0, 1, 1], [0, 0, 0.58, 1], [0.42, 0, 0.58, 1],
    [1, 0, 0, 1], [1, 0.5, 0, 0.5], [0, 1, 1, 0], [0.5, -0.5, 0.5, 1.5], [0.9, 2, 0.1, -1], [0, 0, 1, 1],
  ];
  for (const [x1, y1, x2, y2] of curves) {
    test(`cubic-bezier(${x1}, ${y1}, ${x2}, ${y2}) against a bisection solver, and its CSS round trip`, () => {
      disposing(ib.cubicBezierEase(x1, y1, x2, y2), (e) => {
        for (const t of range(1001, 0, 1)) {
          const [lo, hi] = bezierReference(x1, y1, x2, y2, t), s = e.at(t);
          assert.ok(s >= lo - 1e-7 && s <= hi + 1e-7, `t = ${t}: ${s} vs [${lo}, ${hi}]`);
          assert.ok(hi - lo < 1e-4, 'the reference is tight');
        }
        const css = e.toCssCubicBezier();
        assert.equal(typeof css, 'string');
        const m = css.match(/^cubic-bezier\(([^,]+), ([^,]+), ([^,]+), ([^,]+)\)$/);
        assert.ok(m, css);
        close(m.slice(1).map(Number), [x1, y1, x2, y2], 1e-12, 'parsed back');
        disposing(ib.cubicBezierEase(...m.slice(1).map(Number)), (back) => {
          for (const t of range(101, 0, 1)) close(back.at(t), e.at(t), 1e-12, 'round trip');
        });
      });
    });
  }

  test('toCssCubicBezier is null when the ease is not exactly a cubic-bezier()', () => {
    for (const make of [() => ib.easeSine(), () => ib.easeConstantAcceleration(), () => ib.steps(3),
      () => ib.penner('easeOutBounce'), () => ib.distanceTimeFromKeys([[0, 0], [0.5, 0.8], [1, 1]])])
      disposing(make(), (e) => assert.equal(e.toCssCubicBezier(), null, e.name));
  });

  test('steps(n, jump) follows CSS, with the jump- spellings and discontinuities', () => {
    const n = 4;
    const cases = {
      end: (t) => Math.min(1, Math.floor(t * n) / n),
      start: (t) => Math.min(1, Math.floor(t * n) / n + 1 / n),
      none: (t) => Math.min(1, Math.floor(t * n) / (n - 1)),
      both: (t) => Math.min(1, (Math.floor(t * n) + 1) / (n + 1)),
    };
    for (const [jump, f] of Object.entries(cases)) {
      for (const name of [jump, `jump-${jump}`]) {
        disposing(ib.steps(n, name), (e) => {
          for (const t of range(41, 0.01, 0.99)) close(e.at(t), f(t), 1e-12, `steps(${n}, ${name}) at ${t}`);
          close(e.at(1), 1, 1e-12, 's(1)');
          close(e.velocity(0.3), 0, 0, 'flat between jumps');
          const jumps = Array.from(e.discontinuities());
          assert.ok(jumps.length >= n - 1, `${name}: ${jumps}`);
          for (const j of jumps) assert.ok(j > 0 && j < 1);
        });
      }
    }
    disposing(ib.steps(3), (e) => {
      close(e.at(0), 0, 0, 'default jump is end');
      close(e.at(0.5), 1 / 3, 1e-12, 'default jump is end');
    });
  });
});

// CSS linear(): "linear(0, 0.2 10%, 0.5 20% 30%, 1)"; evaluated as the spec says (missing
// positions spread evenly between known ones, the first at 0%, the last at 100%).
function parseLinear(css) {
  const m = css.match(/^linear\((.*)\)$/);
  assert.ok(m, `not a linear(): ${css}`);
  const stops = [];
  for (const part of m[1].split(',')) {
    const tokens = part.trim().split(/\s+/);
    const value = Number(tokens[0]);
    assert.ok(Number.isFinite(value), `bad stop value in '${part}'`);
    const pcts = tokens.slice(1).map((p) => {
      assert.match(p, /^-?[\d.e+-]+%$/, `bad stop position '${p}'`);
      return Number(p.slice(0, -1)) / 100;
    });
    if (pcts.length === 0) stops.push({ s: value, t: undefined });
    for (const t of pcts) stops.push({ s: value, t });
  }
  if (stops[0].t === undefined) stops[0].t = 0;
  if (stops.at(-1).t === undefined) stops.at(-1).t = 1;
  for (let i = 1; i < stops.length; i++) if (stops[i].t !== undefined) stops[i].t = Math.max(stops[i].t, stops[i - 1].t);
  for (let i = 1; i < stops.length; i++) {
    if (stops[i].t !== undefined) continue;
    let j = i;
    while (stops[j].t === undefined) j++;
    const a = stops[i - 1].t, b = stops[j].t;
    for (let k = i; k < j; k++) stops[k].t = a + ((b - a) * (k - i + 1)) / (j - i + 1);
  }
  return stops;
}

function evalLinear(stops, t) {
  // The last stop at or before t, then towards the next one (a double stop is a jump).
  let i = 0;
  while (i + 1 < stops.length && stops[i + 1].t <= t) i++;
  if (i + 1 >= stops.length) return stops[i].s;
  const a = stops[i], b = stops[i + 1];
  return b.t === a.t ? b.s : a.s + ((b.s - a.s) * (t - a.t)) / (b.t - a.t);
}

describe('cubic-bezier batch path', () => {
  // sample() runs a table of the inverse graded in octaves about the curve's point of least
  // slope (t = 1/2 for these, or each end); t at octave edges next to it and random t.
  const ts = [0, 1, 0.5];
  for (let k = 1; k <= 24; k++)
    for (const j of [0, 1, 15]) {
      const d = 2 ** -k * (1 + j / 16);
      for (const t of [d, 1 - d, 0.5 - d, 0.5 + d]) if (t >= 0 && t <= 1) ts.push(t);
    }
  let seed = 7;
  for (let i = 0; i < 2000; i++) { seed = (seed * 1103515245 + 12345) % 2147483648; ts.push(seed / 2147483648); }
  const t64 = Float64Array.from(ts);
  for (const c of [[1, 0, 0, 1], [1, 0.3, 0, 0.7], [0.85, 0, 0.15, 1], [0, 0, 1, 1], [0, 1, 1, 0], [0.42, 0, 1, 1]]) {
    test(`cubic-bezier(${c.join(', ')}): sample() is at() bit for bit and within 1e-12 of bisection`, () => {
      disposing(ib.cubicBezierEase(...c), (e) => {
        const s = e.sample(t64);
        for (let i = 0; i < ts.length; i++) {
          assert.equal(s[i], e.at(ts[i]), `t = ${ts[i]}`);
          const [lo, hi] = bezierReference(...c, ts[i]);
          assert.ok(s[i] >= lo - 1e-12 && s[i] <= hi + 1e-12, `t = ${ts[i]}: ${s[i]} vs [${lo}, ${hi}]`);
        }
      });
    });
  }
  test('cubic-bezier(1, 0, 0, 1) matches its closed form u = 1/2 + cbrt((t - 1/2) / 4)', () => {
    disposing(ib.cubicBezierEase(1, 0, 0, 1), (e) => {
      const s = e.sample(t64);
      for (let i = 0; i < ts.length; i++) {
        const u = 0.5 + Math.cbrt((ts[i] - 0.5) / 4);
        assert.ok(Math.abs(s[i] - (3 * u * u - 2 * u * u * u)) <= 1e-12, `t = ${ts[i]}`);
      }
    });
  });
});

describe('toCssLinear', () => {
  for (const [what, make] of families().filter((_, i) => i % 3 === 0).concat([
    ['easeOutElastic', () => ib.penner('easeOutElastic')], ['easeOutBounce', () => ib.penner('easeOutBounce')]])) {
    for (const tolerance of [1e-2, 1e-3]) {
      test(`${what}, tolerance ${tolerance}: parsed back, within tolerance at dense t`, () => {
        disposing(make(), (e) => {
          const r = e.toCssLinear({ tolerance });
          assert.deepEqual(Object.keys(r).sort(), ['css', 'maxError', 'stops']);
          assert.ok(r.maxError <= tolerance, `maxError ${r.maxError}`);
          assert.ok(r.stops.length >= 2);
          for (let i = 1; i < r.stops.length; i++) assert.ok(r.stops[i].t >= r.stops[i - 1].t, 'stops in order');
          const stops = parseLinear(r.css);
          assert.equal(stops.length, r.stops.length, 'as many stops in the string as reported');
          for (let i = 0; i < stops.length; i++) {
            close(stops[i].t, r.stops[i].t, 1e-6, 'stop t');
            close(stops[i].s, r.stops[i].s, 1e-6, 'stop s');
          }
          let worst = 0;
          for (const t of range(4001, 0, 1)) worst = Math.max(worst, Math.abs(evalLinear(stops, t) - e.at(t)));
          assert.ok(worst <= tolerance * 1.05 + 1e-6, `${e.name}: error ${worst} at tolerance ${tolerance}`);
        });
      });
    }
  }

  test('a tighter tolerance gives more stops; the default is 1e-3', () => {
    disposing(ib.easeSine(), (e) => {
      const loose = e.toCssLinear({ tolerance: 1e-2 }), tight = e.toCssLinear({ tolerance: 1e-4 });
      assert.ok(tight.stops.length > loose.stops.length);
      assert.deepEqual(e.toCssLinear(), e.toCssLinear({ tolerance: 1e-3 }));
      assert.ok(e.toCssLinear().stops.length < 40, 'few stops');
    });
  });

  test('steps(): a double stop at every jump; exact away from the jumps', () => {
    disposing(ib.steps(5, 'jump-both'), (e) => {
      const r = e.toCssLinear();
      const stops = parseLinear(r.css);
      for (const j of e.discontinuities()) {
        const at = stops.filter((s) => Math.abs(s.t - j) < 1e-9);
        assert.ok(at.length >= 2, `double stop at ${j}: ${r.css}`);
      }
      for (const t of range(501, 0.001, 0.999)) {
        if (Array.from(e.discontinuities()).some((j) => Math.abs(t - j) < 1e-6)) continue;
        close(evalLinear(stops, t), e.at(t), 1e-3, `t = ${t}`);
      }
    });
  });
});

describe('general distance-time functions', () => {
  test('distanceTimeFromKeys passes through its keys, {t, s} and [t, s] alike', () => {
    const keys = [[0, 0], [0.2, 0.05], [0.5, 0.6], [0.7, 0.6], [1, 1]];
    for (const monotone of [true, false]) {
      for (const form of [keys, keys.map(([t, s]) => ({ t, s }))]) {
        disposing(ib.distanceTimeFromKeys(form, { monotone }), (e) => {
          for (const [t, s] of keys) close(e.at(t), s, 1e-12, `s(${t})`);
        });
      }
    }
  });

  test('monotone keys never overshoot; Catmull-Rom keys may back up', () => {
    const keys = [[0, 0], [0.4, 0.5], [0.5, 0.5], [1, 1]];
    disposing(ib.distanceTimeFromKeys(keys), (e) => {
      let prev = e.at(0);
      for (const t of range(501, 0, 1)) {
        const s = e.at(t);
        assert.ok(s >= prev - 1e-12, `monotone at ${t}`);
        assert.ok(e.velocity(t) >= -1e-12);
        prev = s;
      }
      close(e.velocity(0.45), 0, 1e-12, 'a flat key pair holds still');
    });
    // Backing up (Fig. 47b): non-monotone keys are only allowed without the monotone option.
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [0.5, 0.8], [0.7, 0.6], [1, 1]]), RangeError, /^distanceTimeFromKeys: .*keys/);
    disposing(ib.distanceTimeFromKeys([[0, 0], [0.5, 0.8], [0.7, 0.6], [1, 1]], { monotone: false }), (e) => {
      close(e.at(0.7), 0.6, 1e-12, 'key');
      assert.ok(range(101, 0.5, 0.7).some((t) => e.velocity(t) < 0), 'backs up');
    });
  });

  test('keys not at 0 and 1: s is held before the first and after the last (Fig. 47)', () => {
    disposing(ib.distanceTimeFromKeys([[0.2, 0.1], [0.8, 0.9]]), (e) => {
      close(e.at(0), 0.1, 1e-12, 'held before');
      close(e.at(0.1), 0.1, 1e-12, 'held before');
      close(e.at(1), 0.9, 1e-12, 'held after');
      close(e.velocity(0.9), 0, 1e-12, 'still after');
    });
  });

  test('distanceTimeFromVelocity: constant velocity is the identity; linear keys integrate exactly', () => {
    disposing(ib.distanceTimeFromVelocity([{ t: 0, v: 1 }, { t: 1, v: 1 }]), (e) => {
      for (const t of range(11, 0, 1)) close(e.at(t), t, 1e-12, `s(${t})`);
      const r = e.normalization;
      close([r.originalDistance, r.factor], [1, 1], 1e-12, 'nothing to normalize');
      close(r.velocities, [1, 1], 1e-12, 'velocities');
    });
    // v: 0 -> 2 -> 0 (a triangle of area 1): s = t^2 on [0, 1/2].
    disposing(ib.distanceTimeFromVelocity([[0, 0], [0.5, 2], [1, 0]], { normalize: 'none' }), (e) => {
      for (const t of range(11, 0, 0.5)) close(e.at(t), 2 * t * t, 1e-12, `s(${t})`);
      close(e.velocity(0.25), 1, 1e-12, 'v');
      close(e.acceleration(0.25), 4, 1e-9, 'a');
    });
  });

  test("normalize 'scale': every velocity times 1 / distance; the report says so", () => {
    disposing(ib.distanceTimeFromVelocity([[0, 1], [0.5, 3], [1, 1]], { normalize: 'scale' }), (e) => {
      const r = e.normalization;
      assert.ok(Object.isFrozen(r));
      assert.deepEqual(Object.keys(r).sort(), ['factor', 'firstAdjusted', 'originalDistance', 'velocities']);
      close(r.originalDistance, 2, 1e-12, 'area under 1-3-1');
      close(r.factor, 0.5, 1e-12, 'factor');
      assert.equal(r.firstAdjusted, 0);
      assert.ok(r.velocities instanceof Float64Array);
      close(r.velocities, [0.5, 1.5, 0.5], 1e-12, 'scaled velocities');
      close(e.at(1), 1, 1e-12, 's(1)');
      close(e.velocity(0.5), 1.5, 1e-12, 'v(0.5)');
    });
  });

  test("normalize 'adjustEnd': keys up to the last fixed one kept, the rest scaled", () => {
    const keys = [{ t: 0, v: 0 }, { t: 0.25, v: 2, fixed: true }, { t: 0.75, v: 2 }, { t: 1, v: 0 }];
    for (const interpolation of ['linear', 'spline']) {
      disposing(ib.distanceTimeFromVelocity(keys, { normalize: 'adjustEnd', interpolation }), (e) => {
        const r = e.normalization;
        assert.equal(r.firstAdjusted, 2, interpolation);
        close(r.velocities.subarray(0, 2), [0, 2], 1e-12, 'kept');
        close(r.velocities[2], 2 * r.factor, 1e-12, 'scaled');
        close(e.at(1), 1, 1e-9, 's(1)');
        close(e.velocity(0.25), 2, 1e-12, 'the fixed key keeps its velocity');
      });
    }
    // Linear: area before the fixed key is 1/4; after it, 2 on [0.25, 0.75] ramps to v2 then to 0.
    disposing(ib.distanceTimeFromVelocity(keys, { normalize: 'adjustEnd' }), (e) => {
      close(e.normalization.originalDistance, 0.25 + 1 + 0.25, 1e-12, 'original area');
    });
  });

  test("normalize 'none': the distance covered need not be 1", () => {
    disposing(ib.distanceTimeFromVelocity([[0, 2], [1, 2]], { normalize: 'none' }), (e) => {
      close(e.at(1), 2, 1e-12, 's(1)');
      close(e.normalization.factor, 1, 0, 'factor');
      close(e.normalization.originalDistance, 2, 1e-12, 'distance');
    });
  });
});

describe('bad input', () => {
  test('family parameters', () => {
    throwsExactly(() => ib.easeSineConstant({ k1: 0.8, k2: 0.2 }), RangeError, /^easeSineConstant: .*k1.*k2/);
    throwsExactly(() => ib.easeSineConstant({ k1: NaN }), RangeError, /^easeSineConstant: options.k1 must be finite \(got NaN\)/);
    throwsExactly(() => ib.easeSineConstant({ k1: '0.2' }), TypeError, /^easeSineConstant: options.k1 must be a number/);
    throwsExactly(() => ib.easeSineConstant({ k3: 1 }), TypeError, /^easeSineConstant: unknown option 'k3'/);
    throwsExactly(() => ib.easeSineConstant({ k1: -0.1, k2: 0.5 }), RangeError, /^easeSineConstant: .*k1/);
    throwsExactly(() => ib.easeConstantAcceleration({ t1: 0.9, t2: 0.1 }), RangeError, /^easeConstantAcceleration: .*t1.*t2/);
    throwsExactly(() => ib.easeConstantAcceleration({ t2: 1.5 }), RangeError, /^easeConstantAcceleration: .*t2/);
    throwsExactly(() => ib.cubicBezierEase(1.2, 0, 0.5, 1), RangeError, /^cubicBezierEase: .*x1/);
    throwsExactly(() => ib.cubicBezierEase(0.5, 0, -0.1, 1), RangeError, /^cubicBezierEase: .*x2/);
    throwsExactly(() => ib.cubicBezierEase(0.5, NaN, 0.5, 1), RangeError, /^cubicBezierEase: y1 must be finite/);
    throwsExactly(() => ib.cubicBezierEase(0.5, 0, 0.5), TypeError, /^cubicBezierEase: y2 must be a number \(got undefined/);
    throwsExactly(() => ib.steps(0), RangeError, /^steps: .*n/);
    throwsExactly(() => ib.steps(1, 'none'), RangeError, /^steps: .*n/);
    throwsExactly(() => ib.steps(2.5), RangeError, /^steps: n must be an integer/);
    throwsExactly(() => ib.steps(3, 'middle'), RangeError, /^steps: jump must be one of 'start', 'end', 'none', 'both'.*\(got 'middle'\)/);
    throwsExactly(() => ib.steps(3, 1), TypeError, /^steps: jump must be one of/);
    throwsExactly(() => ib.penner('easeInOutCubix'), RangeError, /^penner: name must be one of linear, .*easeInOutCubic.* \(got "easeInOutCubix"\)/);
    throwsExactly(() => ib.penner(3), TypeError, /^penner: name must be a string \(got number "3"\)/);
  });

  test('t outside [0, 1], NaN, not a number; bad out', () => {
    disposing(ib.easeSine(), (e) => {
      throwsExactly(() => e.at(1.5), RangeError, /t must lie in \[0, 1\] \(got 1.5\)/);
      throwsExactly(() => e.velocity(-0.1), RangeError, /t must lie in \[0, 1\]/);
      throwsExactly(() => e.acceleration(2), RangeError, /t must lie in \[0, 1\]/);
      throwsExactly(() => e.at(NaN), RangeError, /^Ease.at: t must be finite \(got NaN\)/);
      throwsExactly(() => e.at('0.5'), TypeError, /^Ease.at: t must be a number \(got string "0.5"\)/);
      throwsExactly(() => e.sample([0, 2]), RangeError, /ts\[1\] must lie in \[0, 1\] \(got 2\)/);
      throwsExactly(() => e.sample([0, '1']), TypeError, /^Ease.sample: ts\[1\] must be a number/);
      throwsExactly(() => e.sample([0, 1], new Float64Array(1)), RangeError, /^Ease.sample: out holds 1 numbers, needs 2/);
      throwsExactly(() => e.sample([0, 1], [0, 0]), TypeError, /^Ease.sample: out must be a Float64Array/);
      throwsExactly(() => e.toCssLinear({ tolerance: 0 }), RangeError, /tolerance/);
      throwsExactly(() => e.toCssLinear({ tolerance: 'fine' }), TypeError, /^Ease.toCssLinear: options.tolerance must be a number/);
      throwsExactly(() => e.toCssLinear({ tol: 1e-3 }), TypeError, /^Ease.toCssLinear: unknown option 'tol'/);
    });
  });

  test('keys', () => {
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [0.6, 0.5], [0.4, 0.7], [1, 1]]), RangeError, /^distanceTimeFromKeys: .*keys.*increasing/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0]]), RangeError, /^distanceTimeFromKeys: keys needs at least 2/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [1.5, 1]]), RangeError, /^distanceTimeFromKeys: .*keys/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [1, NaN]]), RangeError, /^distanceTimeFromKeys: keys\[1\].s must be finite \(got NaN\)/);
    throwsExactly(() => ib.distanceTimeFromKeys([{ t: 0, s: 0 }, { t: 1, d: 1 }]), TypeError, /^distanceTimeFromKeys: keys\[1\] has an unknown property 'd'/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [1]]), RangeError, /^distanceTimeFromKeys: keys\[1\] has 1 entries/);
    throwsExactly(() => ib.distanceTimeFromKeys('0 0 1 1'), TypeError, /^distanceTimeFromKeys: keys must be an array/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], 1]), TypeError, /^distanceTimeFromKeys: keys\[1\] must be/);
    throwsExactly(() => ib.distanceTimeFromKeys([[0, 0], [1, 1]], { monotone: 1 }), TypeError, /^distanceTimeFromKeys: options.monotone must be a boolean/);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0.1, 1], [1, 1]]), RangeError, /^distanceTimeFromVelocity: .*keys/);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0, 1], [0.9, 1]]), RangeError, /^distanceTimeFromVelocity: .*keys/);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0, 1], [0.5, 1], [0.5, 1], [1, 1]]), RangeError, /^distanceTimeFromVelocity: .*increasing/);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0, 0], [1, 0]]), RangeError, /^distanceTimeFromVelocity: /);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0, 1], [1, 1]], { normalize: 'stretch' }), RangeError, /^distanceTimeFromVelocity: options.normalize must be one of 'none', 'scale', 'adjustEnd' \(got 'stretch'\)/);
    throwsExactly(() => ib.distanceTimeFromVelocity([[0, 1], [1, 1]], { interpolation: 2 }), TypeError, /^distanceTimeFromVelocity: options.interpolation must be one of/);
    throwsExactly(() => ib.distanceTimeFromVelocity([{ t: 0, v: 1, fixed: 'yes' }, { t: 1, v: 1 }]), TypeError, /^distanceTimeFromVelocity: keys\[0\].fixed must be a boolean/);
  });

  test('use after dispose; failed factories leak nothing', () => {
    const before = ib.liveInstances();
    const e = ib.easeSine();
    assert.equal(ib.liveInstances(), before + 1);
    e.dispose();
    e.dispose();
    assert.equal(ib.liveInstances(), before);
    throwsExactly(() => e.at(0.5), Error, /^Ease.at: this Ease has been disposed$/);
    throwsExactly(() => e.toCssLinear(), Error, /^Ease.toCssLinear: this Ease has been disposed$/);
    assert.equal(e.name, 'easeSine', 'the name stays readable');
    for (let i = 0; i < 50; i++) {
      assert.throws(() => ib.easeSineConstant({ k1: 0.9, k2: 0.1 }));
      assert.throws(() => ib.penner('nope'));
      assert.throws(() => ib.distanceTimeFromVelocity([[0, 1], [0.5, 1]]));
    }
    assert.equal(ib.liveInstances(), before);
  });

  test('many caught errors do not exhaust the WASM stack (Ease is in BOUND_CLASSES)', () => {
    disposing(ib.easeSine(), (e) => {
      for (let i = 0; i < 170_000; i++) {
        try {
          e.at(5);
        } catch {
          // expected
        }
      }
      close(e.at(0.5), 0.5, 1e-15, 'still works');
    });
  });

  test('the FinalizationRegistry frees eases that were never disposed', async () => {
    setFlagsFromString('--expose-gc');
    const gc = runInNewContext('gc');
    const start = ib.liveInstances();
    (() => {
      for (let i = 0; i < 10; i++) ib.penner('easeInQuad');  // dropped on the floor
    })();
    assert.equal(ib.liveInstances(), start + 10);
    for (let i = 0; i < 50 && ib.liveInstances() > start; i++) {
      gc();
      await new Promise((resolve) => setTimeout(resolve, 10));
    }
    assert.equal(ib.liveInstances(), start);
  });
});
