// SPDX-License-Identifier: MIT
// Key shapes of several rings (shape_rings.hpp): roles (outer, hole, open), tracks (rings
// paired across keys by least-cost assignment, grown from a point where a key has none), and
// the interpolation of every track with the key splines of shapes_time.cpp.
#include "inbetween/shape_rings.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "check.hpp"
#include "shapes_internal.hpp"

namespace inbetween {

namespace {

using glm::dvec2;
using detail::fail;

// ---- one ring's geometry -------------------------------------------------------------------

// Shoelace formula about the first vertex (smaller round-off for rings far from the origin).
double signedArea(const std::vector<dvec2>& p) {
    double twice = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const dvec2 a = p[i] - p[0], b = p[i + 1] - p[0];
        twice += a.x * b.y - a.y * b.x;
    }
    return 0.5 * twice;
}

// Even-odd crossing test of q against the closed polygon p (half-open edges: a point on a
// vertex's level is counted once).
bool insideRing(const dvec2& q, const std::vector<dvec2>& p) {
    bool in = false;
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        const dvec2& a = p[i];
        const dvec2& b = p[j];
        if ((a.y > q.y) != (b.y > q.y)) {
            const double x = a.x + (q.y - a.y) / (b.y - a.y) * (b.x - a.x);
            if (q.x < x) in = !in;
        }
    }
    return in;
}

dvec2 nearestOnOutline(const dvec2& q, const KeyShape& r) {
    const auto& p = r.points;
    dvec2 best = p[0];
    double bestD = glm::dot(q - p[0], q - p[0]);
    const std::size_t edges = r.closed ? p.size() : p.size() - 1;
    for (std::size_t i = 0; i < edges; ++i) {
        const dvec2 a = p[i], d = p[(i + 1) % p.size()] - a;
        const double dd = glm::dot(d, d);
        const double u = dd > 0.0 ? std::min(1.0, std::max(0.0, glm::dot(q - a, d) / dd)) : 0.0;
        const dvec2 x = a + u * d;
        const double dist = glm::dot(q - x, q - x);
        if (dist < bestD) {
            bestD = dist;
            best = x;
        }
    }
    return best;
}

struct RingInfo {
    dvec2 centre{0.0};   // centroid of the outline, by arc length
    double radius = 0;   // RMS distance of the outline from centre
    double area = 0;     // signed (closed rings)
    RingRole role = RingRole::Open;
    int parent = -1;     // holes: index of the smallest closed ring holding it
};

// Centroid and RMS radius of a polyline by arc length: on an edge a + u (b - a), u uniform,
// the mean of x is (a + b) / 2 and the mean of |x - c|^2 is (|a'|^2 + a'.b' + |b'|^2) / 3
// with a' = a - c, b' = b - c. Edges weigh len / L (not len: squared coordinates near the
// coordinate limit times a length would overflow); moments about the first vertex.
void outlineMoments(const KeyShape& r, RingInfo& info) {
    const auto& p = r.points;
    const std::size_t edges = r.closed ? p.size() : p.size() - 1;
    const auto edge = [&](std::size_t i) { return glm::length(p[(i + 1) % p.size()] - p[i]); };
    double L = 0.0;
    for (std::size_t i = 0; i < edges; ++i) L += edge(i);
    const dvec2 o = p[0];
    dvec2 c(0.0);
    for (std::size_t i = 0; i < edges; ++i) c += (edge(i) / L) * 0.5 * ((p[i] - o) + (p[(i + 1) % p.size()] - o));
    double second = 0.0;
    for (std::size_t i = 0; i < edges; ++i) {
        const dvec2 a = p[i] - o - c, b = p[(i + 1) % p.size()] - o - c;
        second += (edge(i) / L) * (glm::dot(a, a) + glm::dot(a, b) + glm::dot(b, b)) / 3.0;
    }
    info.centre = o + c;
    info.radius = std::sqrt(std::max(0.0, second));
}

