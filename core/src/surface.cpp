// SPDX-License-Identifier: MIT
// Paths on a polygonal surface (inbetween/surface.hpp): the plane-cut path of Fig. 74 and the
// downhill path of Fig. 75, on a SurfaceMesh (topology + face normals + a uniform grid).
//
// Decisions where the header leaves room:
// - Grid: cubic cells sized so there are about as many cells as triangles (at most 2^22),
//   each cell listing the triangles whose bounding box touches it. closestWithin() tests the
//   triangles of the cells overlapping the query box; closestPoint() doubles the radius until
//   something is found (exact: a triangle closer than r is always in the box of radius r).
// - Plane path start: every face within the tolerance of `from` that the plane cuts is a
//   candidate (from may sit on an edge or a vertex); the exit taken is the one whose cut
//   segment points most nearly towards `to`. A plane that cuts no face there (it only
//   touches the mesh, e.g. the plane of a flat mesh) throws: there is no path in it.
// - Reached: the walk ends when `to` lies within the tolerance of the cut segment of the
//   current face. Returning to the start face first ends it with PathEnd::Loop.
// - Default plane normal: (to - from) x (nFrom + nTo), the face normals of the two faces
//   holding the points. If that vanishes (the normals cancel, or they are parallel to
//   to - from) nFrom, then nTo, then the coordinate axis least aligned with to - from is used.
// - Downhill: g is normalized; a face is flat when |D| <= 1e-9, a direction goes down when
//   g . dir > 1e-9 per unit length. A point within 1e-9 (in edge parameter) of a vertex is
//   snapped to it. At a stop: Flat if a face at the point is flat, Boundary if the point is
//   on the boundary and some face there still slopes, Minimum otherwise. Degenerate
//   (zero-area) faces are never walked into.
#include "inbetween/surface.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include "check.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;

// Closest point to p on segment [a, b].
dvec3 closestOnSegment(const dvec3& p, const dvec3& a, const dvec3& b, double& t) {
    const dvec3 ab = b - a;
    const double l2 = glm::dot(ab, ab);
    t = l2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
    return a + t * ab;
}

double distanceToSegment(const dvec3& p, const dvec3& a, const dvec3& b) {
    double t;
    return glm::length(p - closestOnSegment(p, a, b, t));
}

// Closest point on triangle abc; degenerate triangles fall back to their three sides. bary
// gets (u, v, w). The projection onto the plane is found in an orthonormal frame of it
// (e1 along ab, e2 the part of ac across ab, Gram-Schmidt twice) and solved as a 2 x 2
// triangular system, then the point is rebuilt from the weights. The error of e2's
// direction, large for a sliver (about epsilon |ac| / its width), moves the point only by
// that angle times the point's offset across ab, which the sliver's width bounds, so the
// answer is within round-off of the mesh's size. (Ericson's Voronoi-region form, RTCD
// 5.1.5, works with differences of products of dot products, which lose digits in
// proportion to the aspect ratio: a point on a 1000:1 sliver came out 1e-7 of its length
// off it.) Outside the triangle the closest point is on its boundary (convexity).
dvec3 closestOnTriangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c, dvec3& bary) {
    const dvec3 ab = b - a, ac = c - a;
    const double area2 = glm::length(glm::cross(ab, ac));
    const double scale = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(c - b, c - b)});
    if (area2 > 1e-14 * scale) {
        const double lab = glm::length(ab);
        const dvec3 e1 = ab / lab;
        const double cx = glm::dot(ac, e1);
        dvec3 across = ac - cx * e1;
        across -= glm::dot(across, e1) * e1;
        const double cy = glm::length(across);
        const dvec3 e2 = across / cy;
        const dvec3 ap = p - a;
        const double w = glm::dot(ap, e2) / cy;
        const double v = (glm::dot(ap, e1) - w * cx) / lab;
        if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) {
            bary = {1.0 - v - w, v, w};
            return a + v * ab + w * ac;
        }
    }
    double best = std::numeric_limits<double>::infinity(), t;
    dvec3 q(0.0);
    const dvec3* vs[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
        const dvec3 x = closestOnSegment(p, *vs[k], *vs[(k + 1) % 3], t);
        const double d = glm::length(p - x);
        if (d < best) {
            best = d;
            q = x;
            bary = dvec3(0.0);
            bary[k] = 1.0 - t;
            bary[(k + 1) % 3] = t;
        }
    }
    return q;
}

