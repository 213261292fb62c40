// SPDX-License-Identifier: MIT
// Frames along a path: Frenet (EQ 56, Figs. 58-61), center of interest (EQ 57-58) and
// rotation-minimizing frames by double reflection (Wang, Juettler, Zheng, Liu 2008).
//
// Decisions where the header leaves room (all documented in frames.hpp as well):
// - Tangent: P'/|P'|. Where P' vanishes (a cusp) the first non-vanishing higher derivative
//   gives the direction (and, for Frenet, the next one not parallel to it the osculating
//   plane). A sample where every derivative vanishes (a segment collapsed to a point)
//   borrows the tangent of the nearest earlier sample (else the nearest later one); if no
//   sample has a tangent the curve is a point and frames() throws.
// - "Vanishes": |P^(k)| <= 1e-12 * sizeScale / h^k, h the mean segment width in u.
// - Frenet is undefined where |P' x P''| <= 1e-9 |P'| |P''| (P'' parallel to P' or zero) or
//   where the curvature is below 1e-9 / sizeScale (radius a billion times the curve: round-off
//   in P'' of a straight segment). Undefined runs are filled (Fig. 60): the last defined frame
//   before the run is transported along the run (double reflection, no twist) and the angle
//   from the transported normal to the next defined normal about the common tangent is
//   spread linearly in cumulative chord length (u steps if the run has no length). Runs at
//   an end transport their single neighbour; with no defined frame at all the first normal
//   is the coordinate axis least aligned with the tangent, made perpendicular by
//   Gram-Schmidt, and transported.
// - Frenet sign (Fig. 61): each defined frame takes the sign of (normal, binormal) nearest
//   to the frame transported from its predecessor, i.e. where the transported normal and
//   the Frenet normal are more than 90 degrees apart (an inflection, where the curvature
//   vector reverses) the pair is negated. Without inflections the frame is the textbook one
//   (normal towards the centre of curvature); after an odd number of them the normal points
//   away from it. The frame never flips by 180 degrees between samples.
// - RMF closeTwist: the twist is spread linearly in cumulative chord length.
// - RMF bank: the signed curvature is kappa_vec . binormal (kappa_vec = the curvature
//   vector); the normal is rotated about the tangent by bank * that, towards the centre of a
//   turn. For a planar path with the normal out of its plane this is +-curvature; over a
//   hill (curvature along the normal) it is 0.
// - Center of interest: where up is parallel to the view (or an up path meets the curve)
//   the binormal is the previous frame's, made perpendicular to the new tangent; leading
//   degenerate frames take the first non-degenerate frame's binormal; if every frame is
//   degenerate, the axis least aligned with the tangent is used.
#include "inbetween/frames.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "check.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;

constexpr const char* kFn = "frames";

// The coordinate axis least aligned with t (first of the ties), Gram-Schmidt against t.
dvec3 perpendicular(const dvec3& t) {
    const dvec3 a = glm::abs(t);
    dvec3 e(0.0);
    if (a.x <= a.y && a.x <= a.z) e.x = 1.0;
    else if (a.y <= a.z) e.y = 1.0;
    else e.z = 1.0;
    return glm::normalize(e - glm::dot(e, t) * t);
}

// r made perpendicular to the unit t and normalized; any perpendicular if r is (nearly)
// parallel to t.
dvec3 orthoUnit(const dvec3& r, const dvec3& t) {
    const dvec3 p = r - glm::dot(r, t) * t;
    const double l = glm::length(p);
    if (!(l > 1e-8 * glm::length(r)) || !std::isfinite(l)) return perpendicular(t);
    return p / l;
}

// r (unit, perpendicular to the unit t) rotated about t by phi.
dvec3 rotateAbout(const dvec3& r, const dvec3& t, double phi) {
    return orthoUnit(std::cos(phi) * r + std::sin(phi) * glm::cross(t, r), t);
}

// Signed angle from a to b about the unit axis t (a, b perpendicular to t).
double signedAngle(const dvec3& a, const dvec3& b, const dvec3& t) {
    return std::atan2(glm::dot(t, glm::cross(a, b)), glm::dot(a, b));
}

struct Sample {
    dvec3 x;               // position
    dvec3 t;               // unit tangent
    dvec3 n;               // Frenet normal (where defined)
    bool hasTangent = false;
    bool defined = false;  // Frenet frame defined
};

struct Context {
    const Curve& curve;
    double size;   // sizeScale
    double h;      // mean segment width in u

    explicit Context(const Curve& c)
        : curve(c), size(c.sizeScale()), h((c.uMax() - c.uMin()) / c.segments()) {}

    double tiny(int order) const { return 1e-12 * size / std::pow(h, order); }
};

