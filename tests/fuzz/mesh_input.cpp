// tests/fuzz/mesh_input.cpp: see mesh_input.hpp.
#include "mesh_input.hpp"

#include <utility>

namespace fuzz {

inbetween::Mesh generatedMesh(Input& in) {
    using namespace inbetween;
    switch (in.choice(6)) {
        case 0: {
            TerrainOptions o;
            o.size = in.positive();
            o.resolution = in.wild(1, 2048, 12);
            o.seed = static_cast<std::uint32_t>(in.byte()) * 2654435761u;
            o.height = in.number();
            o.octaves = in.wild(1, 12, 12);
            return terrain(o);
        }
        case 1: {
            const double w = in.positive(), d = in.positive();
            const int nx = in.wild(1, 4096, 10);
            return planeGrid(w, d, nx, in.wild(1, 4096, 10));
        }
        case 2: { const double s = in.positive(); return cube(s, in.wild(1, 512, 4)); }
        case 3: {
            const double r = in.positive();
            const int seg = in.wild(3, 4096, 16);
            return uvSphere(r, seg, in.wild(2, 4096, 10));
        }
        case 4: {
            const double R = in.positive(), r = in.positive();
            const int a = in.wild(3, 4096, 12);
            return torus(R, r, a, in.wild(3, 4096, 8));
        }
        default: {
            const double r = in.positive(), h = in.positive();
            const int seg = in.wild(3, 4096, 12);
            const int stacks = in.wild(1, 4096, 4);
            return cylinder(r, h, seg, stacks, in.flag());
        }
    }
}

inbetween::Mesh anyMesh(Input& in) {
    using namespace inbetween;
    Mesh m;
    if (in.flag()) {
        m = generatedMesh(in);
        // Move a few vertices (fold, flatten or collapse faces).
        for (std::size_t k = in.choice(8); k > 0 && !m.positions.empty(); --k) {
            const std::size_t i = in.choice(256) % m.positions.size();
            if (in.flag()) m.positions[i] += in.vec3() / 8.0;
            else m.positions[i] = m.positions[in.choice(256) % m.positions.size()];
        }
        // Extra faces: copies (non-manifold edges), flipped copies, fins.
        for (std::size_t k = in.choice(4); k > 0 && !m.triangles.empty(); --k) {
            Triangle t = m.triangles[in.choice(256) % m.triangles.size()];
            if (in.flag()) std::swap(t[0], t[1]);
            if (in.flag()) t[2] = static_cast<std::uint32_t>(in.choice(256) % m.positions.size());
            m.triangles.push_back(t);
        }
        return m;
    }
    m.positions = in.points3(in.choice(40));
    const std::size_t n = m.positions.size();
    m.triangles.resize(in.choice(60));
    for (Triangle& t : m.triangles)
        for (auto& v : t) v = static_cast<std::uint32_t>(in.byte() % (n + 2));
    return m;
}

}  // namespace fuzz
