// SPDX-License-Identifier: MIT
// Fitting a B-spline to position-time constraints (Figs. 32, 48-49, EQ 48-52). See fit.hpp.
//
// Knots. The curve is clamped: degree + 1 knots at t_min and at t_max. The interior knots
// come from the sorted distinct constraint times t_0 < ... < t_{D-1}:
// - n == D control points (the square case, EQ 51): de Boor's knot averaging,
//   k_{j+p} = (t_j + ... + t_{j+p-1}) / p for j = 1..n-p-1 (Piegl & Tiller eq. 9.8). With
//   these knots every basis function N_i is nonzero at t_i (Schoenberg-Whitney), so the
//   collocation matrix is nonsingular.
// - n < D (least squares, EQ 52): the approximation knots of Piegl & Tiller eq. 9.68-9.69,
//   d = D / (n - p), i = floor(j d), a = j d - i, k_{j+p} = (1 - a) t_{i-1} + a t_i for
//   j = 1..n-p-1: every knot span then holds at least one time, so a subsequence of the
//   times satisfies Schoenberg-Whitney and N has full column rank.
// Solver. N (constraints x control points, built by Cox-de Boor) is factored by Householder
// QR; the same reflections are applied to the right-hand sides (one per coordinate), and
// R B = Q^T P is solved by back substitution: the exact solution when N is square, the
// least-squares one otherwise, without forming N^T N (which squares the condition number).
#include "inbetween/fit.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "check.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

namespace {

constexpr const char* kFn = "fitPositionTime";

// The p + 1 basis functions that may be nonzero at t (Piegl & Tiller A2.2), written into
// row[first .. first + p]; returns first. t in [knots[p], knots[n]]; t == knots[n] belongs
// to the last non-empty span.
int basisRow(const std::vector<double>& knots, int p, int n, double t, double* values) {
    int span;
    if (t >= knots[static_cast<std::size_t>(n)]) {
        span = n - 1;
        while (span > p && !(knots[span] < knots[span + 1])) --span;
    } else {
        span = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), t) - knots.begin()) - 1;
        span = std::min(std::max(span, p), n - 1);
    }
    std::vector<double> left(static_cast<std::size_t>(p + 1)), right(static_cast<std::size_t>(p + 1));
    values[0] = 1.0;
    for (int j = 1; j <= p; ++j) {
        left[j] = t - knots[span + 1 - j];
        right[j] = knots[span + j] - t;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double den = right[r + 1] + left[j - r];
            const double tmp = den > 0.0 ? values[r] / den : 0.0;
            values[r] = saved + right[r + 1] * tmp;
            saved = left[j - r] * tmp;
        }
        values[j] = saved;
    }
    return span - p;
}

std::vector<double> makeKnots(const std::vector<double>& distinct, int n, int p) {
    const int D = static_cast<int>(distinct.size());
    std::vector<double> k(static_cast<std::size_t>(n + p + 1));
    for (int i = 0; i <= p; ++i) {
        k[i] = distinct.front();
        k[n + i] = distinct.back();
    }
    if (n == D) {
        for (int j = 1; j <= n - p - 1; ++j) {
            double sum = 0.0;
            for (int i = j; i <= j + p - 1; ++i) sum += distinct[i];
            k[j + p] = sum / p;
        }
    } else {
        const double d = static_cast<double>(D) / (n - p);
        for (int j = 1; j <= n - p - 1; ++j) {
            const int i = std::min(std::max(static_cast<int>(std::floor(j * d)), 1), D - 1);
            const double a = j * d - i;
            k[j + p] = (1.0 - a) * distinct[i - 1] + a * distinct[i];
        }
    }
    return k;
}

// Householder QR of the column-major m x n matrix A in place: column c's reflector zeroes
// rows c+1..m-1, R overwrites the upper part (its diagonal returned), the same reflections
// applied to the three right-hand-side columns of rhs (column d at d * m).
std::vector<double> householderQR(std::vector<double>& A, std::vector<double>& rhs, int m, int n) {
    std::vector<double> diag(static_cast<std::size_t>(n));
    for (int c = 0; c < n; ++c) {
        double* col = &A[static_cast<std::size_t>(c) * m];
        double norm = 0.0;
        for (int r = c; r < m; ++r) norm = std::hypot(norm, col[r]);
        if (norm == 0.0) { diag[c] = 0.0; continue; }
        const double alpha = col[c] > 0.0 ? -norm : norm;  // R_cc, sign opposite to avoid cancellation
        col[c] -= alpha;  // v = x - alpha e1, stored in col[c..m-1]
        const double vtv = -2.0 * alpha * col[c];  // |v|^2 = 2 (norm^2 - alpha x_c) = -2 alpha v_c
        auto reflect = [&](double* y) {
            double dot = 0.0;
            for (int r = c; r < m; ++r) dot += col[r] * y[r];
            const double f = 2.0 * dot / vtv;
            for (int r = c; r < m; ++r) y[r] -= f * col[r];
        };
        for (int c2 = c + 1; c2 < n; ++c2) reflect(&A[static_cast<std::size_t>(c2) * m]);
        for (int d = 0; d < 3; ++d) reflect(&rhs[static_cast<std::size_t>(d) * m]);
        diag[c] = alpha;
    }
    return diag;
}

