// SPDX-License-Identifier: MIT
// Sphere mapping with merged topology (Figs. 120-124; Kent, Carlson and Parent 1992).
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "check.hpp"
#include "constants.hpp"
#include "inbetween/shape3d.hpp"
#include "shape3d_internal.hpp"

namespace inbetween {

using detail::fail;

namespace {

constexpr double kFourPi = 4.0 * detail::kPi;

// Genus-0 meshes that are not star-shaped: start from the central projection about the
// area centroid and relax on the sphere (Gauss-Seidel sweeps moving each vertex to the
// normalized mean of its neighbours, then re-centring the whole map so it cannot collapse
// to a point, in the manner of spherical Tutte embeddings, Gotsman et al. 2003) until no
// triangle is flipped and the triangles cover the sphere once. Not guaranteed to untangle
// every mesh: a bounded number of sweeps, then it throws saying so.
// `budget` bounds the work (sweeps x (V + 2E)); the result's positions are empty on failure
// (`bad` then says how many triangles stayed flipped, `sweeps` how many sweeps ran).
SphereMap relaxedMap(const Mesh& mesh, double budget, std::size_t& bad, int& sweeps) {
    const MeshTopology topo(mesh);
    const glm::dvec3 c = s3d::surfaceCentroid(mesh);
    std::vector<glm::dvec3> u(mesh.positions.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        const glm::dvec3 d = mesh.positions[i] - c;
        const double len = glm::length(d);
        u[i] = len > 0 ? d / len : glm::dvec3(0, 0, 1);
    }
    const std::size_t work = mesh.positions.size() + 2 * topo.edgeCount();
    const int maxSweeps = static_cast<int>(std::clamp(budget / static_cast<double>(std::max<std::size_t>(work, 1)), 50.0, 20000.0));
    sweeps = maxSweeps;
    double area = 0.0;
    bad = s3d::sphereFlips(mesh, u, area);
    int sweep = 0;
    for (; sweep < maxSweeps && !(bad == 0 && std::fabs(area - kFourPi) < 1e-6); ++sweep) {
        for (std::size_t i = 0; i < u.size(); ++i) {
            const auto& nb = topo.vertexNeighbours(i);
            if (nb.empty()) continue;
            glm::dvec3 sum(0.0);
            for (auto j : nb) sum += u[j];
            const double len = glm::length(sum);
            if (len > 1e-300) u[i] = sum / len;
        }
        glm::dvec3 mean(0.0);
        for (const auto& p : u) mean += p;
        mean /= static_cast<double>(u.size());
        for (auto& p : u) {
            const glm::dvec3 q = p - mean;
            const double len = glm::length(q);
            if (len > 1e-300) p = q / len;
        }
        if (sweep % 4 == 3) bad = s3d::sphereFlips(mesh, u, area);
    }
    bad = s3d::sphereFlips(mesh, u, area);
    SphereMap m;
    m.center = c;
    m.method = "spherical relaxation";
    m.mapping = SphereMapping::Relaxation;
    if (bad == 0 && std::fabs(area - kFourPi) < 1e-6) m.positions = std::move(u);
    else if (bad == 0) bad = 1;  // covers the sphere more than once: count it as a failure
    return m;
}

// Work budgets of the relaxation (sweeps x (V + 2E)): forced, it gets the full 2e8; in the
// automatic chain 1e7 (the vase untangles in a few hundred sweeps; a tangle that survives
// that is handed to the split, which costs a few conjugate-gradient solves).
constexpr double kRelaxBudget = 2e8, kAutoRelaxBudget = 1e7;

void requireSphereMappable(const Mesh& mesh, const char* fn, const char* arg) {
    s3d::requireGenus0(mesh, fn, arg);
    const double diag = s3d::diagonal(mesh);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
        if (!(triangleArea(mesh, i) > 1e-14 * diag * diag))
            fail(fn, ": ", arg, " triangles[", i, "] has zero area (the sphere map needs every triangle to have an area)");
}

SphereMap mapToSphere(const Mesh& mesh, const char* fn, const char* arg, SphereMapping mapping) {
    requireSphereMappable(mesh, fn, arg);
    if (mapping == SphereMapping::Split) return s3d::splitSphereMap(mesh, fn, arg);
    const KernelResult k = mapping == SphereMapping::Relaxation ? KernelResult{} : starKernelChecked(mesh, fn);
    if (!k.starShaped) {
        if (mapping == SphereMapping::Central)
            fail(fn, ": ", arg, " is not star-shaped (the best point is ", -k.clearance,
                 " outside a face plane): central projection needs a star-shaped mesh");
        std::size_t bad = 0;
        int sweeps = 0;
        SphereMap r = relaxedMap(mesh, mapping == SphereMapping::Auto ? kAutoRelaxBudget : kRelaxBudget, bad, sweeps);
        if (!r.positions.empty()) return r;
        if (mapping == SphereMapping::Relaxation)
            fail(fn, ": ", arg, ": ", sweeps, " sweeps of spherical relaxation left ", bad,
                 " flipped triangles: no fold-over-free sphere map found (try mapping 'split')");
        return s3d::splitSphereMap(mesh, fn, arg);
    }
    SphereMap m;
    m.center = k.point;
    m.method = "central projection";
    m.mapping = SphereMapping::Central;
    m.positions.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3 d = mesh.positions[i] - k.point;
        const double len = glm::length(d);
        m.positions[i] = len > 0 ? d / len : glm::dvec3(0, 0, 1);
    }
    // A kernel point sees every face from inside, so no mapped triangle flips; checked anyway.
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        if (!(glm::dot(m.positions[t[0]], glm::cross(m.positions[t[1]], m.positions[t[2]])) > 0.0)) {
            if (mapping == SphereMapping::Auto) return s3d::splitSphereMap(mesh, fn, arg);  // round-off: the split instead
            fail(fn, ": ", arg, " triangles[", i, "] folds over on the sphere (too thin to map)");
        }
    }
    return m;
}

