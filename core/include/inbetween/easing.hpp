// SPDX-License-Identifier: MIT
// inbetween/easing.hpp: distance-time functions ("eases") for speed control.
//
// A DistanceTime maps normalized time t in [0, 1] to a distance fraction s(t) (usually
// s(0) = 0 and s(1) = 1; the general ones of Fig. 47 may back up, stall, start part way or
// stop short), with its analytic velocity ds/dt and acceleration d2s/dt2. The families:
// the method text's sine ease-in/ease-out (EQ 44), sine-constant-sine (EQ 45, Fig. 41),
// constant acceleration (EQ 46-47, Figs. 43-45); the ones web users know (CSS
// cubic-bezier(), steps(), Penner's set); and general ones from (t, s) keys or from a
// velocity-time curve (Figs. 46-47).
//
// t handling: t must be finite and in [0, 1]; values outside by less than 1e-12 are
// clamped, anything else throws InvalidArgument.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

class DistanceTime {
public:
    virtual ~DistanceTime() = default;

    double at(double t) const;            // s(t)
    double velocity(double t) const;      // ds/dt
    double acceleration(double t) const;  // d2s/dt2 (0 at a kink, where it is a Dirac)
    // Batch s(t): out receives n values (ts == out is allowed). A bad t throws naming its index;
    // out may then be partly written.
    void sample(const double* ts, std::size_t n, double* out) const;

    // Times in (0, 1) where s jumps (steps()); a CSS linear() export puts a double stop there.
    virtual std::vector<double> discontinuities() const { return {}; }
    // The CSS cubic-bezier(x1, y1, x2, y2) this function is exactly, if it is one.
    virtual std::optional<std::array<double, 4>> cubicBezier() const { return std::nullopt; }
    // A short description, e.g. "easeSine", "cubicBezier(0.25, 0.1, 0.25, 1)".
    virtual std::string name() const = 0;
    virtual std::unique_ptr<DistanceTime> clone() const = 0;

protected:
    // Implementations see t already checked and clamped to [0, 1].
    virtual double value(double t) const = 0;
    virtual double slope(double t) const = 0;
    virtual double curvature(double t) const = 0;
    // Batch hook: the default loops over value(); fast families override it.
    virtual void values(const double* ts, std::size_t n, double* out) const;
};

using Ease = std::unique_ptr<DistanceTime>;

// EQ 44 (corrected): s(t) = (sin(t pi - pi/2) + 1) / 2.
Ease easeSine();

// EQ 45 / Fig. 41 (corrected: one value of pi, the first piece
// k1 (2/pi) (sin((t/k1) pi/2 - pi/2) + 1), normalized by f = 2 k1/pi + k2 - k1 + 2 (1-k2)/pi):
// sinusoidal ease-in on [0, k1], constant velocity, sinusoidal ease-out on [k2, 1].
// Requires 0 <= k1 <= k2 <= 1.
Ease easeSineConstant(double k1, double k2);

// EQ 46-47, Figs. 43-45: constant acceleration on [0, t1], constant velocity
// v0 = 2 / (t2 - t1 + 1), constant deceleration on [t2, 1]. Requires 0 <= t1 <= t2 <= 1.
Ease easeConstantAcceleration(double t1, double t2);

// CSS cubic-bezier(x1, y1, x2, y2): x1, x2 in [0, 1], y1, y2 any finite value. Solved for
// x(u) = t by Newton safeguarded with bisection (x is monotone), so no Newton glitches for
// x1 = 1, x2 = 0. Where x'(u) = 0 (x1 = 0 at t = 0, x2 = 1 at t = 1, x1 = 1 and x2 = 0 at
// t = 1/2) velocity and acceleration are the one-sided limits: finite when y' vanishes too,
// else +-Infinity (a vertical tangent); never NaN.
Ease cubicBezierEase(double x1, double y1, double x2, double y2);

// CSS steps(n, jump): 1 <= n <= kMaxSteps (n >= 2 for JumpNone); discontinuities() lists
// every jump, so n bounds its memory.
inline constexpr int kMaxSteps = 1000000;
enum class StepJump { Start, End, None, Both };
Ease steps(int n, StepJump jump = StepJump::End);

// Robert Penner's easing equations by name: "linear", and "easeIn" / "easeOut" / "easeInOut"
// followed by Quad, Cubic, Quart, Quint, Sine, Expo, Circ, Back, Elastic, Bounce
// (e.g. "easeInOutCubic"). Unknown names throw, listing the valid ones. Expo and Elastic are
// normalized affinely, (g(t) - g(0)) / (g(1) - g(0)), so s(0) = 0 and s(1) = 1 exactly with
// no jump (the published forms special-case t = 0). Circ's velocity is +Infinity where its
// tangent is vertical.
Ease penner(const std::string& name);
std::vector<std::string> pennerNames();

// ---- General distance-time functions (Figs. 46-47) ---------------------------------

struct DistanceKey {
    double t;  // in [0, 1], strictly increasing across keys
    double s;  // any finite value
};
struct DistanceKeysOptions {
    bool monotone = true;  // true: monotone piecewise cubic (Fritsch-Carlson), no overshoot,
                           // keys must be non-decreasing in s; false: Catmull-Rom through the
                           // keys (may back up, Fig. 47b)
};
// At least 2 keys. Before the first and after the last key s is held (waits, Fig. 47f).
Ease distanceTimeFromKeys(const std::vector<DistanceKey>& keys, const DistanceKeysOptions& = {});

struct VelocityKey {
    double t;        // in [0, 1], strictly increasing; the first at 0 and the last at 1
    double v;        // velocity (distance fraction per unit time), finite
    bool fixed = false;  // for Normalize::AdjustEnd: the user pinned this value
};
enum class VelocityInterpolation { Linear, Spline };  // Spline: natural cubic through the keys
enum class Normalize {
    None,       // integrate as given (the distance covered need not be 1)
    Scale,      // multiply every velocity by 1 / distance (Fig. 46, first solution)
    AdjustEnd,  // keep the keys up to the last fixed one, scale the ones after it so the
                // distance covered is 1 (Fig. 46, second solution)
};
struct VelocityOptions {
    VelocityInterpolation interpolation = VelocityInterpolation::Linear;
    Normalize normalize = Normalize::Scale;
};
// What normalization changed: the distance the user's curve covered, the factor applied
// (to all keys, or to those after firstAdjusted), and the velocities after it.
struct NormalizationReport {
    double originalDistance = 0.0;
    double factor = 1.0;
    int firstAdjusted = 0;  // index of the first key whose velocity was scaled
    std::vector<double> velocities;
};
struct VelocityEase {
    Ease ease;
    NormalizationReport report;
};
VelocityEase distanceTimeFromVelocity(const std::vector<VelocityKey>& keys, const VelocityOptions& = {});

}  // namespace inbetween
