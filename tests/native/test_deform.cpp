// SPDX-License-Identifier: MIT
// Deformations: warping (EQ 64), grid (EQ 65), polyline (Figs. 87-89) and Barr's taper,
// twist and bend (EQ 66). Expected values come from closed forms (EQ 64's power functions
// at hop counts found by an independent breadth-first search over the triangles' edges,
// Floyd-Warshall path lengths, EQ 65's worked example, the bend's circle), from properties
// (reproduction by the rest configuration, rigid motions carried over, affine maps
// reproduced by bilinear interpolation, continuity across region boundaries, the bent axis
// keeping its length, C0 and C1 at the bend region's limits) and from equivariance under a
// rotation of the axes.
#include "helpers.hpp"

#include "inbetween/deform.hpp"
#include "inbetween/errors.hpp"
#include "inbetween/mesh.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;
using th::has;

namespace {

double len2(dvec2 a) { return std::sqrt(a.x * a.x + a.y * a.y); }

// Hop counts from the triangles' edges, computed here without MeshTopology.
std::vector<int> hopsFrom(const Mesh& m, std::size_t seed) {
    const std::size_t n = m.positions.size();
    std::vector<std::set<std::uint32_t>> adj(n);
    for (const Triangle& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            adj[t[e]].insert(t[(e + 1) % 3]);
            adj[t[(e + 1) % 3]].insert(t[e]);
        }
    std::vector<int> h(n, -1);
    h[seed] = 0;
    for (int level = 0;; ++level) {
        bool any = false;
        for (std::size_t v = 0; v < n; ++v)
            if (h[v] == level)
                for (auto w : adj[v])
                    if (h[w] < 0) {
                        h[w] = level + 1;
                        any = true;
                    }
        if (!any) break;
    }
    return h;
}

// Rotation taking the coordinate axes to a tilted frame (columns), for equivariance tests.
struct Rot {
    dvec3 c0, c1, c2;
    dvec3 operator()(const dvec3& p) const { return p.x * c0 + p.y * c1 + p.z * c2; }
};
Rot tilted() {
    const dvec3 a = glm::normalize(dvec3(1.0, 2.0, 0.5));
    const dvec3 b = glm::normalize(glm::cross(a, dvec3(0.3, -1.0, 0.7)));
    return {glm::cross(a, b), a, b};  // right-handed: c0 x c1 = c2
}

std::vector<dvec3> box(int n) {  // a lattice of points in [-1, 1] x [-1, 2] x [-0.5, 1.5]
    std::vector<dvec3> v;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
                v.emplace_back(-1 + 2.0 * i / (n - 1), -1 + 3.0 * j / (n - 1), -0.5 + 2.0 * k / (n - 1));
    return v;
}

}  // namespace

// ---- warp ----------------------------------------------------------------------------------

TEST_CASE("warpAttenuation is EQ 64 with both branches of k", "[deform]") {
    CHECK(warpAttenuation(0.5, 0.0) == Approx(0.5));
    CHECK(warpAttenuation(0.5, 1.0) == Approx(0.75));    // 1 - 0.5^2
    CHECK(warpAttenuation(0.5, 2.0) == Approx(0.875));   // 1 - 0.5^3
    CHECK(warpAttenuation(0.5, -1.0) == Approx(0.25));   // (1 - 0.5)^2
    CHECK(warpAttenuation(0.25, -2.0) == Approx(std::pow(0.75, 3.0)));
    CHECK(warpAttenuation(0.0, 3.0) == 1.0);
    CHECK(warpAttenuation(0.0, -3.0) == 1.0);
    CHECK(warpAttenuation(1.0, 3.0) == 0.0);
    CHECK(warpAttenuation(1.0, -3.0) == 0.0);
    CHECK(warpAttenuation(2.0, 1.0) == 0.0);  // clamped
    for (double x : {0.1, 0.3, 0.7, 0.9}) {
        // Continuous in k at 0, and the branches mirror each other.
        CHECK(warpAttenuation(x, -1e-9) == Approx(warpAttenuation(x, 0.0)).epsilon(1e-7));
        for (double k : {0.5, 1.0, 3.0})
            CHECK(warpAttenuation(x, k) == Approx(1.0 - warpAttenuation(1.0 - x, -k)).margin(1e-14));
    }
    CHECK_THROWS_WITH(warpAttenuation(0.5, std::nan("")), has("warpAttenuation: k must be finite"));
    CHECK_THROWS_WITH(warpAttenuation(std::nan(""), 1.0), has("warpAttenuation: x must be a number"));
}

