// Exercises wasm/js/svgpath.d.ts (and the d-string keys of shapes.d.ts) as a user would; the lines
// marked ts-expect-error pin what the types reject.
import { load } from 'inbetween';
import type { Curve, Ease, Inbetween, SvgSubpath, SvgParseOptions } from 'inbetween';

const ib: Inbetween = await load();

const opts: SvgParseOptions = { arcTolerance: 1e-6 };
const parts: SvgSubpath[] = ib.parseSvgPath('M0 0 L1 1 A1 1 0 0 1 2 2 Z', opts);
const first = parts[0];
const closed: boolean | undefined = first?.closed;
const degrees: Uint8Array | undefined = first?.degrees;
const points: Float64Array | undefined = first?.points;
const curve: Curve<2> = ib.fromSvgPath('M0 0 C1 0 1 1 2 1', { subpath: 0 });
const ease: Ease = ib.easeFromSvgPath('M0 0 C0.4 0 0.6 1 1 1');
const si = ib.shapeInterpolator(['M0 0 H10 V10 H0 Z', 'M5 0 L10 10 L0 10 Z'], { flatness: 1e-3 });
const d: string = si.svgPath(0.5, { digits: 6 });
const aligned: readonly string[] = si.align();
// @ts-expect-error d must be a string
ib.parseSvgPath(42);
// @ts-expect-error unknown option
ib.fromSvgPath('M0 0 L1 1', { index: 0 });
// @ts-expect-error digits is a number
si.svgPath(0.5, { digits: '6' });
curve.dispose();
ease.dispose();
si.dispose();
void [closed, degrees, points, d, aligned];
