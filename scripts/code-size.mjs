#!/usr/bin/env node
// SPDX-License-Identifier: MIT
// The size rules of the sources: no file over MAX_FILE_LINES lines, no function over
// MAX_FUNCTION_LINES lines unless a comment right above it says why (a line holding
// "long function:" and the reason). C++ (.cpp, .hpp) and JavaScript (.js, .mjs).
//
//   node scripts/code-size.mjs [folder ...]     (default: core wasm web tests bench scripts)
//
// prints every file and function over the limits and exits 1 if any breaks a rule.
//
// Functions are found by text, not by a parser: comments and string literals are blanked, then
// every `{` whose statement ends like a function head (`...)` with optional qualifiers, a
// constructor's initializer list, or `=>`) and does not start with a control keyword opens a
// function; it ends at the matching `}`. Lambdas, Catch2 TEST_CASEs and node:test test bodies
// count as functions; a describe() group does not.
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { extname, join, relative, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

export const MAX_FILE_LINES = 700;
export const MAX_FUNCTION_LINES = 120;
export const REASON_MARK = 'long function:';
export const DEFAULT_FOLDERS = ['core', 'wasm', 'web', 'tests', 'bench', 'scripts'];
const EXTENSIONS = new Set(['.cpp', '.hpp', '.js', '.mjs']);
const SKIP_DIRS = new Set(['node_modules', 'data', 'corpus']);

export const ROOT = resolve(fileURLToPath(new URL('..', import.meta.url)));

// Source text with comments and string / character / template literals replaced by spaces
// (newlines kept, so offsets and line numbers stay). `js` also blanks template literals.
export function blank(text, js) {
  const out = text.split('');
  const n = text.length;
  let i = 0;
  const wipe = (from, to) => {
    for (let k = from; k < to; ++k) if (out[k] !== '\n') out[k] = ' ';
  };
  while (i < n) {
    const c = text[i], d = text[i + 1];
    if (c === '/' && d === '/') {
      const e = text.indexOf('\n', i);
      const end = e < 0 ? n : e;
      wipe(i, end);
      i = end;
    } else if (c === '/' && d === '*') {
      const e = text.indexOf('*/', i + 2);
      const end = e < 0 ? n : e + 2;
      wipe(i, end);
      i = end;
    } else if (c === '"' || c === "'" || (js && c === '`')) {
      let k = i + 1;
      while (k < n && text[k] !== c) {
        if (text[k] === '\\') ++k;
        else if (c !== '`' && text[k] === '\n') break;  // an unclosed quote (a C++ digit separator)
        ++k;
      }
      wipe(i + 1, Math.min(k, n));
      i = k + 1;
    } else {
      ++i;
    }
  }
  return out.join('');
}

const CONTROL = new Set(['if', 'for', 'while', 'switch', 'catch', 'do', 'else', 'try', 'return', 'with']);
const QUALIFIER = /\)\s*(?:const\b|override\b|final\b|noexcept\b(?:\s*\([^()]*\))?|mutable\b|&&?|\s)*(?:->\s*[\w:<>,\s*&]+)?$/;

// Where the statement before position `at` starts: after the last `;`, `{` or `}` outside
// parentheses (so a lambda's head inside a call's arguments is found whole).
function statementStart(src, at) {
  let depth = 0;
  for (let k = at - 1; k >= 0; --k) {
    const c = src[k];
    if (c === ')' || c === ']') ++depth;
    else if (c === '(' || c === '[') {
      if (depth === 0) return k + 1;
      --depth;
    } else if (depth === 0 && (c === ';' || c === '{' || c === '}')) return k + 1;
  }
  return 0;
}

// The part of a head that is a constructor's initializer list (`X::X(a) : b_(a), c_(0)`)
// removed, so that the head ends with the parameter list's `)`.
function withoutInitializers(head) {
  let depth = 0;
  for (let k = 0; k < head.length; ++k) {
    const c = head[k];
    if (c === '(' || c === '<' || c === '[') ++depth;
    else if (c === ')' || c === '>' || c === ']') --depth;
    else if (c === ':' && depth === 0 && head[k + 1] !== ':' && head[k - 1] !== ':' && /\)\s*(?:const\s*|noexcept\s*)*$/.test(head.slice(0, k)))
      return head.slice(0, k);
  }
  return head;
}

