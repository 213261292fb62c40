// shapes: STUB, being written.

/** The shapes part of the API object. */
export interface ShapesApi {}
