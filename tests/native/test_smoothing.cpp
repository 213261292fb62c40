// SPDX-License-Identifier: MIT
// Smoothing: linear averaging (EQ 59), cubic estimates with parabolic ends (EQ 60-62,
// Figs. 64-68) and convolution with box / tent / Gaussian kernels over the data's step
// function (EQ 63, Figs. 69-72). Expected values come from hand computation (EQ 59 on an
// impulse, Fig. 72's 1/8, 3/4, 1/8, the tent's areas at an edge), closed forms (the
// truncated Gaussian's erf weights, Lagrange weights of the cubic at 1/2), independent
// quadrature of kernel x step function (helpers.hpp referenceIntegral) and properties
// (polynomial reproduction, straight lines, constants, cyclic shift of closed data).
#include "helpers.hpp"

#include "inbetween/smoothing.hpp"

#include <cmath>
#include <limits>
#include <vector>

using namespace inbetween;
using th::dvec2;
using th::dvec3;
using th::has;

namespace {

const SmoothingKernel kKernels[] = {SmoothingKernel::Box, SmoothingKernel::Tent, SmoothingKernel::Gaussian};
const SmoothingEdges kEdges[] = {SmoothingEdges::Clamp, SmoothingEdges::Reflect, SmoothingEdges::Shrink};

std::vector<double> impulse(int n, int at) {
    std::vector<double> v(n, 0.0);
    v[at] = 1.0;
    return v;
}

ConvolutionSmoothing conv(SmoothingKernel k, double width, SmoothingEdges e = SmoothingEdges::Clamp,
                          bool closed = false, std::vector<double> times = {}) {
    ConvolutionSmoothing o;
    o.kernel = k;
    o.width = width;
    o.edges = e;
    o.closed = closed;
    o.times = std::move(times);
    return o;
}

// Reference: the dense weight of every sample in the smoothed value at x, by integrating the
// kernel over each step [e_j, e_{j+1}] with the test's own quadrature (no kernelIntegral).
double refArea(SmoothingKernel k, double s, double a, double b) {
    const double lo = std::max(a, -s), hi = std::min(b, s);
    if (!(hi > lo)) return 0.0;
    return th::referenceIntegral([&](double u) { return kernelValue(k, s, u); }, lo, hi, {0.0}, 2);
}

// Distance of p from the line through a and b.
double offLine(dvec2 p, dvec2 a, dvec2 b) {
    const dvec2 d = glm::normalize(b - a);
    const dvec2 r = p - a;
    return std::fabs(r.x * d.y - r.y * d.x);
}

}  // namespace

TEST_CASE("smoothLinear: EQ 59 on an impulse, iterated; ends kept; closed wraps", "[smoothing]") {
    // (P_{i-1} + 2 P_i + P_{i+1}) / 4 by hand: [0 0 4 0 0] -> [0 1 2 1 0] -> [0 1 1.5 1 0]
    const auto once = smoothLinear(std::vector<double>{0, 0, 4, 0, 0});
    const std::vector<double> e1{0, 1, 2, 1, 0};
    for (int i = 0; i < 5; ++i) CHECK(once[i] == Approx(e1[i]).margin(1e-15));
    LinearSmoothing two;
    two.iterations = 2;
    const auto twice = smoothLinear(std::vector<double>{0, 0, 4, 0, 0}, two);
    const std::vector<double> e2{0, 1, 1.5, 1, 0};
    for (int i = 0; i < 5; ++i) CHECK(twice[i] == Approx(e2[i]).margin(1e-15));
    // open ends stay exactly
    const auto pts = th::randomPoints2(9, 3);
    const auto sm = smoothLinear(pts);
    CHECK(sm.front() == pts.front());
    CHECK(sm.back() == pts.back());
    // closed: the first point averages with the last
    LinearSmoothing closed;
    closed.closed = true;
    const std::vector<dvec3> sq{{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0}};
    const auto c = smoothLinear(sq, closed);
    CHECK_VEC_NEAR(c[0], (sq[3] + 2.0 * sq[0] + sq[1]) / 4.0, 1e-15);
    CHECK_VEC_NEAR(c[3], (sq[2] + 2.0 * sq[3] + sq[0]) / 4.0, 1e-15);
    // iterations: 0 is a copy
    LinearSmoothing none;
    none.iterations = 0;
    CHECK(smoothLinear(pts, none) == pts);
}

