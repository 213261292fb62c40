// SPDX-License-Identifier: MIT
// tests/browser/loading.test.mjs: how the playground server hands out the WebAssembly, and
// that a page fetches it as its own file: dist/inbetween.wasm is application/wasm with
// Cache-Control: no-cache and an ETag (a matching If-None-Match gets 304, a stale one the
// file), so Chromium can keep it and its compiled code between visits; the playground's
// pages load it with one fetch of /dist/inbetween.wasm; a second visit revalidates (304 or
// the HTTP cache) instead of downloading it again.
//
// Needs dist/inbetween.wasm (scripts/build-wasm.sh) and /usr/bin/chromium.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { statSync } from 'node:fs';
import { useBrowser, waitForReady } from './harness.mjs';

const { url, openPage } = useBrowser();
const WASM_BYTES = statSync(new URL('../../dist/inbetween.wasm', import.meta.url)).size;

test('server: .wasm as application/wasm, cacheable with an ETag, 304 when unchanged', async () => {
  const get = (p, headers = {}) => fetch(url().replace(/\/$/, '') + p, { headers });
  const r = await get('/dist/inbetween.wasm');
  assert.equal(r.status, 200);
  assert.equal(r.headers.get('content-type'), 'application/wasm');
  assert.equal(r.headers.get('cache-control'), 'no-cache');
  const etag = r.headers.get('etag');
  assert.match(etag, /^"[0-9a-f]+-[0-9a-f]+"$/);
  assert.equal((await r.arrayBuffer()).byteLength, WASM_BYTES);
  const again = await get('/dist/inbetween.wasm', { 'If-None-Match': etag });
  assert.equal(again.status, 304);
  assert.equal((await again.arrayBuffer()).byteLength, 0);
  assert.equal((await get('/dist/inbetween.wasm', { 'If-None-Match': '"0-0"' })).status, 200);
  // The glue and the JS layer stay no-store (edits show on reload).
  assert.equal((await get('/dist/inbetween.mjs')).headers.get('cache-control'), 'no-store');
});

test('a playground page fetches /dist/inbetween.wasm once; the second visit does not download it again', async () => {
  const { page, problems } = await openPage();
  const visits = [[], []];
  let visit = 0;
  page.on('response', async (r) => {
    if (r.url().endsWith('/dist/inbetween.wasm')) visits[visit].push({ status: r.status(), type: r.headers()['content-type'] });
  });
  const wasmBytes = [];
  page.on('requestfinished', async (req) => {
    if (req.url().endsWith('/dist/inbetween.wasm')) wasmBytes.push((await req.sizes()).responseBodySize);
  });
  await page.goto(url('web/curves.html'));
  await waitForReady(page, '__curvesReady');
  visit = 1;
  await page.goto(url('web/speed.html'));
  await waitForReady(page, '__speedReady');
  assert.equal(visits[0].length, 1, 'first visit: one fetch of the .wasm');
  assert.equal(visits[0][0].status, 200);
  assert.equal(visits[0][0].type, 'application/wasm');
  // Second page: served from the HTTP cache after revalidation (304, no body) or straight
  // from the cache (no request at all): never the 1 MB again.
  assert.ok(visits[1].length <= 1);
  if (visits[1].length === 1) assert.ok([200, 304].includes(visits[1][0].status));
  assert.equal(wasmBytes[0], WASM_BYTES, 'the first visit downloads the whole file');
  if (wasmBytes.length > 1) assert.equal(wasmBytes[1], 0, 'the second visit downloads no body');
  assert.deepEqual(problems, []);
  await page.close();
});
