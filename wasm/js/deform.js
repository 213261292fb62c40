// deform (inbetween/deform.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in deformBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const deformBindings = { functions: [], classes: [] };

export function deformApi(m) {
  return {};
}
