// SPDX-License-Identifier: MIT
// inbetween/spring.hpp: a damped spring as an ease (what motion.dev, SwiftUI and react-spring
// call a spring animation).
//
// A mass m on a spring of stiffness k with damping c moves from 0 towards 1:
//     m x'' + c x' + k (x - 1) = 0,   x(0) = 0,   x'(0) = velocity   (time in seconds).
// The position, velocity and acceleration are in closed form for the under-, critically and
// over-damped cases (no numerical integration), and the ease is s(t) = x(t * duration), so it
// plugs in wherever an Ease does (motion along a path, toCssLinear, sampling). Overshoot is
// allowed: s may leave [0, 1].
//
// duration: for a physical spring, the settling time: the first time after which
// |x - 1| <= restDelta forever (see settleTime() for how it is found). For a spring given by
// { duration, bounce } (motion.dev's perceptual parameters), the duration asked for.
#pragma once

#include <memory>
#include <string>

#include "inbetween/easing.hpp"

namespace inbetween {

struct SpringOptions {
    double mass = 1.0;       // > 0 (kg)
    double stiffness = 100;  // > 0 (N/m)
    double damping = 10;     // > 0 (N s/m); 0 would never settle
    double velocity = 0.0;   // initial velocity towards the target, distance fraction per second
    double restDelta = 1e-3; // in (0, 1): the band |x - 1| <= restDelta that counts as settled
    double duration = 0.0;   // 0: the settling time; > 0: the spring's time span in seconds
};

// motion.dev's perceptual mapping (its findSpring): damping ratio zeta = 1 - bounce, mass 1,
// and the natural frequency w0 for which the decay envelope of the displacement meets 0.001
// at t = duration:
//     zeta < 1:  zeta / sqrt(1 - zeta^2) * exp(-zeta w0 duration) = 0.001
//     zeta = 1:  (1 + w0 duration) * exp(-w0 duration) = 0.001
// solved exactly here (the first in closed form, the second u = w0 duration = 9.2334...),
// stiffness = w0^2, damping = 2 zeta w0. duration in [0.01, 10] seconds and bounce in
// [0, 0.95] (motion's limits); the returned options keep duration, so the spring runs for
// exactly that long. The mapping uses zero initial velocity (as motion's resolved spring).
SpringOptions springFromDurationBounce(double duration, double bounce);

class Spring final : public DistanceTime {
public:
    explicit Spring(const SpringOptions& options);

    double mass() const { return m_; }
    double stiffness() const { return k_; }
    double damping() const { return c_; }
    double initialVelocity() const { return v0_; }
    double restDelta() const { return restDelta_; }
    double dampingRatio() const;      // c / (2 sqrt(k m))
    double naturalFrequency() const;  // sqrt(k / m), rad/s
    double duration() const { return duration_; }

    // The settling time in seconds: the smallest T with |x(t) - 1| <= restDelta for all t >= T.
    // The displacement y = 1 - x is monotone between consecutive zeros of y' (its extrema),
    // which are known in closed form: t_k = (theta + k pi) / w_d when under-damped, at most one
    // when critically or over-damped. Under-damped, |y(t_k)| = |y(t_0)| exp(-a k pi / w_d)
    // decreases with k, so the last extremum outside the band is found directly; after it the
    // band is left never again (every later extremum is inside it and y is monotone between
    // extrema). The settling time is the one crossing of the band's edge on the monotone piece
    // that follows (bisection), not merely the first time y enters the band.
    double settleTime() const { return settle_; }

    // Position, velocity, acceleration at `time` seconds (time >= 0, any finite value).
    double positionAt(double time) const;
    double velocityAt(double time) const;
    double accelerationAt(double time) const;

    std::string name() const override;
    std::unique_ptr<DistanceTime> clone() const override;

protected:
    double value(double t) const override;
    double slope(double t) const override;
    double curvature(double t) const override;

private:
    struct State {
        double y, dy;  // displacement 1 - x and its derivative
    };
    State displacement(double time) const;
    double findSettleTime() const;

    double m_, k_, c_, v0_, restDelta_;
    double a_;   // c / (2 m): the decay rate
    double w2_;  // k / m: the natural frequency squared
    double d_;   // a^2 - w2: < 0 under-damped (w_d = sqrt(-d)), 0 critical, > 0 over-damped
    double settle_ = 0.0, duration_ = 0.0;
};

std::unique_ptr<Spring> spring(const SpringOptions& options = {});

}  // namespace inbetween
