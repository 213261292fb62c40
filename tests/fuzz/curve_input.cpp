// tests/fuzz/curve_input.cpp: see curve_input.hpp.
#include "curve_input.hpp"

#include <algorithm>
#include <cmath>

namespace fuzz {

// Points of 1 to 3 dimensions, 0 to maxPoints of them (a bad dim now and then).
inbetween::PointList pointList(Input& in, std::size_t maxPoints) {
    const int dimTag = in.count(0, 15);
    const int dim = dimTag < 15 ? 1 + dimTag % 3 : 0;  // 0: a bad dim
    const std::size_t n = in.choice(maxPoints + 1);
    std::vector<double> flat(n * static_cast<std::size_t>(dim > 0 ? dim : 1));
    for (double& v : flat) v = in.number();
    return inbetween::PointList(flat.data(), n, dim);  // throws for dim 0
}

// Builds a curve, or throws InvalidArgument (the factories' refusals). `used` receives what
// was handed to the factory, for the targets' checks.
inbetween::Curve buildCurve(Input& in, CurveInput& used, std::size_t maxPoints) {
    using namespace inbetween;
    used.family = static_cast<Family>(in.choice(8));
    used.closed = in.flag();
    used.points = pointList(in, maxPoints);
    switch (used.family) {
        case Family::Hermite: {
            PointList tangents = used.points;
            const bool mismatch = in.byte() == 0xFF;
            for (auto& t : tangents.points) t = {in.number(), used.points.dim > 1 ? in.number() : 0.0,
                                                 used.points.dim > 2 ? in.number() : 0.0};
            if (mismatch && !tangents.points.empty()) tangents.points.pop_back();
            return hermite(used.points, tangents, HermiteOptions{used.closed});
        }
        case Family::Cardinal:
            return cardinal(used.points, CardinalOptions{in.number(), used.closed});
        case Family::CatmullRom:
            return catmullRom(used.points, CatmullRomOptions{in.unit(), used.closed});
        case Family::KochanekBartels: {
            KochanekBartelsOptions o;
            o.tension = in.number() / 8.0;
            o.continuity = in.number() / 8.0;
            o.bias = in.number() / 8.0;
            o.closed = used.closed;
            return kochanekBartels(used.points, o);
        }
        case Family::Natural:
            return naturalCubic(used.points, NaturalCubicOptions{used.closed});
        case Family::Bezier:
            return bezier(used.points, BezierOptions{used.closed});
        case Family::BSpline: {
            BSplineOptions o;
            o.degree = used.degree = in.wild(1, 1000, 12);
            o.clamped = in.flag();
            o.closed = used.closed;
            const std::uint8_t knotMode = in.byte();
            if (knotMode < 0x80 && !used.closed) {
                // user knots: the right count most of the time, non-decreasing steps
                std::size_t count = used.points.size() + static_cast<std::size_t>(std::max(o.degree, 0)) + 1;
                if (knotMode < 0x08) count = in.choice(64);
                if (count > 4096) count = 4096;
                o.knots = in.increasing(count, in.number());
            }
            used.knots = o.knots;
            return bspline(used.points, o);
        }
        case Family::Raw: {
            // Curve's own constructor: power coefficients and breakpoints as given.
            used.degree = in.wild(0, 1000, 9);
            const std::size_t segments = in.choice(9);
            std::vector<double> breaks = in.increasing(segments + 1, in.number());
            const std::size_t perSegment = static_cast<std::size_t>(std::max(used.degree, 0)) + 1;
            std::vector<glm::dvec3> coeffs(used.degree >= 0 && used.degree <= 64 ? segments * perSegment : 0);
            for (auto& c : coeffs) c = in.vec3();
            if (in.byte() == 0xFF && !coeffs.empty()) coeffs.pop_back();
            const int dim = used.points.dim;
            if (dim < 3)
                for (auto& c : coeffs) {
                    if (dim < 3) c.z = 0.0;
                    if (dim < 2) c.y = 0.0;
                }
            return Curve(dim, used.degree, std::move(breaks), std::move(coeffs), used.closed);
        }
    }
    return catmullRom(used.points);
}

// Parameters to evaluate at: the domain's ends, every breakpoint, and fractions in between
// (a few from the input, clamped inside the domain).
std::vector<double> sampleParameters(Input& in, const inbetween::Curve& c, std::size_t extra) {
    std::vector<double> us;
    const auto& b = c.breakpoints();
    for (std::size_t i = 0; i < b.size() && i < 64; ++i) us.push_back(b[i]);
    for (std::size_t i = 0; i < b.size() - 1 && i < 64; ++i) us.push_back(0.5 * (b[i] + b[i + 1]));
    for (std::size_t i = 0; i < extra; ++i) {
        double f = in.unit();
        if (!(f >= 0.0 && f <= 1.0)) f = 0.5;
        us.push_back(c.uMin() + f * (c.uMax() - c.uMin()));
    }
    for (double& u : us) u = std::isfinite(u) ? std::min(std::max(u, c.uMin()), c.uMax()) : c.uMin();
    return us;
}

}  // namespace fuzz
