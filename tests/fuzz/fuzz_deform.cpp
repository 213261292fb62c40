// fuzz_deform: warps (hops, Euclidean, along edges; on meshes and bare points), the grid
// deformer (any size, cell counts, moved vertices, outside rule), the polyline deformer
// (locate, remap, embed) and Barr's taper, twist and bend alone and in sequence.
// Checks on a normal return: outputs finite; warp weights in [0, 1] with 1 at the seed; an
// unmoved grid and an unchanged polyline reproduce their points; twist keeps the distance
// to its axis and the axial coordinate.
#include <algorithm>
#include <cmath>

#include "inbetween/deform.hpp"
#include "mesh_input.hpp"

using namespace inbetween;
using glm::dvec2;
using glm::dvec3;

namespace {

double scaleOf(const std::vector<dvec2>& v) {
    double s = 0.0;
    for (const dvec2& p : v) s = std::max(s, glm::length(p));
    return s;
}

void fuzzWarp(fuzz::Input& in) {
    WarpOptions o;
    o.metric = static_cast<WarpMetric>(in.choice(3));
    o.hops = in.wild(0, 1000000, 12);
    o.radius = in.positive();
    o.k = in.number();
    const dvec3 displacement = in.vec3();
    std::vector<double> w;
    std::vector<dvec3> moved, positions;
    std::size_t seed = 0;
    if (in.flag()) {
        const Mesh m = fuzz::anyMesh(in);
        positions = m.positions;
        seed = in.choice(m.positions.size() + 2);
        w = warpWeights(m, seed, o);
        moved = warp(m, seed, displacement, o);
    } else {
        positions = in.points3(in.choice(40));
        seed = in.choice(positions.size() + 2);
        w = warpWeights(positions, seed, o.radius, o.k);
        moved = warp(positions, seed, displacement, o.radius, o.k);
    }
    FUZZ_CHECK(w.size() == positions.size() && moved.size() == positions.size());
    for (std::size_t i = 0; i < w.size(); ++i) {
        FUZZ_CHECK(w[i] >= 0.0 && w[i] <= 1.0);
        FUZZ_CHECK(fuzz::finite(moved[i]));
    }
    FUZZ_CHECK(w[seed] == 1.0);
    const double x = in.number(), k = in.number();
    fuzz::tries([&] {
        const double s = warpAttenuation(x, k);
        FUZZ_CHECK(std::isfinite(s) && s >= 0.0 && s <= 1.0);
    });
}

void fuzzGrid(fuzz::Input& in) {
    const dvec2 origin = in.vec2(), size = {in.positive(), in.positive()};
    const int nx = in.wild(1, 1024, 12), ny = in.wild(1, 1024, 12);
    GridDeformer g(origin, size, nx, ny, static_cast<GridOutside>(in.choice(2)));
    const std::vector<dvec2> points = in.points2(in.choice(24));
    // At rest every point inside the grid maps to itself, and so does every point outside
    // with Keep (extrapolation far from a small grid is round-off amplified, not checked).
    const std::vector<dvec2> rest = g.deform(points);
    const double scale = scaleOf(points) + glm::length(origin) + glm::length(size);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const dvec2 p = points[i];
        const bool inside = p.x >= origin.x && p.y >= origin.y && p.x <= origin.x + size.x && p.y <= origin.y + size.y;
        if (inside) FUZZ_CHECK(glm::length(rest[i] - p) <= 1e-9 * (scale + 1.0));
        else if (g.outside() == GridOutside::Keep) FUZZ_CHECK(rest[i] == p);
    }
    g.embed(points);
    for (std::size_t k = in.choice(6); k > 0; --k)
        fuzz::tries([&] { g.setVertex(in.count(-1, nx + 1), in.count(-1, ny + 1), in.vec2()); });
    const std::vector<dvec2> moved = g.deformed();
    FUZZ_CHECK(moved.size() == points.size() && fuzz::allFinite(moved));
    FUZZ_CHECK(fuzz::allFinite(g.deform(points)));
    g.reset();
    FUZZ_CHECK(g.vertices().size() == static_cast<std::size_t>(nx + 1) * (ny + 1));
}

