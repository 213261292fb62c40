// SPDX-License-Identifier: MIT
// The shared triangle mesh: checks, normals, topology and generators. Expected values come
// from topology (Euler characteristic V - E + F = 2 - 2g for closed orientable surfaces: 2
// for cube, sphere and capped cylinder, 0 for the torus and the open cylinder tube), from
// closed forms (vertex / triangle / edge counts of each generator, areas of the flat faces,
// boundary edge count 2 (nx + nz) of a grid) and from properties (the area-weighted normals
// of a closed surface sum to zero, the divergence theorem; outward on convex shapes).
#include "helpers.hpp"

#include "inbetween/mesh.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <vector>

using namespace inbetween;
using th::dvec3;
using th::has;

namespace {

dvec3 centroid(const Mesh& m) {
    dvec3 c(0.0);
    for (auto& p : m.positions) c += p;
    return c / double(m.positions.size());
}

// Sum of area-weighted face normals (zero for any closed surface) and the total area.
dvec3 normalSum(const Mesh& m, double& area) {
    dvec3 s(0.0);
    area = 0.0;
    const auto n = faceNormals(m);
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const double a = triangleArea(m, i);
        s += a * n[i];
        area += a;
    }
    return s;
}

// Every face normal points away from the centroid (convex shapes around their centre).
void checkOutward(const Mesh& m) {
    const dvec3 c = centroid(m);
    const auto n = faceNormals(m);
    int bad = 0;
    for (std::size_t i = 0; i < m.triangles.size(); ++i) {
        const auto& t = m.triangles[i];
        const dvec3 fc = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
        if (!(glm::dot(n[i], fc - c) > 0.0)) ++bad;
    }
    CHECK(bad == 0);
}

// neighbour() is symmetric and the two faces really share that edge (reversed).
void checkNeighbours(const Mesh& m, const MeshTopology& t) {
    int bad = 0;
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int e = 0; e < 3; ++e) {
            const auto nb = t.neighbour(i, e);
            if (nb < 0) continue;
            const auto& a = m.triangles[i];
            const auto& b = m.triangles[static_cast<std::size_t>(nb)];
            bool back = false, shares = false;
            for (int f = 0; f < 3; ++f) {
                if (t.neighbour(static_cast<std::size_t>(nb), f) == static_cast<std::int64_t>(i)) back = true;
                if (b[f] == a[(e + 1) % 3] && b[(f + 1) % 3] == a[e]) shares = true;
            }
            if (!back || !shares) ++bad;
        }
    CHECK(bad == 0);
}

void checkClosedSurface(const Mesh& m, int euler) {
    const MeshTopology t(m);
    CHECK(t.isClosed());
    CHECK(t.isManifold());
    CHECK(t.boundaryEdgeCount() == 0);
    CHECK(t.nonManifoldEdgeCount() == 0);
    CHECK(t.eulerCharacteristic() == euler);
    CHECK(t.componentCount() == 1);
    CHECK(2 * t.edgeCount() == 3 * m.triangles.size());  // closed: each edge has two faces
    checkNeighbours(m, t);
    double area = 0.0;
    const dvec3 s = normalSum(m, area);
    CHECK(th::norm(s) <= 1e-12 * area);
    // vertex normals are unit
    for (auto& n : vertexNormals(m)) REQUIRE(std::fabs(th::norm(n) - 1.0) < 1e-12);
}

}  // namespace

TEST_CASE("closed generators have the topology of their shape", "[mesh]") {
    SECTION("cube") {
        for (int n : {1, 3}) {
            const Mesh m = cube(2.0, n);
            CHECK(m.positions.size() == std::size_t(6 * n * n + 2));  // (n+1)^3 - (n-1)^3
            CHECK(m.triangles.size() == std::size_t(12 * n * n));
            checkClosedSurface(m, 2);
            checkOutward(m);
            double area = 0.0;
            normalSum(m, area);
            CHECK(area == Approx(6 * 4.0).epsilon(1e-12));
            const auto b = bounds(m);
            CHECK_VEC_NEAR(b[0], dvec3(-1.0), 1e-15);
            CHECK_VEC_NEAR(b[1], dvec3(1.0), 1e-15);
        }
    }
    SECTION("uv sphere") {
        const Mesh m = uvSphere(2.0, 12, 7);
        CHECK(m.positions.size() == std::size_t(12 * 6 + 2));
        CHECK(m.triangles.size() == std::size_t(2 * 12 * 6));
        checkClosedSurface(m, 2);
        checkOutward(m);
        for (auto& p : m.positions) CHECK(th::norm(p) == Approx(2.0).epsilon(1e-14));
        // vertex normals of a sphere: nearly radial (exactly at the poles by symmetry)
        const auto vn = vertexNormals(m);
        for (std::size_t i = 0; i < m.positions.size(); ++i) CHECK(glm::dot(vn[i], m.positions[i] / 2.0) > 0.98);
        CHECK_VEC_NEAR(vn[0], dvec3(0, 1, 0), 1e-12);
        const Mesh coarse = uvSphere(1.0, 3, 2);  // the smallest: two triangular pyramids
        checkClosedSurface(coarse, 2);
    }
    SECTION("capped cylinder") {
        const Mesh m = cylinder(0.5, 2.0, 10, 3, true);
        CHECK(m.positions.size() == std::size_t(10 * 4 + 2));
        checkClosedSurface(m, 2);
        checkOutward(m);
    }
    SECTION("torus") {
        const Mesh m = torus(1.0, 0.25, 16, 8);
        CHECK(m.positions.size() == std::size_t(16 * 8));
        checkClosedSurface(m, 0);
        // outward: away from the tube centre circle
        const auto n = faceNormals(m);
        int bad = 0;
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const auto& t = m.triangles[i];
            const dvec3 fc = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
            const double r = std::hypot(fc.x, fc.z);
            const dvec3 core(fc.x / r, 0.0, fc.z / r);
            if (!(glm::dot(n[i], fc - core) > 0.0)) ++bad;
        }
        CHECK(bad == 0);
    }
}

