// SPDX-License-Identifier: MIT
// The CSS cubic-bezier() ease (easing.hpp): s(t) = y(u) where x(u) = t, for the Bezier from
// (0, 0) to (1, 1) with control points (x1, y1), (x2, y2). value() runs a two-lane kernel
// (a graded table of the inverse, then one Newton step) with a robust solver behind it for
// the samples the table does not cover; slope() and curvature() solve for u the same way.
#include "inbetween/easing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "check.hpp"
#include "dd.hpp"
#include "simd.hpp"

// The kernel is written for two lanes only (GCC and Clang, the compilers the build supports,
// have the vector extensions natively and in WASM).
#ifndef INBETWEEN_LANE2
#error "cubic_bezier_ease.cpp needs GCC / Clang vector extensions (simd::Lane2)"
#endif

namespace inbetween {

using detail::fail;
using detail::num;

namespace {

using simd::Bits2;
using simd::bitsOf;
using simd::fromBits;
using simd::Lane2;
using simd::maxWith;
using simd::splat;
using simd::stepAt;

constexpr double kInf = std::numeric_limits<double>::infinity();

class CubicBezierEase final : public DistanceTime {
public:
    CubicBezierEase(double x1, double y1, double x2, double y2) : x1_(x1), y1_(y1), x2_(x2), y2_(y2) {
        // Power form of B(u) with P0 = (0, 0), P3 = (1, 1): c = 3 p1, b = 3 (p2 - p1) - c,
        // a = 1 - c - b, so B(u) = ((a u + b) u + c) u.
        cx_ = 3.0 * x1;
        bx_ = 3.0 * (x2 - x1) - cx_;
        ax_ = 1.0 - cx_ - bx_;
        cy_ = 3.0 * y1;
        by_ = 3.0 * (y2 - y1) - cy_;
        ay_ = 1.0 - cy_ - by_;
        for (int i = 0; i <= kTable; ++i) {
            xt_[i] = x(static_cast<double>(i) / kTable);
            dxt_[i] = dx(static_cast<double>(i) / kTable);
        }
        xt_[0] = 0.0;
        xt_[kTable] = 1.0;
        xtSorted_ = std::is_sorted(xt_, xt_ + kTable + 1);
        initShifted();
        buildGradedTable();
    }
    std::string name() const override {
        return "cubicBezier(" + num(x1_) + ", " + num(y1_) + ", " + num(x2_) + ", " + num(y2_) + ")";
    }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<CubicBezierEase>(*this); }
    std::optional<std::array<double, 4>> cubicBezier() const override {
        return std::array<double, 4>{x1_, y1_, x2_, y2_};
    }

protected:
    double value(double t) const override { return twoEnds_ ? valueWith<true>(t) : valueWith<false>(t); }
    double slope(double t) const override { return slopeAtU(solveU(t)); }
    double curvature(double t) const override { return curvatureAtU(solveU(t)); }
    // Two samples per step through the same kernel value() uses (at(t) runs it on {t, t}), and
    // the same robust fallback, so sample() and at() agree bit for bit.
    void values(const double* ts, std::size_t n, double* out) const override {
        if (twoEnds_) valuesWith<true>(ts, n, out);
        else valuesWith<false>(ts, n, out);
    }

private:
    template <bool TwoEnds>
    double valueWith(double t) const {
        const Kernel<TwoEnds> k = kernel<TwoEnds>();
        const Lane2 u = k.u(splat(t));
        if (u[0] - u[0] == 0.0) return k.y(u)[0];
        return y(robustSolve(t));
    }
    template <bool TwoEnds>
    void valuesWith(const double* ts, std::size_t n, double* out) const {
        std::size_t i = 0;
        bool redo = false;
        const Kernel<TwoEnds> k = kernel<TwoEnds>();
        Bits2 flagged = {0, 0};
        // Two passes per chunk (the table's start into out, then Newton and y): each pass has
        // half the dependency chain, so the out-of-order core overlaps more samples (one pass
        // is bound by the chain, not by the arithmetic).
        for (; i + 2 <= n;) {
            const std::size_t end = i + std::min<std::size_t>(256, (n - i) & ~std::size_t{1});
            for (std::size_t j = i; j < end; j += 2) {
                const Lane2 w0 = k.guess(Lane2{ts[j], ts[j + 1]});
                out[j] = w0[0];
                out[j + 1] = w0[1];
            }
            for (std::size_t j = i; j < end; j += 2) {
                const Lane2 u = k.newton(Lane2{ts[j], ts[j + 1]}, Lane2{out[j], out[j + 1]});
                flagged |= bitsOf(u - u);  // +0 unless u is NaN or infinite (a marked entry)
                const Lane2 s = k.y(u);
                out[j] = s[0];
                out[j + 1] = s[1];
            }
            i = end;
        }
        redo = (flagged[0] | flagged[1]) != 0;
        const std::size_t vecEnd = i;
        for (; i < n; ++i) out[i] = valueWith<TwoEnds>(ts[i]);
        if (redo)
            for (std::size_t j = 0; j < vecEnd; ++j)
                if (out[j] - out[j] != 0.0) out[j] = y(robustSolve(ts[j]));
    }

