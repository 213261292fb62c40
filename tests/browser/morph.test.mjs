// SPDX-License-Identifier: MIT
// tests/browser/morph.test.mjs: the Morph page in headless Chromium (playwright-core).
//
// Checks: no console or page errors; the default faces, their warps and the morph are drawn;
// t changes the morph (t = 0 shows image A, t = 1 image B); drawing a line in A then in B
// adds a matched pair (and the URL); the mesh mode from the URL, dragging a grid point;
// a zero-length line from the URL shows the library's message; PNG and WebM export download;
// a user image through the file picker; at 1024 x 1024 the pool draws feature and mesh
// frames split across its workers (frame times printed);
// Play moves t; Reset; live C++ objects stay bounded; undo / redo of line and grid edits
// (Ctrl+Z, Ctrl+Shift+Z, the buttons); on a phone (CDP touch) a swipe over an editor scrolls,
// a touch on an endpoint or a grid point drags it, a tap adds a line, Draw lets a finger draw.
//
// Needs dist/inbetween.mjs with the morph API and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, waitForReadyOrError, settle, canvasPixels, inkedShare, statusText, scrollAtRest, scrollOffset, scrollHome, touchScreen } from './harness.mjs';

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

test('undo / redo: line pairs, Delete, grid drags and the grid size (keys and buttons)', async () => {
  const { page, problems } = await openPage();
  await goto(page);
  const L0 = (await st(page)).L;
  await dragIn(page, 'A', [0.1, 0.9], [0.2, 0.95]);
  await dragIn(page, 'B', [0.12, 0.88], [0.25, 0.93]);
  assert.equal((await model(page)).complete, 11);
  await page.keyboard.press('Control+z');
  await settle(page);
  let m = await model(page);
  assert.deepEqual([m.pairs, m.pending], [11, 1], 'Ctrl+Z takes the match in B away');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await st(page)).L, L0, 'Ctrl+Z again: the lines as loaded');
  assert.equal((await model(page)).pairs, 10);
  await page.keyboard.press('Control+Shift+z');
  await page.keyboard.press('Control+Shift+z');
  await settle(page);
  assert.equal((await model(page)).complete, 11, 'Ctrl+Shift+Z twice redoes both');
  // Dragging an endpoint is one step.
  const L1 = (await st(page)).L;
  await dragIn(page, 'A', [L0[2][0], L0[2][1]], [L0[2][0], L0[2][1] - 0.1]);
  assert.ok((await st(page)).L[2][1] < L0[2][1] - 0.05, 'endpoint dragged');
  await page.click('button.undo');
  await settle(page);
  assert.deepEqual((await st(page)).L, L1, 'the Undo button puts the endpoint back');
  // Delete selected is undoable.
  await page.click('button.redo');
  const L2 = (await st(page)).L[2];
  await dragIn(page, 'A', [L2[0], L2[1]], [L2[0], L2[1]]);  // a click on its start selects pair 3
  await page.click('#delete-line');
  await settle(page);
  assert.equal((await model(page)).pairs, 10);
  await page.click('button.undo');
  await settle(page);
  assert.equal((await model(page)).pairs, 11, 'Undo brings the deleted pair back');

  // Mesh: a grid drag, then a new grid size, each one step.
  await page.selectOption('select[data-key="m"]', 'mesh');
  await settle(page);
  const g0 = (await model(page)).grid;
  const q = g0.A[6];
  await dragIn(page, 'A', q, [q[0] + 0.06, q[1] + 0.04]);
  assert.ok(Math.abs((await model(page)).grid.A[6][0] - (q[0] + 0.06)) < 0.01, 'grid point dragged');
  const size0 = await page.evaluate(() => window.__morph.undoSize);
  await page.evaluate(() => {
    const r = document.querySelector('input[data-key="gc"]');
    r.value = '7';
    r.dispatchEvent(new Event('input', { bubbles: true }));
    r.dispatchEvent(new Event('change', { bubbles: true }));
  });
  await page.waitForFunction(() => window.__morph.state.gc === 7 && window.__morph.model.grid.A.length === 35);
  await page.waitForFunction((n) => window.__morph.undoSize === n + 1, size0);  // the slider's change commits after its event
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.equal((await st(page)).gc, 5, 'Ctrl+Z: the grid size back to 5');
  assert.equal(await page.inputValue('input[data-key="gc"]'), '5', 'and its slider');
  assert.ok(Math.abs((await model(page)).grid.A[6][0] - (q[0] + 0.06)) < 0.01, 'with the dragged point');
  assert.equal((await model(page)).error, '');
  await page.keyboard.press('Control+z');
  await settle(page);
  assert.deepEqual((await model(page)).grid, g0, 'Ctrl+Z: the grid before the drag');
  assert.deepEqual(problems, []);
  await page.close();
});

