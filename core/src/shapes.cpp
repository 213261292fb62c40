// SPDX-License-Identifier: MIT
// Key-frame shape interpolation: association of key shapes (Figs. 77, 124), splines over
// time through the keys (Figs. 76-77) and moving point constraints (Fig. 80).
//
// The method text shows only the pictures' captions: Fig. 124 associates two boundaries by
// normalized arc length and inserts vertices so both hold the union of the positions
// (0, .2, .25, .4, .7 against 0, .3, .55, .7); Fig. 77 pairs equal counts one to one. What
// the text leaves open is decided here (and documented in shapes.hpp):
// - the start vertex and direction of closed rings: the alignment minimizing the summed
//   squared distance between the two rings sampled at M uniform arc-length positions, all
//   M cyclic offsets at once by FFT cross-correlation (forward) and convolution (reversed);
//   the best offset is refined by a parabola through its neighbours' costs;
// - vertices of different keys closer than kMerge in normalized arc length share one
//   common vertex (each keeps its own original position);
// - several keys: each is aligned to the previous one; the maps v = frac(D u + offset)
//   (D = +-1) compose, so every key is a fixed shift / flip of shape 0's arc length.
#include "inbetween/shapes.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iterator>
#include <string>

#include "check.hpp"
#include "constants.hpp"
#include "shapes_internal.hpp"

namespace inbetween {

namespace {

using glm::dvec2;
using detail::fail;
using cplx = std::complex<double>;

using detail::kPi;
constexpr double kMerge = 1e-10;      // normalized arc length: vertices this close share one
constexpr double kTie = 1e-9;         // relative cost margin a later candidate must beat
constexpr int kMaxSamples = 1 << 24;  // search resolution cap

double frac(double x) {
    const double f = x - std::floor(x);
    return f >= 1.0 ? 0.0 : f;
}

std::size_t nextPow2(std::size_t n) {
    std::size_t p = 1;
    while (p < n) p <<= 1;
    return p;
}

// ---- a key shape with its normalized arc-length parameters ---------------------------------

struct Ring {
    const std::vector<dvec2>* pts = nullptr;
    std::vector<double> s;  // s[0] = 0, non-decreasing; open: s[n-1] = 1; closed: < 1
    bool closed = false;
    double length = 0.0;

    std::size_t size() const { return pts->size(); }
    const dvec2& p(std::size_t i) const { return (*pts)[i]; }

    // The point at normalized arc length u (closed: any u, taken mod 1; open: clamped).
    dvec2 at(double u) const {
        const std::size_t n = size();
        if (closed) u = frac(u);
        else u = std::min(1.0, std::max(0.0, u));
        // Last vertex with s <= u: its edge holds u.
        std::size_t i = static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), u) - s.begin());
        i = i == 0 ? 0 : i - 1;
        if (!closed && i >= n - 1) return p(n - 1);
        const std::size_t j = (i + 1) % n;
        const double s1 = (i + 1 < n) ? s[i + 1] : 1.0;
        const double h = s1 - s[i];
        if (!(h > 0.0)) return p(i);
        const double w = (u - s[i]) / h;
        return p(i) + (p(j) - p(i)) * w;
    }
};

Ring makeRing(const KeyShape& shape) {
    Ring r;
    r.pts = &shape.points;
    r.closed = shape.closed;
    const std::size_t n = shape.points.size();
    r.s.resize(n);
    double acc = 0.0;
    r.s[0] = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        acc += glm::length(shape.points[i] - shape.points[i - 1]);
        r.s[i] = acc;
    }
    if (shape.closed) acc += glm::length(shape.points[0] - shape.points[n - 1]);
    r.length = acc;
    for (std::size_t i = 1; i < n; ++i) r.s[i] /= acc;
    if (!shape.closed) r.s[n - 1] = 1.0;
    return r;
}

