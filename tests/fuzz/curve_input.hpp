// tests/fuzz/curve_input.hpp: a Curve of any family built from fuzz input, for the targets
// that need one (curves, arc length, easing's svgPath and implied ease, frames).
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "fuzz.hpp"
#include "inbetween/curves.hpp"

namespace fuzz {

enum class Family { Hermite, Cardinal, CatmullRom, KochanekBartels, Natural, Bezier, BSpline, Raw };

struct CurveInput {
    Family family = Family::CatmullRom;
    inbetween::PointList points;      // the points or control points handed to the factory
    std::vector<double> knots;        // B-spline: user knots (may be empty)
    int degree = 3;                   // B-spline / Raw
    bool closed = false;
};

// Points of 1 to 3 dimensions, 0 to maxPoints of them (a bad dim now and then).
inbetween::PointList pointList(Input& in, std::size_t maxPoints);

// Builds a curve, or throws InvalidArgument (the factories' refusals). `used` receives what
// was handed to the factory, for the targets' checks.
inbetween::Curve buildCurve(Input& in, CurveInput& used, std::size_t maxPoints = 48);

// Parameters to evaluate at: the domain's ends, every breakpoint, and fractions in between
// (a few from the input, clamped inside the domain).
std::vector<double> sampleParameters(Input& in, const inbetween::Curve& c, std::size_t extra = 8);

}  // namespace fuzz
