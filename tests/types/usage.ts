// Exercises the hand-written .d.ts as a user would; `npx tsc -p tests/types` must pass.
// Lines marked @ts-expect-error must stay errors: they pin down what the types reject.
import { load, Curve, ArcLengthTable, Ease, Motion, QuaternionCurve } from 'inbetween';
import type { Quat, QuatInput, Vec3, AxisAngle, EulerOrder, QuaternionMethod, Frames, FramesOptions, FrameMethod } from 'inbetween';
import type { Inbetween, KnotContinuity, LengthResult, Segment, ContinuityClass, PointsInput } from 'inbetween';
import type { CssLinear, CssStop, NormalizationReport, VelocityEase, FitResult, Keyframes, OffsetPathKeyframe, TransformKeyframe, PennerName, StepJump } from 'inbetween';

const ib: Inbetween = await load();
const printed: string[] = [];
await load({ print: (s: string) => { printed.push(s); } });

// Every factory, with each point form.
const pts2: number[][] = [[0, 0], [1, 2], [3, 1], [4, 4]];
const pts3: [number, number, number][] = [[0, 0, 0], [1, 2, 1], [3, 1, 2]];
const flat = new Float64Array([0, 0, 1, 1, 2, 0]);
const curves: Curve[] = [
  ib.hermite(pts2, [[1, 0], [1, 0], [1, 0], [1, 0]], { closed: false }),
  ib.cardinal(pts3, { tension: 0.5 }),
  ib.catmullRom(flat, { dim: 2, alpha: 0 }),
  ib.catmullRom([0, 0, 1, 1, 2, 0], { dim: 2 }),
  ib.kochanekBartels(pts2, { tension: 0, continuity: 0.5, bias: -0.5, closed: true }),
  ib.naturalCubic(pts2),
  ib.bezier([[0, 0], [1, 1], [2, 1], [3, 0]]),
  ib.bspline(pts2, { degree: 2, clamped: false }),
  ib.bspline(pts2, { degree: 3, knots: [0, 0, 0, 0, 1, 1, 1, 1] }),
  ib.bspline(pts2, { knots: new Float64Array([0, 0, 0, 0, 1, 1, 1, 1]) }),
];

const c = curves[0]!;
const dim: 2 | 3 = c.dim;
const [u0, u1]: readonly [number, number] = c.domain;
const n: number = c.degree + c.segments + c.sizeScale + (c.closed ? 1 : 0) + dim;
const p: number[] = c.point(0.5);
const many: Float64Array = c.points(new Float64Array([0, 0.5, 1]));
const many2: Float64Array = c.points([0, 1]);
const reused: Float64Array = c.points([0, 1], new Float64Array(2 * c.dim));
const dsOut: Float64Array = c.derivatives([0, 1], 1, reused);
const d: number[] = c.derivative(1, 2);
const ds: Float64Array = c.derivatives([0, 1]);
const k: number = c.curvature(0.25);
const seg: Segment = c.segment(0);
const b0: number[] | undefined = seg.bezier[0];
const bps: Float64Array = c.breakpoints();
const at: number = c.segmentAt(1.5) + c.localParameter(1.5, 1);
const joints: KnotContinuity[] = c.continuity({ relTolerance: 1e-6 });
const cls: ContinuityClass | undefined = joints[0]?.continuity;
const len: number = c.length() + c.length(0, 1) + c.length(0, 1, { tolerance: 1e-8 }) + c.length({ tolerance: 1e-6 });
const m: LengthResult = c.measure(u0, u1);
const panels: number = m.panels + m.errorEstimate + m.length;

// Tables.
const table: ArcLengthTable = c.arcLength({ method: 'forward', samples: 64, tolerance: 1e-9 });
const s: number = table.length + table.tolerance + table.errorEstimate + table.certifiedShare;
const method: 'adaptive' | 'forward' = table.method;
const u: number = table.parameter(s / 2) + table.distance(0.5) + table.interpolate(0.5) + table.parameterAtFraction(0.5);
const us: Float64Array = table.parameters(new Float64Array([0, 1]));
const usOut: Float64Array = table.parameters([0, 1], us);
const q: number[] = table.pointAt(1).concat(table.pointAtFraction(0.5));
const spaced: Float64Array = table.spacedPoints(10);
const spacedU: Float64Array = table.spacedParameters(10);
const { u: eu, s: es } = table.entries();
const entryCount: number = eu.length + es.length;

// Free functions and lifetime.
const basis: number = ib.bsplineBasis([0, 0, 0, 1, 1, 1], 2, 0, 0.5);
const knots: Float64Array = ib.uniformKnots(5, 3, true);
const live: number = ib.liveInstances();
{
  using scoped = ib.catmullRom(pts2);
  scoped.point(0);
}
table.dispose();
table[Symbol.dispose]();
for (const curve of curves) curve.dispose();
const gone: boolean = c.disposed && table.disposed;

