// SPDX-License-Identifier: MIT
// loadWorker(): load()'s API served by a worker; its types are derived from Inbetween's.
import type { Inbetween, LoadOptions } from './index.js';

type Primitive = string | number | boolean | bigint | symbol | null | undefined;

/** What a call in the worker resolves to: data arrives as a copy, C++-owning objects as proxies. */
export type RemoteValue<T> =
  T extends Primitive | ArrayBuffer | ArrayBufferView ? T
  : T extends { dispose(): void } ? RemoteObject<T>
  : T extends readonly unknown[] ? { [K in keyof T]: RemoteValue<T[K]> }
  : T extends object ? { [K in keyof T]: RemoteValue<T[K]> }
  : T;

/** What a worker call accepts where load()'s API takes T: C++-owning arguments are proxies. */
export type RemoteArg<T> =
  T extends Primitive | ArrayBuffer | ArrayBufferView ? T
  : T extends { dispose(): void } ? RemoteObject<T>
  : T extends readonly unknown[] ? { [K in keyof T]: RemoteArg<T[K]> }
  : T extends object ? { [K in keyof T]: RemoteArg<T[K]> }
  : T;

type Async<A extends readonly unknown[], R> = (...args: { [K in keyof A]: RemoteArg<A[K]> }) => Promise<RemoteValue<Awaited<R>>>;

/** An async function of the same parameters (each overload, up to four, kept). */
export type RemoteFunction<F> =
  F extends { (...a: infer A1): infer R1; (...a: infer A2): infer R2; (...a: infer A3): infer R3; (...a: infer A4): infer R4 }
    ? Async<A1, R1> & Async<A2, R2> & Async<A3, R3> & Async<A4, R4>
  : F extends (...args: infer A) => infer R ? Async<A, R>
  : never;

/**
 * The getters of the package's classes (the .d.ts files declare them as readonly fields): on a
 * proxy each is a promise, read in the worker when it is used.
 */
export type RemoteGetter = 'array' | 'lines' | 'pins' | 'tracks';

/**
 * A proxy of an object held in the worker (a Curve, a FeatureMorph, a Float64Buffer, ...):
 * its methods are async, its fields a copy made when the object was, a getter (`array`,
 * `lines`, `pins`, `tracks`) a promise; `dispose()` frees it in the worker and resolves when done.
 */
export type RemoteObject<T> = {
  readonly [K in keyof T as K extends string ? K : never]:
    K extends 'dispose' ? () => Promise<void>
    : K extends 'disposed' ? boolean
    : K extends RemoteGetter ? Promise<RemoteValue<T[K]>>
    : T[K] extends (...args: never[]) => unknown ? RemoteFunction<T[K]>
    : RemoteValue<T[K]>;
} & {
  /** `using`: starts dispose() without waiting for it. */
  [Symbol.dispose](): void;
  /** `await using`: dispose() and wait for it. */
  [Symbol.asyncDispose](): Promise<void>;
};

/** load()'s API, every function async and run in the worker. */
export type InbetweenWorker = {
  readonly [K in Exclude<keyof Inbetween, 'threads'>]: RemoteFunction<Inbetween[K]>;
} & {
  /** Ends the worker: pending and later calls reject, held objects are gone. */
  close(): Promise<void>;
};

/** loadWorker()'s options: load()'s, and the pool size. */
export interface LoadWorkerOptions extends LoadOptions {
  /**
   * Workers in the pool, 1..64 (default: the hardware's threads, at most 64). The split methods
   * (docs/threads.md: Lattice.deform, FeatureMorph.frame, SequenceMorph.frame, Curve.points,
   * Ease.sample, QuaternionCurve.sample, GridDeformer.deform, PolylineDeformer.deform, and the
   * API's slerpBatch, taper, twist, bend, deformChain, crossDissolve) cut big calls into one part
   * per worker; the same bytes for every size. Where shared memory can be posted (Node; a
   * cross-origin isolated page) their Float64Array results live on a SharedArrayBuffer,
   * written in place by the workers (a frame's data is always an ordinary array).
   */
  threads?: number;
}

/**
 * load()'s API served by a module Worker (browsers) or a worker_thread (Node): each call is
 * posted to the worker and returns a promise; errors arrive as the same RangeError / TypeError
 * with the same message. Options are load()'s (`wasm` may not be a Response: fetch it there).
 */
export function loadWorker(options?: LoadWorkerOptions): Promise<InbetweenWorker>;

/**
 * Marks an argument so that `list`'s ArrayBuffers move to the worker instead of being copied
 * (the caller's views of them become empty); a SharedArrayBuffer in `list` stays (posting
 * shares it). Returns `value`. Results always move back.
 */
export function transfer<T extends object>(value: T, list: (ArrayBuffer | SharedArrayBuffer)[]): T;