    static constexpr int kTable = 64;

    // ---- fast path: a graded table of the inverse -----------------------------------------
    // x is expanded about a centre u0 (the point of least x' among u = 0, u = 1 and the
    // inflection -b/(3a)): x(u0 + w) = D + C w + B w^2 + A w^3, D in double-double. With
    // r = t - D the inverse w(r) is tabulated on intervals of |r| that are uniform within each
    // octave (kSub per octave, 2^-20 <= |r| < 1, each sign of r): the index is the exponent and
    // top mantissa bits of |r|, and the position s in [0, 1) the remaining mantissa bits, so
    // no division or conversion. A cube-root (x' = 0 at an inflection, x1 = 1, x2 = 0) or
    // square-root (x1 = 0, x2 = 1) singularity of w(r) at r = 0 is then smooth on every
    // interval at that interval's scale. A curve steep at both ends (buildGradedTable) takes
    // r = t below 1/2 and r = t - 1 above, about u0 = 0. On each interval w ~ c0 + c1 s + c2 s^2 + c3 s^3,
    // the cubic Hermite interpolant of nodes solved by the robust solver with slopes
    // dw/ds = +-h / x'; Hermite error ~ h^4 |w''''| / 384 (relative ~3e-3 / kSub^4 ~ 4e-8 for
    // a cube root). One Newton step on the expansion, w -= (x - t) / x', squares that
    // (relative error (e/w)^2 near a cube root), leaving the round-off of x (~1e-16 / x').
    // The expansion keeps r and A w^3 + C w accurate where x' is tiny (the power form pins u
    // only to cbrt(ulp / a) there). An interval whose result is not within 1e-13 |y| of the
    // robust answer at s = 1/4, 1/2, 3/4 (the Hermite error is a smooth bump ~ s^2 (1 - s)^2),
    // or with x' <= 1e-6 at a node or non-finite coefficients, holds NaN, and so do the
    // intervals outside the table (|r| < 2^-20, |r| >= 1: only t = 0, 1 and t within 2^-20
    // of D; t = 1/2 cuts the last interval of each half with two ends, Hermite on the part):
    // its samples come out NaN and go to the robust solver (values() redoes them after its
    // vector loop). Intervals cut by t = 0 or 1 (D != 1/2) interpolate on their part in [0, 1].
    // Build cost: ~4 robust solves per interval, ~0.1 ms per curve.
    static constexpr int kSubBits = 4, kSub = 1 << kSubBits;
    static constexpr int kOct = 22;                   // octave 0: |r| < 2^-20, 21: [1, 2)
    static constexpr int kSide = kOct * kSub;         // entries per sign of r
    static constexpr std::uint64_t kBase = static_cast<std::uint64_t>(1023 - (kOct - 1)) << kSubBits;
    static constexpr int kShift = 52 - kSubBits;
    static constexpr std::uint64_t kAbs = 0x7fffffffffffffffULL, kLow = (1ULL << kShift) - 1,
                                   kOneBits = 0x3ff0000000000000ULL;
    struct GradedEntry {
        double c[4];
    };
    static constexpr double kTiny = 0x1p-21;  // 2^-(kOct - 1): the start of octave 0
    static_assert(kOct == 22, "kTiny is 2^-(kOct - 1)");

