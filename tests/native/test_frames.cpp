// SPDX-License-Identifier: MIT
// Frames along a path: Frenet (EQ 56, Figs. 58-61), center of interest (EQ 57-58) and
// rotation-minimizing frames (double reflection). Expected values come from closed forms
// (the twisted cubic (s, s^2, s^3) reproduced exactly by Hermite segments; Bezier
// derivatives from the control points), from an independent transport (the "rotation
// method": Rodrigues rotation taking one exact tangent to the next, at 100x the steps) and
// from properties (orthonormal, right-handed, no twist about the tangent, closure).
#include "helpers.hpp"

#include "inbetween/frames.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;
using th::has;

namespace {

std::vector<double> linspace(double a, double b, int n) {
    std::vector<double> u;
    for (int i = 0; i < n; ++i) u.push_back(a + (b - a) * i / (n - 1));
    return u;
}

bool finiteVec(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Orthonormal and right-handed (binormal = tangent x normal), nothing NaN.
void checkFrame(const Frame& f, double tol = 1e-12) {
    REQUIRE(finiteVec(f.position));
    REQUIRE(finiteVec(f.tangent));
    REQUIRE(finiteVec(f.normal));
    REQUIRE(finiteVec(f.binormal));
    CHECK(std::fabs(glm::length(f.tangent) - 1.0) <= tol);
    CHECK(std::fabs(glm::length(f.normal) - 1.0) <= tol);
    CHECK(std::fabs(glm::length(f.binormal) - 1.0) <= tol);
    CHECK(std::fabs(glm::dot(f.tangent, f.normal)) <= tol);
    CHECK(std::fabs(glm::dot(f.tangent, f.binormal)) <= tol);
    CHECK(std::fabs(glm::dot(f.normal, f.binormal)) <= tol);
    CHECK_VEC_NEAR(glm::cross(f.tangent, f.normal), f.binormal, tol);
}

double signedAngle(const dvec3& a, const dvec3& b, const dvec3& axis) {
    return std::atan2(glm::dot(axis, glm::cross(a, b)), glm::dot(a, b));
}

dvec3 rotateAbout(const dvec3& r, const dvec3& axis, double phi) {  // Rodrigues
    return r * std::cos(phi) + glm::cross(axis, r) * std::sin(phi) +
           axis * glm::dot(axis, r) * (1.0 - std::cos(phi));
}

// The rotation taking unit t0 to unit t1 about t0 x t1, applied to r.
dvec3 minimalRotate(const dvec3& r, const dvec3& t0, const dvec3& t1) {
    const dvec3 axis = glm::cross(t0, t1);
    const double s = glm::length(axis);
    if (s < 1e-300) return r;
    return rotateAbout(r, axis / s, std::atan2(s, glm::dot(t0, t1)));
}

// Twist about the tangent between consecutive frames: the minimal rotation carries frame i's
// normal to the tangent t_{i+1}; the twist is the angle from there to normal i+1.
double twist(const Frame& a, const Frame& b) {
    return signedAngle(minimalRotate(a.normal, a.tangent, b.tangent), b.normal, b.tangent);
}

// The twisted cubic X(s) = (s, s^2, s^3) on s in [-1, 1], exactly, as two Hermite segments
// (u = s + 1): Hermite with the exact end values and derivatives reproduces any cubic.
Curve twistedCubic() {
    auto p = [](double s) { return dvec3(s, s * s, s * s * s); };
    auto d = [](double s) { return dvec3(1.0, 2.0 * s, 3.0 * s * s); };
    return hermite(std::vector<dvec3>{p(-1), p(0), p(1)}, std::vector<dvec3>{d(-1), d(0), d(1)});
}

FrameOptions rmf() {
    FrameOptions o;
    o.method = FrameMethod::RotationMinimizing;
    return o;
}

}  // namespace

// ---- Frenet -----------------------------------------------------------------------------

TEST_CASE("Frenet frames of the twisted cubic equal its analytic frames", "[frames]") {
    // X' = (1, 2s, 3s^2), X'' = (0, 2, 6s), X' x X'' = 2 (3s^2, -3s, 1) (by hand), so
    // T = X'/|X'|, B = (3s^2, -3s, 1)/|.|, N = B x T. The curve is reproduced to round-off,
    // so the frames agree to round-off (1e-12 allows for |X'| up to ~3.7 and |X''| up to 6).
    const Curve c = twistedCubic();
    const auto us = linspace(0.0, 2.0, 81);
    const FramesResult r = frames(c, us);
    REQUIRE(r.frames.size() == us.size());
    CHECK(r.filled.empty());
    CHECK(r.closingTwist == 0.0);
    for (std::size_t i = 0; i < us.size(); ++i) {
        const double s = us[i] - 1.0;
        const Frame& f = r.frames[i];
        checkFrame(f);
        const dvec3 T = glm::normalize(dvec3(1.0, 2.0 * s, 3.0 * s * s));
        const dvec3 B = glm::normalize(dvec3(3.0 * s * s, -3.0 * s, 1.0));
        CHECK_VEC_NEAR(f.position, dvec3(s, s * s, s * s * s), 1e-12);
        CHECK_VEC_NEAR(f.tangent, T, 1e-12);
        CHECK_VEC_NEAR(f.binormal, B, 1e-12);
        CHECK_VEC_NEAR(f.normal, glm::cross(B, T), 1e-12);
        CHECK(glm::dot(f.normal, dvec3(0.0, 2.0, 6.0 * s)) > 0.0);  // towards the centre of curvature
    }
}

TEST_CASE("Frenet frames are orthonormal and right-handed on 2D and 3D curves", "[frames]") {
    const Curve c3 = catmullRom(th::randomPoints3(7, 11));
    const Curve c2 = naturalCubic(th::randomPoints2(6, 12));
    for (const Curve* c : {&c3, &c2}) {
        const FramesResult r = frames(*c, linspace(c->uMin(), c->uMax(), 200));
        for (const Frame& f : r.frames) checkFrame(f, 1e-12);
        if (c->dim() == 2)  // planar: the binormal is +-z and the normal lies in the plane
            for (const Frame& f : r.frames) {
                CHECK(std::fabs(std::fabs(f.binormal.z) - 1.0) <= 1e-12);
                CHECK(f.position.z == 0.0);
            }
    }
}

TEST_CASE("Frenet: a straight run between curved segments is filled by interpolating the angle (Fig. 60)",
          "[frames]") {
    // Bezier chain: a convex planar arc in z = 0 arriving along +x at (1,0,0), the straight
    // segment (1,0,0)-(2,0,0) with evenly spaced control points (P'' = 0), a 3D arc leaving
    // along +x. Closed forms: the arc's end normal is -y (its P'' there, 6 (B3 - 2 B2 + B1) =
    // (-0.6, -1.2, 0), projected off x); the 3D arc's start normal is the part of P''(0) =
    // 6 (B2 - 2 B1 + B0) = 6 (0.1, -0.2, 0.3) perpendicular to x, i.e. (0, -0.2, 0.3)/|.|.
    const std::vector<dvec3> cp{{0, -0.6, 0}, {0.3, -0.2, 0}, {0.7, 0, 0}, {1, 0, 0}, {4.0 / 3, 0, 0},
                                {5.0 / 3, 0, 0}, {2, 0, 0}, {2.3, 0, 0}, {2.7, -0.2, 0.3}, {3, -0.5, 0.8}};
    const Curve c = bezier(cp);
    const auto us = linspace(0.0, 3.0, 61);  // steps of 0.05; u = 1.0 .. 1.95 lie on the line
    const FramesResult r = frames(c, us);
    for (const Frame& f : r.frames) checkFrame(f);
    REQUIRE(r.filled.size() == 1);
    CHECK(r.filled[0].first == Approx(1.0).margin(1e-12));
    CHECK(r.filled[0].second == Approx(1.95).margin(1e-12));

    const dvec3 nb = glm::normalize(dvec3(0, -0.2, 0.3));
    CHECK_VEC_NEAR(r.frames[40].normal, nb, 1e-12);  // u = 2: the defined neighbour after the run
    // Before the run (u = 0.95) the frame is the planar arc's Frenet frame: normal in z = 0.
    CHECK(std::fabs(r.frames[19].normal.z) <= 1e-12);
    // The arc's normal, transported into the run, is -y (planar transport keeps an in-plane
    // normal in the plane). The angle from -y to nb about x is spread in cumulative chord
    // length from u = 0.95 to u = 2 (chords computed here by de Casteljau).
    const double theta = signedAngle(dvec3(0, -1, 0), nb, dvec3(1, 0, 0));
    CHECK(theta == Approx(-std::atan2(0.3, 0.2)).epsilon(1e-14));
    const std::vector<dvec3> seg0(cp.begin(), cp.begin() + 4);
    const dvec3 p095 = th::deCasteljau(seg0, 0.95);
    const double total = th::dist(p095, dvec3(1, 0, 0)) + 1.0;
    for (int k = 20; k < 40; ++k) {
        const double w = (th::dist(p095, dvec3(1, 0, 0)) + (us[k] - 1.0)) / total;
        const dvec3 expected = rotateAbout(dvec3(0, -1, 0), dvec3(1, 0, 0), theta * w);
        CHECK_VEC_NEAR(r.frames[k].normal, expected, 1e-9);
        CHECK_VEC_NEAR(r.frames[k].tangent, dvec3(1, 0, 0), 1e-12);
    }
    // Smooth, no flip: consecutive normals never more than one spread step (+ the arcs'
    // own turning) apart.
    for (std::size_t i = 1; i < r.frames.size(); ++i)
        CHECK(glm::dot(r.frames[i].normal, r.frames[i - 1].normal) > std::cos(0.2));
}

TEST_CASE("Frenet: an S-curve inflection does not flip the frame (Fig. 61)", "[frames]") {
    // Bezier (0,0) (1,1) (2,-1) (3,0): P''(t) = 6 [(1-t) (0,-3) + t (0,3)] vanishes at t = 1/2,
    // where the curvature vector reverses. The Frenet normal +-z x T would flip by 180 degrees;
    // the frame keeps the sign nearest its predecessor, so the binormal stays the same.
    const Curve c = bezier(std::vector<dvec2>{{0, 0}, {1, 1}, {2, -1}, {3, 0}});
    for (int n : {41, 8}) {  // 41: a sample on the inflection (undefined, filled); 8: none
        const auto us = linspace(0.0, 1.0, n);
        const FramesResult r = frames(c, us);
        if (n == 41) {
            REQUIRE(r.filled.size() == 1);
            CHECK(r.filled[0].first == 0.5);
            CHECK(r.filled[0].second == 0.5);
        } else {
            CHECK(r.filled.empty());
        }
        for (std::size_t i = 0; i < us.size(); ++i) {
            const Frame& f = r.frames[i];
            checkFrame(f);
            CHECK_VEC_NEAR(f.binormal, r.frames[0].binormal, 1e-12);
            if (i > 0) CHECK(glm::dot(f.normal, r.frames[i - 1].normal) > 0.5);
            // Before the inflection the normal points to the centre of curvature, after it
            // away (the documented sign rule).
            const dvec3 d2 = c.derivative(us[i], 2);
            if (us[i] < 0.45) CHECK(glm::dot(f.normal, d2) > 0.0);
            if (us[i] > 0.55) CHECK(glm::dot(f.normal, d2) < 0.0);
        }
    }
}

TEST_CASE("Frenet on a straight line picks the least aligned axis and transports it", "[frames]") {
    const Curve c = bezier(std::vector<dvec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}});
    const auto us = linspace(0.0, 1.0, 11);
    const FramesResult r = frames(c, us);
    REQUIRE(r.filled.size() == 1);
    CHECK(r.filled[0] == std::make_pair(0.0, 1.0));
    // T = (1,1,1)/sqrt 3; every axis ties, x is taken: x - (x.T) T = (2,-1,-1)/3.
    const dvec3 n = glm::normalize(dvec3(2, -1, -1));
    for (const Frame& f : r.frames) {
        checkFrame(f);
        CHECK_VEC_NEAR(f.tangent, glm::normalize(dvec3(1, 1, 1)), 1e-12);
        CHECK_VEC_NEAR(f.normal, n, 1e-12);
    }
}

