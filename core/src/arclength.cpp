// Arc length by adaptive Gauss-Legendre quadrature, and the arc-length table. See
// arclength.hpp.
#include "inbetween/arclength.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__wasm_simd128__)
#include <wasm_simd128.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "check.hpp"
#include "speed_bound.hpp"

namespace inbetween {

using glm::dvec3;
using detail::fail;

namespace {

// Two doubles in one SIMD register where the target has them (GCC/Clang vector extension;
// only the square root needs the platform's intrinsic).
#if defined(__wasm_simd128__) || (defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__)))
#define INBETWEEN_F64X2 1
typedef double F64x2 __attribute__((vector_size(16)));
inline F64x2 sqrt2(F64x2 v) {
#if defined(__wasm_simd128__)
    return (F64x2)wasm_f64x2_sqrt((v128_t)v);
#else
    return _mm_sqrt_pd(v);
#endif
}
#endif

// The smallest relative tolerance honoured: 64 ulps (below it the sums' round-off rules).
constexpr double kMinTolerance = 64.0 * std::numeric_limits<double>::epsilon();

// 10-point Gauss-Legendre nodes and weights on [-1, 1] (EQ 40), as symmetric pairs
// (speed_bound.hpp holds them with the other orders).
constexpr const double* kNode = speedbound::kRules[speedbound::kRule10].node;
constexpr const double* kWeight = speedbound::kRules[speedbound::kRule10].weight;

// The integrand |dP/dt| of every segment in its local t (EQ 31-33): the derivative's
// power coefficients, evaluated by Horner. (EQ 34-35 square this into a quartic for a 2D
// cubic; evaluating P' directly is the same number, keeps z and works for any degree.)
// A view over coefficients owned elsewhere (a local vector, or the table's member).
struct Speed {
    const dvec3* coeffs;
    int degree;
    const double* breaks;
    bool planar;  // z is 0: skip it in the hot loop
    // Planar curves of degree <= 3: the zeros of every segment from zerosFirst on, computed
    // once per call (speed_bound.hpp); null otherwise.
    const speedbound::PlanarSpeed* zeros = nullptr;
    int zerosFirst = 0;
    // A curve held in the Bezier basis (high-degree B-splines): P' and the higher
    // derivatives come from the curve (de Casteljau), `coeffs` is not used.
    const Curve* bezier = nullptr;