TEST_CASE("warp by hops attenuates with the hop count (EQ 64)", "[deform]") {
    const Mesh m = planeGrid(2.0, 2.0, 8, 8);
    const std::size_t seed = 4 * 9 + 4;  // centre vertex
    const std::vector<int> h = hopsFrom(m, seed);
    const dvec3 disp(0.0, 0.5, 0.0);
    for (int n : {0, 1, 3}) {
        for (double k : {0.0, 2.0, -2.0}) {
            WarpOptions o;
            o.hops = n;
            o.k = k;
            const auto w = warpWeights(m, seed, o);
            const auto out = warp(m, seed, disp, o);
            REQUIRE(w.size() == m.positions.size());
            for (std::size_t i = 0; i < w.size(); ++i) {
                const double x = static_cast<double>(h[i]) / (n + 1);
                const double s = h[i] > n ? 0.0 : (k >= 0 ? 1 - std::pow(x, k + 1) : std::pow(1 - x, 1 - k));
                INFO("n " << n << " k " << k << " vertex " << i << " hops " << h[i]);
                CHECK(w[i] == Approx(s).margin(1e-14));
                CHECK_VEC_NEAR(out[i], m.positions[i] + s * disp, 1e-14);
            }
        }
    }
    // The input is not modified and the seed moves by the full displacement.
    const auto out = warp(m, seed, disp);
    CHECK_VEC_NEAR(out[seed], m.positions[seed] + disp, 1e-15);
}

TEST_CASE("warp within a radius: euclidean and along edges", "[deform]") {
    const Mesh m = planeGrid(1.0, 1.0, 4, 4);  // 25 vertices, spacing 0.25
    const std::size_t n = m.positions.size(), seed = 0;
    // Euclidean: x = d / r.
    WarpOptions o;
    o.metric = WarpMetric::Euclidean;
    o.radius = 0.6;
    o.k = 1.0;
    auto w = warpWeights(m, seed, o);
    for (std::size_t i = 0; i < n; ++i) {
        const double d = th::dist(m.positions[i], m.positions[seed]);
        CHECK(w[i] == Approx(d < 0.6 ? 1 - std::pow(d / 0.6, 2.0) : 0.0).margin(1e-14));
    }
    // Bare points give the same.
    const auto wp = warpWeights(m.positions, seed, 0.6, 1.0);
    for (std::size_t i = 0; i < n; ++i) CHECK(wp[i] == w[i]);
    // Along edges: Floyd-Warshall shortest paths.
    std::vector<double> D(n * n, std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < n; ++i) D[i * n + i] = 0;
    for (const Triangle& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
            const auto a = t[e], b = t[(e + 1) % 3];
            const double l = th::dist(m.positions[a], m.positions[b]);
            D[a * n + b] = std::min(D[a * n + b], l);
            D[b * n + a] = std::min(D[b * n + a], l);
        }
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j) D[i * n + j] = std::min(D[i * n + j], D[i * n + k] + D[k * n + j]);
    o.metric = WarpMetric::Edges;
    o.radius = 0.8;
    o.k = -1.0;
    w = warpWeights(m, seed, o);
    int moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = D[seed * n + i];
        CHECK(w[i] == Approx(d < 0.8 ? std::pow(1 - d / 0.8, 2.0) : 0.0).margin(1e-12));
        moved += w[i] > 0;
    }
    CHECK(moved > 3);
}