SphereMapping checkedMapping(SphereMapping m, const char* fn) {
    if (m != SphereMapping::Auto && m != SphereMapping::Central && m != SphereMapping::Relaxation &&
        m != SphereMapping::Split)
        fail(fn, ": options.mapping must be Auto, Central, Relaxation or Split (got ", static_cast<int>(m), ")");
    return m;
}

}  // namespace

SphereMap sphereMap(const Mesh& mesh, const SphereMapOptions& options) {
    return mapToSphere(mesh, "sphereMap", "mesh", checkedMapping(options.mapping, "sphereMap"));
}

SphereSplit sphereSplit(const Mesh& mesh) {
    requireSphereMappable(mesh, "sphereSplit", "mesh");
    SphereSplit split;
    s3d::splitSphereMap(mesh, "sphereSplit", "mesh", &split);
    return split;
}

namespace {

using Edge = std::array<std::uint32_t, 2>;

std::vector<Edge> edgesOf(const std::vector<Triangle>& tris) {
    std::vector<Edge> e;
    e.reserve(tris.size() * 3);
    for (const auto& t : tris)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = t[k], b = t[(k + 1) % 3];
            if (a < b) e.push_back({a, b});  // a closed oriented mesh uses each edge once each way
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    return e;
}

// A uniform grid of cubes over [-1, 1]^3 holding elements by their bounding boxes.
class Grid {
public:
    explicit Grid(double cell) : cell_(cell), n_(std::max(1, static_cast<int>(std::ceil(2.0 / cell)))) {}
    void insert(std::uint32_t id, glm::dvec3 lo, glm::dvec3 hi) {
        const auto a = index(lo), b = index(hi);
        for (int x = a[0]; x <= b[0]; ++x)
            for (int y = a[1]; y <= b[1]; ++y)
                for (int z = a[2]; z <= b[2]; ++z) entries_.push_back({key(x, y, z), id});
    }
    void finish() { std::sort(entries_.begin(), entries_.end()); }
    template <class F>
    void query(glm::dvec3 lo, glm::dvec3 hi, F&& f) const {
        const auto a = index(lo), b = index(hi);
        for (int x = a[0]; x <= b[0]; ++x)
            for (int y = a[1]; y <= b[1]; ++y)
                for (int z = a[2]; z <= b[2]; ++z) {
                    const std::uint64_t k = key(x, y, z);
                    auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(k, std::uint32_t(0)));
                    for (; it != entries_.end() && it->first == k; ++it) f(it->second);
                }
    }

private:
    std::array<int, 3> index(const glm::dvec3& p) const {
        std::array<int, 3> i;
        for (int k = 0; k < 3; ++k) i[k] = std::clamp(static_cast<int>(std::floor((p[k] + 1.0) / cell_)), 0, n_ - 1);
        return i;
    }
    std::uint64_t key(int x, int y, int z) const {
        return (static_cast<std::uint64_t>(x) * n_ + y) * n_ + static_cast<std::uint64_t>(z);
    }
    double cell_;
    int n_;
    std::vector<std::pair<std::uint64_t, std::uint32_t>> entries_;
};

