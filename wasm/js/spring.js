// SPDX-License-Identifier: MIT
// Springs (inbetween/spring.hpp): a damped harmonic oscillator from 0 to 1 as an Ease, given
// physically ({ mass, stiffness, damping, velocity }) or perceptually ({ duration, bounce }, the
// names and mapping of motion.dev). Types and the choice between the two forms are checked
// here; the value rules are the core's, whose errors arrive as RangeErrors.
import { Ease } from './easing.js';
import { finite, options } from './args.js';

const PHYSICAL = ['mass', 'stiffness', 'damping'];
const DEFAULTS = {
  mass: undefined, stiffness: undefined, damping: undefined, velocity: 0, restDelta: 1e-3,
  duration: undefined, bounce: undefined,
};
// motion.dev's defaults for either form.
const PHYSICAL_DEFAULTS = { mass: 1, stiffness: 100, damping: 10 };
const PERCEPTUAL_DEFAULTS = { duration: 0.8, bounce: 0.25 };

/** A spring: an Ease whose at(t) is the position at time t * duration (seconds). */
export class Spring extends Ease {
  /** @internal Springs come from ib.spring(options). */
  constructor(handle, params) {
    super(handle);
    Object.assign(this, params);
    Object.freeze(this);
  }
}

export function springApi(m) {
  return {
    spring(opts) {
      const fn = 'spring';
      const o = options(fn, opts, DEFAULTS);
      const physical = PHYSICAL.filter((k) => o[k] !== undefined);
      const perceptual = o.bounce !== undefined || (o.duration !== undefined && physical.length === 0);
      if (perceptual && physical.length > 0)
        throw new TypeError(`${fn}: give either { mass, stiffness, damping } or { duration, bounce } (got both options.bounce and options.${physical[0]})`);
      const velocity = finite(fn, 'options.velocity', o.velocity);
      const restDelta = finite(fn, 'options.restDelta', o.restDelta);
      let p, duration = 0, bounce;
      if (perceptual) {
        const d = finite(fn, 'options.duration', o.duration ?? PERCEPTUAL_DEFAULTS.duration);
        bounce = finite(fn, 'options.bounce', o.bounce ?? PERCEPTUAL_DEFAULTS.bounce);
        if (!(d >= 0.01 && d <= 10)) throw new RangeError(`${fn}: options.duration must be in [0.01, 10] seconds (got ${d})`);
        if (!(bounce >= 0 && bounce <= 0.95)) throw new RangeError(`${fn}: options.bounce must be in [0, 0.95] (got ${bounce})`);
        p = m.springFromDurationBounce(d, bounce);
        duration = d;
      } else {
        p = {};
        for (const k of PHYSICAL) p[k] = finite(fn, `options.${k}`, o[k] ?? PHYSICAL_DEFAULTS[k]);
        if (o.duration !== undefined) duration = finite(fn, 'options.duration', o.duration);
        if (o.duration !== undefined && !(duration > 0))
          throw new RangeError(`${fn}: options.duration must be > 0 seconds (got ${duration})`);
      }
      const info = {};
      const handle = m.spring(p.mass, p.stiffness, p.damping, velocity, restDelta, duration, info);
      return new Spring(handle, {
        mass: p.mass, stiffness: p.stiffness, damping: p.damping, initialVelocity: velocity, restDelta,
        ...(bounce !== undefined && { bounce }),
        duration: info.duration, settleTime: info.settleTime,
        dampingRatio: info.dampingRatio, naturalFrequency: info.naturalFrequency,
      });
    },
  };
}

