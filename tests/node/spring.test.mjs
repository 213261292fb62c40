// Springs through the package: the physical form against the textbook solutions written
// here, the perceptual form against the envelope equations of motion.dev's mapping, the
// settling band, CSS linear() parsed back, use as an Ease elsewhere, and bad options.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { Ease, Spring } from 'inbetween';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';

checkNoLeaks();

// x(t) for m x'' + c x' + k (x - 1) = 0, x(0) = 0, x'(0) = v0, case by case.
function textbook(m, k, c, v0) {
  const w0 = Math.sqrt(k / m), zeta = c / (2 * Math.sqrt(k * m)), a = zeta * w0;
  if (zeta < 1) {
    const wd = w0 * Math.sqrt(1 - zeta * zeta);
    return (t) => 1 - Math.exp(-a * t) * (Math.cos(wd * t) + ((a - v0) / wd) * Math.sin(wd * t));
  }
  if (zeta === 1) return (t) => 1 - Math.exp(-w0 * t) * (1 + (w0 - v0) * t);
  const w = w0 * Math.sqrt(zeta * zeta - 1), r1 = -a + w, r2 = -a - w;
  // y = A e^{r1 t} + B e^{r2 t}, A + B = 1, r1 A + r2 B = -v0
  const A = (-v0 - r2) / (r1 - r2), B = 1 - A;
  return (t) => 1 - (A * Math.exp(r1 * t) + B * Math.exp(r2 * t));
}

test('physical springs follow the closed-form solution in every damping regime', () => {
  for (const [m, k, c, v0] of [[1, 100, 10, 0], [2, 300, 6, -4], [1, 100, 20, 0], [1, 100, 20, 15], [1, 100, 60, 3]]) {
    disposing(ib.spring({ mass: m, stiffness: k, damping: c, velocity: v0 }), (s) => {
      assert.ok(s instanceof Ease && s instanceof Spring);
      assert.equal(s.mass, m);
      assert.equal(s.initialVelocity, v0);
      assert.equal(s.duration, s.settleTime);
      assert.ok(Math.abs(s.dampingRatio - c / (2 * Math.sqrt(k * m))) < 1e-15);
      const x = textbook(m, k, c, v0);
      for (let i = 0; i <= 50; i++) {
        const t = i / 50;
        assert.ok(Math.abs(s.at(t) - x(t * s.duration)) < 1e-12, `${s.name} at ${t}`);
      }
      assert.ok(Math.abs(s.at(1) - 1) <= s.restDelta);
      const h = 1e-6;
      assert.ok(Math.abs(s.velocity(0.3) - (s.at(0.3 + h) - s.at(0.3 - h)) / (2 * h)) < 1e-5 * Math.max(1, Math.abs(s.velocity(0.3))));
      assert.ok(Math.abs(s.velocity(0) - v0 * s.duration) < 1e-12 * Math.max(1, Math.abs(v0 * s.duration)));
    });
  }
});

test('the settling time is the last exit from the band (a bouncy spring enters it earlier)', () => {
  disposing(ib.spring({ stiffness: 100, damping: 2, restDelta: 1e-3 }), (s) => {
    const x = textbook(1, 100, 2, 0), T = s.settleTime;
    let lastOut = 0, firstIn = -1;
    for (let t = 0; t <= 3 * T; t += T * 1e-5) {
      const out = Math.abs(x(t) - 1) > 1e-3;
      if (out) lastOut = t;
      else if (firstIn < 0) firstIn = t;
    }
    assert.ok(lastOut <= T + 1e-9 && lastOut > T - 2e-5 * T, `last exit ${lastOut}, settleTime ${T}`);
    assert.ok(firstIn > 0 && firstIn < T / 2, `first entry ${firstIn}`);
  });
});