TEST_CASE("warp rejects bad input with messages", "[deform]") {
    const Mesh m = planeGrid(1.0, 1.0, 2, 2);
    CHECK_THROWS_AS(warp(m, 9, dvec3(1, 0, 0)), InvalidArgument);
    CHECK_THROWS_WITH(warp(m, 9, dvec3(1, 0, 0)), has("warp: seed must be a vertex index < 9 (got 9)"));
    CHECK_THROWS_WITH(warp(m, 0, dvec3(std::nan(""), 0, 0)), has("warp: displacement must have finite coordinates within +-1e150"));
    Mesh empty;
    empty.positions = {dvec3(0.0)};
    CHECK_THROWS_WITH(warp(empty, 0, dvec3(1, 0, 0)), has("triangles must hold at least one triangle"));
    WarpOptions o;
    o.hops = -1;
    CHECK_THROWS_WITH(warp(m, 0, dvec3(1, 0, 0), o), has("warp: options.hops must be an integer in 0.."));
    o.hops = 1;
    o.k = std::numeric_limits<double>::infinity();
    CHECK_THROWS_WITH(warp(m, 0, dvec3(1, 0, 0), o), has("warp: options.k must be finite"));
    o.k = 0;
    o.metric = WarpMetric::Euclidean;
    o.radius = 0;
    CHECK_THROWS_WITH(warp(m, 0, dvec3(1, 0, 0), o), has("warp: options.radius must be a finite number > 0"));
    CHECK_THROWS_WITH(warp(std::vector<dvec3>{}, 0, dvec3(1, 0, 0), 1.0, 0.0), has("warp: points needs at least 1"));
    Mesh bad = m;
    bad.triangles[1][2] = 99;
    CHECK_THROWS_WITH(warp(bad, 0, dvec3(1, 0, 0)), has("triangles[1] has index 99"));
}

// ---- grid ----------------------------------------------------------------------------------

TEST_CASE("grid deformation: rest grid reproduces, EQ 65's example, affine maps reproduced", "[deform]") {
    GridDeformer g(dvec2(-1, 2), dvec2(4, 3), 4, 3);
    const auto pts = th::randomPoints2(50, 3, 1.0);
    std::vector<dvec2> inside;
    for (auto p : pts) inside.push_back(dvec2(-1 + 4 * (p.x + 1) / 2, 2 + 3 * (p.y + 1) / 2));
    auto out = g.deform(inside);
    for (std::size_t i = 0; i < inside.size(); ++i) CHECK(len2(out[i] - inside[i]) < 1e-13);
    CHECK(g.restVertex(4, 3) == dvec2(3, 5));

    // EQ 65: u = 0.4, v = 0.3 in one cell gives weights 0.42, 0.18, 0.28, 0.12.
    GridDeformer one(dvec2(0, 0), dvec2(1, 1), 1, 1);
    const dvec2 P00(0.1, -0.2), P10(2, 0.3), P01(-0.5, 1.5), P11(1.7, 2.2);
    one.setVertex(0, 0, P00);
    one.setVertex(1, 0, P10);
    one.setVertex(0, 1, P01);
    one.setVertex(1, 1, P11);
    const dvec2 e = 0.6 * 0.7 * P00 + 0.6 * 0.3 * P01 + 0.4 * 0.7 * P10 + 0.4 * 0.3 * P11;
    CHECK(len2(one.map(dvec2(0.4, 0.3)) - e) < 1e-15);

    // An affine map of every vertex maps every inside point by the same affine map.
    auto A = [](dvec2 p) { return dvec2(1.5 * p.x - 0.4 * p.y + 2, 0.3 * p.x + 0.8 * p.y - 1); };
    std::vector<dvec2> verts;
    for (int j = 0; j <= 3; ++j)
        for (int i = 0; i <= 4; ++i) verts.push_back(A(g.restVertex(i, j)));
    g.setVertices(verts);
    g.embed(inside);
    out = g.deformed();
    REQUIRE(out.size() == inside.size());
    for (std::size_t i = 0; i < inside.size(); ++i) CHECK(len2(out[i] - A(inside[i])) < 1e-12);
    g.reset();
    CHECK(len2(g.deformed()[7] - inside[7]) < 1e-13);
}