double det(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) { return glm::dot(a, glm::cross(b, c)); }

// Box of a great arc: its chord's box grown by the sagitta.
void arcBox(const glm::dvec3& p, const glm::dvec3& q, glm::dvec3& lo, glm::dvec3& hi) {
    const double half = 0.5 * glm::length(p - q);
    const double sag = 1.0 - std::sqrt(std::max(0.0, 1.0 - half * half)) + 1e-9;
    lo = glm::min(p, q) - sag;
    hi = glm::max(p, q) + sag;
}

// Box of a spherical triangle: its flat triangle's box grown by 1 - (plane distance).
void triBox(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, glm::dvec3& lo, glm::dvec3& hi) {
    const glm::dvec3 n = glm::cross(b - a, c - a);
    const double len = glm::length(n);
    const double d = len > 0 ? std::fabs(glm::dot(a, n / len)) : 0.0;
    const double grow = 1.0 - d + 1e-9;
    lo = glm::min(a, glm::min(b, c)) - grow;
    hi = glm::max(a, glm::max(b, c)) + grow;
}

struct Located {
    std::uint32_t tri = 0;
    double margin = -INFINITY;  // smallest angular distance to the triangle's edge circles
};

struct Embedded {
    const std::vector<glm::dvec3>& u;        // sphere points
    const std::vector<glm::dvec3>& p;        // mesh positions
    const std::vector<Triangle>& tris;
    std::vector<Edge> edges;
    Grid triGrid, edgeGrid;
    Embedded(const std::vector<glm::dvec3>& u_, const std::vector<glm::dvec3>& p_, const std::vector<Triangle>& t_,
             double cell)
        : u(u_), p(p_), tris(t_), edges(edgesOf(t_)), triGrid(cell), edgeGrid(cell) {
        glm::dvec3 lo, hi;
        for (std::size_t i = 0; i < tris.size(); ++i) {
            triBox(u[tris[i][0]], u[tris[i][1]], u[tris[i][2]], lo, hi);
            triGrid.insert(static_cast<std::uint32_t>(i), lo, hi);
        }
        for (std::size_t i = 0; i < edges.size(); ++i) {
            arcBox(u[edges[i][0]], u[edges[i][1]], lo, hi);
            edgeGrid.insert(static_cast<std::uint32_t>(i), lo, hi);
        }
        triGrid.finish();
        edgeGrid.finish();
    }
    // Fig. 120: the triangle holding sphere point x (the one it is deepest inside).
    Located locate(const glm::dvec3& x) const {
        Located best;
        triGrid.query(x, x, [&](std::uint32_t t) {
            double m = INFINITY;
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 n = glm::cross(u[tris[t][k]], u[tris[t][(k + 1) % 3]]);
                m = std::min(m, glm::dot(x, n) / glm::length(n));
            }
            if (m > best.margin) best = {t, m};
        });
        return best;
    }
    // The position on the mesh of sphere point x inside triangle t: gnomonic barycentrics
    // (x is proportional to sum w_k u_k), under which great arcs are the flat edges.
    glm::dvec3 position(std::uint32_t t, const glm::dvec3& x) const {
        const auto& tr = tris[t];
        double w[3], sum = 0.0;
        for (int k = 0; k < 3; ++k) {
            w[k] = std::max(0.0, det(x, u[tr[(k + 1) % 3]], u[tr[(k + 2) % 3]]));
            sum += w[k];
        }
        if (!(sum > 0)) return (p[tr[0]] + p[tr[1]] + p[tr[2]]) / 3.0;
        return (w[0] * p[tr[0]] + w[1] * p[tr[1]] + w[2] * p[tr[2]]) / sum;
    }
    // Fraction along edge e of a point x on its arc (gnomonic: along the flat edge).
    double edgeFraction(std::size_t e, const glm::dvec3& x) const {
        const glm::dvec3 &a = u[edges[e][0]], &b = u[edges[e][1]];
        const glm::dvec3 n = glm::cross(a, b);
        const double wa = std::max(0.0, glm::dot(glm::cross(x, b), n));
        const double wb = std::max(0.0, glm::dot(glm::cross(a, x), n));
        return wa + wb > 0 ? wb / (wa + wb) : 0.5;
    }
};