// A normalized point of editor `which` at least `px` CSS pixels from every line of its image
// (the page's own lines), scanning from the bottom left.
async function emptySpot(page, which, px = 40) {
  return page.evaluate(([w, m]) => {
    const key = w === 'A' ? 0 : 4;
    const width = document.getElementById(`edit${w}`).getBoundingClientRect().width;
    const segs = window.__morph.state.L.map((r) => [[r[key], r[key + 1]], [r[key + 2], r[key + 3]]]);
    const dist = (p, [a, b]) => {
      const vx = b[0] - a[0], vy = b[1] - a[1], l2 = vx * vx + vy * vy;
      const u = l2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / l2)) : 0;
      return Math.hypot(p[0] - a[0] - u * vx, p[1] - a[1] - u * vy);
    };
    for (let y = 0.95; y > 0.05; y -= 0.05) {
      for (let x = 0.1; x < 0.9; x += 0.05) {
        if (segs.every((sg) => dist([x, y], sg) * width > m)) return [x, y];
      }
    }
    return null;
  }, [which, px]);
}
const screenIn = (page, which, p) => page.evaluate(([w, q]) => window.__morph.toScreen(w, q), [which, p]);
const scrolled = scrollOffset;

test('phone: a swipe over an editor scrolls, a touch on an endpoint drags, a tap adds a line, Draw draws; grid points drag', async () => {
  const { page, problems } = await openPage();
  await page.setViewportSize({ width: 390, height: 844 });
  await goto(page);
  const touch = await touchScreen(page);
  const s0 = await st(page);
  const spot = await emptySpot(page, 'A');
  assert.ok(spot, 'editor A has an empty spot');
  const [sx, sy] = await screenIn(page, 'A', spot);
  const y0 = await scrolled(page);
  await touch(Array.from({ length: 10 }, (_, k) => [sx, sy - 12 * k]));
  const y1 = await scrollAtRest(page, y0);
  assert.ok(y1 > y0 + 20, `the page scrolled (${y0} -> ${y1})`);
  await settle(page);
  assert.deepEqual(await st(page), s0, 'the swipe edited nothing');
  assert.equal((await model(page)).pairs, 10);

  // A touch on the start of line 3 (the nose) in A drags it up, without scrolling.
  await scrollHome(page);
  await settle(page);
  const width = await page.evaluate(() => document.getElementById('editA').getBoundingClientRect().width);
  const [hx, hy] = await screenIn(page, 'A', [s0.L[2][0], s0.L[2][1]]);
  await touch(Array.from({ length: 6 }, (_, k) => [hx, hy - 4 * k]));
  await settle(page);
  const s1 = await st(page);
  assert.ok(Math.abs(s1.L[2][1] - (s0.L[2][1] - 20 / width)) < 0.01, `endpoint dragged up: ${s0.L[2][1]} -> ${s1.L[2][1]}`);
  assert.equal(s1.L[2][0], s0.L[2][0]);
  assert.equal(await scrolled(page), 0, 'the drag did not scroll');

  // A tap in A adds a line centred there, a tap in B its match; Undo takes the match away.
  const tapA = await emptySpot(page, 'A');
  await touch([await screenIn(page, 'A', tapA)]);
  await settle(page);
  let m = await model(page);
  assert.deepEqual([m.pairs, m.pending], [11, 1], 'the tap in A added a line');
  const tapB = await emptySpot(page, 'B');
  await touch([await screenIn(page, 'B', tapB)]);
  await settle(page);
  const s2 = await st(page);
  assert.equal(s2.L.length, 11, 'the tap in B matched it');
  const added = s2.L[10];
  assert.ok(Math.abs((added[0] + added[2]) / 2 - tapA[0]) < 0.01 && Math.abs(added[1] - tapA[1]) < 0.01, `centred on the tap: ${added}`);
  assert.ok(Math.abs(added[2] - added[0] - 0.12) < 0.002, `0.12 long: ${added}`);
  await page.click('button.undo');
  await settle(page);
  m = await model(page);
  assert.deepEqual([m.pairs, m.pending], [11, 1], 'Undo: the match is gone');

  // Draw on: a finger stroke over empty canvas draws the match in B instead of scrolling.
  await page.click('#draw-lock');
  assert.equal(await page.getAttribute('#draw-lock', 'aria-pressed'), 'true');
  await scrollHome(page);
  await settle(page);
  const [bx, by] = await screenIn(page, 'B', tapB);
  await touch(Array.from({ length: 8 }, (_, k) => [bx + 3 * k, by - 6 * k]));
  await settle(page);
  assert.equal((await model(page)).complete, 11, 'the stroke drew the match');
  assert.equal(await scrolled(page), 0, 'drawing did not scroll');
  await page.click('#draw-lock');

  // Mesh: a swipe from a cell's middle scrolls, a touch on grid point 6 drags it.
  await page.selectOption('select[data-key="m"]', 'mesh');
  await settle(page);
  const g0 = (await model(page)).grid;
  const [cx, cy] = await screenIn(page, 'A', [0.125, 0.375]);
  const y2 = await scrolled(page);
  await touch(Array.from({ length: 10 }, (_, k) => [cx, cy - 12 * k]));
  const y3 = await scrollAtRest(page, y2);
  assert.ok(y3 > y2 + 20, `mesh: the page scrolled (${y2} -> ${y3})`);
  await settle(page);
  assert.deepEqual((await model(page)).grid, g0, 'the swipe moved no grid point');
  await scrollHome(page);
  await settle(page);
  const [gx, gy] = await screenIn(page, 'A', g0.A[6]);
  await touch(Array.from({ length: 6 }, (_, k) => [gx + 4 * k, gy]));
  await settle(page);
  const g1 = (await model(page)).grid;
  assert.ok(Math.abs(g1.A[6][0] - (g0.A[6][0] + 20 / width)) < 0.01, `grid point dragged: ${g0.A[6]} -> ${g1.A[6]}`);
  assert.equal(await scrolled(page), 0);
  assert.deepEqual(problems, []);
  await page.close();
});

