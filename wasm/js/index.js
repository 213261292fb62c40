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
import { compileWasm, instantiateModule } from './loader.js';
import { options as checkedOptions, describe } from './args.js';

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

let ready;  // the one instantiation, shared by every load() call

export async function load(options = {}) {
  ready ??= instantiate(options).catch((e) => {
    ready = undefined;  // a failed load may be retried
    throw e;
  });
  return ready;
}

async function instantiate(options) {
  const { print, printErr, wasm } = checkedOptions('load', options, { print: undefined, printErr: undefined, wasm: undefined });
  for (const [name, hook] of [['print', print], ['printErr', printErr]]) {
    if (hook !== undefined && typeof hook !== 'function') throw new TypeError(`load: options.${name} must be a function (got ${describe(hook)})`);
  }
  // dist/inbetween.mjs is the Emscripten glue (one file for Node and browsers); loader.js
  // compiles dist/inbetween.wasm (or options.wasm) alongside and hands it to the factory.
  // The glue builds each binding's invoker on its first call and restores the C stack after
  // a failed one (wasm/glue/invokers.pre.js).
  const glue = import('../../dist/inbetween.mjs').catch((e) => {
    throw new Error(`inbetween: cannot load dist/inbetween.mjs (build it with \`npm run build\`): ${e.message}`, { cause: e });
  });
  const [{ default: createInbetween }, module] = await Promise.all([glue, compileWasm(wasm)]);
  const m = await instantiateModule(createInbetween, module, {
    ...(print && { print }),
    ...(printErr && { printErr }),
  });
  return Object.freeze({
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
  });
}
