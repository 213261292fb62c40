// SPDX-License-Identifier: MIT
// Sphere map by a front/back split (Fig. 123; Kent, Carlson and Parent 1992): the fallback
// for genus-0 meshes that are neither star-shaped nor untangled by spherical relaxation.
//
// 1. Cut: a face region grown from a seed face, adding a face only when the region stays a
//    topological disk (the face shares one edge with the region and brings a new vertex, or
//    shares two edges whose common vertex it closes), until about half the faces: first by
//    plane sweeps along the principal axes (the front and back halves), then nearest-first
//    or breadth-first from seeds. The cut is smoothed so the back has no triangle with all
//    three corners on the loop, and the rest (sphere minus a disk) is checked to be a disk
//    too: Euler characteristic 1, one simple boundary loop. Other plans follow on failure.
// 2. Each disk is embedded in the plane by Tutte's barycentric embedding: the loop on the
//    unit circle by normalized arc length (Fig. 124, the same positions for both disks, as
//    they share the loop), every interior vertex the mean of its neighbours (uniform
//    weights), solved by Jacobi-preconditioned conjugate gradients (the grounded graph
//    Laplacian is symmetric positive definite). Tutte's theorem (a strictly convex boundary)
//    makes each embedding free of fold-overs.
// 3. Lift: the front disk by the gnomonic projection into the cap above latitude phi
//    (u ~ (p, tan phi): straight edges become great arcs, so a planar counter-clockwise
//    triangle is a positive spherical one, det(u_a, u_b, u_c) = 2 tan(phi) area > 0); the
//    back disk (clockwise in the plane, as it sees the loop the other way) by the inversion
//    q -> q / |q|^2 and the inverse stereographic projection onto the rest of the sphere
//    (conformal, orientation restored by the inversion). The brief's "inverse stereographic
//    for both" would map a front triangle with three loop vertices onto the equator
//    (degenerate) and need not keep great-arc triangles positive; the gnomonic front keeps
//    them exact, and the loop sits at latitude phi on both sides.
// 4. Verified: no flipped triangle and total spherical area 4 pi; else the next attempt.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <queue>

#include "constants.hpp"
#include "check.hpp"
#include "inbetween/shape3d.hpp"
#include "shape3d_internal.hpp"

namespace inbetween {

using detail::fail;

namespace s3d {

std::size_t sphereFlips(const Mesh& mesh, const std::vector<glm::dvec3>& u, double& area) {
    std::size_t bad = 0;
    area = 0.0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &a = u[t[0]], &b = u[t[1]], &c = u[t[2]];
        const double d = glm::dot(a, glm::cross(b, c));
        if (!(d > 0.0)) ++bad;
        area += 2.0 * std::atan2(d, 1.0 + glm::dot(a, b) + glm::dot(b, c) + glm::dot(c, a));
    }
    return bad;
}

}  // namespace s3d