// M points at uniform normalized arc length (closed: m / M; open: m / (M - 1)), centred on
// their mean. Returns the sum of squared norms after centring.
double resample(const Ring& r, std::size_t M, std::vector<cplx>& out) {
    out.assign(M, cplx(0.0, 0.0));
    const std::size_t n = r.size();
    std::size_t i = 0;  // current edge: from vertex i
    dvec2 mean(0.0);
    for (std::size_t m = 0; m < M; ++m) {
        const double u = r.closed ? static_cast<double>(m) / static_cast<double>(M)
                                  : static_cast<double>(m) / static_cast<double>(M - 1);
        const std::size_t last = r.closed ? n - 1 : n - 2;
        while (i < last && r.s[i + 1] <= u) ++i;
        const std::size_t j = (i + 1) % n;
        const double s1 = (i + 1 < n) ? r.s[i + 1] : 1.0;
        const double h = s1 - r.s[i];
        const double w = h > 0.0 ? std::min(1.0, std::max(0.0, (u - r.s[i]) / h)) : 0.0;
        const dvec2 q = r.p(i) + (r.p(j) - r.p(i)) * w;
        out[m] = cplx(q.x, q.y);
        mean += q;
    }
    mean /= static_cast<double>(M);
    double ss = 0.0;
    for (auto& z : out) {
        z -= cplx(mean.x, mean.y);
        ss += std::norm(z);
    }
    return ss;
}

// Vertices themselves, centred (Index mode), optionally zero-padded to P.
double vertices(const Ring& r, std::size_t P, std::vector<cplx>& out) {
    const std::size_t n = r.size();
    out.assign(P, cplx(0.0, 0.0));
    dvec2 mean(0.0);
    for (std::size_t i = 0; i < n; ++i) mean += r.p(i);
    mean /= static_cast<double>(n);
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const dvec2 q = r.p(i) - mean;
        out[i] = cplx(q.x, q.y);
        ss += q.x * q.x + q.y * q.y;
    }
    return ss;
}

// ---- FFT: iterative radix-2, in place; n a power of two -----------------------------------

// exp(-2 pi i k / n) for k < n / 2, computed directly (not by repeated multiplication) to keep
// the round-off at an ulp; shared by the forward and inverse transforms of one size.
std::vector<cplx> twiddles(std::size_t n) {
    std::vector<cplx> tw(n / 2);
    for (std::size_t k = 0; k < n / 2; ++k) {
        const double ang = -2.0 * kPi * static_cast<double>(k) / static_cast<double>(n);
        tw[k] = cplx(std::cos(ang), std::sin(ang));
    }
    return tw;
}

void fft(std::vector<cplx>& a, const std::vector<cplx>& tw, bool inverse) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1;
        for (; j & bit; bit >>= 1) j ^= bit;
        j ^= bit;
        if (i < j) std::swap(a[i], a[j]);
    }
    // std::complex<double> is an array of two doubles (real, imaginary) by the standard.
    double* z = reinterpret_cast<double*>(a.data());
    for (std::size_t i = 0; i + 1 < n; i += 2) {  // length 2: the twiddle is 1
        const double ur = z[2 * i], ui = z[2 * i + 1], vr = z[2 * i + 2], vi = z[2 * i + 3];
        z[2 * i] = ur + vr;
        z[2 * i + 1] = ui + vi;
        z[2 * i + 2] = ur - vr;
        z[2 * i + 3] = ui - vi;
    }
    const double sign = inverse ? -1.0 : 1.0;  // the inverse uses conj(twiddle)
    std::vector<double> w(n);                   // one stage's twiddles, contiguous
    for (std::size_t len = 4; len <= n; len <<= 1) {
        const std::size_t half = len / 2, step = n / len;
        for (std::size_t k = 0; k < half; ++k) {
            w[2 * k] = tw[k * step].real();
            w[2 * k + 1] = sign * tw[k * step].imag();
        }
        for (std::size_t i = 0; i < n; i += len) {
            double* lo = z + 2 * i;
            double* hi = z + 2 * (i + half);
            for (std::size_t k = 0; k < half; ++k) {
                const double wr = w[2 * k], wi = w[2 * k + 1];
                const double xr = hi[2 * k], xi = hi[2 * k + 1];
                const double vr = xr * wr - xi * wi, vi = xr * wi + xi * wr;
                const double ur = lo[2 * k], ui = lo[2 * k + 1];
                lo[2 * k] = ur + vr;
                lo[2 * k + 1] = ui + vi;
                hi[2 * k] = ur - vr;
                hi[2 * k + 1] = ui - vi;
            }
        }
    }
    if (inverse) {
        const double inv = 1.0 / static_cast<double>(n);
        for (auto& v : a) v *= inv;
    }
}

