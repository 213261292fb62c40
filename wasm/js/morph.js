// SPDX-License-Identifier: MIT
// Image morphing (inbetween/morph.hpp): feature lines (Beier-Neely, Figs. 110-113, EQ 73),
// two-pass mesh warping (Figs. 104-108), cross-dissolve and animated sequences (Fig. 109).
//
// Images are { width, height, data } with data a Uint8ClampedArray or Uint8Array of RGBA bytes
// (an ImageData works as is). Frames come back as { width, height, data: Uint8ClampedArray },
// usable with `new ImageData(f.data, f.width, f.height)`; pass `out` (a Uint8ClampedArray of
// 4 * width * height) to reuse one buffer per frame. Types are checked here; the rules
// (same sizes, non-zero lines, grid topology, ...) are the core's and arrive as RangeErrors.
import { Owned, handleOf } from './owned.js';
import { boolean, choiceName, describe, finite, integer, isArrayOf, isFlatNumbers, isTypedArray, options, toPointArrays } from './args.js';

// t of a morph: any number within +-1e150 (outside [0, 1] it extrapolates the lines and grids,
// which are within +-1e150 too, so the products stay finite; the core's limit).
function morphTime(fn, t) {
  finite(fn, 't', t);
  if (!(Math.abs(t) <= 1e150)) throw new RangeError(`${fn}: t must be finite and within +-1e150 (got ${t})`);
  return t;
}

const MODES = ['absolute', 'relative'];
const INTERPOLATIONS = ['endpoints', 'centerAngleLength'];
const FEATURE_DEFAULTS = { a: 1, b: 2, p: 0.5, mode: 'absolute', interpolation: 'endpoints', simd: true };

/** { width, height, data } -> the same, checked for types (sizes are the core's rule). */
function image(fn, name, im) {
  if (im === null || typeof im !== 'object' || Array.isArray(im))
    throw new TypeError(`${fn}: ${name} must be an image { width, height, data } (got ${describe(im)})`);
  integer(fn, `${name}.width`, im.width, 0);
  integer(fn, `${name}.height`, im.height, 0);
  const d = im.data;
  if (!(isArrayOf(d, Uint8ClampedArray) || isArrayOf(d, Uint8Array)))
    throw new TypeError(`${fn}: ${name}.data must be a Uint8ClampedArray or Uint8Array of RGBA bytes (got ${describe(d)})`);
  return im;
}

function coord(fn, name, v) {
  if (typeof v !== 'number') throw new TypeError(`${fn}: ${name} must be a number (got ${describe(v)})`);
  if (!Number.isFinite(v)) throw new RangeError(`${fn}: ${name} must be finite (got ${v})`);
  return v;
}

function segmentInto(fn, name, seg, out, at) {
  if (!Array.isArray(seg) || seg.length !== 2)
    throw new TypeError(`${fn}: ${name} must be a segment [[x1, y1], [x2, y2]] (got ${describe(seg)}${Array.isArray(seg) ? ` of ${seg.length}` : ''})`);
  for (let e = 0; e < 2; e++) {
    const p = seg[e];
    if (!(Array.isArray(p) || isTypedArray(p)) || p.length !== 2)
      throw new TypeError(`${fn}: ${name}[${e}] must be a point [x, y] (got ${describe(p)})`);
    out[at + 2 * e] = coord(fn, `${name}[${e}][0]`, p[0]);
    out[at + 2 * e + 1] = coord(fn, `${name}[${e}][1]`, p[1]);
  }
}

/**
 * Line pairs -> Float64Array of 8 numbers each (a1 a2 b1 b2). A pair is [segmentA, segmentB]
 * or { a: segmentA, b: segmentB }, a segment [[x1, y1], [x2, y2]] in pixels. A Float64Array
 * of 8 numbers per pair passes through.
 */
