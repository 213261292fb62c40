// SPDX-License-Identifier: MIT
// bench/native/topics/quaternion.cpp: batch slerp of 1M pairs of random unit quaternions,
// native; the whole output is also written next to the --out file (native-slerp.f64), so that
// bench/node/topics/quaternion.mjs can give every peer's max |difference| from it.
//   inbetween_bench_quaternion [--out FILE] [--quick]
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

constexpr int kSlerpPairs = 1000000;
constexpr std::uint32_t kSlerpSeed = 5150;

// A random unit quaternion [x, y, z, w]: uniform in [-1, 1]^4, rejected outside the unit ball
// and inside radius 1e-2, then normalised (uniform on S^3; only + - * / sqrt, so JS agrees).
void randomUnitQuat(Mulberry32& r, double* q) {
    for (;;) {
        const double x = 2.0 * r.next() - 1.0;
        const double y = 2.0 * r.next() - 1.0;
        const double z = 2.0 * r.next() - 1.0;
        const double w = 2.0 * r.next() - 1.0;
        const double s = x * x + y * y + z * z + w * w;
        if (s > 1.0 || s < 1e-4) continue;
        const double h = std::sqrt(s);
        q[0] = x / h;
        q[1] = y / h;
        q[2] = z / h;
        q[3] = w / h;
        return;
    }
}

// 1M pairs: per pair q1, then q2, then u in [0, 1), from one PRNG.
struct SlerpSet {
    std::vector<double> q1s, q2s, us;
};
SlerpSet slerpSet() {
    Mulberry32 r(kSlerpSeed);
    SlerpSet s;
    s.q1s.resize(4 * static_cast<std::size_t>(kSlerpPairs));
    s.q2s.resize(4 * static_cast<std::size_t>(kSlerpPairs));
    s.us.resize(kSlerpPairs);
    for (int i = 0; i < kSlerpPairs; ++i) {
        randomUnitQuat(r, &s.q1s[4 * static_cast<std::size_t>(i)]);
        randomUnitQuat(r, &s.q2s[4 * static_cast<std::size_t>(i)]);
        s.us[i] = r.next();
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double orientBudget = quick ? 0.5 : 2.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"pairs\":" + std::to_string(kSlerpPairs) + "}");
    // ---- 7. batch slerp of 1M pairs --------------------------------------------------------
    {
        const SlerpSet set = slerpSet();
        double dataSum = 0;
        for (std::size_t k = 0; k < set.q1s.size(); ++k) dataSum += set.q1s[k] + set.q2s[k];
        for (double u : set.us) dataSum += u;
        std::vector<double> q(4 * static_cast<std::size_t>(kSlerpPairs));
        const Timing t = settle(
            [&] {
                ib::slerpBatch(set.q1s.data(), set.q2s.data(), set.us.data(), kSlerpPairs, q.data());
                sink = sink + q[2 * static_cast<std::size_t>(kSlerpPairs)];
            },
            orientBudget);
        double checksum = 0, normErr = 0;
        for (std::size_t i = 0; i < q.size(); i += 4) {
            checksum += std::fabs(q[i]) + std::fabs(q[i + 1]) + std::fabs(q[i + 2]) + std::fabs(q[i + 3]);
            const double n2 = q[i] * q[i] + q[i + 1] * q[i + 1] + q[i + 2] * q[i + 2] + q[i + 3] * q[i + 3];
            normErr = std::max(normErr, std::fabs(std::sqrt(n2) - 1.0));
        }
        // The whole output, for the Node side's max |difference| (next to the --out file).
        std::string file;
        if (!outPath.empty()) {
            const std::size_t slash = outPath.find_last_of('/');
            file = (slash == std::string::npos ? std::string() : outPath.substr(0, slash + 1)) +
                   "native-slerp.f64";
            if (FILE* f = std::fopen(file.c_str(), "wb")) {
                const bool ok = std::fwrite(q.data(), sizeof(double), q.size(), f) == q.size();
                if (std::fclose(f) != 0 || !ok) file.clear();
            } else {
                file.clear();
            }
        }
        emit("{\"bench\":\"slerp\",\"impl\":\"native\",\"unit\":\"ns/pair\"," +
             timingJson(t, kSlerpPairs * 1e-9) + ",\"dataSum\":" + num(dataSum) +
             ",\"checksum\":" + num(checksum) + ",\"normErr\":" + num(normErr) +
             ",\"outFile\":\"" + file + "\"}");
    }
    if (out != stdout) std::fclose(out);
    return 0;
}