// Re sum_m conj(a_m) b_{m+k} (forward) and Re sum_m conj(a_m) b_{k-m} (reversed), every k,
// indices mod P = a.size(): the correlation and convolution theorems. a and b are consumed.
void correlate(std::vector<cplx>& a, std::vector<cplx>& b, std::vector<double>& fwd, std::vector<double>& rev,
               bool wantRev) {
    const std::size_t P = a.size();
    const std::vector<cplx> tw = twiddles(P);
    fft(a, tw, false);
    fft(b, tw, false);
    std::vector<cplx> c(P);
    for (std::size_t q = 0; q < P; ++q) c[q] = std::conj(a[q]) * b[q];
    fft(c, tw, true);
    fwd.resize(P);
    for (std::size_t k = 0; k < P; ++k) fwd[k] = c[k].real();
    if (!wantRev) return;
    // FFT(conj a)[q] = conj(FFT(a)[-q]).
    for (std::size_t q = 0; q < P; ++q) c[q] = std::conj(a[q == 0 ? 0 : P - q]) * b[q];
    fft(c, tw, true);
    rev.resize(P);
    for (std::size_t k = 0; k < P; ++k) rev[k] = c[k].real();
}

// ---- pair alignment ------------------------------------------------------------------------

// Key B relative to key A: v = D u + offset (closed: mod 1; Index mode: vertex j = D i +
// shift mod n), cost = mean squared distance on the samples.
struct Match {
    int D = 1;
    double offset = 0.0;
    long shift = 0;
    double cost = 0.0;
};

struct Pick {
    int D = 1;
    std::size_t k = 0;
    double cost = 0.0;
};

// The best (direction, offset) over the cost arrays; later candidates must be better by the
// tie margin, so ties keep the drawn direction and the smallest offset.
Pick pickBest(const std::vector<double>& cf, const std::vector<double>* cr, std::size_t count, double scale) {
    Pick best{1, 0, cf[0]};
    const double tol = kTie * scale;
    for (std::size_t k = 1; k < count; ++k)
        if (cf[k] < best.cost - tol) best = {1, k, cf[k]};
    if (cr)
        for (std::size_t k = 0; k < count; ++k)
            if ((*cr)[k] < best.cost - tol) best = {-1, k, (*cr)[k]};
    return best;
}

// Within the search's resolution the offset is a guess: snap it so the nearest pair of
// vertices (one of A, one of B) coincides, when they are closer than `within`. Equal shapes
// then share every vertex, and in general one pair of originals meets exactly.
void snapOffset(const Ring& A, const Ring& B, Match& m, double within) {
    double best = within;
    double snapped = m.offset;
    for (std::size_t j = 0; j < B.size(); ++j) {
        const double u = frac(m.D * (B.s[j] - m.offset));  // B's vertex j on A's parameter
        std::size_t i = static_cast<std::size_t>(std::upper_bound(A.s.begin(), A.s.end(), u) - A.s.begin());
        for (std::size_t c : {i == 0 ? A.size() - 1 : i - 1, i % A.size()}) {
            double d = std::fabs(u - A.s[c]);
            d = std::min(d, 1.0 - d);
            if (d < best) {
                best = d;
                snapped = frac(B.s[j] - m.D * A.s[c]);  // D (v_j - offset) = s_c
            }
        }
    }
    m.offset = snapped;
}

