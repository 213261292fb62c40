// shape3d (inbetween/shape3d.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in shape3dBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const shape3dBindings = { functions: [], classes: [] };

export function shape3dApi(m) {
  return {};
}
