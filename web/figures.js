// SPDX-License-Identifier: MIT
// figures.js: the figure index (figures.html). One entry per figure of the method text,
// from figures.json: number, title, caption, a thumbnail (thumbs/fig-N.png, made by
// scripts/thumbnails.mjs) and the link that opens the figure's state (figureHref).
//
// Search: digits match figure numbers that start with them, words must all occur in the
// number, title, caption, description or page name. Keys: "/" focuses the search, ArrowDown /
// ArrowUp (or j / k outside the search box) move between the visible entries, Enter opens
// the focused one, Escape in the search box clears it. #fig-N selects entry N.
// Test hooks: window.__figuresReady, window.__figures ({ entries, visible(), current() }).
import { statusLine, describeError } from './kit/status.js';

const PAGE_NAMES = {
  'curves.html': 'Curves',
  'speed.html': 'Speed',
  'orientation.html': 'Orientation',
  'camera.html': 'Camera path',
  'smoothing.html': 'Smoothing',
  'surface.html': 'Paths on surfaces',
  'shapes.html': 'Shapes',
  'deform2d.html': 'Deform 2D',
  'deform3d.html': 'Deform 3D',
  'morph.html': 'Morphing',
  'shape3d.html': '3D shapes',
  'figview.html': 'Figure views',
};
const KIND_LABEL = { live: 'live', view: 'view', code: 'code / diagram' };

// The page in the figure's state, with the kit's `figure` key so that it shows the note.
export function figureHref(entry) {
  const q = entry.state ? `${entry.state}&figure=${entry.n}` : `figure=${entry.n}`;
  return `${entry.page}?${q}`;
}

// The method text's captions carry a little TeX: $\text{Length}(u_1, u_2)$, b_{n+1}, C^1.
export function plainCaption(s) {
  return s
    .replace(/\\text\{([^}]*)\}/g, '$1')
    .replace(/\$/g, '')
    .replace(/_\{([^}]*)\}/g, '_$1')
    .replace(/\s+/g, ' ')
    .trim();
}

const status = statusLine(document.getElementById('status'));
const list = document.getElementById('figures');
const search = document.getElementById('search');
const count = document.getElementById('count');
const empty = document.getElementById('empty');
let entries = [];
let current = null; // the selected <li>

function el(tag, props = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else e.setAttribute(k, v);
  }
  e.append(...children);
  return e;
}

function entryItem(f) {
  const pageName = PAGE_NAMES[f.page] || f.page;
  const runs = f.page ? figureHref(f) : null;
  // The main link: the figure's state, or for code and diagrams the implementing docs.
  const main = f.kind === 'code' ? f.source[0].href : runs;
  const thumb = el('a', { class: 'thumb', href: main, tabindex: '-1', 'aria-hidden': 'true' }, [
    el('img', { src: `thumbs/fig-${f.n}.png`, alt: '', loading: 'lazy', width: '240', height: '150' }),
  ]);
  const title = el('a', { href: main, class: 'open' }, [
    el('span', { class: 'num', text: `Fig. ${f.n}` }), ` ${f.title}`,
  ]);
  const links = el('p', { class: 'links' });
  if (f.kind === 'code') {
    for (const s of f.source) links.append(el('span', {}, ['Implemented by ', el('a', { href: s.href, text: s.label })]));
    if (runs) links.append(el('span', {}, ['Runs in ', el('a', { href: runs, text: pageName })]));
  } else {
    links.append(el('span', {}, [f.kind === 'view' ? 'A small view made for this figure: ' : 'Opens ', el('a', { href: runs, text: pageName })]));
  }
  const li = el('li', { class: 'fig card', id: `fig-${f.n}`, 'data-n': String(f.n), 'data-kind': f.kind }, [
    thumb,
    el('div', { class: 'body' }, [
      el('h2', {}, [title, el('span', { class: `kind ${f.kind}`, text: KIND_LABEL[f.kind] })]),
      el('p', { class: 'caption', text: plainCaption(f.caption) }),
      el('p', { class: 'look', text: f.look }),
      links,
    ]),
  ]);
  li.dataset.text = [f.n, f.title, plainCaption(f.caption), f.look, pageName, KIND_LABEL[f.kind]].join(' ').toLowerCase();
  return li;
}

