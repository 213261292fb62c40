// SPDX-License-Identifier: MIT
// speed/panel.js: the side panel: read-outs, status, legend, hints, controls, presets.
import { button, select, slider, toggle } from '../kit/controls.js';
import { app, changed, clock, controls, state, status } from './app.js';
import { ABOUT, COLORS, EASES, GALLERY, PATH_FAMILIES, PENNER_NAMES, PRESETS, TOLERANCES } from './schema.js';
import { bezierField } from './bezier.js';
import { markGallery } from './gallery.js';

// ---- the side panel ------------------------------------------------------------------------

export const fmt = (v, d = 3) => (Number.isFinite(v) ? v.toFixed(d) : String(v));

export function renderPanel() {
  // Residuals of the fit.
  const wrap = document.getElementById('residuals-wrap');
  const table = document.getElementById('residuals');
  const fitM = app.model?.fit;
  wrap.hidden = !(state.src === 'pins' && fitM);
  if (fitM) {
    table.innerHTML = '<thead><tr><th>pin</th><th>t</th><th>x</th><th>y</th><th>residual</th></tr></thead><tbody>' +
      state.pins.map(([t, x, y], i) => `<tr><td>${i}</td><td>${fmt(t, 2)}</td><td>${fmt(x, 1)}</td><td>${fmt(y, 1)}</td><td class="${fitM.residuals[i] > 0.005 ? 'neg' : ''}">${fitM.residuals[i] < 1e-9 ? '0' : fitM.residuals[i].toFixed(3)}</td></tr>`).join('') +
      `</tbody><tfoot><tr><td colspan="4" style="text-align:left">${fitM.exact ? 'exact fit (EQ 51)' : 'least squares (EQ 52)'}, rms</td><td>${fitM.rms < 1e-9 ? '0' : fitM.rms.toFixed(3)}</td></tr></tfoot>`;
  }
  // Normalization report.
  const rep = document.getElementById('keys-report');
  if (state.e === 'velocity' && app.model?.report) {
    const r = app.model.report;
    const what = state.norm === 'scale' ? 'every key' : state.norm === 'adjustEnd' ? `keys ${r.firstAdjusted}…${state.vk.length - 1}` : 'none (as drawn)';
    rep.innerHTML =
      `<dt>distance covered as drawn</dt><dd id="orig-distance">${fmt(r.originalDistance, 4)}</dd>` +
      `<dt>factor applied</dt><dd id="norm-factor">× ${fmt(r.factor, 4)}</dd>` +
      `<dt>scaled</dt><dd>${what}</dd>` +
      `<dt>s(1) after</dt><dd>${fmt(app.model.plots.s[app.model.plots.s.length - 1], 4)}</dd>`;
  } else if (state.e === 'keys' && app.model?.plots) {
    rep.innerHTML = `<dt>keys</dt><dd>${state.dk.length}</dd><dt>s(1)</dt><dd>${fmt(app.model.plots.s[app.model.plots.s.length - 1], 4)}</dd>`;
  } else {
    rep.innerHTML = '';
  }
  const m = app.model;
  const len = m?.length;
  document.getElementById('path-about').textContent = state.src === 'pins'
    ? `Position-time pins (Figs. 48-49): a B-spline P(t) of degree ${state.deg} fitted so that P(t_j) ≈ P_j, exactly when there are as many control points as pins (EQ 51), in the least-squares sense otherwise (EQ 52). Its parameter is time, so the timing comes from the pins (the ease section does not apply).${len ? ` Length ${len.toFixed(1)}.` : ''}`
    : `Drag the points to reshape the path; the ticks mark equal steps of time, so they crowd where the object is slow.${len ? ` Length ${len.toFixed(1)}.` : ''}`;
  document.getElementById('live').textContent = app.ib ? `live C++ objects: ${app.ib.liveInstances()}` : '';
}