TEST_CASE("Frenet at a cusp takes the tangent from the first non-zero derivative", "[frames]") {
    // X(s) = (s^2, s^3) on [-1, 1] as two exact Hermite segments; at s = 0 X' = 0, X'' = (2, 0).
    auto p = [](double s) { return dvec3(s * s, s * s * s, 0); };
    auto d = [](double s) { return dvec3(2 * s, 3 * s * s, 0); };
    const Curve c = hermite(std::vector<dvec3>{p(-1), p(0), p(1)}, std::vector<dvec3>{d(-1), d(0), d(1)});
    const auto us = linspace(0.0, 2.0, 21);
    for (FrameMethod m : {FrameMethod::Frenet, FrameMethod::RotationMinimizing}) {
        FrameOptions o;
        o.method = m;
        const FramesResult r = frames(c, us, o);
        for (const Frame& f : r.frames) checkFrame(f);
        CHECK_VEC_NEAR(r.frames[10].tangent, dvec3(1, 0, 0), 1e-12);
    }
    // Frenet: X'' x X''' = (2,0,0) x (0,6,0) = 12 z, so the frame is defined there.
    CHECK(frames(c, {1.0}).filled.empty());
    CHECK(std::fabs(std::fabs(frames(c, {1.0}).frames[0].binormal.z) - 1.0) <= 1e-12);
}

