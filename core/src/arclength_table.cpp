// SPDX-License-Identifier: MIT
// ArcLengthTable (arclength.hpp): the table of (u, s) entries, distance(u), and parameter(s)
// from certified pieces of equal length or, where a piece fails, through the node intervals.
#include "inbetween/arclength.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "check.hpp"
#include "constants.hpp"
#include "poly.hpp"
#include "quadrature.hpp"
#include "simd.hpp"

namespace inbetween {

using detail::fail;
using glm::dvec3;
using namespace quadrature;
using poly::ChebyshevFit;
using poly::estrin10;
using poly::estrin7;
using poly::horner;
using poly::horner2;

// Inside one node interval [u_k, u_k+1] the exact length from u_k is kept as a polynomial:
// the speed's Legendre series from its values at the 10 Gauss nodes of the interval
// (exact discrete transform for degree <= 9), integrated term by term. Its value at the
// interval's end is the 10-point rule itself, and it is checked at build time against the
// 10-point rule over partial intervals; intervals that fail are split. distance(u) and
// the Newton iteration of parameter(s) evaluate it by Horner (poly.hpp): no square root per query.

namespace {

constexpr int kQ = 11;  // coefficients of the integrated series (degree 10)

// Pieces of u(s) (see buildPieces): degree 7, by Estrin's scheme.
constexpr int kPieceDegree = 7;
constexpr int kPieceCoeffs = kPieceDegree + 1;

// Safeguarded Newton on F(y) = q(y) - target, q a node interval's length polynomial, from
// the first guess y: the bracket [lo, hi] shrinks at every evaluation and a step that would
// leave it becomes a bisection. Stops at |F| <= stop.
double solveLength(const double* q, double target, double y, double stop) {
    double lo = -1.0, hi = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
        double F, slope;
        horner2<kQ>(q, y, F, slope);
        F -= target;
        if (std::fabs(F) <= stop) break;
        if (F < 0.0) lo = y; else hi = y;
        double next = slope > 0.0 ? y - F / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (next == y) break;
        y = next;
    }
    return y;
}

}  // namespace

// What the build steps hand on: the speed over speedCoeffs_, and step 1's accepted half
// panels (Fig. 36) with the entries they give.
struct ArcLengthTable::Build {
    Speed speed;
    struct Half {
        int s;
        double a, b;
    };
    std::vector<Half> halves;
    std::vector<ArcLengthEntry> adaptiveEntries;
};

namespace {
// u at local t of segment s (exactly the breakpoint at t = 1).
double uAt(const std::vector<double>& br, int s, double t) {
    return t == 1.0 ? br[s + 1] : br[s] + (br[s + 1] - br[s]) * t;
}
}  // namespace

ArcLengthTable::ArcLengthTable(const Curve& curve, const ArcLengthTableOptions& options)
    : curve_(curve), method_(options.method) {
    const char* fn = "ArcLengthTable";
    detail::requirePositive(options.tolerance, fn, "tolerance");
    if (options.tolerance > 1.0) fail(fn, ": tolerance (relative) must be <= 1 (got ", options.tolerance, ")");
    if (method_ != TableMethod::Adaptive && method_ != TableMethod::ForwardDifference)
        fail(fn, ": method must be Adaptive or ForwardDifference");
    if (method_ == TableMethod::ForwardDifference && (options.samples < 1 || options.samples > 10000000))
        fail(fn, ": samples must lie in [1, 10000000] (got ", options.samples, ")");

    derivativeCoefficients(curve_, speedDegree_, speedCoeffs_);
    Build build{Speed{speedCoeffs_.data(), speedDegree_, curve_.breakpoints().data(), curve_.dim() <= 2}, {}, {}};
    if (curve_.basis() == Curve::Basis::Bezier) build.speed.bezier = &curve_;
    integrateDomain(options.tolerance, build);
    buildNodeIntervals(build);
    buildPieces();
    buildEntries(options, std::move(build.adaptiveEntries));
}

