// SPDX-License-Identifier: MIT
// Internal to arclength.cpp and arclength_table.cpp: the integrand |dP/dt| of a curve's
// segments, adaptive Gauss-Legendre subdivision (Fig. 36, with its errata fixed) and the
// pieces of [u1, u2] it runs on.
#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "inbetween/arclength.hpp"
#include "inbetween/curves.hpp"
#include "simd.hpp"
#include "small_vec.hpp"
#include "speed_bound.hpp"

namespace inbetween {
namespace quadrature {

using detail::SmallVec;
using glm::dvec3;

// The smallest relative tolerance honoured: 64 ulps (below it the sums' round-off rules).
constexpr double kMinTolerance = 64.0 * std::numeric_limits<double>::epsilon();

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (EQ 40), as symmetric pairs
// (speed_bound.hpp holds them with the other orders).
constexpr const double* kNode = speedbound::kRules[speedbound::kRule10].node;
constexpr const double* kWeight = speedbound::kRules[speedbound::kRule10].weight;

// The integrand |dP/dt| of every segment in its local t (EQ 31-33): the derivative's
// power coefficients, evaluated by Horner. (EQ 34-35 square this into a quartic for a 2D
// cubic; evaluating P' directly is the same number, keeps z and works for any degree.)
// A view over coefficients owned elsewhere (a local vector, or the table's member).
struct Speed {
    const dvec3* coeffs;
    int degree;
    const double* breaks;
    bool planar;  // z is 0: skip it in the hot loop
    // Planar curves of degree <= 3: the zeros of every segment from zerosFirst on, computed
    // once per call (speed_bound.hpp); null otherwise.
    const speedbound::PlanarSpeed* zeros = nullptr;
    int zerosFirst = 0;
    // A curve held in the Bezier basis (high-degree B-splines): P' and the higher
    // derivatives come from the curve (de Casteljau), `coeffs` is not used.
    const Curve* bezier = nullptr;