void requireFiniteVec(const dvec3& p, const char* fn, const char* arg) {
    if (!detail::finite(p)) fail(fn, ": ", arg, " must be a finite 3D point (got (", p.x, ", ", p.y, ", ", p.z, "))");
    detail::requireCoordinates(p, fn, arg);  // distances to it are squared
}

void requireTolerance(double t, const char* fn) {
    if (!(std::isfinite(t) && t > 0.0 && t <= 0.1))
        fail(fn, ": tolerance must be in (0, 0.1] (relative to the mesh size) (got ", t, ")");
}

// The closest point of the mesh to p, which must be within tol.
SurfaceHit locate(const SurfaceMesh& sm, const dvec3& p, double tol, const char* fn, const char* arg) {
    if (auto hit = sm.closestWithin(p, tol)) return *hit;
    const SurfaceHit h = sm.closestPoint(p);
    fail(fn, ": ", arg, " is off the mesh: ", h.distance, " from the closest triangle (tolerance ", tol,
         " = options.tolerance x mesh size ", sm.size(), ")");
}

const Triangle& tri(const SurfaceMesh& sm, std::size_t f) { return sm.mesh().triangles[f]; }
const dvec3& pos(const SurfaceMesh& sm, std::uint32_t v) { return sm.mesh().positions[v]; }

// Index (0..2) of the edge of face g joining vertices a and b (either direction), or -1.
int edgeIndex(const Triangle& t, std::uint32_t a, std::uint32_t b) {
    for (int k = 0; k < 3; ++k) {
        const std::uint32_t u = t[k], w = t[(k + 1) % 3];
        if ((u == a && w == b) || (u == b && w == a)) return k;
    }
    return -1;
}

void pushPoint(SurfacePath& path, const dvec3& p, std::uint32_t face, double mergeDist) {
    if (!path.points.empty() && glm::length(p - path.points.back()) <= mergeDist) {
        path.faces.back() = face;
        return;
    }
    if (!path.points.empty()) path.length += glm::length(p - path.points.back());
    path.points.push_back(p);
    path.faces.push_back(face);
}

}  // namespace

const char* toString(PathEnd end) {
    switch (end) {
        case PathEnd::Reached: return "reached";
        case PathEnd::Boundary: return "boundary";
        case PathEnd::Loop: return "loop";
        case PathEnd::MaxSteps: return "maxSteps";
        case PathEnd::Minimum: return "minimum";
        case PathEnd::Flat: return "flat";
    }
    return "unknown";
}

// ---- SurfaceMesh --------------------------------------------------------------------------

