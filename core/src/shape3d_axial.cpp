// SPDX-License-Identifier: MIT
// Axial slices (Figs. 116-119) and Fig. 124's association of boundaries by normalized
// distance.
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "constants.hpp"
#include "check.hpp"
#include "inbetween/shape3d.hpp"
#include "shape3d_internal.hpp"

namespace inbetween {

using detail::fail;

namespace {

using detail::kPi;

AxisFrame axisFrame(const Mesh& m, const std::optional<glm::dvec3>& given, const char* fn, const char* arg) {
    AxisFrame f;
    f.origin = s3d::surfaceCentroid(m);
    glm::dvec3 z;
    if (given) {
        if (!detail::finite(*given) || !(glm::length(*given) > 0.0))
            fail(fn, ": ", arg, " axis must be a finite non-zero vector (got (", given->x, ", ", given->y, ", ",
                 given->z, "))");
        z = glm::normalize(*given);
    } else {
        // Principal axis: the largest-variance direction of the surface (area-weighted
        // triangle centroids).
        double cov[3][3] = {};
        double area = 0.0;
        for (const auto& t : m.triangles) {
            const glm::dvec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
            const double w = glm::length(glm::cross(b - a, c - a)) + 1e-300;
            const glm::dvec3 d = (a + b + c) / 3.0 - f.origin;
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) cov[i][j] += w * d[i] * d[j];
            area += w;
        }
        for (auto& row : cov)
            for (double& v : row) v /= area;
        z = s3d::symmetricEigen(cov)[0].second;
        int big = 0;
        for (int k = 1; k < 3; ++k)
            if (std::fabs(z[k]) > std::fabs(z[big]) + 1e-9) big = k;
        if (z[big] < 0) z = -z;
    }
    // x: the coordinate axis least aligned with z, made perpendicular (Gram-Schmidt).
    int least = 0;
    for (int k = 1; k < 3; ++k)
        if (std::fabs(z[k]) < std::fabs(z[least]) - 1e-12) least = k;
    glm::dvec3 e(0.0);
    e[least] = 1.0;
    f.z = z;
    f.x = glm::normalize(e - glm::dot(e, z) * z);
    f.y = glm::cross(z, f.x);
    f.hMin = INFINITY;
    f.hMax = -INFINITY;
    for (const auto& p : m.positions) {
        const double h = glm::dot(p - f.origin, z);
        f.hMin = std::min(f.hMin, h);
        f.hMax = std::max(f.hMax, h);
    }
    if (!(f.hMax - f.hMin > 1e-9 * s3d::diagonal(m)))
        fail(fn, ": ", arg, " has no extent along its axis (flat across it)");
    return f;
}

glm::dvec3 toLocal(const AxisFrame& f, const glm::dvec3& p) {
    const glm::dvec3 d = p - f.origin;
    return {glm::dot(d, f.x), glm::dot(d, f.y), glm::dot(d, f.z)};
}

// The plane-mesh contours at height h (closed loops in the frame's xy coordinates), the
// one of largest area, counter-clockwise about z. Vertices on the plane count as above it.
std::vector<glm::dvec3> sliceContour(const Mesh& m, const AxisFrame& f, double h, double diag) {
    std::vector<double> s(m.positions.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        s[i] = glm::dot(m.positions[i] - f.origin, f.z) - h;
        if (std::fabs(s[i]) < 1e-12 * diag) s[i] = 1e-12 * diag;
    }
    std::unordered_map<std::uint64_t, std::uint32_t> pointOf;
    std::vector<glm::dvec3> pts;
    auto crossing = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
        auto it = pointOf.find(key);
        if (it != pointOf.end()) return it->second;
        const double u = s[a] / (s[a] - s[b]);
        const glm::dvec3 p = m.positions[a] + u * (m.positions[b] - m.positions[a]);
        const auto id = static_cast<std::uint32_t>(pts.size());
        pts.push_back(toLocal(f, p));
        pointOf.emplace(key, id);
        return id;
    };
    std::unordered_map<std::uint32_t, std::uint32_t> next;  // segment start -> end
    for (const auto& t : m.triangles) {
        int from = -1, to = -1;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (s[a] > 0 && s[b] < 0) from = k;  // going down
            if (s[a] < 0 && s[b] > 0) to = k;    // going up
        }
        if (from < 0 || to < 0) continue;
        const std::uint32_t p = crossing(t[to], t[(to + 1) % 3]);
        const std::uint32_t q = crossing(t[from], t[(from + 1) % 3]);
        next[p] = q;
    }
    std::vector<glm::dvec3> best;
    double bestArea = 0.0;
    std::vector<char> used(pts.size(), 0);
    for (const auto& [start, _] : next) {
        if (used[start]) continue;
        std::vector<glm::dvec3> loop;
        std::uint32_t cur = start;
        bool closed = false;
        for (std::size_t step = 0; step <= pts.size(); ++step) {
            used[cur] = 1;
            loop.push_back(pts[cur]);
            auto it = next.find(cur);
            if (it == next.end()) break;
            cur = it->second;
            if (cur == start) { closed = true; break; }
            if (used[cur]) break;
        }
        if (!closed || loop.size() < 3) continue;
        double area = 0.0;
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const auto& a = loop[i];
            const auto& b = loop[(i + 1) % loop.size()];
            area += a.x * b.y - b.x * a.y;
        }
        area *= 0.5;
        if (std::fabs(area) > std::fabs(bestArea)) {
            bestArea = area;
            best = std::move(loop);
        }
    }
    if (bestArea < 0) std::reverse(best.begin(), best.end());
    return best;
}