// Position, tangent and (if wanted) the Frenet normal at u.
Sample sampleAt(const Context& cx, double u, bool frenet) {
    Sample s;
    const Curve& c = cx.curve;
    s.x = c.point(u);
    const int deg = c.degree();
    std::vector<dvec3> d(static_cast<std::size_t>(deg) + 1, dvec3(0.0));
    std::vector<double> len(d.size(), 0.0);
    for (int k = 1; k <= deg; ++k) {
        d[k] = c.derivative(u, k);
        len[k] = glm::length(d[k]);
    }
    int k = 1;
    while (k <= deg && !(len[k] > cx.tiny(k))) ++k;
    if (k > deg) return s;  // every derivative vanishes here
    s.hasTangent = true;
    s.t = d[k] / len[k];
    if (!frenet) return s;
    // Osculating plane: P' x P'' (regular point) or, at a cusp, the first derivative after
    // d[k] that is not parallel to it.
    const int mEnd = k == 1 ? std::min(2, deg) : deg;
    for (int m = k + 1; m <= mEnd; ++m) {
        if (!(len[m] > cx.tiny(m))) continue;
        const dvec3 b = glm::cross(d[k], d[m]);
        const double lb = glm::length(b);
        if (!(lb > 1e-9 * len[k] * len[m])) continue;
        if (k == 1 && !(lb * cx.size > 1e-9 * len[1] * len[1] * len[1])) continue;
        const dvec3 bn = b / lb;
        s.n = orthoUnit(glm::cross(bn, s.t), s.t);
        s.defined = true;
        break;
    }
    return s;
}

// Validated, clamped parameters.
std::vector<double> checkUs(const Curve& curve, const std::vector<double>& us) {
    if (us.empty()) fail(kFn, ": us must not be empty");
    std::vector<double> out(us.size());
    for (std::size_t i = 0; i < us.size(); ++i) out[i] = detail::clampIntoDomain(us[i], curve.uMin(), curve.uMax(), kFn, "us", i);
    return out;
}

void checkPathDomain(const Curve* path, const char* name, const std::vector<double>& us) {
    if (!path) return;
    const double lo = path->uMin(), hi = path->uMax(), slack = detail::kDomainSlack * (hi - lo);
    for (std::size_t i = 0; i < us.size(); ++i)
        if (us[i] < lo - slack || us[i] > hi + slack)
            fail(kFn, ": ", name, "'s domain [", lo, ", ", hi, "] must contain every u (us[", i, "] = ", us[i],
                 ")");
}

double pathParam(const Curve& path, double u) {
    return std::min(std::max(u, path.uMin()), path.uMax());
}

void checkVector(const dvec3& v, const char* name) {
    if (!detail::finite(v)) fail(kFn, ": ", name, " must be finite");
}

// Tangents for samples where every derivative vanished: the nearest earlier sample's,
// else the nearest later one's. Throws if no sample has a tangent.
void fillTangents(std::vector<Sample>& s) {
    std::size_t first = s.size();
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s[i].hasTangent) { first = i; break; }
    if (first == s.size())
        fail(kFn, ": curve has no tangent at any u (every derivative vanishes: the curve is a point there)");
    for (std::size_t i = 0; i < first; ++i) s[i].t = s[first].t;
    for (std::size_t i = first + 1; i < s.size(); ++i)
        if (!s[i].hasTangent) s[i].t = s[i - 1].t;
}

// Double reflection (Wang et al. 2008): the normal r at sample a carried to sample b.
dvec3 transport(const Context& cx, const Sample& a, const dvec3& r, const Sample& b) {
    const dvec3 v1 = b.x - a.x;
    const double c1 = glm::dot(v1, v1);
    const double tol = 1e-12 * (cx.size + glm::length(a.x));
    dvec3 rL = r, tL = a.t;
    if (c1 > tol * tol) {  // else the same point: no first reflection
        rL = r - (2.0 / c1) * glm::dot(v1, r) * v1;
        tL = a.t - (2.0 / c1) * glm::dot(v1, a.t) * v1;
    }
    const dvec3 v2 = b.t - tL;
    const double c2 = glm::dot(v2, v2);
    dvec3 out = rL;
    if (c2 > 1e-30) out = rL - (2.0 / c2) * glm::dot(v2, rL) * v2;  // else no change
    return orthoUnit(out, b.t);
}

// Cumulative chord length along samples [a, b] (inclusive), relative to a; falls back to
// index steps if the total is zero.
std::vector<double> chordWeights(const std::vector<Sample>& s, std::size_t a, std::size_t b) {
    std::vector<double> w(b - a + 1, 0.0);
    for (std::size_t k = a + 1; k <= b; ++k) w[k - a] = w[k - a - 1] + glm::length(s[k].x - s[k - 1].x);
    const double total = w.back();
    for (std::size_t k = 0; k < w.size(); ++k)
        w[k] = total > 0.0 ? w[k] / total : (w.size() > 1 ? static_cast<double>(k) / (w.size() - 1) : 0.0);
    return w;
}

