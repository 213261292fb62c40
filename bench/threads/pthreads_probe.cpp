// SPDX-License-Identifier: MIT
// bench/threads/pthreads_probe.cpp: the WASM-pthreads side of the threads measurement
// (docs/threads.md). Built by bench/threads/measure.sh with -pthread into a Node program; it
// times two data-parallel kernels on 1 and 2 threads sharing one memory:
//   - a 512 x 512 feature morph frame (10 line pairs, t = 0.5; each thread one FeatureMorph,
//     rendering its band of rows with frameRows into the shared frame),
//   - FFD of 1M vertices through a degree-3 4x4x4 box lattice (one Lattice, each thread a
//     contiguous slice of the vertices).
// Threads are started per frame (the pthread pool keeps the workers warm), as a library call
// would. Prints one JSON line per case.
#include <inbetween/ffd.hpp>
#include <inbetween/morph.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <vector>

using namespace inbetween;

namespace {

std::uint32_t state = 5969;
double rnd() {  // Mulberry32
    std::uint32_t t = (state += 0x6D2B79F5u);
    t = (t ^ (t >> 15)) * (t | 1u);
    t ^= t + (t ^ (t >> 7)) * (t | 61u);
    return ((t ^ (t >> 14)) >> 0) / 4294967296.0;
}

template <class F>
double bestMs(F&& f, int reps) {
    double best = 1e300;
    for (int r = 0; r < reps; ++r) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

template <class F>
void split(int threads, int n, F&& body) {  // body(k, begin, end) on threads - 1 new threads + this one
    std::vector<std::thread> pool;
    for (int k = 1; k < threads; ++k)
        pool.emplace_back([&, k] { body(k, static_cast<long long>(n) * k / threads, static_cast<long long>(n) * (k + 1) / threads); });
    body(0, 0, n / threads);
    for (auto& t : pool) t.join();
}

}  // namespace

int main() {
    const int N = 512;
    Image a{N, N, std::vector<std::uint8_t>(4 * N * N)}, b = a;
    for (int y = 0; y < N; ++y)
        for (int x = 0; x < N; ++x) {
            std::uint8_t* p = &a.data[4 * (y * N + x)];
            p[0] = x >> 1; p[1] = y >> 1; p[2] = (((x >> 4) + (y >> 4)) & 1) * 200; p[3] = 255;
            std::uint8_t* q = &b.data[4 * (y * N + x)];
            q[0] = 255 - (y >> 1); q[1] = (x * y) >> 10; q[2] = ((x / 24) & 1) * 180 + 40; q[3] = 255;
        }
    std::vector<LinePair> lines;
    for (int k = 0; k < 10; ++k) {
        double x = 40 + rnd() * 432, y = 40 + rnd() * 432, len = 40 + rnd() * 120, th = rnd() * 2 * 3.141592653589793;
        glm::dvec2 a1{x, y}, a2{x + len * std::cos(th), y + len * std::sin(th)};
        glm::dvec2 d1{rnd() * 60 - 30, rnd() * 60 - 30}, d2{rnd() * 60 - 30, rnd() * 60 - 30};
        lines.push_back({a1, a2, a1 + d1, a2 + d2});
    }
    std::vector<FeatureMorph> morphs;
    for (int k = 0; k < 2; ++k) morphs.emplace_back(a, b, lines);
    std::vector<std::uint8_t> frame(4 * N * N);

    const int V = 1000000;
    std::vector<double> in(3 * V), out(3 * V);
    for (double& v : in) v = rnd();
    Lattice lattice{LatticeOptions{}};
    std::vector<glm::dvec3> cps = lattice.controlPoints();
    for (auto& p : cps) p += glm::dvec3(rnd() * 0.2 - 0.1, rnd() * 0.2 - 0.1, rnd() * 0.2 - 0.1);
    lattice.setControlPoints(cps);

    for (int threads : {1, 2}) {
        double ms = bestMs([&] {
            split(threads, N, [&](int k, int y0, int y1) { morphs[k].frameRows(0.5, y0, y1, &frame[4 * N * y0]); });
        }, 15);
        unsigned long long sum = 0;
        for (std::uint8_t v : frame) sum += v;
        std::printf("{\"kernel\":\"morph512\",\"threads\":%d,\"ms\":%.3f,\"checksum\":%llu}\n", threads, ms, sum);
        ms = bestMs([&] {
            split(threads, V, [&](int, int i0, int i1) { lattice.deform(&in[3 * i0], &out[3 * i0], i1 - i0); });
        }, 15);
        double s = 0;
        for (double v : out) s += v;
        std::printf("{\"kernel\":\"ffd1M\",\"threads\":%d,\"ms\":%.3f,\"checksum\":%.17g}\n", threads, ms, s);
        std::fflush(stdout);
    }
    return 0;
}
