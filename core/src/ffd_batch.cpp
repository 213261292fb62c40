// SPDX-License-Identifier: MIT
// Lattice::deform over many points (EQ 72): the per-point basis weights from each axis's span
// polynomials, contracted against the control points (deformKernel) or, for box lattices of
// degree <= 3, against per-cell power-basis coefficients (powerKernel); compile-time degrees
// for the common cubic lattice. See ffd.cpp for the lattice itself.
#include "inbetween/ffd.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "check.hpp"
#include "ffd_internal.hpp"
#include "parallel.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;
using namespace ffd_detail;  // kMargin, kMaxDegree, kTwoPi, spanIndex, solveFrame

namespace {

// Points per part of a split call (inbetween/parallel.hpp): ~0.1 ms of work, so a call of
// fewer than twice as many stays on the calling thread.
constexpr std::size_t kPointsPerPart = 4096;

// The non-zero basis values at x from the per-span polynomials (Horner in the offset from
// the span's start); returns the first control index (periodic: not yet wrapped). D > 0 fixes
// the degree at compile time (the common cubic lattice unrolls), D = 0 reads it from the axis.
template <int D>
inline int weights(const Lattice::Axis& a, double x, double* w) {
    const int d = D > 0 ? D : a.degree;
    int sp = 0, first;
    double tau;
    if (a.periodic) {
        const double y = x * a.count + 0.5 * (d + 1);
        const double fl = std::floor(y);
        first = static_cast<int>(fl) - d;
        tau = y - fl;
    } else {
        sp = spanIndex(x, a.spans);
        tau = x - a.knots[d + sp];
        first = sp;
    }
    const double* c = a.coef.data() + static_cast<std::size_t>(sp) * (d + 1) * (d + 1);
    for (int r = 0; r <= d; ++r) {
        const double* cr = c + r * (d + 1);
        double v = cr[d];
        for (int p = d - 1; p >= 0; --p) v = v * tau + cr[p];
        w[r] = v;
    }
    return first;
}

// Points in -> out through a box (D > 0: every axis of degree D) or, with periodic theta, a
// cylinder (displacement form). Contracts k first, then j, then i.
template <int D>
std::size_t deformKernel(const Lattice::Axis* ax, const dvec3* P, const Lattice::Frame& frame, const dvec3& p0,
                         bool keep, bool cyl, const double* in, double* out, std::size_t n) {
    constexpr int kW = (D > 0 ? D : kMaxDegree) + 1;
    const int d0 = D > 0 ? D : ax[0].degree, d1 = D > 0 ? D : ax[1].degree, d2 = D > 0 ? D : ax[2].degree;
    const int cm = ax[1].count, cn = ax[2].count;
    double w0[kW], w1[kW], w2[kW];
    std::size_t bad = 0;  // 1 + the first point whose local coordinates are not finite
    for (std::size_t p = 0; p < n; ++p) {
        const dvec3 x(in[3 * p], in[3 * p + 1], in[3 * p + 2]);
        const dvec3 l = solveFrame(frame, x - p0);
        double l0 = l.x, l1 = l.y, l2 = l.z;
        if (cyl) {
            const double r = std::sqrt(l0 * l0 + l1 * l1);  // not hypot: slow in glibc, and l is O(1) inside
            double th = r > 0.0 ? std::atan2(l1, l0) / kTwoPi : 0.0;
            if (th < 0.0) th += 1.0;
            l0 = r;
            l1 = th;
        }
        bool inside = std::isfinite(l0) && std::isfinite(l1) && std::isfinite(l2);
        if (!inside && bad == 0) bad = p + 1;
        if (keep && !(l0 >= -kMargin && l0 <= 1.0 + kMargin && l2 >= -kMargin && l2 <= 1.0 + kMargin &&
                      (cyl || (l1 >= -kMargin && l1 <= 1.0 + kMargin))))
            inside = false;
        dvec3 y = x;
        if (inside) {
            const int f0 = weights<D>(ax[0], l0, w0);
            const int f1 = weights<D>(ax[1], l1, w1);
            const int f2 = weights<D>(ax[2], l2, w2);
            dvec3 acc(0.0);
            for (int a = 0; a <= d0; ++a) {
                dvec3 ri(0.0);
                for (int b = 0; b <= d1; ++b) {
                    int j = f1 + b;
                    if (cyl) j = ((j % cm) + cm) % cm;
                    const dvec3* row = P + (static_cast<std::size_t>(f0 + a) * cm + j) * cn + f2;
                    dvec3 q = w2[0] * row[0];
                    for (int c = 1; c <= d2; ++c) q += w2[c] * row[c];
                    ri += w1[b] * q;
                }
                acc += w0[a] * ri;
            }
            y = cyl ? x + acc : acc;
        }
        if (bad == 0 && !(std::isfinite(y.x) && std::isfinite(y.y) && std::isfinite(y.z))) bad = p + 1;
        out[3 * p] = y.x;
        out[3 * p + 1] = y.y;
        out[3 * p + 2] = y.z;
    }
    return bad;
}

// The power-form kernel (box, degree D on every axis): locate the cell, then Horner in tau2,
// in tau1 and in tau0. Fixed trip counts over contiguous numbers, so the compiler vectorizes
// them.
template <int D>
#if defined(__GNUC__)
__attribute__((always_inline)) inline
#endif
std::size_t powerKernel(const Lattice::Axis* ax, const double* cells, const Lattice::Frame& frame, const dvec3& p0,
                        bool keep, const double* in, double* out, std::size_t n) {
    constexpr int N = D + 1, B = N * N * N * 3;
    const int sp0 = ax[0].spans, sp1 = ax[1].spans, sp2 = ax[2].spans;
    const double* k0 = ax[0].knots.data() + D;
    const double* k1 = ax[1].knots.data() + D;
    const double* k2 = ax[2].knots.data() + D;
    const dvec3 q0 = frame.q[0], q1 = frame.q[1], q2 = frame.q[2];
    const double r01 = frame.r01, r02 = frame.r02, r12 = frame.r12;
    const double i0 = frame.inv[0], i1 = frame.inv[1], i2 = frame.inv[2];
    std::size_t bad = 0;
    for (std::size_t p = 0; p < n; ++p) {
        const double x = in[3 * p], y = in[3 * p + 1], z = in[3 * p + 2];
        const double dx = x - p0.x, dy = y - p0.y, dz = z - p0.z;
        const double l2 = (q2.x * dx + q2.y * dy + q2.z * dz) * i2;
        const double l1 = (q1.x * dx + q1.y * dy + q1.z * dz - r12 * l2) * i1;
        const double l0 = (q0.x * dx + q0.y * dy + q0.z * dz - r01 * l1 - r02 * l2) * i0;
        const bool finite = std::isfinite(l0) && std::isfinite(l1) && std::isfinite(l2);
        const bool inside = l0 >= -kMargin && l0 <= 1.0 + kMargin && l1 >= -kMargin && l1 <= 1.0 + kMargin &&
                            l2 >= -kMargin && l2 <= 1.0 + kMargin;
        if (!finite && bad == 0) bad = p + 1;
        if (!finite || (keep && !inside)) {
            out[3 * p] = x;
            out[3 * p + 1] = y;
            out[3 * p + 2] = z;
            continue;
        }
        const int c0 = spanIndex(l0, sp0), c1 = spanIndex(l1, sp1), c2 = spanIndex(l2, sp2);
        const double t0 = l0 - k0[c0], t1 = l1 - k1[c1], t2 = l2 - k2[c2];
        const double* C = cells + ((static_cast<std::size_t>(c0) * sp1 + c1) * sp2 + c2) * B;
        if constexpr (D == 3) {
            // Estrin's scheme, a + b t + (c + d t) t^2, on every axis: the same multiply-adds as
            // Horner but a dependency chain of 2 levels per axis instead of 3, so the core
            // overlaps more of each point's work (the loop was latency-bound). j runs over the
            // 12 contiguous (tau0 power, xyz) coefficients of each (tau2, tau1) power pair.
            const double t0s = t0 * t0, t1s = t1 * t1, t2s = t2 * t2;
            constexpr int R = 48, Q = 12;  // strides of the tau2 and tau1 powers
            double g[12];
            for (int j = 0; j < 12; ++j) {
                const double* a = C + j;
                const double h0 = (a[0] + a[R] * t2) + (a[2 * R] + a[3 * R] * t2) * t2s;
                const double h1 = (a[Q] + a[R + Q] * t2) + (a[2 * R + Q] + a[3 * R + Q] * t2) * t2s;
                const double h2 = (a[2 * Q] + a[R + 2 * Q] * t2) + (a[2 * R + 2 * Q] + a[3 * R + 2 * Q] * t2) * t2s;
                const double h3 = (a[3 * Q] + a[R + 3 * Q] * t2) + (a[2 * R + 3 * Q] + a[3 * R + 3 * Q] * t2) * t2s;
                g[j] = (h0 + h1 * t1) + (h2 + h3 * t1) * t1s;
            }
            for (int e = 0; e < 3; ++e) out[3 * p + e] = (g[e] + g[3 + e] * t0) + (g[6 + e] + g[9 + e] * t0) * t0s;
            if (bad == 0 && !(std::isfinite(out[3 * p]) && std::isfinite(out[3 * p + 1]) && std::isfinite(out[3 * p + 2])))
                bad = p + 1;
            continue;
        }
        // Horner in tau2 for one power of tau1 at a time (n x 3 numbers), folded at once into
        // the Horner in tau1: the working set stays in registers.
        constexpr int NN3 = N * N * 3, N3 = N * 3;
        double g[N3];
        for (int e = 0; e < N3; ++e) g[e] = C[D * NN3 + D * N3 + e];
        for (int r = D - 1; r >= 0; --r)
            for (int e = 0; e < N3; ++e) g[e] = g[e] * t2 + C[r * NN3 + D * N3 + e];
        for (int q = D - 1; q >= 0; --q) {
            double hq[N3];
            for (int e = 0; e < N3; ++e) hq[e] = C[D * NN3 + q * N3 + e];
            for (int r = D - 1; r >= 0; --r)
                for (int e = 0; e < N3; ++e) hq[e] = hq[e] * t2 + C[r * NN3 + q * N3 + e];
            for (int e = 0; e < N3; ++e) g[e] = g[e] * t1 + hq[e];
        }
        double v[3] = {g[D * 3], g[D * 3 + 1], g[D * 3 + 2]};
        for (int q = D - 1; q >= 0; --q)
            for (int e = 0; e < 3; ++e) v[e] = v[e] * t0 + g[q * 3 + e];
        if (bad == 0 && !(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))) bad = p + 1;
        out[3 * p] = v[0];
        out[3 * p + 1] = v[1];
        out[3 * p + 2] = v[2];
    }
    return bad;
}

