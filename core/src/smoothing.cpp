// SPDX-License-Identifier: MIT
// Smoothing sampled data: linear averaging (EQ 59), cubic estimates with parabolic ends
// (EQ 60-62, Figs. 64-68) and convolution of the data's step function with a kernel
// (EQ 63, Figs. 69-72). See smoothing.hpp for the conventions.
//
// Notes on the method text:
// - EQ 61 places P_{i-2}, P_{i-1}, P_{i+1}, P_{i+2} at u = 0, 1/4, 3/4, 1 and EQ 62 (blank in
//   our copy) solves for the cubic; its value at u = 1/2 (P_i's place) is
//   (-P_{i-2} + 4 P_{i-1} + 4 P_{i+1} - P_{i+2}) / 6 (the Lagrange weights at 1/2), which is
//   then averaged with P_i (Fig. 64). With user times the Lagrange weights are taken at the
//   actual times, which gives the same numbers for uniform times.
// - Fig. 67's construction "vector from P_3 to P_0, 1/3 of it added to P_2" is the parabola
//   through P_0, P_2, P_3 (at 0, 2, 3) evaluated at 1: P_0/3 + P_2 - P_3/3.
// - EQ 63 integrates from -s to s: `width` is that s (a half-width). Fig. 72's weights
//   1/8, 3/4, 1/8 are the areas of the unit tent (s = 1) over unit steps centred on the
//   samples, which fixes both the step function (Fig. 70, steps centred on the samples) and
//   the meaning of the width.
#include "inbetween/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "check.hpp"
#include "constants.hpp"

namespace inbetween {

namespace {

using detail::fail;

constexpr int kMaxIterations = 100000;
constexpr double kMaxPeriods = 10000.0;  // closed / reflect: width <= this * extent
constexpr double kMaxTaps = 1e10;         // smoothConvolve: samples x steps under the kernel

void checkData(const char* fn, const double* data, std::size_t count, int dim, std::size_t min) {
    if (dim < 1 || dim > 3) fail(fn, ": dim must be 1, 2 or 3 (got ", dim, ")");
    detail::requireCount(count, min, fn, "points");
    if (!data) fail(fn, ": points must not be null");
    for (std::size_t i = 0; i < count * static_cast<std::size_t>(dim); ++i) {
        if (!std::isfinite(data[i]))
            fail(fn, ": points[", i / dim, "] has a NaN or infinite coordinate (got ", data[i], ")");
        // Sums of weighted values (and the cubic estimate's differences) stay finite within it.
        if (!(std::fabs(data[i]) <= kMaxCoordinate))
            fail(fn, ": points[", i / dim, "] must have coordinates within +-", kMaxCoordinateText, " (got ", data[i], ")");
    }
}

void checkIterations(const char* fn, int iterations) {
    if (iterations < 0 || iterations > kMaxIterations)
        fail(fn, ": iterations must be an integer in [0, ", kMaxIterations, "] (got ", iterations, ")");
}

constexpr double kMaxSmoothingTime = 1e100;

// times: one per point, finite, strictly increasing with a double strictly between neighbours;
// period (closed only) longer than the span. Returns the period to use (closed), 0 otherwise.
double checkTimes(const char* fn, const std::vector<double>& times, std::size_t count, bool closed,
                  double period) {
    if (!std::isfinite(period) || period < 0.0)
        fail(fn, ": period must be a finite number >= 0 (0 = default) (got ", period, ")");
    if (times.empty()) {
        if (period != 0.0) fail(fn, ": period applies to closed data with times only (got ", period, ")");
        return closed ? static_cast<double>(count) : 0.0;
    }
    if (times.size() != count)
        fail(fn, ": times has ", times.size(), " entries, expected one per point (", count, ")");
    for (std::size_t i = 0; i < count; ++i) {
        if (!std::isfinite(times[i])) fail(fn, ": times[", i, "] must be finite (got ", times[i], ")");
        // Within +-1e100: cubic Lagrange weights multiply three time differences (and closed
        // data wraps times by turns of the period), which stays finite there.
        if (!(std::fabs(times[i]) <= kMaxSmoothingTime))
            fail(fn, ": times[", i, "] must lie within +-1e100 (got ", times[i], ")");
        if (i > 0 && !(times[i] > times[i - 1]))
            fail(fn, ": times must be strictly increasing (times[", i, "] = ", times[i], " after ", times[i - 1], ")");
        // The step between two samples ends at their midpoint (makeSteps): it must lie strictly
        // between them, or a sample's step has no width.
        if (i > 0) {
            const double mid = 0.5 * (times[i - 1] + times[i]);
            if (!(mid > times[i - 1] && mid < times[i]))
                fail(fn, ": times[", i, "] = ", times[i], " is too close to times[", i - 1, "] = ", times[i - 1],
                     " (no number lies strictly between them)");
        }
    }
    const double span = times[count - 1] - times[0];
    if (!closed) {
        if (period != 0.0) fail(fn, ": period applies to closed data only (got ", period, ")");
        return 0.0;
    }
    if (period == 0.0) return span * static_cast<double>(count) / static_cast<double>(count - 1);
    if (!(std::fabs(period) <= kMaxSmoothingTime)) fail(fn, ": period must lie within +-1e100 (got ", period, ")");
    if (!(period > span))
        fail(fn, ": period must exceed times[last] - times[0] = ", span, " (got ", period, ")");
    return period;
}

template <class Vec, int D>
std::vector<double> flatten(const std::vector<Vec>& pts) {
    std::vector<double> flat(pts.size() * D);
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < D; ++k) flat[i * D + k] = pts[i][k];
    return flat;
}

template <class Vec, int D>
std::vector<Vec> unflatten(const std::vector<double>& flat) {
    std::vector<Vec> pts(flat.size() / D);
    for (std::size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < D; ++k) pts[i][k] = flat[i * D + k];
    return pts;
}

// ---- kernels -------------------------------------------------------------------------------

const double kErf3 = std::erf(3.0 / std::sqrt(2.0));  // mass of a Gaussian within 3 sigma
constexpr double kSqrt2Pi = 2.5066282746310002;        // sqrt(2 pi)

struct Kernel {
    SmoothingKernel type;
    double s;

