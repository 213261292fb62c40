// SPDX-License-Identifier: MIT
// bench/native/topics/arclength.cpp: the length of 1000 cubics (100 near-cusp) and 1M
// parameter(s) queries on one cubic, native, with errors against a reference computed here
// independently of the library (graded composite Gauss-Legendre, see referenceLength).
// bench/node/topics/arclength.mjs builds the same data (bench/node/data.mjs mirrors this file
// operation by operation) and puts WASM, bezier-js and three.js beside it.
//   inbetween_bench_arclength [--out FILE] [--quick]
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

struct P2 {
    double x, y;
};
using Cubic = std::array<P2, 4>;

constexpr int kLengthCurves = 1000;
constexpr int kQueries = 1000000;
constexpr std::uint32_t kLengthSeed = 12345;
constexpr std::uint32_t kQuerySeed = 777;

// The parameter(s) queries: one cubic Bezier segment with a large speed variation (no cusp).
const Cubic kParamCubic = {P2{0, 0}, P2{2, 20}, P2{40, 25}, P2{50, 0}};

// Polar form of a cubic Bezier: de Casteljau with t1, t2, t3 at the three levels.
P2 lerp(P2 p, P2 q, double t) { return {p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t}; }
P2 blossom(const P2* c, double t1, double t2, double t3) {
    const P2 a0 = lerp(c[0], c[1], t1), a1 = lerp(c[1], c[2], t1), a2 = lerp(c[2], c[3], t1);
    const P2 b0 = lerp(a0, a1, t2), b1 = lerp(a1, a2, t2);
    return lerp(b0, b1, t3);
}

// The length set: 1000 cubics; every 10th (i % 10 == 9) is near-cusp.
bool isNearCusp(int i) { return i % 10 == 9; }

std::vector<Cubic> lengthSet() {
    Mulberry32 r(kLengthSeed);
    std::vector<Cubic> out;
    out.reserve(kLengthCurves);
    for (int i = 0; i < kLengthCurves; ++i) {
        Cubic c{};
        if (!isNearCusp(i)) {
            for (auto& p : c) {
                p.x = 100.0 * r.next();
                p.y = 100.0 * r.next();
            }
        } else {
            // (0,0) (1,1) (0,1) (1,0) has an exact cusp at t = 1/2; move P2 by delta in
            // [1e-8, 1e-2] in a random direction, then scale, rotate and translate.
            const double delta = std::pow(10.0, -2.0 - 6.0 * r.next());
            double dx = 2.0 * r.next() - 1.0, dy = 2.0 * r.next() - 1.0;
            const double dh = std::sqrt(dx * dx + dy * dy);
            dx /= dh;
            dy /= dh;
            const double scale = 10.0 + 90.0 * r.next();
            double cs = 2.0 * r.next() - 1.0, sn = 2.0 * r.next() - 1.0;
            const double rh = std::sqrt(cs * cs + sn * sn);
            cs /= rh;
            sn /= rh;
            const double tx = 100.0 * r.next(), ty = 100.0 * r.next();
            P2 base[4] = {{0, 0}, {1, 1}, {delta * dx, 1 + delta * dy}, {1, 0}};
            // Every other one: the piece over [a, b] (a in [0, 0.4], b in [0.6, 1]), so that
            // the near-cusp sits at a random t instead of t = 1/2.
            if ((i / 10) % 2 == 1) {
                const double a = 0.4 * r.next(), b = 0.6 + 0.4 * r.next();
                const P2 q[4] = {blossom(base, a, a, a), blossom(base, a, a, b),
                                 blossom(base, a, b, b), blossom(base, b, b, b)};
                for (int k = 0; k < 4; ++k) base[k] = q[k];
            }
            for (int k = 0; k < 4; ++k) {
                const double x = base[k].x, y = base[k].y;
                c[k].x = scale * (cs * x - sn * y) + tx;
                c[k].y = scale * (sn * x + cs * y) + ty;
            }
        }
        out.push_back(c);
    }
    return out;
}

// ---- independent reference arc length ---------------------------------------------------

struct GaussLegendre {
    std::vector<double> x, w;  // on [-1, 1]
    explicit GaussLegendre(int n) : x(n), w(n) {
        const double pi = 3.14159265358979323846;
        for (int i = 0; i < n; ++i) {
            double z = std::cos(pi * (i + 0.75) / (n + 0.5)), pp = 1.0;
            for (int it = 0; it < 100; ++it) {
                double p1 = 1.0, p2 = 0.0;
                for (int j = 1; j <= n; ++j) {
                    const double p3 = p2;
                    p2 = p1;
                    p1 = ((2.0 * j - 1.0) * z * p2 - (j - 1.0) * p3) / j;
                }
                pp = n * (z * p1 - p2) / (z * z - 1.0);
                const double z1 = z;
                z = z1 - p1 / pp;
                if (std::fabs(z - z1) < 1e-16) break;
            }
            x[i] = z;
            w[i] = 2.0 / ((1.0 - z * z) * pp * pp);
        }
    }
};

