// SPDX-License-Identifier: MIT
// bench/native/topics/frames.cpp: Frenet and rotation-minimizing frames at 100k samples
// along a 16-point 3D Catmull-Rom, native (bench/node/topics/frames.mjs puts WASM and three.js
// beside it).
//   inbetween_bench_frames [--out FILE] [--quick]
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

// ---- deterministic data (mirrored in bench/node/data.mjs) -------------------------------

constexpr int kFrameSamples = 100000;  // frames at kFrameSamples + 1 even u (three: segments)
constexpr std::uint32_t kFrameSeed = 2024;
constexpr int kFramePoints = 16;

// 16 points of a 3D path: a loose helix (radius 10, 4 per turn, rising 3 per point)
// with every coordinate jittered by up to +-3, so that the curvature and torsion vary.
std::vector<glm::dvec3> framePoints() {
    Mulberry32 r(kFrameSeed);
    const double c[4] = {1.0, 0.0, -1.0, 0.0}, sn[4] = {0.0, 1.0, 0.0, -1.0};
    std::vector<glm::dvec3> p;
    for (int i = 0; i < kFramePoints; ++i) {
        const double jx = 6.0 * r.next() - 3.0;
        const double jy = 6.0 * r.next() - 3.0;
        const double jz = 6.0 * r.next() - 3.0;
        p.emplace_back(10.0 * c[i % 4] + jx, 10.0 * sn[i % 4] + jy, 3.0 * i + jz);
    }
    return p;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double orientBudget = quick ? 0.5 : 2.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"frames\":" + std::to_string(kFrameSamples + 1) + "}");
    // ---- 8. frames at 100k samples along a 3D Catmull-Rom --------------------------------
    {
        const std::vector<glm::dvec3> pts = framePoints();
        double pointsSum = 0;
        for (const auto& p : pts) pointsSum += p.x + p.y + p.z;
        const ib::Curve curve = ib::catmullRom(ib::PointList(pts));  // centripetal (alpha 0.5)
        const int segs = curve.segments();
        std::vector<double> us(kFrameSamples + 1);
        for (int i = 0; i <= kFrameSamples; ++i) us[i] = static_cast<double>(segs) * i / kFrameSamples;
        const struct {
            const char* key;
            ib::FrameMethod method;
        } methods[] = {{"frenet", ib::FrameMethod::Frenet},
                       {"rmf", ib::FrameMethod::RotationMinimizing}};
        for (const auto& m : methods) {
            ib::FrameOptions o;
            o.method = m.method;
            ib::FramesResult res;
            const Timing t = settle(
                [&] {
                    res = ib::frames(curve, us, o);
                    sink = sink + res.frames[kFrameSamples / 2].normal.x;
                },
                orientBudget);
            double checksum = 0, orthoErr = 0;
            for (const auto& f : res.frames) {
                checksum += f.position.x + f.position.y + f.position.z + f.tangent.x + f.tangent.y +
                            f.tangent.z + f.normal.x + f.normal.y + f.normal.z + f.binormal.x +
                            f.binormal.y + f.binormal.z;
                orthoErr = std::max({orthoErr, std::fabs(glm::dot(f.tangent, f.normal)),
                                     std::fabs(glm::length(f.tangent) - 1.0),
                                     std::fabs(glm::length(f.normal) - 1.0),
                                     glm::length(glm::cross(f.tangent, f.normal) - f.binormal)});
            }
            emit("{\"bench\":\"frames\",\"key\":\"" + std::string(m.key) +
                 "\",\"impl\":\"native\",\"unit\":\"ns/frame\"," +
                 timingJson(t, (kFrameSamples + 1) * 1e-9) + ",\"frames\":" +
                 std::to_string(res.frames.size()) + ",\"segments\":" + std::to_string(segs) +
                 ",\"pointsSum\":" + num(pointsSum) + ",\"checksum\":" + num(checksum) +
                 ",\"orthoErr\":" + num(orthoErr) + ",\"filledSpans\":" +
                 std::to_string(res.filled.size()) + "}");
        }
    }
    if (out != stdout) std::fclose(out);
    return 0;
}
