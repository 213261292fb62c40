// SPDX-License-Identifier: MIT
// The package's entry point is dist/js/index.js, the JS layer (wasm/js/*.js) bundled into one
// module by scripts/bundle-js.mjs, with dist/js/worker.js for loadWorker() and
// dist/js/easing.js for the subpath 'inbetween/easing'. Each must be what the sources bundle
// to now, one module that loads only its glue; index.js gives the same API as the sources.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { bundle } from '../../scripts/bundle-js.mjs';

const DIST_JS = new URL('../../dist/js/', import.meta.url);

test("'inbetween' resolves to dist/js/index.js", () => {
  assert.equal(import.meta.resolve('inbetween'), new URL('index.js', DIST_JS).href);
});

test('dist/js/ holds what the sources bundle to now (npm run build after editing wasm/js)', async () => {
  const fresh = await bundle();
  assert.deepEqual(fresh.map((f) => f.path.split('/').pop()).sort(), ['easing.js', 'index.js', 'worker.js']);
  for (const { path, contents } of fresh) {
    const built = readFileSync(path);
    assert.ok(Buffer.from(contents).equals(built), `${path} differs from a fresh bundle of wasm/js/: run npm run build`);
  }
});

test('each bundle is one module: no static imports; its one literal import() is its glue', () => {
  for (const [name, glue] of [['index.js', 'inbetween.mjs'], ['worker.js', 'inbetween.mjs'], ['easing.js', 'inbetween-easing.mjs']]) {
    const text = readFileSync(fileURLToPath(new URL(name, DIST_JS)), 'utf8');
    assert.doesNotMatch(text, /^\s*import\s*(['"{*]|[\w$]+\s*(,|from\b))/m, `${name}: a static import`);
    assert.doesNotMatch(text, /^\s*export\s+[^;]*\bfrom\s*['"]/m, `${name}: a re-export from another file`);
    const literal = [...text.matchAll(/\bimport\(\s*(['"`])([^'"`]*)\1\s*\)/g)].map((m) => m[2]);
    assert.deepEqual([...new Set(literal)], [`../../dist/${glue}`], `${name}: literal import() specifiers`);
  }
});

test('the bundle exports what the sources export, and its load() gives the same API', async () => {
  const bundled = await import('inbetween');
  const source = await import('../../wasm/js/index.js');
  assert.deepEqual(Object.keys(bundled).sort(), Object.keys(source).sort());
  const [a, b] = await Promise.all([bundled.load(), source.load()]);
  assert.deepEqual(Object.keys(a).sort(), Object.keys(b).sort());
  // ease-in-out (0.42, 0, 0.58, 1) is point-symmetric about (1/2, 1/2): 1/2 at 1/2.
  for (const ib of [a, b]) {
    const e = ib.cubicBezierEase(0.42, 0, 0.58, 1);
    assert.ok(Math.abs(e.at(0.5) - 0.5) < 1e-12);
    e.dispose();
  }
});
