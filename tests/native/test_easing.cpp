// SPDX-License-Identifier: MIT
// Distance-time functions (easing.hpp). Expected values come from closed forms written here
// from the method text (EQ 44, Fig. 41 / EQ 45 corrected, EQ 46-47 / Figs. 44-45), from a
// second cubic-bezier solver (plain bisection on the Bernstein form), from the CSS spec's
// step algorithm transcribed step by step, and from properties (ends, symmetry, continuity,
// monotonicity, derivatives against central differences). The eases through keys have their
// own file (test_easing_keys.cpp).
#include "helpers.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "inbetween/easing.hpp"

using namespace inbetween;
using th::has;

namespace {

const double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double before(double t) { return std::nextafter(t, -1.0); }
double after(double t) { return std::nextafter(t, 2.0); }

std::vector<Ease> sineConstantSet() {
    std::vector<Ease> r;
    for (auto k : std::vector<std::pair<double, double>>{
             {0.2, 0.8}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.5, 0.5}, {0.0, 0.4}, {0.6, 1.0}, {0.1, 0.15}, {0.3, 0.3}})
        r.push_back(easeSineConstant(k.first, k.second));
    return r;
}
const std::vector<std::pair<double, double>> kAccParams{
    {0.2, 0.8}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}, {0.5, 0.5}, {0.0, 0.4}, {0.6, 1.0}, {0.1, 0.15}, {0.3, 0.3}};

struct Bez {
    double x1, y1, x2, y2;
};
// CSS named curves, Newton-hostile (x1 = 1, x2 = 0), vertical tangents (x1 = 0 / x2 = 1),
// overshooting y, and identities.
const std::vector<Bez> kBeziers{
    {0.25, 0.1, 0.25, 1.0}, {0.42, 0.0, 1.0, 1.0}, {0.0, 0.0, 0.58, 1.0}, {0.42, 0.0, 0.58, 1.0},
    {0.0, 0.0, 1.0, 1.0},   {1.0, 0.0, 0.0, 1.0},  {1.0, 0.3, 0.0, 0.7},  {1.0, 1.0, 0.0, 0.0},
    {0.68, -0.55, 0.265, 1.55}, {0.5, 2.0, 0.5, -1.0}, {0.0, 1.0, 1.0, 0.0}, {1.0, -0.5, 1.0, 1.5},
    {0.0, 0.5, 0.0, 0.5},   {1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3}, {0.9, 0.1, 0.05, 0.95}};

// Independent Bernstein evaluation of the CSS curve.
double bernX(const Bez& b, double u) { return 3 * (1 - u) * (1 - u) * u * b.x1 + 3 * (1 - u) * u * u * b.x2 + u * u * u; }
double bernY(const Bez& b, double u) { return 3 * (1 - u) * (1 - u) * u * b.y1 + 3 * (1 - u) * u * u * b.y2 + u * u * u; }
double bernDX(const Bez& b, double u) {
    return 3 * (1 - u) * (1 - u) * b.x1 + 6 * (1 - u) * u * (b.x2 - b.x1) + 3 * u * u * (1 - b.x2);
}
double bernDY(const Bez& b, double u) {
    return 3 * (1 - u) * (1 - u) * b.y1 + 6 * (1 - u) * u * (b.y2 - b.y1) + 3 * u * u * (1 - b.y2);
}
// Smallest u with x(u) >= target, by bisection to 1e-15 (x is non-decreasing).
double bisectX(const Bez& b, double target) {
    double lo = 0, hi = 1;
    while (hi - lo > 1e-15) {
        const double m = 0.5 * (lo + hi);
        if (bernX(b, m) < target) lo = m; else hi = m;
    }
    return hi;
}

// The CSS Easing Functions "step easing function" algorithm, transcribed step by step.
double cssSteps(double input, int steps, StepJump pos, bool beforeFlag = false) {
    double current = std::floor(input * steps);                                    // 1
    if (pos == StepJump::Start || pos == StepJump::Both) current += 1;              // 2
    if (beforeFlag && std::fmod(input * steps, 1.0) == 0.0) current -= 1;           // 3
    if (input >= 0 && current < 0) current = 0;                                     // 4
    int jumps = steps;                                                              // 5
    if (pos == StepJump::None) jumps = steps - 1;
    if (pos == StepJump::Both) jumps = steps + 1;
    if (input <= 1 && current > jumps) current = jumps;                             // 6
    return current / jumps;                                                          // 7
}

