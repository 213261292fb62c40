// fuzz_easing: every distance-time family (sine, sine-constant-sine, constant acceleration,
// cubic-bezier, steps, Penner by name, from (t, s) keys, from velocity keys, implied by a
// curve) and the CSS export (toCssLinear, toCssCubicBezier, svgPath).
// Checks on a normal return: s(t) finite, velocity and acceleration never NaN (an infinite
// velocity is documented at vertical tangents); monotone keys give a non-decreasing s; a
// clone answers the same; the linear() export meets its tolerance at the stops it reports,
// its stops run forward in t, and the printed string is "linear(" ... ")".
#include <algorithm>
#include <cmath>

#include "curve_input.hpp"
#include "inbetween/css.hpp"
#include "inbetween/easing.hpp"
#include "inbetween/motion.hpp"

using namespace inbetween;

namespace {

Ease buildEase(fuzz::Input& in, bool& monotone) {
    monotone = false;
    switch (in.choice(9)) {
        case 0: return easeSine();
        case 1: { const double k1 = in.unit(); return easeSineConstant(k1, in.unit()); }
        case 2: { const double t1 = in.unit(); return easeConstantAcceleration(t1, in.unit()); }
        case 3: {
            const double x1 = in.unit(), y1 = in.number(), x2 = in.unit();
            return cubicBezierEase(x1, y1, x2, in.number());
        }
        case 4: {
            const int n = in.wild(1, 1 << 30, 200);
            return steps(n, static_cast<StepJump>(in.choice(4)));
        }
        case 5: {
            const std::vector<std::string> names = pennerNames();
            if (in.byte() == 0xFF) return penner(in.text(24));
            return penner(names[in.choice(names.size())]);
        }
        case 6: {
            std::vector<DistanceKey> keys(in.choice(24));
            const std::vector<double> ts = in.increasing(keys.size(), in.unit() - 0.5);
            for (std::size_t i = 0; i < keys.size(); ++i) keys[i] = {ts[i], in.number()};
            DistanceKeysOptions o;
            o.monotone = in.flag();
            monotone = o.monotone;
            return distanceTimeFromKeys(keys, o);
        }
        case 7: {
            std::vector<VelocityKey> keys(in.choice(24));
            const std::vector<double> ts = in.increasing(keys.size(), 0.0);
            const double span = keys.empty() ? 1.0 : ts.back();
            for (std::size_t i = 0; i < keys.size(); ++i) {
                // Mostly the rule (first at 0, last at 1); raw times now and then.
                const double t = in.byte() == 0xFF ? in.number() : (span > 0 ? ts[i] / span : ts[i]);
                keys[i] = {t, in.number(), in.flag()};
            }
            VelocityOptions o;
            o.interpolation = static_cast<VelocityInterpolation>(in.choice(2));
            o.normalize = static_cast<Normalize>(in.choice(3));
            VelocityEase v = distanceTimeFromVelocity(keys, o);
            FUZZ_CHECK(std::isfinite(v.report.originalDistance) && std::isfinite(v.report.factor));
            FUZZ_CHECK(fuzz::allFinite(v.report.velocities));
            return std::move(v.ease);
        }
        default: {
            fuzz::CurveInput used;
            const Curve c = fuzz::buildCurve(in, used, 12);
            monotone = true;  // s(t) = length(t0, t) / L
            return impliedDistanceTime(c);
        }
    }
}

void checkEase(fuzz::Input& in, const DistanceTime& e, bool monotone) {
    std::vector<double> ts;
    for (int i = 0; i <= 16; ++i) ts.push_back(i / 16.0);
    for (int i = 0; i < 6; ++i) {
        const double t = in.unit();
        ts.push_back(t >= 0.0 && t <= 1.0 ? t : 0.5);
    }
    std::sort(ts.begin(), ts.end());
    std::vector<double> batch(ts.size());
    e.sample(ts.data(), ts.size(), batch.data());
    const Ease copy = e.clone();
    double last = -HUGE_VAL;
    for (std::size_t i = 0; i < ts.size(); ++i) {
        const double s = e.at(ts[i]);
        FUZZ_CHECK(std::isfinite(s));
        FUZZ_CHECK(batch[i] == s);
        FUZZ_CHECK(copy->at(ts[i]) == s);
        FUZZ_CHECK(!std::isnan(e.velocity(ts[i])));
        FUZZ_CHECK(!std::isnan(e.acceleration(ts[i])));
        if (monotone) FUZZ_CHECK(s >= last - 1e-12 * (1.0 + std::fabs(s)));
        last = s;
    }
    for (double d : e.discontinuities()) FUZZ_CHECK(d > 0.0 && d < 1.0);
    FUZZ_CHECK(!e.name().empty());
    const double wildT = in.number();
    fuzz::tries([&] { FUZZ_CHECK(std::isfinite(e.at(wildT))); });
}

void checkCss(fuzz::Input& in, const DistanceTime& e) {
    const std::uint8_t tag = in.byte();
    const double tolerance = tag < 0x80 ? std::pow(10.0, -1.0 - (tag % 6)) : in.positive();
    const CssLinear css = toCssLinear(e, tolerance);
    FUZZ_CHECK(css.css.rfind("linear(", 0) == 0 && css.css.back() == ')');
    FUZZ_CHECK(css.stops.size() >= 2);
    FUZZ_CHECK(std::isfinite(css.maxError) && css.maxError >= 0.0);
    FUZZ_CHECK(css.maxError <= tolerance);
    double lastT = -HUGE_VAL;
    for (const auto& st : css.stops) {
        FUZZ_CHECK(std::isfinite(st.first) && std::isfinite(st.second));
        FUZZ_CHECK(st.first >= lastT);
        lastT = st.first;
    }
    FUZZ_CHECK(css.stops.front().first == 0.0 && css.stops.back().first == 1.0);
    if (const auto cb = toCssCubicBezier(e)) FUZZ_CHECK(cb->rfind("cubic-bezier(", 0) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        if (in.byte() == 0xFF) {  // svgPath of any curve
            fuzz::CurveInput used;
            const Curve c = fuzz::buildCurve(in, used, 24);
            const std::string path = svgPath(c, in.wild(1, 17, 17));
            FUZZ_CHECK(!path.empty() && path[0] == 'M');
            FUZZ_CHECK(path.find("nan") == std::string::npos && path.find("inf") == std::string::npos);
            return;
        }
        bool monotone = false;
        const Ease e = buildEase(in, monotone);
        checkEase(in, *e, monotone);
        if (in.flag()) checkCss(in, *e);
    });
}
