// The hostile cases of one export, derived from its valid call (calls.mjs) by a seeded
// choice among mutations of the issue's classes: non-finite and extreme numbers (NaN,
// +-Infinity, +-1e308, denormals, huge counts), wrong types, empty and huge arrays, BigInt
// arrays, Proxies of typed arrays, unknown options, disposed receivers and disposed objects
// as arguments. A case is (export name, index): the worker rebuilds it from the same seed.

import { rng } from '../random.mjs';  // the seeded generator the cases are drawn with

export function hashName(name) {
  let h = 2166136261;
  for (let i = 0; i < name.length; i++) h = Math.imul(h ^ name.charCodeAt(i), 16777619);
  return h >>> 0;
}

const isTyped = (v) => ArrayBuffer.isView(v) && !(v instanceof DataView);

const NUMBER_VARIANTS = [
  ['NaN', () => NaN], ['Infinity', () => Infinity], ['-Infinity', () => -Infinity],
  ['1e308', () => 1e308], ['-1e308', () => -1e308], ['denormal', () => 5e-324],
  ['-denormal', () => -5e-324], ['1e-300', () => 1e-300], ['-1', () => -1], ['0', () => 0],
  ['1e9', () => 1e9], ['2^31-1', () => 2 ** 31 - 1], ['2^53', () => 2 ** 53], ['2.5', () => 2.5],
  ['string', () => '1'], ['null', () => null], ['BigInt', () => 1n], ['object', () => ({})],
];
const ARRAY_VARIANTS = [
  ['empty', () => []],
  ['BigInt64Array', (v) => BigInt64Array.from(flat(v), (x) => BigInt(Math.trunc(Number(x) || 0)))],
  ['Proxy', (v) => new Proxy(isTyped(v) ? v.slice() : Float64Array.from(flat(v).map(Number)), {})],
  ['Proxy(array)', (v) => new Proxy(Array.isArray(v) ? v.slice() : Array.from(v), {})],
  ['string', () => '0,1,2'], ['null', () => null], ['number', () => 3],
  ['sparse', (v) => (Array.isArray(v) ? Object.assign(new Array(v.length), { 0: v[0] }) : new Array(3))],
  ['huge', (v) => (Array.isArray(v) && v.length ? Array.from({ length: 200000 }, (_, i) => v[i % v.length]) : new Float64Array(600000))],
  ['Float32Array', (v) => Float32Array.from(flat(v).map(Number))],
];
const OBJECT_VARIANTS = [
  ['null', () => null], ['string', () => 'x'], ['unknown option', (v) => ({ ...v, bogus: 1 })],
  ['Proxy', (v) => new Proxy({ ...v }, {})], ['array', () => []],
];
const STRING_VARIANTS = [['empty', () => ''], ['bogus', () => 'bogus'], ['number', () => 1], ['String object', (v) => new String(v)]];
const BOOLEAN_VARIANTS = [['string', () => 'true'], ['number', () => 1]];
const OWNED_VARIANTS = [['disposed', 'disposed'], ['plain object', () => ({})], ['null', () => null]];

function flat(v) {
  if (isTyped(v)) return Array.from(v);
  if (Array.isArray(v)) return v.flatMap((x) => (typeof x === 'number' ? [x] : Array.isArray(x) || isTyped(x) ? flat(x) : []));
  return [];
}

// Every path (list of keys) into args with the kind of value found there. Long arrays of
// numbers contribute their first and last element only.
function paths(value, path, out, depth) {
  const kind = value === null ? 'null'
    : typeof value === 'number' ? 'number'
      : typeof value === 'string' ? 'string'
        : typeof value === 'boolean' ? 'boolean'
          : typeof value?.dispose === 'function' ? 'owned'
            : Array.isArray(value) || isTyped(value) ? 'array'
              : typeof value === 'object' ? 'object' : 'other';
  if (path.length > 0) out.push({ path, kind });
  if (depth > 4) return;
  if (kind === 'array') {
    const n = value.length;
    const idx = n <= 4 ? [...Array(n).keys()] : [0, n - 1];
    for (const i of idx) paths(value[i], [...path, i], out, depth + 1);
  } else if (kind === 'object') {
    for (const k of Object.keys(value)) {
      if (k === 'data' && isTyped(value[k])) { out.push({ path: [...path, k], kind: 'array' }); continue; }
      paths(value[k], [...path, k], out, depth + 1);
    }
  }
}

const VARIANTS = { number: NUMBER_VARIANTS, array: ARRAY_VARIANTS, object: OBJECT_VARIANTS, string: STRING_VARIANTS, boolean: BOOLEAN_VARIANTS, owned: OWNED_VARIANTS };

// All mutations of one export's call, as descriptions { path, kind, variant }, plus the
// disposed receiver for methods; the suite picks `count` of them with the seed.
export function mutations(args, isMethod) {
  const found = [];
  paths(args, [], found, 0);
  const all = [];
  for (const { path, kind } of found)
    for (const [variant] of VARIANTS[kind] ?? []) all.push({ path, kind, variant });
  if (isMethod) all.push({ path: null, kind: 'receiver', variant: 'disposed' });
  // Too few or too many arguments.
  all.push({ path: null, kind: 'arity', variant: 'no arguments' });
  all.push({ path: null, kind: 'arity', variant: 'extra argument' });
  return all;
}

export function pick(all, count, seed) {
  const r = rng(seed);
  const must = all.filter((m) => m.kind === 'receiver');
  const rest = all.filter((m) => m.kind !== 'receiver');
  for (let i = rest.length - 1; i > 0; i--) {
    const j = Math.floor(r() * (i + 1));
    [rest[i], rest[j]] = [rest[j], rest[i]];
  }
  return [...must, ...rest.slice(0, Math.max(0, count - must.length))];
}

// args with the mutation applied (deep copies along the path). `dispose` disposes an owned
// value and returns it (for the 'disposed' variants).
export function apply(args, m) {
  if (m.kind === 'arity') return m.variant === 'no arguments' ? [] : [...args, { extra: true }];
  if (m.path === null) return args;
  const make = (VARIANTS[m.kind].find(([v]) => v === m.variant))[1];
  const set = (v, path) => {
    if (path.length === 0) {
      if (make === 'disposed') { v.dispose(); return v; }
      return make(v);
    }
    const [k, ...rest] = path;
    const copy = Array.isArray(v) ? v.slice() : isTyped(v) ? v.slice() : { ...v };
    if (isTyped(copy) && rest.length === 0 && typeof make === 'function') {
      const x = make(v[k]);
      if (typeof x !== 'number') {
        // A typed array cannot hold a non-number: replace the whole array by a plain one.
        const plain = Array.from(copy);
        plain[k] = x;
        return plain;
      }
      copy[k] = x;
      return copy;
    }
    copy[k] = set(v[k], rest);
    return copy;
  };
  return set(args, m.path);
}

export const describeMutation = (m) => (m.path === null ? `${m.kind}: ${m.variant}` : `args${m.path.map((k) => `[${JSON.stringify(k)}]`).join('')} (${m.kind}) -> ${m.variant}`);
