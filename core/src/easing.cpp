// Distance-time functions ("eases"). See easing.hpp.
//
// Every family gives s(t), ds/dt and d2s/dt2 in closed form. Conventions shared by the
// piecewise families: at an interior junction the acceleration is the right-hand limit
// (the left-hand one at t = 1); s and v are continuous wherever the maths says so.
#include "inbetween/easing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#endif

#include "check.hpp"

namespace inbetween {

using detail::fail;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTSlack = 1e-12;  // t outside [0, 1] by less than this is clamped

// Shortest decimal text that reads back as the same double (NaN / Infinity as JS shows them).
std::string num(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    std::ostringstream os;
    os.precision(15);
    os << v;
    // strtod, not stod: stod throws out_of_range on denormals, which read back fine.
    if (std::strtod(os.str().c_str(), nullptr) != v) {
        os.str("");
        os.precision(17);
        os << v;
    }
    return os.str();
}

// Two lanes where the compiler has vector extensions (SSE2 natively, SIMD128 in WASM), used by
// the cubic-bezier kernel; scalar overloads for the same code without them.
#if defined(__GNUC__) || defined(__clang__)
typedef double ELane2 __attribute__((vector_size(16)));
typedef long long EBits2 __attribute__((vector_size(16)));
typedef unsigned long long EUBits2 __attribute__((vector_size(16)));
#define INBETWEEN_EASE_LANES 1
inline EUBits2 bitsOf(ELane2 v) { return (EUBits2)v; }
inline ELane2 fromBits(EUBits2 b) { return (ELane2)b; }
inline ELane2 vmax(ELane2 a, double lo) {  // a < lo ? lo : a, a not NaN
#if defined(__wasm_simd128__)
    return (ELane2)wasm_f64x2_pmax((v128_t)a, (v128_t)ELane2{lo, lo});
#elif defined(__SSE2__)
    return __builtin_ia32_maxpd(a, ELane2{lo, lo});
#else
    const EBits2 m = a < lo;
    return (ELane2)((m & (EBits2)(ELane2{lo, lo})) | (~m & (EBits2)a));
#endif
}
inline ELane2 vmin(ELane2 a, double hi) {  // hi < a ? hi : a, a not NaN
#if defined(__wasm_simd128__)
    return (ELane2)wasm_f64x2_pmin((v128_t)a, (v128_t)ELane2{hi, hi});
#elif defined(__SSE2__)
    return __builtin_ia32_minpd(a, ELane2{hi, hi});
#else
    const EBits2 m = hi < a;
    return (ELane2)((m & (EBits2)(ELane2{hi, hi})) | (~m & (EBits2)a));
#endif
}
#endif
inline std::uint64_t bitsOf(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
}
inline double fromBits(std::uint64_t b) {
    double v;
    std::memcpy(&v, &b, sizeof v);
    return v;
}
inline double vmax(double a, double lo) { return a < lo ? lo : a; }
inline double stepAt(double t, double at) { return t >= at ? 1.0 : 0.0; }
#ifdef INBETWEEN_EASE_LANES
inline ELane2 stepAt(ELane2 t, double at) {  // 1 where t >= at, else 0
    return fromBits(static_cast<EUBits2>(t >= at) & 0x3ff0000000000000ULL);
}
#endif

// Checks t and clamps it into [0, 1].
double checkT(double t, const char* fn) {
    if (!(t >= -kTSlack && t <= 1.0 + kTSlack))  // also catches NaN
        fail(fn, ": t must be a finite number in [0, 1] (got ", num(t), ")");
    return std::min(1.0, std::max(0.0, t));
}

}  // namespace

// ---- DistanceTime ------------------------------------------------------------------

double DistanceTime::at(double t) const { return value(checkT(t, "DistanceTime::at")); }
double DistanceTime::velocity(double t) const { return slope(checkT(t, "DistanceTime::velocity")); }
double DistanceTime::acceleration(double t) const {
    return curvature(checkT(t, "DistanceTime::acceleration"));
}

// Blocks of kBlock: each is checked, clamped into a buffer that stays in L1 and handed to
// values() (one pass over memory, and ts may be out). A bad t throws naming its index; the
// blocks before it have been written to out.
void DistanceTime::sample(const double* ts, std::size_t n, double* out) const {
    if (n == 0) return;
    if (ts == nullptr) fail("DistanceTime::sample: ts must not be null");
    if (out == nullptr) fail("DistanceTime::sample: out must not be null");
    constexpr std::size_t kBlock = 512;
    double buf[kBlock];
    for (std::size_t b = 0; b < n; b += kBlock) {
        const std::size_t m = std::min(kBlock, n - b);
        bool ok = true;
        std::size_t i = 0;
#ifdef INBETWEEN_EASE_LANES
        EBits2 okv = {-1, -1};
        for (; i + 2 <= m; i += 2) {
            const ELane2 t = {ts[b + i], ts[b + i + 1]};
            okv &= (t >= -kTSlack) & (t <= 1.0 + kTSlack);  // false for NaN
            const ELane2 c = vmin(vmax(t, 0.0), 1.0);
            buf[i] = c[0];
            buf[i + 1] = c[1];
        }
        ok = (okv[0] & okv[1]) != 0;
#endif
        for (; i < m; ++i) {
            const double t = ts[b + i];
            ok &= (t >= -kTSlack) & (t <= 1.0 + kTSlack);
            buf[i] = std::min(1.0, std::max(0.0, t));
        }
        if (!ok)
            for (i = 0; i < m; ++i) {
                const double t = ts[b + i];
                if (!(t >= -kTSlack && t <= 1.0 + kTSlack))
                    fail("DistanceTime::sample: ts[", b + i, "] must be a finite number in [0, 1] (got ", num(t),
                         ")");
            }
        values(buf, m, out + b);
    }
}

void DistanceTime::values(const double* ts, std::size_t n, double* out) const {
    for (std::size_t i = 0; i < n; ++i) out[i] = value(ts[i]);
}

