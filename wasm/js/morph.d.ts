// SPDX-License-Identifier: MIT
// morph: image morphing (inbetween/morph.hpp): feature lines (Beier-Neely, Figs. 110-113,
// EQ 73), two-pass mesh warping (Figs. 104-108), cross-dissolve, animated sequences (Fig. 109).

/** An RGBA8 image, row-major, top row first (an ImageData fits). */
export interface MorphImage {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8ClampedArray | Uint8Array;
}

/** A rendered frame: `new ImageData(f.data, f.width, f.height)` shows it. */
export interface MorphFrame {
  width: number;
  height: number;
  data: Uint8ClampedArray;
}

export type MorphPoint = readonly [number, number];
/** A directed segment [[x1, y1], [x2, y2]] in pixels (pixel centres at integers, y down). */
export type MorphSegment = readonly [MorphPoint, MorphPoint];
/** A feature line in image A and the same feature in image B. */
export type LinePair = readonly [MorphSegment, MorphSegment] | { readonly a: MorphSegment; readonly b: MorphSegment };

export interface FeatureMorphOptions {
  /** > 0, default 1 (pixels): smaller makes pixels near a line follow it more exactly. */
  a?: number;
  /** In [0, 8], default 2: how fast a line's influence falls off with distance. */
  b?: number;
  /** In [0, 4], default 0.5: how much more long lines weigh (0: all alike). */
  p?: number;
  /**
   * 'absolute' (default, Beier-Neely): a pixel keeps its distance in pixels from the line;
   * 'relative' (Fig. 110): the distance scales with the line's length.
   */
  mode?: 'absolute' | 'relative';
  /**
   * How the in-between lines are made: 'endpoints' (default) lerps the endpoints;
   * 'centerAngleLength' lerps centre, angle (shorter turn) and length, so a turning line
   * does not shrink.
   */
  interpolation?: 'endpoints' | 'centerAngleLength';
  /** Use the SIMD kernels (default true); false runs the scalar ones (same bytes, slower). */
  simd?: boolean;
}

/** A grid of cols x rows control points, row-major; rows increase in x, columns in y. */
export interface MorphGrid {
  readonly cols: number;
  readonly rows: number;
  /** [[x, y], ...] (cols * rows of them) or 2 * cols * rows numbers. */
  readonly points: ReadonlyArray<MorphPoint> | Float64Array | ReadonlyArray<number>;
}

/** A grid as returned by the library. */
export interface MorphGridOut {
  cols: number;
  rows: number;
  points: [number, number][];
}

/** Line pairs key-framed at a frame index (Fig. 109). */
export interface LineKey {
  readonly frame: number;
  readonly lines: ReadonlyArray<LinePair> | Float64Array;
}

/** What feature and mesh morphs share. They own C++ state: call dispose() (or `using`). */
export declare abstract class ImageMorph implements Disposable {
  protected constructor();
  readonly width: number;
  readonly height: number;
  /** The morph at t in [0, 1]: both images warped to the in-between features, cross-dissolved. */
  frame(t: number, out?: Uint8ClampedArray): MorphFrame;
  /** Image A warped to the features at t (t = 0: image A). */
  warpA(t: number, out?: Uint8ClampedArray): MorphFrame;
  /** Image B warped to the features at t (t = 1: image B). */
  warpB(t: number, out?: Uint8ClampedArray): MorphFrame;
  /**
   * frame(t), warpA(t) and warpB(t) at the cost of one frame (the same bytes); `out` may hold
   * Uint8ClampedArrays (4 * width * height each) to fill.
   */
  frameAndWarps(t: number, out?: { frame?: Uint8ClampedArray; warpA?: Uint8ClampedArray; warpB?: Uint8ClampedArray }):
    { frame: MorphFrame; warpA: MorphFrame; warpB: MorphFrame };
  /** Frees the C++ object (harmless twice). */
  dispose(): void;
  readonly disposed: boolean;
  [Symbol.dispose](): void;
}

