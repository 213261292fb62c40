// SPDX-License-Identifier: MIT
// bench/native/topics/easing.cpp: batch easing of 1M samples (six eases) and the accuracy of
// cubic-bezier() against a double-double reference computed here, native.
// bench/node/topics/easing.mjs builds the same data (bench/node/data.mjs) and puts WASM,
// bezier-easing and d3-ease beside it.
//   inbetween_bench_easing [--out FILE] [--quick]
#include <inbetween/inbetween.hpp>

#include "common.hpp"

#include <algorithm>
#include <array>
#include <chrono>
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

constexpr int kEaseSamples = 1000000;
constexpr std::uint32_t kEaseSeed = 4242;
constexpr int kAccuracyGrid = 50000;  // t = i / kAccuracyGrid, plus clusters (accuracyTimes)

// 1M times, random in [0, 1) (mirrored in data.mjs: easeTimes).
std::vector<double> easeTimes() {
    Mulberry32 r(kEaseSeed);
    std::vector<double> ts(kEaseSamples);
    for (auto& t : ts) t = r.next();
    return ts;
}

// Dense t for the accuracy check: an even grid, plus t clustered geometrically at 0, 1/2 and 1
// (where the Newton-hostile curve's vertical tangent sits), mirrored in data.mjs.
std::vector<double> accuracyTimes() {
    std::vector<double> ts;
    for (int i = 0; i <= kAccuracyGrid; ++i) ts.push_back(static_cast<double>(i) / kAccuracyGrid);
    for (int k = 2; k <= 60; ++k) {
        const double h = std::ldexp(1.0, -k);
        ts.push_back(h);
        ts.push_back(1.0 - h);
        ts.push_back(0.5 - h);
        ts.push_back(0.5 + h);
    }
    return ts;
}

// Double-double arithmetic (Dekker / Knuth error-free transformations, ~106-bit), mirrored in
// data.mjs. No FMA: the same operations round the same way in JS.
struct DD {
    double hi, lo;
};
DD twoSum(double a, double b) {
    const double s = a + b, bb = s - a;
    return {s, (a - (s - bb)) + (b - bb)};
}
DD quickTwoSum(double a, double b) {
    const double s = a + b;
    return {s, b - (s - a)};
}
DD twoProd(double a, double b) {
    const double p = a * b;
    const double ca = 134217729.0 * a, ah = ca - (ca - a), al = a - ah;
    const double cb = 134217729.0 * b, bh = cb - (cb - b), bl = b - bh;
    return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}
DD ddAdd(DD x, DD y) {
    DD s = twoSum(x.hi, y.hi);
    const DD t = twoSum(x.lo, y.lo);
    s.lo += t.hi;
    s = quickTwoSum(s.hi, s.lo);
    s.lo += t.lo;
    return quickTwoSum(s.hi, s.lo);
}
DD ddMulD(DD x, double u) {
    DD p = twoProd(x.hi, u);
    p.lo += x.lo * u;
    return quickTwoSum(p.hi, p.lo);
}

// The independent reference for CSS cubic-bezier(x1, y1, x2, y2): x(u) = t solved by bisection
// over the doubles (until lo and hi are adjacent), the sign of x(u) - t decided in
// double-double (power-basis coefficients formed exactly, Horner in DD), then y interpolated
// between the two bracketing u in DD. Error ~ |y'(u)| ulp(u) ~ 1e-16.
struct ReferenceCubicBezier {
    DD ax, bx, cx, ay, by, cy;
    ReferenceCubicBezier(double x1, double y1, double x2, double y2) {
        cx = twoProd(3.0, x1);
        bx = ddAdd(twoProd(3.0, x2), twoProd(-6.0, x1));
        ax = ddAdd(ddAdd(DD{1.0, 0.0}, twoProd(3.0, x1)), twoProd(-3.0, x2));
        cy = twoProd(3.0, y1);
        by = ddAdd(twoProd(3.0, y2), twoProd(-6.0, y1));
        ay = ddAdd(ddAdd(DD{1.0, 0.0}, twoProd(3.0, y1)), twoProd(-3.0, y2));
    }
    static DD horner(DD a, DD b, DD c, double u) {
        return ddMulD(ddAdd(ddMulD(ddAdd(ddMulD(a, u), b), u), c), u);
    }
    double operator()(double t) const {
        if (t <= 0.0) return 0.0;
        if (t >= 1.0) return 1.0;
        double lo = 0.0, hi = 1.0;
        for (int it = 0; it < 2000; ++it) {
            const double mid = lo + 0.5 * (hi - lo);
            if (mid <= lo || mid >= hi) break;
            const DD d = ddAdd(horner(ax, bx, cx, mid), DD{-t, 0.0});
            if (d.hi < 0.0 || (d.hi == 0.0 && d.lo < 0.0))
                lo = mid;
            else
                hi = mid;
        }
        const DD xl = ddAdd(horner(ax, bx, cx, lo), DD{-t, 0.0});
        const DD xh = ddAdd(horner(ax, bx, cx, hi), DD{-t, 0.0});
        const double dl = xl.hi + xl.lo, dh = xh.hi + xh.lo;
        const double f = dh - dl > 0.0 ? -dl / (dh - dl) : 0.0;  // position of t in [x(lo), x(hi)]
        const DD yl = horner(ay, by, cy, lo), yh = horner(ay, by, cy, hi);
        const DD dy = ddAdd(yh, DD{-yl.hi, -yl.lo});
        const DD y = ddAdd(yl, ddMulD(dy, f));
        return y.hi + y.lo;
    }
};

