// SPDX-License-Identifier: MIT
// tests/browser/code-pages.mjs: per page, what tests/browser/code.test.mjs compares (not a test
// file itself). Each entry: the page, its ready flag, the states (query strings: the default
// and one given by the URL), the bindings its snippet defines (web/NAME/code.js), `page` (run
// in the browser: { ...inputs, want } from the page's test hook) and `node(m, shown)` (run on
// the snippet's bindings m at the page's inputs; returns what must equal `want`).

const flat = (a) => Array.from(a);

export const CODE_PAGES = [
  {
    path: 'speed.html',
    ready: '__speedReady',
    states: ['', '?e=cubicBezier&x1=0.42&y1=-0.2&x2=0.3&y2=1.4&pf=bspline&t=0.73',
      '?src=pins&deg=2&t=0.3', '?e=velocity&norm=adjustEnd&pf=naturalCubic&closed=1'],
    names: ['path', 'ease', 'motion', 't'],
    page: () => {
      const s = window.__speed;
      const m = s.model;
      return {
        ts: Array.from(m.plots.ts), tt: Array.from(m.ticks.ts), t: s.state.t,
        want: { s: Array.from(m.plots.s), v: Array.from(m.plots.v), ticks: Array.from(m.ticks.pos),
          length: m.length, position: s.position(s.state.t), samples: Array.from(m.samples) },
      };
    },
    node: (m, shown) => {
      const br = flat(m.path.breakpoints());
      const per = m.path.degree === 1 ? 1 : 40;
      const us = [];
      for (let i = 0; i + 1 < br.length; i++) for (let k = 0; k < per; k++) us.push(br[i] + ((br[i + 1] - br[i]) * k) / per);
      us.push(br[br.length - 1]);
      return {
        s: flat(m.ease.sample(shown.ts)), v: shown.ts.map((t) => m.ease.velocity(t)),
        ticks: flat(m.motion.sample(shown.tt)), length: m.motion.length, position: m.t === shown.t ? m.motion.position(m.t) : null,
        samples: flat(m.path.points(us)),
      };
    },
  },
];