namespace {

// ---- EQ 44: sine ease-in/ease-out ---------------------------------------------------

class SineEase final : public DistanceTime {
public:
    std::string name() const override { return "easeSine"; }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<SineEase>(*this); }

protected:
    // EQ 44 (corrected): s = (sin(t pi - pi/2) + 1) / 2, written as (1 - cos(pi t)) / 2.
    double value(double t) const override { return 0.5 * (1.0 - std::cos(kPi * t)); }
    double slope(double t) const override { return 0.5 * kPi * std::sin(kPi * t); }
    double curvature(double t) const override { return 0.5 * kPi * kPi * std::cos(kPi * t); }
};

// ---- EQ 45 / Fig. 41: sine - constant - sine ----------------------------------------

class SineConstantEase final : public DistanceTime {
public:
    SineConstantEase(double k1, double k2)
        : k1_(k1), k2_(k2), f_(2.0 * k1 / kPi + k2 - k1 + 2.0 * (1.0 - k2) / kPi) {}
    std::string name() const override { return "easeSineConstant(" + num(k1_) + ", " + num(k2_) + ")"; }
    std::unique_ptr<DistanceTime> clone() const override {
        return std::make_unique<SineConstantEase>(*this);
    }

protected:
    // Piece 0: [0, k1) (empty when k1 = 0; the whole range when k1 = 1); piece 1: [k1, k2];
    // piece 2: (k2, 1] (empty when k2 = 1). No division by k1 or 1 - k2 in an empty piece.
    int piece(double t) const { return (t < k1_ || k1_ == 1.0) ? 0 : (t <= k2_ ? 1 : 2); }

    // EQ 45 (corrected, one value of pi), each piece divided by
    // f = 2 k1/pi + k2 - k1 + 2 (1 - k2)/pi:
    //   t <= k1: k1 (2/pi) (sin((t/k1) pi/2 - pi/2) + 1) = k1 (2/pi) (1 - cos(t pi / (2 k1)))
    //   k1 <= t <= k2: 2 k1/pi + t - k1
    //   t >= k2: 2 k1/pi + k2 - k1 + (1 - k2) (2/pi) sin(((t - k2)/(1 - k2)) pi/2)
    double value(double t) const override {
        switch (piece(t)) {
            case 0: return k1_ * (2.0 / kPi) * (1.0 - std::cos(t / k1_ * kPi / 2.0)) / f_;
            case 1: return (2.0 * k1_ / kPi + t - k1_) / f_;
            default: {
                const double w = 1.0 - k2_;
                return (2.0 * k1_ / kPi + k2_ - k1_ + w * (2.0 / kPi) * std::sin((t - k2_) / w * kPi / 2.0)) / f_;
            }
        }
    }
    double slope(double t) const override {
        switch (piece(t)) {
            case 0: return std::sin(t / k1_ * kPi / 2.0) / f_;
            case 1: return 1.0 / f_;
            default: return std::cos((t - k2_) / (1.0 - k2_) * kPi / 2.0) / f_;
        }
    }
    double curvature(double t) const override {
        switch (piece(t)) {
            case 0: return kPi / (2.0 * k1_) * std::cos(t / k1_ * kPi / 2.0) / f_;
            case 1: return 0.0;
            default: {
                const double w = 1.0 - k2_;
                return -kPi / (2.0 * w) * std::sin((t - k2_) / w * kPi / 2.0) / f_;
            }
        }
    }

private:
    double k1_, k2_, f_;
};

// ---- EQ 46-47, Figs. 43-45: constant acceleration -----------------------------------

class ConstantAccelerationEase final : public DistanceTime {
public:
    ConstantAccelerationEase(double t1, double t2) : t1_(t1), t2_(t2), v0_(2.0 / (t2 - t1 + 1.0)) {}
    std::string name() const override {
        return "easeConstantAcceleration(" + num(t1_) + ", " + num(t2_) + ")";
    }
    std::unique_ptr<DistanceTime> clone() const override {
        return std::make_unique<ConstantAccelerationEase>(*this);
    }

protected:
    int piece(double t) const { return (t < t1_ || t1_ == 1.0) ? 0 : (t <= t2_ ? 1 : 2); }

    // Fig. 45 with v0 = 2 / (t2 - t1 + 1) (EQ 47):
    //   t <= t1: v0 t^2 / (2 t1)
    //   t1 <= t <= t2: v0 t1/2 + v0 (t - t1)
    //   t >= t2: v0 t1/2 + v0 (t2 - t1) + (v0 - v0 ((t - t2)/(1 - t2)) / 2) (t - t2)
    double value(double t) const override {
        switch (piece(t)) {
            case 0: return v0_ * t * t / (2.0 * t1_);
            case 1: return v0_ * t1_ / 2.0 + v0_ * (t - t1_);
            default: {
                const double d = t - t2_;
                return v0_ * t1_ / 2.0 + v0_ * (t2_ - t1_) + (v0_ - v0_ * (d / (1.0 - t2_)) / 2.0) * d;
            }
        }
    }
    // Fig. 44.
    double slope(double t) const override {
        switch (piece(t)) {
            case 0: return v0_ * t / t1_;
            case 1: return v0_;
            default: return v0_ * (1.0 - (t - t2_) / (1.0 - t2_));
        }
    }
    // Fig. 43: acc = v0 / t1, dec = -v0 / (1 - t2).
    double curvature(double t) const override {
        switch (piece(t)) {
            case 0: return v0_ / t1_;
            case 1: return 0.0;
            default: return -v0_ / (1.0 - t2_);
        }
    }

private:
    double t1_, t2_, v0_;
};

// ---- CSS cubic-bezier() -------------------------------------------------------------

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
#ifdef INBETWEEN_EASE_LANES
        const ELane2 u = k.u(ELane2{t, t});
        if (u[0] - u[0] == 0.0) return k.y(u)[0];
#else
        const double u = k.u(t);
        if (u - u == 0.0) return k.y(u);