    // G(u): integral of the normalized kernel from -s to u, clamped to [0, 1].
    double integral(double u) const {
        if (!(u > -s)) return 0.0;
        if (!(u < s)) return 1.0;
        switch (type) {
            case SmoothingKernel::Box: return (u + s) / (2.0 * s);
            case SmoothingKernel::Tent: {
                if (u <= 0.0) {
                    const double a = (s + u) / s;
                    return 0.5 * a * a;
                }
                const double b = (s - u) / s;
                return 1.0 - 0.5 * b * b;
            }
            case SmoothingKernel::Gaussian: {
                // sigma = s / 3: u / (sigma sqrt 2) = 3 u / (s sqrt 2)
                const double z = 3.0 * u / (s * std::sqrt(2.0));
                return 0.5 * (1.0 + std::erf(z) / kErf3);
            }
        }
        return 0.0;
    }

    // The kernel's mass over [a, b] (a <= b), computed from the interval itself rather than as
    // G(b) - G(a): a kernel far wider than the steps (width 1e24 over unit steps) puts every
    // G(edge) on the same double, and the difference would be 0 for every step (0 / 0).
    double area(double a, double b) const {
        const double lo = std::max(a, -s), hi = std::min(b, s);
        if (!(hi > lo)) return 0.0;
        switch (type) {
            case SmoothingKernel::Box: return (hi - lo) / (2.0 * s);
            case SmoothingKernel::Tent: {
                // (s + u) / s^2 left of 0, (s - u) / s^2 right of it, integrated piecewise
                double m = 0.0;
                if (lo < 0.0) {
                    const double l = lo, h = std::min(hi, 0.0);
                    m += (h - l) * ((s + l) + (s + h)) / (2.0 * s * s);
                }
                if (hi > 0.0) {
                    const double l = std::max(lo, 0.0), h = hi;
                    m += (h - l) * ((s - l) + (s - h)) / (2.0 * s * s);
                }
                return m;
            }
            case SmoothingKernel::Gaussian: {
                const double c = 3.0 / (s * std::sqrt(2.0));
                const double za = c * lo, zb = c * hi, h = zb - za;
                if (h > 1e-2) return 0.5 * (std::erf(zb) - std::erf(za)) / kErf3;
                // Narrow in z: 3-point Gauss-Legendre of (2 / sqrt(pi)) exp(-t^2), error ~ h^7.
                const double mid = 0.5 * (za + zb), r = 0.5 * h * std::sqrt(0.6);
                const double f = (5.0 * std::exp(-(mid - r) * (mid - r)) + 8.0 * std::exp(-mid * mid) +
                                  5.0 * std::exp(-(mid + r) * (mid + r))) / 9.0;
                return 0.5 * (h * f / std::sqrt(detail::kPi)) / kErf3;
            }
        }
        return 0.0;
    }

