// SPDX-License-Identifier: MIT
// Speed control (inbetween/easing.hpp, the ease half of css.hpp): the distance-time
// factories and the Ease wrapper around the Embind handle. Arguments are checked and
// converted here; the value rules (0 <= k1 <= k2 <= 1, t in [0, 1], keys increasing) are the
// core's, whose errors arrive as RangeErrors naming the argument.
import { Owned, handleOf } from './owned.js';
import { batchWithBuffers } from './heap.js';
import { boolean, choiceName, describe, finite, instanceHandle, integer, numbers, options, output } from './args.js';

const JUMPS = ['start', 'end', 'none', 'both'];  // index = the binding's StepJump code
const INTERPOLATIONS = ['linear', 'spline'];
const NORMALIZE = ['none', 'scale', 'adjustEnd'];

export class Ease extends Owned {
  /** @internal Eases come from the factories (ib.easeSine(), ib.penner(name), ...). */
  constructor(handle, normalization) {
    super(handle);
    this.name = handle.name();
    if (normalization !== undefined) this.normalization = Object.freeze(normalization);
    if (new.target === Ease) Object.freeze(this);  // subclasses (Spring) add fields, then freeze
  }

  at(t) {
    const fn = 'Ease.at';
    return handleOf(this, fn).at(finite(fn, 't', t));
  }

  velocity(t) {
    const fn = 'Ease.velocity';
    return handleOf(this, fn).velocity(finite(fn, 't', t));
  }

  acceleration(t) {
    const fn = 'Ease.acceleration';
    return handleOf(this, fn).acceleration(finite(fn, 't', t));
  }

  sample(ts, out) {
    const fn = 'Ease.sample';
    const h = handleOf(this, fn);
    return batchWithBuffers(h, fn, [['ts', ts]], out, ([n]) => n,
      ([a], [n], b) => h.sampleHeap(a, n, b),
      ([t0], o) => {
        const t = numbers(fn, 'ts', t0);
        return h.sample(t, output(fn, o, t.length));
      });
  }

  discontinuities() {
    return handleOf(this, 'Ease.discontinuities').discontinuities();
  }

  toCssLinear(opts) {
    const fn = 'Ease.toCssLinear';
    const h = handleOf(this, fn);
    const o = options(fn, opts, { tolerance: 1e-3 });
    return h.toCssLinear(finite(fn, 'options.tolerance', o.tolerance));
  }

  toCssCubicBezier() {
    return handleOf(this, 'Ease.toCssCubicBezier').toCssCubicBezier();
  }
}

/** @internal The Embind handle of an Ease argument (TypeError if it is not one). */
export function easeHandle(fn, name, ease) {
  return instanceHandle(fn, name, ease, Ease);
}

// Keys as [{ t, <field> }] or [[t, <field>]]: columns of numbers (types checked here, values
// by the core).
function keyColumns(fn, keys, field, extra) {
  if (!Array.isArray(keys))
    throw new TypeError(`${fn}: keys must be an array of { t, ${field} } objects or [t, ${field}] pairs (got ${describe(keys)})`);
  const n = keys.length;
  const t = new Float64Array(n), v = new Float64Array(n), x = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    const k = keys[i];
    let kt, kv, kx;
    if (Array.isArray(k)) {
      if (k.length < 2 || k.length > (extra ? 3 : 2))
        throw new RangeError(`${fn}: keys[${i}] has ${k.length} entries, expected [t, ${field}${extra ? `, ${extra}?` : ''}]`);
      [kt, kv, kx] = k;
    } else if (k !== null && typeof k === 'object') {
      for (const key of Object.keys(k))
        if (key !== 't' && key !== field && key !== extra)
          throw new TypeError(`${fn}: keys[${i}] has an unknown property '${key}' (known: t, ${field}${extra ? `, ${extra}` : ''})`);
      ({ t: kt, [field]: kv } = k);
      if (extra) kx = k[extra];
    } else {
      throw new TypeError(`${fn}: keys[${i}] must be a { t, ${field} } object or a [t, ${field}] pair (got ${describe(k)})`);
    }
    t[i] = finite(fn, `keys[${i}].t`, kt);
    v[i] = finite(fn, `keys[${i}].${field}`, kv);
    if (extra && kx !== undefined) x[i] = boolean(fn, `keys[${i}].${extra}`, kx) ? 1 : 0;
  }
  return { t, v, x };
}

export function easingApi(m) {
  const make = (handle, normalization) => new Ease(handle, normalization);

  return {
    easeSine() {
      return make(m.easeSine());
    },

    easeSineConstant(opts) {
      const fn = 'easeSineConstant';
      const o = options(fn, opts, { k1: 0.25, k2: 0.75 });
      return make(m.easeSineConstant(finite(fn, 'options.k1', o.k1), finite(fn, 'options.k2', o.k2)));
    },

    easeConstantAcceleration(opts) {
      const fn = 'easeConstantAcceleration';
      const o = options(fn, opts, { t1: 0.25, t2: 0.75 });
      return make(m.easeConstantAcceleration(finite(fn, 'options.t1', o.t1), finite(fn, 'options.t2', o.t2)));
    },

    cubicBezierEase(x1, y1, x2, y2) {
      const fn = 'cubicBezierEase';
      return make(m.cubicBezierEase(finite(fn, 'x1', x1), finite(fn, 'y1', y1),
        finite(fn, 'x2', x2), finite(fn, 'y2', y2)));
    },

    steps(n, jump = 'end') {
      const fn = 'steps';
      integer(fn, 'n', n);
      const list = "'start', 'end', 'none', 'both' (CSS 'jump-start' ... 'jump-both' too)";
      if (typeof jump !== 'string') throw new TypeError(`${fn}: jump must be one of ${list} (got ${describe(jump)})`);
      const name = jump.startsWith('jump-') ? jump.slice(5) : jump;
      if (!JUMPS.includes(name)) throw new RangeError(`${fn}: jump must be one of ${list} (got '${jump}')`);
      return make(m.steps(n, name));
    },

    penner(name) {
      const fn = 'penner';
      if (typeof name !== 'string') throw new TypeError(`${fn}: name must be a string (got ${describe(name)})`);
      return make(m.penner(name));
    },

    pennerNames() {
      return m.pennerNames();
    },

    distanceTimeFromKeys(keys, opts) {
      const fn = 'distanceTimeFromKeys';
      const o = options(fn, opts, { monotone: true });
      const { t, v } = keyColumns(fn, keys, 's');
      return make(m.distanceTimeFromKeys(t, v, boolean(fn, 'options.monotone', o.monotone)));
    },

    distanceTimeFromVelocity(keys, opts) {
      const fn = 'distanceTimeFromVelocity';
      const o = options(fn, opts, { normalize: 'scale', interpolation: 'linear' });
      const normalize = choiceName(fn, 'options.normalize', o.normalize, NORMALIZE);
      const interpolation = choiceName(fn, 'options.interpolation', o.interpolation, INTERPOLATIONS);
      const { t, v, x } = keyColumns(fn, keys, 'v', 'fixed');
      const report = {};
      const handle = m.distanceTimeFromVelocity(t, v, x, interpolation, normalize, report);
      return make(handle, report);
    },
  };
}
