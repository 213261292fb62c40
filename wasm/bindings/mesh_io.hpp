// SPDX-License-Identifier: MIT
// wasm/bindings/mesh_io.hpp: meshes across the JS boundary, for every topic that takes or
// returns one (surface, deform, ffd, shape3d).
//
// In: positions as a Float64Array of 3n numbers and triangles as a Uint32Array of 3m indices
// (wasm/js/meshdata.js checks the types and lengths and converts); the core's makeMesh()
// checks the values. Out: a plain JS object { positions: Float64Array, triangles:
// Uint32Array }, both fresh copies. Call meshIn inside guard(): it throws InvalidArgument.
#pragma once

#include <inbetween/mesh.hpp>

#include <cstdint>
#include <vector>

#include "common.hpp"

namespace inbetween::wasm {

inline Mesh meshIn(const val& positions, const val& triangles, const char* fn) {
    std::vector<double> p;
    copyIn(positions, p);
    std::vector<std::uint32_t> t(lengthOf(triangles));
    if (!t.empty())
        val(emscripten::typed_memory_view(t.size(), t.data())).call<void>("set", triangles);
    std::vector<glm::dvec3> pos(p.size() / 3);
    for (std::size_t i = 0; i < pos.size(); ++i) pos[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
    std::vector<Triangle> tri(t.size() / 3);
    for (std::size_t i = 0; i < tri.size(); ++i) tri[i] = {t[3 * i], t[3 * i + 1], t[3 * i + 2]};
    return makeMesh(std::move(pos), std::move(tri), fn);
}

inline val positionsOut(const std::vector<glm::dvec3>& positions) {
    return copyOut(reinterpret_cast<const double*>(positions.data()), 3 * positions.size());
}

inline val trianglesOut(const std::vector<Triangle>& triangles) {
    static_assert(sizeof(Triangle) == 3 * sizeof(std::uint32_t), "Triangle is three packed indices");
    return val(emscripten::typed_memory_view(3 * triangles.size(),
                                             reinterpret_cast<const std::uint32_t*>(triangles.data())))
        .call<val>("slice");
}

inline val meshOut(const Mesh& mesh) {
    val o = val::object();
    o.set("positions", positionsOut(mesh.positions));
    o.set("triangles", trianglesOut(mesh.triangles));
    return o;
}

}  // namespace inbetween::wasm