// The frame maths alone, in a module worker of this page (the package's load(), one thread):
// the page's lines on two size x size images, best of `runs` for the whole frame and for
// each half of the rows (the part each of two workers computes), in ms.
const frameMaths = async (page, size, runs) => page.evaluate(async ([n, count, L]) => {
  const src = `
    import { load } from '${new URL('/wasm/js/index.js', location.href)}';
    onmessage = async ({ data: [n, count, L] }) => {
      const ib = await load();
      const img = (k) => {
        const d = new Uint8ClampedArray(4 * n * n);
        for (let i = 0; i < n * n; i++) {
          const x = i % n, y = (i / n) | 0;
          d[4 * i] = (x + k * y) & 255; d[4 * i + 1] = (y * 3) & 255; d[4 * i + 2] = ((x ^ y) * k) & 255; d[4 * i + 3] = 255;
        }
        return { width: n, height: n, data: d };
      };
      const s = n - 1;
      const lines = L.map((r) => [[[r[0] * s, r[1] * s], [r[2] * s, r[3] * s]], [[r[4] * s, r[5] * s], [r[6] * s, r[7] * s]]]);
      const m = ib.featureMorph(img(1), img(2), lines);
      const best = (f) => { let b = Infinity; for (let i = 0; i < count; i++) { const t0 = performance.now(); f(); b = Math.min(b, performance.now() - t0); } return b; };
      const out = new Uint8ClampedArray(4 * n * n);
      const whole = best(() => m.frame(0.5, out));
      const half = new Uint8ClampedArray(4 * n * (n >> 1));  // reused, as out is: a fresh array costs its page faults
      const top = best(() => m.frameRows(0.5, 0, n >> 1, half)), bottom = best(() => m.frameRows(0.5, n >> 1, n, half));
      m.dispose();
      postMessage({ whole, top, bottom });
    };`;
  const w = new Worker(URL.createObjectURL(new Blob([src], { type: 'text/javascript' })), { type: 'module' });
  const r = await new Promise((resolve, reject) => {
    w.onmessage = (e) => resolve(e.data);
    w.onerror = (e) => reject(new Error(e.message));
    w.postMessage([n, count, L]);
  });
  w.terminate();
  return r;
}, [size, runs, (await st(page)).L]);