// 1. Adaptive integration over the whole domain; its accepted half panels (Fig. 36).
void ArcLengthTable::integrateDomain(double tolerance, Build& build) {
    const auto& br = curve_.breakpoints();
    const Speed& speed = build.speed;
    IntegrationOptions io;
    // As for arcLength(): a tolerance below 64 ulps acts as 64 ulps (below it the checks of
    // step 2 would only compare round-off, and split without end).
    const double eps = std::numeric_limits<double>::epsilon();
    io.tolerance = std::max(tolerance, kMinTolerance);
    Adaptive ad{speed, io.minDepth, io.maxDepth};
    auto& halves = build.halves;
    auto& adaptiveEntries = build.adaptiveEntries;
    adaptiveEntries.push_back({curve_.uMin(), 0.0});
    double cumulative = 0.0;
    auto record = [&](int s, double a, double mid, double b, double left, double right) {
        halves.push_back({s, a, mid});
        halves.push_back({s, mid, b});
        adaptiveEntries.push_back({uAt(br, s, mid), cumulative + left});
        adaptiveEntries.push_back({uAt(br, s, b), cumulative + left + right});
        // Same rounding as the entry just stored: `cumulative += left + right`
        // rounds differently and could make the next entry's s 1 ulp smaller (non-monotone).
        cumulative = adaptiveEntries.back().s;
    };
    integrate(speed, piecesOf(curve_, speed, curve_.uMin(), curve_.uMax()), io, ad, absTol_, record);
    error_ = ad.errorSum;
    absTol_ = std::max(absTol_, kMinTolerance * cumulative);  // the sum, not the coarse estimate
    // Newton off the pieces stops this close, as close as the pieces' own data: so where a
    // certified piece meets one that is not, u(s) does not step back by up to tol / speed.
    refineStop_ = std::max(1e-4 * absTol_, 16.0 * eps * cumulative);
}

// 2. Node intervals, each with its length polynomial (checked against the 10-point rule
// over partial intervals to a quarter of the tolerance) and, where it can be had, its
// inverse u(s): Chebyshev interpolation at 11 points of solutions found by Newton,
// checked to reproduce the length polynomial to a quarter of the tolerance. An interval
// failing either check is split; the inverse alone is given up after 6 splits (next to
// a stop u(s) has a square-root shape), and those intervals start Newton from a Hermite
// guess instead.
namespace {

// Sum of |coefficients| of segment s's P' (local t in [0, 1]): the scale of the round-off in
// one evaluation of |P'|, which cancellation can leave far above |P'| itself.
double speedScale(const quadrature::Speed& speed, int s) {
    if (speed.bezier) return 0.0;
    const glm::dvec3* c = speed.coeffs + static_cast<std::size_t>(s) * (speed.degree + 1);
    double sum = 0.0;
    for (int k = 0; k <= speed.degree; ++k) sum += std::fabs(c[k].x) + std::fabs(c[k].y) + std::fabs(c[k].z);
    return sum;
}

}  // namespace

