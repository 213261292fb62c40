// SPDX-License-Identifier: MIT
// 3D shape interpolation (Figs. 114-124): star-shaped kernels by LP, ray sampling, axial
// slices, Fig. 124's association, sphere mapping with merged topology. Expected values come
// from closed forms (a box's largest inscribed ball, an icosphere's counts), from an
// independent brute-force point-to-triangle distance (every reproduced vertex lies on the
// input surface), from divergence-theorem volumes and areas (a refinement of a surface keeps
// both), and from MeshTopology (closed 2-manifold, Euler characteristic 2).
#include "helpers.hpp"

#include "inbetween/mesh.hpp"
#include "inbetween/shape3d.hpp"

#include <chrono>
#include <cmath>
#include <vector>

using namespace inbetween;
using th::dvec3;
using th::has;

namespace {

double volume(const Mesh& m) {
    double v = 0;
    for (const auto& t : m.triangles)
        v += glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]]));
    return v / 6;
}

double area(const Mesh& m) {
    double a = 0;
    for (const auto& t : m.triangles)
        a += glm::length(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]])) / 2;
    return a;
}

// Distance from p to triangle abc (closest point by regions, Ericson's construction).
double pointTriangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
    const double denom = 1 / (va + vb + vc);
    return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

double distanceToMesh(const dvec3& p, const Mesh& m) {
    double best = INFINITY;
    for (const auto& t : m.triangles)
        best = std::min(best, pointTriangle(p, m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]));
    return best;
}

double maxDistanceToMesh(const std::vector<dvec3>& pts, const Mesh& m) {
    double worst = 0;
    for (const auto& p : pts) worst = std::max(worst, distanceToMesh(p, m));
    return worst;
}

Mesh scaled(Mesh m, dvec3 s, dvec3 shift = dvec3(0)) {
    for (auto& p : m.positions) p = p * s + shift;
    return m;
}

// A thick C: a capped cylinder bent through 270 degrees (genus 0, far from star-shaped);
// 180 degrees gives a U.
Mesh bentTube(double degrees = 270.0) {
    Mesh c = cylinder(0.25, 4.0, 16, 24, true);
    for (auto& p : c.positions) {
        const double a = (p.y / 4.0) * degrees * 3.14159265358979323846 / 180.0;
        const double r = 1.0 + p.x;
        p = {r * std::cos(a), r * std::sin(a), p.z};
    }
    return c;
}

// A dumbbell: two balls of radius 1 joined by a neck of radius 0.25, a surface of
// revolution about y with a pole vertex at each end (outward, closed, genus 0; not
// star-shaped: no point of the neck sees both balls' far sides).
Mesh dumbbell(int segments = 24, int stacks = 40) {
    const double pi = 3.14159265358979323846;
    Mesh m;
    m.positions.push_back({0, -3.2, 0});
    for (int i = 1; i < stacks; ++i) {
        const double y = -3.2 + 6.4 * i / stacks;
        const double ay = std::fabs(y);
        // balls centred at y = +-2.2, the neck a cylinder joined where the balls reach 0.25
        const double ball = 1.0 - (ay - 2.2) * (ay - 2.2);
        const double r = std::max(0.25, ball > 0 ? std::sqrt(ball) : 0.0);
        for (int j = 0; j < segments; ++j) {
            const double a = 2 * pi * j / segments;
            m.positions.push_back({r * std::cos(a), y, r * std::sin(a)});
        }
    }
    m.positions.push_back({0, 3.2, 0});
    const auto ring = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * segments + (j % segments)); };
    const auto top = static_cast<std::uint32_t>(m.positions.size() - 1);
    for (int j = 0; j < segments; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
    for (int i = 1; i + 1 < stacks; ++i)
        for (int j = 0; j < segments; ++j) {
            m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
            m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
        }
    for (int j = 0; j < segments; ++j) m.triangles.push_back({top, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    return m;
}

// No flipped triangle and the images tile the sphere once (spherical excesses sum to 4 pi).
void requireSphereTiling(const Mesh& m, const std::vector<dvec3>& u) {
    double total = 0;
    for (const auto& t : m.triangles) {
        const dvec3 &a = u[t[0]], &b = u[t[1]], &c = u[t[2]];
        const double d = glm::dot(a, glm::cross(b, c));
        REQUIRE(d > 0);
        total += 2 * std::atan2(d, 1 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
    }
    for (const auto& p : u) REQUIRE(glm::length(p) == Approx(1.0).epsilon(1e-12));
    CHECK(total == Approx(4 * 3.14159265358979323846).epsilon(1e-9));
}

void requireClosedManifoldSphere(const Mesh& m) {
    const MeshTopology topo(m);
    REQUIRE(topo.isClosed());
    REQUIRE(topo.isManifold());
    REQUIRE(topo.componentCount() == 1);
    REQUIRE(topo.eulerCharacteristic() == 2);
}

double smallestArea(const Mesh& m) {
    double a = INFINITY;
    for (const auto& t : m.triangles)
        a = std::min(a, glm::length(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]])) / 2);
    return a;
}

}  // namespace

