// SPDX-License-Identifier: MIT
// Image morphing through the package: feature lines (Beier-Neely, Figs. 110-113, EQ 73), mesh
// warping (Figs. 104-108), cross-dissolve, sequences (Fig. 109). Expected values: closed forms
// on a "coordinate image" (red = x, green = y: bilinear sampling and box averaging reproduce a
// linear ramp, so a pixel's colour says where it was sampled), hand-computed taps and Fig. 107
// coverages, a plain-JS Beier-Neely written here, and the WASM SIMD kernel against the scalar
// one (same bytes).
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, disposing } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

function makeImage(w, h, f) {
  const data = new Uint8ClampedArray(4 * w * h);
  for (let y = 0; y < h; y++)
    for (let x = 0; x < w; x++)
      for (let c = 0; c < 4; c++) data[4 * (y * w + x) + c] = f(x, y, c);
  return { width: w, height: h, data };
}
const coordImage = (w, h) => makeImage(w, h, (x, y, c) => (c === 0 ? x : c === 1 ? y : c === 2 ? (7 * x + 13 * y) % 256 : 255));
function noise(w, h, seed) {
  let s = seed >>> 0;
  return makeImage(w, h, (x, y, c) => {
    s = (Math.imul(s, 1664525) + 1013904223) >>> 0;
    return c === 3 ? 255 : s >>> 24;
  });
}
const px = (im, x, y, c) => im.data[4 * (y * im.width + x) + c];
const sameBytes = (a, b) => a.length === b.length && a.every((v, i) => v === b[i]);
const seg = (x1, y1, x2, y2) => [[x1, y1], [x2, y2]];
const rot = ([x, y], [cx, cy], th) => [cx + Math.cos(th) * (x - cx) - Math.sin(th) * (y - cy), cy + Math.sin(th) * (x - cx) + Math.cos(th) * (y - cy)];

// Plain Beier-Neely (the corrected Fig. 113): the source point of destination pixel P.
function beierNeely([px_, py], dst, src, { a = 1, b = 2, p = 0.5, relative = false } = {}) {
  let sx = 0, sy = 0, ws = 0;
  for (let k = 0; k < dst.length; k++) {
    const [[p1x, p1y], [p2x, p2y]] = dst[k], [[q1x, q1y], [q2x, q2y]] = src[k];
    const vx = p2x - p1x, vy = p2y - p1y, L = Math.hypot(vx, vy), wx = px_ - p1x, wy = py - p1y;
    const u = (wx * vx + wy * vy) / (L * L), perp = (wx * vy - wy * vx) / L;
    const tx = q2x - q1x, ty = q2y - q1y, LT = Math.hypot(tx, ty), f = relative ? perp / L : perp / LT;
    const qx = q1x + u * tx + f * ty, qy = q1y + u * ty - f * tx;
    const dist = u < 0 ? Math.hypot(wx, wy) : u > 1 ? Math.hypot(px_ - p2x, py - p2y) : Math.abs(perp);
    const w = (L ** p / (a + dist)) ** b;
    sx += w * qx; sy += w * qy; ws += w;
  }
  return [sx / ws, sy / ws];
}

