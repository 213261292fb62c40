// SPDX-License-Identifier: MIT
// tests/browser/morph.test.mjs: the Morph page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; the default faces, their warps and the morph are drawn;
// t changes the morph (t = 0 shows image A, t = 1 image B); drawing a line in A then in B
// adds a matched pair (and the URL); the mesh mode from the URL, dragging a grid point;
// a zero-length line from the URL shows the library's message; PNG and WebM export download;
// a user image through the file picker;
// Play moves t; Reset; live C++ objects stay bounded.
//
// Needs dist/inbetween.mjs with the morph API and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, statusText } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/morph.html${search}`));
  await waitForReadyOrError(page, '__morphReady');
  await settle(page);
}
const st = (page) => page.evaluate(() => window.__morph.state);
const model = (page) => page.evaluate(() => window.__morph.model);
const pixel = (page, id, x, y) => page.evaluate(([i, a, b]) => window.__morph.pixel(i, a, b), [id, x, y]);

async function dragIn(page, which, from, to) {
  const [x0, y0] = await page.evaluate(([w, p]) => window.__morph.toScreen(w, p), [which, from]);
  const [x1, y1] = await page.evaluate(([w, p]) => window.__morph.toScreen(w, p), [which, to]);
  await page.mouse.move(x0, y0);
  await page.mouse.down();
  for (let k = 1; k <= 6; k++) await page.mouse.move(x0 + ((x1 - x0) * k) / 6, y0 + ((y1 - y0) * k) / 6);
  await page.mouse.up();
  await settle(page);
}

test('draws the default morph; t = 0 / 1 show the images; drawing a line pair; URL', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  for (const id of ['editA', 'editB', 'warpA', 'warpB', 'result'])
    assert.ok((await inkedShare(page, id)) > 0.5, `${id} drawn`);
  let m = await model(page);
  assert.equal(m.method, 'lines');
  assert.equal(m.complete, 10);
  assert.equal(m.error, '');
  // The first frame builds the morph: its time is labelled cold; the next frame's is not.
  assert.equal(m.cold, true);
  assert.match(await page.textContent('#subR'), /ms \(cold: includes building the morph\)$/);
  await page.evaluate(() => window.__morph.setTime(0.4));
  await settle(page);
  assert.equal((await model(page)).cold, false);
  assert.match(await page.textContent('#subR'), /^t = 0\.40 · [\d.]+ ms$/);
  await page.evaluate(() => window.__morph.setTime(0.5));
  await settle(page);
  const mid = await canvasPixels(page, 'result');
  // t = 0: the result is image A (the cat's green eye at (0.38, 0.5)); t = 1: image B.
  await page.evaluate(() => window.__morph.setTime(0));
  const eye = await pixel(page, 'result', Math.round(0.36 * 255), Math.round(0.5 * 255));
  assert.ok(eye[1] > eye[0] && eye[1] > 150, `cat eye is green at t = 0: ${eye}`);
  assert.notEqual(await canvasPixels(page, 'result'), mid);
  await page.evaluate(() => window.__morph.setTime(1));
  const bg = await pixel(page, 'result', 4, 4);
  assert.ok(bg[0] > bg[2] + 20, `fox background is warm at t = 1: ${bg}`);
  await page.evaluate(() => window.__morph.setTime(0.5));
  assert.equal(await canvasPixels(page, 'result'), mid, 'back at t = 0.5: the same frame');

  // A new line in A (on the cat's forehead), then its match in B.
  await dragIn(page, 'A', [0.1, 0.9], [0.2, 0.95]);
  m = await model(page);
  assert.equal(m.pairs, 11);
  assert.equal(m.pending, 1);
  assert.match(await statusText(page), /matching line in B/);
  await dragIn(page, 'B', [0.12, 0.88], [0.25, 0.93]);
  m = await model(page);
  assert.equal(m.complete, 11);
  assert.notEqual(await canvasPixels(page, 'result'), mid, 'the new pair changes the morph');
  await page.evaluate(() => window.__morph.flushUrl());
  const L = new URL(page.url()).searchParams.get('L');
  assert.equal(L.split(';').length, 11);
  assert.match(L, /0\.1,0\.9,0\.2,0\.95,0\.12,0\.88,0\.25,0\.93$/);
  // Reload from the URL: the same pairs and frame.
  const frame = await canvasPixels(page, 'result');
  await goto(page, new URL(page.url()).search);
  assert.equal((await model(page)).complete, 11);
  assert.equal(await canvasPixels(page, 'result'), frame);
  assert.deepEqual(problems, []);
  await page.close();
});