TEST_CASE("smoothing keeps a straight line straight (every method, open and closed)", "[smoothing]") {
    // points along a line at irregular positions
    th::Rng r(11);
    const dvec2 a(1, -2), b(4, 5);
    std::vector<dvec2> line;
    double u = 0.0;
    std::vector<double> times;
    for (int i = 0; i < 30; ++i) {
        u += r.uniform(0.2, 1.5);
        line.push_back(a + u * (b - a));
        times.push_back(u);
    }
    auto check = [&](const std::vector<dvec2>& s) {
        REQUIRE(s.size() == line.size());
        for (const auto& p : s) CHECK(offLine(p, a, b) <= 1e-12);
    };
    for (bool closed : {false, true}) {
        LinearSmoothing l;
        l.closed = closed;
        l.iterations = 5;
        check(smoothLinear(line, l));
        CubicSmoothing c;
        c.closed = closed;
        c.iterations = 3;
        check(smoothCubic(line, c));
        for (auto k : kKernels)
            for (auto e : kEdges) {
                check(smoothConvolve(line, conv(k, 2.5, e, closed)));
                check(smoothConvolve(line, conv(k, 1.7, e, closed, times)));
            }
    }
    // open linear and cubic smoothing of an evenly spaced line changes nothing at all
    std::vector<dvec2> even;
    for (int i = 0; i < 12; ++i) even.push_back(a + (0.5 * i) * (b - a));
    const auto sl = smoothLinear(even);
    const auto sc = smoothCubic(even);
    for (int i = 0; i < 12; ++i) {
        CHECK(th::dist(dvec3(sl[i], 0), dvec3(even[i], 0)) <= 1e-12);
        CHECK(th::dist(dvec3(sc[i], 0), dvec3(even[i], 0)) <= 1e-12);
    }
}

TEST_CASE("smoothCubic: the estimate of EQ 60-62 and Fig. 67, from an impulse", "[smoothing]") {
    // Lagrange weights of the cubic through u = 0, 1/4, 3/4, 1 at u = 1/2 are -1/6, 2/3,
    // 2/3, -1/6; the new point is half the data point plus half the estimate.
    const auto s = smoothCubic(impulse(9, 4));
    CHECK(s[4] == Approx(0.5).margin(1e-15));
    CHECK(s[3] == Approx(1.0 / 3.0).margin(1e-15));
    CHECK(s[5] == Approx(1.0 / 3.0).margin(1e-15));
    CHECK(s[2] == Approx(-1.0 / 12.0).margin(1e-15));
    CHECK(s[6] == Approx(-1.0 / 12.0).margin(1e-15));
    CHECK(s[1] == Approx(0.0).margin(1e-15));
    // Fig. 67: estimate of P_1 = P_2 + (P_0 - P_3) / 3, so an impulse at P_0 gives
    // P'_1 = (0 + 1/3) / 2 and one at P_3 gives -1/6.
    CHECK(smoothCubic(impulse(7, 0))[1] == Approx(1.0 / 6.0).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 3))[1] == Approx(-1.0 / 6.0).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 2))[1] == Approx(0.5).margin(1e-15));
    // Parabolic end (Fig. 68a): P_0 from the parabola through P_1, P_2, P_3 at 0 is
    // 3 P_1 - 3 P_2 + P_3, averaged with P_0.
    CHECK(smoothCubic(impulse(7, 0))[0] == Approx(0.5).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 1))[0] == Approx(1.5).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 2))[0] == Approx(-1.5).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 3))[0] == Approx(0.5).margin(1e-15));
    // the other end mirrors
    CHECK(smoothCubic(impulse(7, 6))[5] == Approx(1.0 / 6.0).margin(1e-15));
    CHECK(smoothCubic(impulse(7, 5))[6] == Approx(1.5).margin(1e-15));
    // Fixed ends (Fig. 68b): the end points are kept; P_1 still gets the parabola
    CubicSmoothing fixed;
    fixed.ends = SmoothingEnds::Fixed;
    const auto pts = th::randomPoints3(8, 5);
    const auto f = smoothCubic(pts, fixed);
    CHECK(f.front() == pts.front());
    CHECK(f.back() == pts.back());
    CHECK_VEC_NEAR(f[1], 0.5 * (pts[1] + pts[2] + (pts[0] - pts[3]) / 3.0), 1e-13);
}

