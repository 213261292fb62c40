// SPDX-License-Identifier: MIT
// Exercises wasm/js/shapes.d.ts as a user would; the @ts-expect-error lines pin what the
// types reject.
import { load } from 'inbetween';
import { MultiShapeInterpolator } from 'inbetween';
import type { Inbetween, ShapeCorrespondence, ShapeInterpolator, ShapeInterpolatorOptions, Pin, KeyShapeInput, RingInput, RingRole, FillRule } from 'inbetween';

const ib: Inbetween = await load();

const square: number[][] = [[0, 0], [1, 0], [1, 1], [0, 1]];
const tri: KeyShapeInput = { points: new Float64Array([0, 0, 2, 0, 1, 2]), closed: true };
const c: ShapeCorrespondence = ib.associateShapes([square, tri], { closed: true, association: 'arcLength', samples: 256 });
const n: number = c.count;
const firstKey: Float64Array | undefined = c.keys[0];
const orig: Int32Array | undefined = c.original[1];
const reversed: boolean | undefined = c.alignment[1]?.reversed;

const opts: ShapeInterpolatorOptions = { closed: true, times: [0, 0.5, 2], spline: 'natural', pinRadius: 0.2 };
const si: ShapeInterpolator = ib.shapeInterpolator([square, tri, square], opts);
const frame: Float64Array = si.at(0.25);
const reuse: Float64Array = si.at(1, new Float64Array(2 * si.vertexCount));
const pins: Pin[] = [{ index: 0, path: [[0, 1, 1], [2, 3, 3]] }, { shape: 1, vertex: 2, path: [{ t: 1, x: 0, y: 0 }] }];
si.setPins(pins);
const stored: number | undefined = si.pins[0]?.index;
const i: number = si.indexOf(1, 0);
const dom: readonly [number, number] = si.domain;
const corr: ShapeCorrespondence = si.correspondence();
si.dispose();
const gone: boolean = si.disposed;

// @ts-expect-error spline names are a closed set
ib.shapeInterpolator([square, tri], { spline: 'cubic' });
// @ts-expect-error association modes are a closed set
ib.associateShapes([square, tri], { association: 'nearest' });
// @ts-expect-error a pin needs a path
si.setPins([{ index: 0 }]);
// @ts-expect-error at(t) takes a number
si.at('0.5');
// @ts-expect-error vertexCount is read-only
si.vertexCount = 3;

export { n, firstKey, orig, reversed, frame, reuse, stored, i, dom, corr, gone };

// Keys of several rings: a union back (one ring per key gives a ShapeInterpolator).
const ring2: RingInput = { points: [[0, 0], [2, 0], [1, 2]], closed: true };
const many = ib.shapeInterpolator([[square, ring2], { rings: [ring2] }, 'M0 0 H4 V4 H0 Z M1 1 V3 H3 V1 Z'], { fillRule: 'evenodd' });
if (many instanceof MultiShapeInterpolator) {
  const count: number = many.ringCount;
  const role: RingRole | undefined = many.tracks[0]?.role;
  const rings: Float64Array[] = many.rings(0.5);
  const offsets: readonly number[] = many.offsets;
  const rule: FillRule = many.fillRule;
  void [count, role, rings, offsets, rule];
}
const roles: readonly RingRole[] = ib.ringRoles('M0 0 H4 V4 H0 Z M1 1 V3 H3 V1 Z', { fillRule: 'nonzero' });
// @ts-expect-error not a fill rule
ib.shapeInterpolator([square, tri], { fillRule: 'winding' });
many.dispose();
void roles;
