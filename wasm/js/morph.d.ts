// morph: STUB, being written.

/** The morph part of the API object. */
export interface MorphApi {}
