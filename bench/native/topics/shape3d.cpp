// SPDX-License-Identifier: MIT
// bench/native/topics/shape3d.cpp: 3D shape interpolation (Figs. 114-124), native.
//   inbetween_bench_shape3d [--out FILE] [--quick]
// For input meshes of about 1k, 10k and 100k triangles (A: starShape on a geodesic
// icosphere of frequency n, 20 n^2 triangles; B: a cube with k x k quads per face, 12 k^2
// triangles; the vase (2 s (stacks + 1) triangles) for the axial method and for the sphere
// method with the front/back split forced on both, "split") it times building
// each interpolator plus one at(0.5), and reports the in-between mesh's size, the bytes the
// interpolator holds and the process's peak resident memory. bench/node/topics/shape3d.mjs
// builds the same meshes through the package and prints both side by side.
#include "common.hpp"

#include "inbetween/shape3d.hpp"

#include <sys/resource.h>

#include <string>

namespace ib = inbetween;
using namespace bench;

namespace {

double peakMb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;  // Linux: kilobytes
}

std::size_t meshBytes(const ib::Mesh& m) { return m.positions.size() * 24 + m.triangles.size() * 12; }

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 0.3 : 2.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\"}");
    struct Size { const char* key; int n, k, seg; };
    const Size sizes[] = {{"1k", 7, 9, 20}, {"10k", 22, 29, 70}, {"100k", 71, 91, 223}};
    for (const Size& s : sizes) {
        const ib::Mesh a = ib::starShape(1.0, 6, 0.6, 10 * s.n * s.n + 2);
        const ib::Mesh b = ib::cube(1.4, s.k);
        const ib::Mesh v = ib::vase(2.0, s.seg, s.seg - 1);
        const std::size_t trisIn = a.triangles.size();
        auto report = [&](const char* method, const Timing& tm, std::size_t inTris, std::size_t outTris,
                          std::size_t bytes) {
            emit(std::string("{\"bench\":\"shape3d\",\"key\":\"") + method + "-" + s.key +
                 "\",\"impl\":\"native\",\"unit\":\"ms\"," + timingJson(tm, 1e-3) + ",\"inTriangles\":" +
                 std::to_string(inTris) + ",\"outTriangles\":" + std::to_string(outTris) + ",\"bytes\":" +
                 std::to_string(bytes) + ",\"peakMb\":" + num(peakMb()) + "}");
        };
        {
            std::size_t outTris = 0, bytes = 0;
            const ib::StarOptions o{static_cast<int>(a.positions.size())};
            const Timing tm = settle(
                [&] {
                    const ib::StarInterpolator st(a, b, o);
                    const ib::Mesh m = st.at(0.5);
                    outTris = m.triangles.size();
                    bytes = st.vertexCount() * (24 + 16) + st.triangles().size() * 12;
                    sink = sink + m.positions[0].x;
                },
                budget);
            report("star", tm, trisIn, outTris, bytes);
        }
        {
            std::size_t outTris = 0, bytes = 0;
            ib::AxialOptions o;
            o.slices = s.seg;
            o.rays = s.seg;
            const Timing tm = settle(
                [&] {
                    const ib::AxialInterpolator ax(v, b, o);
                    const ib::Mesh m = ax.at(0.5);
                    outTris = m.triangles.size();
                    bytes = 2 * m.positions.size() * 24 + m.triangles.size() * 12;
                    sink = sink + m.positions[0].x;
                },
                budget);
            report("axial", tm, v.triangles.size(), outTris, bytes);
        }
        {
            std::size_t outTris = 0, bytes = 0;
            const Timing tm = settle(
                [&] {
                    const ib::SphereMapInterpolator sp(a, b);
                    const ib::Mesh m = sp.at(0.5);
                    outTris = m.triangles.size();
                    bytes = meshBytes(sp.merged()) + 2 * sp.positionsA().size() * 24;
                    sink = sink + m.positions[0].x;
                },
                budget);
            report("sphere", tm, trisIn, outTris, bytes);
        }
        {
            // The front/back split (Fig. 123) forced on the vase (not star-shaped) and the cube.
            std::size_t outTris = 0, bytes = 0;
            const Timing tm = settle(
                [&] {
                    const ib::SphereMapInterpolator sp(v, b, {ib::SphereMapping::Split});
                    const ib::Mesh m = sp.at(0.5);
                    outTris = m.triangles.size();
                    bytes = meshBytes(sp.merged()) + 2 * sp.positionsA().size() * 24;
                    sink = sink + m.positions[0].x;
                },
                budget);
            report("split", tm, v.triangles.size(), outTris, bytes);
        }
    }
    return 0;
}