TEST_CASE("grid deformation is continuous across cells; outside points kept or extrapolated", "[deform]") {
    GridDeformer g(dvec2(0, 0), dvec2(3, 2), 3, 2);
    th::Rng r(11);
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 3; ++i) g.setVertex(i, j, g.restVertex(i, j) + dvec2(r.uniform(-0.3, 0.3), r.uniform(-0.3, 0.3)));
    // Across the line x = 1 and y = 1 (cell edges) the map is continuous.
    for (double t : {0.1, 0.5, 1.3, 1.9}) {
        CHECK(len2(g.map(dvec2(1 - 1e-9, t)) - g.map(dvec2(1 + 1e-9, t))) < 1e-8);
        CHECK(len2(g.map(dvec2(t, 1 - 1e-9)) - g.map(dvec2(t, 1 + 1e-9))) < 1e-8);
    }
    // A grid vertex maps to its moved position.
    CHECK(len2(g.map(g.restVertex(2, 1)) - g.vertex(2, 1)) < 1e-14);
    CHECK(len2(g.map(g.restVertex(3, 2)) - g.vertex(3, 2)) < 1e-14);  // far corner is inside
    // Outside: kept.
    CHECK(g.map(dvec2(-1, 0.5)) == dvec2(-1, 0.5));
    // Extrapolated: the border cell's bilinear map continued (linear in u along the row).
    GridDeformer x(dvec2(0, 0), dvec2(3, 2), 3, 2, GridOutside::Extrapolate);
    x.setVertices(g.vertices());
    const dvec2 a = x.map(dvec2(0, 0.5)), b = x.map(dvec2(0.5, 0.5)), c = x.map(dvec2(-0.5, 0.5));
    CHECK(len2(c - (2.0 * a - b)) < 1e-13);
}

TEST_CASE("grid deformer rejects bad input with messages", "[deform]") {
    CHECK_THROWS_WITH(GridDeformer(dvec2(0), dvec2(0, 1), 2, 2), has("gridDeformer: size must be finite and > 0"));
    CHECK_THROWS_WITH(GridDeformer(dvec2(0), dvec2(1, 1), 0, 2), has("gridDeformer: cellsX must be an integer in 1..1024"));
    CHECK_THROWS_WITH(GridDeformer(dvec2(0), dvec2(1, 1), 2, 2000), has("cellsY must be an integer in 1..1024 (got 2000)"));
    CHECK_THROWS_WITH(GridDeformer(dvec2(std::nan(""), 0), dvec2(1, 1), 2, 2), has("gridDeformer: origin must have finite coordinates within +-1e150"));
    GridDeformer g(dvec2(0), dvec2(1, 1), 2, 2);
    CHECK_THROWS_WITH(g.setVertex(3, 0, dvec2(0)), has("GridDeformer.setVertex: i must be an integer in 0..2 (got 3)"));
    CHECK_THROWS_WITH(g.setVertex(0, 0, dvec2(INFINITY, 0)), has("GridDeformer.setVertex: p must have finite coordinates within +-1e150"));
    CHECK_THROWS_WITH(g.setVertices(std::vector<dvec2>(8)), has("vertices must hold (cellsX + 1) (cellsY + 1) = 9 points (got 8)"));
    CHECK_THROWS_WITH(g.deform({dvec2(0), dvec2(NAN, 0)}), has("GridDeformer.deform: points[1] has a NaN"));
}

// ---- polyline ------------------------------------------------------------------------------

