// SPDX-License-Identifier: MIT
// The Curves page's teaching extras in the browser: each toggle (tangent and acceleration,
// curvature comb, de Casteljau, basis functions) draws (pixels change where it draws, the
// basis plot has ink), goes into the URL, and switching them all off gives back the very
// same picture; the drawn comb tooth and the de Casteljau point sit where the maths puts them;
// on a phone the card's toggles work by tap and the basis plot fits the screen. The maths
// itself is checked in tests/node/curves-extras.test.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, assertSamePixels } from './harness.mjs';

const { url, openPage } = useBrowser();
const KEYS = ['tv', 'comb', 'dc', 'basis'];

// The stage's 3 x 3 pixels (RGBA) around the world point p (a 1 px tooth is anti-aliased).
const pixelAt = (page, p) => page.evaluate((q) => {
  const [x, y] = window.__curves.toScreen(q);
  const c = document.getElementById('stage');
  const r = c.width / c.getBoundingClientRect().width;
  return Array.from(c.getContext('2d').getImageData(Math.round(x * r) - 1, Math.round(y * r) - 1, 3, 3).data);
}, p);
const differ = (a, b) => {
  for (let k = 0; k < a.length; k += 4) {
    if (Math.abs(a[k] - b[k % b.length]) + Math.abs(a[k + 1] - b[(k + 1) % b.length]) + Math.abs(a[k + 2] - b[(k + 2) % b.length]) > 24) return true;
  }
  return false;
};

test('Curves extras: each toggle draws, is in the URL, and off restores the picture', async () => {
  const { page, problems } = await openPage();
  try {
    await page.goto(url('web/curves.html'));
    await waitForReadyOrError(page, '__curvesReady');
    await settle(page);
    const plain = await canvasPixels(page, 'stage');
    assert.equal(await page.evaluate(() => window.__curves.model.extras), null);
    assert.equal(await page.isVisible('#basis'), false);
    // the comb's long teeth: their middles have no ink without the comb, and ink with it
    const open = async (q) => {
      await page.goto(url(`web/curves.html${q}`));
      await waitForReadyOrError(page, '__curvesReady');
      await settle(page);
    };
    await open('?comb=1');
    const mids = await page.evaluate(() => {
      const { base, tip } = window.__curves.model.extras.comb;
      const out = [];
      for (let i = 0; i < base.length / 2; i++) {
        const a = window.__curves.toScreen([base[2 * i], base[2 * i + 1]]), b = window.__curves.toScreen([tip[2 * i], tip[2 * i + 1]]);
        if (Math.hypot(b[0] - a[0], b[1] - a[1]) > 16) out.push([(base[2 * i] + tip[2 * i]) / 2, (base[2 * i + 1] + tip[2 * i + 1]) / 2]);
      }
      return out;
    });
    const withComb = [];
    for (const m of mids) withComb.push(await pixelAt(page, m));
    await open('');
    let changed = 0;
    for (const [i, m] of mids.entries()) if (differ(await pixelAt(page, m), withComb[i])) changed++;
    assert.ok(mids.length >= 10 && changed >= 0.9 * mids.length, `${changed} of ${mids.length} long teeth drawn where the maths puts them`);

    let before = plain;
    for (const key of KEYS) {
      await page.click(`#sec-point input[data-key="${key}"]`);
      await settle(page);
      const now = await canvasPixels(page, 'stage');
      if (key === 'basis') {
        assert.ok(await page.isVisible('#basis'), 'the basis plot is shown');
        assert.ok(await inkedShare(page, 'basis') > 0.01, 'the basis plot has ink');
      } else {
        assert.notEqual(now, before, `${key} changes the stage`);
      }
      before = now;
    }
    const extras = await page.evaluate(() => {
      const e = window.__curves.model.extras;
      return { last: e.dc.levels[e.dc.levels.length - 1][0], p: e.at.p, sums: e.basis.us.map((_, j) => e.basis.points.reduce((a, w) => a + w[j], 0)) };
    });
    assert.ok(Math.hypot(extras.last[0] - extras.p[0], extras.last[1] - extras.p[1]) < 1e-9, 'de Casteljau ends at P(u)');
    assert.ok(differ(await pixelAt(page, extras.p), [253, 253, 251, 255]), 'the point at u is drawn');
    for (const s of extras.sums) assert.ok(Math.abs(s - 1) < 1e-9, `the weights sum to ${s}`);
    await page.evaluate(() => window.__curves.flushUrl());
    const search = new URL(page.url()).searchParams;
    for (const key of KEYS) assert.equal(search.get(key), '1', `${key} in the URL`);
    // the u slider moves the point: the readout follows
    const readout = await page.textContent('#point-readout');
    await page.fill('#sec-point input[type="range"]', '0.8');
    await settle(page);
    assert.notEqual(await page.textContent('#point-readout'), readout);
    await page.fill('#sec-point input[type="range"]', '0.35');
    for (const key of KEYS) await page.click(`#sec-point input[data-key="${key}"]`);
    await settle(page);
    assertSamePixels(await canvasPixels(page, 'stage'), plain, 'all extras off');
    assert.equal(await page.isVisible('#basis'), false);
    assert.deepEqual(problems, []);
  } finally {
    await page.close();
  }
});

test('Curves extras on a phone: tap the toggles, the basis plot fits the screen', async () => {
  const { page, problems } = await openPage();
  try {
    await page.setViewportSize({ width: 390, height: 844 });
    await page.goto(url('web/curves.html?f=bspline&degree=2'));
    await waitForReadyOrError(page, '__curvesReady');
    for (const key of ['basis', 'comb']) {
      const box = await page.locator(`#sec-point input[data-key="${key}"]`).boundingBox();
      assert.ok(box && box.width > 0, `${key} toggle visible`);
      await page.locator(`#sec-point input[data-key="${key}"]`).scrollIntoViewIfNeeded();
      await page.click(`#sec-point input[data-key="${key}"]`);
    }
    await settle(page);
    const box = await page.locator('#basis').boundingBox();
    assert.ok(box.width > 200 && box.x >= 0 && box.x + box.width <= 390, `basis plot ${JSON.stringify(box)} within the screen`);
    assert.ok(await inkedShare(page, 'basis') > 0.01);
    assert.ok(await page.evaluate(() => window.__curves.model.extras.basis.points.length === window.__curves.state.p.length));
    assert.deepEqual(problems, []);
  } finally {
    await page.close();
  }
});