export function renderStatus() {
  const m = app.model;
  if (m?.error) status.error(m.error);
  else if (m?.notes.length) status.warn(m.notes.join(' '));
  else if (m?.springInfo) status.info(m.springInfo);
  else if (app.model?.exports?.errors.keyframes && state.km === 'offset-path') status.info(`offset-path needs a 2D path of degree ≤ 3: the preview uses transform keyframes.`);
  else status.clear();
}

export function renderLegend() {
  document.getElementById('legend').innerHTML =
    `<span class="item"><span class="swatch tick" style="background:${COLORS.tick}"></span>ticks at equal steps of time</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.dot}"></span>the object at t</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.v};border-radius:1px;height:3px"></span>velocity vector</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.s}"></span>s(t)</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.v}"></span>v(t)</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.a}"></span>a(t)</span>`;
}

export function renderHint() {
  document.getElementById('hint').innerHTML = state.src === 'pins'
    ? 'Click empty space to pin the object at (t, point), with t from the <b>Pin time</b> slider; drag a pin to move it; select one and the slider sets its time. <kbd>Delete</kbd> removes the selected pin. Drag on any plot to scrub; <kbd>Space</kbd> plays.'
    : 'Drag the points to reshape the path, click empty space to add one, <kbd>Delete</kbd> removes the selected point. Drag on any plot to scrub time; <kbd>Space</kbd> plays / pauses.';
}

export function updateTimeUi() {
  const slider = document.getElementById('time');
  if (document.activeElement !== slider || clock.playing) slider.value = state.t;
  document.getElementById('time-out').textContent = `t ${state.t.toFixed(3)} · ${(state.t * state.dur).toFixed(2)} s`;
}

export function refreshControls() {
  for (const c of controls) c.refresh();
  updateVisibility();
}

export function updateVisibility() {
  const e = state.e;
  const pins = state.src === 'pins';
  const vis = {
    pf: !pins, closed: !pins, deg: pins, cp: pins, pt: pins,
    k1: e === 'sineConstant', k2: e === 'sineConstant',
    t1: e === 'constAccel', t2: e === 'constAccel',
    x1: e === 'cubicBezier', y1: e === 'cubicBezier', x2: e === 'cubicBezier', y2: e === 'cubicBezier', bz: e === 'cubicBezier', cmp: !pins,
    n: e === 'steps', jump: e === 'steps', pn: e === 'penner',
    sm: e === 'spring', sd: e === 'spring' && state.sm === 'perceptual', sb: e === 'spring' && state.sm === 'perceptual',
    smass: e === 'spring' && state.sm === 'physical', sk: e === 'spring' && state.sm === 'physical',
    sc: e === 'spring' && state.sm === 'physical', sv: e === 'spring' && state.sm === 'physical',
    mono: e === 'keys', norm: e === 'velocity', vi: e === 'velocity', vfix: e === 'velocity' && state.norm === 'adjustEnd',
  };
  for (const c of controls) {
    if (c.key in vis) c.show(vis[c.key]);
    if (['e', 'k1', 'k2', 't1', 't2', 'x1', 'y1', 'x2', 'y2', 'n', 'jump', 'pn', 'sm', 'sd', 'sb', 'smass', 'sk', 'sc', 'sv'].includes(c.key) && pins) c.show(false);
  }
  const easeRef = EASES.find((x) => x.value === e);
  document.getElementById('ease-ref').textContent = pins ? 'from the pins' : easeRef.ref;
  document.getElementById('ease-about').textContent = pins
    ? 'The pins set the timing: the distance-time function plotted is the one the fitted curve implies, s(t) = length(t_min, t) / L (ib.impliedDistanceTime).'
    : ABOUT[e];
  document.getElementById('presets').hidden = pins;
  const keysSec = document.getElementById('sec-keys');
  keysSec.hidden = pins || !(e === 'keys' || e === 'velocity');
  document.getElementById('keys-title').firstChild.textContent = e === 'velocity' ? 'Velocity-time keys ' : 'Distance-time keys ';
  document.getElementById('keys-about').textContent = e === 'velocity'
    ? `Dashed: your velocity curve as drawn; solid: after normalization (${state.norm === 'none' ? 'none' : state.norm === 'scale' ? 'every velocity scaled' : `the first ${state.vfix} keys fixed (squares), the rest scaled`}). Drag keys up and down (the end keys stay at t = 0 and 1), click to add, Delete removes.`
    : 'Drag the keys, click to add one, Delete removes the selected key. Plotted: the distance-time curve through them.';
  renderPresets();
  markGallery();
  renderHint();
  if (!keysSec.hidden) app.keysCanvas?.drawNow();
}