TEST_CASE("polyline deformation: reproduction, rigid motion, stretch of one segment", "[deform]") {
    const std::vector<dvec2> line{{0, 0}, {2, 0.5}, {3, 2}, {5, 2.5}, {6, 1}};
    PolylineDeformer d(line);
    const auto pts = th::randomPoints2(200, 5, 3.0);
    std::vector<dvec2> figure;
    for (auto p : pts) figure.push_back(dvec2(3 + p.x * 1.2, 1.2 + p.y * 0.4));
    auto same = d.deform(figure, line);
    for (std::size_t i = 0; i < figure.size(); ++i) CHECK(len2(same[i] - figure[i]) < 1e-11);

    // A rotated and translated polyline moves the figure rigidly.
    const double c = std::cos(0.7), s = std::sin(0.7);
    auto R = [&](dvec2 p) { return dvec2(c * p.x - s * p.y + 4, s * p.x + c * p.y - 1); };
    std::vector<dvec2> moved;
    for (auto p : line) moved.push_back(R(p));
    auto out = d.deform(figure, moved);
    for (std::size_t i = 0; i < figure.size(); ++i) CHECK(len2(out[i] - R(figure[i])) < 1e-10);

    // One straight segment (perpendicular ends): stretching it to length 3 along x scales the
    // along coordinate and keeps the offset.
    PolylineDeformer one({{0, 0}, {1, 0}});
    const auto stretched = one.deform({dvec2(0.25, 0.5), dvec2(-0.5, -1), dvec2(2, 0.1)}, {{0, 0}, {3, 0}});
    CHECK(len2(stretched[0] - dvec2(0.75, 0.5)) < 1e-14);
    CHECK(len2(stretched[1] - dvec2(-1.5, -1)) < 1e-14);
    CHECK(len2(stretched[2] - dvec2(6, 0.1)) < 1e-14);
    const auto rc = one.locate(dvec2(0.25, -0.5));
    CHECK(rc.segment == 0);
    CHECK(rc.along == Approx(0.25));
    CHECK(rc.offset == Approx(-0.5));
}

TEST_CASE("polyline regions are cut by bisectors and the map is continuous across them", "[deform]") {
    const std::vector<dvec2> line{{0, 0}, {2, 0}, {3, 1.5}};
    PolylineDeformer d(line);
    const auto b = d.boundaries();
    REQUIRE(b.size() == 3);
    // End perpendiculars and the interior bisector (equal angles with both segment normals).
    CHECK(len2(b[0] - dvec2(0, 1)) < 1e-15);
    const dvec2 t1 = glm::normalize(dvec2(1, 1.5));
    const dvec2 n1(-t1.y, t1.x);
    CHECK(glm::dot(b[1], dvec2(0, 1)) == Approx(glm::dot(b[1], n1)));
    // Points on either side of the bisector at vertex 1, at several offsets.
    const std::vector<dvec2> bent{{0.5, -0.3}, {2.1, 0.4}, {2.4, 2.2}};
    const dvec2 m = glm::normalize(dvec2(1, 0) + t1);  // across the bisector
    for (double off : {-0.6, -0.2, 0.3, 0.7}) {
        const dvec2 q = line[1] + off * b[1];
        const auto lo = d.locate(q - 1e-9 * m), hi = d.locate(q + 1e-9 * m);
        CHECK(lo.segment == 0);
        CHECK(hi.segment == 1);
        CHECK(lo.along == Approx(1.0).margin(1e-6));
        CHECK(hi.along == Approx(0.0).margin(1e-6));
        CHECK(lo.offset == Approx(hi.offset).margin(1e-6));  // equidistant from both lines
        const auto out = d.deform({q - 1e-9 * m, q + 1e-9 * m}, bent);
        CHECK(len2(out[0] - out[1]) < 1e-7);
    }
    // Embedded points rebuild the same as one-shot deform.
    const std::vector<dvec2> fig{{1, 0.2}, {2.5, 0.9}, {0.3, -0.4}};
    d.embed(fig);
    const auto e = d.deformed(bent), f = d.deform(fig, bent);
    for (int i = 0; i < 3; ++i) CHECK(len2(e[i] - f[i]) < 1e-15);
}