// ---- Rotation-minimizing ----------------------------------------------------------------

TEST_CASE("RMF: no twist about the tangent, converging with the step", "[frames]") {
    // The twisted cubic has torsion (X' x X'').X''' / |X' x X''|^2 = 3 / (1 + 9 s^2 + 9 s^4)
    // != 0: the Frenet frame
    // twists about the tangent at the torsion rate (|omega . t| ~ 1 / unit length), the RMF
    // must not. The measured twist per unit length is the rotation method's O(h^2) local
    // measure plus double reflection's O(h^4): it must shrink ~4x per halving of the step.
    const Curve c = twistedCubic();
    std::vector<double> rate;
    for (int n : {41, 81, 161}) {
        const auto us = linspace(0.0, 2.0, n);
        const FramesResult r = frames(c, us, rmf());
        const FramesResult fr = frames(c, us);
        double worst = 0.0, frenetWorst = 0.0;
        for (int i = 1; i < n; ++i) {
            checkFrame(r.frames[i]);
            const double ds = th::dist(r.frames[i].position, r.frames[i - 1].position);
            worst = std::max(worst, std::fabs(twist(r.frames[i - 1], r.frames[i])) / ds);
            frenetWorst = std::max(frenetWorst, std::fabs(twist(fr.frames[i - 1], fr.frames[i])) / ds);
        }
        CHECK(frenetWorst > 0.5);  // the measure sees a real twist
        rate.push_back(worst);
    }
    INFO("twist rates " << rate[0] << " " << rate[1] << " " << rate[2]);
    CHECK(rate[0] < 1e-2);
    CHECK(rate[1] < rate[0] / 3.0);
    CHECK(rate[2] < rate[1] / 3.0);
}

