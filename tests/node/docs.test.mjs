// SPDX-License-Identifier: MIT
// The docs as a user meets them (README.md, docs/*.md):
// - every ```js block runs as written in this Node, importing 'inbetween' as a user does
//   (```js node24 blocks natively on Node 24+, before that lowered by TypeScript, each followed
//   by its dispose() form);
// - every ```cpp block compiles against the core (build/, from the native stage) and runs;
// - every name the package exports (load, the classes, every member of `await load()`, every
//   member of each exported class and of an instance of it) is shown as code in the docs: a
//   class's members on its topic's page (docs/<module>.md), the rest on any page. Members
//   marked `@internal` in their JSDoc are left out.
// The ```js browser blocks run in Chromium: tests/browser/docs.test.mjs.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { promisify } from 'node:util';
import { ROOT, allBlocks, codeIdentifiers, docFiles, readDoc, rel, slug, where } from './docblocks.mjs';

const run = promisify(execFile);
const blocks = allBlocks();
// Inside the repository, so that `import ... from 'inbetween'` resolves to this package
// (package.json "exports" self-reference), as it does for a user who installed it.
const OUT = join(ROOT, 'build', 'doc-blocks');
mkdirSync(OUT, { recursive: true });

const NODE_MAJOR = Number(process.versions.node.split('.')[0]);
const MARKS = 'mark it ```js (a Node program), ```js node24 (uses `using`), ```js browser (a browser module) or ```cpp (a C++ program); see docs/adding-a-topic.md, "Code blocks"';

test('every js/cpp block of the docs carries a mark the docs tests know', () => {
  const bad = blocks.filter((b) => b.kind === 'unknown');
  assert.deepEqual(bad.map((b) => `${where(b)}: \`\`\`${b.info}${b.unclosed ? ' (never closed)' : ''}`), [],
    `unknown block marks: ${MARKS}`);
  assert.ok(blocks.filter((b) => b.kind === 'node').length >= 10, 'expected at least 10 ```js programs in the docs');
  assert.ok(blocks.filter((b) => b.kind === 'cpp').length >= 5, 'expected at least 5 ```cpp programs in the docs');
});

// ---- JS programs ---------------------------------------------------------------------------

const USING = /^\s*(?:export\s+)?(?:await\s+)?using\s+[\w$]+\s*=/m;

for (const [i, b] of blocks.entries()) {
  if (b.kind !== 'node' && b.kind !== 'node24') continue;
  const node24 = b.kind === 'node24';
  test(`${where(b)}: the \`\`\`${b.info} block runs as written${node24 && NODE_MAJOR < 24 ? ' (through TypeScript\'s downlevelling of `using` on this Node)' : ''}`, async () => {
    assert.match(b.code, /from\s+'inbetween(\/easing)?'/, `${where(b)}: a doc program imports the package as a user does (import { load } from 'inbetween', or its subpath 'inbetween/easing')`);
    if (!node24)
      assert.ok(!USING.test(b.code), `${where(b)}: \`using\` is a SyntaxError before Node 24: write the dispose() form, or mark the block \`\`\`js node24 and put the dispose() form in a \`\`\`js block right after it`);
    await runModule(b, node24 && NODE_MAJOR < 24 ? await downlevel(b.code) : b.code);
  });
  if (node24) {
    test(`${where(b)}: the \`\`\`js node24 block has its dispose() form right after it`, () => {
      const next = blocks[i + 1];
      assert.ok(next && next.file === b.file && next.kind === 'node',
        `${where(b)}: a \`\`\`js node24 block must be followed by a \`\`\`js block doing the same with dispose() (for Node 18-22)`);
      assert.match(next.code, /\.dispose\(\)/, `${where(next)}: the block after ${where(b)} should show the dispose() form`);
    });
  }
}

// Before Node 24 a `using` declaration is a SyntaxError: run the block as a TypeScript user's
// build would, with `using` lowered to try / finally (TypeScript 5.2+, the devDependency).
async function downlevel(code) {
  const { default: ts } = await import('typescript');
  return ts.transpileModule(code, { compilerOptions: { target: ts.ScriptTarget.ES2022, module: ts.ModuleKind.ESNext } }).outputText;
}

