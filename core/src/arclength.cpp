// Arc length by adaptive Gauss-Legendre quadrature, and the arc-length table. See
// arclength.hpp.
#include "inbetween/arclength.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

namespace {

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (EQ 40), as symmetric pairs.
// Fig. 36 prints the first weight as .2966242247; the correct value is 0.2955242247...
constexpr double kNode[5] = {0.1488743389816312108848, 0.4333953941292471907993,
                             0.6794095682990244062343, 0.8650633666889845107321,
                             0.9739065285171717200779};
constexpr double kWeight[5] = {0.2955242247147528701739, 0.2692667193099963550912,
                               0.2190863625159820439955, 0.1494513491505805931458,
                               0.0666713443086881375936};

// The integrand |dP/dt| of every segment in its local t (EQ 31-33): the derivative's
// power coefficients, evaluated by Horner. (EQ 34-35 square this into a quartic for a 2D
// cubic; evaluating P' directly is the same number, keeps z and works for any degree.)
// A view over coefficients owned elsewhere (a local vector, or the table's member).
struct Speed {
    const dvec3* coeffs;
    int degree;
    const double* breaks;

    double local(int s, double t) const {
        const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
        dvec3 r = c[degree];
        for (int k = degree - 1; k >= 0; --k) r = r * t + c[k];
        return glm::length(r);
    }
    // |dP/du| at local t of segment s.
    double perU(int s, double t) const { return local(s, t) / (breaks[s + 1] - breaks[s]); }
    // Integral of |dP/dt| over local [a, b] of segment s: 10-point rule (EQ 41-43).
    double gauss(int s, double a, double b) const {
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        double sum = 0.0;
        for (int i = 0; i < 5; ++i) {
            const double dx = half * kNode[i];
            sum += kWeight[i] * (local(s, mid + dx) + local(s, mid - dx));
        }
        return sum * half;
    }
};

}  // namespace

namespace detail {
// Power coefficients of dP/dt for every segment (degree - 1 each, at least one).
std::vector<dvec3> derivativeCoefficients(const Curve& c, int& degree) {
    degree = std::max(c.degree() - 1, 0);
    std::vector<dvec3> out;
    out.reserve(static_cast<std::size_t>(c.segments()) * (degree + 1));
    for (int s = 0; s < c.segments(); ++s) {
        const auto a = c.powerCoefficients(s);
        for (int k = 0; k <= degree; ++k)
            out.push_back(k + 1 < static_cast<int>(a.size()) ? double(k + 1) * a[k + 1] : dvec3(0.0));
    }
    return out;
}
}  // namespace detail

namespace {

// Adaptive subdivision (Fig. 36, with its errata fixed): a panel is accepted when its
// 10-point rule agrees with the sum over its halves, but never before `minDepth` splits of
// its segment (Fig. 35c: a coarse panel can agree with its halves by chance) and never
// below round-off. `accept(s, a, mid, b, left, right)` sees each accepted panel in order.
struct Adaptive {
    const Speed& speed;
    int minDepth, maxDepth;
    double errorSum = 0.0;
    int panels = 0;
    long budget = 1L << 22;  // evaluation budget: a pathological curve still terminates