    static void coefficients(const GradedEntry* tab, Bits2 i, Lane2 (&k)[4]) {
        const double* p = tab[i[0]].c;
        const double* q = tab[i[1]].c;
        for (int j = 0; j < 4; ++j) k[j] = Lane2{p[j], q[j]};
    }
    // The kernel's constants, copied into a local by values() so that the compiler keeps them
    // in registers (stores to out could otherwise alias the members).
    template <bool TwoEnds>
    struct Kernel {
        double Dhi, Dlo, u0, A, B, C, A3, B2, ay, by, cy;
        const GradedEntry* tab;
        // The table's start w0 for t (NaN where the table is marked).
        template <class V>
        V guess(V t) const {
            using U = decltype(bitsOf(t));
            V r = (t - Dhi) - Dlo;
            if constexpr (TwoEnds) r = r - stepAt(t, 0.5);  // t - 1 for t >= 1/2
            const U rb = bitsOf(r);
            const U ab = bitsOf(maxWith(fromBits(rb & kAbs), kTiny));
            const U idx = ((ab >> kShift) - kBase) + ((U{} - (rb >> 63)) & static_cast<std::uint64_t>(kSide));
            const V s = (fromBits((ab & kLow) | kOneBits) - 1.0) * static_cast<double>(kSub);
            V k[4];
            coefficients(tab, idx, k);
            return k[0] + s * (k[1] + s * (k[2] + s * k[3]));
        }
        // u = u0 + w after one Newton step from w0 (NaN or +-Infinity where w0 is NaN).
        template <class V>
        V newton(V t, V w) const {
            const V r = (t - Dhi) - Dlo;
            const V g = ((A * w + B) * w + C) * w - r;
            const V gp = (A3 * w + B2) * w + C;
            return u0 + (w - g / gp);
        }
        template <class V>
        V u(V t) const { return newton(t, guess(t)); }
        template <class V>
        V y(V u) const { return ((ay * u + by) * u + cy) * u; }
    };
    template <bool TwoEnds>
    Kernel<TwoEnds> kernel() const {
        return {gDhi_, gDlo_, gu0_, gA_, gB_, gC_, gA3_, gB2_, ay_, by_, cy_, table_.data()};
    }
    template <class V>
    V fastU(V t) const { return twoEnds_ ? kernel<true>().u(t) : kernel<false>().u(t); }
    double solveU(double t) const {
        const double u = fastU(splat(t))[0];
        return u - u == 0.0 ? u : robustSolve(t);
    }

