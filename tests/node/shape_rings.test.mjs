// SPDX-License-Identifier: MIT
// Key shapes of several rings through the package, on the hand-made icon sequences of
// tests/data/ring-icons.json (holes, dots, open strokes). Checked properties: ring counts
// (per role, the most any key has, roles from ib.ringRoles on each key), keys reproduced at
// their times (line-only icons: vertex for vertex against ib.parseSvgPath's own points,
// exactly), tracks that are points at a key sitting on that point, every in-between's rings
// keeping their roles (holes stay holes under the same fill rule) and their winding signs,
// signed areas continuous in t, svgPath(t) and align() read back by parseSvgPath. Where a key
// has an island (an outline inside a hole) the island may cross a shrinking hole in between:
// there the holes are checked against their parents only, not the whole drawing's roles.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { test } from 'node:test';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';
import { MultiShapeInterpolator, ShapeInterpolator } from 'inbetween';

checkNoLeaks();

const data = JSON.parse(readFileSync(new URL('../data/ring-icons.json', import.meta.url), 'utf8'));
const icons = data.icons;

function signedArea(flat) {
  const n = flat.length / 2;
  let twice = 0;
  for (let i = 0; i < n; i++) {
    const j = (i + 1) % n;
    twice += flat[2 * i] * flat[2 * j + 1] - flat[2 * j] * flat[2 * i + 1];
  }
  return twice / 2;
}

// A line-only subpath's vertices (a closed ring without its start repeated).
function vertices(sub) {
  const p = Array.from(sub.points);
  if (sub.closed && p.length >= 4 && p[0] === p[p.length - 2] && p[1] === p[p.length - 1]) p.length -= 2;
  return p;
}

// Even-odd crossing test against one ring.
function inside(x, y, v) {
  let odd = false;
  for (let i = 0, n = v.length / 2, j = n - 1; i < n; j = i++) {
    const ax = v[2 * i], ay = v[2 * i + 1], bx = v[2 * j], by = v[2 * j + 1];
    if ((ay > y) !== (by > y) && x < ax + ((y - ay) / (by - ay)) * (bx - ax)) odd = !odd;
  }
  return odd;
}

function onPolyline(x, y, v, closed) {
  const n = v.length / 2;
  let best = Infinity;
  for (let i = 0; i < (closed ? n : n - 1); i++) {
    const j = (i + 1) % n;
    const ax = v[2 * i], ay = v[2 * i + 1], dx = v[2 * j] - ax, dy = v[2 * j + 1] - ay;
    const u = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)));
    best = Math.min(best, Math.hypot(x - ax - u * dx, y - ay - u * dy));
  }
  return best;
}