    double value(double u) const {
        if (!(std::fabs(u) <= s)) return 0.0;
        switch (type) {
            case SmoothingKernel::Box: return 1.0 / (2.0 * s);
            case SmoothingKernel::Tent: return (s - std::fabs(u)) / (s * s);
            case SmoothingKernel::Gaussian: {
                const double sigma = s / 3.0;
                return std::exp(-u * u / (2.0 * sigma * sigma)) / (sigma * kSqrt2Pi * kErf3);
            }
        }
        return 0.0;
    }
};

Kernel makeKernel(const char* fn, SmoothingKernel type, double width) {
    if (type != SmoothingKernel::Box && type != SmoothingKernel::Tent && type != SmoothingKernel::Gaussian)
        fail(fn, ": kernel must be box, tent or gaussian (got ", static_cast<int>(type), ")");
    detail::requirePositive(width, fn, "width");
    // The kernel's height is about 1 / width: it must stay finite, with room for the sums.
    if (width < kMinKernelWidth || width > kMaxKernelWidth)
        fail(fn, ": width must lie in [", kMinKernelWidth, ", ", kMaxKernelWidth, "] (got ", width, ")");
    return Kernel{type, width};
}

// ---- the step function (Fig. 70) -------------------------------------------------------------

struct Steps {
    bool uniform = true;    // edges j - 1/2, samples at i (nothing stored)
    std::vector<double> e;  // non-uniform: n + 1 edges
    std::vector<double> x;  // non-uniform: n sample positions
    double A = 0, B = 0, L = 0;
    std::size_t n = 0;
    double at(std::size_t i) const { return uniform ? static_cast<double>(i) : x[i]; }
    double edge(std::size_t j) const { return uniform ? static_cast<double>(j) - 0.5 : e[j]; }
    // The first step whose right edge is beyond lo, clamped to [0, n - 1].
    std::size_t stepAfter(double lo) const {
        if (uniform) {
            const double j = std::floor(lo + 0.5);
            return j <= 0.0 ? 0 : j >= static_cast<double>(n - 1) ? n - 1 : static_cast<std::size_t>(j);
        }
        const std::size_t j = static_cast<std::size_t>(std::upper_bound(e.begin(), e.end(), lo) - e.begin());
        return j == 0 ? 0 : std::min(j - 1, n - 1);
    }
};

// times already checked; period is the closed period (0 when open).
Steps makeSteps(std::size_t n, const std::vector<double>& times, bool closed, double period) {
    Steps st;
    st.n = n;
    st.uniform = times.empty();
    if (!st.uniform) {
        st.e.resize(n + 1);
        st.x = times;
        for (std::size_t j = 1; j < n; ++j) st.e[j] = 0.5 * (times[j - 1] + times[j]);
        if (closed) {
            const double gap = period - (times[n - 1] - times[0]);
            st.e[0] = times[0] - 0.5 * gap;
            st.e[n] = st.e[0] + period;
        } else {
            st.e[0] = times[0] - 0.5 * (times[1] - times[0]);
            st.e[n] = times[n - 1] + 0.5 * (times[n - 1] - times[n - 2]);
        }
    }
    st.A = st.edge(0);
    st.B = st.edge(n);
    st.L = st.B - st.A;
    return st;
}

// Emits (j, area) for every piece of the (extended) step function under the kernel centred
// on sample i: the data's own steps, their periodic or mirrored copies, and the clamped
// tails. Areas are the kernel's mass over each piece (Kernel::area), >= 0 and summing to 1 up
// to round-off (shrink: to the part inside the data); the caller divides by their sum.
template <class Emit>
void sampleAreas(const Steps& st, const Kernel& k, SmoothingEdges edges, bool closed, std::size_t i, Emit&& emit) {
    const std::size_t n = st.n;
    const double x = st.at(i), s = k.s;
    // The data's steps shifted by o, as seen from x.
    auto forward = [&](double o) {
        const double lo = x - s - o, hi = x + s - o;
        if (hi <= st.A || lo >= st.B) return;
        std::size_t j = st.stepAfter(lo);
        for (; j < n && st.edge(j) < hi; ++j) {
            const double a = k.area(st.edge(j) + o - x, st.edge(j + 1) + o - x);
            if (a > 0.0) emit(j, a);
        }
    };
    // The data mirrored about B, then shifted by o: step j covers [2B + o - e_{j+1}, 2B + o - e_j].
    auto mirrored = [&](double o) {
        const double c = 2.0 * st.B + o;
        const double lo = c - x - s, hi = c - x + s;  // window in the data's own coordinate
        if (hi <= st.A || lo >= st.B) return;
        std::size_t j = st.stepAfter(lo);
        for (; j < n && st.edge(j) < hi; ++j) {
            const double a = k.area(c - st.edge(j + 1) - x, c - st.edge(j) - x);
            if (a > 0.0) emit(j, a);
        }
    };
    if (closed) {
        const double L = st.L;
        const double mLo = std::ceil((x - s - st.B) / L), mHi = std::floor((x + s - st.A) / L);
        for (double m = mLo; m <= mHi; m += 1.0) forward(m * L);
    } else if (edges == SmoothingEdges::Reflect) {
        const double P = 2.0 * st.L;
        const double mLo = std::floor((x - s - st.A) / P), mHi = std::floor((x + s - st.A) / P);
        for (double m = mLo; m <= mHi; m += 1.0) {
            forward(m * P);
            mirrored(m * P);
        }
    } else {
        forward(0.0);
        if (edges == SmoothingEdges::Clamp) {
            const double left = k.integral(st.A - x), right = 1.0 - k.integral(st.B - x);
            if (left > 0.0) emit(0, left);
            if (right > 0.0) emit(n - 1, right);
        }
    }
}

struct ConvolutionSetup {
    Kernel kernel;
    Steps steps;
};

ConvolutionSetup setupConvolution(const char* fn, std::size_t count, const ConvolutionSmoothing& o) {
    const Kernel k = makeKernel(fn, o.kernel, o.width);
    if (o.edges != SmoothingEdges::Clamp && o.edges != SmoothingEdges::Reflect && o.edges != SmoothingEdges::Shrink)
        fail(fn, ": edges must be clamp, reflect or shrink (got ", static_cast<int>(o.edges), ")");
    const double period = checkTimes(fn, o.times, count, o.closed, o.period);
    Steps st = makeSteps(count, o.times, o.closed, period);
    // Periodic and mirrored extensions visit one copy of the data per period under the
    // kernel: bound that so a huge width cannot hang.
    if ((o.closed || o.edges == SmoothingEdges::Reflect) && !(2.0 * o.width <= kMaxPeriods * st.L))
        fail(fn, ": width must be at most ", kMaxPeriods / 2.0, " times the data's extent ", st.L,
             " for closed or reflected data (got ", o.width, ")");
    return {k, std::move(st)};
}

}  // namespace

