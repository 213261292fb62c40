// SPDX-License-Identifier: MIT
// tests/node/docblocks.mjs: reads the code blocks and code spans of README.md and docs/*.md
// for the docs tests (tests/node/docs.test.mjs, tests/browser/docs.test.mjs); not a test file.
//
// How a block is marked (docs/adding-a-topic.md, "Code blocks"): the fence's info string says what the
// block is and how the tests run it.
//   ```js            a complete Node program (ES module, imports 'inbetween'), Node 18+
//   ```js node24     a complete Node program for Node 24+ (`using`); the next block must be
//                    a ```js program doing the same with dispose()
//   ```js browser    a complete browser module (may use document, window); run in Chromium
//   ```cpp           a complete C++17 program (with main), compiled against the core and run
//   anything else    (sh, cmake, text, ts) is shown, not run
import { readFileSync, readdirSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..');

// README.md first, then docs/*.md in name order: repository-relative paths.
export function docFiles() {
  const docs = readdirSync(join(ROOT, 'docs')).filter((f) => f.endsWith('.md')).sort();
  return ['README.md', ...docs.map((f) => `docs/${f}`)];
}

export const readDoc = (file) => readFileSync(join(ROOT, file), 'utf8');

const KINDS = {
  js: 'node',
  'js node24': 'node24',
  'js browser': 'browser',
  cpp: 'cpp',
};

// Every fenced block of a file: { file, line (1-based, of the opening fence), info, kind, code }.
// kind is 'node' | 'node24' | 'browser' | 'cpp' | 'shown', or 'unknown' for a js/cpp block
// whose marks the tests do not know (the docs test fails on those).
export function extractBlocks(file, text = readDoc(file)) {
  const blocks = [];
  const lines = text.split('\n');
  let open = null;
  lines.forEach((line, i) => {
    const fence = /^(\s*)```(.*)$/.exec(line);
    if (!fence) {
      if (open) open.body.push(line.slice(Math.min(open.indent, line.search(/\S|$/))));
      return;
    }
    if (!open) {
      open = { line: i + 1, info: fence[2].trim().replace(/\s+/g, ' '), indent: fence[1].length, body: [] };
      return;
    }
    const info = open.info;
    const lang = info.split(' ')[0];
    const kind = KINDS[info] ?? (['js', 'javascript', 'mjs', 'cpp', 'c++'].includes(lang) ? 'unknown' : 'shown');
    blocks.push({ file, line: open.line, info, kind, code: open.body.join('\n') + '\n' });
    open = null;
  });
  if (open) blocks.push({ file, line: open.line, info: open.info, kind: 'unknown', code: '', unclosed: true });
  return blocks;
}

export const allBlocks = () => docFiles().flatMap((f) => extractBlocks(f));

// The identifiers a page shows as code: in inline `code spans` and in fenced blocks.
export function codeIdentifiers(text) {
  const ids = new Set();
  const add = (s) => { for (const m of s.matchAll(/[A-Za-z_$][\w$]*/g)) ids.add(m[0]); };
  const prose = text.replace(/^\s*```[^\n]*\n[\s\S]*?^\s*```[^\n]*$/gm, (block) => { add(block); return ''; });
  // A code span may wrap onto the next line, never across a blank one.
  for (const m of prose.matchAll(/`([^`]+)`/g)) if (!/\n\s*\n/.test(m[1])) add(m[1]);
  return ids;
}

// "docs/curves.md:40" for messages.
export const where = (b) => `${b.file}:${b.line}`;

// A file name for a block: docs/curves.md:40 -> docs-curves-md-40.
export const slug = (b) => `${b.file.replace(/[^\w]+/g, '-')}-${b.line}`;

export const rel = (p) => relative(ROOT, p);