// Roles and parents of one key's rings (the header's rule).
std::vector<RingInfo> ringInfos(const MultiKeyShape& rings, FillRule rule) {
    const std::size_t n = rings.size();
    std::vector<RingInfo> info(n);
    for (std::size_t i = 0; i < n; ++i) {
        outlineMoments(rings[i], info[i]);
        if (rings[i].closed) info[i].area = signedArea(rings[i].points);
    }
    std::vector<dvec2> lo(n, dvec2(HUGE_VAL)), hi(n, dvec2(-HUGE_VAL));  // bounding boxes
    for (std::size_t i = 0; i < n; ++i)
        for (const dvec2& q : rings[i].points) {
            lo[i] = glm::min(lo[i], q);
            hi[i] = glm::max(hi[i], q);
        }
    for (std::size_t i = 0; i < n; ++i) {
        if (!rings[i].closed) continue;
        const dvec2 q = rings[i].points[0];
        int depth = 0, winding = 0, parent = -1;
        for (std::size_t j = 0; j < n; ++j) {
            if (j == i || !rings[j].closed) continue;
            if (q.x < lo[j].x || q.x > hi[j].x || q.y < lo[j].y || q.y > hi[j].y || !insideRing(q, rings[j].points)) continue;
            ++depth;
            winding += (info[j].area > 0) - (info[j].area < 0);
            if (parent < 0 || std::fabs(info[j].area) < std::fabs(info[static_cast<std::size_t>(parent)].area))
                parent = static_cast<int>(j);
        }
        const int own = (info[i].area > 0) - (info[i].area < 0);
        const bool hole = rule == FillRule::EvenOdd ? depth % 2 == 1 : (winding != 0 && winding + own == 0);
        info[i].role = hole ? RingRole::Hole : RingRole::Outer;
        info[i].parent = hole ? parent : -1;
    }
    return info;
}

// ---- validation ----------------------------------------------------------------------------

// `name` is the ring as the caller's argument names it ("shapes[k][i]", "shape[i]").
void checkRing(const KeyShape& r, const char* fn, const std::string& name) {
    const std::size_t need = r.closed ? 3 : 2;
    if (r.points.size() < need)
        fail(fn, ": ", name, " needs at least ", need, " points as ", r.closed ? "a closed ring" : "an open polyline",
             " (got ", r.points.size(), ")");
    double length = 0.0;
    for (std::size_t j = 0; j < r.points.size(); ++j) {
        const dvec2& q = r.points[j];
        if (!(std::fabs(q.x) <= kMaxCoordinate && std::fabs(q.y) <= kMaxCoordinate))
            fail(fn, ": ", name, ".points[", j, "] must have finite coordinates within +-", kMaxCoordinateText,
                 " (got ", q.x, ", ", q.y, ")");
        if (j > 0) length += glm::length(q - r.points[j - 1]);
    }
    if (!(length > 0.0)) fail(fn, ": ", name, " has zero length (every point is the same)");
}

// Validates every key; returns the larger side of the bounding box of all points.
double checkKeys(const std::vector<MultiKeyShape>& keys, const char* fn) {
    if (keys.size() < 2) fail(fn, ": shapes needs at least 2 key shapes (got ", keys.size(), ")");
    std::size_t total = 0;
    dvec2 lo(HUGE_VAL), hi(-HUGE_VAL);
    for (std::size_t k = 0; k < keys.size(); ++k) {
        if (keys[k].empty()) fail(fn, ": shapes[", k, "] needs at least 1 ring (got 0)");
        if (keys[k].size() > kMaxRingsPerKey)
            fail(fn, ": shapes[", k, "] has ", keys[k].size(), " rings; at most ", kMaxRingsPerKey, " are allowed");
        for (std::size_t i = 0; i < keys[k].size(); ++i) {
            total += keys[k][i].points.size();
            if (total > kMaxShapeRingPoints)
                fail(fn, ": shapes holds more than ", kMaxShapeRingPoints, " points over all rings of all keys");
            checkRing(keys[k][i], fn, "shapes[" + std::to_string(k) + "][" + std::to_string(i) + "]");
            for (const dvec2& q : keys[k][i].points) {
                lo = glm::min(lo, q);
                hi = glm::max(hi, q);
            }
        }
    }
    return std::max(hi.x - lo.x, hi.y - lo.y);
}

// ---- tracks --------------------------------------------------------------------------------

struct Rep {  // a track entry seen from outside: centre and RMS radius
    dvec2 centre;
    double radius;
};