// Imports the block as an ES module; what it prints is kept and shown only when it fails.
// A block disposes what it creates: the C++ objects alive before and after must be the same.
async function runModule(b, code = b.code) {
  const ib = await (await import('inbetween')).load();
  const live = ib.liveInstances();
  const file = join(OUT, `${slug(b)}.mjs`);
  writeFileSync(file, code);
  const printed = [];
  const saved = { log: console.log, info: console.info, warn: console.warn, table: console.table };
  const keep = (...args) => { printed.push(args.map(String).join(' ')); };
  Object.assign(console, { log: keep, info: keep, warn: keep, table: keep });
  try {
    await import(`${pathToFileURL(file).href}?v=${Date.now()}`);
  } catch (e) {
    const out = printed.length ? `\nprinted before the error:\n${printed.join('\n')}` : '';
    throw new Error(`${where(b)}: the \`\`\`${b.info} block fails as written (copied to ${file}): ${e?.stack ?? e}${out}`, { cause: e });
  } finally {
    Object.assign(console, saved);
  }
  // (Fewer than before is possible: the FinalizationRegistry may free what a failed block left.)
  const left = ib.liveInstances() - live;
  assert.ok(left <= 0, `${where(b)}: the block leaves ${left} C++ object(s) undisposed: dispose() what it creates (docs/js-api.md, "Lifetime")`);
}

// ---- Links -------------------------------------------------------------------------------

// GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens.
const anchor = (heading) => heading.trim().toLowerCase().replace(/[^\p{L}\p{N} _-]/gu, '').replace(/ /g, '-');

test('every relative link of the docs points at a file (and a heading) that exists', () => {
  const broken = [];
  for (const file of docFiles()) {
    const text = readDoc(file).replace(/^\s*```[^\n]*\n[\s\S]*?^\s*```[^\n]*$/gm, '');
    for (const m of text.matchAll(/\]\(([^)\s]+)\)/g)) {
      const target = m[1];
      if (/^[a-z]+:/i.test(target)) continue;  // http:, https:, mailto:
      const [path, hash] = target.split('#');
      const resolved = path ? join(dirname(join(ROOT, file)), path) : join(ROOT, file);
      if (!existsSync(resolved)) { broken.push(`${file}: (${target}): no file ${rel(resolved)}`); continue; }
      if (hash && resolved.endsWith('.md')) {
        const headings = [...readFileSync(resolved, 'utf8').matchAll(/^#+\s+(.*)$/gm)].map((h) => anchor(h[1]));
        if (!headings.includes(hash)) broken.push(`${file}: (${target}): no heading #${hash} in ${rel(resolved)}`);
      }
    }
  }
  assert.deepEqual(broken, [], `broken links:\n  ${broken.join('\n  ')}`);
});

// ---- C++ programs --------------------------------------------------------------------------

const LIB = join(ROOT, 'build', 'libinbetween.a');
const CXX = process.env.CXX || 'c++';
const cppBlocks = blocks.filter((b) => b.kind === 'cpp');
const cppSkip = process.env.INBETWEEN_SKIP_NATIVE === '1' && !existsSync(LIB)
  && 'the native stage was skipped (INBETWEEN_SKIP_NATIVE=1): no build/libinbetween.a';

// Two compilers at a time (the machine has 2 cores); each test waits for its own block.
const pool = limit(2);
const compiled = new Map(cppSkip ? [] : cppBlocks.map((b) => [b, pool(() => compileAndRun(b))]));
for (const p of compiled.values()) p.catch(() => {});  // reported by the block's test

for (const b of cppBlocks) {
  test(`${where(b)}: the \`\`\`cpp block compiles and runs`, { skip: cppSkip }, async () => {
    await compiled.get(b);
  });
}

async function compileAndRun(b) {
  assert.ok(existsSync(LIB), `${LIB} is missing: build the core first (cmake -S . -B build && cmake --build build; npm test does)`);
  const src = join(OUT, `${slug(b)}.cpp`);
  const exe = join(OUT, slug(b));
  writeFileSync(src, b.code);
  try {
    // -pedantic-errors: C++20 features GCC accepts in C++17 mode as extensions (designated
    // initialisers) fail the block, as they would for a user on another compiler.
    await run(CXX, ['-std=c++17', '-pedantic-errors', '-O0', '-Wall', '-Wextra', '-I', join(ROOT, 'core', 'include'), src, LIB, '-o', exe],
      { timeout: 120000, maxBuffer: 1 << 24 });
  } catch (e) {
    throw new Error(`${where(b)}: the \`\`\`cpp block does not compile as written (copied to ${src}):\n${e.stderr || e.message}`);
  }
  try {
    await run(exe, [], { timeout: 30000 });
  } catch (e) {
    throw new Error(`${where(b)}: the \`\`\`cpp program fails (exit ${e.code}${e.signal ? `, ${e.signal}` : ''}):\n${e.stderr}${e.stdout}`);
  }
}

