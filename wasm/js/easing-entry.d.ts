// SPDX-License-Identifier: MIT
// The subpath 'inbetween/easing': the eases with their own, smaller WebAssembly module.
//
//   import { load } from 'inbetween/easing';
//   const ib = await load();
//   const ease = ib.cubicBezierEase(0.42, 0, 0.58, 1);
import type { EasingApi } from './easing.js';
import type { HeapApi } from './heap.js';
import type { LoadOptions } from './index.js';

export type * from './args.js';
export type * from './easing.js';
export type * from './heap.js';
export type { LoadOptions } from './index.js';
export { Ease } from './easing.js';
export { Float64Buffer, Float32Buffer } from './heap.js';

/** The API object `load()` of 'inbetween/easing' resolves to: the easing part of the full package's. */
export interface InbetweenEasing extends EasingApi, HeapApi {
  /** C++ objects (eases) not yet freed; tests use it to find leaks. */
  liveInstances(): number;
}

/** Instantiates dist/inbetween-easing.wasm once (later calls return the same API object). `options.wasm` as for 'inbetween'. */
export function load(options?: LoadOptions): Promise<InbetweenEasing>;