// `count` points at equal arc length round a closed loop, starting where it crosses the
// +x half-line from the axis (the farthest crossing; else the point of smallest |angle|).
std::vector<glm::dvec3> resampleLoop(const std::vector<glm::dvec3>& loop, int count) {
    const std::size_t n = loop.size();
    std::size_t startEdge = 0;
    double startU = 0.0, bestX = -INFINITY;
    for (std::size_t i = 0; i < n; ++i) {
        const auto& a = loop[i];
        const auto& b = loop[(i + 1) % n];
        if ((a.y <= 0 && b.y > 0) || (a.y > 0 && b.y <= 0)) {
            const double u = a.y / (a.y - b.y);
            const double x = a.x + u * (b.x - a.x);
            if (x > 0 && x > bestX) { bestX = x; startEdge = i; startU = u; }
        }
    }
    if (bestX == -INFINITY) {
        double bestAngle = INFINITY;
        for (std::size_t i = 0; i < n; ++i) {
            const double ang = std::fabs(std::atan2(loop[i].y, loop[i].x));
            if (ang < bestAngle) { bestAngle = ang; startEdge = i; startU = 0.0; }
        }
    }
    std::vector<glm::dvec3> ring;
    ring.reserve(n + 1);
    const auto& a0 = loop[startEdge];
    const auto& b0 = loop[(startEdge + 1) % n];
    ring.push_back(a0 + startU * (b0 - a0));
    for (std::size_t k = 1; k <= n; ++k) ring.push_back(loop[(startEdge + k) % n]);
    ring.push_back(ring.front());
    std::vector<double> cum(ring.size(), 0.0);
    for (std::size_t i = 1; i < ring.size(); ++i) cum[i] = cum[i - 1] + glm::length(ring[i] - ring[i - 1]);
    std::vector<glm::dvec3> out(count);
    std::size_t seg = 0;
    for (int k = 0; k < count; ++k) {
        const double target = cum.back() * k / count;
        while (seg + 2 < cum.size() && cum[seg + 1] < target) ++seg;
        const double len = cum[seg + 1] - cum[seg];
        const double u = len > 0 ? (target - cum[seg]) / len : 0.0;
        out[k] = ring[seg] + std::clamp(u, 0.0, 1.0) * (ring[seg + 1] - ring[seg]);
    }
    return out;
}

std::vector<glm::dvec3> sample(const Mesh& m, const AxisFrame& f, int slices, int rays, SliceSampling mode) {
    const s3d::RayBvh bvh(m);
    const double diag = s3d::diagonal(m);
    std::vector<glm::dvec3> local;
    local.reserve(static_cast<std::size_t>(slices) * rays + 2);
    auto world = [&](double h) { return f.origin + h * f.z; };
    const double h0 = f.hMin + 0.5 * (f.hMax - f.hMin) / slices;
    const double h1 = f.hMin + (slices - 0.5) * (f.hMax - f.hMin) / slices;
    // Caps: where the axis leaves the object below the first slice and above the last.
    const double tb = bvh.farthest(world(h0), -f.z);
    local.push_back({0.0, 0.0, tb > 0 ? h0 - tb : f.hMin});
    for (int i = 0; i < slices; ++i) {
        const double h = f.hMin + (i + 0.5) * (f.hMax - f.hMin) / slices;
        if (mode == SliceSampling::Contours) {
            const auto loop = sliceContour(m, f, h, diag);
            if (loop.size() >= 3) {
                for (const auto& p : resampleLoop(loop, rays)) local.push_back({p.x, p.y, h});
                continue;
            }
        }
        // Fig. 117: the slice as a star-shaped polygon about the axis point.
        for (int j = 0; j < rays; ++j) {
            const double a = 2.0 * kPi * j / rays;
            const glm::dvec3 d = std::cos(a) * f.x + std::sin(a) * f.y;
            const double r = std::max(0.0, bvh.farthest(world(h), d));
            local.push_back({r * std::cos(a), r * std::sin(a), h});
        }
    }
    const double tt = bvh.farthest(world(h1), f.z);
    local.push_back({0.0, 0.0, tt > 0 ? h1 + tt : f.hMax});
    return local;
}

glm::dquat frameQuat(const AxisFrame& f) { return glm::quat_cast(glm::dmat3(f.x, f.y, f.z)); }

}  // namespace