TEST_CASE("open meshes: plane grid, terrain, open cylinder", "[mesh]") {
    SECTION("plane grid") {
        const Mesh m = planeGrid(3.0, 2.0, 4, 5);
        CHECK(m.positions.size() == std::size_t(5 * 6));
        CHECK(m.triangles.size() == std::size_t(2 * 4 * 5));
        const MeshTopology t(m);
        CHECK(t.boundaryEdgeCount() == std::size_t(2 * (4 + 5)));
        CHECK_FALSE(t.isClosed());
        CHECK(t.isManifold());
        CHECK(t.eulerCharacteristic() == 1);  // a disc
        checkNeighbours(m, t);
        for (auto& n : faceNormals(m)) CHECK_VEC_NEAR(n, dvec3(0, 1, 0), 1e-15);
        double area = 0.0;
        const dvec3 s = normalSum(m, area);
        CHECK(area == Approx(6.0).epsilon(1e-12));
        CHECK_VEC_NEAR(s, dvec3(0, 6.0, 0), 1e-12);
        // vertex rings: an interior vertex of this diagonal pattern has 6 neighbours, corners 2 or 3
        CHECK(t.vertexNeighbours(1 * 5 + 1).size() == 6);
        CHECK(t.vertexNeighbours(0).size() == 2);
        CHECK(t.vertexTriangles(1 * 5 + 1).size() == 6);
        const auto& nb = t.vertexNeighbours(7);
        CHECK(std::is_sorted(nb.begin(), nb.end()));
        CHECK(std::set<std::uint32_t>(nb.begin(), nb.end()).size() == nb.size());
    }
    SECTION("terrain") {
        TerrainOptions o;
        o.size = 8.0;
        o.resolution = 16;
        o.seed = 7;
        const Mesh m = terrain(o);
        CHECK(m.positions.size() == std::size_t(17 * 17));
        CHECK(m.triangles.size() == std::size_t(2 * 16 * 16));
        for (auto& p : m.positions) {
            REQUIRE(p.y == terrainHeight(o, p.x, p.z));
            CHECK(std::fabs(p.y) <= 0.5 * o.height);
        }
        CHECK(m.positions.front().x == -4.0);
        CHECK(m.positions.back().z == 4.0);
        const MeshTopology t(m);
        CHECK(t.boundaryEdgeCount() == std::size_t(4 * 16));
        CHECK(t.eulerCharacteristic() == 1);
        CHECK(t.isManifold());
        for (auto& n : faceNormals(m)) CHECK(n.y > 0.0);  // a height field faces up
        // deterministic per seed, different between seeds, not flat
        const Mesh again = terrain(o);
        CHECK(again.positions == m.positions);
        o.seed = 8;
        const Mesh other = terrain(o);
        double diff = 0.0, lo = 1e9, hi = -1e9;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            diff = std::max(diff, std::fabs(other.positions[i].y - m.positions[i].y));
            lo = std::min(lo, m.positions[i].y);
            hi = std::max(hi, m.positions[i].y);
        }
        CHECK(diff > 0.1);
        CHECK(hi - lo > 0.2);
        // smooth: a tiny step changes the height by about slope * step
        const double h0 = terrainHeight(o, 0.3, 0.4), h1 = terrainHeight(o, 0.3 + 1e-7, 0.4);
        CHECK(std::fabs(h1 - h0) < 1e-5);
    }
    SECTION("open cylinder tube") {
        const Mesh m = cylinder(1.0, 1.0, 8, 2, false);
        const MeshTopology t(m);
        CHECK(t.eulerCharacteristic() == 0);
        CHECK(t.boundaryEdgeCount() == 16);
        CHECK(t.isManifold());
    }
}

