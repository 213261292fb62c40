// SPDX-License-Identifier: MIT
// bench/native/topics/curves.cpp: batch evaluation of 1M points on a 4-segment 2D cubic
// Bezier, native (bench/node/topics/curves.mjs puts it beside WASM, bezier-js and three.js).
//   inbetween_bench_curves [--out FILE] [--quick]
#include <inbetween/inbetween.hpp>

#include "common.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

namespace {

struct P2 {
    double x, y;
};

constexpr int kEvalPoints = 1000000;

// A 4-segment piecewise cubic Bezier (13 control points).
const std::vector<P2> kEvalControl = {{0, 0},  {1, 2},  {3, 3},  {4, 1},  {5, -1},
                                      {7, -1}, {8, 1},  {9, 3},  {11, 2}, {12, 0},
                                      {13, -2}, {15, -1}, {16, 1}};

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 5.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"evalPoints\":" + std::to_string(kEvalPoints) + "}");
    // ---- 1. batch evaluation --------------------------------------------------------------
    {
        std::vector<glm::dvec2> cp;
        for (const auto& q : kEvalControl) cp.emplace_back(q.x, q.y);
        const ib::Curve curve = ib::bezier(ib::PointList(cp));
        const int segs = curve.segments();
        std::vector<double> us(kEvalPoints), xy(2 * static_cast<std::size_t>(kEvalPoints));
        for (int i = 0; i < kEvalPoints; ++i)
            us[i] = static_cast<double>(segs) * i / (kEvalPoints - 1);
        double checksum = 0;
        const Timing t = settle(
            [&] {
                curve.points(us.data(), us.size(), xy.data());
                double s = 0;
                for (std::size_t k = 0; k < xy.size(); k += 4096) s += xy[k];
                sink = sink + s;
                checksum = s;
            },
            budget);
        double full = 0;
        for (double v : xy) full += v;
        emit("{\"bench\":\"eval\",\"impl\":\"native\",\"unit\":\"ns/point\"," +
             timingJson(t, kEvalPoints * 1e-9) + ",\"checksum\":" + num(full) + "}");
        (void)checksum;
    }
    if (out != stdout) std::fclose(out);
    return 0;
}
