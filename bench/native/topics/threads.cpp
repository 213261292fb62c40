// SPDX-License-Identifier: MIT
// bench/native/topics/threads.cpp: the C++ core's own split (inbetween::set_thread_count) on
// 1 and 2 threads, timed in alternation (one call with 1 thread, one with 2, repeated: the
// same machine state for both). The kernels and data are bench/node/topics/threads.mjs's
// (same Mulberry32 seed and draw order): a 512 x 512 feature morph frame (10 line pairs), FFD
// of 1M vertices (degree 3, 4x4x4), Ease.sample and Curve.points of 1M parameters,
// slerpBatch of 1M quaternion pairs.
//   inbetween_bench_threads [--out FILE] [--quick]
// One JSON line per kernel and thread count (ms per call), and a table on stderr with the
// speedup (1-thread best / 2-thread best), the serial fraction s = 2 / speedup - 1 (Amdahl)
// and the projection for 8 threads 1 / (s + (1 - s) / 8). Read it with the load average it
// prints: on a machine whose second core is busy, no split can show its speedup.
#include "common.hpp"

#include "inbetween/curves.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/ffd.hpp"
#include "inbetween/morph.hpp"
#include "inbetween/parallel.hpp"
#include "inbetween/quaternion.hpp"

#include "../../../core/src/parallel.hpp"  // parallelReadyWorkers: time only a pool that is up

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace ib = inbetween;
using namespace bench;

namespace {

constexpr int kSide = 512;
constexpr std::size_t kItems = 1000000;

ib::Image image(int k) {
    ib::Image im{kSide, kSide, std::vector<std::uint8_t>(4u * kSide * kSide)};
    for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
            std::uint8_t* p = &im.data[4u * (static_cast<std::size_t>(y) * kSide + x)];
            p[0] = static_cast<std::uint8_t>(k ? 255 - (y >> 1) : x >> 1);
            p[1] = static_cast<std::uint8_t>(k ? (x * y) >> 10 : y >> 1);
            p[2] = static_cast<std::uint8_t>(k ? ((x / 24) & 1) * 180 + 40 : (((x >> 4) + (y >> 4)) & 1) * 200);
            p[3] = 255;
        }
    return im;
}

void useThreads(unsigned n) {
    ib::set_thread_count(n);
    for (int i = 0; i < 5000 && ib::detail::parallelReadyWorkers() < n - 1; ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

struct Result {
    std::string name, key;
    Timing one, two;
    bool identical = true;
};

Timing summary(std::vector<double> t) {
    Timing s;
    s.cold = t.front();
    s.runs = static_cast<int>(t.size());
    s.isSettled = true;
    std::vector<double> rest(t.begin() + 1, t.end());
    std::sort(rest.begin(), rest.end());
    s.settled = rest[rest.size() / 2];
    s.best = rest.front();
    return s;
}

// call() with 1 thread and with 2, alternately, `runs` times each; result() the bytes to
// compare (the first run of each).
template <class Call, class Bytes>
Result measure(const char* name, const char* key, int runs, Call call, Bytes result) {
    Result r{name, key, {}, {}, true};
    std::vector<double> t1, t2;
    std::vector<unsigned char> first;
    for (int k = 0; k < runs; ++k)
        for (unsigned n : {1u, 2u}) {
            useThreads(n);
            const double t0 = now();
            call();
            (n == 1 ? t1 : t2).push_back(now() - t0);
            if (k == 0) {
                std::vector<unsigned char> b = result();
                if (n == 1) first = std::move(b);
                else r.identical = b == first;
            }
        }
    ib::set_thread_count(1);
    r.one = summary(t1);
    r.two = summary(t2);
    return r;
}

template <class T>
std::vector<unsigned char> bytesOf(const std::vector<T>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    return std::vector<unsigned char>(p, p + v.size() * sizeof(T));
}

double loadAverage() {
    double l[1] = {0};
#if defined(__linux__)
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &l[0]) != 1) l[0] = 0;
        std::fclose(f);
    }
