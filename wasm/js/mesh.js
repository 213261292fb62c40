// mesh (inbetween/mesh.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in meshBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const meshBindings = { functions: [], classes: [] };

export function meshApi(m) {
  return {};
}