TEST_CASE("starKernel: convex boxes have the largest inscribed ball's centre", "[shape3d]") {
    // A box's kernel is the box; the point farthest inside all face planes is its centre at
    // half the smallest side.
    const Mesh box = scaled(cube(1.0, 2), {2.0, 1.0, 0.6}, {0.3, -1.0, 2.0});
    const KernelResult k = starKernel(box);
    REQUIRE(k.starShaped);
    CHECK(k.clearance == Approx(0.3).epsilon(1e-9));
    // Any point with clearance 0.3 has z = 2 (x may slide within [-0.4, 1.0], y within
    // [-1.2, -0.8]).
    CHECK(k.point.z == Approx(2.0).margin(1e-9));
    CHECK(k.point.y >= -1.2 - 1e-9);
    CHECK(k.point.y <= -0.8 + 1e-9);
    CHECK(k.point.x >= -0.4 - 1e-9);
    CHECK(k.point.x <= 1.0 + 1e-9);
    const KernelResult s = starKernel(uvSphere(2.0, 24, 12));
    REQUIRE(s.starShaped);
    CHECK(glm::length(s.point) < 1e-9);  // symmetric: the centre
    // The inscribed radius of the polytope: every face plane's distance from the centre.
    CHECK(s.clearance > 2.0 * std::cos(3.14159265358979 / 12) * std::cos(3.14159265358979 / 24) - 1e-9);
    CHECK(s.clearance < 2.0);
}

TEST_CASE("starKernel: star shapes yes, vase and torus no", "[shape3d]") {
    const KernelResult star = starKernel(starShape(1.0, 8, 1.5, 642));
    CHECK(star.starShaped);
    // The point sees every face from inside: its clearance is the minimum over the faces.
    const Mesh st = starShape(1.0, 8, 1.5, 642);
    for (const auto& t : st.triangles) {
        const dvec3 n = glm::normalize(glm::cross(st.positions[t[1]] - st.positions[t[0]], st.positions[t[2]] - st.positions[t[0]]));
        REQUIRE(glm::dot(n, st.positions[t[0]] - star.point) >= star.clearance - 1e-12);
    }
    CHECK(starKernel(character(2.0, 642)).starShaped);
    const KernelResult v = starKernel(vase(2.0, 32, 32));
    CHECK_FALSE(v.starShaped);
    CHECK(v.clearance < 0);
    CHECK_FALSE(starKernel(torus(1.0, 0.3, 24, 12)).starShaped);
    CHECK_THROWS_WITH(starKernel(planeGrid(1, 1, 2, 2)), has("must be a closed mesh"));
}