function matches(li, words) {
  return words.every((w) => (/^\d+$/.test(w) ? li.dataset.n.startsWith(w) : li.dataset.text.includes(w)));
}

function applySearch() {
  const words = search.value.toLowerCase().split(/[\s,.;:]+/).filter(Boolean);
  let shown = 0;
  for (const li of list.children) {
    li.hidden = !matches(li, words);
    if (!li.hidden) shown++;
  }
  count.textContent = words.length ? `${shown} of ${entries.length}` : `${entries.length} figures`;
  empty.hidden = shown > 0;
  if (current?.hidden) select(null);
}

const visible = () => [...list.children].filter((li) => !li.hidden);

function select(li, { focus = true, scroll = true } = {}) {
  current?.classList.remove('current');
  current = li;
  if (!li) return;
  li.classList.add('current');
  if (focus) li.querySelector('a.open').focus({ preventScroll: true });
  if (scroll) li.scrollIntoView({ block: 'nearest' });
}

function move(step) {
  const shown = visible();
  if (!shown.length) return;
  const at = current ? shown.indexOf(current) : -1;
  const next = at < 0 ? (step > 0 ? 0 : shown.length - 1) : Math.max(0, Math.min(shown.length - 1, at + step));
  select(shown[next]);
}

function onKey(ev) {
  if (ev.altKey || ev.ctrlKey || ev.metaKey) return;
  const inSearch = ev.target === search;
  if (ev.key === '/' && !inSearch) {
    ev.preventDefault();
    search.focus();
    search.select();
  } else if (ev.key === 'ArrowDown' || (!inSearch && ev.key === 'j')) {
    ev.preventDefault();
    move(1);
  } else if (ev.key === 'ArrowUp' || (!inSearch && ev.key === 'k')) {
    ev.preventDefault();
    if (current && visible().indexOf(current) === 0) {
      select(null);
      search.focus();
    } else move(-1);
  } else if (ev.key === 'Home' && !inSearch) {
    ev.preventDefault();
    select(visible()[0] ?? null);
  } else if (ev.key === 'End' && !inSearch) {
    ev.preventDefault();
    select(visible().at(-1) ?? null);
  } else if (ev.key === 'Enter' && inSearch) {
    const first = current ?? visible()[0];
    if (first) first.querySelector('a.open').click();
  } else if (ev.key === 'Escape' && inSearch) {
    search.value = '';
    applySearch();
  }
}

function selectFromHash() {
  const m = /^#fig-(\d+)$/.exec(location.hash);
  const li = m ? document.getElementById(`fig-${m[1]}`) : null;
  if (li) {
    li.hidden = false;
    select(li, { scroll: false });
    li.scrollIntoView({ block: 'center' });
  }
}

async function main() {
  try {
    const res = await fetch('figures.json');
    if (!res.ok) throw new Error(`figures.json: HTTP ${res.status}`);
    entries = (await res.json()).figures;
  } catch (err) {
    status.error(`Could not load the figure list: ${describeError(err)}`);
    document.body.dataset.ready = 'error';
    return;
  }
  list.append(...entries.map(entryItem));
  list.addEventListener('focusin', (ev) => {
    const li = ev.target.closest('li.fig');
    if (li && li !== current) select(li, { focus: false, scroll: false });
  });
  search.addEventListener('input', applySearch);
  document.addEventListener('keydown', onKey);
  window.addEventListener('hashchange', selectFromHash);
  applySearch();
  selectFromHash();
  window.__figures = {
    entries,
    visible: () => visible().map((li) => Number(li.dataset.n)),
    current: () => (current ? Number(current.dataset.n) : null),
  };
  document.body.dataset.ready = 'true';
  window.__figuresReady = true;
}

main();
