// SPDX-License-Identifier: MIT
// Paths on surfaces (Figs. 74-75). Expected values come from geometry that can be stated
// without the walker: a plane path lies in its plane and on the mesh and consecutive points
// share a face (checked against the triangles directly, with an independent point-triangle
// distance); on a sphere it is a great circle (length R * angle up to the chord error); on a
// torus cut through its axis it is the tube's circle (2 pi r). Downhill paths never climb,
// end where the shape says (a bowl's lowest vertex, a sphere's south pole, the far side of
// an inclined plane in a straight line, the foot of a V-valley), and report why they ended.
#include "helpers.hpp"

#include "inbetween/surface.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <vector>

using namespace inbetween;
using th::dvec3;
using th::has;

namespace {

// Distance from p to triangle abc by brute force: the plane foot if inside, else the sides.
double distTriangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
    const dvec3 n = glm::cross(b - a, c - a);
    const double l = th::norm(n);
    auto seg = [&](const dvec3& u, const dvec3& v) {
        const dvec3 e = v - u;
        const double t = std::clamp(glm::dot(p - u, e) / glm::dot(e, e), 0.0, 1.0);
        return th::dist(p, u + t * e);
    };
    double best = std::min({seg(a, b), seg(b, c), seg(c, a)});
    if (l > 0) {
        const dvec3 un = n / l;
        const dvec3 q = p - glm::dot(p - a, un) * un;
        const bool in = glm::dot(glm::cross(b - a, q - a), n) >= 0 && glm::dot(glm::cross(c - b, q - b), n) >= 0 &&
                        glm::dot(glm::cross(a - c, q - c), n) >= 0;
        if (in) best = std::min(best, std::fabs(glm::dot(p - a, un)));
    }
    return best;
}

double distFace(const Mesh& m, std::uint32_t f, const dvec3& p) {
    const auto& t = m.triangles[f];
    return distTriangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]);
}

double distMesh(const Mesh& m, const dvec3& p) {
    double d = std::numeric_limits<double>::infinity();
    for (std::uint32_t f = 0; f < m.triangles.size(); ++f) d = std::min(d, distFace(m, f, p));
    return d;
}

// Points on the mesh, consecutive ones in a shared face, nothing NaN.
void checkOnMesh(const SurfaceMesh& sm, const SurfacePath& p, double tol) {
    const Mesh& m = sm.mesh();
    REQUIRE(p.points.size() == p.faces.size());
    REQUIRE(!p.points.empty());
    int off = 0, split = 0;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
        REQUIRE(std::isfinite(p.points[i].x + p.points[i].y + p.points[i].z));
        REQUIRE(p.faces[i] < m.triangles.size());
        if (distFace(m, p.faces[i], p.points[i]) > tol) ++off;
        if (i + 1 < p.points.size() && distFace(m, p.faces[i], p.points[i + 1]) > tol) ++split;
    }
    CHECK(off == 0);
    CHECK(split == 0);
    double len = 0.0;
    for (std::size_t i = 1; i < p.points.size(); ++i) len += th::dist(p.points[i], p.points[i - 1]);
    CHECK(p.length == Approx(len).epsilon(1e-12));
}

void checkInPlane(const SurfacePath& p, double tol) {
    CHECK(th::norm(p.planeNormal) == Approx(1.0).epsilon(1e-12));
    double worst = 0.0;
    for (auto& q : p.points) worst = std::max(worst, std::fabs(glm::dot(p.planeNormal, q - p.planePoint)));
    CHECK(worst <= tol);
}

// A point inside triangle f at barycentric (u, v, 1 - u - v).
dvec3 inFace(const Mesh& m, std::uint32_t f, double u, double v) {
    const auto& t = m.triangles[f];
    return u * m.positions[t[0]] + v * m.positions[t[1]] + (1 - u - v) * m.positions[t[2]];
}

// A grid mesh whose heights are y(x, z), over [-1, 1]^2 with n x n quads.
Mesh heightGrid(int n, double (*y)(double, double)) {
    Mesh m = planeGrid(2.0, 2.0, n, n);
    for (auto& p : m.positions) p.y = y(p.x, p.z);
    return m;
}

double height(const dvec3& p, const dvec3& g) { return -glm::dot(p, glm::normalize(g)); }