void ArcLengthTable::buildNodeIntervals(const Build& build) {
    const auto& br = curve_.breakpoints();
    const Speed& speed = build.speed;
    const double eps = std::numeric_limits<double>::epsilon();
    const double width = curve_.uMax() - curve_.uMin();
    nodeU_.push_back(curve_.uMin());
    nodeS_.push_back(0.0);
    double s0 = 0.0;
    struct Interval { int s; double a, b; int splits; };
    std::vector<Interval> stack;
    for (auto it = build.halves.rbegin(); it != build.halves.rend(); ++it) stack.push_back({it->s, it->a, it->b, 0});
    while (!stack.empty()) {
        const Interval iv = stack.back();
        stack.pop_back();
        const double mid = 0.5 * (iv.a + iv.b), half = 0.5 * (iv.b - iv.a);
        const double h = br[iv.s + 1] - br[iv.s];
        const bool splittable = half * h > 1e-9 * width && mid > iv.a && mid < iv.b;
        auto split = [&] {
            stack.push_back({iv.s, mid, iv.b, iv.splits + 1});
            stack.push_back({iv.s, iv.a, mid, iv.splits + 1});
        };
        double f[10];
        for (int i = 0; i < 5; ++i) {
            f[4 - i] = speed.local(iv.s, mid - half * kNode[i]);
            f[5 + i] = speed.local(iv.s, mid + half * kNode[i]);
        }
        double q[kQ];
        poly::integratedLegendreSeries(f, half, kNode, kWeight, q);  // in local t; |dP/dt| dt = |dP/du| du
        // Its share of a quarter of the tolerance, but not below the round-off of the values
        // compared (~eps of the interval's length for either).
        double size = 0.0;
        for (double c : q) size += std::fabs(c);
        const double budget = std::max({0.25 * absTol_ * std::max(half * 2 * h / width, 1e-3), 64.0 * eps * size,
                                        64.0 * eps * speedScale(speed, iv.s) * 2.0 * half});
        bool ok = true;
        for (double y : {-0.75, -0.4, -0.1, 0.2, 0.55, 0.85}) {
            const double exact = speed.gauss(iv.s, iv.a, mid + half * y);
            if (std::fabs(horner<kQ>(q, y) - exact) > budget) { ok = false; break; }
        }
        if (!ok && splittable) { split(); continue; }

        const double ds = horner<kQ>(q, 1.0);
        double inverse[kQ] = {};
        bool invertible = ds > 0.0;
        if (invertible) {
            static const ChebyshevFit<kQ> fit(false);
            double ys[kQ];
            for (int j = 0; j < kQ; ++j)
                ys[j] = solveLength(q, ds * 0.5 * (fit.z[j] + 1.0), fit.z[j], 1e-4 * absTol_);  // data: tight
            fit.apply(ys, inverse);
            for (double z : {-0.999, -0.95, -0.8, -0.6, -0.35, -0.1, 0.1, 0.35, 0.6, 0.8, 0.95, 0.999}) {
                const double y = std::min(std::max(estrin10(inverse, z), -1.0), 1.0);
                if (!(std::fabs(estrin10(q, y) - ds * 0.5 * (z + 1.0)) <= 0.25 * absTol_)) { invertible = false; break; }
            }
            if (!invertible && splittable && iv.splits < 6) { split(); continue; }
        }
        nodePoly_.insert(nodePoly_.end(), q, q + kQ);
        nodeInverse_.insert(nodeInverse_.end(), inverse, inverse + kQ);
        nodeHasInverse_.push_back(invertible);
        nodeSegment_.push_back(iv.s);
        s0 += ds;
        nodeU_.push_back(uAt(br, iv.s, iv.b));
        nodeS_.push_back(s0);
    }
    total_ = s0;
    nodeSpeed_.resize(nodeU_.size());
    for (std::size_t k = 0; k < nodeU_.size(); ++k) {
        const int s = k < nodeSegment_.size() ? nodeSegment_[k] : nodeSegment_.back();
        nodeSpeed_[k] = speed.perU(s, (nodeU_[k] - br[s]) / (br[s + 1] - br[s]));
    }
}

// 3. The entries the user sees.
void ArcLengthTable::buildEntries(const ArcLengthTableOptions& options, std::vector<ArcLengthEntry> adaptiveEntries) {
    if (method_ == TableMethod::Adaptive) {
        entries_ = std::move(adaptiveEntries);
    } else {
        // Fig. 34: equal steps of u, each entry the running sum of chord lengths.
        const int n = options.samples;
        const double lo = curve_.uMin(), hi = curve_.uMax();
        entries_.reserve(static_cast<std::size_t>(n) + 1);
        dvec3 prev = curve_.point(lo);
        double s = 0.0;
        entries_.push_back({lo, 0.0});
        for (int i = 1; i <= n; ++i) {
            const double u = i == n ? hi : lo + (hi - lo) * i / n;
            const dvec3 p = curve_.point(u);
            s += glm::length(p - prev);
            prev = p;
            entries_.push_back({u, s});
        }
    }
}

