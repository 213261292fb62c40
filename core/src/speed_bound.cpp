// SPDX-License-Identifier: MIT
// Gauss-Legendre error bounds for the speed of a planar curve of degree <= 3. See
// speed_bound.hpp.
#include "speed_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace inbetween::speedbound {

using glm::dvec3;

namespace {

// The roots of (w2r + i w2i) t^2 + (w1r + i w1i) t + (w0r + i w0i): the stable form
// q = -(W1 + sqrt(W1^2 - 4 W2 W0)) / 2 with the root's sign that makes |q| large, then q / W2
// and W0 / q. (Scalars in and out: in WASM, small local arrays of vectors and structs
// returned by value cost memset/memcpy calls that outweigh this arithmetic.)
int rootsOf(double w0r, double w0i, double w1r, double w1i, double w2r, double w2i, double re[2], double im[2]) {
    auto div = [](double ar, double ai, double br, double bi, double& r, double& i) {
        const double inv = 1.0 / (br * br + bi * bi);
        r = (ar * br + ai * bi) * inv;
        i = (ai * br - ar * bi) * inv;
    };
    if (w2r == 0.0 && w2i == 0.0) {
        if (w1r == 0.0 && w1i == 0.0) return 0;
        div(-w0r, -w0i, w1r, w1i, re[0], im[0]);
        return 1;
    }
    // W1^2 - 4 W2 W0
    const double dr = w1r * w1r - w1i * w1i - 4.0 * (w2r * w0r - w2i * w0i);
    const double di = 2.0 * w1r * w1i - 4.0 * (w2r * w0i + w2i * w0r);
    // Principal square root of dr + i di.
    const double mod = std::fabs(dr) < 1e150 && std::fabs(di) < 1e150 ? std::sqrt(dr * dr + di * di) : std::hypot(dr, di);
    double sr = std::sqrt(0.5 * (mod + std::fabs(dr))), si = sr > 0.0 ? di / (2.0 * sr) : 0.0;
    if (dr < 0.0) {
        const double t = sr;
        sr = std::fabs(si);
        si = di >= 0.0 ? t : -t;
    }
    if (w1r * sr + w1i * si < 0.0) { sr = -sr; si = -si; }  // Re(conj(W1) sqrt) >= 0
    const double qr = -0.5 * (w1r + sr), qi = -0.5 * (w1i + si);
    div(qr, qi, w2r, w2i, re[0], im[0]);
    if (qr == 0.0 && qi == 0.0) return 1;
    div(w0r, w0i, qr, qi, re[1], im[1]);
    return 2;
}

}  // namespace

int complexQuadraticRoots(const dvec3* d, double re[2], double im[2]) {
    return rootsOf(d[0].x, d[0].y, d[1].x, d[1].y, d[2].x, d[2].y, re, im);
}

void planarSpeed(const dvec3* d, int degree, PlanarSpeed& s) {
    // every field is set below
    const double w0r = d[0].x, w0i = d[0].y;
    const double w1r = degree >= 1 ? d[1].x : 0.0, w1i = degree >= 1 ? d[1].y : 0.0;
    const double w2r = degree >= 2 ? d[2].x : 0.0, w2i = degree >= 2 ? d[2].y : 0.0;
    s.re[0] = s.re[1] = s.im[0] = s.im[1] = s.slack[0] = s.slack[1] = 0.0;
    s.count = rootsOf(w0r, w0i, w1r, w1i, w2r, w2i, s.re, s.im);
    if (s.count == 1 && (w2r != 0.0 || w2i != 0.0)) {  // w = W2 t^2: a double zero at 0
        s.count = 2;
        s.re[1] = s.re[0];
        s.im[1] = s.im[0];
    }
    const double lr = s.count == 2 ? w2r : s.count == 1 ? w1r : w0r, li = s.count == 2 ? w2i : s.count == 1 ? w1i : w0i;
    s.lead = std::sqrt(lr * lr + li * li);
    // >= |W0| + |W1| + |W2|
    s.scale = std::fabs(w0r) + std::fabs(w0i) + std::fabs(w1r) + std::fabs(w1i) + std::fabs(w2r) + std::fabs(w2i);
    // How far each computed zero may be from the zero of these coefficients. To first order a
    // change dw of the coefficients moves z by dw(z) / w'(z), w'(z) = W (z - z_other), and the
    // stable closed form is accurate to a few ulps of |W0| + |W1| |z| + |W2| |z|^2 =
    // |W| (|z1 z2| + |z1 + z2| |z| + |z|^2) (bounded with |z1| + |z2|): U / |z - z_other| with
    // U a few ulps of that size. First order holds while that move is well below the gap
    // (here: at most a quarter of it, U <= gap^2 / 8); closer zeros get 2 sqrt U, the size of
    // the move of a double zero.
    const double mag = std::fabs(s.re[0]) + std::fabs(s.im[0]), mag2 = std::fabs(s.re[1]) + std::fabs(s.im[1]);
    const double gap = s.count == 2 ? std::fabs(s.re[0] - s.re[1]) + std::fabs(s.im[0] - s.im[1]) : 0.0;
    const double invGap = gap > 0.0 ? 1.0 / gap : 0.0;  // gap / 2 <= |z - z_other| (1-norm <= 2 x 2-norm)
    constexpr double ulps = 32.0 * std::numeric_limits<double>::epsilon();
    if (s.count == 1) s.slack[0] = ulps * (1.0 + mag);  // z = -W0 / W1: one division
    for (int k = 0; k < s.count && s.count == 2; ++k) {
        const double z = k == 0 ? mag : mag2;
        const double U = ulps * (1.0 + mag * mag2 + (mag + mag2) * z + z * z);
        if (8.0 * U <= gap * gap) s.slack[k] = 2.0 * U * invGap;
        else s.slack[k] = 2.0 * std::sqrt(U);
    }
}

