// SPDX-License-Identifier: MIT
// kit/units.js: the 2D pages' world rectangle and the roundings their URLs keep exactly.
//
// WORLD: x0, y0, x1, y1 of the drawing area in world units (y down, like the screen).
// ROUND: one decimal, for world coordinates in a URL; R3: three decimals, for angles,
// weights and other unit-sized values.
export const WORLD = [0, 0, 160, 100];
export const ROUND = (v) => Math.round(v * 10) / 10;
export const R3 = (v) => Math.round(v * 1000) / 1000;