namespace {

using detail::kPi;

glm::dvec3 centroid(const Mesh& m, std::size_t f) {
    const auto& t = m.triangles[f];
    return (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.0;
}

// Grows a disk of faces from `seed` to `target` faces: nearest centroids first (Euclidean
// distance to the seed, a round region), lowest along `axis` first (a sweep by a plane: the
// front half seen along the axis, Fig. 123's front/back split) or breadth first. A face
// joins only when the region stays a disk: one shared edge and a third vertex not yet in the region, or two shared
// edges whose common vertex has no other face outside the region.
std::vector<std::uint8_t> growDisk(const Mesh& m, const MeshTopology& topo, std::size_t seed, std::size_t target,
                                   bool breadthFirst, const glm::dvec3* axis = nullptr) {
    const std::size_t F = m.triangles.size();
    std::vector<std::uint8_t> in(F, 0);
    std::vector<std::uint32_t> count(m.positions.size(), 0);
    const glm::dvec3 c0 = centroid(m, seed);
    using Item = std::pair<double, std::uint32_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    std::deque<std::uint32_t> fifo;
    auto push = [&](std::uint32_t f) {
        if (breadthFirst) fifo.push_back(f);
        else heap.push({axis ? glm::dot(*axis, centroid(m, f)) : glm::length(centroid(m, f) - c0), f});
    };
    auto add = [&](std::size_t f) {
        in[f] = 1;
        for (auto v : m.triangles[f]) ++count[v];
        for (int k = 0; k < 3; ++k) {
            const std::int64_t n = topo.neighbour(f, k);
            if (n >= 0 && !in[static_cast<std::size_t>(n)]) push(static_cast<std::uint32_t>(n));
        }
    };
    add(seed);
    std::size_t size = 1;
    // Each face is queued at most once per neighbour that joins: the loop is bounded by 3F.
    while (size < target && (breadthFirst ? !fifo.empty() : !heap.empty())) {
        std::uint32_t f;
        if (breadthFirst) { f = fifo.front(); fifo.pop_front(); }
        else { f = heap.top().second; heap.pop(); }
        if (in[f]) continue;
        const auto& t = m.triangles[f];
        int shared = 0, open = -1;
        for (int k = 0; k < 3; ++k) {
            const std::int64_t n = topo.neighbour(f, k);
            if (n >= 0 && in[static_cast<std::size_t>(n)]) ++shared;
            else open = k;
        }
        bool ok = false;
        if (shared == 1) {
            for (int k = 0; k < 3; ++k) {
                const std::int64_t n = topo.neighbour(f, k);
                if (n >= 0 && in[static_cast<std::size_t>(n)]) ok = count[t[(k + 2) % 3]] == 0;  // the opposite vertex
            }
        } else if (shared == 2) {
            const std::uint32_t w = t[(open + 2) % 3];  // common vertex of the two shared edges
            ok = count[w] + 1 == topo.vertexTriangles(w).size();
        }
        if (ok) {
            add(f);
            ++size;
        }
    }
    return in;
}

struct Cut {
    std::vector<std::uint8_t> back;  // per triangle
    std::vector<std::uint32_t> loop; // front on the left
    bool ok = false;
};

// A two-sided split of the triangles (back[f] = 1: side 1) and the vertices on the loop
// between the sides. Triangles with all three corners on the loop lie on the loop's circle:
// fine in the gnomonic front cap (a strictly convex polygon), a fold-over in the back. So
// smooth() changes the cut until the back (side 1) has none: a loop vertex w of such a
// triangle is made interior to one side by moving w's fan on the other side across, allowed
// when that fan touches the loop only at w and its two loop neighbours (both sides then stay
// disks; an ear is the one-triangle case), and kept only when it lowers the number of such
// back triangles near it (so the smoothing terminates).
class CutSides {
public:
    CutSides(const Mesh& m, const MeshTopology& topo, std::vector<std::uint8_t> back, std::size_t nBack)
        : m_(m), topo_(topo), back_(std::move(back)), onLoop_(m.positions.size(), 0),
          sideCount_{m.triangles.size() - nBack, nBack}, stamp_(m.triangles.size(), 0) {
        for (std::size_t f = 0; f < m_.triangles.size(); ++f)
            for (int k = 0; k < 3; ++k) {
                const std::int64_t n = topo_.neighbour(f, k);
                if (n >= 0 && back_[static_cast<std::size_t>(n)] != back_[f]) onLoop_[m_.triangles[f][k]] = 1;
            }
    }

    void smooth() {
        for (int pass = 0; pass < 64; ++pass) {
            bool changed = false;
            for (std::size_t f = 0; f < m_.triangles.size(); ++f) {
                if (!fullBack(f)) continue;
                const auto& t = m_.triangles[f];
                for (int k = 0; k < 6; ++k)
                    if (absorb(t[k % 3], static_cast<std::uint8_t>(k < 3 ? 0 : 1))) {
                        changed = true;
                        break;
                    }
            }
            if (!changed) break;
        }
    }

    bool onLoop(std::uint32_t v) const { return onLoop_[v] != 0; }
    std::vector<std::uint8_t>& back() { return back_; }

private:
    bool isOnLoop(std::uint32_t v) const {
        bool s0 = false, s1 = false;
        for (auto g : topo_.vertexTriangles(v)) (back_[g] ? s1 : s0) = true;
        return s0 && s1;
    }
    bool fullBack(std::size_t f) const {
        const auto& t = m_.triangles[f];
        return back_[f] == 1 && onLoop_[t[0]] && onLoop_[t[1]] && onLoop_[t[2]];
    }
    // Back triangles with three loop corners around the vertices near_.
    std::size_t countNear() {
        ++stampId_;
        std::size_t c = 0;
        for (auto x : near_)
            for (auto g : topo_.vertexTriangles(x))
                if (stamp_[g] != stampId_) {
                    stamp_[g] = stampId_;
                    c += fullBack(g);
                }
        return c;
    }
    // Moves w's fan on the other side into side `into` if allowed and better; true if moved.
    bool absorb(std::uint32_t w, std::uint8_t into) {
        fan_.clear();
        link_.clear();
        for (auto g : topo_.vertexTriangles(w))
            if (back_[g] != into) {
                fan_.push_back(g);
                for (auto x : m_.triangles[g])
                    if (x != w) link_.push_back(x);
            }
        std::sort(link_.begin(), link_.end());
        link_.erase(std::unique(link_.begin(), link_.end()), link_.end());
        std::size_t touching = 0;
        for (auto x : link_) touching += onLoop_[x];
        if (fan_.empty() || touching != 2 || fan_.size() >= sideCount_[1 - into]) return false;
        near_ = link_;
        near_.push_back(w);
        const std::size_t before = countNear();
        std::vector<std::uint8_t> oldLoop;
        for (auto x : near_) oldLoop.push_back(onLoop_[x]);
        for (auto g : fan_) back_[g] = into;
        onLoop_[w] = 0;
        for (auto x : link_) onLoop_[x] = isOnLoop(x) ? 1 : 0;
        if (countNear() < before) {
            sideCount_[into] += fan_.size();
            sideCount_[1 - into] -= fan_.size();
            return true;
        }
        for (auto g : fan_) back_[g] = static_cast<std::uint8_t>(1 - into);  // undo
        for (std::size_t i = 0; i < near_.size(); ++i) onLoop_[near_[i]] = oldLoop[i];
        return false;
    }

    const Mesh& m_;
    const MeshTopology& topo_;
    std::vector<std::uint8_t> back_, onLoop_;
    std::size_t sideCount_[2];
    std::vector<std::uint32_t> fan_, link_, near_;
    std::vector<std::size_t> stamp_;
    std::size_t stampId_ = 0;
};

// The loop: the front's boundary edges u -> v (front on the left), one out-edge per vertex,
// followed from one vertex. Its number of edges, or -1 if the loop touches itself.
long long orderLoop(const Mesh& m, const MeshTopology& topo, const std::vector<std::uint8_t>& back,
                    std::vector<std::uint32_t>& loop) {
    const std::size_t F = m.triangles.size();
    std::vector<std::int64_t> next(m.positions.size(), -1);
    long long edges = 0;
    for (std::size_t f = 0; f < F; ++f) {
        if (back[f]) continue;
        for (int k = 0; k < 3; ++k) {
            const std::int64_t n = topo.neighbour(f, k);
            if (n < 0 || !back[static_cast<std::size_t>(n)]) continue;
            const std::uint32_t u = m.triangles[f][k], v = m.triangles[f][(k + 1) % 3];
            if (next[u] >= 0) return -1;  // the loop touches itself: not a disk
            next[u] = v;
            ++edges;
        }
    }
    std::uint32_t start = 0;
    while (next[start] < 0) ++start;
    std::uint32_t v = start;
    for (long long step = 0; step <= edges; ++step) {
        loop.push_back(v);
        v = static_cast<std::uint32_t>(next[v]);
        if (v == start) break;
    }
    return edges;
}

// Euler characteristic of each side, V - E + F = 1 for a disk, given the loop's edge count.
bool bothSidesDisks(const Mesh& m, const std::vector<std::uint8_t>& back, long long loopEdges) {
    for (int side = 0; side < 2; ++side) {
        std::vector<std::uint8_t> used(m.positions.size(), 0);
        long long faces = 0, vertices = 0;
        for (std::size_t f = 0; f < m.triangles.size(); ++f) {
            if (back[f] != side) continue;
            ++faces;
            for (auto w : m.triangles[f])
                if (!used[w]) { used[w] = 1; ++vertices; }
        }
        const long long e = (3 * faces + loopEdges) / 2;  // inner edges twice, loop once
        if (vertices - e + faces != 1) return false;
    }
    return true;
}

// Checks that `back` splits the mesh into two disks sharing one simple loop, chooses the
// front (the side with triangles whose three corners lie on the loop, since only the
// gnomonic cap keeps those positive; fails if both sides have some) and orders the loop.
Cut makeCut(const Mesh& m, const MeshTopology& topo, std::vector<std::uint8_t> back) {
    Cut cut;
    const std::size_t F = m.triangles.size();
    std::size_t nBack = 0;
    for (auto b : back) nBack += b;
    if (nBack == 0 || nBack == F) return cut;
    CutSides sides(m, topo, std::move(back), nBack);
    sides.smooth();
    std::vector<std::uint8_t>& side = sides.back();
    nBack = 0;
    for (auto b : side) nBack += b;
    if (nBack == 0 || nBack == F) return cut;
    std::size_t full[2] = {0, 0};
    for (std::size_t f = 0; f < F; ++f) {
        const auto& t = m.triangles[f];
        if (sides.onLoop(t[0]) && sides.onLoop(t[1]) && sides.onLoop(t[2])) ++full[side[f]];
    }
    if (full[0] > 0 && full[1] > 0) return cut;
    if (full[1] > 0)
        for (auto& b : side) b = static_cast<std::uint8_t>(1 - b);
    const long long edges = orderLoop(m, topo, side, cut.loop);
    if (edges < 0) return cut;
    if (static_cast<long long>(cut.loop.size()) != edges || edges < 3) return cut;  // more than one loop
    if (!bothSidesDisks(m, side, edges)) return cut;
    cut.back = std::move(side);
    cut.ok = true;
    return cut;
}

// Tutte's barycentric embedding of one side: interior vertices at the mean of their
// neighbours, loop vertices fixed. Jacobi-preconditioned conjugate gradients on
// deg(v) x_v - sum_{interior nb} x_nb = sum_{loop nb} x_nb, for x and y together.
bool tutte(const MeshTopology& topo, const std::vector<std::uint32_t>& interior, const std::vector<std::int64_t>& index,
           std::vector<glm::dvec2>& plane, std::size_t& iterations) {
    const std::size_t n = interior.size();
    if (n == 0) return true;
    std::vector<glm::dvec2> b(n, glm::dvec2(0.0)), x(n), r(n), z(n), p(n), q(n);
    std::vector<double> diag(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& nb = topo.vertexNeighbours(interior[i]);
        diag[i] = static_cast<double>(nb.size());
        for (auto j : nb)
            if (index[j] < 0) b[i] += plane[j];
        x[i] = plane[interior[i]];
    }
    auto apply = [&](const std::vector<glm::dvec2>& v, std::vector<glm::dvec2>& out) {
        for (std::size_t i = 0; i < n; ++i) {
            glm::dvec2 s = diag[i] * v[i];
            for (auto j : topo.vertexNeighbours(interior[i]))
                if (index[j] >= 0) s -= v[static_cast<std::size_t>(index[j])];
            out[i] = s;
        }
    };
    apply(x, q);
    double bnorm = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        r[i] = b[i] - q[i];
        bnorm += glm::dot(b[i], b[i]);
    }
    bnorm = std::sqrt(bnorm);
    // x and y are independent systems with the same matrix: one CG each (per component).
    for (int c = 0; c < 2; ++c) {
        double rz = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            z[i][c] = r[i][c] / diag[i];
            p[i][c] = z[i][c];
            rz += r[i][c] * z[i][c];
        }
        // In exact arithmetic CG ends within n steps; the cap bounds the work (each step is
        // O(edges)). Stopping at the cap is accepted when the residual is still small (the
        // sphere map is verified anyway), else the attempt fails.
        const std::size_t cap = std::min<std::size_t>(2 * n + 1000, 20000);
        const double scale = std::max(bnorm, 1e-300);
        std::size_t it = 0;
        for (;; ++it) {
            double rr = 0.0;
            for (std::size_t i = 0; i < n; ++i) rr += r[i][c] * r[i][c];
            if (std::sqrt(rr) <= 1e-13 * scale) break;
            if (it >= cap) {
                if (std::sqrt(rr) <= 1e-8 * scale) break;
                return false;
            }
            // q = A p (component c only)
            for (std::size_t i = 0; i < n; ++i) {
                double s = diag[i] * p[i][c];
                for (auto j : topo.vertexNeighbours(interior[i]))
                    if (index[j] >= 0) s -= p[static_cast<std::size_t>(index[j])][c];
                q[i][c] = s;
            }
            double pq = 0.0;
            for (std::size_t i = 0; i < n; ++i) pq += p[i][c] * q[i][c];
            if (!(pq > 0.0)) return false;
            const double alpha = rz / pq;
            double rzNew = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                x[i][c] += alpha * p[i][c];
                r[i][c] -= alpha * q[i][c];
                z[i][c] = r[i][c] / diag[i];
                rzNew += r[i][c] * z[i][c];
            }
            const double beta = rzNew / rz;
            rz = rzNew;
            for (std::size_t i = 0; i < n; ++i) p[i][c] = z[i][c] + beta * p[i][c];
        }
        iterations += it;
    }
    for (std::size_t i = 0; i < n; ++i) plane[interior[i]] = x[i];
    return true;
}

