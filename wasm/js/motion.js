// SPDX-License-Identifier: MIT
// Motion along a path (inbetween/motion.hpp, the path half of css.hpp): a curve, its
// arc-length table and an ease; Web Animations keyframes out. A Motion owns copies of the
// curve and the ease it was made from: both may be disposed afterwards.
import { Owned, handleOf } from './owned.js';
import { Curve } from './curves.js';
import { Ease, easeHandle } from './easing.js';
import { choice, finite, instanceHandle, integer, numbers, options, output } from './args.js';
import { batchWithBuffers } from './heap.js';

const MODES = ['offset-path', 'transform'];

const curveHandle = (fn, name, curve) => instanceHandle(fn, name, curve, Curve);

// Pixels for a transform: 4 decimals, no "-0", no exponent for ordinary sizes.
function px(v) {
  const r = Math.round(v * 1e4) / 1e4;
  return `${r === 0 ? 0 : r}px`;
}

function translate(p, dim) {
  if (dim === 1) return `translateX(${px(p[0])})`;
  if (dim === 2) return `translate(${px(p[0])}, ${px(p[1])})`;
  return `translate3d(${px(p[0])}, ${px(p[1])}, ${px(p[2])})`;
}

// One keyframe object per sample: beyond this the keyframes list is the cost, not the curve.
const MAX_KEYFRAME_SAMPLES = 100000;

export class Motion extends Owned {
  /** @internal Motions come from ib.motion(curve, ease). */
  constructor(handle) {
    super(handle);
    this.dim = handle.dim();
    this.degree = handle.degree();
    this.length = handle.length();
    this.easeName = handle.easeName();
    Object.freeze(this);
  }

  position(t) {
    const fn = 'Motion.position';
    return handleOf(this, fn).position(finite(fn, 't', t));
  }

  velocity(t) {
    const fn = 'Motion.velocity';
    return handleOf(this, fn).velocity(finite(fn, 't', t));
  }

  speed(t) {
    const fn = 'Motion.speed';
    return handleOf(this, fn).speed(finite(fn, 't', t));
  }

  acceleration(t) {
    const fn = 'Motion.acceleration';
    return handleOf(this, fn).acceleration(finite(fn, 't', t));
  }

  distance(t) {
    const fn = 'Motion.distance';
    return handleOf(this, fn).distance(finite(fn, 't', t));
  }

  parameter(t) {
    const fn = 'Motion.parameter';
    return handleOf(this, fn).parameter(finite(fn, 't', t));
  }

  sample(ts, out) {
    const fn = 'Motion.sample';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['ts', ts]], out, null, null, ([t0], o) => {
      const t = numbers(fn, 'ts', t0);
      return h.positions(t, output(fn, o, t.length * this.dim));
    });
  }

  toKeyframes(opts) {
    const fn = 'Motion.toKeyframes';
    const h = handleOf(this, fn);
    const o = options(fn, opts, { mode: 'offset-path', samples: 61, tolerance: 1e-3 });
    const mode = MODES[choice(fn, 'options.mode', o.mode, MODES)];
    if (mode === 'offset-path') {
      const tolerance = finite(fn, 'options.tolerance', o.tolerance);
      if (this.dim !== 2 || this.degree > 3)
        throw new RangeError(`${fn}: mode 'offset-path' needs a 2D curve of degree <= 3 (got dim ${this.dim}, degree ${this.degree}); use mode 'transform'`);
      const offsetPath = `path("${h.path(8)}")`;
      const { css } = h.easing(tolerance);
      return {
        keyframes: [{ offsetPath, offsetDistance: '0%' }, { offsetPath, offsetDistance: '100%' }],
        options: { easing: css },
      };
    }
    const n = integer(fn, 'options.samples', o.samples, 2);
    if (n > MAX_KEYFRAME_SAMPLES)
      throw new RangeError(`${fn}: options.samples must be <= ${MAX_KEYFRAME_SAMPLES} (got ${n})`);
    const ts = new Float64Array(n);
    for (let i = 0; i < n; i++) ts[i] = i / (n - 1);
    ts[n - 1] = 1;
    const flat = h.positions(ts, undefined);
    const d = this.dim;
    const keyframes = [];
    for (let i = 0; i < n; i++)
      keyframes.push({ offset: ts[i], transform: translate(flat.subarray(i * d, i * d + d), d) });
    return { keyframes, options: { easing: 'linear' } };
  }
}

export function motionApi(m) {
  return {
    motion(curve, ease, opts) {
      const fn = 'motion';
      const c = curveHandle(fn, 'curve', curve);
      const o = options(fn, opts, { tolerance: 1e-10 });
      const tolerance = finite(fn, 'options.tolerance', o.tolerance);
      if (ease === undefined) {  // constant speed
        const linear = m.penner('linear');
        try {
          return new Motion(m.motion(c, linear, tolerance));
        } finally {
          linear.delete();
        }
      }
      return new Motion(m.motion(c, easeHandle(fn, 'ease', ease), tolerance));
    },

    impliedDistanceTime(curve) {
      const fn = 'impliedDistanceTime';
      return new Ease(m.impliedDistanceTime(curveHandle(fn, 'curve', curve)));
    },

    svgPath(curve, opts) {
      const fn = 'svgPath';
      const c = curveHandle(fn, 'curve', curve);
      const o = options(fn, opts, { digits: 8 });
      return m.svgPath(c, integer(fn, 'options.digits', o.digits));
    },
  };
}
