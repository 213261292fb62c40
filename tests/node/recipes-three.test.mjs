// The three.js recipes of docs/recipes-three.md, checked: the twist against three.js's own
// axis-angle rotation, the camera against the frames (looking along the tangent, up the
// normal), the Object3D against the quaternion curve, the ShapeGeometry against the
// in-between; the camera and Object3D frames allocate no typed array, the twist a constant few.
import assert from 'node:assert/strict';
import { test } from 'node:test';
import * as THREE from 'three';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

// Typed arrays with memory of their own (not views) and ArrayBuffers made while f runs.
function allocations(f) {
  const saved = { Float32Array, Float64Array, ArrayBuffer };
  let count = 0;
  const counting = (C) => new Proxy(C, {
    construct(target, args, newTarget) {
      if (!(args[0] instanceof saved.ArrayBuffer)) count++;
      return Reflect.construct(target, args, newTarget);
    },
  });
  globalThis.Float32Array = counting(saved.Float32Array);
  globalThis.Float64Array = counting(saved.Float64Array);
  globalThis.ArrayBuffer = counting(saved.ArrayBuffer);
  try {
    f();
  } finally {
    Object.assign(globalThis, saved);
  }
  return count;
}

test("Barr's twist into a BufferGeometry's Float32Array", () => {
  const geometry = new THREE.BoxGeometry(1, 4, 1, 4, 16, 4);
  const position = geometry.getAttribute('position');
  const array = position.array, rest = array.slice();
  const rate = 0.8;
  const frame = () => ib.twist(rest, { axis: 'y', rate }, position.array);
  frame();
  // The Float32 arrays are converted through a few temporaries per call (the FFD lattice's
  // float kernel needs none): a constant number, whatever the frame count.
  const perCall = allocations(frame);
  assert.ok(perCall <= 4, `${perCall} arrays per call`);
  assert.equal(allocations(() => { for (let i = 0; i < 10; i++) frame(); }), 10 * perCall);
  assert.equal(position.array, array);
  const v = new THREE.Vector3(), yAxis = new THREE.Vector3(0, 1, 0);
  for (let i = 0; i < position.count; i++) {
    v.set(rest[3 * i], rest[3 * i + 1], rest[3 * i + 2]).applyAxisAngle(yAxis, rate * rest[3 * i + 1]);
    for (let k = 0; k < 3; k++) assert.ok(Math.abs(array[3 * i + k] - v.getComponent(k)) < 1e-6, `vertex ${i}`);
  }
  geometry.dispose();
});

test('a camera on rotation-minimizing frames looks along the path, up its normal', () => {
  const path = ib.catmullRom([[0, 0, 0], [10, 2, -5], [20, 0, -10], [30, 5, -10], [40, 5, 0]], { alpha: 0.5 });
  const n = 50, us = new Float64Array(n);
  for (let i = 0; i < n; i++) us[i] = (path.domain[1] * i) / (n - 1);
  const f = ib.frames(path, us, { method: 'rotationMinimizing' });
  const camera = new THREE.PerspectiveCamera();
  const basis = new THREE.Matrix4(), x = new THREE.Vector3(), y = new THREE.Vector3(), z = new THREE.Vector3();
  const place = (i) => {
    x.set(f.binormal[3 * i], f.binormal[3 * i + 1], f.binormal[3 * i + 2]);
    y.set(f.normal[3 * i], f.normal[3 * i + 1], f.normal[3 * i + 2]);
    z.set(-f.tangent[3 * i], -f.tangent[3 * i + 1], -f.tangent[3 * i + 2]);
    camera.quaternion.setFromRotationMatrix(basis.makeBasis(x, y, z));
    camera.position.set(f.position[3 * i], f.position[3 * i + 1], f.position[3 * i + 2]);
  };
  assert.equal(allocations(() => { for (let i = 0; i < n; i++) place(i); }), 0);
  for (let i = 0; i < n; i++) {
    place(i);
    const forward = new THREE.Vector3(0, 0, -1).applyQuaternion(camera.quaternion);
    const up = new THREE.Vector3(0, 1, 0).applyQuaternion(camera.quaternion);
    for (let k = 0; k < 3; k++) {
      assert.ok(Math.abs(forward.getComponent(k) - f.tangent[3 * i + k]) < 1e-9);
      assert.ok(Math.abs(up.getComponent(k) - f.normal[3 * i + k]) < 1e-9);
    }
    const p = path.point(us[i]);
    assert.ok(camera.position.distanceTo(new THREE.Vector3(...p)) < 1e-12);
  }
  path.dispose();
});

