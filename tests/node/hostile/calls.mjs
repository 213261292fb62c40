// One valid call per export of the package (every member of the .d.ts API interfaces and
// classes): the hostile-input suite mutates these. `recv` builds the object a method is
// called on; `args` builds the arguments. Both get `own(obj)`, which registers an object to
// dispose after the case. Keep the inputs small: each call runs hundreds of times.

const P2 = [[0, 0], [1, 2], [3, 3], [4, 1]];
const P3 = [[0, 0, 0], [1, 2, 1], [3, 3, 0], [4, 1, 2]];
const image = (w, h) => {
  const data = new Uint8ClampedArray(4 * w * h);
  for (let i = 0; i < data.length; i++) data[i] = (i * 37) % 256;
  return { width: w, height: h, data };
};
const grid = (w, h, c, r) => {
  const points = [];
  for (let j = 0; j < r; j++) for (let i = 0; i < c; i++) points.push([(i * (w - 1)) / (c - 1), (j * (h - 1)) / (r - 1)]);
  return { cols: c, rows: r, points };
};
const LINES = [[[[1, 1], [6, 1]], [[1, 2], [6, 2]]]];
const Q1 = [0, 0, 0, 1];
const Q2 = [0, 0.7071067811865476, 0, 0.7071067811865476];
const TRI = { positions: [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1], triangles: [0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3] };
const shape = (n, r) => Array.from({ length: n }, (_, i) => [r * Math.cos((2 * Math.PI * i) / n), r * Math.sin((2 * Math.PI * i) / n)]);

const curve = (ib) => ib.catmullRom(P2);
const table = (ib, own) => own(curve(ib)).arcLength();
const ease = (ib) => ib.cubicBezierEase(0.25, 0.1, 0.25, 1);
const motion = (ib, own) => ib.motion(own(curve(ib)), own(ease(ib)));
const lattice = (ib) => ib.lattice({ divisions: 2 });
const feature = (ib) => ib.featureMorph(image(8, 8), image(8, 8), LINES);
const meshMorph = (ib) => ib.meshMorph(image(8, 8), image(8, 8), grid(8, 8, 3, 3), grid(8, 8, 3, 3));
const sequence = (ib) => ib.sequenceMorph([image(8, 8), image(8, 8)], [image(8, 8), image(8, 8)], [{ frame: 0, lines: LINES }, { frame: 1, lines: LINES }]);
const sphere = (ib) => ib.uvSphere({ segments: 8, rings: 6 });
const star = (ib, own) => ib.starInterpolator(own(sphere(ib)), own(ib.cube()), { directions: 50 });
const axial = (ib, own) => ib.axialInterpolator(own(ib.cylinder({ segments: 8, stacks: 3 })), own(ib.cylinder({ segments: 10, stacks: 2, radius: 0.5 })), { slices: 4, rays: 8 });
const sphereMap = (ib, own) => ib.sphereMapInterpolator(own(sphere(ib)), own(ib.uvSphere({ segments: 10, rings: 5, radius: 2 })));
const shapeInterp = (ib) => ib.shapeInterpolator([shape(5, 1), shape(7, 2)]);
const ringsInterp = (ib) => ib.shapeInterpolator(['M0 0H4V4H0Z M1 1V3H3V1Z', 'M0 0H6V6H0Z']);
const terrain = (ib) => ib.terrain({ resolution: 8 });
const onTerrain = (mesh, x, z) => Array.from(mesh.closestPoint([x, 0, z]).point);

