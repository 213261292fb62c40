// SPDX-License-Identifier: MIT
// Every ```js browser block of README.md and docs/*.md runs as written in Chromium: a blank
// page with the playground's import map ("inbetween" -> /wasm/js/index.js) imports the block
// as a module; any exception, console.error or failed request fails the test.
// (The ```js Node programs: tests/node/docs.test.mjs.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser } from './harness.mjs';
import { allBlocks, slug, where } from '../node/docblocks.mjs';

const blocks = allBlocks().filter((b) => b.kind === 'browser');
const { url, openPage } = useBrowser();

test('the docs have ```js browser blocks to run', () => {
  assert.ok(blocks.length >= 1, 'no ```js browser block found in README.md or docs/*.md');
});

for (const b of blocks) {
  test(`${where(b)}: the \`\`\`js browser block runs as written`, async () => {
    const { page, problems } = await openPage();
    try {
      const base = url(`__docs/${slug(b)}`);
      await page.route(`${base}.html`, (route) => route.fulfill({
        contentType: 'text/html',
        body: `<!doctype html><meta charset="utf-8"><title>${where(b)}</title>
<script type="importmap">{ "imports": { "inbetween": "/wasm/js/index.js" } }</script>
<body><script type="module">
import(${JSON.stringify(`${base}.mjs`)}).then(
  () => { window.__docBlock = 'ok'; },
  (e) => { window.__docBlock = 'error: ' + (e && e.stack || e); });
</script></body>`,
      }));
      await page.route(`${base}.mjs`, (route) => route.fulfill({ contentType: 'text/javascript', body: b.code }));
      await page.goto(`${base}.html`);
      await page.waitForFunction(() => window.__docBlock !== undefined, null, { timeout: 30000 });
      const result = await page.evaluate(() => window.__docBlock);
      assert.equal(result, 'ok', `${where(b)}: the block fails in Chromium: ${result}`);
      assert.deepEqual(problems.filter((p) => !p.includes('favicon.ico')), [], `${where(b)}: the page reported problems`);
    } finally {
      await page.close();
    }
  });
}
