// SPDX-License-Identifier: MIT
// bench/native/topics/ffd.cpp: free-form deformation (EQ 72) of 1M vertices, native.
//   inbetween_bench_ffd [--out FILE] [--quick]
// The data set is the one bench/node/topics/ffd.mjs builds (same Mulberry32 seed): 1M
// vertices uniform inside the unit lattice [0, 1]^3 (every one deformed), and a
// degree-3 4x4x4 lattice (divisions 3, the classic Bernstein one) whose control points are
// jittered by +-0.15. Also a degree-3 B-spline 8x8x8 lattice and a cylinder. One JSON line per
// measurement (ms per 1M vertices), with a checksum (sum of the output) so the Node side can
// check that WASM and its plain-JS kernel computed the same thing.
#include "common.hpp"

#include "inbetween/ffd.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

constexpr std::size_t kVertices = 1000000;

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 4.0;

    Mulberry32 rng(5969);
    std::vector<double> in(3 * kVertices), out(3 * kVertices);
    for (double& v : in) v = rng.next();
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) +
         "\",\"vertices\":" + std::to_string(kVertices) + "}");

    auto run = [&](const char* key, const ib::LatticeOptions& o) {
        ib::Lattice L(o);
        std::vector<glm::dvec3> cp = L.controlPoints();
        for (auto& p : cp) {  // x, y, z in this order (the Node bench draws the same)
            const double dx = rng.next() - 0.5, dy = rng.next() - 0.5, dz = rng.next() - 0.5;
            p += glm::dvec3(dx, dy, dz) * 0.3;
        }
        L.setControlPoints(cp);
        const Timing tm = settle(
            [&] {
                L.deform(in.data(), out.data(), kVertices);
                sink = sink + out[kVertices];
            },
            budget);
        double sum = 0.0;
        for (double v : out) sum += v;
        emit(std::string("{\"bench\":\"ffd\",\"key\":\"") + key + "\",\"impl\":\"native\",\"unit\":\"ms/1M\"," +
             timingJson(tm, 1e-3 * (kVertices / 1e6)) + ",\"checksum\":" + num(sum) + "}");
    };
    ib::LatticeOptions o;  // unit box, divisions 3, degree 3: 4 x 4 x 4
    run("bernstein3", o);
    o.divisions = {7, 7, 7};  // degree 3 B-spline, 8 x 8 x 8
    run("bspline8", o);
    ib::LatticeOptions c;
    c.kind = ib::LatticeKind::Cylinder;
    c.origin = {0.5, 0.5, 0.0};
    c.s = {0.6, 0, 0};
    c.t = {0, 0.6, 0};
    c.divisions = {2, 8, 3};
    c.degree = {2, 3, 3};
    run("cylinder", c);
    return 0;
}