PlanarSpeed planarSpeed(const dvec3* d, int degree) {
    PlanarSpeed s;
    planarSpeed(d, degree, s);
    return s;
}

Panel panelOf(const PlanarSpeed& s, double a, double b) {
    Panel p;  // every field is set below (entries past the count to 0)
    p.r = 0.5 * (b - a);
    const double m = 0.5 * (a + b), inv = 1.0 / p.r;
    for (int k = 0; k < 2; ++k) {
        const bool on = k < s.count;
        p.x[k] = on ? (s.re[k] - m) * inv : 0.0;
        p.y[k] = on ? s.im[k] * inv : 0.0;
        p.slack[k] = on ? s.slack[k] * inv : 0.0;
    }
    return p;
}

Panel partOf(const PlanarSpeed& s, const Panel& p, double f, bool right) {
    Panel h;  // every field is set below (entries past the count to 0)
    const double width = right ? 1.0 - f : f, inv = 1.0 / width, shift = right ? -f * inv : inv - 1.0;
    h.r = width * p.r;
    for (int k = 0; k < 2; ++k) {
        const bool on = k < s.count;
        h.x[k] = on ? p.x[k] * inv + shift : 0.0;
        h.y[k] = p.y[k] * inv;
        h.slack[k] = p.slack[k] * inv;
    }
    return h;
}

double cutOf(const PlanarSpeed& s, const Panel& p) {
    double f = 0.5, nearest = 0.25;
    for (int k = 0; k < s.count; ++k) {
        // a zero within a quarter panel of an end, as near the real axis as to that end
        const double gap = std::fabs(1.0 - std::fabs(p.x[k])) + std::fabs(p.y[k]);
        if (gap < nearest) {
            nearest = gap;
            f = p.x[k] < 0.0 ? 0.0625 : 0.9375;
        }
    }
    return f;
}

