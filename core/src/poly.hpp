// SPDX-License-Identifier: MIT
// Internal: polynomials on [-1, 1] in monomial form, the arc-length table's toolkit.
// Legendre series integrated term by term, Chebyshev interpolation, and evaluation by
// Horner's rule or Estrin's scheme (the same polynomial with a shorter dependency chain).
// The evaluators are templates on T = double or simd::Lane2 (two points at a time).
#pragma once

#include <cmath>

#include "constants.hpp"

namespace inbetween {
namespace poly {

// Horner: c[0] + c[1] x + ... + c[N-1] x^(N-1).
template <int N>
double horner(const double* c, double x) {
    double r = c[N - 1];
    for (int k = N - 2; k >= 0; --k) r = r * x + c[k];
    return r;
}

// Value and derivative together (one pass).
template <int N, class T>
void horner2(const double* c, T x, T& value, T& slope) {
    T d = 0.0 * x, v = d + c[N - 1];
    for (int k = N - 2; k >= 0; --k) {
        d = d * x + v;
        v = v * x + c[k];
    }
    value = v;
    slope = d;
}

// Degree 10 by Estrin's scheme: a dependency chain of 5 steps instead of Horner's 10.
inline double estrin10(const double* c, double z) {
    const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    const double q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
    const double q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
    const double q2 = (c[8] + c[9] * z) + c[10] * z2;
    return (q0 + q1 * z4) + q2 * z8;
}

// Degree 7 by Estrin's scheme (a chain of 3 steps).
template <class T>
inline T estrin7(const double* c, T x) {
    const T x2 = x * x, x4 = x2 * x2;
    return ((c[0] + c[1] * x) + (c[2] + c[3] * x) * x2) + ((c[4] + c[5] * x) + (c[6] + c[7] * x) * x2) * x4;
}

// Monomial coefficients (in y on [-1, 1]) of Q(y) = integral over [-1, y] of the degree-9
// Legendre interpolant of f at the 10 Gauss-Legendre nodes, times the half width `half`
// (so Q is in length units). f is given at -x4..-x0, x0..x4, with node[i] = x_i and
// weight[i] its weight (the exact discrete Legendre transform for degree <= 9).
inline void integratedLegendreSeries(const double f[10], double half, const double* node, const double* weight,
                                     double q[11]) {
    // Legendre polynomials P_0..P_10 as monomial coefficient rows.
    double P[11][11] = {};
    P[0][0] = 1.0;
    P[1][1] = 1.0;
    for (int n = 1; n < 10; ++n)
        for (int k = 0; k <= n + 1; ++k) {
            const double up = k > 0 ? P[n][k - 1] : 0.0;
            P[n + 1][k] = ((2 * n + 1) * up - n * P[n - 1][k]) / (n + 1);
        }
    auto evalP = [&](int n, double y) {
        double r = 0.0;
        for (int k = n; k >= 0; --k) r = r * y + P[n][k];
        return r;
    };
    double y[10], w[10];
    for (int i = 0; i < 5; ++i) {
        y[4 - i] = -node[i];
        w[4 - i] = weight[i];
        y[5 + i] = node[i];
        w[5 + i] = weight[i];
    }
    for (int k = 0; k < 11; ++k) q[k] = 0.0;
    for (int n = 0; n < 10; ++n) {
        double c = 0.0;
        for (int i = 0; i < 10; ++i) c += w[i] * f[i] * evalP(n, y[i]);
        c *= (2 * n + 1) / 2.0;
        // Integral of P_n from -1 to y: y + 1 for n = 0, (P_n+1 - P_n-1) / (2n + 1) otherwise.
        if (n == 0) {
            q[0] += c * half;
            q[1] += c * half;
        } else {
            for (int k = 0; k < 11; ++k) q[k] += c * half * (P[n + 1][k] - P[n - 1][k]) / (2 * n + 1);
        }
    }
}

// Monomial coefficients of a Chebyshev series of N terms on [-1, 1] (T_m+1 = 2 z T_m - T_m-1).
template <int N>
void chebyshevToMonomial(const double* c, double* out) {
    double T[N][N] = {};
    T[0][0] = 1.0;
    T[1][1] = 1.0;
    for (int m = 1; m + 1 < N; ++m)
        for (int k = 0; k < N; ++k) T[m + 1][k] = (k > 0 ? 2.0 * T[m][k - 1] : 0.0) - T[m - 1][k];
    for (int k = 0; k < N; ++k) {
        out[k] = 0.0;
        for (int m = 0; m < N; ++m) out[k] += c[m] * T[m][k];
    }
}

// Values at N Chebyshev points -> monomial coefficients of their interpolant on [-1, 1]: the
// discrete Chebyshev transform, then monomials; linear in the values, so one N x N matrix.
// Points of the first kind, z_i = cos(pi (i + 1/2) / N), or Lobatto points with both ends,
// z_i = cos(pi i / (N - 1)).
template <int N>
struct ChebyshevFit {
    double z[N];
    double matrix[N][N];  // coefficient k = sum_i matrix[k][i] value_i
    explicit ChebyshevFit(bool lobatto) {
        const int d = N - 1;
        for (int i = 0; i < N; ++i) {
            const double angle = lobatto ? detail::kPi * i / d : detail::kPi * (i + 0.5) / N;
            z[i] = std::cos(angle);
            double cheb[N], mono[N];
            for (int m = 0; m < N; ++m) {
                const double w = lobatto ? (m == 0 || m == d ? 1.0 : 2.0) * (i == 0 || i == d ? 0.5 : 1.0) / d
                                         : (m == 0 ? 1.0 : 2.0) / N;
                cheb[m] = w * std::cos(m * angle);
            }
            chebyshevToMonomial<N>(cheb, mono);
            for (int k = 0; k < N; ++k) matrix[k][i] = mono[k];
        }
    }
    void apply(const double* values, double* out) const {
        for (int k = 0; k < N; ++k) {
            out[k] = 0.0;
            for (int i = 0; i < N; ++i) out[k] += matrix[k][i] * values[i];
        }
    }
};

}  // namespace poly
}  // namespace inbetween