// The tricubic kernel, compiled three times on x86-64 Linux with GCC: AVX-512 (x86-64-v4),
// AVX2 + FMA (x86-64-v3) and the SSE2 baseline, the copy picked once at load time for the CPU
// (an ifunc). 1M points here: 16 ms (v4), 24 ms (v3), 35 ms (baseline). Elsewhere, and in
// WASM (SIMD128: two doubles, no fused multiply-add), one baseline copy. Not under
// ThreadSanitizer: the ifunc resolver runs while the program is loaded, before TSan's runtime
// is up, and its instrumented code crashes there.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(__SANITIZE_THREAD__)
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
std::size_t powerKernel3(const Lattice::Axis* ax, const double* cells, const Lattice::Frame& frame, const dvec3& p0,
                         bool keep, const double* in, double* out, std::size_t n) {
    return powerKernel<3>(ax, cells, frame, p0, keep, in, out, n);
}

}  // namespace

void Lattice::deform(const double* in, double* out, std::size_t n) const {
    const bool keep = o_.outside == OutsidePoints::Keep;
    // Points [begin, end), each on its own: a part's bytes do not depend on where it starts.
    auto part = [&](std::size_t begin, std::size_t end) {
        const double* pin = in + 3 * begin;
        double* pout = out + 3 * begin;
        const std::size_t m = end - begin;
        std::size_t bad = 0;
        if (fastDegree_ == 3) bad = powerKernel3(axes_.data(), cells_.data(), frame_, o_.origin, keep, pin, pout, m);
        else if (fastDegree_ == 2) bad = powerKernel<2>(axes_.data(), cells_.data(), frame_, o_.origin, keep, pin, pout, m);
        else if (fastDegree_ == 1) bad = powerKernel<1>(axes_.data(), cells_.data(), frame_, o_.origin, keep, pin, pout, m);
        else {
            const bool cyl = o_.kind == LatticeKind::Cylinder;
            const dvec3* P = cyl ? offsets_.data() : points_.data();
            const int d = axes_[0].degree;
            const bool same = !cyl && axes_[1].degree == d && axes_[2].degree == d;
            if (same && d == 3) bad = deformKernel<3>(axes_.data(), P, frame_, o_.origin, keep, false, pin, pout, m);
            else if (same && d == 2) bad = deformKernel<2>(axes_.data(), P, frame_, o_.origin, keep, false, pin, pout, m);
            else if (same && d == 1) bad = deformKernel<1>(axes_.data(), P, frame_, o_.origin, keep, false, pin, pout, m);
            else bad = deformKernel<0>(axes_.data(), P, frame_, o_.origin, keep, cyl, pin, pout, m);
        }
        // Checked in the same pass (no second sweep over the input); out is then unspecified.
        // The lowest part's error is the one parallel_for rethrows: the first bad point.
        if (bad)
            fail("Lattice.deform: vertices[", begin + bad - 1,
                 "] must be finite (got a NaN, infinite or overflowing coordinate, "
                 "or a point extrapolated so far outside the lattice that its image leaves the double range)");
    };
    detail::parallel_for(n, kPointsPerPart, part);
}

std::vector<glm::dvec3> Lattice::deform(const std::vector<glm::dvec3>& points) const {
    detail::requireFinitePoints(points, "Lattice.deform", "points");
    std::vector<dvec3> out(points.size());
    if (!points.empty()) deform(&points[0].x, &out[0].x, points.size());
    return out;
}

}  // namespace inbetween