struct Overlay {
    Mesh merged;
    std::vector<glm::dvec3> posA, posB;
    std::size_t intersections = 0, steiner = 0;
    bool ok = false;
};

double meanChord(const std::vector<glm::dvec3>& u, const std::vector<Edge>& e) {
    double s = 0.0;
    for (const auto& x : e) s += glm::length(u[x[0]] - u[x[1]]);
    return e.empty() ? 1.0 : s / static_cast<double>(e.size());
}

constexpr double kLocateMargin = 1e-9;

// Fig. 120: every vertex located in the other mesh, well inside a triangle (else the
// configuration is degenerate: a vertex on an edge or on a vertex of the other). False when
// degenerate. x gets A's sphere points then B's; out.posA / posB their positions on each mesh.
bool locateVertices(const Embedded& A, const Embedded& B, std::vector<glm::dvec3>& x, Overlay& out) {
    for (std::size_t i = 0; i < A.u.size(); ++i) {
        const Located l = B.locate(A.u[i]);
        if (!(l.margin > kLocateMargin)) return false;
        x.push_back(A.u[i]);
        out.posA.push_back(A.p[i]);
        out.posB.push_back(B.position(l.tri, A.u[i]));
    }
    for (std::size_t i = 0; i < B.u.size(); ++i) {
        const Located l = A.locate(B.u[i]);
        if (!(l.margin > kLocateMargin)) return false;
        x.push_back(B.u[i]);
        out.posA.push_back(A.position(l.tri, B.u[i]));
        out.posB.push_back(B.p[i]);
    }
    return true;
}

// Per edge, its crossings with the other mesh's edges: (fraction along the edge, merged vertex).
using Crossings = std::vector<std::vector<std::pair<double, std::uint32_t>>>;

