// SPDX-License-Identifier: MIT
// loadWorker(): load()'s API in a worker_thread. Each result is compared with the same call on
// load()'s API in this thread (the same module, so the same bytes); errors must be the same
// class with the same message; objects stay in the worker until dispose(); transfer() moves
// buffers instead of copying them.
import assert from 'node:assert/strict';
import { setFlagsFromString } from 'node:v8';
import { runInNewContext } from 'node:vm';
import { after, test } from 'node:test';
import { loadWorker, transfer } from 'inbetween';
import { ib, checkNoLeaks } from './helpers.mjs';

checkNoLeaks();

const w = await loadWorker();
after(() => w.close());

const P = [[0, 0], [1, 2], [3, 3], [4, 1]];
const us = Float64Array.from({ length: 33 }, (_, i) => (3 * i) / 32);

// The same call on both APIs: the worker's value or error must equal the local one.
async function same(call) {
  let local, localError;
  try {
    local = call(ib);
  } catch (e) {
    localError = e;
  }
  if (localError) {
    await assert.rejects(call(w), (e) => {
      assert.equal(e.constructor, localError.constructor, `${e.constructor.name}: ${e.message}`);
      assert.equal(e.message, localError.message);
      return true;
    });
    return localError;
  }
  assert.deepEqual(await call(w), local);
  return local;
}

test('the worker API has every function of load()\'s, and close()', () => {
  assert.deepEqual(Object.keys(w).filter((k) => k !== 'close').sort(), Object.keys(ib).filter((k) => typeof ib[k] === 'function').sort());
  assert.ok(Object.isFrozen(w));
  assert.ok(w.pennerNames() instanceof Promise);
});

test('functions: results equal load()\'s', async () => {
  await same((api) => api.pennerNames());
  await same((api) => api.slerpBatch([1, 0, 0, 0], [0, 1, 0, 0], new Float64Array([0, 0.25, 0.5, 1])));
  await same((api) => api.smoothLinear(P.map(([x, y]) => [x, y * y]), 1));
  await same((api) => api.morphGrid(64, 48, 4, 3));
  await same((api) => api.interpolateLines([[[[0, 0], [10, 0]], [[5, 5], [5, 15]]]], 0.3));
});

test('objects: methods and fields equal load()\'s, dispose() frees them in the worker', async () => {
  const before = await w.liveInstances();
  const local = ib.catmullRom(P);
  const remote = await w.catmullRom(P);
  assert.equal(await w.liveInstances(), before + 1);
  for (const k of ['dim', 'degree', 'segments', 'closed', 'domain']) assert.deepEqual(remote[k], local[k], k);
  assert.deepEqual(await remote.points(us), local.points(us));
  assert.deepEqual(await remote.point(1.5), local.point(1.5));
  // An object returned by a method, and a proxy passed back as an argument.
  const localTable = local.arcLength(), remoteTable = await remote.arcLength();
  assert.equal(remoteTable.length, localTable.length);
  assert.equal(await w.liveInstances(), before + 2);
  const lat = ib.lattice(), rlat = await w.lattice();
  const cp = lat.controlPoints().map((v, i) => v + ((i * 7) % 5) * 0.01);
  lat.setControlPoints(cp);
  await rlat.setControlPoints(cp);
  const vertices = Float64Array.from({ length: 300 }, (_, i) => ((i * 37) % 101) / 100);
  assert.deepEqual(await w.deformSequential([rlat, rlat], vertices), ib.deformSequential([lat, lat], vertices));
  lat.dispose();
  await rlat.dispose();
  localTable.dispose();
  await remoteTable.dispose();
  local.dispose();
  assert.equal(remote.disposed, false);
  await remote.dispose();
  assert.equal(remote.disposed, true);
  assert.equal(await w.liveInstances(), before);
  // After dispose(), the same Error as a disposed local object's.
  await same((api) => (api === ib ? local : remote).points(us));
});

test('errors arrive as the same RangeError / TypeError with the same message', async () => {
  const e1 = await same((api) => api.catmullRom([[0, 0]]));
  assert.ok(e1 instanceof RangeError);
  const e2 = await same((api) => api.catmullRom('points'));
  assert.ok(e2 instanceof TypeError);
  const e3 = await same((api) => api.lattice({ divisions: [0, 3, 3] }));
  assert.ok(e3 instanceof RangeError);
  const c = ib.catmullRom(P), rc = await w.catmullRom(P);
  await same((api) => (api === ib ? c : rc).point(Number.NaN));
  c.dispose();
  await rc.dispose();
  // An argument that cannot be posted (a function) rejects the call; the worker lives on.
  await assert.rejects(w.catmullRom(() => P), { name: 'DataCloneError' });
  assert.deepEqual(await w.pennerNames(), ib.pennerNames());
});

