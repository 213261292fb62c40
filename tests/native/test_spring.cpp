// SPDX-License-Identifier: MIT
// Springs (spring.hpp). The closed form is compared with a classical RK4 integration of
// m x'' + c x' + k (x - 1) = 0 with a tiny step (compensated sums, so round-off does not
// pile up), the settling time with a dense scan from far out, the perceptual mapping with the
// envelope equations it solves, and the ease's derivatives with central differences.
#include "helpers.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "inbetween/css.hpp"
#include "inbetween/spring.hpp"

using namespace inbetween;
using Catch::Contains;

namespace {

struct Rk4Result {
    double maxPosError = 0.0, maxVelError = 0.0;
};

// Integrates from 0 to `until` with step h and compares x and x' with the spring at every step.
Rk4Result compareWithRk4(const Spring& s, double until, double h) {
    const double m = s.mass(), k = s.stiffness(), c = s.damping();
    auto acc = [&](double x, double v) { return -(c * v + k * (x - 1.0)) / m; };
    double x = 0.0, v = s.initialVelocity(), cx = 0.0, cv = 0.0;  // Kahan compensations
    auto add = [](double& sum, double& comp, double inc) {
        const double yv = inc - comp, t = sum + yv;
        comp = (t - sum) - yv;
        sum = t;
    };
    Rk4Result r;
    const long n = static_cast<long>(std::ceil(until / h));
    for (long i = 0; i < n; ++i) {
        const double k1x = v, k1v = acc(x, v);
        const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
        const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
        const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
        add(x, cx, h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x));
        add(v, cv, h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v));
        const double t = (i + 1) * h;
        r.maxPosError = std::max(r.maxPosError, std::fabs(s.positionAt(t) - x));
        r.maxVelError = std::max(r.maxVelError, std::fabs(s.velocityAt(t) - v) / std::sqrt(k / m));
    }
    return r;
}

SpringOptions physical(double mass, double stiffness, double damping, double velocity = 0.0) {
    SpringOptions o;
    o.mass = mass;
    o.stiffness = stiffness;
    o.damping = damping;
    o.velocity = velocity;
    return o;
}

}  // namespace

TEST_CASE("spring: closed form against RK4 with a tiny step, every damping regime", "[spring]") {
    struct Case {
        const char* what;
        SpringOptions o;
    };
    const double crit = 2.0 * std::sqrt(100.0 * 1.0);  // exactly 20
    const std::vector<Case> cases{
        {"under-damped, zeta 0.1", physical(1, 100, 2)},
        {"under-damped, zeta 0.5, moving away first", physical(2, 300, 0.5 * 2 * std::sqrt(600.0), -8)},
        {"critical", physical(1, 100, crit)},
        {"critical, launched", physical(1, 100, crit, 25)},
        {"just under critical", physical(1, 100, crit * (1 - 1e-9), 3)},
        {"just over critical", physical(1, 100, crit * (1 + 1e-9), -3)},
        {"over-damped, zeta 3", physical(1, 100, 60, 4)},
        {"over-damped, overshoots from a large velocity", physical(0.5, 50, 30, 40)},
    };
    for (const auto& c : cases) {
        INFO(c.what);
        const Spring s(c.o);
        const Rk4Result r = compareWithRk4(s, std::min(s.duration(), 3.0), 1e-5);
        CHECK(r.maxPosError <= 1e-12);
        CHECK(r.maxVelError <= 1e-12);
    }
}

TEST_CASE("spring: acceleration satisfies the equation of motion and matches differences", "[spring]") {
    for (const auto& o : {physical(1, 170, 26, 2), physical(1, 100, 20), physical(3, 10, 40, -1)}) {
        const Spring s(o);
        for (double t : {0.0, 0.013, 0.2, 0.77, 1.5}) {
            const double x = s.positionAt(t), v = s.velocityAt(t), a = s.accelerationAt(t);
            CHECK(a == Approx(-(o.damping * v + o.stiffness * (x - 1.0)) / o.mass).margin(1e-9));
            const double h = 1e-5, t0 = std::max(t, h);
            CHECK(s.velocityAt(t0) == Approx((s.positionAt(t0 + h) - s.positionAt(t0 - h)) / (2 * h)).margin(1e-6));
        }
        CHECK(s.positionAt(0) == 0.0);
        CHECK(s.velocityAt(0) == Approx(o.velocity).margin(1e-15));
    }
}

