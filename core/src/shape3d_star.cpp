// SPDX-License-Identifier: MIT
// Star-shaped polyhedra (Figs. 114-115): the kernel point by linear programming, ray
// sampling from it, and the demo shapes.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

#include "constants.hpp"
#include "check.hpp"
#include "inbetween/shape3d.hpp"
#include "shape3d_internal.hpp"

namespace inbetween {

using detail::fail;

namespace {

// Solves  max s  subject to  n_j . y + s <= h_j  (y in R^3) through its dual in standard
// form,  min h . lambda  subject to  sum lambda_j (n_j, 1) = (0, 0, 0, 1), lambda >= 0,
// by a revised simplex with a 4 x 4 basis: phase 1 on four artificial columns, phase 2 on
// the faces. Pricing is Dantzig's (most negative reduced cost) until 50 degenerate pivots
// in a row, then Bland's rule for good: Bland's rule cannot cycle, so the method
// terminates; an iteration cap guards against round-off anyway. Returns (y, s).
struct Lp {
    const std::vector<glm::dvec3>& n;
    const std::vector<double>& h;
    std::size_t m;

    double col(std::size_t j, int r) const {
        if (j >= m) return (static_cast<int>(j - m) == r) ? 1.0 : 0.0;
        return r < 3 ? n[j][r] : 1.0;
    }

    static bool invert(double a[4][4], double inv[4][4]) {
        double w[4][8];
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 8; ++j) w[i][j] = j < 4 ? a[i][j] : (j - 4 == i ? 1.0 : 0.0);
        for (int c = 0; c < 4; ++c) {
            int p = c;
            for (int r = c + 1; r < 4; ++r)
                if (std::fabs(w[r][c]) > std::fabs(w[p][c])) p = r;
            if (std::fabs(w[p][c]) < 1e-14) return false;
            for (int j = 0; j < 8; ++j) std::swap(w[c][j], w[p][j]);
            const double d = w[c][c];
            for (int j = 0; j < 8; ++j) w[c][j] /= d;
            for (int r = 0; r < 4; ++r)
                if (r != c && w[r][c] != 0.0) {
                    const double f = w[r][c];
                    for (int j = 0; j < 8; ++j) w[r][j] -= f * w[c][j];
                }
        }
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) inv[i][j] = w[i][j + 4];
        return true;
    }

