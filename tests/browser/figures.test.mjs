// SPDX-License-Identifier: MIT
// tests/browser/figures.test.mjs: the figure index (web/figures.html, web/figures.json) and
// every figure state it links to, in headless Chromium.
//
// Checks: the list holds exactly the figure numbers of the method text, in order, with the
// method text's captions (parsed from the seed file here, so the list is not copied into
// the test); every docs link and thumbnail exists (thumbnails <= 1.5 MB in all); the index
// shows one entry per figure, searches by number and by caption words, moves with the
// keyboard and fits a 390 px phone; every linked page opens in its figure's state with no
// unknown or rejected URL key (the kit's window.__urlReport), no change of state by the
// page itself (flushing the page's URL keeps the figure note, which goes at the first state
// that differs from the one read), the "Fig. N" note and its link back, no error, and ink
// on its canvases; the note goes when the user changes something.
//
// The pages are opened three at a time. The method text is not part of the repository: it is
// read from INBETWEEN_METHOD_TEXT, else from ../shared/seeds/ beside the repository when that
// exists (a development checkout). Without it (a fresh clone in CI) the comparison with its
// captions is skipped, saying so, and the list is checked against the chapter's range,
// FIGURE 28 to FIGURE 124 (97 figures).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { useBrowser, settle } from './harness.mjs';

const { url, openPage } = useBrowser();

const methodText = process.env.INBETWEEN_METHOD_TEXT
  || new URL('../../../shared/seeds/000_5969a5be29c13429.txt', import.meta.url).pathname;
const haveMethodText = Boolean(process.env.INBETWEEN_METHOD_TEXT) || existsSync(methodText);
const webDir = new URL('../../web/', import.meta.url);
const data = JSON.parse(readFileSync(new URL('figures.json', webDir), 'utf8'));
const figures = data.figures;

function methodFigures() {
  assert.ok(existsSync(methodText), `method text not found at ${methodText} (set INBETWEEN_METHOD_TEXT)`);
  const text = readFileSync(methodText, 'utf8');
  return [...text.matchAll(/^FIGURE (\d+)\.\s*(.*)$/gm)].map((m) => ({ n: Number(m[1]), caption: m[2].trim() }));
}

const href = (f) => `web/${f.page}?${f.state ? `${f.state}&` : ''}figure=${f.n}`;

test('the list has exactly the figures of the method text, in order, with their captions',
  { skip: !haveMethodText && `no method text at ${methodText} (set INBETWEEN_METHOD_TEXT)` }, () => {
  const method = methodFigures();
  assert.ok(method.length > 0, 'no FIGURE lines in the method text');
  assert.deepEqual(figures.map((f) => f.n), method.map((f) => f.n));
  for (const [i, f] of figures.entries()) assert.equal(f.caption, method[i].caption, `caption of Fig. ${f.n}`);
});

test('one entry per figure of the chapter (28 to 124, in order), each well formed', () => {
  assert.deepEqual(figures.map((f) => f.n), Array.from({ length: 97 }, (_, i) => 28 + i));
  assert.equal(new Set(figures.map((f) => f.n)).size, figures.length, 'a figure number twice');
  for (const f of figures) {
    assert.ok(typeof f.caption === 'string' && f.caption.length > 0, `Fig. ${f.n}: caption`);
    assert.ok(['live', 'view', 'code'].includes(f.kind), `Fig. ${f.n}: kind ${f.kind}`);
    assert.ok(f.title && f.look, `Fig. ${f.n}: title and description`);
    if (f.kind !== 'code') assert.ok(f.page && typeof f.state === 'string', `Fig. ${f.n}: page and state`);
    if (f.kind === 'view') assert.equal(f.page, 'figview.html', `Fig. ${f.n}`);
    if (f.kind === 'code') assert.ok(f.source?.length && f.source.every((s) => s.href && s.label), `Fig. ${f.n}: source links`);
    if (f.state) assert.ok(!new URLSearchParams(f.state).has('figure'), `Fig. ${f.n}: the kit adds the figure key`);
  }
});