TEST_CASE("smoothCubic reproduces cubic data at interior points (uniform and non-uniform)", "[smoothing]") {
    auto cubic = [](double t) { return 0.3 * t * t * t - 2.0 * t * t + t - 4.0; };
    auto quad = [](double t) { return 1.5 * t * t - 3.0 * t + 2.0; };
    th::Rng r(7);
    std::vector<double> times;
    double t = -3.0;
    for (int i = 0; i < 15; ++i) {
        times.push_back(t);
        t += r.uniform(0.3, 1.2);
    }
    for (bool uniform : {true, false}) {
        CubicSmoothing o;
        if (!uniform) o.times = times;
        o.iterations = 3;
        std::vector<double> yc, yq;
        for (int i = 0; i < 15; ++i) {
            const double ti = uniform ? i : times[i];
            yc.push_back(cubic(ti));
            yq.push_back(quad(ti));
        }
        const auto sc = smoothCubic(yc, o);
        // only interior points are reproduced after one pass; after 3 passes the end effects
        // reach 2 points further in
        for (int i = 2 + 4; i < 15 - 2 - 4; ++i) CHECK(sc[i] == Approx(yc[i]).margin(1e-9));
        o.iterations = 1;
        const auto sc1 = smoothCubic(yc, o);
        for (int i = 2; i < 13; ++i) CHECK(sc1[i] == Approx(yc[i]).margin(1e-9));
        CHECK(std::fabs(sc1[1] - yc[1]) > 1e-6);  // the parabolic estimate cannot follow a cubic
        // parabolic ends reproduce a parabola everywhere, ends included
        o.iterations = 2;
        const auto sq = smoothCubic(yq, o);
        for (int i = 0; i < 15; ++i) CHECK(sq[i] == Approx(yq[i]).margin(1e-9));
        // a 2D curve (t, cubic(t)) sampled at the times is reproduced too
        std::vector<dvec2> curve;
        for (int i = 0; i < 15; ++i) curve.emplace_back(uniform ? i : times[i], yc[i]);
        const auto s2 = smoothCubic(curve, o);
        for (int i = 2 + 2; i < 15 - 2 - 2; ++i) CHECK_VEC_NEAR(dvec3(s2[i], 0), dvec3(curve[i], 0), 1e-9);
    }
}