describe('feature lines', () => {
  test('frames are ImageData-shaped; identity lines give the identity; t = 0 / 1 the inputs', () => {
    const A = noise(33, 21, 1), B = noise(33, 21, 2);
    const lines = [[seg(3, 4, 30, 6), seg(5, 2, 28, 9)], { a: seg(10, 18, 12, 3), b: seg(14, 19, 11, 2) }];
    disposing(ib.featureMorph(A, B, lines), (m) => {
      assert.equal(m.width, 33);
      assert.equal(m.height, 21);
      const f = m.frame(0.5);
      assert.ok(f.data instanceof Uint8ClampedArray);
      assert.equal(f.data.length, 4 * 33 * 21);
      assert.deepEqual([f.width, f.height], [33, 21]);
      assert.ok(sameBytes(m.frame(0).data, A.data), 't = 0 is A');
      assert.ok(sameBytes(m.frame(1).data, B.data), 't = 1 is B');
      assert.ok(sameBytes(m.warpA(0).data, A.data));
      assert.ok(sameBytes(m.warpB(1).data, B.data));
      assert.ok(!sameBytes(f.data, A.data));
      // out is reused and returned.
      const out = new Uint8ClampedArray(4 * 33 * 21);
      const g = m.frame(0.5, out);
      assert.equal(g.data, out);
      assert.ok(sameBytes(out, f.data));
      assert.equal(m.lines.length, 2);
      assert.deepEqual(m.lines[1].b, seg(14, 19, 11, 2));
      assert.deepEqual(m.linesAt(0.5)[0], seg(4, 3, 29, 7.5));
      // All three at once: the same bytes.
      const all = m.frameAndWarps(0.5, { frame: out });
      assert.equal(all.frame.data, out);
      assert.ok(sameBytes(all.frame.data, f.data) && sameBytes(all.warpA.data, m.warpA(0.5).data) && sameBytes(all.warpB.data, m.warpB(0.5).data));
      // A band of rows is the same bytes as those rows of the frame.
      const band = m.frameRows(0.5, 5, 14);
      assert.deepEqual([band.width, band.height, band.y0], [33, 9, 5]);
      assert.ok(sameBytes(band.data, f.data.subarray(4 * 33 * 5, 4 * 33 * 14)));
      throwsExactly(() => m.frameRows(0.5, 14, 5), RangeError, /FeatureMorph\.frameRows: rows must satisfy 0 <= y0 < y1 <= height = 21 \(got 14, 5\)/);
    });
    disposing(ib.featureMorph(A, A, [[seg(3, 4, 30, 6), seg(3, 4, 30, 6)]], { mode: 'relative' }), (m) => {
      assert.ok(sameBytes(m.frame(0.4).data, A.data), 'identity lines');
    });
  });

  test('one translated line pair translates the image; a rotated one rotates it', () => {
    const A = coordImage(64, 48);
    disposing(ib.featureMorph(A, A, [[seg(10, 20, 40, 26), seg(17, 16, 47, 22)]]), (m) => {
      const w = m.warpA(1);  // w(P) = A(P - (7, -4))
      for (let y = 0; y < 44; y++)
        for (let x = 7; x < 64; x++)
          for (let c = 0; c < 4; c++) assert.equal(px(w, x, y, c), px(A, x - 7, y + 4, c));
    });
    const R = coordImage(64, 64), c = [32, 32], th = Math.PI / 6;
    const a1 = [18, 30], a2 = [46, 36];
    for (const mode of ['absolute', 'relative'])
      disposing(ib.featureMorph(R, R, [[[a1, a2], [rot(a1, c, th), rot(a2, c, th)]]], { mode }), (m) => {
        const w = m.warpA(1);
        let n = 0;
        for (let y = 0; y < 64; y++)
          for (let x = 0; x < 64; x++) {
            const [sx, sy] = rot([x, y], c, -th);
            if (sx < 0 || sy < 0 || sx > 63 || sy > 63) continue;
            assert.ok(Math.abs(px(w, x, y, 0) - sx) <= 0.51 && Math.abs(px(w, x, y, 1) - sy) <= 0.51, `${mode} (${x}, ${y})`);
            n++;
          }
        assert.ok(n > 2500);
      });
  });

  test('several lines match a plain-JS Beier-Neely; SIMD and scalar give the same bytes', () => {
    const A = coordImage(80, 60);
    const lines = [[seg(10, 10, 60, 14), seg(14, 16, 64, 8)], [seg(20, 50, 30, 20), seg(18, 52, 34, 24)], [seg(70, 30, 72, 55), seg(66, 28, 74, 50)]];
    for (const o of [{}, { a: 0.5, b: 1.3, p: 0, mode: 'relative' }, { a: 4, b: 1, p: 1 }]) {
      disposing(ib.featureMorph(A, A, lines, o), (m) => {
        const t = 0.6, w = m.warpA(t);
        const mid = lines.map(([[a1, a2], [b1, b2]]) => [[a1[0] + (b1[0] - a1[0]) * t, a1[1] + (b1[1] - a1[1]) * t], [a2[0] + (b2[0] - a2[0]) * t, a2[1] + (b2[1] - a2[1]) * t]]);
        const src = lines.map((l) => l[0]);
        for (let y = 0; y < 60; y += 4)
          for (let x = 0; x < 80; x += 4) {
            let [sx, sy] = beierNeely([x, y], mid, src, { ...o, relative: o.mode === 'relative' });
            sx = Math.min(Math.max(sx, 0), 79);
            sy = Math.min(Math.max(sy, 0), 59);
            assert.ok(Math.abs(px(w, x, y, 0) - sx) <= 0.52 && Math.abs(px(w, x, y, 1) - sy) <= 0.52,
              `${JSON.stringify(o)} (${x}, ${y}): ${px(w, x, y, 0)},${px(w, x, y, 1)} vs ${sx},${sy}`);
          }
      });
    }
    const P = noise(61, 37, 9), Q = noise(61, 37, 10);  // width not a multiple of 4
    for (const b of [2, 1, 0, 1.5]) {
      const fast = ib.featureMorph(P, Q, lines, { b }), plain = ib.featureMorph(P, Q, lines, { b, simd: false });
      for (const t of [0.25, 0.7]) assert.ok(sameBytes(fast.frame(t).data, plain.frame(t).data), `b ${b} t ${t}`);
      fast.dispose();
      plain.dispose();
    }
  });

  test('interpolation: centre, angle and length keep a turning line long', () => {
    const turn = [[seg(10, 20, 30, 20), seg(30, 20, 10, 20)]];
    const [e] = ib.interpolateLines(turn, 0.5);
    assert.ok(Math.hypot(e[1][0] - e[0][0], e[1][1] - e[0][1]) < 1e-12);
    const [r] = ib.interpolateLines(turn, 0.5, { interpolation: 'centerAngleLength' });
    assert.ok(Math.abs(Math.hypot(r[1][0] - r[0][0], r[1][1] - r[0][1]) - 20) < 1e-9);
    const A = coordImage(40, 30);
    disposing(ib.featureMorph(A, A, turn), (m) => assert.ok(sameBytes(m.frame(0.5).data, A.data), 'a vanished line is left out'));
  });
});

