// tests/fuzz/mesh_input.hpp: meshes from fuzz input: raw positions and index triples (out of
// range, repeated, degenerate and non-manifold faces included), or a generator's mesh with
// moved vertices and extra faces.
#pragma once

#include <vector>

#include "fuzz.hpp"
#include "inbetween/mesh.hpp"

namespace fuzz {

// A generator's mesh (terrain, plane grid, cube, sphere, torus, cylinder) with fuzzed
// sizes and counts.
inbetween::Mesh generatedMesh(Input& in);
// A mesh that may or may not pass makeMesh's checks.
inbetween::Mesh anyMesh(Input& in);

}  // namespace fuzz
