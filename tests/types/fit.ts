// SPDX-License-Identifier: MIT
// Exercises wasm/js/fit.d.ts as a user would; the lines marked ts-expect-error pin what the
// types reject.
import { load } from 'inbetween';
import type { Inbetween, FitResult } from 'inbetween';

const ib: Inbetween = await load();

const fit1: FitResult<1> = ib.fitPositionTime([{ t: 0, position: 0 }, { t: 1, position: 2 }], { degree: 1 });
const fit2 = ib.fitPositionTime([{ t: 0, position: [0, 0] }, [0.5, [1, 1]], { t: 1, position: [2, 0] }], { degree: 2, controlPoints: 3 });
const fitDim: 2 = fit2.curve.dim;
const fitInfo: number = fit2.rms + (fit2.residuals[0] ?? 0) + fit2.knots.length + fit2.controlPoints.length + (fit2.exact ? 1 : 0);
const oneD: 1 = fit1.curve.dim;
fit1.curve.dispose();
fit2.curve.dispose();

// @ts-expect-error positions are numbers or arrays
ib.fitPositionTime([{ t: 0, position: '0' }]);
// @ts-expect-error the degree is a number
ib.fitPositionTime([[0, 0], [1, 1]], { degree: 'cubic' });

export { fitDim, fitInfo, oneD };