TEST_CASE("closed smoothing has no seam: shifting the data shifts the result", "[smoothing]") {
    const auto pts = th::randomPoints2(11, 21);
    auto rotated = [&](int by) {
        std::vector<dvec2> q;
        for (std::size_t i = 0; i < pts.size(); ++i) q.push_back(pts[(i + by) % pts.size()]);
        return q;
    };
    auto same = [&](const std::vector<dvec2>& a, const std::vector<dvec2>& b, int by) {
        for (std::size_t i = 0; i < a.size(); ++i)
            CHECK(th::dist(dvec3(b[i], 0), dvec3(a[(i + by) % a.size()], 0)) <= 1e-12);
    };
    for (int by : {1, 4, 10}) {
        LinearSmoothing l;
        l.closed = true;
        l.iterations = 3;
        same(smoothLinear(pts, l), smoothLinear(rotated(by), l), by);
        CubicSmoothing c;
        c.closed = true;
        same(smoothCubic(pts, c), smoothCubic(rotated(by), c), by);
        for (auto k : kKernels)
            for (double w : {1.0, 2.5, 30.0})  // 30: the kernel wraps round the loop several times
                same(smoothConvolve(pts, conv(k, w, SmoothingEdges::Clamp, true)),
                     smoothConvolve(rotated(by), conv(k, w, SmoothingEdges::Clamp, true)), by);
    }
    // a regular polygon stays a regular polygon about the same centre
    std::vector<dvec2> ring;
    for (int i = 0; i < 16; ++i) ring.emplace_back(3 + 2 * std::cos(i * M_PI / 8), -1 + 2 * std::sin(i * M_PI / 8));
    CubicSmoothing c;
    c.closed = true;
    const auto sr = smoothConvolve(ring, conv(SmoothingKernel::Gaussian, 4.0, SmoothingEdges::Clamp, true));
    const double r0 = glm::length(sr[0] - dvec2(3, -1));
    CHECK(r0 < 2.0);
    for (const auto& p : sr) CHECK(glm::length(p - dvec2(3, -1)) == Approx(r0).margin(1e-12));
}

TEST_CASE("kernels: normalized, G' = g, constants preserved", "[smoothing]") {
    for (auto k : kKernels)
        for (double s : {0.3, 1.0, 2.5, 17.0}) {
            // the test's own quadrature of g over its support
            const double mass = th::referenceIntegral([&](double u) { return kernelValue(k, s, u); }, -s, s, {0.0}, 2);
            CHECK(mass == Approx(1.0).margin(1e-12));
            CHECK(kernelIntegral(k, s, -s) == 0.0);
            CHECK(kernelIntegral(k, s, s) == 1.0);
            CHECK(kernelIntegral(k, s, 0.0) == Approx(0.5).margin(1e-15));
            CHECK(kernelValue(k, s, 1.01 * s) == 0.0);
            for (double f : {-0.7, -0.2, 0.35, 0.9}) {
                const double u = f * s, h = 1e-5 * s;
                const double d = (kernelIntegral(k, s, u + h) - kernelIntegral(k, s, u - h)) / (2 * h);
                CHECK(d == Approx(kernelValue(k, s, u)).epsilon(1e-6));
            }
        }
    // constants stay constant, whatever the kernel, width, edges, closure or times
    std::vector<dvec3> c(13, dvec3(2.5, -1.25, 7.0));
    const std::vector<double> times{0, 0.5, 2, 2.1, 3, 5, 5.5, 6, 8, 9, 9.2, 11, 12};
    for (auto k : kKernels)
        for (auto e : kEdges)
            for (bool closed : {false, true})
                for (double w : {0.4, 1.0, 3.3, 40.0})
                    for (bool useTimes : {false, true}) {
                        const auto s = smoothConvolve(c, conv(k, w, e, closed, useTimes ? times : std::vector<double>{}));
                        for (const auto& p : s) CHECK_VEC_NEAR(p, c[0], 1e-12);
                    }
}