    double local(int s, double t) const {
        if (bezier) return glm::length(bezier->localDerivative(s, t, 1));
        const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
        if (planar) {
            double x = c[degree].x, y = c[degree].y;
            for (int k = degree - 1; k >= 0; --k) {
                x = x * t + c[k].x;
                y = y * t + c[k].y;
            }
            return std::sqrt(x * x + y * y);
        }
        dvec3 r = c[degree];
        for (int k = degree - 1; k >= 0; --k) r = r * t + c[k];
        return glm::length(r);
    }
    // Distance from local t to the nearest root of the quadratic model of q = |P'|^2 there:
    // where |P'| = sqrt(q) stops being smooth. Next to a near-cusp (q' = 0) it is
    // |P'| / |P''|, the width of the speed's boundary layer; elsewhere it is larger.
    double layer(int s, double t) const {
        const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
        double C, B, A;  // q(t + x) ~ C + B x + A x^2
        if (bezier) {
            const dvec3 v = bezier->localDerivative(s, t, 1), d = bezier->localDerivative(s, t, 2),
                        e = 0.5 * bezier->localDerivative(s, t, 3);
            C = glm::dot(v, v);
            B = 2.0 * glm::dot(v, d);
            A = glm::dot(d, d) + 2.0 * glm::dot(v, e);
        } else if (planar && degree == 2) {  // cubic curves in the plane: P' = c0 + c1 t + c2 t^2
            const double vx = (c[2].x * t + c[1].x) * t + c[0].x, vy = (c[2].y * t + c[1].y) * t + c[0].y;
            const double dx = 2.0 * c[2].x * t + c[1].x, dy = 2.0 * c[2].y * t + c[1].y;
            C = vx * vx + vy * vy;
            B = 2.0 * (vx * dx + vy * dy);
            A = dx * dx + dy * dy + 2.0 * (vx * c[2].x + vy * c[2].y);
        } else {
            dvec3 v = c[degree], d(0.0), e(0.0);  // P', P'' and half the third derivative
            for (int k = degree - 1; k >= 0; --k) {
                e = e * t + d;
                d = d * t + v;
                v = v * t + c[k];
            }
            C = glm::dot(v, v);
            B = 2.0 * glm::dot(v, d);
            A = glm::dot(d, d) + 2.0 * glm::dot(v, e);
        }
        const double inf = std::numeric_limits<double>::infinity();
        if (C == 0.0) return 0.0;
        if (A == 0.0) return B != 0.0 ? std::fabs(C / B) : inf;
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return std::sqrt(C / A);  // modulus of the complex pair
        const double r = std::sqrt(disc), q = -0.5 * (B + (B >= 0.0 ? r : -r));
        const double x1 = q / A, x2 = q != 0.0 ? C / q : inf;
        return std::min(std::fabs(x1), std::fabs(x2));
    }
    // |dP/du| at local t of segment s.
    double perU(int s, double t) const { return local(s, t) / (breaks[s + 1] - breaks[s]); }
    // Integral of |dP/dt| over local [a, b] of segment s by the Gauss rule with `Pairs`
    // symmetric node pairs (EQ 41-43 for the 10-point rule). The planar case evaluates the
    // pairs mid -+ dx two at a time (SIMD lanes: WASM simd128, x86-64 SSE2), Horner on both
    // and one two-lane square root.
    template <int Pairs>
    double rule(int s, double a, double b, const double* node, const double* weight) const {
        const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
        double sum = 0.0;
#ifdef INBETWEEN_F64X2
        if (planar && !bezier) {
            const dvec3* c = coeffs + static_cast<std::size_t>(s) * (degree + 1);
            F64x2 acc = {0.0, 0.0};
            if (degree == 2) {  // cubic curves, the common case: Horner unrolled
                for (int i = 0; i < Pairs; ++i) {
                    const double dx = half * node[i];
                    const F64x2 t = {mid - dx, mid + dx};
                    const F64x2 x = (c[2].x * t + c[1].x) * t + c[0].x, y = (c[2].y * t + c[1].y) * t + c[0].y;
                    acc += weight[i] * sqrt2(x * x + y * y);
                }
                return (acc[0] + acc[1]) * half;
            }
            for (int i = 0; i < Pairs; ++i) {
                const double dx = half * node[i];
                const F64x2 t = {mid - dx, mid + dx};
                F64x2 x = {c[degree].x, c[degree].x}, y = {c[degree].y, c[degree].y};
                for (int k = degree - 1; k >= 0; --k) {
                    x = x * t + c[k].x;
                    y = y * t + c[k].y;
                }
                acc += weight[i] * sqrt2(x * x + y * y);
            }
            return (acc[0] + acc[1]) * half;
        }
#endif
        for (int i = 0; i < Pairs; ++i) {
            const double dx = half * node[i];
            sum += weight[i] * (local(s, mid + dx) + local(s, mid - dx));
        }
        return sum * half;
    }
    double gauss(int s, double a, double b) const { return rule<5>(s, a, b, kNode, kWeight); }
    double gauss(int s, double a, double b, const speedbound::Rule& r) const {
        switch (r.pairs) {
            case 2: return rule<2>(s, a, b, r.node, r.weight);
            case 3: return rule<3>(s, a, b, r.node, r.weight);
            case 4: return rule<4>(s, a, b, r.node, r.weight);
            case 5: return rule<5>(s, a, b, r.node, r.weight);
            case 6: return rule<6>(s, a, b, r.node, r.weight);
            case 7: return rule<7>(s, a, b, r.node, r.weight);
            case 8: return rule<8>(s, a, b, r.node, r.weight);
            case 10: return rule<10>(s, a, b, r.node, r.weight);
            case 12: return rule<12>(s, a, b, r.node, r.weight);
            case 14: return rule<14>(s, a, b, r.node, r.weight);
            case 16: return rule<16>(s, a, b, r.node, r.weight);
            case 20: return rule<20>(s, a, b, r.node, r.weight);
            case 24: return rule<24>(s, a, b, r.node, r.weight);
            default: return rule<32>(s, a, b, r.node, r.weight);
        }
    }
};

}  // namespace

// A vector whose first N elements live inside it: length() of a curve with a few low-degree
// segments makes no heap allocation (in WASM a malloc/free pair costs as much as several
// speed evaluations).
template <class T, std::size_t N>
class SmallVec {
public:
    std::size_t size() const { return n_; }
    T* data() { return heap_.empty() ? inline_ : heap_.data(); }
    const T* data() const { return heap_.empty() ? inline_ : heap_.data(); }
    T& operator[](std::size_t i) { return data()[i]; }
    const T& operator[](std::size_t i) const { return data()[i]; }
    void resize(std::size_t n) {
        if (n > N || !heap_.empty()) {
            if (heap_.empty()) heap_.assign(inline_, inline_ + n_);
            heap_.resize(n);
        }
        n_ = n;
    }
    void push_back(const T& v) {
        resize(n_ + 1);
        data()[n_ - 1] = v;
    }

private:
    T inline_[N];
    std::vector<T> heap_;
    std::size_t n_ = 0;
};

// Power coefficients of dP/dt for every segment (degree - 1 each, at least one), into out
// (a std::vector or a SmallVec).
template <class Out>
void derivativeCoefficients(const Curve& c, int& degree, Out& out) {
    degree = std::max(c.degree() - 1, 0);
    const int n = c.degree() + 1;  // coefficients per segment of P
    const dvec3* a = c.coefficients().data();
    out.resize(static_cast<std::size_t>(c.segments()) * (degree + 1));
    if (c.basis() == Curve::Basis::Bezier) {  // Speed evaluates such a curve itself
        for (std::size_t i = 0; i < out.size(); ++i) out[i] = dvec3(0.0);
        return;
    }
    for (int s = 0; s < c.segments(); ++s)
        for (int k = 0; k <= degree; ++k)
            out[static_cast<std::size_t>(s) * (degree + 1) + k] =
                k + 1 < n ? double(k + 1) * a[static_cast<std::size_t>(s) * n + k + 1] : dvec3(0.0);
}

namespace {

// Adaptive subdivision (Fig. 36, with its errata fixed): a panel is accepted when its
// 10-point rule agrees with the sum over its halves, but never before `minDepth` splits
// (Fig. 35c: a coarse panel can agree with its halves by chance), never below round-off,
// and never while it is wider than four times the speed's boundary layer at either end. That
// layer (Speed::layer; |P'| / |P''| next to a near-cusp) is the distance to the complex
// singularity of |P'(t)|; a wider panel is outside the regime where whole-vs-halves estimates the
// error (seen: 4e-11 relative error reported as 4e-12). Layers under 1e-6 of the panel
// are true cusps in effect: there |P'| is |P''| |t - c| to round-off, which the rule
// integrates exactly. `accept(s, a, mid, b, left, right)` sees the accepted panels in order.
struct Adaptive {
    const Speed& speed;
    int minDepth, maxDepth;
    double errorSum = 0.0;
    int panels = 0;
    long budget = 1L << 22;  // evaluation budget: a pathological curve still terminates