test('1024 x 1024 on the pool: frame times and fps while playing (printed, with the frame maths alone)', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?size=1024');
  const threads = await page.evaluate(() => window.__morph.threads);
  const isolated = await page.evaluate(() => crossOriginIsolated);
  await page.evaluate(() => window.__morph.play());
  await page.waitForTimeout(6000);  // the first frames build the pool's morphs: let them pass
  const stats = await page.evaluate(() => window.__morph.frameStats);
  const sub = await page.textContent('#frame-times');
  const shown = await page.isVisible('#frame-times');
  await page.evaluate(() => window.__morph.pause());
  await settle(page);
  const maths = await frameMaths(page, 1024, 5);
  const twoThreads = Math.max(maths.top, maths.bottom);
  const { loadavg } = await import('node:os');
  console.log(`# Morph page 1024^2, ${threads} pool workers (crossOriginIsolated ${isolated}), load average ${loadavg()[0].toFixed(1)}:\n` +
    `#   frame maths alone (one worker): whole frame ${maths.whole.toFixed(1)} ms, half the rows ${maths.top.toFixed(1)} / ${maths.bottom.toFixed(1)} ms\n` +
    `#   playing: frame from the pool ${stats.frameMs.toFixed(1)} ms (maths ~${twoThreads.toFixed(1)} + rows to and from the workers ~${(stats.frameMs - twoThreads).toFixed(1)}), ` +
    `draw ${stats.drawMs.toFixed(1)} ms, ${stats.fps} fps (${stats.frames} frames logged)\n` +
    `#   30 fps needs <= 33.3 ms a frame: ${twoThreads > 33.3 ? 'the maths alone is over it on 2 threads' : 'the maths allows it'}; shown under the pictures: "${sub}"`);
  assert.equal(stats.threads, threads);
  assert.ok(stats.frames >= 5 && stats.fps >= 1, `the pool drew frames while playing: ${JSON.stringify(stats)}`);
  assert.ok(Number.isFinite(stats.frameMs) && Number.isFinite(stats.drawMs), JSON.stringify(stats));
  assert.ok(shown, 'the frame times are shown while playing');
  assert.match(sub, /^1024 x 1024 on \d+ threads?: frame [\d.]+ ms · draw [\d.]+ ms · \d+ fps$/);
  assert.equal(await page.isVisible('#frame-times'), false, 'hidden once paused');
  // The times are printed, not asserted (a timing comparison flakes under load; speed goals
  // live in the morph bench); that bands of rows join into the frame is frameRows' own test.
  assert.deepEqual(problems, []);
});

test('1024 x 1024 mesh morph on the pool: split by columns while playing (frame times printed)', async () => {
  const { page, problems } = await openPage();
  await goto(page, '?size=1024&m=mesh');
  const threads = await page.evaluate(() => window.__morph.threads);
  await page.evaluate(() => window.__morph.play());
  await page.waitForTimeout(4000);
  const stats = await page.evaluate(() => window.__morph.frameStats);
  const sub = await page.textContent('#frame-times');
  await page.evaluate(() => window.__morph.pause());
  await settle(page);
  const { loadavg } = await import('node:os');
  console.log(`# Morph page 1024^2 mesh morph, ${threads} pool workers, load average ${loadavg()[0].toFixed(1)}: ` +
    `frame from the pool ${stats.frameMs.toFixed(1)} ms, draw ${stats.drawMs.toFixed(1)} ms, ${stats.fps} fps (${stats.frames} frames logged)`);
  // The mesh frame is split across the pool's workers too, and the line says so.
  assert.equal(stats.threads, threads);
  assert.ok(stats.frames >= 3 && stats.fps >= 1, `the pool drew mesh frames while playing: ${JSON.stringify(stats)}`);
  assert.match(sub, new RegExp(`^1024 x 1024 on ${threads} threads?: frame [\\d.]+ ms · draw [\\d.]+ ms · \\d+ fps$`));
  // Paused: the warps are drawn beside the frame.
  for (const id of ['warpA', 'warpB', 'result']) assert.ok((await inkedShare(page, id)) > 0.5, `${id} drawn`);
  assert.equal((await model(page)).error, '');
  assert.deepEqual(problems, []);
});