struct Speed {
    P2 d0, d1, d2;
    explicit Speed(const Cubic& c)
        : d0{c[1].x - c[0].x, c[1].y - c[0].y},
          d1{c[2].x - c[1].x, c[2].y - c[1].y},
          d2{c[3].x - c[2].x, c[3].y - c[2].y} {}
    P2 d1at(double t) const {
        const double m = 1.0 - t, a = 3.0 * m * m, b = 6.0 * m * t, c = 3.0 * t * t;
        return {a * d0.x + b * d1.x + c * d2.x, a * d0.y + b * d1.y + c * d2.y};
    }
    double operator()(double t) const {
        const P2 d = d1at(t);
        return std::sqrt(d.x * d.x + d.y * d.y);
    }
    // P'(t) . P''(t): its roots are the extrema of the speed (the near-cusp minima).
    double g(double t) const {
        const P2 d = d1at(t);
        const double m = 1.0 - t;
        const double ex = 6.0 * (m * (d1.x - d0.x) + t * (d2.x - d1.x));
        const double ey = 6.0 * (m * (d1.y - d0.y) + t * (d2.y - d1.y));
        return d.x * ex + d.y * ey;
    }
};

struct Neumaier {
    double s = 0.0, c = 0.0;
    void add(double v) {
        const double t = s + v;
        if (std::fabs(s) >= std::fabs(v))
            c += (s - t) + v;
        else
            c += (v - t) + s;
        s = t;
    }
    double value() const { return s + c; }
};

const GaussLegendre& gl20() {
    static const GaussLegendre g(20);
    return g;
}

double glPanel(const Speed& f, double a, double b, const GaussLegendre& g) {
    const double h = 0.5 * (b - a), m = 0.5 * (a + b);
    double s = 0.0;
    for (std::size_t i = 0; i < g.x.size(); ++i) s += g.w[i] * f(m + h * g.x[i]);
    return s * h;
}