    // x(u0 + w) = D + C w + B w^2 + A w^3 (C clamped to >= 0), D as double-double: the
    // Taylor coefficients of x about u0, from the power form formed in double-double from x1,
    // x2 (exact for (1, y1, 0, y2) about 1/2: D = 1/2, C = B = 0, A = 4; and about 0 and 1).
    // The graded table's Newton step and the inflection form (solveShifted) both use it.
    struct Expansion {
        double u0 = 0.0, A = 0.0, B = 0.0, C = 0.0, Dhi = 0.0, Dlo = 0.0;
    };
    struct PowerFormDD {
        dd::DD a, b, c;  // x(u) = ((a u + b) u + c) u
    };
    static PowerFormDD powerFormX(double x1, double x2) {
        using namespace dd;
        const DD c = twoProd(3.0, x1);
        const DD b = add(twoProd(3.0, x2), twoProd(-6.0, x1));
        const DD a = add(add(DD{1.0, 0.0}, twoProd(3.0, x1)), twoProd(-3.0, x2));
        return {a, b, c};
    }
    static Expansion expandAt(const PowerFormDD& p, double u0) {
        using namespace dd;
        const DD a3 = mul(p.a, 3.0), b2 = mul(p.b, 2.0);
        const DD B = add(mul(a3, u0), p.b);                                       // x''(u0) / 2
        const DD C = add(mul(add(mul(a3, u0), b2), u0), p.c);                     // x'(u0)
        const DD D = mul(add(mul(add(mul(p.a, u0), p.b), u0), p.c), u0);          // x(u0)
        return {u0, p.a.hi + p.a.lo, B.hi + B.lo, std::max(0.0, C.hi + C.lo), D.hi, D.lo};
    }
    // 2^e for a normal exponent, from its bits (std::ldexp is a libm call in WASM).
    static double powerOfTwo(int e) {
        const std::uint64_t bits = static_cast<std::uint64_t>(1023 + e) << 52;
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return v;
    }
    void buildGradedTable() {
        double u0 = 0.0, least = dx(0.0);
        if (dx(1.0) < least) { u0 = 1.0; least = dx(1.0); }
        if (ax_ > 0.0) {
            const double ui = -bx_ / (3.0 * ax_);
            if (ui > 0.0 && ui < 1.0 && dx(ui) < least) u0 = ui;
        }
        // Both ends steep in u (x'(0), x'(1) < 1/2, e.g. x1 = 0 and x2 = 1): t < 1/2 is indexed
        // by r = t, t >= 1/2 by r = t - 1, so that each end is at r = 0 of its half; Newton runs
        // on the power form (the expansion about 0).
        const bool twoEnds = dx(0.0) < 0.5 && dx(1.0) < 0.5;
        const Expansion g = expandAt(powerFormX(x1_, x2_), twoEnds ? 0.0 : u0);
        gu0_ = g.u0;
        gA_ = g.A;
        gB_ = g.B;
        gC_ = g.C;
        gA3_ = 3.0 * gA_;
        gB2_ = 2.0 * gB_;
        gDhi_ = g.Dhi;
        gDlo_ = g.Dlo;
        twoEnds_ = twoEnds;
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        table_.assign(2 * kSide, GradedEntry{{kNaN, kNaN, kNaN, kNaN}});
        const double tol = 1e-13 * std::max({1.0, std::fabs(y1_), std::fabs(y2_)});
        const double D = gDhi_ + gDlo_;
        // Per half of the table (sign of r): its centre in t, and |r| where its part of [0, 1]
        // ends (t = 1 or 0, or t = 1/2 with two ends).
        const double centre[2] = {gDhi_, twoEnds ? 1.0 : gDhi_};
        const double tEnd[2] = {twoEnds ? 0.5 : 1.0, twoEnds ? 0.5 : 0.0};
        const double rEnd[2] = {twoEnds ? 0.5 : 1.0 - D, twoEnds ? 0.5 : D};
        auto interval = [&](int side, int o, int j, double& lo, double& h, double& L) {
            // scale = 2^(o - 21) exactly, so lo and h are the exact binary fractions
            const double scale = powerOfTwo(o - kOct + 1);
            h = scale * (1.0 / kSub);
            lo = (1.0 + static_cast<double>(j) / kSub) * scale;
            L = std::min(1.0, (rEnd[side] - lo) / h);  // < 1: the half's part of [0, 1] ends inside
            return lo < rEnd[side];
        };
        bool built[2 * kSide] = {};
        for (int side = 0; side < 2; ++side) {
            const double sg = side == 0 ? 1.0 : -1.0;
            // w and dw/ds (s = (|r| - lo) / h) at |r| = rho, or at the half's end if atEnd; an
            // interval's upper node is the next one's lower node (kept, not solved again)
            double lastRho = -1.0, lastW = 0.0, lastD = 0.0;
            int hint = bracketOf(centre[side]);
            auto node = [&](double rho, bool atEnd, double h, double& w, double& m) {
                double d;
                if (!atEnd && rho == lastRho) {
                    w = lastW;
                    d = lastD;
                } else {
                    const double t = atEnd ? tEnd[side] : centre[side] + sg * rho;
                    w = solveNear(std::min(1.0, std::max(0.0, t)), hint) - gu0_;
                    d = (gA3_ * w + gB2_) * w + gC_;
                    if (!atEnd) { lastRho = rho; lastW = w; lastD = d; }
                }
                m = sg * h / d;
                return d > 1e-6;
            };
            for (int o = 1; o < kOct - 1; ++o)
                for (int j = 0; j < kSub; ++j) {
                    double lo, h, L;
                    if (!interval(side, o, j, lo, h, L)) continue;
                    double w0, m0, wL, mL;
                    bool ok = node(lo, false, h, w0, m0);
                    ok = node(lo + h, L < 1.0, h, wL, mL) && ok;
                    GradedEntry& e = table_[side * kSide + o * kSub + j];
                    double* c = e.c;
                    c[0] = w0;
                    c[1] = m0;
                    c[2] = (3.0 * (wL - w0) / L - 2.0 * m0 - mL) / L;
                    c[3] = (2.0 * (w0 - wL) / L + m0 + mL) / (L * L);
                    for (double ci : e.c) ok = ok && std::isfinite(ci);
                    if (ok) built[side * kSide + o * kSub + j] = true;
                    else c[0] = c[1] = c[2] = c[3] = kNaN;
                }
        }
        // Checked once all entries are in: a check point reads only its own entry.
        for (int side = 0; side < 2; ++side) {
            int hint = bracketOf(centre[side]);
            for (int o = 1; o < kOct - 1; ++o)
                for (int j = 0; j < kSub; ++j) {
                    const int k = side * kSide + o * kSub + j;
                    double lo, h, L;
                    if (!built[k] || !interval(side, o, j, lo, h, L)) continue;
                    bool ok = true;
                    double tq[3], uf[3];
                    for (int q = 1; q <= 3; ++q)
                        tq[q - 1] = centre[side] + (side == 0 ? 1.0 : -1.0) * (lo + 0.25 * q * L * h);
                    // the fast answers two at a time (the lanes are independent: each is what
                    // fastU(splat(t)) gives); a point outside (0, 1) is computed but not used
                    const Lane2 u01 = fastU(Lane2{tq[0], tq[1]});
                    uf[0] = u01[0];
                    uf[1] = u01[1];
                    uf[2] = fastU(splat(tq[2]))[0];
                    for (int q = 0; q < 3 && ok; ++q) {
                        const double t = tq[q];
                        if (!(t > 0.0 && t < 1.0)) continue;
                        ok = std::fabs(y(uf[q]) - y(solveNear(t, hint))) <= tol;
                    }
                    if (!ok) table_[k].c[0] = table_[k].c[1] = table_[k].c[2] = table_[k].c[3] = kNaN;
                }
        }
    }

