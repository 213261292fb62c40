// SPDX-License-Identifier: MIT
// bench/native/topics/surface.cpp: paths on a 1M-triangle terrain (Figs. 74-75), native.
//   inbetween_bench_surface [--out FILE] [--quick]
// The terrain is ib.terrain({ size: 10, resolution: 708, seed: 5969 }) (1,002,528 triangles),
// the same one bench/node/topics/surface.mjs builds; paths run between grid vertices so both
// sides use identical points. One JSON line per measurement with a checksum (the path
// lengths) so the Node side can check that WASM walked the same paths.
#include "common.hpp"

#include "inbetween/surface.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ib = inbetween;
using namespace bench;

constexpr int kRes = 708;

int main(int argc, char** argv) {
    bool quick = false;
    if (!parseArgs(argc, argv, quick)) return 2;
    const double budget = quick ? 1.0 : 4.0;

    ib::TerrainOptions o;
    o.size = 10.0;
    o.resolution = kRes;
    o.seed = 5969;
    ib::Mesh mesh;
    const Timing tGen = settle([&] { mesh = ib::terrain(o); }, quick ? 0.5 : 2.0, 0.05, 2, 5);
    emit("{\"bench\":\"meta\",\"impl\":\"native\",\"compiler\":\"" + std::string(__VERSION__) +
         "\",\"triangles\":" + std::to_string(mesh.triangles.size()) + "}");
    emit("{\"bench\":\"surface\",\"key\":\"terrain\",\"impl\":\"native\",\"unit\":\"ms\"," + timingJson(tGen, 1e-3) + "}");

    std::unique_ptr<ib::SurfaceMesh> sm;
    const Timing tIdx = settle([&] { sm = std::make_unique<ib::SurfaceMesh>(mesh); }, quick ? 0.5 : 2.0, 0.05, 2, 5);
    emit("{\"bench\":\"surface\",\"key\":\"index\",\"impl\":\"native\",\"unit\":\"ms\"," + timingJson(tIdx, 1e-3) + "}");

    // Four plane paths across the terrain between grid vertices (i, j).
    const int row = kRes + 1;
    auto vtx = [&](int i, int j) { return mesh.positions[static_cast<std::size_t>(j) * row + i]; };
    const std::vector<std::pair<glm::dvec3, glm::dvec3>> pairs{
        {vtx(40, 60), vtx(660, 640)}, {vtx(690, 30), vtx(25, 700)}, {vtx(10, 354), vtx(700, 360)}, {vtx(300, 5), vtx(420, 703)}};
    double lengths = 0.0;
    std::size_t crossings = 0;
    const Timing tPath = settle(
        [&] {
            lengths = 0.0;
            crossings = 0;
            for (const auto& p : pairs) {
                const ib::SurfacePath r = ib::surfacePath(*sm, p.first, p.second);
                lengths += r.length;
                crossings += r.steps;
            }
            sink = sink + lengths;
        },
        budget);
    emit("{\"bench\":\"surface\",\"key\":\"plane\",\"impl\":\"native\",\"unit\":\"ms/path\"," +
         timingJson(tPath, pairs.size() * 1e-3) + ",\"faces\":" + std::to_string(crossings / pairs.size()) +
         ",\"checksum\":" + num(lengths) + "}");

    // Downhill from 64 grid vertices.
    std::vector<glm::dvec3> starts;
    for (int k = 0; k < 64; ++k) starts.push_back(vtx(20 + (k % 8) * 85, 20 + (k / 8) * 85));
    double dl = 0.0;
    std::size_t moves = 0;
    const Timing tDown = settle(
        [&] {
            dl = 0.0;
            moves = 0;
            for (const auto& s : starts) {
                const ib::SurfacePath r = ib::downhillPath(*sm, s);
                dl += r.length;
                moves += r.steps;
            }
            sink = sink + dl;
        },
        budget);
    emit("{\"bench\":\"surface\",\"key\":\"downhill\",\"impl\":\"native\",\"unit\":\"us/path\"," +
         timingJson(tDown, starts.size() * 1e-6) + ",\"moves\":" + std::to_string(moves / starts.size()) +
         ",\"checksum\":" + num(dl) + "}");

    // Closest-point queries near the surface (how points are located).
    Mulberry32 rng(74);
    std::vector<glm::dvec3> q(10000);
    for (auto& p : q) {
        const double x = -5 + 10 * rng.next(), z = -5 + 10 * rng.next();
        p = {x, ib::terrainHeight(o, x, z) + 0.01 * (rng.next() - 0.5), z};
    }
    double dsum = 0.0;
    const Timing tQ = settle(
        [&] {
            dsum = 0.0;
            for (const auto& p : q) dsum += sm->closestPoint(p).distance;
            sink = sink + dsum;
        },
        budget);
    emit("{\"bench\":\"surface\",\"key\":\"closest\",\"impl\":\"native\",\"unit\":\"us/query\"," +
         timingJson(tQ, q.size() * 1e-6) + ",\"checksum\":" + num(dsum) + "}");
    return 0;
}