SurfaceMesh::SurfaceMesh(Mesh mesh, const char* fn)
    : mesh_((checkMesh(mesh, fn), std::move(mesh))), topology_(mesh_), normals_(inbetween::faceNormals(mesh_)) {
    const auto b = bounds(mesh_);
    size_ = glm::length(b[1] - b[0]);
    bool any = false;
    for (const dvec3& n : normals_) any = any || n != dvec3(0.0);
    if (!(size_ > 0.0) || !any)
        fail(fn, ": mesh is degenerate: every one of its ", mesh_.triangles.size(), " triangles has zero area");

    // Cell size h with about one cell per triangle: bisection on log h.
    const dvec3 ext = b[1] - b[0];
    const double target = std::min<double>(static_cast<double>(mesh_.triangles.size()), 4194304.0);
    auto count = [&](double h) {
        double c = 1.0;
        for (int k = 0; k < 3; ++k) c *= std::max(1.0, std::ceil(ext[k] / h));
        return c;
    };
    double lo = size_ * 1e-7, hi = size_;
    for (int it = 0; it < 60; ++it) {
        const double mid = std::sqrt(lo * hi);
        (count(mid) > target ? lo : hi) = mid;
    }
    cell_ = hi;
    origin_ = b[0];
    hi_ = b[1];
    std::size_t total = 1;
    for (int k = 0; k < 3; ++k) {
        cells_[k] = static_cast<int>(std::max(1.0, std::ceil(ext[k] / cell_)));
        total *= static_cast<std::size_t>(cells_[k]);
    }
    cellStart_.assign(total + 1, 0);
    auto boxOf = [&](const Triangle& t, dvec3& l, dvec3& h) {
        l = glm::min(mesh_.positions[t[0]], glm::min(mesh_.positions[t[1]], mesh_.positions[t[2]]));
        h = glm::max(mesh_.positions[t[0]], glm::max(mesh_.positions[t[1]], mesh_.positions[t[2]]));
    };
    dvec3 l, h;
    for (const Triangle& t : mesh_.triangles) {
        boxOf(t, l, h);
        forCells(l, h, [&](std::size_t c) { ++cellStart_[c + 1]; });
    }
    for (std::size_t c = 0; c < total; ++c) cellStart_[c + 1] += cellStart_[c];
    cellTriangles_.resize(cellStart_[total]);
    std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < mesh_.triangles.size(); ++i) {
        boxOf(mesh_.triangles[i], l, h);
        forCells(l, h, [&](std::size_t c) { cellTriangles_[fill[c]++] = static_cast<std::uint32_t>(i); });
    }
}

template <class F>
void SurfaceMesh::forCells(const glm::dvec3& lo, const glm::dvec3& hi, F&& f) const {
    int a[3], b[3];
    for (int k = 0; k < 3; ++k) {
        const double u = (lo[k] - origin_[k]) / cell_, w = (hi[k] - origin_[k]) / cell_;
        // Clamped before the cast; NaN (a box beyond the double range) to the first cell.
        auto cellOf = [&](double v) {
            const double c = std::floor(v);
            return static_cast<int>(c > 0.0 ? std::min(c, cells_[k] - 1.0) : 0.0);
        };
        a[k] = cellOf(u);
        b[k] = cellOf(w);
    }
    for (int z = a[2]; z <= b[2]; ++z)
        for (int y = a[1]; y <= b[1]; ++y)
            for (int x = a[0]; x <= b[0]; ++x)
                f((static_cast<std::size_t>(z) * cells_[1] + y) * cells_[0] + x);
}

std::optional<SurfaceHit> SurfaceMesh::closestWithin(const glm::dvec3& p, double radius) const {
    std::optional<SurfaceHit> best;
    const dvec3 r(radius);
    const auto b = std::array<dvec3, 2>{origin_, origin_ + dvec3(cells_[0], cells_[1], cells_[2]) * cell_};
    // outside the grid's box by more than the radius: nothing can be that close
    for (int k = 0; k < 3; ++k)
        if (p[k] + radius < b[0][k] - cell_ || p[k] - radius > b[1][k] + cell_) return best;
    forCells(p - r, p + r, [&](std::size_t c) {
        for (std::size_t s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
            const std::uint32_t t = cellTriangles_[s];
            const Triangle& tr = mesh_.triangles[t];
            dvec3 bary;
            const dvec3 q = closestOnTriangle(p, mesh_.positions[tr[0]], mesh_.positions[tr[1]],
                                              mesh_.positions[tr[2]], bary);
            const double d = glm::length(p - q);
            if (d <= radius && (!best || d < best->distance || (d == best->distance && t < best->triangle)))
                best = SurfaceHit{t, q, bary, d};
        }
    });
    return best;
}