function limit(n) {
  let active = 0;
  const waiting = [];
  const next = () => {
    if (active >= n || waiting.length === 0) return;
    active++;
    const { fn, resolve, reject } = waiting.shift();
    fn().then(resolve, reject).finally(() => { active--; next(); });
  };
  return (fn) => new Promise((resolve, reject) => { waiting.push({ fn, resolve, reject }); next(); });
}

// ---- Every exported name is documented -----------------------------------------------------

const pages = docFiles().map((file) => ({ file, ids: codeIdentifiers(readDoc(file)) }));
const anywhere = new Set(pages.flatMap((p) => [...p.ids]));
const idsOf = (file) => pages.find((p) => p.file === file)?.ids;

// wasm/js/<module>.js -> the page that documents it: docs/<module>.md, or one of these.
const PAGE_OF_MODULE = { mesh: 'docs/surface.md', meshdata: 'docs/surface.md', heap: 'docs/js-api.md', args: 'docs/js-api.md', loader: 'docs/js-api.md', owned: 'docs/js-api.md', index: 'docs/js-api.md' };
const pageOf = (module) => PAGE_OF_MODULE[module] ?? `docs/${module}.md`;

// Which wasm/js module defines a name: the classes from index.js's re-exports, the members of
// `await load()` from the first module whose source defines it (`name(`, `name:`, `get name`).
const JS_DIR = join(ROOT, 'wasm', 'js');
const sources = readdirSync(JS_DIR).filter((f) => f.endsWith('.js') && f !== 'index.js').sort()
  .map((f) => ({ module: f.slice(0, -3), text: readFileSync(join(JS_DIR, f), 'utf8') }));
const indexSource = readFileSync(join(JS_DIR, 'index.js'), 'utf8');
const exportedFrom = new Map();
for (const m of indexSource.matchAll(/export\s*\{([^}]*)\}\s*from\s*'\.\/([\w-]+)\.js'/g))
  for (const name of m[1].split(',').map((s) => s.trim().split(/\s+as\s+/).pop()).filter(Boolean))
    exportedFrom.set(name, m[2]);
