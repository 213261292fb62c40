// SPDX-License-Identifier: MIT
// The shared indexed triangle mesh (inbetween/mesh.hpp): checks, normals, topology and the
// procedural generators.
//
// Decisions where the header leaves room:
// - Topology is built without a global sort: half-edges are bucketed by their smaller
//   vertex (counting sort), then each bucket is grouped by the larger vertex. Linear in the
//   mesh size apart from the tiny per-vertex sorts.
// - An edge used by two faces in the same direction keeps its neighbour link (the faces do
//   share the edge) but makes the mesh not consistently oriented (isManifold() false).
// - Single fan: the faces around a vertex are connected through the manifold edges that
//   contain that vertex (a "bow-tie" vertex, two fans touching at a point, is not manifold).
// - Components: faces are connected when they share an edge (any number of faces on it).
// - Generators also cap their counts above (terrain/planeGrid <= 2048 / 4096 quads a side,
//   sphere/torus/cylinder <= 4096 per direction) so a typo cannot ask for terabytes.
// - Terrain: fractal value noise. Lattice values come from one mulberry32 step seeded by a
//   hash of (seed, octave, ix, iz), interpolated with the quintic fade 6t^5 - 15t^4 + 10t^3
//   (C2, so slopes are continuous for the downhill walks). The base frequency is 3 cells
//   across the square, doubling per octave, amplitude halving; the sum is scaled so it stays
//   within [-height/2, height/2] (peak-to-peak at most `height`).
#include "inbetween/mesh.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "check.hpp"
#include "constants.hpp"

namespace inbetween {

namespace {

using glm::dvec3;
using detail::fail;
using detail::kPi;

void requireRange(int v, int lo, int hi, const char* fn, const char* arg) {
    if (v < lo || v > hi) fail(fn, ": ", arg, " must be an integer in ", lo, "..", hi, " (got ", v, ")");
}

dvec3 rawNormal(const Mesh& m, const Triangle& t) {
    const dvec3& a = m.positions[t[0]];
    return glm::cross(m.positions[t[1]] - a, m.positions[t[2]] - a);
}

// The cross product of the edges divided by `scale` each: twice the area / scale^2 times the
// unit normal. A scale of the mesh's size keeps a 1e-200-sized triangle's normal from
// underflowing to 0 (and a huge one's from overflowing) while keeping the area weights.
dvec3 scaledNormal(const Mesh& m, const Triangle& t, double scale) {
    const dvec3& a = m.positions[t[0]];
    return glm::cross((m.positions[t[1]] - a) / scale, (m.positions[t[2]] - a) / scale);
}

// The largest coordinate difference within the mesh's bounding box (1 for a point mesh).
double extentOf(const Mesh& m) {
    dvec3 lo(std::numeric_limits<double>::max()), hi(-std::numeric_limits<double>::max());
    for (const dvec3& p : m.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    const dvec3 d = (hi - lo);
    const double e = std::fmax(d.x, std::fmax(d.y, d.z));
    return e > 0.0 && std::isfinite(e) ? e : 1.0;
}

}  // namespace

// ---- checks ------------------------------------------------------------------------------

void checkMesh(const Mesh& mesh, const char* fn) {
    if (mesh.triangles.empty()) fail(fn, ": triangles must hold at least one triangle (got 0)");
    if (mesh.positions.size() > std::numeric_limits<std::uint32_t>::max())
        fail(fn, ": positions has more than 2^32 - 1 points (got ", mesh.positions.size(), ")");
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::dvec3& p = mesh.positions[i];
        if (!detail::finite(p))
            fail(fn, ": positions[", i, "] has a NaN or infinite coordinate (got (", p.x, ", ", p.y, ", ", p.z, "))");
        // Areas, normals and distances square coordinates: within the range they stay finite.
        for (int k = 0; k < 3; ++k)
            if (!(std::fabs(p[k]) <= kMaxCoordinate))
                fail(fn, ": positions[", i, "] must have coordinates within +-", kMaxCoordinateText, " (got ", p[k], ")");
    }
    const std::size_t n = mesh.positions.size();
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const Triangle& t = mesh.triangles[i];
        for (int k = 0; k < 3; ++k)
            if (t[k] >= n) fail(fn, ": triangles[", i, "] has index ", t[k], " (only ", n, " positions)");
        if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            fail(fn, ": triangles[", i, "] must use three distinct vertices (got ", t[0], ", ", t[1], ", ",
                 t[2], ")");
    }
}

