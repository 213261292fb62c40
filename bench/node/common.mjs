// SPDX-License-Identifier: MIT
// bench/node/common.mjs: what every Node benchmark (topics/*.mjs) shares: command-line
// options, the settle() timing loop, the native JSON-lines reader, the mulberry32 PRNG
// (bit-identical to bench/native/common.hpp), the table printer, loading the package and
// writing the results.
//
//   node bench/node/topics/<topic>.mjs [--native FILE.jsonl] [--json OUT.json] [--quick]
import { readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { dirname } from 'node:path';
import os from 'node:os';
import { performance } from 'node:perf_hooks';

const argv = process.argv.slice(2);
export const option = (name) => {
  const i = argv.indexOf(name);
  return i >= 0 ? argv[i + 1] : undefined;
};
export const quick = argv.includes('--quick');
export const BUDGET = quick ? 1.0 : 4.0; // seconds per measurement, at most

// Repeat until two consecutive runs (after `minRuns`) agree within `tol`, then take `extra`
// more; report the median and the best of the settled runs. cold = the first run.
export function settle(run, { budget = BUDGET, tol = 0.03, minRuns = 5, extra = 5, maxRuns = 300 } = {}) {
  const times = [];
  const start = performance.now();
  let settledAt = -1;
  for (;;) {
    const t0 = performance.now();
    run();
    times.push((performance.now() - t0) / 1e3);
    const n = times.length;
    if (settledAt < 0 && n >= minRuns) {
      const a = times[n - 1], b = times[n - 2];
      if (Math.abs(a - b) <= tol * Math.min(a, b)) settledAt = n - 2;
    }
    if (settledAt >= 0 && n - settledAt >= 2 + extra) break;
    if (n >= maxRuns || ((performance.now() - start) / 1e3 > budget && n >= 3)) break;
  }
  const from = settledAt >= 0 ? settledAt : Math.max(0, times.length - 5);
  const s = times.slice(from).sort((x, y) => x - y);
  return {
    cold: times[0], settled: s[Math.floor(s.length / 2)], best: s[0],
    runs: times.length, isSettled: settledAt >= 0,
  };
}
// Two peers timed in alternation (a, b, a, b, ... for `budget` seconds in all): both see the
// same machine, so their ratio is not at the mercy of load that comes and goes between two
// separate settle() runs. Each side reports like settle(): cold (first run), settled
// (median of the second half of its runs) and best.
export function alternate(runA, runB, { budget = 2 * BUDGET, minRuns = 10, maxRuns = 400 } = {}) {
  const ta = [], tb = [];
  const start = performance.now();
  const one = (run, into) => {
    const t0 = performance.now();
    run();
    into.push((performance.now() - t0) / 1e3);
  };
  while (ta.length < maxRuns && (ta.length < minRuns || (performance.now() - start) / 1e3 < budget)) {
    one(runA, ta);
    one(runB, tb);
  }
  const summary = (times) => {
    const s = times.slice(times.length >> 1).sort((x, y) => x - y);
    return { cold: times[0], settled: s[s.length >> 1], best: Math.min(...times), runs: times.length, isSettled: true };
  };
  return [summary(ta), summary(tb)];
}
// A timing in seconds per run -> per unit of work (unit = seconds per reported unit x count).
export const per = (t, unit) => ({
  cold: t.cold / unit, settled: t.settled / unit, best: t.best / unit,
  runs: t.runs, isSettled: t.isSettled,
});
export function stats(values) {
  const v = Float64Array.from(values).sort();
  return v.length ? { max: v[v.length - 1], median: v[v.length >> 1] } : { max: NaN, median: NaN };
}

// The native bench's JSON lines, keyed by "bench" (or "bench:key" when a line has a key).
export function readNative(file) {
  const native = {};
  if (!file) return native;
  for (const line of readFileSync(file, 'utf8').split('\n')) {
    if (!line.trim()) continue;
    const rec = JSON.parse(line);
    native[rec.key ? `${rec.bench}:${rec.key}` : rec.bench] = rec;
  }
  return native;
}

export function mulberry32(seed) {
  let a = seed >>> 0;
  return function next() {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1) >>> 0;
    t = ((t + Math.imul(t ^ (t >>> 7), t | 61)) >>> 0) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export const fmt = (v, d = 3) => (v === undefined || Number.isNaN(v) ? '-' : v.toPrecision(d));
export const fmtE = (v) => (v === undefined || Number.isNaN(v) ? '-' : v.toExponential(1));
export const ratio = (a, b) => (a && b ? `${(a / b).toFixed(2)}x` : '-');
export const pad = (s, n) => String(s).padEnd(n);
export const padL = (s, n) => String(s).padStart(n);

// The printed table: say() a line, head() the column titles, row() one timing with its
// ratio to a baseline row (best / best), target() a goal marked PASS or MISS.
export function createTable() {
  const lines = [];
  const targets = [];
  const say = (s = '') => lines.push(s);
  function row(name, r, base, baseName, extra = []) {
    if (!r) return say(`  ${pad(name, 34)} (not run)`);
    const cols = [
      pad(name, 34), padL(fmt(r.cold), 9), padL(fmt(r.settled), 9), padL(fmt(r.best), 9),
      padL(r.isSettled ? r.runs : `${r.runs}!`, 5), padL(base ? ratio(r.best, base.best) : '', 8),
      pad(base ? ` ${baseName}` : '', 8), ...extra,
    ];
    say(`  ${cols.join(' ')}`);
  }
  const head = (unit, extra = '') =>
    say(`  ${pad('', 34)} ${padL('cold', 9)} ${padL('settled', 9)} ${padL('best', 9)} ${padL('runs', 5)} ${padL('ratio', 8)} ${pad(' (vs)', 8)}${extra}   [${unit}]`);
  const target = (name, goal, value, pass) => targets.push({ name, goal, value: value || '(not measured)', pass: Boolean(pass) });
  const printTargets = () => {
    say('Targets');
    for (const t of targets) say(`  ${t.pass ? 'PASS' : 'MISS'}  ${pad(t.name, 42)} ${pad(t.goal, 20)} ${t.value}`);
  };
  return { lines, targets, say, row, head, target, printTargets };
}

// The package as a user loads it. A failed load becomes a note (the WASM rows stay empty):
// Emscripten prints its own abort text on a failed instantiation, kept out of the table.
export async function loadPackage(notes) {
  const { load } = await import('inbetween');
  const warn = console.warn, error = console.error;
  console.warn = console.error = () => {};
  try {
    return await load();
  } catch (e) {
    notes.push(`the WASM package failed to load, its rows are missing: ${String(e.message ?? e).slice(0, 200)}`);
    return null;
  } finally {
    console.warn = warn;
    console.error = error;
  }
}

// A peer's installed version (from its package.json).
export const version = (pkg) =>
  JSON.parse(readFileSync(new URL(`../../node_modules/${pkg}/package.json`, import.meta.url), 'utf8')).version;

// The lines a table of the early topics starts with: when and where it ran, the peers, a
// warning when other processes load the machine, and how to read the columns.
export function intro(say, title, startLoad, peers) {
  const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
  say(`${title}  ${new Date().toISOString().slice(0, 16).replace('T', ' ')} UTC  node ${process.version}  ` +
    `${os.cpus().length} cores (${cpu})  load avg ${os.loadavg()[0].toFixed(2)} (start ${startLoad.toFixed(2)})` +
    `${peers ? `  ${peers}` : ''}${quick ? '  QUICK' : ''}`);
  if (Math.max(startLoad, os.loadavg()[0]) > os.cpus().length)
    say(`WARNING: load average above ${os.cpus().length} (other processes are running): timings are noisy, rerun on a quiet machine`);
  say('times: cold = first run; settled = median of runs after two consecutive runs agreed within 3%; ' +
    'best = fastest settled run; runs! = never settled (median of the last 5)');
  say('ratio = this row\'s best time / the (vs) row\'s: < 1 means this row is faster. Ratios and targets use the best settled run,');
  say('the estimate least disturbed by other load on the machine (a disturbed run is only ever slower); median beside it.');
  say();
}

// Largest |a[i] - b[i]| (NaN without b).
export function maxDiff(a, b) {
  if (!b) return NaN;
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

// True when every timing exists and has a finite best time (a row that did not run is a MISS).
export const have = (...rs) => rs.every((r) => r && Number.isFinite(r.best));

// The table, its notes and the --json file: the same ending for every topic.
export function finish({ lines, say, printTargets }, { notes = [], jsonOut, native, results, sink }) {
  printTargets();
  for (const n of notes) say(`note: ${n}`);
  if (sink === 42.4242) say('');
  console.log(lines.join('\n'));
  if (jsonOut) {
    mkdirSync(dirname(jsonOut), { recursive: true });
    writeFileSync(jsonOut, JSON.stringify({ date: new Date().toISOString(), node: process.version,
      cores: os.cpus().length, cpu: os.cpus()[0]?.model, loadavg: os.loadavg(), native, results, table: lines }, null, 2));
  }
}

// What every early topic starts with: the --native lines, the --json path, the load average
// at the start (timings on a busy machine are not worth much), the results object (with its
// notes) and the package.
export async function start(results) {
  const run = { native: readNative(option('--native')), jsonOut: option('--json'), startLoad: os.loadavg()[0],
    results: { ...results, notes: [] } };
  run.ib = await loadPackage(run.results.notes);
  return run;
}
