// fuzz_surface: SurfaceMesh on any checked mesh, closest-point queries, the plane-cut path
// between two points (with or without a given normal) and the downhill path.
// Checks on a normal return: the closest point is no farther than any vertex and its
// barycentric coordinates reproduce it; every path point is finite and on the mesh; the
// reported length is the polyline's; a downhill path never climbs against gravity; the
// step count respects the limit.
#include <algorithm>
#include <cmath>

#include "inbetween/surface.hpp"
#include "mesh_input.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

// A point on the mesh (a triangle and barycentric weights), or a raw point.
dvec3 pickPoint(fuzz::Input& in, const Mesh& m) {
    if (in.byte() == 0xFF) return in.vec3();
    const Triangle& t = m.triangles[in.choice(256) % m.triangles.size()];
    double a = in.unit(), b = in.unit();
    if (!(a >= 0 && a <= 1)) a = 0.5;
    if (!(b >= 0 && b <= 1)) b = 0.5;
    if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
    return m.positions[t[0]] + a * (m.positions[t[1]] - m.positions[t[0]]) +
           b * (m.positions[t[2]] - m.positions[t[0]]);
}

void checkPath(const SurfaceMesh& sm, const SurfacePath& p, double tolerance, std::size_t maxSteps) {
    FUZZ_CHECK(!p.points.empty() && p.faces.size() == p.points.size());
    FUZZ_CHECK(fuzz::allFinite(p.points) && std::isfinite(p.length));
    double length = 0.0;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
        FUZZ_CHECK(p.faces[i] < sm.mesh().triangles.size());
        if (i > 0) length += glm::length(p.points[i] - p.points[i - 1]);
        FUZZ_CHECK(sm.closestPoint(p.points[i]).distance <= 2.0 * tolerance * sm.size() + 1e-300);
    }
    FUZZ_CHECK(std::fabs(length - p.length) <= 1e-9 * (length + sm.size()));
    FUZZ_CHECK(p.steps <= maxSteps);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        Mesh raw = fuzz::anyMesh(in);
        const SurfaceMesh sm(std::move(raw), "fuzz");
        const Mesh& m = sm.mesh();
        FUZZ_CHECK(std::isfinite(sm.size()) && sm.size() >= 0.0);

        const dvec3 q = in.vec3();
        fuzz::tries([&] {
            const SurfaceHit hit = sm.closestPoint(q);
            FUZZ_CHECK(hit.triangle < m.triangles.size() && std::isfinite(hit.distance));
            for (const Triangle& t : m.triangles)  // the vertices on the mesh (not unused ones)
                for (auto v : t)
                    FUZZ_CHECK(hit.distance <= glm::length(q - m.positions[v]) * (1 + 1e-12) + 1e-12 * sm.size());
            const Triangle& t = m.triangles[hit.triangle];
            const dvec3 b = hit.barycentric;
            FUZZ_CHECK(std::fabs(b.x + b.y + b.z - 1.0) <= 1e-9);
            const dvec3 p = b.x * m.positions[t[0]] + b.y * m.positions[t[1]] + b.z * m.positions[t[2]];
            FUZZ_CHECK(glm::length(p - hit.point) <= 1e-9 * (sm.size() + glm::length(p)));
            const double r = in.positive();
            const auto near = sm.trianglesNear(q, r);
            FUZZ_CHECK(std::is_sorted(near.begin(), near.end()));
            if (const auto w = sm.closestWithin(q, r)) FUZZ_CHECK(w->distance <= r * (1 + 1e-12));
        });

        const dvec3 from = pickPoint(in, m);
        if (in.flag()) {
            const dvec3 to = pickPoint(in, m);
            SurfacePathOptions o;
            if (in.flag()) o.normal = in.vec3();
            o.tolerance = in.flag() ? 1e-5 : in.unit() / 10.0;
            o.maxSteps = static_cast<std::size_t>(in.wild(0, 1 << 30, 64));
            const SurfacePath p = surfacePath(sm, from, to, o);
            checkPath(sm, p, o.tolerance, o.maxSteps == 0 ? m.triangles.size() + 2 : o.maxSteps);
            // from == to leaves the plane undefined (a one-point path): its normal is not checked.
            FUZZ_CHECK(fuzz::finite(p.planePoint) && fuzz::finite(p.planeNormal));
            if (from != to) FUZZ_CHECK(std::fabs(glm::length(p.planeNormal) - 1.0) <= 1e-9);
        } else {
            DownhillOptions o;
            o.gravity = in.flag() ? dvec3(0, -1, 0) : in.vec3();
            o.tolerance = in.flag() ? 1e-5 : in.unit() / 10.0;
            o.maxSteps = static_cast<std::size_t>(in.wild(1, 1 << 30, 200));
            const SurfacePath p = downhillPath(sm, from, o);
            checkPath(sm, p, o.tolerance, o.maxSteps);
            const dvec3 g = o.gravity / std::max({std::fabs(o.gravity.x), std::fabs(o.gravity.y),
                                                  std::fabs(o.gravity.z)});
            for (std::size_t i = 1; i < p.points.size(); ++i)
                FUZZ_CHECK(glm::dot(p.points[i] - p.points[i - 1], g) >= -1e-9 * sm.size() * glm::length(g));
        }
    });
}