// ---- linear ---------------------------------------------------------------------------------

void smoothLinear(const double* data, std::size_t count, int dim, double* out, const LinearSmoothing& o) {
    constexpr const char* fn = "smoothLinear";
    checkData(fn, data, count, dim, 3);
    checkIterations(fn, o.iterations);
    const std::size_t n = count, d = static_cast<std::size_t>(dim), m = n * d;
    std::vector<double> prev(data, data + m), next(m);
    for (int it = 0; it < o.iterations; ++it) {
        // EQ 59: P'_i = P_{i-1} / 4 + P_i / 2 + P_{i+1} / 4 (every estimate from the old values)
        for (std::size_t q = d; q + d < m; ++q) next[q] = 0.25 * prev[q - d] + 0.5 * prev[q] + 0.25 * prev[q + d];
        for (std::size_t k = 0; k < d; ++k) {
            const std::size_t first = k, last = m - d + k;
            if (o.closed) {
                next[first] = 0.25 * prev[last] + 0.5 * prev[first] + 0.25 * prev[first + d];
                next[last] = 0.25 * prev[last - d] + 0.5 * prev[last] + 0.25 * prev[first];
            } else {  // open: the ends have one neighbour and stay
                next[first] = prev[first];
                next[last] = prev[last];
            }
        }
        prev.swap(next);
    }
    std::copy(prev.begin(), prev.end(), out);
}

