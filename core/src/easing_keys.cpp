// SPDX-License-Identifier: MIT
// Eases through keys: a piecewise cubic Hermite through distance-time keys (monotone or
// Catmull-Rom slopes), and a velocity-time curve through velocity keys integrated to distance.
// See easing.hpp.
#include "inbetween/easing.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "check.hpp"
#include "easing_internal.hpp"

namespace inbetween {

using detail::fail;
using detail::num;

namespace {

using detail::D3;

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
