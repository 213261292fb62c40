// shapes (inbetween/shapes.hpp): STUB, being written.
// Every Embind function and class this module calls is listed in shapesBindings, so index.js
// can reset the C stack after a failed call (see restoreStackOnThrow there).
export const shapesBindings = { functions: [], classes: [] };

export function shapesApi(m) {
  return {};
}
