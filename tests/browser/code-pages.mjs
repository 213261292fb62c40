// SPDX-License-Identifier: MIT
// tests/browser/code-pages.mjs: per page, what tests/browser/code.test.mjs compares (not a test
// file itself). Each entry: the page, its ready flag, the states (query strings: the default
// and one given by the URL), the bindings its snippet defines (web/NAME/code.js), `page` (run
// in the browser: { ...inputs, want } from the page's test hook) and `node(m, shown)` (run on
// the snippet's bindings m at the page's inputs; returns what must equal `want`), `optional`
// bindings the snippet defines in some states only.

const flat = (a) => Array.from(a);

export const CODE_PAGES = [
  {
    path: 'curves.html',
    ready: '__curvesReady',
    states: ['', '?f=bspline&degree=4&clamped=0&n=21&method=forward&samples=40', '?f=hermite&closed=1&tv=1&at=0.6',
      '?f=bezier&p=10,10;40,80;80,10;100,50;120,90;150,60;140,20;90,40&vs=catmullRom', '?f=kochanekBartels&T=0.4&C=-0.5&B=0.3&was=2,60,60'],
    names: ['curve', 'table', 'dotsU', 'dotsS'],
    page: () => {
      const m = window.__curves.model;
      return { want: { samples: Array.from(m.samples), length: m.length, dotsU: Array.from(m.uPts), dotsS: Array.from(m.sPts),
        compare: m.compare ? Array.from(m.compare) : null } };
    },
    optional: ['compare'],
    node: (m) => {
      const br = flat(m.curve.breakpoints());
      const us = [];
      for (let i = 0; i + 1 < br.length; i++) for (let k = 0; k < 48; k++) us.push(br[i] + ((br[i + 1] - br[i]) * k) / 48);
      us.push(br[br.length - 1]);
      let compare = null;
      if (m.compare) {
        const [c0, c1] = m.compare.domain;
        const n = 48 * m.compare.segments;
        compare = flat(m.compare.points(Array.from({ length: n + 1 }, (_, i) => (i === n ? c1 : c0 + ((c1 - c0) * i) / n))));
      }
      return { samples: flat(m.curve.points(us)), length: m.table.length, dotsU: flat(m.dotsU), dotsS: flat(m.dotsS), compare };
    },
  },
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
  {
    path: 'deform2d.html',
    ready: '__deform2dReady',
    states: ['', '?m=polyline', '?nx=6&ny=3&out=extrapolate&gv=1,1,50,20;6,3,130,99'],
    names: ['figure', 'deformed'],
    page: () => ({ want: { count: window.__deform2d.model.count, deformed: window.__deform2d.model.deformed } }),
    node: (m) => ({ count: m.figure.length / 2, deformed: flat(m.deformed) }),
  },
  {
    path: 'smoothing.html',
    ready: '__smoothingReady',
    states: ['', '?m=cubic&ab=chord&closed=1&it=3', '?d=signal&m=linear&it=5', '?ab=chord&k=tent&w=6.5&e=reflect'],
    names: ['data', 'smoothed'],
    page: () => ({ want: { smoothed: window.__smoothing.model.smoothed } }),
    node: (m) => ({ smoothed: flat(m.smoothed) }),
  },
  {
    path: 'orientation.html',
    ready: '__orientationReady',
    states: ['', '?u=0.37&neg=2&fix=0&bk=0.5', '?k=0,0,0;120,40,-30;-60,80,170&u=0.81'],
    names: ['bezier', 'squad', 'u', 'atBezier', 'atSquad', 'atSlerp', 'atEuler'],
    page: () => {
      const o = window.__orientation;
      return { want: { bezier: o.orientation('bezier'), squad: o.orientation('squad'), slerp: o.orientation('slerp'), euler: o.orientation('euler') } };
    },
    node: (m) => ({ bezier: flat(m.atBezier), squad: flat(m.atSquad), slerp: flat(m.atSlerp), euler: flat(m.atEuler) }),
  },
  {
    path: 'camera.html',
    ready: '__cameraReady',
    states: ['', '?m=rotationMinimizing&bank=0.6&closed=1&twist=1&u=0.55', '?m=centerOfInterest&f=bspline&c=1,2,-1&u=0.2'],
    names: ['curve', 'us', 'frames', 'frenet', 'u'],
    // The page places its ride-along camera between the two frames around u.
    page: () => {
      const c = window.__camera;
      return { u: c.state.u, want: { length: c.model.length, samples: c.model.samples, filled: c.model.filled, camera: c.cameraPosition() } };
    },
    node: (m, shown) => {
      const n = m.us.length - 1;
      const x = shown.u * n;
      const j = Math.min(n - 1, Math.floor(x));
      const a = x - j;
      const p = m.frames.position;
      const camera = [0, 1, 2].map((c) => p[3 * j + c] * (1 - a) + p[3 * j + 3 + c] * a);
      return { length: m.curve.length(), samples: m.us.length, filled: (m.frenet.filled || []).map((f) => [f[0], f[1]]), camera };
    },
    tol: 1e-6,
  },
  {
    path: 'surface.html',
    ready: '__surfaceReady',
    states: ['', '?seed=12&res=64&h=3.1&oct=5&tilt=35&a=-4,1&b=3.5,-3&d=2,2'],
    names: ['terrain', 'plane', 'down'],
    page: () => {
      const m = window.__surface.model;
      const pick = (r) => r && { reason: r.reason, length: r.length, points: r.points };
      return { want: { plane: pick(m.plane), down: pick(m.down) } };
    },
    node: (m) => {
      const pick = (r) => ({ reason: r.reason, length: r.length, points: flat(r.points) });
      return { plane: pick(m.plane), down: pick(m.down) };
    },
  },
  {
    path: 'shapes.html',
    ready: '__shapesReady',
    states: ['', '?t=0.27&sp=linear&rot=0', '?pins=3,0,40,40;3,0.5,90,20;3,1,60,60&t=0.6', '?pre=open&vk=1000&t=0.35', '?pre=egg&vk=5000&t=0.8'],
    names: ['si', 't', 'frame'],
    page: () => ({ want: { vertexCount: window.__shapes.model.vertexCount, frame: window.__shapes.inBetween() } }),
    node: (m) => ({ vertexCount: m.si.vertexCount, frame: flat(m.frame) }),
  },
  {
    path: 'shape3d.html',
    ready: '__shape3dReady',
    states: ['?m=star&a=sphere&b=spiky&dir=642&t=0.3', '?m=axial&a=vase&b=cylinder&sl=12&ry=16&t=0.7'],
    names: ['interp', 't'],
    page: () => {
      const s = window.__shape3d;
      return { want: { vertexCount: s.model.vertexCount, triangleCount: s.model.triangleCount, positions: s.positions() } };
    },
    node: (m) => ({ vertexCount: m.interp.vertexCount, triangleCount: m.interp.triangleCount, positions: flat(m.interp.positionsAt(m.t)) }),
  },
  {
    path: 'deform3d.html',
    ready: '__deform3dReady',
    states: ['', '?mesh=torus&res=12&taper=0.4&twist=1.2&bend=0.5&kind=cylinder&div=2', '?anim=1&am=tool&t=0.64',
      '?anim=1&am=keys&t=0.25&mesh=sphere&res=8'],
    names: ['mesh', 'points', 'deformed'],
    page: () => {
      const m = window.__deform3d.model;
      return { want: { vertices: m.vertices, maxDisplacement: m.maxDisplacement, bounds: m.bounds } };
    },
    node: (m) => {
      const p = m.points, d = m.deformed;
      let maxDisplacement = 0;
      const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
      for (let i = 0; i < d.length; i += 3) {
        maxDisplacement = Math.max(maxDisplacement, Math.hypot(d[i] - p[i], d[i + 1] - p[i + 1], d[i + 2] - p[i + 2]));
        for (let c = 0; c < 3; c++) {
          lo[c] = Math.min(lo[c], d[i + c]);
          hi[c] = Math.max(hi[c], d[i + c]);
        }
      }
      return { vertices: p.length / 3, maxDisplacement, bounds: { lo, hi } };
    },
  },
  {
    path: 'morph.html',
    ready: '__morphReady',
    states: ['?t=0.35', '?m=mesh&t=0.6&size=128', '?L=&t=0.5&size=128'],
    names: ['frame'],
    // The images are the snippet's one import: the page's own A and B, as a module beside it.
    images: async (page) => page.evaluate(() => ({ size: window.__morph.state.size, A: window.__morph.bytes('A'), B: window.__morph.bytes('B') })),
    page: () => ({ want: { frame: window.__morph.bytes('result') } }),
    node: (m) => ({ frame: flat(m.frame.data) }),
    tol: 0,
  },
];
