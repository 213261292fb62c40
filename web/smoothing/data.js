// SPDX-License-Identifier: MIT
// smoothing/data.js: the Smoothing page's preset data: a Fig. 62-like path, a noisy loop, a
// 1D signal and a single spike, from a seeded generator (the same data on every load).
import { ROUND } from '../kit/units.js';

export function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1) >>> 0;
    t = ((t + Math.imul(t ^ (t >>> 7), t | 61)) >>> 0) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

// Fig. 62-like: a wavy path with hand jitter.
export function fig62() {
  const r = mulberry32(62);
  const out = [];
  for (let i = 0; i < 46; i++) {
    const x = 10 + (140 * i) / 45;
    const y = 52 - 24 * Math.sin(x / 22) + 7 * Math.sin(x / 9);
    out.push([ROUND(x + (r() - 0.5) * 3), ROUND(y + (r() - 0.5) * 9)]);
  }
  return out;
}
export function noisyLoop() {
  const r = mulberry32(7);
  const out = [];
  for (let i = 0; i < 40; i++) {
    const a = (2 * Math.PI * i) / 40;
    const rad = 1 + 0.18 * Math.sin(3 * a) + (r() - 0.5) * 0.16;
    out.push([ROUND(80 + 58 * rad * Math.cos(a)), ROUND(50 + 36 * rad * Math.sin(a))]);
  }
  return out;
}
export function noisySignal() {
  const r = mulberry32(69);
  return Array.from({ length: 80 }, (_, i) => {
    const v = 45 * Math.sin(i / 9) + (i >= 52 ? 30 : 0) + (r() - 0.5) * 28;
    return [ROUND(Math.max(-95, Math.min(95, v)))];
  });
}
export function spike() { // one unit step of height 80 among zeros: shows the weights themselves
  return Array.from({ length: 25 }, (_, i) => [i === 12 ? 80 : 0]);
}

export const PRESETS = [
  { label: 'Fig. 62 path', apply: () => ({ d: 'path', p: fig62(), closed: false }) },
  { label: 'Noisy loop', apply: () => ({ d: 'path', p: noisyLoop(), closed: true }) },
  { label: '1D signal', apply: () => ({ d: 'signal', s: noisySignal() }) },
  { label: 'Single spike', apply: () => ({ d: 'signal', s: spike() }) },
];