test('perceptual springs: motion.dev\'s duration and bounce', () => {
  for (const [duration, bounce] of [[0.8, 0.25], [0.3, 0], [2, 0.6], [undefined, undefined]]) {
    const opts = duration === undefined ? { bounce: 0.25 } : { duration, bounce };
    disposing(ib.spring(opts), (s) => {
      const T = duration ?? 0.8, zeta = 1 - (bounce ?? 0.25);
      assert.equal(s.duration, T);
      assert.equal(s.bounce, bounce ?? 0.25);
      assert.equal(s.mass, 1);
      assert.ok(Math.abs(s.dampingRatio - zeta) < 1e-14);
      const w0 = Math.sqrt(s.stiffness), u = w0 * T;
      const envelope = zeta < 1 ? (zeta / Math.sqrt(1 - zeta * zeta)) * Math.exp(-zeta * u) : (1 + u) * Math.exp(-u);
      assert.ok(Math.abs(envelope - 0.001) < 1e-14, `envelope ${envelope}`);
      const x = textbook(1, s.stiffness, s.damping, 0);
      assert.ok(Math.abs(s.at(0.5) - x(0.5 * T)) < 1e-12);
    });
  }
  // duration alone selects the perceptual form with motion.dev's default bounce.
  disposing(ib.spring({ duration: 0.5 }), (s) => assert.equal(s.bounce, 0.25));
  // motion.dev's physical defaults.
  disposing(ib.spring(), (s) => assert.deepEqual([s.mass, s.stiffness, s.damping, s.initialVelocity], [1, 100, 10, 0]));
});

test('toCssLinear on a spring stays within its tolerance', () => {
  disposing(ib.spring({ duration: 1, bounce: 0.5 }), (s) => {
    for (const tolerance of [1e-2, 1e-3]) {
      const r = s.toCssLinear({ tolerance });
      assert.ok(r.maxError <= tolerance);
      assert.match(r.css, /^linear\(/);
      let worst = 0;
      for (let i = 0; i <= 4000; i++) {
        const t = i / 4000;
        let j = 1;
        while (j + 1 < r.stops.length && r.stops[j].t < t) j++;
        const a = r.stops[j - 1], b = r.stops[j];
        const lin = b.t > a.t ? a.s + ((b.s - a.s) * (t - a.t)) / (b.t - a.t) : b.s;
        worst = Math.max(worst, Math.abs(lin - s.at(t)));
      }
      assert.ok(worst <= tolerance * 1.0001, `worst ${worst}`);
      assert.ok(r.stops.some((p) => p.s > 1.1), 'the overshoot is in the stops');
    }
  });
});

test('a spring drives a motion like any ease', () => {
  disposing(ib.catmullRom([[0, 0], [1, 0], [2, 0]]), (curve) => {
    disposing(ib.spring({ duration: 0.6, bounce: 0.3 }), (s) => {
      disposing(ib.motion(curve, s), (mo) => {
        // The straight curve has length 2: the distance is 2 s(t), overshoot included.
        for (const t of [0.1, 0.3, 0.9]) assert.ok(Math.abs(mo.distance(t) - 2 * s.at(t)) < 1e-9, `t ${t}`);
      });
    });
  });
});

test('bad spring options', () => {
  assert.throws(() => ib.spring({ bounce: 0.2, stiffness: 100 }), TypeError);
  assert.throws(() => ib.spring({ stifness: 100 }), /unknown option 'stifness'/);
  assert.throws(() => ib.spring({ mass: '1' }), (e) => e instanceof TypeError && /options\.mass/.test(e.message));
  assert.throws(() => ib.spring({ mass: 0 }), (e) => e instanceof RangeError && /mass/.test(e.message));
  assert.throws(() => ib.spring({ damping: 0 }), (e) => e instanceof RangeError && /damping/.test(e.message));
  assert.throws(() => ib.spring({ restDelta: 2 }), (e) => e instanceof RangeError && /restDelta/.test(e.message));
  assert.throws(() => ib.spring({ duration: 20 }), (e) => e instanceof RangeError && /options\.duration/.test(e.message));
  assert.throws(() => ib.spring({ bounce: 1 }), (e) => e instanceof RangeError && /options\.bounce/.test(e.message));
  assert.throws(() => ib.spring({ velocity: NaN }), RangeError);
  assert.throws(() => ib.spring({ stiffness: 100, duration: -1 }), RangeError);
  assert.throws(() => ib.spring(5), TypeError);
  disposing(ib.spring(), (s) => {
    assert.throws(() => s.at(2), RangeError);
    assert.throws(() => { s.mass = 3; }, TypeError);  // frozen
  });
});
