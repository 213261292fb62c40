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

#include <cstddef>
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

// Limits of toCssLinear (bounded cost: an export at tolerance e needs about 1/sqrt(e) stops
// for a smooth ease, and more for steep ends).
inline constexpr double kCssMinTolerance = 1e-7;
inline constexpr double kCssMaxTolerance = 0.5;
inline constexpr std::size_t kCssMaxStops = 20000;
inline constexpr double kCssMaxValue = 1e6;  // |s(t)| the export accepts

// tolerance in [kCssMinTolerance, kCssMaxTolerance] (distance-fraction units). Outputs are
// printed with 6 significant digits, more where the rounding itself would break the bound;
// inputs likewise (never rounded to 0 %), and the inputs of jumps as the shortest text that
// reads back exactly as the jump's t. maxError is measured on the printed text parsed back
// and evaluated as CSS Easing Level 2 does (dense samples, every interval refined, both sides
// of every stop); only the input of a jump itself is not measured (its value is a convention).
// maxError <= tolerance always: an ease that needs more than kCssMaxStops stops, has values
// beyond kCssMaxValue, or jumps where discontinuities() does not say, throws.
CssLinear toCssLinear(const DistanceTime& ease, double tolerance = 1e-3);
std::optional<std::string> toCssCubicBezier(const DistanceTime& ease);

// 2D curve, degree 1..3; throws otherwise. Numbers with up to `digits` significant digits.
std::string svgPath(const Curve& curve, int digits = 8);

}  // namespace inbetween