// Length of the cubic over [0, 1]: split at the speed's extrema (roots of P'.P'', found by
// sampling + bisection), then on each piece panels graded geometrically towards both ends
// (widths halving 50 times), each panel cut into `sub` equal parts with a 20-point rule.
double referenceLength(const Cubic& c, int sub = 2) {
    const Speed f(c);
    std::vector<double> br{0.0};
    const int samples = 256;
    double ta = 0.0, ga = f.g(0.0);
    for (int k = 1; k <= samples; ++k) {
        const double tb = static_cast<double>(k) / samples, gb = f.g(tb);
        if ((ga < 0.0 && gb > 0.0) || (ga > 0.0 && gb < 0.0)) {
            double lo = ta, hi = tb, glo = ga;
            for (int it = 0; it < 80; ++it) {
                const double mid = 0.5 * (lo + hi), gm = f.g(mid);
                if ((gm < 0.0) == (glo < 0.0)) {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            const double root = 0.5 * (lo + hi);
            if (root > br.back() && root < 1.0) br.push_back(root);
        }
        ta = tb;
        ga = gb;
    }
    br.push_back(1.0);
    Neumaier sum;
    const auto& g = gl20();
    auto addPanel = [&](double a, double b) {
        const double w = (b - a) / sub;
        for (int j = 0; j < sub; ++j) sum.add(glPanel(f, a + j * w, j + 1 == sub ? b : a + (j + 1) * w, g));
    };
    for (std::size_t k = 0; k + 1 < br.size(); ++k) {
        const double a = br[k], b = br[k + 1], m = 0.5 * (a + b);
        const int levels = 50;
        double hiL = m, hiR = m;
        for (int l = 1; l <= levels; ++l) {
            const double loL = a + (m - a) * std::ldexp(1.0, -l);
            addPanel(loL, hiL);
            hiL = loL;
            const double loR = b - (b - m) * std::ldexp(1.0, -l);
            addPanel(hiR, loR);
            hiR = loR;
        }
        addPanel(a, hiL);
        addPanel(hiR, b);
    }
    return sum.value();
}

// s(t) from 0 for a smooth cubic: cumulative table at K equal panels + one short panel.
struct ReferenceDistance {
    Speed f;
    std::vector<double> cum;
    int K;
    GaussLegendre g{12};
    ReferenceDistance(const Cubic& c, int panels) : f(c), cum(panels + 1, 0.0), K(panels) {
        Neumaier s;
        for (int k = 0; k < K; ++k) {
            s.add(glPanel(f, static_cast<double>(k) / K, static_cast<double>(k + 1) / K, gl20()));
            cum[k + 1] = s.value();
        }
    }
    double operator()(double t) const {
        int k = static_cast<int>(t * K);
        if (k >= K) k = K - 1;
        if (k < 0) k = 0;
        const double a = static_cast<double>(k) / K;
        return cum[k] + glPanel(f, a, t, g);
    }
};

ib::Curve cubicCurve(const Cubic& c) {
    std::vector<glm::dvec2> p;
    for (const auto& q : c) p.emplace_back(q.x, q.y);
    return ib::bezier(ib::PointList(p));
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 5.0;
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) + "\",\"lengthCurves\":" + std::to_string(kLengthCurves) + ",\"queries\":" + std::to_string(kQueries) + "}");
    // ---- 2. arc length of 1000 cubics -----------------------------------------------------
    {
        const std::vector<Cubic> set = lengthSet();
        std::vector<ib::Curve> curves;
        curves.reserve(set.size());
        for (const auto& c : set) curves.push_back(cubicCurve(c));
        std::vector<double> ref(set.size()), refCheck(set.size());
        const double r0 = now();
        for (std::size_t i = 0; i < set.size(); ++i) ref[i] = referenceLength(set[i]);
        const double refTime = now() - r0;
        double refSelf = 0, refSum = 0;
        for (std::size_t i = 0; i < set.size(); ++i) {
            refCheck[i] = referenceLength(set[i], 4);
            refSelf = std::max(refSelf, std::fabs(refCheck[i] - ref[i]) / ref[i]);
            refSum += ref[i];
        }
        std::vector<double> got(set.size());
        const Timing t = settle(
            [&] {
                for (std::size_t i = 0; i < curves.size(); ++i) got[i] = ib::length(curves[i]);
                sink = sink + got[0];
            },
            budget);
        std::vector<double> errAll, errCusp, errMid, errOff;
        for (std::size_t i = 0; i < set.size(); ++i) {
            const double e = std::fabs(got[i] - ref[i]) / ref[i];
            errAll.push_back(e);
            if (isNearCusp(static_cast<int>(i))) {
                errCusp.push_back(e);
                ((i / 10) % 2 == 1 ? errOff : errMid).push_back(e);
            }
        }
        const Stats a = stats(errAll), c = stats(errCusp), cm = stats(errMid), co = stats(errOff);
        emit("{\"bench\":\"length\",\"impl\":\"native\",\"unit\":\"us/curve\"," +
             timingJson(t, set.size() * 1e-6) + ",\"errMax\":" + num(a.max) +
             ",\"errMedian\":" + num(a.median) + ",\"cuspErrMax\":" + num(c.max) +
             ",\"cuspErrMedian\":" + num(c.median) + ",\"cuspMidErrMax\":" + num(cm.max) +
             ",\"cuspOffErrMax\":" + num(co.max) + ",\"refSum\":" + num(refSum) +
             ",\"refSelfCheck\":" + num(refSelf) + ",\"refSeconds\":" + num(refTime) + "}");
    }

    // ---- 3. parameter(s) queries ------------------------------------------------------------
    {
        const ib::Curve curve = cubicCurve(kParamCubic);
        // Build time: the median of 21 builds (the first one pays for cold caches).
        std::vector<double> builds;
        for (int i = 0; i < 21; ++i) {
            const double b0 = now();
            const ib::ArcLengthTable once(curve);
            builds.push_back(now() - b0);
            sink = sink + once.length();
        }
        const double buildTime = stats(builds).median;
        const ib::ArcLengthTable table(curve);
        const double L = table.length();
        Mulberry32 r(kQuerySeed);
        std::vector<double> ss(kQueries), us(kQueries);
        for (auto& s : ss) s = r.next() * L;
        const Timing t = settle(
            [&] {
                table.parameters(ss.data(), ss.size(), us.data());
                sink = sink + us[0];
            },
            budget);
        const ReferenceDistance sref(kParamCubic, 4096);
        const double Lref = referenceLength(kParamCubic);
        std::vector<double> err(kQueries);
        for (int i = 0; i < kQueries; ++i) err[i] = std::fabs(sref(us[i]) - ss[i]);
        const Stats e = stats(err);
        // Self-check of the fast reference distance against the full graded rule.
        double selfCheck = std::fabs(sref(1.0) - Lref);
        emit("{\"bench\":\"parameter\",\"impl\":\"native\",\"unit\":\"ns/query\"," +
             timingJson(t, kQueries * 1e-9) + ",\"errMax\":" + num(e.max) +
             ",\"errMedian\":" + num(e.median) + ",\"length\":" + num(L) +
             ",\"refLength\":" + num(Lref) + ",\"refSelfCheck\":" + num(selfCheck) +
             ",\"tableBuildUs\":" + num(buildTime * 1e6) +
             ",\"entries\":" + std::to_string(table.entries().size()) + "}");
    }
    if (out != stdout) std::fclose(out);
    return 0;
}