TEST_CASE("sphereDirections: geodesic icosphere counts and orientation", "[shape3d]") {
    for (int n : {1, 2, 5}) {
        const Mesh d = sphereDirections(10 * n * n + 2);
        CHECK(d.positions.size() == static_cast<std::size_t>(10 * n * n + 2));
        CHECK(d.triangles.size() == static_cast<std::size_t>(20 * n * n));
        for (const auto& p : d.positions) REQUIRE(glm::length(p) == Approx(1.0).epsilon(1e-12));
        requireClosedManifoldSphere(d);
        CHECK(volume(d) > 0);
    }
    CHECK_THROWS_WITH(sphereDirections(5), has("directions must be an integer in 12..2000002"));
}

TEST_CASE("StarInterpolator reproduces both objects along its rays", "[shape3d]") {
    const Mesh A = cube(1.0, 3);
    const Mesh B = scaled(uvSphere(0.8, 16, 8), {1.0, 1.5, 1.0}, {0.2, 0.1, 0.0});
    const StarInterpolator s(A, B, {642});
    CHECK(s.vertexCount() == 642);
    const Mesh m0 = s.at(0), m1 = s.at(1), mh = s.at(0.5);
    // t = 0: on the cube (max |coordinate| = 1/2) and on the ray from A's kernel point.
    for (std::size_t i = 0; i < m0.positions.size(); ++i) {
        const dvec3 p = m0.positions[i];
        REQUIRE(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}) == Approx(0.5).epsilon(1e-9));
        REQUIRE(glm::length(glm::normalize(p - s.kernelA().point) - s.directions()[i]) < 1e-9);
    }
    CHECK(maxDistanceToMesh(m1.positions, B) < 1e-9);
    // Linear in t along each ray.
    for (std::size_t i = 0; i < mh.positions.size(); ++i)
        REQUIRE(glm::length(mh.positions[i] - 0.5 * (m0.positions[i] + m1.positions[i])) < 1e-12);
    requireClosedManifoldSphere(mh);
    CHECK(volume(mh) > 0);
    CHECK_THROWS_WITH(s.at(1.5), has("t must lie in [0, 1]"));
    CHECK_THROWS_WITH(StarInterpolator(A, vase(), {642}), has("meshB is not star-shaped"));
    CHECK_THROWS_WITH(StarInterpolator(Mesh{}, B, {642}), has("at least one triangle"));
}

TEST_CASE("AxialInterpolator: rays and contours lie on the objects at t = 0 and 1", "[shape3d]") {
    const Mesh A = cylinder(0.5, 2.0, 32, 4, true);
    const Mesh B = vase(2.0, 24, 24);
    for (SliceSampling mode : {SliceSampling::Rays, SliceSampling::Contours}) {
        AxialOptions o;
        o.slices = 12;
        o.rays = 20;
        o.sampling = mode;
        const AxialInterpolator ax(A, B, o);
        CHECK(std::fabs(ax.frameA().z.y) == Approx(1.0).epsilon(1e-9));  // the principal axis is y
        CHECK(std::fabs(ax.frameB().z.y) == Approx(1.0).epsilon(1e-9));
        const Mesh m0 = ax.at(0), m1 = ax.at(1);
        CHECK(m0.positions.size() == 2 + 12 * 20);
        CHECK(maxDistanceToMesh(m0.positions, A) < 1e-9);
        CHECK(maxDistanceToMesh(m1.positions, B) < 1e-9);
        // Slices are planes perpendicular to the axis at evenly spread heights.
        for (int i = 0; i < 12; ++i)
            for (int j = 0; j < 20; ++j)
                REQUIRE(m0.positions[1 + i * 20 + j].y == Approx(-1.0 + (i + 0.5) * 2.0 / 12).margin(1e-9));
        // Caps where the axis leaves the objects.
        CHECK(m0.positions.front().y == Approx(-1.0).margin(1e-9));
        CHECK(m0.positions.back().y == Approx(1.0).margin(1e-9));
        requireClosedManifoldSphere(ax.at(0.5));
        CHECK(volume(ax.at(0.3)) > 0);
    }
    AxialOptions bad;
    bad.slices = 1;
    CHECK_THROWS_WITH(AxialInterpolator(A, B, bad), has("slices must be an integer in 2..4096"));
    AxialOptions zero;
    zero.axisA = dvec3(0.0);
    CHECK_THROWS_WITH(AxialInterpolator(A, B, zero), has("axis must be a finite non-zero vector"));
}