AxialInterpolator::AxialInterpolator(const Mesh& a, const Mesh& b, const AxialOptions& options) {
    const char* fn = "axialInterpolator";
    if (options.slices < 2 || options.slices > 4096)
        fail(fn, ": slices must be an integer in 2..4096 (got ", options.slices, ")");
    if (options.rays < 3 || options.rays > 4096)
        fail(fn, ": rays must be an integer in 3..4096 (got ", options.rays, ")");
    checkMesh(a, "axialInterpolator: meshA");
    checkMesh(b, "axialInterpolator: meshB");
    frameA_ = axisFrame(a, options.axisA, fn, "meshA");
    frameB_ = axisFrame(b, options.axisB, fn, "meshB");
    slices_ = options.slices;
    rays_ = options.rays;
    localA_ = sample(a, frameA_, slices_, rays_, options.sampling);
    localB_ = sample(b, frameB_, slices_, rays_, options.sampling);
    const auto R = static_cast<std::uint32_t>(rays_);
    const auto top = static_cast<std::uint32_t>(1 + slices_ * rays_);
    auto v = [&](int i, std::uint32_t j) { return static_cast<std::uint32_t>(1 + i * rays_) + (j % R); };
    for (std::uint32_t j = 0; j < R; ++j) triangles_.push_back({0, v(0, j + 1), v(0, j)});
    for (int i = 0; i + 1 < slices_; ++i)
        for (std::uint32_t j = 0; j < R; ++j) {
            triangles_.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
            triangles_.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
        }
    for (std::uint32_t j = 0; j < R; ++j) triangles_.push_back({top, v(slices_ - 1, j), v(slices_ - 1, j + 1)});
}

// Fig. 116: interpolate the local (x, y, height) coordinates and place them in the
// interpolated frame (origins lerped, orientations slerped).
Mesh AxialInterpolator::at(double t) const {
    t = s3d::checkT(t, "AxialInterpolator.at");
    glm::dquat qa = frameQuat(frameA_), qb = frameQuat(frameB_);
    if (glm::dot(qa, qb) < 0) qb = -qb;
    const glm::dmat3 r = glm::mat3_cast(glm::normalize(glm::slerp(qa, qb, t)));
    const glm::dvec3 o = (1.0 - t) * frameA_.origin + t * frameB_.origin;
    Mesh m;
    m.positions.resize(localA_.size());
    for (std::size_t i = 0; i < localA_.size(); ++i) m.positions[i] = o + r * ((1.0 - t) * localA_[i] + t * localB_[i]);
    m.triangles = triangles_;
    return m;
}

// ---- Fig. 124 ------------------------------------------------------------------------------

namespace {

std::vector<double> fractionsOf(const std::vector<glm::dvec3>& p, bool closed, const char* fn, const char* arg) {
    if (p.size() < 2) fail(fn, ": ", arg, " needs at least 2 points (got ", p.size(), ")");
    detail::requireCoordinates(p, fn, arg);  // lengths of differences stay finite
    const std::size_t edges = closed ? p.size() : p.size() - 1;
    std::vector<double> cum(edges + 1, 0.0);
    for (std::size_t i = 0; i < edges; ++i) cum[i + 1] = cum[i] + glm::length(p[(i + 1) % p.size()] - p[i]);
    if (!(cum.back() > 0.0)) fail(fn, ": ", arg, " must have a length > 0 (all points coincide)");
    for (double& c : cum) c /= cum.back();
    return cum;
}

glm::dvec3 pointAt(const std::vector<glm::dvec3>& p, const std::vector<double>& cum, double f) {
    const std::size_t i = std::min<std::size_t>(
        cum.size() - 2, static_cast<std::size_t>(std::upper_bound(cum.begin(), cum.end(), f) - cum.begin()) - 1);
    const double len = cum[i + 1] - cum[i];
    const double u = len > 0 ? (f - cum[i]) / len : 0.0;
    return p[i] + std::clamp(u, 0.0, 1.0) * (p[(i + 1) % p.size()] - p[i]);
}

}  // namespace

Association associateByDistance(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b, bool closed) {
    const char* fn = "associateByDistance";
    const auto ca = fractionsOf(a, closed, fn, "a");
    const auto cb = fractionsOf(b, closed, fn, "b");
    std::vector<double> all(ca);
    all.insert(all.end(), cb.begin(), cb.end());
    std::sort(all.begin(), all.end());
    Association out;
    for (double f : all) {
        if (!out.fractions.empty() && f - out.fractions.back() < 1e-9) continue;
        out.fractions.push_back(f);
    }
    if (closed && out.fractions.size() > 1 && out.fractions.back() > 1.0 - 1e-9) out.fractions.pop_back();
    for (double f : out.fractions) {
        out.a.push_back(pointAt(a, ca, f));
        out.b.push_back(pointAt(b, cb, f));
    }
    return out;
}

}  // namespace inbetween