// ---- Pieces of equal length: u(s) in O(1) -------------------------------------------------
//
// parameter(s) through the node intervals needs a search (bucket, then a walk), the
// interval's inverse polynomial and a check of it against the length polynomial. The pieces
// take all three out of the common path: the length is cut into `count` pieces of equal
// length, so s * count / L gives the piece, and on each piece u(s) is one degree-7
// polynomial, the interpolant at the 8 Chebyshev-Lobatto points (the piece's ends included,
// so neighbours meet) of the exact inverse. A piece is used only where it is certified:
//
//   e(x) = distance(p(x)) - s(x)   on the part of the piece inside node interval n
//
// is there a polynomial of degree 10 * 7 = 70 (the length polynomial of degree 10 after the
// piece's degree 7), so it equals its interpolant at 71 Chebyshev points of the first kind,
// and |e| <= Lambda_71 * max |e(x_i)| with the Lebesgue constant Lambda_n <= 1 + (2/pi) ln n
// (Rivlin), 3.72 here. Round-off, of the samples and of any later evaluation, is bounded
// alongside. Two more steps, for p increasing where it matters. distance(u) picks the node
// interval by u, the split here is by s: they differ only for s between s*, where p crosses
// the node's u_n, and the node's s_n. There the answer's error lies between |s_n - s|, at most
// |s_n - s*| = |e(s*)| <= bound, and that plus the error at s_n: at most twice the bound, so a
// piece across a node boundary is held to a quarter of the tolerance. The clamp of u to the
// domain acts only where p leaves it, near s = 0 (or L), where the clamped answer's error is
// s (or L - s), at most the certified error where p crosses the end. Pieces that fail (a kink
// of the speed at a breakpoint, a stop, a tolerance near round-off) keep the node path.

namespace {

constexpr int kCertifyPoints = 10 * kPieceDegree + 1;
using detail::kPi;

// The 71 points of the first kind, in a scattered order (stride 23, coprime to 71) so that a
// piece that fails usually fails within the first few; padded to an even count by repeating
// the first.
struct CertifyPoints {
    static constexpr int kPadded = kCertifyPoints + 1;
    double z[kPadded];
    CertifyPoints() {
        for (int i = 0, at = 0; i < kCertifyPoints; ++i, at = (at + 23) % kCertifyPoints)
            z[i] = std::cos(kPi * (at + 0.5) / kCertifyPoints);
        z[kCertifyPoints] = z[0];
    }
};

// Two points at a time where the target has two-lane SIMD.
#ifdef INBETWEEN_LANE2
using Lanes = simd::Lane2;
constexpr int kLanes = 2;
inline Lanes lanes(const double* p) { return Lanes{p[0], p[1]}; }
#else
using Lanes = double;
constexpr int kLanes = 1;
inline Lanes lanes(const double* p) { return p[0]; }
#endif
inline double lane(const Lanes& v, int i) {
#ifdef INBETWEEN_LANE2
    return v[i];
#else
    (void)i;
    return v;
#endif
}

// The largest |e| = |s0 + q(y(p(x))) - s| over the certification points of s in [lo, hi], and
// the round-off of such an evaluation, for the piece polynomial c (x = 2 (s scale - j) - 1)
// inside the node interval with length polynomial q from (u0, s0), width du. False as soon as
// one sample exceeds `limit`.
bool sampleComposition(const double* c, double coeffSum, int j, double scale, const double* q, double u0,
                       double du, double s0, double lo, double hi, double limit, double& maxError,
                       double& roundOff) {
    static const CertifyPoints points;
    const double eps = std::numeric_limits<double>::epsilon();
    const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo), toY = 2.0 / du;
    for (int i = 0; i < CertifyPoints::kPadded; i += kLanes) {
        const Lanes s = mid + half * lanes(points.z + i);
        const Lanes x = 2.0 * (s * scale - j) - 1.0;  // as a query maps s
        Lanes v, slope;
        horner2<kQ, Lanes>(q, (estrin7<Lanes>(c, x) - u0) * toY - 1.0, v, slope);
        for (int l = 0; l < kLanes; ++l) {
            const double e = std::fabs(s0 + lane(v, l) - lane(s, l));
            if (!(e <= limit)) return false;  // also for a NaN
            maxError = std::max(maxError, e);
            // p(x) to ~16 eps of its coefficients' size in u, through ds/du; the sums and the
            // map s -> x to ~16 eps of their terms.
            roundOff = std::max(roundOff, 16.0 * eps * (2.0 * std::fabs(lane(s, l)) + std::fabs(lane(v, l)) +
                                                        std::fabs(lane(slope, l)) * toY * coeffSum));
        }
    }
    return true;
}

}  // namespace