class TrackBuilder {
public:
    TrackBuilder(const std::vector<MultiKeyShape>& keys, FillRule rule, double size) : keys_(keys) {
        for (const MultiKeyShape& key : keys) info_.push_back(ringInfos(key, rule));
        scale2_ = size > 0.0 ? size * size : 1.0;
    }

    std::vector<RingTrack> build() {
        for (RingRole role : {RingRole::Outer, RingRole::Hole, RingRole::Open}) addRole(role);
        return std::move(tracks_);
    }

private:
    std::size_t K() const { return keys_.size(); }

    Rep rep(const RingTrack& t, std::size_t k) const {
        if (t.ring[k] < 0) return {t.point[k], 0.0};
        const RingInfo& r = info_[k][static_cast<std::size_t>(t.ring[k])];
        return {r.centre, r.radius};
    }
    // The stated pairing cost, in units of the shapes' size squared.
    double cost(const RingInfo& a, const Rep& b) const {
        const dvec2 d = a.centre - b.centre;
        const double dr = a.radius - b.radius;
        return (glm::dot(d, d) + dr * dr) / scale2_;
    }
    std::vector<std::size_t> ringsOf(std::size_t k, RingRole role) const {
        std::vector<std::size_t> out;
        for (std::size_t i = 0; i < info_[k].size(); ++i)
            if (info_[k][i].role == role) out.push_back(i);
        return out;
    }

    void addRole(RingRole role);
    void placeKey(const std::vector<std::size_t>& ids, std::size_t k, std::size_t nb, RingRole role);
    dvec2 pointIn(std::size_t k, int ring, const dvec2& point, const dvec2& target) const;

    const std::vector<MultiKeyShape>& keys_;
    std::vector<std::vector<RingInfo>> info_;
    double scale2_ = 1.0;
    std::vector<RingTrack> tracks_;
};

void TrackBuilder::addRole(RingRole role) {
    std::size_t most = 0, ref = 0;
    for (std::size_t k = 0; k < K(); ++k) {
        const std::size_t c = ringsOf(k, role).size();
        if (c > most) {
            most = c;
            ref = k;
        }
    }
    if (most == 0) return;
    std::vector<std::size_t> ids;
    for (std::size_t i : ringsOf(ref, role)) {
        RingTrack t;
        t.role = role;
        t.closed = role != RingRole::Open;
        t.ring.assign(K(), -1);
        t.point.assign(K(), dvec2(0.0));
        t.ring[ref] = static_cast<int>(i);
        const int p = info_[ref][i].parent;
        for (std::size_t j = 0; p >= 0 && j < tracks_.size(); ++j)
            if (tracks_[j].role == RingRole::Outer && tracks_[j].ring[ref] == p) t.parent = static_cast<int>(j);
        ids.push_back(tracks_.size());
        tracks_.push_back(std::move(t));
    }
    for (std::size_t k = ref + 1; k < K(); ++k) placeKey(ids, k, k - 1, role);
    for (std::size_t k = ref; k-- > 0;) placeKey(ids, k, k + 1, role);
}

// Key k's rings of `role` onto the tracks `ids`, by least total cost against the tracks'
// entries in the neighbour key nb; the tracks left over become points in key k.
void TrackBuilder::placeKey(const std::vector<std::size_t>& ids, std::size_t k, std::size_t nb, RingRole role) {
    const std::vector<std::size_t> rows = ringsOf(k, role);
    const std::size_t n = rows.size(), m = ids.size();
    if (n > 0) {
        std::vector<double> c(n * m);
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < m; ++j) c[i * m + j] = cost(info_[k][rows[i]], rep(tracks_[ids[j]], nb));
        const std::vector<int> col = assignRows(c, n, m);
        for (std::size_t i = 0; i < n; ++i) tracks_[ids[static_cast<std::size_t>(col[i])]].ring[k] = static_cast<int>(rows[i]);
    }
    for (std::size_t id : ids) {
        RingTrack& t = tracks_[id];
        if (t.ring[k] >= 0) continue;
        const Rep from = rep(t, nb);
        if (t.parent >= 0) {
            const RingTrack& p = tracks_[static_cast<std::size_t>(t.parent)];
            t.point[k] = pointIn(k, p.ring[k], p.point[k], from.centre);
            continue;
        }
        std::vector<std::size_t> candidates = rows;
        if (candidates.empty()) {
            candidates.resize(info_[k].size());
            std::iota(candidates.begin(), candidates.end(), std::size_t{0});
        }
        std::size_t best = candidates[0];
        for (std::size_t c : candidates)
            if (cost(info_[k][c], from) < cost(info_[k][best], from)) best = c;
        t.point[k] = pointIn(k, static_cast<int>(best), dvec2(0.0), from.centre);
    }
}