TEST_CASE("associateByDistance reproduces Fig. 124", "[shape3d]") {
    // Two boundaries with the normalized distances of Fig. 124 (placed on a line so a
    // vertex's distance is its x): both get the union of the two lists.
    std::vector<dvec3> a, b;
    for (double f : {0.0, 0.15, 0.2, 0.25, 0.4, 0.7, 1.0}) a.push_back({f, 0, 0});
    for (double f : {0.0, 0.3, 0.55, 0.7, 1.0}) b.push_back({f, 1, 0});
    const Association as = associateByDistance(a, b, false);
    const std::vector<double> expect = {0.0, 0.15, 0.2, 0.25, 0.3, 0.4, 0.55, 0.7, 1.0};
    REQUIRE(as.fractions.size() == expect.size());
    for (std::size_t i = 0; i < expect.size(); ++i) {
        CHECK(as.fractions[i] == Approx(expect[i]).margin(1e-12));
        CHECK(as.a[i].x == Approx(expect[i]).margin(1e-12));
        CHECK(as.b[i].x == Approx(expect[i]).margin(1e-12));
    }
    // Closed: a square and a triangle; the closing edge counts, the start is not repeated.
    const Association sq = associateByDistance({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                                               {{0, 0, 0}, {3, 0, 0}, {0, 4, 0}}, true);
    CHECK(sq.fractions.size() == 5);  // 0, .25, .5, .75 and 3/12, 8/12 (0.25 shared)
    CHECK(sq.fractions[3] == Approx(8.0 / 12).margin(1e-12));
    CHECK(sq.b[3].x == Approx(0.0).margin(1e-12));  // 8/12 of 12 is B's third corner (0, 4)
    CHECK(sq.b[3].y == Approx(4.0).margin(1e-12));
    CHECK_THROWS_WITH(associateByDistance({{0, 0, 0}}, b, false), has("a needs at least 2 points"));
}

TEST_CASE("sphereMap: central projection with no flipped triangles", "[shape3d]") {
    for (const Mesh& m : {cube(1.0, 3), starShape(1.0, 6, 0.8, 162), character(2.0, 642)}) {
        const SphereMap s = sphereMap(m);
        for (const auto& p : s.positions) REQUIRE(glm::length(p) == Approx(1.0).epsilon(1e-12));
        double total = 0;
        for (const auto& t : m.triangles) {
            const dvec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
            const double d = glm::dot(a, glm::cross(b, c));
            REQUIRE(d > 0);
            // Spherical excess (Van Oosterom-Strackee): the images tile the sphere once.
            total += 2 * std::atan2(d, 1 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
        }
        CHECK(total == Approx(4 * 3.14159265358979323846).epsilon(1e-9));
    }
    CHECK_THROWS_WITH(sphereMap(torus(1.0, 0.3, 16, 8)), has("must be genus 0") && has("got 0"));
    CHECK_THROWS_WITH(sphereMap(bentTube(), {SphereMapping::Relaxation}),
                      has("sweeps of spherical relaxation left") && has("no fold-over-free sphere map found"));
    CHECK_THROWS_WITH(sphereMap(bentTube(), {SphereMapping::Central}), has("is not star-shaped"));
    CHECK_THROWS_WITH(sphereMap(planeGrid(1, 1, 2, 2)), has("must be a closed mesh"));
    // Non-manifold: two tetrahedra sharing one edge (four triangles on it).
    Mesh two;
    two.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}, {0, 0, -1}};
    two.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}, {0, 5, 1}, {0, 4, 5}, {1, 5, 4}};
    CHECK_THROWS_WITH(sphereMap(two), has("manifold"));
}

