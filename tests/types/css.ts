// SPDX-License-Identifier: MIT
// Exercises the CSS / Web Animations exports (ease.toCssLinear, ease.toCssCubicBezier,
// motion.toKeyframes, ib.svgPath) as a user would; the lines marked ts-expect-error pin what
// the types reject.
import { load } from 'inbetween';
import type { Inbetween, CssLinear, CssStop, Keyframes, OffsetPathKeyframe, TransformKeyframe } from 'inbetween';

const ib: Inbetween = await load();
const c = ib.catmullRom([[0, 0], [1, 2], [3, 1], [4, 4]]);
const e0 = ib.easeSine();

const lin: CssLinear = e0.toCssLinear({ tolerance: 1e-3 });
const stop: CssStop | undefined = lin.stops[0];
const linCss: string = lin.css + lin.maxError + (stop ? stop.t + stop.s : 0);
const bez: string | null = e0.toCssCubicBezier();
const mo = ib.motion(c, e0);
const kfPath: Keyframes<OffsetPathKeyframe> = mo.toKeyframes({ tolerance: 1e-3 });
const kfPathCss: string = (kfPath.keyframes[0]?.offsetPath ?? '') + kfPath.options.easing;
const kfT: Keyframes<TransformKeyframe> = mo.toKeyframes({ mode: 'transform', samples: 30 });
const kfOffset: number = kfT.keyframes[0]?.offset ?? 0;
const svg: string = ib.svgPath(c, { digits: 6 });
for (const x of [mo, e0, c]) x.dispose();

// @ts-expect-error unknown keyframes mode
mo.toKeyframes({ mode: 'svg' });
// @ts-expect-error the tolerance is a number
e0.toCssLinear({ tolerance: '1e-3' });
// @ts-expect-error svgPath takes a Curve
ib.svgPath(e0);

export { linCss, bez, kfPathCss, kfOffset, svg };
