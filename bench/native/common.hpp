// SPDX-License-Identifier: MIT
// bench/native/common.hpp: what every native benchmark (topics/*.cpp) shares.
//
// Mulberry32 is the PRNG whose sequence bench/node/common.mjs reproduces bit for bit.
// settle() repeats a run until two consecutive runs agree within `tol`, then takes `extra`
// more and reports the median and best of the settled runs (cold = the first run); emit()
// writes one JSON line that the Node side (bench/node/) merges into its table.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace bench {

struct Mulberry32 {
    std::uint32_t a;
    explicit Mulberry32(std::uint32_t seed) : a(seed) {}
    double next() {
        a += 0x6D2B79F5u;
        std::uint32_t t = a;
        t = (t ^ (t >> 15)) * (t | 1u);
        t = (t + (t ^ (t >> 7)) * (t | 61u)) ^ t;
        return static_cast<double>(t ^ (t >> 14)) / 4294967296.0;
    }
};


struct Timing {
    double cold = 0, settled = 0, best = 0;  // seconds per run
    int runs = 0;
    bool isSettled = false;
};

inline double now() {
    using clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}

// Repeat until two consecutive runs agree within `tol`, then take `extra` more runs;
// report the median and best of the settled runs (cold = the first run).
inline Timing settle(const std::function<void()>& run, double budget, double tol = 0.03,
              int extra = 5, int maxRuns = 200) {
    Timing t;
    std::vector<double> times;
    const double start = now();
    int settledAt = -1;
    while (true) {
        const double t0 = now();
        run();
        times.push_back(now() - t0);
        const std::size_t n = times.size();
        if (settledAt < 0 && n >= 2) {
            const double a = times[n - 1], b = times[n - 2];
            if (std::fabs(a - b) <= tol * std::min(a, b)) settledAt = static_cast<int>(n) - 2;
        }
        if (settledAt >= 0 && static_cast<int>(n) - settledAt >= 2 + extra) break;
        if (static_cast<int>(n) >= maxRuns || (now() - start > budget && n >= 3)) break;
    }
    t.cold = times.front();
    t.runs = static_cast<int>(times.size());
    t.isSettled = settledAt >= 0;
    const std::size_t from =
        settledAt >= 0 ? settledAt : (times.size() > 5 ? times.size() - 5 : 0);
    std::vector<double> s(times.begin() + from, times.end());
    std::sort(s.begin(), s.end());
    t.settled = s[s.size() / 2];
    t.best = s.front();
    return t;
}

struct Stats {
    double max = 0, median = 0;
};
inline Stats stats(std::vector<double> v) {
    Stats s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    s.max = v.back();
    s.median = v[v.size() / 2];
    return s;
}

inline FILE* out = stdout;
inline std::string outPath;  // the --out FILE (empty: stdout)
inline volatile double sink = 0;

inline void emit(const std::string& line) {
    std::fputs(line.c_str(), out);
    std::fputc('\n', out);
    std::fflush(out);
}
inline std::string num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
inline std::string timingJson(const Timing& t, double perUnit) {
    return "\"cold\":" + num(t.cold / perUnit) + ",\"settled\":" + num(t.settled / perUnit) +
           ",\"best\":" + num(t.best / perUnit) + ",\"runs\":" + std::to_string(t.runs) +
           ",\"isSettled\":" + (t.isSettled ? "true" : "false");
}

// The command line every bench takes: [--out FILE] [--quick]. Returns false (after printing
// the usage) on anything else; --out redirects emit() to FILE.
inline bool parseArgs(int argc, char** argv, bool& quick) {
    quick = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
            outPath = argv[++i];
            out = std::fopen(outPath.c_str(), "w");
            if (!out) {
                std::perror("--out");
                return false;
            }
        } else if (!std::strcmp(argv[i], "--quick")) {
            quick = true;
        } else {
            std::fprintf(stderr, "usage: %s [--out FILE] [--quick]\n", argv[0]);
            return false;
        }
    }
    return true;
}

}  // namespace bench