TEST_CASE("RMF matches a fine-step parallel transport", "[frames]") {
    // Reference: the rotation method (Rodrigues rotation between exact consecutive tangents,
    // global error O(h^2)) with 100x the steps, i.e. h = 2 / 6400: error ~ h^2 ~ 1e-7 (measured
    // 1.3e-7). Double reflection with h = 2 / 64 has global error O(h^4) ~ 1e-7.
    const Curve c = twistedCubic();
    const int n = 65, fine = 100 * (n - 1);
    const auto us = linspace(0.0, 2.0, n);
    FrameOptions o = rmf();
    o.initialNormal = dvec3(0, 1, 1);
    const FramesResult r = frames(c, us, o);
    dvec3 t = glm::normalize(c.derivative(0.0, 1));
    dvec3 nrm = glm::normalize(dvec3(0, 1, 1) - glm::dot(dvec3(0, 1, 1), t) * t);
    CHECK_VEC_NEAR(r.frames[0].normal, nrm, 1e-14);
    double worst = 0.0;
    for (int k = 1; k <= fine; ++k) {
        const dvec3 t1 = glm::normalize(c.derivative(2.0 * k / fine, 1));
        nrm = minimalRotate(nrm, t, t1);
        nrm = glm::normalize(nrm - glm::dot(nrm, t1) * t1);
        t = t1;
        if (k % 100 == 0) worst = std::max(worst, th::dist(nrm, r.frames[k / 100].normal));
    }
    INFO("worst deviation " << worst);
    CHECK(worst < 1e-6);
}

TEST_CASE("RMF default initial normal is the Frenet normal, and repeated u do not twist", "[frames]") {
    const Curve c = twistedCubic();
    const FramesResult r = frames(c, {0.3, 0.3, 0.3, 0.7, 0.7, 1.2}, rmf());
    const FramesResult f = frames(c, {0.3});
    CHECK_VEC_NEAR(r.frames[0].normal, f.frames[0].normal, 1e-14);
    CHECK_VEC_NEAR(r.frames[1].normal, r.frames[0].normal, 1e-14);
    CHECK_VEC_NEAR(r.frames[2].normal, r.frames[0].normal, 1e-14);
    CHECK_VEC_NEAR(r.frames[4].normal, r.frames[3].normal, 1e-14);
    for (const Frame& fr : r.frames) checkFrame(fr);
}

