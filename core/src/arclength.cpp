// SPDX-License-Identifier: MIT
// Arc length by adaptive Gauss-Legendre quadrature: arcLength() and length() (arclength.hpp),
// and the pieces every integration runs on (quadrature.hpp). The table is in
// arclength_table.cpp.
#include "inbetween/arclength.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"
#include "quadrature.hpp"
#include "speed_bound.hpp"

namespace inbetween {

using detail::fail;
using glm::dvec3;

namespace quadrature {

namespace {

// Shrinks a sign change of the polynomial `eval` in [lo, hi] to width `width` by the Illinois
// variant of regula falsi, which keeps the bracket and converges fast.
template <class Eval>
void refineRoot(const Eval& eval, double& lo, double& hi, double& glo, double& ghi, double width) {
    int side = 0;
    for (int it = 0; it < 100 && hi - lo > width; ++it) {
        const double m = (lo * ghi - hi * glo) / (ghi - glo), gm = eval(m);
        if (!(m > lo && m < hi) || gm == 0.0) { lo = hi = m > lo && m < hi ? m : 0.5 * (lo + hi); break; }
        if ((gm < 0.0) == (glo < 0.0)) {
            lo = m; glo = gm;
            if (side == -1) ghi *= 0.5;
            side = -1;
        } else {
            hi = m; ghi = gm;
            if (side == 1) glo *= 0.5;
            side = 1;
        }
    }
}

// Calls cut(t) for each local t in (a, b), in increasing order, where the speed of segment
// s has a sharp minimum: a sign change of g = P'(t) . P''(t) from - to + (a local minimum
// of |P'|) whose boundary layer (Speed::layer) is under 5% of the segment. A near-cusp is
// such a minimum, and a Gauss panel straddling one can agree with its halves by chance
// (Fig. 35c); a panel that ends there cannot. Elsewhere the speed is smooth and the
// adaptive rule handles it without extra pieces.
template <class Cut>
void sharpMinima(const Speed& sp, int s, double a, double b, Cut&& cut) {
    const int n = sp.degree;  // P' has degree n
    if (n < 1) return;
    if (sp.bezier) {
        // The same search on P'.P'' from the curve's own derivatives.
        auto eval = [&](double t) {
            return glm::dot(sp.bezier->localDerivative(s, t, 1), sp.bezier->localDerivative(s, t, 2));
        };
        const int samples = 8 * (2 * n - 1);
        double t0 = a, g0 = eval(a);
        for (int i = 1; i <= samples; ++i) {
            const double t1 = a + (b - a) * i / samples, g1 = eval(t1);
            if (g0 < 0.0 && g1 > 0.0) {
                double lo = t0, hi = t1, glo = g0;
                for (int it = 0; it < 60 && hi - lo > 1e-15; ++it) {
                    const double mid = 0.5 * (lo + hi), gm = eval(mid);
                    if ((gm < 0.0) == (glo < 0.0)) lo = mid, glo = gm;
                    else hi = mid;
                }
                const double root = 0.5 * (lo + hi);
                if (root > a && root < b && sp.layer(s, root) < 0.05) cut(root);
            }
            t0 = t1;
            g0 = g1;
        }
        return;
    }
    const dvec3* d = sp.coeffs + static_cast<std::size_t>(s) * (n + 1);
    if (n == 2 && sp.planar) {
        // |P'|^2 = |w|^2 for the complex quadratic w = x' + i y': the singularities of |P'|
        // are w's two roots and their conjugates, in closed form. A sharp minimum is a root
        // z near the real axis, at t = Re z (within O(Im z^2) of the minimum; its layer is
        // about |Im z|), so one complex square root replaces the search on P'.P''.
        double re2[2], im2[2];
        const speedbound::PlanarSpeed* z = sp.zeros ? sp.zeros + (s - sp.zerosFirst) : nullptr;
        const int m = z ? z->count : speedbound::complexQuadraticRoots(d, re2, im2);
        const double* re = z ? z->re : re2;
        const double* im = z ? z->im : im2;
        int order[2] = {0, 1};
        if (m == 2 && re[1] < re[0]) std::swap(order[0], order[1]);
        for (int i = 0; i < m; ++i) {
            const double t = re[order[i]], y = std::fabs(im[order[i]]);
            // The certified path (zeros given) only needs the zero at a panel end, which
            // |Im z| decides as well as the layer; the comparison keeps the layer test.
            if (y < 0.1 && t > a && t < b && (z ? y < 0.05 : sp.layer(s, t) < 0.05)) cut(t);
        }
        return;
    }
    // g's sign changes do not depend on the curve's scale: P' scaled by one power of 2
    // (exact) keeps g's coefficients and the discriminant below far from overflow.
    double big = 0.0;
    for (int i = 0; i <= n; ++i) big = std::max({big, std::fabs(d[i].x), std::fabs(d[i].y), std::fabs(d[i].z)});
    const int shift = big > 0.0 && std::isfinite(big) ? -std::ilogb(big) : 0;
    SmallVec<dvec3, 8> ds;
    ds.resize(static_cast<std::size_t>(n + 1));
    for (int i = 0; i <= n; ++i) ds[i] = dvec3(std::ldexp(d[i].x, shift), std::ldexp(d[i].y, shift), std::ldexp(d[i].z, shift));
    SmallVec<double, 16> g;  // P'.P'' has degree 2n - 1
    g.resize(static_cast<std::size_t>(2 * n));
    for (int k = 0; k < 2 * n; ++k) g[k] = 0.0;
    for (int i = 0; i <= n; ++i)
        for (int j = 1; j <= n; ++j) g[i + j - 1] += j * glm::dot(ds[i], ds[j]);
    auto eval = [&](double t) {
        double r = 0.0;
        for (std::size_t k = g.size(); k-- > 0;) r = r * t + g[k];
        return r;
    };
    auto bracket = [&](double t0, double g0, double t1, double g1) {
        if (!(g0 < 0.0 && g1 > 0.0)) return;  // a maximum, no change, or an exact zero at an end
        // Next to the minimum t* the layer grows like sqrt(layer(t*)^2 + (t - t*)^2), so a
        // bracket of width w whose middle has a layer over 0.05 + w holds no sharp minimum:
        // most minima are ruled out after a few steps, without the full refinement.
        refineRoot(eval, t0, t1, g0, g1, 1e-3);
        if (sp.layer(s, 0.5 * (t0 + t1)) > 0.05 + (t1 - t0)) return;
        refineRoot(eval, t0, t1, g0, g1, 1e-15);
        const double root = 0.5 * (t0 + t1);
        if (root > a && root < b && sp.layer(s, root) < 0.05) cut(root);
    };
    if (n == 2) {
        // A cubic's g is a cubic: between the real roots of g' it is monotone, so those
        // turning points give every sign change exactly, with 2-4 evaluations.
        double turn[2];
        int m = 0;
        const double A = 3.0 * g[3], B = 2.0 * g[2], C = g[1];
        if (A == 0.0) {
            if (B != 0.0) turn[m++] = -C / B;
        } else {
            const double disc = B * B - 4.0 * A * C;
            if (disc > 0.0) {
                const double q = -0.5 * (B + (B >= 0.0 ? std::sqrt(disc) : -std::sqrt(disc)));
                turn[m++] = q / A;
                if (q != 0.0) turn[m++] = C / q;
            }
        }
        if (m == 2 && turn[1] < turn[0]) std::swap(turn[0], turn[1]);
        double t0 = a, g0 = eval(a);
        for (int i = 0; i <= m; ++i) {
            const double t1 = i < m ? turn[i] : b;
            if (!(t1 > t0 && t1 <= b)) continue;
            const double g1 = eval(t1);
            bracket(t0, g0, t1, g1);
            t0 = t1;
            g0 = g1;
        }
        return;
    }
    // Any other degree: sign changes on a grid (8 samples per root the polynomial can have).
    const int samples = 8 * (2 * n - 1);
    double t0 = a, g0 = eval(a);
    for (int i = 1; i <= samples; ++i) {
        const double t1 = a + (b - a) * i / samples, g1 = eval(t1);
        bracket(t0, g0, t1, g1);
        t0 = t1;
        g0 = g1;
    }
}

}  // namespace

int segmentOf(const Curve& c, double u) {
    const auto& br = c.breakpoints();
    const int s = static_cast<int>(std::upper_bound(br.begin(), br.end(), u) - br.begin()) - 1;
    return std::min(std::max(s, 0), c.segments() - 1);
}

// Cut at the breakpoints and at sharpMinima.
Pieces piecesOf(const Curve& c, const Speed& sp, double u1, double u2) {
    Pieces out;
    const auto& br = c.breakpoints();
    const int s1 = segmentOf(c, u1), s2 = segmentOf(c, u2);
    for (int s = s1; s <= s2; ++s) {
        const double lo = std::max(u1, br[s]), hi = std::min(u2, br[s + 1]);
        if (!(hi > lo)) continue;
        const double h = br[s + 1] - br[s];
        double a = (lo - br[s]) / h;
        const double end = hi == br[s + 1] ? 1.0 : (hi - br[s]) / h;
        sharpMinima(sp, s, a, end, [&](double cut) {
            // No cut within 1e-9 (local t) of a piece end: round-off "extrema" of a
            // degenerate segment (coefficients ~1e-24) would make pieces of zero width in u,
            // repeated table entries at uMax and 0/0 = NaN in distance().
            if (!(cut - a > 1e-9 && end - cut > 1e-9)) return;
            out.push_back({s, a, cut, (cut - a) * h});
            a = cut;
        });
        out.push_back({s, a, end, (end - a) * h});
    }
    return out;
}

}  // namespace quadrature

namespace {

using namespace quadrature;

void checkOptions(const IntegrationOptions& o, const char* fn) {
    detail::requirePositive(o.tolerance, fn, "tolerance");
    if (o.tolerance > 1.0) fail(fn, ": tolerance (relative) must be <= 1 (got ", o.tolerance, ")");
    if (o.minDepth < 0 || o.minDepth > 20) fail(fn, ": minDepth must lie in [0, 20] (got ", o.minDepth, ")");
    if (o.maxDepth < o.minDepth || o.maxDepth > 60)
        fail(fn, ": maxDepth must lie in [minDepth, 60] (got ", o.maxDepth, ")");
}

// The certified path, for planar curves of degree <= 3 (P' of degree <= 2): each panel
// gets the lowest-order rule (4 to 64 points) whose proven error bound (speed_bound.hpp)
// fits its share of the tolerance, and a panel that no rule certifies is cut in two
// (speedbound::cutOf: in the middle, or graded towards a near-cusp). No panel is compared
// with its halves, so the false agreement of Fig. 35c cannot happen and minDepth, the guard
// against it, does not apply; the error estimate is a bound. A panel still uncertified at
// maxDepth, or when the evaluation budget is spent, goes to the Fig. 36 comparison instead.
struct Certified {
    const Speed& speed;
    Adaptive& ad;  // panels, error sum and budget shared with the comparison fallback
    double roundoff = 0.0;