    // ---- inflection form (x1 near 1, x2 near 0) -------------------------------------------
    // With w = u - u0, u0 = -b/(3a) (x'' = 0 there), x = D + C w + B w^2 + A w^3 with
    // C = x'(u0) = min x' and B ~ 0. When C is tiny the power form pins u only to
    // cbrt(ulp / a) ~ 3e-6 near t = D (x - t is a difference of O(1) numbers that agree to
    // A w^3); here D - t is formed exactly (double-double D, Sterbenz) and A w^3 + C w is
    // evaluated with small relative error, so w keeps full relative accuracy. The
    // coefficients are formed in double-double from x1, x2 (exact for (1, y1, 0, y2):
    // u0 = 1/2, C = B = 0, D = 1/2, A = 4).
    void initShifted() {
        shifted_ = false;
        const PowerFormDD p = powerFormX(x1_, x2_);
        if (!(p.a.hi > 0.0)) return;
        const double u0 = -(p.b.hi + p.b.lo) / (3.0 * (p.a.hi + p.a.lo));
        if (!(u0 > 0.0 && u0 < 1.0)) return;
        const Expansion e = expandAt(p, u0);
        if (!(e.C < 1e-2)) return;  // x' >= 0.01 everywhere: the power form is fine
        shifted_ = true;
        su0_ = e.u0;
        sA_ = e.A;
        sB_ = e.B;
        sC_ = e.C;
        sDhi_ = e.Dhi;
        sDlo_ = e.Dlo;
    }
    // Solves A w^3 + B w^2 + C w = r, r = (t - D) (A > 0, C >= 0, B ~ 0: increasing, convex
    // for w > 0, concave for w < 0). Start at min(cbrt(|r|/A), |r|/C) (both bound |w|) with
    // the sign of r; Newton then moves monotonically towards 0 and the root, so it stops
    // when a step no longer shrinks |w| (C = 0: the cube root itself, one check).
    double solveShifted(double t) const {
        if (t <= 0.0) return 0.0;
        if (t >= 1.0) return 1.0;
        const double r = (t - sDhi_) - sDlo_;
        if (r == 0.0) return su0_;
        const double ar = std::fabs(r);
        double w = std::cbrt(ar / sA_);
        if (sC_ > 0.0) w = std::min(w, ar / sC_);
        if (r < 0.0) w = -w;
        for (int it = 0; it < 100; ++it) {
            const double g = ((sA_ * w + sB_) * w + sC_) * w - r;
            const double gp = (3.0 * sA_ * w + 2.0 * sB_) * w + sC_;
            if (!(gp > 0.0)) break;
            const double next = w - g / gp;
            if (!(std::fabs(next) < std::fabs(w)) || (next > 0.0) != (w > 0.0)) break;
            w = next;
        }
        return std::min(1.0, std::max(0.0, su0_ + w));
    }
    double robustSolve(double t) const { return shifted_ ? solveShifted(t) : solve(t); }