TEST_CASE("convolution: Fig. 72's tent weights 1/8, 3/4, 1/8; box; Gaussian closed form", "[smoothing]") {
    const auto tent = conv(SmoothingKernel::Tent, 1.0);
    const StepWeights w = convolutionWeights(9, 4, tent);
    REQUIRE(w.indices == std::vector<std::size_t>{3, 4, 5});
    CHECK(w.weights[0] == Approx(1.0 / 8.0).margin(1e-15));
    CHECK(w.weights[1] == Approx(3.0 / 4.0).margin(1e-15));
    CHECK(w.weights[2] == Approx(1.0 / 8.0).margin(1e-15));
    // V = v1/8 + 3 v2/4 + v3/8 on data
    const auto s = smoothConvolve(std::vector<double>{0, 0, 0, 8, 16, 40, 0, 0, 0}, tent);
    CHECK(s[4] == Approx(8.0 / 8 + 3.0 * 16 / 4 + 40.0 / 8).margin(1e-12));
    // box of half-width 1.5 covers three unit steps: 1/3 each; half-width 0.5: the identity
    const StepWeights b = convolutionWeights(9, 4, conv(SmoothingKernel::Box, 1.5));
    REQUIRE(b.weights.size() == 3);
    for (double v : b.weights) CHECK(v == Approx(1.0 / 3.0).margin(1e-15));
    const auto id = smoothConvolve(std::vector<double>{1, 5, -2, 7}, conv(SmoothingKernel::Box, 0.5));
    CHECK(id == std::vector<double>{1, 5, -2, 7});
    // Gaussian, sigma = s/3, truncated at s: the weight of offset k is
    // (erf(3 (k + 1/2) / (s sqrt 2)) - erf(3 (k - 1/2) / (s sqrt 2))) / (2 erf(3 / sqrt 2)),
    // with the arguments clamped to [-3/sqrt 2, 3/sqrt 2]
    for (double sw : {1.0, 2.0, 3.0, 6.5}) {
        const int n = 41, at = 20;
        const StepWeights g = convolutionWeights(n, at, conv(SmoothingKernel::Gaussian, sw));
        const auto sig = smoothConvolve(impulse(n, at), conv(SmoothingKernel::Gaussian, sw));
        double total = 0.0;
        for (int j = 0; j < n; ++j) {
            const double k = j - at;
            auto z = [&](double u) { return 3.0 * std::max(-sw, std::min(sw, u)) / (sw * std::sqrt(2.0)); };
            const double expected = (std::erf(z(k + 0.5)) - std::erf(z(k - 0.5))) / (2.0 * std::erf(3.0 / std::sqrt(2.0)));
            CHECK(sig[j] == Approx(expected).margin(1e-14));  // symmetric: weight of j at i = of i at j
            total += expected;
        }
        CHECK(total == Approx(1.0).margin(1e-14));
        double sum = 0.0;
        for (double v : g.weights) sum += v;
        CHECK(sum == Approx(1.0).margin(1e-14));
    }
}

