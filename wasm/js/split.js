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

/**
 * Whether split calls can share memory with the workers: SharedArrayBuffer exists and can be
 * posted (Node; in a browser only on a cross-origin isolated page).
 */
export const canShare = () => typeof SharedArrayBuffer === 'function' && globalThis.crossOriginIsolated !== false;

const isShared = (a) => typeof SharedArrayBuffer === 'function' && a.buffer instanceof SharedArrayBuffer;

/** Bytes of idle staging buffers kept for later split calls (see stage()). */
export const MAX_STAGED_BYTES = 128 * 1024 * 1024;

// Idle shared buffers for the items of split calls, reused: a fresh buffer costs a page fault
// per page on its first write, which on a virtual machine can cost more than the copy itself.
const idle = [];

// An idle shared buffer of at least `bytes` (or a new one), held by one call: `held` collects
// the buffers to give back when the call ends.
function acquire(bytes, held) {
  let best = -1;
  idle.forEach((b, i) => {
    if (b.byteLength >= bytes && (best < 0 || b.byteLength < idle[best].byteLength)) best = i;
  });
  const buffer = best >= 0 ? idle.splice(best, 1)[0] : new SharedArrayBuffer(bytes);
  held.push(buffer);
  return buffer;
}

// A shared copy of `a` for one call: `a` itself if it is shared memory already.
function stage(a, held) {
  if (isShared(a)) return a;
  const s = new a.constructor(acquire(a.byteLength, held), 0, a.length);
  s.set(a);
  return s;
}

// The buffers of a finished call back to the idle ones, the largest kept first.
function unstage(held) {
  idle.push(...held);
  idle.sort((x, y) => y.byteLength - x.byteLength);
  let total = 0;
  for (let i = 0; i < idle.length; i++) {
    total += idle[i].byteLength;
    if (total > MAX_STAGED_BYTES) idle.splice(i--, 1);
  }
}

// Idle ArrayBuffers for the bands of frames computed without shared memory: a band's buffer
// goes to its worker as the band's `out` and comes back, moved, with the band, so a run of
// split frames of one size makes no new buffers (each would cost a page fault per page on
// its first write). Kept up to MAX_STAGED_BYTES.
const idleBands = [];

// A band's `out` of `bytes` bytes from the idle buffers (moved to its worker), or undefined:
// the worker makes one, and it is kept when the band comes back.
function bandOut(bytes) {
  const i = idleBands.findIndex((b) => b.byteLength === bytes);
  return i < 0 ? undefined : new Uint8ClampedArray(idleBands.splice(i, 1)[0]);
}

// The bands' buffers, joined into the frame, back to the idle ones (only a band that is its
// whole buffer, as a posted result is).
function recycleBands(bands) {
  for (const d of bands) if (d.byteOffset === 0 && d.byteLength === d.buffer.byteLength && d.buffer instanceof ArrayBuffer) idleBands.unshift(d.buffer);
  let total = 0;
  for (let i = 0; i < idleBands.length; i++) {
    total += idleBands[i].byteLength;
    if (total > MAX_STAGED_BYTES) idleBands.splice(i--, 1);
  }
}

// One band's call: its arguments, with a recycled `out` (transferred) when there is one.
function bandPart(args, bytes) {
  const out = bandOut(bytes);
  return out ? { args: [...args, out], transfer: [out.buffer] } : { args, transfer: [] };
}

// The arguments of one part: args up to outAt with the items' slices, then `out` if given.
function partArgs(args, outAt, arrays, slices, out) {
  const a = args.slice(0, outAt);
  while (a.length < outAt) a.push(undefined);
  arrays.forEach(([at], j) => { a[at] = slices[j]; });
  if (out !== undefined) a[outAt] = out;
  return a;
}