// Speed control: eases.
const eases: Ease[] = [
  ib.easeSine(),
  ib.easeSineConstant({ k1: 0.2, k2: 0.8 }),
  ib.easeSineConstant(),
  ib.easeConstantAcceleration({ t1: 0.1, t2: 0.9 }),
  ib.cubicBezierEase(0.25, 0.1, 0.25, 1),
  ib.penner('easeInOutCubic'),
  ib.penner(ib.pennerNames()[0] ?? 'linear'),
  ib.steps(4, 'jump-both'),
  ib.steps(4),
  ib.distanceTimeFromKeys([{ t: 0, s: 0 }, { t: 1, s: 1 }], { monotone: false }),
  ib.distanceTimeFromKeys([[0, 0], [0.5, 0.7], [1, 1]]),
];
const ve: VelocityEase = ib.distanceTimeFromVelocity([{ t: 0, v: 0 }, { t: 0.5, v: 2, fixed: true }, [1, 0]],
  { normalize: 'adjustEnd', interpolation: 'spline' });
const report: NormalizationReport = ve.normalization;
const factor: number = report.factor + report.originalDistance + report.firstAdjusted + (report.velocities[0] ?? 0);
const maybeReport: NormalizationReport | undefined = eases[0]!.normalization;
const e0 = eases[0]!;
const easeName: string = e0.name;
const sv: number = e0.at(0.5) + e0.velocity(0.5) + e0.acceleration(0.5);
const sampled: Float64Array = e0.sample([0, 0.5, 1], new Float64Array(3));
const jumps: Float64Array = e0.discontinuities();
const lin: CssLinear = e0.toCssLinear({ tolerance: 1e-3 });
const stop: CssStop | undefined = lin.stops[0];
const linCss: string = lin.css + lin.maxError;
const bez: string | null = e0.toCssCubicBezier();
const pn: PennerName = 'easeOutBounce';
const jump: StepJump = 'none';

// Fitting and motion.
const fit1: FitResult<1> = ib.fitPositionTime([{ t: 0, position: 0 }, { t: 1, position: 2 }], { degree: 1 });
const fit2 = ib.fitPositionTime([{ t: 0, position: [0, 0] }, [0.5, [1, 1]], { t: 1, position: [2, 0] }], { degree: 2, controlPoints: 3 });
const fitDim: 2 = fit2.curve.dim;
const fitInfo: number = fit2.rms + (fit2.residuals[0] ?? 0) + fit2.knots.length + fit2.controlPoints.length + (fit2.exact ? 1 : 0);
const oneD: 1 = fit1.curve.dim;
const mo: Motion = ib.motion(c, e0, { tolerance: 1e-9 });
const mo2: Motion = ib.motion(fit2.curve);
const mv: number = mo.length + mo.speed(0.5) + mo.distance(0.5) + mo.parameter(0.5) + mo.dim + mo.degree;
const mp: number[] = mo.position(0.5).concat(mo.velocity(0.5), mo.acceleration(0.5));
const ms: Float64Array = mo.sample([0, 1], new Float64Array(2 * mo.dim));
const kfPath: Keyframes<OffsetPathKeyframe> = mo.toKeyframes({ tolerance: 1e-3 });
const kfPathCss: string = (kfPath.keyframes[0]?.offsetPath ?? '') + kfPath.options.easing;
const kfT: Keyframes<TransformKeyframe> = mo.toKeyframes({ mode: 'transform', samples: 30 });
const kfOffset: number = kfT.keyframes[0]?.offset ?? 0;
const implied: Ease = ib.impliedDistanceTime(fit2.curve);
const svg: string = ib.svgPath(c, { digits: 6 });
{
  using scopedEase = ib.easeSine();
  scopedEase.at(0.5);
  using scopedMotion = ib.motion(c);
  scopedMotion.position(0);
}
for (const e of eases) e.dispose();
ve.dispose();
implied.dispose();
mo.dispose();
mo2[Symbol.dispose]();
fit1.curve.dispose();
fit2.curve.dispose();
const easeGone: boolean = e0.disposed && mo.disposed;

// @ts-expect-error unknown jump term
ib.steps(3, 'middle');
// @ts-expect-error unknown normalize mode
ib.distanceTimeFromVelocity([[0, 1], [1, 1]], { normalize: 'stretch' });
// @ts-expect-error k1 is a number
ib.easeSineConstant({ k1: '0.2' });
// @ts-expect-error eases come from the factories
new Ease();
// @ts-expect-error read-only
e0.name = 'x';
// @ts-expect-error motion needs a curve
ib.motion(e0);
// @ts-expect-error unknown keyframes mode
mo.toKeyframes({ mode: 'svg' });
// @ts-expect-error keys need t
ib.distanceTimeFromKeys([{ s: 0 }]);
// @ts-expect-error positions are numbers or arrays
ib.fitPositionTime([{ t: 0, position: '0' }]);

const input: PointsInput = pts3;

