// SPDX-License-Identifier: MIT
/// <reference lib="esnext.disposable" />
// Key shapes of several rings (C++ inbetween/shape_rings.hpp).
import type { BatchOut } from './args.js';
import type { SvgPathDataOptions } from './shapes.js';

/** How the in-between is filled; the keys' rule, kept. */
export type FillRule = 'nonzero' | 'evenodd';

/**
 * A ring's role. `'hole'`: a closed ring whose inside is not filled while just outside it is
 * (nonzero: the other rings' winding number w at it is not 0 and w plus its own winding
 * (+-1, the sign of its signed area) is 0; evenodd: inside an odd number of other rings).
 * `'outer'`: every other closed ring. `'open'`: an open polyline.
 */
export type RingRole = 'outer' | 'hole' | 'open';

/** One ring moving through every key. */
export interface RingTrack {
  readonly role: RingRole;
  readonly closed: boolean;
  /** Holes: the index of the track of the outer ring around it (-1 none). */
  readonly parent: number;
  /** Per key: the key's ring on this track, or -1 where the track is a point. */
  readonly rings: Int32Array;
  /** Per key: `[x, y]` where the track is a point (it grows from / shrinks to it), else null. */
  readonly points: readonly (readonly [number, number] | null)[];
  /** Common vertices of the track (its share of `vertexCount`). */
  readonly count: number;
  /** Per common vertex: the first own ring's normalized arc length. */
  readonly parameter: Float64Array;
  /** `keys[k]`: key k on the common vertices, interleaved x, y (a point repeated where it has no ring). */
  readonly keys: readonly Float64Array[];
  /** `original[k][i]`: the original vertex of key k's ring at common vertex i, or -1 (inserted, or a point). */
  readonly original: readonly Int32Array[];
}

/**
 * Key shapes of several rings in correspondence, interpolated over time (from
 * `ib.shapeInterpolator` when some key has more than one ring). Rings pair across keys by
 * least total cost |c_a - c_b|^2 + (r_a - r_b)^2 (Hungarian assignment; c: the outline's
 * centroid, r: its RMS radius about c), only with rings of the same role; a ring that has no
 * partner in a key grows from (or shrinks to) a point inside its partner there (holes: inside
 * the outer ring around them). Closed rings are never reversed: every key comes out with its
 * own winding. Owns C++ state: call `dispose()` (or `using`).
 */
export declare class MultiShapeInterpolator implements Disposable {
  private constructor();
  readonly keyCount: number;
  /** Rings of every in-between (tracks). */
  readonly ringCount: number;
  /** Points over all rings: `at(t)` has this many. */
  readonly vertexCount: number;
  /** Ring j's points are points `offsets[j]` to `offsets[j + 1] - 1` of `at(t)` (ringCount + 1 numbers). */
  readonly offsets: readonly number[];
  readonly fillRule: FillRule;
  readonly times: readonly number[];
  readonly domain: readonly [number, number];
  readonly disposed: boolean;
  /** The tracks (copies: frozen objects; writing into their typed arrays changes nothing the interpolator draws). */
  readonly tracks: readonly RingTrack[];
  /**
   * Every ring of the in-between at time t (in `domain`; 1e-12 of it outside is clamped),
   * one after another, interleaved x, y: 2 * vertexCount numbers.
   */
  at(t: number): Float64Array;
  at<O extends BatchOut>(t: number, out: O): O;
  /** The in-between's rings at time t, one Float64Array (x, y) each. */
  rings(t: number): Float64Array[];
  /** The in-between at time t as SVG path data: one subpath per ring (`Z` on closed ones); draw it with `fillRule`. */
  svgPath(t: number, options?: SvgPathDataOptions): string;
  /** One `d` string per key: every ring on its common vertices, the same commands in every key (CSS `d` / SMIL). */
  align(options?: SvgPathDataOptions): readonly string[];
  dispose(): void;
  [Symbol.dispose](): void;
}