// Every family the suite sweeps, with the times where its acceleration (or velocity) has a
// kink, where central differences are not expected to match.
struct Case {
    Ease e;
    std::vector<double> kinks;
};
std::vector<Case> derivativeCases() {
    std::vector<Case> c;
    c.push_back({easeSine(), {}});
    for (auto k : std::vector<std::pair<double, double>>{{0.2, 0.8}, {0.0, 0.4}, {0.6, 1.0}, {0.5, 0.5}})
        c.push_back({easeSineConstant(k.first, k.second), {k.first, k.second}});
    for (auto k : kAccParams) c.push_back({easeConstantAcceleration(k.first, k.second), {k.first, k.second}});
    for (const auto& b : kBeziers)
        if (b.x1 > 0 && b.x2 < 1 && !(b.x1 == 1 && b.x2 == 0))  // x' > 0 on [0, 1]
            c.push_back({cubicBezierEase(b.x1, b.y1, b.x2, b.y2), {}});
    for (const auto& n : pennerNames()) {
        std::vector<double> k;
        if (n.find("InOut") != std::string::npos) k.push_back(0.5);
        if (n.find("Bounce") != std::string::npos)
            for (double b : {1.0 / 2.75, 2.0 / 2.75, 2.5 / 2.75}) {
                if (n == "easeOutBounce") k.push_back(b);
                else if (n == "easeInBounce") k.push_back(1 - b);
                else { k.push_back((1 - b) / 2); k.push_back((1 + b) / 2); }
            }
        c.push_back({penner(n), k});
    }
    c.push_back({distanceTimeFromKeys({{0.1, 0.0}, {0.3, 0.2}, {0.5, 0.25}, {0.8, 0.9}, {0.9, 1.0}}),
                 {0.1, 0.3, 0.5, 0.8, 0.9}});
    c.push_back({distanceTimeFromKeys({{0.0, 0.0}, {0.4, 0.8}, {0.7, 0.5}, {1.0, 1.0}}, {false}), {0.4, 0.7}});
    c.push_back({distanceTimeFromVelocity({{0, 0}, {0.3, 2}, {0.6, 1}, {1, 0}}).ease, {0.3, 0.6}});
    c.push_back({distanceTimeFromVelocity({{0, 0}, {0.25, 2}, {0.5, -1}, {1, 1}},
                                          {VelocityInterpolation::Spline, Normalize::Scale}).ease,
                 {0.25, 0.5}});
    return c;
}

}  // namespace

// ---- ends, symmetry, closed forms ---------------------------------------------------

TEST_CASE("every family starts at 0 and ends at 1", "[easing]") {
    std::vector<Ease> all;
    all.push_back(easeSine());
    for (auto& e : sineConstantSet()) all.push_back(std::move(e));
    for (auto k : kAccParams) all.push_back(easeConstantAcceleration(k.first, k.second));
    for (const auto& b : kBeziers) all.push_back(cubicBezierEase(b.x1, b.y1, b.x2, b.y2));
    for (const auto& n : pennerNames()) all.push_back(penner(n));
    for (int n : {1, 2, 5}) all.push_back(steps(n, StepJump::End));
    for (int n : {2, 5}) all.push_back(steps(n, StepJump::None));
    all.push_back(distanceTimeFromKeys({{0, 0}, {0.5, 0.7}, {1, 1}}));
    all.push_back(distanceTimeFromVelocity({{0, 1}, {0.5, 3}, {1, 0.5}}).ease);
    for (const auto& e : all) {
        INFO(e->name());
        CHECK(std::fabs(e->at(0.0)) <= 1e-12);
        CHECK(std::fabs(e->at(1.0) - 1.0) <= 1e-12);
    }
    CHECK(pennerNames().size() == 31);  // linear + 3 modes x 10 families
}

TEST_CASE("EQ 44: (sin(t pi - pi/2) + 1) / 2, symmetric about (1/2, 1/2)", "[easing]") {
    const auto e = easeSine();
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 200.0;
        INFO("t = " << t);
        CHECK(std::fabs(e->at(t) - (std::sin(t * kPi - kPi / 2) + 1) / 2) <= 1e-15);
        CHECK(std::fabs(e->at(1 - t) - (1 - e->at(t))) <= 1e-15);
        CHECK(std::fabs(e->velocity(t) - kPi / 2 * std::cos(t * kPi - kPi / 2)) <= 1e-14);
        CHECK(std::fabs(e->acceleration(t) + kPi * kPi / 2 * std::sin(t * kPi - kPi / 2)) <= 1e-14);
    }
    CHECK(e->velocity(0.0) == 0.0);
}

TEST_CASE("EQ 45 / Fig. 41 (corrected) piece by piece, continuous at k1 and k2", "[easing]") {
    // Fig. 41 with one value of pi and the ease-in piece k1 (2/pi) (sin((t/k1) pi/2 - pi/2) + 1).
    auto fig41 = [](double t, double k1, double k2) {
        const double f = k1 * 2 / kPi + k2 - k1 + (1.0 - k2) * 2 / kPi;
        double s;
        if (t < k1) s = k1 * (2 / kPi) * (std::sin((t / k1) * kPi / 2 - kPi / 2) + 1);
        else if (t < k2) s = 2 * k1 / kPi + t - k1;
        else s = 2 * k1 / kPi + k2 - k1 + ((1 - k2) * (2 / kPi)) * std::sin(((t - k2) / (1.0 - k2)) * kPi / 2);
        return s / f;
    };
    for (auto k : std::vector<std::pair<double, double>>{{0.2, 0.8}, {0.3, 0.5}, {0.1, 0.9}, {0.45, 0.55}}) {
        const auto e = easeSineConstant(k.first, k.second);
        const double f = k.first * 2 / kPi + k.second - k.first + (1.0 - k.second) * 2 / kPi;
        for (int i = 0; i <= 400; ++i) {
            const double t = i / 400.0;
            INFO(e->name() << " t = " << t);
            CHECK(std::fabs(e->at(t) - fig41(t, k.first, k.second)) <= 1e-14);
        }
        // the constant middle speed is 1/f
        CHECK(std::fabs(e->velocity(0.5 * (k.first + k.second)) - 1.0 / f) <= 1e-14);
    }
    // Degenerate pieces: k1 = k2 = 0 is the sine ease-out sin(t pi/2), k1 = k2 = 1 the ease-in
    // 1 - cos(t pi/2), k1 = 0, k2 = 1 linear.
    for (int i = 0; i <= 50; ++i) {
        const double t = i / 50.0;
        CHECK(std::fabs(easeSineConstant(0, 0)->at(t) - std::sin(t * kPi / 2)) <= 1e-15);
        CHECK(std::fabs(easeSineConstant(1, 1)->at(t) - (1 - std::cos(t * kPi / 2))) <= 1e-15);
        CHECK(std::fabs(easeSineConstant(0, 1)->at(t) - t) <= 1e-15);
    }
    // One-sided limits at the junctions: the pieces meet in s, v and even a (C2).
    for (auto kk : kAccParams) {
        const auto e = easeSineConstant(kk.first, kk.second);
        for (double k : {kk.first, kk.second}) {
            if (k <= 0 || k >= 1) continue;
            INFO(e->name() << " at " << k);
            for (double side : {before(k), after(k)}) {
                CHECK(std::fabs(e->at(side) - e->at(k)) <= 1e-12);
                CHECK(std::fabs(e->velocity(side) - e->velocity(k)) <= 1e-12);
                CHECK(std::fabs(e->acceleration(side) - e->acceleration(k)) <= 1e-12);
            }
        }
    }
}

