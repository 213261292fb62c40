// SPDX-License-Identifier: MIT
// Motion along a path and impliedDistanceTime. References: closed forms of the eases
// (EQ 44: s = (1 - cos(pi t)) / 2), finite differences of position and velocity (fourth
// order, step and tolerance justified at each use), Curve::curvature for the normal part of
// the acceleration, and a curve whose time parameterization is known in closed form.
#include "helpers.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "inbetween/easing.hpp"
#include "inbetween/fit.hpp"
#include "inbetween/motion.hpp"

using namespace inbetween;
using th::message;
using th::dvec2;
using th::dvec3;

namespace {

// Fourth-order central difference: error h^4 |f^(5)| / 30, plus noise ~ 1.5 eps_f / h.
dvec3 fd(const std::function<dvec3(double)>& f, double t, double h) {
    return (8.0 * (f(t + h) - f(t - h)) - (f(t + 2 * h) - f(t - 2 * h))) / (12.0 * h);
}

Curve bezier2() { return bezier(PointList{dvec2(0, 0), dvec2(3, 4), dvec2(7, -1), dvec2(10, 3)}); }
Curve bezier3() { return bezier(PointList{dvec3(0, 0, 0), dvec3(1, 3, 2), dvec3(5, -2, 1), dvec3(6, 2, -3)}); }

ArcLengthTableOptions tight() {
    ArcLengthTableOptions o;
    o.tolerance = 1e-13;  // s(u) and u(s) to 1e-13 L: position noise well below the FD error
    return o;
}

}  // namespace

TEST_CASE("Motion: the identity ease is constant speed along the path") {
    const Curve c = catmullRom(PointList{dvec2(0, 0), dvec2(2, 3), dvec2(5, 1), dvec2(8, 4), dvec2(9, 0)});
    Ease keys = distanceTimeFromKeys({{0, 0}, {1, 1}});
    Ease lin = penner("linear");
    for (const DistanceTime* e : {keys.get(), lin.get()}) {
        const Motion m(c, *e);
        const double L = m.length();
        CHECK(L == Approx(th::referenceLength(c, c.uMin(), c.uMax())).epsilon(1e-9));
        for (int k = 0; k <= 40; ++k) {
            const double t = k / 40.0;
            INFO(e->name() << " t " << t);
            CHECK(m.distance(t) == Approx(t * L).margin(1e-12 * L));
            CHECK_VEC_NEAR(m.position(t), m.table().pointAtFraction(t), 1e-9 * L);
            CHECK(m.speed(t) == Approx(L).epsilon(1e-9));
            // Along the tangent of the curve at u(t).
            const dvec3 d1 = c.derivative(m.parameter(t), 1);
            CHECK_VEC_NEAR(m.velocity(t), L * d1 / th::norm(d1), 1e-9 * L);
        }
    }
}

TEST_CASE("Motion: velocity and acceleration agree with finite differences (2D and 3D)") {
    Ease sine = easeSine();
    Ease bez = cubicBezierEase(0.42, 0.0, 0.58, 1.0);
    for (const Curve& c : {bezier2(), bezier3()})
        for (const DistanceTime* e : {sine.get(), bez.get()}) {
            const Motion m(c, *e, tight());
            const double L = m.length();
            // h = 1e-3: truncation h^4 |X^(5)| / 30 ~ 1e-12 * O(L pi^5) ~ 1e-9 L; position
            // noise 1e-13 L / h = 1e-10 L. Tolerance 1e-7 L (velocity), 1e-6 L (acceleration,
            // whose scale is L pi^2 / 2 ~ 5 L and whose FD sees the velocity's noise too).
            const double h = 1e-3;
            for (int k = 1; k < 20; ++k) {
                const double t = 0.05 * k;
                INFO(e->name() << " dim " << c.dim() << " t " << t);
                CHECK_VEC_NEAR(m.velocity(t), fd([&](double x) { return m.position(x); }, t, h), 1e-7 * L);
                CHECK_VEC_NEAR(m.acceleration(t), fd([&](double x) { return m.velocity(x); }, t, h), 1e-6 * L);
                // The decomposition: tangential L e'', normal kappa (L e')^2 (Curve::curvature).
                const double u = m.parameter(t);
                const dvec3 d1 = c.derivative(u, 1), T = d1 / th::norm(d1);
                const dvec3 a = m.acceleration(t);
                const double tangential = glm::dot(a, T);
                CHECK(tangential == Approx(L * e->acceleration(t)).margin(1e-9 * L));
                const double v = L * e->velocity(t);
                CHECK(th::norm(a - tangential * T) == Approx(c.curvature(u) * v * v).margin(1e-9 * L));
                CHECK(m.speed(t) == Approx(std::fabs(v)).margin(1e-12 * L));
            }
        }
}

