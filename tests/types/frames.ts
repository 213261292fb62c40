// SPDX-License-Identifier: MIT
// Exercises wasm/js/frames.d.ts as a user would; the lines marked ts-expect-error pin what the
// types reject.
import { load } from 'inbetween';
import type { Inbetween, Frames, FramesOptions, FrameMethod } from 'inbetween';

const ib: Inbetween = await load();
const c = ib.catmullRom([[0, 0, 0], [1, 2, 1], [3, 1, 2], [4, 4, 0]]);
const q = ib.quaternionCurve([[0, 0, 0, 1], [0, 0.6, 0, 0.8]]);

const fmethod: FrameMethod = 'rotationMinimizing';
const fopts: FramesOptions = { method: fmethod, initialNormal: [0, 0, 1], closeTwist: true, bank: 0.5 };
const fr: Frames = ib.frames(c, [0, 0.5, 1], fopts);
const fr2: Frames = ib.frames(c, new Float64Array([0, 1]), { method: 'centerOfInterest', center: c, up: [0, 0, 1] });
const frArrays: Float64Array[] = [fr.position, fr.tangent, fr.normal, fr2.binormal];
const span: readonly [number, number] | undefined = fr.filled[0];
const twist: number = fr.closingTwist;

// out: the four arrays are views of it, of its element type.
const out32 = new Float32Array(24);
const fr32 = ib.frames(c, new Float32Array([0, 1]), undefined, out32);
const posF32: Float32Array = fr32.position;
const buf = ib.float64Buffer(24);
const frBuf: Frames = ib.frames(c, [0, 1], fopts, buf);
buf.dispose();
// @ts-expect-error out is a typed array or a heap buffer, not an option
ib.frames(c, [0], { out: out32 });
// @ts-expect-error the views of a Float32Array out are Float32Arrays
const notF64: Float64Array = fr32.normal;

// @ts-expect-error unknown frame method
ib.frames(c, [0], { method: 'bishop' });
// @ts-expect-error frames need a Curve
ib.frames(q, [0]);
c.dispose();
q.dispose();

export { frArrays, span, twist, posF32, frBuf, notF64 };
