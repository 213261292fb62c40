// SPDX-License-Identifier: MIT
// Exercises wasm/js/easing-entry.d.ts (the subpath 'inbetween/easing') as a user would; the
// lines marked ts-expect-error pin what the types reject.
import { load, Ease, Float64Buffer } from 'inbetween/easing';
import type { InbetweenEasing } from 'inbetween/easing';

const ib: InbetweenEasing = await load({ wasm: new URL('https://cdn.example/inbetween-easing.wasm') });
const ease: Ease = ib.cubicBezierEase(0.42, 0, 0.58, 1);
const y: number = ease.at(0.5);
const ys: Float64Array = ease.sample([0, 0.5, 1]);
const buffer: Float64Buffer = ib.float64Buffer([0, 0.5, 1]);
const live: number = ib.liveInstances();
// @ts-expect-error the subpath has the eases only: no curves
ib.catmullRom([[0, 0], [1, 1]]);
console.log(y, ys, buffer.length, live);