    double local(int s, double t) const {
        if (bezier) return glm::length(bezier->localDerivative(s, t, 1));
        const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
        if (planar) {
            double x = c[degree].x, y = c[degree].y;
            for (int k = degree - 1; k >= 0; --k) {
                x = x * t + c[k].x;
                y = y * t + c[k].y;
            }
            return std::sqrt(x * x + y * y);
        }
        dvec3 r = c[degree];
        for (int k = degree - 1; k >= 0; --k) r = r * t + c[k];
        return glm::length(r);
    }
    // Distance from local t to the nearest root of the quadratic model of q = |P'|^2 there:
    // where |P'| = sqrt(q) stops being smooth. Next to a near-cusp (q' = 0) it is
    // |P'| / |P''|, the width of the speed's boundary layer; elsewhere it is larger.
    double layer(int s, double t) const {
        const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
        dvec3 v, d, e;  // P', P'' and half the third derivative at t
        if (bezier) {
            v = bezier->localDerivative(s, t, 1);
            d = bezier->localDerivative(s, t, 2);
            e = 0.5 * bezier->localDerivative(s, t, 3);
        } else {
            v = c[degree];
            d = e = dvec3(0.0);
            for (int k = degree - 1; k >= 0; --k) {
                e = e * t + d;
                d = d * t + v;
                v = v * t + c[k];
            }
        }
        // The root distance is scale-free: scale v, d, e by one power of 2 (exact) so that
        // C * A and B * B below cannot overflow for coordinates near the double range.
        const double m = std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z), std::fabs(d.x), std::fabs(d.y),
                                   std::fabs(d.z), std::fabs(e.x), std::fabs(e.y), std::fabs(e.z)});
        if (m > 0.0 && std::isfinite(m) && !(m > 0x1p-200 && m < 0x1p200)) {  // else the same bits
            const int k = -std::ilogb(m);
            v = dvec3(std::ldexp(v.x, k), std::ldexp(v.y, k), std::ldexp(v.z, k));
            d = dvec3(std::ldexp(d.x, k), std::ldexp(d.y, k), std::ldexp(d.z, k));
            e = dvec3(std::ldexp(e.x, k), std::ldexp(e.y, k), std::ldexp(e.z, k));
        }
        const double C = glm::dot(v, v);  // q(t + x) ~ C + B x + A x^2
        const double B = 2.0 * glm::dot(v, d);
        const double A = glm::dot(d, d) + 2.0 * glm::dot(v, e);
        const double inf = std::numeric_limits<double>::infinity();
        if (C == 0.0) return 0.0;
        if (A == 0.0) return B != 0.0 ? std::fabs(C / B) : inf;
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return std::sqrt(C / A);  // modulus of the complex pair
        const double r = std::sqrt(disc), q = -0.5 * (B + (B >= 0.0 ? r : -r));
        const double x1 = q / A, x2 = q != 0.0 ? C / q : inf;
        return std::min(std::fabs(x1), std::fabs(x2));
    }
    // |dP/du| at local t of segment s.
    double perU(int s, double t) const { return local(s, t) / (breaks[s + 1] - breaks[s]); }
    // Integral of |dP/dt| over local [a, b] of segment s by the Gauss rule with `Pairs`
    // symmetric node pairs (EQ 41-43 for the 10-point rule). The planar case evaluates the
    // pairs mid -+ dx two at a time (SIMD lanes: WASM simd128, x86-64 SSE2), Horner on both
    // and one two-lane square root.
    template <int Pairs>
    double rule(int s, double a, double b, const double* node, const double* weight) const {
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        double sum = 0.0;
#ifdef INBETWEEN_LANE2
        if (planar && !bezier) {
            const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
            simd::Lane2 acc = {0.0, 0.0};
            if (degree == 2) {  // cubic curves, the common case: Horner unrolled
                for (int i = 0; i < Pairs; ++i) {
                    const double dx = half * node[i];
                    const simd::Lane2 t = {mid - dx, mid + dx};
                    const simd::Lane2 x = (c[2].x * t + c[1].x) * t + c[0].x, y = (c[2].y * t + c[1].y) * t + c[0].y;
                    acc += weight[i] * simd::sqrt(x * x + y * y);
                }
                return (acc[0] + acc[1]) * half;
            }
            for (int i = 0; i < Pairs; ++i) {
                const double dx = half * node[i];
                const simd::Lane2 t = {mid - dx, mid + dx};
                simd::Lane2 x = {c[degree].x, c[degree].x}, y = {c[degree].y, c[degree].y};
                for (int k = degree - 1; k >= 0; --k) {
                    x = x * t + c[k].x;
                    y = y * t + c[k].y;
                }
                acc += weight[i] * simd::sqrt(x * x + y * y);
            }
            return (acc[0] + acc[1]) * half;
        }
#endif
        for (int i = 0; i < Pairs; ++i) {
            const double dx = half * node[i];
            sum += weight[i] * (local(s, mid + dx) + local(s, mid - dx));
        }
        return sum * half;
    }
    double gauss(int s, double a, double b) const { return rule<5>(s, a, b, kNode, kWeight); }
    double gauss(int s, double a, double b, const speedbound::Rule& r) const {
        switch (r.pairs) {
            case 2: return rule<2>(s, a, b, r.node, r.weight);
            case 3: return rule<3>(s, a, b, r.node, r.weight);
            case 4: return rule<4>(s, a, b, r.node, r.weight);
            case 5: return rule<5>(s, a, b, r.node, r.weight);
            case 6: return rule<6>(s, a, b, r.node, r.weight);
            case 7: return rule<7>(s, a, b, r.node, r.weight);
            case 8: return rule<8>(s, a, b, r.node, r.weight);
            case 10: return rule<10>(s, a, b, r.node, r.weight);
            case 12: return rule<12>(s, a, b, r.node, r.weight);
            case 14: return rule<14>(s, a, b, r.node, r.weight);
            case 16: return rule<16>(s, a, b, r.node, r.weight);
            case 20: return rule<20>(s, a, b, r.node, r.weight);
            case 24: return rule<24>(s, a, b, r.node, r.weight);
            default: return rule<32>(s, a, b, r.node, r.weight);
        }
    }
};