TEST_CASE("RMF closeTwist closes a closed curve and spreads the twist in chord length", "[frames]") {
    const std::vector<dvec3> pts{{2, 0, 0}, {1, 1.5, 0.8}, {-1, 1.2, -0.5}, {-2, 0, 0.4},
                                 {-0.8, -1.6, 1.1}, {1.2, -1.1, -0.7}};
    const Curve c = catmullRom(pts, {0.5, true});
    const auto us = linspace(c.uMin(), c.uMax(), 301);
    const FramesResult open = frames(c, us, rmf());
    FrameOptions o = rmf();
    o.closeTwist = true;
    const FramesResult closed = frames(c, us, o);
    const Frame& a = open.frames.front();
    const Frame& z = open.frames.back();
    CHECK_VEC_NEAR(z.tangent, a.tangent, 1e-9);
    // The open transport's mismatch at the end is the closing twist (a non-planar loop: not 0).
    CHECK(closed.closingTwist == Approx(signedAngle(z.normal, a.normal, z.tangent)).margin(1e-9));
    CHECK(std::fabs(closed.closingTwist) > 1e-2);
    CHECK(open.closingTwist == 0.0);
    CHECK_VEC_NEAR(closed.frames.back().normal, closed.frames.front().normal, 1e-9);
    CHECK_VEC_NEAR(closed.frames.front().normal, a.normal, 1e-14);
    // Each frame is the open one rotated about its tangent by twist * (chord fraction).
    std::vector<double> s{0.0};
    for (std::size_t i = 1; i < us.size(); ++i)
        s.push_back(s.back() + th::dist(open.frames[i].position, open.frames[i - 1].position));
    for (std::size_t i = 0; i < us.size(); ++i) {
        checkFrame(closed.frames[i]);
        const double expect = closed.closingTwist * s[i] / s.back();
        CHECK(signedAngle(open.frames[i].normal, closed.frames[i].normal, open.frames[i].tangent) ==
              Approx(expect).margin(1e-12));
    }
    // A planar loop with the normal out of its plane needs no closing twist.
    const Curve flat = catmullRom(std::vector<dvec2>{{2, 0}, {0, 1.5}, {-2, 0.3}, {-0.5, -1.5}}, {0.5, true});
    FrameOptions p = o;
    p.initialNormal = dvec3(0, 0, 1);
    const FramesResult fl = frames(flat, linspace(0.0, 4.0, 101), p);
    CHECK(std::fabs(fl.closingTwist) <= 1e-12);
    for (const Frame& f : fl.frames) CHECK_VEC_NEAR(f.normal, dvec3(0, 0, 1), 1e-12);
}

TEST_CASE("RMF bank leans a planar road into its turns by bank * signed curvature", "[frames]") {
    // Planar curve, normal +z: the RMF normal stays +z (reflections in vertical planes).
    // Banking rotates it about T by bank * kappa, kappa = (P' x P'').z / |P'|^3 (> 0 turning
    // left), towards the centre: cos(a) z + sin(a) (z x T), a = bank * kappa.
    const Curve c = catmullRom(std::vector<dvec2>{{0, 0}, {3, 1}, {5, -1}, {8, 0}, {9, 3}});
    const auto us = linspace(c.uMin(), c.uMax(), 97);
    FrameOptions o = rmf();
    o.initialNormal = dvec3(0, 0, 1);
    o.bank = 0.7;
    const FramesResult r = frames(c, us, o);
    bool left = false, right = false;
    for (std::size_t i = 0; i < us.size(); ++i) {
        const dvec3 d1 = c.derivative(us[i], 1), d2 = c.derivative(us[i], 2);
        const double kappa = glm::cross(d1, d2).z / std::pow(glm::length(d1), 3);
        const dvec3 t = glm::normalize(d1);
        const double a = o.bank * kappa;
        const dvec3 expected = std::cos(a) * dvec3(0, 0, 1) + std::sin(a) * glm::cross(dvec3(0, 0, 1), t);
        checkFrame(r.frames[i]);
        CHECK_VEC_NEAR(r.frames[i].normal, expected, 1e-12);
        left = left || kappa > 0.05;
        right = right || kappa < -0.05;
    }
    CHECK(left);
    CHECK(right);
}

