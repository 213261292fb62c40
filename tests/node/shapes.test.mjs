// SPDX-License-Identifier: MIT
// Key-frame shape interpolation through the package: association keeps the original
// vertices and is symmetric in its inputs, Fig. 124's breakpoint union, the in-between
// reproduces the keys at their times (and linear motion in time for every spline), pins
// follow their paths, and bad input is refused with messages.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close, disposing } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

// r(theta) = 1 + 0.3 cos 3 theta + 0.15 sin 5 theta at n angles from theta0.
function blob(n, theta0 = 0, cw = false, [cx, cy] = [0, 0]) {
  return Array.from({ length: n }, (_, i) => {
    const th = theta0 + (cw ? -1 : 1) * (2 * Math.PI * i) / n;
    const r = 1 + 0.3 * Math.cos(3 * th) + 0.15 * Math.sin(5 * th);
    return [cx + r * Math.cos(th), cy + r * Math.sin(th)];
  });
}
const pt = (flat, i) => [flat[2 * i], flat[2 * i + 1]];

function distToShape([x, y], pts, closed) {
  let d = Infinity;
  const n = pts.length;
  for (let i = 0; i < (closed ? n : n - 1); i++) {
    const [ax, ay] = pts[i], [bx, by] = pts[(i + 1) % n];
    const dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    d = Math.min(d, Math.hypot(x - ax - t * dx, y - ay - t * dy));
  }
  return d;
}

function checkOriginals(c, shapes, closed) {
  shapes.forEach((pts, k) => {
    const seen = [];
    for (let i = 0; i < c.count; i++) {
      const j = c.original[k][i];
      if (j >= 0) {
        assert.deepEqual(pt(c.keys[k], i), pts[j], `key ${k} vertex ${j} kept exactly`);
        seen.push(j);
      } else {
        assert.ok(distToShape(pt(c.keys[k], i), pts, closed) < 1e-12, `key ${k}: inserted vertex ${i} on the boundary`);
      }
    }
    assert.deepEqual([...seen].sort((a, b) => a - b), pts.map((_, j) => j), `key ${k}: every original once`);
  });
}

describe('associateShapes', () => {
  test('Fig. 124: union of normalized arc-length breakpoints, originals kept', () => {
    const a = [0, 0.2, 0.25, 0.4, 0.7, 1].map((s) => [4 * s, 0]);
    const b = [0, 0.3, 0.55, 0.7, 1].map((s) => [2 * s, 3]);
    const c = ib.associateShapes([a, b]);
    assert.equal(c.byIndex, false);
    close(c.parameter, [0, 0.2, 0.25, 0.3, 0.4, 0.55, 0.7, 1], 1e-12, 'parameter');
    close(Array.from({ length: c.count }, (_, i) => c.keys[1][2 * i]), [0, 0.2, 0.25, 0.3, 0.4, 0.55, 0.7, 1].map((s) => 2 * s), 1e-12, 'B x');
    assert.ok(Object.isFrozen(c) && c.keys[0] instanceof Float64Array && c.original[0] instanceof Int32Array);
    checkOriginals(c, [a, b], false);
  });

  test('closed rings: the start and direction moving least are chosen; swapping the inputs swaps the pairs', () => {
    const a = blob(37), b = blob(50, 1.1, true, [3, 1]);
    const ab = ib.associateShapes([a, b], { closed: true });
    assert.equal(ab.alignment[1].reversed, true);
    checkOriginals(ab, [a, b], true);
    // Matched points are the same point of the (translated) curve.
    for (let i = 0; i < ab.count; i += 5) {
      const [x0, y0] = pt(ab.keys[0], i), [x1, y1] = pt(ab.keys[1], i);
      assert.ok(Math.hypot(x1 - 3 - x0, y1 - 1 - y0) < 0.06, `pair ${i}`);
    }
    const ba = ib.associateShapes([b, a], { closed: true });
    assert.equal(ba.count, ab.count);
    const pairs = (c, swap) => Array.from({ length: c.count }, (_, i) => {
      const p = pt(c.keys[0], i), q = pt(c.keys[1], i);
      return swap ? [...q, ...p] : [...p, ...q];
    }).sort((u, v) => u[0] - v[0] || u[1] - v[1]);
    const p1 = pairs(ab, false), p2 = pairs(ba, true);
    p1.forEach((p, i) => close(p, p2[i], 1e-9, `pair ${i}`));
    close(ab.cost, ba.cost, 1e-12, 'cost');
  });

  test('equal counts pair one to one with the best cyclic shift (Fig. 77)', () => {
    const hex = (s, dx, k) => Array.from({ length: 6 }, (_, i) => {
      const th = (2 * Math.PI * ((i + k) % 6)) / 6;
      return [s * Math.cos(th) + dx, 0.6 * s * Math.sin(th)];
    });
    const c = ib.associateShapes([hex(1, 0, 0), hex(1.3, 4, 2)], { closed: true });
    assert.equal(c.byIndex, true);
    assert.equal(c.count, 6);
    assert.deepEqual(Array.from(c.original[1]), [4, 5, 0, 1, 2, 3]);
    const fixed = ib.associateShapes([hex(1, 0, 0), hex(1.3, 4, 2)], { closed: true, rotate: false, reverse: false });
    assert.deepEqual(Array.from(fixed.original[1]), [0, 1, 2, 3, 4, 5]);
  });
});