std::vector<std::uint32_t> SurfaceMesh::trianglesNear(const glm::dvec3& p, double radius) const {
    std::vector<std::uint32_t> out;
    const dvec3 r(radius);
    forCells(p - r, p + r, [&](std::size_t c) {
        for (std::size_t s = cellStart_[c]; s < cellStart_[c + 1]; ++s) {
            const std::uint32_t t = cellTriangles_[s];
            const Triangle& tr = mesh_.triangles[t];
            dvec3 bary;
            const dvec3 q = closestOnTriangle(p, mesh_.positions[tr[0]], mesh_.positions[tr[1]],
                                              mesh_.positions[tr[2]], bary);
            if (glm::length(p - q) <= radius) out.push_back(t);
        }
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

SurfaceHit SurfaceMesh::closestPoint(const glm::dvec3& p) const {
    requireFiniteVec(p, "SurfaceMesh.closestPoint", "p");
    const dvec3 outside = glm::max(origin_ - p, glm::max(dvec3(0.0), p - hi_));
    double r = glm::length(outside) + 0.25 * cell_;  // most queries sit near the surface
    for (int it = 0; it < 200; ++it, r *= 2.0)
        if (auto hit = closestWithin(p, r)) return *hit;
    fail("SurfaceMesh.closestPoint: no triangle found near (", p.x, ", ", p.y, ", ", p.z, ")");
}

// ---- plane path (Fig. 74) ----------------------------------------------------------------

namespace {

struct Cut {  // a face's cut by the plane: its two crossed edges and the crossing points
    int edges[2] = {-1, -1};
    dvec3 points[2];
};

struct Plane {
    dvec3 n, p;
    double s(const dvec3& x) const { return glm::dot(n, x - p); }
};

// Vertices with s == 0 count as negative (consistent for every face sharing them).
bool cutFace(const SurfaceMesh& sm, const Plane& pl, std::size_t f, Cut& cut) {
    const Triangle& t = tri(sm, f);
    double s[3];
    bool up[3];
    for (int k = 0; k < 3; ++k) {
        s[k] = pl.s(pos(sm, t[k]));
        up[k] = s[k] > 0.0;
    }
    int n = 0;
    for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        if (up[k] == up[j]) continue;
        // t = s_a / (s_a - s_b) computed from the positive end for the same value in both faces
        const int a = up[k] ? k : j, b = up[k] ? j : k;
        const double u = s[a] / (s[a] - s[b]);
        cut.edges[n] = k;
        cut.points[n] = pos(sm, t[a]) + std::clamp(u, 0.0, 1.0) * (pos(sm, t[b]) - pos(sm, t[a]));
        ++n;
    }
    return n == 2;
}

dvec3 leastAlignedAxis(const dvec3& d) {
    const dvec3 a = glm::abs(d);
    if (a.x <= a.y && a.x <= a.z) return {1, 0, 0};
    if (a.y <= a.z) return {0, 1, 0};
    return {0, 0, 1};
}

// The cutting plane through p0 (and p1 = p0 + d, |d| = dl): options.normal made
// perpendicular to d, else the plane holding d and the face normals at both ends.
Plane cuttingPlane(const SurfaceMesh& sm, const SurfaceHit& A, const SurfaceHit& B, const dvec3& p0, const dvec3& d,
                   double dl, const SurfacePathOptions& options, const char* fn) {
    Plane pl{dvec3(0.0), p0};
    if (options.normal) {
        const dvec3 g = *options.normal;
        requireFiniteVec(g, fn, "options.normal");
        const double gl = detail::robustLength(g);
        if (!(gl > 0.0)) fail(fn, ": options.normal must be non-zero (got (0, 0, 0))");
        const dvec3 n = dl > 0.0 ? g - glm::dot(g, d / dl) * (d / dl) : g;
        if (!(detail::robustLength(n) > 1e-9 * gl))
            fail(fn, ": options.normal must not be parallel to to - from (the plane must hold both points)");
        pl.n = detail::robustNormalize(n);
    } else if (dl > 0.0) {
        const dvec3& nA = sm.faceNormals()[A.triangle];
        const dvec3& nB = sm.faceNormals()[B.triangle];
        const dvec3 u = d / dl;
        for (const dvec3& c : {nA + nB, nA, nB, leastAlignedAxis(u)}) {
            const dvec3 n = glm::cross(u, c);
            if (glm::length(n) > 1e-6 * glm::length(c)) {
                pl.n = detail::robustNormalize(n);
                break;
            }
        }
    }
    if (pl.n == dvec3(0.0)) {
        // from and to located at the same point (closer than the closest-point round-off of
        // the mesh's size): any plane through it holds the one-point path; the normal stays
        // unit, perpendicular to the face normal so the plane still cuts the surface.
        const dvec3& nA = sm.faceNormals()[A.triangle];
        const dvec3 n = glm::cross(nA, leastAlignedAxis(nA));
        pl.n = detail::robustLength(n) > 0.0 ? detail::robustNormalize(n) : dvec3(1.0, 0.0, 0.0);
    }
    return pl;
}

}  // namespace

SurfacePath surfacePath(const SurfaceMesh& sm, const glm::dvec3& from, const glm::dvec3& to,
                        const SurfacePathOptions& options) {
    const char* fn = "surfacePath";
    requireFiniteVec(from, fn, "from");
    requireFiniteVec(to, fn, "to");
    requireTolerance(options.tolerance, fn);
    const double tol = options.tolerance * sm.size();
    const double merge = 1e-12 * sm.size();
    const SurfaceHit A = locate(sm, from, tol, fn, "from");
    const SurfaceHit B = locate(sm, to, tol, fn, "to");
    const dvec3 p0 = A.point, p1 = B.point;
    const dvec3 d = p1 - p0;

    SurfacePath path;
    path.planePoint = p0;
    // Scaled lengths: points 1e-308 apart (a mesh of denormal size) have a non-zero distance
    // whose square underflows to 0, and the plane would get no normal.
    const double dl = detail::robustLength(d);
    const Plane pl = cuttingPlane(sm, A, B, p0, d, dl, options, fn);
    path.planeNormal = pl.n;
    if (dl <= merge) {  // from == to
        pushPoint(path, p0, A.triangle, -1.0);
        path.end = PathEnd::Reached;
        return path;
    }
    const std::size_t maxSteps = options.maxSteps ? options.maxSteps : sm.mesh().triangles.size() + 2;

    // Start: the cut face near p0 whose exit heads most nearly towards `to`.
    std::int64_t start = -1;
    int exitSlot = 0;
    Cut startCut;
    double bestScore = -std::numeric_limits<double>::infinity();
    std::vector<std::uint32_t> near = sm.trianglesNear(p0, tol);
    if (std::find(near.begin(), near.end(), A.triangle) == near.end()) near.push_back(A.triangle);
    for (std::uint32_t f : near) {
        Cut c;
        if (!cutFace(sm, pl, f, c)) continue;
        if (distanceToSegment(p0, c.points[0], c.points[1]) > tol) continue;
        const dvec3 seg = c.points[1] - c.points[0];
        const double sl = glm::length(seg);
        for (int slot = 0; slot < 2; ++slot) {
            const double score = sl > 0.0 ? glm::dot((slot ? seg : -seg) / sl, d / dl) : -2.0;
            if (score > bestScore) {
                bestScore = score;
                start = f;
                exitSlot = slot;
                startCut = c;
            }
        }
    }
    if (start < 0)
        fail(fn, ": the cutting plane only touches the mesh at from (no face near it is cut); "
                 "give another options.normal");

    pushPoint(path, p0, static_cast<std::uint32_t>(start), -1.0);
    std::size_t f = static_cast<std::size_t>(start);
    Cut cut = startCut;
    int out = exitSlot;
    dvec3 cur = p0;
    for (;;) {
        const dvec3 x = cut.points[out];
        if (distanceToSegment(p1, cur, x) <= tol) {
            pushPoint(path, p1, static_cast<std::uint32_t>(f), merge);
            path.end = PathEnd::Reached;
            return path;
        }
        pushPoint(path, x, static_cast<std::uint32_t>(f), merge);
        const std::int64_t nb = sm.topology().neighbour(f, cut.edges[out]);
        if (nb < 0) {
            path.faces.back() = static_cast<std::uint32_t>(f);
            path.end = PathEnd::Boundary;
            return path;
        }
        if (++path.steps >= maxSteps) {
            path.end = PathEnd::MaxSteps;
            return path;
        }
        const Triangle& t = tri(sm, f);
        const std::uint32_t a = t[cut.edges[out]], b = t[(cut.edges[out] + 1) % 3];
        f = static_cast<std::size_t>(nb);
        path.faces.back() = static_cast<std::uint32_t>(f);
        if (static_cast<std::int64_t>(f) == start) {  // back where it began
            if (distanceToSegment(p1, x, p0) <= tol) {
                pushPoint(path, p1, static_cast<std::uint32_t>(f), merge);
                path.end = PathEnd::Reached;
            } else {
                pushPoint(path, p0, static_cast<std::uint32_t>(f), merge);
                path.end = PathEnd::Loop;
            }
            return path;
        }
        const int in = edgeIndex(tri(sm, f), a, b);
        if (!cutFace(sm, pl, f, cut) || in < 0 || (cut.edges[0] != in && cut.edges[1] != in)) {
            // cannot happen on a consistent mesh (the shared edge has the same signs); stop
            path.end = PathEnd::Boundary;
            return path;
        }
        out = cut.edges[0] == in ? 1 : 0;
        cur = x;
    }
}

// ---- downhill path (Fig. 75) -------------------------------------------------------------

namespace {

enum class Kind { Face, Edge, Vertex };
struct Loc {
    Kind kind = Kind::Face;
    std::uint32_t face = 0;  // Face / Edge: the face; Vertex: any incident face
    int edge = 0;            // Edge: edge index in face
    std::uint32_t vertex = 0;
    dvec3 p{0.0};
};

struct Move {
    bool alongEdge = false;
    std::uint32_t face = 0;  // the face moved in (or one holding the edge)
    dvec3 dir{0.0};          // face move: D
    std::uint32_t target = 0;  // edge move: the vertex reached
    double rate = 0.0;
};

constexpr double kFlat = 1e-9, kDown = 1e-9, kSnap = 1e-9;

struct Downhill {
    const SurfaceMesh& sm;
    dvec3 g;  // unit gravity

    dvec3 D(std::uint32_t f) const {  // gravity projected onto face f (Fig. 75)
        const dvec3& n = sm.faceNormals()[f];
        return g - glm::dot(g, n) * n;
    }
    bool degenerate(std::uint32_t f) const { return sm.faceNormals()[f] == dvec3(0.0); }
    bool flat(std::uint32_t f) const { return !degenerate(f) && glm::length(D(f)) <= kFlat; }
    // Unit in-plane normal of edge k of face f, pointing into the face.
    dvec3 inward(std::uint32_t f, int k) const {
        const Triangle& t = tri(sm, f);
        const dvec3 e = pos(sm, t[(k + 1) % 3]) - pos(sm, t[k]);
        const dvec3 m = glm::cross(sm.faceNormals()[f], e);
        const double l = glm::length(m);
        return l > 0.0 ? m / l : dvec3(0.0);
    }
    void faceMove(std::uint32_t f, std::initializer_list<int> mustEnter, Move& best) const {
        if (degenerate(f)) return;
        const dvec3 dv = D(f);
        const double r = glm::length(dv);
        if (r <= kFlat || r <= best.rate) return;
        for (int k : mustEnter)
            if (!(glm::dot(inward(f, k), dv) > kDown * r)) return;
        best = Move{false, f, dv, 0, r};
    }
    void edgeMove(std::uint32_t from, std::uint32_t to, std::uint32_t face, Move& best) const {
        const dvec3 e = pos(sm, to) - pos(sm, from);
        const double l = glm::length(e);
        if (!(l > 0.0)) return;
        const double r = glm::dot(g, e) / l;
        if (r > kDown && r > best.rate) best = Move{true, face, e / l, to, r};
    }
    std::vector<std::uint32_t> facesAt(const Loc& loc) const {
        if (loc.kind == Kind::Face) return {loc.face};
        if (loc.kind == Kind::Vertex) return sm.topology().vertexTriangles(loc.vertex);
        std::vector<std::uint32_t> fs{loc.face};
        const auto nb = sm.topology().neighbour(loc.face, loc.edge);
        if (nb >= 0) fs.push_back(static_cast<std::uint32_t>(nb));
        return fs;
    }
    bool onBoundary(const Loc& loc) const {
        if (loc.kind == Kind::Face) return false;
        if (loc.kind == Kind::Edge) return sm.topology().neighbour(loc.face, loc.edge) < 0;
        for (std::uint32_t f : sm.topology().vertexTriangles(loc.vertex))
            for (int k = 0; k < 3; ++k) {
                const Triangle& t = tri(sm, f);
                if ((t[k] == loc.vertex || t[(k + 1) % 3] == loc.vertex) && sm.topology().neighbour(f, k) < 0)
                    return true;
            }
        return false;
    }
    Move best(const Loc& loc) const {
        Move m;
        if (loc.kind == Kind::Face) {
            faceMove(loc.face, {}, m);
        } else if (loc.kind == Kind::Edge) {
            const Triangle& t = tri(sm, loc.face);
            const std::uint32_t a = t[loc.edge], b = t[(loc.edge + 1) % 3];
            faceMove(loc.face, {loc.edge}, m);
            const auto nb = sm.topology().neighbour(loc.face, loc.edge);
            if (nb >= 0) {
                const int k = edgeIndex(tri(sm, static_cast<std::size_t>(nb)), a, b);
                if (k >= 0) faceMove(static_cast<std::uint32_t>(nb), {k}, m);
            }
            if (m.rate > 0.0) return m;  // a face takes the flow: the edge is no valley
            edgeMove(a, b, loc.face, m);
            edgeMove(b, a, loc.face, m);
        } else {
            const std::uint32_t v = loc.vertex;
            const auto& fs = sm.topology().vertexTriangles(v);
            for (std::uint32_t f : fs) {
                const Triangle& t = tri(sm, f);
                const int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
                faceMove(f, {c, (c + 2) % 3}, m);
            }
            if (m.rate > 0.0) return m;  // some face's D points into it: flow over that face
            for (std::uint32_t f : fs) {
                const Triangle& t = tri(sm, f);
                const int c = t[0] == v ? 0 : t[1] == v ? 1 : 2;
                edgeMove(v, t[(c + 1) % 3], f, m);
                edgeMove(v, t[(c + 2) % 3], f, m);
            }
        }
        return m;
    }
    // Where a face move from loc along D leaves face f.
    Loc moveInFace(const Loc& loc, const Move& m) const {
        const std::uint32_t f = m.face;
        const Triangle& t = tri(sm, f);
        double tBest = std::numeric_limits<double>::infinity();
        int kBest = -1;
        for (int k = 0; k < 3; ++k) {
            const dvec3 in = inward(f, k);
            const double rate = glm::dot(in, m.dir);
            if (!(rate < -kDown * m.rate)) continue;
            const double h = std::max(0.0, glm::dot(in, loc.p - pos(sm, t[k])));
            const double s = h / -rate;
            if (s < tBest) {
                tBest = s;
                kBest = k;
            }
        }
        Loc out;
        if (kBest < 0) {  // cannot happen for a non-degenerate face; stay put
            out = loc;
            return out;
        }
        const dvec3 a = pos(sm, t[kBest]), b = pos(sm, t[(kBest + 1) % 3]);
        double u;
        const dvec3 q = closestOnSegment(loc.p + tBest * m.dir, a, b, u);
        if (u <= kSnap) {
            out.kind = Kind::Vertex;
            out.vertex = t[kBest];
            out.p = a;
        } else if (u >= 1.0 - kSnap) {
            out.kind = Kind::Vertex;
            out.vertex = t[(kBest + 1) % 3];
            out.p = b;
        } else {
            out.kind = Kind::Edge;
            out.edge = kBest;
            out.p = q;
        }
        out.face = f;
        return out;
    }
};

}  // namespace

SurfacePath downhillPath(const SurfaceMesh& sm, const glm::dvec3& from, const DownhillOptions& options) {
    const char* fn = "downhillPath";
    requireFiniteVec(from, fn, "from");
    requireFiniteVec(options.gravity, fn, "options.gravity");
    if (!(glm::length(options.gravity) > 0.0)) fail(fn, ": options.gravity must be non-zero (got (0, 0, 0))");
    requireTolerance(options.tolerance, fn);
    if (options.maxSteps < 1) fail(fn, ": options.maxSteps must be >= 1 (got 0)");
    const double tol = options.tolerance * sm.size();
    const SurfaceHit A = locate(sm, from, tol, fn, "from");
    Downhill w{sm, glm::normalize(options.gravity)};

    Loc loc;
    loc.face = A.triangle;
    loc.p = A.point;
    const Triangle& t0 = tri(sm, A.triangle);
    const int maxC = A.barycentric[0] >= A.barycentric[1] && A.barycentric[0] >= A.barycentric[2] ? 0
                     : A.barycentric[1] >= A.barycentric[2]                                     ? 1
                                                                                                : 2;
    const int minC = A.barycentric[0] <= A.barycentric[1] && A.barycentric[0] <= A.barycentric[2] ? 0
                     : A.barycentric[1] <= A.barycentric[2]                                     ? 1
                                                                                                : 2;
    if (A.barycentric[maxC] >= 1.0 - kSnap) {
        loc.kind = Kind::Vertex;
        loc.vertex = t0[maxC];
        loc.p = pos(sm, loc.vertex);
    } else if (A.barycentric[minC] <= kSnap) {
        loc.kind = Kind::Edge;
        loc.edge = (minC + 1) % 3;  // the edge opposite the corner with weight 0
    }

    SurfacePath path;
    pushPoint(path, loc.p, loc.face, -1.0);
    const double merge = 1e-12 * sm.size();
    // Moves that get nowhere (within `merge`): on slivers thinner than that, round-off can
    // hand the flow back and forth between faces without descending. A real walk makes such
    // moves only across features below the mesh's resolution, at most once per face and
    // vertex in a row; past that the point is a minimum at this resolution.
    const std::size_t maxStalled = sm.mesh().triangles.size() + sm.mesh().positions.size();
    std::size_t stalled = 0;
    for (;;) {
        const Move m = w.best(loc);
        if (m.rate <= 0.0) {
            const auto fs = w.facesAt(loc);
            bool anyFlat = false, anySlope = false;
            for (std::uint32_t f : fs) {
                anyFlat = anyFlat || w.flat(f);
                anySlope = anySlope || (!w.degenerate(f) && !w.flat(f));
            }
            path.end = anyFlat ? PathEnd::Flat : (w.onBoundary(loc) && anySlope) ? PathEnd::Boundary : PathEnd::Minimum;
            return path;
        }
        if (path.steps >= options.maxSteps) {
            path.end = PathEnd::MaxSteps;
            return path;
        }
        ++path.steps;
        path.faces.back() = m.face;
        Loc next;
        if (m.alongEdge) {
            next.kind = Kind::Vertex;
            next.vertex = m.target;
            next.face = m.face;
            next.p = pos(sm, m.target);
        } else {
            next = w.moveInFace(loc, m);
        }
        stalled = glm::length(next.p - loc.p) <= merge ? stalled + 1 : 0;
        if (stalled > maxStalled) {
            path.end = PathEnd::Minimum;
            return path;
        }
        pushPoint(path, next.p, next.face, merge);
        loc = next;
        if (loc.kind == Kind::Edge && sm.topology().neighbour(loc.face, loc.edge) < 0) {
            path.end = PathEnd::Boundary;
            return path;
        }
    }
}

}  // namespace inbetween
