// bench/node/topics/svgpath.mjs: SVG path parsing against flubber's own parsers.
//
// A 1 MB path of every command family (absolute and relative M L H V C S Q T A Z, arcs
// included; fixed seed). Ours: `ib.parseSvgPath(d)` (every segment as exact Bezier control
// points, arcs as cubics within 1e-9 of the path's size, copied out as typed arrays). Peers,
// as flubber 0.4.2 uses them: `svgpath(d).abs().unshort().unarc()` (svgpath 2.x: absolute
// commands, shorthands expanded, arcs as cubics: the same output as ours) and
// `new svgPathProperties(d)` (svg-path-properties 0.2: parses and builds its segment objects
// with their lengths). Throughput in MB/s of path text, cold (first run) and settled.
//
//   node bench/node/topics/svgpath.mjs [--json OUT.json] [--quick]
import { writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';

import { load } from 'inbetween';
import svgpath from 'svgpath';
import { svgPathProperties } from 'svg-path-properties';
import { option, quick, settle, createTable } from '../common.mjs';

const jsonOut = option('--json');
const ib = await load();

// Deterministic pseudo-random path text of about `bytes` characters.
function makePath(bytes) {
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const num = () => (rnd() * 200 - 100).toFixed(3);
  const pos = () => (rnd() * 50 + 1).toFixed(2);
  const parts = [];
  let size = 0;
  while (size < bytes) {
    let s = `M${num()} ${num()}`;
    for (let k = 0; k < 20; k++) {
      switch (Math.floor(rnd() * 10)) {
        case 0: s += `L${num()} ${num()}`; break;
        case 1: s += `l${num()},${num()}`; break;
        case 2: s += `H${num()}V${num()}`; break;
        case 3: s += `C${num()} ${num()} ${num()} ${num()} ${num()} ${num()}`; break;
        case 4: s += `s${num()} ${num()} ${num()} ${num()}`; break;
        case 5: s += `Q${num()} ${num()} ${num()} ${num()}`; break;
        case 6: s += `t${num()} ${num()}`; break;
        case 7: s += `A${pos()} ${pos()} ${(rnd() * 90).toFixed(1)} ${rnd() < 0.5 ? 0 : 1} ${rnd() < 0.5 ? 0 : 1} ${num()} ${num()}`; break;
        case 8: s += `a${pos()},${pos()} 0 0,1 ${num()},${num()}`; break;
        default: s += `c${num()} ${num()} ${num()} ${num()} ${num()} ${num()}`;
      }
    }
    if (rnd() < 0.5) s += 'Z';
    parts.push(s);
    size += s.length;
  }
  return parts.join(' ');
}

const d = makePath(1 << 20);
const MB = d.length / (1 << 20);
let sink = 0;
const { lines, say, head, row, target, printTargets } = createTable();
say(`SVG path data: parse a ${(d.length / 1024).toFixed(0)} KB path (${d.split(/[Mm]/).length - 1} subpaths), ours (WASM) vs svgpath 2.7.0 and svg-path-properties 0.2.2; Node ${process.version}${quick ? ' (quick)' : ''}`);

const budget = quick ? 2 : 6;
const r = {};
r.ours = settle(() => { const s = ib.parseSvgPath(d); sink += s.length + s[0].points[1]; }, { budget });
r.svgpath = settle(() => { const p = svgpath(d).abs().unshort().unarc(); sink += p.segments.length; }, { budget, minRuns: 3, extra: 3 });
r.properties = settle(() => { const p = new svgPathProperties(d); sink += p.getTotalLength(); }, { budget, minRuns: 3, extra: 3 });
const perMB = (x) => ({ cold: (x.cold * 1e3) / MB, settled: (x.settled * 1e3) / MB, best: (x.best * 1e3) / MB, runs: x.runs, isSettled: x.isSettled });
const ms = Object.fromEntries(Object.entries(r).map(([k, v]) => [k, perMB(v)]));
ms.flubberBoth = { cold: ms.svgpath.cold + ms.properties.cold, settled: ms.svgpath.settled + ms.properties.settled, best: ms.svgpath.best + ms.properties.best, runs: 0, isSettled: ms.svgpath.isSettled && ms.properties.isSettled };

say('');
head('ms per MB');
row('WASM ib.parseSvgPath', ms.ours);
row('svgpath abs().unshort().unarc()', ms.svgpath, ms.ours, 'ours');
row('svg-path-properties constructor', ms.properties, ms.ours, 'ours');
row('both (flubber parses with each)', ms.flubberBoth, ms.ours, 'ours');
say('');
const vsBoth = ms.flubberBoth.settled / ms.ours.settled, vsFaster = Math.min(ms.svgpath.settled, ms.properties.settled) / ms.ours.settled;
target('1 MB path: throughput vs svgpath + svg-path-properties', '>= 5x', `${vsBoth.toFixed(1)}x (${(1e3 / ms.ours.settled).toFixed(0)} MB/s vs ${(1e3 / ms.flubberBoth.settled).toFixed(1)} MB/s)`, vsBoth >= 5);
target('1 MB path: throughput vs the faster of the two alone', '>= 5x', `${vsFaster.toFixed(1)}x`, vsFaster >= 5);
printTargets();
console.log(lines.join('\n'));
if (sink === 42) console.log('');

if (jsonOut) {
  mkdirSync(dirname(jsonOut), { recursive: true });
  writeFileSync(jsonOut, JSON.stringify({ topic: 'svgpath', node: process.version, cpus: os.cpus().length, quick, bytes: d.length, results: ms }, null, 2));
}