TEST_CASE("polyline deformer rejects bad input with messages", "[deform]") {
    CHECK_THROWS_WITH(PolylineDeformer({dvec2(0)}), has("polylineDeformer: polyline needs at least 2 vertices (got 1)"));
    CHECK_THROWS_WITH(PolylineDeformer({dvec2(0), dvec2(1, 0), dvec2(1, 0)}), has("polyline[1] and [2] must be distinct"));
    CHECK_THROWS_WITH(PolylineDeformer({dvec2(0), dvec2(1, 0), dvec2(0.5, 0)}), has("polyline[1] turns back by 180 degrees"));
    CHECK_THROWS_WITH(PolylineDeformer({dvec2(0), dvec2(NAN, 0)}), has("polyline[1] has a NaN"));
    PolylineDeformer d({dvec2(0), dvec2(1, 0), dvec2(2, 1)});
    CHECK_THROWS_WITH(d.deform({dvec2(0.5, 0.5)}, {dvec2(0), dvec2(1, 0)}),
                      has("newPolyline must have the rest polyline's 3 vertices (got 2)"));
    CHECK_THROWS_WITH(d.deform({dvec2(0.5, 0.5)}, {dvec2(0), dvec2(0), dvec2(1, 1)}), has("newPolyline[0] and [1] must be distinct"));
    CHECK_THROWS_WITH(d.deform({dvec2(NAN, 0.5)}, {dvec2(0), dvec2(1, 0), dvec2(2, 1)}), has("points[0] has a NaN"));
}

// ---- taper / twist --------------------------------------------------------------------------

TEST_CASE("taper scales across the axis by the profile; smooth profile is monotone", "[deform]") {
    Taper t;
    t.profile = {{-1, 2.0}, {1.5, 0.5}};
    const auto v = box(5);
    const auto out = taper(v, t);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double z = v[i].z;
        const double f = z <= -1 ? 2.0 : z >= 1.5 ? 0.5 : 2.0 + (z + 1) / 2.5 * (0.5 - 2.0);
        CHECK_VEC_NEAR(out[i], dvec3(f * v[i].x, f * v[i].y, z), 1e-14);
    }
    // About a tilted axis through an offset origin: the same, rotated.
    const Rot R = tilted();
    Taper tt = t;
    tt.axis.axis = R(dvec3(0, 0, 1)) * 3.0;  // normalized inside
    tt.axis.origin = dvec3(0.5, -1, 2);
    std::vector<dvec3> rv;
    for (auto p : v) rv.push_back(R(p) + tt.axis.origin);
    const auto rout = taper(rv, tt);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(rout[i], R(out[i]) + tt.axis.origin, 1e-13);

    Taper s;
    s.interpolation = ProfileInterpolation::Smooth;
    s.profile = {{0, 1}, {1, 0.9}, {2, 0.2}, {3, 0.1}, {4, 0.1}};
    double prev = 2.0;
    for (int i = 0; i <= 400; ++i) {
        const double a = i / 100.0, f = taperProfile(s, a);
        CHECK(f <= prev + 1e-15);  // non-increasing keys: non-increasing profile
        CHECK(f >= 0.1 - 1e-15);
        prev = f;
    }
    for (const auto& k : s.profile) CHECK(taperProfile(s, k.x) == Approx(k.y).margin(1e-15));
    CHECK(taperProfile(s, -5) == 1.0);
    // C1 at an interior key.
    const double h = 1e-6;
    CHECK((taperProfile(s, 1 + h) - taperProfile(s, 1)) / h == Approx((taperProfile(s, 1) - taperProfile(s, 1 - h)) / h).margin(1e-4));
}

TEST_CASE("twist rotates about the axis by rate * axial coordinate", "[deform]") {
    Twist t;
    t.rate = 0.8;
    const auto v = box(5);
    const auto out = twist(v, t);
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double th = 0.8 * v[i].z;
        CHECK_VEC_NEAR(out[i], dvec3(v[i].x * std::cos(th) - v[i].y * std::sin(th), v[i].x * std::sin(th) + v[i].y * std::cos(th), v[i].z), 1e-14);
    }
    const Rot R = tilted();
    Twist tt = t;
    tt.axis.axis = R(dvec3(0, 0, 1));
    tt.axis.origin = dvec3(1, 2, 3);
    std::vector<dvec3> rv;
    for (auto p : v) rv.push_back(R(p) + tt.axis.origin);
    const auto rout = twist(rv, tt);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(rout[i], R(out[i]) + tt.axis.origin, 1e-13);
}

