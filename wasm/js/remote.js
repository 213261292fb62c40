// SPDX-License-Identifier: MIT
// loadWorker(): the API of load(), served by a worker (worker.js) so heavy calls leave the
// calling thread free. Built from what the worker reports, never from a list kept here: every
// function of the API object becomes an async function of the same name, and every object a
// call returns that owns C++ state (a Curve, a FeatureMorph, ...) stays in the worker, reached
// through a proxy whose methods are async too and whose dispose() frees it there.
//
// With { threads: n > 1 } there is a pool: worker 0 holds every object and runs every call;
// the data-parallel methods of split.js cut their work into parts for workers 0..n-1. A
// worker other than 0 gets its copy of an object the first time a part needs it, by replaying
// how the object was made (the call and its arguments, kept for that) and the calls that
// changed it since (split.js's changesObject); later changes go to every copy.
import { options as checkedOptions, describe, integer } from './args.js';
import { disposeSymbol } from './owned.js';
import { REF, errorFromWire, isPlainObject, nodeModule, post } from './wire.js';
import { API_SPLITS, SPLITS, canShare, changesObject } from './split.js';

const transfers = new WeakMap();  // an argument -> the buffers to transfer with it

/**
 * Marks `value` (an argument of a loadWorker call) so that `list`'s ArrayBuffers move to the
 * worker instead of being copied; the caller's views of them become empty. A SharedArrayBuffer
 * in `list` is accepted and stays (posting shares it). Returns `value`.
 */
export function transfer(value, list) {
  if (value === null || typeof value !== 'object')
    throw new TypeError(`transfer: value must be an object or a typed array (got ${describe(value)})`);
  if (!Array.isArray(list)) throw new TypeError(`transfer: list must be an array of ArrayBuffers (got ${describe(list)})`);
  const shared = (b) => typeof SharedArrayBuffer === 'function' && b instanceof SharedArrayBuffer;
  list.forEach((b, i) => {
    if (!(b instanceof ArrayBuffer) && !shared(b))
      throw new TypeError(`transfer: list[${i}] must be an ArrayBuffer or a SharedArrayBuffer (got ${describe(b)})`);
  });
  // Shared memory is never moved: posting it shares it.
  transfers.set(value, list.filter((b) => !shared(b)));
  return value;
}

const asyncDisposeSymbol = typeof Symbol.asyncDispose === 'symbol' ? Symbol.asyncDispose : Symbol.for('Symbol.asyncDispose');

const LOAD_WORKER_DEFAULTS = { print: undefined, printErr: undefined, wasm: undefined, threads: undefined };

/** Workers a pool may have (each holds a WebAssembly instance of its own). */
export const MAX_THREADS = 64;
// Changes (set* / reset calls) kept per object to replay into copies made later.
export const MAX_REPLAYED_CHANGES = 1024;

// What of load()'s options can cross into a worker: hooks become messages back, URLs become
// absolute strings (a relative one would resolve against the worker's script).
function workerOptions(opts) {
  const o = checkedOptions('loadWorker', opts, LOAD_WORKER_DEFAULTS);
  for (const name of ['print', 'printErr']) {
    if (o[name] !== undefined && typeof o[name] !== 'function')
      throw new TypeError(`loadWorker: options.${name} must be a function (got ${describe(o[name])})`);
  }
  const out = { print: o.print !== undefined, printErr: o.printErr !== undefined };
  if (o.threads !== undefined) integer('loadWorker', 'options.threads', o.threads, 1);
  if (o.threads > MAX_THREADS) throw new RangeError(`loadWorker: options.threads must be <= ${MAX_THREADS} (got ${o.threads})`);
  const w = o.wasm;
  if (w === undefined) return [out, o];
  if (w instanceof URL) out.wasm = w.href;
  else if (typeof w === 'string') out.wasm = new URL(w, globalThis.location?.href ?? undefined).href;
  else if (w instanceof WebAssembly.Module || w instanceof ArrayBuffer || ArrayBuffer.isView(w)) out.wasm = w;
  else throw new TypeError(`loadWorker: options.wasm must be a URL, bytes or a WebAssembly.Module (a Response cannot be posted to a worker; got ${describe(w)})`);
  return [out, o];
}

