// deform: STUB, being written.

/** The deform part of the API object. */
export interface DeformApi {}