describe('mesh warping', () => {
  test('identical grids give the identity; t = 0 / 1 the inputs; a shifted grid translates', () => {
    const A = noise(45, 33, 3), B = noise(45, 33, 4);
    const g = ib.morphGrid(45, 33, 5, 4);
    assert.deepEqual(g.points[6], [11, 32 / 3]);  // (44 / 4, 32 / 3): spans (0, 0) to (44, 32)
    const h = { cols: 5, rows: 4, points: g.points.map(([x, y], i) => (i === 7 || i === 12 ? [x + 3, y + 2] : [x, y])) };
    disposing(ib.meshMorph(A, A, g, g), (m) => assert.ok(sameBytes(m.frame(0.3).data, A.data)));
    disposing(ib.meshMorph(A, B, g, h), (m) => {
      assert.equal(m.cols, 5);
      assert.ok(sameBytes(m.frame(0).data, A.data));
      assert.ok(sameBytes(m.frame(1).data, B.data));
      assert.ok(!sameBytes(m.frame(0.5).data, A.data));
      assert.deepEqual(m.gridAt(0.5).points[7], [g.points[7][0] + 1.5, g.points[7][1] + 1]);
      const all = m.frameAndWarps(0.3);
      assert.ok(sameBytes(all.frame.data, m.frame(0.3).data) && sameBytes(all.warpB.data, m.warpB(0.3).data));
    });
    const C = coordImage(60, 50), r = ib.morphGrid(60, 50, 4, 4);
    const s = { cols: 4, rows: 4, points: new Float64Array(r.points.flatMap(([x, y]) => [x + 6, y + 3])) };
    disposing(ib.meshMorph(C, C, r, s), (m) => {
      const w = m.warpA(1);
      for (let y = 3; y < 50; y++)
        for (let x = 6; x < 60; x++) assert.equal(px(w, x, y, 0), x - 6);
    });
  });

  test('the SIMD and scalar kernels give the same bytes', () => {
    const P = noise(47, 39, 21), Q = noise(47, 39, 22), g = ib.morphGrid(47, 39, 4, 5);
    const h = { cols: 4, rows: 5, points: g.points.map(([x, y], i) => (i === 5 ? [x + 4, y - 3] : i === 10 ? [x - 5, y + 2] : i === 14 ? [30, y] : [x, y])) };
    const fast = ib.meshMorph(P, Q, g, h), plain = ib.meshMorph(P, Q, g, h, { simd: false });
    for (const t of [0.3, 0.9]) assert.ok(sameBytes(fast.frame(t).data, plain.frame(t).data), `t ${t}`);
    fast.dispose();
    plain.dispose();
  });

  test('Fig. 107: a shrinking map averages the covered pixels, a magnifying one interpolates', () => {
    const A = makeImage(16, 6, (x, y, c) => (c === 0 ? x * x : c === 3 ? 255 : 0));
    const from = ib.morphGrid(16, 6, 2, 2);
    const half = { cols: 2, rows: 2, points: [[0, 0], [7.5, 0], [0, 5], [7.5, 5]] };
    disposing(ib.meshMorph(A, A, from, half), (m) => {
      // Pixel 5 covers source [9, 11]: (0.5 * 81 + 100 + 0.5 * 121) / 2 = 100.5 -> 101.
      assert.equal(px(m.warpA(1), 5, 2, 0), 101);
    });
    const twice = { cols: 2, rows: 2, points: [[0, 0], [30, 0], [0, 5], [30, 5]] };
    disposing(ib.meshMorph(A, A, from, twice), (m) => {
      assert.equal(px(m.warpA(1), 5, 2, 0), 7);  // (4 + 9) / 2 = 6.5 -> 7
    });
  });
});

