// SPDX-License-Identifier: MIT
// CSS / SVG export. References: a small parser for the CSS Easing Level 2 linear() grammar
// written here (with the spec's rules: a first/last stop without an input is 0% / 100%, and
// at an input shared by two stops the later one holds from there on), evaluated at dense
// times against the ease; an SVG path parser compared with the curve's Bezier control points.
#include "helpers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "inbetween/css.hpp"
#include "inbetween/easing.hpp"

using namespace inbetween;
using th::dvec2;
using th::dvec3;

namespace {

struct ParsedStop {
    double s;
    std::optional<double> t;  // input as a fraction, if given
};

// linear(<number> [<percentage>]?, ...), one optional percentage per stop (what the
// exporter writes). REQUIREs on any syntax error.
std::vector<std::pair<double, double>> parseLinear(const std::string& css) {
    const std::string head = "linear(";
    REQUIRE(css.rfind(head, 0) == 0);
    REQUIRE(css.back() == ')');
    const std::string body = css.substr(head.size(), css.size() - head.size() - 1);
    std::vector<ParsedStop> raw;
    std::stringstream ss(body);
    std::string item;
    while (std::getline(ss, item, ',')) {
        const char* p = item.c_str();
        char* end = nullptr;
        const double s = std::strtod(p, &end);
        REQUIRE(end != p);
        while (*end == ' ') ++end;
        ParsedStop st{s, std::nullopt};
        if (*end) {
            const char* q = end;
            const double pct = std::strtod(q, &end);
            REQUIRE(end != q);
            REQUIRE(*end == '%');
            ++end;
            st.t = pct / 100.0;
        }
        while (*end == ' ') ++end;
        REQUIRE(*end == '\0');
        raw.push_back(st);
    }
    REQUIRE(raw.size() >= 2);
    if (!raw.front().t) raw.front().t = 0.0;
    if (!raw.back().t) raw.back().t = 1.0;
    std::vector<std::pair<double, double>> out;
    double maxT = 0.0;
    for (const auto& r : raw) {
        REQUIRE(r.t.has_value());  // the exporter gives every middle stop an input
        maxT = std::max(maxT, *r.t);  // spec: an input below an earlier one is raised to it
        out.emplace_back(maxT, r.s);
    }
    return out;
}

// The CSS linear() function of the parsed stops at t in [0, 1].
double evalLinear(const std::vector<std::pair<double, double>>& st, double t) {
    // The last stop with input <= t (inputs are non-decreasing; the first one is 0).
    const auto after = std::upper_bound(st.begin(), st.end(), t,
                                        [](double x, const std::pair<double, double>& p) { return x < p.first; });
    const std::size_t k = after == st.begin() ? 0 : static_cast<std::size_t>(after - st.begin()) - 1;
    if (k + 1 >= st.size()) return st.back().second;
    const auto& a = st[k];
    const auto& b = st[k + 1];
    return a.second + (b.second - a.second) * (t - a.first) / (b.first - a.first);
}

// Max |s(t) - linear(t)| over 40001 uniform times and 2000 pseudo-random ones, skipping
// times within 1e-12 of a jump (the value at a jump itself is a convention).
double measure(const DistanceTime& e, const std::vector<std::pair<double, double>>& st) {
    const auto jumps = e.discontinuities();
    auto skip = [&](double t) {
        for (double d : jumps)
            if (std::fabs(t - d) < 1e-12) return true;
        return false;
    };
    double m = 0.0;
    auto at = [&](double t) {
        if (!skip(t)) m = std::max(m, std::fabs(e.at(t) - evalLinear(st, t)));
    };
    for (int k = 0; k <= 40000; ++k) at(k / 40000.0);
    th::Rng r(11);
    for (int k = 0; k < 2000; ++k) at(r.uniform());
    return m;
}

// measure() plus 7 evenly spaced times inside every printed interval: an export with many
// stops has few of the uniform times in each.
double measureEachInterval(const DistanceTime& e, const std::vector<std::pair<double, double>>& st) {
    double m = measure(e, st);
    for (std::size_t k = 0; k + 1 < st.size(); ++k)
        for (int j = 1; j < 8; ++j) {
            const double t = st[k].first + (st[k + 1].first - st[k].first) * j / 8.0;
            if (t > st[k].first && t < st[k + 1].first) m = std::max(m, std::fabs(e.at(t) - evalLinear(st, t)));
        }
    return m;
}

std::vector<double> numbersOf(const std::string& s, std::string& letters) {
    std::vector<double> v;
    const char* p = s.c_str();
    while (*p) {
        if (std::isalpha(static_cast<unsigned char>(*p))) {
            letters += *p++;
        } else if (*p == ' ' || *p == ',' || *p == '(' || *p == ')') {
            ++p;
        } else {
            char* end = nullptr;
            v.push_back(std::strtod(p, &end));
            REQUIRE(end != p);
            p = end;
        }
    }
    return v;
}

}  // namespace