    template <class Accept>
    double run(int s, double a, double b, double whole, double tol, int depth, Accept& accept) {
        const double mid = 0.5 * (a + b);
        const double left = speed.gauss(s, a, mid), right = speed.gauss(s, mid, b);
        budget -= 2;
        const double diff = std::fabs(whole - (left + right));
        const double roundoff = 64.0 * std::numeric_limits<double>::epsilon() * std::fabs(left + right);
        const bool small = diff <= tol || diff <= roundoff;
        if (depth >= minDepth && (small || depth >= maxDepth || budget <= 0 || !(mid > a && mid < b))) {
            errorSum += diff;
            ++panels;
            accept(s, a, mid, b, left, right);
            return left + right;
        }
        return run(s, a, mid, left, 0.5 * tol, depth + 1, accept) +
               run(s, mid, b, right, 0.5 * tol, depth + 1, accept);
    }
};

void checkOptions(const IntegrationOptions& o, const char* fn) {
    detail::requirePositive(o.tolerance, fn, "tolerance");
    if (o.minDepth < 0 || o.minDepth > 20) fail(fn, ": minDepth must lie in [0, 20] (got ", o.minDepth, ")");
    if (o.maxDepth < o.minDepth || o.maxDepth > 60)
        fail(fn, ": maxDepth must lie in [minDepth, 60] (got ", o.maxDepth, ")");
}

// A piece of [u1, u2] inside one segment, in that segment's local t.
struct Piece {
    int segment;
    double a, b;     // local t
    double width;    // in u
};

std::vector<Piece> piecesOf(const Curve& c, double u1, double u2) {
    std::vector<Piece> out;
    const auto& br = c.breakpoints();
    const int s1 = c.segmentAt(u1), s2 = c.segmentAt(u2);
    for (int s = s1; s <= s2; ++s) {
        const double lo = std::max(u1, br[s]), hi = std::min(u2, br[s + 1]);
        if (!(hi > lo)) continue;
        const double h = br[s + 1] - br[s];
        out.push_back({s, (lo - br[s]) / h, (hi - br[s]) / h, hi - lo});
    }
    return out;
}

// Integrates every piece adaptively to relative `tol`; returns the length.
template <class Accept>
double integrate(const Speed& speed, const std::vector<Piece>& pieces, const IntegrationOptions& o,
                 Adaptive& ad, double& absTol, Accept& accept) {
    double coarse = 0.0, width = 0.0;
    std::vector<double> first(pieces.size());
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
        total += ad.run(p.segment, p.a, p.b, first[i], absTol * p.width / width, 0, accept);
    }
    return total;
}

}  // namespace

LengthResult arcLength(const Curve& curve, double u1, double u2, const IntegrationOptions& options) {
    checkOptions(options, "arcLength");
    u1 = curve.checkParameter(u1, "u1");
    u2 = curve.checkParameter(u2, "u2");
    const double sign = u2 < u1 ? -1.0 : 1.0;
    if (u2 < u1) std::swap(u1, u2);
    LengthResult r;
    if (u1 == u2) return r;
    int degree = 0;
    const auto coeffs = detail::derivativeCoefficients(curve, degree);
    const Speed speed{coeffs.data(), degree, curve.breakpoints().data()};
    Adaptive ad{speed, options.minDepth, options.maxDepth};
    double absTol = 0.0;
    auto ignore = [](int, double, double, double, double, double) {};
    r.length = sign * integrate(speed, piecesOf(curve, u1, u2), options, ad, absTol, ignore);
    r.errorEstimate = ad.errorSum;
    r.panels = ad.panels;
    return r;
}

double length(const Curve& curve, const IntegrationOptions& options) {
    return arcLength(curve, curve.uMin(), curve.uMax(), options).length;
}

// ---- ArcLengthTable ----------------------------------------------------------------