async function startWorker() {
  if (typeof globalThis.Worker === 'function') {
    // Written out in full: the form bundlers recognise and ship the worker file for.
    const w = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    return {
      post: (m, t) => post(w, m, t),
      onMessage: (f) => { w.onmessage = (e) => f(e.data); },
      onError: (f) => {
        w.onerror = (e) => { e.preventDefault?.(); f(new Error(`loadWorker: the worker failed: ${e.message ?? 'script error'}`)); };
        w.onmessageerror = () => f(new Error('loadWorker: a message from the worker could not be read'));
      },
      busy: () => {},
      idle: () => {},
      close: () => w.terminate(),
    };
  }
  const { Worker: NodeWorker } = await import(/* @vite-ignore */ nodeModule('worker_threads'));
  const w = new NodeWorker(new URL('./worker.js', import.meta.url));
  w.unref();  // an idle worker does not keep Node running; busy() refs it while calls are pending
  return {
    post: (m, t) => post(w, m, t),
    onMessage: (f) => w.on('message', f),
    onError: (f) => {
      w.on('error', (e) => f(e));
      w.on('exit', (code) => f(new Error(`loadWorker: the worker exited (code ${code})`)));
    },
    busy: () => w.ref(),
    idle: () => w.unref(),
    close: () => w.terminate(),
  };
}

// The hardware's threads: the default pool size (at most MAX_THREADS, like an explicit one).
async function hardwareThreads() {
  if (typeof navigator === 'object' && navigator.hardwareConcurrency > 0) return navigator.hardwareConcurrency;
  try {
    const os = await import(/* @vite-ignore */ nodeModule('os'));
    return os.availableParallelism?.() ?? os.cpus().length;
  } catch {
    return 1;
  }
}

// One worker: requests by id, their promises, and the failure that ends them all.
async function openChannel(wireOptions, hooks, decode) {
  const w = await startWorker();
  const pending = new Map();  // id -> { resolve, reject }
  let nextId = 1;
  let failure = null;
  const fail = (e) => {
    failure ??= e;
    for (const p of pending.values()) p.reject(failure);
    pending.clear();
    w.idle();
  };
  w.onError(fail);
  w.onMessage((msg) => {
    if (msg.op === 'print' || msg.op === 'printErr') return hooks[msg.op]?.(msg.text);
    const p = pending.get(msg.id);
    if (!p) return;
    pending.delete(msg.id);
    if (pending.size === 0) w.idle();
    if (msg.error) p.reject(errorFromWire(msg.error));
    else p.resolve(decode(msg.value));
  });
  const channel = {
    failed: () => failure,
    request(message, transfer = []) {
      if (failure) return Promise.reject(failure);
      const id = nextId++;
      return new Promise((resolve, reject) => {
        try {
          w.post({ ...message, id }, transfer);
        } catch (e) {
          reject(e);  // e.g. a DataCloneError: an argument that cannot be posted (a function)
          return;
        }
        pending.set(id, { resolve, reject });
        w.busy();
      });
    },
    release(target) {
      if (!failure) w.post({ op: 'release', target }, []);
    },
    close() {
      fail(new Error('loadWorker: the worker has been closed'));
      return w.close();
    },
  };
  try {
    channel.functions = (await channel.request({ op: 'init', options: wireOptions })).functions;
  } catch (e) {
    w.close();
    throw e;
  }
  return channel;
}

// A typed array argument as it is posted: a copy in a buffer of its own, transferred (one
// memcpy; Node's structured clone of a large array costs ~10x that), or the array itself
// when it lives in shared memory (posting shares it) or is a DataView.
function ownCopy(v, list) {
  if (!(v.buffer instanceof ArrayBuffer) || v instanceof DataView || v.byteLength === 0) return v;
  const own = v.slice();
  list.add(own.buffer);
  return own;
}

// A copy of call arguments kept to replay them in another worker: arrays and typed arrays
// copied (the caller may reuse or transfer them), proxies kept as they are.
function kept(v, isProxy) {
  if (v === null || typeof v !== 'object' || isProxy(v)) return v;
  if (ArrayBuffer.isView(v)) return v.slice();
  if (Array.isArray(v)) return v.map((x) => kept(x, isProxy));
  if (isPlainObject(v)) {
    const out = {};
    for (const [k, x] of Object.entries(v)) out[k] = kept(x, isProxy);
    return out;
  }
  return v;
}

/**
 * The API of `load(options)`, run in a worker. Every function returns a promise of what the
 * same function of load()'s API returns; objects owning C++ state stay in the worker.
 * `options.threads` (default: the hardware's threads) is the pool size for split.js's
 * methods; 1 is one worker. `close()` ends the workers.
 */