// Where a track grows from in key k: `target` when it lies inside the partner ring, else the
// partner's outline point nearest to it; a partner that is itself a point gives that point.
dvec2 TrackBuilder::pointIn(std::size_t k, int ring, const dvec2& point, const dvec2& target) const {
    if (ring < 0) return point;
    const KeyShape& r = keys_[k][static_cast<std::size_t>(ring)];
    if (r.closed && insideRing(target, r.points)) return target;
    return nearestOnOutline(target, r);
}

// One track's association over every key: its own rings associated together (closed rings
// never reversed), the keys where it is a point given that point at every common vertex.
void associateTrack(RingTrack& t, const std::vector<MultiKeyShape>& keys, const AssociationOptions& options,
                    const char* fn) {
    const std::size_t K = keys.size();
    std::vector<KeyShape> own;
    std::vector<std::size_t> keyOf;
    for (std::size_t k = 0; k < K; ++k)
        if (t.ring[k] >= 0) {
            own.push_back(keys[k][static_cast<std::size_t>(t.ring[k])]);
            keyOf.push_back(k);
        }
    if (options.mode == ShapeAssociationMode::Index)
        for (std::size_t a = 1; a < own.size(); ++a)
            if (own[a].points.size() != own[0].points.size())
                fail(fn, ": the Index association needs paired rings to have the same vertex count (shapes[", keyOf[0],
                     "][", t.ring[keyOf[0]], "] has ", own[0].points.size(), ", shapes[", keyOf[a], "][", t.ring[keyOf[a]],
                     "] has ", own[a].points.size(), ")");
    ShapeAssociation own_assoc;
    if (own.size() >= 2) {
        AssociationOptions o = options;
        if (t.closed) o.reverse = false;
        own_assoc = detail::associateKeyShapes(own, o, fn);
    } else {  // one ring of its own: its vertices as they are
        const auto& p = own[0].points;
        own_assoc.closed = t.closed;
        own_assoc.byIndex = true;
        own_assoc.keys = {p};
        own_assoc.original.assign(1, std::vector<int>(p.size()));
        std::iota(own_assoc.original[0].begin(), own_assoc.original[0].end(), 0);
        own_assoc.alignment.resize(1);
        double L = 0.0;
        own_assoc.parameter.assign(p.size(), 0.0);
        for (std::size_t i = 1; i < p.size(); ++i) own_assoc.parameter[i] = L += glm::length(p[i] - p[i - 1]);
        if (t.closed) L += glm::length(p[0] - p.back());
        for (double& s : own_assoc.parameter) s /= L;
    }
    const std::size_t N = own_assoc.size();
    ShapeAssociation& a = t.association;
    a.closed = t.closed;
    a.byIndex = own_assoc.byIndex;
    a.parameter = std::move(own_assoc.parameter);
    a.cost = std::move(own_assoc.cost);
    a.keys.resize(K);
    a.original.resize(K);
    a.alignment.resize(K);
    for (std::size_t k = 0; k < K; ++k) {
        a.keys[k].assign(N, t.point[k]);
        a.original[k].assign(N, -1);
        a.alignment[k] = ShapeAlignment{0.0, -1, false};
    }
    for (std::size_t j = 0; j < keyOf.size(); ++j) {
        a.keys[keyOf[j]] = std::move(own_assoc.keys[j]);
        a.original[keyOf[j]] = std::move(own_assoc.original[j]);
        a.alignment[keyOf[j]] = own_assoc.alignment[j];
    }
}

