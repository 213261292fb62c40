// SPDX-License-Identifier: MIT
// What loadWorker's two sides (remote.js in the caller, worker.js in the worker) agree on: how
// a C++-owning object held in the worker travels (a reference by id), which buffers a message
// transfers, and how an error crosses as the same RangeError / TypeError with the same message.

/**
 * A Node built-in's specifier, computed: bundlers for the browser leave a computed import()
 * alone (a literal 'node:...' would fail to resolve there); it only runs under Node.
 */
export const nodeModule = (name) => `node:${name}`;

/** Key of a reference to an object held in the worker: { [REF]: id }. */
export const REF = '__inbetweenRef';

const ERRORS = { Error, RangeError, TypeError, SyntaxError, ReferenceError, EvalError, URIError };

export const errorToWire = (e) => (e instanceof Error
  ? { name: e.name, message: e.message }
  : { name: 'Error', message: String(e) });

export function errorFromWire({ name, message }) {
  const Type = Object.hasOwn(ERRORS, name) ? ERRORS[name] : Error;
  return new Type(message);
}

export const isPlainObject = (v) => {
  if (v === null || typeof v !== 'object') return false;
  const proto = Object.getPrototypeOf(v);
  return proto === Object.prototype || proto === null;
};

const isTransferableBuffer = (b) => b instanceof ArrayBuffer && b.byteLength > 0;

/**
 * A result's typed arrays, prepared to travel: one that spans its own ArrayBuffer is
 * transferred (no copy); one that is a window into a larger buffer (the WASM memory, say) is
 * copied first, or the structured clone would copy the whole buffer behind it.
 */
export function transferablesOf(value, list = new Set()) {
  if (value === null || typeof value !== 'object') return value;
  if (ArrayBuffer.isView(value)) {
    if (!isTransferableBuffer(value.buffer)) return value;
    const whole = value.byteOffset === 0 && value.byteLength === value.buffer.byteLength;
    const own = whole ? value : value.slice();
    list.add(own.buffer);
    return own;
  }
  if (Array.isArray(value)) {
    let out = value;
    for (let i = 0; i < value.length; i++) {
      const v = transferablesOf(value[i], list);
      if (v !== value[i]) {
        if (out === value) out = value.slice();
        out[i] = v;
      }
    }
    return out;
  }
  if (isPlainObject(value)) {
    let out = value;
    for (const [k, v0] of Object.entries(value)) {
      const v = transferablesOf(v0, list);
      if (v !== v0) {
        if (out === value) out = { ...value };
        out[k] = v;
      }
    }
    return out;
  }
  return value;
}

/**
 * `value` with each typed array replaced by a copy: what a held object's fields travel as (the
 * object keeps its own arrays; the copies can then be transferred).
 */
export function arraysCopied(value) {
  if (value === null || typeof value !== 'object') return value;
  if (ArrayBuffer.isView(value)) return value instanceof DataView ? value : value.slice();
  if (Array.isArray(value)) return value.map(arraysCopied);
  if (isPlainObject(value)) {
    const out = {};
    for (const [k, v] of Object.entries(value)) out[k] = arraysCopied(v);
    return out;
  }
  return value;
}

/**
 * postMessage with a transfer list; a buffer that cannot be transferred (the WASM memory's is
 * not detachable) makes it fall back to a copy.
 */
export function post(port, message, transfer) {
  if (transfer.length === 0) return port.postMessage(message);
  try {
    port.postMessage(message, transfer);
  } catch (e) {
    if (e?.name !== 'DataCloneError') throw e;
    port.postMessage(message);
  }
}
