// fuzz_curves: every curve factory (points, knots, options), Curve's own constructor, the
// B-spline basis, uniform knots and position-time fitting.
// Checks on a normal return: evaluation is finite; interpolating families pass through
// their points; Bezier and B-spline curves stay in their control points' bounding box
// (convex hull); the Bezier form of each segment reproduces the curve (de Casteljau,
// computed here); batch and single evaluation agree; the basis is a partition of unity.
#include <algorithm>
#include <cmath>
#include <limits>

#include "curve_input.hpp"
#include "inbetween/fit.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

// |v| scaled by its largest component: no underflow for 1e-300 vectors (a tolerance of
// 1e-9 |p| must not become 0), no overflow for huge ones.
// Below the normal range a result is exact only to its spacing (4.9e-324): an absolute floor
// of a few dozen of those for every tolerance, which relative ones lose there.
constexpr double kDenormalFloor = 64 * std::numeric_limits<double>::denorm_min();

double len(const dvec3& v) {
    const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
    if (!(m > 0.0) || !std::isfinite(m)) return m;
    const dvec3 u = v / m;
    return m * std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
}

dvec3 deCasteljau(std::vector<dvec3> b, double t) {
    for (std::size_t r = 1; r < b.size(); ++r)
        for (std::size_t i = 0; i + r < b.size(); ++i) b[i] = (1.0 - t) * b[i] + t * b[i + 1];
    return b.front();
}

