// SPDX-License-Identifier: MIT
// The worker behind loadWorker() (remote.js): a module Worker in browsers, a worker_thread in
// Node. It load()s the package and runs what the caller asks, by name, on the API object or on
// an object it holds. Nothing here knows a topic: every function of the API object and every
// method of the objects it returns is reachable the same way.
//
// Messages in:  { id, op: 'init', options } | { id, op: 'call', target, name, args }
//               | { id, op: 'get', target, name } | { op: 'release', target }
// Messages out: { id, value } | { id, error: { name, message } } | { op: 'print' | 'printErr', text }
// target 0 is the API object; any other is an object this worker holds (see hold()).
import { load } from './index.js';
import { REF, arraysCopied, errorToWire, isPlainObject, nodeModule, post, transferablesOf } from './wire.js';

// The browser's worker scope, or Node's parentPort (set below; no top-level await, which
// bundlers' classic-worker output cannot hold).
const inBrowser = typeof WorkerGlobalScope === 'function' && globalThis instanceof WorkerGlobalScope;
let port = inBrowser ? globalThis : null;

const held = new Map();  // id -> object (its C++ state lives in this worker's WASM heap)
const idOf = new WeakMap();  // object -> its id: an object returned again (a method's `this`) keeps it
let nextId = 1;
let api;

// The methods and getters of a class, up its prototype chain (Object.prototype excluded).
const shapes = new WeakMap();
function shapeOf(proto) {
  let shape = shapes.get(proto);
  if (shape) return shape;
  const methods = new Set(), getters = new Set();
  for (let p = proto; p && p !== Object.prototype; p = Object.getPrototypeOf(p)) {
    for (const [name, d] of Object.entries(Object.getOwnPropertyDescriptors(p))) {
      if (name === 'constructor' || methods.has(name) || getters.has(name)) continue;
      if (typeof d.value === 'function') methods.add(name);
      else if (d.get) getters.add(name);
    }
  }
  shape = { methods: [...methods], getters: [...getters] };
  shapes.set(proto, shape);
  return shape;
}

// An object the caller cannot receive by copy (it owns C++ state, or has methods): kept here,
// described to the caller by id, class name, methods, getters and a copy of its own fields.
function hold(obj) {
  let id = idOf.get(obj);
  if (id === undefined) {
    id = nextId++;
    held.set(id, obj);
    idOf.set(obj, id);
  }
  const fields = {};
  for (const [k, v] of Object.entries(obj)) if (typeof v !== 'function') fields[k] = arraysCopied(encode(v));
  return { [REF]: id, className: obj.constructor?.name ?? 'Object', ...shapeOf(Object.getPrototypeOf(obj)), fields };
}

// A result -> what travels: plain data as is, anything else held here and sent as a reference.
function encode(v) {
  if (v === null || typeof v !== 'object') return v;
  if (ArrayBuffer.isView(v) || v instanceof ArrayBuffer) return v;
  if (Array.isArray(v)) return v.map(encode);
  if (isPlainObject(v)) {
    const out = {};
    for (const [k, x] of Object.entries(v)) out[k] = encode(x);
    return out;
  }
  return hold(v);
}

// Arguments from the caller: references back to the objects held here.
function decode(v) {
  if (v === null || typeof v !== 'object' || ArrayBuffer.isView(v)) return v;
  if (Array.isArray(v)) return v.map(decode);
  if (isPlainObject(v)) {
    if (Object.hasOwn(v, REF)) return targetOf(v[REF]);
    const out = {};
    for (const [k, x] of Object.entries(v)) out[k] = decode(x);
    return out;
  }
  return v;
}

function targetOf(id) {
  if (id === 0) return api;
  const obj = held.get(id);
  if (obj === undefined) throw new Error('loadWorker: the object was released (its remote proxy was garbage collected)');
  return obj;
}

async function handle(msg) {
  switch (msg.op) {
    case 'init': {
      // print / printErr arrive as flags: the hooks stay with the caller, the text goes there.
      const { print, printErr, ...options } = msg.options;
      if (print) options.print = (text) => port.postMessage({ op: 'print', text });
      if (printErr) options.printErr = (text) => port.postMessage({ op: 'printErr', text });
      // One thread per worker: a pool of loadWorker's splits calls over workers instead.
      api = await load({ ...options, threads: 1 });
      return { functions: Object.keys(api).filter((k) => typeof api[k] === 'function') };
    }
    case 'call': {
      const target = targetOf(msg.target);
      const f = target[msg.name];
      if (typeof f !== 'function') throw new TypeError(`loadWorker: ${msg.name} is not a function`);
      return encode(await f.apply(target, decode(msg.args)));
    }
    case 'get':
      return encode(targetOf(msg.target)[msg.name]);
    default:
      throw new Error(`loadWorker: unknown message '${msg.op}'`);
  }
}

function onMessage(msg) {
  if (msg.op === 'release') {
    const obj = held.get(msg.target);
    held.delete(msg.target);
    if (obj !== undefined) idOf.delete(obj);
    if (typeof obj?.dispose === 'function') obj.dispose();
    return;
  }
  handle(msg).then((value) => {
    const transfer = new Set();
    const ready = transferablesOf(value, transfer);
    post(port, { id: msg.id, value: ready }, [...transfer]);
  }, (e) => port.postMessage({ id: msg.id, error: errorToWire(e) }));
}

if (inBrowser) {
  globalThis.onmessage = (e) => onMessage(e.data);
} else {
  // Messages posted before the listener is attached wait in the port's queue.
  import(/* @vite-ignore */ nodeModule('worker_threads')).then(({ parentPort }) => {
    port = parentPort;
    port.on('message', onMessage);
  });
}