// ---- bend ----------------------------------------------------------------------------------

TEST_CASE("bend puts the axis on a circle, keeps its length, C0 and C1 at the limits", "[deform]") {
    Bend b;
    b.rate = 0.9;
    b.center = 0.2;
    b.regionMin = -0.5;
    b.regionMax = 1.5;
    // The axis in the region: Y = sin(theta)/k + y0, Z = (1 - cos(theta))/k.
    for (double y : {-0.5, 0.0, 0.7, 1.5}) {
        const double th = 0.9 * (y - 0.2);
        CHECK_VEC_NEAR(bend({dvec3(0, y, 0)}, b)[0], dvec3(0, std::sin(th) / 0.9 + 0.2, (1 - std::cos(th)) / 0.9), 1e-14);
    }
    // Off-axis in the region: the point sits at radius 1/k - z from the bend centre (y0, 1/k).
    const dvec3 p = bend({dvec3(0.3, 1.0, 0.25)}, b)[0];
    CHECK(p.x == 0.3);
    CHECK(std::hypot(p.y - 0.2, p.z - 1 / 0.9) == Approx(1 / 0.9 - 0.25));

    // Length of the bent axis from y = -2 to 3 (through both limits): unchanged.
    const int N = 20000;
    std::vector<dvec3> axis;
    for (int i = 0; i <= N; ++i) axis.emplace_back(0, -2 + 5.0 * i / N, 0);
    const auto bent = bend(axis, b);
    double L = 0;
    for (int i = 0; i < N; ++i) L += th::dist(bent[i + 1], bent[i]);
    CHECK(L == Approx(5.0).epsilon(1e-8));
    // Speed 1 everywhere along the axis (finite differences).
    for (int i = 0; i < N; i += 997) CHECK(th::dist(bent[i + 1], bent[i]) * N / 5.0 == Approx(1.0).epsilon(1e-6));

    // C0 and C1 across ymin and ymax, on and off the axis.
    const double h = 1e-5;
    for (double lim : {b.regionMin, b.regionMax})
        for (dvec3 q : {dvec3(0, 0, 0), dvec3(0.4, 0, -0.3), dvec3(-0.2, 0, 0.5)}) {
            auto at = [&](double y) { return bend({dvec3(q.x, y, q.z)}, b)[0]; };
            const dvec3 below = at(lim - 1e-12), above = at(lim + 1e-12), on = at(lim);
            CHECK_VEC_NEAR(below, on, 1e-11);
            CHECK_VEC_NEAR(above, on, 1e-11);
            const dvec3 dl = (on - at(lim - h)) / h, dr = (at(lim + h) - on) / h;
            if (q.z == 0.0) {
                CHECK_VEC_NEAR(dl, dr, 1e-4);  // C1 on the axis
            } else {
                // Off the axis the region stretches fibres by (1 - k z) (Barr's bend is an
                // isometry on the axis only): the direction is continuous (G1), the speed
                // jumps from 1 - k z to 1, as the closed form says.
                CHECK_VEC_NEAR(glm::normalize(dl), glm::normalize(dr), 1e-4);
                const bool inside = lim == b.regionMin ? false : true;
                const double inner = 1 - b.rate * q.z;
                CHECK(th::norm(inside ? dl : dr) == Approx(inner).epsilon(1e-4));
                CHECK(th::norm(inside ? dr : dl) == Approx(1.0).epsilon(1e-4));
            }
        }
    // Outside the region: straight, along the end tangent (cos theta, sin theta).
    const double thMax = 0.9 * (1.5 - 0.2);
    const dvec3 e = bend({dvec3(0, 1.5, 0)}, b)[0], beyond = bend({dvec3(0, 2.5, 0)}, b)[0];
    CHECK_VEC_NEAR(beyond - e, dvec3(0, std::cos(thMax), std::sin(thMax)), 1e-14);
}

