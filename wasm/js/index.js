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
import { smoothingApi, smoothingBindings } from './smoothing.js';
import { meshApi, meshBindings } from './mesh.js';
import { surfaceApi, surfaceBindings } from './surface.js';
import { shapesApi, shapesBindings } from './shapes.js';
import { deformApi, deformBindings } from './deform.js';
import { ffdApi, ffdBindings } from './ffd.js';
import { morphApi, morphBindings } from './morph.js';
import { shape3dApi, shape3dBindings } from './shape3d.js';
import { heapApi, heapBindings } from './heap.js';
import { springApi, springBindings } from './spring.js';
import { svgPathApi, svgPathBindings } from './svgpath.js';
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
export { Mesh } from './mesh.js';
export { Lattice, LatticeKeys } from './ffd.js';
export { ImageMorph, FeatureMorph, MeshMorph, SequenceMorph } from './morph.js';
export { StarInterpolator, AxialInterpolator, SphereMapInterpolator } from './shape3d.js';
export { Float64Buffer, Float32Buffer } from './heap.js';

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
  const glue = import('../../dist/inbetween.mjs').catch((e) => {
    throw new Error(`inbetween: cannot load dist/inbetween.mjs (build it with \`npm run build\`): ${e.message}`, { cause: e });
  });
  const [{ default: createInbetween }, module] = await Promise.all([glue, compileWasm(wasm)]);
  const m = await instantiateModule(createInbetween, module, {
    ...(print && { print }),
    ...(printErr && { printErr }),
  });
  restoreStackOnThrow(m);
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

// A C++ error reaches JS as an exception thrown from inside WASM (common.hpp); the WASM frames
// it unwinds never pop their share of the C stack (emcc 3.1.6 with -fwasm-exceptions: 32-48
// bytes per error, so the 5 MB stack overflows after ~160k caught errors and the module then
// fails). Every call from JS starts at the same stack pointer, so a failed call puts it back.
// Wrapping the bound functions once keeps the JS layer's call sites plain.
const BOUND_FUNCTIONS = ['hermite', 'cardinal', 'catmullRom', 'kochanekBartels', 'naturalCubic',
  'bezier', 'bspline', 'bsplineBasis', 'uniformKnots', 'arcLengthTable', 'curveLength', 'measure',
  'easeSine', 'easeSineConstant', 'easeConstantAcceleration', 'cubicBezierEase', 'steps', 'penner',
  'pennerNames', 'distanceTimeFromKeys', 'distanceTimeFromVelocity', 'fitPositionTime', 'motion',
  'impliedDistanceTime', 'svgPath', 'slerp', 'nlerp', 'slerpBatch', 'slerpBatchHeap', 'quatFromAxisAngle',
  'quatToAxisAngle', 'quatFromEuler', 'quatToEuler', 'quatFromMatrix', 'quatToMatrix', 'quatDot',
  'quatCloser', 'quatExp', 'quatLog', 'quatPow', 'quaternionCurve', 'frames'];
const BOUND_CLASSES = ['Curve', 'ArcLengthTable', 'Ease', 'Motion', 'QuaternionCurve'];
// Later topics list their own names next to their code (wasm/js/<topic>.js).
const TOPIC_BINDINGS = [heapBindings, springBindings, svgPathBindings, smoothingBindings, meshBindings, surfaceBindings, shapesBindings, deformBindings, ffdBindings, morphBindings, shape3dBindings];
for (const t of TOPIC_BINDINGS) {
  BOUND_FUNCTIONS.push(...t.functions);
  BOUND_CLASSES.push(...t.classes);
}

function restoreStackOnThrow(m) {
  const top = m.stackSave();
  const wrap = (f) => function (...args) {
    try {
      return f.apply(this, args);
    } catch (e) {
      m.stackRestore(top);
      throw e;
    }
  };
  for (const name of BOUND_FUNCTIONS) {
    if (typeof m[name] !== 'function') throw new Error(`inbetween: binding '${name}' is missing`);
    m[name] = wrap(m[name]);
  }
  for (const cls of BOUND_CLASSES) {
    const proto = m[cls]?.prototype;
    if (!proto) throw new Error(`inbetween: bound class '${cls}' is missing`);
    for (const name of Object.getOwnPropertyNames(proto))
      if (name !== 'constructor' && typeof proto[name] === 'function') proto[name] = wrap(proto[name]);
  }
}