    double x(double u) const { return ((ax_ * u + bx_) * u + cx_) * u; }
    double y(double u) const { return ((ay_ * u + by_) * u + cy_) * u; }
    double dx(double u) const { return (3.0 * ax_ * u + 2.0 * bx_) * u + cx_; }
    double dy(double u) const { return (3.0 * ay_ * u + 2.0 * by_) * u + cy_; }
    double ddx(double u) const { return 6.0 * ax_ * u + 2.0 * bx_; }
    double ddy(double u) const { return 6.0 * ay_ * u + 2.0 * by_; }

    // Solves x(u) = t. x is non-decreasing on [0, 1] (x1, x2 in [0, 1]). A table of x and x'
    // at u = i/64 (like bezier-easing's sample table) gives a bracket [u_i, u_i+1] and a start:
    // the cubic Hermite interpolant of the inverse u(x) (node slopes 1/x'), error ~1e-8, or
    // linear interpolation where a node has x' = 0. Then Newton, safeguarded: a step that
    // leaves the bracket (or meets x'(u) <= 0, e.g. x1 = 1, x2 = 0 at u = 1/2) is replaced
    // by bisection, and every evaluation shrinks the bracket, so it always converges. It
    // stops on an exact hit, when the Newton error estimate |x''| du^2 / (2 x') of the step
    // just taken is below 1e-15 (usually after one step from the table's start), or when
    // the bracket is below 1e-15.
    double solve(double t) const {
        if (t <= 0.0) return 0.0;
        if (t >= 1.0) return 1.0;
        return solveIn(t, bracketOf(t));  // xt_[i] <= t < xt_[i + 1]
    }
    // solve(t) for the table build, whose t run monotonically along each half: the bracket is
    // found by walking from the previous one (hint), the same index upper_bound gives when xt_
    // is sorted (it is unless rounding breaks it near x' = 0; then the binary search is used).
    double solveNear(double t, int& hint) const {
        if (shifted_) return solveShifted(t);
        if (!xtSorted_) return solve(t);
        if (t <= 0.0) return 0.0;
        if (t >= 1.0) return 1.0;
        int i = hint;
        while (i + 1 < kTable && !(t < xt_[i + 1])) ++i;
        while (i > 0 && t < xt_[i]) --i;
        hint = i;
        return solveIn(t, i);
    }
    int bracketOf(double t) const {
        return static_cast<int>(std::upper_bound(xt_ + 1, xt_ + kTable, t) - xt_) - 1;
    }
    double solveIn(double t, int i) const {
        constexpr double h = 1.0 / kTable;
        double lo = i * h, hi = (i + 1) * h, u = 0.5 * (lo + hi);
        const double span = xt_[i + 1] - xt_[i];
        if (span > 0.0) {
            const double s = (t - xt_[i]) / span, lin = lo + s * h;
            u = lin;
            if (dxt_[i] > 0.0 && dxt_[i + 1] > 0.0) {
                const double s2 = s * s, s3 = s2 * s;
                u = (2 * s3 - 3 * s2 + 1) * lo + (s3 - 2 * s2 + s) * span / dxt_[i] + (-2 * s3 + 3 * s2) * hi +
                    (s3 - s2) * span / dxt_[i + 1];
                if (!(u > lo && u < hi)) u = lin;
            }
        }
        for (int it = 0; it < 200; ++it) {
            const double f = x(u) - t;
            if (f == 0.0) return u;
            if (f < 0.0) lo = u; else hi = u;
            const double d = dx(u);
            if (d > 0.0) {
                const double next = u - f / d;
                if (next > lo && next < hi) {
                    const double du = next - u;
                    if (std::fabs(ddx(u)) * du * du <= 2e-15 * d) return next;
                    u = next;
                    continue;
                }
            }
            u = 0.5 * (lo + hi);
            if (hi - lo <= 1e-15) return u;
        }
        return u;
    }

