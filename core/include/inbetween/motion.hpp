// SPDX-License-Identifier: MIT
// inbetween/motion.hpp: motion along a path = a curve + its arc-length table + an ease.
//
// At normalized time t in [0, 1] the object is at arc length s = ease(t) * L, i.e. at
// u = table.parameter(s): constant speed along the path is the identity ease. Derivatives
// are with respect to t (multiply by 1 / duration for seconds):
//   velocity     = T(u) L ease'(t)                      (T the unit tangent)
//   acceleration = T(u) L ease''(t) + kappa N (L ease'(t))^2
// computed from the curve's derivatives by the chain rule (u' = L ease' / |P'|).
// An ease outside [0, 1] (overshoot: Penner Back / Elastic, cubic-bezier with y outside
// [0, 1]) is clamped: s = L ease(t) is held in [0, L], so the object stops at the ends of the
// path (velocity and acceleration 0 there); distance(t) alone reports the unclamped value.
// Where P' = 0 (a stall of the curve's parameter) the tangent is the one-sided limit from the
// first non-vanishing higher derivative and the normal term is 0: no NaN.
//
// The other way round, impliedDistanceTime(curve) is the distance-time function of a curve
// whose parameter is time (e.g. a fitPositionTime result): s(t) = length(t_0, t) / L.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <memory>

#include "inbetween/arclength.hpp"
#include "inbetween/curves.hpp"
#include "inbetween/easing.hpp"

namespace inbetween {

class Motion {
public:
    // Copies the curve and the ease; builds the table with `table` options.
    Motion(const Curve& curve, const DistanceTime& ease, const ArcLengthTableOptions& table = {});
    Motion(const Motion& other);
    Motion& operator=(const Motion& other);

    const ArcLengthTable& table() const { return table_; }
    const DistanceTime& ease() const { return *ease_; }
    double length() const { return table_.length(); }

    glm::dvec3 position(double t) const;
    glm::dvec3 velocity(double t) const;
    double speed(double t) const;  // |velocity|, = L |ease'(t)|
    glm::dvec3 acceleration(double t) const;
    double distance(double t) const;   // s(t) = ease(t) L, signed if the ease backs up
    double parameter(double t) const;  // u(t)

    // Batch positions: out receives n * dim values, interleaved.
    void positions(const double* ts, std::size_t n, double* out) const;

private:
    ArcLengthTable table_;
    std::unique_ptr<DistanceTime> ease_;
};

// The distance-time function of a curve whose parameter is time: t in [0, 1] maps to the
// curve's domain linearly; s(t) = length(uMin, u) / length, s'(t) = |P'(u)| (uMax - uMin) / L,
// s''(t) = (P'.P'') / |P'| (uMax - uMin)^2 / L; where P' = 0, the one-sided limit: |P''|, or
// -|P''| at the end of the domain.
// Throws for a curve of zero length.
Ease impliedDistanceTime(const Curve& timeCurve);

}  // namespace inbetween