export declare class FeatureMorph extends ImageMorph {
  private constructor();
  /** The line pairs, as { a, b } segments. */
  readonly lines: { a: [[number, number], [number, number]]; b: [[number, number], [number, number]] }[];
  /** Replaces the line pairs (same count or not); the images stay. */
  setLines(lines: ReadonlyArray<LinePair> | Float64Array): void;
  setOptions(options: FeatureMorphOptions): void;
  /**
   * Rows [y0, y1) of frame(t) (0 <= y0 < y1 <= height): rows are independent, so Workers,
   * each with its own morph of the same images, can share a frame.
   */
  frameRows(t: number, y0: number, y1: number, out?: Uint8ClampedArray): MorphFrame & { y0: number };
  /** The in-between lines at t. */
  linesAt(t: number): [[number, number], [number, number]][];
}

export declare class MeshMorph extends ImageMorph {
  private constructor();
  readonly cols: number;
  readonly rows: number;
  /** Replaces both grids (same topology as each other). */
  setGrids(gridA: MorphGrid, gridB: MorphGrid): void;
  /** The in-between grid at t. */
  gridAt(t: number): MorphGridOut;
  /**
   * Columns [x0, x1) (0 <= x0 < x1 <= width) of frame(t): an image x1 - x0 wide with its x0.
   * Both passes run for just those columns (a pixel of pass 1 reads one source row, a column
   * of pass 2 one column of pass 1), so workers, each with its own morph of the same images,
   * can share a frame; the same bytes as those columns of frame(t). `out`: a
   * Uint8ClampedArray of 4 * (x1 - x0) * height bytes to fill.
   */
  frameColumns(t: number, x0: number, x1: number, out?: Uint8ClampedArray): MorphFrame & { x0: number };
}

export declare class SequenceMorph implements Disposable {
  private constructor();
  readonly frames: number;
  readonly width: number;
  readonly height: number;
  /** Frame i of A morphed with frame i of B at t (default i / (frames - 1)). */
  frame(i: number, t?: number, out?: Uint8ClampedArray): MorphFrame;
  /**
   * Rows [y0, y1) of frame(i, t) (0 <= y0 < y1 <= height; t undefined: the default): rows are
   * independent, so workers can share a frame.
   */
  frameRows(i: number, t: number | undefined, y0: number, y1: number, out?: Uint8ClampedArray): MorphFrame & { y0: number };
  /** The line pairs at frame i (interpolated between the keys). */
  linesAt(i: number): { a: [[number, number], [number, number]]; b: [[number, number], [number, number]] }[];
  dispose(): void;
  readonly disposed: boolean;
  [Symbol.dispose](): void;
}

/** The morph part of the API object. */
export interface MorphApi {
  /**
   * A feature-line morph (Beier-Neely). Both images must have the same size; lines need
   * non-zero length in A and in B. Errors: RangeError naming the argument.
   */
  featureMorph(imageA: MorphImage, imageB: MorphImage, lines: ReadonlyArray<LinePair> | Float64Array,
    options?: FeatureMorphOptions): FeatureMorph;
  /**
   * A two-pass mesh morph; the grids share one topology and do not fold. options.simd
   * (default true): the SIMD kernels, or the scalar ones (same bytes).
   */
  meshMorph(imageA: MorphImage, imageB: MorphImage, gridA: MorphGrid, gridB: MorphGrid,
    options?: { simd?: boolean }): MeshMorph;
  /** Morphs frame i of framesA with frame i of framesB, lines key-framed over the index. */
  sequenceMorph(framesA: ReadonlyArray<MorphImage>, framesB: ReadonlyArray<MorphImage>,
    lineKeys: ReadonlyArray<LineKey>, options?: FeatureMorphOptions): SequenceMorph;
  /** A regular grid from (0, 0) to (width - 1, height - 1); cols, rows >= 2. */
  morphGrid(width: number, height: number, cols: number, rows: number): MorphGridOut;
  /** round((1 - t) a + t b) per byte; same sizes. */
  crossDissolve(imageA: MorphImage, imageB: MorphImage, t: number): MorphFrame;
  /** Bilinear sample at (x, y), clamped to the image: [r, g, b, a] as floats. */
  sampleBilinear(image: MorphImage, x: number, y: number): [number, number, number, number];
  /** The in-between lines at t. */
  interpolateLines(lines: ReadonlyArray<LinePair> | Float64Array, t: number,
    options?: { interpolation?: 'endpoints' | 'centerAngleLength' }): [[number, number], [number, number]][];
  /** The line pairs at a frame index: linear between keys, held outside them. */
  linesAtFrame(lineKeys: ReadonlyArray<LineKey>, frame: number):
    { a: [[number, number], [number, number]]; b: [[number, number], [number, number]] }[];
}