// The function name in a head: the identifier before the parameter list (or, for an arrow
// function, the name it is assigned to).
function functionName(head) {
  const arrow = /(?:^|[\s,(])([\w$.]+)\s*[:=]\s*(?:async\s*)?(?:\([^]*\)|[\w$]+)\s*=>\s*$/.exec(head);
  if (/=>\s*$/.test(head)) return arrow ? arrow[1] : '(arrow function)';
  let depth = 0, k = head.length - 1;
  while (k >= 0 && head[k] !== ')') --k;
  for (; k >= 0; --k) {
    if (head[k] === ')') ++depth;
    else if (head[k] === '(' && --depth === 0) break;
  }
  const m = /([~\w$:]+(?:\s*<[^<>]*>)?|operator\s*\S+|\])\s*$/.exec(head.slice(0, Math.max(k, 0)));
  if (!m) return '(anonymous)';
  return m[1] === ']' ? '(lambda)' : m[1].replace(/\s+/g, '');
}

// Every function in `text`: { name, line (1-based, the head's first line), lines, reason }.
export function functions(text, js) {
  const src = blank(text, js);
  const lineAt = [];
  for (let k = 0, line = 1; k <= src.length; ++k) {
    lineAt.push(line);
    if (src[k] === '\n') ++line;
  }
  const rawLines = text.split('\n');
  const found = [];
  const stack = [];
  for (let k = 0; k < src.length; ++k) {
    if (src[k] === '{') {
      const start = statementStart(src, k);
      const head = src.slice(start, k).trim();
      const first = (/^[A-Za-z_$]+/.exec(head) || [''])[0];
      const isFunction = head.length > 0 && !CONTROL.has(first) &&
        (/=>\s*$/.test(head) || QUALIFIER.test(withoutInitializers(head))) &&
        !/^(?:class|struct|union|enum|namespace)\b/.test(head) && !/=\s*\(?\s*$/.test(head) &&
        !/\bdescribe\s*\(\s*$/.test(src.slice(Math.max(0, start - 200), start));  // a node:test group holds tests
      const headStart = start + (src.slice(start, k).length - src.slice(start, k).trimStart().length);
      let name = isFunction ? functionName(head) : '';
      if (name === '(arrow function)') {  // an argument: named after the call, e.g. test(...)
        const callee = /([\w$.]+)\s*\($/.exec(src.slice(Math.max(0, start - 200), start));
        if (callee) name = `${callee[1]}(...) argument`;
      }
      stack.push(isFunction ? { name, line: lineAt[headStart] } : null);
    } else if (src[k] === '}') {
      const f = stack.pop();
      if (!f) continue;
      f.lines = lineAt[k] - f.line + 1;
      // A reason: "long function:" in the comment lines directly above the head.
      let reason = '';
      for (let l = f.line - 2; l >= 0 && /^\s*(?:\/\/|\/?\*)/.test(rawLines[l]); --l) {
        const at = rawLines[l].indexOf(REASON_MARK);
        if (at >= 0) reason = rawLines[l].slice(at + REASON_MARK.length).trim();
      }
      f.reason = reason;
      found.push(f);
    }
  }
  return found.sort((a, b) => a.line - b.line);
}

export function sourceFiles(folders = DEFAULT_FOLDERS, root = ROOT) {
  const files = [];
  const walk = (dir) => {
    for (const name of readdirSync(dir).sort()) {
      const p = join(dir, name);
      if (statSync(p).isDirectory()) {
        if (!SKIP_DIRS.has(name)) walk(p);
      } else if (EXTENSIONS.has(extname(name))) {
        files.push(p);
      }
    }
  };
  for (const f of folders) walk(join(root, f));
  return files;
}

// { longFiles: [{ file, lines }], longFunctions: [{ file, name, line, lines, reason }] } over
// the limits; a long function with a reason is listed with it and breaks no rule.
export function check(folders = DEFAULT_FOLDERS, root = ROOT) {
  const longFiles = [], longFunctions = [];
  for (const file of sourceFiles(folders, root)) {
    const text = readFileSync(file, 'utf8');
    const rel = relative(root, file);
    const lines = text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
    if (lines > MAX_FILE_LINES) longFiles.push({ file: rel, lines });
    const js = file.endsWith('.js') || file.endsWith('.mjs');
    for (const f of functions(text, js))
      if (f.lines > MAX_FUNCTION_LINES) longFunctions.push({ file: rel, ...f });
  }
  return { longFiles, longFunctions };
}

if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const folders = process.argv.length > 2 ? process.argv.slice(2) : DEFAULT_FOLDERS;
  const { longFiles, longFunctions } = check(folders);
  for (const f of longFiles) console.log(`file     ${f.file}: ${f.lines} lines (> ${MAX_FILE_LINES})`);
  for (const f of longFunctions)
    console.log(`function ${f.file}:${f.line} ${f.name}: ${f.lines} lines${f.reason ? ` (reason: ${f.reason})` : ` (> ${MAX_FUNCTION_LINES}, no reason)`}`);
  const broken = longFiles.length + longFunctions.filter((f) => !f.reason).length;
  console.log(broken ? `code-size: ${broken} over the limits` : 'code-size: every file and function within the limits');
  process.exit(broken ? 1 : 0);
}