describe('dissolve, sampling, sequences', () => {
  test('crossDissolve is exact; sampleBilinear matches hand-computed taps', () => {
    const a = makeImage(2, 1, (x, y, c) => (c === 3 ? 255 : 10 + 80 * x));
    const b = makeImage(2, 1, (x, y, c) => (c === 3 ? 255 : 210));
    const d = ib.crossDissolve(a, b, 0.25);
    assert.deepEqual(Array.from(d.data), [60, 60, 60, 255, 120, 120, 120, 255]);  // 0.75 * 90 + 52.5 = 120
    const half = ib.crossDissolve(makeImage(1, 1, () => 0), makeImage(1, 1, () => 255), 0.5);
    assert.equal(half.data[0], 128);  // 127.5 rounds up
    const im = makeImage(2, 2, (x, y, c) => (c === 0 ? [[10, 20], [30, 60]][y][x] : 0));
    assert.equal(ib.sampleBilinear(im, 0.25, 0.5)[0], 25);
    assert.equal(ib.sampleBilinear(im, 0.75, 0.25)[0], 26.25);
    assert.equal(ib.sampleBilinear(im, -4, 0.5)[0], 20);  // clamped to the left column
  });

  test('sequenceMorph: frame i of A with frame i of B, lines key-framed', () => {
    const fa = [0, 1, 2, 3, 4].map((i) => noise(24, 20, 10 + i)), fb = [0, 1, 2, 3, 4].map((i) => noise(24, 20, 50 + i));
    const keys = [{ frame: 0, lines: [[seg(2, 2, 20, 2), seg(2, 4, 20, 6)]] }, { frame: 4, lines: [[seg(4, 10, 20, 18), seg(6, 12, 18, 16)]] }];
    assert.deepEqual(ib.linesAtFrame(keys, 1)[0].a, [[2.5, 4], [20, 6]]);
    disposing(ib.sequenceMorph(fa, fb, keys), (s) => {
      assert.equal(s.frames, 5);
      assert.ok(sameBytes(s.frame(0).data, fa[0].data));
      assert.ok(sameBytes(s.frame(4).data, fb[4].data));
      assert.ok(sameBytes(s.frame(2, 0).data, fa[2].data));
      assert.deepEqual(s.linesAt(2)[0].b, [[4, 8], [19, 11]]);
      throwsExactly(() => s.frame(5), RangeError, /SequenceMorph\.frame: i must be in \[0, 4\] \(got 5\)/);
    });
  });
});