// Power coefficients of dP/dt for every segment (degree - 1 each, at least one), into out
// (a std::vector or a SmallVec).
template <class Out>
void derivativeCoefficients(const Curve& c, int& degree, Out& out) {
    degree = std::max(c.degree() - 1, 0);
    const int n = c.degree() + 1;  // coefficients per segment of P
    const dvec3* a = c.coefficients().data();
    out.resize(static_cast<std::size_t>(c.segments()) * (degree + 1));
    if (c.basis() == Curve::Basis::Bezier) {  // Speed evaluates such a curve itself
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = dvec3(0.0);
        return;
    }
    for (int s = 0; s < c.segments(); ++s)
        for (int k = 0; k <= degree; ++k)
            out[static_cast<std::size_t>(s) * (degree + 1) + k] =
                k + 1 < n ? double(k + 1) * a[static_cast<std::size_t>(s) * n + k + 1] : dvec3(0.0);
}

// Adaptive subdivision (Fig. 36, with its errata fixed): a panel is accepted when its
// 10-point rule agrees with the sum over its halves, but never before `minDepth` splits
// (Fig. 35c: a coarse panel can agree with its halves by chance), never below round-off,
// and never while it is wider than four times the speed's boundary layer at either end. That
// layer (Speed::layer; |P'| / |P''| next to a near-cusp) is the distance to the complex
// singularity of |P'(t)|; a wider panel is outside the regime where whole-vs-halves estimates the
// error (it can report 4e-12 for an actual relative error of 4e-11). Layers under 1e-6 of the panel
// are true cusps in effect: there |P'| is |P''| |t - c| to round-off, which the rule
// integrates exactly. `accept(s, a, mid, b, left, right)` sees the accepted panels in order.
struct Adaptive {
    const Speed& speed;
    int minDepth, maxDepth;
    double errorSum = 0.0;
    int panels = 0;
    long budget = 1L << 22;  // evaluation budget: a pathological curve still terminates

    bool resolved(double width, double layer) const { return layer < 1e-6 * width || width <= 4.0 * layer; }

    template <class Accept>
    double start(int s, double a, double b, double whole, double tol, Accept& accept) {
        return run(s, a, b, whole, tol, 0, speed.layer(s, a), speed.layer(s, b), accept);
    }

    template <class Accept>
    double run(int s, double a, double b, double whole, double tol, int depth, double layerA, double layerB,
               Accept& accept) {
        const double mid = 0.5 * (a + b);
        const double left = speed.gauss(s, a, mid), right = speed.gauss(s, mid, b);
        budget -= 2;
        const double diff = std::fabs(whole - (left + right));
        const double roundoff = 64.0 * std::numeric_limits<double>::epsilon() * std::fabs(left + right);
        const bool small = (diff <= tol || diff <= roundoff) && resolved(b - a, layerA) && resolved(b - a, layerB);
        if (depth >= minDepth && (small || depth >= maxDepth || budget <= 0 || !(mid > a && mid < b))) {
            errorSum += diff;
            ++panels;
            accept(s, a, mid, b, left, right);
            return left + right;
        }
        const double layerM = speed.layer(s, mid);
        return run(s, a, mid, left, 0.5 * tol, depth + 1, layerA, layerM, accept) +
               run(s, mid, b, right, 0.5 * tol, depth + 1, layerM, layerB, accept);
    }
};

// A piece of [u1, u2] inside one segment, in that segment's local t.
struct Piece {
    int segment;
    double a, b;     // local t
    double width;    // in u
};

// Curve::segmentAt for a u already checked (arcLength checks u1 and u2 once).
int segmentOf(const Curve& c, double u);

// [u1, u2] cut at the breakpoints (the speed is only smooth inside a segment) and at the
// speed's sharp minima, in local t.
using Pieces = SmallVec<Piece, 8>;
Pieces piecesOf(const Curve& c, const Speed& sp, double u1, double u2);

// Integrates every piece adaptively to relative `tol`; returns the length.
template <class Accept>
double integrate(const Speed& speed, const Pieces& pieces, const IntegrationOptions& o,
                 Adaptive& ad, double& absTol, Accept& accept) {
    double coarse = 0.0, width = 0.0;
    SmallVec<double, 8> first;
    first.resize(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        first[i] = speed.gauss(pieces[i].segment, pieces[i].a, pieces[i].b);
        coarse += first[i];
        width += pieces[i].width;
    }
    absTol = o.tolerance * coarse;
    if (!(absTol > 0.0)) absTol = std::numeric_limits<double>::min();
    double total = 0.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        total += ad.start(p.segment, p.a, p.b, first[i], absTol * p.width / width, accept);
    }
    return total;
}

}  // namespace quadrature
}  // namespace inbetween
