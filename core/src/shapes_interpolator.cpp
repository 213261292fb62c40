// SPDX-License-Identifier: MIT
// ShapeInterpolator: key shapes associated (shapes.cpp), moved over time by the key splines
// (shapes_time.cpp), with moving point constraints (Fig. 80).
#include "inbetween/shapes.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "check.hpp"
#include "constants.hpp"
#include "shapes_internal.hpp"

namespace inbetween {

namespace {

using detail::fail;
using detail::kPi;

// Wendland's C2 kernel (positive definite in up to 3 dimensions).
double wendland(double r) {
    if (r >= 1.0) return 0.0;
    const double a = 1.0 - r;
    return a * a * a * a * (4.0 * r + 1.0);
}

}  // namespace

using namespace detail;

ShapeInterpolator::ShapeInterpolator(const std::vector<KeyShape>& shapes, const ShapeInterpolatorOptions& o)
    : spline_(o.spline), pinRadius_(o.pinRadius) {
    constexpr const char* fn = "shapeInterpolator";
    validateKeyShapes(shapes, fn);
    const std::size_t K = shapes.size();
    times_ = keyTimes(o.times, K, fn);
    if (!(std::isfinite(pinRadius_) && pinRadius_ > 0.0 && pinRadius_ <= 1.0))
        fail(fn, ": options.pinRadius must be in (0, 1] (got ", pinRadius_, ")");
    checkSpline(spline_, fn);
    assoc_ = associateKeyShapes(shapes, o.association, fn);
    if (spline_ == ShapeSpline::Natural) natural_ = naturalMatrix(times_);

    // Mean normalized arc length of the keys at each common vertex (pins' distances).
    const std::size_t N = assoc_.size();
    sigma_.assign(N, 0.0);
    std::vector<double> acc(N);
    for (std::size_t k = 0; k < K; ++k) {
        const auto& P = assoc_.keys[k];
        acc[0] = 0.0;
        for (std::size_t i = 1; i < N; ++i) acc[i] = acc[i - 1] + glm::length(P[i] - P[i - 1]);
        const double L = acc[N - 1] + (assoc_.closed ? glm::length(P[0] - P[N - 1]) : 0.0);
        for (std::size_t i = 0; i < N; ++i) sigma_[i] += acc[i] / L / static_cast<double>(K);
    }
}

std::size_t ShapeInterpolator::commonIndex(std::size_t shape, std::size_t vertex) const {
    constexpr const char* fn = "ShapeInterpolator.commonIndex";
    if (shape >= keyCount()) fail(fn, ": shape must be < ", keyCount(), " (got ", shape, ")");
    const auto& orig = assoc_.original[shape];
    for (std::size_t i = 0; i < orig.size(); ++i)
        if (orig[i] == static_cast<int>(vertex)) return i;
    fail(fn, ": vertex must be a vertex of shapes[", shape, "] (got ", vertex, ")");
}

void ShapeInterpolator::setPins(const std::vector<MovingPoint>& pins) {
    constexpr const char* fn = "ShapeInterpolator.setPins";
    const std::size_t N = vertexCount();
    for (std::size_t p = 0; p < pins.size(); ++p) {
        const MovingPoint& q = pins[p];
        if (q.index >= N) fail(fn, ": pins[", p, "].index must be < ", N, " (got ", q.index, ")");
        for (std::size_t r = 0; r < p; ++r)
            if (pins[r].index == q.index) fail(fn, ": pins[", p, "].index pins the same vertex as pins[", r, "] (", q.index, ")");
        if (q.times.empty()) fail(fn, ": pins[", p, "] needs at least 1 path key (got 0)");
        if (q.times.size() != q.positions.size())
            fail(fn, ": pins[", p, "] has ", q.times.size(), " times but ", q.positions.size(), " positions");
        const std::string arg = "pins[" + std::to_string(p) + "].times";
        checkTimes(q.times, fn, arg.c_str());
        for (std::size_t j = 0; j < q.positions.size(); ++j) {
            if (!std::isfinite(q.positions[j].x) || !std::isfinite(q.positions[j].y))
                fail(fn, ": pins[", p, "].positions[", j, "] has a NaN or infinite coordinate");
            if (!(std::fabs(q.positions[j].x) <= kMaxCoordinate && std::fabs(q.positions[j].y) <= kMaxCoordinate))
                fail(fn, ": pins[", p, "].positions[", j, "] must have coordinates within +-", kMaxCoordinateText,
                     " (got (", q.positions[j].x, ", ", q.positions[j].y, "))");
        }
    }
    const std::size_t m = pins.size();
    auto dist = [&](std::size_t i, std::size_t j) {
        const double d = std::fabs(sigma_[i] - sigma_[j]);
        return assoc_.closed ? std::sin(kPi * std::min(d, 1.0 - d)) / kPi : d;  // chord on the circle
    };
    // Kernel matrix of the pins (SPD: Wendland's kernel on points of a line or a circle).
    std::vector<double> L(m * m, 0.0);
    for (std::size_t a = 0; a < m; ++a)
        for (std::size_t b = 0; b <= a; ++b) {
            double v = wendland(dist(pins[a].index, pins[b].index) / pinRadius_);
            for (std::size_t c = 0; c < b; ++c) v -= L[a * m + c] * L[b * m + c];
            if (a == b) {
                if (!(v > 1e-10))
                    fail(fn, ": pins[", a, "] is too close to another pin to be met independently ",
                         "(kernel matrix singular): move it or lower options.pinRadius");
                L[a * m + a] = std::sqrt(v);
            } else {
                L[a * m + b] = v / L[b * m + b];
            }
        }
    std::vector<PinState> state(m);
    for (std::size_t p = 0; p < m; ++p) {
        if (spline_ == ShapeSpline::Natural) state[p].weights = naturalMatrix(pins[p].times);
        for (std::size_t i = 0; i < N; ++i) {
            const double w = wendland(dist(i, pins[p].index) / pinRadius_);
            if (w > 0.0) state[p].support.emplace_back(i, w);
        }
    }
    pins_ = pins;
    pinState_ = std::move(state);
    cholesky_ = std::move(L);
}

void ShapeInterpolator::weightsAt(double t, std::vector<double>& w) const {
    splineWeights(times_, spline_, natural_, t, w);
}

std::vector<glm::dvec2> ShapeInterpolator::at(double t) const {
    std::vector<glm::dvec2> out(vertexCount());
    at(t, out.data());
    return out;
}

void ShapeInterpolator::at(double t, glm::dvec2* out) const {
    constexpr const char* fn = "ShapeInterpolator.at";
    t = clampTime(times_, t, fn);
    std::vector<double> w;
    weightsAt(t, w);
    const std::size_t N = vertexCount();
    std::fill(out, out + N, glm::dvec2(0.0));
    for (std::size_t k = 0; k < w.size(); ++k) {
        if (w[k] == 0.0) continue;
        const double wk = w[k];
        const glm::dvec2* P = assoc_.keys[k].data();
        for (std::size_t i = 0; i < N; ++i) out[i] += wk * P[i];
    }
    const std::size_t m = pins_.size();
    if (m == 0) return;
    // Displacements the pins need, then kernel weights c with W c = d (W = L L^T).
    std::vector<glm::dvec2> c(m), target(m, glm::dvec2(0.0));
    std::vector<double> pw;
    for (std::size_t p = 0; p < m; ++p) {
        const MovingPoint& q = pins_[p];
        const double tp = std::min(q.times.back(), std::max(q.times.front(), t));
        splineWeights(q.times, spline_, pinState_[p].weights, tp, pw);
        for (std::size_t j = 0; j < pw.size(); ++j) target[p] += pw[j] * q.positions[j];
        c[p] = target[p] - out[q.index];
    }
    const double* L = cholesky_.data();
    for (std::size_t a = 0; a < m; ++a) {
        for (std::size_t b = 0; b < a; ++b) c[a] -= L[a * m + b] * c[b];
        c[a] /= L[a * m + a];
    }
    for (std::size_t a = m; a-- > 0;) {
        for (std::size_t b = a + 1; b < m; ++b) c[a] -= L[b * m + a] * c[b];
        c[a] /= L[a * m + a];
    }
    for (std::size_t p = 0; p < m; ++p)
        for (const auto& sw : pinState_[p].support) out[sw.first] += sw.second * c[p];
    // W c = d meets every pin exactly, but in floating point each pinned vertex carries the
    // round-off of the displacements it is summed from, which scale with the largest of them
    // (a pin on a vertex 1e22 out perturbs a pin at 10 by ~1e6) and with the kernel matrix's
    // condition (pins nearly coincident in arc length). The pinned vertices are set to their
    // targets; the others keep the smooth field.
    for (std::size_t p = 0; p < m; ++p) out[pins_[p].index] = target[p];
}
}  // namespace inbetween