describe('bad input', () => {
  const A = coordImage(20, 10), B = coordImage(21, 10);
  const ok = [[seg(1, 1, 10, 1), seg(2, 2, 12, 2)]];
  test('images', () => {
    throwsExactly(() => ib.featureMorph(A, B, ok), RangeError, /featureMorph: imageB is 21 x 10 but imageA is 20 x 10: the images must have the same size/);
    throwsExactly(() => ib.meshMorph(A, B, ib.morphGrid(20, 10, 2, 2), ib.morphGrid(20, 10, 2, 2)), RangeError, /meshMorph: imageB is 21 x 10/);
    const empty = { width: 0, height: 0, data: new Uint8ClampedArray(0) };
    throwsExactly(() => ib.featureMorph(empty, empty, ok), RangeError, /featureMorph: imageA must not be empty \(got 0 x 0\)/);
    throwsExactly(() => ib.featureMorph({ width: 20, height: 10, data: new Uint8ClampedArray(5) }, A, ok), RangeError, /imageA\.data must hold 4 \* width \* height = 800 bytes \(got 5\)/);
    throwsExactly(() => ib.featureMorph({ width: 20, height: 10, data: [1, 2] }, A, ok), TypeError, /imageA\.data must be a Uint8ClampedArray or Uint8Array/);
    throwsExactly(() => ib.featureMorph(null, A, ok), TypeError, /featureMorph: imageA must be an image/);
  });
  test('lines, options, grids, disposed objects', () => {
    throwsExactly(() => ib.featureMorph(A, A, [[seg(1, 1, 10, 1), seg(3, 3, 3, 3)]]), RangeError, /featureMorph: lines\[0\]\.b has zero length/);
    throwsExactly(() => ib.featureMorph(A, A, []), RangeError, /lines needs at least 1 line pair/);
    throwsExactly(() => ib.featureMorph(A, A, [[seg(1, 1, 10, 1)]]), TypeError, /lines\[0\] must be a pair/);
    throwsExactly(() => ib.featureMorph(A, A, [[seg(1, NaN, 10, 1), seg(1, 1, 10, 1)]]), RangeError, /lines\[0\]\.a\[0\]\[1\] must be finite/);
    throwsExactly(() => ib.featureMorph(A, A, ok, { weight: 1 }), TypeError, /unknown option 'weight'/);
    throwsExactly(() => ib.featureMorph(A, A, ok, { mode: 'far' }), RangeError, /options\.mode must be one of 'absolute', 'relative'/);
    throwsExactly(() => ib.featureMorph(A, A, ok, { a: 0 }), RangeError, /options\.a must be a finite number > 0 \(got 0\)/);
    const g3 = ib.morphGrid(20, 10, 3, 3), g4 = ib.morphGrid(20, 10, 4, 3);
    throwsExactly(() => ib.meshMorph(A, A, g3, g4), RangeError, /meshMorph: gridB must have the topology of gridA \(3 x 3 points\), got 4 x 3/);
    const fold = { cols: 3, rows: 3, points: g3.points.map(([x, y], i) => (i === 4 ? [-1, y] : [x, y])) };
    throwsExactly(() => ib.meshMorph(A, A, fold, g3), RangeError, /gridA row 1 must have strictly increasing x/);
    throwsExactly(() => ib.morphGrid(20, 10, 1, 3), RangeError, /morphGrid|regularGrid: cols and rows must be >= 2/);
    const m = ib.featureMorph(A, A, ok);
    throwsExactly(() => m.frame(NaN), RangeError, /FeatureMorph\.frame: t must be finite/);
    throwsExactly(() => m.frame(0.5, new Uint8ClampedArray(3)), RangeError, /out holds 3 bytes, needs 4 \* width \* height = 800/);
    throwsExactly(() => m.setLines([[seg(0, 0, 0, 0), seg(1, 1, 2, 2)]]), RangeError, /FeatureMorph\.setLines: lines\[0\]\.a has zero length/);
    m.dispose();
    throwsExactly(() => m.frame(0.5), Error, /FeatureMorph\.frame: this FeatureMorph has been disposed/);
    throwsExactly(() => ib.sequenceMorph([A], [A, A], [{ frame: 0, lines: ok }]), RangeError, /framesB must have as many images as framesA \(1\), got 2/);
    throwsExactly(() => ib.sequenceMorph([A], [A], [{ frame: 2, lines: ok }, { frame: 1, lines: ok }]), RangeError, /keys\[1\]\.frame must be greater than keys\[0\]\.frame/);
  });
});
