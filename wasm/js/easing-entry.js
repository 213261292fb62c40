// SPDX-License-Identifier: MIT
// The subpath 'inbetween/easing': the eases alone, with a WebAssembly module of their own
// (dist/inbetween-easing.wasm, a sixth of the full package's). `await load()` gives the same
// easing functions as the full package's API (cubicBezierEase, penner, steps, the
// distance-time builders, ...), the heap buffers and liveInstances(). An app that needs more
// topics imports 'inbetween' instead: the two are separate module instances, and their
// objects do not mix.
import { easingApi } from './easing.js';
import { heapApi } from './heap.js';
import { moduleLoader } from './loader.js';

export { Ease } from './easing.js';
export { Float64Buffer, Float32Buffer } from './heap.js';

export const load = moduleLoader({
  importGlue: () => import('../../dist/inbetween-easing.mjs'),
  glueName: 'dist/inbetween-easing.mjs',
  wasmUrl: new URL('../../dist/inbetween-easing.wasm', import.meta.url),
  api: (m) => ({
    ...easingApi(m),
    ...heapApi(m),
    liveInstances: () => m.liveInstances(),
  }),
});