TEST_CASE("Motion: with easeSine the speed profile is L ease'(t) = L pi/2 sin(pi t)") {
    const Motion m(bezier2(), *easeSine());
    const double L = m.length();
    for (int k = 0; k <= 50; ++k) {
        const double t = k / 50.0;
        CHECK(m.speed(t) == Approx(L * M_PI / 2 * std::sin(M_PI * t)).margin(1e-9 * L));
        CHECK(m.distance(t) == Approx(L * (1 - std::cos(M_PI * t)) / 2).margin(1e-12 * L));
        // Halfway in time is halfway along the path (the ease is symmetric).
    }
    CHECK(m.table().distance(m.parameter(0.5)) == Approx(L / 2).margin(1e-9 * L));
    CHECK_VEC_NEAR(m.velocity(0.0), dvec3(0.0), 1e-12);
    CHECK_VEC_NEAR(m.position(1.0), dvec3(10, 3, 0), 1e-9);
}

TEST_CASE("Motion: positions batch equals position, copies own their ease") {
    const Curve c = bezier3();
    Ease e = easeSine();
    Motion m(c, *e);
    e.reset();  // the motion keeps its own copy
    std::vector<double> ts;
    for (int k = 0; k <= 64; ++k) ts.push_back(k / 64.0);
    std::vector<double> out(ts.size() * 3);
    m.positions(ts.data(), ts.size(), out.data());
    for (std::size_t k = 0; k < ts.size(); ++k)
        CHECK_VEC_NEAR(dvec3(out[3 * k], out[3 * k + 1], out[3 * k + 2]), m.position(ts[k]), 1e-12);

    Motion copy(m);
    Motion assigned(bezier2(), *penner("linear"));
    assigned = m;
    {
        Motion gone(m);
    }
    for (double t : {0.1, 0.5, 0.9}) {
        CHECK_VEC_NEAR(copy.position(t), m.position(t), 0.0);
        CHECK_VEC_NEAR(assigned.position(t), m.position(t), 0.0);
    }
    CHECK(&copy.ease() != &m.ease());
    CHECK(copy.ease().name() == m.ease().name());

    // 2D output has 2 numbers per point.
    const Motion m2(bezier2(), *easeSine());
    std::vector<double> o2(ts.size() * 2);
    m2.positions(ts.data(), ts.size(), o2.data());
    for (std::size_t k = 0; k < ts.size(); ++k) {
        const dvec3 p = m2.position(ts[k]);
        CHECK(o2[2 * k] == Approx(p.x).margin(1e-12));
        CHECK(o2[2 * k + 1] == Approx(p.y).margin(1e-12));
    }
}

TEST_CASE("Motion: an overshooting ease stops at the ends of the path") {
    // Straight line of length 10: position = (10 min(max(ease, 0), 1), 0).
    const Curve line = bezier(PointList{dvec2(0, 0), dvec2(10.0 / 3, 0), dvec2(20.0 / 3, 0), dvec2(10, 0)});
    Ease back = penner("easeInOutBack");  // below 0 early, above 1 late
    const Motion m(line, *back);
    CHECK(m.length() == Approx(10.0).epsilon(1e-12));
    bool sawLow = false, sawHigh = false;
    for (int k = 0; k <= 200; ++k) {
        const double t = k / 200.0, s = back->at(t);
        INFO("t " << t << " ease " << s);
        CHECK(m.distance(t) == Approx(10 * s).margin(1e-12));  // signed, unclamped
        CHECK_VEC_NEAR(m.position(t), dvec3(10 * std::min(std::max(s, 0.0), 1.0), 0, 0), 1e-9);
        if (s < -1e-9 || s > 1 + 1e-9) {
            sawLow |= s < 0;
            sawHigh |= s > 1;
            CHECK_VEC_NEAR(m.velocity(t), dvec3(0.0), 0.0);
            CHECK_VEC_NEAR(m.acceleration(t), dvec3(0.0), 0.0);
        } else if (s > 1e-6 && s < 1 - 1e-6) {
            CHECK(m.velocity(t).x == Approx(10 * back->velocity(t)).margin(1e-9));
        }
    }
    CHECK(sawLow);
    CHECK(sawHigh);
}