Mesh makeMesh(std::vector<glm::dvec3> positions, std::vector<Triangle> triangles, const char* fn) {
    Mesh m{std::move(positions), std::move(triangles)};
    checkMesh(m, fn);
    return m;
}

// ---- normals, areas, bounds ---------------------------------------------------------------

std::vector<glm::dvec3> faceNormals(const Mesh& mesh) {
    std::vector<dvec3> out(mesh.triangles.size(), dvec3(0.0));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        // Each triangle in its own scale (its longest edge coordinate): any size has a normal.
        const Triangle& t = mesh.triangles[i];
        const dvec3 e1 = mesh.positions[t[1]] - mesh.positions[t[0]], e2 = mesh.positions[t[2]] - mesh.positions[t[0]];
        const double s = std::fmax(std::fmax(std::fabs(e1.x), std::fabs(e1.y)),
                                   std::fmax(std::fmax(std::fabs(e1.z), std::fabs(e2.x)), std::fmax(std::fabs(e2.y), std::fabs(e2.z))));
        if (!(s > 0.0) || !std::isfinite(s)) continue;
        const dvec3 n = scaledNormal(mesh, t, s);
        const double l = detail::robustLength(n);
        if (l > 0.0 && std::isfinite(l)) out[i] = detail::robustNormalize(n);
    }
    return out;
}

std::vector<glm::dvec3> vertexNormals(const Mesh& mesh) {
    // The raw cross product is twice the area times the unit normal: area weighting for free.
    // In the mesh's scale, so the weights neither underflow (a 1e-200-sized mesh) nor overflow.
    const double scale = extentOf(mesh);
    std::vector<dvec3> out(mesh.positions.size(), dvec3(0.0));
    for (const Triangle& t : mesh.triangles) {
        const dvec3 n = scaledNormal(mesh, t, scale);
        for (int k = 0; k < 3; ++k) out[t[k]] += n;
    }
    for (dvec3& n : out) {
        const double l = detail::robustLength(n);
        n = (l > 0.0 && std::isfinite(l)) ? detail::robustNormalize(n) : dvec3(0.0);
    }
    return out;
}

double triangleArea(const Mesh& mesh, std::size_t triangle) {
    if (triangle >= mesh.triangles.size())
        fail("triangleArea: triangle must be < ", mesh.triangles.size(), " (got ", triangle, ")");
    const Triangle& t = mesh.triangles[triangle];
    for (int k = 0; k < 3; ++k)
        if (t[k] >= mesh.positions.size())
            fail("triangleArea: triangles[", triangle, "] has index ", t[k], " (only ", mesh.positions.size(),
                 " positions)");
    return 0.5 * detail::robustLength(rawNormal(mesh, t));  // |cross| of 1e150-sized edges: squares overflow
}

std::array<glm::dvec3, 2> bounds(const Mesh& mesh) {
    if (mesh.positions.empty()) fail("bounds: positions must hold at least one point (got 0)");
    dvec3 lo = mesh.positions[0], hi = mesh.positions[0];
    for (const dvec3& p : mesh.positions) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    return {lo, hi};
}

// ---- topology ---------------------------------------------------------------------------

