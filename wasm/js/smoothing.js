// smoothing (inbetween/smoothing.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in smoothingBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const smoothingBindings = { functions: [], classes: [] };

export function smoothingApi(m) {
  return {};
}