Frame makeFrame(const Sample& s, const dvec3& normal) {
    Frame f;
    f.position = s.x;
    f.tangent = s.t;
    f.normal = orthoUnit(normal, s.t);
    f.binormal = glm::cross(f.tangent, f.normal);
    return f;
}

FramesResult frenetFrames(const Context& cx, const std::vector<double>& us) {
    const std::size_t n = us.size();
    std::vector<Sample> s(n);
    for (std::size_t i = 0; i < n; ++i) s[i] = sampleAt(cx, us[i], true);
    fillTangents(s);
    FramesResult res;
    std::vector<dvec3> N(n);

    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i)
        if (s[i].defined) { first = i; break; }
    if (first == n) {  // a straight line: a perpendicular, transported
        N[0] = perpendicular(s[0].t);
        for (std::size_t i = 1; i < n; ++i) N[i] = transport(cx, s[i - 1], N[i - 1], s[i]);
        res.filled.emplace_back(us.front(), us.back());
    } else {
        N[first] = s[first].n;
        for (std::size_t i = first; i-- > 0;) N[i] = transport(cx, s[i + 1], N[i + 1], s[i]);
        if (first > 0) res.filled.emplace_back(us[0], us[first - 1]);
        std::size_t i = first + 1;
        while (i < n) {
            if (s[i].defined) {
                const dvec3 r = transport(cx, s[i - 1], N[i - 1], s[i]);
                N[i] = glm::dot(s[i].n, r) < 0.0 ? -s[i].n : s[i].n;
                ++i;
                continue;
            }
            const std::size_t a = i;  // first undefined
            std::size_t j = a;
            while (j < n && !s[j].defined) ++j;
            const std::size_t last = j < n ? j : n - 1;  // transport through the run (and to j)
            std::vector<dvec3> R(last - a + 2);
            R[0] = N[a - 1];
            for (std::size_t k = a; k <= last; ++k) R[k - a + 1] = transport(cx, s[k - 1], R[k - a], s[k]);
            if (j < n) {
                const dvec3& rj = R.back();
                const dvec3 nj = glm::dot(s[j].n, rj) < 0.0 ? -s[j].n : s[j].n;
                const double theta = signedAngle(rj, nj, s[j].t);
                const std::vector<double> w = chordWeights(s, a - 1, j);
                for (std::size_t k = a; k < j; ++k) N[k] = rotateAbout(R[k - a + 1], s[k].t, theta * w[k - a + 1]);
                N[j] = nj;
            } else {
                for (std::size_t k = a; k < n; ++k) N[k] = R[k - a + 1];
            }
            res.filled.emplace_back(us[a], us[j - 1]);
            i = j + 1;
        }
    }
    res.frames.reserve(n);
    for (std::size_t i = 0; i < n; ++i) res.frames.push_back(makeFrame(s[i], N[i]));
    return res;
}

