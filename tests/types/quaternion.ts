// SPDX-License-Identifier: MIT
// Exercises wasm/js/quaternion.d.ts as a user would; the lines marked ts-expect-error pin what
// the types reject.
import { load, QuaternionCurve } from 'inbetween';
import type { Inbetween, Quat, QuatInput, Vec3, AxisAngle, EulerOrder, QuaternionMethod } from 'inbetween';

const ib: Inbetween = await load();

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
const closed: boolean = qcurve.closed;
const qkeys: Quat[] = qcurve.keys();
const qcp: Quat[] = qcurve.controlPoints(0);
const qat: Quat = qcurve.at(0.5);
const qsampled: Float64Array = qcurve.sample([0, 1], new Float64Array(8));
const omega: Vec3 = qcurve.angularVelocity(0.5);
const qm: QuaternionMethod = qcurve.method;

// @ts-expect-error a quaternion has 4 numbers
ib.slerp([0, 0, 1], [0, 0, 0, 1], 0.5);
// @ts-expect-error unknown Euler order
ib.quaternion.fromEuler([0, 0, 0], 'XYX');
// @ts-expect-error unknown quaternion curve method
ib.quaternionCurve([[0, 0, 0, 1], [0, 0, 0, 1]], { method: 'hermite' });
// @ts-expect-error quaternion curves come from the factory
new QuaternionCurve();
// @ts-expect-error read-only
qcurve.segments = 2;

export { qd, qs, rv, qn, closed, qkeys, qcp, qat, qsampled, omega, qm, batch };