#endif
        return y(robustSolve(t));
    }
    template <bool TwoEnds>
    void valuesWith(const double* ts, std::size_t n, double* out) const {
        std::size_t i = 0;
        bool redo = false;
#ifdef INBETWEEN_EASE_LANES
        const Kernel<TwoEnds> k = kernel<TwoEnds>();
        EUBits2 flagged = {0, 0};
        // Two passes per chunk (the table's start into out, then Newton and y): each pass has
        // half the dependency chain, so the out-of-order core overlaps more samples (one pass
        // is bound by the chain, not by the arithmetic).
        for (; i + 2 <= n;) {
            const std::size_t end = i + std::min<std::size_t>(256, (n - i) & ~std::size_t{1});
            for (std::size_t j = i; j < end; j += 2) {
                const ELane2 w0 = k.guess(ELane2{ts[j], ts[j + 1]});
                out[j] = w0[0];
                out[j + 1] = w0[1];
            }
            for (std::size_t j = i; j < end; j += 2) {
                const ELane2 u = k.newton(ELane2{ts[j], ts[j + 1]}, ELane2{out[j], out[j + 1]});
                flagged |= bitsOf(u - u);  // +0 unless u is NaN or infinite (a marked entry)
                const ELane2 s = k.y(u);
                out[j] = s[0];
                out[j + 1] = s[1];
            }
            i = end;
        }
        redo = (flagged[0] | flagged[1]) != 0;
#endif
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
    // Build cost: ~4 robust solves per interval, ~0.1 ms per curve (0.02 ms before the table).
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

    static void coefficients(const GradedEntry* tab, std::uint64_t i, double (&k)[4]) {
        for (int j = 0; j < 4; ++j) k[j] = tab[i].c[j];
    }
#ifdef INBETWEEN_EASE_LANES
    static void coefficients(const GradedEntry* tab, EUBits2 i, ELane2 (&k)[4]) {
        const double* p = tab[i[0]].c;
        const double* q = tab[i[1]].c;
        for (int j = 0; j < 4; ++j) k[j] = ELane2{p[j], q[j]};
    }
#endif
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
            const U ab = bitsOf(vmax(fromBits(rb & kAbs), kTiny));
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
#ifdef INBETWEEN_EASE_LANES
        const double u = fastU(ELane2{t, t})[0];
#else
        const double u = fastU(t);
#endif
        return u - u == 0.0 ? u : robustSolve(t);
    }

    // Taylor coefficients of x about u0, from the power form formed in double-double from x1,
    // x2 (exact for (1, y1, 0, y2) about 1/2: D = 1/2, C = B = 0, A = 4; and about 0 and 1).
    void expandAt(double u0) {
        const DD c = twoProd(3.0, x1_);
        const DD b = ddAdd(twoProd(3.0, x2_), twoProd(-6.0, x1_));
        const DD a = ddAdd(ddAdd(DD{1.0, 0.0}, twoProd(3.0, x1_)), twoProd(-3.0, x2_));
        const DD a3 = ddMul(a, 3.0), b2 = ddMul(b, 2.0);
        const DD B = ddAdd(ddMul(a3, u0), b);                                 // x''(u0) / 2
        const DD C = ddAdd(ddMul(ddAdd(ddMul(a3, u0), b2), u0), c);           // x'(u0)
        const DD D = ddMul(ddAdd(ddMul(ddAdd(ddMul(a, u0), b), u0), c), u0);  // x(u0)
        gu0_ = u0;
        gA_ = a.hi + a.lo;
        gB_ = B.hi + B.lo;
        gC_ = std::max(0.0, C.hi + C.lo);
        gA3_ = 3.0 * gA_;
        gB2_ = 2.0 * gB_;
        gDhi_ = D.hi;
        gDlo_ = D.lo;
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
        expandAt(twoEnds ? 0.0 : u0);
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
            h = std::ldexp(1.0, o - kOct + 1 - kSubBits);
            lo = std::ldexp(1.0 + static_cast<double>(j) / kSub, o - kOct + 1);
            L = std::min(1.0, (rEnd[side] - lo) / h);  // < 1: the half's part of [0, 1] ends inside
            return lo < rEnd[side];
        };
        bool built[2 * kSide] = {};
        for (int side = 0; side < 2; ++side) {
            const double sg = side == 0 ? 1.0 : -1.0;
            // w and dw/ds (s = (|r| - lo) / h) at |r| = rho, or at the half's end if atEnd; an
            // interval's upper node is the next one's lower node (kept, not solved again)
            double lastRho = -1.0, lastW = 0.0, lastD = 0.0;
            auto node = [&](double rho, bool atEnd, double h, double& w, double& m) {
                double d;
                if (!atEnd && rho == lastRho) {
                    w = lastW;
                    d = lastD;
                } else {
                    const double t = atEnd ? tEnd[side] : centre[side] + sg * rho;
                    w = robustSolve(std::min(1.0, std::max(0.0, t))) - gu0_;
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
        for (int side = 0; side < 2; ++side)
            for (int o = 1; o < kOct - 1; ++o)
                for (int j = 0; j < kSub; ++j) {
                    const int k = side * kSide + o * kSub + j;
                    double lo, h, L;
                    if (!built[k] || !interval(side, o, j, lo, h, L)) continue;
                    bool ok = true;
                    for (int q = 1; q <= 3 && ok; ++q) {
                        const double t = centre[side] + (side == 0 ? 1.0 : -1.0) * (lo + 0.25 * q * L * h);
                        if (!(t > 0.0 && t < 1.0)) continue;
#ifdef INBETWEEN_EASE_LANES
                        const double uf = fastU(ELane2{t, t})[0];
#else
                        const double uf = fastU(t);
#endif
                        ok = std::fabs(y(uf) - y(robustSolve(t))) <= tol;
                    }
                    if (!ok) table_[k].c[0] = table_[k].c[1] = table_[k].c[2] = table_[k].c[3] = kNaN;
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
    struct DD {
        double hi, lo;
    };
    static DD twoSum(double a, double b) {
        const double s = a + b, bb = s - a;
        return {s, (a - (s - bb)) + (b - bb)};
    }
    static DD twoProd(double a, double b) {
        const double p = a * b;
        const double ca = 134217729.0 * a, ah = ca - (ca - a), al = a - ah;
        const double cb = 134217729.0 * b, bh = cb - (cb - b), bl = b - bh;
        return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
    }
    static DD ddAdd(DD p, DD q) {
        DD s = twoSum(p.hi, q.hi);
        s.lo += p.lo + q.lo;
        return twoSum(s.hi, s.lo);
    }
    static DD ddMul(DD p, double v) {
        DD r = twoProd(p.hi, v);
        r.lo += p.lo * v;
        return twoSum(r.hi, r.lo);
    }
    void initShifted() {
        shifted_ = false;
        const DD c = twoProd(3.0, x1_);
        const DD b = ddAdd(twoProd(3.0, x2_), twoProd(-6.0, x1_));
        const DD a = ddAdd(ddAdd(DD{1.0, 0.0}, twoProd(3.0, x1_)), twoProd(-3.0, x2_));
        if (!(a.hi > 0.0)) return;
        const double u0 = -(b.hi + b.lo) / (3.0 * (a.hi + a.lo));
        if (!(u0 > 0.0 && u0 < 1.0)) return;
        const DD a3 = ddMul(a, 3.0), b2 = ddMul(b, 2.0);
        const DD B = ddAdd(ddMul(a3, u0), b);                            // x''(u0) / 2
        const DD C = ddAdd(ddMul(ddAdd(ddMul(a3, u0), b2), u0), c);      // x'(u0)
        const DD D = ddMul(ddAdd(ddMul(ddAdd(ddMul(a, u0), b), u0), c), u0);  // x(u0)
        const double cw = std::max(0.0, C.hi + C.lo);
        if (!(cw < 1e-2)) return;  // x' >= 0.01 everywhere: the power form is fine
        shifted_ = true;
        su0_ = u0;
        sA_ = a.hi + a.lo;
        sB_ = B.hi + B.lo;
        sC_ = cw;
        sDhi_ = D.hi;
        sDlo_ = D.lo;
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
        const double* up = std::upper_bound(xt_ + 1, xt_ + kTable, t);
        const int i = static_cast<int>(up - xt_) - 1;  // xt_[i] <= t < xt_[i + 1]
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
    bool shifted_ = false;
    double su0_ = 0.5, sA_ = 0.0, sB_ = 0.0, sC_ = 0.0, sDhi_ = 0.0, sDlo_ = 0.0;
    double gu0_ = 0.0, gA_ = 0.0, gB_ = 0.0, gC_ = 0.0, gA3_ = 0.0, gB2_ = 0.0, gDhi_ = 0.0, gDlo_ = 0.0;
    bool twoEnds_ = false;
    std::vector<GradedEntry> table_;
};

// ---- CSS steps() --------------------------------------------------------------------

const char* jumpName(StepJump j) {
    switch (j) {
        case StepJump::Start: return "jump-start";
        case StepJump::End: return "jump-end";
        case StepJump::None: return "jump-none";
        case StepJump::Both: return "jump-both";
    }
    return "jump-end";
}

class StepsEase final : public DistanceTime {
public:
    StepsEase(int n, StepJump j) : n_(n), jump_(j) {}
    std::string name() const override {
        return "steps(" + std::to_string(n_) + ", " + jumpName(jump_) + ")";
    }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<StepsEase>(*this); }
    // s jumps at k/n, k = 1 .. n-1, for every jump position (jump-start / jump-both also jump
    // at t = 0, jump-end / jump-both at t = 1: those are the end values s(0), s(1)).
    std::vector<double> discontinuities() const override {
        std::vector<double> r;
        for (int k = 1; k < n_; ++k) r.push_back(static_cast<double>(k) / n_);
        return r;
    }

protected:
    // CSS Easing Functions Level 1, "step easing function", with the before flag unset and
    // t in [0, 1]: step = floor(t n) (+1 for jump-start / jump-both), clamped to [0, jumps]
    // with jumps = n (start, end), n - 1 (none), n + 1 (both); output = step / jumps.
    double value(double t) const override {
        double step = std::floor(t * n_);
        if (jump_ == StepJump::Start || jump_ == StepJump::Both) step += 1.0;
        const double jumps = jump_ == StepJump::None ? n_ - 1.0 : (jump_ == StepJump::Both ? n_ + 1.0 : n_);
        if (step < 0.0) step = 0.0;
        if (step > jumps) step = jumps;
        return step / jumps;
    }
    double slope(double) const override { return 0.0; }
    double curvature(double) const override { return 0.0; }

private:
    int n_;
    StepJump jump_;
};

// ---- Penner's equations -------------------------------------------------------------
//
// Each family is defined by its ease-in f(x) on [0, 1] (easings.net's definitions):
//   Quad x^2, Cubic x^3, Quart x^4, Quint x^5, Sine 1 - cos(x pi/2), Expo 2^(10x - 10),
//   Circ 1 - sqrt(1 - x^2), Back c3 x^3 - c1 x^2 (c1 = 1.70158, c3 = c1 + 1),
//   Elastic -2^(10x - 10) sin((10x - 10.75) 2pi/3), Bounce 1 - bounceOut(1 - x);
// easeOut(t) = 1 - f(1 - t); easeInOut(t) = f(2t)/2 for t < 1/2, 1 - f(2 - 2t)/2 after,
// which reproduces the published easeOut / easeInOut formulas (checked term by term; the
// InOut variants of Back and Elastic use their own constants c2 = 1.525 c1 and
// -2^(10x - 10) sin((10x - 11.125) 2pi/4.5)).
// Exact ends: Expo's 2^(10x - 10) is 2^-10 at x = 0 and Elastic's f(0) = 2^-11 != 0; the
// published versions patch this with "t == 0 ? 0", a jump at t = 0. Here they are
// normalized affinely instead, f(x) = (g(x) - g(0)) / (g(1) - g(0)) (for Expo
// (2^(10x - 10) - 2^-10) / (1 - 2^-10)), which keeps them smooth with f(0) = 0, f(1) = 1.

enum class PKind { Linear, Quad, Cubic, Quart, Quint, Sine, Expo, Circ, Back, BackInOut, Elastic, ElasticInOut, Bounce };
enum class PMode { In, Out, InOut };

constexpr double kBackC1 = 1.70158;
constexpr double kLn2 = 0.69314718055994530942;

struct D3 {
    double f, d1, d2;
};

D3 bounceOut(double x) {
    const double n1 = 7.5625, d1 = 2.75;
    double c, o;
    if (x < 1.0 / d1) { c = 0.0; o = 0.0; }
    else if (x < 2.0 / d1) { c = 1.5 / d1; o = 0.75; }
    else if (x < 2.5 / d1) { c = 2.25 / d1; o = 0.9375; }
    else { c = 2.625 / d1; o = 0.984375; }
    const double y = x - c;
    return {n1 * y * y + o, 2.0 * n1 * y, 2.0 * n1};
}

// g(x) = -2^(10x - 10) sin((10x - phase) w) and its derivatives.
D3 elasticRaw(double x, double phase, double w) {
    const double e = std::exp2(10.0 * x - 10.0), a = 10.0 * kLn2, b = 10.0 * w;
    const double th = (10.0 * x - phase) * w, s = std::sin(th), c = std::cos(th);
    return {-e * s, -e * (a * s + b * c), -e * ((a * a - b * b) * s + 2.0 * a * b * c)};
}

D3 pennerIn(PKind k, double x) {
    switch (k) {
        case PKind::Linear: return {x, 1.0, 0.0};
        case PKind::Quad: return {x * x, 2.0 * x, 2.0};
        case PKind::Cubic: return {x * x * x, 3.0 * x * x, 6.0 * x};
        case PKind::Quart: return {x * x * x * x, 4.0 * x * x * x, 12.0 * x * x};
        case PKind::Quint: return {x * x * x * x * x, 5.0 * x * x * x * x, 20.0 * x * x * x};
        case PKind::Sine: {
            const double h = kPi / 2.0;
            return {1.0 - std::cos(x * h), h * std::sin(x * h), h * h * std::cos(x * h)};
        }
        case PKind::Expo: {
            const double g = std::exp2(10.0 * x - 10.0), lo = std::exp2(-10.0), a = 10.0 * kLn2;
            const double den = 1.0 - lo;
            return {(g - lo) / den, a * g / den, a * a * g / den};
        }
        case PKind::Circ: {
            // 1 - sqrt(1 - x^2) with 1 - x^2 = (1 - x)(1 + x); v, a are +Infinity at x = 1.
            const double r = std::sqrt((1.0 - x) * (1.0 + x));
            return {1.0 - r, x / r, 1.0 / (r * r * r)};
        }
        case PKind::Back:
        case PKind::BackInOut: {
            const double c1 = k == PKind::Back ? kBackC1 : kBackC1 * 1.525, c3 = c1 + 1.0;
            return {c3 * x * x * x - c1 * x * x, 3.0 * c3 * x * x - 2.0 * c1 * x, 6.0 * c3 * x - 2.0 * c1};
        }
        case PKind::Elastic:
        case PKind::ElasticInOut: {
            const double phase = k == PKind::Elastic ? 10.75 : 11.125;
            const double w = k == PKind::Elastic ? 2.0 * kPi / 3.0 : 2.0 * kPi / 4.5;
            const D3 g = elasticRaw(x, phase, w);
            const double g0 = elasticRaw(0.0, phase, w).f, g1 = elasticRaw(1.0, phase, w).f;
            const double den = g1 - g0;
            return {(g.f - g0) / den, g.d1 / den, g.d2 / den};
        }
        case PKind::Bounce: {
            const D3 o = bounceOut(1.0 - x);
            return {1.0 - o.f, o.d1, -o.d2};
        }
    }
    return {x, 1.0, 0.0};
}

struct PennerEntry {
    const char* family;
    PKind in, inOut;
};
const PennerEntry kPennerFamilies[] = {
    {"Quad", PKind::Quad, PKind::Quad},       {"Cubic", PKind::Cubic, PKind::Cubic},
    {"Quart", PKind::Quart, PKind::Quart},    {"Quint", PKind::Quint, PKind::Quint},
    {"Sine", PKind::Sine, PKind::Sine},       {"Expo", PKind::Expo, PKind::Expo},
    {"Circ", PKind::Circ, PKind::Circ},       {"Back", PKind::Back, PKind::BackInOut},
    {"Elastic", PKind::Elastic, PKind::ElasticInOut}, {"Bounce", PKind::Bounce, PKind::Bounce},
};

class PennerEase final : public DistanceTime {
public:
    PennerEase(std::string name, PKind k, PMode m) : name_(std::move(name)), kind_(k), mode_(m) {}
    std::string name() const override { return name_; }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<PennerEase>(*this); }
    // linear, easeInQuad/OutQuad and easeInCubic/OutCubic are exactly cubic Beziers
    // (x(u) = u for x1 = 1/3, x2 = 2/3; y's Bernstein coefficients of t^2, 2t - t^2, t^3,
    // 1 - (1 - t)^3).
    std::optional<std::array<double, 4>> cubicBezier() const override {
        if (kind_ == PKind::Linear) return std::array<double, 4>{0.0, 0.0, 1.0, 1.0};
        if (mode_ == PMode::InOut) return std::nullopt;
        const bool in = mode_ == PMode::In;
        if (kind_ == PKind::Quad)
            return in ? std::array<double, 4>{1.0 / 3, 0.0, 2.0 / 3, 1.0 / 3}
                      : std::array<double, 4>{1.0 / 3, 2.0 / 3, 2.0 / 3, 1.0};
        if (kind_ == PKind::Cubic)
            return in ? std::array<double, 4>{1.0 / 3, 0.0, 2.0 / 3, 0.0}
                      : std::array<double, 4>{1.0 / 3, 1.0, 2.0 / 3, 1.0};
        return std::nullopt;
    }

protected:
    D3 eval(double t) const {
        switch (mode_) {
            case PMode::In: return pennerIn(kind_, t);
            case PMode::Out: {
                const D3 f = pennerIn(kind_, 1.0 - t);
                return {1.0 - f.f, f.d1, -f.d2};
            }
            case PMode::InOut:
            default:
                if (t < 0.5) {
                    const D3 f = pennerIn(kind_, 2.0 * t);
                    return {0.5 * f.f, f.d1, 2.0 * f.d2};
                } else {
                    const D3 f = pennerIn(kind_, 2.0 - 2.0 * t);
                    return {1.0 - 0.5 * f.f, f.d1, -2.0 * f.d2};
                }
        }
    }
    double value(double t) const override { return eval(t).f; }
    double slope(double t) const override { return eval(t).d1; }
    double curvature(double t) const override { return eval(t).d2; }

private:
    std::string name_;
    PKind kind_;
    PMode mode_;
};

// ---- Piecewise cubic Hermite through (t, s) keys ------------------------------------

class KeysEase final : public DistanceTime {
public:
    KeysEase(std::vector<double> t, std::vector<double> s, std::vector<double> m, bool monotone)
        : t_(std::move(t)), s_(std::move(s)), m_(std::move(m)), monotone_(monotone) {}
    std::string name() const override {
        return "distanceTimeFromKeys(" + std::to_string(t_.size()) + " keys, " +
               (monotone_ ? "monotone" : "catmull-rom") + ")";
    }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<KeysEase>(*this); }

protected:
    // Held (v = a = 0) outside [t_first, t_last].
    D3 eval(double t) const {
        if (t < t_.front()) return {s_.front(), 0.0, 0.0};
        if (t > t_.back()) return {s_.back(), 0.0, 0.0};
        std::size_t k = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
        k = std::min(std::max<std::size_t>(k, 1), t_.size() - 1) - 1;
        const double h = t_[k + 1] - t_[k], u = (t - t_[k]) / h;
        const double p0 = s_[k], p1 = s_[k + 1], m0 = m_[k] * h, m1 = m_[k + 1] * h;
        const double u2 = u * u, u3 = u2 * u;
        // p0 + (p1 - p0) h01 + m0 h10 + m1 h11: exactly p0 on a flat interval (p0 = p1, m = 0).
        const double f = p0 + (p1 - p0) * (-2 * u3 + 3 * u2) + (u3 - 2 * u2 + u) * m0 + (u3 - u2) * m1;
        const double d = (6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 + (3 * u2 - 2 * u) * m1;
        const double dd = (12 * u - 6) * p0 + (6 * u - 4) * m0 + (-12 * u + 6) * p1 + (6 * u - 2) * m1;
        return {f, d / h, dd / (h * h)};
    }
    double value(double t) const override { return eval(t).f; }
    double slope(double t) const override { return eval(t).d1; }
    double curvature(double t) const override { return eval(t).d2; }

private:
    std::vector<double> t_, s_, m_;
    bool monotone_;
};

// ---- Velocity-time curve integrated to distance -------------------------------------

// v(t) = c0 + c1 d + c2 d^2 + c3 d^3 with d = t - t_k on [t_k, t_k+1]; S_k = s(t_k).
struct VelocityCurve {
    std::vector<double> t, c, S;  // c: 4 per interval
    double total = 0.0;
};

VelocityCurve buildVelocityCurve(const std::vector<double>& t, const std::vector<double>& v,
                                 VelocityInterpolation interp) {
    const std::size_t n = t.size(), segs = n - 1;
    VelocityCurve vc;
    vc.t = t;
    vc.c.assign(4 * segs, 0.0);
    vc.S.assign(n, 0.0);
    std::vector<double> M(n, 0.0);  // second derivatives (natural spline: M_0 = M_n-1 = 0)
    if (interp == VelocityInterpolation::Spline && n > 2) {
        // h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}), i = 1..n-2
        const std::size_t m = n - 2;
        std::vector<double> diag(m), upper(m), rhs(m);
        for (std::size_t i = 1; i + 1 < n; ++i) {
            const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
            diag[i - 1] = 2.0 * (h0 + h1);
            upper[i - 1] = h1;
            rhs[i - 1] = 6.0 * ((v[i + 1] - v[i]) / h1 - (v[i] - v[i - 1]) / h0);
        }
        // Thomas algorithm; sub-diagonal entry of row r is h_{r} = t[r+1] - t[r] (row r <-> key r+1).
        for (std::size_t r = 1; r < m; ++r) {
            const double sub = t[r + 1] - t[r];
            const double w = sub / diag[r - 1];
            diag[r] -= w * upper[r - 1];
            rhs[r] -= w * rhs[r - 1];
        }
        for (std::size_t r = m; r-- > 0;) {
            const double nextM = (r + 1 < m) ? M[r + 2] : 0.0;
            M[r + 1] = (rhs[r] - upper[r] * nextM) / diag[r];
        }
    }
    double acc = 0.0;
    for (std::size_t k = 0; k < segs; ++k) {
        const double h = t[k + 1] - t[k], dk = (v[k + 1] - v[k]) / h;
        double* c = &vc.c[4 * k];
        c[0] = v[k];
        c[1] = dk - h * (2.0 * M[k] + M[k + 1]) / 6.0;
        c[2] = M[k] / 2.0;
        c[3] = (M[k + 1] - M[k]) / (6.0 * h);
        vc.S[k] = acc;
        acc += h * (c[0] + h * (c[1] / 2.0 + h * (c[2] / 3.0 + h * c[3] / 4.0)));
    }
    vc.S[segs] = acc;
    vc.total = acc;
    return vc;
}

class VelocityEaseImpl final : public DistanceTime {
public:
    VelocityEaseImpl(VelocityCurve vc, VelocityInterpolation interp) : vc_(std::move(vc)), interp_(interp) {}
    std::string name() const override {
        return "distanceTimeFromVelocity(" + std::to_string(vc_.t.size()) + " keys, " +
               (interp_ == VelocityInterpolation::Linear ? "linear" : "spline") + ")";
    }
    std::unique_ptr<DistanceTime> clone() const override { return std::make_unique<VelocityEaseImpl>(*this); }

protected:
    std::size_t seg(double t) const {
        std::size_t k = static_cast<std::size_t>(std::upper_bound(vc_.t.begin(), vc_.t.end(), t) - vc_.t.begin());
        return std::min(std::max<std::size_t>(k, 1), vc_.t.size() - 1) - 1;
    }
    // s = S_k + c0 d + c1 d^2/2 + c2 d^3/3 + c3 d^4/4 (exact integral of v).
    double value(double t) const override {
        const std::size_t k = seg(t);
        const double* c = &vc_.c[4 * k];
        const double d = t - vc_.t[k];
        return vc_.S[k] + d * (c[0] + d * (c[1] / 2.0 + d * (c[2] / 3.0 + d * c[3] / 4.0)));
    }
    double slope(double t) const override {
        const std::size_t k = seg(t);
        const double* c = &vc_.c[4 * k];
        const double d = t - vc_.t[k];
        return c[0] + d * (c[1] + d * (c[2] + d * c[3]));
    }
    double curvature(double t) const override {
        const std::size_t k = seg(t);
        const double* c = &vc_.c[4 * k];
        const double d = t - vc_.t[k];
        return c[1] + d * (2.0 * c[2] + d * 3.0 * c[3]);
    }

private:
    VelocityCurve vc_;
    VelocityInterpolation interp_;
};

}  // namespace

// ---- Factories ----------------------------------------------------------------------

Ease easeSine() { return std::make_unique<SineEase>(); }

Ease easeSineConstant(double k1, double k2) {
    detail::requireFinite(k1, "easeSineConstant", "k1");
    detail::requireFinite(k2, "easeSineConstant", "k2");
    if (k1 < 0.0) fail("easeSineConstant: k1 must be >= 0 (got k1 = ", num(k1), ")");
    if (k2 > 1.0) fail("easeSineConstant: k2 must be <= 1 (got k2 = ", num(k2), ")");
    if (k1 > k2) fail("easeSineConstant: k1 must be <= k2 (got k1 = ", num(k1), ", k2 = ", num(k2), ")");
    return std::make_unique<SineConstantEase>(k1, k2);
}

Ease easeConstantAcceleration(double t1, double t2) {
    detail::requireFinite(t1, "easeConstantAcceleration", "t1");
    detail::requireFinite(t2, "easeConstantAcceleration", "t2");
    if (t1 < 0.0) fail("easeConstantAcceleration: t1 must be >= 0 (got t1 = ", num(t1), ")");
    if (t2 > 1.0) fail("easeConstantAcceleration: t2 must be <= 1 (got t2 = ", num(t2), ")");
    if (t1 > t2) fail("easeConstantAcceleration: t1 must be <= t2 (got t1 = ", num(t1), ", t2 = ", num(t2), ")");
    return std::make_unique<ConstantAccelerationEase>(t1, t2);
}

Ease cubicBezierEase(double x1, double y1, double x2, double y2) {
    if (!(x1 >= 0.0 && x1 <= 1.0)) fail("cubicBezierEase: x1 must be in [0, 1] (got ", num(x1), ")");
    if (!(x2 >= 0.0 && x2 <= 1.0)) fail("cubicBezierEase: x2 must be in [0, 1] (got ", num(x2), ")");
    detail::requireFinite(y1, "cubicBezierEase", "y1");
    detail::requireFinite(y2, "cubicBezierEase", "y2");
    return std::make_unique<CubicBezierEase>(x1, y1, x2, y2);
}

Ease steps(int n, StepJump jump) {
    if (jump != StepJump::Start && jump != StepJump::End && jump != StepJump::None && jump != StepJump::Both)
        fail("steps: jump must be Start, End, None or Both (got ", static_cast<int>(jump), ")");
    if (jump == StepJump::None) {
        if (n < 2) fail("steps: n must be >= 2 for jump-none (got ", n, ")");
    } else if (n < 1) {
        fail("steps: n must be >= 1 (got ", n, ")");
    }
    return std::make_unique<StepsEase>(n, jump);
}

std::vector<std::string> pennerNames() {
    std::vector<std::string> r{"linear"};
    for (const char* mode : {"easeIn", "easeOut", "easeInOut"})
        for (const auto& f : kPennerFamilies) r.push_back(std::string(mode) + f.family);
    return r;
}

Ease penner(const std::string& name) {
    if (name == "linear") return std::make_unique<PennerEase>(name, PKind::Linear, PMode::In);
    const struct { const char* prefix; PMode mode; } modes[] = {
        {"easeInOut", PMode::InOut}, {"easeIn", PMode::In}, {"easeOut", PMode::Out}};
    for (const auto& m : modes) {
        const std::string p = m.prefix;
        if (name.compare(0, p.size(), p) != 0) continue;
        const std::string fam = name.substr(p.size());
        for (const auto& f : kPennerFamilies)
            if (fam == f.family)
                return std::make_unique<PennerEase>(name, m.mode == PMode::InOut ? f.inOut : f.in, m.mode);
    }
    std::string list;
    for (const auto& n : pennerNames()) list += (list.empty() ? "" : ", ") + n;
    fail("penner: name must be one of ", list, " (got \"", name, "\")");
}

Ease distanceTimeFromKeys(const std::vector<DistanceKey>& keys, const DistanceKeysOptions& opt) {
    const char* fn = "distanceTimeFromKeys";
    if (keys.size() < 2) fail(fn, ": keys needs at least 2 keys (got ", keys.size(), ")");
    const std::size_t n = keys.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(keys[i].t)) fail(fn, ": keys[", i, "].t must be finite (got ", num(keys[i].t), ")");
        if (!std::isfinite(keys[i].s)) fail(fn, ": keys[", i, "].s must be finite (got ", num(keys[i].s), ")");
        if (keys[i].t < 0.0 || keys[i].t > 1.0)
            fail(fn, ": keys[", i, "].t must be in [0, 1] (got ", num(keys[i].t), ")");
        if (i > 0 && !(keys[i].t > keys[i - 1].t))
            fail(fn, ": keys[", i, "].t must be > keys[", i - 1, "].t (strictly increasing; got ", num(keys[i].t),
                 " after ", num(keys[i - 1].t), ")");
        if (i > 0 && opt.monotone && keys[i].s < keys[i - 1].s)
            fail(fn, ": keys[", i, "].s must be >= keys[", i - 1, "].s in monotone mode (got ", num(keys[i].s),
                 " after ", num(keys[i - 1].s), "; set monotone = false to let s back up)");
    }
    std::vector<double> t(n), s(n), d(n - 1), m(n);
    for (std::size_t i = 0; i < n; ++i) { t[i] = keys[i].t; s[i] = keys[i].s; }
    for (std::size_t i = 0; i + 1 < n; ++i) d[i] = (s[i + 1] - s[i]) / (t[i + 1] - t[i]);
    // Interior tangents: the three-point (parabola) derivative for non-uniform spacing,
    // m_i = (h_i d_{i-1} + h_{i-1} d_i) / (h_{i-1} + h_i) (Catmull-Rom in t); ends: the secant.
    m[0] = d[0];
    m[n - 1] = d[n - 2];
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
        m[i] = (h1 * d[i - 1] + h0 * d[i]) / (h0 + h1);
    }
    if (opt.monotone) {
        // Fritsch-Carlson (1980): zero tangents at flat neighbours, then restrict
        // (alpha, beta) = (m_i, m_i+1) / d_i to the disc alpha^2 + beta^2 <= 9, sufficient for
        // a monotone cubic on each interval (scaling down keeps earlier intervals monotone).
        for (std::size_t i = 1; i + 1 < n; ++i)
            if (d[i - 1] == 0.0 || d[i] == 0.0) m[i] = 0.0;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (d[i] == 0.0) {
                m[i] = m[i + 1] = 0.0;
                continue;
            }
            const double a = m[i] / d[i], b = m[i + 1] / d[i], r2 = a * a + b * b;
            if (r2 > 9.0) {
                const double tau = 3.0 / std::sqrt(r2);
                m[i] = tau * a * d[i];
                m[i + 1] = tau * b * d[i];
            }
        }
    }
    return std::make_unique<KeysEase>(std::move(t), std::move(s), std::move(m), opt.monotone);
}