test('transfer() moves input buffers; results arrive in buffers of their own', async () => {
  const curve = await w.catmullRom(P);
  const input = Float64Array.from(us);
  const out = await curve.points(transfer(input, [input.buffer]));
  assert.equal(input.byteLength, 0, 'the input buffer moved to the worker');
  const c = ib.catmullRom(P);
  const expected = c.points(us);
  assert.deepEqual(out, expected);
  assert.equal(out.byteLength, out.buffer.byteLength, 'the result owns its buffer (no window into the worker heap)');
  // A frame written into a transferred `out` comes back in that same memory's successor.
  const size = 16, img = (k) => ({ width: size, height: size, data: Uint8ClampedArray.from({ length: 4 * size * size }, (_, i) => (i * k) & 255) });
  const lines = [[[[2, 2], [12, 4]], [[3, 3], [12, 8]]]];
  const m = ib.featureMorph(img(3), img(5), lines), rm = await w.featureMorph(img(3), img(5), lines);
  const frameOut = new Uint8ClampedArray(4 * size * size);
  const frame = await rm.frame(0.4, transfer(frameOut, [frameOut.buffer]));
  assert.equal(frameOut.byteLength, 0);
  assert.deepEqual(frame, m.frame(0.4));
  assert.throws(() => transfer(1, []), TypeError);
  assert.throws(() => transfer({}, [new Uint8Array(2)]), { name: 'TypeError', message: /list\[0\] must be an ArrayBuffer or a SharedArrayBuffer/ });
  m.dispose();
  c.dispose();
  await rm.dispose();
  await curve.dispose();
});

test('heap buffers live in the worker: set(), array and slice()', async () => {
  const b = await w.float64Buffer(4);
  assert.equal(b.length, 4);
  await b.set([1, 2, 3, 4]);
  assert.deepEqual(await b.array, new Float64Array([1, 2, 3, 4]));
  assert.deepEqual(await b.slice(1, 3), new Float64Array([2, 3]));
  await b.dispose();
  await assert.rejects(b.array, { message: 'Float64Buffer.array: this Float64Buffer has been disposed' });
});

test('an object that comes back again (Mesh.prepare returns its mesh) is the same proxy: collecting the returned value frees nothing', async () => {
  const m = await w.terrain({ size: 4, resolution: 8 });
  const live = await w.liveInstances();
  assert.equal(await m.prepare(), m, 'the same proxy, not a second one for the same object');
  for (let i = 0; i < 3; i++) await m.prepare();
  // Were there other proxies, their collection would free the mesh in the worker.
  setFlagsFromString('--expose-gc');
  const gc = runInNewContext('gc');
  gc();
  await new Promise((r) => setTimeout(r, 50));
  gc();
  await new Promise((r) => setTimeout(r, 50));
  assert.equal(await w.liveInstances(), live);
  assert.equal((await m.vertexNormals()).length, m.positions.length);
  await m.dispose();
});

test('options: load()\'s, checked the same way; close() ends the worker', async () => {
  await assert.rejects(loadWorker({ wasmUrl: 'x' }), { name: 'TypeError', message: /loadWorker: unknown option 'wasmUrl'/ });
  await assert.rejects(loadWorker({ print: 3 }), { name: 'TypeError', message: /loadWorker: options.print must be a function/ });
  await assert.rejects(loadWorker({ wasm: new Response(new Uint8Array(8)) }), { name: 'TypeError', message: /a Response cannot be posted/ });
  await assert.rejects(loadWorker({ wasm: new Uint8Array([0, 97, 115, 109]) }), (e) => e instanceof Error && /WebAssembly|wasm|magic|Compile/i.test(e.message));
  const own = await loadWorker();
  const pending = own.sphereMap({ resolution: 64 });
  own.close();
  await assert.rejects(pending, { message: 'loadWorker: the worker has been closed' });
  await assert.rejects(own.pennerNames(), { message: 'loadWorker: the worker has been closed' });
});