export function toLinePairs(fn, name, lines) {
  if (isArrayOf(lines, Float64Array)) {
    if (lines.length % 8 !== 0) throw new RangeError(`${fn}: ${name} has ${lines.length} numbers, not 8 per line pair`);
    return lines;
  }
  if (!Array.isArray(lines)) throw new TypeError(`${fn}: ${name} must be an array of line pairs (got ${describe(lines)})`);
  const out = new Float64Array(8 * lines.length);
  lines.forEach((pair, i) => {
    let a, b;
    if (Array.isArray(pair) && pair.length === 2) [a, b] = pair;
    else if (pair !== null && typeof pair === 'object' && !Array.isArray(pair) && 'a' in pair && 'b' in pair) ({ a, b } = pair);
    else throw new TypeError(`${fn}: ${name}[${i}] must be a pair [segmentA, segmentB] or { a, b } (got ${describe(pair)})`);
    segmentInto(fn, `${name}[${i}].a`, a, out, 8 * i);
    segmentInto(fn, `${name}[${i}].b`, b, out, 8 * i + 4);
  });
  return out;
}

function fromLinePairs(flat) {
  const out = [];
  for (let i = 0; i < flat.length; i += 8)
    out.push({ a: [[flat[i], flat[i + 1]], [flat[i + 2], flat[i + 3]]], b: [[flat[i + 4], flat[i + 5]], [flat[i + 6], flat[i + 7]]] });
  return out;
}

function fromSegments(flat) {
  const out = [];
  for (let i = 0; i < flat.length; i += 4) out.push([[flat[i], flat[i + 1]], [flat[i + 2], flat[i + 3]]]);
  return out;
}

/** { cols, rows, points } -> { cols, rows, flat }: points [[x, y], ...] row-major, or flat numbers. */
function toGrid(fn, name, g) {
  if (g === null || typeof g !== 'object' || Array.isArray(g))
    throw new TypeError(`${fn}: ${name} must be a grid { cols, rows, points } (got ${describe(g)})`);
  integer(fn, `${name}.cols`, g.cols, 0);
  integer(fn, `${name}.rows`, g.rows, 0);
  const pts = g.points;
  let flat;
  if (isArrayOf(pts, Float64Array)) flat = pts;
  else if (isFlatNumbers(pts)) {
    flat = Float64Array.from(pts);
  } else if (Array.isArray(pts)) {
    flat = new Float64Array(2 * pts.length);
    pts.forEach((p, i) => {
      if (!(Array.isArray(p) || isTypedArray(p)) || p.length !== 2)
        throw new TypeError(`${fn}: ${name}.points[${i}] must be a point [x, y] (got ${describe(p)})`);
      flat[2 * i] = coord(fn, `${name}.points[${i}][0]`, p[0]);
      flat[2 * i + 1] = coord(fn, `${name}.points[${i}][1]`, p[1]);
    });
  } else {
    throw new TypeError(`${fn}: ${name}.points must be an array of [x, y] points or a Float64Array (got ${describe(pts)})`);
  }
  if (flat.length % 2 !== 0) throw new RangeError(`${fn}: ${name}.points has ${flat.length} numbers, not 2 per point`);
  for (let i = 0; i < flat.length; i++)
    if (!Number.isFinite(flat[i])) throw new RangeError(`${fn}: ${name}.points[${i >> 1}] must be finite (got ${flat[i]})`);
  return { cols: g.cols, rows: g.rows, flat };
}

const gridOut = (cols, rows, flat) => ({ cols, rows, points: toPointArrays(flat, 2) });

function featureOptions(fn, opts) {
  const o = options(fn, opts, FEATURE_DEFAULTS);
  return [finite(fn, 'options.a', o.a), finite(fn, 'options.b', o.b), finite(fn, 'options.p', o.p),
    choiceName(fn, 'options.mode', o.mode, MODES), choiceName(fn, 'options.interpolation', o.interpolation, INTERPOLATIONS),
    boolean(fn, 'options.simd', o.simd)];
}

function outArray(fn, out, n, needs = '4 * width * height') {
  if (out === undefined) return undefined;
  if (!(isArrayOf(out, Uint8ClampedArray))) throw new TypeError(`${fn}: out must be a Uint8ClampedArray (got ${describe(out)})`);
  if (out.length !== n) throw new RangeError(`${fn}: out holds ${out.length} bytes, needs ${needs} = ${n}`);
  return out;
}

function frameOf(width, height, result) {
  const data = isArrayOf(result, Uint8ClampedArray) ? result : new Uint8ClampedArray(result.buffer, result.byteOffset, result.length);
  return { width, height, data };
}