TEST_CASE("toCssLinear stays within tolerance of the ease (parsed back)") {
    struct Case {
        std::string what;
        Ease e;
    };
    std::vector<Case> cases;
    cases.push_back({"easeSine", easeSine()});
    cases.push_back({"easeSineConstant(0.2, 0.7)", easeSineConstant(0.2, 0.7)});
    cases.push_back({"easeConstantAcceleration(0.3, 0.6)", easeConstantAcceleration(0.3, 0.6)});
    cases.push_back({"cubic-bezier(0.42, 0, 0.58, 1)", cubicBezierEase(0.42, 0.0, 0.58, 1.0)});
    cases.push_back({"cubic-bezier(0.68, -0.55, 0.27, 1.55)", cubicBezierEase(0.68, -0.55, 0.27, 1.55)});
    cases.push_back({"easeOutElastic", penner("easeOutElastic")});
    cases.push_back({"easeOutBounce", penner("easeOutBounce")});
    cases.push_back({"steps(4, end)", steps(4, StepJump::End)});
    cases.push_back({"steps(3, start)", steps(3, StepJump::Start)});
    cases.push_back({"steps(5, both)", steps(5, StepJump::Both)});
    cases.push_back({"steps(3, none)", steps(3, StepJump::None)});
    for (const auto& c : cases)
        for (double tol : {1e-2, 1e-3, 1e-4}) {
            const CssLinear r = toCssLinear(*c.e, tol);
            INFO(c.what << " tolerance " << tol << "\n" << r.css);
            const auto st = parseLinear(r.css);
            REQUIRE(st.size() == r.stops.size());
            for (std::size_t k = 0; k < st.size(); ++k) {
                CHECK(st[k].first == r.stops[k].first);   // the reported stops are the printed ones
                CHECK(st[k].second == r.stops[k].second);
            }
            CHECK(st.front().first == 0.0);
            CHECK(st.back().first == 1.0);
            const double err = measure(*c.e, st);
            CHECK(err <= tol);
            CHECK(r.maxError <= tol);
            CHECK(r.maxError >= err - 1e-12);
        }
}

TEST_CASE("toCssLinear: fewer stops for a larger tolerance; 2 stops for a linear ease") {
    for (const auto& e : {easeSine(), cubicBezierEase(0.25, 0.1, 0.25, 1.0), penner("easeOutElastic")}) {
        std::size_t prev = 1000000;
        for (double tol : {1e-5, 1e-4, 1e-3, 1e-2}) {
            const std::size_t n = toCssLinear(*e, tol).stops.size();
            INFO(e->name() << " tolerance " << tol << " stops " << n);
            CHECK(n < prev);
            prev = n;
        }
    }
    for (const auto& e : {penner("linear"), distanceTimeFromKeys({{0, 0}, {1, 1}})}) {
        const CssLinear r = toCssLinear(*e, 1e-6);
        CHECK(r.stops.size() == 2);
        CHECK(r.css == "linear(0, 1)");
        CHECK(r.maxError <= 1e-15);
    }
    // easeSine at 1e-3: a chord of width w over s'' = pi^2/2 cos(pi t) errs by at most
    // w^2 pi^2 / 16, so w >= sqrt(16e-3) / pi = 0.04 and at most ~25 chords suffice; the
    // greedy needs at least 1 / (2 * 0.04) ~ 12 (half of them where s'' is large).
    const auto n = toCssLinear(*easeSine(), 1e-3).stops.size();
    CHECK(n >= 8);
    CHECK(n <= 27);
}