Match matchArcLength(const Ring& A, const Ring& B, std::size_t M, const AssociationOptions& o) {
    std::vector<cplx> a, b;
    const double sa = resample(A, M, a);
    const double sb = resample(B, M, b);
    const double scale = sa + sb;
    Match m;
    const double invM = 1.0 / static_cast<double>(M);
    if (A.closed && o.rotate) {
        std::vector<double> rf, rr;
        correlate(a, b, rf, rr, o.reverse);
        std::vector<double> cf(M), cr;
        for (std::size_t k = 0; k < M; ++k) cf[k] = std::max(0.0, scale - 2.0 * rf[k]);
        if (o.reverse) {
            cr.resize(M);
            for (std::size_t k = 0; k < M; ++k) cr[k] = std::max(0.0, scale - 2.0 * rr[k]);
        }
        const Pick p = pickBest(cf, o.reverse ? &cr : nullptr, M, scale);
        const std::vector<double>& c = p.D > 0 ? cf : cr;
        // Parabola through the costs at k - 1, k, k + 1 (cyclic): sub-sample offset.
        const double cm = c[(p.k + M - 1) % M], c0 = c[p.k], cp = c[(p.k + 1) % M];
        const double den = cm - 2.0 * c0 + cp;
        double x = 0.0;
        if (den > 0.0) x = std::min(0.5, std::max(-0.5, 0.5 * (cm - cp) / den));
        m.D = p.D;
        m.offset = frac((static_cast<double>(p.k) + x) * invM);
        m.cost = c0 * invM;
        snapOffset(A, B, m, 0.5 * invM);
        return m;
    }
    // No rotation: offset 0 (closed) or the ends (open), forward or reversed.
    double cf = 0.0, cr = 0.0;
    for (std::size_t i = 0; i < M; ++i) {
        cf += std::norm(a[i] - b[i]);
        const std::size_t j = A.closed ? (M - i) % M : M - 1 - i;
        cr += std::norm(a[i] - b[j]);
    }
    m.cost = cf * invM;
    if (o.reverse && cr < cf - kTie * scale) {
        m.D = -1;
        m.offset = A.closed ? 0.0 : 1.0;
        m.cost = cr * invM;
    }
    return m;
}

Match matchIndex(const Ring& A, const Ring& B, const AssociationOptions& o) {
    const std::size_t n = A.size();
    Match m;
    const double invN = 1.0 / static_cast<double>(n);
    if (A.closed && o.rotate) {
        // Cyclic correlation of length n from a linear one, zero-padded to P >= 2n.
        const std::size_t P = nextPow2(2 * n);
        std::vector<cplx> a, b;
        const double sa = vertices(A, P, a);
        const double sb = vertices(B, P, b);
        const double scale = sa + sb;
        std::vector<double> lf, lr;
        correlate(a, b, lf, lr, o.reverse);
        std::vector<double> cf(n), cr;
        for (std::size_t k = 0; k < n; ++k) {
            const double r = lf[k] + (k > 0 ? lf[P - (n - k)] : 0.0);
            cf[k] = std::max(0.0, scale - 2.0 * r);
        }
        if (o.reverse) {
            cr.resize(n);
            for (std::size_t k = 0; k < n; ++k) cr[k] = std::max(0.0, scale - 2.0 * (lr[k] + lr[k + n]));
        }
        const Pick p = pickBest(cf, o.reverse ? &cr : nullptr, n, scale);
        m.D = p.D;
        m.shift = static_cast<long>(p.k);
        m.cost = p.cost * invN;
        return m;
    }
    std::vector<cplx> a, b;
    const double scale = vertices(A, n, a) + vertices(B, n, b);
    double cf = 0.0, cr = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        cf += std::norm(a[i] - b[i]);
        cr += std::norm(a[i] - b[A.closed ? (n - i) % n : n - 1 - i]);
    }
    m.cost = cf * invN;
    if (o.reverse && cr < cf - kTie * scale) {
        m.D = -1;
        m.shift = A.closed ? 0 : static_cast<long>(n) - 1;
        m.cost = cr * invN;
    }
    return m;
}