// Fig. 121: each pair of crossing arcs adds a merged vertex, listed on both edges.
void intersectEdges(const Embedded& A, const Embedded& B, std::vector<glm::dvec3>& x, Overlay& out,
                    Crossings& listA, Crossings& listB) {
    listA.assign(A.edges.size(), {});
    listB.assign(B.edges.size(), {});
    std::vector<std::uint32_t> stamp(B.edges.size(), 0);
    for (std::size_t e = 0; e < A.edges.size(); ++e) {
        const glm::dvec3 &a0 = A.u[A.edges[e][0]], &a1 = A.u[A.edges[e][1]];
        const glm::dvec3 na = glm::cross(a0, a1);
        glm::dvec3 lo, hi;
        arcBox(a0, a1, lo, hi);
        const auto mark = static_cast<std::uint32_t>(e + 1);
        B.edgeGrid.query(lo, hi, [&](std::uint32_t f) {
            if (stamp[f] == mark) return;
            stamp[f] = mark;
            const glm::dvec3 &b0 = B.u[B.edges[f][0]], &b1 = B.u[B.edges[f][1]];
            const double s0 = glm::dot(na, b0), s1 = glm::dot(na, b1);
            if (!((s0 > 0 && s1 < 0) || (s0 < 0 && s1 > 0))) return;
            const glm::dvec3 nb = glm::cross(b0, b1);
            const double r0 = glm::dot(nb, a0), r1 = glm::dot(nb, a1);
            if (!((r0 > 0 && r1 < 0) || (r0 < 0 && r1 > 0))) return;
            glm::dvec3 p = glm::cross(na, nb);
            const double len = glm::length(p);
            if (!(len > 0)) return;
            p /= len;
            if (glm::dot(p, a0 + a1) < 0) p = -p;
            if (!(glm::dot(p, b0 + b1) > 0)) return;  // the circles cross on the far side
            const auto id = static_cast<std::uint32_t>(x.size());
            x.push_back(p);
            const double fa = A.edgeFraction(e, p), fb = B.edgeFraction(f, p);
            out.posA.push_back(A.p[A.edges[e][0]] + fa * (A.p[A.edges[e][1]] - A.p[A.edges[e][0]]));
            out.posB.push_back(B.p[B.edges[f][0]] + fb * (B.p[B.edges[f][1]] - B.p[B.edges[f][0]]));
            listA[e].push_back({fa, id});
            listB[f].push_back({fb, id + 0u});
        });
    }
}

// The merged edge graph: every edge cut at its sorted crossings; each vertex's neighbours
// (adj[start[v] .. start[v + 1]]) counter-clockwise about its outward normal.
struct EdgeGraph {
    std::vector<std::array<std::uint32_t, 2>> edges;
    std::vector<std::uint32_t> start, adj;

    // The slot of w among v's neighbours, -1 if w is none.
    std::int64_t slotOf(std::uint32_t v, std::uint32_t w) const {
        for (std::uint32_t s = start[v]; s < start[v + 1]; ++s)
            if (adj[s] == w) return s;
        return -1;
    }
};

// False when two edges join the same vertices (degenerate).
bool buildEdgeGraph(const Embedded& A, const Embedded& B, const std::vector<glm::dvec3>& x, Crossings& listA,
                    Crossings& listB, EdgeGraph& g) {
    const std::size_t nA = A.u.size(), V = x.size();
    auto chain = [&](std::uint32_t from, std::uint32_t to, std::vector<std::pair<double, std::uint32_t>>& list) {
        std::sort(list.begin(), list.end());
        std::uint32_t prev = from;
        for (const auto& [f, id] : list) {
            g.edges.push_back({prev, id});
            prev = id;
        }
        g.edges.push_back({prev, to});
    };
    for (std::size_t e = 0; e < A.edges.size(); ++e) chain(A.edges[e][0], A.edges[e][1], listA[e]);
    for (std::size_t f = 0; f < B.edges.size(); ++f)
        chain(static_cast<std::uint32_t>(nA + B.edges[f][0]), static_cast<std::uint32_t>(nA + B.edges[f][1]), listB[f]);
    g.start.assign(V + 1, 0);
    for (const auto& e : g.edges) { ++g.start[e[0] + 1]; ++g.start[e[1] + 1]; }
    for (std::size_t v = 0; v < V; ++v) g.start[v + 1] += g.start[v];
    g.adj.assign(g.start[V], 0);
    {
        std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
        for (const auto& e : g.edges) { g.adj[fill[e[0]]++] = e[1]; g.adj[fill[e[1]]++] = e[0]; }
    }
    for (std::size_t v = 0; v < V; ++v) {
        const glm::dvec3& n = x[v];
        const glm::dvec3 ref = std::fabs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
        const glm::dvec3 e1 = glm::normalize(ref - glm::dot(ref, n) * n), e2 = glm::cross(n, e1);
        std::sort(g.adj.begin() + g.start[v], g.adj.begin() + g.start[v + 1], [&](std::uint32_t a, std::uint32_t b) {
            return std::atan2(glm::dot(x[a], e2), glm::dot(x[a], e1)) < std::atan2(glm::dot(x[b], e2), glm::dot(x[b], e1));
        });
        for (std::uint32_t s = g.start[v] + 1; s < g.start[v + 1]; ++s)
            if (g.adj[s] == g.adj[s - 1]) return false;
    }
    return true;
}