void fuzzPolyline(fuzz::Input& in) {
    const std::vector<dvec2> line = in.points2(in.choice(12));
    const PolylineDeformer d(line);
    const std::vector<dvec2> points = in.points2(in.choice(24));
    const std::vector<PolylineCoord> coords = d.locate(points);
    for (const PolylineCoord& c : coords) FUZZ_CHECK(c.segment >= 0 && c.segment + 1 < static_cast<int>(line.size()));
    for (const dvec2& b : d.boundaries()) FUZZ_CHECK(std::fabs(glm::length(b) - 1.0) <= 1e-9);
    // The rest polyline reproduces every point.
    const std::vector<dvec2> same = d.remap(coords, line);
    const double scale = scaleOf(points) + scaleOf(line);
    for (std::size_t i = 0; i < points.size(); ++i)
        FUZZ_CHECK(glm::length(same[i] - points[i]) <= 1e-8 * (scale + 1.0));
    std::vector<dvec2> moved = line;
    for (dvec2& p : moved) p += in.vec2() / 4.0;
    fuzz::tries([&] { FUZZ_CHECK(fuzz::allFinite(d.deform(points, moved))); });
}

DeformAxis axis(fuzz::Input& in) {
    DeformAxis a;
    if (in.flag()) a.axis = in.vec3();
    if (in.flag()) a.origin = in.vec3();
    return a;
}

GlobalDeformation::Step step(fuzz::Input& in) {
    switch (in.choice(3)) {
        case 0: {
            Taper t;
            t.axis = axis(in);
            t.profile.clear();
            const std::vector<double> a = in.increasing(in.choice(6), in.number());
            for (double x : a) t.profile.emplace_back(x, in.number());
            t.interpolation = static_cast<ProfileInterpolation>(in.choice(2));
            return t;
        }
        case 1: {
            Twist t;
            t.axis = axis(in);
            t.rate = in.number();
            return t;
        }
        default: {
            Bend b;
            b.axis = axis(in);
            b.direction = in.flag() ? dvec3(0, 0, 1) : in.vec3();
            b.rate = in.number();
            b.center = in.number();
            if (in.flag()) b.regionMin = in.number();
            if (in.flag()) b.regionMax = in.number();
            return b;
        }
    }
}

void fuzzGlobal(fuzz::Input& in) {
    const std::vector<dvec3> v = in.points3(in.choice(24));
    const GlobalDeformation::Step s = step(in);
    if (const Twist* t = std::get_if<Twist>(&s)) {
        const std::vector<dvec3> out = twist(v, *t);
        // The unit axis, scaled first so that tiny axes normalize too.
        const dvec3 big = t->axis.axis / std::max({std::fabs(t->axis.axis.x), std::fabs(t->axis.axis.y),
                                                  std::fabs(t->axis.axis.z)});
        const dvec3 a = glm::normalize(big);
        for (std::size_t i = 0; i < v.size(); ++i) {
            FUZZ_CHECK(fuzz::finite(out[i]));
            const dvec3 p = v[i] - t->axis.origin, q = out[i] - t->axis.origin;
            // Round-off of the absolute coordinates: out[i] is about |origin| + |p| in size.
            const double scale = glm::length(p) + glm::length(t->axis.origin) + 1.0;
            FUZZ_CHECK(std::fabs(glm::dot(p, a) - glm::dot(q, a)) <= 1e-9 * scale);
            FUZZ_CHECK(std::fabs(glm::length(p - glm::dot(p, a) * a) - glm::length(q - glm::dot(q, a) * a)) <=
                       1e-9 * scale);
        }
    } else if (const Taper* t = std::get_if<Taper>(&s)) {
        FUZZ_CHECK(fuzz::allFinite(taper(v, *t)));
        const double a = in.number();
        fuzz::tries([&] { FUZZ_CHECK(std::isfinite(taperProfile(*t, a))); });
    } else {
        FUZZ_CHECK(fuzz::allFinite(bend(v, std::get<Bend>(s))));
    }
    GlobalDeformation g;
    g.then(s);
    for (std::size_t k = in.choice(4); k > 0; --k) g.then(step(in));
    FUZZ_CHECK(fuzz::allFinite(g.apply(v)));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        switch (in.choice(4)) {
            case 0: fuzzWarp(in); return;
            case 1: fuzzGrid(in); return;
            case 2: fuzzPolyline(in); return;
            default: fuzzGlobal(in); return;
        }
    });
}