// Shapes in a fixed order independent of how they were passed: count, then coordinates.
bool canonicalLess(const KeyShape& a, const KeyShape& b) {
    if (a.points.size() != b.points.size()) return a.points.size() < b.points.size();
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        if (a.points[i].x != b.points[i].x) return a.points[i].x < b.points[i].x;
        if (a.points[i].y != b.points[i].y) return a.points[i].y < b.points[i].y;
    }
    return false;
}

// B relative to A, computed in canonical order and inverted when swapped: from
// u = D' v + o' follows v = D' u - D' o'.
Match matchPair(const KeyShape& sa, const Ring& A, const KeyShape& sb, const Ring& B, bool byIndex,
                std::size_t M, const AssociationOptions& o) {
    const bool swap = canonicalLess(sb, sa);
    const Ring& X = swap ? B : A;
    const Ring& Y = swap ? A : B;
    Match m = byIndex ? matchIndex(X, Y, o) : matchArcLength(X, Y, M, o);
    if (!swap) return m;
    Match r = m;
    if (byIndex) {
        const long n = static_cast<long>(A.size());
        r.shift = ((-m.D * m.shift) % n + n) % n;
    } else {
        r.offset = A.closed ? frac(-m.D * m.offset) : -m.D * m.offset;
    }
    return r;
}

// ---- validation ----------------------------------------------------------------------------

}  // namespace

void detail::validateKeyShapes(const std::vector<KeyShape>& shapes, const char* fn) {
    if (shapes.size() < 2) fail(fn, ": shapes needs at least 2 key shapes (got ", shapes.size(), ")");
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        const KeyShape& s = shapes[k];
        if (s.closed != shapes[0].closed)
            fail(fn, ": shapes[", k, "] is ", s.closed ? "closed" : "open", " but shapes[0] is ",
                 shapes[0].closed ? "closed" : "open", ": every key must be open or every key closed");
        const std::size_t need = s.closed ? 3 : 2;
        if (s.points.size() < need)
            fail(fn, ": shapes[", k, "] needs at least ", need, " points as ", s.closed ? "a closed" : "an open",
                 " shape (got ", s.points.size(), ")");
        for (std::size_t i = 0; i < s.points.size(); ++i) {
            if (!std::isfinite(s.points[i].x) || !std::isfinite(s.points[i].y))
                fail(fn, ": shapes[", k, "].points[", i, "] has a NaN or infinite coordinate");
            if (!(std::fabs(s.points[i].x) <= kMaxCoordinate && std::fabs(s.points[i].y) <= kMaxCoordinate))
                fail(fn, ": shapes[", k, "].points[", i, "] must have coordinates within +-", kMaxCoordinateText,
                     " (got (", s.points[i].x, ", ", s.points[i].y, "))");
        }
    }
}

namespace {

// Key k relative to key 0: v = D[k] u + off[k] (ArcLength) or vertex j = D[k] i + shift[k]
// mod n (Index), from each key relative to the previous one.
struct Chain {
    std::vector<int> D;
    std::vector<double> off;
    std::vector<long> shift;
};

Chain chainKeys(const std::vector<KeyShape>& shapes, const std::vector<Ring>& rings, bool byIndex, std::size_t M,
                const AssociationOptions& o, std::vector<double>& cost) {
    const std::size_t K = shapes.size();
    const bool closed = shapes[0].closed;
    Chain c{std::vector<int>(K, 1), std::vector<double>(K, 0.0), std::vector<long>(K, 0)};
    for (std::size_t k = 1; k < K; ++k) {
        const Match m = matchPair(shapes[k - 1], rings[k - 1], shapes[k], rings[k], byIndex, M, o);
        cost.push_back(m.cost);
        c.D[k] = m.D * c.D[k - 1];
        if (byIndex) {
            const long n = static_cast<long>(shapes[0].points.size());
            c.shift[k] = ((m.D * c.shift[k - 1] + m.shift) % n + n) % n;
        } else {
            const double v = m.D * c.off[k - 1] + m.offset;
            c.off[k] = closed ? frac(v) : v;
        }
    }
    return c;
}

void indexKeys(const std::vector<KeyShape>& shapes, const std::vector<Ring>& rings, const Chain& c,
               ShapeAssociation& out) {
    const std::size_t n = shapes[0].points.size();
    const long ln = static_cast<long>(n);
    out.parameter = rings[0].s;
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        out.keys[k].resize(n);
        out.original[k].resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const long j = ((c.D[k] * static_cast<long>(i) + c.shift[k]) % ln + ln) % ln;
            out.keys[k][i] = shapes[k].points[static_cast<std::size_t>(j)];
            out.original[k][i] = static_cast<int>(j);
        }
        out.alignment[k].offset = rings[k].s[static_cast<std::size_t>(c.shift[k])];
        out.alignment[k].shift = static_cast<int>(c.shift[k]);
        out.alignment[k].reversed = c.D[k] < 0;
    }
}