TEST_CASE("convolution weights against independent quadrature (non-uniform, edges, closed)", "[smoothing]") {
    // the step function: steps between midpoints, half a spacing beyond the ends
    const std::vector<double> times{0, 1, 3, 4, 7, 7.5, 10};
    const std::vector<double> e{-0.5, 0.5, 2, 3.5, 5.5, 7.25, 8.75, 11.25};
    REQUIRE(stepEdges(times.size(), times) == e);
    for (auto k : kKernels)
        for (double s : {0.8, 2.0, 3.7})
            for (std::size_t i = 0; i < times.size(); ++i) {
                // shrink: areas inside the data only, renormalized
                std::vector<double> ref(times.size());
                double total = 0;
                for (std::size_t j = 0; j < times.size(); ++j) {
                    ref[j] = refArea(k, s, e[j] - times[i], e[j + 1] - times[i]);
                    total += ref[j];
                }
                std::vector<double> clamp = ref;
                clamp.front() += refArea(k, s, -1e9, e.front() - times[i]);
                clamp.back() += refArea(k, s, e.back() - times[i], 1e9);
                std::vector<double> reflect = ref;  // mirrored steps: [2A - e_{j+1}, 2A - e_j]
                for (std::size_t j = 0; j < times.size(); ++j) {
                    reflect[j] += refArea(k, s, 2 * e.front() - e[j + 1] - times[i], 2 * e.front() - e[j] - times[i]);
                    reflect[j] += refArea(k, s, 2 * e.back() - e[j + 1] - times[i], 2 * e.back() - e[j] - times[i]);
                }
                auto dense = [&](SmoothingEdges ed) {
                    const StepWeights w = convolutionWeights(times.size(), i, conv(k, s, ed, false, times));
                    std::vector<double> d(times.size(), 0.0);
                    for (std::size_t q = 0; q < w.indices.size(); ++q) d[w.indices[q]] = w.weights[q];
                    return d;
                };
                const auto dc = dense(SmoothingEdges::Clamp), dr = dense(SmoothingEdges::Reflect),
                           ds = dense(SmoothingEdges::Shrink);
                for (std::size_t j = 0; j < times.size(); ++j) {
                    INFO("kernel " << int(k) << " s " << s << " i " << i << " j " << j);
                    CHECK(dc[j] == Approx(clamp[j]).margin(1e-10));
                    CHECK(dr[j] == Approx(reflect[j]).margin(1e-10));
                    CHECK(ds[j] == Approx(ref[j] / total).margin(1e-10));
                }
            }
    // the tent of half-width 2 at the first of unit steps, by hand: areas 0.4375 (own step),
    // 0.25 (next), 0.03125 (next but one), the same beyond the edge
    auto at0 = [](SmoothingEdges ed, bool closed = false) {
        const StepWeights w = convolutionWeights(6, 0, conv(SmoothingKernel::Tent, 2.0, ed, closed));
        std::vector<double> d(6, 0.0);
        for (std::size_t q = 0; q < w.indices.size(); ++q) d[w.indices[q]] = w.weights[q];
        return d;
    };
    const auto c = at0(SmoothingEdges::Clamp), r = at0(SmoothingEdges::Reflect), sh = at0(SmoothingEdges::Shrink),
               cl = at0(SmoothingEdges::Clamp, true);
    CHECK(c[0] == Approx(0.71875).margin(1e-15));
    CHECK(c[1] == Approx(0.25).margin(1e-15));
    CHECK(c[2] == Approx(0.03125).margin(1e-15));
    CHECK(r[0] == Approx(0.6875).margin(1e-15));
    CHECK(r[1] == Approx(0.28125).margin(1e-15));
    CHECK(r[2] == Approx(0.03125).margin(1e-15));
    CHECK(sh[0] == Approx(0.4375 / 0.71875).margin(1e-15));
    CHECK(sh[2] == Approx(0.03125 / 0.71875).margin(1e-15));
    CHECK(cl[0] == Approx(0.4375).margin(1e-15));
    CHECK(cl[5] == Approx(0.25).margin(1e-15));
    CHECK(cl[4] == Approx(0.03125).margin(1e-15));
    // closed with times: the closing step spans the gap to the period
    ConvolutionSmoothing o = conv(SmoothingKernel::Box, 1.0, SmoothingEdges::Clamp, true, {0, 1, 2, 3});
    o.period = 6;  // the gap of 3 is split: steps [-1.5, .5] [.5, 1.5] [1.5, 2.5] [2.5, 4.5]
    const auto ed = stepEdges(4, o.times, true, 6);
    REQUIRE(ed == std::vector<double>{-1.5, 0.5, 1.5, 2.5, 4.5});
    const StepWeights w0 = convolutionWeights(4, 0, o);  // window [-1, 1]: 1.5 of step 0, .5 of step 1
    REQUIRE(w0.indices == std::vector<std::size_t>{0, 1});
    CHECK(w0.weights[0] == Approx(0.75).margin(1e-15));
    CHECK(w0.weights[1] == Approx(0.25).margin(1e-15));
}

TEST_CASE("convolution: the uniform fast path equals the general path", "[smoothing]") {
    th::Rng r(99);
    const int n = 500;
    std::vector<double> flat(2 * n), times(n);
    for (int i = 0; i < n; ++i) {
        flat[2 * i] = r.uniform(-1, 1);
        flat[2 * i + 1] = r.uniform(-1, 1);
        times[i] = i;  // given as times: every sample takes the general path
    }
    std::vector<double> a(2 * n), b(2 * n);
    for (auto k : kKernels)
        for (auto e : kEdges)
            for (double w : {0.7, 3.0, 12.5}) {
                smoothConvolve(flat.data(), n, 2, a.data(), conv(k, w, e));
                smoothConvolve(flat.data(), n, 2, b.data(), conv(k, w, e, false, times));
                for (int q = 0; q < 2 * n; ++q) CHECK(a[q] == Approx(b[q]).margin(1e-13));
            }
}

