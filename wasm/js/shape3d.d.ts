// shape3d: STUB, being written.

/** The shape3d part of the API object. */
export interface Shape3dApi {}
