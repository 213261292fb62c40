// SPDX-License-Identifier: MIT
// The certified quadrature of core/src/speed_bound.hpp (internal to arclength.cpp), checked
// directly: the rule tables, the panel maps, and above all that the bound certify() returns
// is never below the true error of the rule it picks, on random, near-cusp, cusp and
// quadratic hodographs and panels of every size, against the independent graded reference
// integral of helpers.hpp.
#include "helpers.hpp"

#include "../../core/src/speed_bound.hpp"

#include <cmath>
#include <vector>

using namespace inbetween;
using namespace inbetween::speedbound;
using th::dvec3;

namespace {

// Hodograph power coefficients {W0, W1, W2} of a planar cubic Bezier (z = 0).
std::vector<dvec3> hodograph(const std::vector<dvec3>& B) {
    return {3.0 * (B[1] - B[0]), 6.0 * (B[2] - 2.0 * B[1] + B[0]), 3.0 * (B[3] - 3.0 * B[2] + 3.0 * B[1] - B[0])};
}

double speedAt(const std::vector<dvec3>& W, double t) {
    const dvec3 v = W[0] + t * (W[1] + t * W[2]);
    return std::sqrt(v.x * v.x + v.y * v.y);
}

// The rule of kRules[i] on [a, b], written out here (not the library's SIMD loop).
double applyRule(const Rule& rule, const std::vector<dvec3>& W, double a, double b) {
    const double m = 0.5 * (a + b), r = 0.5 * (b - a);
    double s = 0.0;
    for (int i = 0; i < rule.pairs; ++i)
        s += rule.weight[i] * (speedAt(W, m - r * rule.node[i]) + speedAt(W, m + r * rule.node[i]));
    return s * r;
}

// Reference integral of the speed over [a, b], split where a zero's real part falls inside.
double referenceSpeedIntegral(const std::vector<dvec3>& W, const PlanarSpeed& ps, double a, double b) {
    std::vector<double> cuts;
    for (int k = 0; k < ps.count; ++k)
        if (ps.re[k] > a && ps.re[k] < b) cuts.push_back(ps.re[k]);
    std::sort(cuts.begin(), cuts.end());
    return th::referenceIntegral([&](double t) { return speedAt(W, t); }, a, b, cuts);
}

}  // namespace

TEST_CASE("speed_bound rules: Gauss-Legendre of their order", "[arclength][certified]") {
    for (const Rule& rule : kRules) {
        INFO("order " << rule.order);
        REQUIRE(rule.pairs * 2 == rule.order);
        double sum = 0.0;
        for (int i = 0; i < rule.pairs; ++i) {
            CHECK(rule.node[i] > 0.0);
            CHECK(rule.node[i] < 1.0);
            if (i > 0) CHECK(rule.node[i] > rule.node[i - 1]);
            CHECK(rule.weight[i] > 0.0);
            sum += 2.0 * rule.weight[i];
        }
        CHECK(sum == Approx(2.0).epsilon(1e-15));
        // exact for every even power up to 2n - 2 (odd ones vanish by symmetry)
        for (int k = 2; k <= rule.order * 2 - 2; k += 2) {
            double q = 0.0;
            for (int i = 0; i < rule.pairs; ++i) q += 2.0 * rule.weight[i] * std::pow(rule.node[i], k);
            CHECK(q == Approx(2.0 / (k + 1)).epsilon(2e-14));
        }
    }
    CHECK(kRules[kRule10].order == 10);
    CHECK(kRules[kRule10].weight[0] == Approx(0.2955242247147529).epsilon(1e-15));  // Fig. 36's typo fixed
}

TEST_CASE("speed_bound panels: cutting maps zeta without a root", "[arclength][certified]") {
    th::Rng rng(20261219);
    for (int i = 0; i < 200; ++i) {
        std::vector<dvec3> B(4);
        for (auto& p : B) p = dvec3(rng.uniform(-50, 50), rng.uniform(-50, 50), 0.0);
        const auto W = hodograph(B);
        const PlanarSpeed ps = planarSpeed(W.data(), 2);
        const double a = rng.uniform(0.0, 0.5), b = a + rng.uniform(1e-3, 0.5), f = rng.uniform(0.05, 0.95);
        const Panel whole = panelOf(ps, a, b);
        const double c = a + f * (b - a);
        for (bool right : {false, true}) {
            const Panel part = partOf(ps, whole, f, right), direct = right ? panelOf(ps, c, b) : panelOf(ps, a, c);
            CHECK(part.r == Approx(direct.r).epsilon(1e-12));
            for (int k = 0; k < ps.count; ++k) {
                CHECK(std::fabs(part.x[k] - direct.x[k]) <= 1e-11 * (1.0 + std::fabs(direct.x[k])));
                CHECK(std::fabs(part.y[k] - direct.y[k]) <= 1e-11 * (1.0 + std::fabs(direct.y[k])));
                CHECK(part.slack[k] == Approx(direct.slack[k]).epsilon(1e-12));
            }
        }
    }
}