export class ImageMorph extends Owned {
  /** @internal */
  constructor(handle) {
    super(handle);
    this.width = handle.width();
    this.height = handle.height();
  }

  #render(fn, which, t, out) {
    const h = handleOf(this, fn);
    morphTime(fn, t);
    const o = outArray(fn, out, 4 * this.width * this.height);
    return frameOf(this.width, this.height, h.render(which, t, o));
  }

  /** The morph at t: both images warped to the in-between features and cross-dissolved. */
  frame(t, out) { return this.#render(`${this.constructor.name}.frame`, 2, t, out); }
  /** Image A warped to the features at t. */
  warpA(t, out) { return this.#render(`${this.constructor.name}.warpA`, 0, t, out); }
  /** Image B warped to the features at t. */
  warpB(t, out) { return this.#render(`${this.constructor.name}.warpB`, 1, t, out); }

  /**
   * frame(t), warpA(t) and warpB(t) at the cost of one frame (the same bytes):
   * { frame, warpA, warpB }; out, optional, holds Uint8ClampedArrays to fill, by the same names.
   */
  frameAndWarps(t, out) {
    const fn = `${this.constructor.name}.frameAndWarps`;
    const h = handleOf(this, fn);
    morphTime(fn, t);
    const n = 4 * this.width * this.height;
    const o = options(fn, out, { frame: undefined, warpA: undefined, warpB: undefined });
    const r = h.renderAll(t, outArray(fn, o.frame, n), outArray(fn, o.warpA, n), outArray(fn, o.warpB, n));
    return { frame: frameOf(this.width, this.height, r.frame), warpA: frameOf(this.width, this.height, r.warpA),
      warpB: frameOf(this.width, this.height, r.warpB) };
  }
}

export class FeatureMorph extends ImageMorph {
  /** The line pairs, as { a, b } segments. */
  get lines() {
    return fromLinePairs(handleOf(this, 'FeatureMorph.lines').lines());
  }

  setLines(lines) {
    const fn = 'FeatureMorph.setLines';
    const h = handleOf(this, fn);
    h.setLines(toLinePairs(fn, 'lines', lines));
  }

  setOptions(opts) {
    const fn = 'FeatureMorph.setOptions';
    const h = handleOf(this, fn);
    h.setOptions(...featureOptions(fn, opts));
  }

  /**
   * Rows [y0, y1) of frame(t) as { width, height: y1 - y0, y0, data }: rows are independent,
   * so Workers (each with its own morph of the same images) can share a frame.
   */
  frameRows(t, y0, y1, out) {
    const fn = 'FeatureMorph.frameRows';
    const h = handleOf(this, fn);
    morphTime(fn, t);
    integer(fn, 'y0', y0);
    integer(fn, 'y1', y1);
    // Checked here too, before the output buffer is sized from them.
    if (!(y0 >= 0 && y0 < y1 && y1 <= this.height))
      throw new RangeError(`${fn}: rows must satisfy 0 <= y0 < y1 <= height = ${this.height} (got ${y0}, ${y1})`);
    const o = outArray(fn, out, 4 * this.width * Math.max(y1 - y0, 0), '4 * width * (y1 - y0)');
    const f = frameOf(this.width, y1 - y0, h.renderRows(t, y0, y1, o));
    return { ...f, y0 };
  }

  /** The intermediate lines at t. */
  linesAt(t) {
    const fn = 'FeatureMorph.linesAt';
    return fromSegments(handleOf(this, fn).linesAt(morphTime(fn, t)));
  }
}

export class MeshMorph extends ImageMorph {
  /** @internal */
  constructor(handle) {
    super(handle);
    this.cols = handle.cols();
    this.rows = handle.rows();
  }

  /**
   * Columns [x0, x1) of frame(t) as { width: x1 - x0, height, x0, data }: both passes for just
   * those columns (a pixel of pass 1 reads one source row, a column of pass 2 one column of
   * pass 1), so workers, each with its own morph of the same images, can share a frame.
   */
  frameColumns(t, x0, x1, out) {
    const fn = 'MeshMorph.frameColumns';
    const h = handleOf(this, fn);
    morphTime(fn, t);
    integer(fn, 'x0', x0);
    integer(fn, 'x1', x1);
    // Checked here too, before the output buffer is sized from them.
    if (!(x0 >= 0 && x0 < x1 && x1 <= this.width))
      throw new RangeError(`${fn}: columns must satisfy 0 <= x0 < x1 <= width = ${this.width} (got ${x0}, ${x1})`);
    const o = outArray(fn, out, 4 * (x1 - x0) * this.height, '4 * (x1 - x0) * height');
    return { ...frameOf(x1 - x0, this.height, h.renderColumns(t, x0, x1, o)), x0 };
  }

  setGrids(gridA, gridB) {
    const fn = 'MeshMorph.setGrids';
    const h = handleOf(this, fn);
    const a = toGrid(fn, 'gridA', gridA), b = toGrid(fn, 'gridB', gridB);
    h.setGrids(a.cols, a.rows, a.flat, b.cols, b.rows, b.flat);
    this.cols = a.cols;
    this.rows = a.rows;
  }

  /** The intermediate grid at t. */
  gridAt(t) {
    const fn = 'MeshMorph.gridAt';
    return gridOut(this.cols, this.rows, handleOf(this, fn).gridAt(morphTime(fn, t)));
  }
}

export class SequenceMorph extends Owned {
  /** @internal */
  constructor(handle) {
    super(handle);
    this.frames = handle.frames();
    this.width = handle.width();
    this.height = handle.height();
    Object.freeze(this);
  }

  /** Frame i of A morphed with frame i of B, at t (default i / (frames - 1)). */
  frame(i, t, out) {
    const fn = 'SequenceMorph.frame';
    const h = handleOf(this, fn);
    integer(fn, 'i', i);
    if (t !== undefined) morphTime(fn, t);
    const o = outArray(fn, out, 4 * this.width * this.height);
    return frameOf(this.width, this.height, h.render(i, t ?? 0, t === undefined, o));
  }

  /**
   * Rows [y0, y1) of frame(i, t) as { width, height: y1 - y0, y0, data }: rows are
   * independent, so workers (each with its own sequence) can share a frame.
   */
  frameRows(i, t, y0, y1, out) {
    const fn = 'SequenceMorph.frameRows';
    const h = handleOf(this, fn);
    integer(fn, 'i', i);
    if (t !== undefined) morphTime(fn, t);
    integer(fn, 'y0', y0);
    integer(fn, 'y1', y1);
    // Checked here too, before the output buffer is sized from them.
    if (!(y0 >= 0 && y0 < y1 && y1 <= this.height))
      throw new RangeError(`${fn}: rows must satisfy 0 <= y0 < y1 <= height = ${this.height} (got ${y0}, ${y1})`);
    const o = outArray(fn, out, 4 * this.width * (y1 - y0), '4 * width * (y1 - y0)');
    return { ...frameOf(this.width, y1 - y0, h.renderRows(i, t ?? 0, t === undefined, y0, y1, o)), y0 };
  }

  /** The line pairs key-framed at frame i. */
  linesAt(i) {
    const fn = 'SequenceMorph.linesAt';
    return fromLinePairs(handleOf(this, fn).linesAt(integer(fn, 'i', i)));
  }
}

function lineKeys(fn, keys) {
  if (!Array.isArray(keys)) throw new TypeError(`${fn}: lineKeys must be an array of { frame, lines } (got ${describe(keys)})`);
  const frames = new Float64Array(keys.length);
  const parts = [];
  let per = 0;
  keys.forEach((k, i) => {
    if (k === null || typeof k !== 'object' || Array.isArray(k))
      throw new TypeError(`${fn}: lineKeys[${i}] must be { frame, lines } (got ${describe(k)})`);
    frames[i] = finite(fn, `lineKeys[${i}].frame`, k.frame);
    const flat = toLinePairs(fn, `lineKeys[${i}].lines`, k.lines);
    if (i === 0) per = flat.length / 8;
    else if (flat.length / 8 !== per)
      throw new RangeError(`${fn}: lineKeys[${i}].lines must have as many line pairs as lineKeys[0].lines (${per}), got ${flat.length / 8}`);
    parts.push(flat);
  });
  const all = new Float64Array(8 * per * keys.length);
  parts.forEach((p, i) => all.set(p, 8 * per * i));
  return { frames, all, per };
}

export function morphApi(m) {
  return {
    featureMorph(imageA, imageB, lines, opts) {
      const fn = 'featureMorph';
      const a = image(fn, 'imageA', imageA), b = image(fn, 'imageB', imageB);
      const l = toLinePairs(fn, 'lines', lines);
      const o = featureOptions(fn, opts);
      if (a.width !== b.width || a.height !== b.height)  // the core's rule, said before copying
        throw new RangeError(`${fn}: imageB is ${b.width} x ${b.height} but imageA is ${a.width} x ${a.height}: the images must have the same size (scale one to the other first)`);
      return new FeatureMorph(m.featureMorph(a.width, a.height, a.data, b.data, l, ...o));
    },

    meshMorph(imageA, imageB, gridA, gridB, opts) {
      const fn = 'meshMorph';
      const a = image(fn, 'imageA', imageA), b = image(fn, 'imageB', imageB);
      const ga = toGrid(fn, 'gridA', gridA), gb = toGrid(fn, 'gridB', gridB);
      const simd = boolean(fn, 'options.simd', options(fn, opts, { simd: true }).simd);
      if (a.width !== b.width || a.height !== b.height)
        throw new RangeError(`${fn}: imageB is ${b.width} x ${b.height} but imageA is ${a.width} x ${a.height}: the images must have the same size (scale one to the other first)`);
      return new MeshMorph(m.meshMorph(a.width, a.height, a.data, b.data, ga.cols, ga.rows, ga.flat, gb.cols, gb.rows, gb.flat, simd));
    },

    sequenceMorph(framesA, framesB, keys, opts) {
      const fn = 'sequenceMorph';
      for (const [name, f] of [['framesA', framesA], ['framesB', framesB]])
        if (!Array.isArray(f)) throw new TypeError(`${fn}: ${name} must be an array of images (got ${describe(f)})`);
      const fa = framesA.map((im, i) => image(fn, `framesA[${i}]`, im));
      const fb = framesB.map((im, i) => image(fn, `framesB[${i}]`, im));
      const { frames, all, per } = lineKeys(fn, keys);
      const o = featureOptions(fn, opts);
      const w = fa[0]?.width ?? 0, h = fa[0]?.height ?? 0;
      for (const [name, list] of [['framesA', fa], ['framesB', fb]])
        list.forEach((im, i) => {
          if (im.width !== w || im.height !== h)
            throw new RangeError(`${fn}: ${name}[${i}] is ${im.width} x ${im.height} but framesA[0] is ${w} x ${h}: all frames must have the same size`);
        });
      return new SequenceMorph(m.sequenceMorph(w, h, fa.map((im) => im.data), fb.map((im) => im.data), frames, all, per, ...o));
    },

    morphGrid(width, height, cols, rows) {
      const fn = 'morphGrid';
      integer(fn, 'width', width);
      integer(fn, 'height', height);
      integer(fn, 'cols', cols);
      integer(fn, 'rows', rows);
      return gridOut(cols, rows, m.morphGrid(width, height, cols, rows));
    },

    crossDissolve(imageA, imageB, t) {
      const fn = 'crossDissolve';
      const a = image(fn, 'imageA', imageA), b = image(fn, 'imageB', imageB);
      morphTime(fn, t);
      return frameOf(a.width, a.height, m.morphCrossDissolve(a.width, a.height, a.data, b.data, b.width, b.height, t));
    },

    sampleBilinear(img, x, y) {
      const fn = 'sampleBilinear';
      const a = image(fn, 'image', img);
      return m.morphSampleBilinear(a.width, a.height, a.data, finite(fn, 'x', x), finite(fn, 'y', y));
    },

    interpolateLines(lines, t, opts) {
      const fn = 'interpolateLines';
      const l = toLinePairs(fn, 'lines', lines);
      const o = options(fn, opts, { interpolation: 'endpoints' });
      return fromSegments(m.morphInterpolateLines(l, morphTime(fn, t), choiceName(fn, 'options.interpolation', o.interpolation, INTERPOLATIONS)));
    },

    linesAtFrame(keys, frame) {
      const fn = 'linesAtFrame';
      const { frames, all, per } = lineKeys(fn, keys);
      return fromLinePairs(m.morphLinesAtFrame(frames, all, per, finite(fn, 'frame', frame)));
    },
  };
}