std::vector<double> smoothLinear(const std::vector<double>& signal, const LinearSmoothing& o) {
    std::vector<double> out(signal.size());
    smoothLinear(signal.data(), signal.size(), 1, out.data(), o);
    return out;
}
std::vector<glm::dvec2> smoothLinear(const std::vector<glm::dvec2>& points, const LinearSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec2, 2>(points);
    std::vector<double> out(flat.size());
    smoothLinear(flat.data(), points.size(), 2, out.data(), o);
    return unflatten<glm::dvec2, 2>(out);
}
std::vector<glm::dvec3> smoothLinear(const std::vector<glm::dvec3>& points, const LinearSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec3, 3>(points);
    std::vector<double> out(flat.size());
    smoothLinear(flat.data(), points.size(), 3, out.data(), o);
    return unflatten<glm::dvec3, 3>(out);
}

// ---- cubic ----------------------------------------------------------------------------------

namespace {

// Lagrange weights at t of the polynomial through nodes ts[0..m) (m = 3 or 4).
void lagrange(const double* ts, int m, double t, double* w) {
    for (int a = 0; a < m; ++a) {
        double num = 1.0, den = 1.0;
        for (int b = 0; b < m; ++b)
            if (b != a) {
                num *= t - ts[b];
                den *= ts[a] - ts[b];
            }
        w[a] = num / den;
    }
}

// The estimate of point i as a combination of other points: E_i = sum w_k P_{j_k}.
struct Stencil {
    int m = 0;  // 0: the point is kept (a fixed end)
    std::size_t j[4] = {0, 0, 0, 0};
    double w[4] = {0, 0, 0, 0};
};

}  // namespace