TEST_CASE("EQ 46-47: v0 = 2 / (t2 - t1 + 1), area 1, Fig. 45 pieces continuous", "[easing]") {
    for (auto k : kAccParams) {
        const double t1 = k.first, t2 = k.second, v0 = 2.0 / (t2 - t1 + 1.0);
        const auto e = easeConstantAcceleration(t1, t2);
        INFO(e->name());
        // the peak speed is v0, reached on [t1, t2]
        CHECK(std::fabs(e->velocity(t1) - v0) <= 1e-14);
        CHECK(std::fabs(e->velocity(t2) - v0) <= 1e-14);
        // EQ 46: area under the trapezoid = 1, from its three pieces and from quadrature of v
        CHECK(std::fabs(0.5 * v0 * t1 + v0 * (t2 - t1) + 0.5 * v0 * (1 - t2) - 1.0) <= 1e-15);
        const double area = th::referenceIntegral([&](double t) { return e->velocity(t); }, 0, 1, {t1, t2}, 2);
        CHECK(std::fabs(area - 1.0) <= 1e-13);
        // Fig. 44 / Fig. 43 at interior points
        for (int i = 1; i < 100; ++i) {
            const double t = i / 100.0;
            double v, a, d;
            if (t < t1) { v = v0 * t / t1; a = v0 / t1; d = v0 * t * t / (2 * t1); }
            else if (t <= t2) { v = v0; a = 0; d = v0 * t1 / 2 + v0 * (t - t1); }
            else {
                v = v0 * (1 - (t - t2) / (1 - t2));
                a = -v0 / (1 - t2);
                d = v0 * t1 / 2 + v0 * (t2 - t1) + (v0 - v0 * ((t - t2) / (1 - t2)) / 2) * (t - t2);
            }
            INFO("t = " << t);
            CHECK(std::fabs(e->at(t) - d) <= 1e-14);
            CHECK(std::fabs(e->velocity(t) - v) <= 1e-14);
            if (t != t1 && t != t2) CHECK(std::fabs(e->acceleration(t) - a) <= 1e-12);
        }
        for (double k2 : {t1, t2}) {
            if (k2 <= 0 || k2 >= 1) continue;
            for (double side : {before(k2), after(k2)}) {
                CHECK(std::fabs(e->at(side) - e->at(k2)) <= 1e-12);
                CHECK(std::fabs(e->velocity(side) - e->velocity(k2)) <= 1e-12);
            }
        }
    }
}

// ---- derivatives against central differences ----------------------------------------

TEST_CASE("velocity = ds/dt and acceleration = dv/dt (central differences)", "[easing]") {
    // Central difference with h = 1e-6: truncation h^2/6 |f'''| plus rounding ~ 1e-16 |f| / h
    // = 1e-10 |f|. The tolerance 1e-6 (1 + |v| + |a|) (velocity) and 1e-5 (1 + |a| + |v|) covers
    // both for these families (the largest third derivatives, Elastic's and Circ's, are
    // ~1e5-1e7, giving < 2e-6 relative). Points within 2e-3 of a kink (piece junctions, where
    // the acceleration jumps) are skipped, as are Circ's infinite-speed neighbourhoods.
    const double h = 1e-6;
    int checked = 0;
    for (const auto& c : derivativeCases()) {
        const auto& e = *c.e;
        const std::string name = e.name();
        for (int i = 0; i < 97; ++i) {
            const double t = 0.01 + 0.98 * (i + 0.37) / 97.0;
            bool skip = false;
            for (double k : c.kinks) skip = skip || std::fabs(t - k) < 2e-3;
            if (name.find("Circ") != std::string::npos) {
                const double sing = name.find("InOut") != std::string::npos ? 0.5
                                    : name.find("easeIn") != std::string::npos ? 1.0 : 0.0;
                skip = skip || std::fabs(t - sing) < 0.02;
            }
            if (skip) continue;
            const double v = e.velocity(t), a = e.acceleration(t);
            const double vfd = (e.at(t + h) - e.at(t - h)) / (2 * h);
            const double afd = (e.velocity(t + h) - e.velocity(t - h)) / (2 * h);
            INFO(name << " t = " << t << " v " << v << " fd " << vfd << " a " << a << " fd " << afd);
            CHECK(std::fabs(v - vfd) <= 1e-6 * (1 + std::fabs(v) + std::fabs(a)));
            CHECK(std::fabs(a - afd) <= 1e-5 * (1 + std::fabs(a) + std::fabs(v)));
            ++checked;
        }
    }
    CHECK(checked > 4000);
}