for (const seq of data.sequences) {
  const name = seq.keys.join(' -> ');
  test(`icons ${name} (${seq.fillRule})`, () => {
    const keys = seq.keys.map((k) => icons[k]);
    disposing(ib.shapeInterpolator(keys, { fillRule: seq.fillRule }), (si) => {
      assert.ok(si instanceof MultiShapeInterpolator);
      assert.equal(si.fillRule, seq.fillRule);
      // Ring counts: per role the most any key has.
      const roles = keys.map((d) => ib.ringRoles(d, { fillRule: seq.fillRule }));
      for (const role of ['outer', 'hole', 'open']) {
        const most = Math.max(...roles.map((r) => r.filter((x) => x === role).length));
        assert.equal(si.tracks.filter((t) => t.role === role).length, most, `${role} tracks`);
      }
      assert.equal(si.ringCount, si.tracks.length);
      assert.equal(si.offsets[si.ringCount], si.vertexCount);

      // Every key at its time: each of its rings on exactly one track, in the track's role;
      // tracks without a ring there sit on their point.
      si.times.forEach((time, k) => {
        const rings = si.rings(time);
        const subs = ib.parseSvgPath(keys[k]);
        const seen = new Array(subs.length).fill(0);
        si.tracks.forEach((t, j) => {
          const r = t.rings[k], got = rings[j];
          if (r < 0) {
            for (let i = 0; i < got.length; i += 2) assert.deepEqual([got[i], got[i + 1]], t.points[k]);
            return;
          }
          seen[r]++;
          assert.equal(roles[k][r], t.role);
          assert.equal(subs[r].closed, t.closed);
          if (!seq.lines) return;
          const v = vertices(subs[r]);
          const hits = new Array(v.length / 2).fill(0);
          t.original[k].forEach((o, i) => {
            if (o >= 0) {
              hits[o]++;
              assert.equal(got[2 * i], v[2 * o]);        // bit for bit
              assert.equal(got[2 * i + 1], v[2 * o + 1]);
            } else {
              assert.ok(onPolyline(got[2 * i], got[2 * i + 1], v, t.closed) < 1e-12, 'inserted vertex on an edge');
            }
          });
          assert.ok(hits.every((h) => h === 1), 'every vertex of the key once');
        });
        assert.ok(seen.every((s) => s === 1), 'every ring of the key on one track');
      });

      // In-betweens: roles kept (holes stay holes, ib.ringRoles on the drawn d), winding signs
      // kept on tracks whose own rings share one sign, areas continuous.
      const signs = si.tracks.map((t, j) => {
        if (!t.closed) return 0;
        const s = new Set(t.keys.map((key, k) => (t.rings[k] < 0 ? 0 : Math.sign(signedArea(key)))));
        s.delete(0);
        return s.size === 1 ? [...s][0] : 0;
      });
      const [t0, t1] = si.domain;
      const S = 400;
      let prev = null, jump = 0, biggest = 0;
      for (let s = 0; s <= S; s++) {
        const t = t0 + ((t1 - t0) * s) / S;
        const rings = si.rings(t);
        const areas = rings.map((r, j) => (si.tracks[j].closed ? signedArea(r) : 0));
        areas.forEach((a, j) => {
          biggest = Math.max(biggest, Math.abs(a));
          if (prev) jump = Math.max(jump, Math.abs(a - prev[j]));
          const atPoint = si.tracks[j].rings.some((r, k) => r < 0 && si.times[k] === t);
          if (signs[j] !== 0 && !atPoint) assert.equal(Math.sign(a), signs[j], `ring ${j} winding at t = ${t}`);
        });
        prev = areas;
        // Every hole inside its parent's ring, of the opposite winding (nonzero) or any (evenodd).
        si.tracks.forEach((tr, j) => {
          if (tr.role !== 'hole' || tr.parent < 0 || si.times.includes(t)) return;
          const hole = rings[j], outer = rings[tr.parent];
          for (let i = 0; i < hole.length; i += 2) assert.ok(inside(hole[i], hole[i + 1], outer), `hole ${j} inside its parent at t = ${t}`);
          if (seq.fillRule === 'nonzero') assert.equal(Math.sign(areas[j]), -Math.sign(areas[tr.parent]));
        });
        if (s % 40 === 20 && !seq.islands) {  // away from the keys: no ring is a point
          const d = si.svgPath(t, { digits: 17 });
          assert.equal(ib.parseSvgPath(d).length, si.ringCount);
          assert.deepEqual(ib.ringRoles(d, { fillRule: seq.fillRule }), si.tracks.map((tr) => tr.role), `roles at t = ${t}`);
        }
      }
      assert.ok(jump <= 0.05 * biggest, `area jumps ${jump} of ${biggest}`);

      // align(): one d per key, same commands, read back onto the keys' common vertices.
      const aligned = si.align({ digits: 17 });
      assert.equal(aligned.length, keys.length);
      const commands = aligned.map((d) => d.replace(/[^A-Za-z]/g, ''));
      assert.ok(commands.every((c) => c === commands[0]));
      aligned.forEach((d, k) => {
        const back = ib.parseSvgPath(d);
        assert.equal(back.length, si.ringCount);
        const at = si.rings(si.times[k]);
        back.forEach((sub, j) => {
          const v = Array.from(sub.points);
          if (v.length === at[j].length + 2) v.length -= 2;  // Z's closing line
          assert.equal(v.length, at[j].length);
          for (let i = 0; i < v.length; i++) assert.ok(Math.abs(v[i] - at[j][i]) <= 1e-12 * 24);
        });
      });
    });
  });
}

test('shapeInterpolator: rings as arrays and { rings }, one ring per key stays a ShapeInterpolator', () => {
  const sq = (x, y, s) => [[x, y], [x + s, y], [x + s, y + s], [x, y + s]];
  disposing(ib.shapeInterpolator([[sq(0, 0, 1), sq(5, 0, 2)], { rings: [sq(0, 0, 2)] }], { closed: true, spline: 'linear' }), (si) => {
    assert.ok(si instanceof MultiShapeInterpolator);
    assert.equal(si.ringCount, 2);
    // The second square (centre (6, 1), outside key 1's square) grows from the nearest point
    // of that square's outline, (2, 1), and its area is t^2 times its own (a scaling about it).
    const grown = si.tracks.find((t) => t.rings[1] < 0);
    assert.deepEqual(grown.points[1], [2, 1]);
    const j = si.tracks.indexOf(grown);
    for (const t of [0, 0.25, 0.5, 1]) {
      const a = signedArea(si.rings(t)[j]);
      assert.ok(Math.abs(a - (1 - t) ** 2 * 4) < 1e-12, `area ${a} at ${t}`);
    }
  });
  disposing(ib.shapeInterpolator([{ rings: [sq(0, 0, 1)] }, [sq(0, 0, 2)]], { closed: true }), (si) => {
    assert.ok(si instanceof ShapeInterpolator);
  });
  // Open polylines with flat arrays.
  disposing(ib.shapeInterpolator([[new Float64Array([0, 0, 1, 0]), new Float64Array([0, 1, 1, 1])], [[[0, 0], [2, 2]]]]), (si) => {
    assert.equal(si.ringCount, 2);
    assert.ok(si.tracks.every((t) => t.role === 'open' && !t.closed));
  });
});