export const CALLS = {
  // ---- curves
  hermite: { args: () => [P2, [[1, 0], [1, 0], [1, 0], [1, 0]]] },
  cardinal: { args: () => [P2, { tension: 0.5 }] },
  catmullRom: { args: () => [P2, { alpha: 0.5 }] },
  kochanekBartels: { args: () => [P2, { tension: 0.1, continuity: 0.2, bias: -0.1 }] },
  naturalCubic: { args: () => [P3] },
  bezier: { args: () => [P2] },
  bspline: { args: () => [[[0, 0], [1, 2], [3, 3], [4, 1], [5, 0]], { degree: 3 }] },
  bsplineBasis: { args: () => [[0, 0, 0, 1, 2, 2, 2], 2, 1, 0.5] },
  uniformKnots: { args: () => [6, 3, true] },
  'Curve.breakpoints': { recv: curve, args: () => [] },
  'Curve.point': { recv: curve, args: () => [1.5] },
  'Curve.points': { recv: curve, args: () => [[0, 0.5, 1, 2.5]] },
  'Curve.derivative': { recv: curve, args: () => [1.5, 2] },
  'Curve.derivatives': { recv: curve, args: () => [[0, 0.5, 1], 1] },
  'Curve.curvature': { recv: curve, args: () => [1.5] },
  'Curve.segment': { recv: curve, args: () => [1] },
  'Curve.segmentAt': { recv: curve, args: () => [1.5] },
  'Curve.localParameter': { recv: curve, args: () => [1.5, 1] },
  'Curve.continuity': { recv: curve, args: () => [{ relTolerance: 1e-9 }] },
  'Curve.length': { recv: curve, args: () => [0.5, 2, { tolerance: 1e-8 }] },
  'Curve.measure': { recv: curve, args: () => [0.5, 2, { tolerance: 1e-8 }] },
  'Curve.arcLength': { recv: curve, args: () => [{ tolerance: 1e-8 }] },
  'Curve.dispose': { recv: curve, args: () => [] },
  // ---- arc length
  'ArcLengthTable.distance': { recv: table, args: () => [1.5] },
  'ArcLengthTable.interpolate': { recv: table, args: () => [1.5] },
  'ArcLengthTable.parameter': { recv: table, args: () => [2] },
  'ArcLengthTable.parameters': { recv: table, args: () => [[0, 1, 2]] },
  'ArcLengthTable.parameterAtFraction': { recv: table, args: () => [0.5] },
  'ArcLengthTable.pointAt': { recv: table, args: () => [2] },
  'ArcLengthTable.pointAtFraction': { recv: table, args: () => [0.5] },
  'ArcLengthTable.spacedParameters': { recv: table, args: () => [5] },
  'ArcLengthTable.spacedPoints': { recv: table, args: () => [5] },
  'ArcLengthTable.entries': { recv: table, args: () => [] },
  'ArcLengthTable.dispose': { recv: table, args: () => [] },
  // ---- easing
  easeSine: { args: () => [] },
  easeSineConstant: { args: () => [{ k1: 0.2, k2: 0.8 }] },
  easeConstantAcceleration: { args: () => [{ t1: 0.2, t2: 0.8 }] },
  cubicBezierEase: { args: () => [0.25, 0.1, 0.25, 1] },
  steps: { args: () => [4, 'end'] },
  penner: { args: () => ['easeInQuad'] },
  pennerNames: { args: () => [] },
  distanceTimeFromKeys: { args: () => [[{ t: 0, s: 0 }, { t: 0.5, s: 0.3 }, { t: 1, s: 1 }], { monotone: true }] },
  distanceTimeFromVelocity: { args: () => [[{ t: 0, v: 0 }, { t: 0.5, v: 2 }, { t: 1, v: 0 }], { interpolation: 'linear', normalize: 'scale' }] },
  'Ease.at': { recv: ease, args: () => [0.5] },
  'Ease.velocity': { recv: ease, args: () => [0.5] },
  'Ease.acceleration': { recv: ease, args: () => [0.5] },
  'Ease.sample': { recv: ease, args: () => [[0, 0.25, 1]] },
  'Ease.discontinuities': { recv: ease, args: () => [] },
  'Ease.toCssLinear': { recv: ease, args: () => [{ tolerance: 1e-3 }] },
  'Ease.toCssCubicBezier': { recv: ease, args: () => [] },
  'Ease.dispose': { recv: ease, args: () => [] },
  // ---- fit, motion, frames
  fitPositionTime: { args: () => [[{ t: 0, position: 0 }, { t: 0.3, position: 0.2 }, { t: 0.6, position: 0.7 }, { t: 1, position: 1 }], { degree: 3 }] },
  motion: { args: (ib, own) => [own(curve(ib)), own(ease(ib)), {}] },
  impliedDistanceTime: { args: (ib, own) => [own(curve(ib))] },
  svgPath: { args: (ib, own) => [own(curve(ib)), { digits: 3 }] },
  frames: { args: (ib, own) => [own(ib.catmullRom(P3)), [0, 0.5, 1], { method: 'rotationMinimizing' }] },
  'Motion.position': { recv: motion, args: () => [0.5] },
  'Motion.velocity': { recv: motion, args: () => [0.5] },
  'Motion.speed': { recv: motion, args: () => [0.5] },
  'Motion.acceleration': { recv: motion, args: () => [0.5] },
  'Motion.distance': { recv: motion, args: () => [0.5] },
  'Motion.parameter': { recv: motion, args: () => [0.5] },
  'Motion.sample': { recv: motion, args: () => [[0, 0.5, 1]] },
  'Motion.toKeyframes': { recv: motion, args: () => [{ samples: 5 }] },
  'Motion.dispose': { recv: motion, args: () => [] },
  // ---- quaternions
  slerp: { args: () => [Q1, Q2, 0.3] },
  nlerp: { args: () => [Q1, Q2, 0.3] },
  slerpBatch: { args: () => [[...Q1, ...Q2], [...Q2, ...Q1], [0.3, 0.6]] },
  quaternionCurve: { args: () => [[Q1, Q2, [0.5, 0.5, 0.5, 0.5]], { method: 'squad' }] },
  'quaternion.identity': { args: () => [] },
  'quaternion.fromAxisAngle': { args: () => [[0, 0, 1], 0.7] },
  'quaternion.toAxisAngle': { args: () => [Q2] },
  'quaternion.fromEuler': { args: () => [[0.1, 0.2, 0.3], 'XYZ'] },
  'quaternion.toEuler': { args: () => [Q2, 'ZYX'] },
  'quaternion.fromMatrix': { args: () => [[1, 0, 0, 0, 1, 0, 0, 0, 1]] },
  'quaternion.toMatrix': { args: () => [Q2] },
  'quaternion.dot': { args: () => [Q1, Q2] },
  'quaternion.closer': { args: () => [Q1, Q2] },
  'quaternion.exp': { args: () => [[0.1, 0.2, 0.3, 0]] },
  'quaternion.log': { args: () => [Q2] },
  'quaternion.pow': { args: () => [Q2, 0.5] },
  'quaternion.normalize': { args: () => [[1, 2, 3, 4]] },
  'quaternion.multiply': { args: () => [Q1, Q2] },
  'quaternion.conjugate': { args: () => [Q2] },
  'quaternion.rotate': { args: () => [Q2, [1, 0, 0]] },
  'QuaternionCurve.keys': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [] },
  'QuaternionCurve.controlPoints': { recv: (ib) => ib.quaternionCurve([Q1, Q2, Q1]), args: () => [1] },
  'QuaternionCurve.at': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [0.5] },
  'QuaternionCurve.sample': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [[0, 0.5, 1]] },
  'QuaternionCurve.angularVelocity': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [0.5] },
  'QuaternionCurve.parameterAtFraction': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [0.5] },
  'QuaternionCurve.dispose': { recv: (ib) => ib.quaternionCurve([Q1, Q2]), args: () => [] },
  // ---- smoothing
  smoothLinear: { args: () => [P2, { iterations: 2 }] },
  smoothCubic: { args: () => [[...P2, [5, 0], [6, 2]], { iterations: 1 }] },
  smoothConvolve: { args: () => [[0, 1, 0, 2, 1, 3], { dim: 1, kernel: 'gaussian', width: 2 }] },
  smoothingKernel: { args: () => ['gaussian', 2, { samples: 9 }] },
  smoothingWeights: { args: () => [6, 2, { kernel: 'tent', width: 2 }] },
  smoothingSteps: { args: () => [6, { closed: false }] },
  // ---- meshes and surfaces
  mesh: { args: () => [TRI.positions, TRI.triangles] },
  terrain: { args: () => [{ resolution: 8, seed: 3 }] },
  terrainHeight: { args: () => [{ seed: 3 }, 0.2, 0.3] },
  planeGrid: { args: () => [{ width: 2, depth: 2, nx: 4, nz: 4 }] },
  cube: { args: () => [{ size: 1, subdivisions: 2 }] },
  uvSphere: { args: () => [{ radius: 1, segments: 8, rings: 6 }] },
  torus: { args: () => [{ majorRadius: 1, minorRadius: 0.3, radial: 8, tubular: 6 }] },
  cylinder: { args: () => [{ radius: 1, height: 2, segments: 8, stacks: 2, capped: true }] },
  'Mesh.vertexNormals': { recv: sphere, args: () => [] },
  'Mesh.faceNormals': { recv: sphere, args: () => [] },
  'Mesh.topology': { recv: sphere, args: () => [] },
  'Mesh.neighbours': { recv: sphere, args: () => [] },
  'Mesh.bounds': { recv: sphere, args: () => [] },
  'Mesh.closestPoint': { recv: sphere, args: () => [[2, 0.1, 0.2]] },
  'Mesh.prepare': { recv: sphere, args: () => [] },
  'Mesh.dispose': { recv: sphere, args: () => [] },
  surfacePath: { args: (ib, own) => { const t = own(terrain(ib)); return [t, onTerrain(t, -3, -3), onTerrain(t, 3, 2), {}]; } },
  downhillPath: { args: (ib, own) => { const t = own(terrain(ib)); return [t, onTerrain(t, 1, 1), {}]; } },
  // ---- shapes
  associateShapes: { args: () => [[shape(5, 1), shape(7, 2)], {}] },
  shapeInterpolator: { args: () => [[shape(5, 1), shape(7, 2)], {}] },
  'ShapeInterpolator.at': { recv: shapeInterp, args: () => [0.5] },
  'ShapeInterpolator.correspondence': { recv: shapeInterp, args: () => [] },
  'ShapeInterpolator.indexOf': { recv: shapeInterp, args: () => [1, 2] },
  'ShapeInterpolator.setPins': { recv: shapeInterp, args: () => [[{ vertex: 0, path: [[0, 1, 0], [1, 2, 0]] }]] },
  'ShapeInterpolator.dispose': { recv: shapeInterp, args: () => [] },
  // ---- deformation
  warp: { args: () => [P3, 0, [0, 1, 0], { radius: 3 }] },
  warpWeights: { args: () => [P3, 0, { radius: 3 }] },
  warpAttenuation: { args: () => [0.5, 2] },
  taper: { args: () => [P3, { axis: [0, 0, 1], profile: [[0, 1], [4, 0.5]] }] },
  twist: { args: () => [P3, { axis: [0, 0, 1], rate: 0.5 }] },
  bend: { args: () => [P3, { axis: [0, 0, 1], direction: [1, 0, 0], rate: 0.5 }] },
  deformChain: { args: () => [P3, [{ type: 'taper', profile: [[0, 1], [4, 0.5]] }, { type: 'twist', rate: 0.2 }]] },
  deformSequential: { args: (ib, own) => [[own(lattice(ib)), own(lattice(ib))], P3] },
  gridDeformer: { args: () => [{ origin: [0, 0], size: [4, 4], cells: [2, 2] }] },
  polylineDeformer: { args: () => [[[0, 0], [2, 0], [4, 1]]] },
  'GridDeformer.vertex': { recv: (ib) => ib.gridDeformer(), args: () => [1, 1] },
  'GridDeformer.restVertex': { recv: (ib) => ib.gridDeformer(), args: () => [1, 1] },
  'GridDeformer.vertices': { recv: (ib) => ib.gridDeformer(), args: () => [] },
  'GridDeformer.setVertex': { recv: (ib) => ib.gridDeformer(), args: () => [1, 1, [0.5, 0.6]] },
  'GridDeformer.setVertices': { recv: (ib) => ib.gridDeformer({ cells: [1, 1] }), args: () => [[[0, 0], [1, 0], [0, 1], [1, 1.2]]] },
  'GridDeformer.reset': { recv: (ib) => ib.gridDeformer(), args: () => [] },
  'GridDeformer.deform': { recv: (ib) => ib.gridDeformer(), args: () => [[[0.2, 0.3], [0.5, 0.5]]] },
  'GridDeformer.embed': { recv: (ib) => ib.gridDeformer(), args: () => [[[0.2, 0.3], [0.5, 0.5]]] },
  'GridDeformer.deformed': { recv: (ib) => { const g = ib.gridDeformer(); g.embed([[0.2, 0.3]]); return g; }, args: () => [] },
  'GridDeformer.dispose': { recv: (ib) => ib.gridDeformer(), args: () => [] },
  'PolylineDeformer.polyline': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [] },
  'PolylineDeformer.boundaries': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [] },
  'PolylineDeformer.regions': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [[[1, 1], [3, -1]]] },
  'PolylineDeformer.deform': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [[[1, 1], [3, -1]], [[0, 0], [2, 1], [4, 1]]] },
  'PolylineDeformer.embed': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [[[1, 1], [3, -1]]] },
  'PolylineDeformer.deformed': { recv: (ib) => { const d = ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]); d.embed([[1, 1]]); return d; }, args: () => [[[0, 0], [2, 1], [4, 1]]] },
  'PolylineDeformer.dispose': { recv: (ib) => ib.polylineDeformer([[0, 0], [2, 0], [4, 1]]), args: () => [] },
  // ---- free-form deformation
  lattice: { args: () => [{ origin: [0, 0, 0], s: [1, 0, 0], t: [0, 1, 0], u: [0, 0, 1], divisions: 2, degree: 2 }] },
  joinLattices: { args: (ib, own) => [own(lattice(ib)), own(ib.lattice({ divisions: 2, origin: [1, 0, 0] })), {}] },
  latticeContinuity: { args: (ib, own) => [own(lattice(ib)), own(ib.lattice({ divisions: 2, origin: [1, 0, 0] })), {}] },
  deformHierarchical: { args: (ib, own) => [own(lattice(ib)), [own(ib.lattice({ divisions: 1, s: [0.5, 0, 0], t: [0, 0.5, 0], u: [0, 0, 0.5] }))], [[0.2, 0.2, 0.2], [0.7, 0.5, 0.5]]] },
  latticeKeys: { args: (ib, own) => [[0, 1], [own(lattice(ib)), own(lattice(ib))]] },
  'Lattice.index': { recv: lattice, args: () => [1, 1, 1] },
  'Lattice.controlPoints': { recv: lattice, args: () => [] },
  'Lattice.restPoints': { recv: lattice, args: () => [] },
  'Lattice.controlPoint': { recv: lattice, args: () => [1, 1, 1] },
  'Lattice.setControlPoint': { recv: lattice, args: () => [1, 1, 1, [0.5, 0.6, 0.5]] },
  'Lattice.setControlPoints': { recv: (ib) => ib.lattice({ divisions: 1 }), args: () => [[0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 1, 0, 1, 1, 1, 1, 1.2]] },
  'Lattice.reset': { recv: lattice, args: () => [] },
  'Lattice.localCoordinates': { recv: lattice, args: () => [[0.2, 0.3, 0.4]] },
  'Lattice.contains': { recv: lattice, args: () => [[0.2, 0.3, 0.4]] },
  'Lattice.deform': { recv: lattice, args: () => [[[0.2, 0.3, 0.4], [0.5, 0.5, 0.5]], {}] },
  'Lattice.jacobian': { recv: lattice, args: () => [[0.2, 0.3, 0.4]] },
  'Lattice.transformed': { recv: lattice, args: () => [[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1]] },
  'Lattice.translated': { recv: lattice, args: () => [[0.5, 0, 0]] },
  'Lattice.deformedBy': { recv: (ib) => ib.lattice({ divisions: 1, s: [0.5, 0, 0], t: [0, 0.5, 0], u: [0, 0, 0.5] }), args: (ib, own) => [own(lattice(ib))] },
  'Lattice.dispose': { recv: lattice, args: () => [] },
  'LatticeKeys.at': { recv: (ib, own) => ib.latticeKeys([0, 1], [own(lattice(ib)), own(lattice(ib))]), args: () => [0.5] },
  'LatticeKeys.deform': { recv: (ib, own) => ib.latticeKeys([0, 1], [own(lattice(ib)), own(lattice(ib))]), args: () => [0.5, [[0.2, 0.3, 0.4]], {}] },
  'LatticeKeys.dispose': { recv: (ib, own) => ib.latticeKeys([0, 1], [own(lattice(ib)), own(lattice(ib))]), args: () => [] },
  // ---- morphing
  featureMorph: { args: () => [image(8, 8), image(8, 8), LINES, { a: 1, b: 2, p: 0 }] },
  meshMorph: { args: () => [image(8, 8), image(8, 8), grid(8, 8, 3, 3), grid(8, 8, 3, 3), {}] },
  sequenceMorph: { args: () => [[image(8, 8), image(8, 8)], [image(8, 8), image(8, 8)], [{ frame: 0, lines: LINES }, { frame: 1, lines: LINES }], {}] },
  morphGrid: { args: () => [8, 8, 3, 3] },
  crossDissolve: { args: () => [image(4, 4), image(4, 4), 0.5] },
  sampleBilinear: { args: () => [image(4, 4), 1.5, 2.5] },
  interpolateLines: { args: () => [LINES, 0.5, { interpolation: 'endpoints' }] },
  linesAtFrame: { args: () => [[{ frame: 0, lines: LINES }, { frame: 2, lines: LINES }], 1] },
  'ImageMorph.frame': { recv: feature, args: () => [0.5] },
  'ImageMorph.warpA': { recv: meshMorph, args: () => [0.5] },
  'ImageMorph.warpB': { recv: feature, args: () => [0.5] },
  'ImageMorph.frameAndWarps': { recv: meshMorph, args: () => [0.5, {}] },
  'ImageMorph.dispose': { recv: feature, args: () => [] },
  'FeatureMorph.setLines': { recv: feature, args: () => [LINES] },
  'FeatureMorph.setOptions': { recv: feature, args: () => [{ a: 0.5, b: 1, p: 0.5 }] },
  'FeatureMorph.frameRows': { recv: feature, args: () => [0.5, 2, 5] },
  'FeatureMorph.linesAt': { recv: feature, args: () => [0.5] },
  'MeshMorph.setGrids': { recv: meshMorph, args: () => [grid(8, 8, 3, 3), grid(8, 8, 3, 3)] },
  'MeshMorph.gridAt': { recv: meshMorph, args: () => [0.5] },
  'MeshMorph.frameColumns': { recv: meshMorph, args: () => [0.5, 2, 5] },
  'SequenceMorph.frame': { recv: sequence, args: () => [1, 0.5] },
  'SequenceMorph.frameRows': { recv: sequence, args: () => [1, 0.5, 2, 5] },
  'SequenceMorph.linesAt': { recv: sequence, args: () => [1] },
  'SequenceMorph.dispose': { recv: sequence, args: () => [] },
  // ---- 3D shapes
  starKernel: { args: (ib, own) => [own(sphere(ib))] },
  sphereDirections: { args: () => [20] },
  starShape: { args: () => [{ radius: 1, spikes: 4, spike: 0.3, directions: 50 }] },
  vase: { args: () => [{ height: 2, segments: 8, stacks: 4 }] },
  character: { args: () => [{ height: 2, directions: 50 }] },
  sphereMap: { args: (ib, own) => [own(sphere(ib)), {}] },
  sphereSplit: { args: (ib, own) => [own(sphere(ib))] },
  associateByDistance: { args: () => [[[0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 0, 0], [0.5, 0, 0], [1, 0, 0], [1, 1, 0]], { closed: false }] },
  starInterpolator: { args: (ib, own) => [own(sphere(ib)), own(ib.cube()), { directions: 50 }] },
  axialInterpolator: { args: (ib, own) => [own(ib.cylinder({ segments: 8, stacks: 3 })), own(ib.cylinder({ segments: 10, stacks: 2 })), {}] },
  sphereMapInterpolator: { args: (ib, own) => [own(sphere(ib)), own(ib.uvSphere({ segments: 10, rings: 5, radius: 2 })), {}] },
  'MeshInterpolator.at': { recv: star, args: () => [0.5] },
  'MeshInterpolator.positionsAt': { recv: axial, args: () => [0.5] },
  'MeshInterpolator.triangles': { recv: sphereMap, args: () => [] },
  'MeshInterpolator.dispose': { recv: star, args: () => [] },
  'SphereMapInterpolator.merged': { recv: sphereMap, args: () => [] },
  'SphereMapInterpolator.positions': { recv: sphereMap, args: () => [] },
  'SphereMapInterpolator.sphereMaps': { recv: sphereMap, args: () => [] },
  liveInstances: { args: () => [] },
  threadsStarted: { args: () => [] },
  // ---- SVG paths, springs
  parseSvgPath: { args: () => ['M 0 0 C 1 2 3 3 4 1 L 5 0', {}] },
  fromSvgPath: { args: () => ['M 0 0 C 1 2 3 3 4 1', {}] },
  easeFromSvgPath: { args: () => ['M 0 0 C 0.25 0.1 0.25 1 1 1', {}] },
  spring: { args: () => [{}] },
  'ShapeInterpolator.align': { recv: shapeInterp, args: () => [] },
  'ShapeInterpolator.svgPath': { recv: shapeInterp, args: () => [0.5] },
  ringRoles: { args: () => ['M0 0H4V4H0Z M1 1V3H3V1Z', { fillRule: 'nonzero' }] },
  'MultiShapeInterpolator.at': { recv: ringsInterp, args: () => [0.5] },
  'MultiShapeInterpolator.rings': { recv: ringsInterp, args: () => [0.5] },
  'MultiShapeInterpolator.svgPath': { recv: ringsInterp, args: () => [0.5, { digits: 3 }] },
  'MultiShapeInterpolator.align': { recv: ringsInterp, args: () => [{ digits: 3 }] },
  'MultiShapeInterpolator.dispose': { recv: ringsInterp, args: () => [] },
  // ---- heap
  float64Buffer: { args: () => [[1, 2, 3]] },
  'Float64Buffer.set': { recv: (ib) => ib.float64Buffer(4), args: () => [[1, 2], 1] },
  'Float64Buffer.slice': { recv: (ib) => ib.float64Buffer(4), args: () => [1, 3] },
  'Float64Buffer.dispose': { recv: (ib) => ib.float64Buffer(4), args: () => [] },
  float32Buffer: { args: () => [[1, 2, 3]] },
  'Float32Buffer.set': { recv: (ib) => ib.float32Buffer(4), args: () => [[1, 2], 1] },
  'Float32Buffer.slice': { recv: (ib) => ib.float32Buffer(4), args: () => [1, 3] },
  'Float32Buffer.dispose': { recv: (ib) => ib.float32Buffer(4), args: () => [] },
};

// The function or method a name refers to: 'quaternion.exp' on ib.quaternion, 'Class.m' on
// the receiver, a plain name on ib.
export function resolve(ib, name, recv) {
  const dot = name.indexOf('.');
  if (dot < 0) return [ib, ib[name]];
  const [head, member] = [name.slice(0, dot), name.slice(dot + 1)];
  if (head === 'quaternion') return [ib.quaternion, ib.quaternion[member]];
  return [recv, recv?.[member]];
}
