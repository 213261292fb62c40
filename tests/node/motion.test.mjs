// SPDX-License-Identifier: MIT
// Motion along a path through the package: constant speed is the identity ease, the chain
// rule against finite differences, owned copies, Web Animations keyframes, implied eases.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { Motion, Ease } from 'inbetween';
import { ib, checkNoLeaks, close, disposing, norm, sub, range } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

const wiggly = () => ib.catmullRom([[0, 0], [100, 30], [200, -10], [300, 80], [380, 20]]);

describe('Motion', () => {
  test('constant speed (no ease, or penner linear) is the identity: s = t L, speed = L', () => {
    disposing(wiggly(), (c) => disposing(c.arcLength(), (table) => {
      for (const make of [() => ib.motion(c), () => disposing(ib.penner('linear'), (lin) => ib.motion(c, lin))]) {
        disposing(make(), (m) => {
          assert.ok(m instanceof Motion);
          assert.equal(m.dim, 2);
          assert.equal(m.degree, 3);
          close(m.length, table.length, 1e-8, 'length');
          for (const t of range(21, 0, 1)) {
            close(m.distance(t), t * m.length, 1e-8, `distance(${t})`);
            close(m.speed(t), m.length, 1e-6 * m.length, `speed(${t})`);
            close(m.position(t), table.pointAtFraction(t), 1e-7, `position(${t})`);
            close(m.parameter(t), table.parameterAtFraction(t), 1e-9, `parameter(${t})`);
          }
        });
      }
    }));
  });

  test('an ease: distance = ease(t) L, speed = L ease\'(t); velocity and acceleration match finite differences', () => {
    disposing(wiggly(), (c) => disposing(ib.easeSineConstant({ k1: 0.3, k2: 0.6 }), (e) => disposing(ib.motion(c, e), (m) => {
      assert.equal(m.easeName, e.name);
      const h = 1e-5;
      for (const t of range(19, 0.02, 0.98)) {
        close(m.distance(t), e.at(t) * m.length, 1e-7, `distance(${t})`);
        close(m.speed(t), e.velocity(t) * m.length, 1e-6 * m.length, `speed(${t})`);
        close(norm(m.velocity(t)), m.speed(t), 1e-6 * m.length, `|velocity(${t})|`);
        const fd = sub(m.position(t + h), m.position(t - h)).map((v) => v / (2 * h));
        close(m.velocity(t), fd, 1e-4 * m.length, `velocity(${t})`);
        const afd = sub(m.velocity(t + h), m.velocity(t - h)).map((v) => v / (2 * h));
        close(m.acceleration(t), afd, 1e-3 * m.length, `acceleration(${t})`);
      }
    })));
  });

  test('sample() gives interleaved positions, new or into out', () => {
    disposing(wiggly(), (c) => disposing(ib.easeSine(), (e) => disposing(ib.motion(c, e), (m) => {
      const ts = range(11, 0, 1);
      const flat = m.sample(ts);
      assert.ok(flat instanceof Float64Array);
      assert.equal(flat.length, 22);
      ts.forEach((t, i) => close(flat.subarray(2 * i, 2 * i + 2), m.position(t), 1e-12, `sample ${i}`));
      const out = new Float64Array(30);
      assert.equal(m.sample(new Float64Array(ts), out), out);
      close(out.subarray(0, 22), flat, 0, 'out');
    })));
  });

  test('a 3D motion; a motion owns copies of its curve and ease', () => {
    const c = ib.bezier([[0, 0, 0], [1, 2, 1], [2, -1, 2], [3, 0, 3]]);
    const e = ib.easeSine();
    const m = ib.motion(c, e, { tolerance: 1e-9 });
    const before = [m.position(0.3), m.speed(0.3), m.length];
    c.dispose();
    e.dispose();
    try {
      assert.equal(m.dim, 3);
      close(m.position(0.3), before[0], 0, 'after the curve is disposed');
      close(m.speed(0.3), before[1], 0, 'after the ease is disposed');
      close(m.position(1), [3, 0, 3], 1e-9, 'end');
      close(m.position(0), [0, 0, 0], 1e-12, 'start');
    } finally {
      m.dispose();
    }
  });

  test('a fitted (time-parameter) curve: impliedDistanceTime and a motion with it reproduce the timing', () => {
    // x(t) = t^2 on [0, 2] along a straight line: s(t) = t^2 / 4.
    const fit = ib.fitPositionTime(range(9, 0, 2).map((t) => ({ t, position: [t * t, 0] })), { degree: 2 });
    try {
      disposing(ib.impliedDistanceTime(fit.curve), (e) => {
        assert.ok(e instanceof Ease);
        for (const t of range(11, 0, 1)) close(e.at(t), (2 * t) ** 2 / 4, 1e-8, `s(${t})`);
        close(e.velocity(0.5), 1, 1e-6, 'velocity (per unit normalized time)');
        disposing(ib.motion(fit.curve, e), (m) => {
          for (const t of range(11, 0, 1)) close(m.position(t), fit.curve.point(2 * t), 1e-7, `same timing at ${t}`);
        });
      });
    } finally {
      fit.curve.dispose();
    }
    // A straight line at constant speed implies the identity.
    disposing(ib.bezier([[0, 0], [1, 1], [2, 2], [3, 3]]), (c) => disposing(ib.impliedDistanceTime(c), (e) => {
      for (const t of range(11, 0, 1)) close(e.at(t), t, 1e-9, `identity at ${t}`);
    }));
  });
});

