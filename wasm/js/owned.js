// SPDX-License-Identifier: MIT
// Lifetime of JS objects that own C++ state (curves, tables, ...).
//
// dispose() frees the C++ object at once (and is harmless twice); [Symbol.dispose] makes
// `using curve = ib.catmullRom(...)` work. A FinalizationRegistry is the net: a wrapper that
// is garbage collected without dispose() frees its C++ object then (at some later time).

// Symbol.dispose where the engine has it, else the registered symbol that TypeScript's
// `using` downlevelling also falls back to. The global Symbol is not patched.
export const disposeSymbol = typeof Symbol.dispose === 'symbol' ? Symbol.dispose : Symbol.for('Symbol.dispose');

// Held value: the Embind handle (kept alive by the registry until its wrapper is collected).
const registry = typeof FinalizationRegistry === 'function'
  ? new FinalizationRegistry((handle) => handle.delete())
  : null;

const handles = new WeakMap();  // wrapper -> Embind handle, removed on dispose

export class Owned {
  constructor(handle) {
    handles.set(this, handle);
    registry?.register(this, handle, this);
  }

  /** Frees the C++ object now. Calling it again does nothing. */
  dispose() {
    const handle = handles.get(this);
    if (handle === undefined) return;
    handles.delete(this);
    registry?.unregister(this);
    handle.delete();
  }

  /** Whether dispose() has been called. */
  get disposed() {
    return !handles.has(this);
  }

  [disposeSymbol]() {
    this.dispose();
  }
}

/** The live Embind handle of `owner`, or an Error naming the call if it was disposed. */
export function handleOf(owner, fn) {
  const handle = handles.get(owner);
  if (handle === undefined)
    throw new Error(`${fn}: this ${owner.constructor.name} has been disposed`);
  return handle;
}
