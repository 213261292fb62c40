// surface: STUB, being written.

/** The surface part of the API object. */
export interface SurfaceApi {}