struct Event {
    double s;
    std::size_t k, j;
};

// Every original vertex placed on the common parameter s (shape 0's arc length):
// v = D s + off  =>  s = D (v - off), all keys' vertices in increasing s. Each key's events
// are already in cyclic order of s (a shift / flip of its arc length): start each at its
// smallest s and merge the K runs (stable: ties by key); std::sort only if round-off broke
// the order.
std::vector<Event> placedVertices(const std::vector<KeyShape>& shapes, const std::vector<Ring>& rings,
                                  const Chain& c) {
    const bool closed = shapes[0].closed;
    std::vector<Event> ev, run, merged;
    std::size_t total = 0, maxN = 0;
    for (const auto& s : shapes) {
        total += s.points.size();
        maxN = std::max(maxN, s.points.size());
    }
    ev.reserve(total);
    run.reserve(maxN);
    merged.reserve(total);
    const auto byS = [](const Event& a, const Event& b) { return a.s < b.s; };
    for (std::size_t k = 0; k < shapes.size(); ++k) {
        const std::size_t n = shapes[k].points.size();
        run.clear();
        for (std::size_t j = 0; j < n; ++j) {
            double s = c.D[k] * (rings[k].s[j] - c.off[k]);
            s = closed ? frac(s) : std::min(1.0, std::max(0.0, s));
            run.push_back({s, k, j});
        }
        if (closed) {
            const std::size_t first = static_cast<std::size_t>(
                std::min_element(run.begin(), run.end(), byS) - run.begin());
            std::rotate(run.begin(), run.begin() + static_cast<std::ptrdiff_t>(first), run.end());
            if (c.D[k] < 0) std::reverse(run.begin() + 1, run.end());  // reversed: s falls with j
        } else if (c.D[k] < 0) {
            std::reverse(run.begin(), run.end());
        }
        if (!std::is_sorted(run.begin(), run.end(), byS)) std::stable_sort(run.begin(), run.end(), byS);
        merged.clear();
        std::merge(ev.begin(), ev.end(), run.begin(), run.end(), std::back_inserter(merged), byS);
        ev.swap(merged);
    }
    return ev;
}