TEST_CASE("no family gives NaN; clones and names", "[easing]") {
    auto cases = derivativeCases();
    for (const auto& b : kBeziers) cases.push_back({cubicBezierEase(b.x1, b.y1, b.x2, b.y2), {}});
    for (StepJump j : {StepJump::Start, StepJump::End, StepJump::None, StepJump::Both}) cases.push_back({steps(3, j), {}});
    for (const auto& c : cases) {
        const auto copy = c.e->clone();
        INFO(c.e->name());
        CHECK_FALSE(c.e->name().empty());
        CHECK(copy->name() == c.e->name());
        for (int i = 0; i <= 64; ++i) {
            const double t = i / 64.0;
            CHECK_FALSE(std::isnan(c.e->at(t)));
            CHECK_FALSE(std::isnan(c.e->velocity(t)));
            CHECK_FALSE(std::isnan(c.e->acceleration(t)));
            CHECK(copy->at(t) == c.e->at(t));
        }
    }
}

TEST_CASE("Penner equations match their published formulas", "[easing]") {
    // easings.net's definitions, typed in directly; Expo and Elastic are compared after the
    // documented affine normalization (g - g(0)) / (g(1) - g(0)).
    const double c1 = 1.70158, c2 = c1 * 1.525, c3 = c1 + 1, c4 = 2 * kPi / 3, c5 = 2 * kPi / 4.5;
    auto bounceOut = [](double x) {
        const double n1 = 7.5625, d1 = 2.75;
        if (x < 1 / d1) return n1 * x * x;
        if (x < 2 / d1) { x -= 1.5 / d1; return n1 * x * x + 0.75; }
        if (x < 2.5 / d1) { x -= 2.25 / d1; return n1 * x * x + 0.9375; }
        x -= 2.625 / d1;
        return n1 * x * x + 0.984375;
    };
    auto norm = [](auto g) { return [g](double t) { return (g(t) - g(0.0)) / (g(1.0) - g(0.0)); }; };
    std::vector<std::pair<std::string, std::function<double(double)>>> ref{
        {"linear", [](double x) { return x; }},
        {"easeInQuad", [](double x) { return x * x; }},
        {"easeOutQuad", [](double x) { return 1 - (1 - x) * (1 - x); }},
        {"easeInOutQuad", [](double x) { return x < 0.5 ? 2 * x * x : 1 - std::pow(-2 * x + 2, 2) / 2; }},
        {"easeInCubic", [](double x) { return x * x * x; }},
        {"easeOutCubic", [](double x) { return 1 - std::pow(1 - x, 3); }},
        {"easeInOutCubic", [](double x) { return x < 0.5 ? 4 * x * x * x : 1 - std::pow(-2 * x + 2, 3) / 2; }},
        {"easeInQuart", [](double x) { return std::pow(x, 4); }},
        {"easeOutQuart", [](double x) { return 1 - std::pow(1 - x, 4); }},
        {"easeInOutQuart", [](double x) { return x < 0.5 ? 8 * std::pow(x, 4) : 1 - std::pow(-2 * x + 2, 4) / 2; }},
        {"easeInQuint", [](double x) { return std::pow(x, 5); }},
        {"easeOutQuint", [](double x) { return 1 - std::pow(1 - x, 5); }},
        {"easeInOutQuint", [](double x) { return x < 0.5 ? 16 * std::pow(x, 5) : 1 - std::pow(-2 * x + 2, 5) / 2; }},
        {"easeInSine", [](double x) { return 1 - std::cos((x * kPi) / 2); }},
        {"easeOutSine", [](double x) { return std::sin((x * kPi) / 2); }},
        {"easeInOutSine", [](double x) { return -(std::cos(kPi * x) - 1) / 2; }},
        {"easeInExpo", norm([](double x) { return std::pow(2, 10 * x - 10); })},
        {"easeOutExpo", norm([](double x) { return 1 - std::pow(2, -10 * x); })},
        {"easeInOutExpo", norm([](double x) {
             return x < 0.5 ? std::pow(2, 20 * x - 10) / 2 : (2 - std::pow(2, -20 * x + 10)) / 2;
         })},
        {"easeInCirc", [](double x) { return 1 - std::sqrt(1 - std::pow(x, 2)); }},
        {"easeOutCirc", [](double x) { return std::sqrt(1 - std::pow(x - 1, 2)); }},
        {"easeInOutCirc", [](double x) {
             return x < 0.5 ? (1 - std::sqrt(1 - std::pow(2 * x, 2))) / 2 : (std::sqrt(1 - std::pow(-2 * x + 2, 2)) + 1) / 2;
         }},
        {"easeInBack", [=](double x) { return c3 * x * x * x - c1 * x * x; }},
        {"easeOutBack", [=](double x) { return 1 + c3 * std::pow(x - 1, 3) + c1 * std::pow(x - 1, 2); }},
        {"easeInOutBack", [=](double x) {
             return x < 0.5 ? (std::pow(2 * x, 2) * ((c2 + 1) * 2 * x - c2)) / 2
                            : (std::pow(2 * x - 2, 2) * ((c2 + 1) * (x * 2 - 2) + c2) + 2) / 2;
         }},
        {"easeInElastic", norm([=](double x) { return -std::pow(2, 10 * x - 10) * std::sin((x * 10 - 10.75) * c4); })},
        {"easeOutElastic", norm([=](double x) { return std::pow(2, -10 * x) * std::sin((x * 10 - 0.75) * c4) + 1; })},
        {"easeInOutElastic", norm([=](double x) {
             return x < 0.5 ? -(std::pow(2, 20 * x - 10) * std::sin((20 * x - 11.125) * c5)) / 2
                            : (std::pow(2, -20 * x + 10) * std::sin((20 * x - 11.125) * c5)) / 2 + 1;
         })},
        {"easeInBounce", [=](double x) { return 1 - bounceOut(1 - x); }},
        {"easeOutBounce", bounceOut},
        {"easeInOutBounce", [=](double x) { return x < 0.5 ? (1 - bounceOut(1 - 2 * x)) / 2 : (1 + bounceOut(2 * x - 1)) / 2; }},
    };
    REQUIRE(ref.size() == pennerNames().size());
    for (const auto& r : ref) {
        const auto e = penner(r.first);
        CHECK(e->name() == r.first);
        for (int i = 0; i <= 200; ++i) {
            const double t = i / 200.0;
            INFO(r.first << " t = " << t);
            CHECK(std::fabs(e->at(t) - r.second(t)) <= 1e-12);
        }
    }
    // Back overshoots below 0 (easeIn) by the known ~10%; Elastic oscillates past 1 (easeOut).
    CHECK(penner("easeInBack")->at(0.3) < 0);
    CHECK(penner("easeOutElastic")->at(0.2) > 1);
}

