// SPDX-License-Identifier: MIT
// wasm/bindings/mesh_state.hpp: what a JS Mesh (wasm/js/mesh.js) holds on the C++ side: the
// checked mesh plus the structures built from it on first use and then kept (topology for
// topology(), the SurfaceMesh with its grid for surfacePath / downhillPath / closestPoint), so
// a 1M-triangle terrain is indexed once, not once per path. Shared by mesh.cpp and surface.cpp.
#pragma once

#include <inbetween/mesh.hpp>
#include <inbetween/surface.hpp>

#include <memory>

#include "common.hpp"

namespace inbetween::wasm {

struct MeshState {
    explicit MeshState(Mesh m) : mesh(std::make_shared<Mesh>(std::move(m))) {}
    std::shared_ptr<const Mesh> mesh;
    mutable std::shared_ptr<const MeshTopology> topology;
    mutable std::shared_ptr<const SurfaceMesh> surface;

    const MeshTopology& topo() const {
        if (!topology) topology = surface ? std::shared_ptr<const MeshTopology>(surface, &surface->topology())
                                          : std::make_shared<const MeshTopology>(*mesh);
        return *topology;
    }
    const SurfaceMesh& surf(const char* fn) const {
        if (!surface) surface = std::make_shared<const SurfaceMesh>(*mesh, fn);
        return *surface;
    }
};

using JsMesh = Owned<MeshState>;

}  // namespace inbetween::wasm
