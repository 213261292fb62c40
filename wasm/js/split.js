// SPDX-License-Identifier: MIT
// The data-parallel calls of loadWorker({ threads }): which methods split their work across
// the pool's workers, how their arguments are cut, and how the parts join. Each item (a
// vertex, a parameter value, a row of pixels) is computed independently of the others, so a
// joined result has the same bytes as one worker's. A call that does not fit a rule (too
// small, an argument that is not a typed array, an `out` of another kind) runs whole, in one
// worker, as without the pool.

/** Below this many items a call is not worth the messages. */
export const MIN_ITEMS_PER_PART = 4096;

const isFloatArray = (v) => v instanceof Float64Array || v instanceof Float32Array;

// Contiguous item ranges [begin, end) for `parts` parts of n items.
function ranges(n, parts) {
  const out = [];
  for (let k = 0; k < parts; k++) out.push([Math.floor((n * k) / parts), Math.floor((n * (k + 1)) / parts)]);
  return out;
}

function joinArrays(parts) {
  const total = parts.reduce((s, p) => s + p.length, 0);
  const out = new parts[0].constructor(total);
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

// A batch call f(..., items, ..., out?): the arguments at `arrays` ([index, numbers per item]
// each) are typed arrays of the same n items, the result `outStride(target)` numbers per item;
// `out` (if any) the argument at `outAt`, accepted when it is a Float64Array of the result's
// length.
const batch = (arrays, outAt, outStride) => (args, target, workers) => {
  let n = -1;
  for (const [at, stride] of arrays) {
    const a = args[at];
    if (!isFloatArray(a) || a.length % stride !== 0) return null;
    if (n >= 0 && a.length / stride !== n) return null;
    n = a.length / stride;
  }
  const parts = Math.min(workers, Math.floor(n / MIN_ITEMS_PER_PART));
  if (parts < 2) return null;
  const out = args[outAt];
  if (out !== undefined && !(out instanceof Float64Array && out.length === n * outStride(target))) return null;
  return {
    // Each part's items copied into buffers of their own, moved to its worker (a view of the
    // caller's array would post the whole array behind it).
    parts: ranges(n, parts).map(([b, e]) => {
      const a = args.slice(0, outAt);
      for (const [at, stride] of arrays) a[at] = args[at].slice(b * stride, e * stride);
      return { args: a, transfer: arrays.map(([at]) => a[at].buffer) };
    }),
    join: joinArrays,
  };
};

// FeatureMorph.frame(t, out?): bands of rows through frameRows(t, y0, y1).
function featureFrame(args, target, workers) {
  const [t, out] = args;
  const { width, height } = target;
  const parts = Math.min(workers, Math.floor((width * height) / MIN_ITEMS_PER_PART), height);
  if (parts < 2 || typeof t !== 'number') return null;
  if (out !== undefined && !(out instanceof Uint8ClampedArray && out.length === 4 * width * height)) return null;
  return {
    method: 'frameRows',
    parts: ranges(height, parts).map(([y0, y1]) => ({ args: [t, y0, y1], transfer: [] })),
    join: (frames) => ({ width, height, data: joinArrays(frames.map((f) => f.data)) }),
  };
}

/**
 * 'Class.method' -> (args, target, workers) -> null, or { method?, parts: [{ args, transfer }], join }:
 * the parts call `method` (default: the same one) on each worker's copy of the object.
 */
export const SPLITS = {
  'Lattice.deform': batch([[0, 3]], 2, () => 3),
  'Curve.points': batch([[0, 1]], 1, (c) => c.dim),
  'Ease.sample': batch([[0, 1]], 1, () => 1),
  'QuaternionCurve.sample': batch([[0, 1]], 1, () => 4),
  'FeatureMorph.frame': featureFrame,
};

/** The API's own split functions (run by each worker's API object: no copies to make). */
export const API_SPLITS = {
  slerpBatch: batch([[0, 4], [1, 4], [2, 1]], 3, () => 4),
};

/** Methods that change their object: a copy in another worker gets them too. */
export const changesObject = (name) => /^set([A-Z]|$)|^reset$/.test(name);