TEST_CASE("SphereMapInterpolator: merged topology reproduces A at 0 and B at 1", "[shape3d]") {
    const Mesh A = cube(1.0, 2);
    const Mesh B = scaled(starShape(0.6, 5, 0.7, 162), {1.0, 1.3, 1.0}, {0.1, 0.0, -0.1});
    const SphereMapInterpolator s(A, B);
    const Mesh& merged = s.merged();
    requireClosedManifoldSphere(merged);
    CHECK(merged.positions.size() > A.positions.size() + B.positions.size());
    CHECK(s.intersectionCount() > 0);
    for (const auto& p : merged.positions) REQUIRE(glm::length(p) == Approx(1.0).epsilon(1e-9));
    // Every merged triangle positively oriented on the sphere (no fold-over), none degenerate.
    for (const auto& t : merged.triangles)
        REQUIRE(glm::dot(merged.positions[t[0]], glm::cross(merged.positions[t[1]], merged.positions[t[2]])) > 0);
    const Mesh m0 = s.at(0), m1 = s.at(1);
    CHECK(smallestArea(m0) > 0);
    CHECK(smallestArea(m1) > 0);
    // On A's surface at t = 0 and B's at t = 1, and the same surface: same volume and area.
    CHECK(maxDistanceToMesh(m0.positions, A) < 1e-9);
    CHECK(maxDistanceToMesh(m1.positions, B) < 1e-9);
    CHECK(volume(m0) == Approx(volume(A)).epsilon(1e-9));
    CHECK(area(m0) == Approx(area(A)).epsilon(1e-9));
    CHECK(volume(m1) == Approx(volume(B)).epsilon(1e-9));
    CHECK(area(m1) == Approx(area(B)).epsilon(1e-9));
    CHECK(volume(s.at(0.5)) > 0);
}

TEST_CASE("SphereMapInterpolator: coinciding vertices are perturbed away", "[shape3d]") {
    // Same sphere twice: every vertex of A sits on one of B. B's map is turned a little.
    const Mesh A = uvSphere(1.0, 12, 6);
    const Mesh B = uvSphere(2.0, 12, 6);
    const SphereMapInterpolator s(A, B);
    CHECK(s.perturbation() > 0);
    requireClosedManifoldSphere(s.merged());
    CHECK(volume(s.at(0)) == Approx(volume(A)).epsilon(1e-9));
    CHECK(volume(s.at(1)) == Approx(volume(B)).epsilon(1e-9));
    CHECK(smallestArea(s.at(0)) > 0);
    CHECK_THROWS_WITH(SphereMapInterpolator(A, torus()), has("meshB must be genus 0"));
}

TEST_CASE("shape generators: closed, outward, star-shaped where promised", "[shape3d]") {
    for (const Mesh& m : {starShape(), vase(), character()}) {
        requireClosedManifoldSphere(m);
        CHECK(volume(m) > 0);
    }
    CHECK_THROWS_WITH(starShape(1.0, 0), has("spikes must be an integer in 1..64"));
    CHECK_THROWS_WITH(vase(-1.0), has("height must be a finite number > 0"));
}