void checkCurve(fuzz::Input& in, const Curve& c, const fuzz::CurveInput& used) {
    const double scale = c.sizeScale();
    FUZZ_CHECK(std::isfinite(scale) && scale >= 0.0);
    const std::vector<double> us = fuzz::sampleParameters(in, c);
    std::vector<double> batch(us.size() * static_cast<std::size_t>(c.dim()));
    c.points(us.data(), us.size(), batch.data());
    FUZZ_CHECK(fuzz::allFinite(batch.data(), batch.size()));

    // Bounding box of the control data (for the convex-hull families).
    dvec3 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (const dvec3& p : used.points.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const bool hull = used.family == fuzz::Family::Bezier || used.family == fuzz::Family::BSpline;

    for (std::size_t k = 0; k < us.size(); ++k) {
        const double u = us[k];
        const dvec3 p = c.point(u);
        FUZZ_CHECK(fuzz::finite(p));
        for (int d = 0; d < c.dim(); ++d) FUZZ_CHECK(batch[k * c.dim() + d] == p[d]);
        const double tol = 1e-9 * (scale + len(p)) + kDenormalFloor;
        if (hull) {
            FUZZ_CHECK(p.x >= lo.x - tol && p.x <= hi.x + tol);
            FUZZ_CHECK(p.y >= lo.y - tol && p.y <= hi.y + tol);
            FUZZ_CHECK(p.z >= lo.z - tol && p.z <= hi.z + tol);
        }
        FUZZ_CHECK(c.derivative(u, 0) == p);
        for (int order = 1; order <= std::min(c.degree() + 1, 4); ++order)
            FUZZ_CHECK(fuzz::finite(c.derivative(u, order)));
        const double kappa = c.curvature(u);
        FUZZ_CHECK(std::isfinite(kappa) && kappa >= 0.0);
        // The segment's Bezier form evaluated independently gives the same point.
        const int seg = c.segmentAt(u);
        const double t = c.localParameter(u, seg);
        FUZZ_CHECK(t >= 0.0 && t <= 1.0);
        if (c.degree() <= 20) {
            const std::vector<dvec3> b = c.bezierControlPoints(seg);
            FUZZ_CHECK(fuzz::allFinite(b));
            double bscale = 0.0;
            for (const dvec3& q : b) bscale = std::max(bscale, len(q));
            // Bernstein and power forms agree to round-off amplified by the conversion.
            FUZZ_CHECK(len(deCasteljau(b, t) - p) <= 1e-8 * (scale + bscale) * (1 << std::min(c.degree(), 20)) + kDenormalFloor);
        }
    }

    // Interpolating families go through their points (u = i).
    switch (used.family) {
        case fuzz::Family::Hermite: case fuzz::Family::Cardinal: case fuzz::Family::CatmullRom:
        case fuzz::Family::KochanekBartels: case fuzz::Family::Natural:
            for (std::size_t i = 0; i < used.points.size() && i <= static_cast<std::size_t>(c.segments()); ++i) {
                const dvec3 q = used.points.points[i];
                FUZZ_CHECK(len(c.point(static_cast<double>(i)) - q) <= 1e-9 * (scale + len(q)) + kDenormalFloor);
            }
            break;
        case fuzz::Family::Bezier:
            for (int i = 0; i <= c.segments() && 3u * i < used.points.size(); ++i) {
                const dvec3 q = used.points.points[3 * i];
                FUZZ_CHECK(len(c.point(static_cast<double>(i)) - q) <= 1e-9 * (scale + len(q)) + kDenormalFloor);
            }
            break;
        default: break;
    }

    for (const KnotContinuity& k : c.continuity()) FUZZ_CHECK(std::isfinite(k.u));

    // A parameter from the input: refused or clamped into the domain.
    const double wildU = in.number();
    fuzz::tries([&] {
        const double u = c.checkParameter(wildU);
        FUZZ_CHECK(u >= c.uMin() && u <= c.uMax());
    });
    const int wildSegment = in.wild(0, c.segments() - 1, c.segments() - 1);
    fuzz::tries([&] { FUZZ_CHECK(fuzz::allFinite(c.powerCoefficients(wildSegment))); });
}

void fuzzBasis(fuzz::Input& in) {
    const int degree = in.wild(0, 30, 8);
    std::vector<double> knots = in.increasing(in.choice(40), in.number());
    const double t = in.number();
    fuzz::tries([&] {
        double sum = 0.0;
        const long long count = static_cast<long long>(knots.size()) - degree - 1;
        for (int i = 0; i < count; ++i) {
            const double n = bsplineBasis(knots, degree, i, t);
            FUZZ_CHECK(std::isfinite(n) && n >= -1e-12 && n <= 1.0 + 1e-12);
            sum += n;
        }
        // On the domain [knots[degree], knots[count]] the basis sums to 1.
        if (count > 0 && degree >= 0 && t >= knots[degree] && t <= knots[count] && knots[count] > knots[degree])
            FUZZ_CHECK(std::fabs(sum - 1.0) <= 1e-9);
    });
    const int count = in.wild(1, 1 << 20, 64), d = in.wild(1, 64, 8);
    const bool clamped = in.flag();
    fuzz::tries([&] {
        const std::vector<double> k = uniformKnots(count, d, clamped);
        FUZZ_CHECK(k.size() == static_cast<std::size_t>(count) + d + 1);
        FUZZ_CHECK(std::is_sorted(k.begin(), k.end()) && fuzz::allFinite(k));
    });
}

void fuzzFit(fuzz::Input& in) {
    PointList positions = fuzz::pointList(in, 40);
    std::vector<double> times = in.increasing(positions.size() + (in.byte() == 0xFF ? 1 : 0), in.number());
    FitOptions o;
    o.degree = in.wild(1, 1000, 7);
    o.controlPoints = in.wild(0, 1000, 40);
    fuzz::tries([&] {
        const FitResult r = fitPositionTime(times, positions, o);
        FUZZ_CHECK(r.residuals.size() == times.size());
        FUZZ_CHECK(fuzz::allFinite(r.residuals) && std::isfinite(r.rms));
        FUZZ_CHECK(fuzz::allFinite(r.controlPoints) && fuzz::allFinite(r.knots));
        // The residuals are what the curve does at the times.
        for (std::size_t j = 0; j < times.size(); ++j) {
            const dvec3 p = r.curve.point(times[j]);
            FUZZ_CHECK(fuzz::finite(p));
            FUZZ_CHECK(std::fabs(len(p - positions.points[j]) - r.residuals[j]) <=
                       1e-9 * (r.curve.sizeScale() + len(p)) + kDenormalFloor);
        }
    });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        switch (in.choice(4)) {
            case 0: fuzzBasis(in); return;
            case 1: fuzzFit(in); return;
            default: {
                fuzz::CurveInput used;
                const Curve c = fuzz::buildCurve(in, used);
                checkCurve(in, c, used);
            }
        }
    });
}
