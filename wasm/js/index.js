// SPDX-License-Identifier: MIT
// The npm package `inbetween`: `const ib = await load()` instantiates the WASM module once
// and returns the API object (one module per topic: curves.js, arclength.js, easing.js,
// spring.js, svgpath.js, fit.js, motion.js, quaternion.js, frames.js, smoothing.js, mesh.js, surface.js, shapes.js,
// deform.js, ffd.js, morph.js, shape3d.js).
import { curvesApi } from './curves.js';
import { easingApi } from './easing.js';
import { fitApi } from './fit.js';
import { framesApi } from './frames.js';
import { motionApi } from './motion.js';
import { quaternionApi } from './quaternion.js';
import { smoothingApi } from './smoothing.js';
import { meshApi } from './mesh.js';
import { surfaceApi } from './surface.js';
import { shapesApi } from './shapes.js';
import { deformApi } from './deform.js';
import { ffdApi } from './ffd.js';
import { morphApi } from './morph.js';
import { shape3dApi } from './shape3d.js';
import { heapApi } from './heap.js';
import { springApi } from './spring.js';
import { svgPathApi } from './svgpath.js';
import { threadsLoader } from './loader.js';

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
export { loadWorker, transfer } from './remote.js';

// dist/inbetween.mjs is the Emscripten glue (one file for Node and browsers); loader.js
// compiles dist/inbetween.wasm (or options.wasm) alongside and hands it to the factory. With
// threads > 1, the threaded module (threads.js): dist/inbetween-threads.mjs + .wasm, and the
// script its pthreads' Workers run, dist/inbetween-threads.worker.js. Its glue is imported by
// URL, not bundled: each pthread imports the same file.
const THREADS_GLUE = new URL('../../dist/inbetween-threads.mjs', import.meta.url);
export const load = threadsLoader({
  single: {
    importGlue: () => import('../../dist/inbetween.mjs'),
    glueName: 'dist/inbetween.mjs',
    wasmUrl: new URL('../../dist/inbetween.wasm', import.meta.url),
  },
  threaded: {
    importGlue: () => import(/* @vite-ignore */ THREADS_GLUE.href),
    glueName: 'dist/inbetween-threads.mjs',
    glueUrl: THREADS_GLUE,
    wasmUrl: new URL('../../dist/inbetween-threads.wasm', import.meta.url),
    workerUrl: new URL('../../dist/inbetween-threads.worker.js', import.meta.url),
  },
  api: (m, { threads, started }) => ({
    ...curvesApi(m),
    ...easingApi(m),
    ...springApi(m),
    ...svgPathApi(m),
    ...fitApi(m),
    ...framesApi(m),
    ...motionApi(m),
    ...quaternionApi(m),
    ...smoothingApi(m),
    ...meshApi(m),
    ...surfaceApi(m),
    ...shapesApi(m),
    ...deformApi(m),
    ...ffdApi(m),
    ...morphApi(m),
    ...shape3dApi(m),
    ...heapApi(m),
    liveInstances: () => m.liveInstances(),
    threads,
    threadsStarted: started,
  }),
});
