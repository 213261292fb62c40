// SPDX-License-Identifier: MIT
// Motion along a path (curve + arc-length table + ease) and the distance-time function a
// time-parameterized curve implies. See motion.hpp.
//
// Overshooting eases (Penner Back / Elastic, a cubic-bezier with y outside [0, 1]) ask for
// distances outside [0, L]: distance(t) reports the signed L ease(t), but the object stops at
// the ends of the path: parameter(), position(), velocity() and acceleration() use s clamped
// to [0, L], so while the ease is outside [0, 1] the object rests at the end point with zero
// velocity and acceleration.
//
// Chain rule, with X(t) = P(u(t)), s = L e(t), ds/du = |P'|, T = P' / |P'|:
//   X'  = T L e'
//   X'' = T L e'' + (L e')^2 (P'' - T (T . P'')) / |P'|^2     (= kappa N (L e')^2)
// Where P' vanishes (a stall in the curve's parameterization) the tangent is taken from the
// first non-vanishing higher derivative (its one-sided limit) and the normal term is 0.
#include "inbetween/motion.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

namespace {

// |P'| below this (relative to the curve's size over its domain width) counts as zero.
double stallSpeed(const Curve& c) {
    return 1e-13 * std::max(c.sizeScale(), 1e-300) / (c.uMax() - c.uMin());
}

// Unit tangent at u; from higher derivatives where P' vanishes; 0 for a point curve.
dvec3 unitTangent(const Curve& c, double u, const dvec3& d1) {
    const double sp = glm::length(d1);
    if (sp > stallSpeed(c)) return d1 / sp;
    for (int k = 2; k <= c.degree(); ++k) {
        const dvec3 dk = c.derivative(u, k);
        const double l = glm::length(dk);
        // Near the end of the domain the one-sided limit comes from the left: the sign of the
        // k-th derivative term (u - u0)^(k-1) flips for even k - 1 on that side.
        if (l > 0.0) {
            const bool fromLeft = u >= c.uMax();
            return (fromLeft && (k - 1) % 2 == 1 ? -1.0 : 1.0) * dk / l;
        }
    }
    return dvec3(0.0);
}

// v * k with exact zeros kept: an ease with a vertical tangent has an infinite velocity at
// that t, and 0 * Infinity would turn the axes the motion does not move along into NaN.
dvec3 along(const dvec3& v, double k) {
    return {v.x == 0.0 ? 0.0 : v.x * k, v.y == 0.0 ? 0.0 : v.y * k, v.z == 0.0 ? 0.0 : v.z * k};
}

// The ease asks for a distance outside the path (beyond round-off): the object rests there.
bool resting(double s, double L) {
    const double slack = detail::kDomainSlack * L;
    return !(L > 0.0) || s < -slack || s > L + slack;
}

}  // namespace

Motion::Motion(const Curve& curve, const DistanceTime& ease, const ArcLengthTableOptions& table)
    : table_(curve, table), ease_(ease.clone()) {}

Motion::Motion(const Motion& other) : table_(other.table_), ease_(other.ease_->clone()) {}

Motion& Motion::operator=(const Motion& other) {
    if (this != &other) {
        auto e = other.ease_->clone();  // may throw: leave *this unchanged
        ArcLengthTable t = other.table_;
        table_ = std::move(t);
        ease_ = std::move(e);
    }
    return *this;
}

double Motion::distance(double t) const { return ease_->at(t) * table_.length(); }

double Motion::parameter(double t) const {
    const double L = table_.length();
    return table_.parameter(std::min(std::max(distance(t), 0.0), L));
}

glm::dvec3 Motion::position(double t) const { return table_.curve().point(parameter(t)); }

glm::dvec3 Motion::velocity(double t) const {
    const double L = table_.length();
    const double s = distance(t);
    if (resting(s, L)) return dvec3(0.0);  // at an end, the ease outside [0, 1] (see top)
    const Curve& c = table_.curve();
    const double u = table_.parameter(s);
    return along(unitTangent(c, u, c.derivative(u, 1)), L * ease_->velocity(t));
}

double Motion::speed(double t) const { return glm::length(velocity(t)); }

glm::dvec3 Motion::acceleration(double t) const {
    const double L = table_.length();
    const double s = distance(t);
    if (resting(s, L)) return dvec3(0.0);
    const Curve& c = table_.curve();
    const double u = table_.parameter(s);
    const dvec3 d1 = c.derivative(u, 1);
    const dvec3 T = unitTangent(c, u, d1);
    const double v = L * ease_->velocity(t);
    dvec3 a = along(T, L * ease_->acceleration(t));
    const double sp = glm::length(d1);
    if (sp > stallSpeed(c)) {
        const dvec3 d2 = c.derivative(u, 2);
        a += along(d2 - T * glm::dot(T, d2), v * v / (sp * sp));
    }
    return a;
}

void Motion::positions(const double* ts, std::size_t n, double* out) const {
    if (n > 0 && (ts == nullptr || out == nullptr)) fail("Motion: ts and out must not be null");
    std::vector<double> s(n), u(n);
    ease_->sample(ts, n, s.data());
    const double L = table_.length();
    for (auto& v : s) v = std::min(std::max(v * L, 0.0), L);
    table_.parameters(s.data(), n, u.data());
    table_.curve().points(u.data(), n, out);
}

// ---- impliedDistanceTime --------------------------------------------------------------

namespace {

class ImpliedDistanceTime final : public DistanceTime {
public:
    explicit ImpliedDistanceTime(const Curve& c)
        : table_(c), u0_(c.uMin()), w_(c.uMax() - c.uMin()), L_(table_.length()) {}

    std::string name() const override { return "impliedDistanceTime"; }
    std::unique_ptr<DistanceTime> clone() const override {
        return std::make_unique<ImpliedDistanceTime>(*this);
    }
    double length() const { return L_; }

protected:
    double u(double t) const { return std::min(u0_ + t * w_, table_.curve().uMax()); }
    double value(double t) const override {
        if (t >= 1.0) return 1.0;
        return std::min(std::max(table_.distance(u(t)) / L_, 0.0), 1.0);
    }
    double slope(double t) const override {
        return glm::length(table_.curve().derivative(u(t), 1)) * w_ / L_;
    }
    double curvature(double t) const override {
        const Curve& c = table_.curve();
        const double uu = u(t);
        const dvec3 d1 = c.derivative(uu, 1);
        const double sp = glm::length(d1);
        const dvec3 d2 = c.derivative(uu, 2);
        // Where P' vanishes, the one-sided limit of P'.P''/|P'| (P' ~ P'' (u - u0)): |P''|
        // from the right, -|P''| from the left at the end of the domain.
        if (!(sp > stallSpeed(c))) return (uu >= c.uMax() ? -1.0 : 1.0) * glm::length(d2) * w_ * w_ / L_;
        return glm::dot(d1, d2) / sp * w_ * w_ / L_;
    }

private:
    ArcLengthTable table_;
    double u0_, w_, L_;
};

}  // namespace

Ease impliedDistanceTime(const Curve& timeCurve) {
    auto e = std::make_unique<ImpliedDistanceTime>(timeCurve);
    if (!(e->length() > 0.0))
        fail("impliedDistanceTime: timeCurve must have a length > 0 (got ", e->length(), ")");
    return e;
}

}  // namespace inbetween