test('docs links resolve and every thumbnail exists, small in total', async () => {
  const hrefs = [...new Set(figures.flatMap((f) => (f.source || []).map((s) => s.href)))];
  for (const h of hrefs) {
    const res = await fetch(url(h.replace(/^\//, '')));
    assert.equal(res.status, 200, `${h}: HTTP ${res.status}`);
  }
  let total = 0;
  for (const f of figures.filter((g) => g.page)) {
    const file = new URL(`thumbs/fig-${f.n}.png`, webDir);
    assert.ok(existsSync(file), `no thumbnail for Fig. ${f.n} (node scripts/thumbnails.mjs ${f.n})`);
    const bytes = readFileSync(file);
    assert.equal(bytes.subarray(1, 4).toString('latin1'), 'PNG', `thumbs/fig-${f.n}.png is not a PNG`);
    total += statSync(file).size;
  }
  assert.ok(total <= 1.5 * 1024 * 1024, `thumbnails take ${(total / 1024).toFixed(0)} KiB`);
});

test('the index: one entry per figure, search, keyboard, landing-page link', async () => {
  const { page, problems } = await openPage();
  await page.goto(url());
  await page.locator('a[href="figures.html"]').click();
  await page.waitForFunction(() => window.__figuresReady === true);
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), figures.map((f) => f.n));
  assert.equal(await page.locator('li.fig').count(), figures.length);
  // Each entry: its number, a thumbnail that loaded, and the link to its state.
  const f51 = figures.find((f) => f.n === 51);
  const entry = page.locator('#fig-51');
  assert.match(await entry.innerText(), /Fig\. 51/);
  assert.equal(await entry.locator('a.open').getAttribute('href'), href(f51).slice(4));
  await entry.scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelector('#fig-51 img').complete);
  assert.ok(await entry.locator('img').evaluate((img) => img.naturalWidth > 0), 'thumbnail of Fig. 51 did not load');

  // Search by number (numbers starting with the digits) and by words (all of them).
  const search = page.locator('#search');
  await search.fill('51');
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), [51]);
  await search.fill('12');
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), figures.map((f) => f.n).filter((n) => String(n).startsWith('12')));
  const withWords = (words) => figures.filter((f) => words.every((w) => `${f.title} ${f.caption} ${f.look}`.toLowerCase().includes(w))).map((f) => f.n);
  await search.fill('tent');
  assert.ok(withWords(['tent']).includes(72) && withWords(['tent']).includes(73), `tent: ${withWords(['tent'])}`);
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), withWords(['tent']));
  await search.fill('Sample data smoothed');
  const sample = withWords(['sample', 'data', 'smoothed']);
  assert.ok(sample.includes(63) && sample.includes(73) && !sample.includes(62), `sample data smoothed: ${sample}`);
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), sample);
  await search.fill('no such figure words');
  assert.deepEqual(await page.evaluate(() => window.__figures.visible()), []);
  assert.equal(await page.locator('#empty').isVisible(), true);
  await search.press('Escape');
  assert.equal((await page.evaluate(() => window.__figures.visible())).length, figures.length);

  // Keyboard: "/" to the search box, arrows through the entries, Enter opens one.
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('/');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'search');
  await page.keyboard.type('frenet');
  const frenet = await page.evaluate(() => window.__figures.visible());
  assert.ok(frenet.length >= 2, `frenet: ${frenet}`);
  await page.keyboard.press('ArrowDown');
  assert.equal(await page.evaluate(() => window.__figures.current()), frenet[0]);
  await page.keyboard.press('ArrowDown');
  assert.equal(await page.evaluate(() => window.__figures.current()), frenet[1]);
  assert.equal(await page.evaluate(() => document.activeElement.closest('li')?.id), `fig-${frenet[1]}`);
  await page.keyboard.press('ArrowUp');
  assert.equal(await page.evaluate(() => window.__figures.current()), frenet[0]);
  const target = figures.find((f) => f.n === frenet[0]);
  await page.keyboard.press('Enter');
  await page.waitForURL((u) => u.pathname.endsWith(`/web/${target.page}`));
  await page.waitForFunction(() => document.body.dataset.ready === 'true', null, { timeout: 30000 });
  assert.equal(await page.evaluate(() => document.body.dataset.figure), String(target.n));

  // The note's link goes back to the index with that entry selected.
  await page.locator('#figure-note a').click();
  await page.waitForFunction(() => window.__figuresReady === true);
  assert.equal(await page.evaluate(() => window.__figures.current()), target.n);
  assert.deepEqual(problems, []);
  await page.close();
});

test('the index on a 390 x 844 phone: one column, nothing wider than the screen', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto(url('web/figures.html'));
  await page.waitForFunction(() => window.__figuresReady === true);
  const layout = await page.evaluate(() => {
    const items = [...document.querySelectorAll('li.fig')].slice(0, 3).map((li) => li.getBoundingClientRect());
    return { scroll: document.documentElement.scrollWidth, lefts: items.map((r) => Math.round(r.left)), right: Math.max(...items.map((r) => r.right)) };
  });
  assert.ok(layout.scroll <= 390, `page is ${layout.scroll} px wide`);
  assert.equal(new Set(layout.lefts).size, 1, `entries side by side: ${layout.lefts}`);
  assert.ok(layout.right <= 390, `entry reaches ${layout.right} px`);
  assert.deepEqual(problems, []);
  await page.close();
});