void smoothCubic(const double* data, std::size_t count, int dim, double* out, const CubicSmoothing& o) {
    constexpr const char* fn = "smoothCubic";
    checkData(fn, data, count, dim, 5);
    checkIterations(fn, o.iterations);
    if (o.ends != SmoothingEnds::Parabolic && o.ends != SmoothingEnds::Fixed)
        fail(fn, ": ends must be parabolic or fixed (got ", static_cast<int>(o.ends), ")");
    const double period = checkTimes(fn, o.times, count, o.closed, o.period);
    const std::size_t n = count, d = static_cast<std::size_t>(dim);
    const bool uniform = o.times.empty();
    // time of index i + off (off may reach past the ends of closed data)
    auto timeAt = [&](std::size_t i, long off) {
        const long r = static_cast<long>(i) + off;
        const long nn = static_cast<long>(n);
        const long wrapped = ((r % nn) + nn) % nn;
        const double base = uniform ? static_cast<double>(wrapped) : o.times[static_cast<std::size_t>(wrapped)];
        const double turns = static_cast<double>((r - wrapped) / nn);
        return base + turns * (uniform ? static_cast<double>(n) : period);
    };
    auto wrap = [&](std::size_t i, long off) {
        const long nn = static_cast<long>(n);
        return static_cast<std::size_t>(((static_cast<long>(i) + off) % nn + nn) % nn);
    };
    // Fill a stencil from offsets relative to i.
    auto make = [&](std::size_t i, std::initializer_list<long> offs) {
        Stencil s;
        double ts[4];
        for (long off : offs) {
            s.j[s.m] = wrap(i, off);
            ts[s.m] = timeAt(i, off);
            ++s.m;
        }
        lagrange(ts, s.m, timeAt(i, 0), s.w);
        return s;
    };
    std::vector<Stencil> st(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (o.closed || (i >= 2 && i + 2 < n)) {
            // EQ 60-62: the cubic through the two neighbours on each side, at P_i's time
            st[i] = make(i, {-2, -1, 1, 2});
        } else if (i == 1) {
            st[i] = make(i, {-1, 1, 2});  // Fig. 67: parabola through P_0, P_2, P_3
        } else if (i + 2 == n) {
            st[i] = make(i, {1, -1, -2});
        } else if (o.ends == SmoothingEnds::Parabolic) {
            // Fig. 68a: the end point from the parabola through its three neighbours
            st[i] = i == 0 ? make(i, {1, 2, 3}) : make(i, {-1, -2, -3});
        }  // else Fig. 68b: kept
    }
    const std::size_t m = n * d;
    std::vector<double> prev(data, data + m), next(m);
    for (int it = 0; it < o.iterations; ++it) {
        for (std::size_t i = 0; i < n; ++i) {
            const Stencil& s = st[i];
            for (std::size_t k = 0; k < d; ++k) {
                if (s.m == 0) {
                    next[i * d + k] = prev[i * d + k];
                    continue;
                }
                double e = 0.0;
                for (int a = 0; a < s.m; ++a) e += s.w[a] * prev[s.j[a] * d + k];
                next[i * d + k] = 0.5 * (prev[i * d + k] + e);  // averaged with the data point
            }
        }
        prev.swap(next);
    }
    // Lagrange weights at very uneven times (10 next to 1e100) are huge, and the data they
    // extrapolate can leave the double range: refused, not returned as Infinity.
    for (std::size_t i = 0; i < m; ++i)
        if (!std::isfinite(prev[i]))
            fail(fn, ": the smoothed points[", i / d, "] exceed the double range (times spaced too unevenly for "
                 "the data's size)");
    std::copy(prev.begin(), prev.end(), out);
}

std::vector<double> smoothCubic(const std::vector<double>& signal, const CubicSmoothing& o) {
    std::vector<double> out(signal.size());
    smoothCubic(signal.data(), signal.size(), 1, out.data(), o);
    return out;
}
std::vector<glm::dvec2> smoothCubic(const std::vector<glm::dvec2>& points, const CubicSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec2, 2>(points);
    std::vector<double> out(flat.size());
    smoothCubic(flat.data(), points.size(), 2, out.data(), o);
    return unflatten<glm::dvec2, 2>(out);
}
std::vector<glm::dvec3> smoothCubic(const std::vector<glm::dvec3>& points, const CubicSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec3, 3>(points);
    std::vector<double> out(flat.size());
    smoothCubic(flat.data(), points.size(), 3, out.data(), o);
    return unflatten<glm::dvec3, 3>(out);
}