    std::array<double, 4> solve(const char* fn) const {
        const double c[4] = {0, 0, 0, 1};
        std::size_t basis[4] = {m, m + 1, m + 2, m + 3};
        std::vector<char> basic(m + 4, 0);
        for (auto b : basis) basic[b] = 1;
        double binv[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};
        double x[4] = {0, 0, 0, 1};
        auto rebuild = [&]() {
            double b[4][4];
            for (int r = 0; r < 4; ++r)
                for (int k = 0; k < 4; ++k) b[r][k] = col(basis[k], r);
            if (!invert(b, binv)) fail(fn, ": the kernel linear program became singular (degenerate face normals)");
            for (int r = 0; r < 4; ++r) {
                x[r] = 0.0;
                for (int k = 0; k < 4; ++k) x[r] += binv[r][k] * c[k];
            }
        };
        const std::size_t cap = 20000 + 4 * m;
        for (int phase = 1; phase <= 2; ++phase) {
            auto cost = [&](std::size_t j) { return j >= m ? (phase == 1 ? 1.0 : 0.0) : (phase == 1 ? 0.0 : h[j]); };
            bool bland = false;
            int degenerateRun = 0;
            for (std::size_t iter = 0;; ++iter) {
                if (iter > cap) fail(fn, ": the kernel linear program did not converge in ", cap, " pivots");
                double y[4] = {0, 0, 0, 0};
                for (int k = 0; k < 4; ++k)
                    for (int r = 0; r < 4; ++r) y[k] += cost(basis[r]) * binv[r][k];
                std::size_t enter = m + 4;
                double bestD = -1e-12;
                for (std::size_t j = 0; j < m; ++j) {
                    if (basic[j]) continue;
                    const double d = h[j] * (phase == 2) - (y[0] * n[j].x + y[1] * n[j].y + y[2] * n[j].z + y[3]);
                    if (d < bestD) {
                        enter = j;
                        bestD = d;
                        if (bland) break;
                    }
                }
                if (enter == m + 4) break;  // optimal
                double w[4];
                for (int r = 0; r < 4; ++r) {
                    w[r] = 0.0;
                    for (int k = 0; k < 4; ++k) w[r] += binv[r][k] * col(enter, k);
                }
                int leave = -1;
                double ratio = INFINITY;
                for (int r = 0; r < 4; ++r) {
                    if (w[r] <= 1e-12) continue;
                    const double q = std::max(0.0, x[r]) / w[r];
                    if (q < ratio - 1e-15 || (q <= ratio + 1e-15 && leave >= 0 && basis[r] < basis[leave])) {
                        ratio = q;
                        leave = r;
                    }
                }
                if (leave < 0) fail(fn, ": the kernel linear program is unbounded (the face normals do not surround the mesh)");
                if (ratio <= 1e-15) {
                    if (++degenerateRun > 50) bland = true;
                } else {
                    degenerateRun = 0;
                }
                basic[basis[leave]] = 0;
                basis[leave] = enter;
                basic[enter] = 1;
                rebuild();
            }
            if (phase == 1) {
                double art = 0.0;
                for (int r = 0; r < 4; ++r)
                    if (basis[r] >= m) art += x[r];
                if (art > 1e-9) fail(fn, ": the kernel linear program is infeasible (the face normals do not surround the mesh)");
                // Drive zero artificials out of the basis so phase 2 never raises them.
                for (int r = 0; r < 4; ++r) {
                    if (basis[r] < m) continue;
                    for (std::size_t j = 0; j < m; ++j) {
                        if (basic[j]) continue;
                        double wr = 0.0;
                        for (int k = 0; k < 4; ++k) wr += binv[r][k] * col(j, k);
                        if (std::fabs(wr) > 1e-6) {
                            basic[basis[r]] = 0;
                            basis[r] = j;
                            basic[j] = 1;
                            rebuild();
                            break;
                        }
                    }
                }
                // Phase 2 prices the faces only, so an artificial never re-enters.
            }
        }
        double y[4] = {0, 0, 0, 0};
        for (int k = 0; k < 4; ++k)
            for (int r = 0; r < 4; ++r) y[k] += (basis[r] < m ? h[basis[r]] : 0.0) * binv[r][k];
        return {y[0], y[1], y[2], y[3]};
    }
};

}  // namespace

KernelResult starKernelChecked(const Mesh& mesh, const char* fn) {
    const double diag = s3d::diagonal(mesh);
    const glm::dvec3 c0 = s3d::surfaceCentroid(mesh);
    std::vector<glm::dvec3> normals;
    std::vector<double> h, hReal;
    normals.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) {
        const glm::dvec3 &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
        const glm::dvec3 cr = glm::cross(b - a, c - a);
        const double len = glm::length(cr);
        if (!(len > 1e-14 * diag * diag)) continue;  // zero-area: no plane
        const glm::dvec3 nrm = cr / len;
        normals.push_back(nrm);
        h.push_back(glm::dot(nrm, a - c0) / diag);
        hReal.push_back(glm::dot(nrm, a));
    }
    if (normals.size() < 4) fail(fn, ": the mesh needs at least 4 faces of non-zero area (got ", normals.size(), ")");
    const Lp lp{normals, h, normals.size()};
    const auto z = lp.solve(fn);
    KernelResult r;
    r.point = c0 + diag * glm::dvec3(z[0], z[1], z[2]);
    // The certificate is the point itself: its true clearance, whatever the LP's round-off.
    double clearance = INFINITY;
    for (std::size_t j = 0; j < normals.size(); ++j)
        clearance = std::min(clearance, hReal[j] - glm::dot(normals[j], r.point));
    r.clearance = clearance;
    r.starShaped = clearance > 1e-7 * diag;
    return r;
}

