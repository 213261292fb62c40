// smoothing: STUB, being written.

/** The smoothing part of the API object. */
export interface SmoothingApi {}