TEST_CASE("speed_bound: cutOf grades towards a zero at a panel's end", "[arclength][certified]") {
    // the exact cusp (0,0) (1,1) (0,1) (1,0): a real zero of w at t = 1/2
    const auto W = hodograph({{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}});
    const PlanarSpeed ps = planarSpeed(W.data(), 2);
    REQUIRE(ps.count == 2);
    CHECK(cutOf(ps, panelOf(ps, 0.5, 0.9)) == 1.0 / 16.0);   // zero at the left end
    CHECK(cutOf(ps, panelOf(ps, 0.1, 0.5)) == 15.0 / 16.0);  // at the right end
    // a panel far from both zeros is halved
    const auto V = hodograph({{0, 0, 0}, {1, 3, 0}, {2, 3, 0}, {3, 0, 0}});
    const PlanarSpeed far = planarSpeed(V.data(), 2);
    CHECK(cutOf(far, panelOf(far, 0.0, 0.1)) == 0.5);
}

TEST_CASE("speed_bound: certify's bound is never below the rule's true error", "[arclength][certified]") {
    th::Rng rng(977);
    int certified = 0, refused = 0, tried = 0;
    double worst = 0.0;  // largest error / bound seen
    for (int i = 0; i < 400; ++i) {
        std::vector<dvec3> B(4);
        const int kind = i % 4;
        if (kind == 0) {  // random control points
            for (auto& p : B) p = dvec3(rng.uniform(0, 100), rng.uniform(0, 100), 0.0);
        } else if (kind == 1 || kind == 2) {  // near-cusp (kind 1) or exact cusp (kind 2), scaled
            const double delta = kind == 1 ? std::pow(10.0, rng.uniform(-8, -2)) : 0.0, phi = rng.uniform(0, 6.283);
            B = {{0, 0, 0}, {1, 1, 0}, {delta * std::cos(phi), 1 + delta * std::sin(phi), 0}, {1, 0, 0}};
            const double s = rng.uniform(1, 100);
            for (auto& p : B) p *= s;
        } else {  // a quadratic Bezier raised to degree 3: w of degree 1, one zero
            const dvec3 q0(rng.uniform(0, 10), rng.uniform(0, 10), 0), q1(rng.uniform(0, 10), rng.uniform(0, 10), 0),
                q2(rng.uniform(0, 10), rng.uniform(0, 10), 0);
            B = {q0, q0 + 2.0 / 3.0 * (q1 - q0), q2 + 2.0 / 3.0 * (q1 - q2), q2};
        }
        const auto W = hodograph(B);
        const PlanarSpeed ps = planarSpeed(W.data(), 2);
        for (int j = 0; j < 6; ++j) {
            // panels of every size, some ending exactly at a zero's real part (as the cuts
            // at sharp minima make them)
            double a = rng.uniform(0.0, 0.9), b = std::min(1.0, a + std::pow(10.0, rng.uniform(-4, 0)));
            if (j == 5 && ps.count > 0 && ps.re[0] > 0.05 && ps.re[0] < 0.95) {
                a = ps.re[0];
                b = std::min(1.0, a + std::pow(10.0, rng.uniform(-3, -0.5)));
            }
            const double ref = referenceSpeedIntegral(W, ps, a, b);
            const double tol = ref * std::pow(10.0, rng.uniform(-14, -4));
            const Verdict v = certify(ps, panelOf(ps, a, b), tol);
            ++tried;
            if (v.rule < 0) {
                ++refused;
                continue;
            }
            ++certified;
            const double q = applyRule(kRules[v.rule], W, a, b), err = std::fabs(q - ref);
            INFO("kind " << kind << " panel [" << a << ", " << b << "] order " << kRules[v.rule].order << " error "
                         << err << " bound " << v.bound << " tol " << tol << " integral " << ref);
            CHECK(v.bound <= tol);
            // The bound covers the quadrature. Round-off comes on top: a few ulps of the sum, and
            // of |W0| + |W1| + |W2| per evaluation (|w| cancels next to a near-cusp).
            const double roundoff = 64 * std::numeric_limits<double>::epsilon() * (ref + ps.scale * (b - a));
            CHECK(err <= v.bound + roundoff);
            if (v.bound > 0.0 && err > roundoff) worst = std::max(worst, err / v.bound);
        }
    }
    INFO(certified << " certified, " << refused << " refused of " << tried << "; worst error / bound " << worst);
    CHECK(certified > tried / 2);  // the test exercises the bound, not only refusals
    CHECK(worst < 1.0);
}