TEST_CASE("velocity curves are continuous where the maths says so", "[easing]") {
    // Penner InOut variants meet at t = 1/2 in s and v (C1).
    for (const auto& n : pennerNames()) {
        if (n.find("InOut") == std::string::npos || n.find("Circ") != std::string::npos) continue;
        const auto e = penner(n);
        INFO(n);
        CHECK(std::fabs(e->at(before(0.5)) - e->at(0.5)) <= 1e-12);
        CHECK(std::fabs(e->velocity(before(0.5)) - e->velocity(0.5)) <= 1e-12 * (1 + std::fabs(e->velocity(0.5))));
    }
}

// ---- CSS cubic-bezier() -------------------------------------------------------------

TEST_CASE("cubic-bezier against an independent bisection solver", "[easing]") {
    for (const auto& b : kBeziers) {
        const auto e = cubicBezierEase(b.x1, b.y1, b.x2, b.y2);
        std::vector<double> ts;
        for (int i = 0; i <= 1000; ++i) ts.push_back(i / 1000.0);
        ts.push_back(0.5);
        ts.push_back(1e-9);
        ts.push_back(1 - 1e-9);
        std::vector<double> batch(ts.size());
        e->sample(ts.data(), ts.size(), batch.data());
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const double t = ts[i];
            // x(u) = t fixes u only up to the round-off of x (~4e-16): near a zero of x'
            // (x1 = 1, x2 = 0 at t = 1/2) that is an interval of width ~1e-5. Any u in it is a
            // correct answer; s must lie within y of that interval, +- 1e-7.
            const double ua = bisectX(b, t - 1e-15), ub = bisectX(b, t + 1e-15);
            double lo = std::min({bernY(b, ua), bernY(b, ub), bernY(b, 0.5 * (ua + ub))});
            double hi = std::max({bernY(b, ua), bernY(b, ub), bernY(b, 0.5 * (ua + ub))});
            const double s = e->at(t);
            INFO(e->name() << " t = " << t << " s = " << s << " ref [" << lo << ", " << hi << "]");
            CHECK(s >= lo - 1e-7);
            CHECK(s <= hi + 1e-7);
            CHECK(batch[i] == s);
            const double v = e->velocity(t), a = e->acceleration(t);
            CHECK_FALSE(std::isnan(v));
            CHECK_FALSE(std::isnan(a));
            // velocity y'(u)/x'(u) where x' is well away from 0
            const double u = 0.5 * (ua + ub);
            if (bernDX(b, u) > 1e-3) {
                const double vref = bernDY(b, u) / bernDX(b, u);
                CHECK(std::fabs(v - vref) <= 1e-7 * (1 + std::fabs(vref)));
            }
        }
        CHECK(e->name().find("cubicBezier(") == 0);
    }
}