VelocityEase distanceTimeFromVelocity(const std::vector<VelocityKey>& keys, const VelocityOptions& opt) {
    const char* fn = "distanceTimeFromVelocity";
    const std::size_t n = keys.size();
    if (n < 2) fail(fn, ": keys needs at least 2 keys (got ", n, ")");
    for (std::size_t i = 0; i < n; ++i) {
        if (!std::isfinite(keys[i].t)) fail(fn, ": keys[", i, "].t must be finite (got ", num(keys[i].t), ")");
        if (!std::isfinite(keys[i].v)) fail(fn, ": keys[", i, "].v must be finite (got ", num(keys[i].v), ")");
        if (i > 0 && !(keys[i].t > keys[i - 1].t))
            fail(fn, ": keys[", i, "].t must be > keys[", i - 1, "].t (strictly increasing; got ", num(keys[i].t),
                 " after ", num(keys[i - 1].t), ")");
    }
    if (keys.front().t != 0.0) fail(fn, ": keys[0].t must be 0 (got ", num(keys.front().t), ")");
    if (keys.back().t != 1.0) fail(fn, ": keys[", n - 1, "].t (the last key) must be 1 (got ", num(keys.back().t), ")");
    if (opt.interpolation != VelocityInterpolation::Linear && opt.interpolation != VelocityInterpolation::Spline)
        fail(fn, ": interpolation must be Linear or Spline (got ", static_cast<int>(opt.interpolation), ")");

    std::vector<double> t(n), v(n);
    for (std::size_t i = 0; i < n; ++i) { t[i] = keys[i].t; v[i] = keys[i].v; }
    const double original = buildVelocityCurve(t, v, opt.interpolation).total;

    NormalizationReport rep;
    rep.originalDistance = original;
    switch (opt.normalize) {
        case Normalize::None:  // nothing scaled: factor 1 applied to every key
            rep.factor = 1.0;
            rep.firstAdjusted = 0;
            break;
        case Normalize::Scale: {
            const double f = 1.0 / original;
            if (!(std::isfinite(original) && original != 0.0 && std::isfinite(f)))
                fail(fn, ": Normalize::Scale needs a velocity curve covering a finite non-zero distance (got ",
                     num(original), ")");
            rep.factor = f;
            rep.firstAdjusted = 0;
            for (double& x : v) x *= f;
            break;
        }
        case Normalize::AdjustEnd: {
            int lastFixed = -1;
            for (std::size_t i = 0; i < n; ++i)
                if (keys[i].fixed) lastFixed = static_cast<int>(i);
            const std::size_t first = static_cast<std::size_t>(lastFixed + 1);
            if (first >= n)
                fail(fn, ": Normalize::AdjustEnd needs a key after the last fixed key (keys[", lastFixed,
                     "] is fixed and is the last key)");
            // s(1) is linear in the velocities: s(1) = A + c B, with A from the kept keys alone
            // and B from the adjusted keys alone.
            std::vector<double> kept(v), moved(n, 0.0);
            for (std::size_t i = first; i < n; ++i) { kept[i] = 0.0; moved[i] = v[i]; }
            const double A = buildVelocityCurve(t, kept, opt.interpolation).total;
            const double B = buildVelocityCurve(t, moved, opt.interpolation).total;
            const double c = (1.0 - A) / B;
            if (!(std::isfinite(c) && c > 0.0))
                fail(fn, ": Normalize::AdjustEnd needs a positive finite factor for keys[", first,
                     "..] (got ", num(c), ": the kept keys cover ", num(A), ", the adjusted ones ", num(B), ")");
            for (std::size_t i = first; i < n; ++i) v[i] *= c;
            rep.factor = c;
            rep.firstAdjusted = static_cast<int>(first);
            break;
        }
        default:
            fail(fn, ": normalize must be None, Scale or AdjustEnd (got ", static_cast<int>(opt.normalize), ")");
    }
    rep.velocities = v;
    VelocityCurve vc = buildVelocityCurve(t, v, opt.interpolation);
    VelocityEase out;
    out.ease = std::make_unique<VelocityEaseImpl>(std::move(vc), opt.interpolation);
    out.report = std::move(rep);
    return out;
}

}  // namespace inbetween