void checkDownhill(const SurfaceMesh& sm, const SurfacePath& p, const dvec3& g = {0, -1, 0}) {
    checkOnMesh(sm, p, 1e-9 * sm.size());
    int climbs = 0;
    for (std::size_t i = 1; i < p.points.size(); ++i)
        if (height(p.points[i], g) > height(p.points[i - 1], g) + 1e-12 * sm.size()) ++climbs;
    CHECK(climbs == 0);
}

}  // namespace

TEST_CASE("plane path on a terrain: on the mesh, in the plane, faces shared, reaches to", "[surface]") {
    TerrainOptions o;
    o.resolution = 40;
    o.seed = 3;
    const SurfaceMesh sm(terrain(o));
    const Mesh& m = sm.mesh();
    th::Rng rng(5);
    for (int trial = 0; trial < 25; ++trial) {
        const auto fa = static_cast<std::uint32_t>(rng.uniform(0, m.triangles.size() - 1));
        const auto fb = static_cast<std::uint32_t>(rng.uniform(0, m.triangles.size() - 1));
        const dvec3 from = inFace(m, fa, rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4));
        const dvec3 to = inFace(m, fb, rng.uniform(0.1, 0.4), rng.uniform(0.1, 0.4));
        const SurfacePath p = surfacePath(sm, from, to);
        INFO("trial " << trial);
        CHECK(p.end == PathEnd::Reached);
        CHECK_VEC_NEAR(p.points.front(), from, 1e-12);
        CHECK_VEC_NEAR(p.points.back(), to, 1e-12);
        checkOnMesh(sm, p, 1e-9);
        checkInPlane(p, 1e-9);
        CHECK(std::fabs(glm::dot(p.planeNormal, to - from)) <= 1e-9);
        // the plane stands upright on the surface: it holds the average normal direction
        const dvec3 nAvg = sm.faceNormals()[fa] + sm.faceNormals()[fb];
        CHECK(std::fabs(glm::dot(p.planeNormal, nAvg)) <= 1e-9 * th::norm(nAvg));
        // no shorter than the straight line, and every interior point is an edge crossing
        CHECK(p.length >= th::dist(from, to) - 1e-12);
        CHECK(p.steps + 2 >= p.points.size() - 1);
    }
}

TEST_CASE("plane path: great circle on a sphere, the tube circle on a torus (loop)", "[surface]") {
    SECTION("sphere") {
        const double R = 2.0;
        const SurfaceMesh sm(uvSphere(R, 48, 24));
        const dvec3 a = sm.closestPoint(R * glm::normalize(dvec3(1, 0.3, 0.2))).point;
        const dvec3 b = sm.closestPoint(R * glm::normalize(dvec3(-0.2, 0.5, 1))).point;
        const SurfacePath p = surfacePath(sm, a, b);
        CHECK(p.end == PathEnd::Reached);
        checkOnMesh(sm, p, 1e-9);
        checkInPlane(p, 1e-9);
        // the plane passes (nearly) through the centre: a great circle
        CHECK(std::fabs(glm::dot(p.planeNormal, p.planePoint)) < 0.02 * R);
        const double angle = std::acos(glm::dot(glm::normalize(a), glm::normalize(b)));
        CHECK(p.length == Approx(R * angle).epsilon(0.01));
        for (auto& q : p.points) CHECK(th::norm(q) <= R + 1e-12);
    }
    SECTION("torus cut through its axis: from's circle does not hold to") {
        const double R = 1.0, r = 0.3;
        const SurfaceMesh sm(torus(R, r, 24, 16));
        SurfacePathOptions o;
        o.normal = dvec3(0, 0, 1);  // the plane z = 0 holds whole rings of vertices
        const SurfacePath p = surfacePath(sm, {R + r, 0, 0}, {-(R + r), 0, 0}, o);
        CHECK(p.end == PathEnd::Loop);
        checkOnMesh(sm, p, 1e-9);
        checkInPlane(p, 1e-12);
        CHECK_VEC_NEAR(p.points.back(), p.points.front(), 1e-12);
        // the 16-gon inscribed in the tube circle
        CHECK(p.length == Approx(16 * 2 * r * std::sin(M_PI / 16)).epsilon(1e-9));
        for (auto& q : p.points) CHECK(q.x > 0.0);
    }
}

