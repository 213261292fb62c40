// fuzz_mesh: makeMesh / checkMesh on raw positions and indices (out of range, repeated,
// degenerate and non-manifold faces), the generators with any sizes and counts, normals,
// areas, bounds and MeshTopology.
// Checks on a normal return: normals unit or zero, areas finite and >= 0, bounds hold every
// position; the topology's counts agree with an edge count done here (V - E + F over the
// used vertices, boundary and non-manifold edges), neighbours share the edge they are
// across, vertex rings are sorted and unique.
#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "mesh_input.hpp"

using namespace inbetween;
using glm::dvec3;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        Mesh raw = fuzz::anyMesh(in);
        const Mesh m = makeMesh(raw.positions, raw.triangles, "fuzz");
        checkMesh(m);

        for (const dvec3& n : faceNormals(m)) {
            const double l = glm::length(n);
            FUZZ_CHECK(l == 0.0 || std::fabs(l - 1.0) <= 1e-9);
        }
        for (const dvec3& n : vertexNormals(m)) {
            const double l = glm::length(n);
            FUZZ_CHECK(l == 0.0 || std::fabs(l - 1.0) <= 1e-9);
        }
        for (std::size_t t = 0; t < m.triangles.size(); ++t) {
            const double a = triangleArea(m, t);
            FUZZ_CHECK(std::isfinite(a) && a >= 0.0);
        }
        const auto box = bounds(m);
        for (const dvec3& p : m.positions)
            FUZZ_CHECK(glm::all(glm::lessThanEqual(box[0], p)) && glm::all(glm::lessThanEqual(p, box[1])));

        const MeshTopology topo(m);
        FUZZ_CHECK(topo.vertexCount() == m.positions.size());
        FUZZ_CHECK(topo.triangleCount() == m.triangles.size());
        // Edges counted here: undirected edge -> faces using it.
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> faces;
        std::vector<char> used(m.positions.size(), 0);
        for (const Triangle& t : m.triangles)
            for (int e = 0; e < 3; ++e) {
                const std::uint32_t a = t[e], b = t[(e + 1) % 3];
                ++faces[{std::min(a, b), std::max(a, b)}];
                used[a] = 1;
            }
        std::size_t boundary = 0, nonManifold = 0;
        for (const auto& f : faces) boundary += f.second == 1, nonManifold += f.second > 2;
        FUZZ_CHECK(topo.edgeCount() == faces.size());
        FUZZ_CHECK(topo.boundaryEdgeCount() == boundary);
        FUZZ_CHECK(topo.nonManifoldEdgeCount() == nonManifold);
        FUZZ_CHECK(topo.isClosed() == (boundary == 0 && nonManifold == 0));
        const long usedCount = std::count(used.begin(), used.end(), 1);
        FUZZ_CHECK(topo.eulerCharacteristic() ==
                   usedCount - static_cast<long>(faces.size()) + static_cast<long>(m.triangles.size()));
        FUZZ_CHECK(topo.componentCount() >= 1 &&
                   static_cast<std::size_t>(topo.componentCount()) <= m.triangles.size());
        if (topo.isManifold()) FUZZ_CHECK(nonManifold == 0);

        for (std::size_t t = 0; t < m.triangles.size(); ++t)
            for (int e = 0; e < 3; ++e) {
                const std::int64_t n = topo.neighbour(t, e);
                if (n < 0) continue;
                FUZZ_CHECK(static_cast<std::size_t>(n) < m.triangles.size() && static_cast<std::size_t>(n) != t);
                const std::uint32_t a = m.triangles[t][e], b = m.triangles[t][(e + 1) % 3];
                const Triangle& o = m.triangles[static_cast<std::size_t>(n)];
                const auto has = [&](std::uint32_t v) { return o[0] == v || o[1] == v || o[2] == v; };
                FUZZ_CHECK(has(a) && has(b));
            }
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            const auto& ring = topo.vertexNeighbours(v);
            FUZZ_CHECK(std::adjacent_find(ring.begin(), ring.end(), std::greater_equal<>()) == ring.end());
            const auto& tris = topo.vertexTriangles(v);
            FUZZ_CHECK(std::adjacent_find(tris.begin(), tris.end(), std::greater_equal<>()) == tris.end());
            for (std::uint32_t t : tris) FUZZ_CHECK(t < m.triangles.size());
        }
    });
}
