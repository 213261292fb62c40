// fuzz_shape3d: the star kernel, sphere directions, star-shaped, axial-slice and
// sphere-mapping interpolators (any meshes: generated ones with moved vertices, raw ones),
// sphere maps and splits, and associateByDistance.
// Checks on a normal return: positions finite; sphere directions and sphere maps are unit
// vectors with the documented counts; a star-shaped kernel point has positive clearance;
// in-between meshes keep their triangles and index only their own vertices; an association
// has one fraction per pair, ascending from 0.
#include <algorithm>
#include <cmath>

#include "inbetween/shape3d.hpp"
#include "mesh_input.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

bool unitVectors(const std::vector<dvec3>& v) {
    for (const dvec3& p : v)
        if (!(std::fabs(glm::length(p) - 1.0) <= 1e-9)) return false;
    return true;
}

void checkMeshOut(const Mesh& m) {
    FUZZ_CHECK(fuzz::allFinite(m.positions));
    for (const Triangle& t : m.triangles)
        for (auto v : t) FUZZ_CHECK(v < m.positions.size());
}

Mesh shape(fuzz::Input& in) {
    Mesh m;
    switch (in.choice(6)) {
        case 0: {
            const double r = in.positive();
            const int spikes = in.wild(1, 64, 8);
            const double spike = in.unit();
            m = starShape(r, spikes, spike, in.wild(12, 2000002, 162));
            break;
        }
        case 1: {
            const double height = in.positive();
            const int seg = in.wild(3, 4096, 12);
            m = vase(height, seg, in.wild(2, 4096, 8));
            break;
        }
        case 2: { const double h = in.positive(); m = character(h, in.wild(12, 2000002, 162)); break; }
        case 3: { const double s = in.positive(); m = cube(s, in.wild(1, 512, 3)); break; }
        case 4: {
            const double r = in.positive();
            const int seg = in.wild(3, 4096, 10);
            m = uvSphere(r, seg, in.wild(2, 4096, 6));
            break;
        }
        default: return fuzz::anyMesh(in);
    }
    for (std::size_t k = in.choice(6); k > 0 && !m.positions.empty(); --k)
        m.positions[in.count(0, 65535) % m.positions.size()] += in.vec3() / 8.0;
    return m;
}

double tAt(fuzz::Input& in) {
    const double t = in.unit();
    return t >= 0.0 && t <= 1.0 ? t : in.number();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        switch (in.choice(6)) {
            case 0: {
                const int n = in.wild(12, 2000002, 2000);
                const Mesh d = sphereDirections(n);
                FUZZ_CHECK(unitVectors(d.positions));
                const std::size_t f = static_cast<std::size_t>(
                    std::max(1.0, std::round(std::sqrt((n - 2) / 10.0))));
                FUZZ_CHECK(d.positions.size() == 10 * f * f + 2 && d.triangles.size() == 20 * f * f);
                checkMeshOut(d);
                return;
            }
            case 1: {
                const Mesh m = shape(in);
                const KernelResult k = starKernel(m);
                FUZZ_CHECK(fuzz::finite(k.point) && std::isfinite(k.clearance));
                if (k.starShaped) FUZZ_CHECK(k.clearance > 0.0);
                const SphereMapOptions o{static_cast<SphereMapping>(in.choice(4))};
                fuzz::tries([&] {
                    const SphereMap s = sphereMap(m, o);
                    FUZZ_CHECK(s.positions.size() == m.positions.size() && unitVectors(s.positions));
                    FUZZ_CHECK(fuzz::finite(s.center) && s.mapping != SphereMapping::Auto);
                });
                return;
            }
            case 2: {
                const Mesh a = shape(in), b = shape(in);
                StarOptions o;
                o.directions = in.wild(12, 2000002, 400);
                const StarInterpolator s(a, b, o);
                const Mesh m = s.at(tAt(in));
                checkMeshOut(m);
                FUZZ_CHECK(m.positions.size() == s.vertexCount() && m.triangles == s.triangles());
                FUZZ_CHECK(fuzz::allFinite(s.radiiA()) && fuzz::allFinite(s.radiiB()));
                return;
            }
            case 3: {
                const Mesh a = shape(in), b = shape(in);
                AxialOptions o;
                o.slices = in.wild(2, 4096, 16);
                o.rays = in.wild(3, 4096, 16);
                o.sampling = static_cast<SliceSampling>(in.choice(2));
                if (in.flag()) o.axisA = in.vec3();
                if (in.flag()) o.axisB = in.vec3();
                const AxialInterpolator ax(a, b, o);
                const Mesh m = ax.at(tAt(in));
                checkMeshOut(m);
                FUZZ_CHECK(m.positions.size() == static_cast<std::size_t>(ax.slices()) * ax.rays() + 2);
                return;
            }
            case 4: {
                const Mesh a = shape(in), b = shape(in);
                const SphereMapOptions o{static_cast<SphereMapping>(in.choice(4))};
                const SphereMapInterpolator s(a, b, o);
                FUZZ_CHECK(unitVectors(s.merged().positions));
                FUZZ_CHECK(fuzz::allFinite(s.positionsA()) && fuzz::allFinite(s.positionsB()));
                const Mesh m = s.at(tAt(in));
                checkMeshOut(m);
                FUZZ_CHECK(m.triangles == s.merged().triangles);
                return;
            }
            default: {
                const std::vector<dvec3> a = in.points3(in.choice(20)), b = in.points3(in.choice(20));
                const Association as = associateByDistance(a, b, in.flag());
                FUZZ_CHECK(as.a.size() == as.fractions.size() && as.b.size() == as.fractions.size());
                FUZZ_CHECK(fuzz::allFinite(as.a) && fuzz::allFinite(as.b));
                FUZZ_CHECK(!as.fractions.empty() && as.fractions.front() == 0.0);
                for (std::size_t i = 1; i < as.fractions.size(); ++i)
                    FUZZ_CHECK(as.fractions[i] > as.fractions[i - 1] && as.fractions[i] <= 1.0);
                return;
            }
        }
    });
}