TEST_CASE("plane path through vertices and along edges, boundary, maxSteps", "[surface]") {
    const SurfaceMesh grid(planeGrid(2.0, 2.0, 4, 4));
    SECTION("along a grid line (the plane holds a row of vertices and edges)") {
        const SurfacePath p = surfacePath(grid, {-1, 0, 0}, {1, 0, 0});
        CHECK(p.end == PathEnd::Reached);
        checkOnMesh(grid, p, 1e-12);
        checkInPlane(p, 1e-15);
        CHECK(p.length == Approx(2.0).epsilon(1e-12));
        for (auto& q : p.points) CHECK(q.z == 0.0);
    }
    SECTION("corner to corner along the diagonal edges and across the others") {
        for (const auto& ends : {std::pair<dvec3, dvec3>{{-1, 0, -1}, {1, 0, 1}}, {{1, 0, -1}, {-1, 0, 1}}}) {
            const SurfacePath p = surfacePath(grid, ends.first, ends.second);
            CHECK(p.end == PathEnd::Reached);
            checkOnMesh(grid, p, 1e-12);
            CHECK(p.length == Approx(2.0 * std::sqrt(2.0)).epsilon(1e-12));
            // no point repeated (merged at vertices)
            for (std::size_t i = 1; i < p.points.size(); ++i) CHECK(th::dist(p.points[i], p.points[i - 1]) > 1e-9);
        }
    }
    SECTION("a hole in the way: boundary") {
        Mesh m = planeGrid(2.0, 2.0, 8, 8);
        std::vector<Triangle> kept;
        const auto n = faceNormals(m);
        for (std::size_t i = 0; i < m.triangles.size(); ++i) {
            const auto& t = m.triangles[i];
            const double cx = (m.positions[t[0]].x + m.positions[t[1]].x + m.positions[t[2]].x) / 3;
            if (std::fabs(cx) > 0.3) kept.push_back(t);
        }
        m.triangles = kept;
        const SurfaceMesh sm(m);
        const SurfacePath p = surfacePath(sm, {-0.9, 0, 0.1}, {0.9, 0, 0.1});
        CHECK(p.end == PathEnd::Boundary);
        checkOnMesh(sm, p, 1e-12);
        CHECK(p.points.back().x == Approx(-0.25).epsilon(1e-12));
    }
    SECTION("maxSteps") {
        SurfacePathOptions o;
        o.maxSteps = 2;
        const SurfacePath p = surfacePath(grid, {-0.9, 0, 0.1}, {0.9, 0, 0.1}, o);
        CHECK(p.end == PathEnd::MaxSteps);
        CHECK(p.steps == 2);
        checkOnMesh(grid, p, 1e-12);
    }
    SECTION("from == to") {
        const SurfacePath p = surfacePath(grid, {0.1, 0, 0.2}, {0.1, 0, 0.2});
        CHECK(p.end == PathEnd::Reached);
        CHECK(p.points.size() == 1);
    }
    SECTION("cube: around edges and corners, any face pair") {
        const SurfaceMesh cb(cube(2.0, 3));
        const SurfacePath p = surfacePath(cb, {1, 0.2, 0.1}, {-0.3, 0.4, 1});
        CHECK(p.end == PathEnd::Reached);
        checkOnMesh(cb, p, 1e-12);
        checkInPlane(p, 1e-12);
        const SurfacePath q = surfacePath(cb, {1, 1, 1}, {-1, -1, -1});  // corner to corner
        CHECK((q.end == PathEnd::Reached));
        checkOnMesh(cb, q, 1e-12);
        checkInPlane(q, 1e-12);
    }
}