// path() data -> [{ cmd, args }]: only absolute M, L, Q, C with numbers.
function parsePath(d) {
  const tokens = d.match(/[A-Za-z]|-?(?:\d+\.?\d*|\.\d+)(?:e[-+]?\d+)?/g);
  assert.ok(tokens && tokens.join('').length > 0, `empty path: ${d}`);
  const arity = { M: 2, L: 2, Q: 4, C: 6 };
  const out = [];
  let i = 0;
  while (i < tokens.length) {
    const cmd = tokens[i++];
    assert.ok(cmd in arity, `unexpected command '${cmd}' in ${d}`);
    const args = [];
    while (i < tokens.length && !/[A-Za-z]/.test(tokens[i])) args.push(Number(tokens[i++]));
    assert.ok(args.length > 0 && args.length % arity[cmd] === 0, `${cmd} with ${args.length} numbers`);
    for (let k = 0; k < args.length; k += arity[cmd]) out.push({ cmd, args: args.slice(k, k + arity[cmd]) });
  }
  return out;
}

describe('toKeyframes', () => {
  test("offset-path: two keyframes on path('M ... C ...'), easing = the ease as linear()", () => {
    disposing(wiggly(), (c) => disposing(ib.easeSine(), (e) => disposing(ib.motion(c, e), (m) => {
      const { keyframes, options } = m.toKeyframes();
      assert.equal(keyframes.length, 2);
      assert.deepEqual(keyframes.map((k) => k.offsetDistance), ['0%', '100%']);
      assert.equal(keyframes[0].offsetPath, keyframes[1].offsetPath);
      const pm = keyframes[0].offsetPath.match(/^path\("(.*)"\)$/);
      assert.ok(pm, keyframes[0].offsetPath);
      const cmds = parsePath(pm[1]);
      assert.equal(cmds[0].cmd, 'M');
      close(cmds[0].args, c.point(0), 1e-6, 'starts at the curve start');
      assert.equal(cmds.filter((k) => k.cmd === 'C').length, c.segments, 'one C per segment');
      const last = cmds.at(-1);
      close(last.args.slice(-2), c.point(c.domain[1]), 1e-5, 'ends at the curve end');
      // Each C is the segment's Bezier control polygon.
      cmds.slice(1).forEach((k, i) => close(k.args, c.segment(i).bezier.slice(1).flat(), 1e-5, `segment ${i}`));
      assert.equal(options.easing, e.toCssLinear().css);
      assert.match(options.easing, /^linear\(/);
      assert.deepEqual(Object.keys(options), ['easing']);
      const tight = m.toKeyframes({ mode: 'offset-path', tolerance: 1e-4 });
      assert.equal(tight.options.easing, e.toCssLinear({ tolerance: 1e-4 }).css);
      assert.equal(ib.svgPath(c), pm[1], 'svgPath() gives the same data');
    })));
  });

  test('offset-path for lines and quadratics: L and Q commands', () => {
    disposing(ib.bspline([[0, 0], [10, 0], [10, 10]], { degree: 1 }), (c) => disposing(ib.motion(c), (m) => {
      const cmds = parsePath(m.toKeyframes().keyframes[0].offsetPath.slice(6, -2));
      assert.deepEqual(cmds.map((k) => k.cmd), ['M', 'L', 'L']);
    }));
    disposing(ib.bspline([[0, 0], [10, 0], [10, 10], [0, 10]], { degree: 2 }), (c) => disposing(ib.motion(c), (m) => {
      const cmds = parsePath(m.toKeyframes().keyframes[0].offsetPath.slice(6, -2));
      assert.equal(cmds[0].cmd, 'M');
      assert.ok(cmds.slice(1).every((k) => k.cmd === 'Q'));
    }));
  });

  test('offset-path needs a 2D curve of degree <= 3: a clear RangeError otherwise', () => {
    disposing(ib.catmullRom([[0, 0, 0], [1, 1, 1], [2, 0, 2]]), (c) => disposing(ib.motion(c), (m) => {
      throwsExactly(() => m.toKeyframes(), RangeError, /^Motion.toKeyframes: mode 'offset-path' needs a 2D curve of degree <= 3 \(got dim 3, degree 3\); use mode 'transform'/);
    }));
    disposing(ib.bspline([[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]], { degree: 4 }), (c) => disposing(ib.motion(c), (m) => {
      throwsExactly(() => m.toKeyframes({ mode: 'offset-path' }), RangeError, /needs a 2D curve of degree <= 3 \(got dim 2, degree 4\)/);
      throwsExactly(() => ib.svgPath(c), RangeError, /^svgPath: /);
      assert.equal(m.toKeyframes({ mode: 'transform' }).keyframes.length, 61, 'transform works for any curve');
    }));
  });

  test('transform: sampled translate() keyframes at increasing offsets, linear easing', () => {
    disposing(wiggly(), (c) => disposing(ib.easeSine(), (e) => disposing(ib.motion(c, e), (m) => {
      const { keyframes, options } = m.toKeyframes({ mode: 'transform', samples: 25 });
      assert.deepEqual(options, { easing: 'linear' });
      assert.equal(keyframes.length, 25);
      assert.equal(keyframes[0].offset, 0);
      assert.equal(keyframes.at(-1).offset, 1);
      for (let i = 1; i < keyframes.length; i++) assert.ok(keyframes[i].offset > keyframes[i - 1].offset, 'offsets increase');
      for (const k of keyframes) {
        assert.deepEqual(Object.keys(k), ['offset', 'transform']);
        const mm = k.transform.match(/^translate\((-?[\d.]+)px, (-?[\d.]+)px\)$/);
        assert.ok(mm, k.transform);
        close([Number(mm[1]), Number(mm[2])], m.position(k.offset), 1e-4, `at ${k.offset}`);
      }
    })));
    disposing(ib.catmullRom([[0, 0, 0], [1, 1, 1], [2, 0, 2]]), (c) => disposing(ib.motion(c), (m) => {
      const { keyframes } = m.toKeyframes({ mode: 'transform', samples: 2 });
      assert.deepEqual(keyframes.map((k) => k.transform), ['translate3d(0px, 0px, 0px)', 'translate3d(2px, 0px, 2px)']);
    }));
  });
});

describe('bad input', () => {
  test('motion() arguments', () => {
    disposing(wiggly(), (c) => disposing(ib.easeSine(), (e) => {
      throwsExactly(() => ib.motion([[0, 0], [1, 1]], e), TypeError, /^motion: curve must be a Curve \(got an array\)/);
      throwsExactly(() => ib.motion(c, 'easeSine'), TypeError, /^motion: ease must be an Ease \(got string "easeSine"\)/);
      throwsExactly(() => ib.motion(c, e, { tolerance: 0 }), RangeError, /tolerance/);
      throwsExactly(() => ib.motion(c, e, { tolerance: NaN }), RangeError, /^motion: options.tolerance must be finite/);
      throwsExactly(() => ib.motion(c, e, { samples: 3 }), TypeError, /^motion: unknown option 'samples'/);
      throwsExactly(() => ib.impliedDistanceTime(e), TypeError, /^impliedDistanceTime: curve must be a Curve/);
      throwsExactly(() => ib.svgPath(c, { digits: 'all' }), TypeError, /^svgPath: options.digits must be a number/);
      const gone = ib.easeSine();
      gone.dispose();
      throwsExactly(() => ib.motion(c, gone), Error, /^motion: this Ease has been disposed$/);
    }));
    disposing(ib.bezier([[0, 0], [0, 0], [0, 0], [0, 0]]), (c) => {
      throwsExactly(() => ib.impliedDistanceTime(c), RangeError, /^impliedDistanceTime: /);
    });
  });

  test('Motion members', () => {
    disposing(wiggly(), (c) => disposing(ib.motion(c), (m) => {
      throwsExactly(() => m.position(1.5), RangeError, /t must lie in \[0, 1\] \(got 1.5\)/);
      throwsExactly(() => m.speed(-1), RangeError, /t must lie in \[0, 1\]/);
      throwsExactly(() => m.position(NaN), RangeError, /^Motion.position: t must be finite/);
      throwsExactly(() => m.velocity('0'), TypeError, /^Motion.velocity: t must be a number/);
      throwsExactly(() => m.sample([0, 2]), RangeError, /ts\[1\] must lie in \[0, 1\] \(got 2\)/);
      throwsExactly(() => m.sample([0, 1], new Float64Array(3)), RangeError, /^Motion.sample: out holds 3 numbers, needs 4/);
      throwsExactly(() => m.toKeyframes({ mode: 'svg' }), RangeError, /^Motion.toKeyframes: options.mode must be one of 'offset-path', 'transform' \(got 'svg'\)/);
      throwsExactly(() => m.toKeyframes({ mode: 'transform', samples: 1 }), RangeError, /^Motion.toKeyframes: options.samples must be >= 2/);
      throwsExactly(() => m.toKeyframes({ tolerance: -1 }), RangeError, /tolerance/);
      throwsExactly(() => m.toKeyframes({ duration: 1000 }), TypeError, /^Motion.toKeyframes: unknown option 'duration'/);
    }));
    const m = disposing(wiggly(), (c) => ib.motion(c));
    m.dispose();
    m.dispose();
    throwsExactly(() => m.position(0), Error, /^Motion.position: this Motion has been disposed$/);
    throwsExactly(() => m.toKeyframes(), Error, /^Motion.toKeyframes: this Motion has been disposed$/);
  });

  test('failed motions leak nothing', () => {
    const before = ib.liveInstances();
    disposing(wiggly(), (c) => {
      for (let i = 0; i < 50; i++) {
        assert.throws(() => ib.motion(c, undefined, { tolerance: -1 }));
        assert.throws(() => ib.motion(c, 3));
      }
    });
    assert.equal(ib.liveInstances(), before);
  });
});
