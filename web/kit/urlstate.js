// SPDX-License-Identifier: MIT
// kit/urlstate.js: page state in the URL's query string, shareable and reload-proof.
//
// A schema maps each key to a field: { def, parse(string) -> value | undefined,
// format(value) -> string, equal?(a, b), nearest?(string) -> value | undefined }.
// readState(schema) never throws: a missing or malformed value falls back to the field's
// default; a well-formed number outside its control's range is clamped to it (`nearest`:
// n=80 on a slider that ends at 60 reads as 60, size=300 among 128/256/384/512 as 256).
// urlWriter(schema) replaces the current history entry with a URL holding only the
// non-default values (so the defaults give a clean URL); it is debounced, flush() writes at
// once.
//
// A field.number keeps its range as { min, max, step } and a choice its `values`, so that
// the tests can check that every control and its URL key agree (window.__urlSchema).
//
// The kit's own key `figure` (kit/figure.js) is not part of any schema: a page opened from
// the figure index shows "Fig. N: caption" until its state first differs from the one it
// was opened with; that write drops the key. readState(schema) on the page's own URL also
// records what it could not use, for the tests: window.__urlReport = { unknown: keys no
// schema field nor the kit knows, rejected: keys whose value was malformed or out of range
// and so fell back to the default, clamped: keys whose number was moved into its range }.
// When a page's own URL had such parts, readState rewrites the address to the state in use
// at once and shows a one-line notice under the top bar (kit/urlnotice.js) naming them.
import { FIGURE_KEY, parseFigure, showFigureNote, clearFigureNote } from './figure.js';
import { showUrlNotice } from './urlnotice.js';

const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
const clone = (v) => (v === null || typeof v !== 'object' ? v : JSON.parse(JSON.stringify(v)));

const NUMBER = /^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i;
const finiteNumber = (s) => {
  if (!NUMBER.test(s)) return undefined;
  const v = Number(s);
  return Number.isFinite(v) ? v : undefined;
};

export const field = {
  // A number in [min, max] (a slider's range; step: its step, counted from min).
  number(def, { min = -Infinity, max = Infinity, integer = false, digits = 4, step = 0 } = {}) {
    const onGrid = (v) => !step || Math.abs((v - min) / step - Math.round((v - min) / step)) < 1e-9;
    return {
      def,
      min,
      max,
      step: step || (integer ? 1 : 0),
      parse(s) {
        const v = finiteNumber(s);
        if (v === undefined) return undefined;
        if (integer && !Number.isInteger(v)) return undefined;
        if (v < min || v > max || !onGrid(v)) return undefined;
        return v;
      },
      // The in-range value nearest to a well-formed number (on the step's grid); a fraction
      // for an integer stays malformed.
      nearest(s) {
        let v = finiteNumber(s);
        if (v === undefined || (integer && !Number.isInteger(v))) return undefined;
        v = Math.min(max, Math.max(min, v));
        if (step) v = Math.min(max, min + Math.round((v - min) / step) * step);
        return integer ? Math.round(v) : +v.toFixed(Math.max(digits, 6));
      },
      format: (v) => (integer ? String(v) : String(+v.toFixed(digits))),
    };
  },
  // One of a few numbers (a select of sizes); another number reads as the nearest of them.
  numberChoice(def, values) {
    return {
      def,
      values,
      parse: (s) => {
        const v = finiteNumber(s);
        return values.includes(v) ? v : undefined;
      },
      nearest(s) {
        const v = finiteNumber(s);
        if (v === undefined) return undefined;
        return values.reduce((best, x) => (Math.abs(x - v) < Math.abs(best - v) ? x : best), values[0]);
      },
      format: String,
    };
  },
  boolean(def) {
    return {
      def,
      parse: (s) => (s === '1' || s === 'true' ? true : s === '0' || s === 'false' ? false : undefined),
      format: (v) => (v ? '1' : '0'),
    };
  },
  choice(def, values) {
    return { def, values, parse: (s) => (values.includes(s) ? s : undefined), format: String };
  },
  // Points as "x,y;x,y;...": every number finite and within [lo, hi], count in range.
  points(def, { minCount = 0, maxCount = 200, lo = -1e6, hi = 1e6, digits = 2 } = {}) {
    return {
      def,
      parse(s) {
        if (s === '') return minCount === 0 ? [] : undefined;
        const parts = s.split(';');
        if (parts.length < minCount || parts.length > maxCount) return undefined;
        const out = [];
        for (const part of parts) {
          const xy = part.split(',');
          if (xy.length !== 2) return undefined;
          const p = xy.map((t) => (/^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i.test(t) ? Number(t) : NaN));
          if (!p.every((v) => Number.isFinite(v) && v >= lo && v <= hi)) return undefined;
          out.push(p);
        }
        return out;
      },
      format: (pts) => pts.map((p) => p.map((v) => String(+v.toFixed(digits))).join(',')).join(';'),
    };
  },
  // Tuples of `arity` numbers as "a,b,c;a,b,c;...": e.g. keys (t, v) or pins (t, x, y).
  // ranges: one [lo, hi] per column (default unbounded); check(list) -> false rejects the
  // whole list (e.g. times not increasing).
  tuples(def, { arity = 2, minCount = 0, maxCount = 200, ranges = [], digits = 3, check } = {}) {
    const num = /^\s*[-+]?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?\s*$/i;
    return {
      def,
      parse(s) {
        const parts = s === '' ? [] : s.split(';');
        if (parts.length < minCount || parts.length > maxCount) return undefined;
        const out = [];
        for (const part of parts) {
          const cols = part.split(',');
          if (cols.length !== arity) return undefined;
          const row = cols.map((t) => (num.test(t) ? Number(t) : NaN));
          for (let i = 0; i < arity; i++) {
            const [lo, hi] = ranges[i] || [-1e6, 1e6];
            if (!Number.isFinite(row[i]) || row[i] < lo || row[i] > hi) return undefined;
          }
          out.push(row);
        }
        if (check && !check(out)) return undefined;
        return out;
      },
      format: (rows) => rows.map((r) => r.map((v) => String(+v.toFixed(digits))).join(',')).join(';'),
    };
  },
};

