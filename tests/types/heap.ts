// Type usage of Float64Buffer and the zero-copy batch calls (checked by tsc --strict).
import { load, Float64Buffer } from 'inbetween';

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