    bool resolved(double width, double layer) const { return layer < 1e-6 * width || width <= 4.0 * layer; }

    template <class Accept>
    double start(int s, double a, double b, double whole, double tol, Accept& accept) {
        return run(s, a, b, whole, tol, 0, speed.layer(s, a), speed.layer(s, b), accept);
    }

    template <class Accept>
    double run(int s, double a, double b, double whole, double tol, int depth, double layerA, double layerB,
               Accept& accept) {
        const double mid = 0.5 * (a + b);
        const double left = speed.gauss(s, a, mid), right = speed.gauss(s, mid, b);
        budget -= 2;
        const double diff = std::fabs(whole - (left + right));
        const double roundoff = 64.0 * std::numeric_limits<double>::epsilon() * std::fabs(left + right);
        const bool small = (diff <= tol || diff <= roundoff) && resolved(b - a, layerA) && resolved(b - a, layerB);
        if (depth >= minDepth && (small || depth >= maxDepth || budget <= 0 || !(mid > a && mid < b))) {
            errorSum += diff;
            ++panels;
            accept(s, a, mid, b, left, right);
            return left + right;
        }
        const double layerM = speed.layer(s, mid);
        return run(s, a, mid, left, 0.5 * tol, depth + 1, layerA, layerM, accept) +
               run(s, mid, b, right, 0.5 * tol, depth + 1, layerM, layerB, accept);
    }
};

void checkOptions(const IntegrationOptions& o, const char* fn) {
    detail::requirePositive(o.tolerance, fn, "tolerance");
    if (o.tolerance > 1.0) fail(fn, ": tolerance (relative) must be <= 1 (got ", o.tolerance, ")");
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
    SmallVec<double, 16> g;  // P'.P'' has degree 2n - 1
    g.resize(static_cast<std::size_t>(2 * n));
    for (int k = 0; k < 2 * n; ++k) g[k] = 0.0;
    for (int i = 0; i <= n; ++i)
        for (int j = 1; j <= n; ++j) g[i + j - 1] += j * glm::dot(d[i], d[j]);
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

// Curve::segmentAt for a u already checked (arcLength checks u1 and u2 once).
int segmentOf(const Curve& c, double u) {
    const auto& br = c.breakpoints();
    const int s = static_cast<int>(std::upper_bound(br.begin(), br.end(), u) - br.begin()) - 1;
    return std::min(std::max(s, 0), c.segments() - 1);
}

// [u1, u2] cut at the breakpoints (the speed is only smooth inside a segment) and at the
// speed's sharp minima (sharpMinima), in local t.
using Pieces = SmallVec<Piece, 8>;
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
            // A cut within 1e-9 (local t) of a piece end (seen: round-off
            // "extrema" of a degenerate segment whose coefficients are ~1e-24) made pieces
            // of zero width in u: repeated table entries at uMax and 0/0 = NaN in distance().
            if (!(cut - a > 1e-9 && end - cut > 1e-9)) return;
            out.push_back({s, a, cut, (cut - a) * h});
            a = cut;
        });
        out.push_back({s, a, end, (end - a) * h});
    }
    return out;
}