namespace {

constexpr double kLn2 = 0.69314718055994530942;

// An upper bound of ln(y), y > 0, within ln 2 and without a logarithm: y = f 2^e with f in
// [1/2, 1) gives ln y <= e ln 2.
double lnUpper(double y) {
    int e = 0;
    std::frexp(y, &e);
    return e * kLn2;
}

// The sum of w_i / (1 - x_i) over a rule's nodes (both signs), the largest over kRules:
// what a rule makes of beta^2 / (2d) at distance d = r (1 -+ x_i) from a panel's end, in
// units of beta^2 / 2 (see certify).
constexpr double kEndSum = [] {
    double worst = 0.0;
    for (const Rule& rule : kRules) {
        double sum = 0.0;
        for (int i = 0; i < rule.pairs; ++i) sum += rule.weight[i] * 2.0 / (1.0 - rule.node[i] * rule.node[i]);
        worst = sum > worst ? sum : worst;
    }
    return worst;
}();

// The gap between the outermost node of any rule and the panel's end, in units of r.
constexpr double kEndGap = 1.0 - kRules[kRuleCount - 1].node[kRules[kRuleCount - 1].pairs - 1];

// The first rule (of the first `limit`) whose Gauss error bound, with r2 = rho^2,
//     num / (den rho^(2 order)) + extra,   num / den = 64 r M / (15 (1 - rho^-2)),
// is <= tol; rule -1 when none is. Compared without dividing.
Verdict firstRule(double r2, double num, double den, double extra, double tol, int limit) {
    Verdict v;
    const double slack = den * (tol - extra);  // passes when rho^(2 order) * slack >= num
    if (!(slack > 0.0)) return v;
    if (!(num < std::numeric_limits<double>::infinity())) return v;
    // rho^(2 order) for every order, from the squarings of r2.
    const double r4 = r2 * r2, r8 = r4 * r4, r16 = r8 * r8, r32 = r16 * r16, r64 = r32 * r32;
    const double power[kRuleCount] = {r8,        r8 * r4,        r16,       r16 * r4,  r16 * r8,
                                      r16 * r8 * r4, r32,        r32 * r8,  r32 * r16, r32 * r16 * r8,
                                      r64,       r64 * r16,      r64 * r32, r64 * r64};
    static_assert(kRules[0].order == 4 && kRules[1].order == 6 && kRules[2].order == 8 && kRules[3].order == 10 &&
                      kRules[4].order == 12 && kRules[5].order == 14 && kRules[6].order == 16 &&
                      kRules[7].order == 20 && kRules[8].order == 24 && kRules[9].order == 28 &&
                      kRules[10].order == 32 && kRules[11].order == 40 && kRules[12].order == 48 &&
                      kRules[13].order == 64,
                  "power[i] = rho^(2 order) of kRules[i]");
    // The powers grow, so the rules that fail come first: count them (no branch per rule).
    int i = 0;
    for (int j = 0; j < kRuleCount; ++j) i += power[j] * slack < num;
    if (i < limit) {
        v.rule = i;
        v.bound = num / (den * power[i]) + extra;
    }
    return v;
}

// The last resort for a panel next to a zero: |integral - rule| <= |integral| + |rule|
// <= 2 (2r) max |f| (the weights are positive and sum to 2r), and on the panel
// |f| <= lead prod r (|zeta_k| + 1 + slack_k). It shrinks like r^(count + 1) while the
// panel's tolerance shrinks like r, so the cuts towards a zero always end, even when the
// zero's position is only known to its slack (a near-double zero: about sqrt(ulp)).
Verdict smallPanel(const PlanarSpeed& s, const Panel& p, const double mod[2], double tol) {
    Verdict v;
    double M = s.lead;
    for (int k = 0; k < s.count; ++k) M *= p.r * (mod[k] + 1.0 + p.slack[k]);
    const double e = 4.0 * p.r * M;
    if (e <= tol) {
        v.rule = 0;
        v.bound = e;
    }
    return v;
}

// The first rule (of the first `limit`) certified by the Gauss bound on the panel of half
// width r whose nearest branch point has P = alpha^2, plus `extra`: |f| <= M on that
// ellipse, whose points x have |x| <= alpha, so |x - zeta| <= |zeta| + alpha for every factor
// (mod[k] >= |zeta_k|); and rho^2 = (alpha + sqrt(alpha^2 - 1))^2 = 2P - 1 + 2 sqrt(P (P - 1)).
Verdict gaussVerdict(const PlanarSpeed& s, double r, const double mod[2], double P, double extra, double tol,
                     int limit) {
    const double A = std::sqrt(P), r2 = 2.0 * P - 1.0 + 2.0 * std::sqrt(P * (P - 1.0));
    const double M = s.lead * (r * (mod[0] + A)) * (s.count == 2 ? r * (mod[1] + A) : 1.0);
    return firstRule(r2, r * 64.0 * M * r2, 15.0 * (r2 - 1.0), extra, tol, limit);
}

// certify()'s second look when a zero lies within 1e-3 panel of the real axis, outside the
// open panel: v improved by treating such zeros as real.
Verdict withRealZeros(const PlanarSpeed& s, const Panel& p, const double mod[2], const double P[2], double tol,
                      Verdict v) {
    const int n = s.count;
    const double r = p.r;
    // A zero within 1e-3 panel of the real axis, outside the open panel, treated as real:
    // |t - z| = sqrt(d^2 + beta^2) becomes the polynomial d = |t - Re z| on the panel. The
    // difference is below min(beta, beta^2 / (2d)): over the panel it integrates to at most
    // beta^2 / 2 (1 + ln(2h / beta)) (h = 2r; the worst place is next to Re z), and the rule
    // (weights r w_i, nodes at d >= r (1 -+ x_i)) makes at most beta^2 / 2 kEndSum of it. Times
    // the largest other factor on the panel, |t - z_j| <= r (|zeta_j| + 1).
    // If Re z may lie inside the panel by delta (its slack), the kink of |t - Re z| may too: it
    // changes the integral by at most (delta r)^2 and the rule (weights summing to 2, nodes
    // within delta of the end) by at most 4 delta r^2, times the same factors.
    double kinks[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int k = 0; k < n; ++k) {
        const double X = std::fabs(p.x[k]), beta = (std::fabs(p.y[k]) + p.slack[k]) * r;
        if (!(X + p.slack[k] >= 1.0 && beta <= 1e-3 * r)) continue;
        const double h = 2.0 * r;
        const double q = beta > 0.0 ? 2.0 * h / beta : 0.0;  // F(h) / (beta^2 / 2): q up to 1, then 1 + ln q
        // Nodes nearer than r (1 - x_i) by up to delta r: at most twice the sum while
        // delta <= (1 - x_i) / 2 for every node.
        const double inside = X < 1.0 + p.slack[k] ? 1.0 - X + p.slack[k] : 0.0;
        if (inside > 0.5 * kEndGap) continue;
        double mass = beta == 0.0 ? 0.0
                                  : 0.5 * beta * beta * ((q <= 1.0 ? q : std::min(q, 1.0 + lnUpper(q))) + (inside > 0.0 ? 2.0 : 1.0) * kEndSum);
        mass += (inside * inside + 4.0 * inside) * r * r;
        kinks[k] = s.lead * mass * (n == 2 ? r * (mod[1 - k] + 1.0) : 1.0);
    }
    for (int mask = 1; mask < (1 << n); ++mask) {  // bit k: zero k treated as real
        double extra = 0.0, Pleft = std::numeric_limits<double>::infinity();
        for (int k = 0; k < n; ++k) {
            if (mask >> k & 1) extra += kinks[k];
            else Pleft = std::min(Pleft, P[k]);
        }
        if (!(extra <= tol)) continue;
        const int limit = v.rule < 0 ? kRuleCount : v.rule;
        Verdict c;
        if (Pleft == std::numeric_limits<double>::infinity()) {
            // every zero real: a polynomial of degree n on the panel, exact for every rule
            c.rule = 0;
            c.bound = extra;
        } else if (Pleft > 1.0) {
            c = gaussVerdict(s, p.r, mod, Pleft, extra, tol, limit);
        }
        if (c.rule >= 0 && (v.rule < 0 || c.rule < v.rule)) v = c;
    }
    return v;
}

}  // namespace

