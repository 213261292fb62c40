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
    const double sign = inverse ? -1.0 : 1.0;  // the inverse uses conj(twiddle)
    for (std::size_t len = 2; len <= n; len <<= 1) {
        const std::size_t half = len / 2, step = n / len;
        for (std::size_t i = 0; i < n; i += len)
            for (std::size_t k = 0; k < half; ++k) {
                const cplx w = tw[k * step];
                const double wr = w.real(), wi = sign * w.imag();
                const cplx x = a[i + k + half];
                const double vr = x.real() * wr - x.imag() * wi, vi = x.real() * wi + x.imag() * wr;
                const cplx u = a[i + k];
                a[i + k] = cplx(u.real() + vr, u.imag() + vi);
                a[i + k + half] = cplx(u.real() - vr, u.imag() - vi);
            }
    }
    if (inverse) {
        const double inv = 1.0 / static_cast<double>(n);
        for (auto& z : a) z *= inv;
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

void validateShapes(const std::vector<KeyShape>& shapes, const char* fn) {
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
        for (std::size_t i = 0; i < s.points.size(); ++i)
            if (!std::isfinite(s.points[i].x) || !std::isfinite(s.points[i].y))
                fail(fn, ": shapes[", k, "].points[", i, "] has a NaN or infinite coordinate");
    }
}

ShapeAssociation associate(const std::vector<KeyShape>& shapes, const AssociationOptions& o, const char* fn) {
    validateShapes(shapes, fn);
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
    const bool closed = shapes[0].closed;

    ShapeAssociation out;
    out.closed = closed;
    out.byIndex = byIndex;
    out.keys.resize(K);
    out.original.resize(K);
    out.alignment.resize(K);

    // Chain: key k relative to key 0 from key k relative to key k - 1.
    std::vector<int> D(K, 1);
    std::vector<double> off(K, 0.0);
    std::vector<long> shift(K, 0);
    for (std::size_t k = 1; k < K; ++k) {
        const Match m = matchPair(shapes[k - 1], rings[k - 1], shapes[k], rings[k], byIndex, M, o);
        out.cost.push_back(m.cost);
        D[k] = m.D * D[k - 1];
        if (byIndex) {
            const long n = static_cast<long>(shapes[0].points.size());
            shift[k] = ((m.D * shift[k - 1] + m.shift) % n + n) % n;
        } else {
            const double v = m.D * off[k - 1] + m.offset;
            off[k] = closed ? frac(v) : v;
        }
    }

    if (byIndex) {
        const std::size_t n = shapes[0].points.size();
        out.parameter = rings[0].s;
        for (std::size_t k = 0; k < K; ++k) {
            out.keys[k].resize(n);
            out.original[k].resize(n);
            for (std::size_t i = 0; i < n; ++i) {
                const long j = ((D[k] * static_cast<long>(i) + shift[k]) % static_cast<long>(n) + static_cast<long>(n)) %
                               static_cast<long>(n);
                out.keys[k][i] = shapes[k].points[static_cast<std::size_t>(j)];
                out.original[k][i] = static_cast<int>(j);
            }
            out.alignment[k].offset = rings[k].s[static_cast<std::size_t>(shift[k])];
            out.alignment[k].shift = static_cast<int>(shift[k]);
            out.alignment[k].reversed = D[k] < 0;
        }
        return out;
    }

    // ArcLength: every original vertex placed on the common parameter s (shape 0's arc
    // length): v = D s + off  =>  s = D (v - off).
    struct Event {
        double s;
        std::size_t k, j;
    };
    // Each key's events are already in cyclic order of s (a shift / flip of its arc length):
    // start each at its smallest s and merge the K runs (stable: ties by key); std::sort
    // only if round-off broke the order.
    std::vector<Event> ev, run, merged;
    std::size_t total = 0;
    for (const auto& s : shapes) total += s.points.size();
    ev.reserve(total);
    run.reserve(maxN);
    merged.reserve(total);
    const auto byS = [](const Event& a, const Event& b) { return a.s < b.s; };
    for (std::size_t k = 0; k < K; ++k) {
        const std::size_t n = shapes[k].points.size();
        run.clear();
        for (std::size_t j = 0; j < n; ++j) {
            double s = D[k] * (rings[k].s[j] - off[k]);
            s = closed ? frac(s) : std::min(1.0, std::max(0.0, s));
            run.push_back({s, k, j});
        }
        if (closed) {
            const std::size_t first = static_cast<std::size_t>(
                std::min_element(run.begin(), run.end(), byS) - run.begin());
            std::rotate(run.begin(), run.begin() + static_cast<std::ptrdiff_t>(first), run.end());
            if (D[k] < 0) std::reverse(run.begin() + 1, run.end());  // reversed: s falls with j
        } else if (D[k] < 0) {
            std::reverse(run.begin(), run.end());
        }
        if (!std::is_sorted(run.begin(), run.end(), byS)) std::stable_sort(run.begin(), run.end(), byS);
        merged.clear();
        std::merge(ev.begin(), ev.end(), run.begin(), run.end(), std::back_inserter(merged), byS);
        ev.swap(merged);
    }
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
            out.keys[k][i] = j >= 0 ? P[static_cast<std::size_t>(j)] : R.at(D[k] * par[i] + off[k]);
        }
        out.alignment[k].offset = off[k];
        out.alignment[k].shift = groups[k];
        out.alignment[k].reversed = D[k] < 0;
    }
    return out;
}

