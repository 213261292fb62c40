// SPDX-License-Identifier: MIT
// bench/native/topics/smoothing.cpp: Gaussian smoothing (EQ 63) of 1M samples, native.
//   inbetween_bench_smoothing [--out FILE] [--quick]
// The data set is the one bench/node/topics/smoothing.mjs builds (same Mulberry32 seed): a
// slow sine plus uniform noise; uniform samples, and the same values at jittered times.
// One JSON line per measurement (ns/sample), with a checksum (sum of the output) so the Node
// side can check WASM and its plain-JS kernel computed the same thing.
#include "common.hpp"

#include "inbetween/smoothing.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

constexpr std::size_t kSamples = 1000000;
constexpr double kWidth = 8.0;  // half-width: sigma = 8/3 samples, 17 taps

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 4.0;

    Mulberry32 rng(5969);
    std::vector<double> signal(kSamples), times(kSamples), out(kSamples);
    double t = 0.0;
    for (std::size_t i = 0; i < kSamples; ++i) {
        signal[i] = std::sin(static_cast<double>(i) * 1e-3) + (rng.next() - 0.5);
        times[i] = t;
        t += 0.5 + rng.next();  // spacing in [0.5, 1.5)
    }
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) +
         "\",\"samples\":" + std::to_string(kSamples) + ",\"width\":" + num(kWidth) + "}");

    auto run = [&](const char* key, const ib::ConvolutionSmoothing& o) {
        const Timing tm = settle(
            [&] {
                ib::smoothConvolve(signal.data(), kSamples, 1, out.data(), o);
                sink = sink + out[kSamples / 2];
            },
            budget);
        double sum = 0.0;
        for (double v : out) sum += v;
        emit(std::string("{\"bench\":\"smoothing\",\"key\":\"") + key + "\",\"impl\":\"native\",\"unit\":\"ns/sample\"," +
             timingJson(tm, kSamples * 1e-9) + ",\"checksum\":" + num(sum) + "}");
    };
    ib::ConvolutionSmoothing o;
    o.kernel = ib::SmoothingKernel::Gaussian;
    o.width = kWidth;
    run("uniform", o);
    o.times = times;
    run("times", o);
    return 0;
}
