// SPDX-License-Identifier: MIT
// Shared pieces of the shape3d sources (see shape3d_internal.hpp).
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "check.hpp"
#include "shape3d_internal.hpp"

namespace inbetween {
namespace s3d {

using detail::fail;

double diagonal(const Mesh& mesh) {
    const auto b = bounds(mesh);
    return glm::length(b[1] - b[0]);
}

double signedVolume(const Mesh& mesh) {
    double v = 0.0;
    for (const auto& t : mesh.triangles)
        v += glm::dot(mesh.positions[t[0]], glm::cross(mesh.positions[t[1]], mesh.positions[t[2]]));
    return v / 6.0;
}

glm::dvec3 surfaceCentroid(const Mesh& mesh) {
    glm::dvec3 sum(0.0);
    double area = 0.0;
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        const double w = glm::length(glm::cross(b - a, c - a));
        sum += w * (a + b + c) / 3.0;
        area += w;
    }
    if (!(area > 0.0)) {
        glm::dvec3 m(0.0);
        for (const auto& p : mesh.positions) m += p;
        return m / static_cast<double>(mesh.positions.size());
    }
    return sum / area;
}

void requireClosed(const Mesh& mesh, const char* fn, const char* arg) {
    const std::string where = std::string(fn) + ": " + arg;
    checkMesh(mesh, where.c_str());
    const MeshTopology topo(mesh);
    if (topo.nonManifoldEdgeCount() > 0)
        fail(fn, ": ", arg, " must be a manifold mesh (", topo.nonManifoldEdgeCount(),
             " edges have more than two triangles)");
    if (topo.boundaryEdgeCount() > 0)
        fail(fn, ": ", arg, " must be a closed mesh (", topo.boundaryEdgeCount(), " boundary edges)");
    if (!topo.isManifold())
        fail(fn, ": ", arg, " must be a consistently oriented manifold mesh (an edge is used twice in the "
             "same direction, or a vertex's triangles do not form one fan)");
    const double d = diagonal(mesh);
    if (!(d > 0.0)) fail(fn, ": ", arg, " must have a non-zero extent (all positions coincide)");
    const double v = signedVolume(mesh);
    if (!(v > 1e-12 * d * d * d))
        fail(fn, ": ", arg, " must enclose a positive volume with triangles counter-clockwise from outside (got volume ",
             v, ")");
}

void requireGenus0(const Mesh& mesh, const char* fn, const char* arg) {
    requireClosed(mesh, fn, arg);
    const MeshTopology topo(mesh);
    if (topo.componentCount() != 1)
        fail(fn, ": ", arg, " must be one connected piece (got ", topo.componentCount(), " components)");
    const int chi = topo.eulerCharacteristic();
    if (chi != 2)
        fail(fn, ": ", arg, " must be genus 0 (Euler characteristic V - E + F = 2; got ", chi, ", genus ",
             (2 - chi) / 2, ")");
}

// ---- BVH -----------------------------------------------------------------------------------

RayBvh::RayBvh(const Mesh& mesh) {
    const std::size_t n = mesh.triangles.size();
    std::vector<std::uint32_t> order(n);
    std::vector<glm::dvec3> centre(n);
    for (std::size_t i = 0; i < n; ++i) {
        order[i] = static_cast<std::uint32_t>(i);
        const auto& t = mesh.triangles[i];
        centre[i] = (mesh.positions[t[0]] + mesh.positions[t[1]] + mesh.positions[t[2]]) / 3.0;
    }
    nodes_.reserve(n / 2 + 2);  // about 2 n / 4 nodes for leaves of up to 4
    struct Job { std::uint32_t node, first, count; };
    std::vector<Job> stack;
    nodes_.push_back(Node{});
    stack.push_back({0, 0, static_cast<std::uint32_t>(n)});
    while (!stack.empty()) {
        const Job job = stack.back();
        stack.pop_back();
        glm::dvec3 lo(INFINITY), hi(-INFINITY), clo(INFINITY), chi(-INFINITY);
        for (std::uint32_t i = job.first; i < job.first + job.count; ++i) {
            const auto& t = mesh.triangles[order[i]];
            for (int k = 0; k < 3; ++k) {
                lo = glm::min(lo, mesh.positions[t[k]]);
                hi = glm::max(hi, mesh.positions[t[k]]);
            }
            clo = glm::min(clo, centre[order[i]]);
            chi = glm::max(chi, centre[order[i]]);
        }
        nodes_[job.node].lo = lo;
        nodes_[job.node].hi = hi;
        if (job.count <= 4) {
            nodes_[job.node].first = job.first;
            nodes_[job.node].count = job.count;
            continue;
        }
        const glm::dvec3 ext = chi - clo;
        const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
        const std::uint32_t half = job.count / 2;
        std::nth_element(order.begin() + job.first, order.begin() + job.first + half,
                         order.begin() + job.first + job.count,
                         [&](std::uint32_t a, std::uint32_t b) { return centre[a][axis] < centre[b][axis]; });
        const auto left = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(Node{});
        nodes_.push_back(Node{});
        nodes_[job.node].left = left;
        nodes_[job.node].right = left + 1;
        nodes_[job.node].count = 0;
        stack.push_back({left, job.first, half});
        stack.push_back({left + 1, job.first + half, job.count - half});
    }
    tris_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& t = mesh.triangles[order[i]];
        tris_[i] = {mesh.positions[t[0]], mesh.positions[t[1]], mesh.positions[t[2]]};
    }
}