KernelResult starKernel(const Mesh& mesh) {
    s3d::requireClosed(mesh, "starKernel", "mesh");
    return starKernelChecked(mesh, "starKernel");
}

Mesh sphereDirections(int directions) {
    if (directions < 12 || directions > 2000002)
        fail("sphereDirections: directions must be an integer in 12..2000002 (got ", directions, ")");
    const int n = std::max(1, static_cast<int>(std::lround(std::sqrt((directions - 2) / 10.0))));
    return s3d::icosphere(n);
}

// ---- StarInterpolator ----------------------------------------------------------------------

namespace {

KernelResult requireStar(const Mesh& m, const char* fn, const char* arg) {
    s3d::requireClosed(m, fn, arg);
    KernelResult k = starKernelChecked(m, fn);
    if (!k.starShaped)
        fail(fn, ": ", arg, " is not star-shaped (no point lies strictly inside every face plane: the best point ",
             "is ", -k.clearance, " outside the nearest one); use axialInterpolator for such shapes");
    return k;
}

std::vector<double> radii(const Mesh& m, const glm::dvec3& centre, const std::vector<glm::dvec3>& dirs,
                          const char* fn, const char* arg) {
    const s3d::RayBvh bvh(m);
    std::vector<double> r(dirs.size());
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        const double t = bvh.farthest(centre, dirs[i]);
        if (!(t > 0.0)) fail(fn, ": ", arg, ": a ray from the kernel point missed the mesh (direction ", i, ")");
        r[i] = t;
    }
    return r;
}

}  // namespace

StarInterpolator::StarInterpolator(const Mesh& a, const Mesh& b, const StarOptions& options) {
    const char* fn = "starInterpolator";
    if (options.directions < 12 || options.directions > 2000002)
        fail(fn, ": directions must be an integer in 12..2000002 (got ", options.directions, ")");
    kernelA_ = requireStar(a, fn, "meshA");
    kernelB_ = requireStar(b, fn, "meshB");
    Mesh dirs = sphereDirections(options.directions);
    directions_ = std::move(dirs.positions);
    triangles_ = std::move(dirs.triangles);
    radiiA_ = radii(a, kernelA_.point, directions_, fn, "meshA");
    radiiB_ = radii(b, kernelB_.point, directions_, fn, "meshB");
}

// Fig. 115: the same ray from the interpolated centre, at the interpolated radius.
Mesh StarInterpolator::at(double t) const {
    t = s3d::checkT(t, "StarInterpolator.at");
    Mesh m;
    const glm::dvec3 c = (1.0 - t) * kernelA_.point + t * kernelB_.point;
    m.positions.resize(directions_.size());
    for (std::size_t i = 0; i < directions_.size(); ++i)
        m.positions[i] = c + ((1.0 - t) * radiiA_[i] + t * radiiB_[i]) * directions_[i];
    m.triangles = triangles_;
    return m;
}

// ---- demo shapes ---------------------------------------------------------------------------

Mesh starShape(double radius, int spikes, double spike, int directions) {
    const char* fn = "starShape";
    detail::requirePositive(radius, fn, "radius");
    if (spikes < 1 || spikes > 64) fail(fn, ": spikes must be an integer in 1..64 (got ", spikes, ")");
    if (!(std::isfinite(spike) && spike > -1.0 && spike <= 10.0))
        fail(fn, ": spike must be a number in (-1, 10] (got ", spike, ")");
    if (directions < 12 || directions > 2000002)
        fail(fn, ": directions must be an integer in 12..2000002 (got ", directions, ")");
    Mesh m = sphereDirections(directions);
    // Spike axes spread by the golden-angle (Fibonacci) rule; each spike a smooth bump.
    std::vector<glm::dvec3> axes;
    for (int k = 0; k < spikes; ++k) {
        const double y = spikes == 1 ? 1.0 : 1.0 - 2.0 * (k + 0.5) / spikes;
        const double rr = std::sqrt(std::max(0.0, 1.0 - y * y));
        const double a = k * 2.399963229728653;
        axes.push_back({rr * std::cos(a), y, rr * std::sin(a)});
    }
    const double width = std::cos(std::min(1.2, 2.2 / std::sqrt(static_cast<double>(spikes))));
    for (auto& p : m.positions) {
        double bump = 0.0;
        for (const auto& ax : axes) {
            const double c = glm::dot(p, ax);
            if (c > width) bump = std::max(bump, std::pow((c - width) / (1.0 - width), 2.0));
        }
        p *= radius * (1.0 + spike * bump);
    }
    return m;
}

