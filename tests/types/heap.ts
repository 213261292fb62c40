// SPDX-License-Identifier: MIT
// Type usage of Float64Buffer and the zero-copy batch calls (checked by tsc --strict).
import { load, Float64Buffer, Float32Buffer } from 'inbetween';

const ib = await load();
const curve = ib.catmullRom([[0, 0], [1, 2], [3, 1]]);
using us = ib.float64Buffer(1000);
using out = ib.float64Buffer(2000);
us.array.forEach((_, i, a) => (a[i] = (2 * i) / 999));
const same: Float64Buffer = curve.points(us, out);
const view: Float64Array = same.array;
const copied: Float64Array = curve.points(us);
const intoPlain: Float64Array = curve.points(us, new Float64Array(2000));
const d2: Float64Buffer = curve.derivatives(us, 2, out);
const fromValues: Float64Buffer = ib.float64Buffer([0, 0.5, 1]).set([0.25], 1);
const n: number = view.length + copied.length + intoPlain.length + d2.length + fromValues.slice(0, 2).length;
export const summary: [number, boolean] = [n, out.disposed];
curve.dispose();

const ease = ib.cubicBezierEase(0.42, 0, 0.58, 1);
using ts = ib.float64Buffer([0, 0.5, 1]);
using ys = ib.float64Buffer(3);
const easedBuf: Float64Buffer = ease.sample(ts, ys);
const easedArr: Float64Array = ease.sample(ts);
using q = ib.float64Buffer([0, 0, 0, 1]);
using qo = ib.float64Buffer(4);
using u1 = ib.float64Buffer([0.5]);
const slerped: Float64Buffer = ib.slerpBatch(q, q, u1, qo);
const table = ib.catmullRom([[0, 0], [1, 1], [2, 0]]).arcLength();
const params: Float64Buffer = table.parameters(ts, ys);
// Float32Buffer and Float32Array out: the same calls, the out type comes back.
using f32in = ib.float32Buffer([0, 0.5, 1]);
using f32out: Float32Buffer = ib.float32Buffer(6);
const pts32: Float32Buffer = curve.points(f32in, f32out);
const pts32a: Float32Array = curve.points(new Float32Array([0, 1]), new Float32Array(4));
const geometry: Float32Array = ib.taper(new Float32Array(9), { profile: [[0, 1], [1, 2]] }, new Float32Array(9));
export const more: number = easedBuf.length + easedArr.length + slerped.length + params.length + pts32.length + pts32a.length + geometry.length;
ease.dispose();