TEST_CASE("toCssLinear: steps become double stops") {
    const CssLinear r = toCssLinear(*steps(4, StepJump::End), 1e-3);
    // floor(4 t) / 4 for t < 1 and 1 at t = 1: flat pieces with a jump at each quarter
    // (including the one at t = 1).
    CHECK(r.css == "linear(0, 0 25%, 0.25 25%, 0.25 50%, 0.5 50%, 0.5 75%, 0.75 75%, 0.75 100%, 1)");
    CHECK(r.maxError == 0.0);
    // steps(3, start): 1/3 needs more than 6 digits at the jumps to keep the bound.
    const CssLinear s = toCssLinear(*steps(3, StepJump::Start), 1e-7);
    const auto st = parseLinear(s.css);
    CHECK(measure(*steps(3, StepJump::Start), st) <= 1e-7);
    // No decimal reads back as 1/3 exactly (divided by 100): the closest, within 2 ulps.
    CHECK(std::fabs(st[1].first - 1.0 / 3.0) <= 2.0 * std::numeric_limits<double>::epsilon() / 3.0);
    // steps(7): every jump k/7 printed within 2 ulps of it, so no window before a jump is a
    // whole step off.
    const CssLinear s7 = toCssLinear(*steps(7, StepJump::End), 1e-3);
    const auto p7 = parseLinear(s7.css);
    for (int k = 1; k < 7; ++k) {
        bool found = false;
        for (const auto& q : p7) found = found || std::fabs(q.first - k / 7.0) <= 2.0 * std::numeric_limits<double>::epsilon() * (k / 7.0);
        CHECK(found);
    }
}

TEST_CASE("toCssLinear: steps(n) for many n keep the bound (jumps where floor(t n) changes)") {
    // k / n is rounded to a double, and floor(t n) can change an ulp beside it: linear()'s
    // double stop must sit where the ease really jumps, or the ulps between are a whole step
    // (1 / n) off. The test's measure skips only 1e-12 around each k / n.
    for (int n : {10, 30, 100, 1000})
        for (StepJump j : {StepJump::End, StepJump::Start}) {
            const Ease e = steps(n, j);
            const CssLinear r = toCssLinear(*e, 1e-3);
            INFO("steps(" << n << ") stops " << r.stops.size());
            CHECK(r.maxError <= 1e-3);
            CHECK(measureEachInterval(*e, parseLinear(r.css)) <= 1e-3);
            // Flat pieces, a double stop at each interior jump k / n; jump-end also jumps at
            // t = 1 (s(1-) = (n-1)/n, s(1) = 1), jump-start at t = 0 where s(0) is already 1/n.
            CHECK(r.stops.size() == static_cast<std::size_t>(j == StepJump::End ? 2 * n + 1 : 2 * n));
        }
}

TEST_CASE("toCssLinear: a strong overshoot at tight tolerances keeps the bound, ~1/sqrt(tolerance) stops") {
    // cubic-bezier(0, -7.6, 0.18, -7.6): s dips to about -5.5 and comes back steeply, with a
    // vertical tangent at t = 0. Its export at 1e-7 has about 11000 stops (limit 20000).
    const Ease e = cubicBezierEase(0.0, -7.6, 0.18, -7.6);
    std::vector<std::size_t> counts;
    for (double tol : {1e-4, 1e-5, 1e-7}) {
        const CssLinear r = toCssLinear(*e, tol);
        INFO("tolerance " << tol << " stops " << r.stops.size());
        CHECK(r.maxError <= tol);
        const auto st = parseLinear(r.css);
        const double err = measureEachInterval(*e, st);
        CHECK(err <= tol);
        CHECK(r.maxError >= err - 1e-15);
        counts.push_back(r.stops.size());
    }
    // A chord of width w errs by about w^2 |s''| / 8: the count grows as 1 / sqrt(tolerance),
    // a factor 10 from 1e-5 to 1e-7 and sqrt(10) from 1e-4 to 1e-5 (away from the steep end,
    // which adds a few stops per decade).
    const double r75 = static_cast<double>(counts[2]) / static_cast<double>(counts[1]);
    const double r54 = static_cast<double>(counts[1]) / static_cast<double>(counts[0]);
    CHECK(r75 > 8.0);
    CHECK(r75 < 12.0);
    CHECK(r54 > 2.6);
    CHECK(r54 < 3.8);
}