MeshTopology::MeshTopology(const Mesh& mesh) {
    checkMesh(mesh, "MeshTopology");
    const std::size_t nv = mesh.positions.size(), nt = mesh.triangles.size();
    neighbours_.assign(3 * nt, -1);
    vertexNeighbours_.assign(nv, {});
    vertexTriangles_.assign(nv, {});

    // vertex -> triangles (ascending because triangles are visited in order)
    {
        std::vector<std::uint32_t> deg(nv, 0);
        for (const Triangle& t : mesh.triangles)
            for (int k = 0; k < 3; ++k) ++deg[t[k]];
        for (std::size_t v = 0; v < nv; ++v) {
            vertexTriangles_[v].reserve(deg[v]);
            vertexNeighbours_[v].reserve(deg[v] + 1);  // exact for a closed fan, +1 on a boundary
        }
        for (std::size_t i = 0; i < nt; ++i)
            for (int k = 0; k < 3; ++k) vertexTriangles_[mesh.triangles[i][k]].push_back(static_cast<std::uint32_t>(i));
        for (std::size_t v = 0; v < nv; ++v)
            if (!vertexTriangles_[v].empty()) ++usedVertices_;
    }

    // components: union-find over faces sharing an edge (non-manifold edges included)
    std::vector<std::uint32_t> parent(nt);
    for (std::size_t i = 0; i < nt; ++i) parent[i] = static_cast<std::uint32_t>(i);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    auto unite = [&](std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    };

    // half-edges bucketed by their smaller vertex
    std::vector<std::size_t> start(nv + 1, 0);
    for (const Triangle& t : mesh.triangles)
        for (int e = 0; e < 3; ++e) ++start[std::min(t[e], t[(e + 1) % 3]) + 1];
    for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<std::uint64_t> half(3 * nt);  // half-edge ids (3 * triangle + edge), bucketed
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    std::vector<std::uint32_t> hiOf(3 * nt);
    for (std::size_t i = 0; i < nt; ++i)
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = mesh.triangles[i][e], b = mesh.triangles[i][(e + 1) % 3];
            const std::size_t slot = fill[std::min(a, b)]++;
            half[slot] = 3 * i + static_cast<std::size_t>(e);
            hiOf[slot] = std::max(a, b);
        }
    std::vector<std::pair<std::uint32_t, std::uint64_t>> bucket;
    for (std::size_t v = 0; v < nv; ++v) {
        bucket.clear();
        for (std::size_t s = start[v]; s < start[v + 1]; ++s) bucket.emplace_back(hiOf[s], half[s]);
        std::sort(bucket.begin(), bucket.end());
        for (std::size_t a = 0; a < bucket.size();) {
            std::size_t b = a;
            while (b < bucket.size() && bucket[b].first == bucket[a].first) ++b;
            const std::size_t count = b - a;
            ++edges_;
            for (std::size_t k = a + 1; k < b; ++k)
                unite(static_cast<std::uint32_t>(bucket[k].second / 3), static_cast<std::uint32_t>(bucket[a].second / 3));
            const std::uint32_t w = bucket[a].first;
            vertexNeighbours_[v].push_back(w);
            vertexNeighbours_[w].push_back(static_cast<std::uint32_t>(v));
            if (count == 1) {
                ++boundaryEdges_;
            } else if (count == 2) {
                const std::uint64_t h0 = bucket[a].second, h1 = bucket[a + 1].second;
                const std::size_t t0 = h0 / 3, t1 = h1 / 3;
                neighbours_[h0] = static_cast<std::int64_t>(t1);
                neighbours_[h1] = static_cast<std::int64_t>(t0);
                // consistent orientation: the two faces run the edge in opposite directions
                const std::uint32_t s0 = mesh.triangles[t0][h0 % 3], s1 = mesh.triangles[t1][h1 % 3];
                if (s0 == s1) consistentlyOriented_ = false;
            } else {
                ++nonManifoldEdges_;
            }
            a = b;
        }
    }
    for (auto& nb : vertexNeighbours_) std::sort(nb.begin(), nb.end());

    // single fan per vertex: the incident faces connect through edges containing the vertex
    std::vector<std::uint32_t> queue;
    std::vector<char> seen;
    for (std::size_t v = 0; v < nv && singleFans_; ++v) {
        const auto& f = vertexTriangles_[v];
        if (f.size() <= 1) continue;
        seen.assign(f.size(), 0);
        queue.assign(1, 0);
        seen[0] = 1;
        std::size_t reached = 1;
        for (std::size_t q = 0; q < queue.size(); ++q) {
            const std::uint32_t t = f[queue[q]];
            for (int e = 0; e < 3; ++e) {
                const Triangle& tri = mesh.triangles[t];
                if (tri[e] != v && tri[(e + 1) % 3] != v) continue;
                const std::int64_t nb = neighbours_[3 * t + e];
                if (nb < 0) continue;
                const auto it = std::lower_bound(f.begin(), f.end(), static_cast<std::uint32_t>(nb));
                if (it == f.end() || *it != nb) continue;
                const std::size_t idx = static_cast<std::size_t>(it - f.begin());
                if (seen[idx]) continue;
                seen[idx] = 1;
                ++reached;
                queue.push_back(static_cast<std::uint32_t>(idx));
            }
        }
        if (reached != f.size()) singleFans_ = false;
    }

    for (std::size_t i = 0; i < nt; ++i)
        if (find(static_cast<std::uint32_t>(i)) == i) ++components_;
}