// Back substitution R B = (Q^T P)[0..n-1] for the first `dim` coordinates (the others 0).
std::vector<dvec3> backSubstitute(const std::vector<double>& A, const std::vector<double>& diag,
                                  const std::vector<double>& rhs, int m, int n, int dim) {
    std::vector<dvec3> B(static_cast<std::size_t>(n), dvec3(0.0));
    for (int d = 0; d < dim; ++d) {
        const double* y = &rhs[static_cast<std::size_t>(d) * m];
        for (int c = n - 1; c >= 0; --c) {
            double v = y[c];
            for (int c2 = c + 1; c2 < n; ++c2) v -= A[static_cast<std::size_t>(c2) * m + c] * B[c2][d];
            B[c][d] = v / diag[c];
        }
    }
    return B;
}

}  // namespace

FitResult fitPositionTime(const std::vector<double>& times, const PointList& positions,
                          const FitOptions& options) {
    const int dim = positions.dim;
    if (dim < 1 || dim > 3) fail(kFn, ": positions must be 1D, 2D or 3D (got dim ", dim, ")");
    if (times.size() != positions.size())
        fail(kFn, ": times and positions must have the same size (got ", times.size(), " times and ",
             positions.size(), " positions)");
    if (times.size() < 2) fail(kFn, ": times needs at least 2 constraints (got ", times.size(), ")");
    for (std::size_t j = 0; j < times.size(); ++j)
        if (!std::isfinite(times[j])) fail(kFn, ": times[", j, "] must be finite (got ", times[j], ")");
    detail::requireCoordinates(positions.points, kFn, "positions");
    const int p = options.degree;
    if (p < 1) fail(kFn, ": degree must be >= 1 (got ", p, ")");
    if (options.controlPoints < 0)
        fail(kFn, ": controlPoints must be 0 (one per constraint) or >= degree + 1 (got ",
             options.controlPoints, ")");

    const int m = static_cast<int>(times.size());
    std::vector<int> order(static_cast<std::size_t>(m));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return times[a] < times[b]; });
    std::vector<double> distinct;
    for (int j : order)
        if (distinct.empty() || times[j] > distinct.back()) distinct.push_back(times[j]);
    const int D = static_cast<int>(distinct.size());
    if (D == 1)
        fail(kFn, ": the system is singular: all times are equal (t = ", distinct[0],
             "), so the curve has no time domain");

    const int n = options.controlPoints == 0 ? m : options.controlPoints;
    const bool square = n == m;
    if (n <= p)  // n < p + 1 without the overflow of p + 1 for a degree near INT_MAX
        fail(kFn, ": controlPoints must be >= degree + 1 = ", static_cast<long long>(p) + 1, " (got ", n,
             options.controlPoints == 0 ? ", one per constraint" : "", ")");
    if (n > D) {
        if (square)
            fail(kFn, ": the system is singular: constraints share times (", D, " distinct times for ", n,
                 " constraints), two rows of the square system are the same");
        fail(kFn, ": controlPoints must be <= the number of distinct times = ", D, " (got ", n,
             "): the system would be underdetermined");
    }

    std::vector<double> knots = makeKnots(distinct, n, p);

    // Collocation matrix (column-major, m x n) in sorted order, right-hand sides alongside.
    std::vector<double> A(static_cast<std::size_t>(m) * n, 0.0);
    std::vector<double> rhs(static_cast<std::size_t>(m) * 3, 0.0);  // column c at c * m
    std::vector<double> row(static_cast<std::size_t>(p + 1));
    for (int r = 0; r < m; ++r) {
        const int j = order[r];
        const int first = basisRow(knots, p, n, times[j], row.data());
        for (int k = 0; k <= p; ++k) A[static_cast<std::size_t>(first + k) * m + r] = row[k];
        const dvec3& q = positions.points[j];
        rhs[r] = q.x;
        rhs[m + r] = dim >= 2 ? q.y : 0.0;
        rhs[2 * m + r] = dim == 3 ? q.z : 0.0;
    }

    const std::vector<double> diag = householderQR(A, rhs, m, n);
    double big = 0.0;
    for (double d : diag) big = std::max(big, std::fabs(d));
    for (int c = 0; c < n; ++c) {
        if (!(std::fabs(diag[c]) > 1e-11 * big)) {
            // Name the reason: a basis function with no constraint time where it is nonzero.
            const double lo = knots[c], hi = knots[c + p + 1];
            bool seen = false;
            for (int j = 0; j < m && !seen; ++j) {
                const int first = basisRow(knots, p, n, times[j], row.data());
                if (c >= first && c <= first + p && row[c - first] > 0.0) seen = true;
            }
            if (!seen)
                fail(kFn, ": the system is singular: no constraint time lies where basis function ", c,
                     " is nonzero ((", lo, ", ", hi, ")), the Schoenberg-Whitney condition fails");
            fail(kFn, ": the system is singular: |R_", c, c, "| = ", std::fabs(diag[c]), " relative to ", big,
                 ", the constraint times do not satisfy the Schoenberg-Whitney condition for ", n,
                 " control points of degree ", p);
        }
    }

    const std::vector<dvec3> B = backSubstitute(A, diag, rhs, m, n, dim);

    PointList controls(B);
    controls.dim = dim;
    FitResult res{bspline(controls, BSplineOptions{p, knots, true, false}), B, knots, {}, 0.0, square};
    res.residuals.resize(static_cast<std::size_t>(m));
    double sum = 0.0;
    for (int j = 0; j < m; ++j) {
        dvec3 q = positions.points[j];
        if (dim < 3) q.z = 0.0;
        if (dim < 2) q.y = 0.0;
        const double e = glm::length(res.curve.point(times[j]) - q);
        res.residuals[j] = e;
        sum += e * e;
    }
    res.rms = std::sqrt(sum / m);
    return res;
}

}  // namespace inbetween
