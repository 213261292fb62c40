// ffd (inbetween/ffd.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in ffdBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const ffdBindings = { functions: [], classes: [] };

export function ffdApi(m) {
  return {};
}
