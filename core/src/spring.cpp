// SPDX-License-Identifier: MIT
// The damped spring as an ease. See spring.hpp.
//
// With the displacement y = 1 - x, decay rate a = c / (2m), w2 = k / m and d = a^2 - w2, every
// case is one formula:
//     y(t)  = e^{-a t} (C(t) + b S(t)),          b = a - v0,
//     y'(t) = e^{-a t} (-v0 C(t) + (a v0 - w2) S(t)),
//     y''   = -2a y' - w2 y                       (the equation of motion itself),
// where C'' = d C, S'' = d S, C(0) = 1, S(0) = 0, S' = C:
//     under-damped (d < 0, w = sqrt(-d)): C = cos(w t),  S = sin(w t) / w
//     critical     (d = 0):               C = 1,         S = t
//     over-damped  (d > 0, w = sqrt(d)):  C = cosh(w t), S = sinh(w t) / w
// S is written over w, so the three join continuously at d = 0 and no case divides by a small
// w_d (near-critical springs keep full accuracy). Over-damped with w t >= 1 the products are
// taken as exponentials of the two real rates, so nothing overflows.
#include "inbetween/spring.hpp"

#include <cmath>

#include "constants.hpp"
#include "check.hpp"

namespace inbetween {

using detail::fail;
using detail::kPi;
using detail::num;

namespace {


// u with (1 + u) e^{-u} = 0.001 (u > 1): Newton on ln(1 + u) - u + ln(1000), which is concave
// and decreasing there, so the iteration from the right converges monotonically.
double criticalEnvelopeRoot() {
    double u = 12.0;
    for (int i = 0; i < 60; ++i) {
        const double f = std::log1p(u) - u + std::log(1000.0);
        const double step = f / (1.0 / (1.0 + u) - 1.0);
        u -= step;
        if (std::fabs(step) <= 1e-16 * u) break;
    }
    return u;
}

}  // namespace

SpringOptions springFromDurationBounce(double duration, double bounce) {
    const char* fn = "springFromDurationBounce";
    if (!(duration >= 0.01 && duration <= 10.0))
        fail(fn, ": duration must be in [0.01, 10] seconds (got ", duration, ")");
    if (!(bounce >= 0.0 && bounce <= 0.95))
        fail(fn, ": bounce must be in [0, 0.95] (got ", bounce, ")");
    const double zeta = 1.0 - bounce;
    double w0;
    if (zeta < 1.0) {
        w0 = std::log(zeta / (std::sqrt((1.0 - zeta) * (1.0 + zeta)) * 0.001)) / (zeta * duration);
    } else {
        static const double u = criticalEnvelopeRoot();
        w0 = u / duration;
    }
    SpringOptions o;
    o.mass = 1.0;
    o.stiffness = w0 * w0;
    o.damping = 2.0 * zeta * w0;
    o.velocity = 0.0;
    o.duration = duration;
    return o;
}

Spring::Spring(const SpringOptions& o)
    : m_(o.mass), k_(o.stiffness), c_(o.damping), v0_(o.velocity), restDelta_(o.restDelta) {
    const char* fn = "spring";
    detail::requirePositive(o.mass, fn, "mass");
    detail::requirePositive(o.stiffness, fn, "stiffness");
    if (!(std::isfinite(o.damping) && o.damping > 0.0))
        fail(fn, ": damping must be a finite number > 0 (an undamped spring never settles; got ", o.damping, ")");
    detail::requireFinite(o.velocity, fn, "velocity");
    if (!(o.restDelta > 0.0 && o.restDelta < 1.0))
        fail(fn, ": restDelta must be in (0, 1) (got ", o.restDelta, ")");
    if (!(std::isfinite(o.duration) && o.duration >= 0.0))
        fail(fn, ": duration must be a finite number >= 0 (0: the settling time; got ", o.duration, ")");
    a_ = c_ / (2.0 * m_);
    w2_ = k_ / m_;
    d_ = (a_ - std::sqrt(w2_)) * (a_ + std::sqrt(w2_));  // a^2 - w2 without overflow in a^2
    if (!(std::isfinite(a_) && std::isfinite(w2_) && w2_ > 0.0 && std::isfinite(d_) &&
          std::isfinite(a_ * v0_) && std::isfinite(a_ * a_ + w2_)))
        fail(fn, ": stiffness / mass and damping / mass must stay within double range (got mass ", m_,
             ", stiffness ", k_, ", damping ", c_, ")");
    settle_ = findSettleTime();
    if (!(std::isfinite(settle_) && settle_ > 0.0))
        fail(fn, ": the spring does not settle within double range (mass ", m_, ", stiffness ", k_,
             ", damping ", c_, ")");
    duration_ = o.duration > 0.0 ? o.duration : settle_;
}

double Spring::dampingRatio() const { return c_ / (2.0 * std::sqrt(k_ * m_)); }
double Spring::naturalFrequency() const { return std::sqrt(w2_); }

Spring::State Spring::displacement(double t) const {
    double ec, es;  // e^{-a t} C(t), e^{-a t} S(t)
    if (d_ < 0.0) {
        const double w = std::sqrt(-d_), e = std::exp(-a_ * t);
        ec = e * std::cos(w * t);
        es = e * std::sin(w * t) / w;
    } else if (d_ == 0.0) {
        const double e = std::exp(-a_ * t);
        ec = e;
        es = e * t;
    } else {
        const double w = std::sqrt(d_), x = w * t;
        if (x < 1.0) {
            const double e = std::exp(-a_ * t);
            ec = e * std::cosh(x);
            es = e * std::sinh(x) / w;
        } else {
            // e^{-a t} cosh(w t) = (e^{r1 t} + e^{r2 t}) / 2 with the slow rate r1 = w - a
            // = -w2 / (a + w) (no cancellation) and the fast one r2 = -(a + w).
            const double e1 = std::exp(-w2_ / (a_ + w) * t), e2 = std::exp(-(a_ + w) * t);
            ec = 0.5 * (e1 + e2);
            es = -0.5 * e1 * std::expm1(-2.0 * x) / w;
        }
    }
    return {ec + (a_ - v0_) * es, -v0_ * ec + (a_ * v0_ - w2_) * es};
}

double Spring::positionAt(double time) const {
    if (!(std::isfinite(time) && time >= 0.0)) fail("Spring::positionAt: time must be a finite number >= 0 (got ", time, ")");
    return 1.0 - displacement(time).y;
}
double Spring::velocityAt(double time) const {
    if (!(std::isfinite(time) && time >= 0.0)) fail("Spring::velocityAt: time must be a finite number >= 0 (got ", time, ")");
    return -displacement(time).dy;
}
double Spring::accelerationAt(double time) const {
    if (!(std::isfinite(time) && time >= 0.0)) fail("Spring::accelerationAt: time must be a finite number >= 0 (got ", time, ")");
    const State s = displacement(time);
    return 2.0 * a_ * s.dy + w2_ * s.y;  // x'' = -y'' = 2a y' + w2 y
}

double Spring::value(double t) const { return 1.0 - displacement(t * duration_).y; }
double Spring::slope(double t) const { return -duration_ * displacement(t * duration_).dy; }
double Spring::curvature(double t) const {
    const State s = displacement(t * duration_);
    return duration_ * duration_ * (2.0 * a_ * s.dy + w2_ * s.y);
}

// See settleTime() in spring.hpp. y is monotone on every piece between consecutive extrema;
// the settling time is on the first piece after which every extremum lies within the band.
double Spring::findSettleTime() const {
    const double delta = restDelta_;
    // 1 - x with x as positionAt() returns it, so the band holds for the positions users see.
    auto y = [&](double t) { return 1.0 - (1.0 - displacement(t).y); };
    // The one time on [lo, hi] where the monotone y crosses `level` (y(lo) beyond it, y(hi)
    // inside the band): bisection, returning the end inside the band.
    auto crossing = [&](double lo, double hi, double level) {
        const bool above = y(lo) > level;
        for (int i = 0; i < 2200; ++i) {
            const double mid = lo + 0.5 * (hi - lo);
            if (!(mid > lo && mid < hi)) break;
            if ((y(mid) > level) == above && y(mid) != level) lo = mid;
            else hi = mid;
        }
        return hi;
    };
    const double p = a_ * v0_ - w2_;  // y' = e^{-a t} (-v0 C + p S)
    if (d_ < 0.0) {
        // Extrema where p sin(w t) = v0 w cos(w t): w t = theta + k pi.
        const double w = std::sqrt(-d_), half = kPi / w;
        double theta = std::atan2(v0_ * w, p);
        while (theta <= 0.0) theta += kPi;
        const double t0 = theta / w, y0 = y(t0);
        if (std::fabs(y0) <= delta) return crossing(0.0, t0, delta);  // y(0) = 1 > delta
        // |y(t_k)| = |y0| e^{-a k half}: the last k outside the band, then checked directly
        // (rounding may move it by one).
        double k = std::floor(std::log(std::fabs(y0) / delta) / (a_ * half));
        if (!(k >= 0.0)) k = 0.0;
        if (!(k < 1e15)) return HUGE_VAL;
        auto tk = [&](double kk) { return t0 + kk * half; };
        for (int i = 0; i < 64 && std::fabs(y(tk(k + 1.0))) > delta; ++i) k += 1.0;
        for (int i = 0; i < 64 && k > 0.0 && std::fabs(y(tk(k))) <= delta; ++i) k -= 1.0;
        const double lo = tk(k), ylo = y(lo);
        return crossing(lo, lo + half, ylo > 0.0 ? delta : -delta);
    }
    // Critically or over-damped: at most one extremum for t > 0.
    double te = -1.0;
    if (p != 0.0) {
        if (d_ == 0.0) {
            te = v0_ / p;
        } else {
            const double w = std::sqrt(d_), r = v0_ * w / p;  // tanh(w t) = r
            if (r > 0.0 && r < 1.0) te = std::atanh(r) / w;
        }
    }
    double lo = 0.0, level = delta;
    if (te > 0.0 && std::isfinite(te)) {
        const double ye = y(te);
        if (std::fabs(ye) <= delta) return crossing(0.0, te, delta);
        lo = te;
        level = ye > 0.0 ? delta : -delta;
    }
    // The tail from lo is monotone towards 0: double a step until it is inside the band.
    const double slowRate = d_ > 0.0 ? w2_ / (a_ + std::sqrt(d_)) : a_;
    double step = 1.0 / slowRate;
    for (int i = 0; i < 2100 && std::fabs(y(lo + step)) > delta; ++i) {
        step *= 2.0;
        if (!std::isfinite(lo + step)) return HUGE_VAL;
    }
    return crossing(lo, lo + step, level);
}

std::string Spring::name() const {
    return "spring(mass=" + num(m_) + ", stiffness=" + num(k_) + ", damping=" + num(c_) +
           ", velocity=" + num(v0_) + ")";
}

std::unique_ptr<DistanceTime> Spring::clone() const { return std::make_unique<Spring>(*this); }

std::unique_ptr<Spring> spring(const SpringOptions& options) { return std::make_unique<Spring>(options); }

}  // namespace inbetween