test('mesh mode from the URL; dragging a grid point; options change the frame', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?m=mesh&t=0.4&gc=4&gr=4');
  const s = await st(page);
  assert.equal(s.m, 'mesh');
  assert.equal(s.t, 0.4);
  let m = await model(page);
  assert.equal(m.grid.A.length, 16);
  assert.equal(m.error, '');
  assert.ok((await inkedShare(page, 'result')) > 0.5);
  const before = await canvasPixels(page, 'result');
  const p = m.grid.B[5];
  await dragIn(page, 'B', p, [p[0] + 0.08, p[1] + 0.05]);
  m = await model(page);
  assert.ok(Math.abs(m.grid.B[5][0] - (p[0] + 0.08)) < 0.01, `grid point moved: ${m.grid.B[5]}`);
  assert.notEqual(await canvasPixels(page, 'result'), before);
  await page.evaluate(() => window.__morph.flushUrl());
  assert.ok(new URL(page.url()).searchParams.get('gb'), 'gb in the URL');
  // Back to lines; relative mode changes the morph.
  await page.selectOption('select[data-key="m"]', 'lines');
  await settle(page);
  const abs = await canvasPixels(page, 'result');
  await page.selectOption('select[data-key="mode"]', 'relative');
  await settle(page);
  assert.notEqual(await canvasPixels(page, 'result'), abs);
  assert.ok((await page.evaluate(() => window.__morph.liveInstances())) <= 1, 'one morph alive');
  assert.deepEqual(problems, []);
  await page.close();
});

test('bad input shows the library message; export; play; reset', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?L=0.5,0.5,0.5,0.5,0.2,0.2,0.4,0.4');
  assert.match(await statusText(page), /^error: featureMorph: lines\[0\]\.a has zero length/);
  // A garbage URL value falls back to the default; a size that is no option reads as the
  // nearest one.
  await goto(page, '?t=banana&size=300');
  const s = await st(page);
  assert.equal(s.t, 0.5);
  assert.equal(s.size, 256);
  assert.equal(await page.evaluate(() => document.getElementById('result').width), 256, 'the output canvas is the working size');
  // PNG export downloads a file.
  const [png] = await Promise.all([page.waitForEvent('download'), page.click('#export-png')]);
  assert.match(png.suggestedFilename(), /^morph-t0\.50\.png$/);
  // WebM export (MediaRecorder) over a short morph.
  await page.evaluate(() => { window.__morph.setTime(0.5); });
  await page.evaluate(() => { const i = document.querySelector('input[data-key="dur"]'); i.value = '0.5'; i.dispatchEvent(new Event('input')); });
  const [webm] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }), page.click('#export-webm')]);
  assert.equal(webm.suggestedFilename(), 'morph.webm');
  const exp = await page.evaluate(() => window.__morph.lastExport);
  assert.ok(exp && exp.bytes > 0 && /webm/.test(exp.type), JSON.stringify(exp));
  // Play moves t.
  await page.evaluate(() => window.__morph.setTime(0.1));
  await page.click('#play');
  await page.waitForTimeout(300);
  assert.equal(await page.evaluate(() => window.__morph.playing), true);
  await page.click('#play');
  assert.notEqual((await st(page)).t, 0.1);
  // A user image through the file picker: a 2 x 1 PNG (red, blue) made by the page's canvas.
  const png64 = await page.evaluate(() => {
    const c = document.createElement('canvas');
    c.width = 2; c.height = 1;
    const x = c.getContext('2d');
    x.fillStyle = '#ff0000'; x.fillRect(0, 0, 1, 1);
    x.fillStyle = '#0000ff'; x.fillRect(1, 0, 1, 1);
    return c.toDataURL('image/png').split(',')[1];
  });
  await page.setInputFiles('#fileB', { name: 'two.png', mimeType: 'image/png', buffer: Buffer.from(png64, 'base64') });
  await page.waitForFunction(() => /Loaded two\.png as image B/.test(document.getElementById('status').textContent));
  await page.evaluate(() => window.__morph.setTime(1));
  const left = await pixel(page, 'result', 10, 128), right = await pixel(page, 'result', 245, 128);
  assert.ok(left[0] > 150 && left[2] < 100, `left half red: ${left}`);
  assert.ok(right[2] > 150 && right[0] < 100, `right half blue: ${right}`);
  await page.click('#reset');
  await settle(page);
  assert.equal((await st(page)).t, 0.5);
  assert.equal((await model(page)).complete, 10);
  assert.ok((await page.evaluate(() => window.__morph.liveInstances())) <= 1);
  assert.deepEqual(problems, []);
  await page.close();
});