// Integrates every piece adaptively to relative `tol`; returns the length.
template <class Accept>
double integrate(const Speed& speed, const Pieces& pieces, const IntegrationOptions& o,
                 Adaptive& ad, double& absTol, Accept& accept) {
    double coarse = 0.0, width = 0.0;
    SmallVec<double, 8> first;
    first.resize(pieces.size());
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
        total += ad.start(p.segment, p.a, p.b, first[i], absTol * p.width / width, accept);
    }
    return total;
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

// ---- ArcLengthTable ----------------------------------------------------------------
//
// Inside one node interval [u_k, u_k+1] the exact length from u_k is kept as a polynomial:
// the speed's Legendre series from its values at the 10 Gauss nodes of the interval
// (exact discrete transform for degree <= 9), integrated term by term. Its value at the
// interval's end is the 10-point rule itself, and it is checked at build time against the
// 10-point rule over partial intervals; intervals that fail are split. distance(u) and
// the Newton iteration of parameter(s) evaluate it by Horner: no square root per query.

namespace {

constexpr int kQ = 11;  // coefficients of the integrated series (degree 10)

// Monomial coefficients (in y on [-1, 1]) of Q(y) = integral over [-1, y] of the
// Legendre interpolant of f, times the half width `half` (so Q is in length units).
void integratedSeries(const double f[10], double half, double q[kQ]) {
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
    // Nodes in the order f is given: -x4..-x0, x0..x4.
    double y[10], w[10];
    for (int i = 0; i < 5; ++i) {
        y[4 - i] = -kNode[i];
        w[4 - i] = kWeight[i];
        y[5 + i] = kNode[i];
        w[5 + i] = kWeight[i];
    }
    for (int k = 0; k < kQ; ++k) q[k] = 0.0;
    for (int n = 0; n < 10; ++n) {
        double c = 0.0;
        for (int i = 0; i < 10; ++i) c += w[i] * f[i] * evalP(n, y[i]);
        c *= (2 * n + 1) / 2.0;
        // Integral of P_n from -1 to y: y + 1 for n = 0, (P_n+1 - P_n-1) / (2n + 1) otherwise.
        if (n == 0) {
            q[0] += c * half;
            q[1] += c * half;
        } else {
            for (int k = 0; k < kQ; ++k) q[k] += c * half * (P[n + 1][k] - P[n - 1][k]) / (2 * n + 1);
        }
    }
}

double horner(const double* q, double y) {
    double r = q[kQ - 1];
    for (int k = kQ - 2; k >= 0; --k) r = r * y + q[k];
    return r;
}

// Value and derivative together (one pass). T: double, or two SIMD lanes of them.
template <class T>
void horner2(const double* q, T y, T& value, T& slope) {
    T d = 0.0 * y, v = d + q[kQ - 1];
    for (int k = kQ - 2; k >= 0; --k) {
        d = d * y + v;
        v = v * y + q[k];
    }
    value = v;
    slope = d;
}

// The same degree-10 polynomial by Estrin's scheme: a dependency chain of 5 steps instead
// of Horner's 10, for the per-query evaluations of parameter(s).
inline double estrin(const double* c, double z) {
    const double z2 = z * z, z4 = z2 * z2, z8 = z4 * z4;
    const double q0 = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
    const double q1 = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
    const double q2 = (c[8] + c[9] * z) + c[10] * z2;
    return (q0 + q1 * z4) + q2 * z8;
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

// Pieces of u(s) (see buildPieces): degree 7, by Estrin's scheme (a chain of 3 steps).
// T: double, or two SIMD lanes of them.
constexpr int kPieceDegree = 7;
constexpr int kPieceCoeffs = kPieceDegree + 1;
template <class T>
inline T estrin7(const double* c, T x) {
    const T x2 = x * x, x4 = x2 * x2;
    return ((c[0] + c[1] * x) + (c[2] + c[3] * x) * x2) + ((c[4] + c[5] * x) + (c[6] + c[7] * x) * x2) * x4;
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
        const double pi = 3.14159265358979323846;
        const int d = N - 1;
        for (int i = 0; i < N; ++i) {
            const double angle = lobatto ? pi * i / d : pi * (i + 0.5) / N;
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

// Safeguarded Newton on F(y) = q(y) - target, q a node interval's length polynomial, from
// the first guess y: the bracket [lo, hi] shrinks at every evaluation and a step that would
// leave it becomes a bisection. Stops at |F| <= stop.
double solveLength(const double* q, double target, double y, double stop) {
    double lo = -1.0, hi = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
        double F, slope;
        horner2(q, y, F, slope);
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

ArcLengthTable::ArcLengthTable(const Curve& curve, const ArcLengthTableOptions& options)
    : curve_(curve), method_(options.method) {
    const char* fn = "ArcLengthTable";
    detail::requirePositive(options.tolerance, fn, "tolerance");
    if (options.tolerance > 1.0) fail(fn, ": tolerance (relative) must be <= 1 (got ", options.tolerance, ")");
    if (method_ != TableMethod::Adaptive && method_ != TableMethod::ForwardDifference)
        fail(fn, ": method must be Adaptive or ForwardDifference");
    if (method_ == TableMethod::ForwardDifference && (options.samples < 1 || options.samples > 10000000))
        fail(fn, ": samples must lie in [1, 10000000] (got ", options.samples, ")");

    // 1. Adaptive integration over the whole domain; its accepted half panels (Fig. 36).
    derivativeCoefficients(curve_, speedDegree_, speedCoeffs_);
    const auto& br = curve_.breakpoints();
    Speed speed{speedCoeffs_.data(), speedDegree_, br.data(), curve_.dim() <= 2};
    if (curve_.basis() == Curve::Basis::Bezier) speed.bezier = &curve_;
    IntegrationOptions io;
    // As for arcLength(): a tolerance below 64 ulps acts as 64 ulps (below it the checks of
    // step 2 would only compare round-off, and split without end).
    const double eps = std::numeric_limits<double>::epsilon();
    io.tolerance = std::max(options.tolerance, kMinTolerance);
    Adaptive ad{speed, io.minDepth, io.maxDepth};
    struct Half { int s; double a, b; };
    std::vector<Half> halves;
    std::vector<ArcLengthEntry> adaptiveEntries{{curve_.uMin(), 0.0}};
    double cumulative = 0.0;
    auto toU = [&](int s, double t) { return t == 1.0 ? br[s + 1] : br[s] + (br[s + 1] - br[s]) * t; };
    auto record = [&](int s, double a, double mid, double b, double left, double right) {
        halves.push_back({s, a, mid});
        halves.push_back({s, mid, b});
        adaptiveEntries.push_back({toU(s, mid), cumulative + left});
        adaptiveEntries.push_back({toU(s, b), cumulative + left + right});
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

    // 2. Node intervals, each with its length polynomial (checked against the 10-point rule
    // over partial intervals to a quarter of the tolerance) and, where it can be had, its
    // inverse u(s): Chebyshev interpolation at 11 points of solutions found by Newton,
    // checked to reproduce the length polynomial to a quarter of the tolerance. An interval
    // failing either check is split; the inverse alone is given up after 6 splits (next to
    // a stop u(s) has a square-root shape), and those intervals start Newton from a Hermite
    // guess instead.
    const double width = curve_.uMax() - curve_.uMin();
    nodeU_.push_back(curve_.uMin());
    nodeS_.push_back(0.0);
    double s0 = 0.0;
    struct Interval { int s; double a, b; int splits; };
    std::vector<Interval> stack;
    for (auto it = halves.rbegin(); it != halves.rend(); ++it) stack.push_back({it->s, it->a, it->b, 0});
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
        integratedSeries(f, half, q);  // in local t; |dP/dt| dt = |dP/du| du
        // Its share of a quarter of the tolerance, but not below the round-off of the values
        // compared (~eps of the interval's length for either).
        double size = 0.0;
        for (double c : q) size += std::fabs(c);
        const double budget = std::max(0.25 * absTol_ * std::max(half * 2 * h / width, 1e-3), 64.0 * eps * size);
        bool ok = true;
        for (double y : {-0.75, -0.4, -0.1, 0.2, 0.55, 0.85}) {
            const double exact = speed.gauss(iv.s, iv.a, mid + half * y);
            if (std::fabs(horner(q, y) - exact) > budget) { ok = false; break; }
        }
        if (!ok && splittable) { split(); continue; }

        const double ds = horner(q, 1.0);
        double inverse[kQ] = {};
        bool invertible = ds > 0.0;
        if (invertible) {
            static const ChebyshevFit<kQ> fit(false);
            double ys[kQ];
            for (int j = 0; j < kQ; ++j)
                ys[j] = solveLength(q, ds * 0.5 * (fit.z[j] + 1.0), fit.z[j], 1e-4 * absTol_);  // data: tight
            fit.apply(ys, inverse);
            for (double z : {-0.999, -0.95, -0.8, -0.6, -0.35, -0.1, 0.1, 0.35, 0.6, 0.8, 0.95, 0.999}) {
                const double y = std::min(std::max(estrin(inverse, z), -1.0), 1.0);
                if (!(std::fabs(estrin(q, y) - ds * 0.5 * (z + 1.0)) <= 0.25 * absTol_)) { invertible = false; break; }
            }
            if (!invertible && splittable && iv.splits < 6) { split(); continue; }
        }
        nodePoly_.insert(nodePoly_.end(), q, q + kQ);
        nodeInverse_.insert(nodeInverse_.end(), inverse, inverse + kQ);
        nodeHasInverse_.push_back(invertible);
        nodeSegment_.push_back(iv.s);
        s0 += ds;
        nodeU_.push_back(toU(iv.s, iv.b));
        nodeS_.push_back(s0);
    }
    total_ = s0;
    nodeSpeed_.resize(nodeU_.size());
    for (std::size_t k = 0; k < nodeU_.size(); ++k) {
        const int s = k < nodeSegment_.size() ? nodeSegment_[k] : nodeSegment_.back();
        nodeSpeed_[k] = speed.perU(s, (nodeU_[k] - br[s]) / (br[s + 1] - br[s]));
    }
    buildPieces();

    // 3. The entries the user sees.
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
constexpr double kPi = 3.14159265358979323846;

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
#ifdef INBETWEEN_F64X2
using Lanes = F64x2;
constexpr int kLanes = 2;
inline Lanes lanes(const double* p) { return Lanes{p[0], p[1]}; }
#else
using Lanes = double;
constexpr int kLanes = 1;
inline Lanes lanes(const double* p) { return p[0]; }
#endif
inline double lane(const Lanes& v, int i) {
#ifdef INBETWEEN_F64X2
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
        horner2<Lanes>(q, (estrin7<Lanes>(c, x) - u0) * toY - 1.0, v, slope);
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
    return nodeS_[k] + horner(&nodePoly_[static_cast<std::size_t>(k) * kQ], y);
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
    const double slack = 1e-12 * std::max(total_, curve_.sizeScale());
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
                   ? std::min(std::max(estrin(&nodeInverse_[static_cast<std::size_t>(k) * kQ], 2.0 * x - 1.0), -1.0), 1.0)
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
    const double slack = 1e-12 * std::max(total_, curve_.sizeScale()), lo = -slack, hi = total_ + slack;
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