std::size_t MeshTopology::vertexCount() const { return vertexTriangles_.size(); }
std::size_t MeshTopology::triangleCount() const { return neighbours_.size() / 3; }
std::size_t MeshTopology::edgeCount() const { return edges_; }

std::int64_t MeshTopology::neighbour(std::size_t t, int e) const {
    if (t >= triangleCount()) fail("MeshTopology.neighbour: triangle must be < ", triangleCount(), " (got ", t, ")");
    if (e < 0 || e > 2) fail("MeshTopology.neighbour: edge must be 0, 1 or 2 (got ", e, ")");
    return neighbours_[3 * t + static_cast<std::size_t>(e)];
}

const std::vector<std::uint32_t>& MeshTopology::vertexNeighbours(std::size_t v) const {
    if (v >= vertexCount()) fail("MeshTopology.vertexNeighbours: vertex must be < ", vertexCount(), " (got ", v, ")");
    return vertexNeighbours_[v];
}

const std::vector<std::uint32_t>& MeshTopology::vertexTriangles(std::size_t v) const {
    if (v >= vertexCount()) fail("MeshTopology.vertexTriangles: vertex must be < ", vertexCount(), " (got ", v, ")");
    return vertexTriangles_[v];
}

std::size_t MeshTopology::boundaryEdgeCount() const { return boundaryEdges_; }
std::size_t MeshTopology::nonManifoldEdgeCount() const { return nonManifoldEdges_; }
bool MeshTopology::isClosed() const { return boundaryEdges_ == 0 && nonManifoldEdges_ == 0; }
bool MeshTopology::isManifold() const { return nonManifoldEdges_ == 0 && consistentlyOriented_ && singleFans_; }
int MeshTopology::eulerCharacteristic() const {
    return usedVertices_ - static_cast<int>(edges_) + static_cast<int>(triangleCount());
}
int MeshTopology::componentCount() const { return components_; }

// ---- generators -------------------------------------------------------------------------