export function presetMatches(set) {
  return Object.entries(set).every(([k, v]) => JSON.stringify(state[k]) === JSON.stringify(v));
}

export function renderPresets() {
  const el = document.getElementById('presets');
  el.innerHTML = '';
  for (const p of PRESETS[state.e] || []) {
    const b = button(p.label, () => applyPreset(p));
    b.dataset.preset = p.label;
    if (presetMatches(p.set)) b.classList.add('on');
    el.append(b);
  }
}

export function applyPreset(p) {
  for (const [k, v] of Object.entries(p.set)) state[k] = JSON.parse(JSON.stringify(v));
  app.keyHandles?.select(null);
  refreshControls();
  changed();
}

export function buildControls() {
  const make = (parent, c) => {
    parent.append(c.el);
    controls.push(c);
    return c;
  };
  const n2 = (v) => Number(v).toFixed(2);
  const onChange = (key) => {
    if (key === 'k1' && state.k1 > state.k2) state.k2 = state.k1;
    if (key === 'k2' && state.k2 < state.k1) state.k1 = state.k2;
    if (key === 't1' && state.t1 > state.t2) state.t2 = state.t1;
    if (key === 't2' && state.t2 < state.t1) state.t1 = state.t2;
    if (key === 'jump' && state.jump === 'none' && state.n < 2) state.n = 2;
    if (key === 'n' && state.jump === 'none' && state.n < 2) state.jump = 'end';
    if (key === 'src') app.handles?.select(null);
    refreshControls();
    changed();
  };
  const path = document.getElementById('path-controls');
  make(path, select(state, 'src', {
    label: 'Source',
    options: [{ value: 'editor', label: 'Path editor + ease' }, { value: 'pins', label: 'Position-time pins (fitted)' }],
    onChange,
  }));
  make(path, select(state, 'pf', { label: 'Family', options: PATH_FAMILIES, onChange }));
  const tg = document.createElement('div');
  tg.className = 'toggles';
  path.append(tg);
  make(tg, toggle(state, 'closed', { label: 'Closed', onChange }));
  make(path, slider(state, 'ticks', { label: 'Time ticks', min: 2, max: 61, step: 1, onChange }));
  const pin = document.getElementById('pin-controls');
  make(pin, slider(state, 'pt', {
    label: 'Pin time t', min: 0, max: 1, step: 0.01, format: n2,
    onChange: () => {
      const id = app.handles?.selected;
      if (id && id[0] === 'q') {
        const i = Number(id.slice(1));
        if (i < state.pins.length) {
          state.pins[i][0] = state.pt;
          changed();
          return;
        }
      }
      changed({ structural: false });
    },
  }));
  make(pin, slider(state, 'deg', { label: 'Degree', min: 1, max: 5, step: 1, onChange }));
  make(pin, slider(state, 'cp', {
    label: 'Control points', min: 0, max: 16, step: 1, format: (v) => (v === 0 ? 'exact' : String(v)), onChange,
    title: '0: as many as pins (exact fit); fewer: least squares',
  }));

  const ez = document.getElementById('ease-controls');
  make(ez, select(state, 'e', { label: 'Family', options: EASES, onChange: (k) => { app.keyHandles?.select(null); onChange(k); } }));
  make(ez, select(state, 'cmp', {
    label: 'Compare with (dashed grey)', options: [{ value: 'none', label: 'none' }, ...GALLERY.map((g) => ({ value: g.id, label: g.label }))], onChange,
  }));
  make(ez, slider(state, 'k1', { label: 'k1 (end of ease-in)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'k2', { label: 'k2 (start of ease-out)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 't1', { label: 't1 (end of acceleration)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 't2', { label: 't2 (start of deceleration)', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'x1', { label: 'x1', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'y1', { label: 'y1', min: -1, max: 2, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'x2', { label: 'x2', min: 0, max: 1, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'y2', { label: 'y2', min: -1, max: 2, step: 0.01, format: n2, onChange }));
  make(ez, bezierField(onChange));
  make(ez, slider(state, 'n', { label: 'Steps n', min: 1, max: 20, step: 1, onChange }));
  make(ez, select(state, 'jump', {
    label: 'Jump',
    options: [{ value: 'end', label: 'jump-end (end)' }, { value: 'start', label: 'jump-start (start)' },
      { value: 'both', label: 'jump-both' }, { value: 'none', label: 'jump-none' }],
    onChange,
  }));
  make(ez, select(state, 'pn', { label: 'Equation', options: PENNER_NAMES.map((n) => ({ value: n, label: n })), onChange }));
  make(ez, select(state, 'sm', {
    label: 'Spring given by',
    options: [{ value: 'perceptual', label: 'Duration + bounce (motion.dev)' }, { value: 'physical', label: 'Mass, stiffness, damping' }],
    onChange,
  }));
  make(ez, slider(state, 'sd', { label: 'Duration (s)', min: 0.05, max: 10, step: 0.05, format: n2, onChange }));
  make(ez, slider(state, 'sb', { label: 'Bounce', min: 0, max: 0.95, step: 0.01, format: n2, onChange }));
  make(ez, slider(state, 'smass', { label: 'Mass', min: 0.1, max: 10, step: 0.1, format: n2, onChange }));
  make(ez, slider(state, 'sk', { label: 'Stiffness', min: 1, max: 1000, step: 1, onChange }));
  make(ez, slider(state, 'sc', { label: 'Damping', min: 0.2, max: 100, step: 0.1, format: (v) => Number(v).toFixed(1), onChange }));
  make(ez, slider(state, 'sv', { label: 'Initial velocity (1/s)', min: -20, max: 20, step: 0.5, format: (v) => Number(v).toFixed(1), onChange }));

  const kc = document.getElementById('keys-controls');
  make(kc, toggle(state, 'mono', { label: 'Monotone (no overshoot)', onChange }));
  make(kc, select(state, 'norm', {
    label: 'Normalization',
    options: [{ value: 'scale', label: 'Scale every velocity' }, { value: 'adjustEnd', label: 'Keep fixed keys, adjust the end' },
      { value: 'none', label: 'None (as drawn)' }],
    onChange,
  }));
  make(kc, select(state, 'vi', { label: 'Between keys', options: [{ value: 'linear', label: 'Linear' }, { value: 'spline', label: 'Natural cubic spline' }], onChange }));
  make(kc, slider(state, 'vfix', { label: 'Fixed keys (from the start)', min: 0, max: 8, step: 1, onChange }));

  const exc = document.getElementById('export-controls');
  make(exc, select(state, 'tol', {
    label: 'linear() tolerance', options: TOLERANCES.map((t) => ({ value: t, label: t })), onChange,
  }));
  make(exc, select(state, 'km', {
    label: 'Keyframes', options: [{ value: 'offset-path', label: 'offset-path + linear() (exact path)' },
      { value: 'transform', label: 'transform samples (any path)' }], onChange,
  }));
  make(exc, slider(state, 'dur', { label: 'Duration', min: 0.5, max: 6, step: 0.25, format: (v) => `${Number(v).toFixed(2)} s`, onChange: () => {
    clock.seek(state.t);
    changed();
  } }));
  updateVisibility();
}
