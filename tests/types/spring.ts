// Exercises wasm/js/spring.d.ts as a user would; the lines marked ts-expect-error pin what
// the types reject.
import { load, Ease, Spring } from 'inbetween';
import type { Inbetween, SpringOptions } from 'inbetween';

const ib: Inbetween = await load();

const physical: Spring = ib.spring({ mass: 1, stiffness: 170, damping: 26, velocity: 2, restDelta: 1e-4 });
const perceptual: Spring = ib.spring({ duration: 0.6, bounce: 0.3 });
const defaults: Spring = ib.spring();
const asEase: Ease = perceptual;
const opts: SpringOptions = { duration: 1 };
const s: number = physical.at(0.5) + physical.velocity(0.5) + physical.acceleration(0.5);
const numbers: number[] = [physical.duration, physical.settleTime, physical.dampingRatio, physical.naturalFrequency,
  physical.mass, physical.stiffness, physical.damping, physical.initialVelocity, physical.restDelta];
const bounce: number | undefined = perceptual.bounce;
const css: string = perceptual.toCssLinear({ tolerance: 1e-3 }).css;
const ok: boolean = physical instanceof Spring && asEase instanceof Ease;
// @ts-expect-error unknown option
ib.spring({ tension: 100 });
// @ts-expect-error numbers only
ib.spring({ stiffness: '100' });
// @ts-expect-error read-only
physical.duration = 2;
physical.dispose();
perceptual.dispose();
defaults.dispose();
void [opts, s, numbers, bounce, css, ok];
