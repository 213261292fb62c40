// ffd: STUB, being written.

/** The ffd part of the API object. */
export interface FfdApi {}