TEST_CASE("cubic-bezier(1, 0, 0, 1) is exact next to its vertical tangent at t = 1/2", "[easing]") {
    // x(u) - 1/2 = 4 (u - 1/2)^3, so u = 1/2 + cbrt((t - 1/2) / 4) in closed form (t - 1/2 is
    // exact here). The power form pins u only to ~3e-6 near t = 1/2 (y error ~2e-6).
    const Bez b{1.0, 0.0, 0.0, 1.0};
    const auto e = cubicBezierEase(b.x1, b.y1, b.x2, b.y2);
    std::vector<double> ts{0.5};
    for (double d : {std::ldexp(1.0, -53), std::ldexp(1.0, -40), 1e-12, 1e-9, 1e-6, 1e-3, 0.02})
        for (double sgn : {-1.0, 1.0}) ts.push_back(0.5 + sgn * d);
    std::vector<double> batch(ts.size());
    e->sample(ts.data(), ts.size(), batch.data());
    for (std::size_t i = 0; i < ts.size(); ++i) {
        const double t = ts[i];
        const double u = 0.5 + std::cbrt((t - 0.5) / 4.0);
        const double ref = bernY(b, u);
        INFO("t = " << t << " s = " << e->at(t) << " ref " << ref);
        CHECK(std::fabs(e->at(t) - ref) <= 1e-12);
        CHECK(batch[i] == e->at(t));
    }
    // The same family with other y: cubic-bezier(1, 0.3, 0, 0.7).
    const Bez c{1.0, 0.3, 0.0, 0.7};
    const auto f = cubicBezierEase(c.x1, c.y1, c.x2, c.y2);
    for (double t : ts) {
        INFO("t = " << t);
        CHECK(std::fabs(f->at(t) - bernY(c, 0.5 + std::cbrt((t - 0.5) / 4.0))) <= 1e-12);
    }
}

TEST_CASE("cubic-bezier fast path: random t, octave edges and the table's ends against bisection",
          "[easing]") {
    // The batch path tabulates u(t) on octaves of |t - D| about a centre (0, 1 or the
    // inflection): t at and next to octave and sub-interval edges (2^-k (1 + j/16)) about 0, 1/2
    // and 1, at the table's inner end (|t - D| ~ 2^-20) and random t, for every test curve plus
    // near-hostile and asymmetric ones (an inflection with D != 1/2: intervals cut by t = 0 or 1).
    std::vector<Bez> curves = kBeziers;
    for (const Bez& b : std::vector<Bez>{{0.85, 0.0, 0.15, 1.0}, {0.99, 0.2, 0.01, 0.8}, {0.7, 0.0, 0.1, 1.0},
                                         {0.95, -0.3, 0.3, 1.2}, {0.0, 0.2, 0.6, 1.0}, {0.3, 0.0, 1.0, 0.7}})
        curves.push_back(b);
    std::vector<double> ts{0.0, 1.0, 0.5};
    for (int k = 1; k <= 24; ++k)
        for (int j : {0, 1, 8, 15}) {
            const double d = std::ldexp(1.0 + j / 16.0, -k);
            for (double t : {d, 1.0 - d, 0.5 - d, 0.5 + d})
                if (t >= 0.0 && t <= 1.0)
                    for (double e : {std::nextafter(t, 0.0), t, std::nextafter(t, 1.0)}) ts.push_back(e);
        }
    std::uint32_t seed = 12345;
    for (int i = 0; i < 3000; ++i) {
        seed = seed * 1664525u + 1013904223u;
        ts.push_back(seed / 4294967296.0);
    }
    for (const Bez& b : curves) {
        const auto e = cubicBezierEase(b.x1, b.y1, b.x2, b.y2);
        std::vector<double> batch(ts.size()), inPlace = ts;
        e->sample(ts.data(), ts.size(), batch.data());
        e->sample(inPlace.data(), inPlace.size(), inPlace.data());  // ts == out is allowed
        int bad = 0;
        for (std::size_t i = 0; i < ts.size(); ++i) {
            const double t = ts[i];
            // u with x(u) within the round-off of x of t (see the bisection test above)
            const double ua = bisectX(b, t - 1e-15), ub = bisectX(b, t + 1e-15);
            const double ym = bernY(b, 0.5 * (ua + ub));
            const double lo = std::min({bernY(b, ua), bernY(b, ub), ym});
            const double hi = std::max({bernY(b, ua), bernY(b, ub), ym});
            const double s = e->at(t);
            if (!(s >= lo - 1e-12 && s <= hi + 1e-12 && batch[i] == s && inPlace[i] == s)) {
                if (++bad <= 5) {
                    INFO(e->name() << " t = " << t << " s = " << s << " batch " << batch[i] << " ref [" << lo
                                   << ", " << hi << "]");
                    CHECK(false);
                }
            }
        }
        INFO(e->name());
        CHECK(bad == 0);
    }
}

TEST_CASE("sample() checks every block and names the first bad index", "[easing][errors]") {
    const auto e = cubicBezierEase(0.42, 0.0, 0.58, 1.0);
    std::vector<double> ts(3000, 0.25), out(3000);
    ts[2049] = kNaN;
    ts[2500] = 2.0;
    REQUIRE_THROWS_WITH(e->sample(ts.data(), ts.size(), out.data()), has("ts[2049]") && has("NaN"));
    ts[2049] = 1 + 1e-13;  // clamped
    REQUIRE_THROWS_WITH(e->sample(ts.data(), ts.size(), out.data()), has("ts[2500]") && has("got 2"));
    ts[2500] = -1e-13;
    e->sample(ts.data(), ts.size(), out.data());
    CHECK(out[2049] == e->at(1.0));
    CHECK(out[2500] == e->at(0.0));
    CHECK(out[2999] == e->at(0.25));
}