// Fig. 122: the polygon poly (a face of the merged graph) as triangles, a fan from a corner
// that gives no degenerate triangle, else from an added centre point. False when degenerate.
bool triangulateFace(const std::vector<std::uint32_t>& poly, std::vector<glm::dvec3>& x, Overlay& out) {
    auto goodTri = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        const double l = glm::length(b - a) * glm::length(c - a);
        return l > 0 && det(a, b, c) > 1e-12 * l;
    };
    auto& tris = out.merged.triangles;
    const std::size_t k = poly.size();
    for (std::size_t apex = 0; apex < k; ++apex) {
        bool fine = true;
        for (std::size_t i = 1; i + 1 < k && fine; ++i)
            fine = goodTri(x[poly[apex]], x[poly[(apex + i) % k]], x[poly[(apex + i + 1) % k]]);
        if (!fine) continue;
        for (std::size_t i = 1; i + 1 < k; ++i) tris.push_back({poly[apex], poly[(apex + i) % k], poly[(apex + i + 1) % k]});
        return true;
    }
    glm::dvec3 c(0.0), ca(0.0), cb(0.0);
    for (auto id : poly) { c += x[id]; ca += out.posA[id]; cb += out.posB[id]; }
    c = glm::normalize(c);
    for (std::size_t i = 0; i < k; ++i)
        if (!goodTri(c, x[poly[i]], x[poly[(i + 1) % k]])) return false;
    const auto id = static_cast<std::uint32_t>(x.size());
    // The face lies in one flat triangle of each mesh: the mean stays on it.
    x.push_back(c);
    out.posA.push_back(ca / static_cast<double>(k));
    out.posB.push_back(cb / static_cast<double>(k));
    for (std::size_t i = 0; i < k; ++i) tris.push_back({id, poly[i], poly[(i + 1) % k]});
    ++out.steiner;
    return true;
}

// Faces: the face left of u -> v continues along v -> (u's predecessor about v); each is
// triangulated. The number of faces, or -1 when degenerate.
long long triangulateFaces(const EdgeGraph& g, std::size_t V, std::vector<glm::dvec3>& x, Overlay& out) {
    std::vector<char> used(g.adj.size(), 0);
    long long faces = 0;
    std::vector<std::uint32_t> poly;
    out.merged.triangles.reserve(2 * g.edges.size());
    for (std::size_t v0 = 0; v0 < V; ++v0)
        for (std::uint32_t s0 = g.start[v0]; s0 < g.start[v0 + 1]; ++s0) {
            if (used[s0]) continue;
            poly.clear();
            std::uint32_t u = static_cast<std::uint32_t>(v0), s = s0;
            for (std::size_t step = 0;; ++step) {
                if (step > g.adj.size() || used[s]) return -1;
                used[s] = 1;
                poly.push_back(u);
                const std::uint32_t v = g.adj[s];
                const std::int64_t back = g.slotOf(v, u);
                if (back < 0) return -1;
                const std::uint32_t deg = g.start[v + 1] - g.start[v];
                const std::uint32_t ns = g.start[v] + (static_cast<std::uint32_t>(back - g.start[v]) + deg - 1) % deg;
                u = v;
                s = ns;
                if (s == s0) break;
            }
            ++faces;
            if (poly.size() < 3 || !triangulateFace(poly, x, out)) return -1;
        }
    return faces;
}

