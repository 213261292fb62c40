// SPDX-License-Identifier: MIT
// bench/native/topics/morph.cpp: image morphing, native.
//   inbetween_bench_morph [--out FILE] [--quick]
// The scene is the one bench/node/topics/morph.mjs builds (same formulas, same Mulberry32
// seed): two 512 x 512 RGBA images, 10 feature line pairs (one frame = two Beier-Neely warps
// and a dissolve, at t = 0.5), and a 16 x 16 mesh whose interior points are jittered by up to
// +-10 pixels (one frame = two two-pass warps and a dissolve). One JSON line per measurement
// (ms per frame) with a checksum (sum of the frame's bytes) so the Node side can check that
// WASM and native computed the same frame.
#include "common.hpp"

#include "inbetween/morph.hpp"

#include <cmath>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

constexpr int kSize = 512;

// Image k of the scene (0 = A, 1 = B): smooth gradients plus stripes, integer formulas.
ib::Image sceneImage(int k) {
    ib::Image im{kSize, kSize, std::vector<std::uint8_t>(4u * kSize * kSize)};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            std::uint8_t* p = &im.data[4u * (y * kSize + x)];
            if (k == 0) {
                p[0] = static_cast<std::uint8_t>(x >> 1);
                p[1] = static_cast<std::uint8_t>(y >> 1);
                p[2] = static_cast<std::uint8_t>(((x / 16 + y / 16) & 1) * 200);
            } else {
                p[0] = static_cast<std::uint8_t>(255 - (y >> 1));
                p[1] = static_cast<std::uint8_t>((x * y) >> 10);
                p[2] = static_cast<std::uint8_t>(((x / 24) & 1) * 180 + 40);
            }
            p[3] = 255;
        }
    return im;
}

std::vector<ib::LinePair> sceneLines(Mulberry32& rng) {
    std::vector<ib::LinePair> lines;
    for (int k = 0; k < 10; ++k) {
        const double x = 40 + rng.next() * 432, y = 40 + rng.next() * 432;
        const double len = 40 + rng.next() * 120, th = rng.next() * 2 * 3.141592653589793;
        const glm::dvec2 a1(x, y), a2(x + len * std::cos(th), y + len * std::sin(th));
        // One draw per statement: the order of function arguments is unspecified in C++.
        glm::dvec2 d1, d2;
        d1.x = rng.next() * 60 - 30;
        d1.y = rng.next() * 60 - 30;
        d2.x = rng.next() * 60 - 30;
        d2.y = rng.next() * 60 - 30;
        lines.push_back({a1, a2, a1 + d1, a2 + d2});
    }
    return lines;
}

ib::MeshGrid sceneGrid(Mulberry32& rng) {
    ib::MeshGrid g = ib::regularGrid(kSize, kSize, 16, 16);
    for (int r = 1; r < 15; ++r)
        for (int c = 1; c < 15; ++c) {
            glm::dvec2& p = g.points[r * 16 + c];
            p.x += rng.next() * 20 - 10;
            p.y += rng.next() * 20 - 10;
        }
    return g;
}

// The scene at n x n: each pixel the kSize scene's pixel at (x * kSize / n, y * kSize / n), the
// lines scaled by n / kSize (bench/node/topics/morph.mjs builds the same).
ib::Image scaledImage(const ib::Image& im, int n) {
    ib::Image out{n, n, std::vector<std::uint8_t>(4u * n * n)};
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            for (int c = 0; c < 4; ++c)
                out.data[4u * (y * n + x) + c] = im.data[4u * ((y * kSize / n) * kSize + x * kSize / n) + c];
    return out;
}
std::vector<ib::LinePair> scaledLines(std::vector<ib::LinePair> lines, int n) {
    const double k = static_cast<double>(n) / kSize;
    for (ib::LinePair& l : lines) {
        l.a1 *= k;
        l.a2 *= k;
        l.b1 *= k;
        l.b2 *= k;
    }
    return lines;
}

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 4.0;

    Mulberry32 rng(5969);
    const ib::Image a = sceneImage(0), b = sceneImage(1);
    const std::vector<ib::LinePair> lines = sceneLines(rng);
    const ib::MeshGrid ga = ib::regularGrid(kSize, kSize, 16, 16), gb = sceneGrid(rng);
    std::vector<std::uint8_t> out(4u * kSize * kSize);
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"size\":" +
         std::to_string(kSize) + "}");

    // CPU time per frame over a fixed count (the machine may be shared: wall time then
    // includes waiting for a core, CPU time does not).
    auto cpuMs = [&](const std::function<void()>& f) {
        const int frames = quick ? 5 : 20;
        const std::clock_t c0 = std::clock();
        for (int i = 0; i < frames; ++i) f();
        return 1000.0 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC / frames;
    };
    auto checksum = [&] {
        double s = 0;
        for (std::uint8_t v : out) s += v;
        return s;
    };
    {
        ib::FeatureMorph m(a, b, lines);
        const Timing t = settle([&] { m.frame(0.5, out.data()); sink = sink + out[1000]; }, budget);
        const double cpu = cpuMs([&] { m.frame(0.5, out.data()); });
        emit("{\"bench\":\"feature\",\"impl\":\"native\",\"unit\":\"ms/frame\"," + timingJson(t, 1e-3) +
             ",\"cpu\":" + num(cpu) + ",\"checksum\":" + num(checksum()) + "}");
        const Timing w = settle([&] { m.warpA(0.5, out.data()); sink = sink + out[1000]; }, budget);
        emit("{\"bench\":\"featureWarp\",\"impl\":\"native\",\"unit\":\"ms/warp\"," + timingJson(w, 1e-3) +
             ",\"checksum\":" + num(checksum()) + "}");
    }
    {
        constexpr int kBig = 1024;
        ib::FeatureMorph m(scaledImage(a, kBig), scaledImage(b, kBig), scaledLines(lines, kBig));
        std::vector<std::uint8_t> frame(4u * kBig * kBig);
        const Timing t = settle([&] { m.frame(0.5, frame.data()); sink = sink + frame[1000]; }, budget);
        double s = 0;
        for (std::uint8_t v : frame) s += v;
        emit("{\"bench\":\"feature1024\",\"impl\":\"native\",\"unit\":\"ms/frame\"," + timingJson(t, 1e-3) +
             ",\"checksum\":" + num(s) + "}");
    }
    {
        ib::MeshMorph m(a, b, ga, gb);
        const Timing t = settle([&] { m.frame(0.5, out.data()); sink = sink + out[1000]; }, budget);
        const double cpu = cpuMs([&] { m.frame(0.5, out.data()); });
        emit("{\"bench\":\"mesh\",\"impl\":\"native\",\"unit\":\"ms/frame\"," + timingJson(t, 1e-3) +
             ",\"cpu\":" + num(cpu) + ",\"checksum\":" + num(checksum()) + "}");
    }
    return 0;
}
