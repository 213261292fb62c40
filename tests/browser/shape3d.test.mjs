// SPDX-License-Identifier: MIT
// tests/browser/shape3d.test.mjs: the Shape 3D page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; WebGL2; the in-between view and the merged-topology
// view render more than the background; t = 0 puts every merged vertex on the cube (A);
// t, wireframe and method change the picture; the axial and star methods build; pairs that
// cannot work (a vase for the star method, a torus for the sphere method) are greyed out with
// the reason as tooltip, a URL asking for one says why in UI words, and a forced one keeps
// the last good mesh; objects A and B are drawn beside the in-between; the labels cover no
// drawn pixel at 1280 px and on a 390 px phone; an idle page draws no frame; the bent tube
// (not star-shaped, not untangled by relaxation) morphs through the front/back split
// (Fig. 123), and central projection is greyed out for it;
// URL round trip; a garbage URL falls back to the defaults; Play moves t; Reset; no leaks.
//
// Needs dist/inbetween.mjs with the shape3d API and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, assertLabelsClear, statusText, assertIdle } from './harness.mjs';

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
    // The new object reaches the screen a frame or two after its build (shape3d.js puts a
    // result on screen over two tasks): wait for it, up to 5 s.
    let ink = 0;
    for (let k = 0; k < 50 && ink <= 0.03; k++) {
      if (k > 0) await page.waitForTimeout(100);
      ink = await inkedShare(page, 'view');
    }
    console.log(`# ${method}: inked share ${ink.toFixed(3)}`);
    assert.ok(ink > 0.03, `${method}: the object is drawn (inked share ${ink})`);
  }
  await page.selectOption('select[data-key="smp"]', 'contours');
  await settle(page);
  assert.equal((await model(page)).method, 'axial');
  assert.ok((await page.evaluate(() => window.__shape3d.liveInstances())) <= 1, 'previous interpolators disposed');
  assert.deepEqual(problems, []);
  await page.close();
});

test('pairs that cannot work are greyed out with the reason; the last good mesh stays', async () => {
  const { page, problems } = await openPage();
  // A URL can still ask for a pair that cannot work: the page says why in UI words.
  await goto(page, '?m=star&a=vase&dir=162');
  const err = await statusText(page);
  assert.match(err, /^error: The vase is not star-shaped/);
  assert.doesNotMatch(err, /meshA|starInterpolator|\d{8}/, 'no raw library text');
  assert.equal(await model(page), null);
  const keys = await page.evaluate(() => window.__shape3d.keyVertexCounts());
  assert.ok(keys.a > 0 && keys.b > 0, 'objects A and B are drawn beside the in-between');
  // The star method is marked as the reason; the other methods are open.
  assert.match(await page.evaluate(() => window.__shape3d.optionTitle('m', 'star')), /vase is not star-shaped/);
  assert.equal(await page.evaluate(() => window.__shape3d.optionDisabled('m', 'axial')), false);
  await page.selectOption('select[data-key="m"]', 'axial');
  await settle(page);
  assert.equal(await statusText(page), '', 'the vase works with axial slices');
  // Sphere mapping: the torus (genus 1) is greyed out for both objects, with the reason.
  await page.selectOption('select[data-key="m"]', 'sphere');
  await page.selectOption('select[data-key="a"]', 'cube');
  await settle(page);
  for (const key of ['a', 'b']) {
    assert.equal(await page.evaluate((k) => window.__shape3d.optionDisabled(k, 'torus'), key), true, `${key}: torus disabled`);
    assert.match(await page.evaluate((k) => window.__shape3d.optionTitle(k, 'torus'), key), /hole \(genus 1\)/);
  }
  assert.equal(await page.evaluate(() => window.__shape3d.optionDisabled('b', 'vase')), false, 'the vase maps by relaxation');
  // Star method: every non-star-shaped object is greyed out (the library's kernel test).
  await page.selectOption('select[data-key="m"]', 'star');
  await settle(page);
  const greyed = await page.evaluate(() => ['cube', 'sphere', 'star', 'spiky', 'character', 'vase', 'bent', 'cylinder', 'torus']
    .filter((o) => window.__shape3d.optionDisabled('b', o)));
  assert.deepEqual(greyed, ['vase', 'bent', 'torus']);
  await page.selectOption('select[data-key="m"]', 'sphere');
  await settle(page);
  // Forced there anyway (as a URL would): the last good in-between stays on screen.
  const before = await page.evaluate(() => window.__shape3d.shownPair());
  const positions = await page.evaluate(() => window.__shape3d.positions().length);
  await page.evaluate(() => {
    const sel = document.querySelector('select[data-key="b"]');
    sel.value = 'torus';
    sel.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await settle(page);
  assert.match(await statusText(page), /torus has a hole .*last good in-between/);
  assert.deepEqual(await page.evaluate(() => window.__shape3d.shownPair()), before);
  assert.equal(await page.evaluate(() => window.__shape3d.positions().length), positions);
  assert.ok((await inkedShare(page, 'view')) > 0.05, 'still drawn');
  await page.selectOption('select[data-key="b"]', 'star');
  await page.selectOption('select[data-key="a"]', 'bent');
  await settle(page);
  assert.equal(await statusText(page), '', 'the bent tube maps by the front/back split');
  assert.equal((await model(page)).mappingA, 'split');
  assert.equal((await model(page)).mappingB, 'central');
  assert.ok((await inkedShare(page, 'view')) > 0.03);
  assert.equal(await page.evaluate(() => window.__shape3d.optionDisabled('smap', 'central')), true);
  assert.match(await page.evaluate(() => window.__shape3d.optionTitle('smap', 'central')), /Central projection needs a star-shaped object; the bent tube is not/);
  await page.selectOption('select[data-key="a"]', 'cube');
  assert.deepEqual(problems, []);
  await page.close();
});

test('labels never cover the views (desktop and phone); idle page draws nothing', async () => {
  const { page, problems } = await openPage();
  for (const size of [{ width: 1280, height: 900 }, { width: 390, height: 844 }]) {
    await page.setViewportSize(size);
    await goto(page);
    await page.evaluate(() => new Promise((r) => setTimeout(r, 100)));
    await settle(page);
    await assertLabelsClear(page, 'view', ['#label-left', '#label-right', '#label-a', '#label-b'], `${size.width}px`);
    const cells = await page.evaluate(() => window.__shape3d.cells());
    for (const k of ['a', 'b']) {
      const share = await page.evaluate(([c]) => {
        const src = document.getElementById('view');
        const cv = document.createElement('canvas');
        cv.width = src.width; cv.height = src.height;
        const ctx = cv.getContext('2d');
        ctx.drawImage(src, 0, 0);
        const d = ctx.getImageData(c.x, c.y, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 253) + Math.abs(d[i + 1] - 253) + Math.abs(d[i + 2] - 251) > 24) n++;
        return n / (d.length / 4);
      }, [cells[k]]);
      assert.ok(share > 0.02, `object ${k} drawn in its view (${share})`);
    }
  }
  await assertIdle(page, 'Shape 3D', { poke: () => page.evaluate(() => window.__shape3d.setTime(0.2)) });
  assert.deepEqual(problems, []);
  await page.close();
});

test('URL round trip; garbage URL; play; reset', async () => {
  const { page, problems } = await openPage();
  await goto(page);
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
