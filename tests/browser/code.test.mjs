// SPDX-License-Identifier: MIT
// "This state as code" (kit/code.js) on every demo page: for each page in its default state
// and in a state given by the URL, the test opens the page's code card (a click on its
// summary, as a visitor does), takes the code from its textarea, runs it in Node against the
// built package (an `inbetween` package folder linking this repository: dist/ and wasm/js/)
// and compares what the code computes with what the page computed for its drawing (the
// page's test hook, evaluated at the page's own sample positions). Code that throws, names
// another function, or computes other numbers fails.
import { describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync, symlinkSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { after } from 'node:test';
import { useBrowser, waitForReadyOrError, settle } from './harness.mjs';
import { CODE_PAGES } from './code-pages.mjs';

const ROOT = resolve(fileURLToPath(new URL('../..', import.meta.url)));
const browser = useBrowser();

// A folder where `import ... from 'inbetween'` finds this repository, as after npm install.
const dir = mkdtempSync(join(tmpdir(), 'inbetween-code-'));
mkdirSync(join(dir, 'node_modules'));
symlinkSync(ROOT, join(dir, 'node_modules', 'inbetween'), 'dir');
after(() => rmSync(dir, { recursive: true, force: true }));

// One folder per snippet (beside the snippet: its own modules, such as Morph's images.js).
let serial = 0;
const nextFolder = () => {
  const sub = join(dir, `snippet-${++serial}`);
  mkdirSync(sub);
  return sub;
};

// Runs the snippet as an ES module in folder and returns the bindings it defines (names),
// with what it printed (console.log is collected while the module runs).
async function runSnippet(folder, text, names) {
  const file = join(folder, 'snippet.mjs');
  writeFileSync(file, `${text}\nexport { ${names.join(', ')} };\n`);
  const printed = [];
  const log = console.log;
  console.log = (...args) => printed.push(args);
  try {
    const m = await import(pathToFileURL(file).href);
    return { m, printed };
  } finally {
    console.log = log;
  }
}

// The Morph snippet's `import { A, B } from './images.js'`: the page's own two images.
function writeImages(folder, { size, A, B }) {
  const img = (bytes) => `{ width: ${size}, height: ${size}, data: Uint8ClampedArray.from(${JSON.stringify(bytes)}) }`;
  writeFileSync(join(folder, 'images.js'), `export const A = ${img(A)};\nexport const B = ${img(B)};\n`);
}

// Every number of got within tol (relative to max(1, |want|)) of want, recursively.
export function assertClose(got, want, tol, where) {
  if (typeof want === 'number') {
    assert.equal(typeof got, 'number', `${where}: ${got} is not a number`);
    assert.ok(Math.abs(got - want) <= tol * Math.max(1, Math.abs(want)), `${where}: code ${got}, page ${want}`);
    return;
  }
  if (Array.isArray(want)) {
    assert.ok(Array.isArray(got), `${where}: not an array`);
    assert.equal(got.length, want.length, `${where}: length`);
    want.forEach((w, i) => assertClose(got[i], w, tol, `${where}[${i}]`));
    return;
  }
  if (want && typeof want === 'object') {
    for (const k of Object.keys(want)) assertClose(got[k], want[k], tol, `${where}.${k}`);
    return;
  }
  assert.deepEqual(got, want, where);
}

// INBETWEEN_CODE_PAGES=curves,speed runs those pages only.
const only = process.env.INBETWEEN_CODE_PAGES?.split(',');

describe('this state as code', () => {
  for (const spec of CODE_PAGES.filter((p) => !only || only.includes(p.path.replace('.html', '')))) {
    for (const state of spec.states) {
      test(`${spec.path}${state}: the code runs and computes what the page shows`, async () => {
        const { page, problems } = await browser.openPage();
        try {
          await page.goto(browser.url(`web/${spec.path}${state}`));
          await waitForReadyOrError(page, spec.ready);
          if (spec.prepare) await spec.prepare(page);
          await settle(page);
          await page.click('#code-panel summary');
          // the card fills its text on the details' toggle event (a task after the click)
          await page.waitForFunction(() => document.querySelector('#code-panel textarea').value !== '');
          const text = await page.locator('#code-panel textarea').inputValue();
          assert.match(text, /^import \{ load \} from 'inbetween';\n/);
          assert.match(text, /\nconst ib = await load\(\);\n/);
          const shown = await page.evaluate(spec.page);
          const folder = nextFolder();
          if (spec.images) writeImages(folder, await spec.images(page));
          // optional bindings: those the snippet defines in this state (Curves' dashed `compare`)
          const names = [...spec.names, ...(spec.optional ?? []).filter((n) => new RegExp(`\\bconst ${n}\\b`).test(text))];
          const { m, printed } = await runSnippet(folder, text, names);
          const computed = await spec.node(m, shown);
          assertClose(computed, shown.want ?? shown, spec.tol ?? 1e-9, spec.path);
          assert.ok(printed.length > 0, 'the snippet prints its results');
          assert.deepEqual(problems, []);
        } finally {
          await page.close();
        }
      });
    }
  }
});