function moduleDefining(name) {
  const esc = name.replace(/\$/g, '\\$');
  const def = new RegExp(`(^|[\\s{,])(?:get\\s+|async\\s+)?${esc}\\s*(\\(|:)|\\b${esc}\\s*=>|['"]${esc}['"]`, 'm');
  return sources.find((s) => def.test(s.text))?.module ?? sources.find((s) => new RegExp(`\\b${esc}\\b`).test(s.text))?.module;
}
// Members whose JSDoc says `@internal` (e.g. a static helper the batch calls share) are not
// part of the documented API.
const internal = new Map(sources.map((s) => [s.module, new Set(
  [...s.text.matchAll(/@internal[^]*?\*\/\s*(?:static\s+)?(?:get\s+|set\s+|async\s+)?([A-Za-z_$][\w$]*)\s*\(/g)].map((m) => m[1]))]));
const hint = (module, name) => module
  ? `${pageOf(module)} (the page of wasm/js/${module}.js${existsSync(join(ROOT, pageOf(module))) ? '' : ', a page still to write'})`
  : `the docs page of the wasm/js module that defines ${name}`;

// One small instance of each class, for the properties its constructor sets. A class without
// one here is checked on its prototype only (add it here when you export a class).
const SAMPLES = {
  Curve: (ib) => ib.catmullRom([[0, 0], [1, 1], [2, 0]]),
  ArcLengthTable: (ib, own) => own(ib.catmullRom([[0, 0], [1, 1], [2, 0]])).arcLength(),
  Ease: (ib) => ib.easeSine(),
  Spring: (ib) => ib.spring(),
  Motion: (ib, own) => ib.motion(own(ib.catmullRom([[0, 0], [1, 1], [2, 0]]))),
  QuaternionCurve: (ib) => ib.quaternionCurve([[0, 0, 0, 1], [0, 0, Math.SQRT1_2, Math.SQRT1_2]]),
  GridDeformer: (ib) => ib.gridDeformer({ origin: [0, 0], size: [10, 5], cells: [4, 2] }),
  PolylineDeformer: (ib) => ib.polylineDeformer([[0, 0], [1, 0], [2, 1]]),
  ShapeInterpolator: (ib) => ib.shapeInterpolator([[[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 0], [2, 0], [1, 2]]]),
  Mesh: (ib) => ib.cube(),
  Lattice: (ib) => ib.lattice(),
  LatticeKeys: (ib, own) => ib.latticeKeys([0, 1], [own(ib.lattice()), own(ib.lattice())]),
  FeatureMorph: (ib) => ib.featureMorph(IMAGE, IMAGE, [[[[0, 0], [1, 0]], [[0, 0], [1, 0.5]]]]),
  MeshMorph: (ib) => ib.meshMorph(IMAGE, IMAGE, ib.morphGrid(2, 1, 2, 2), ib.morphGrid(2, 1, 2, 2)),
  SequenceMorph: (ib) => ib.sequenceMorph([IMAGE, IMAGE], [IMAGE, IMAGE], [{ frame: 0, lines: [[[[0, 0], [1, 0]], [[0, 0], [1, 0.5]]]] }]),
  StarInterpolator: (ib) => ib.starInterpolator(ib.starShape({ directions: 162 }), ib.starShape({ spikes: 3, directions: 162 }), { directions: 162 }),
  AxialInterpolator: (ib) => ib.axialInterpolator(ib.vase({ segments: 12 }), ib.vase({ segments: 16 }), { slices: 4, rays: 8 }),
  SphereMapInterpolator: (ib) => ib.sphereMapInterpolator(ib.cube({ subdivisions: 1 }), ib.cube({ subdivisions: 2 })),
  Float64Buffer: (ib) => ib.float64Buffer(4),
  Float32Buffer: (ib) => ib.float32Buffer(4),
};
const IMAGE = { width: 2, height: 1, data: new Uint8ClampedArray(8) };

test('every name the package exports is shown as code in the docs', async () => {
  const pkg = await import('inbetween');
  const ib = await pkg.load();
  const missing = [];

  for (const name of Object.keys(pkg)) {
    if (anywhere.has(name)) continue;
    const module = exportedFrom.get(name) ?? 'index';
    missing.push(`export '${name}' (import { ${name} } from 'inbetween') is undocumented: show it as code on ${hint(module, name)}`);
  }

  for (const name of Object.keys(ib)) {
    const module = moduleDefining(name);
    if (!anywhere.has(name))
      missing.push(`ib.${name} is undocumented: show it as code (\`ib.${name}(...)\`) on ${hint(module, name)}`);
    // A namespace such as ib.quaternion: each of its members too.
    const value = ib[name];
    if (value && typeof value === 'object' && Object.getPrototypeOf(value) === Object.prototype) {
      for (const member of Object.keys(value))
        if (!anywhere.has(member))
          missing.push(`ib.${name}.${member} is undocumented: show it as code (\`ib.${name}.${member}(...)\`) on ${hint(module, name)}`);
    }
  }

  const baseMembers = new Set();
  for (const [name, cls] of Object.entries(pkg)) {
    if (typeof cls !== 'function' || !/^\s*class\b/.test(Function.prototype.toString.call(cls))) continue;
    const module = exportedFrom.get(name);
    const page = pageOf(module);
    const ids = idsOf(page) ?? anywhere;
    const onPage = idsOf(page) ? page : 'the docs';
    if (!ids.has(name))
      missing.push(`class ${name} is not shown as code on ${hint(module, name)}`);
    const members = new Set();
    // Own members of the class and its exported ancestors, up to the shared lifetime base
    // (Owned: dispose, disposed), whose members are documented once in docs/js-api.md.
    for (let proto = cls.prototype; proto && proto !== Object.prototype; proto = Object.getPrototypeOf(proto)) {
      const target = proto.constructor?.name === 'Owned' ? baseMembers : members;
      for (const m of Object.getOwnPropertyNames(proto)) if (m !== 'constructor') target.add(m);
    }
    for (const m of Object.getOwnPropertyNames(cls)) if (!['length', 'name', 'prototype'].includes(m)) members.add(m);
    const made = [];
    const own = (x) => { made.push(x); return x; };
    if (SAMPLES[name]) {
      const instance = own(SAMPLES[name](ib, own));
      for (const m of Object.keys(instance)) members.add(m);
    }
    for (const x of made.reverse()) x?.dispose?.();
    for (const m of [...members].sort()) {
      if (m.startsWith('_') || ids.has(m) || internal.get(module)?.has(m)) continue;
      missing.push(`${name}.${m} is undocumented: show it as code on ${onPage === 'the docs' ? hint(module, name) : `${page}, where ${name} is documented`}`);
    }
  }
  for (const m of [...baseMembers].sort())
    if (!idsOf('docs/js-api.md')?.has(m))
      missing.push(`the lifetime member ${m} (every class that owns C++ state) is undocumented: show it as code on docs/js-api.md`);

  assert.deepEqual(missing, [], `undocumented names (${missing.length}):\n  ${missing.join('\n  ')}\n`);
});