TEST_CASE("speed_bound: a panel with a real zero inside is refused", "[arclength][certified]") {
    const auto W = hodograph({{0, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, 0}});  // cusp at t = 1/2
    const PlanarSpeed ps = planarSpeed(W.data(), 2);
    // |t - 1/2| inside the panel: no polynomial rule is exact and no ellipse avoids the kink
    CHECK(certify(ps, panelOf(ps, 0.3, 0.7), 1e-3).rule == -1);
    // ending there is fine: the zero is real and outside the open panel
    const Verdict v = certify(ps, panelOf(ps, 0.5, 0.7), 1e-10);
    CHECK(v.rule >= 0);
    // a line at constant speed needs nothing: every rule is exact
    const auto L = hodograph({{0, 0, 0}, {1, 1, 0}, {2, 2, 0}, {3, 3, 0}});
    const PlanarSpeed line = planarSpeed(L.data(), 2);
    CHECK(line.count == 0);
    const Verdict lv = certify(line, panelOf(line, 0.0, 1.0), 1e-300);
    CHECK(lv.rule == 0);
    CHECK(lv.bound == 0.0);
}

TEST_CASE("speed_bound: the zeros of w, including degenerate ones", "[arclength][certified]") {
    auto W = [](dvec3 w0, dvec3 w1, dvec3 w2) { return std::vector<dvec3>{w0, w1, w2}; };
    // w = (1 + i)(t - 0.25)(t - (0.5 + 0.1i)), expanded
    {
        const double ar = 1, ai = 1, z1r = 0.25, z1i = 0, z2r = 0.5, z2i = 0.1;
        const double sr = z1r + z2r, si = z1i + z2i, pr = z1r * z2r - z1i * z2i, pi = z1r * z2i + z1i * z2r;
        const auto w = W(dvec3(ar * pr - ai * pi, ar * pi + ai * pr, 0), dvec3(-(ar * sr - ai * si), -(ar * si + ai * sr), 0),
                         dvec3(ar, ai, 0));
        const PlanarSpeed ps = planarSpeed(w.data(), 2);
        REQUIRE(ps.count == 2);
        const bool first = std::fabs(ps.re[0] - 0.25) < std::fabs(ps.re[1] - 0.25);
        CHECK(ps.re[first ? 0 : 1] == Approx(0.25).margin(1e-15));
        CHECK(ps.im[first ? 0 : 1] == Approx(0.0).margin(1e-15));
        CHECK(ps.re[first ? 1 : 0] == Approx(0.5).margin(1e-15));
        CHECK(ps.im[first ? 1 : 0] == Approx(0.1).margin(1e-15));
        CHECK(ps.lead == Approx(std::sqrt(2.0)));
        for (int k = 0; k < 2; ++k) {
            CHECK(ps.slack[k] > 0.0);
            CHECK(ps.slack[k] < 1e-12);  // well separated: first-order slack, tiny
        }
    }
    // w = W2 t^2: a double zero at 0 (the closed form finds one; both are kept)
    {
        const auto w = W(dvec3(0.0), dvec3(0.0), dvec3(3, 4, 0));
        const PlanarSpeed ps = planarSpeed(w.data(), 2);
        CHECK(ps.count == 2);
        CHECK(ps.lead == Approx(5.0));
        CHECK(ps.re[0] == 0.0);
        CHECK(ps.re[1] == 0.0);
        // |w| = 5 t^2 away from the zero: certified (the double zero's slack is about
        // sqrt(ulp), which keeps it from the exact polynomial treatment at this tolerance)
        const Verdict v = certify(ps, panelOf(ps, 0.25, 1.0), 1e-12);
        REQUIRE(v.rule >= 0);
        CHECK(std::fabs(applyRule(kRules[v.rule], w, 0.25, 1.0) - 5.0 * (1.0 - 0.015625) / 3.0) <= v.bound + 1e-15);
        // and the length of P(t) = (3, 4) t^3 (P' = (9, 12) t^2 = 3 w) is 5, exactly enough
        const Curve c = bezier(std::vector<th::dvec2>{{0, 0}, {0, 0}, {0, 0}, {3, 4}});
        const LengthResult m = arcLength(c, 0, 1);
        CHECK(m.length == Approx(5.0).epsilon(1e-13));
        CHECK(std::fabs(m.length - 5.0) <= m.errorEstimate + 1e-14);
        CHECK(m.panels < 40);
    }
    // degree 1 (a quadratic curve): one zero, lead |W1|
    {
        const auto w = W(dvec3(1, 2, 0), dvec3(-2, 0, 0), dvec3(0.0));
        const PlanarSpeed ps = planarSpeed(w.data(), 1);
        REQUIRE(ps.count == 1);
        CHECK(ps.re[0] == Approx(0.5));
        CHECK(ps.im[0] == Approx(1.0));
        CHECK(ps.lead == Approx(2.0));
    }
}