Mesh vase(double height, int segments, int stacks) {
    const char* fn = "vase";
    detail::requirePositive(height, fn, "height");
    if (segments < 3 || segments > 4096) fail(fn, ": segments must be an integer in 3..4096 (got ", segments, ")");
    if (stacks < 2 || stacks > 4096) fail(fn, ": stacks must be an integer in 2..4096 (got ", stacks, ")");
    // Profile: a foot, a round body, a narrow neck and a flared lip.
    auto radius = [&](double s) {
        return height * (0.05 + 0.22 * std::exp(-std::pow((s - 0.3) / 0.2, 2)) +
                         0.13 * std::exp(-std::pow((s - 1.0) / 0.09, 2)));
    };
    Mesh m;
    m.positions.push_back({0.0, -height / 2, 0.0});
    for (int i = 0; i <= stacks; ++i) {
        const double s = static_cast<double>(i) / stacks;
        const double r = radius(s);
        for (int j = 0; j < segments; ++j) {
            const double a = 2.0 * detail::kPi * j / segments;
            m.positions.push_back({r * std::cos(a), -height / 2 + s * height, -r * std::sin(a)});
        }
    }
    const auto top = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({0.0, height / 2, 0.0});
    auto v = [&](int i, int j) { return static_cast<std::uint32_t>(1 + i * segments + (j % segments)); };
    // The ring runs counter-clockwise about +y seen from above (angle measured towards -z).
    for (int j = 0; j < segments; ++j) m.triangles.push_back({0, v(0, j + 1), v(0, j)});
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < segments; ++j) {
            m.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
            m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
        }
    for (int j = 0; j < segments; ++j) m.triangles.push_back({top, v(stacks, j), v(stacks, j + 1)});
    return m;
}

Mesh character(double height, int directions) {
    const char* fn = "character";
    detail::requirePositive(height, fn, "height");
    if (directions < 12 || directions > 2000002)
        fail(fn, ": directions must be an integer in 12..2000002 (got ", directions, ")");
    Mesh m = sphereDirections(directions);
    // Ellipsoids in units of height / 2, the body centred on the origin. Along each ray the
    // radius is the farthest hit of any of them (a radial function: star-shaped by design).
    struct Blob { glm::dvec3 c, r; };
    const Blob blobs[] = {
        {{0.0, 0.0, 0.0}, {0.34, 0.45, 0.24}},     // body
        {{0.0, 0.72, 0.0}, {0.24, 0.26, 0.24}},    // head
        {{0.5, 0.18, 0.0}, {0.34, 0.09, 0.09}},    // arms
        {{-0.5, 0.18, 0.0}, {0.34, 0.09, 0.09}},
        {{0.16, -0.62, 0.0}, {0.1, 0.36, 0.11}},   // legs
        {{-0.16, -0.62, 0.0}, {0.1, 0.36, 0.11}},
        {{0.0, 0.7, 0.2}, {0.05, 0.05, 0.08}},     // nose
    };
    const double unit = height / 2.0;
    for (auto& p : m.positions) {
        double best = 0.0;
        for (const auto& b : blobs) {
            // |(t p - c) / r| = 1: a t^2 + 2 b t + c = 0.
            const glm::dvec3 d = p / b.r, o = -b.c / b.r;
            const double qa = glm::dot(d, d), qb = glm::dot(o, d), qc = glm::dot(o, o) - 1.0;
            const double disc = qb * qb - qa * qc;
            if (disc <= 0.0) continue;
            best = std::max(best, (-qb + std::sqrt(disc)) / qa);
        }
        p *= unit * best;
    }
    return m;
}

}  // namespace inbetween