double RayBvh::farthest(const glm::dvec3& o, const glm::dvec3& d, double tMin) const {
    const glm::dvec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
    double best = -1.0;
    std::uint32_t stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = nodes_[stack[--top]];
        // Slab test; an axis the ray runs parallel to only asks whether o is inside the slab
        // (no 0 * inf).
        double t0 = tMin, t1 = INFINITY;
        bool miss = false;
        for (int k = 0; k < 3 && !miss; ++k) {
            if (d[k] == 0.0) {
                miss = o[k] < node.lo[k] || o[k] > node.hi[k];
                continue;
            }
            double a = (node.lo[k] - o[k]) * inv[k], b = (node.hi[k] - o[k]) * inv[k];
            if (a > b) std::swap(a, b);
            if (a > t0) t0 = a;
            if (b < t1) t1 = b;
            if (t0 > t1 * (1.0 + 1e-12) + 1e-300) miss = true;
        }
        if (miss || t1 < best) continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const auto& tr = tris_[i];
                const glm::dvec3 e1 = tr[1] - tr[0], e2 = tr[2] - tr[0];
                const glm::dvec3 p = glm::cross(d, e2);
                const double det = glm::dot(e1, p);
                if (det == 0.0) continue;
                const double invDet = 1.0 / det;
                const glm::dvec3 s = o - tr[0];
                const double u = glm::dot(s, p) * invDet;
                if (u < -1e-9 || u > 1.0 + 1e-9) continue;
                const glm::dvec3 q = glm::cross(s, e1);
                const double v = glm::dot(d, q) * invDet;
                if (v < -1e-9 || u + v > 1.0 + 1e-9) continue;
                const double t = glm::dot(e2, q) * invDet;
                if (t > tMin && t > best) best = t;
            }
        } else if (top + 2 <= 128) {
            stack[top++] = node.left;
            stack[top++] = node.right;
        }
    }
    return best;
}

// ---- eigen ---------------------------------------------------------------------------------

std::array<std::pair<double, glm::dvec3>, 3> symmetricEigen(const double m[3][3]) {
    double a[3][3], v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = m[i][j];
    // Cyclic Jacobi: converges quadratically; 50 sweeps is far more than needed.
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = std::fabs(a[0][1]) + std::fabs(a[0][2]) + std::fabs(a[1][2]);
        const double scale = std::fabs(a[0][0]) + std::fabs(a[1][1]) + std::fabs(a[2][2]);
        if (off <= 1e-15 * scale || off == 0.0) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
                const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
                for (int k = 0; k < 3; ++k) {
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    std::array<std::pair<double, glm::dvec3>, 3> out;
    for (int k = 0; k < 3; ++k) out[k] = {a[k][k], glm::dvec3(v[0][k], v[1][k], v[2][k])};
    std::sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    return out;
}

// ---- icosphere -----------------------------------------------------------------------------

Mesh icosphere(int n) {
    const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> ico;
    for (double s1 : {-1.0, 1.0})
        for (double s2 : {-1.0, 1.0}) {
            ico.push_back({0.0, s1, s2 * phi});
            ico.push_back({s1, s2 * phi, 0.0});
            ico.push_back({s2 * phi, 0.0, s1});
        }
    // The 20 faces: the triples at mutual distance 2 (the edge length), made outward.
    std::vector<std::array<int, 3>> faces;
    for (int i = 0; i < 12; ++i)
        for (int j = i + 1; j < 12; ++j)
            for (int k = j + 1; k < 12; ++k) {
                auto edge = [&](int a, int b) { return std::fabs(glm::length(ico[a] - ico[b]) - 2.0) < 1e-9; };
                if (!(edge(i, j) && edge(j, k) && edge(i, k))) continue;
                const glm::dvec3 nrm = glm::cross(ico[j] - ico[i], ico[k] - ico[i]);
                if (glm::dot(nrm, ico[i]) > 0) faces.push_back({i, j, k});
                else faces.push_back({i, k, j});
            }
    Mesh mesh;
    // A point of face (A, B, C) with integer weights is keyed by its (corner, weight) pairs
    // sorted by corner, so a point shared by faces is made once, from the same sum.
    std::map<std::array<int, 6>, std::uint32_t> index;
    auto vertex = [&](const std::array<int, 3>& f, int i, int j) {
        std::array<std::pair<int, int>, 3> w = {{{f[0], n - i - j}, {f[1], i}, {f[2], j}}};
        std::sort(w.begin(), w.end());
        std::array<int, 6> key{};
        int m = 0;
        for (const auto& [c, wt] : w)
            if (wt > 0) { key[m++] = c; key[m++] = wt; }
        for (; m < 6; ++m) key[m] = -1;
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        glm::dvec3 p(0.0);
        for (const auto& [c, wt] : w) p += static_cast<double>(wt) * ico[c];
        const auto id = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.push_back(glm::normalize(p));
        index.emplace(key, id);
        return id;
    };
    for (const auto& f : faces) {
        std::vector<std::vector<std::uint32_t>> row(n + 1);
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) row[i].push_back(vertex(f, i, j));
        for (int i = 0; i < n; ++i)
            for (int j = 0; i + j < n; ++j) {
                mesh.triangles.push_back({row[i][j], row[i + 1][j], row[i][j + 1]});
                if (i + j < n - 1) mesh.triangles.push_back({row[i + 1][j], row[i + 1][j + 1], row[i][j + 1]});
            }
    }
    return mesh;
}

double checkT(double t, const char* fn) { return detail::clampIntoDomain(t, 0.0, 1.0, fn, "t"); }

}  // namespace s3d
}  // namespace inbetween
