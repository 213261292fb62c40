// SPDX-License-Identifier: MIT
// speed/gallery.js: every built-in ease as a thumbnail (easings.net style); a click makes it
// the page's ease.
//
// buildGallery(box, onPick) draws one button per GALLERY entry (speed/schema.js): its s(t)
// curve sampled from the library (the ease is made, sampled and disposed at once) over the
// range it covers (an overshoot shows), the diagonal faint, and its name. markGallery()
// marks the entry that matches the current state (aria-pressed).
import { app, page, state } from './app.js';
import { makeEase } from './build.js';
import { GALLERY, COLORS } from './schema.js';

const W = 96;
const H = 60;
const N = 61;

function thumbnail(entry) {
  const canvas = document.createElement('canvas');
  const dpr = Math.min(2, window.devicePixelRatio || 1);
  canvas.width = W * dpr;
  canvas.height = H * dpr;
  canvas.style.width = `${W}px`;
  canvas.style.height = `${H}px`;
  canvas.setAttribute('aria-hidden', 'true');
  const ts = new Float64Array(N);
  for (let i = 0; i < N; i++) ts[i] = i / (N - 1);
  const ease = makeEase({ ...page.defaults(), ...entry.set });
  let s;
  try {
    s = ease.sample(ts);
  } finally {
    ease.dispose();
  }
  const lo = Math.min(0, ...s);
  const hi = Math.max(1, ...s);
  const pad = 6;
  const x = (t) => pad + t * (W - 2 * pad);
  const y = (v) => H - pad - ((v - lo) / (hi - lo)) * (H - 2 * pad);
  const ctx = canvas.getContext('2d');
  ctx.scale(dpr, dpr);
  ctx.strokeStyle = '#e2dfd6';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(x(0), y(0));
  ctx.lineTo(x(1), y(1));
  ctx.stroke();
  ctx.strokeStyle = COLORS.s;
  ctx.lineWidth = 1.8;
  ctx.beginPath();
  for (let i = 0; i < N; i++) {
    if (i === 0) ctx.moveTo(x(ts[i]), y(s[i]));
    else ctx.lineTo(x(ts[i]), y(s[i]));
  }
  ctx.stroke();
  return canvas;
}

const matches = (entry) => Object.entries(entry.set).every(([k, v]) => state[k] === v);

export function markGallery() {
  for (const b of document.querySelectorAll('#gallery button')) {
    const entry = GALLERY.find((g) => g.id === b.dataset.ease);
    b.setAttribute('aria-pressed', String(state.src !== 'pins' && matches(entry)));
  }
}

export function buildGallery(box, onPick) {
  if (!app.ib) return;
  box.replaceChildren();
  for (const entry of GALLERY) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'ease-thumb';
    b.dataset.ease = entry.id;
    b.title = `Use ${entry.label}`;
    const name = document.createElement('span');
    name.textContent = entry.label;
    b.append(thumbnail(entry), name);
    b.addEventListener('click', () => onPick(entry));
    box.append(b);
  }
  markGallery();
}