// long function: the pool's state (workers, object states, replay logs) lives in this one
// scope, shared by the proxies and API functions it returns; each helper inside is short.
export async function loadWorker(opts = {}) {
  const [wireOptions, hooks] = workerOptions(opts);
  const threads = hooks.threads ?? Math.min(MAX_THREADS, await hardwareThreads());
  const shared = canShare();
  const channels = [];  // promises of the pool's workers, started when first needed
  const states = new WeakMap();  // proxy -> { ids: Map(worker -> id), recipe, changes }
  const isProxy = (v) => states.has(v);
  // Per worker, id -> a WeakRef of its proxy: an object that comes back again (a method
  // returning `this`) is the same proxy, so one garbage-collected proxy cannot free an object
  // another still uses.
  const proxies = [];
  const released = typeof FinalizationRegistry === 'function'
    ? new FinalizationRegistry(({ ids }) => {
      for (const [k, id] of ids) {
        if (proxies[k]?.get(id)?.deref() === undefined) proxies[k]?.delete(id);
        channels[k]?.then((c) => c.release(id), () => {});
      }
    })
    : null;
  let closed = null;

  const channel = (k) => {
    if (closed) return Promise.reject(closed);
    channels[k] ??= openChannel(wireOptions, k === 0 ? hooks : {}, (v) => fromWire(v, k));
    return channels[k];
  };

  // Arguments for worker k: proxies become references to worker k's copies (ids: proxy -> id,
  // made beforehand); marked values add their buffers to the transfer list.
  function toWire(v, ids, list) {
    if (v === null || typeof v !== 'object') return v;
    const marked = transfers.get(v);
    if (marked) for (const b of marked) list.add(b);
    if (isProxy(v)) return { [REF]: ids.get(v) };
    if (ArrayBuffer.isView(v)) return marked || list.has(v.buffer) ? v : ownCopy(v, list);
    if (Array.isArray(v)) {
      let out = v;
      for (let i = 0; i < v.length; i++) {
        const x = toWire(v[i], ids, list);
        if (x !== v[i]) {
          if (out === v) out = v.slice();
          out[i] = x;
        }
      }
      return out;
    }
    if (isPlainObject(v)) {
      let out = v;
      for (const [key, x0] of Object.entries(v)) {
        const x = toWire(x0, ids, list);
        if (x !== x0) {
          if (out === v) out = { ...v };
          out[key] = x;
        }
      }
      return out;
    }
    return v;
  }

  // The proxies among call arguments (nested in arrays and plain objects).
  function proxiesIn(v, found = new Set()) {
    if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) return found;
    if (isProxy(v)) found.add(v);
    else if (Array.isArray(v)) for (const x of v) proxiesIn(x, found);
    else if (isPlainObject(v)) for (const x of Object.values(v)) proxiesIn(x, found);
    return found;
  }

  // One call in worker k: target is a proxy (or null: the API object).
  async function callIn(k, target, name, args, extraTransfer = []) {
    const c = await channel(k);
    const list = new Set(extraTransfer);
    const ids = new Map();
    for (const p of proxiesIn(args)) ids.set(p, await copyIn(p, k));
    const wireArgs = toWire(args, ids, list);
    const targetId = target === null ? 0 : await copyIn(target, k);
    return c.request({ op: 'call', target: targetId, name, args: wireArgs }, [...list]);
  }

  // Worker k's id of the object behind proxy p, made there by replaying its recipe first.
  async function copyIn(p, k) {
    const state = states.get(p);
    let id = state.ids.get(k);
    if (id !== undefined) return id;
    if (!state.recipe) throw new Error('loadWorker: this object cannot be copied to another worker');
    const pending = state.copies.get(k) ?? (async () => {
      const { parent, name, args } = state.recipe;
      const copy = await callIn(k, parent, name, args);
      released?.unregister(copy);  // the copy lives as long as the original, not its proxy
      const copyId = states.get(copy).ids.get(k);
      states.get(copy).recipe = null;  // the copy itself is never copied again
      for (const [method, a] of state.changes) await callIn(k, copy, method, a);
      return copyId;
    })();
    state.copies.set(k, pending);
    id = await pending;
    state.ids.set(k, id);
    return id;
  }

  function proxyOf(desc, k) {
    const id = desc[REF];
    proxies[k] ??= new Map();
    const known = proxies[k].get(id)?.deref();
    if (known) return known;
    const proxy = makeProxy(desc, k, id);
    if (typeof WeakRef === 'function') proxies[k].set(id, new WeakRef(proxy));
    return proxy;
  }

  function makeProxy(desc, k, id) {
    let disposed = false;
    const proxy = Object.create(null);
    const state = { ids: new Map([[k, id]]), copies: new Map(), recipe: null, changes: [] };
    for (const name of desc.methods) {
      const split = SPLITS[`${desc.className}.${name}`];
      proxy[name] = (...args) => callMethod(proxy, state, name, args, split);
    }
    for (const name of desc.getters) {
      if (name === 'disposed') continue;
      Object.defineProperty(proxy, name, {
        enumerable: false,
        get: () => channel(k).then((c) => c.request({ op: 'get', target: id, name })),
      });
    }
    Object.assign(proxy, fromWire(desc.fields, k));
    proxy.dispose = () => {
      disposed = true;
      const home = callIn(0, proxy, 'dispose', []);
      for (const [w, copyId] of state.ids) if (w !== 0) channels[w]?.then((c) => c.release(copyId), () => {});
      state.ids = new Map([[0, id]]);
      state.recipe = null;  // a split call now runs whole in worker 0, which says it was disposed
      return home;
    };
    Object.defineProperty(proxy, 'disposed', { get: () => disposed });
    proxy[disposeSymbol] = () => { proxy.dispose().catch(() => {}); };
    proxy[asyncDisposeSymbol] = () => proxy.dispose();
    Object.defineProperty(proxy, Symbol.toStringTag, { value: `Remote ${desc.className}` });
    states.set(proxy, state);
    released?.register(proxy, state, proxy);
    return Object.freeze(proxy);
  }

  function fromWire(v, k) {
    if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v) || v instanceof ArrayBuffer) return v;
    if (Array.isArray(v)) return v.map((x) => fromWire(x, k));
    if (Object.hasOwn(v, REF)) return proxyOf(v, k);
    const out = {};
    for (const [key, x] of Object.entries(v)) out[key] = fromWire(x, k);
    return out;
  }

  // The value of a call in worker 0; a proxy it returns remembers the call, to be copied later.
  async function made(parent, name, args) {
    const recipe = threads > 1 ? { parent, name, args: kept(args, isProxy) } : null;
    const value = await callIn(0, parent, name, args);
    if (recipe) markMade(value, recipe);
    return value;
  }
  function markMade(v, recipe) {
    if (isProxy(v)) states.get(v).recipe = recipe;
    // Several objects in one result (rare) cannot be told apart by a replay: not copied.
    else if (Array.isArray(v) || isPlainObject(v)) for (const x of Object.values(v)) if (isProxy(x)) states.get(x).recipe = null;
  }

  // A split call (split.js) on target (a proxy, or null: the API object), or null if the call
  // does not split.
  async function splitCall(split, target, name, args) {
    const plan = split && threads > 1 && proxiesIn(args).size === 0 ? split(args, target, threads, shared) : null;
    if (!plan) return null;
    // Every part settles before the staged inputs are given back (a failed part must not free
    // what the others still read).
    const settled = await Promise.allSettled(plan.parts.map((part, k) => callIn(k, target, plan.method ?? name, part.args, part.transfer)));
    plan.release?.();
    const failed = settled.find((r) => r.status === 'rejected');
    if (!failed) return { value: plan.join(settled.map((r) => r.value)) };
    if (closed) throw failed.reason;
    // The whole call in one worker: the error names the argument as load()'s would.
    return { value: await made(target, name, args) };
  }

  // A change is kept for the copies still to be made: none once every worker holds one, and at
  // most MAX_REPLAYED_CHANGES (an object changed every frame would otherwise grow without
  // bound); past that the object stays in the workers it is in and its split calls run whole.
  function recordChange(state, name, args) {
    if (!state.recipe || state.ids.size >= threads) {
      state.changes.length = 0;
      return;
    }
    state.changes.push([name, kept(args, isProxy)]);
    if (state.changes.length > MAX_REPLAYED_CHANGES) {
      state.recipe = null;
      state.changes.length = 0;
    }
  }

  async function callMethod(proxy, state, name, args, split) {
    const done = await splitCall(split, proxy, name, args);
    if (done) return done.value;
    if (changesObject(name) && threads > 1) {
      const value = await callIn(0, proxy, name, args);
      recordChange(state, name, args);
      await Promise.all([...state.ids.keys()].filter((k) => k !== 0).map((k) => callIn(k, proxy, name, args)));
      return value;
    }
    return made(proxy, name, args);
  }

  const home = await channel(0);
  const api = {};
  for (const name of home.functions) {
    const split = API_SPLITS[name];
    api[name] = split
      ? async (...args) => (await splitCall(split, null, name, args))?.value ?? made(null, name, args)
      : (...args) => made(null, name, args);
  }
  api.close = () => {
    closed ??= new Error('loadWorker: the worker has been closed');
    return Promise.all(channels.map((c) => c.then((ch) => ch.close(), () => {}))).then(() => {});
  };
  return Object.freeze(api);
}
