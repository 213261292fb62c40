// SPDX-License-Identifier: MIT
// Smoothing sampled data (inbetween/smoothing.hpp): linear averaging (EQ 59), cubic estimates
// with parabolic ends (EQ 60-62, Figs. 64-68) and convolution of the data's step function with
// a box, tent or Gaussian kernel (EQ 63, Figs. 69-72), plus the kernels, the per-sample step
// weights and the step edges for plots. Data in: 2D / 3D points like every module (args.js),
// or a 1D signal as a flat number array / Float64Array with { dim: 1 }. Data out: an
// interleaved Float64Array of the same layout, a fresh copy or written into `options.out`.
// Types, shapes and option names are checked here; value rules (counts, width > 0, times
// increasing) are the core's and arrive as RangeErrors with its messages.
import { boolean, choiceName, describe, finite, integer, isFlatNumbers, numbers, options, output, toPoints } from './args.js';

const ENDS = ['parabolic', 'fixed'];             // the bindings take these names
const KERNELS = ['box', 'tent', 'gaussian'];
const EDGES = ['clamp', 'reflect', 'shrink'];
const NONE = new Float64Array(0);

/** { flat, dim, count } for 1D signals (dim: 1, flat numbers) and 2D / 3D points. */
function data(fn, points, dim) {
  if (dim === 1) {
    if (!isFlatNumbers(points) && !(Array.isArray(points) && points.length === 0))
      throw new TypeError(`${fn}: a 1D signal (dim: 1) must be a flat array of numbers or a Float64Array (got ${describe(points)})`);
    const flat = numbers(fn, 'points', points);
    for (let i = 0; i < flat.length; i++)
      if (!Number.isFinite(flat[i])) throw new RangeError(`${fn}: points[${i}] must be finite (got ${flat[i]})`);
    return { flat, dim: 1, count: flat.length };
  }
  if (dim === undefined && isFlatNumbers(points))
    throw new TypeError(`${fn}: points is a flat array of numbers: pass options.dim (1 for a signal, 2 or 3 for points)`);
  if (dim !== undefined && typeof dim !== 'number')
    throw new TypeError(`${fn}: options.dim must be 1, 2 or 3 (got ${describe(dim)})`);
  if (dim !== undefined && dim !== 2 && dim !== 3)
    throw new RangeError(`${fn}: options.dim must be 1, 2 or 3 (got ${dim})`);
  return toPoints(fn, 'points', points, dim);
}

function timesOf(fn, times) {
  return times === undefined ? NONE : numbers(fn, 'options.times', times);
}

function periodOf(fn, o) {
  if (o.period === undefined) return 0;
  if (!o.closed) throw new TypeError(`${fn}: options.period applies to closed data only (closed is false)`);
  if (o.times === undefined) throw new TypeError(`${fn}: options.period applies with options.times only (uniform closed data has period n)`);
  return finite(fn, 'options.period', o.period);
}

// An option that only makes sense for open data.
function openOnly(fn, opts, key, closed) {
  if (closed && opts?.[key] !== undefined)
    throw new TypeError(`${fn}: options.${key} applies to open data only (closed is true)`);
}

function convolution(fn, o) {
  const closed = boolean(fn, 'options.closed', o.closed);
  return {
    kernel: choiceName(fn, 'options.kernel', o.kernel, KERNELS),
    width: finite(fn, 'options.width', o.width),
    times: timesOf(fn, o.times),
    edges: choiceName(fn, 'options.edges', o.edges, EDGES),
    closed,
    period: periodOf(fn, o),
  };
}

const CONV_DEFAULTS = { kernel: 'gaussian', width: 3, times: undefined, edges: 'clamp', closed: false, period: undefined };


export function smoothingApi(m) {
  return {
    smoothLinear(points, opts, out) {
      const fn = 'smoothLinear';
      const o = options(fn, opts, { iterations: 1, closed: false, dim: undefined });
      const d = data(fn, points, o.dim);
      return m.smoothLinear(d.flat, d.dim, integer(fn, 'options.iterations', o.iterations, 0),
        boolean(fn, 'options.closed', o.closed), output(fn, out, d.flat.length));
    },

    smoothCubic(points, opts, out) {
      const fn = 'smoothCubic';
      const o = options(fn, opts, { ends: 'parabolic', iterations: 1, closed: false, times: undefined, period: undefined, dim: undefined });
      const d = data(fn, points, o.dim);
      const closed = boolean(fn, 'options.closed', o.closed);
      openOnly(fn, opts, 'ends', closed);
      return m.smoothCubic(d.flat, d.dim, choiceName(fn, 'options.ends', o.ends, ENDS),
        integer(fn, 'options.iterations', o.iterations, 0), closed, timesOf(fn, o.times), periodOf(fn, o),
        output(fn, out, d.flat.length));
    },

    smoothConvolve(points, opts, out) {
      const fn = 'smoothConvolve';
      const o = options(fn, opts, { ...CONV_DEFAULTS, dim: undefined });
      const d = data(fn, points, o.dim);
      const c = convolution(fn, o);
      openOnly(fn, opts, 'edges', c.closed);
      return m.smoothConvolve(d.flat, d.dim, c.kernel, c.width, c.times, c.edges, c.closed, c.period,
        output(fn, out, d.flat.length));
    },

    smoothingKernel(kernel, width, opts) {
      const fn = 'smoothingKernel';
      const o = options(fn, opts, { samples: 101, at: undefined, integral: false });
      const k = choiceName(fn, 'kernel', kernel, KERNELS);
      const w = finite(fn, 'width', width);
      let x;
      if (o.at !== undefined) {
        if (opts.samples !== undefined) throw new TypeError(`${fn}: pass options.samples or options.at, not both`);
        x = Float64Array.from(numbers(fn, 'options.at', o.at));
      } else {
        const n = integer(fn, 'options.samples', o.samples, 2);
        if (n > 1e7) throw new RangeError(`${fn}: options.samples must be <= 10000000 (got ${n})`);
        x = new Float64Array(n);
        for (let i = 0; i < n; i++) x[i] = -w + (2 * w * i) / (n - 1);
      }
      const y = m.smoothingKernel(k, w, x, boolean(fn, 'options.integral', o.integral));
      return { x, y };
    },

    smoothingWeights(count, index, opts) {
      const fn = 'smoothingWeights';
      const o = options(fn, opts, CONV_DEFAULTS);
      const n = integer(fn, 'count', count, 0);
      const i = integer(fn, 'index', index, 0);
      const c = convolution(fn, o);
      openOnly(fn, opts, 'edges', c.closed);
      return m.smoothingWeights(n, i, c.kernel, c.width, c.times, c.edges, c.closed, c.period);
    },

    smoothingSteps(count, opts) {
      const fn = 'smoothingSteps';
      const o = options(fn, opts, { times: undefined, closed: false, period: undefined });
      const n = integer(fn, 'count', count, 0);
      const closed = boolean(fn, 'options.closed', o.closed);
      return m.smoothingSteps(n, timesOf(fn, o.times), closed, periodOf(fn, o));
    },
  };
}