// A batch call f(..., items, ..., out?): the arguments at `arrays` ([index, numbers per item]
// each) are typed arrays of the same n items, the result `outStride(target)` numbers per item;
// `out` (if any) the argument at `outAt`, accepted when it is a Float64Array of the result's
// length.
const batch = (arrays, outAt, outStride) => (args, target, workers, shared) => {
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
  const per = outStride(target);
  if (out !== undefined && !(out instanceof Float64Array && out.length === n * per)) return null;
  if (shared) {
    // Every worker reads its items from one shared copy and writes its results straight into
    // one shared output (the caller's `out` when that is shared memory itself): no join.
    const held = [];
    const ins = arrays.map(([at]) => stage(args[at], held));
    const result = out !== undefined && isShared(out) ? out : new Float64Array(new SharedArrayBuffer(8 * n * per));
    return {
      parts: ranges(n, parts).map(([b, e]) => ({
        args: partArgs(args, outAt, arrays, ins.map((a, j) => a.subarray(b * arrays[j][1], e * arrays[j][1])),
          result.subarray(b * per, e * per)),
        transfer: [],
      })),
      join: () => result,
      release: () => unstage(held),
    };
  }
  return {
    // Each part's items copied into buffers of their own, moved to its worker (a view of the
    // caller's array would post the whole array behind it).
    parts: ranges(n, parts).map(([b, e]) => {
      const slices = arrays.map(([at, stride]) => args[at].slice(b * stride, e * stride));
      return { args: partArgs(args, outAt, arrays, slices), transfer: slices.map((a) => a.buffer) };
    }),
    join: joinArrays,
  };
};

// A frame call frame(..., out?) of an object with width and height: bands of rows through
// frameRows(...rowArgs(args), y0, y1), `out` (if any) the argument at outAt, which then holds
// the joined frame. With shared memory the bands are written into one shared frame, copied
// once into the result: an ImageData cannot hold shared memory, so a frame's data is always
// an ordinary Uint8ClampedArray. Without, each band comes back in a buffer of its own,
// recycled as a later band's out (bandPart).
const frameBands = (outAt, accepts, rowArgs) => (args, target, workers, shared) => {
  const { width, height } = target;
  const parts = Math.min(workers, Math.floor((width * height) / MIN_ITEMS_PER_PART), height);
  if (parts < 2 || !accepts(args)) return null;
  const out = args[outAt];
  if (out !== undefined && !(out instanceof Uint8ClampedArray && out.length === 4 * width * height)) return null;
  const bands = ranges(height, parts);
  if (shared) {
    const held = [];
    const frame = new Uint8ClampedArray(acquire(4 * width * height, held), 0, 4 * width * height);
    return {
      method: 'frameRows',
      parts: bands.map(([y0, y1]) => ({ args: [...rowArgs(args), y0, y1, frame.subarray(4 * width * y0, 4 * width * y1)], transfer: [] })),
      join: () => ({ width, height, data: out ? (out.set(frame), out) : frame.slice() }),
      release: () => unstage(held),
    };
  }
  return {
    method: 'frameRows',
    parts: bands.map(([y0, y1]) => bandPart([...rowArgs(args), y0, y1], 4 * width * (y1 - y0))),
    join: (frames) => {
      const data = out ?? new Uint8ClampedArray(4 * width * height);
      frames.forEach((f, k) => data.set(f.data, 4 * width * bands[k][0]));
      recycleBands(frames.map((f) => f.data));
      return { width, height, data };
    },
  };
};

// MeshMorph.frame(t, out?): bands of columns through frameColumns(t, x0, x1). Its two-pass
// warp resamples rows, then columns of the first pass's image; a column of pass 2 reads one
// column of pass 1, and a pixel of pass 1 one row of the source (which every copy holds), so
// each worker runs both passes for its own columns and nothing passes between the workers.
// The bands are joined row by row into the frame (the caller's `out` when given); their
// buffers are recycled as later bands' out (bandPart).
function meshFrame(args, target, workers) {
  const [t, out] = args;
  const { width, height } = target;
  const parts = Math.min(workers, Math.floor((width * height) / MIN_ITEMS_PER_PART), width);
  if (parts < 2 || args.length > 2 || typeof t !== 'number') return null;
  if (out !== undefined && !(out instanceof Uint8ClampedArray && out.length === 4 * width * height)) return null;
  return {
    method: 'frameColumns',
    parts: ranges(width, parts).map(([x0, x1]) => bandPart([t, x0, x1], 4 * (x1 - x0) * height)),
    join: (bands) => {
      const frame = out ?? new Uint8ClampedArray(4 * width * height);
      for (const { x0, width: n, data } of bands)
        for (let y = 0; y < height; y++) frame.set(data.subarray(4 * n * y, 4 * n * (y + 1)), 4 * (width * y + x0));
      recycleBands(bands.map((b) => b.data));
      return { width, height, data: frame };
    },
  };
}

