// SPDX-License-Identifier: MIT
// kit/code.js: "this state as code": a panel section with the JS calls that reproduce what a
// page shows, selectable and with a Copy button, and the helpers that write those calls.
//
// codePanel(generate, { into }) -> { refresh(), text() }
//   appends a collapsed "This state as code" card to `into` (default #panel). generate() returns
//   the code (a string); it runs when the card is opened and, while it is open, after every
//   state write of the page's URL writer (kit/urlstate.js onStateWrite) or refresh(), at most
//   every REFRESH_MS. The text sits in a read-only textarea (select it, or press Copy).
// num(x)       x with the digits it needs: the shortest decimal within 1e-12 (relative) of x,
//              so 0.30000000000000004 reads 0.3 and a URL's 2-digit value stays as typed
// lit(value)   a JS literal of numbers (num), strings, booleans, null, arrays and plain
//              objects; long arrays wrap, one line per row for arrays of rows
// program(lines)  the lines joined, after the `import { load } from 'inbetween'` and
//              `const ib = await load();` header every snippet starts with
import { copyField } from './copy.js';
import { onStateWrite } from './urlstate.js';

const REFRESH_MS = 150;
const WIDTH = 84;

export function num(x) {
  if (typeof x !== 'number') throw new TypeError(`num: x must be a number, got ${typeof x}`);
  if (!Number.isFinite(x)) return Number.isNaN(x) ? 'NaN' : x > 0 ? 'Infinity' : '-Infinity';
  if (Object.is(x, -0) || x === 0) return '0';
  const tol = 1e-12 * Math.abs(x);
  for (let p = 1; p <= 17; p++) {
    const s = x.toPrecision(p);
    if (Math.abs(Number(s) - x) <= tol) return String(Number(s));
  }
  return String(x);
}

const IDENT = /^[A-Za-z_$][\w$]*$/;
const str = (s) => `'${s.replace(/\\/g, '\\\\').replace(/'/g, "\\'").replace(/\n/g, '\\n')}'`;

function inline(v) {
  if (v === null) return 'null';
  if (typeof v === 'number') return num(v);
  if (typeof v === 'string') return str(v);
  if (typeof v === 'boolean') return String(v);
  if (Array.isArray(v) || ArrayBuffer.isView(v)) return `[${Array.from(v, inline).join(', ')}]`;
  if (typeof v === 'object') {
    const parts = Object.entries(v).filter(([, x]) => x !== undefined)
      .map(([k, x]) => `${IDENT.test(k) ? k : str(k)}: ${inline(x)}`);
    return parts.length ? `{ ${parts.join(', ')} }` : '{}';
  }
  throw new TypeError(`lit: cannot write a ${typeof v}`);
}

// Items joined by ", " into lines of at most WIDTH characters, each line indented by pad.
function wrap(items, pad) {
  const lines = [];
  let line = '';
  for (const it of items) {
    if (line && pad.length + line.length + it.length + 2 > WIDTH) {
      lines.push(pad + line + ',');
      line = it;
    } else line = line ? `${line}, ${it}` : it;
  }
  if (line) lines.push(pad + line);
  return lines.join('\n');
}

export function lit(value, indent = '') {
  const one = inline(value);
  if (indent.length + one.length <= WIDTH) return one;
  const pad = `${indent}  `;
  if (Array.isArray(value) || ArrayBuffer.isView(value)) {
    const items = Array.from(value);
    const rows = items.some((x) => Array.isArray(x) && inline(x).length > 24);
    const body = rows ? items.map((x) => pad + lit(x, pad)).join(',\n') : wrap(items.map(inline), pad);
    return `[\n${body},\n${indent}]`;
  }
  if (value && typeof value === 'object') {
    const body = Object.entries(value).filter(([, x]) => x !== undefined)
      .map(([k, x]) => `${pad}${IDENT.test(k) ? k : str(k)}: ${lit(x, pad)}`).join(',\n');
    return `{\n${body},\n${indent}}`;
  }
  return one;
}

export const program = (lines) =>
  ["import { load } from 'inbetween';", '', 'const ib = await load();', ...lines].join('\n') + '\n';

export function codePanel(generate, { into = document.getElementById('panel') } = {}) {
  const card = document.createElement('details');
  card.className = 'card section code-panel';
  card.id = 'code-panel';
  card.innerHTML = '<summary><h2>This state as code</h2></summary>' +
    '<p class="about">The package calls that compute what the page shows now (Node or a bundler: <code>npm install inbetween</code>).</p>' +
    '<textarea readonly spellcheck="false" aria-label="This state as code" rows="12"></textarea>' +
    '<div class="row"><button type="button">Copy</button><span class="small copy-feedback" aria-live="polite"></span></div>';
  const area = card.querySelector('textarea');
  const feedback = card.querySelector('.copy-feedback');
  card.querySelector('button').addEventListener('click', () => {
    update();
    copyField(area, feedback);
  });
  let timer = null;
  function update() {
    clearTimeout(timer);
    timer = null;
    let text;
    try {
      text = generate();
    } catch (err) {
      text = `// this state cannot be written as code: ${err.message}`;
    }
    if (area.value !== text) {
      area.value = text;
      area.rows = Math.min(28, Math.max(6, text.split('\n').length));
    }
  }
  const refresh = () => {
    if (card.open && timer === null) timer = setTimeout(update, REFRESH_MS);
  };
  card.addEventListener('toggle', () => {
    if (card.open) update();
  });
  onStateWrite(refresh);
  into.append(card);
  return { refresh, text: () => (update(), area.value), element: card };
}