FramesResult rmfFrames(const Context& cx, const std::vector<double>& us, const FrameOptions& opt) {
    const std::size_t n = us.size();
    for (std::size_t i = 1; i < n; ++i)
        if (us[i] < us[i - 1])
            fail(kFn, ": us must be non-decreasing for RotationMinimizing (us[", i, "] = ", us[i], " < us[", i - 1,
                 "] = ", us[i - 1], ")");
    if (!std::isfinite(opt.bank)) fail(kFn, ": bank must be finite (got ", opt.bank, ")");
    std::vector<Sample> s(n);
    for (std::size_t i = 0; i < n; ++i) s[i] = sampleAt(cx, us[i], i == 0 && !opt.initialNormal);
    fillTangents(s);

    std::vector<dvec3> N(n);
    if (opt.initialNormal) {
        const dvec3 r = *opt.initialNormal;
        checkVector(r, "initialNormal");
        const dvec3 p = r - glm::dot(r, s[0].t) * s[0].t;
        if (!(glm::length(p) > 1e-9 * glm::length(r)))
            fail(kFn, ": initialNormal must not be zero or parallel to the first tangent");
        N[0] = glm::normalize(p);
    } else {
        N[0] = s[0].defined ? s[0].n : perpendicular(s[0].t);
    }
    for (std::size_t i = 1; i < n; ++i) N[i] = transport(cx, s[i - 1], N[i - 1], s[i]);

    FramesResult res;
    if (opt.closeTwist) {
        const Curve& c = cx.curve;
        if (!(us.front() == c.uMin() && us.back() == c.uMax()))
            fail(kFn, ": closeTwist needs us to run from uMin = ", c.uMin(), " to uMax = ", c.uMax(), " (got ",
                 us.front(), " to ", us.back(), ")");
        const double gap = glm::length(s.back().x - s.front().x);
        if (!c.closed() && !(gap <= 1e-9 * cx.size))
            fail(kFn, ": closeTwist needs a closed curve (the ends are ", gap, " apart)");
        if (n >= 2) {
            const dvec3 r0 = orthoUnit(N.front(), s.back().t);
            const double phi = signedAngle(N.back(), r0, s.back().t);
            const std::vector<double> w = chordWeights(s, 0, n - 1);
            for (std::size_t i = 1; i < n; ++i) N[i] = rotateAbout(N[i], s[i].t, phi * w[i]);
            res.closingTwist = phi;
        }
    }
    if (opt.bank != 0.0) {
        for (std::size_t i = 0; i < n; ++i) {
            const dvec3 d1 = cx.curve.derivative(us[i], 1), d2 = cx.curve.derivative(us[i], 2);
            const double sp2 = glm::dot(d1, d1);
            if (!(std::sqrt(sp2) > cx.tiny(1))) continue;  // no curvature where P' vanishes
            const dvec3 kappa = glm::cross(glm::cross(d1, d2), d1) / (sp2 * sp2);  // curvature vector
            const dvec3 b = glm::cross(s[i].t, N[i]);
            const double ks = glm::dot(kappa, b);
            if (std::isfinite(ks)) N[i] = rotateAbout(N[i], s[i].t, opt.bank * ks);
        }
    }
    res.frames.reserve(n);
    for (std::size_t i = 0; i < n; ++i) res.frames.push_back(makeFrame(s[i], N[i]));
    return res;
}

FramesResult coiFrames(const Context& cx, const std::vector<double>& us, const FrameOptions& opt) {
    const std::size_t n = us.size();
    if (!opt.centerPath) checkVector(opt.center, "center");
    if (!opt.upPath) {
        checkVector(opt.up, "up");
        if (!(glm::length(opt.up) > 0.0)) fail(kFn, ": up must not be the zero vector");
    }
    checkPathDomain(opt.centerPath, "centerPath", us);
    checkPathDomain(opt.upPath, "upPath", us);

    std::vector<Sample> s(n);
    std::vector<dvec3> B(n);
    std::vector<char> good(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const dvec3 p = cx.curve.point(us[i]);
        const dvec3 c = opt.centerPath ? opt.centerPath->point(pathParam(*opt.centerPath, us[i])) : opt.center;
        const dvec3 w = c - p;
        const double lw = glm::length(w);
        if (!(lw > 1e-12 * std::max(glm::length(p), glm::length(c))) || !std::isfinite(lw))
            fail(kFn, ": ", opt.centerPath ? "centerPath(u)" : "center", " must differ from the curve's point (at us[",
                 i, "] = ", us[i], ")");
        s[i].x = p;
        s[i].t = w / lw;
        const dvec3 up = opt.upPath ? opt.upPath->point(pathParam(*opt.upPath, us[i])) - p : opt.up;
        const dvec3 b = glm::cross(s[i].t, up);
        const double lb = glm::length(b);
        if (lb > 1e-9 * glm::length(up) && std::isfinite(lb)) {
            B[i] = b / lb;
            good[i] = 1;
        }
    }
    std::size_t g = 0;
    while (g < n && !good[g]) ++g;
    for (std::size_t i = 0; i < n; ++i) {
        if (good[i]) continue;
        if (i < g) B[i] = g < n ? orthoUnit(B[g], s[i].t) : perpendicular(s[i].t);
        else B[i] = orthoUnit(B[i - 1], s[i].t);
    }
    FramesResult res;
    res.frames.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        Frame f;
        f.position = s[i].x;
        f.tangent = s[i].t;
        f.binormal = B[i];
        f.normal = glm::cross(B[i], s[i].t);
        res.frames.push_back(f);
    }
    return res;
}

}  // namespace

FramesResult frames(const Curve& curve, const std::vector<double>& us, const FrameOptions& options) {
    if (curve.dim() != 2 && curve.dim() != 3) fail(kFn, ": curve must be 2D or 3D (got dim ", curve.dim(), ")");
    const std::vector<double> u = checkUs(curve, us);
    const Context cx(curve);
    switch (options.method) {
        case FrameMethod::Frenet: return frenetFrames(cx, u);
        case FrameMethod::RotationMinimizing: return rmfFrames(cx, u, options);
        case FrameMethod::CenterOfInterest: return coiFrames(cx, u, options);
    }
    fail(kFn, ": method must be Frenet, RotationMinimizing or CenterOfInterest");
}

}  // namespace inbetween