TEST_CASE("cubic-bezier identities, one-sided limits where x' = 0, round trip", "[easing]") {
    // x(u) = y(u) for (0, 0, 1, 1), (1/3, 1/3, 2/3, 2/3) and the Newton-hostile (1, 1, 0, 0):
    // s = t, v = 1, a = 0 everywhere, including where x'(u) = 0 (u = 0, 1 and 1/2), where the
    // library takes the limit of y'/x' (L'Hopital) instead of 0/0.
    for (const Bez& b : std::vector<Bez>{{0, 0, 1, 1}, {1.0 / 3, 1.0 / 3, 2.0 / 3, 2.0 / 3}, {1, 1, 0, 0}}) {
        const auto e = cubicBezierEase(b.x1, b.y1, b.x2, b.y2);
        for (int i = 0; i <= 256; ++i) {
            const double t = i / 256.0;
            INFO(e->name() << " t = " << t);
            CHECK(std::fabs(e->at(t) - t) <= 1e-12);
            CHECK(std::fabs(e->velocity(t) - 1.0) <= 1e-9);
            CHECK(std::fabs(e->acceleration(t)) <= 1e-6);
        }
    }
    // Vertical tangents: x1 = 0 with y1 > 0 gives s ~ sqrt(t) at 0, so v(0) = +Infinity;
    // (1, 0, 0, 1) at t = 1/2: x' = 3 (1 - 2u)^2 = 0, y' = 3/2, v = +Infinity. Never NaN.
    CHECK(cubicBezierEase(0, 1, 1, 0)->velocity(0.0) == std::numeric_limits<double>::infinity());
    CHECK(cubicBezierEase(1, 0, 0, 1)->velocity(0.5) == std::numeric_limits<double>::infinity());
    // x1 = 0, y1 = 0: the limit y''(0)/x''(0) = (y2 - 2 y1)/(x2 - 2 x1) = y2 / x2.
    CHECK(std::fabs(cubicBezierEase(0, 0, 0.5, 0.25)->velocity(0.0) - 0.5) <= 1e-12);
    // Round trip.
    for (const auto& b : kBeziers) {
        const auto e = cubicBezierEase(b.x1, b.y1, b.x2, b.y2);
        const auto cb = e->cubicBezier();
        REQUIRE(cb);
        CHECK((*cb)[0] == b.x1);
        CHECK((*cb)[1] == b.y1);
        CHECK((*cb)[2] == b.x2);
        CHECK((*cb)[3] == b.y2);
        const auto again = cubicBezierEase((*cb)[0], (*cb)[1], (*cb)[2], (*cb)[3]);
        CHECK(again->at(0.3) == e->at(0.3));
        CHECK(again->clone()->at(0.7) == e->at(0.7));
    }
    // Penner functions that are exactly cubic Beziers say so, and their Bezier agrees.
    int exact = 0;
    for (const auto& n : pennerNames()) {
        const auto p = penner(n);
        const auto cb = p->cubicBezier();
        if (!cb) continue;
        ++exact;
        const auto e = cubicBezierEase((*cb)[0], (*cb)[1], (*cb)[2], (*cb)[3]);
        for (int i = 0; i <= 100; ++i) CHECK(std::fabs(e->at(i / 100.0) - p->at(i / 100.0)) <= 1e-12);
    }
    CHECK(exact == 5);
    CHECK_FALSE(easeSine()->cubicBezier());
    CHECK_FALSE(steps(3)->cubicBezier());
}

// ---- CSS steps() --------------------------------------------------------------------

TEST_CASE("steps() follows the CSS step algorithm at and between the boundaries", "[easing]") {
    for (StepJump j : {StepJump::Start, StepJump::End, StepJump::None, StepJump::Both}) {
        for (int n : {1, 2, 3, 5, 10}) {
            if (j == StepJump::None && n < 2) continue;
            const auto e = steps(n, j);
            INFO(e->name());
            std::vector<double> ts{0.0, 1.0};
            for (int k = 0; k <= n; ++k) {
                const double b = static_cast<double>(k) / n;
                for (double t : {b, b - 1e-9, b + 1e-9, b + 0.5 / n})
                    if (t >= 0 && t <= 1) ts.push_back(t);
            }
            for (double t : ts) {
                INFO("t = " << t);
                CHECK(e->at(t) == cssSteps(t, n, j));
                CHECK(e->velocity(t) == 0.0);
                CHECK(e->acceleration(t) == 0.0);
            }
            const auto d = e->discontinuities();
            REQUIRE(d.size() == static_cast<std::size_t>(n - 1));
            for (int k = 1; k < n; ++k) {
                CHECK(d[k - 1] == static_cast<double>(k) / n);
                // s jumps up there (1e-12 before: in doubles floor(t n) may already round up
                // at the double just below k/n, as it does in a browser)
                CHECK(e->at(d[k - 1] - 1e-12) < e->at(d[k - 1]));
            }
        }
    }
    // Spec examples: steps(4, jump-end) at 0.25 is 0.25; jump-start at 0 is 1/4; jump-none
    // reaches 1 at the last quarter; jump-both has n + 1 = 5 levels.
    CHECK(steps(4, StepJump::End)->at(0.25) == 0.25);
    CHECK(steps(4, StepJump::Start)->at(0.0) == 0.25);
    CHECK(steps(4, StepJump::None)->at(0.75) == 1.0);
    CHECK(steps(4, StepJump::Both)->at(0.0) == 0.2);
    CHECK(steps(4)->name() == "steps(4, jump-end)");
}

// ---- t handling and bad input -------------------------------------------------------