// ---- convolution ------------------------------------------------------------------------------

void smoothConvolve(const double* data, std::size_t count, int dim, double* out, const ConvolutionSmoothing& o) {
    constexpr const char* fn = "smoothConvolve";
    checkData(fn, data, count, dim, 2);
    const ConvolutionSetup cs = setupConvolution(fn, count, o);
    // O(n x taps): refuse what would run for minutes rather than hang (1e10 taps is a few
    // seconds natively for uniform samples).
    {
        const double n = static_cast<double>(count), spacing = cs.steps.L / n;
        double taps = 2.0 * o.width / spacing + 2.0;
        if (!o.closed && o.edges != SmoothingEdges::Reflect) taps = std::min(taps, n);
        if (!(n * taps <= kMaxTaps))
            fail(fn, ": width ", o.width, " puts about ", std::floor(taps), " steps under the kernel at each of the ", count,
                 " samples; samples x steps must be at most ", kMaxTaps, " (narrow the kernel or smooth fewer samples)");
    }
    const Kernel& k = cs.kernel;
    const Steps& st = cs.steps;
    const std::size_t n = count, d = static_cast<std::size_t>(dim);

    // Uniform samples: every sample whose taps all lie inside the data sees the same
    // weights, G(k + 1/2) - G(k - 1/2) for |k| <= K, computed once.
    std::size_t interiorLo = 0, interiorHi = 0;  // [lo, hi): samples done by the fast loop
    const double Kd = std::ceil(o.width + 0.5) - 1.0;
    if (o.times.empty() && 2.0 * Kd + 1.0 <= static_cast<double>(n)) {
        const std::size_t K = static_cast<std::size_t>(Kd);
        std::vector<double> w(2 * K + 1);
        double sum = 0.0;
        for (std::size_t t = 0; t <= 2 * K; ++t) {
            const double off = static_cast<double>(t) - Kd;
            w[t] = k.area(off - 0.5, off + 0.5);
            sum += w[t];
        }
        for (double& v : w) v /= sum;
        interiorLo = K;
        interiorHi = n - K;
        // Flat index q = i * d + c: out[q] = sum_t w[t] data[q + (t - K) d], contiguous in q,
        // in blocks that stay in cache; the accumulation order per q is fixed (t ascending).
        const double* __restrict src = data;
        double* __restrict dst = out;
        const std::size_t qEnd = interiorHi * d;
        // Eight outputs at a time held in registers (no store per tap), the taps innermost.
        const std::size_t taps = 2 * K + 1, qBegin = interiorLo * d;
        const double* __restrict wp = w.data();
        std::size_t q = qBegin;
        for (; q + 8 <= qEnd; q += 8) {
            double a0 = 0, a1 = 0, a2 = 0, a3 = 0, a4 = 0, a5 = 0, a6 = 0, a7 = 0;
            const double* s = src + q - K * d;
            for (std::size_t t = 0; t < taps; ++t, s += d) {
                const double wt = wp[t];
                a0 += wt * s[0];
                a1 += wt * s[1];
                a2 += wt * s[2];
                a3 += wt * s[3];
                a4 += wt * s[4];
                a5 += wt * s[5];
                a6 += wt * s[6];
                a7 += wt * s[7];
            }
            dst[q] = a0;
            dst[q + 1] = a1;
            dst[q + 2] = a2;
            dst[q + 3] = a3;
            dst[q + 4] = a4;
            dst[q + 5] = a5;
            dst[q + 6] = a6;
            dst[q + 7] = a7;
        }
        for (; q < qEnd; ++q) {
            double a = 0;
            const double* s = src + q - K * d;
            for (std::size_t t = 0; t < taps; ++t, s += d) a += wp[t] * s[0];
            dst[q] = a;
        }
    }
    // Every other sample (edges, non-uniform times): areas of the kernel over each step.
    std::vector<std::pair<std::size_t, double>> areas;
    auto general = [&](std::size_t i) {
        areas.clear();
        sampleAreas(st, k, o.edges, o.closed, i, [&](std::size_t j, double a) { areas.emplace_back(j, a); });
        double sum = 0.0;
        for (const auto& a : areas) sum += a.second;
        for (std::size_t c = 0; c < d; ++c) {
            double acc = 0.0;
            for (const auto& a : areas) acc += a.second * data[a.first * d + c];
            out[i * d + c] = acc / sum;
        }
    };
    if (interiorHi > interiorLo) {
        for (std::size_t i = 0; i < interiorLo; ++i) general(i);
        for (std::size_t i = interiorHi; i < n; ++i) general(i);
    } else {
        for (std::size_t i = 0; i < n; ++i) general(i);
    }
}