ArcLengthTable::ArcLengthTable(const Curve& curve, const ArcLengthTableOptions& options)
    : curve_(curve), method_(options.method) {
    const char* fn = "ArcLengthTable";
    detail::requirePositive(options.tolerance, fn, "tolerance");
    if (method_ != TableMethod::Adaptive && method_ != TableMethod::ForwardDifference)
        fail(fn, ": method must be Adaptive or ForwardDifference");
    if (method_ == TableMethod::ForwardDifference && (options.samples < 1 || options.samples > 10000000))
        fail(fn, ": samples must lie in [1, 10000000] (got ", options.samples, ")");

    // The exact structure: adaptive subdivision points over the whole domain.
    speedCoeffs_ = detail::derivativeCoefficients(curve_, speedDegree_);
    const Speed speed{speedCoeffs_.data(), speedDegree_, curve_.breakpoints().data()};
    IntegrationOptions io;
    io.tolerance = options.tolerance;
    Adaptive ad{speed, io.minDepth, io.maxDepth};
    const auto& br = curve_.breakpoints();
    nodeU_.push_back(curve_.uMin());
    nodeS_.push_back(0.0);
    nodeSpeed_.push_back(speed.perU(0, 0.0));
    double cumulative = 0.0;
    auto record = [&](int s, double, double mid, double b, double left, double right) {
        const double h = br[s + 1] - br[s];
        const double umid = br[s] + h * mid, ub = (b == 1.0) ? br[s + 1] : br[s] + h * b;
        nodeSegment_.push_back(s);
        nodeU_.push_back(umid);
        nodeS_.push_back(cumulative + left);
        nodeSpeed_.push_back(speed.perU(s, mid));
        nodeSegment_.push_back(s);
        nodeU_.push_back(ub);
        nodeS_.push_back(cumulative + left + right);
        nodeSpeed_.push_back(speed.perU(s, b));
        cumulative += left + right;
    };
    total_ = integrate(speed, piecesOf(curve_, curve_.uMin(), curve_.uMax()), io, ad, absTol_, record);
    total_ = cumulative;
    error_ = ad.errorSum;

    if (method_ == TableMethod::Adaptive) {
        entries_.reserve(nodeU_.size());
        for (std::size_t i = 0; i < nodeU_.size(); ++i) entries_.push_back({nodeU_[i], nodeS_[i]});
    } else {
        // Fig. 34: equal steps of u, each entry the running sum of chord lengths.
        const int n = options.samples;
        const double lo = curve_.uMin(), hi = curve_.uMax();
        entries_.reserve(static_cast<std::size_t>(n) + 1);
        dvec3 prev = curve_.point(lo);
        double s = 0.0;
        entries_.push_back({lo, 0.0});
        for (int k = 1; k <= n; ++k) {
            const double u = k == n ? hi : lo + (hi - lo) * k / n;
            const dvec3 p = curve_.point(u);
            s += glm::length(p - prev);
            prev = p;
            entries_.push_back({u, s});
        }
    }
}

double ArcLengthTable::interpolate(double u) const {
    u = curve_.checkParameter(u);
    // EQ 37-38 for any spacing: the entry at or below u, then linear interpolation.
    auto it = std::upper_bound(entries_.begin(), entries_.end(), u,
                               [](double v, const ArcLengthEntry& e) { return v < e.u; });
    std::size_t i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - entries_.begin() - 1, 0));
    if (i + 1 >= entries_.size()) return entries_.back().s;
    const auto& a = entries_[i];
    const auto& b = entries_[i + 1];
    return a.s + (u - a.u) / (b.u - a.u) * (b.s - a.s);
}

int ArcLengthTable::nodeBelowU(double u) const {
    const auto it = std::upper_bound(nodeU_.begin(), nodeU_.end(), u);
    const int k = static_cast<int>(it - nodeU_.begin()) - 1;
    return std::min(std::max(k, 0), static_cast<int>(nodeU_.size()) - 2);
}

// Exact length from node k to u (u inside node interval k): one 10-point rule over a part
// of a panel that the adaptive integration accepted.
double ArcLengthTable::exactFromNode(int k, double u) const {
    const int s = nodeSegment_[k];
    const auto& br = curve_.breakpoints();
    const double h = br[s + 1] - br[s];
    const Speed speed{speedCoeffs_.data(), speedDegree_, br.data()};
    return nodeS_[k] + speed.gauss(s, (nodeU_[k] - br[s]) / h, (u - br[s]) / h);
}

double ArcLengthTable::distance(double u) const {
    u = curve_.checkParameter(u);
    return exactFromNode(nodeBelowU(u), u);
}