// Tutte embeddings of both disks into split.plane (loop by normalized arc length).
bool solvePlanes(const Mesh& m, const MeshTopology& topo, const Cut& cut, const std::vector<std::uint8_t>& side,
                 SphereSplit& split) {
    const std::size_t V = m.positions.size(), L = cut.loop.size();
    split.loop = cut.loop;
    split.back = cut.back;
    split.plane.assign(V, glm::dvec2(0.0));
    split.loopFractions.assign(L, 0.0);
    split.solverIterations = 0;
    // Fig. 124: loop vertices by normalized arc length along the loop.
    double total = 0.0;
    for (std::size_t i = 0; i < L; ++i) {
        split.loopFractions[i] = total;
        total += glm::length(m.positions[cut.loop[(i + 1) % L]] - m.positions[cut.loop[i]]);
    }
    if (!(total > 0.0)) return false;
    std::vector<std::int64_t> index(V, -1);
    for (std::size_t i = 0; i < L; ++i) {
        split.loopFractions[i] /= total;
        const double a = 2.0 * kPi * split.loopFractions[i];
        split.plane[cut.loop[i]] = {std::cos(a), std::sin(a)};
    }
    for (int s = 0; s < 2; ++s) {
        std::vector<std::uint32_t> interior;
        std::fill(index.begin(), index.end(), -1);
        for (std::size_t v = 0; v < V; ++v)
            if (side[v] == s) {
                index[v] = static_cast<std::int64_t>(interior.size());
                interior.push_back(static_cast<std::uint32_t>(v));
            }
        if (!tutte(topo, interior, index, split.plane, split.solverIterations)) return false;
    }
    return true;
}