void arcLengthKeys(const std::vector<KeyShape>& shapes, const std::vector<Ring>& rings, const Chain& c,
                   ShapeAssociation& out) {
    const std::size_t K = shapes.size();
    const bool closed = shapes[0].closed;
    const std::vector<Event> ev = placedVertices(shapes, rings, c);
    // Groups of events closer than kMerge, at most one vertex per key each; flat: group g's
    // original vertex of key k is groups[g * K + k] (-1 none).
    std::vector<int> groups;
    std::vector<double> gs;  // group parameter
    groups.reserve(ev.size() * K);
    gs.reserve(ev.size());
    for (const Event& e : ev) {
        const bool join = !gs.empty() && e.s - gs.back() <= kMerge && groups[(gs.size() - 1) * K + e.k] < 0;
        if (!join) {
            groups.insert(groups.end(), K, -1);
            gs.push_back(e.s);
        }
        groups[(gs.size() - 1) * K + e.k] = static_cast<int>(e.j);
        if (e.k == 0) gs.back() = e.s;  // shape 0's own vertex gives the exact parameter
    }
    // Closed: a last group just below 1 joins the first one when their keys do not collide.
    if (closed && gs.size() > 1 && 1.0 + gs.front() - gs.back() <= kMerge) {
        const std::size_t last = (gs.size() - 1) * K;
        bool disjoint = true;
        for (std::size_t k = 0; k < K; ++k) disjoint = disjoint && (groups[k] < 0 || groups[last + k] < 0);
        if (disjoint) {
            for (std::size_t k = 0; k < K; ++k)
                if (groups[last + k] >= 0) groups[k] = groups[last + k];
            groups.resize(last);
            gs.pop_back();
        }
    }
    const std::size_t N = gs.size();
    out.parameter = std::move(gs);
    const std::vector<double>& par = out.parameter;
    for (std::size_t k = 0; k < K; ++k) {
        out.keys[k].resize(N);
        out.original[k].resize(N);
        const Ring& R = rings[k];
        const auto& P = shapes[k].points;
        for (std::size_t i = 0; i < N; ++i) {
            const int j = groups[i * K + k];
            out.original[k][i] = j;
            out.keys[k][i] = j >= 0 ? P[static_cast<std::size_t>(j)] : R.at(c.D[k] * par[i] + c.off[k]);
        }
        out.alignment[k].offset = c.off[k];
        out.alignment[k].shift = groups[k];
        out.alignment[k].reversed = c.D[k] < 0;
    }
}

}  // namespace

ShapeAssociation detail::associateKeyShapes(const std::vector<KeyShape>& shapes, const AssociationOptions& o, const char* fn) {
    validateKeyShapes(shapes, fn);
    if (o.samples != 0 && (o.samples < 8 || o.samples > kMaxSamples || (o.samples & (o.samples - 1)) != 0))
        fail(fn, ": options.samples must be 0 (automatic) or a power of two in [8, ", kMaxSamples, "] (got ",
             o.samples, ")");
    const std::size_t K = shapes.size();
    std::vector<Ring> rings;
    rings.reserve(K);
    for (std::size_t k = 0; k < K; ++k) {
        rings.push_back(makeRing(shapes[k]));
        const double L = rings.back().length;
        if (!(L > 0.0) || !std::isfinite(L))
            fail(fn, ": shapes[", k, "] has ", std::isfinite(L) ? "zero length (every point is the same)" :
                                                                   "an infinite length (coordinates too large)");
    }
    bool equal = true;
    for (std::size_t k = 1; k < K; ++k) equal = equal && shapes[k].points.size() == shapes[0].points.size();
    if (o.mode == ShapeAssociationMode::Index && !equal)
        for (std::size_t k = 1; k < K; ++k)
            if (shapes[k].points.size() != shapes[0].points.size())
                fail(fn, ": the Index association needs every key to have the same vertex count (shapes[0] has ",
                     shapes[0].points.size(), ", shapes[", k, "] has ", shapes[k].points.size(), ")");
    const bool byIndex = o.mode == ShapeAssociationMode::Index || (o.mode == ShapeAssociationMode::Auto && equal);
    std::size_t maxN = 0;
    for (const auto& s : shapes) maxN = std::max(maxN, s.points.size());
    const std::size_t M = o.samples ? static_cast<std::size_t>(o.samples)
                                    : nextPow2(std::max<std::size_t>(64, maxN));

    ShapeAssociation out;
    out.closed = shapes[0].closed;
    out.byIndex = byIndex;
    out.keys.resize(K);
    out.original.resize(K);
    out.alignment.resize(K);
    const Chain chain = chainKeys(shapes, rings, byIndex, M, o, out.cost);
    if (byIndex) indexKeys(shapes, rings, chain, out);
    else arcLengthKeys(shapes, rings, chain, out);
    return out;
}

ShapeAssociation associateShapes(const std::vector<KeyShape>& shapes, const AssociationOptions& options) {
    return detail::associateKeyShapes(shapes, options, "associateShapes");
}

}  // namespace inbetween