// Tracks in drawing order: by the first key holding a ring of theirs, then that ring's index.
void sortTracks(std::vector<RingTrack>& tracks) {
    const auto firstRing = [](const RingTrack& t) {
        for (std::size_t k = 0; k < t.ring.size(); ++k)
            if (t.ring[k] >= 0) return std::make_pair(k, t.ring[k]);
        return std::make_pair(t.ring.size(), 0);
    };
    std::vector<std::size_t> order(tracks.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return firstRing(tracks[a]) < firstRing(tracks[b]); });
    std::vector<int> where(tracks.size());
    for (std::size_t i = 0; i < order.size(); ++i) where[order[i]] = static_cast<int>(i);
    std::vector<RingTrack> sorted;
    sorted.reserve(tracks.size());
    for (std::size_t i : order) {
        sorted.push_back(std::move(tracks[i]));
        if (sorted.back().parent >= 0) sorted.back().parent = where[static_cast<std::size_t>(sorted.back().parent)];
    }
    tracks = std::move(sorted);
}

}  // namespace

std::vector<RingRole> ringRoles(const MultiKeyShape& shape, FillRule fillRule) {
    constexpr const char* fn = "ringRoles";
    if (shape.empty()) fail(fn, ": shape needs at least 1 ring (got 0)");
    if (shape.size() > kMaxRingsPerKey) fail(fn, ": shape has ", shape.size(), " rings; at most ", kMaxRingsPerKey, " are allowed");
    if (fillRule != FillRule::NonZero && fillRule != FillRule::EvenOdd)
        fail(fn, ": fillRule is not a known fill rule (got ", static_cast<int>(fillRule), ")");
    for (std::size_t i = 0; i < shape.size(); ++i) checkRing(shape[i], fn, "shape[" + std::to_string(i) + "]");
    std::vector<RingRole> out;
    for (const RingInfo& r : ringInfos(shape, fillRule)) out.push_back(r.role);
    return out;
}

MultiShapeInterpolator::MultiShapeInterpolator(const std::vector<MultiKeyShape>& keys, const MultiShapeOptions& o)
    : spline_(o.spline), fillRule_(o.fillRule) {
    constexpr const char* fn = "MultiShapeInterpolator";
    const double size = checkKeys(keys, fn);
    times_ = detail::keyTimes(o.times, keys.size(), fn);
    detail::checkSpline(spline_, fn);
    if (fillRule_ != FillRule::NonZero && fillRule_ != FillRule::EvenOdd)
        fail(fn, ": options.fillRule is not a known fill rule (got ", static_cast<int>(fillRule_), ")");
    tracks_ = TrackBuilder(keys, fillRule_, size).build();
    sortTracks(tracks_);
    offsets_.assign(1, 0);
    for (RingTrack& t : tracks_) {
        associateTrack(t, keys, o.association, fn);
        offsets_.push_back(offsets_.back() + t.association.size());
        held_.emplace_back(keys.size());
        for (std::size_t k = 0; k < keys.size(); ++k) held_.back()[k] = t.ring[k] < 0;
    }
    if (offsets_.back() > kMaxShapeRingPoints)
        fail(fn, ": the in-between would hold ", offsets_.back(), " points; at most ", kMaxShapeRingPoints, " are allowed");
    if (spline_ == ShapeSpline::Natural) natural_ = detail::naturalMatrix(times_);
}

std::vector<glm::dvec2> MultiShapeInterpolator::at(double t) const {
    std::vector<glm::dvec2> out(vertexCount());
    at(t, out.data());
    return out;
}

void MultiShapeInterpolator::at(double t, glm::dvec2* out) const {
    t = detail::clampTime(times_, t, "MultiShapeInterpolator.at");
    std::vector<double> shared, own;
    detail::splineWeights(times_, spline_, natural_, t, shared);
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
        const ShapeAssociation& a = tracks_[j].association;
        const bool held = spline_ != ShapeSpline::Linear && std::count(held_[j].begin(), held_[j].end(), 1) > 0;
        if (held) detail::splineWeights(times_, ShapeSpline::CatmullRom, natural_, t, own, &held_[j]);
        const std::vector<double>& w = held ? own : shared;
        glm::dvec2* o = out + offsets_[j];
        const std::size_t N = a.size();
        std::fill(o, o + N, glm::dvec2(0.0));
        for (std::size_t k = 0; k < w.size(); ++k) {
            if (w[k] == 0.0) continue;
            const glm::dvec2* P = a.keys[k].data();
            for (std::size_t i = 0; i < N; ++i) o[i] += w[k] * P[i];
        }
    }
}

}  // namespace inbetween