// ---- Center of interest -----------------------------------------------------------------

TEST_CASE("Center of interest frames look at the centre with up in the view plane (EQ 57)", "[frames]") {
    const Curve c = catmullRom(th::randomPoints3(6, 5));
    FrameOptions o;
    o.method = FrameMethod::CenterOfInterest;
    o.center = dvec3(40, 30, -20);
    o.up = dvec3(0.2, 1, 0.1);
    const auto us = linspace(c.uMin(), c.uMax(), 120);
    const FramesResult r = frames(c, us, o);
    for (std::size_t i = 0; i < us.size(); ++i) {
        const Frame& f = r.frames[i];
        checkFrame(f);
        CHECK_VEC_NEAR(f.position, c.point(us[i]), 1e-14);
        CHECK_VEC_NEAR(f.tangent, glm::normalize(o.center - f.position), 1e-14);
        CHECK(std::fabs(glm::dot(f.binormal, o.up)) <= 1e-13);
        CHECK(glm::dot(f.normal, o.up) > 0.0);  // the camera's up is on up's side
    }
}

TEST_CASE("Center of interest with COI and up paths (EQ 58)", "[frames]") {
    const Curve c = catmullRom(th::randomPoints3(5, 21));
    const Curve coi = bspline(th::randomPoints3(6, 22, 3.0));      // 3 segments: [0, 3]
    const Curve coiWide = bspline(th::randomPoints3(8, 22, 3.0));  // 5 segments: [0, 5]
    std::vector<dvec3> upPts;
    for (int i = 0; i < 5; ++i) upPts.push_back(c.point(i) + dvec3(0.3 * i, 5, -0.2 * i));
    const Curve up = catmullRom(upPts);
    FrameOptions o;
    o.method = FrameMethod::CenterOfInterest;
    o.centerPath = &coiWide;
    o.upPath = &up;
    const auto us = linspace(0.0, 4.0, 81);
    const FramesResult r = frames(c, us, o);
    for (std::size_t i = 0; i < us.size(); ++i) {
        const Frame& f = r.frames[i];
        checkFrame(f);
        const dvec3 view = glm::normalize(coiWide.point(us[i]) - c.point(us[i]));
        const dvec3 u = up.point(us[i]) - c.point(us[i]);
        CHECK_VEC_NEAR(f.tangent, view, 1e-13);
        CHECK(std::fabs(glm::dot(f.binormal, u)) <= 1e-12 * glm::length(u));
        CHECK(glm::dot(f.normal, u) > 0.0);
    }
    o.centerPath = &coi;  // [0, 3] does not hold u = 4
    REQUIRE_THROWS_WITH(frames(c, us, o), has("centerPath") && has("domain"));
}

TEST_CASE("Center of interest: up parallel to the view falls back to the neighbouring binormal", "[frames]") {
    // Line (-1,0,0) -> (1,0,0), centre (0,10,0) straight above x = 0, up = +y: at x = 0 the
    // view is +y, parallel to up.
    const Curve c = bezier(std::vector<dvec3>{{-1, 0, 0}, {-1.0 / 3, 0, 0}, {1.0 / 3, 0, 0}, {1, 0, 0}});
    FrameOptions o;
    o.method = FrameMethod::CenterOfInterest;
    o.center = dvec3(0, 10, 0);
    const FramesResult r = frames(c, {0.4, 0.5, 0.6}, o);
    for (const Frame& f : r.frames) checkFrame(f);
    CHECK_VEC_NEAR(r.frames[1].tangent, dvec3(0, 1, 0), 1e-15);
    // At u = 0.4, T = (0.2, 10, 0)/|.|, so T x y = T.x z: +z; the fallback copies it.
    CHECK_VEC_NEAR(r.frames[0].binormal, dvec3(0, 0, 1), 1e-12);
    CHECK_VEC_NEAR(r.frames[1].binormal, r.frames[0].binormal, 1e-12);
    // Degenerate first frame: it takes the first good frame's binormal.
    const FramesResult s = frames(c, {0.5, 0.6}, o);
    CHECK_VEC_NEAR(s.frames[0].binormal, s.frames[1].binormal, 1e-12);
    // Every frame degenerate: a perpendicular, nothing NaN.
    const FramesResult all = frames(c, {0.5, 0.5}, o);
    for (const Frame& f : all.frames) checkFrame(f);
}