    // Where x'(u) = 0 (u = 0 with x1 = 0, u = 1 with x2 = 1, u = 1/2 with x1 = 1 and x2 = 0:
    // the only zeros of x' for x1, x2 in [0, 1]) ds/dt = y'/x' and d2s/dt2 are replaced by
    // their one-sided limits (right-hand, left-hand at u = 1), found from the Taylor series
    // of numerator and denominator at that point: a finite value when the numerator vanishes
    // to at least the order of the denominator (L'Hopital), else +-Infinity (a vertical
    // tangent, e.g. cubic-bezier(0, 1, 1, 1) at t = 0). Never NaN.
    double criticalU(double u) const {
        double best = u, dist = kInf;
        auto consider = [&](bool ok, double c) {
            if (ok && std::fabs(u - c) < dist) { dist = std::fabs(u - c); best = c; }
        };
        consider(x1_ == 0.0, 0.0);
        consider(x2_ == 1.0, 1.0);
        consider(x1_ == 1.0 && x2_ == 0.0, 0.5);
        return best;
    }
    // Taylor coefficients in d of x'(u0 + d) and y'(u0 + d).
    std::array<double, 3> taylorDx(double u) const { return {dx(u), ddx(u), 3.0 * ax_}; }
    std::array<double, 3> taylorDy(double u) const { return {dy(u), ddy(u), 3.0 * ay_}; }

    // lim_{d -> 0, sign(d) = side} num(d) / den(d) for polynomials in d.
    static double limitRatio(const double* num, int nn, const double* den, int nd, double tolNum,
                             double tolDen, double side) {
        int m = 0;
        while (m < nd && std::fabs(den[m]) <= tolDen) ++m;
        if (m == nd) return 0.0;  // cannot happen (x' is not identically 0); never NaN
        for (int j = 0; j < m && j < nn; ++j)
            if (std::fabs(num[j]) > tolNum) {
                double sgn = (num[j] > 0) == (den[m] > 0) ? 1.0 : -1.0;
                if ((m - j) % 2 == 1) sgn *= side;
                return sgn * kInf;
            }
        return m < nn ? num[m] / den[m] : 0.0;
    }