TEST_CASE("topology flags: non-manifold, inconsistent orientation, bow-tie, components", "[mesh]") {
    const std::vector<dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}};
    SECTION("three faces on one edge") {
        const Mesh m = makeMesh(p, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
        const MeshTopology t(m);
        CHECK(t.nonManifoldEdgeCount() == 1);
        CHECK_FALSE(t.isManifold());
        CHECK_FALSE(t.isClosed());
        CHECK(t.neighbour(0, 0) == -1);
        CHECK(t.componentCount() == 1);
    }
    SECTION("two faces running an edge the same way") {
        const Mesh m = makeMesh(p, {{0, 1, 2}, {0, 1, 3}});
        const MeshTopology t(m);
        CHECK(t.neighbour(0, 0) == 1);
        CHECK_FALSE(t.isManifold());
    }
    SECTION("bow-tie vertex and two components") {
        const std::vector<dvec3> q{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
        const Mesh m = makeMesh(q, {{0, 1, 2}, {0, 3, 4}});
        const MeshTopology t(m);
        CHECK(t.nonManifoldEdgeCount() == 0);
        CHECK_FALSE(t.isManifold());
        CHECK(t.componentCount() == 2);
        CHECK(t.eulerCharacteristic() == 5 - 6 + 2);
    }
    SECTION("unused vertices do not count") {
        std::vector<dvec3> q = p;
        q.push_back({5, 5, 5});
        const Mesh m = makeMesh(q, {{0, 1, 2}});
        const MeshTopology t(m);
        CHECK(t.eulerCharacteristic() == 1);
        CHECK(t.vertexTriangles(5).empty());
        CHECK(t.vertexCount() == 6);
    }
    SECTION("zero-area face: normal zero, still in the topology") {
        const Mesh m = makeMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}});
        CHECK(faceNormals(m)[0] == dvec3(0.0));
        CHECK(vertexNormals(m)[1] == dvec3(0.0));
        CHECK(triangleArea(m, 0) == 0.0);
        CHECK(MeshTopology(m).edgeCount() == 3);
    }
}

TEST_CASE("bad meshes and generator arguments throw with messages", "[mesh]") {
    const std::vector<dvec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(makeMesh(p, {}), has("mesh: triangles must hold at least one triangle"));
    CHECK_THROWS_WITH(makeMesh(p, {{0, 1, 2}, {0, 1, 7}}, "surfacePath"),
                      has("surfacePath: triangles[1] has index 7 (only 3 positions)"));
    CHECK_THROWS_WITH(makeMesh(p, {{0, 2, 2}}), has("triangles[0] must use three distinct vertices"));
    CHECK_THROWS_WITH(makeMesh({{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, {{0, 1, 2}}),
                      has("mesh: positions[1] has a NaN or infinite coordinate"));
    CHECK_THROWS_AS(makeMesh(p, {}), InvalidArgument);
    Mesh raw{p, {{0, 1, 3}}};
    CHECK_THROWS_WITH(checkMesh(raw, "deform"), has("deform: triangles[0] has index 3"));
    CHECK_THROWS_WITH(MeshTopology(raw), has("MeshTopology: triangles[0] has index 3"));
    const Mesh ok = makeMesh(p, {{0, 1, 2}});
    CHECK_THROWS_WITH(triangleArea(ok, 1), has("triangleArea: triangle must be < 1 (got 1)"));
    CHECK_THROWS_WITH(MeshTopology(ok).neighbour(0, 3), has("edge must be 0, 1 or 2"));

    TerrainOptions o;
    o.resolution = 0;
    CHECK_THROWS_WITH(terrain(o), has("terrain: resolution must be an integer in 1..2048 (got 0)"));
    o = {};
    o.size = -1;
    CHECK_THROWS_WITH(terrain(o), has("terrain: size must be a finite number > 0 (got -1)"));
    o = {};
    o.octaves = 13;
    CHECK_THROWS_WITH(terrainHeight(o, 0, 0), has("terrainHeight: octaves must be an integer in 1..12"));
    CHECK_THROWS_WITH(terrainHeight(TerrainOptions{}, nan, 0), has("terrainHeight: x must be finite (got NaN)"));
    CHECK_THROWS_WITH(planeGrid(1, 0), has("planeGrid: depth must be a finite number > 0 (got 0)"));
    CHECK_THROWS_WITH(cube(1, 0), has("cube: subdivisions must be an integer in 1..512 (got 0)"));
    CHECK_THROWS_WITH(uvSphere(1, 2, 4), has("uvSphere: segments must be an integer in 3..4096 (got 2)"));
    CHECK_THROWS_WITH(uvSphere(1, 8, 1), has("uvSphere: rings must be an integer in 2..4096 (got 1)"));
    CHECK_THROWS_WITH(torus(0.3, 0.3), has("torus: majorRadius must be finite and > minorRadius"));
    CHECK_THROWS_WITH(cylinder(1, 1, 8, 0), has("cylinder: stacks must be an integer in 1..4096 (got 0)"));
    CHECK_THROWS_WITH(cylinder(nan), has("cylinder: radius must be a finite number > 0 (got NaN)"));
}
