// SPDX-License-Identifier: MIT
// Smoothing through the package: EQ 59 by hand, the cubic estimate reproducing cubic data,
// Fig. 72's tent weights, the truncated Gaussian's weights against the test's own quadrature,
// kernels normalized, straight lines and constants kept, closed data without a seam, the 1D /
// 2D / 3D input forms, and bad input.
import assert from 'node:assert/strict';
import { describe, test } from 'node:test';
import { ib, checkNoLeaks, close } from './helpers.mjs';

checkNoLeaks();

function throwsExactly(f, cls, pattern) {
  assert.throws(f, (e) => {
    assert.equal(e.constructor, cls, `expected ${cls.name}, got ${e.constructor.name}: ${e.message}`);
    assert.match(e.message, pattern);
    return true;
  });
}

// Composite Simpson on [a, b] (the test's own integration, no library code).
function simpson(f, a, b, n = 2000) {
  if (!(b > a)) return 0;
  const h = (b - a) / n;
  let s = f(a) + f(b);
  for (let i = 1; i < n; i++) s += (i % 2 ? 4 : 2) * f(a + i * h);
  return (s * h) / 3;
}

const impulse = (n, at) => Array.from({ length: n }, (_, i) => (i === at ? 1 : 0));

describe('smoothing', () => {
  test('smoothLinear: EQ 59 by hand, iterated, in 1D, 2D and 3D forms', () => {
    close(ib.smoothLinear([0, 0, 4, 0, 0], { dim: 1 }), [0, 1, 2, 1, 0], 1e-15, 'once');
    close(ib.smoothLinear(new Float64Array([0, 0, 4, 0, 0]), { dim: 1, iterations: 2 }), [0, 1, 1.5, 1, 0], 1e-15, 'twice');
    const pts = [[0, 0, 1], [2, 4, 0], [4, 0, 2], [6, 4, 0], [8, 0, 1]];
    const s3 = ib.smoothLinear(pts);
    assert.ok(s3 instanceof Float64Array);
    assert.equal(s3.length, 15);
    close(s3.subarray(3, 6), [2, 2, 0.75], 1e-15, 'P1');  // (P0 + 2 P1 + P2) / 4
    close(ib.smoothLinear(pts.flat(), { dim: 3 }), s3, 0, 'flat = nested');
    // each coordinate is smoothed on its own: 2D x,y equal to two 1D signals
    const s2 = ib.smoothLinear(pts.map((p) => [p[0], p[1]]), { iterations: 3 });
    const sy = ib.smoothLinear(pts.map((p) => p[1]), { dim: 1, iterations: 3 });
    close(s2.filter((_, i) => i % 2 === 1), sy, 1e-15, 'y alone');
    // closed: the first point averages with the last
    const c = ib.smoothLinear([[0, 0], [4, 0], [4, 4], [0, 4]], { closed: true });
    close(c.subarray(0, 2), [(0 + 0 + 4) / 4, (4 + 0 + 0) / 4], 1e-15, 'closed P0');
  });

  test('smoothCubic: the EQ 60-62 estimate, cubic data reproduced at interior points, parabolic ends', () => {
    // impulse: 1/2 at the point, (2/3)/2 and (-1/6)/2 at the neighbours
    close(ib.smoothCubic(impulse(9, 4), { dim: 1 }), [0, 0, -1 / 12, 1 / 3, 1 / 2, 1 / 3, -1 / 12, 0, 0], 1e-15, 'impulse');
    const cubic = (t) => 0.5 * t ** 3 - t ** 2 + 2 * t - 1;
    const times = [0, 0.4, 1.5, 1.9, 3, 3.2, 4.5, 5.1, 6, 7.5, 8];
    for (const ts of [undefined, times]) {
      const t = ts ?? times.map((_, i) => i);
      const y = t.map(cubic);
      const s = ib.smoothCubic(y, { dim: 1, ...(ts && { times: ts }) });
      for (let i = 2; i < t.length - 2; i++) close(s[i], y[i], 1e-9, `interior ${i}`);
      assert.ok(Math.abs(s[1] - y[1]) > 1e-6, 'the parabolic estimate does not follow a cubic');
      // a parabola is reproduced everywhere with parabolic ends
      const q = t.map((v) => 2 * v * v - v + 3);
      close(ib.smoothCubic(q, { dim: 1, ...(ts && { times: ts }), iterations: 3 }), q, 1e-9, 'parabola');
    }
    // fixed ends keep the end points, parabolic ends move them
    const noisy = [[0, 0], [1, 0.8], [2, -0.3], [3, 0.6], [4, -0.5], [5, 0.2]];
    const f = ib.smoothCubic(noisy, { ends: 'fixed' });
    close([f[0], f[1], f[10], f[11]], [0, 0, 5, 0.2], 0, 'fixed ends');
    const p = ib.smoothCubic(noisy);
    close(p.subarray(0, 2), [0, (0 + 3 * 0.8 - 3 * -0.3 + 0.6) / 2], 1e-14, 'parabolic end (Fig. 68a)');
  });

  test('convolution: Fig. 72 tent weights, box, Gaussian against quadrature', () => {
    const w = ib.smoothingWeights(9, 4, { kernel: 'tent', width: 1 });
    assert.ok(w.indices instanceof Int32Array);
    assert.deepEqual(Array.from(w.indices), [3, 4, 5]);
    close(w.weights, [1 / 8, 3 / 4, 1 / 8], 1e-15, 'tent');
    close(ib.smoothConvolve([0, 0, 8, 16, 40, 0, 0], { dim: 1, kernel: 'tent', width: 1 })[3], 1 + 12 + 5, 1e-12, 'V');
    close(ib.smoothingWeights(9, 4, { kernel: 'box', width: 1.5 }).weights, [1 / 3, 1 / 3, 1 / 3], 1e-15, 'box');
    // Gaussian: sigma = width / 3, truncated at +-width; weight of offset k is the area over [k - 1/2, k + 1/2]
    for (const width of [1, 2.5, 6]) {
      const sigma = width / 3;
      const g = (u) => Math.exp(-(u * u) / (2 * sigma * sigma));
      const total = simpson(g, -width, width);
      const n = 31, at = 15;
      const r = ib.smoothingWeights(n, at, { kernel: 'gaussian', width });
      const dense = new Float64Array(n);
      r.indices.forEach((j, q) => { dense[j] = r.weights[q]; });
      const ref = Array.from({ length: n }, (_, j) => {
        const k = j - at;
        return simpson(g, Math.max(-width, k - 0.5), Math.min(width, k + 0.5)) / total;
      });
      close(dense, ref, 1e-10, `gaussian ${width}`);
      // and the kernel samples against the closed form of Fig. 71d (renormalized)
      const ks = ib.smoothingKernel('gaussian', width, { samples: 7 });
      close(ks.y, Array.from(ks.x, (u) => g(u) / total), 1e-10, 'g(u)');
    }
  });

  test('kernels integrate to 1; weights sum to 1; constants and straight lines kept', () => {
    for (const kernel of ['box', 'tent', 'gaussian'])
      for (const width of [0.5, 2, 7]) {
        const { x, y } = ib.smoothingKernel(kernel, width, { samples: 4001 });
        close(x[0], -width, 0, 'from');
        close(x[4000], width, 1e-12, 'to');
        let trap = 0;
        for (let i = 1; i < x.length; i++) trap += ((x[i] - x[i - 1]) * (y[i] + y[i - 1])) / 2;
        close(trap, 1, kernel === 'box' ? 1e-3 : 1e-6, `${kernel} ${width} mass`);
        const G = ib.smoothingKernel(kernel, width, { at: [-width, 0, width, 2 * width], integral: true });
        close(G.y, [0, 0.5, 1, 1], 1e-15, 'G');
      }
    const times = [0, 0.3, 1, 2.2, 2.5, 4, 4.1, 5, 7, 7.7];
    const a = [1, 2], b = [-3, 4];
    const line = times.map((t) => [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
    const constant = times.map(() => [2.5, -7]);
    for (const kernel of ['box', 'tent', 'gaussian'])
      for (const closed of [false, true])
        for (const edges of closed ? [undefined] : ['clamp', 'reflect', 'shrink'])
          for (const withTimes of [false, true]) {
            const opts = { kernel, width: 2.2, closed, ...(edges && { edges }), ...(withTimes && { times }) };
            const c = ib.smoothConvolve(constant, opts);
            for (let i = 0; i < c.length; i += 2) close([c[i], c[i + 1]], [2.5, -7], 1e-12, 'constant');
            const s = ib.smoothConvolve(line, opts);
            for (let i = 0; i < s.length; i += 2) {
              // distance from the line through a and b
              const d = ((s[i] - a[0]) * (b[1] - a[1]) - (s[i + 1] - a[1]) * (b[0] - a[0])) / Math.hypot(b[0] - a[0], b[1] - a[1]);
              assert.ok(Math.abs(d) < 1e-12, `off the line by ${d}`);
            }
            const w = ib.smoothingWeights(times.length, 0, opts);
            close(w.weights.reduce((p, q) => p + q, 0), 1, 1e-14, 'weights sum');
          }
    // the steps of non-uniform samples: midpoints, half a spacing beyond the ends
    close(ib.smoothingSteps(4, { times: [0, 1, 3, 4] }), [-0.5, 0.5, 2, 3.5, 4.5], 0, 'steps');
    close(ib.smoothingSteps(3), [-0.5, 0.5, 1.5, 2.5], 0, 'uniform steps');
  });

  test('closed curves stay closed: no seam, a shifted start shifts the result', () => {
    const pts = [[0, 0], [3, 1], [5, 4], [4, 7], [1, 8], [-2, 6], [-3, 3], [-1, 1]];
    const shift = (p, by) => p.map((_, i) => p[(i + by) % p.length]);
    for (const [name, f] of [
      ['linear', (p) => ib.smoothLinear(p, { closed: true, iterations: 4 })],
      ['cubic', (p) => ib.smoothCubic(p, { closed: true, iterations: 2 })],
      ['gaussian', (p) => ib.smoothConvolve(p, { closed: true, width: 5 })],
      ['wide tent', (p) => ib.smoothConvolve(p, { closed: true, kernel: 'tent', width: 20 })],
    ]) {
      const base = f(pts);
      const moved = f(shift(pts, 3));
      for (let i = 0; i < pts.length; i++)
        close(moved.subarray(2 * i, 2 * i + 2), base.subarray(2 * ((i + 3) % 8), 2 * ((i + 3) % 8) + 2), 1e-12, `${name} ${i}`);
    }
  });

  test('out (the last argument): the result written into the caller\'s array (even the input itself)', () => {
    const sig = Float64Array.from({ length: 50 }, (_, i) => Math.sin(i / 3) + (i % 7) / 10);
    for (const [name, f] of [
      ['linear', (o, out) => ib.smoothLinear(sig, { dim: 1, iterations: 2, ...o }, out)],
      ['cubic', (o, out) => ib.smoothCubic(sig, { dim: 1, ...o }, out)],
      ['convolve', (o, out) => ib.smoothConvolve(sig, { dim: 1, width: 2.5, ...o }, out)],
    ]) {
      const fresh = f({});
      const out = new Float64Array(60).fill(-1);
      assert.equal(f({}, out), out, `${name} returns out`);
      close(out.subarray(0, 50), fresh, 0, `${name} same numbers`);
      assert.equal(out[55], -1, `${name} leaves the rest`);
      // A Float32Array out: the same doubles rounded to float (TypedArray.set rounds to nearest).
      const out32 = new Float32Array(50);
      assert.equal(f({}, out32), out32);
      assert.deepEqual(Array.from(out32), Array.from(fresh, Math.fround), `${name} into a Float32Array`);
      throwsExactly(() => f({}, new Float64Array(49)), RangeError, /out holds 49 numbers, needs 50/);
      throwsExactly(() => f({}, []), TypeError, /out must be a Float64Array or a Float32Array/);
      throwsExactly(() => f({ out }), TypeError, /^smooth\w+: out is not an option: pass it as the last argument$/);
    }
    const inPlace = Float64Array.from(sig);
    ib.smoothConvolve(inPlace, { dim: 1, width: 2.5 }, inPlace);
    close(inPlace, ib.smoothConvolve(sig, { dim: 1, width: 2.5 }), 0, 'in place');
  });

  test('inputs are not modified', () => {
    const pts = [[0, 0], [1, 2], [2, -1], [3, 3], [4, 0]];
    const copy = JSON.stringify(pts);
    const flat = new Float64Array(pts.flat());
    const times = new Float64Array([0, 1, 2.5, 3, 4]);
    ib.smoothCubic(pts, { times });
    ib.smoothConvolve(flat, { dim: 2, times });
    ib.smoothLinear(flat, { dim: 2 });
    assert.equal(JSON.stringify(pts), copy);
    assert.deepEqual(Array.from(flat), pts.flat());
    assert.deepEqual(Array.from(times), [0, 1, 2.5, 3, 4]);
  });

  test('bad input: counts, width, times, options, shapes', () => {
    throwsExactly(() => ib.smoothLinear([1, 2], { dim: 1 }), RangeError, /^smoothLinear: points needs at least 3 points \(got 2\)$/);
    throwsExactly(() => ib.smoothCubic([[0, 0], [1, 1], [2, 0], [3, 1]]), RangeError, /smoothCubic: points needs at least 5 points \(got 4\)/);
    throwsExactly(() => ib.smoothConvolve([5], { dim: 1 }), RangeError, /smoothConvolve: points needs at least 2 points \(got 1\)/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, width: 0 }), RangeError, /smoothConvolve: width must be a finite number > 0 \(got 0\)/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, width: -2 }), RangeError, /width must be a finite number > 0 \(got -2\)/);
    throwsExactly(() => ib.smoothingKernel('tent', 0), RangeError, /width must be a finite number > 0/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, times: [0, 2, 1] }), RangeError, /times must be strictly increasing \(times\[2\] = 1 after 2\)/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, times: [0, 2] }), RangeError, /times has 2 entries, expected one per point \(3\)/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, kernel: 'triangle' }), RangeError, /options.kernel must be one of 'box', 'tent', 'gaussian'/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, widht: 2 }), TypeError, /unknown option 'widht'/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, closed: true, edges: 'reflect' }), TypeError, /options.edges applies to open data only/);
    throwsExactly(() => ib.smoothCubic(impulse(6, 2), { dim: 1, closed: true, ends: 'fixed' }), TypeError, /options.ends applies to open data only/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, period: 4 }), TypeError, /options.period applies to closed data only/);
    throwsExactly(() => ib.smoothConvolve([1, 2, 3], { dim: 1, closed: true, times: [0, 1, 2], period: 1 }), RangeError, /period must exceed times\[last\] - times\[0\] = 2 \(got 1\)/);
    throwsExactly(() => ib.smoothLinear([1, 2, 3]), TypeError, /pass options.dim \(1 for a signal, 2 or 3 for points\)/);
    throwsExactly(() => ib.smoothLinear([1, 2, 3], { dim: 4 }), RangeError, /options.dim must be 1, 2 or 3 \(got 4\)/);
    throwsExactly(() => ib.smoothLinear([[0, 0], [1, 1]], { dim: 1 }), TypeError, /a 1D signal \(dim: 1\) must be a flat array/);
    throwsExactly(() => ib.smoothLinear([1, NaN, 3], { dim: 1 }), RangeError, /points\[1\] must be finite \(got NaN\)/);
    throwsExactly(() => ib.smoothLinear([[0, 0], [1, 1], [2, Infinity]]), RangeError, /points\[2\]\[1\] must be finite/);
    throwsExactly(() => ib.smoothLinear([1, 2, 3], { dim: 1, iterations: 1.5 }), RangeError, /options.iterations must be an integer/);
    throwsExactly(() => ib.smoothLinear([1, 2, 3], { dim: 1, iterations: 1e6 }), RangeError, /iterations must be an integer in \[0, 100000\] \(got 1000000\)/);
    throwsExactly(() => ib.smoothingWeights(5, 5, { kernel: 'box' }), RangeError, /index must be < count = 5 \(got 5\)/);
    throwsExactly(() => ib.smoothingKernel('box', 1, { samples: 1 }), RangeError, /options.samples must be >= 2/);
    // the module still works after errors
    close(ib.smoothLinear([0, 0, 4, 0, 0], { dim: 1 }), [0, 1, 2, 1, 0], 1e-15, 'after errors');
  });
});
