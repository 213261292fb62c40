// morph (inbetween/morph.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in morphBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const morphBindings = { functions: [], classes: [] };

export function morphApi(m) {
  return {};
}