TEST_CASE("bend: rate 0 is the identity, small rates converge, any axis by rotation, chains", "[deform]") {
    const auto v = box(4);
    Bend b0;
    b0.regionMin = -1;
    b0.regionMax = 1;
    const auto id = bend(v, b0);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(id[i], v[i], 1e-15);
    Bend tiny = b0;
    tiny.rate = 1e-9;
    const auto t = bend(v, tiny);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(t[i], v[i], 1e-8);

    Bend b;
    b.rate = -1.3;  // bends towards -z
    b.center = 0.5;
    b.regionMin = 0.0;
    b.regionMax = 1.0;
    const auto out = bend(v, b);
    CHECK(bend({dvec3(0, 1, 0)}, b)[0].z < 0);
    const Rot R = tilted();
    Bend rb = b;
    rb.axis.axis = R(dvec3(0, 1, 0));
    rb.direction = R(dvec3(0, 0, 1)) + 0.7 * rb.axis.axis;  // made perpendicular inside
    rb.axis.origin = dvec3(-1, 0.5, 2);
    std::vector<dvec3> rv;
    for (auto p : v) rv.push_back(R(p) + rb.axis.origin);
    const auto rout = bend(rv, rb);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(rout[i], R(out[i]) + rb.axis.origin, 1e-13);

    // A chain is the steps in sequence.
    Taper tp;
    tp.profile = {{-1, 1.2}, {2, 0.6}};
    tp.axis.axis = dvec3(0, 1, 0);
    Twist tw;
    tw.rate = 0.5;
    tw.axis.axis = dvec3(0, 1, 0);
    GlobalDeformation chain({tp, tw});
    chain.then(b);
    const auto seq = bend(twist(taper(v, tp), tw), b);
    const auto ch = chain.apply(v);
    for (std::size_t i = 0; i < v.size(); ++i) CHECK_VEC_NEAR(ch[i], seq[i], 1e-15);
    CHECK(chain.steps().size() == 3);
}

TEST_CASE("global deformations reject bad input with messages", "[deform]") {
    const std::vector<dvec3> v{dvec3(0), dvec3(1, 2, 3)};
    Taper t;
    t.axis.axis = dvec3(0);
    CHECK_THROWS_WITH(taper(v, t), has("taper: axis must be a non-zero direction"));
    t = Taper{};
    t.profile = {};
    CHECK_THROWS_WITH(taper(v, t), has("taper: profile needs at least 1 key (got 0)"));
    t.profile = {{0, 1}, {0, 2}};
    CHECK_THROWS_WITH(taper(v, t), has("taper: profile keys must have strictly increasing axis coordinates"));
    t.profile = {{0, NAN}};
    CHECK_THROWS_WITH(taper(v, t), has("taper: profile[0] must be finite"));
    CHECK_THROWS_WITH(taper({dvec3(NAN)}, Taper{}), has("taper: vertices[0] has a NaN"));
    Twist w;
    w.rate = INFINITY;
    CHECK_THROWS_WITH(twist(v, w), has("twist: rate must be finite"));
    w = Twist{};
    w.axis.origin = dvec3(NAN);
    CHECK_THROWS_WITH(twist(v, w), has("twist: origin must have finite coordinates within +-1e150"));
    Bend b;
    b.direction = dvec3(0, 2, 0);
    CHECK_THROWS_WITH(bend(v, b), has("bend: direction must not be parallel to the axis"));
    b = Bend{};
    b.regionMin = 1;
    b.regionMax = 0;
    CHECK_THROWS_WITH(bend(v, b), has("bend: region must be [min, max] with min <= max (got [1, 0])"));
    b = Bend{};
    b.center = NAN;
    CHECK_THROWS_WITH(bend(v, b), has("bend: center must be finite"));
    Bend bad;
    bad.rate = NAN;
    CHECK_THROWS_WITH(GlobalDeformation({Twist{}, bad}), has("GlobalDeformation: steps[1]: rate must be finite"));
    // Empty vertex lists are fine (nothing to move).
    CHECK(taper({}, Taper{}).empty());
}