// What the types reject.
// @ts-expect-error a string is not points
ib.catmullRom('0,0,1,1');
// @ts-expect-error dim is 2 or 3
ib.catmullRom(flat, { dim: 4 });
// @ts-expect-error unknown method
c.arcLength({ method: 'simpson' });
// @ts-expect-error unknown option
ib.cardinal(pts2, { tenson: 0.5 });
// @ts-expect-error u is a number
c.point('0.5');
// @ts-expect-error curves come from the factories
new Curve();
// @ts-expect-error read-only
c.dim = 3;
// @ts-expect-error out is a Float64Array
c.points([0], [0, 0]);

export { factor, maybeReport, easeName, sv, sampled, jumps, stop, linCss, bez, pn, jump, fitDim, fitInfo, oneD, mv, mp, ms, kfPathCss, kfOffset, svg, easeGone, Motion };
export { reused, dsOut, usOut, n, p, many, many2, d, ds, k, b0, bps, at, cls, len, panels, method, u, us, q, spaced, spacedU, entryCount, basis, knots, live, gone, input };

// Orientation and frames.
const qa: Quat = ib.slerp([0, 0, 0, 1], [0, 0.6, 0, 0.8], 0.5);
const qb: Quat = ib.nlerp(qa, new Float64Array([0, 0, 0, 1]), 0.25, { shortest: false });
const qc: QuatInput = new Float32Array([0, 0, 0, 1]);
const batch: Float64Array = ib.slerpBatch(new Float64Array(8), [0, 0, 0, 1, 0, 0, 0, 1], [0, 1], new Float64Array(8));
const aa: AxisAngle = ib.quaternion.toAxisAngle(ib.quaternion.fromAxisAngle([0, 0, 1], 1));
const ord: EulerOrder = 'ZYX';
const eul: Vec3 = ib.quaternion.toEuler(ib.quaternion.fromEuler([0.1, 0.2, 0.3], ord), ord);
const mat: number[] = ib.quaternion.toMatrix(ib.quaternion.fromMatrix([[1, 0, 0], [0, 1, 0], [0, 0, 1]]));
const mat2: Quat = ib.quaternion.fromMatrix(new Float64Array(mat));
const qd: number = ib.quaternion.dot(qa, qb) + aa.angle + eul[0] + (mat[0] ?? 0);
const qs: Quat[] = [ib.quaternion.closer(qa, qb), ib.quaternion.exp(ib.quaternion.log(qa)), ib.quaternion.pow(qa, 2),
  ib.quaternion.normalize([0, 0, 0, 2]), ib.quaternion.multiply(qa, qc), ib.quaternion.conjugate(qa), ib.quaternion.identity(), mat2];
const rv: Vec3 = ib.quaternion.rotate(qa, [1, 0, 0]);
const qmethod: QuaternionMethod = 'squad';
using qcurve = ib.quaternionCurve([[0, 0, 0, 1], qa, qb], { method: qmethod, k: 0.3, closed: false });
const qc2: QuaternionCurve = ib.quaternionCurve(new Float64Array(12), { method: 'catmullRom' });
qc2.dispose();
const qn: number = qcurve.segments + qcurve.totalAngle + qcurve.parameterAtFraction(0.5) + qcurve.domain[1] + qcurve.k;
const qkeys: Quat[] = qcurve.keys();
const qcp: Quat[] = qcurve.controlPoints(0);
const qat: Quat = qcurve.at(0.5);
const qsampled: Float64Array = qcurve.sample([0, 1], new Float64Array(8));
const omega: Vec3 = qcurve.angularVelocity(0.5);
const qm: QuaternionMethod = qcurve.method;
const fmethod: FrameMethod = 'rotationMinimizing';
const fopts: FramesOptions = { method: fmethod, initialNormal: [0, 0, 1], closeTwist: true, bank: 0.5 };
const fr: Frames = ib.frames(c, [0, 0.5, 1], fopts);
const fr2: Frames = ib.frames(c, new Float64Array([0, 1]), { method: 'centerOfInterest', center: c, up: [0, 0, 1] });
const frArrays: Float64Array[] = [fr.position, fr.tangent, fr.normal, fr2.binormal];
const span: readonly [number, number] | undefined = fr.filled[0];
const twist: number = fr.closingTwist;
// @ts-expect-error a quaternion has 4 numbers
ib.slerp([0, 0, 1], [0, 0, 0, 1], 0.5);
// @ts-expect-error unknown Euler order
ib.quaternion.fromEuler([0, 0, 0], 'XYX');
// @ts-expect-error unknown quaternion curve method
ib.quaternionCurve([[0, 0, 0, 1], [0, 0, 0, 1]], { method: 'hermite' });
// @ts-expect-error unknown frame method
ib.frames(c, [0], { method: 'bishop' });
// @ts-expect-error frames need a Curve
ib.frames(qcurve, [0]);
// @ts-expect-error quaternion curves come from the factory
new QuaternionCurve();
// @ts-expect-error read-only
qcurve.segments = 2;

export { qd, qs, rv, qn, qkeys, qcp, qat, qsampled, omega, qm, frArrays, span, twist, batch };
