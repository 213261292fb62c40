// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Key-frame shape interpolation (C++ inbetween/shapes.hpp, Figs. 76-80 and 124).
import type { BatchOut, NumbersInput, Point } from './args.js';
import type { FillRule, MultiShapeInterpolator, RingRole } from './shape_rings.js';

/**
 * One key shape: an array of `[x, y]` points, a flat `Float64Array` / `number[]`
 * (`x0, y0, x1, y1, ...`), or `{ points, closed }` with its own open / closed flag (default
 * `options.closed`). Every key must be open or every key closed: >= 2 points open, >= 3
 * closed, finite, of non-zero length. A closed ring does not repeat its first point.
 */
export type KeyShapeInput =
  | readonly Point[]
  | Float64Array
  | readonly number[]
  | { readonly points: readonly Point[] | Float64Array | readonly number[]; readonly closed?: boolean }
  /**
   * SVG path data (`"M0 0 C ... Z"`): each subpath with segments is a ring, curves flattened
   * to chords within `options.flatness` of the path's size, closed when it ends with Z. Of one
   * subpath for `associateShapes`; any number for `shapeInterpolator`.
   */
  | string;

/** One ring of a key of several rings. */
export type RingInput =
  | readonly Point[]
  | Float64Array
  | readonly number[]
  | { readonly points: readonly Point[] | Float64Array | readonly number[]; readonly closed?: boolean };

/**
 * A key of several rings (outlines, holes, open polylines): a list of rings, `{ rings }`, or
 * a `d` string of several subpaths. At most 256 rings per key, 2^22 points over all keys.
 */
export type MultiKeyShapeInput = readonly RingInput[] | { readonly rings: readonly RingInput[] } | string;

/**
 * How vertices are paired. `'index'`: one to one (Fig. 77; needs equal vertex counts);
 * `'arcLength'`: every key gets the union of all keys' normalized arc-length breakpoints
 * (Fig. 124); `'auto'` (default): `'index'` when the counts are equal, else `'arcLength'`.
 */
export type ShapeAssociationMode = 'auto' | 'arcLength' | 'index';

/**
 * How each common vertex moves through its key positions over time: `'linear'`,
 * `'catmullRom'` (cubic Hermite with tangents (P[k+1] - P[k-1]) / (t[k+1] - t[k-1]), one-sided
 * at the ends; C1) or `'natural'` (natural cubic spline in t; C2). Two keys: linear in all.
 */
export type ShapeSpline = 'linear' | 'catmullRom' | 'natural';

export interface AssociationOptions {
  /** Default for key shapes given as plain point arrays. Default false. */
  closed?: boolean;
  /** Default `'auto'`. */
  association?: ShapeAssociationMode;
  /** Closed rings: search the start that moves least (FFT). false: vertex 0 goes with vertex 0. Default true. */
  rotate?: boolean;
  /** Also try the reversed direction (open: start to end). Default true. */
  reverse?: boolean;
  /** Arc-length search resolution: 0 (automatic: the next power of two >= max(64, largest count)) or a power of two >= 8. Default 0. */
  samples?: number;
  /** For `d` string keys: the flattening tolerance, relative to the path's size, in (0, 1]. Default 1e-3. */
  flatness?: number;
}

/** Output of SVG path data. */
export interface SvgPathDataOptions {
  /** Significant digits of every coordinate, 1..17. Default 8. */
  digits?: number;
}

/** How key k sits on the common parameterization. */
export interface ShapeAlignment {
  /** Key k's normalized arc length at common vertex 0. */
  readonly offset: number;
  /** Key k's original vertex at common vertex 0, or -1 if a vertex was inserted there. */
  readonly shift: number;
  /** Whether key k runs against key 0's direction. */
  readonly reversed: boolean;
}

/** The common vertex set every key shares (frozen plain object of copies). */
export interface ShapeCorrespondence {
  /** Number of common vertices N. */
  readonly count: number;
  readonly closed: boolean;
  /** Whether vertices were paired one to one (`'index'`), else by arc length. */
  readonly byIndex: boolean;
  /** Per common vertex: key 0's normalized arc length, increasing in [0, 1). */
  readonly parameter: Float64Array;
  /** `keys[k]`: key k on the common vertices, interleaved x, y (2N numbers). Line i of the correspondence joins `keys[a]` and `keys[b]` at vertex i. */
  readonly keys: readonly Float64Array[];
  /** `original[k][i]`: the original vertex of key k at common vertex i, or -1 where one was inserted. Every original vertex appears exactly once. */
  readonly original: readonly Int32Array[];
  readonly alignment: readonly ShapeAlignment[];
  /** Per consecutive pair of keys: the mean squared distance at the chosen alignment (on the search samples, centroids removed). */
  readonly cost: Float64Array;
}

/** One key of a pin's path: `[t, x, y]` or `{ t, x, y }`. */
export type PinKey = readonly [number, number, number] | { readonly t: number; readonly x: number; readonly y: number };