const isImage = (v) => v !== null && typeof v === 'object' && Number.isInteger(v.width) && Number.isInteger(v.height) &&
  v.width > 0 && v.height > 0 && v.data instanceof Uint8ClampedArray && v.data.length === 4 * v.width * v.height;

// crossDissolve(imageA, imageB, t): bands of rows of both images (each pixel is dissolved on
// its own), joined into a new frame.
function dissolve(args, target, workers, shared) {
  const [a, b, t] = args;
  if (args.length !== 3 || !isImage(a) || !isImage(b) || a.width !== b.width || a.height !== b.height || typeof t !== 'number') return null;
  const { width, height } = a;
  const parts = Math.min(workers, Math.floor((width * height) / MIN_ITEMS_PER_PART), height);
  if (parts < 2) return null;
  const held = [];
  const [da, db] = shared ? [stage(a.data, held), stage(b.data, held)] : [a.data, b.data];
  const band = (data, y0, y1) => (shared ? data.subarray(4 * width * y0, 4 * width * y1) : data.slice(4 * width * y0, 4 * width * y1));
  return {
    parts: ranges(height, parts).map(([y0, y1]) => {
      const pa = { width, height: y1 - y0, data: band(da, y0, y1) }, pb = { width, height: y1 - y0, data: band(db, y0, y1) };
      return { args: [pa, pb, t], transfer: shared ? [] : [pa.data.buffer, pb.data.buffer] };
    }),
    join: (frames) => ({ width, height, data: joinArrays(frames.map((f) => f.data)) }),
    release: () => unstage(held),
  };
}

/**
 * 'Class.method' -> (args, target, workers, shared) -> null, or
 * { method?, parts: [{ args, transfer }], join, release? }: the parts call `method` (default:
 * the same one) on each worker's copy of the object; release(), if any, runs when they are done.
 * `shared`: the parts may be given shared memory (canShare()).
 */
export const SPLITS = {
  'Lattice.deform': batch([[0, 3]], 2, () => 3),
  'Curve.points': batch([[0, 1]], 1, (c) => c.dim),
  'Ease.sample': batch([[0, 1]], 1, () => 1),
  'QuaternionCurve.sample': batch([[0, 1]], 1, () => 4),
  'FeatureMorph.frame': frameBands(1, ([t]) => typeof t === 'number', ([t]) => [t]),
  'MeshMorph.frame': meshFrame,
  'SequenceMorph.frame': frameBands(2, ([i, t]) => Number.isInteger(i) && (t === undefined || typeof t === 'number'), ([i, t]) => [i, t]),
  'GridDeformer.deform': batch([[0, 2]], 1, () => 2),
  'PolylineDeformer.deform': batch([[0, 2]], 2, () => 2),
};

/** The API's own split functions (run by each worker's API object: no copies to make). */
export const API_SPLITS = {
  slerpBatch: batch([[0, 4], [1, 4], [2, 1]], 3, () => 4),
  taper: batch([[0, 3]], 2, () => 3),
  twist: batch([[0, 3]], 2, () => 3),
  bend: batch([[0, 3]], 2, () => 3),
  deformChain: batch([[0, 3]], 2, () => 3),
  crossDissolve: dissolve,
};

/** Methods that change their object: a copy in another worker gets them too. */
export const changesObject = (name) => /^set([A-Z]|$)|^reset$/.test(name);