TEST_CASE("spring: the settling time is the last exit from the band, not the first entry", "[spring]") {
    const std::vector<SpringOptions> cases{
        physical(1, 100, 2),            // zeta 0.1: enters and leaves the band many times
        physical(1, 400, 8, -30),       // moving away first
        physical(1, 100, 20),           // critical
        physical(1, 100, 20, 80),       // critical, overshoots once
        physical(1, 100, 200),          // strongly over-damped (slow tail)
        physical(0.5, 50, 30, 40),      // over-damped overshoot
        physical(1, 100, 19.9999999),   // near critical from below
    };
    for (const auto& o : cases) {
        const Spring s(o);
        const double T = s.settleTime(), delta = s.restDelta();
        INFO(s.name() << " settles at " << T);
        REQUIRE(std::isfinite(T));
        CHECK(s.duration() == T);
        CHECK(std::fabs(s.positionAt(T) - 1.0) <= delta);
        CHECK(std::fabs(s.positionAt(T * (1 - 1e-9)) - 1.0) > delta);
        // Independent: scan back from far out for the last sample outside the band.
        const double far = 4.0 * T, step = T * 1e-5;
        double lastOut = 0.0;
        for (double t = far; t >= 0.0; t -= step)
            if (std::fabs(s.positionAt(t) - 1.0) > delta) {
                lastOut = t;
                break;
            }
        CHECK(lastOut <= T);
        CHECK(lastOut >= T - 2 * step);
        // Nothing after T leaves the band (dense, out to 4 T).
        bool stays = true;
        for (double t = T; t <= far; t += step) stays = stays && std::fabs(s.positionAt(t) - 1.0) <= delta * (1 + 1e-12);
        CHECK(stays);
    }
    // The bouncy one enters the band long before it settles: a first-crossing rule would stop early.
    const Spring bouncy(physical(1, 100, 2));
    double firstIn = -1.0;
    for (double t = 0.0; t < bouncy.settleTime(); t += 1e-5)
        if (std::fabs(bouncy.positionAt(t) - 1.0) <= bouncy.restDelta()) {
            firstIn = t;
            break;
        }
    CHECK(firstIn > 0.0);
    CHECK(firstIn < 0.5 * bouncy.settleTime());
}

TEST_CASE("spring: the ease runs over duration", "[spring]") {
    const Spring s(physical(1, 180, 12, 0));
    const double T = s.duration();
    CHECK(s.at(0) == 0.0);
    CHECK(s.at(1) == Approx(s.positionAt(T)).margin(0));
    CHECK(std::fabs(s.at(1) - 1.0) <= s.restDelta());
    CHECK(s.dampingRatio() == Approx(12 / (2 * std::sqrt(180.0))));
    double overshoot = 0;
    for (int i = 0; i <= 1000; ++i) overshoot = std::max(overshoot, s.at(i / 1000.0));
    CHECK(overshoot > 1.1);  // zeta 0.45: about 1 + e^{-zeta pi / sqrt(1 - zeta^2)} = 1.205
    for (double t : {0.1, 0.35, 0.8}) {
        CHECK(s.velocity(t) == Approx(T * s.velocityAt(t * T)));
        CHECK(s.acceleration(t) == Approx(T * T * s.accelerationAt(t * T)));
        const double h = 1e-6;
        CHECK(s.velocity(t) == Approx((s.at(t + h) - s.at(t - h)) / (2 * h)).epsilon(1e-6));
    }
    SpringOptions fixed = physical(1, 180, 12);
    fixed.duration = 0.4;  // runs for 0.4 s (stopping before it settles)
    CHECK(Spring(fixed).at(1) == Approx(s.positionAt(0.4)).margin(1e-15));
    Ease e = s.clone();
    CHECK(e->at(0.3) == s.at(0.3));
    CHECK(e->name() == s.name());
}

