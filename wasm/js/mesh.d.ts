// mesh: STUB, being written.

/** The mesh part of the API object. */
export interface MeshApi {}
