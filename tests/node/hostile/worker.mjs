// Runs hostile cases sent by tests/node/hostile.test.mjs, one at a time, and classifies each:
//   clean       a RangeError / TypeError whose message starts with the JS name called
//               (or, for a disposed object, an Error saying so)
//   accepted    returned, with only finite numbers in the result
//   wrong-error anything else thrown (another class, a raw WebAssembly.Exception, a message
//               naming C++ code or nothing)
//   silent-bad  returned with NaN or Infinity in the result
//   leak        the module holds more C++ objects after the case than before, or no longer
//               answers a plain call correctly
// (hang is decided by the parent: no answer within the case timeout.)
import { parentPort } from 'node:worker_threads';
import { load } from 'inbetween';
import { CALLS, resolve } from './calls.mjs';
import { mutations, pick, apply, describeMutation, hashName } from './cases.mjs';

const ib = await load();

function nonFinite(v, depth = 0, seen = new Set()) {
  if (typeof v === 'number') return !Number.isFinite(v);
  if (v === null || typeof v !== 'object' || depth > 5 || seen.has(v)) return false;
  seen.add(v);
  if (ArrayBuffer.isView(v) && !(v instanceof DataView)) {
    if (v instanceof BigInt64Array || v instanceof BigUint64Array) return false;
    for (let i = 0; i < v.length; i++) if (!Number.isFinite(v[i])) return true;
    return false;
  }
  if (typeof v.dispose === 'function') {
    // An owned object: its own enumerable fields (dim, length, ...) are its result.
  }
  for (const k of Object.keys(v)) if (nonFinite(v[k], depth + 1, seen)) return true;
  return false;
}

function disposeAll(v, depth = 0, seen = new Set()) {
  if (v === null || typeof v !== 'object' || depth > 3 || seen.has(v) || ArrayBuffer.isView(v)) return;
  seen.add(v);
  if (typeof v.dispose === 'function') {
    try { v.dispose(); } catch { /* a broken dispose shows as a leak */ }
  }
  for (const k of Object.keys(v)) disposeAll(v[k], depth + 1, seen);
}

function healthy() {
  try {
    const c = ib.catmullRom([[0, 0], [1, 2], [3, 1]]);
    const p = c.point(1);
    c.dispose();
    return p[0] === 1 && p[1] === 2;
  } catch {
    return false;
  }
}

// The message names the call: `name: ...`, or `Class.member: ...` for a method (a subclass
// or base class name is fine), never a C++ name (`::`).
function namesCall(name, message) {
  const token = message.split(': ')[0];
  if (token.includes('::') || token === message) return false;
  const dot = name.indexOf('.');
  if (dot < 0) return token === name;
  const [head, member] = [name.slice(0, dot), name.slice(dot + 1)];
  if (head === 'quaternion') return token === name;
  return token.endsWith('.' + member);
}

function runCase({ name, index, count, seed }) {
  const spec = CALLS[name];
  const owned = [];
  const own = (o) => (owned.push(o), o);
  const before = ib.liveInstances();
  let cls, detail;
  let mutation;
  try {
    const recv = spec.recv ? own(spec.recv(ib, own)) : undefined;
    const args = spec.args(ib, own);
    const chosen = pick(mutations(args, !!spec.recv), count, seed ^ hashName(name));
    mutation = chosen[index];
    if (mutation === undefined) return { name, index, cls: 'none' };
    // Told first, so a case that never returns can still be described.
    parentPort.postMessage({ started: describeMutation(mutation) });
    if (mutation.kind === 'receiver') recv.dispose();
    const mutated = apply(args, mutation);
    const [self, f] = resolve(ib, name, recv);
    let result;
    try {
      result = f.apply(self, mutated);
    } catch (e) {
      const disposedCase = mutation.variant === 'disposed';
      const msg = String(e?.message ?? e);
      if ((e instanceof RangeError || e instanceof TypeError) && namesCall(name, msg)) cls = 'clean';
      else if (disposedCase && e instanceof Error && /disposed/.test(msg) && namesCall(name, msg)) cls = 'clean';
      else cls = 'wrong-error';
      detail = `${e?.constructor?.name ?? typeof e}: ${msg.slice(0, 200)}`;
    }
    if (cls === undefined) {
      cls = nonFinite(result) ? 'silent-bad' : 'accepted';
      if (cls === 'silent-bad') detail = 'non-finite number in the result';
      disposeAll(result);
    }
  } catch (e) {
    // The valid call itself failed (receiver or arguments could not be built).
    cls = 'setup-failed';
    detail = String(e?.stack ?? e).slice(0, 300);
  }
  for (const o of owned) disposeAll(o);
  const after = ib.liveInstances();
  if (after > before) { cls = 'leak'; detail = `${after - before} C++ objects left; ${detail ?? ''}`; }
  else if (!healthy()) { cls = 'leak'; detail = `module unhealthy after the case; ${detail ?? ''}`; }
  return { name, index, cls, detail, mutation: mutation && describeMutation(mutation) };
}

parentPort.on('message', (c) => parentPort.postMessage(runCase(c)));
parentPort.postMessage({ ready: true });
