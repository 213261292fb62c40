// fuzz_arclength: arc length (arcLength, length), ArcLengthTable (both methods, any
// tolerance and sample count) and its queries, and Motion along the curve under an ease.
// Checks on a normal return: lengths finite, >= 0 and at least the chord; distance(u)
// non-decreasing; |distance(parameter(s)) - s| <= tolerance() as documented; parameters in
// the domain; batch parameters equal to single ones; motion positions finite.
#include <algorithm>
#include <cmath>

#include "curve_input.hpp"
#include "inbetween/arclength.hpp"
#include "inbetween/motion.hpp"

using namespace inbetween;
using glm::dvec3;

namespace {

double len(const dvec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// continuous: every family but a raw Curve (its segments need not meet, so the chord from end
// to end says nothing about the length).
void fuzzTable(fuzz::Input& in, const Curve& c, bool continuous) {
    ArcLengthTableOptions o;
    o.method = in.flag() ? TableMethod::ForwardDifference : TableMethod::Adaptive;
    o.samples = in.wild(1, 1 << 20, 512);
    const std::uint8_t tolTag = in.byte();
    o.tolerance = tolTag < 0x80 ? std::pow(10.0, -1.0 - (tolTag % 13)) : in.positive();
    const ArcLengthTable table(c, o);

    const double L = table.length(), tol = table.tolerance();
    FUZZ_CHECK(std::isfinite(L) && L >= 0.0);
    FUZZ_CHECK(std::isfinite(tol) && tol > 0.0);
    FUZZ_CHECK(std::isfinite(table.errorEstimate()));
    const double chord = len(c.point(c.uMax()) - c.point(c.uMin()));
    if (continuous) FUZZ_CHECK(L >= chord * (1.0 - 1e-12) - tol);
    for (const ArcLengthEntry& e : table.entries()) FUZZ_CHECK(std::isfinite(e.u) && std::isfinite(e.s));
    const double share = table.certifiedShare();
    FUZZ_CHECK(share >= 0.0 && share <= 1.0);

    // distance(u) is non-decreasing in u, from 0 to the length.
    const std::vector<double> us = fuzz::sampleParameters(in, c);
    std::vector<double> sorted = us;
    std::sort(sorted.begin(), sorted.end());
    double last = -HUGE_VAL;
    for (double u : sorted) {
        const double s = table.distance(u);
        FUZZ_CHECK(std::isfinite(s) && s >= -tol && s <= L + tol);
        FUZZ_CHECK(s >= last - 2.0 * tol);
        last = s;
        FUZZ_CHECK(std::isfinite(table.interpolate(u)));
    }
    FUZZ_CHECK(std::fabs(table.distance(c.uMin())) <= tol);
    FUZZ_CHECK(std::fabs(table.distance(c.uMax()) - L) <= tol);

    // parameter(s): in the domain, and distance(parameter(s)) within tolerance of s.
    std::vector<double> ss;
    for (int i = 0; i < 8; ++i) {
        double f = in.unit();
        if (!(f >= 0.0 && f <= 1.0)) f = 0.25;
        ss.push_back(f * L);
    }
    ss.push_back(0.0);
    ss.push_back(L);
    std::vector<double> batch(ss.size());
    table.parameters(ss.data(), ss.size(), batch.data());
    for (std::size_t i = 0; i < ss.size(); ++i) {
        const double u = table.parameter(ss[i]);
        FUZZ_CHECK(u >= c.uMin() && u <= c.uMax());
        FUZZ_CHECK(batch[i] == u);
        FUZZ_CHECK(std::fabs(table.distance(u) - ss[i]) <= tol * (1.0 + 1e-9));
        FUZZ_CHECK(fuzz::finite(table.pointAt(ss[i])));
    }
    const double wildS = in.number();
    fuzz::tries([&] { FUZZ_CHECK(std::isfinite(table.parameter(wildS))); });
    const int n = in.wild(2, 1 << 20, 64);
    fuzz::tries([&] {
        const std::vector<dvec3> pts = table.spacedPoints(n);
        FUZZ_CHECK(pts.size() == static_cast<std::size_t>(n) && fuzz::allFinite(pts));
    });

    // Motion under a simple ease (the easing target covers the eases themselves).
    if (in.flag()) {
        const Ease ease = in.flag() ? easeSine() : cubicBezierEase(in.unit(), in.number(), in.unit(), in.number());
        const Motion m(c, *ease, o);
        for (int i = 0; i < 6; ++i) {
            double t = in.unit();
            if (!(t >= 0.0 && t <= 1.0)) t = 1.0;
            FUZZ_CHECK(fuzz::finite(m.position(t)));
            const dvec3 v = m.velocity(t), a = m.acceleration(t);
            FUZZ_CHECK(!std::isnan(v.x + v.y + v.z) && !std::isnan(a.x + a.y + a.z));
            FUZZ_CHECK(std::isfinite(m.distance(t)));
            const double u = m.parameter(t);
            FUZZ_CHECK(u >= c.uMin() && u <= c.uMax());
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        fuzz::CurveInput used;
        const Curve c = fuzz::buildCurve(in, used, 24);
        if (in.flag()) {
            IntegrationOptions o;
            o.tolerance = in.positive();
            o.minDepth = in.wild(0, 30, 6);
            o.maxDepth = in.wild(0, 60, 30);
            double f1 = in.unit(), f2 = in.unit();
            const double u1 = c.uMin() + f1 * (c.uMax() - c.uMin());
            const double u2 = c.uMin() + f2 * (c.uMax() - c.uMin());
            fuzz::tries([&] {
                const LengthResult r = arcLength(c, u1, u2, o);
                FUZZ_CHECK(std::isfinite(r.length) && std::isfinite(r.errorEstimate) && r.panels >= 0);
                FUZZ_CHECK((u2 >= u1) == (r.length >= 0.0) || r.length == 0.0);
            });
        }
        fuzzTable(in, c, used.family != fuzz::Family::Raw);
    });
}
