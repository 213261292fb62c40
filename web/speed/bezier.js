// SPDX-License-Identifier: MIT
// speed/bezier.js: typing or pasting a CSS cubic-bezier() easing.
//
// parseCubicBezier(text) -> { value: [x1, y1, x2, y2] } | { error }: accepts
// "cubic-bezier(0.25, 0.1, 0.25, 1)", the four numbers alone, or a CSS keyword (ease,
// ease-in, ease-out, ease-in-out, linear); x1 and x2 are times and must lie in [0, 1], y1
// and y2 in the page's [-1, 2]. bezierField(onChange) is the text field of the Ease section
// (a control for kit/controls.js's list: { el, key: 'bz', refresh, show, enable }).
import { state } from './app.js';

const KEYWORDS = {
  linear: [0, 0, 1, 1],
  ease: [0.25, 0.1, 0.25, 1],
  'ease-in': [0.42, 0, 1, 1],
  'ease-out': [0, 0, 0.58, 1],
  'ease-in-out': [0.42, 0, 0.58, 1],
};
const NUM = /^[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?$/i;

export function parseCubicBezier(text) {
  const s = String(text).trim().replace(/;$/, '').trim().toLowerCase();
  if (KEYWORDS[s]) return { value: KEYWORDS[s] };
  const inner = /^cubic-bezier\((.*)\)$/.exec(s);
  const parts = (inner ? inner[1] : s).split(/[\s,]+/).filter(Boolean);
  if (parts.length !== 4 || !parts.every((p) => NUM.test(p))) {
    return { error: 'Write four numbers, as in cubic-bezier(0.25, 0.1, 0.25, 1).' };
  }
  const v = parts.map(Number);
  if (v[0] < 0 || v[0] > 1 || v[2] < 0 || v[2] > 1) {
    return { error: 'The first and third numbers are times: they must lie between 0 and 1.' };
  }
  if (v[1] < -1 || v[1] > 2 || v[3] < -1 || v[3] > 2) {
    return { error: 'The second and fourth numbers must lie between -1 and 2 here.' };
  }
  return { value: v };
}

const text = () => `cubic-bezier(${state.x1}, ${state.y1}, ${state.x2}, ${state.y2})`;

export function bezierField(onChange) {
  const el = document.createElement('div');
  el.className = 'ctl bezier-field';
  const label = document.createElement('label');
  label.className = 'ctl-label';
  label.textContent = 'Type or paste';
  label.htmlFor = 'bezier-text';
  const input = document.createElement('input');
  input.type = 'text';
  input.id = 'bezier-text';
  input.spellcheck = false;
  input.autocomplete = 'off';
  input.className = 'code-input';
  const msg = document.createElement('span');
  msg.className = 'small field-error';
  msg.id = 'bezier-error';
  msg.setAttribute('role', 'status');
  el.append(label, input, msg);
  const apply = () => {
    const r = parseCubicBezier(input.value);
    if (r.error) {
      msg.textContent = r.error;
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    msg.textContent = '';
    input.removeAttribute('aria-invalid');
    [state.x1, state.y1, state.x2, state.y2] = r.value;
    onChange('bz');
  };
  input.addEventListener('change', apply);
  input.addEventListener('keydown', (ev) => {
    if (ev.key === 'Enter') apply();
  });
  input.addEventListener('paste', () => setTimeout(apply));
  const refresh = () => {
    if (document.activeElement !== input) input.value = text();
  };
  refresh();
  return {
    el,
    key: 'bz',
    refresh,
    show(visible) { el.hidden = !visible; },
    enable(on) { input.disabled = !on; },
  };
}