TEST_CASE("smoothing: bad input throws with messages", "[smoothing]") {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_AS(smoothLinear(std::vector<double>{1, 2}), InvalidArgument);
    REQUIRE_THROWS_WITH(smoothLinear(std::vector<double>{1, 2}), has("smoothLinear: points needs at least 3 points (got 2)"));
    REQUIRE_THROWS_WITH(smoothCubic(std::vector<double>{1, 2, 3, 4}), has("smoothCubic: points needs at least 5 points (got 4)"));
    REQUIRE_THROWS_WITH(smoothConvolve(std::vector<double>{1}), has("smoothConvolve: points needs at least 2 points (got 1)"));
    const std::vector<double> sig{1, 2, 3, 4, 5, 6};
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Box, 0.0)), has("smoothConvolve: width must be a finite number > 0 (got 0)"));
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Tent, -1.0)), has("width") && has("> 0"));
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Tent, nan)), has("width") && has("NaN"));
    REQUIRE_THROWS_WITH(smoothLinear(std::vector<double>{1, nan, 3}), has("points[1]") && has("NaN"));
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Box, 1, SmoothingEdges::Clamp, false, {0, 1, 2})),
                        has("times has 3 entries, expected one per point (6)"));
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Box, 1, SmoothingEdges::Clamp, false, {0, 1, 2, 2, 3, 4})),
                        has("times must be strictly increasing (times[3] = 2 after 2)"));
    CubicSmoothing c;
    c.times = {0, 1, 2, 3, nan, 5};
    REQUIRE_THROWS_WITH(smoothCubic(sig, c), has("times[4] must be finite"));
    c.times = {0, 1, 2, 3, 4, 5};
    c.closed = true;
    c.period = 5;
    REQUIRE_THROWS_WITH(smoothCubic(sig, c), has("period must exceed times[last] - times[0] = 5 (got 5)"));
    c.closed = false;
    c.period = 7;
    REQUIRE_THROWS_WITH(smoothCubic(sig, c), has("period applies to closed data only"));
    c.period = 0;
    c.iterations = -1;
    REQUIRE_THROWS_WITH(smoothCubic(sig, c), has("iterations must be an integer in [0, 100000] (got -1)"));
    std::vector<double> out(8);
    REQUIRE_THROWS_WITH(smoothLinear(sig.data(), 2, 4, out.data()), has("dim must be 1, 2 or 3 (got 4)"));
    REQUIRE_THROWS_WITH(smoothConvolve(sig, conv(SmoothingKernel::Box, 1e9, SmoothingEdges::Reflect)),
                        has("width must be at most 5000 times"));
    REQUIRE_THROWS_WITH(convolutionWeights(6, 6, conv(SmoothingKernel::Box, 1)), has("index must be < count = 6 (got 6)"));
    REQUIRE_THROWS_WITH(kernelValue(SmoothingKernel::Box, 0.0, 0.0), has("kernelValue: width"));
    // a kernel over too many steps for too many samples is refused, not run for minutes
    const std::vector<double> big(200000, 1.0);
    REQUIRE_THROWS_WITH(smoothConvolve(big, conv(SmoothingKernel::Gaussian, 1e5)),
                        has("samples x steps must be at most 10000000000"));
    // a huge width is fine where no copies are needed (clamp / shrink): all weight on the ends
    const auto wide = smoothConvolve(sig, conv(SmoothingKernel::Box, 1e12));
    for (double v : wide) CHECK(v == Approx(3.5).margin(1e-6));
}
