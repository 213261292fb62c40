// SPDX-License-Identifier: MIT
// shapes/presets.js: the Shapes page's preset key shapes (world units, kit/units.js WORLD).
import { ROUND } from '../kit/units.js';

function ring(n, cx, cy, rx, ry, phase = 0, wobble = () => 1) {
  return Array.from({ length: n }, (_, i) => {
    const a = phase + (2 * Math.PI * i) / n;
    const r = wobble(a);
    return [ROUND(cx + rx * r * Math.cos(a)), ROUND(cy + ry * r * Math.sin(a))];
  });
}
const star = (cx, cy, r) => Array.from({ length: 10 }, (_, i) => {
  const a = -Math.PI / 2 + (Math.PI * i) / 5, rr = i % 2 ? r * 0.45 : r;
  return [ROUND(cx + rr * Math.cos(a)), ROUND(cy + rr * Math.sin(a))];
});

export const PRESETS = {
  squareCircle: {
    label: 'Square → circle (4 vs 24)', closed: true,
    keys: [[[20, 30], [60, 30], [60, 70], [20, 70]], ring(24, 115, 50, 26, 26, 0.4)],
  },
  starBlob: {
    label: 'Star → blob (10 vs 17)', closed: true,
    keys: [star(42, 50, 30), ring(17, 115, 52, 28, 22, 1.0, (a) => 1 + 0.22 * Math.cos(3 * a))],
  },
  egg: {
    label: 'Egg splatting on a wall (Fig. 78)', closed: true,
    keys: [
      ring(20, 40, 50, 14, 19, -Math.PI / 2, (a) => 1 + 0.12 * Math.sin(a)),
      ring(14, 104, 50, 12, 18, -Math.PI / 2),
      ring(30, 140, 50, 7, 36, -Math.PI / 2, (a) => 1 + 0.12 * Math.cos(5 * a)),
    ],
  },
  threeKeys: {
    label: 'Triangle → square → hexagon', closed: true,
    keys: [ring(3, 28, 52, 22, 22, -Math.PI / 2), ring(4, 80, 50, 22, 22, Math.PI / 4), ring(6, 132, 50, 22, 22, 0)],
  },
  open: {
    label: 'Open curves: wave → arc (9 vs 5)', closed: false,
    keys: [
      Array.from({ length: 9 }, (_, i) => [ROUND(12 + 8 * i), ROUND(35 + 12 * Math.sin(i * 0.9))]),
      Array.from({ length: 5 }, (_, i) => {
        const a = Math.PI * (1 - i / 4);
        return [ROUND(120 + 28 * Math.cos(a)), ROUND(78 - 34 * Math.sin(a))];
      }),
    ],
  },
};