    // [a, b] (local t of segment s) seen as `panel`, with its verdict (rule -1 when it has none
    // or must be split anyway).
    double run(int s, const speedbound::PlanarSpeed& ps, double a, double b, const speedbound::Panel& panel,
               const speedbound::Verdict& verdict, double tol, int depth) {
        if (verdict.rule >= 0) {
            const double v = speed.gauss(s, a, b, speedbound::kRules[verdict.rule]);
            --ad.budget;
            ++ad.panels;
            ad.errorSum += verdict.bound;
            // the rule's sum, and |w|'s own round-off (about 4 ulps of |W0| + |W1| + |W2|)
            roundoff += std::numeric_limits<double>::epsilon() * (16.0 * std::fabs(v) + 4.0 * ps.scale * (b - a));
            return v;
        }
        const double f = speedbound::cutOf(ps, panel), mid = a + f * (b - a);
        if (depth >= ad.maxDepth || ad.budget <= 0 || !(mid > a && mid < b)) {
            auto ignore = [](int, double, double, double, double, double) {};
            return ad.run(s, a, b, speed.gauss(s, a, b), tol, depth, speed.layer(s, a), speed.layer(s, b), ignore);
        }
        // Both parts are judged before either is integrated: two independent computations the
        // processor can overlap. The tolerance is shared in proportion to width.
        const speedbound::Panel left = speedbound::partOf(ps, panel, f, false), right = speedbound::partOf(ps, panel, f, true);
        const double tolL = f * tol, tolR = tol - tolL;
        const speedbound::Verdict vl = speedbound::certify(ps, left, tolL), vr = speedbound::certify(ps, right, tolR);
        return run(s, ps, a, mid, left, vl, tolL, depth + 1) + run(s, ps, mid, b, right, vr, tolR, depth + 1);
    }
};

// P at local t of segment s (Horner on the power coefficients).
dvec3 positionAt(const Curve& c, int s, double t) {
    if (c.basis() == Curve::Basis::Bezier) return c.localDerivative(s, t, 0);
    const int n = c.degree() + 1;
    const dvec3* a = c.coefficients().data() + static_cast<std::size_t>(s) * n;
    dvec3 p = a[n - 1];
    for (int k = n - 2; k >= 0; --k) p = p * t + a[k];
    return p;
}

// Length over the pieces by the certified path, to relative `o.tolerance` (at least 64 ulps:
// below that the sums' round-off dominates). The absolute tolerance comes from a lower bound
// of the length, the polyline through the pieces' ends (no chord is longer than its arc), so
// the bound never needs the length it is measuring.
double certifiedLength(const Curve& curve, const Speed& speed, const Pieces& pieces, const IntegrationOptions& o,
                       Adaptive& ad) {
    const double rel = std::max(o.tolerance, kMinTolerance);
    double low = 0.0, width = 0.0;
    dvec3 A(0.0);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const Piece& p = pieces[i];
        // a piece's start is the previous piece's end inside one segment (not across a
        // breakpoint: a Curve built from raw coefficients need not be continuous there)
        if (i == 0 || pieces[i - 1].segment != p.segment) A = positionAt(curve, p.segment, p.a);
        const dvec3 B = positionAt(curve, p.segment, p.b);
        low += glm::length(B - A);
        A = B;
        width += p.width;
    }
    auto pass = [&](double absTol) {
        Certified cert{speed, ad};
        double total = 0.0;
        for (std::size_t i = 0; i < pieces.size(); ++i) {
            const Piece& p = pieces[i];
            const speedbound::PlanarSpeed& ps = speed.zeros[p.segment - speed.zerosFirst];
            const double tol = absTol * p.width / width;
            const speedbound::Panel panel = speedbound::panelOf(ps, p.a, p.b);
            const speedbound::Verdict verdict = speedbound::certify(ps, panel, tol);
            total += cert.run(p.segment, ps, p.a, p.b, panel, verdict, tol, 0);
        }
        ad.errorSum += cert.roundoff;
        return total;
    };
    // Every chord 0 (a zero-length curve, or a closed loop): a 10-point estimate stands in for
    // the lower bound, and the result is checked against the length it finds below.
    double estimate = low;
    if (!(low > 0.0)) {
        estimate = 0.0;
        for (std::size_t i = 0; i < pieces.size(); ++i) estimate += speed.gauss(pieces[i].segment, pieces[i].a, pieces[i].b);
        // |P'|^2 is a polynomial of degree <= 4: zero at 10 nodes is zero everywhere
        if (!(estimate > 0.0)) return 0.0;
    }
    double total = pass(rel * estimate);
    if (!(low > 0.0) && ad.errorSum > rel * total) {
        ad.errorSum = 0.0;
        ad.panels = 0;
        total = pass(0.5 * rel * total);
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
    SmallVec<dvec3, 16> coeffs;
    derivativeCoefficients(curve, degree, coeffs);
    Speed speed{coeffs.data(), degree, curve.breakpoints().data(), curve.dim() <= 2};
    if (curve.basis() == Curve::Basis::Bezier) speed.bezier = &curve;
    const bool certified = speed.planar && degree <= 2;
    SmallVec<speedbound::PlanarSpeed, 4> zeros;
    if (certified) {
        const int s1 = segmentOf(curve, u1), s2 = segmentOf(curve, u2);
        zeros.resize(static_cast<std::size_t>(s2 - s1 + 1));
        for (int s = s1; s <= s2; ++s)
            speedbound::planarSpeed(coeffs.data() + static_cast<std::size_t>(s) * (degree + 1), degree, zeros[s - s1]);
        speed.zeros = zeros.data();
        speed.zerosFirst = s1;
    }
    Adaptive ad{speed, options.minDepth, options.maxDepth};
    const Pieces pieces = piecesOf(curve, speed, u1, u2);
    if (certified) {
        r.length = sign * certifiedLength(curve, speed, pieces, options, ad);
    } else {
        double absTol = 0.0;
        auto ignore = [](int, double, double, double, double, double) {};
        r.length = sign * integrate(speed, pieces, options, ad, absTol, ignore);
    }
    r.errorEstimate = ad.errorSum;
    r.panels = ad.panels;
    return r;
}

double length(const Curve& curve, const IntegrationOptions& options) {
    return arcLength(curve, curve.uMin(), curve.uMax(), options).length;
}

}  // namespace inbetween
