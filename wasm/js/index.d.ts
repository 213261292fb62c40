// SPDX-License-Identifier: MIT
// The npm package `inbetween`: computer-animation interpolation in WebAssembly.
//
//   import { load } from 'inbetween';
//   const ib = await load();
//   using curve = ib.catmullRom([[0, 0], [1, 2], [3, 1]]);
//   const xy = curve.points(us);
import type { CurvesApi } from './curves.js';
import type { EasingApi } from './easing.js';
import type { SpringApi } from './spring.js';
import type { SvgPathApi } from './svgpath.js';
import type { FitApi } from './fit.js';
import type { MotionApi } from './motion.js';
import type { QuaternionApi } from './quaternion.js';
import type { FramesApi } from './frames.js';
import type { SmoothingApi } from './smoothing.js';
import type { MeshApi } from './mesh.js';
import type { SurfaceApi } from './surface.js';
import type { ShapesApi } from './shapes.js';
import type { DeformApi } from './deform.js';
import type { FfdApi } from './ffd.js';
import type { MorphApi } from './morph.js';
import type { Shape3dApi } from './shape3d.js';
import type { HeapApi } from './heap.js';

export type * from './args.js';
export type * from './curves.js';
export type * from './arclength.js';
export type * from './easing.js';
export type * from './spring.js';
export type * from './svgpath.js';
export type * from './fit.js';
export type * from './motion.js';
export type * from './quaternion.js';
export type * from './frames.js';
export type * from './smoothing.js';
export type * from './mesh.js';
export type * from './surface.js';
export type * from './shapes.js';
export type * from './shape_rings.js';
export type * from './deform.js';
export type * from './ffd.js';
export type * from './morph.js';
export type * from './shape3d.js';
export type * from './heap.js';
export { Curve } from './curves.js';
export { ArcLengthTable } from './arclength.js';
export { Ease } from './easing.js';
export { Spring } from './spring.js';
export { Motion } from './motion.js';
export { QuaternionCurve } from './quaternion.js';
export { GridDeformer, PolylineDeformer } from './deform.js';
export { ShapeInterpolator } from './shapes.js';
export { MultiShapeInterpolator } from './shape_rings.js';
export { Mesh } from './mesh.js';
export { Lattice, LatticeKeys } from './ffd.js';
export { ImageMorph, FeatureMorph, MeshMorph, SequenceMorph } from './morph.js';
export { StarInterpolator, AxialInterpolator, SphereMapInterpolator } from './shape3d.js';
export { Float64Buffer, Float32Buffer } from './heap.js';
export type * from './remote.js';
export { loadWorker, transfer } from './remote.js';

/**
 * Options for `load()`. One instance per thread count: the first call for a count decides its
 * other options, later calls for that count return the same API object.
 */
export interface LoadOptions {
  /**
   * Threads the split kernels use, an integer in 1..64 (docs/threads.md). Default: the
   * hardware's threads (`navigator.hardwareConcurrency`, `os.availableParallelism()`, at most
   * 64) where the threaded module can run (Node; a page or worker with
   * `crossOriginIsolated === true`), else 1 (or the count of `wasm`'s module, when given).
   * 1 is the single-thread module, `dist/inbetween.wasm`; more is the threaded module,
   * `dist/inbetween-threads.wasm`: one shared memory, calls still synchronous, each split over
   * the threads. Where shared memory is missing, more than 1 falls back to the single-thread
   * module: the API object's `threads` says which you got.
   */
  threads?: number;
  /** Receives the module's standard output (the library itself prints nothing). */
  print?: (text: string) => void;
  /** Receives the module's standard error. */
  printErr?: (text: string) => void;
  /**
   * Where the WebAssembly comes from (default: `dist/inbetween.wasm`, or with threads > 1
   * `dist/inbetween-threads.wasm`, next to the package's JS, fetched in browsers and workers,
   * read from disk in Node). A URL (or URL string; a
   * relative one resolves against `location`), a `Response` or a promise of one, the bytes,
   * or an already compiled `WebAssembly.Module` (e.g. one posted to a worker).
   */
  wasm?: URL | string | Response | PromiseLike<Response> | ArrayBuffer | ArrayBufferView | WebAssembly.Module;
}

/** The API object `load()` resolves to. Names mirror the C++ ones; docs/names.md lists every difference and its reason. */
export interface Inbetween extends CurvesApi, EasingApi, SpringApi, SvgPathApi, FitApi, MotionApi, QuaternionApi, FramesApi,
  SmoothingApi, MeshApi, SurfaceApi, ShapesApi, DeformApi, FfdApi, MorphApi, Shape3dApi, HeapApi {
  /** C++ objects (curves, tables, eases, motions, quaternion curves) not yet freed; tests use it to find leaks. */
  liveInstances(): number;
  /** The threads this instance's split kernels use: `options.threads`, or 1 where it fell back. */
  readonly threads: number;
  /**
   * Resolves when this instance's threads are running (at once for 1 thread). load() does not
   * wait for them: a split call made before runs on fewer threads (the same bytes).
   */
  threadsStarted(): Promise<void>;
}

/** Instantiates the WASM module once per thread count (later calls return the same API object). */
export function load(options?: LoadOptions): Promise<Inbetween>;