TEST_CASE("t is checked: clamped within 1e-12, else thrown", "[easing][errors]") {
    const auto e = penner("easeInOutCubic");
    CHECK(e->at(-1e-13) == e->at(0.0));
    CHECK(e->at(1 + 1e-13) == e->at(1.0));
    CHECK(e->velocity(1 + 1e-13) == e->velocity(1.0));
    REQUIRE_THROWS_AS(e->at(-1e-11), InvalidArgument);
    REQUIRE_THROWS_WITH(e->at(1.5), has("t must"));
    REQUIRE_THROWS_WITH(e->at(kNaN), has("t must") && has("NaN"));
    REQUIRE_THROWS_WITH(e->velocity(2.0), has("velocity"));
    REQUIRE_THROWS_WITH(e->acceleration(-1.0), has("acceleration"));
    const double ts[] = {0.0, 0.5, 1.2};
    double out[3];
    REQUIRE_THROWS_WITH(e->sample(ts, 3, out), has("ts[2]"));
    const double ok[] = {-1e-13, 0.5, 1 + 1e-13};
    e->sample(ok, 3, out);
    CHECK(out[0] == e->at(0.0));
    CHECK(out[2] == e->at(1.0));
}

TEST_CASE("bad easing arguments throw with messages naming the argument", "[easing][errors]") {
    REQUIRE_THROWS_WITH(easeSineConstant(0.7, 0.3), has("easeSineConstant") && has("k1 must be <= k2") && has("0.7"));
    REQUIRE_THROWS_WITH(easeSineConstant(-0.1, 0.3), has("k1"));
    REQUIRE_THROWS_WITH(easeSineConstant(0.1, 1.3), has("k2"));
    REQUIRE_THROWS_WITH(easeSineConstant(kNaN, 0.3), has("k1") && has("NaN"));
    REQUIRE_THROWS_WITH(easeConstantAcceleration(0.6, 0.2), has("easeConstantAcceleration") && has("t1 must be <= t2"));
    REQUIRE_THROWS_WITH(easeConstantAcceleration(-1, 0.2), has("t1"));
    REQUIRE_THROWS_WITH(easeConstantAcceleration(0.1, kNaN), has("t2"));
    REQUIRE_THROWS_WITH(cubicBezierEase(1.2, 0, 0.5, 1), has("cubicBezierEase") && has("x1"));
    REQUIRE_THROWS_WITH(cubicBezierEase(0.2, 0, -0.5, 1), has("x2"));
    REQUIRE_THROWS_WITH(cubicBezierEase(kNaN, 0, 0.5, 1), has("x1"));
    REQUIRE_THROWS_WITH(cubicBezierEase(0.2, kNaN, 0.5, 1), has("y1"));
    REQUIRE_THROWS_WITH(steps(0), has("steps") && has("n must be >= 1"));
    REQUIRE_THROWS_WITH(steps(1, StepJump::None), has("n must be >= 2"));
    REQUIRE_NOTHROW(steps(1, StepJump::Start));
    REQUIRE_THROWS_WITH(penner("easeInOutWobble"), has("penner") && has("name") && has("easeInOutQuad") && has("easeInOutWobble"));
    REQUIRE_THROWS_AS(penner(""), InvalidArgument);

    const char* fk = "distanceTimeFromKeys";
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}}), has(fk) && has("keys needs at least 2"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {kNaN, 1}}), has("keys[1].t") && has("NaN"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {1, kNaN}}), has("keys[1].s"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {0.6, 0.5}, {0.4, 1}}), has("keys[2].t") && has("increasing"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {0.5, 0.5}, {0.5, 1}}), has("keys[2].t"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {1.5, 1}}), has("keys[1].t") && has("[0, 1]"));
    REQUIRE_THROWS_WITH(distanceTimeFromKeys({{0, 0}, {0.5, 0.8}, {1, 0.6}}), has("keys[2].s") && has("monotone"));
    REQUIRE_NOTHROW(distanceTimeFromKeys({{0, 0}, {0.5, 0.8}, {1, 0.6}}, {false}));

    const char* fv = "distanceTimeFromVelocity";
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1}}), has(fv) && has("keys needs at least 2"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0.1, 1}, {1, 1}}), has("keys[0].t must be 0"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1}, {0.9, 1}}), has("keys[1].t") && has("must be 1"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1}, {0.6, 1}, {0.3, 1}, {1, 1}}), has("keys[2].t") && has("increasing"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1}, {0.5, kNaN}, {1, 1}}), has("keys[1].v"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1}, {0.5, -1}, {1, 1}}), has("Scale") && has("distance"));
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1, true}, {0.5, 1}, {1, 1, true}}, {VelocityInterpolation::Linear, Normalize::AdjustEnd}),
                        has("AdjustEnd") && has("keys[2]"));
    // the kept keys already cover more than 1: no positive factor exists
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 3, true}, {0.5, 3, true}, {1, 1}}, {VelocityInterpolation::Linear, Normalize::AdjustEnd}),
                        has("AdjustEnd") && has("positive"));
    // adjusted keys with zero velocity cannot be scaled to anything
    REQUIRE_THROWS_WITH(distanceTimeFromVelocity({{0, 1, true}, {0.5, 0}, {1, 0}}, {VelocityInterpolation::Linear, Normalize::AdjustEnd}),
                        has("AdjustEnd"));
}