TEST_CASE("impliedDistanceTime of a curve with a known time parameterization") {
    // P(t) = a + (b - a) t^2 on [0, 1]: a straight line travelled with s(t) = t^2 exactly,
    // s' = 2t, s'' = 2 (at t = 0, where P' = 0, the one-sided limit).
    const dvec3 a(1, 2, 0), b(4, 6, 0);  // length 5
    const Curve c = bezier(PointList{dvec2(a), dvec2(a), dvec2(a + (b - a) / 3.0), dvec2(b)});
    CHECK_VEC_NEAR(c.point(0.5), a + (b - a) * 0.25, 1e-14);
    Ease e = impliedDistanceTime(c);
    for (int k = 0; k <= 40; ++k) {
        const double t = k / 40.0;
        CHECK(e->at(t) == Approx(t * t).margin(1e-10));
        CHECK(e->velocity(t) == Approx(2 * t).margin(1e-12));
        CHECK(e->acceleration(t) == Approx(2.0).margin(1e-12));
    }
    const auto copy = e->clone();
    CHECK(copy->at(0.3) == e->at(0.3));
    CHECK(!e->name().empty());

    // Round trip: moving along the curve with its own implied ease is the curve in time.
    const Motion m(c, *e);
    for (int k = 0; k <= 40; ++k) {
        const double t = k / 40.0;
        CHECK_VEC_NEAR(m.position(t), c.point(t), 1e-8);
        CHECK_VEC_NEAR(m.velocity(t), c.derivative(t, 1), 1e-8);
    }
}

TEST_CASE("impliedDistanceTime round trip for a fitted position-time curve") {
    // A 2D fit over times [2, 5]: t in [0, 1] maps to 2 + 3 t.
    const std::vector<double> times{2.0, 2.4, 3.1, 3.5, 4.2, 5.0};
    const std::vector<dvec2> pos{{0, 0}, {1, 0.5}, {3, 0.8}, {4, 2}, {5, 3.5}, {5.5, 5}};
    const FitResult fit = fitPositionTime(times, PointList(pos));
    Ease e = impliedDistanceTime(fit.curve);
    const Motion m(fit.curve, *e, tight());
    const double L = m.length();
    for (int k = 0; k <= 60; ++k) {
        const double t = k / 60.0, u = 2.0 + 3.0 * t;
        CHECK(e->at(t) * L == Approx(th::referenceLength(fit.curve, 2.0, u)).margin(1e-9 * L));
        CHECK_VEC_NEAR(m.position(t), fit.curve.point(u), 1e-8 * L);
        // d/dt of P(2 + 3t) = 3 P'(u).
        CHECK_VEC_NEAR(m.velocity(t), 3.0 * fit.curve.derivative(u, 1), 1e-8 * L);
    }
    // The implied ease's own derivatives against finite differences of at().
    for (int k = 1; k < 10; ++k) {
        const double t = 0.1 * k, h = 1e-3;
        const double d = (8 * (e->at(t + h) - e->at(t - h)) - (e->at(t + 2 * h) - e->at(t - 2 * h))) / (12 * h);
        CHECK(e->velocity(t) == Approx(d).margin(1e-7));
        const double dd = (8 * (e->velocity(t + h) - e->velocity(t - h)) - (e->velocity(t + 2 * h) - e->velocity(t - 2 * h))) / (12 * h);
        CHECK(e->acceleration(t) == Approx(dd).margin(1e-6));
    }
}

TEST_CASE("Motion and impliedDistanceTime: bad input") {
    const Motion m(bezier2(), *easeSine());
    CHECK_THROWS_AS(m.position(1.5), InvalidArgument);
    CHECK_THROWS_AS(m.velocity(std::nan("")), InvalidArgument);
    CHECK_THROWS_AS(m.positions(nullptr, 3, nullptr), InvalidArgument);
    const double bad[] = {0.5, -2.0};
    double out[4];
    CHECK_THROWS_AS(m.positions(bad, 2, out), InvalidArgument);
    const Curve point = bezier(PointList{dvec2(1, 1), dvec2(1, 1), dvec2(1, 1), dvec2(1, 1)});
    const auto msg = message([&] { impliedDistanceTime(point); });
    CHECK(msg.rfind("impliedDistanceTime: timeCurve must have a length > 0", 0) == 0);
}