TEST_CASE("sphere mapping of a genus-0 mesh that is not star-shaped (spherical relaxation)", "[shape3d]") {
    const Mesh A = vase(2.0, 24, 24);
    REQUIRE_FALSE(starKernel(A).starShaped);
    const SphereMap s = sphereMap(A);
    CHECK(s.method == "spherical relaxation");
    double total = 0;
    for (const auto& t : A.triangles) {
        const dvec3 &a = s.positions[t[0]], &b = s.positions[t[1]], &c = s.positions[t[2]];
        const double d = glm::dot(a, glm::cross(b, c));
        REQUIRE(d > 0);
        total += 2 * std::atan2(d, 1 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
    }
    CHECK(total == Approx(4 * 3.14159265358979323846).epsilon(1e-9));
    const Mesh B = cube(1.0, 3);
    const SphereMapInterpolator ip(A, B);
    requireClosedManifoldSphere(ip.merged());
    CHECK(volume(ip.at(0)) == Approx(volume(A)).epsilon(1e-9));
    CHECK(area(ip.at(0)) == Approx(area(A)).epsilon(1e-9));
    CHECK(volume(ip.at(1)) == Approx(volume(B)).epsilon(1e-9));
    CHECK(maxDistanceToMesh(ip.at(0).positions, A) < 1e-9);
    CHECK(smallestArea(ip.at(0)) > 0);
}

TEST_CASE("front/back split (Fig. 123): two disks, loop by normalized arc length (Fig. 124)", "[shape3d]") {
    for (const Mesh& m : {bentTube(), dumbbell(), cube(1.0, 3), uvSphere(1.0, 16, 8)}) {
        const SphereSplit s = sphereSplit(m);
        const std::size_t L = s.loop.size();
        REQUIRE(L >= 3);
        REQUIRE(s.back.size() == m.triangles.size());
        // Each side a disk: Euler characteristic 1 (V - E + F over its own triangles).
        std::size_t backCount = 0;
        for (int side = 0; side < 2; ++side) {
            Mesh d;
            d.positions = m.positions;
            for (std::size_t f = 0; f < m.triangles.size(); ++f)
                if (s.back[f] == side) d.triangles.push_back(m.triangles[f]);
            if (side == 1) backCount = d.triangles.size();
            const MeshTopology topo(d);
            CHECK(topo.eulerCharacteristic() == 1);
            CHECK(topo.componentCount() == 1);
            CHECK(topo.boundaryEdgeCount() == L);
            CHECK(topo.isManifold());
        }
        CHECK(backCount > 0);
        CHECK(backCount < m.triangles.size());
        // Consecutive loop vertices share an edge, and the loop visits each vertex once.
        std::vector<std::uint32_t> sorted = s.loop;
        std::sort(sorted.begin(), sorted.end());
        CHECK(std::unique(sorted.begin(), sorted.end()) == sorted.end());
        // Fig. 124: fraction = arc length so far / loop length, angle 2 pi fraction on the circle.
        double total = 0;
        for (std::size_t i = 0; i < L; ++i) total += glm::length(m.positions[s.loop[(i + 1) % L]] - m.positions[s.loop[i]]);
        double run = 0;
        for (std::size_t i = 0; i < L; ++i) {
            REQUIRE(s.loopFractions[i] == Approx(run / total).margin(1e-12));
            const double a = 2 * 3.14159265358979323846 * run / total;
            REQUIRE(s.plane[s.loop[i]].x == Approx(std::cos(a)).margin(1e-12));
            REQUIRE(s.plane[s.loop[i]].y == Approx(std::sin(a)).margin(1e-12));
            run += glm::length(m.positions[s.loop[(i + 1) % L]] - m.positions[s.loop[i]]);
        }
        // Tutte: every vertex off the loop is the mean of its neighbours, inside the unit disk.
        const MeshTopology topo(m);
        std::vector<char> onLoop(m.positions.size(), 0);
        for (auto v : s.loop) onLoop[v] = 1;
        double worst = 0;
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            if (onLoop[v]) continue;
            th::dvec2 mean(0.0);
            for (auto w : topo.vertexNeighbours(v)) mean += s.plane[w];
            mean /= static_cast<double>(topo.vertexNeighbours(v).size());
            worst = std::max(worst, glm::length(mean - s.plane[v]));
            REQUIRE(glm::length(s.plane[v]) < 1.0);
        }
        CHECK(worst < 1e-10);
        // No back triangle has all three corners on the loop (it would flip in the back's lift).
        for (std::size_t f = 0; f < m.triangles.size(); ++f) {
            const auto& t = m.triangles[f];
            if (s.back[f]) REQUIRE_FALSE((onLoop[t[0]] && onLoop[t[1]] && onLoop[t[2]]));
        }
        // Planar embeddings free of fold-overs: front counter-clockwise, back clockwise.
        for (std::size_t f = 0; f < m.triangles.size(); ++f) {
            const auto& t = m.triangles[f];
            const th::dvec2 a = s.plane[t[0]], b = s.plane[t[1]], c = s.plane[t[2]];
            const double cr = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            REQUIRE((s.back[f] ? -cr : cr) > 0);
        }
    }
}