export function defaults(schema) {
  const out = {};
  for (const [k, f] of Object.entries(schema)) out[k] = clone(f.def);
  return out;
}

// The figure the page was opened for ({ n, base: the state's search without the key }).
let figure = null;

export function readState(schema, search = typeof location !== 'undefined' ? location.search : '') {
  const out = defaults(schema);
  let params;
  try {
    params = new URLSearchParams(search);
  } catch {
    return out;
  }
  const rejected = [];
  const clamped = [];
  const given = {};
  for (const [k, f] of Object.entries(schema)) {
    if (!params.has(k)) continue;
    const raw = params.get(k);
    let v;
    let near;
    try {
      v = f.parse(raw);
      if (v === undefined && f.nearest) near = f.nearest(raw);
    } catch {
      v = undefined; /* garbage: keep the default */
    }
    if (v !== undefined) out[k] = v;
    else if (near !== undefined) {
      out[k] = near;
      clamped.push(k);
      given[k] = raw;
    } else {
      rejected.push(k);
      given[k] = raw;
    }
  }
  const ownUrl = typeof location !== 'undefined' && search === location.search;
  if (ownUrl) {
    const unknown = [...new Set(params.keys())].filter((k) => !(k in schema) && k !== FIGURE_KEY);
    const n = params.has(FIGURE_KEY) ? parseFigure(params.get(FIGURE_KEY)) : undefined;
    if (params.has(FIGURE_KEY) && n === undefined) rejected.push(FIGURE_KEY);
    if (typeof window !== 'undefined') {
      window.__urlReport = { unknown, rejected, clamped };
      window.__urlSchema = schema;
    }
    if (n !== undefined && !figure) {
      figure = { n, base: stateToSearch(out, schema) };
      showFigureNote(n);
    }
    if (unknown.length || rejected.length || clamped.length) {
      const fixed = stateToSearch(out, schema);
      const withFigure = n === undefined ? fixed : `${fixed}${fixed ? '&' : '?'}${FIGURE_KEY}=${n}`;
      try {
        history.replaceState(history.state, '', location.pathname + withFigure + location.hash);
      } catch {
        /* the next write catches up */
      }
      showUrlNotice({
        clamped: clamped.map((k) => ({ key: k, given: given[k], used: schema[k].format(out[k]) })),
        rejected: rejected.map((k) => ({ key: k, given: k === FIGURE_KEY ? params.get(k) : given[k] })),
        unknown,
      });
    }
  }
  return out;
}

export function stateToSearch(state, schema) {
  const params = new URLSearchParams();
  for (const [k, f] of Object.entries(schema)) {
    const v = state[k];
    if (v === undefined) continue;
    if ((f.equal || same)(v, f.def)) continue;
    params.set(k, f.format(v));
  }
  const s = params.toString().replace(/%2C/g, ',').replace(/%3B/g, ';');
  return s ? `?${s}` : '';
}

// Listeners told about every state a page's URL writer is given (kit/code.js refreshes on it).
const writeListeners = new Set();
export function onStateWrite(fn) {
  writeListeners.add(fn);
  return () => writeListeners.delete(fn);
}
const notifyWrite = () => {
  for (const fn of writeListeners) fn();
};

export function urlWriter(schema, delay = 200) {
  let timer = null;
  let latest = null;
  const write = () => {
    timer = null;
    if (!latest) return;
    const search = stateToSearch(latest, schema);
    latest = null;
    if (figure) {
      if (search === figure.base) return; // still the figure's state: keep its note and key
      figure = null;
      clearFigureNote();
    }
    if (search !== location.search) {
      try {
        history.replaceState(history.state, '', location.pathname + search + location.hash);
      } catch {
        /* too many history updates: the next write catches up */
      }
    }
  };
  return {
    write(state) {
      notifyWrite();
      latest = state;
      if (timer === null) timer = setTimeout(write, delay);
    },
    flush(state) {
      if (state) notifyWrite();
      if (state) latest = state;
      if (timer !== null) clearTimeout(timer);
      write();
    },
  };
}