// The node interval k with nodeS_[k] <= s < nodeS_[k + 1] (the last one for s at the end).
int ArcLengthTable::nodeBelowS(double s) const {
    const int k = static_cast<int>(std::upper_bound(nodeS_.begin(), nodeS_.end(), s) - nodeS_.begin()) - 1;
    return std::min(std::max(k, 0), static_cast<int>(nodeS_.size()) - 2);
}

// Fits `count` pieces (coefficients and certificates); returns how many are certified.
int ArcLengthTable::fitPieces(int count, std::vector<double>& coeffs, std::vector<char>& certified) const {
    static const ChebyshevFit<kPieceCoeffs> fit(true);
    constexpr int d = kPieceDegree;
    const double lebesgue = 1.0 + 2.0 / kPi * std::log(static_cast<double>(kCertifyPoints));
    const double scale = count / total_;
    coeffs.assign(static_cast<std::size_t>(count) * kPieceCoeffs, 0.0);
    certified.assign(static_cast<std::size_t>(count), 0);
    int good = 0;
    double us[d + 1];      // u at the Lobatto points, from x = 1 down to x = -1
    std::size_t node = 0;  // the first node interval reaching into piece j
    for (int j = 0; j < count; ++j) {
        // Piece j is s in [a, b]; a query maps s to x = 2 (s * scale - j) - 1 in [-1, 1].
        const double a = j / scale, b = j + 1 == count ? total_ : (j + 1) / scale;
        // u at the Lobatto points by the node path (exact to refineStop_, as the queries off
        // the pieces); the start is the previous piece's end
        auto exact = [&](double s) { return s < total_ ? nodeParameter(s, nodeBelowS(s)) : nodeU_.back(); };
        us[d] = j == 0 ? nodeU_.front() : us[0];
        for (int i = 0; i < d; ++i) us[i] = exact(i == 0 ? b : (j + 0.5 * (fit.z[i] + 1.0)) / scale);
        double* c = &coeffs[static_cast<std::size_t>(j) * kPieceCoeffs];
        fit.apply(us, c);
        double coeffSum = 0.0;
        for (int k = 0; k <= d; ++k) coeffSum += std::fabs(c[k]);

        while (node + 2 < nodeS_.size() && nodeS_[node + 1] <= a) ++node;
        const bool acrossNodes = node + 2 < nodeS_.size() && nodeS_[node + 1] < b;
        const double limit = (acrossNodes ? 0.25 : 0.5) * absTol_;
        bool ok = true;
        for (std::size_t n = node; ok && n + 1 < nodeS_.size() && nodeS_[n] < b; ++n) {
            const double lo = std::max(a, nodeS_[n]), hi = std::min(b, nodeS_[n + 1]);
            if (!(hi > lo)) continue;  // a stationary stretch: nothing to certify on it
            double maxError = 0.0, roundOff = 0.0;
            ok = sampleComposition(c, coeffSum, j, scale, &nodePoly_[n * kQ], nodeU_[n], nodeU_[n + 1] - nodeU_[n],
                                   nodeS_[n], lo, hi, limit / lebesgue, maxError, roundOff) &&
                 lebesgue * (maxError + roundOff) + roundOff <= limit;
        }
        certified[static_cast<std::size_t>(j)] = ok;
        good += ok;
    }
    return good;
}