Verdict certify(const PlanarSpeed& s, const Panel& p, double tol) {
    Verdict v;
    const int n = s.count;
    if (n == 0 || s.lead == 0.0) {  // constant speed: every rule is exact
        v.rule = 0;
        return v;
    }
    if (!(p.r > 0.0)) return v;
    const double r = p.r;
    // Each zero in panel units, moved towards [-1, 1] by its slack (everything below grows
    // with |x| and |y|): an upper bound of |zeta|, and a lower bound of P = alpha^2, alpha the
    // semi-major axis of the Bernstein ellipse through zeta. alpha is half the sum of zeta's
    // distances d1, d2 to the foci -+1, where d1^2 + d2^2 = 2 (|zeta|^2 + 1) and
    // d1 d2 = |zeta^2 - 1| = |u + iv|, so P = (|zeta|^2 + 1 + |u + iv|) / 2; without a square
    // root, |u + iv| >= max(|u|, |v|, (|u| + |v|) / sqrt 2).
    double mod[2], P[2], half[2], uw[2];  // half: (|zeta|^2 + 1) / 2, uw: |u + iv|^2
    bool nearReal = false;
    auto look = [&](int k) {
        const double X = std::fabs(p.x[k]), Y = std::fabs(p.y[k]);
        const double x = std::max(X - p.slack[k], 0.0), y = std::max(Y - p.slack[k], 0.0);
        mod[k] = X + Y;
        const double u = x * x - y * y - 1.0, w = 2.0 * x * y;
        half[k] = 0.5 * (x * x + y * y + 1.0);
        uw[k] = u * u + w * w;
        P[k] = half[k] + 0.5 * std::max(std::max(std::fabs(u), w), 0.70710678118654752 * (std::fabs(u) + w));
        nearReal |= X + p.slack[k] >= 1.0 && Y + p.slack[k] <= 1e-3;
    };
    look(0);
    if (n == 2) look(1);
    // The zero that looks nearest gets the exact |u + iv| (one square root); the other keeps
    // its lower bound, which is all the minimum below needs.
    const int k0 = n == 2 && P[1] < P[0] ? 1 : 0;
    P[k0] = half[k0] + 0.5 * std::sqrt(uw[k0]);
    for (int k = 0; k < n; ++k) P[k] = std::min(std::max(P[k], 1.0), 1e200);
    // Every zero a branch point (the common case): the nearest one decides.
    const double Pmin = n == 2 ? std::min(P[0], P[1]) : P[0];
    if (Pmin > 1.0) v = gaussVerdict(s, r, mod, Pmin, 0.0, tol, kRuleCount);
    if (v.rule != 0 && nearReal) v = withRealZeros(s, p, mod, P, tol, v);
    return v.rule < 0 ? smallPanel(s, p, mod, tol) : v;
}


}  // namespace inbetween::speedbound