// Embeds both disks of a cut and lifts them to the sphere at loop latitude phi.
// The planar embeddings are solved when `solve` (else split.plane from an earlier call with
// the same cut is lifted again at another latitude).
bool embed(const Mesh& m, const MeshTopology& topo, const Cut& cut, double phi, SphereSplit& split,
           std::vector<glm::dvec3>& u, bool solve) {
    const std::size_t V = m.positions.size();
    std::vector<std::uint8_t> side(V, 2);  // 0 front interior, 1 back interior, 2 loop
    {
        std::vector<std::uint8_t> isLoop(V, 0);
        for (auto v : cut.loop) isLoop[v] = 1;
        for (std::size_t f = 0; f < m.triangles.size(); ++f)
            for (auto v : m.triangles[f])
                if (!isLoop[v]) side[v] = cut.back[f];
    }
    if (solve && !solvePlanes(m, topo, cut, side, split)) return false;
    // Lift: front gnomonic (u ~ (p, tan phi)), back inversion + inverse stereographic with
    // the unit circle at latitude phi on both: k^2 = (1 - sin phi) / (1 + sin phi).
    const double h = std::tan(phi);
    const double k = std::sqrt((1.0 - std::sin(phi)) / (1.0 + std::sin(phi)));
    u.resize(V);
    for (std::size_t v = 0; v < V; ++v) {
        const glm::dvec2 p = split.plane[v];
        if (side[v] == 1) {
            const double r2 = glm::dot(p, p), d = r2 + k * k;
            u[v] = glm::dvec3(2.0 * k * p.x / d, 2.0 * k * p.y / d, (r2 - k * k) / d);
        } else {
            u[v] = glm::normalize(glm::dvec3(p.x, p.y, h));
        }
        u[v] = glm::normalize(u[v]);
    }
    split.latitude = phi;
    return true;
}