/**
 * A moving point constraint (Fig. 80): one vertex of the in-between follows `path` (interpolated
 * with the interpolator's spline, held before its first and after its last key). Name the
 * vertex by its common `index`, or by an original `vertex` of key `shape` (default 0).
 * The neighbours within `pinRadius` (normalized arc length) follow smoothly.
 */
export type Pin =
  | { readonly index: number; readonly path: readonly PinKey[] }
  | { readonly shape?: number; readonly vertex: number; readonly path: readonly PinKey[] };

/** A pin as stored: its common index and path keys as `[t, x, y]`. */
export interface StoredPin {
  readonly index: number;
  readonly path: readonly (readonly [number, number, number])[];
}

export interface ShapeInterpolatorOptions extends AssociationOptions {
  /** One time per key, strictly increasing (steps at least 1e-100 of the span). Default `k / (K - 1)`: 0 to 1. */
  times?: NumbersInput;
  /** Default `'catmullRom'`. */
  spline?: ShapeSpline;
  /** How far a pin's pull reaches along the shape, in normalized arc length, (0, 1]. Default 0.15. */
  pinRadius?: number;
  /** Moving point constraints (see `setPins`); keys of one ring each only. */
  pins?: readonly Pin[];
  /** Keys of several rings: the fill rule that tells holes from outlines, kept. Default `'nonzero'`. */
  fillRule?: FillRule;
}

export interface RingRolesOptions {
  /** Default for rings given as plain point arrays. Default true. */
  closed?: boolean;
  /** Default `'nonzero'`. */
  fillRule?: FillRule;
  /** For a `d` string: the flattening tolerance, relative to the path's size, in (0, 1]. Default 1e-3. */
  flatness?: number;
}

/**
 * Key shapes in correspondence, interpolated over time. Owns C++ state: call `dispose()` (or
 * declare it with `using`). After `dispose()` every method throws an Error.
 */
export declare class ShapeInterpolator implements Disposable {
  private constructor();
  /** Common vertices N: every `at(t)` has N points. At least the largest key's count. */
  readonly vertexCount: number;
  readonly keyCount: number;
  readonly closed: boolean;
  readonly pinRadius: number;
  /** The key times. */
  readonly times: readonly number[];
  /** `[times[0], times[K - 1]]`: the t that `at` accepts. */
  readonly domain: readonly [number, number];
  readonly disposed: boolean;
  /** The pins last set. */
  readonly pins: readonly StoredPin[];

  /**
   * The in-between at time t (in `domain`; 1e-12 of it outside is clamped, more throws a
   * RangeError): N points interleaved x, y, a new array or written into `out` (>= 2N numbers).
   */
  at(t: number): Float64Array;
  /** Into `out` (any BatchOut, >= 2N numbers); returns `out`. */
  at<O extends BatchOut>(t: number, out: O): O;
  /** The in-between at time t as SVG path data, `"M x y L x y ... Z"` (Z when closed). */
  svgPath(t: number, options?: SvgPathDataOptions): string;
  /**
   * One `d` string per key, on the common vertices: the same commands and the same count, so
   * CSS `d: path(...)` transitions and SMIL `<animate attributeName="d">` can play them.
   */
  align(options?: SvgPathDataOptions): readonly string[];
  /** The common vertex set: every key on it, which vertices are original, the alignment. */
  correspondence(): ShapeCorrespondence;
  /** The common vertex holding original vertex `vertex` of key `shape`. */
  indexOf(shape: number, vertex: number): number;
  /** Replaces the moving point constraints (distinct vertices); `[]` removes them. A failed call keeps the old ones. */
  setPins(pins: readonly Pin[]): void;
  dispose(): void;
  [Symbol.dispose](): void;
}

/** The shapes part of the API object. */
export interface ShapesApi {
  /** Pairs the vertices of >= 2 key shapes: the common vertex set (step 1 of `shapeInterpolator`). */
  associateShapes(shapes: readonly KeyShapeInput[], options?: AssociationOptions): ShapeCorrespondence;
  /** Key shapes of one ring each associated, then interpolated over time with `at(t)`. */
  shapeInterpolator(shapes: readonly Exclude<KeyShapeInput, string>[], options?: ShapeInterpolatorOptions): ShapeInterpolator;
  /**
   * Key shapes (any of them several rings, or `d` strings): a `ShapeInterpolator` when every
   * key is one ring, else a `MultiShapeInterpolator` (rings paired, holes kept; no pins).
   */
  shapeInterpolator(
    shapes: readonly (KeyShapeInput | MultiKeyShapeInput)[],
    options?: ShapeInterpolatorOptions,
  ): ShapeInterpolator | MultiShapeInterpolator;
  /** The role of each ring of one key (a `d` string or a list of rings) under the fill rule. */
  ringRoles(shape: MultiKeyShapeInput, options?: RingRolesOptions): readonly RingRole[];
}