TEST_CASE("toCssLinear: limits") {
    for (double tol : {1e-8, 1e-12, 5e-324, 0.6}) {
        try {
            toCssLinear(*easeSine(), tol);
            FAIL("no throw");
        } catch (const InvalidArgument& x) {
            CHECK(std::string(x.what()).rfind("toCssLinear: tolerance must be in [0.0000001, 0.5]", 0) == 0);
        }
    }
    CHECK_THROWS_WITH(toCssLinear(*steps(1000000, StepJump::End), 1e-3), Catch::Matchers::Contains("more than 20000 stops"));
    CHECK_THROWS_WITH(toCssLinear(*cubicBezierEase(0.25, 1e300, 0.25, 1.0), 1e-3), Catch::Matchers::Contains("linear() exports values within"));
    // A vertical tangent at t = 0 (x1 = 0): steep, not a jump. No second stop at 0 %.
    const auto r = parseLinear(toCssLinear(*cubicBezierEase(0.0, 2.0, 1.0, -1.0), 1e-5).css);
    REQUIRE(r.size() >= 3);
    CHECK(r[0].first == 0.0);
    CHECK(r[0].second == 0.0);
    CHECK(r[1].first > 0.0);
}

TEST_CASE("toCssLinear: bad tolerance") {
    auto e = easeSine();
    for (double bad : {0.0, -1e-3, std::nan(""), HUGE_VAL}) {
        try {
            toCssLinear(*e, bad);
            FAIL("no throw");
        } catch (const InvalidArgument& x) {
            CHECK(std::string(x.what()).rfind("toCssLinear: tolerance must be", 0) == 0);
        }
    }
}

TEST_CASE("toCssCubicBezier: only for exact cubic-bezier eases") {
    CHECK(toCssCubicBezier(*cubicBezierEase(0.25, 0.1, 0.25, 1.0)) == std::string("cubic-bezier(0.25, 0.1, 0.25, 1)"));
    CHECK(toCssCubicBezier(*cubicBezierEase(0.68, -0.55, 0.27, 1.55)) == std::string("cubic-bezier(0.68, -0.55, 0.27, 1.55)"));
    // Round trip of a number with 17 significant digits.
    const double x = 1.0 / 3.0;
    const auto s = toCssCubicBezier(*cubicBezierEase(x, 0.0, 1.0, 1.0));
    REQUIRE(s);
    std::string letters;
    const auto v = numbersOf(s->substr(std::string("cubic-bezier").size()), letters);
    REQUIRE(v.size() == 4);
    CHECK(v[0] == x);
    CHECK_FALSE(toCssCubicBezier(*easeSine()));
    CHECK_FALSE(toCssCubicBezier(*penner("easeOutElastic")));
    CHECK_FALSE(toCssCubicBezier(*steps(3)));
    // Eases that are exactly a cubic Bezier say so: the linear one is cubic-bezier(0, 0, 1, 1),
    // and whatever is printed must be the ease (checked with a bisection solve written here).
    CHECK(toCssCubicBezier(*penner("linear")) == std::string("cubic-bezier(0, 0, 1, 1)"));
    for (const char* name : {"linear", "easeInQuad", "easeOutCubic"}) {
        const auto e = penner(name);
        const auto text = toCssCubicBezier(*e);
        if (!text) continue;
        std::string letters;
        const auto c = numbersOf(text->substr(std::string("cubic-bezier").size()), letters);
        REQUIRE(c.size() == 4);
        auto bez = [](double p1, double p2, double u) { return 3 * (1 - u) * (1 - u) * u * p1 + 3 * (1 - u) * u * u * p2 + u * u * u; };
        for (int k = 0; k <= 20; ++k) {
            const double t = k / 20.0;
            double lo = 0, hi = 1;
            for (int i = 0; i < 200; ++i) {
                const double m = 0.5 * (lo + hi);
                (bez(c[0], c[2], m) < t ? lo : hi) = m;
            }
            INFO(name << " " << *text << " t " << t);
            CHECK(bez(c[1], c[3], 0.5 * (lo + hi)) == Approx(e->at(t)).margin(1e-12));
        }
    }
}

