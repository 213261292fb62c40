// SPDX-License-Identifier: MIT
// Distance-time functions ("eases"). See easing.hpp.
//
// Every family gives s(t), ds/dt and d2s/dt2 in closed form. Conventions shared by the
// piecewise families: at an interior junction the acceleration is the right-hand limit
// (the left-hand one at t = 1); s and v are continuous wherever the maths says so.
// CSS cubic-bezier() has a file of its own (cubic_bezier_ease.cpp), the eases through keys
// (distance-time keys, velocity-time keys) another (easing_keys.cpp).
#include "inbetween/easing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "check.hpp"
#include "constants.hpp"
#include "easing_internal.hpp"
#include "parallel.hpp"
#include "simd.hpp"

namespace inbetween {

using detail::fail;
using detail::num;

namespace {

using detail::kPi;
using detail::D3;
constexpr double kTSlack = detail::kDomainSlack;  // t outside [0, 1] by less than this is clamped

double checkT(double t, const char* fn) { return detail::clampIntoDomain(t, 0.0, 1.0, fn, "t"); }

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
    // Parts of whole blocks (8 = 4096 values; fewer than twice that stay on the calling
    // thread): every block is the serial call's, whatever the thread count.
    detail::parallel_for((n + kBlock - 1) / kBlock, 8, [&](std::size_t firstBlock, std::size_t endBlock) {
        double buf[kBlock];
        for (std::size_t b = firstBlock * kBlock; b < std::min(n, endBlock * kBlock); b += kBlock) {
            const std::size_t m = std::min(kBlock, n - b);
            bool ok = true;
            std::size_t i = 0;
#ifdef INBETWEEN_LANE2
            simd::Mask2 okv = {-1, -1};
            for (; i + 2 <= m; i += 2) {
                const simd::Lane2 t = {ts[b + i], ts[b + i + 1]};
                okv &= (t >= -kTSlack) & (t <= 1.0 + kTSlack);  // false for NaN
                const simd::Lane2 c = simd::minWith(simd::maxWith(t, 0.0), 1.0);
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
                for (i = 0; i < m; ++i) detail::clampIntoDomain(ts[b + i], 0.0, 1.0, "DistanceTime::sample", "ts", b + i);
            values(buf, m, out + b);
        }
    });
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

Ease steps(int n, StepJump jump) {
    if (jump != StepJump::Start && jump != StepJump::End && jump != StepJump::None && jump != StepJump::Both)
        fail("steps: jump must be Start, End, None or Both (got ", static_cast<int>(jump), ")");
    if (jump == StepJump::None) {
        if (n < 2) fail("steps: n must be >= 2 for jump-none (got ", n, ")");
    } else if (n < 1) {
        fail("steps: n must be >= 1 (got ", n, ")");
    }
    if (n > kMaxSteps) fail("steps: n must be <= ", kMaxSteps, " (got ", n, ")");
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

}  // namespace inbetween