describe('shapeInterpolator', () => {
  test('two keys: at(0) and at(1) are the keys, at(t) the straight line between them', () => {
    for (const spline of ['linear', 'catmullRom', 'natural']) {
      disposing(ib.shapeInterpolator([blob(20), blob(33, 0.5, false, [3, 0])], { closed: true, spline }), (si) => {
        const c = si.correspondence();
        assert.equal(si.vertexCount, c.count);
        assert.ok(si.vertexCount >= 33);
        close(si.at(0), c.keys[0], 1e-15, `${spline} at 0`);
        close(si.at(1), c.keys[1], 1e-15, `${spline} at 1`);
        close(si.at(0.3), c.keys[0].map((v, i) => 0.7 * v + 0.3 * c.keys[1][i]), 1e-13, `${spline} at 0.3`);
        const out = new Float64Array(2 * si.vertexCount + 3);
        assert.equal(si.at(0.3, out), out);
        close(out.subarray(0, 2 * si.vertexCount), si.at(0.3), 0, 'out');
      });
    }
  });

  test('several keys over uneven times: keys reproduced, motion linear in time reproduced by every spline', () => {
    const times = [0, 0.4, 1.5, 2];
    const shapeAt = (t) => blob(24).map(([x, y]) => [x * (1 + 0.2 * t) + 2 * t, y * (1 + 0.2 * t) - t]);
    for (const spline of ['linear', 'catmullRom', 'natural']) {
      disposing(ib.shapeInterpolator(times.map(shapeAt), { closed: true, times, spline }), (si) => {
        assert.deepEqual(si.times, times);
        assert.deepEqual(si.domain, [0, 2]);
        for (const t of [0, 0.2, 0.4, 1.1, 1.99, 2]) close(si.at(t), shapeAt(t).flat(), 1e-12, `${spline} t=${t}`);
      });
    }
    // Non-linear motion: the splines pass through the keys and differ between them.
    const wavy = [blob(16), blob(16, 0, false, [1, 2]), blob(16, 0, false, [3, -1]), blob(16, 0, false, [4, 0])];
    const lin = ib.shapeInterpolator(wavy, { closed: true, spline: 'linear', times });
    const cr = ib.shapeInterpolator(wavy, { closed: true, spline: 'catmullRom', times });
    try {
      close(cr.at(0.4), lin.at(0.4), 1e-12, 'key 1');
      assert.ok(Math.abs(cr.at(0.9)[0] - lin.at(0.9)[0]) > 1e-3, 'curved path between keys');
    } finally {
      lin.dispose();
      cr.dispose();
    }
  });

  test('pins (Fig. 80): the pinned vertex follows its path, far vertices do not move', () => {
    const keys = [blob(40), blob(40, 0.2, false, [2, 0])];
    const plain = ib.shapeInterpolator(keys, { closed: true });
    const si = ib.shapeInterpolator(keys, {
      closed: true, pinRadius: 0.1,
      pins: [{ vertex: 5, path: [[0, 1, 1], [1, 3, 1]] }, { index: 25, path: [{ t: 0.5, x: -1, y: -2 }] }],
    });
    const i5 = si.indexOf(0, 5);
    assert.equal(si.pins[0].index, i5);
    for (const t of [0, 0.25, 0.6, 1]) {
      const p = si.at(t), q = plain.at(t);
      close(pt(p, i5), [1 + 2 * t, 1], 1e-12, `pin t=${t}`);
      close(pt(p, 25), [-1, -2], 1e-12, 'held pin');
      close(pt(p, 15), pt(q, 15), 0, 'far vertex');
    }
    si.setPins([]);
    close(si.at(0.5), plain.at(0.5), 0, 'pins removed');
    plain.dispose();
    si.dispose();
  });

  test('bad input is refused with messages', () => {
    const a = blob(10), b = blob(12);
    throwsExactly(() => ib.shapeInterpolator([a], { closed: true }), RangeError, /shapeInterpolator: shapes needs at least 2 key shapes \(got 1\)/);
    throwsExactly(() => ib.shapeInterpolator([a, { points: b, closed: false }], { closed: true }), RangeError,
      /shapes\[1\] is open but shapes\[0\] is closed: every key must be open or every key closed/);
    throwsExactly(() => ib.shapeInterpolator([a, [[0, 0], [1, 1]]], { closed: true }), RangeError,
      /shapes\[1\] needs at least 3 points as a closed shape \(got 2\)/);
    throwsExactly(() => ib.associateShapes([[[0, 0]], [[0, 0], [1, 0]]]), RangeError, /shapes\[0\] needs at least 2 points as an open shape \(got 1\)/);
    throwsExactly(() => ib.shapeInterpolator([a, [[0, 0], [NaN, 1], [2, 2]]]), RangeError, /shapes\[1\]\[1\]\[0\] must be finite \(got NaN\)/);
    throwsExactly(() => ib.shapeInterpolator([a, new Float64Array([0, 0, 1, NaN, 2, 0])]), RangeError, /shapes\[1\]\[3\] \(point 1\) must be finite/);
    throwsExactly(() => ib.shapeInterpolator([a, [[1, 1], [1, 1], [1, 1]]], { closed: true }), RangeError, /shapes\[1\] has zero length/);
    throwsExactly(() => ib.shapeInterpolator([a, b], { association: 'index' }), RangeError, /needs every key to have the same vertex count/);
    throwsExactly(() => ib.shapeInterpolator([a, b], { times: [0, 1, 2] }), RangeError, /options.times needs one time per key \(2 keys, got 3\)/);
    throwsExactly(() => ib.shapeInterpolator([a, b], { times: [1, 0] }), RangeError, /options.times must be strictly increasing/);
    throwsExactly(() => ib.shapeInterpolator([a, b], { spline: 'cubic' }), RangeError, /options.spline must be one of 'linear', 'catmullRom', 'natural' \(got 'cubic'\)/);
    throwsExactly(() => ib.shapeInterpolator([a, b], { close: true }), TypeError, /unknown option 'close'/);
    throwsExactly(() => ib.shapeInterpolator('ab'), TypeError, /shapes must be an array of key shapes/);
    throwsExactly(() => ib.shapeInterpolator([a, { points: b, closd: true }]), TypeError, /shapes\[1\] has an unknown key 'closd'/);
    throwsExactly(() => ib.associateShapes([a, b], { samples: 100 }), RangeError, /options.samples must be 0 \(automatic\) or a power of two/);
    const si = ib.shapeInterpolator([a, b], { closed: true });
    throwsExactly(() => si.at(2), RangeError, /ShapeInterpolator.at: t must lie in \[0, 1\] \(got 2\)/);
    throwsExactly(() => si.at('0.5'), TypeError, /t must be a number/);
    throwsExactly(() => si.svgPath(1.5), RangeError, /^ShapeInterpolator.svgPath: t must lie in \[0, 1\] \(got 1.5\)/);
    // svgPath takes the interpolator's domain (the key times), with at()'s round-off slack.
    disposing(ib.shapeInterpolator([a, b], { times: [0, 5] }), (s5) => {
      assert.match(s5.svgPath(2.5), /^M-?[0-9]/);
      assert.equal(s5.svgPath(5 + 1e-12), s5.svgPath(5));
      assert.equal(s5.svgPath(5), s5.align()[1]);
      throwsExactly(() => s5.svgPath(5.1), RangeError, /^ShapeInterpolator.svgPath: t must lie in \[0, 5\] \(got 5.1\)/);
    });
    throwsExactly(() => si.at(0.5, new Float64Array(3)), RangeError, /out holds 3 numbers/);
    throwsExactly(() => si.setPins([{ index: 1, path: [[0, 0, 0]] }, { index: 1, path: [[0, 1, 1]] }]), RangeError,
      /pins\[1\].index pins the same vertex as pins\[0\]/);
    throwsExactly(() => si.setPins([{ index: 1e6, path: [[0, 0, 0]] }]), RangeError, /pins\[0\].index must be </);
    throwsExactly(() => si.setPins([{ vertex: 99, path: [[0, 0, 0]] }]), RangeError, /vertex must be a vertex of shapes\[0\]/);
    throwsExactly(() => si.setPins([{ index: 1, path: [[0, 0]] }]), RangeError, /pins\[0\].path\[0\] must be \[t, x, y\]/);
    throwsExactly(() => si.setPins([{ index: 1, path: [[0, 0, 0], [1, 1e151, 0]] }]), RangeError,
      /ShapeInterpolator.setPins: pins\[0\].path\[1\] x must lie within \+-1e150 \(got 1e\+151\)/);
    throwsExactly(() => si.setPins([{ index: 1 }]), TypeError, /pins\[0\].path must be an array/);
    // A rejected constructor with pins leaks nothing (checkNoLeaks counts).
    throwsExactly(() => ib.shapeInterpolator([a, b], { closed: true, pins: [{ index: -1, path: [] }] }), RangeError, /pins\[0\].index must be >= 0/);
    si.dispose();
    throwsExactly(() => si.at(0), Error, /ShapeInterpolator.at: this ShapeInterpolator has been disposed/);
  });

  test('10 000-vertex rings are associated quickly and keep every vertex', () => {
    const a = blob(10000), b = blob(7000, 2.5, true, [5, 5]);
    const t0 = performance.now();
    const c = ib.associateShapes([a, b], { closed: true });
    const ms = performance.now() - t0;
    assert.ok(ms < 2000, `took ${ms} ms`);
    assert.ok(c.count >= 10000 && c.count <= 17000);
    assert.equal(c.original[1].filter((j) => j >= 0).length, 7000);
    assert.equal(c.alignment[1].reversed, true);
  });
});
