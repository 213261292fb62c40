// SPDX-License-Identifier: MIT
// tests/browser/shape3d.test.mjs: the Shape 3D page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; WebGL2; the in-between view and the merged-topology
// view render more than the background; t = 0 puts every merged vertex on the cube (A);
// t, wireframe and method change the picture; the axial and star methods build; bad inputs
// (a vase for the star method, a torus for the sphere method) show the library's message;
// the bent tube (not star-shaped, not untangled by relaxation) morphs through the
// front/back split (Fig. 123); forcing central projection on it says why;
// URL round trip; a garbage URL falls back to the defaults; Play moves t; Reset; no leaks.
//
// Needs dist/inbetween.mjs with the shape3d API and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, statusText } from './harness.mjs';

const { url, openPage } = useBrowser();

async function goto(page, search = '') {
  await page.goto(url(`web/shape3d.html${search}`));
  await waitForReadyOrError(page, '__shape3dReady');
  await settle(page);
}
const st = (page) => page.evaluate(() => window.__shape3d.state);
const model = (page) => page.evaluate(() => window.__shape3d.model);

test('sphere mapping renders, reproduces A at t = 0, controls change the picture', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  assert.equal(await page.evaluate(() => window.__shape3d.webgl2()), true);
  assert.ok((await inkedShare(page, 'view')) > 0.05, 'drawn');
  const m = await model(page);
  assert.equal(m.method, 'sphere');
  assert.ok(m.intersections > 0 && m.vertexCount > 0);
  assert.equal(await page.locator('#label-right').isHidden(), false, 'merged topology view shown');
  await page.evaluate(() => window.__shape3d.setTime(0));
  await settle(page);
  const p0 = await page.evaluate(() => window.__shape3d.positions());
  for (let i = 0; i < p0.length; i += 3) {
    const c = Math.max(Math.abs(p0[i]), Math.abs(p0[i + 1]), Math.abs(p0[i + 2]));
    assert.ok(Math.abs(c - 0.7) < 1e-9, `merged vertex ${i / 3} off the cube at t = 0 (${c})`);
  }
  const at0 = await canvasPixels(page, 'view');
  await page.evaluate(() => window.__shape3d.setTime(1));
  await settle(page);
  const at1 = await canvasPixels(page, 'view');
  assert.notEqual(at0, at1, 't changes the picture');
  await page.check('input[data-key="wf"]');
  await settle(page);
  assert.notEqual(await canvasPixels(page, 'view'), at1, 'wireframe drawn');
  await page.uncheck('input[data-key="mg"]');
  await settle(page);
  assert.equal(await page.locator('#label-right').isHidden(), true);
  for (const method of ['star', 'axial']) {
    await page.selectOption('select[data-key="m"]', method);
    await settle(page);
    assert.equal((await model(page)).method, method);
    assert.equal(await statusText(page), '');
    assert.ok((await inkedShare(page, 'view')) > 0.03);
  }
  await page.selectOption('select[data-key="smp"]', 'contours');
  await settle(page);
  assert.equal((await model(page)).method, 'axial');
  assert.ok((await page.evaluate(() => window.__shape3d.liveInstances())) <= 1, 'previous interpolators disposed');
  assert.deepEqual(problems, []);
  await page.close();
});

test('bad inputs say why; URL round trip; garbage URL; play; reset', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?m=star&a=vase&dir=162');
  assert.match(await statusText(page), /^error: starInterpolator: meshA is not star-shaped/);
  assert.equal(await model(page), null);
  await page.selectOption('select[data-key="m"]', 'axial');
  await settle(page);
  assert.equal(await statusText(page), '', 'the vase works with axial slices');
  await page.selectOption('select[data-key="m"]', 'sphere');
  await page.selectOption('select[data-key="a"]', 'cube');
  await page.selectOption('select[data-key="b"]', 'torus');
  await settle(page);
  assert.match(await statusText(page), /meshB must be genus 0/);
  await page.selectOption('select[data-key="a"]', 'bent');
  await page.selectOption('select[data-key="b"]', 'star');
  await settle(page);
  assert.equal(await statusText(page), '', 'the bent tube maps by the front/back split');
  assert.equal((await model(page)).mappingA, 'split');
  assert.equal((await model(page)).mappingB, 'central');
  assert.ok((await inkedShare(page, 'view')) > 0.03);
  await page.selectOption('select[data-key="smap"]', 'central');
  await settle(page);
  assert.match(await statusText(page), /meshA is not star-shaped .*central projection needs a star-shaped mesh/);
  await page.selectOption('select[data-key="smap"]', 'auto');
  await page.selectOption('select[data-key="a"]', 'cube');

  await page.selectOption('select[data-key="b"]', 'character');
  await page.selectOption('select[data-key="m"]', 'star');
  await page.evaluate(() => window.__shape3d.setTime(0.25));
  await page.evaluate(() => window.__shape3d.flushUrl());
  const saved = await st(page);
  await page.goto(page.url());
  await waitForReadyOrError(page, '__shape3dReady');
  await settle(page);
  assert.deepEqual(await st(page), saved, 'state survives a reload through the URL');
  assert.equal((await model(page)).method, 'star');

  await goto(page, '?m=bogus&t=7&dir=x');
  const d = await st(page);
  assert.equal(d.m, 'sphere');
  assert.equal(d.t, 1, 't=7 clamped to the slider end');
  assert.equal(d.dir, 2562);

  const t0 = (await st(page)).t;
  await page.click('#play');
  await page.waitForTimeout(400);
  await page.click('#play');
  assert.notEqual((await st(page)).t, t0, 'play moves t');

  await page.selectOption('select[data-key="m"]', 'axial');
  await page.click('#reset');
  await settle(page);
  assert.equal((await st(page)).m, 'sphere');
  assert.ok((await page.evaluate(() => window.__shape3d.liveInstances())) <= 1);
  assert.deepEqual(problems, []);
  await page.close();
});