// Chooses the number of pieces: a power of two from 4 per node interval (at least 16),
// doubled while more than 1 in 16 fails and doubling at least halves the failing share (it
// does not where the failures are kinks, stops or round-off), at most 64 per node interval
// and 2^16.
void ArcLengthTable::buildPieces() {
    const int intervals = static_cast<int>(nodeU_.size()) - 1;
    int count = 16;
    while (count < 4 * intervals && count < (1 << 16)) count *= 2;
    std::vector<double> coeffs;
    std::vector<char> certified;
    if (total_ > 0.0) {
        const int cap = static_cast<int>(std::max<long long>(count, std::min(1LL << 16, 64LL * intervals)));
        double share = fitPieces(count, coeffs, certified) / static_cast<double>(count);
        while ((1.0 - share) * 16.0 > 1.0 && count < cap) {
            std::vector<double> c2;
            std::vector<char> ok2;
            const double share2 = fitPieces(2 * count, c2, ok2) / (2.0 * count);
            if (1.0 - share2 > 0.5 * (1.0 - share)) {  // not halved: stop, with the better one
                if (share2 > share) count *= 2, coeffs.swap(c2), certified.swap(ok2);
                break;
            }
            count *= 2;
            coeffs.swap(c2);
            certified.swap(ok2);
            share = share2;
        }
    } else {
        count = 1;  // zero length: parameter(s) answers at the ends, before any piece
        coeffs.assign(kPieceCoeffs, 0.0);
        certified.assign(1, 0);
    }
    pieceScale_ = total_ > 0.0 ? count / total_ : 0.0;
    pieceCoeffs_ = std::move(coeffs);
    pieceCertified_ = std::move(certified);
    pieceNode_.resize(static_cast<std::size_t>(count));
    std::size_t k = 0;
    for (int j = 0; j < count; ++j) {
        const double s = total_ > 0.0 ? j / pieceScale_ : 0.0;
        while (k + 2 < nodeS_.size() && nodeS_[k + 1] <= s) ++k;
        pieceNode_[static_cast<std::size_t>(j)] = static_cast<int>(k);
    }
}

