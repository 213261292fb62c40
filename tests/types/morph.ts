// SPDX-License-Identifier: MIT
// Typed usage of the morph API (checked by `npx tsc -p tests/types`).
import { load } from 'inbetween';
import type { FeatureMorph, LinePair, MorphFrame, MorphGrid, MorphImage } from '../../wasm/js/morph.js';

const ib = await load();
const image: MorphImage = { width: 2, height: 1, data: new Uint8ClampedArray(8) };
const lines: LinePair[] = [
  [[[0, 0], [1, 0]], [[0, 0], [1, 0.5]]],
  { a: [[0, 0], [0, 1]], b: [[0.2, 0], [0, 1]] },
];
const fm: FeatureMorph = ib.featureMorph(image, image, lines, { a: 0.5, b: 2, p: 0.5, mode: 'relative', interpolation: 'centerAngleLength' });
const f: MorphFrame = fm.frame(0.5);
const bytes: Uint8ClampedArray = f.data;
fm.warpA(0.2, new Uint8ClampedArray(8));
fm.setLines(lines);
const trio = fm.frameAndWarps(0.5, { frame: new Uint8ClampedArray(8) });
const wb: Uint8ClampedArray = trio.warpB.data;
const mid: [[number, number], [number, number]][] = fm.linesAt(0.5);
const band: number = fm.frameRows(0.5, 0, 1).y0;
fm.dispose();

const grid = ib.morphGrid(2, 1, 2, 2);
const moved: MorphGrid = { cols: 2, rows: 2, points: grid.points.map(([x, y]) => [x + 0.1, y] as const) };
const mm = ib.meshMorph(image, image, grid, moved);
const g = mm.gridAt(0.5);
const n: number = g.points.length + mm.cols * mm.rows;
mm.frame(1).data.fill(0);
const columns: number = mm.frameColumns(0.5, 0, 1, new Uint8ClampedArray(4)).x0 + mm.frameColumns(0.5, 1, 2).width;
// @ts-expect-error: out is a Uint8ClampedArray
mm.frameColumns(0.5, 0, 1, new Float32Array(4));
mm.dispose();

const seq = ib.sequenceMorph([image, image], [image, image], [{ frame: 0, lines }, { frame: 1, lines }]);
seq.frame(1);
seq.frame(0, 0.5);
seq.dispose();
const d: MorphFrame = ib.crossDissolve(image, image, 0.5);
const [r, gg, b, a] = ib.sampleBilinear(image, 0.5, 0);

// @ts-expect-error: mode is 'absolute' or 'relative'
ib.featureMorph(image, image, lines, { mode: 'distance' });
// @ts-expect-error: a line pair needs two segments
ib.featureMorph(image, image, [[[[0, 0], [1, 0]]]]);
// @ts-expect-error: an image needs its data
ib.meshMorph({ width: 1, height: 1 }, image, grid, grid);
// @ts-expect-error: frame takes a number
fm.frame('0.5');
// @ts-expect-error: unknown option
ib.featureMorph(image, image, lines, { weight: 2 });

export { wb, band, bytes, mid, n, d, r, gg, b, a };
