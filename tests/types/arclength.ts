// SPDX-License-Identifier: MIT
// Exercises wasm/js/arclength.d.ts as a user would; the lines marked ts-expect-error pin what
// the types reject.
import { load, ArcLengthTable } from 'inbetween';
import type { Inbetween } from 'inbetween';

const ib: Inbetween = await load();
const c = ib.catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]);

const table: ArcLengthTable = c.arcLength({ method: 'forward', samples: 64, tolerance: 1e-9 });
const adaptive: ArcLengthTable = c.arcLength();
const s: number = table.length + table.tolerance + table.errorEstimate + table.certifiedShare + table.dim;
const method: 'adaptive' | 'forward' = table.method;
const u: number = table.parameter(s / 2) + table.distance(0.5) + table.interpolate(0.5) + table.parameterAtFraction(0.5);
const us: Float64Array = table.parameters(new Float64Array([0, 1]));
const usOut: Float64Array = table.parameters([0, 1], us);
const q: number[] = table.pointAt(1).concat(table.pointAtFraction(0.5));
const spaced: Float64Array = table.spacedPoints(10);
const spacedU: Float64Array = table.spacedParameters(10);
const { u: eu, s: es } = table.entries();
const entryCount: number = eu.length + es.length;
table.dispose();
table[Symbol.dispose]();
adaptive.dispose();
c.dispose();
const gone: boolean = table.disposed;

// @ts-expect-error unknown method
c.arcLength({ method: 'simpson' });
// @ts-expect-error tables come from curve.arcLength()
new ArcLengthTable();
// @ts-expect-error read-only
table.length = 2;

export { method, u, usOut, q, spaced, spacedU, entryCount, gone };