test('a QuaternionCurve drives an Object3D', () => {
  const keys = [[0, 0, 0, 1], [0, Math.SQRT1_2, 0, Math.SQRT1_2], [Math.SQRT1_2, 0, 0, Math.SQRT1_2], [0, 0, 0, 1]];
  const orientation = ib.quaternionCurve(keys, { method: 'squad' });
  const object = new THREE.Object3D();
  const u = new Float64Array(1), q = new Float64Array(4);
  const update = (time) => {
    u[0] = time * orientation.segments;
    orientation.sample(u, q);
    object.quaternion.set(q[0], q[1], q[2], q[3]);
  };
  assert.equal(allocations(() => { for (let i = 0; i <= 10; i++) update(i / 10); }), 0);
  for (const time of [0, 0.1, 1 / 3, 0.5, 0.9, 1]) {
    update(time);
    const want = orientation.at(time * orientation.segments);
    const got = object.quaternion.toArray();
    for (let k = 0; k < 4; k++) assert.ok(Math.abs(got[k] - want[k]) < 1e-12);
  }
  update(1 / 3);
  assert.ok(object.quaternion.angleTo(new THREE.Quaternion(...keys[1])) < 1e-9);
  orientation.dispose();
});

test('a shape in-between as a ShapeGeometry', () => {
  const si = ib.shapeInterpolator(['M12 2l2.94 6.26 6.86.74-5.1 4.64 1.4 6.76L12 17.02 5.9 20.4l1.4-6.76L2.2 9l6.86-.74z',
    'M12 2a10 10 0 1 1 0 20a10 10 0 1 1 0-20z']);
  const flat = new Float64Array(2 * si.vertexCount);
  const outline = Array.from({ length: si.vertexCount }, () => new THREE.Vector2());
  si.at(0.5, flat);
  for (let i = 0; i < outline.length; i++) outline[i].set(flat[2 * i], -flat[2 * i + 1]);
  const geometry = new THREE.ShapeGeometry(new THREE.Shape(outline));
  const pos = geometry.getAttribute('position');
  assert.equal(pos.count, si.vertexCount);
  for (let i = 0; i < pos.count; i++) {
    assert.ok(Math.abs(pos.getX(i) - flat[2 * i]) < 1e-5);
    assert.ok(Math.abs(pos.getY(i) + flat[2 * i + 1]) < 1e-5);
  }
  // The triangles cover the outline's area (shoelace formula on the in-between).
  let area = 0, tri = 0;
  for (let i = 0, j = si.vertexCount - 1; i < si.vertexCount; j = i++) area += flat[2 * j] * flat[2 * i + 1] - flat[2 * i] * flat[2 * j + 1];
  const idx = geometry.getIndex();
  for (let k = 0; k < idx.count; k += 3) {
    const [a, b, c] = [idx.getX(k), idx.getX(k + 1), idx.getX(k + 2)];
    tri += Math.abs((pos.getX(b) - pos.getX(a)) * (pos.getY(c) - pos.getY(a)) - (pos.getX(c) - pos.getX(a)) * (pos.getY(b) - pos.getY(a))) / 2;
  }
  assert.ok(Math.abs(tri - Math.abs(area) / 2) < 1e-3 * Math.abs(area), `triangles ${tri} vs outline ${Math.abs(area) / 2}`);
  geometry.dispose();
  si.dispose();
});
