// SPDX-License-Identifier: MIT
// Key-frame shapes over time (Figs. 76-77): the weights of each key at a time t for the linear,
// Catmull-Rom and natural cubic splines through the key times, shared by ShapeInterpolator
// and MultiShapeInterpolator (both are sums of key positions with these weights).
#include <algorithm>
#include <cmath>

#include "check.hpp"
#include "shapes_internal.hpp"

namespace inbetween::detail {

namespace {

// The weights do not change when the key times and t are scaled together. Times spanning
// less than 2^-500 (steps of a few denormals) or more than 2^500 are evaluated scaled by a
// power of 2 to a span near 1 (exact), where h^2 and 1 / h^2 stay finite; a span beyond
// the double range is first scaled by 1/4. Returns the exponent, 0 for every other span.
int timeScale(const std::vector<double>& T) {
    const double span = T.back() - T.front();
    if (!std::isfinite(span)) return -2;
    if (!(span > 0.0) || (span > 0x1p-500 && span < 0x1p500)) return 0;
    return -std::ilogb(span);
}

// x 2^e for each value (ldexp: 2^e itself may not be a double, 2^1071 for denormal steps).
std::vector<double> scaled(const std::vector<double>& T, int e) {
    std::vector<double> out(T);
    for (double& x : out) x = std::ldexp(x, e);
    return out;
}

}  // namespace

// Natural cubic spline through (T_i, y_i): the second derivatives are M = G y (G is K x K,
// row-major); G's column j solves the tridiagonal system for the unit data e_j. For the
// times of timeScale(T) (G has units of 1 / time^2; splineWeights scales the same way).
std::vector<double> naturalMatrix(const std::vector<double>& T) {
    if (T.size() >= 2 && timeScale(T) != 0) return naturalMatrix(scaled(T, timeScale(T)));
    const std::size_t K = T.size();
    std::vector<double> G(K * K, 0.0);
    if (K < 3) return G;
    const std::size_t n = K - 2;  // unknowns M_1 .. M_{K-2}
    std::vector<double> diag(n), upper(n), rhs(n), cprime(n), dprime(n);
    for (std::size_t j = 0; j < K; ++j) {
        for (std::size_t r = 0; r < n; ++r) {
            const std::size_t i = r + 1;
            const double h0 = T[i] - T[i - 1], h1 = T[i + 1] - T[i];
            diag[r] = 2.0 * (h0 + h1);
            upper[r] = h1;
            const double y0 = (i - 1 == j), y1 = (i == j), y2 = (i + 1 == j);
            rhs[r] = 6.0 * ((y2 - y1) / h1 - (y1 - y0) / h0);
        }
        // Thomas algorithm (diagonally dominant: stable); sub-diagonal of row r is h_{r}.
        for (std::size_t r = 0; r < n; ++r) {
            const double lower = r > 0 ? T[r + 1] - T[r] : 0.0;
            const double den = diag[r] - (r > 0 ? lower * cprime[r - 1] : 0.0);
            cprime[r] = upper[r] / den;
            dprime[r] = (rhs[r] - (r > 0 ? lower * dprime[r - 1] : 0.0)) / den;
        }
        for (std::size_t r = n; r-- > 0;) {
            const double x = dprime[r] - (r + 1 < n ? cprime[r] * G[(r + 2) * K + j] : 0.0);
            G[(r + 1) * K + j] = x;
        }
    }
    return G;
}

// w[j]: weight of key j at time t (already clamped into [T_0, T_{K-1}]).
void splineWeights(const std::vector<double>& T, ShapeSpline mode, const std::vector<double>& G, double t,
                   std::vector<double>& w, const std::vector<char>* held) {
    if (T.size() >= 2 && timeScale(T) != 0) {
        const int e = timeScale(T);
        splineWeights(scaled(T, e), mode, G, std::ldexp(t, e), w, held);
        return;
    }
    const std::size_t K = T.size();
    w.assign(K, 0.0);
    if (K == 1) {
        w[0] = 1.0;
        return;
    }
    std::size_t i = static_cast<std::size_t>(std::upper_bound(T.begin(), T.end(), t) - T.begin());
    i = i == 0 ? 0 : std::min(i - 1, K - 2);
    const double h = T[i + 1] - T[i];
    const double u = std::min(1.0, std::max(0.0, (t - T[i]) / h));
    if (mode == ShapeSpline::Linear || K == 2) {
        w[i] = 1.0 - u;
        w[i + 1] = u;
        return;
    }
    if (mode == ShapeSpline::Natural) {
        const double a = 1.0 - u;
        const double ca = h * h / 6.0 * (a * a * a - a), cb = h * h / 6.0 * (u * u * u - u);
        w[i] += a;
        w[i + 1] += u;
        for (std::size_t j = 0; j < K; ++j) w[j] += ca * G[i * K + j] + cb * G[(i + 1) * K + j];
        return;
    }
    // Catmull-Rom over uneven times: cubic Hermite with finite-difference tangents.
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    w[i] += h00;
    w[i + 1] += h01;
    auto tangent = [&](std::size_t k, double c) {  // adds c * m_k
        if (held && (*held)[k]) return;
        const std::size_t lo = k == 0 ? 0 : k - 1, hi = k == K - 1 ? K - 1 : k + 1;
        const double dt = T[hi] - T[lo];
        w[hi] += c / dt;
        w[lo] -= c / dt;
    };
    tangent(i, h10 * h);
    tangent(i + 1, h11 * h);
}

void checkTimes(const std::vector<double>& T, const char* fn, const char* arg) {
    for (std::size_t i = 0; i < T.size(); ++i) {
        if (!std::isfinite(T[i])) fail(fn, ": ", arg, "[", i, "] must be finite (got ", T[i], ")");
        if (i > 0 && !(T[i] > T[i - 1]))
            fail(fn, ": ", arg, " must be strictly increasing (", arg, "[", i, "] = ", T[i], " after ", T[i - 1], ")");
    }
    // Steps below 1e-100 of the span (two keys a denormal apart in a span of pi): the natural
    // spline's weights scale as span^2 / step^2, beyond the double range. Halves first: the
    // span of times near +-DBL_MAX is not a double.
    if (T.size() < 2) return;
    const double minStep = (0.5 * T.back() - 0.5 * T.front()) * 2e-100;
    for (std::size_t i = 1; i < T.size(); ++i)
        if (!(T[i] - T[i - 1] >= minStep))
            fail(fn, ": ", arg, "[", i, "] = ", T[i], " is closer to ", arg, "[", i - 1, "] = ", T[i - 1],
                 " than 1e-100 of the times' span");
}

std::vector<double> keyTimes(const std::vector<double>& given, std::size_t K, const char* fn) {
    if (given.empty()) {
        std::vector<double> T(K);
        for (std::size_t k = 0; k < K; ++k) T[k] = static_cast<double>(k) / static_cast<double>(K - 1);
        return T;
    }
    if (given.size() != K) fail(fn, ": options.times needs one time per key (", K, " keys, got ", given.size(), ")");
    checkTimes(given, fn, "options.times");
    return given;
}

void checkSpline(ShapeSpline spline, const char* fn) {
    if (spline != ShapeSpline::Linear && spline != ShapeSpline::CatmullRom && spline != ShapeSpline::Natural)
        fail(fn, ": options.spline is not a known spline (got ", static_cast<int>(spline), ")");
}

double clampTime(const std::vector<double>& T, double t, const char* fn) {
    return clampIntoDomain(t, T.front(), T.back(), fn, "t");
}

}  // namespace inbetween::detail