double ArcLengthTable::certifiedShare() const {
    if (!(total_ > 0.0)) return 0.0;
    std::size_t good = 0;
    for (char c : pieceCertified_) good += c != 0;
    return static_cast<double>(good) / static_cast<double>(pieceCertified_.size());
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

double ArcLengthTable::exactFromNode(int k, double u) const {
    const double y = 2.0 * (u - nodeU_[k]) / (nodeU_[k + 1] - nodeU_[k]) - 1.0;
    return nodeS_[k] + horner<kQ>(&nodePoly_[static_cast<std::size_t>(k) * kQ], y);
}

double ArcLengthTable::distance(double u) const {
    u = curve_.checkParameter(u);
    return exactFromNode(nodeBelowU(u), u);
}

double ArcLengthTable::parameter(double s) const {
    checkDistance(s, "s");
    return parameterInRange(s);
}

void ArcLengthTable::checkDistance(double s, const char* what) const {
    if (!std::isfinite(s)) fail("ArcLengthTable: ", what, " must be finite (got ", s, ")");
    const double slack = detail::kDomainSlack * std::max(total_, curve_.sizeScale());
    if (s < -slack || s > total_ + slack)
        fail("ArcLengthTable: ", what, " must lie in [0, length = ", total_, "] (got ", s, ")");
}

// The pieces as plain locals: a loop over queries keeps them in registers (its stores to
// `out` could otherwise alias the members and force reloads).
struct ArcLengthTable::PieceView {
    const double* coeffs;
    const char* certified;
    double scale, length, uMin, uMax;
    int last;
    // u for 0 < s < length on a certified piece (true), clamped to the domain.
    bool solve(double s, double& u) const {
        if (!(s > 0.0 && s < length)) return false;
        const double t = s * scale;
        int piece = static_cast<int>(t);  // t > 0: truncation is the floor
        piece = piece < last ? piece : last;
        if (!certified[piece]) return false;
        u = estrin7(coeffs + static_cast<std::size_t>(piece) * kPieceCoeffs, 2.0 * (t - piece) - 1.0);
        u = u < uMin ? uMin : u > uMax ? uMax : u;  // compare-selects, not std::min / max
        return true;
    }
};

inline ArcLengthTable::PieceView ArcLengthTable::pieceView() const {
    return {pieceCoeffs_.data(), pieceCertified_.data(), pieceScale_, total_, nodeU_.front(), nodeU_.back(),
            static_cast<int>(pieceNode_.size()) - 1};
}

// u(s) for s in [0, length]: a certified piece, else the ends, else the node interval holding
// s (from the piece's first one, a short walk) and the node path.
double ArcLengthTable::parameterInRange(double s) const {
    double u;
    if (pieceView().solve(s, u)) return u;
    const int last = static_cast<int>(nodeU_.size()) - 1;
    if (!(s > 0.0)) return nodeU_.front();
    if (!(s < total_)) return nodeU_[last];
    const int piece = std::min(static_cast<int>(s * pieceScale_), static_cast<int>(pieceNode_.size()) - 1);
    int k = pieceNode_[static_cast<std::size_t>(piece)];
    while (k + 1 < last && nodeS_[k + 1] <= s) ++k;
    while (k > 0 && nodeS_[k] > s) --k;
    return nodeParameter(s, k);
}

// u(s) for s in node interval k (0 <= s - s_k <= its length): safeguarded Newton on the
// interval's length polynomial until |s(u) - s| <= refineStop_, from the interval's inverse
// polynomial (checked at build time to a quarter of the tolerance: Newton usually stops at
// its first test) or else a cubic Hermite guess.
double ArcLengthTable::nodeParameter(double s, int k) const {
    const double s0 = nodeS_[k], ds = nodeS_[k + 1] - s0;
    if (!(ds > 0.0)) return nodeU_[k];
    const double target = s - s0, x = target / ds;
    double y = nodeHasInverse_[static_cast<std::size_t>(k)]
                   ? std::min(std::max(estrin10(&nodeInverse_[static_cast<std::size_t>(k) * kQ], 2.0 * x - 1.0), -1.0), 1.0)
                   : hermiteGuess(k, x);
    y = solveLength(&nodePoly_[static_cast<std::size_t>(k) * kQ], target, y, refineStop_);
    return nodeU_[k] + 0.5 * (y + 1.0) * (nodeU_[k + 1] - nodeU_[k]);
}

// Cubic Hermite interpolation of the inverse on node interval k, with du/ds = 1/speed at the
// nodes, at x = (s - s_k) / (s_k+1 - s_k); EQ 39's linear interpolation when a speed vanishes.
// As y in [-1, 1].
double ArcLengthTable::hermiteGuess(int k, double x) const {
    const double ds = nodeS_[k + 1] - nodeS_[k], du = nodeU_[k + 1] - nodeU_[k];
    const double v0 = nodeSpeed_[k], v1 = nodeSpeed_[k + 1];
    if (v0 > 0.0 && v1 > 0.0) {
        const double m0 = ds / (v0 * du), m1 = ds / (v1 * du);  // dx_u/dx_s at the ends
        const double x2 = x * x, x3 = x2 * x;
        const double h = (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) + (x3 - x2) * m1;
        if (h > 0.0 && h < 1.0) return 2.0 * h - 1.0;
    }
    return 2.0 * x - 1.0;
}

void ArcLengthTable::parameters(const double* s, std::size_t n, double* out) const {
    if (n > 0 && (s == nullptr || out == nullptr)) fail("ArcLengthTable: s and out must not be null");
    // Validate the whole batch first (a NaN fails both comparisons), then solve unchecked.
    const double slack = detail::kDomainSlack * std::max(total_, curve_.sizeScale()), lo = -slack,
                 hi = total_ + slack;
    for (std::size_t i = 0; i < n; ++i)
        if (!(s[i] >= lo && s[i] <= hi)) checkDistance(s[i], ("s[" + std::to_string(i) + "]").c_str());
    // Certified pieces first, in a loop with no call in it (NaN marks the rest); then the rest
    // as parameter(s) does it, which takes the same piece path first: the same bits either way.
    if (out == s) {  // in place: no room for the marks
        for (std::size_t i = 0; i < n; ++i) out[i] = parameterInRange(s[i]);
        return;
    }
    const PieceView pieces = pieceView();
    const double unsolved = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < n; ++i) {
        double u;
        out[i] = pieces.solve(s[i], u) ? u : unsolved;
    }
    for (std::size_t i = 0; i < n; ++i)
        if (out[i] != out[i]) out[i] = parameterInRange(s[i]);
}

double ArcLengthTable::parameterAtFraction(double fraction) const {
    return parameter(detail::clampIntoDomain(fraction, 0.0, 1.0, "ArcLengthTable", "fraction") * total_);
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