#endif
    return l[0];
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const int runs = quick ? 6 : 20;
    const double loadBefore = loadAverage();

    // The data, drawn in threads.mjs's order.
    Mulberry32 rng(5969);
    std::vector<ib::LinePair> lines;
    for (int k = 0; k < 10; ++k) {
        const double x = 40 + rng.next() * 432, y = 40 + rng.next() * 432, len = 40 + rng.next() * 120,
                     th = rng.next() * 2 * 3.141592653589793;
        const glm::dvec2 a1(x, y), a2(x + len * std::cos(th), y + len * std::sin(th));
        const double d0 = rng.next() * 60 - 30, d1 = rng.next() * 60 - 30, d2 = rng.next() * 60 - 30,
                     d3 = rng.next() * 60 - 30;
        lines.push_back({a1, a2, a1 + glm::dvec2(d0, d1), a2 + glm::dvec2(d2, d3)});
    }
    std::vector<double> vertices(3 * kItems);
    for (double& v : vertices) v = rng.next();
    std::vector<double> params(kItems), curveParams(kItems);
    for (std::size_t i = 0; i < kItems; ++i) {
        params[i] = static_cast<double>(i) / (kItems - 1);
        curveParams[i] = 3.0 * static_cast<double>(i) / (kItems - 1);
    }
    std::vector<double> q1s(4 * kItems), q2s(4 * kItems);
    for (std::size_t i = 0; i < kItems; ++i) {
        const double a = rng.next() * 3.141592653589793, b = rng.next() * 3.141592653589793;
        const double q1[4] = {std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::cos(a) * std::sin(b),
                              std::sin(a) * std::sin(b)};
        const double q2[4] = {std::cos(b) * std::cos(a), std::cos(b) * std::sin(a), std::sin(b) * std::sin(a),
                              std::sin(b) * std::cos(a)};
        for (int c = 0; c < 4; ++c) {
            q1s[4 * i + c] = q1[c];
            q2s[4 * i + c] = q2[c];
        }
    }

    std::vector<Result> results;
    {
        ib::FeatureMorph morph(image(0), image(1), lines);
        std::vector<std::uint8_t> frame(4u * kSide * kSide);
        results.push_back(measure("feature morph 512^2 frame", "morph512", runs, [&] { morph.frame(0.5, frame.data()); },
                                  [&] { return bytesOf(frame); }));
    }
    {
        ib::Lattice lattice{ib::LatticeOptions{}};
        std::vector<glm::dvec3> cp = lattice.controlPoints();
        for (std::size_t i = 0; i < cp.size(); ++i)
            for (int c = 0; c < 3; ++c) cp[i][c] += static_cast<double>(static_cast<int>((3 * i + c) * 37 % 11) - 5) * 0.02;
        lattice.setControlPoints(cp);
        std::vector<double> out(3 * kItems);
        results.push_back(measure("FFD 1M vertices (degree 3)", "ffd1M", runs,
                                  [&] { lattice.deform(vertices.data(), out.data(), kItems); },
                                  [&] { return bytesOf(out); }));
    }
    {
        const ib::Ease ease = ib::cubicBezierEase(0.42, 0, 0.58, 1);
        std::vector<double> out(kItems);
        results.push_back(measure("Ease.sample 1M", "ease1M", runs, [&] { ease->sample(params.data(), kItems, out.data()); },
                                  [&] { return bytesOf(out); }));
    }
    {
        const ib::Curve curve = ib::catmullRom({glm::dvec2(0, 0), glm::dvec2(1, 2), glm::dvec2(3, 3), glm::dvec2(4, 1)});
        std::vector<double> out(2 * kItems);
        results.push_back(measure("Curve.points 1M", "points1M", runs,
                                  [&] { curve.points(curveParams.data(), kItems, out.data()); },
                                  [&] { return bytesOf(out); }));
    }
    {
        std::vector<double> out(4 * kItems);
        results.push_back(measure("slerpBatch 1M", "slerp1M", runs,
                                  [&] { ib::slerpBatch(q1s.data(), q2s.data(), params.data(), kItems, out.data()); },
                                  [&] { return bytesOf(out); }));
    }

    const double loadAfter = loadAverage();
    std::fprintf(stderr, "## threads (native C++): set_thread_count(1) vs (2), %d runs each in alternation, "
                         "load average %.2f before, %.2f after, %u hardware threads\n",
                 runs, loadBefore, loadAfter, std::thread::hardware_concurrency());
    std::fprintf(stderr, "%-30s %10s %10s %10s %10s %8s %8s %8s  %s\n", "kernel [ms]", "1t best", "1t median",
                 "2t best", "2t median", "speedup", "serial", "8t proj", "same bytes");
    for (const Result& r : results) {
        const double speedup = r.one.best / r.two.best;
        const double s = std::min(1.0, std::max(0.0, 2.0 / speedup - 1.0));
        std::fprintf(stderr, "%-30s %10.3f %10.3f %10.3f %10.3f %7.2fx %8.3f %7.2fx  %s\n", r.name.c_str(),
                     1e3 * r.one.best, 1e3 * r.one.settled, 1e3 * r.two.best, 1e3 * r.two.settled, speedup, s,
                     1.0 / (s + (1.0 - s) / 8.0), r.identical ? "true" : "FALSE");
        for (int n : {1, 2})
            emit(std::string("{\"bench\":\"threads\",\"key\":\"") + r.key + ":" + std::to_string(n) +
                 "\",\"impl\":\"native\",\"unit\":\"ms\"," + timingJson(n == 1 ? r.one : r.two, 1e-3) +
                 ",\"identical\":" + (r.identical ? "true" : "false") + ",\"load\":" + num(loadAfter) + "}");
    }
    return 0;
}
