// Hostile-input suite: every export of the package's .d.ts (functions of the API interfaces,
// methods of the classes) is called with seeded mutations of one valid call (see
// hostile/cases.mjs for the classes of input, hostile/worker.mjs for the verdicts). Each case
// runs in a worker under a timeout (no answer = hang; the worker is replaced). The suite
// fails on any verdict other than clean and accepted, and when an export has no cases.
//
//   HOSTILE_SEED=n     another seed (default 15)
//   HOSTILE_CASES=n    cases per export (default 16)
// Budget: the whole file in <= 2 minutes on the 2-core machine (measured ~1 min).
import assert from 'node:assert/strict';
import { test } from 'node:test';
import { Worker } from 'node:worker_threads';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { CALLS } from './hostile/calls.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const dtsDir = path.join(here, '../../wasm/js');
const SEED = Number(process.env.HOSTILE_SEED ?? 15);
const CASES = Number(process.env.HOSTILE_CASES ?? 16);
const TIMEOUT_MS = 5000;
const WORKERS = 2;
const BUDGET_MS = 120_000;

// Every callable member the .d.ts files declare: `name` for the API interfaces (ib.name),
// `quaternion.name` for QuaternionFunctions, `Class.name` for classes (a base class's
// methods under its own name). The files are
// hand-written in one style (one member per line, two-space indents), read line by line.
function declaredExports() {
  const names = new Set();
  for (const file of fs.readdirSync(dtsDir).filter((f) => f.endsWith('.d.ts'))) {
    let prefix = null;
    let depth = 0;
    let comment = false;
    for (const line of fs.readFileSync(path.join(dtsDir, file), 'utf8').split('\n')) {
      if (depth === 0) {
        const m = /^(?:export )?(?:declare )?(?:abstract )?(interface|class) (\w+)/.exec(line);
        // A declaration's `extends` list may run over several lines before its brace.
        if (m || /^\S/.test(line)) prefix = !m ? null
          : m[1] === 'class' ? `${m[2]}.`
            : /Api$/.test(m[2]) || m[2] === 'Inbetween' ? ''
              : m[2] === 'QuaternionFunctions' ? 'quaternion.' : null;
      } else if (depth === 1 && prefix !== null && !comment) {
        const m = /^  (\w+)\??(?:<[^(]*>)?\(/.exec(line);
        if (m && m[1] !== 'constructor') names.add(prefix + m[1]);
      }
      if (/^\s*\/\*/.test(line) && !/\*\//.test(line)) comment = true;
      else if (comment && /\*\//.test(line)) comment = false;
      if (!comment) depth += (line.replace(/\/\/.*$/, '').match(/\{/g) ?? []).length - (line.replace(/\/\/.*$/, '').match(/\}/g) ?? []).length;
    }
  }
  return [...names].sort();
}

test('every export of the .d.ts has hostile cases (and no case names a missing export)', () => {
  const declared = declaredExports();
  assert.ok(declared.length > 150, `only ${declared.length} exports found in the .d.ts files`);
  const missing = declared.filter((n) => !(n in CALLS));
  assert.deepEqual(missing, [], `exports with no hostile cases: ${missing.join(', ')}`);
  const stale = Object.keys(CALLS).filter((n) => !declared.includes(n));
  assert.deepEqual(stale, [], `cases for names the .d.ts does not declare: ${stale.join(', ')}`);
});

function startWorker() {
  const w = new Worker(new URL('./hostile/worker.mjs', import.meta.url));
  const ready = new Promise((resolve, reject) => {
    w.once('message', () => resolve());
    w.once('error', reject);
  });
  return { w, ready };
}

async function runAll(cases) {
  const results = [];
  let next = 0;
  async function lane() {
    let { w, ready } = startWorker();
    await ready;
    while (next < cases.length) {
      const c = cases[next++];
      const r = await new Promise((resolve) => {
        let mutation;
        const done = (m) => { clearTimeout(timer); w.off('message', onMessage); w.off('error', onError); resolve(m); };
        const timer = setTimeout(() => done({ ...c, mutation, cls: 'hang', detail: `no answer in ${TIMEOUT_MS} ms` }), TIMEOUT_MS);
        const onMessage = (m) => { if (m.started) mutation = m.started; else done(m); };
        const onError = (e) => done({ ...c, mutation, cls: 'leak', detail: `worker died: ${e.message}` });
        w.on('message', onMessage);
        w.on('error', onError);
        w.postMessage(c);
      });
      results.push(r);
      if (r.cls === 'hang' || /worker died/.test(r.detail ?? '')) {
        w.removeAllListeners();
        await w.terminate();
        ({ w, ready } = startWorker());
        await ready;
      }
    }
    await w.terminate();
  }
  await Promise.all(Array.from({ length: WORKERS }, lane));
  return results;
}

test(`hostile inputs: only clean errors and accepted calls (seed ${SEED}, ${CASES} cases per export)`, { timeout: BUDGET_MS * 2 }, async () => {
  const t0 = Date.now();
  const cases = [];
  for (const name of Object.keys(CALLS)) for (let index = 0; index < CASES; index++) cases.push({ name, index, count: CASES, seed: SEED });
  const results = (await runAll(cases)).filter((r) => r.cls !== 'none');
  const counts = {};
  for (const r of results) counts[r.cls] = (counts[r.cls] ?? 0) + 1;
  const bad = results.filter((r) => r.cls !== 'clean' && r.cls !== 'accepted');
  const ms = Date.now() - t0;
  console.log(`hostile: ${results.length} cases in ${ms} ms: ${JSON.stringify(counts)}`);
  if (process.env.HOSTILE_JSON) fs.writeFileSync(process.env.HOSTILE_JSON, JSON.stringify(results, null, 1));
  const lines = bad.slice(0, 60).map((r) => `  ${r.cls}  ${r.name}  ${r.mutation ?? ''}  ${r.detail ?? ''}`);
  assert.equal(bad.length, 0, `${bad.length} hostile cases neither clean nor accepted:\n${lines.join('\n')}`);
  assert.ok(ms <= BUDGET_MS, `the hostile suite took ${ms} ms, over its ${BUDGET_MS} ms budget`);
});