TEST_CASE("downhill: shapes whose end is known", "[surface]") {
    SECTION("inclined plane: a straight line to the low side") {
        const SurfaceMesh sm(heightGrid(6, [](double x, double) { return -0.5 * x; }));
        const SurfacePath p = downhillPath(sm, {-0.73, 0.365, 0.21});
        CHECK(p.end == PathEnd::Boundary);
        checkDownhill(sm, p);
        for (auto& q : p.points) CHECK(q.z == Approx(0.21).margin(1e-12));
        CHECK(p.points.back().x == Approx(1.0).margin(1e-12));
        // gravity reversed: uphill is now down
        DownhillOptions o;
        o.gravity = {0, 3, 0};
        const SurfacePath u = downhillPath(sm, {-0.73, 0.365, 0.21}, o);
        CHECK(u.end == PathEnd::Boundary);
        CHECK(u.points.back().x == Approx(-1.0).margin(1e-12));
        checkDownhill(sm, u, o.gravity);
    }
    SECTION("V valley: down to the crease, then along it (edges)") {
        const SurfaceMesh sm(heightGrid(8, [](double x, double z) { return std::fabs(x) - 0.3 * z; }));
        const SurfacePath p = downhillPath(sm, {0.7, 0.7 + 0.3 * 0.8, -0.8});
        CHECK(p.end == PathEnd::Boundary);
        checkDownhill(sm, p);
        CHECK(p.points.back().x == Approx(0.0).margin(1e-12));
        CHECK(p.points.back().z == Approx(1.0).margin(1e-12));
    }
    SECTION("bowl: the lowest vertex") {
        const SurfaceMesh sm(heightGrid(10, [](double x, double z) { return x * x + z * z; }));
        for (const dvec3& s : {dvec3(0.83, 0.83 * 0.83 + 0.41 * 0.41, 0.41), dvec3(-0.5, 0.25 + 0.36, -0.6)}) {
            const SurfacePath p = downhillPath(sm, sm.closestPoint(s).point);
            CHECK(p.end == PathEnd::Minimum);
            checkDownhill(sm, p);
            CHECK_VEC_NEAR(p.points.back(), dvec3(0.0), 1e-12);
        }
    }
    SECTION("sphere: the south pole") {
        const SurfaceMesh sm(uvSphere(1.0, 24, 12));
        const SurfacePath p = downhillPath(sm, sm.closestPoint({0.3, 0.8, 0.5}).point);
        CHECK(p.end == PathEnd::Minimum);
        checkDownhill(sm, p);
        CHECK_VEC_NEAR(p.points.back(), dvec3(0, -1, 0), 1e-12);
    }
    SECTION("flat faces: a plane grid stops at once; a cube's side runs to the floor") {
        const SurfaceMesh g(planeGrid(1, 1, 3, 3));
        const SurfacePath f = downhillPath(g, {0.1, 0, 0.2});
        CHECK(f.end == PathEnd::Flat);
        CHECK(f.points.size() == 1);
        const SurfaceMesh cb(cube(2.0, 2));
        const SurfacePath c = downhillPath(cb, {1, 0.5, 0.3});
        CHECK(c.end == PathEnd::Flat);
        checkDownhill(cb, c);
        CHECK_VEC_NEAR(c.points.back(), dvec3(1, -1, 0.3), 1e-12);
    }
    SECTION("start on a vertex and on an edge") {
        const SurfaceMesh sm(heightGrid(4, [](double x, double z) { return x * x + z * z; }));
        const SurfacePath v = downhillPath(sm, {0.5, 0.25, 0.0});  // a grid vertex
        CHECK(v.end == PathEnd::Minimum);
        checkDownhill(sm, v);
        const SurfacePath e = downhillPath(sm, {0.5, 0.375, 0.25});  // mid-edge (0.5, 0) - (0.5, 0.5)
        checkDownhill(sm, e);
        CHECK(e.end == PathEnd::Minimum);
    }
    SECTION("maxSteps") {
        const SurfaceMesh sm(heightGrid(10, [](double x, double z) { return x * x + z * z; }));
        DownhillOptions o;
        o.maxSteps = 1;
        const SurfacePath p = downhillPath(sm, sm.closestPoint({0.83, 0.9, 0.41}).point, o);
        CHECK(p.end == PathEnd::MaxSteps);
        CHECK(p.steps == 1);
        CHECK(p.points.size() == 2);
    }
}

