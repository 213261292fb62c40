// SPDX-License-Identifier: MIT
// speed/cssround.js: a linear() easing written with as few digits as the tolerance allows.
//
// The library prints every stop with 6 significant digits. roundedLinear(stops, ease, tol)
// rewrites them with d decimals for s and d - 2 for the percentages (the same absolute
// precision in t), for the smallest d in 1..7 whose piecewise-linear function still stays
// within tol of the ease on a dense check (CHECK evenly spaced times), and returns
// { css, chars, maxError, digits } (maxError: that check's largest |s(t) - linear(t)|), or
// null when even 7 digits do not (the library's own string is then the answer).
const CHECK = 20001;

const trim = (v, d) => {
  const s = v.toFixed(Math.max(0, d));
  return s.includes('.') ? s.replace(/0+$/, '').replace(/\.$/, '') : s;
};
const clean = (s) => (s === '-0' ? '0' : s);

function format(stops, d) {
  const last = stops.length - 1;
  const parts = stops.map((p, i) => {
    const v = clean(trim(p.s, d));
    // First and last stops at 0 and 1 need no position (CSS puts them at 0% and 100%).
    if ((i === 0 && p.t === 0) || (i === last && p.t === 1)) return v;
    return `${v} ${clean(trim(100 * p.t, d - 2))}%`;
  });
  return `linear(${parts.join(', ')})`;
}

// The rounded stops read back as CSS would: values and positions as printed.
function parseBack(stops, d) {
  return stops.map((p) => ({ t: Number(trim(100 * p.t, d - 2)) / 100, s: Number(trim(p.s, d)) }));
}

// linear(t) of sorted stops at increasing times ts; at a jump (equal t) the later stop
// holds from t on.
export function evaluateLinear(stops, ts) {
  const out = new Float64Array(ts.length);
  let i = 1;
  for (let k = 0; k < ts.length; k++) {
    const t = ts[k];
    if (t <= stops[0].t) {
      out[k] = stops[0].s;
      continue;
    }
    while (i < stops.length && t >= stops[i].t) i++;
    if (i >= stops.length) {
      out[k] = stops[stops.length - 1].s;
      continue;
    }
    const a = stops[i - 1];
    const b = stops[i];
    out[k] = b.t > a.t ? a.s + ((b.s - a.s) * (t - a.t)) / (b.t - a.t) : b.s;
  }
  return out;
}

// "linear(0, 0.5 25%, 1)" -> stops [{ t, s }] (positions missing only on the first and last).
export function parseLinear(css) {
  const inner = /^linear\((.*)\)$/.exec(css)[1];
  const parts = inner.split(',').map((p) => p.trim().split(/\s+/));
  return parts.map((p, i) => ({ s: Number(p[0]), t: p[1] ? Number(p[1].replace('%', '')) / 100 : i === 0 ? 0 : 1 }));
}

export function roundedLinear(stops, ease, tol) {
  if (!stops.length || stops[0].t !== 0) return null;
  const ts = new Float64Array(CHECK);
  for (let i = 0; i < CHECK; i++) ts[i] = i / (CHECK - 1);
  const exact = ease.sample(ts);
  const jumps = new Set();
  for (let i = 1; i < stops.length; i++) if (stops[i].t === stops[i - 1].t) jumps.add(stops[i].t);
  for (let d = 1; d <= 7; d++) {
    const back = parseBack(stops, d);
    // Rounding must keep the positions in order (two stops of a jump may coincide).
    if (back.some((p, i) => i > 0 && p.t < back[i - 1].t)) continue;
    const lin = evaluateLinear(back, ts);
    let err = 0;
    for (let i = 0; i < CHECK && err <= tol; i++) {
      if (jumps.has(ts[i])) continue;
      err = Math.max(err, Math.abs(exact[i] - lin[i]));
    }
    if (err > tol) continue;
    const css = format(stops, d);
    return { css, chars: css.length, maxError: err, digits: d };
  }
  return null;
}