// ---- Degenerate inputs and errors -------------------------------------------------------

TEST_CASE("Frames never NaN on repeated points", "[frames]") {
    // Centripetal Catmull-Rom through a repeated point: segment 1 collapses to a point
    // (every derivative 0 there), so samples in it borrow the previous tangent.
    const Curve c = catmullRom(std::vector<dvec3>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 1, 0}, {3, 0, 1}});
    const auto us = linspace(c.uMin(), c.uMax(), 57);
    for (FrameMethod m : {FrameMethod::Frenet, FrameMethod::RotationMinimizing, FrameMethod::CenterOfInterest}) {
        FrameOptions o;
        o.method = m;
        o.center = dvec3(0, 5, 5);
        o.bank = m == FrameMethod::RotationMinimizing ? 0.5 : 0.0;
        const FramesResult r = frames(c, us, o);
        REQUIRE(r.frames.size() == us.size());
        for (const Frame& f : r.frames) checkFrame(f, 1e-12);
    }
    // Straight-line RMF: constant frame.
    const Curve line = bezier(std::vector<dvec3>{{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, 3}});
    const FramesResult r = frames(line, linspace(0, 1, 9), rmf());
    for (const Frame& f : r.frames) {
        checkFrame(f);
        CHECK_VEC_NEAR(f.normal, r.frames[0].normal, 1e-15);
    }
}

TEST_CASE("frames rejects bad input with messages naming the argument", "[frames][errors]") {
    const Curve c = twistedCubic();
    FrameOptions o = rmf();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS(frames(c, {}), InvalidArgument);
    REQUIRE_THROWS_WITH(frames(c, {}), has("frames: us") && has("empty"));
    REQUIRE_THROWS_WITH(frames(c, {0.5, nan}), has("us[1]") && has("finite"));
    REQUIRE_THROWS_WITH(frames(c, {0.5, 2.5}), has("us[1]") && has("[0, 2]"));
    REQUIRE_THROWS_WITH(frames(c, {0.5, 0.2}, o), has("non-decreasing"));
    REQUIRE_NOTHROW(frames(c, {0.5, 0.2}));  // Frenet: any order
    const double flat[] = {0, 1, 2, 3};
    const Curve c1 = bspline(PointList(flat, 4, 1));
    REQUIRE_THROWS_WITH(frames(c1, {0.0}), has("curve") && has("dim 1"));
    const Curve point = bezier(std::vector<dvec3>{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}, {1, 1, 1}});
    REQUIRE_THROWS_WITH(frames(point, {0.0, 1.0}), has("tangent"));
    REQUIRE_THROWS_WITH(frames(point, {0.0, 1.0}, o), has("tangent"));
    o.initialNormal = -2.0 * dvec3(1, -2, 3);  // parallel to the tangent X'(-1) at u = 0
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.0}, o), has("initialNormal"));
    o.initialNormal = dvec3(nan, 0, 0);
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.0}, o), has("initialNormal") && has("finite"));
    o.initialNormal.reset();
    o.bank = nan;
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.0}, o), has("bank"));
    o.bank = 0.0;
    o.closeTwist = true;
    REQUIRE_THROWS_WITH(frames(c, {0.0, 2.0}, o), has("closeTwist") && has("closed"));
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.0}, o), has("closeTwist") && has("uMax"));
    FrameOptions coi;
    coi.method = FrameMethod::CenterOfInterest;
    coi.center = c.point(1.0);
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.0}, coi), has("center") && has("us[1]"));
    coi.center = dvec3(0, 0, nan);
    REQUIRE_THROWS_WITH(frames(c, {0.0}, coi), has("center") && has("finite"));
    coi.center = dvec3(5, 5, 5);
    coi.up = dvec3(0, 0, 0);
    REQUIRE_THROWS_WITH(frames(c, {0.0}, coi), has("up"));
    const Curve shortUp = bezier(std::vector<dvec3>{{0, 5, 0}, {1, 5, 0}, {2, 5, 0}, {3, 5, 0}});  // [0, 1]
    coi.up = dvec3(0, 1, 0);
    coi.upPath = &shortUp;
    REQUIRE_THROWS_WITH(frames(c, {0.0, 1.5}, coi), has("upPath") && has("us[1]"));
}