TEST_CASE("svgPath reproduces the Bezier control points") {
    SECTION("cubic: M + C per segment") {
        const std::vector<dvec2> cp{{0, 0}, {1.5, 2.25}, {3, -1}, {4, 0.125}, {5, 1}, {6.5, 3}, {8, 2}};
        const Curve c = bezier(PointList(cp));
        const std::string p = svgPath(c);
        std::string letters;
        const auto v = numbersOf(p, letters);
        CHECK(letters == "MCC");
        REQUIRE(v.size() == cp.size() * 2);
        for (std::size_t k = 0; k < cp.size(); ++k) {
            CHECK(v[2 * k] == Approx(cp[k].x).margin(1e-12));
            CHECK(v[2 * k + 1] == Approx(cp[k].y).margin(1e-12));
        }
        CHECK(p == "M 0 0 C 1.5 2.25 3 -1 4 0.125 C 5 1 6.5 3 8 2");
    }
    SECTION("Catmull-Rom: its segments' Bezier points, to `digits` significant digits") {
        const Curve c = catmullRom(PointList{dvec2(0, 0), dvec2(1.1, 2.3), dvec2(3.7, 1.9), dvec2(5, -2)});
        for (int digits : {4, 8, 17}) {
            std::string letters;
            const auto v = numbersOf(svgPath(c, digits), letters);
            CHECK(letters == "MCCC");
            REQUIRE(v.size() == 2 + 6 * 3);
            std::vector<dvec3> expect{c.bezierControlPoints(0)[0]};
            for (int s = 0; s < 3; ++s)
                for (int k = 1; k <= 3; ++k) expect.push_back(c.bezierControlPoints(s)[k]);
            for (std::size_t k = 0; k < expect.size(); ++k) {
                const double tol = 0.5 * std::pow(10.0, 1 - digits) * 10.0;  // relative, <= 5 units of the last digit
                CHECK(v[2 * k] == Approx(expect[k].x).margin(tol * std::max(1.0, std::fabs(expect[k].x))));
                CHECK(v[2 * k + 1] == Approx(expect[k].y).margin(tol * std::max(1.0, std::fabs(expect[k].y))));
            }
        }
    }
    SECTION("degree 1 and 2: L and Q") {
        BSplineOptions o1;
        o1.degree = 1;
        const std::vector<dvec2> poly{{0, 0}, {1, 1}, {2, 0}, {3, 2}};
        CHECK(svgPath(bspline(PointList(poly), o1)) == "M 0 0 L 1 1 L 2 0 L 3 2");
        BSplineOptions o2;
        o2.degree = 2;
        const Curve q = bspline(PointList(poly), o2);
        std::string letters;
        const auto v = numbersOf(svgPath(q, 17), letters);
        CHECK(letters == "MQQ");
        REQUIRE(v.size() == 2 + 4 * 2);
        std::size_t i = 2;
        for (int s = 0; s < 2; ++s)
            for (int k = 1; k <= 2; ++k) {
                CHECK(v[i++] == Approx(q.bezierControlPoints(s)[k].x).margin(1e-15));
                CHECK(v[i++] == Approx(q.bezierControlPoints(s)[k].y).margin(1e-15));
            }
    }
    SECTION("bad input") {
        const auto msg = th::message;
        const Curve c3 = bezier(PointList{dvec3(0, 0, 0), dvec3(1, 1, 1), dvec3(2, 0, 1), dvec3(3, 1, 0)});
        CHECK(msg([&] { svgPath(c3); }).rfind("svgPath: curve must be 2D (got dim 3)", 0) == 0);
        const double flat[] = {0, 1, 3, 2};
        const Curve c1 = bezier(PointList(flat, 4, 1));
        CHECK(msg([&] { svgPath(c1); }).rfind("svgPath: curve must be 2D (got dim 1)", 0) == 0);
        BSplineOptions o4;
        o4.degree = 4;
        const Curve q4 = bspline(PointList{dvec2(0, 0), dvec2(1, 1), dvec2(2, 0), dvec2(3, 2), dvec2(4, 0)}, o4);
        CHECK(msg([&] { svgPath(q4); }).rfind("svgPath: curve must have degree 1, 2 or 3", 0) == 0);
        const Curve c2 = bezier(PointList{dvec2(0, 0), dvec2(1, 1), dvec2(2, 0), dvec2(3, 1)});
        CHECK(msg([&] { svgPath(c2, 0); }).rfind("svgPath: digits must lie in [1, 17]", 0) == 0);
        CHECK(msg([&] { svgPath(c2, 18); }).rfind("svgPath: digits must lie in [1, 17]", 0) == 0);
    }
}
