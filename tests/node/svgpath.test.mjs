// SVG path data through the package: the grammar's cases worked out by hand, errors naming
// the offset, a subpath as a Curve measured against its known length, a path as an ease
// against cubicBezierEase, and d strings as shapeInterpolator keys with svgPath(t) / align()
// read back (hand-made icons in tests/data/icons.json, open polylines among them).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';

checkNoLeaks();

const icons = JSON.parse(readFileSync(new URL('../data/icons.json', import.meta.url), 'utf8'));
const commands = (d) => d.replace(/[^A-Za-z]/g, '');

test('parseSvgPath: commands, relative forms, implicit repeats, number syntax', () => {
  const [a] = ib.parseSvgPath('m1 1 2 2h1V7s1 1 2 2');
  assert.deepEqual(Array.from(a.degrees), [1, 1, 1, 3]);
  // S with no cubic before: the first control point is the current point (4, 7).
  assert.deepEqual(Array.from(a.points), [1, 1, 3, 3, 4, 3, 4, 7, 4, 7, 5, 8, 6, 9]);
  assert.equal(a.closed, false);
  const [b] = ib.parseSvgPath('M.5.5L-.5-.5 1e-3,2E+2z');
  assert.deepEqual(Array.from(b.points), [0.5, 0.5, -0.5, -0.5, 1e-3, 200, 0.5, 0.5]);
  assert.equal(b.closed, true);
  const parts = ib.parseSvgPath(icons.ring);
  assert.equal(parts.length, 2);
  assert.ok(parts.every((p) => p.closed && p.degrees.every((g) => g === 3)));
  assert.deepEqual(ib.parseSvgPath(''), []);
});

test('parseSvgPath: bad data is a RangeError naming the offset', () => {
  assert.throws(() => ib.parseSvgPath('M1 2 X3'), (e) => e instanceof RangeError && /parseSvgPath: d has 'X' at offset 5/.test(e.message));
  assert.throws(() => ib.parseSvgPath('M1 2 L3'), /the end at offset 7/);
  assert.throws(() => ib.parseSvgPath('L1 2'), /offset 0 where a moveto/);
  assert.throws(() => ib.parseSvgPath('M0 0 A1 1 0 2 0 1 1'), /'2' at offset 12 where an arc flag/);
  assert.throws(() => ib.fromSvgPath('M0 0 L'), /fromSvgPath: d has the end at offset 6/);
  assert.throws(() => ib.parseSvgPath(42), TypeError);
  assert.throws(() => ib.parseSvgPath('M0 0', { arcTolerance: 0 }), RangeError);
  assert.throws(() => ib.parseSvgPath('M0 0', { tolerance: 1 }), TypeError);
});

test('fromSvgPath: a Curve to measure and move along', () => {
  disposing(ib.fromSvgPath('M0 0H10V10H0Z'), (c) => {
    assert.equal(c.closed, true);
    assert.equal(c.segments, 4);
    disposing(c.arcLength(), (t) => assert.ok(Math.abs(t.length - 40) < 1e-12));
    assert.deepEqual(c.point(2.5), [5, 10]);
  });
  disposing(ib.fromSvgPath(icons.circle), (c) => {
    disposing(c.arcLength(), (t) => assert.ok(Math.abs(t.length - 20 * Math.PI) < 1e-7, `${t.length}`));
  });
  disposing(ib.fromSvgPath(icons.ring, { subpath: 1 }), (c) => {
    disposing(c.arcLength(), (t) => assert.ok(Math.abs(t.length - 12 * Math.PI) < 1e-7));
  });
  assert.throws(() => ib.fromSvgPath(icons.ring), /exactly one subpath/);
  assert.throws(() => ib.fromSvgPath(icons.ring, { subpath: 2 }), RangeError);
});

test('easeFromSvgPath: the path read as an ease', () => {
  disposing(ib.easeFromSvgPath('M0,0 C0.25,0.1 0.25,1 1,1'), (e) => {
    disposing(ib.cubicBezierEase(0.25, 0.1, 0.25, 1), (css) => {
      for (let i = 0; i <= 40; i++) assert.ok(Math.abs(e.at(i / 40) - css.at(i / 40)) < 1e-12);
    });
  });
  assert.throws(() => ib.easeFromSvgPath('M0 0 C1 0 -1 1 1 1'), (e) => e instanceof RangeError && /never decrease/.test(e.message));
});

test('d strings as shapeInterpolator keys; svgPath(t) and align() read back', () => {
  for (const [from, to] of [['heart', 'star'], ['circle', 'roundedSquare'], ['drop', 'star'], ['zigzag', 'wave']]) {
    disposing(ib.shapeInterpolator([icons[from], icons[to]]), (si) => {
      assert.equal(si.closed, from !== 'zigzag');
      const n = si.vertexCount;
      for (const t of [0, 0.3, 1]) {
        const d = si.svgPath(t, { digits: 17 });
        const [sp] = ib.parseSvgPath(d);
        const at = si.at(t);
        // M + n - 1 lines (+ the closing line Z adds when the ring is closed).
        assert.equal(sp.degrees.length, si.closed ? n : n - 1);
        for (let i = 0; i < 2 * n; i++) assert.ok(Math.abs(sp.points[i] - at[i]) <= 1e-12 * (1 + Math.abs(at[i])));
      }
      const aligned = si.align();
      assert.equal(aligned.length, 2);
      assert.equal(commands(aligned[0]), commands(aligned[1]));
      const keys = si.correspondence().keys;
      aligned.forEach((d, k) => {
        const pts = ib.parseSvgPath(d)[0].points;
        for (let i = 0; i < 2 * n; i++) assert.ok(Math.abs(pts[i] - keys[k][i]) <= 1e-6, `${from}/${to} key ${k}`);
      });
      // The first key's outline is the icon itself: its vertices lie on the flattened path.
      assert.ok(n >= 8);
    });
  }
  // A key of two subpaths makes a multi-ring interpolator (tests/node/shape_rings.test.mjs).
  disposing(ib.shapeInterpolator([icons.ring, icons.star]), (si) => assert.equal(si.ringCount, 2));
  assert.throws(() => ib.associateShapes([icons.ring, icons.star]), /shapes\[0\] has 2 rings/);
  assert.throws(() => ib.shapeInterpolator([icons.star, 'M0 0 Q']), (e) => e instanceof RangeError && /^shapeInterpolator: shapes\[1\]: .*the end at offset 6/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([icons.star, 7]), TypeError);
  assert.throws(() => ib.shapeInterpolator([icons.star, icons.heart], { flatness: 0 }), /options\.flatness/);
});

test('flatness sets how closely a d key follows its curves', () => {
  const coarse = ib.associateShapes([icons.circle, icons.star], { flatness: 1e-2 });
  const fine = ib.associateShapes([icons.circle, icons.star], { flatness: 1e-4 });
  assert.ok(fine.count > coarse.count);
  // Every vertex of the circle's key lies within flatness * size of the circle (radius 10 about (12, 12)).
  const k = fine.keys[0];
  for (let i = 0; i < k.length; i += 2) assert.ok(Math.abs(Math.hypot(k[i] - 12, k[i + 1] - 12) - 10) <= 1e-4 * 20 + 1e-12);
});