namespace {

// mulberry32: one step from a 32-bit state, as a number in [0, 1).
double mulberry32(std::uint32_t a) {
    a += 0x6D2B79F5u;
    std::uint32_t t = a;
    t = (t ^ (t >> 15)) * (t | 1u);
    t ^= t + (t ^ (t >> 7)) * (t | 61u);
    return static_cast<double>(t ^ (t >> 14)) / 4294967296.0;
}

double lattice(std::uint32_t seed, int octave, std::int64_t ix, std::int64_t iz) {
    std::uint32_t h = seed * 0x9E3779B1u;
    h ^= static_cast<std::uint32_t>(octave) * 0x85EBCA77u + 0x165667B1u;
    h = (h ^ (h >> 13)) * 0xC2B2AE3Du;
    h ^= static_cast<std::uint32_t>(ix) * 0x27D4EB2Fu;
    h = (h ^ (h >> 16)) * 0x85EBCA6Bu;
    h ^= static_cast<std::uint32_t>(iz) * 0x9E3779B1u;
    h = (h ^ (h >> 15)) * 0x2C1B3C6Du;
    return mulberry32(h) - 0.5;  // [-0.5, 0.5)
}

double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double valueNoise(std::uint32_t seed, int octave, double x, double z) {
    const double fx = std::floor(x), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx), iz = static_cast<std::int64_t>(fz);
    const double u = fade(x - fx), w = fade(z - fz);
    const double a = lattice(seed, octave, ix, iz), b = lattice(seed, octave, ix + 1, iz);
    const double c = lattice(seed, octave, ix, iz + 1), d = lattice(seed, octave, ix + 1, iz + 1);
    return (a + (b - a) * u) + ((c + (d - c) * u) - (a + (b - a) * u)) * w;
}

void checkTerrain(const TerrainOptions& o, const char* fn) {
    detail::requirePositive(o.size, fn, "size");
    // 3 * 2^11 / size is the finest noise frequency: it must stay finite.
    if (o.size < kMinTerrainSize || o.size > kMaxTerrainSize)
        fail(fn, ": size must lie in [", kMinTerrainSize, ", ", kMaxTerrainSize, "] (got ", o.size, ")");
    requireRange(o.resolution, 1, 2048, fn, "resolution");
    if (!std::isfinite(o.height) || o.height < 0.0)
        fail(fn, ": height must be a finite number >= 0 (got ", o.height, ")");
    requireRange(o.octaves, 1, 12, fn, "octaves");
}

double heightAt(const TerrainOptions& o, double x, double z) {
    // Octave k: frequency 3 * 2^k cells per size, amplitude 2^-k; the sum of amplitudes
    // normalizes it so |h| <= height / 2.
    double sum = 0.0, amp = 1.0, norm = 0.0, freq = 3.0 / o.size;
    for (int k = 0; k < o.octaves; ++k) {
        // per-octave offset so lattice points of different octaves do not line up at 0
        const double off = 17.31 * (k + 1);
        sum += amp * valueNoise(o.seed, k, x * freq + off, z * freq - off);
        norm += amp;
        amp *= 0.5;
        freq *= 2.0;
    }
    return o.height * sum / norm;
}

// Row-major (nx + 1) x (nz + 1) grid in x/z, triangles counter-clockwise seen from +y.
void gridTriangles(int nx, int nz, std::vector<Triangle>& tri) {
    tri.reserve(2 * static_cast<std::size_t>(nx) * nz);
    const std::uint32_t row = static_cast<std::uint32_t>(nx) + 1;
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nx; ++i) {
            const std::uint32_t v00 = j * row + i, v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
            tri.push_back({v00, v01, v10});
            tri.push_back({v10, v01, v11});
        }
}

}  // namespace

double terrainHeight(const TerrainOptions& options, double x, double z) {
    checkTerrain(options, "terrainHeight");
    detail::requireFinite(x, "terrainHeight", "x");
    detail::requireFinite(z, "terrainHeight", "z");
    // The noise lattice's integer coordinates stay exact (far below 2^53) within this range.
    const double reach = kTerrainReach * options.size;
    if (std::fabs(x) > reach || std::fabs(z) > reach)
        fail("terrainHeight: x and z must lie within +-", kTerrainReach, " sizes = +-", reach, " (got x = ", x,
             ", z = ", z, ")");
    return heightAt(options, x, z);
}