TEST_CASE("sphere map by the front/back split: non-star genus-0 meshes, forced on a sphere and a cube", "[shape3d]") {
    const Mesh tube = bentTube(), u = bentTube(180.0), bell = dumbbell();
    for (const Mesh* m : {&tube, &u, &bell}) {
        REQUIRE_FALSE(starKernel(*m).starShaped);
        const SphereMap s = sphereMap(*m);
        CHECK(s.mapping != SphereMapping::Central);
        requireSphereTiling(*m, s.positions);
    }
    CHECK(sphereMap(tube).mapping == SphereMapping::Split);
    CHECK(sphereMap(tube).method == "front/back split");
    for (const Mesh& m : {cube(1.0, 3), uvSphere(1.0, 16, 8), vase(2.0, 24, 24)}) {
        const SphereMap s = sphereMap(m, {SphereMapping::Split});
        CHECK(s.mapping == SphereMapping::Split);
        requireSphereTiling(m, s.positions);
    }
    CHECK(sphereMap(cube(1.0, 3)).mapping == SphereMapping::Central);
    CHECK(sphereMap(vase(2.0, 24, 24)).mapping == SphereMapping::Relaxation);
    CHECK_THROWS_WITH(sphereSplit(torus(1.0, 0.3, 16, 8)), has("sphereSplit: mesh must be genus 0"));
    CHECK_THROWS_WITH(sphereMap(cube(), {static_cast<SphereMapping>(7)}), has("options.mapping must be"));
}

TEST_CASE("SphereMapInterpolator on split-mapped meshes: merged 2-manifold, A at 0, B at 1", "[shape3d]") {
    struct Pair { Mesh a, b; SphereMapping mapping; };
    const std::vector<Pair> pairs = {
        {bentTube(), scaled(starShape(0.8, 5, 0.5, 162), {1.0, 1.0, 1.0}, {0.1, 0.0, 0.0}), SphereMapping::Auto},
        {dumbbell(16, 24), bentTube(180.0), SphereMapping::Auto},
        {uvSphere(1.0, 12, 6), cube(1.0, 2), SphereMapping::Split},
    };
    for (const auto& [A, B, mapping] : pairs) {
        const SphereMapInterpolator s(A, B, {mapping});
        const Mesh& merged = s.merged();
        requireClosedManifoldSphere(merged);
        for (const auto& t : merged.triangles)
            REQUIRE(glm::dot(merged.positions[t[0]], glm::cross(merged.positions[t[1]], merged.positions[t[2]])) > 0);
        const Mesh m0 = s.at(0), m1 = s.at(1);
        CHECK(smallestArea(m0) > 0);
        CHECK(smallestArea(m1) > 0);
        CHECK(volume(m0) == Approx(volume(A)).epsilon(1e-9));
        CHECK(area(m0) == Approx(area(A)).epsilon(1e-9));
        CHECK(volume(m1) == Approx(volume(B)).epsilon(1e-9));
        CHECK(area(m1) == Approx(area(B)).epsilon(1e-9));
        // Every merged vertex on A's surface at t = 0 and on B's at t = 1.
        CHECK(maxDistanceToMesh(m0.positions, A) < 1e-9);
        CHECK(maxDistanceToMesh(m1.positions, B) < 1e-9);
        if (mapping == SphereMapping::Split) {
            CHECK(s.mapA().mapping == SphereMapping::Split);
            CHECK(s.mapB().mapping == SphereMapping::Split);
        }
    }
}
