// SPDX-License-Identifier: MIT
// tests/browser/controls.test.mjs: every page's controls and URL keys agree.
//
// For each demo page: every slider (input[type=range][data-key]) has the range of its URL
// key's field (so a shared link can hold no value the control cannot show, and a value
// outside it is clamped to what the control shows), and every select's options are the
// field's values. Then a link with values outside the controls' ranges (the ones a visitor
// found: Morph size=300, Curves n=80, Surface seed=500, Shape 3D dir=40962) opens with the
// values clamped, the address rewritten and the one-line notice shown.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle } from './harness.mjs';

const { url, openPage } = useBrowser();

const PAGES = [
  ['curves', '__curvesReady'], ['speed', '__speedReady'], ['smoothing', '__smoothingReady'],
  ['shapes', '__shapesReady'], ['deform2d', '__deform2dReady'], ['morph', '__morphReady'],
  ['orientation', '__orientationReady'], ['camera', '__cameraReady'], ['surface', '__surfaceReady'],
  ['deform3d', '__deform3dReady'], ['shape3d', '__shape3dReady'],
];

// Every control of the page against the schema's field: [] when they agree.
const mismatches = (page) => page.evaluate(() => {
  const schema = window.__urlSchema;
  const out = [];
  for (const input of document.querySelectorAll('input[type="range"][data-key]')) {
    const k = input.dataset.key;
    const f = schema[k];
    if (!f) continue;  // a view setting the URL does not keep
    if ('min' in f) {
      if (Number(input.min) !== f.min || Number(input.max) !== f.max) {
        out.push(`${k}: slider ${input.min}..${input.max}, URL ${f.min}..${f.max}`);
      }
    } else {
      out.push(`${k}: a slider whose URL field has no range`);
    }
  }
  for (const sel of document.querySelectorAll('select[data-key]')) {
    const k = sel.dataset.key;
    const f = schema[k];
    if (!f || !f.values) continue;
    const opts = [...sel.options].map((o) => o.value).sort();
    const vals = f.values.map(String).sort();
    if (JSON.stringify(opts) !== JSON.stringify(vals)) out.push(`${k}: select [${opts}], URL [${vals}]`);
  }
  return out;
});

test('every slider and select has the range / values of its URL key', async () => {
  const { page, problems } = await openPage();
  const found = [];
  for (const [name, hook] of PAGES) {
    await page.goto(url(`web/${name}.html`));
    await waitForReadyOrError(page, hook);
    for (const m of await mismatches(page)) found.push(`${name}: ${m}`);
  }
  assert.deepEqual(found, []);
  assert.deepEqual(problems, []);
  await page.close();
});

test('values outside the controls are clamped, the address rewritten, a notice shown', async () => {
  const { page, problems } = await openPage();
  const cases = [
    ['morph', '__morphReady', '?size=300&n=3', { size: 256 }, /size=300 is now 256/],
    ['curves', '__curvesReady', '?n=80', { n: 60 }, /n=80 is now 60/],
    ['surface', '__surfaceReady', '?seed=500', { seed: 60 }, /seed=500 is now 60/],
    ['shape3d', '__shape3dReady', '?dir=40962', { dir: 10242 }, /dir=40962 is now 10242/],
  ];
  for (const [name, hook, search, expect, text] of cases) {
    await page.goto(url(`web/${name}.html${search}`));
    await waitForReadyOrError(page, hook);
    await settle(page);
    const report = await page.evaluate(() => window.__urlReport);
    for (const [k, v] of Object.entries(expect)) {
      assert.ok(report.clamped.includes(k), `${name}: ${k} reported clamped`);
      const def = await page.evaluate((key) => window.__urlSchema[key].def, k);
      const inUrl = new URLSearchParams(new URL(page.url()).search).get(k);
      assert.equal(inUrl === null ? def : Number(inUrl), v, `${name}: the address holds ${k}=${v} (or nothing for the default)`);
      // The control shows the clamped value.
      const shown = await page.evaluate((key) => document.querySelector(`[data-key="${key}"]`)?.value, k);
      assert.equal(Number(shown), v, `${name}: control ${k}`);
    }
    assert.match(await page.locator('#url-notice').textContent(), text, `${name}: notice`);
  }
  // A clean link shows no notice.
  await page.goto(url('web/morph.html'));
  await waitForReadyOrError(page, '__morphReady');
  assert.equal(await page.locator('#url-notice').count(), 0);
  assert.deepEqual(problems, []);
  await page.close();
});