Mesh terrain(const TerrainOptions& options) {
    checkTerrain(options, "terrain");
    const int n = options.resolution;
    Mesh m;
    m.positions.reserve(static_cast<std::size_t>(n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const double x = options.size * (static_cast<double>(i) / n - 0.5);
            const double z = options.size * (static_cast<double>(j) / n - 0.5);
            m.positions.emplace_back(x, heightAt(options, x, z), z);
        }
    gridTriangles(n, n, m.triangles);
    return m;
}

Mesh planeGrid(double width, double depth, int nx, int nz) {
    const char* fn = "planeGrid";
    detail::requirePositive(width, fn, "width");
    detail::requirePositive(depth, fn, "depth");
    requireRange(nx, 1, 4096, fn, "nx");
    requireRange(nz, 1, 4096, fn, "nz");
    Mesh m;
    m.positions.reserve(static_cast<std::size_t>(nx + 1) * (nz + 1));
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= nx; ++i)
            m.positions.emplace_back(width * (static_cast<double>(i) / nx - 0.5), 0.0,
                                     depth * (static_cast<double>(j) / nz - 0.5));
    gridTriangles(nx, nz, m.triangles);
    return m;
}

Mesh cube(double size, int subdivisions) {
    const char* fn = "cube";
    detail::requirePositive(size, fn, "size");
    requireRange(subdivisions, 1, 512, fn, "subdivisions");
    const int n = subdivisions;
    const std::uint64_t side = static_cast<std::uint64_t>(n) + 1;
    Mesh m;
    std::unordered_map<std::uint64_t, std::uint32_t> index;  // lattice key -> vertex (welds seams)
    index.reserve(static_cast<std::size_t>(6 * side * side));
    auto vertex = [&](int l[3]) {
        const std::uint64_t key = (static_cast<std::uint64_t>(l[0]) * side + l[1]) * side + l[2];
        auto it = index.find(key);
        if (it != index.end()) return it->second;
        const auto id = static_cast<std::uint32_t>(m.positions.size());
        m.positions.emplace_back(size * (static_cast<double>(l[0]) / n - 0.5), size * (static_cast<double>(l[1]) / n - 0.5),
                                 size * (static_cast<double>(l[2]) / n - 0.5));
        index.emplace(key, id);
        return id;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            // (u, v) cyclic after the axis gives du x dv = +e_axis; swapped for the -axis face
            const int u = sign > 0 ? (axis + 1) % 3 : (axis + 2) % 3;
            const int v = sign > 0 ? (axis + 2) % 3 : (axis + 1) % 3;
            std::vector<std::uint32_t> ids(side * side);
            for (int j = 0; j <= n; ++j)
                for (int i = 0; i <= n; ++i) {
                    int l[3];
                    l[axis] = sign > 0 ? n : 0;
                    l[u] = i;
                    l[v] = j;
                    ids[j * side + i] = vertex(l);
                }
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const std::uint32_t a = ids[j * side + i], b = ids[j * side + i + 1];
                    const std::uint32_t c = ids[(j + 1) * side + i + 1], d = ids[(j + 1) * side + i];
                    m.triangles.push_back({a, b, c});
                    m.triangles.push_back({a, c, d});
                }
        }
    return m;
}

Mesh uvSphere(double radius, int segments, int rings) {
    const char* fn = "uvSphere";
    detail::requirePositive(radius, fn, "radius");
    requireRange(segments, 3, 4096, fn, "segments");
    requireRange(rings, 2, 4096, fn, "rings");
    // p(theta, phi) = r (sin th cos ph, cos th, sin th sin ph), theta from +y. Outward is
    // dp/dphi x dp/dtheta, so a triangle runs (a, a + dphi, a + dtheta).
    Mesh m;
    m.positions.emplace_back(0.0, radius, 0.0);  // north pole, vertex 0
    for (int r = 1; r < rings; ++r) {
        const double th = kPi * r / rings;
        for (int s = 0; s < segments; ++s) {
            const double ph = 2.0 * kPi * s / segments;
            m.positions.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::cos(th),
                                     radius * std::sin(th) * std::sin(ph));
        }
    }
    const auto south = static_cast<std::uint32_t>(m.positions.size());
    m.positions.emplace_back(0.0, -radius, 0.0);
    auto v = [&](int r, int s) { return static_cast<std::uint32_t>(1 + (r - 1) * segments + (s % segments)); };
    for (int s = 0; s < segments; ++s) m.triangles.push_back({0u, v(1, s + 1), v(1, s)});
    for (int r = 1; r + 1 < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            m.triangles.push_back({v(r, s), v(r, s + 1), v(r + 1, s)});
            m.triangles.push_back({v(r, s + 1), v(r + 1, s + 1), v(r + 1, s)});
        }
    for (int s = 0; s < segments; ++s) m.triangles.push_back({v(rings - 1, s), v(rings - 1, s + 1), south});
    return m;
}

