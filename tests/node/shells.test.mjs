// SPDX-License-Identifier: MIT
// tests/node/shells.test.mjs: the playground pages' shared HTML shell (scripts/shells.mjs).
//
// Every web/*.html has an entry in PAGES and its head preamble and top bar exactly as the
// script renders them; each page's module graph imports only bare names its import map
// resolves; kit/served.js (the file:// message) comes before any module; the landing page
// links only pages that exist.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { PAGES, checkShells, pageFile, renderHead, renderTopbar, withShell } from '../../scripts/shells.mjs';

const WEB = new URL('../../web/', import.meta.url).pathname;

test('every page is in PAGES and its shell is as rendered', () => {
  const pages = readdirSync(WEB).filter((f) => f.endsWith('.html')).map((f) => f.slice(0, -5)).sort();
  assert.deepEqual(pages, Object.keys(PAGES).sort());
  assert.deepEqual(checkShells(), []);
});

test('withShell puts a hand-edited shell back and keeps the page\'s own head lines', () => {
  const p = PAGES.curves;
  const page = readFileSync(pageFile('curves'), 'utf8');
  const edited = page
    .replace('<title>Curves · inbetween playground</title>', '<title>Curvez</title>')
    .replace('<span class="crumb">Curves</span>', '<span class="crumb">Curvez</span>')
    .replace('</head>', '  <style>.x { color: red; }</style>\n</head>');
  const fixed = withShell(edited, p);
  assert.ok(fixed.startsWith(renderHead(p)));
  assert.ok(fixed.includes(renderTopbar(p)));
  assert.ok(fixed.includes('  <style>.x { color: red; }</style>\n</head>'), 'the page\'s own style stays');
  assert.equal(withShell(fixed, p), fixed, 'rendering twice changes nothing');
});

// The bare module names a module and everything it imports by relative path ask for.
function bareImports(file, seen = new Set()) {
  if (seen.has(file)) return new Set();
  seen.add(file);
  const out = new Set();
  const src = readFileSync(file, 'utf8');
  for (const m of src.matchAll(/(?:^|\n)\s*(?:import|export)\s[^'"]*?from\s*['"]([^'"]+)['"]|import\(\s*['"]([^'"]+)['"]\s*\)/g)) {
    const spec = m[1] ?? m[2];
    if (spec.startsWith('.')) {
      for (const b of bareImports(join(dirname(file), spec), seen)) out.add(b);
    } else if (!spec.startsWith('/')) {
      out.add(spec);
    }
  }
  return out;
}

test('each page\'s import map resolves every bare name its modules import', () => {
  const mapped = { inbetween: ['inbetween'], three: ['inbetween', 'three'] };
  for (const [name, p] of Object.entries(PAGES)) {
    if (!p.module) continue;
    const file = join(WEB, p.module);
    assert.ok(existsSync(file), `${name}: ${p.module} exists`);
    const names = [...bareImports(file)];
    for (const n of names) assert.ok((mapped[p.imports] ?? []).includes(n), `${name} imports '${n}' but its import map is ${p.imports}`);
  }
});

test('kit/served.js comes before any module script; the landing page links existing pages', () => {
  for (const name of Object.keys(PAGES)) {
    const text = readFileSync(pageFile(name), 'utf8');
    const served = text.indexOf('<script src="kit/served.js"></script>');
    assert.ok(served > 0, `${name}: kit/served.js`);
    const module = text.indexOf('<script type="module"');
    if (module >= 0) assert.ok(served < module, `${name}: served.js before the module`);
  }
  const index = readFileSync(pageFile('index'), 'utf8');
  const links = [...index.matchAll(/href="([a-z0-9]+)\.html/g)].map((m) => m[1]);
  assert.ok(links.length >= 10, `the landing page links the demos (${links.length})`);
  for (const l of links) assert.ok(l in PAGES, `index.html links ${l}.html`);
});
