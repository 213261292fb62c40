// SPDX-License-Identifier: MIT
// bench/native/topics/shapes.cpp: key-frame shape interpolation, native.
//   inbetween_bench_shapes [--out FILE] [--quick]
// The data set is the one bench/node/topics/shapes.mjs builds: ring A, a wobbly blob of n
// vertices, and ring B, a five-lobed star of 3n/4 vertices (different counts, so the
// arc-length association with its FFT start search runs), for n = 100, 1 000, 10 000.
// One JSON line per measurement: set-up (ShapeInterpolator construction) in ms and the
// per-frame cost at(t) into a reused buffer in microseconds.
#include "common.hpp"

#include "inbetween/shapes.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<glm::dvec2> blob(int n) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * i / n;
        const double r = 100 * (1 + 0.3 * std::cos(3 * a) + 0.15 * std::sin(5 * a));
        p.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    return p;
}
std::vector<glm::dvec2> star(int n) {
    std::vector<glm::dvec2> p;
    for (int i = 0; i < n; ++i) {
        const double a = 0.7 + 2 * kPi * i / n;
        const double r = 80 * (1 + 0.35 * std::cos(5 * a));
        p.emplace_back(250 + r * std::cos(a), 40 + r * std::sin(a));
    }
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 0.5 : 2.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\"}");
    for (int n : {100, 1000, 10000}) {
        const std::vector<ib::KeyShape> keys{{blob(n), true}, {star(n * 3 / 4), true}};
        std::size_t count = 0;
        const Timing setup = settle([&] {
            ib::ShapeInterpolator si(keys);
            count = si.vertexCount();
            sink = sink + static_cast<double>(count);
        }, budget);
        emit("{\"bench\":\"shapes\",\"key\":\"setup:" + std::to_string(n) + "\",\"vertices\":" +
             std::to_string(count) + "," + timingJson(setup, 1e-3) + "}");
        const ib::ShapeInterpolator si(keys);
        std::vector<glm::dvec2> out(si.vertexCount());
        double t = 0.0;
        const int reps = n >= 10000 ? 20 : 200;
        const Timing frame = settle([&] {
            for (int r = 0; r < reps; ++r) {
                t = t >= 1.0 ? 0.0 : t + 0.01;
                si.at(t, out.data());
                sink = sink + out[7].x;
            }
        }, budget);
        emit("{\"bench\":\"shapes\",\"key\":\"frame:" + std::to_string(n) + "\",\"vertices\":" +
             std::to_string(si.vertexCount()) + "," + timingJson(frame, 1e-6 * reps) + "}");
    }
    return 0;
}
