// surface (inbetween/surface.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in surfaceBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const surfaceBindings = { functions: [], classes: [] };

export function surfaceApi(m) {
  return {};
}