std::vector<double> smoothConvolve(const std::vector<double>& signal, const ConvolutionSmoothing& o) {
    std::vector<double> out(signal.size());
    smoothConvolve(signal.data(), signal.size(), 1, out.data(), o);
    return out;
}
std::vector<glm::dvec2> smoothConvolve(const std::vector<glm::dvec2>& points, const ConvolutionSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec2, 2>(points);
    std::vector<double> out(flat.size());
    smoothConvolve(flat.data(), points.size(), 2, out.data(), o);
    return unflatten<glm::dvec2, 2>(out);
}
std::vector<glm::dvec3> smoothConvolve(const std::vector<glm::dvec3>& points, const ConvolutionSmoothing& o) {
    const std::vector<double> flat = flatten<glm::dvec3, 3>(points);
    std::vector<double> out(flat.size());
    smoothConvolve(flat.data(), points.size(), 3, out.data(), o);
    return unflatten<glm::dvec3, 3>(out);
}

// ---- kernels and weights --------------------------------------------------------------------

double kernelValue(SmoothingKernel kernel, double width, double u) {
    const Kernel k = makeKernel("kernelValue", kernel, width);
    if (std::isnan(u)) fail("kernelValue: u must not be NaN");
    return k.value(u);
}

double kernelIntegral(SmoothingKernel kernel, double width, double u) {
    const Kernel k = makeKernel("kernelIntegral", kernel, width);
    if (std::isnan(u)) fail("kernelIntegral: u must not be NaN");
    return k.integral(u);
}

std::vector<double> stepEdges(std::size_t count, const std::vector<double>& times, bool closed, double period) {
    constexpr const char* fn = "stepEdges";
    detail::requireCount(count, 2, fn, "count");
    const double p = checkTimes(fn, times, count, closed, period);
    const Steps st = makeSteps(count, times, closed, p);
    std::vector<double> e(count + 1);
    for (std::size_t j = 0; j <= count; ++j) e[j] = st.edge(j);
    return e;
}

StepWeights convolutionWeights(std::size_t count, std::size_t index, const ConvolutionSmoothing& o) {
    constexpr const char* fn = "convolutionWeights";
    detail::requireCount(count, 2, fn, "count");
    if (index >= count) fail(fn, ": index must be < count = ", count, " (got ", index, ")");
    const ConvolutionSetup cs = setupConvolution(fn, count, o);
    // Sparse: (sample, area) pieces, merged per sample (a copy of the data may add to a
    // sample more than once).
    std::vector<std::pair<std::size_t, double>> pieces;
    double sum = 0.0;
    sampleAreas(cs.steps, cs.kernel, o.edges, o.closed, index, [&](std::size_t j, double a) {
        pieces.emplace_back(j, a);
        sum += a;
    });
    std::sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    StepWeights r;
    for (const auto& p : pieces) {
        if (!r.indices.empty() && r.indices.back() == p.first) {
            r.weights.back() += p.second;
        } else {
            r.indices.push_back(p.first);
            r.weights.push_back(p.second);
        }
    }
    for (double& w : r.weights) w /= sum;
    return r;
}

}  // namespace inbetween
