// SPDX-License-Identifier: MIT
// curves/panel.js: the Curves page's side panel (length stats, the (u, s) table) and legend.
import { CONTINUITY, COLORS } from './schema.js';

export const fmt = (v, d) => (Number.isFinite(v) ? v.toFixed(d) : String(v));
export const small = (v) => (Math.abs(v) < 1e-9 ? '0' : v.toExponential(1));

// The stats, the (u, s) table and its note for the last build (model null: nothing built).
export function renderPanel(model, state, ib) {
  const stats = document.getElementById('stats');
  const tableEl = document.getElementById('table');
  const about = document.getElementById('table-about');
  if (!model) {
    stats.innerHTML = '<dt>total length</dt><dd>—</dd>';
    tableEl.innerHTML = '';
    about.textContent = '';
  } else {
    const e = model.entries;
    const forward = state.method === 'forward';
    const last = e.s.length ? e.s[e.s.length - 1] : 0;
    stats.innerHTML =
      `<dt>total length</dt><dd id="total-length">${fmt(model.length, 3)}</dd>` +
      (forward ? `<dt>chord sum (last entry)</dt><dd>${fmt(last, 3)}</dd>` : '') +
      `<dt>segments</dt><dd>${model.segments} (degree ${model.degree})</dd>` +
      `<dt>table entries</dt><dd>${e.u.length}</dd>` +
      `<dt>error estimate</dt><dd>${model.errorEstimate.toExponential(1)}</dd>` +
      `<dt title="share of the length where u(s) comes from a certified polynomial piece">u(s) in O(1)</dt>` +
      `<dd>${(100 * model.certifiedShare).toFixed(0)}% of s</dd>`;
    const breaks = new Set(model.breaks.map((b) => b.toFixed(9)));
    const limit = 400;
    const rows = [];
    const n = e.u.length;
    const pick = n <= limit ? [...Array(n).keys()] : [...Array(limit / 2).keys(), -1, ...Array.from({ length: limit / 2 }, (_, k) => n - limit / 2 + k)];
    for (const i of pick) {
      if (i < 0) {
        rows.push(`<tr><td colspan="4" style="text-align:center">… ${n - limit} more …</td></tr>`);
        continue;
      }
      const u = e.u[i];
      const s = e.s[i];
      const third = forward
        ? `<td class="${model.exact[i] - s > 1e-9 ? 'neg' : ''}">${small(model.exact[i] - s)}</td>`
        : `<td>${fmt(model.length > 0 ? s / model.length : 0, 4)}</td>`;
      rows.push(`<tr class="${breaks.has(u.toFixed(9)) ? 'joint' : ''}"><td>${i}</td><td>${fmt(u, 4)}</td><td>${fmt(s, 3)}</td>${third}</tr>`);
    }
    tableEl.innerHTML =
      `<thead><tr><th>index</th><th>u</th><th>s</th><th>${forward ? 'exact − s' : 's / L'}</th></tr></thead>` +
      `<tbody>${rows.join('')}</tbody>`;
    about.textContent = forward
      ? `Forward differences (Fig. 34): ${state.samples} equal steps of u, s summed from chord lengths, so every entry is a little short of the true length (column "exact − s", from table.distance(u)). Shaded rows are segment joints.`
      : 'Adaptive Gauss-Legendre integration (Fig. 36): entries at the subdivision points, each s exact to the tolerance; steep parts of s(u) are where the curve moves fast. Shaded rows are segment joints.';
  }
  document.getElementById('live').textContent = ib ? `live C++ objects: ${ib.liveInstances()}` : '';
  document.getElementById('compare-legend').style.display = model?.compare ? '' : 'none';
}

export function renderLegend() {
  const el = document.getElementById('legend');
  el.innerHTML =
    '<span class="group"><span class="group-title">Joints</span>' +
    CONTINUITY.map((c) => `<span class="item" style="color:${c.color}"><span class="swatch ring"></span><span style="color:var(--muted)">${c.label}</span></span>`).join('') +
    '</span><span class="group"><span class="group-title">Dots</span>' +
    `<span class="item"><span class="swatch" style="background:${COLORS.dotU}"></span>equal steps of u</span>` +
    `<span class="item"><span class="swatch" style="background:${COLORS.dotS}"></span>equal arc length</span></span>` +
    `<span class="group" id="compare-legend"><span class="item"><span class="swatch" style="background:${COLORS.compare}"></span>dashed: comparison curve</span></span>`;
}