// Share of pixels that differ from the page background over all canvases of the stage,
// WebGL ones included (their drawing buffers are preserved).
const stageInk = (page) => page.evaluate(() => {
  let inked = 0;
  let total = 0;
  for (const src of document.querySelectorAll('.stage canvas')) {
    if (!src.width || !src.height) continue;
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    for (let k = 0; k < d.length; k += 4) {
      total++;
      if (d[k + 3] > 0 && Math.abs(d[k] - 253) + Math.abs(d[k + 1] - 253) + Math.abs(d[k + 2] - 251) > 24) inked++;
    }
  }
  return total ? inked / total : 0;
});

const hookOf = (pageFile) => `__${pageFile.replace(/\.html$/, '')}`;

async function checkFigure(f) {
  const { page, problems } = await openPage();
  try {
    await page.goto(url(href(f)));
    await page.waitForFunction(() => document.body.dataset.ready, null, { timeout: 60000 });
    await settle(page);
    const where = `Fig. ${f.n} (${href(f)})`;
    const status = await page.evaluate(() => {
      const el = document.getElementById('status');
      return { ready: document.body.dataset.ready, kind: el?.dataset.kind, text: el?.hidden ? '' : el?.textContent };
    });
    assert.equal(status.ready, 'true', `${where}: page failed: ${status.text}`);
    assert.notEqual(status.kind, 'error', `${where}: error shown: ${status.text}`);
    assert.deepEqual(await page.evaluate(() => window.__urlReport), { unknown: [], rejected: [], clamped: [] }, `${where}: URL keys`);
    // The page keeps the state it read: writing its URL now changes nothing.
    const hook = hookOf(f.page);
    assert.equal(await page.evaluate((h) => typeof window[h]?.flushUrl, hook), 'function', `${where}: no ${hook}.flushUrl`);
    await page.evaluate((h) => window[h].flushUrl(), hook);
    assert.equal(await page.evaluate(() => document.body.dataset.figure), String(f.n), `${where}: the page changed its state after reading it`);
    const search = new URLSearchParams(new URL(page.url()).search);
    assert.equal(search.get('figure'), String(f.n), `${where}: figure key dropped`);
    const note = await page.locator('#figure-note').innerText();
    assert.ok(note.startsWith(`Fig. ${f.n}`), `${where}: note "${note}"`);
    assert.equal(await page.locator('#figure-note a').getAttribute('href'), `figures.html#fig-${f.n}`);
    const ink = await stageInk(page);
    assert.ok(ink > 0.002, `${where}: stage nearly blank (${(100 * ink).toFixed(2)}% inked)`);
    assert.deepEqual(problems, [], `${where}: console`);
  } finally {
    await page.close();
  }
}

test('every linked figure state opens as written, shows its figure and draws', async () => {
  const todo = figures.filter((f) => f.page);
  const failures = [];
  let next = 0;
  const worker = async () => {
    while (next < todo.length) {
      const f = todo[next++];
      try {
        await checkFigure(f);
      } catch (err) {
        failures.push(err.message);
      }
    }
  };
  await Promise.all([worker(), worker(), worker()]);
  assert.deepEqual(failures, []);
});

test('the note goes when the user changes something, with the figure key', async () => {
  const { page, problems } = await openPage();
  const f31 = figures.find((f) => f.n === 31);
  await page.goto(url(href(f31)));
  await page.waitForFunction(() => window.__curvesReady === true);
  await page.waitForFunction(() => /Fig\. 31: \S/.test(document.getElementById('figure-note')?.innerText || ''));
  const before = await page.evaluate(() => window.__curves.state);
  // Dots n: one step up with the keyboard.
  await page.locator('#sec-spacing input[type=range]').focus();
  await page.keyboard.press('ArrowRight');
  await page.evaluate(() => window.__curves.flushUrl());
  const after = await page.evaluate(() => window.__curves.state);
  assert.equal(after.n, before.n + 1);
  assert.equal(await page.locator('#figure-note').count(), 0);
  assert.equal(await page.evaluate(() => document.body.dataset.figure), undefined);
  const search = new URLSearchParams(new URL(page.url()).search);
  assert.equal(search.has('figure'), false);
  assert.equal(search.get('n'), String(before.n + 1));
  assert.equal(search.get('f'), 'bezier');
  assert.deepEqual(problems, []);
  await page.close();
});
