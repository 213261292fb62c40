// The npm package `inbetween`: computer-animation interpolation in WebAssembly.
//
//   import { load } from 'inbetween';
//   const ib = await load();
//   using curve = ib.catmullRom([[0, 0], [1, 2], [3, 1]]);
//   const xy = curve.points(us);
import type { CurvesApi } from './curves.js';
import type { EasingApi } from './easing.js';
import type { FitApi } from './fit.js';
import type { MotionApi } from './motion.js';
import type { QuaternionApi } from './quaternion.js';
import type { FramesApi } from './frames.js';

export type * from './points.js';
export type * from './curves.js';
export type * from './arclength.js';
export type * from './easing.js';
export type * from './fit.js';
export type * from './motion.js';
export type * from './quaternion.js';
export type * from './frames.js';
export { Curve } from './curves.js';
export { ArcLengthTable } from './arclength.js';
export { Ease } from './easing.js';
export { Motion } from './motion.js';
export { QuaternionCurve } from './quaternion.js';

/** Options for `load()`; only the first call's options take effect. */
export interface LoadOptions {
  /** Receives the module's standard output (the library itself prints nothing). */
  print?: (text: string) => void;
  /** Receives the module's standard error. */
  printErr?: (text: string) => void;
}

/** The API object `load()` resolves to. Names mirror the C++ ones. */
export interface Inbetween extends CurvesApi, EasingApi, FitApi, MotionApi, QuaternionApi, FramesApi {
  /** C++ objects (curves, tables, eases, motions, quaternion curves) not yet freed; tests use it to find leaks. */
  liveInstances(): number;
}

/** Instantiates the WASM module once (later calls return the same API object). */
export function load(options?: LoadOptions): Promise<Inbetween>;