test('shapeInterpolator (several rings): errors name the function and argument', () => {
  const two = icons.twoDots;
  const fn = /^shapeInterpolator: /;
  assert.throws(() => ib.shapeInterpolator([two]), (e) => e instanceof RangeError && fn.test(e.message) && /at least 2 key shapes/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([two, 'M0 0']), (e) => e instanceof RangeError && /shapes\[1\] has no subpath with segments/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([two, [[[0, 0], [0, 0]]]]), (e) => e instanceof RangeError && /shapeInterpolator: shapes\[1\]\[0\] has zero length/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([two, icons.dot], { fillRule: 'winding' }), (e) => e instanceof RangeError && /options.fillRule must be one of/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([two, icons.dot], { fillRule: 1 }), TypeError);
  assert.throws(() => ib.shapeInterpolator([two, icons.dot], { pins: [] }), /options.pins needs keys of one ring each/);
  assert.throws(() => ib.shapeInterpolator([two, icons.dot], { times: [0, 0] }), /shapeInterpolator: options.times must be strictly increasing/);
  assert.throws(() => ib.shapeInterpolator([two, { rings: 3 }]), (e) => e instanceof TypeError && /shapes\[1\].rings must be an array/.test(e.message));
  assert.throws(() => ib.shapeInterpolator([two, { rings: [], extra: 1 }]), TypeError);
  const many = Array.from({ length: 257 }, (_, i) => `M${i} 0h0.5v0.5h-0.5z`).join('');
  assert.throws(() => ib.shapeInterpolator([two, many]), /shapes\[1\] has 257 rings; at most 256/);
  assert.throws(() => ib.associateShapes([two, icons.dot]), /associateShapes: shapes\[0\] has 2 rings/);
  disposing(ib.shapeInterpolator([two, icons.dot]), (si) => {
    assert.throws(() => si.at(2), (e) => e instanceof RangeError && /MultiShapeInterpolator.at: t must lie in \[0, 1\]/.test(e.message));
    assert.throws(() => si.svgPath(-1), /MultiShapeInterpolator.svgPath: t must lie in/);
    assert.throws(() => si.svgPath(0.5, { digits: 18 }), /options.digits must be in 1..17/);
    assert.throws(() => si.at(0.5, new Float64Array(3)), RangeError);
  });
  assert.throws(() => ib.ringRoles(two, { fillRule: 'x' }), RangeError);
  // ringRoles' argument is `shape`: its errors name it (the JS checks and the core's).
  const named = (re) => (e) => e instanceof RangeError && re.test(e.message);
  assert.throws(() => ib.ringRoles([[[0, 0], [1, 0], [0, 1]], [[0, 0], [1, 0]]]), named(/^ringRoles: shape\[1\] needs at least 3 points/));
  assert.throws(() => ib.ringRoles([[[0, 0], [0, 0], [0, 0]]]), named(/^ringRoles: shape\[0\] has zero length/));
  assert.throws(() => ib.ringRoles([[[0, 0], [1, 0], [NaN, 1]]]), named(/^ringRoles: shape\[0\]\[2\]\[0\] must be finite/));
  assert.throws(() => ib.ringRoles('M 0 0'), named(/^ringRoles: shape has no subpath with segments/));
  assert.throws(() => ib.ringRoles({ rings: 5 }), (e) => e instanceof TypeError && /^ringRoles: shape\.rings must be an array/.test(e.message));
  assert.deepEqual(ib.ringRoles(icons.frame), ['outer', 'hole']);
  assert.deepEqual(ib.ringRoles(icons.sameWindingFrame), ['outer', 'outer']);
  assert.deepEqual(ib.ringRoles(icons.sameWindingFrame, { fillRule: 'evenodd' }), ['outer', 'hole']);
  disposing(ib.shapeInterpolator([two, icons.dot]), (s) => {
    // The tracks are the caller's copy: writing into their typed arrays changes no output.
    const d = s.align(), path = s.svgPath(0.5);
    for (const tr of s.tracks) for (const key of tr.keys) key.fill(1e6);
    assert.deepEqual(s.align(), d);
    assert.equal(s.svgPath(0.5), path);
  });
  const si = ib.shapeInterpolator([two, icons.dot]);
  si.dispose();
  assert.throws(() => si.at(0), /has been disposed/);
});