// ---- splines over time ---------------------------------------------------------------------

// Natural cubic spline through (T_i, y_i): the second derivatives are M = G y (G is K x K,
// row-major); G's column j solves the tridiagonal system for the unit data e_j.
std::vector<double> naturalMatrix(const std::vector<double>& T) {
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
                   std::vector<double>& w) {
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
}

// Wendland's C2 kernel (positive definite in up to 3 dimensions).
double wendland(double r) {
    if (r >= 1.0) return 0.0;
    const double a = 1.0 - r;
    return a * a * a * a * (4.0 * r + 1.0);
}

}  // namespace

ShapeAssociation associateShapes(const std::vector<KeyShape>& shapes, const AssociationOptions& options) {
    return associate(shapes, options, "associateShapes");
}

// ---- ShapeInterpolator ---------------------------------------------------------------------

ShapeInterpolator::ShapeInterpolator(const std::vector<KeyShape>& shapes, const ShapeInterpolatorOptions& o)
    : spline_(o.spline), pinRadius_(o.pinRadius) {
    constexpr const char* fn = "shapeInterpolator";
    validateShapes(shapes, fn);
    const std::size_t K = shapes.size();
    if (o.times.empty()) {
        times_.resize(K);
        for (std::size_t k = 0; k < K; ++k) times_[k] = static_cast<double>(k) / static_cast<double>(K - 1);
    } else {
        if (o.times.size() != K) fail(fn, ": options.times needs one time per key (", K, " keys, got ", o.times.size(), ")");
        checkTimes(o.times, fn, "options.times");
        times_ = o.times;
    }
    if (!(std::isfinite(pinRadius_) && pinRadius_ > 0.0 && pinRadius_ <= 1.0))
        fail(fn, ": options.pinRadius must be in (0, 1] (got ", pinRadius_, ")");
    if (spline_ != ShapeSpline::Linear && spline_ != ShapeSpline::CatmullRom && spline_ != ShapeSpline::Natural)
        fail(fn, ": options.spline is not a known spline (got ", static_cast<int>(spline_), ")");
    assoc_ = associate(shapes, o.association, fn);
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
        for (std::size_t j = 0; j < q.positions.size(); ++j)
            if (!std::isfinite(q.positions[j].x) || !std::isfinite(q.positions[j].y))
                fail(fn, ": pins[", p, "].positions[", j, "] has a NaN or infinite coordinate");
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
    const double t0 = times_.front(), t1 = times_.back();
    const double slack = 1e-12 * (t1 - t0);
    if (!std::isfinite(t)) fail(fn, ": t must be finite (got ", t, ")");
    if (t < t0 - slack || t > t1 + slack) fail(fn, ": t must be in [", t0, ", ", t1, "] (got ", t, ")");
    t = std::min(t1, std::max(t0, t));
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
    std::vector<glm::dvec2> c(m);
    std::vector<double> pw;
    for (std::size_t p = 0; p < m; ++p) {
        const MovingPoint& q = pins_[p];
        const double tp = std::min(q.times.back(), std::max(q.times.front(), t));
        splineWeights(q.times, spline_, pinState_[p].weights, tp, pw);
        glm::dvec2 target(0.0);
        for (std::size_t j = 0; j < pw.size(); ++j) target += pw[j] * q.positions[j];
        c[p] = target - out[q.index];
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
}

}  // namespace inbetween