TEST_CASE("downhill on a terrain: never climbs, always ends with a reason", "[surface]") {
    TerrainOptions o;
    o.resolution = 48;
    o.seed = 11;
    const SurfaceMesh sm(terrain(o));
    th::Rng rng(9);
    std::set<PathEnd> ends;
    for (int trial = 0; trial < 40; ++trial) {
        const double x = rng.uniform(-4.9, 4.9), z = rng.uniform(-4.9, 4.9);
        const SurfacePath p = downhillPath(sm, sm.closestPoint({x, 0, z}).point);
        INFO("trial " << trial);
        checkDownhill(sm, p);
        CHECK((p.end == PathEnd::Minimum || p.end == PathEnd::Boundary));
        CHECK(p.steps < 100000);
        ends.insert(p.end);
    }
    CHECK(ends.size() == 2);  // both pits and the map's edge are met
}

TEST_CASE("SurfaceMesh: closest point against brute force", "[surface]") {
    const SurfaceMesh sm(torus(1.0, 0.3, 20, 10));
    th::Rng rng(2);
    for (int i = 0; i < 60; ++i) {
        const dvec3 p(rng.uniform(-2, 2), rng.uniform(-1, 1), rng.uniform(-2, 2));
        const SurfaceHit h = sm.closestPoint(p);
        CHECK(h.distance == Approx(distMesh(sm.mesh(), p)).margin(1e-12));
        CHECK(distFace(sm.mesh(), h.triangle, h.point) <= 1e-12);
        CHECK(h.barycentric.x + h.barycentric.y + h.barycentric.z == Approx(1.0));
    }
    CHECK_FALSE(sm.closestWithin({0, 5, 0}, 0.1).has_value());
    CHECK(sm.closestPoint({0, 50, 0}).distance == Approx(distMesh(sm.mesh(), {0, 50, 0})).epsilon(1e-12));
}

TEST_CASE("surface paths: bad input throws with messages", "[surface]") {
    const SurfaceMesh grid(planeGrid(2.0, 2.0, 4, 4));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK_THROWS_WITH(surfacePath(grid, {0, 0.5, 0}, {0.5, 0, 0}), has("surfacePath: from is off the mesh: 0.5 from the closest triangle"));
    CHECK_THROWS_WITH(surfacePath(grid, {0, 0, 0}, {3, 0, 0}), has("surfacePath: to is off the mesh: 2 from the closest triangle"));
    CHECK_THROWS_WITH(downhillPath(grid, {0, 0, 1.5}), has("downhillPath: from is off the mesh"));
    CHECK_THROWS_WITH(surfacePath(grid, {nan, 0, 0}, {0, 0, 0}), has("surfacePath: from must be a finite 3D point"));
    SurfacePathOptions o;
    o.tolerance = 0;
    CHECK_THROWS_WITH(surfacePath(grid, {0, 0, 0}, {0.5, 0, 0}, o), has("surfacePath: tolerance must be in (0, 0.1]"));
    o = {};
    o.normal = dvec3(1, 0, 0);
    CHECK_THROWS_WITH(surfacePath(grid, {0, 0, 0}, {0.5, 0, 0}, o), has("options.normal must not be parallel to to - from"));
    o.normal = dvec3(0, 0, 0);
    CHECK_THROWS_WITH(surfacePath(grid, {0, 0, 0}, {0.5, 0, 0}, o), has("options.normal must be non-zero"));
    o.normal = dvec3(0, 1, 0);  // the plane of the grid itself
    CHECK_THROWS_WITH(surfacePath(grid, {0.1, 0, 0.1}, {0.5, 0, 0.3}, o), has("surfacePath: the cutting plane only touches the mesh"));
    DownhillOptions d;
    d.gravity = dvec3(0.0);
    CHECK_THROWS_WITH(downhillPath(grid, {0, 0, 0}, d), has("downhillPath: options.gravity must be non-zero"));
    d = {};
    d.maxSteps = 0;
    CHECK_THROWS_WITH(downhillPath(grid, {0, 0, 0}, d), has("downhillPath: options.maxSteps must be >= 1"));
    // degenerate meshes
    CHECK_THROWS_WITH(SurfaceMesh(Mesh{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}}, "surfacePath"),
                      has("surfacePath: mesh is degenerate: every one of its 1 triangles has zero area"));
    CHECK_THROWS_WITH(SurfaceMesh(Mesh{{{0, 0, 0}, {1, 0, 0}}, {{0, 1, 2}}}, "surfacePath"),
                      has("surfacePath: triangles[0] has index 2 (only 2 positions)"));
    CHECK_THROWS_AS(SurfaceMesh(Mesh{}), InvalidArgument);
}