Mesh torus(double majorRadius, double minorRadius, int radial, int tubular) {
    const char* fn = "torus";
    detail::requirePositive(minorRadius, fn, "minorRadius");
    if (!(std::isfinite(majorRadius) && majorRadius > minorRadius))
        fail(fn, ": majorRadius must be finite and > minorRadius ", minorRadius, " (got ", majorRadius, ")");
    requireRange(radial, 3, 4096, fn, "radial");
    requireRange(tubular, 3, 4096, fn, "tubular");
    // p(u, v) = c(u) + r n, c = R (cos u, 0, sin u), n = (cos v cos u, sin v, cos v sin u).
    // Outward is dp/dv x dp/du: triangles (a, a + dv, a + du).
    Mesh m;
    for (int i = 0; i < radial; ++i) {
        const double u = 2.0 * kPi * i / radial;
        for (int j = 0; j < tubular; ++j) {
            const double w = 2.0 * kPi * j / tubular;
            const double ring = majorRadius + minorRadius * std::cos(w);
            m.positions.emplace_back(ring * std::cos(u), minorRadius * std::sin(w), ring * std::sin(u));
        }
    }
    auto v = [&](int i, int j) { return static_cast<std::uint32_t>((i % radial) * tubular + (j % tubular)); };
    for (int i = 0; i < radial; ++i)
        for (int j = 0; j < tubular; ++j) {
            m.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j)});
            m.triangles.push_back({v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)});
        }
    return m;
}

Mesh cylinder(double radius, double height, int segments, int stacks, bool capped) {
    const char* fn = "cylinder";
    detail::requirePositive(radius, fn, "radius");
    detail::requirePositive(height, fn, "height");
    requireRange(segments, 3, 4096, fn, "segments");
    requireRange(stacks, 1, 4096, fn, "stacks");
    // p(phi, y) = (r cos phi, y, r sin phi); outward is dp/dy x dp/dphi: triangles
    // (a, a + dy, a + dphi).
    Mesh m;
    for (int k = 0; k <= stacks; ++k) {
        const double y = height * (static_cast<double>(k) / stacks - 0.5);
        for (int s = 0; s < segments; ++s) {
            const double ph = 2.0 * kPi * s / segments;
            m.positions.emplace_back(radius * std::cos(ph), y, radius * std::sin(ph));
        }
    }
    auto v = [&](int k, int s) { return static_cast<std::uint32_t>(k * segments + (s % segments)); };
    for (int k = 0; k < stacks; ++k)
        for (int s = 0; s < segments; ++s) {
            m.triangles.push_back({v(k, s), v(k + 1, s), v(k, s + 1)});
            m.triangles.push_back({v(k + 1, s), v(k + 1, s + 1), v(k, s + 1)});
        }
    if (capped) {
        const auto bottom = static_cast<std::uint32_t>(m.positions.size());
        m.positions.emplace_back(0.0, -0.5 * height, 0.0);
        const auto top = static_cast<std::uint32_t>(m.positions.size());
        m.positions.emplace_back(0.0, 0.5 * height, 0.0);
        for (int s = 0; s < segments; ++s) {
            m.triangles.push_back({bottom, v(0, s), v(0, s + 1)});
            m.triangles.push_back({top, v(stacks, s + 1), v(stacks, s)});
        }
    }
    return m;
}

}  // namespace inbetween
