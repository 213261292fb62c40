// SPDX-License-Identifier: MIT
// SVG path data in and out (inbetween/svgpath.hpp).
import type { Curve } from './curves.js';
import type { Ease } from './easing.js';

/** One subpath of `parseSvgPath()`. */
export interface SvgSubpath {
  /** Ended by Z (the closing line is a segment when the last point is not the start). */
  readonly closed: boolean;
  /** Per segment: 1 (line), 2 (quadratic) or 3 (cubic; arcs become cubics). */
  readonly degrees: Uint8Array;
  /**
   * Interleaved x, y: the start point, then for each segment its `degree` further points (its
   * control points and its end): 2 (1 + sum of degrees) numbers.
   */
  readonly points: Float64Array;
}

export interface SvgParseOptions {
  /** Arcs as cubics within this fraction of the path's size (bounding box, larger side); [1e-15, 1]. Default 1e-9. */
  arcTolerance?: number;
}

export interface FromSvgPathOptions extends SvgParseOptions {
  /** Which subpath; default: `d` must hold exactly one subpath with segments. */
  subpath?: number;
}

export interface SvgPathApi {
  /**
   * The full SVG 1.1 / 2 path grammar (M L H V C S Q T A Z, relative and absolute, implicit
   * repeats, numbers like `1e-3`, `.5.5`, `-.5-.5`, packed arc flags) as exact Bezier segments.
   * Bad data: a RangeError naming the character offset. Empty `d`: no subpaths.
   */
  parseSvgPath(d: string, options?: SvgParseOptions): SvgSubpath[];
  /** One subpath as a 2D Curve (piecewise polynomial of degree <= 3, every segment exact; closed when it ends with Z). */
  fromSvgPath(d: string, options?: FromSvgPathOptions): Curve<2>;
  /**
   * An ease whose graph is the path (x time, y distance, y up as in cubic-bezier()): x must
   * never decrease (vertical pieces are jumps); x scaled from its start/end to [0, 1], y too.
   */
  easeFromSvgPath(d: string, options?: SvgParseOptions): Ease;
}
