// SPDX-License-Identifier: MIT
// inbetween/css.hpp: exporting speed control to the web platform.
//
// - toCssLinear: a CSS linear() easing whose piecewise-linear graph stays within a caller's
//   tolerance of the distance-time function, with few stops (greedy: from each stop, the
//   farthest next stop whose chord stays within tolerance at dense samples; jumps get a
//   double stop), and the error actually reached.
// - toCssCubicBezier: "cubic-bezier(x1, y1, x2, y2)" when the function is exactly one.
// - svgPath: an SVG/CSS path() for a 2D curve of degree <= 3 (exact: M, L, Q or C commands),
//   for offset-path; together with the motion's ease as linear() it plays the motion.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "inbetween/curves.hpp"
#include "inbetween/easing.hpp"

namespace inbetween {

struct CssLinear {
    std::string css;                               // "linear(0, 0.2 10%, ..., 1)"
    std::vector<std::pair<double, double>> stops;  // (t, s) of every stop, in order
    double maxError = 0.0;                         // max |s(t) - linear(t)| found on a dense check
};

// Tolerances toCssLinear accepts: the export needs about 1/sqrt(tolerance) stops per unit of
// curvature, and below ~1e-7 the six to nine printed digits themselves break the bound.
inline constexpr double kCssMinTolerance = 1e-7;
inline constexpr double kCssMaxTolerance = 0.5;

// tolerance in [kCssMinTolerance, kCssMaxTolerance] (distance-fraction units). Numbers are printed with 6 significant digits,
// more where the rounding itself would break the bound (the printed stops are parsed back
// and measured); `stops` holds the printed values. maxError <= tolerance, measured away from
// the jumps themselves (within 1e-12 of a discontinuity the value is a convention); only an
// ease that jumps where discontinuities() does not say could end above it.
CssLinear toCssLinear(const DistanceTime& ease, double tolerance = 1e-3);
std::optional<std::string> toCssCubicBezier(const DistanceTime& ease);

// 2D curve, degree 1..3; throws otherwise. Numbers with up to `digits` significant digits.
std::string svgPath(const Curve& curve, int digits = 8);

}  // namespace inbetween
