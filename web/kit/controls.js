// SPDX-License-Identifier: MIT
// kit/controls.js: labelled sliders, selects, toggles and buttons bound to a state object.
//
// Each control reads state[key] when built and on refresh(), and writes state[key] then
// calls onChange(key, value) when the user changes it. Every maker returns
// { el, key, refresh(), show(visible), enable(enabled) }.

let uid = 0;
const nextId = (p) => `${p}-${++uid}`;

function row(label, input, extra) {
  const el = document.createElement('div');
  el.className = 'ctl';
  const lab = document.createElement('label');
  lab.className = 'ctl-label';
  lab.textContent = label;
  lab.htmlFor = input.id;
  el.append(lab);
  if (extra) el.append(extra);
  el.append(input);
  return el;
}

function common(el, key, refresh, inputs) {
  return {
    el,
    key,
    refresh,
    show(visible) {
      el.hidden = !visible;
    },
    enable(enabled) {
      for (const i of inputs) i.disabled = !enabled;
      el.classList.toggle('disabled', !enabled);
    },
  };
}

// slider(state, key, { label, min, max, step, format, onChange, title })
export function slider(state, key, opts) {
  const { label, min, max, step = 0.01, format = (v) => String(v), onChange = () => {}, title } = opts;
  const input = document.createElement('input');
  input.type = 'range';
  input.id = nextId(key);
  input.min = min;
  input.max = max;
  input.step = step;
  input.dataset.key = key;
  const out = document.createElement('output');
  out.className = 'ctl-value';
  out.htmlFor = input.id;
  const el = row(label, input, out);
  el.classList.add('ctl-slider');
  if (title) el.title = title;
  const refresh = () => {
    input.value = state[key];
    out.textContent = format(state[key]);
  };
  input.addEventListener('input', () => {
    const v = Number(input.value);
    state[key] = v;
    out.textContent = format(v);
    onChange(key, v);
  });
  refresh();
  return common(el, key, refresh, [input]);
}

// select(state, key, { label, options: [{ value, label }], onChange })
export function select(state, key, opts) {
  const { label, options, onChange = () => {}, title } = opts;
  const input = document.createElement('select');
  input.id = nextId(key);
  input.dataset.key = key;
  for (const o of options) {
    const opt = document.createElement('option');
    opt.value = o.value;
    opt.textContent = o.label;
    input.append(opt);
  }
  const el = row(label, input);
  el.classList.add('ctl-select');
  if (title) el.title = title;
  const refresh = () => {
    input.value = state[key];
  };
  input.addEventListener('change', () => {
    state[key] = input.value;
    onChange(key, input.value);
  });
  refresh();
  return common(el, key, refresh, [input]);
}

// toggle(state, key, { label, onChange }): a checkbox for a boolean.
export function toggle(state, key, opts) {
  const { label, onChange = () => {}, title } = opts;
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.id = nextId(key);
  input.dataset.key = key;
  const el = document.createElement('div');
  el.className = 'ctl ctl-toggle';
  const lab = document.createElement('label');
  lab.htmlFor = input.id;
  lab.textContent = label;
  el.append(input, lab);
  if (title) el.title = title;
  const refresh = () => {
    input.checked = !!state[key];
  };
  input.addEventListener('change', () => {
    state[key] = input.checked;
    onChange(key, input.checked);
  });
  refresh();
  return common(el, key, refresh, [input]);
}

export function button(label, onClick, { className = '', title } = {}) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = label;
  if (className) b.className = className;
  if (title) b.title = title;
  b.addEventListener('click', onClick);
  return b;
}