double ArcLengthTable::parameter(double s) const {
    if (!std::isfinite(s)) fail("ArcLengthTable: s must be finite (got ", s, ")");
    const double slack = 1e-12 * std::max(total_, curve_.sizeScale());
    if (s < -slack || s > total_ + slack)
        fail("ArcLengthTable: s must lie in [0, length = ", total_, "] (got ", s, ")");
    s = std::min(std::max(s, 0.0), total_);
    const int last = static_cast<int>(nodeU_.size()) - 1;
    if (s <= 0.0) return nodeU_.front();
    if (s >= total_) return nodeU_[last];

    // Binary search: node interval k with nodeS_[k] <= s < nodeS_[k + 1].
    const auto it = std::upper_bound(nodeS_.begin(), nodeS_.end(), s);
    const int k = std::min(std::max(static_cast<int>(it - nodeS_.begin()) - 1, 0), last - 1);
    double lo = nodeU_[k], hi = nodeU_[k + 1];
    const double s0 = nodeS_[k], ds = nodeS_[k + 1] - s0;
    if (!(ds > 0.0)) return lo;

    // First guess: cubic Hermite interpolation of the inverse u(s) with du/ds = 1/speed at
    // the nodes (EQ 39 is its linear special case, used when a speed vanishes).
    const double x = (s - s0) / ds, du = hi - lo;
    double u = lo + x * du;
    const double v0 = nodeSpeed_[k], v1 = nodeSpeed_[k + 1];
    if (v0 > 0.0 && v1 > 0.0) {
        const double m0 = ds / v0, m1 = ds / v1;  // du/dx at the ends
        const double x2 = x * x, x3 = x2 * x;
        const double h = (2 * x3 - 3 * x2 + 1) * lo + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * hi +
                         (x3 - x2) * m1;
        if (h > lo && h < hi) u = h;
    }

    // Safeguarded Newton on F(u) = exact length(uMin, u) - s: the bracket [lo, hi] shrinks
    // with every evaluation, and a step leaving it becomes a bisection.
    const int seg = nodeSegment_[k];
    const auto& br = curve_.breakpoints();
    const Speed speed{speedCoeffs_.data(), speedDegree_, br.data()};
    const double a = br[seg], h = br[seg + 1] - a;
    for (int iter = 0; iter < 200; ++iter) {
        const double F = exactFromNode(k, u) - s;
        if (std::fabs(F) <= absTol_) return u;
        if (F < 0.0) lo = u; else hi = u;
        const double v = speed.perU(seg, (u - a) / h);
        double next = v > 0.0 ? u - F / v : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == u || hi - lo <= 4 * std::numeric_limits<double>::epsilon() * std::fabs(u)) return next;
        u = next;
    }
    return u;
}

void ArcLengthTable::parameters(const double* s, std::size_t n, double* out) const {
    if (n > 0 && (s == nullptr || out == nullptr)) fail("ArcLengthTable: s and out must not be null");
    for (std::size_t i = 0; i < n; ++i) out[i] = parameter(s[i]);
}

namespace {
void checkFraction(double f) {
    if (!(std::isfinite(f) && f >= -1e-12 && f <= 1.0 + 1e-12))
        fail("ArcLengthTable: fraction must lie in [0, 1] (got ", f, ")");
}
}  // namespace

double ArcLengthTable::parameterAtFraction(double fraction) const {
    checkFraction(fraction);
    return parameter(std::min(std::max(fraction, 0.0), 1.0) * total_);
}

glm::dvec3 ArcLengthTable::pointAt(double s) const { return curve_.point(parameter(s)); }

glm::dvec3 ArcLengthTable::pointAtFraction(double fraction) const {
    return curve_.point(parameterAtFraction(fraction));
}

std::vector<double> ArcLengthTable::spacedParameters(int n) const {
    if (n < 2 || n > 100000000) fail("ArcLengthTable: n must lie in [2, 100000000] (got ", n, ")");
    std::vector<double> u(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) u[i] = parameter(total_ * i / (n - 1));
    u.front() = curve_.uMin();
    u.back() = curve_.uMax();
    return u;
}

std::vector<glm::dvec3> ArcLengthTable::spacedPoints(int n) const {
    const auto us = spacedParameters(n);
    std::vector<dvec3> p(us.size());
    for (std::size_t i = 0; i < us.size(); ++i) p[i] = curve_.point(us[i]);
    return p;
}

}  // namespace inbetween