struct SplitResult {
    SphereSplit split;
    std::vector<glm::dvec3> u;
    std::size_t bad = 0;
    double area = 0.0;
    int attempts = 0;
    bool ok = false;
};

SplitResult trySplits(const Mesh& m) {
    const MeshTopology topo(m);
    const std::size_t F = m.triangles.size();
    SplitResult res;
    // Seeds: the face farthest from the area centroid (an end of an elongated shape, so the
    // cut runs around its middle), then the face farthest from that one, then face 0.
    const glm::dvec3 c = s3d::surfaceCentroid(m);
    auto farthest = [&](const glm::dvec3& from) {
        std::size_t best = 0;
        double d = -1.0;
        for (std::size_t f = 0; f < F; ++f) {
            const double e = glm::length(centroid(m, f) - from);
            if (e > d) { d = e; best = f; }
        }
        return best;
    };
    const std::size_t s0 = farthest(c), s1 = farthest(centroid(m, s0));
    // Principal axes of the surface (area-weighted triangle centroids), least variance first:
    // a plane sweep along the thinnest direction cuts long parts lengthwise, so neither disk
    // has a long tube to crowd into a point (Tutte embeddings shrink a tube's far end
    // exponentially in its length over its girth).
    double cov[3][3] = {};
    double wsum = 0.0;
    for (std::size_t f = 0; f < F; ++f) {
        const auto& t = m.triangles[f];
        const double w = glm::length(glm::cross(m.positions[t[1]] - m.positions[t[0]], m.positions[t[2]] - m.positions[t[0]])) + 1e-300;
        const glm::dvec3 d = centroid(m, f) - c;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) cov[i][j] += w * d[i] * d[j];
        wsum += w;
    }
    for (auto& row : cov)
        for (double& v : row) v /= wsum;
    const auto eig = s3d::symmetricEigen(cov);
    const glm::dvec3 axes[3] = {eig[2].second, eig[1].second, eig[0].second};
    struct Plan { int rule; std::size_t seed; const glm::dvec3* axis; double fraction; };
    std::vector<Plan> plans;
    auto lowest = [&](const glm::dvec3& a) {
        std::size_t best = 0;
        for (std::size_t f = 1; f < F; ++f)
            if (glm::dot(a, centroid(m, f)) < glm::dot(a, centroid(m, best))) best = f;
        return best;
    };
    for (const auto& a : axes) plans.push_back({2, lowest(a), &a, 0.5});
    for (double frac : {0.5, 0.35, 0.65})
        for (int rule = 0; rule < 2; ++rule)
            for (std::size_t seed : {s0, s1, std::size_t(0), F / 2}) plans.push_back({rule, seed, nullptr, frac});
    const double latitudes[] = {20.0, 8.0, 40.0};
    int attempt = 0;
    for (const Plan& plan : plans) {
            {
                const std::size_t target =
                    std::max<std::size_t>(1, static_cast<std::size_t>(plan.fraction * static_cast<double>(F)));
                std::vector<std::uint8_t> in = growDisk(m, topo, plan.seed, target, plan.rule == 1, plan.axis);
                std::vector<std::uint8_t> back(F);
                for (std::size_t f = 0; f < F; ++f) back[f] = in[f] ? 0 : 1;
                const Cut cut = makeCut(m, topo, std::move(back));
                if (!cut.ok) { ++attempt; continue; }
                SphereSplit split;
                bool solved = false;
                for (double lat : latitudes) {
                    std::vector<glm::dvec3> u;
                    const bool fresh = !solved;
                    solved = true;
                    if (!embed(m, topo, cut, lat * kPi / 180.0, split, u, fresh)) {
                        ++attempt;
                        break;  // the solver failed: no other latitude can help
                    }
                    {
                        double area = 0.0;
                        const std::size_t bad = s3d::sphereFlips(m, u, area);
                        split.attempt = attempt;
                        if (bad == 0 && std::fabs(area - 4.0 * kPi) < 1e-6) {
                            split.latitude = lat * kPi / 180.0;
                            res.split = std::move(split);
                            res.u = std::move(u);
                            res.bad = 0;
                            res.area = area;
                            res.attempts = attempt + 1;
                            res.ok = true;
                            return res;
                        }
                        if (res.attempts == 0 || bad < res.bad) { res.bad = bad; res.area = area; }
                        res.attempts = attempt + 1;
                    }
                    ++attempt;
                }
            }
    }
    res.attempts = attempt;
    return res;
}

}  // namespace

SphereMap s3d::splitSphereMap(const Mesh& mesh, const char* fn, const char* arg, SphereSplit* info) {
    SplitResult r = trySplits(mesh);
    if (!r.ok)
        fail(fn, ": ", arg, " has no fold-over-free front/back split sphere map (", r.attempts,
             " attempts; the best left ", r.bad, " flipped triangles)");
    SphereMap m;
    m.center = s3d::surfaceCentroid(mesh);
    m.method = "front/back split";
    m.mapping = SphereMapping::Split;
    m.positions = std::move(r.u);
    if (info) *info = std::move(r.split);
    return m;
}

}  // namespace inbetween