    double slopeAtU(double u) const {
        const double d = dx(u);
        if (d > 0.0) return dy(u) / d;
        const double u0 = criticalU(u);
        const auto p = taylorDx(u0), q = taylorDy(u0);
        const double sx = std::max({1.0, std::fabs(p[1]), std::fabs(p[2])});
        const double sy = std::max({1.0, std::fabs(q[0]), std::fabs(q[1]), std::fabs(q[2])});
        return limitRatio(q.data(), 3, p.data(), 3, 1e-10 * sy, 1e-10 * sx, u0 < 1.0 ? 1.0 : -1.0);
    }

    // d2y/dx2 = (y'' x' - y' x'') / x'^3.
    double curvatureAtU(double u) const {
        const double d = dx(u);
        if (d > 0.0) {
            const double r = (ddy(u) * d - dy(u) * ddx(u)) / (d * d * d);
            if (!std::isnan(r)) return r;
        }
        const double u0 = criticalU(u);
        const auto p = taylorDx(u0), q = taylorDy(u0);
        const double dp[2] = {p[1], 2.0 * p[2]}, dq[2] = {q[1], 2.0 * q[2]};
        double numr[4] = {0, 0, 0, 0}, p2[5] = {0, 0, 0, 0, 0}, den[7] = {0, 0, 0, 0, 0, 0, 0};
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 3; ++j) numr[i + j] += dq[i] * p[j] - dp[i] * q[j];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) p2[i + j] += p[i] * p[j];
        for (int i = 0; i < 5; ++i)
            for (int j = 0; j < 3; ++j) den[i + j] += p2[i] * p[j];
        const double sx = std::max({1.0, std::fabs(p[1]), std::fabs(p[2])});
        const double sy = std::max({1.0, std::fabs(q[0]), std::fabs(q[1]), std::fabs(q[2])});
        return limitRatio(numr, 4, den, 7, 1e-10 * sx * sy, 1e-10 * sx * sx * sx, u0 < 1.0 ? 1.0 : -1.0);
    }

    double x1_, y1_, x2_, y2_;
    double ax_, bx_, cx_, ay_, by_, cy_;
    double xt_[kTable + 1], dxt_[kTable + 1];
    bool shifted_ = false, xtSorted_ = false;
    double su0_ = 0.5, sA_ = 0.0, sB_ = 0.0, sC_ = 0.0, sDhi_ = 0.0, sDlo_ = 0.0;
    double gu0_ = 0.0, gA_ = 0.0, gB_ = 0.0, gC_ = 0.0, gA3_ = 0.0, gB2_ = 0.0, gDhi_ = 0.0, gDlo_ = 0.0;
    bool twoEnds_ = false;
    std::vector<GradedEntry> table_;
};

}  // namespace

Ease cubicBezierEase(double x1, double y1, double x2, double y2) {
    if (!(x1 >= 0.0 && x1 <= 1.0)) fail("cubicBezierEase: x1 must be in [0, 1] (got ", num(x1), ")");
    if (!(x2 >= 0.0 && x2 <= 1.0)) fail("cubicBezierEase: x2 must be in [0, 1] (got ", num(x2), ")");
    // Within +-1e300 the power coefficients of y (up to 13 max |y|) and its first two
    // derivatives (up to 96 max |y|) stay finite; beyond, s(t) would overflow at some t.
    for (const auto& [v, name] : {std::pair<double, const char*>{y1, "y1"}, {y2, "y2"}}) {
        detail::requireFinite(v, "cubicBezierEase", name);
        if (!(std::fabs(v) <= 1e300)) fail("cubicBezierEase: ", name, " must lie within +-1e300 (got ", num(v), ")");
    }
    return std::make_unique<CubicBezierEase>(x1, y1, x2, y2);
}

}  // namespace inbetween