TEST_CASE("spring: toCssLinear stays within its tolerance", "[spring]") {
    const Spring s(physical(1, 200, 6));
    for (double tol : {1e-2, 1e-3, 1e-4}) {
        const CssLinear css = toCssLinear(s, tol);
        CHECK(css.maxError <= tol);
        double worst = 0;
        for (int i = 0; i <= 20000; ++i) {
            const double t = i / 20000.0;
            std::size_t j = 1;
            while (j + 1 < css.stops.size() && css.stops[j].first < t) ++j;
            const auto [t0, s0] = css.stops[j - 1];
            const auto [t1, s1] = css.stops[j];
            const double lin = t1 > t0 ? s0 + (s1 - s0) * (t - t0) / (t1 - t0) : s1;
            worst = std::max(worst, std::fabs(lin - s.at(t)));
        }
        CHECK(worst <= tol * 1.0001);
    }
}

TEST_CASE("springFromDurationBounce: the envelope equations of motion.dev's mapping", "[spring]") {
    for (double T : {0.01, 0.3, 0.8, 2.5, 10.0}) {
        for (double bounce : {0.05, 0.25, 0.5, 0.95}) {
            const SpringOptions o = springFromDurationBounce(T, bounce);
            const double zeta = 1 - bounce, w0 = std::sqrt(o.stiffness);
            CHECK(o.mass == 1.0);
            CHECK(o.duration == T);
            CHECK(o.damping / (2 * w0) == Approx(zeta).epsilon(1e-14));
            const double envelope = zeta / std::sqrt(1 - zeta * zeta) * std::exp(-zeta * w0 * T);
            CHECK(envelope == Approx(0.001).epsilon(1e-12));
            const Spring s(o);
            CHECK(s.duration() == T);
        }
        const SpringOptions crit = springFromDurationBounce(T, 0);
        const double u = std::sqrt(crit.stiffness) * T;
        CHECK((1 + u) * std::exp(-u) == Approx(0.001).epsilon(1e-12));
        CHECK(crit.damping == Approx(2 * std::sqrt(crit.stiffness)).epsilon(1e-15));
    }
    // motion.dev's defaults (duration 0.8 s, bounce 0.25) by hand: w0 = ln(0.75 / sqrt(0.4375)
    // / 0.001) / (0.75 * 0.8) = 11.7226..., stiffness w0^2 = 137.42..., damping 1.5 w0 = 17.58...
    const SpringOptions d = springFromDurationBounce(0.8, 0.25);
    CHECK(std::sqrt(d.stiffness) == Approx(std::log(0.75 / std::sqrt(0.4375) / 0.001) / 0.6).epsilon(1e-15));
    CHECK(d.stiffness == Approx(137.42).epsilon(1e-4));
}

TEST_CASE("spring: bad options name the argument", "[spring]") {
    auto bad = [](SpringOptions o, const char* what) {
        CHECK_THROWS_WITH(Spring(o), Contains(what));
    };
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = HUGE_VAL;
    bad(physical(0, 100, 10), "mass");
    bad(physical(1, -1, 10), "stiffness");
    bad(physical(1, 100, 0), "damping");
    bad(physical(1, 100, nan), "damping");
    bad(physical(1, 100, 10, inf), "velocity");
    SpringOptions o;
    o.restDelta = 1;
    bad(o, "restDelta");
    o.restDelta = 0;
    bad(o, "restDelta");
    o = SpringOptions{};
    o.duration = -1;
    bad(o, "duration");
    bad(physical(1e-300, 1e300, 10), "double range");
    CHECK_THROWS_WITH(springFromDurationBounce(0.001, 0.2), Contains("duration"));
    CHECK_THROWS_WITH(springFromDurationBounce(1, 0.99), Contains("bounce"));
    CHECK_THROWS_WITH(springFromDurationBounce(1, nan), Contains("bounce"));
    const Spring s(SpringOptions{});
    CHECK_THROWS_WITH(s.positionAt(-1), Contains("time"));
    CHECK_THROWS_WITH(s.at(1.5), Contains("t must"));
    CHECK_THROWS_AS(s.at(nan), InvalidArgument);
}