// Closed form of cubic-bezier(1, 0, 0, 1): x = 1/2 + 4 v^3, y = 1/2 + 3v/2 - 2 v^3 with
// v = u - 1/2. A self-check of the reference on the Newton-hostile curve.
double hostileClosedForm(double t) {
    const double v = std::cbrt((t - 0.5) / 4.0);
    return 0.5 + 1.5 * v - 2.0 * v * v * v;
}

struct EaseCase {
    const char* key;
    std::function<ib::Ease()> make;
};
const std::vector<EaseCase>& speedCases() {
    static const std::vector<EaseCase> cases = {
        {"cbInOut", [] { return ib::cubicBezierEase(0.42, 0, 0.58, 1); }},
        {"cbHostile", [] { return ib::cubicBezierEase(1, 0, 0, 1); }},
        {"inOutCubic", [] { return ib::penner("easeInOutCubic"); }},
        {"sine", [] { return ib::easeSine(); }},
        {"outElastic", [] { return ib::penner("easeOutElastic"); }},
        {"outBounce", [] { return ib::penner("easeOutBounce"); }},
    };
    return cases;
}
struct BezierCase {
    const char* key;
    double x1, y1, x2, y2;
};
const std::vector<BezierCase> kAccuracyCurves = {
    {"cbEase", 0.25, 0.1, 0.25, 1},
    {"cbInOut", 0.42, 0, 0.58, 1},
    {"cbBack", 0.68, -0.55, 0.265, 1.55},
    {"cbHostile", 1, 0, 0, 1},
};

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double easeBudget = quick ? 0.5 : 2.0;  // per ease: six of them, each in three rows in Node
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"samples\":" + std::to_string(kEaseSamples) + "}");
    // ---- 4. batch easing of 1M samples ------------------------------------------------------
    {
        const std::vector<double> ts = easeTimes();
        std::vector<double> out(ts.size());
        for (const auto& c : speedCases()) {
            const ib::Ease ease = c.make();
            const Timing t = settle(
                [&] {
                    ease->sample(ts.data(), ts.size(), out.data());
                    sink = sink + out[ts.size() / 2];
                },
                easeBudget);
            double checksum = 0;
            for (double v : out) checksum += v;
            emit("{\"bench\":\"ease\",\"key\":\"" + std::string(c.key) +
                 "\",\"impl\":\"native\",\"unit\":\"ns/sample\",\"name\":\"" + ease->name() +
                 "\"," + timingJson(t, kEaseSamples * 1e-9) + ",\"checksum\":" + num(checksum) +
                 "}");
        }
    }


    // ---- 5. cubic-bezier accuracy against the double-double reference ---------------------
    {
        const std::vector<double> ts = accuracyTimes();
        std::vector<double> got(ts.size());
        for (const auto& c : kAccuracyCurves) {
            const ReferenceCubicBezier ref(c.x1, c.y1, c.x2, c.y2);
            const ib::Ease ease = ib::cubicBezierEase(c.x1, c.y1, c.x2, c.y2);
            ease->sample(ts.data(), ts.size(), got.data());
            double errMax = 0, errT = 0, errGrid = 0, refSum = 0, self = -1, atErr = 0;
            for (std::size_t i = 0; i < ts.size(); ++i) {
                const double y = ref(ts[i]);
                refSum += y;
                const double e = std::fabs(got[i] - y);
                if (i <= static_cast<std::size_t>(kAccuracyGrid)) errGrid = std::max(errGrid, e);
                if (e > errMax) {
                    errMax = e;
                    errT = ts[i];
                }
                atErr = std::max(atErr, std::fabs(ease->at(ts[i]) - got[i]));
                if (!std::strcmp(c.key, "cbHostile"))
                    self = std::max(self, std::fabs(hostileClosedForm(ts[i]) - y));
            }
            emit("{\"bench\":\"easeAccuracy\",\"key\":\"" + std::string(c.key) +
                 "\",\"impl\":\"native\",\"points\":" + std::to_string(ts.size()) +
                 ",\"errMax\":" + num(errMax) + ",\"errAtT\":" + num(errT) + ",\"errMaxGrid\":" + num(errGrid) +
                 ",\"atVsSample\":" + num(atErr) + ",\"refSum\":" + num(refSum) +
                 (self >= 0 ? ",\"refSelfCheck\":" + num(self) : std::string()) + "}");
        }
    }
    // ---- 6. CSS linear() export near its limits (Node prints it beside wasm) ---------------
    {
        const ib::Ease ease = ib::cubicBezierEase(0, -7.6, 0.18, -7.6);
        for (double tolerance : {1e-4, 1e-7}) {
            auto once = [&] {
                const auto t0 = std::chrono::steady_clock::now();
                const ib::CssLinear r = ib::toCssLinear(*ease, tolerance);
                sink = sink + r.maxError;
                return std::make_pair(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                                      r.stops.size());
            };
            const auto [cold, stops] = once();
            std::array<double, 3> warm{};
            for (double& w : warm) w = once().first;
            std::sort(warm.begin(), warm.end());
            // Keyed by the tolerance's decimal exponent (overshoot:7 for 1e-7).
            const int exponent = static_cast<int>(std::lround(-std::log10(tolerance)));
            emit("{\"bench\":\"cssLinear\",\"key\":\"overshoot:" + std::to_string(exponent) +
                 "\",\"impl\":\"native\",\"stops\":" + std::to_string(stops) + ",\"msCold\":" + num(cold) +
                 ",\"msWarm\":" + num(warm[1]) + "}");
        }
    }
    if (out != stdout) std::fclose(out);
    return 0;
}