// The overlay of two sphere-embedded meshes (Figs. 120-122); ok false when degenerate.
Overlay overlay(const Embedded& A, const Embedded& B) {
    Overlay out;
    std::vector<glm::dvec3> x;  // sphere points of the merged vertices
    x.reserve(A.u.size() + B.u.size());
    if (!locateVertices(A, B, x, out)) return out;
    Crossings listA, listB;
    intersectEdges(A, B, x, out, listA, listB);
    out.intersections = x.size() - A.u.size() - B.u.size();
    const std::size_t V = x.size();
    EdgeGraph g;
    if (!buildEdgeGraph(A, B, x, listA, listB, g)) return out;
    const long long faces = triangulateFaces(g, V, x, out);
    if (faces < 0) return out;
    const long long euler = static_cast<long long>(V) - static_cast<long long>(g.edges.size()) + faces;
    if (euler != 2) return out;
    out.merged.positions = std::move(x);
    out.ok = true;
    return out;
}

// The mesh without vertices no triangle uses (they would be isolated in the overlay).
Mesh compacted(const Mesh& m) {
    std::vector<std::int64_t> id(m.positions.size(), -1);
    Mesh out;
    for (const auto& t : m.triangles)
        for (auto v : t)
            if (id[v] < 0) {
                id[v] = static_cast<std::int64_t>(out.positions.size());
                out.positions.push_back(m.positions[v]);
            }
    if (out.positions.size() == m.positions.size()) return m;
    for (const auto& t : m.triangles)
        out.triangles.push_back({static_cast<std::uint32_t>(id[t[0]]), static_cast<std::uint32_t>(id[t[1]]),
                                 static_cast<std::uint32_t>(id[t[2]])});
    return out;
}

glm::dvec3 rotate(const glm::dvec3& v, const glm::dvec3& axis, double angle) {
    const double c = std::cos(angle), s = std::sin(angle);
    return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

}  // namespace

SphereMapInterpolator::SphereMapInterpolator(const Mesh& meshA, const Mesh& meshB, const SphereMapOptions& options) {
    const char* fn = "sphereMapInterpolator";
    const SphereMapping mapping = checkedMapping(options.mapping, fn);
    checkMesh(meshA, "sphereMapInterpolator: meshA");
    checkMesh(meshB, "sphereMapInterpolator: meshB");
    const Mesh a = compacted(meshA), b = compacted(meshB);
    mapA_ = mapToSphere(a, fn, "meshA", mapping);
    mapB_ = mapToSphere(b, fn, "meshB", mapping);
    const auto eA = edgesOf(a.triangles), eB = edgesOf(b.triangles);
    const double cell = std::clamp(std::max(meanChord(mapA_.positions, eA), meanChord(mapB_.positions, eB)), 2.0 / 1024, 1.0);
    // Coinciding vertices or a vertex on an edge of the other mesh (say two spheres with the
    // same poles) make the overlay degenerate. Any fold-over-free map will do, so B's map is
    // turned by a small rotation (the same sequence every time) until the overlay is clean.
    const glm::dvec3 axis = glm::normalize(glm::dvec3(0.5377, 0.6711, 0.5101));
    for (int attempt = 0; attempt < 8; ++attempt) {
        std::vector<glm::dvec3> ub = mapB_.positions;
        if (attempt > 0)
            for (auto& p : ub) p = glm::normalize(rotate(p, axis, 0.0123456789 * attempt));
        const Embedded A(mapA_.positions, a.positions, a.triangles, cell);
        const Embedded B(ub, b.positions, b.triangles, cell);
        Overlay o = overlay(A, B);
        if (!o.ok) continue;
        merged_ = std::move(o.merged);
        posA_ = std::move(o.posA);
        posB_ = std::move(o.posB);
        intersections_ = o.intersections;
        steiner_ = o.steiner;
        perturbation_ = attempt;
        if (attempt > 0) mapB_.positions = std::move(ub);
        return;
    }
    fail(fn, ": could not build a non-degenerate overlay of the two sphere maps (8 attempts)");
}

Mesh SphereMapInterpolator::at(double t) const {
    t = s3d::checkT(t, "SphereMapInterpolator.at");
    Mesh m;
    m.positions.resize(posA_.size());
    for (std::size_t i = 0; i < posA_.size(); ++i) m.positions[i] = (1.0 - t) * posA_[i] + t * posB_[i];  // exact at t = 0 and 1
    m.triangles = merged_.triangles;
    return m;
}

}  // namespace inbetween
