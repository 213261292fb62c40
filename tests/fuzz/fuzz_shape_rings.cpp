// fuzz_shape_rings: MultiShapeInterpolator (keys of several closed rings and open polylines,
// both fill rules, every association mode and spline) and ringRoles.
// Checks on a normal return: every ring of every key on exactly one track of its own role;
// tracks hold as many common vertices in every key; at a key's time the in-between is that
// key (its original vertices exactly) or the track's point; in-betweens finite.
#include <algorithm>
#include <cmath>

#include "fuzz.hpp"
#include "inbetween/shape_rings.hpp"

using namespace inbetween;
using glm::dvec2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        std::vector<MultiKeyShape> keys(in.choice(4));
        for (MultiKeyShape& key : keys) {
            key.resize(in.choice(5));
            for (KeyShape& r : key) {
                r.closed = in.byte() < 0xC0;
                r.points = in.points2(in.choice(12));
            }
        }
        MultiShapeOptions o;
        if (in.flag()) o.times = in.increasing(keys.size() + (in.byte() == 0xFF ? 1 : 0), in.number());
        o.spline = static_cast<ShapeSpline>(in.choice(3));
        o.fillRule = static_cast<FillRule>(in.choice(2));
        o.association.mode = static_cast<ShapeAssociationMode>(in.choice(3));
        o.association.rotate = in.flag();
        o.association.reverse = in.flag();

        if (!keys.empty() && !keys[0].empty()) {
            const std::vector<RingRole> roles = ringRoles(keys[0], o.fillRule);
            FUZZ_CHECK(roles.size() == keys[0].size());
            for (std::size_t i = 0; i < roles.size(); ++i) FUZZ_CHECK((roles[i] == RingRole::Open) == !keys[0][i].closed);
        }

        const MultiShapeInterpolator si(keys, o);
        const std::size_t K = keys.size();
        std::vector<std::vector<int>> seen(K);
        for (std::size_t k = 0; k < K; ++k) seen[k].assign(keys[k].size(), 0);
        for (std::size_t j = 0; j < si.trackCount(); ++j) {
            const RingTrack& t = si.tracks()[j];
            FUZZ_CHECK(t.association.keys.size() == K);
            for (std::size_t k = 0; k < K; ++k) {
                FUZZ_CHECK(t.association.keys[k].size() == si.offsets()[j + 1] - si.offsets()[j]);
                if (t.ring[k] >= 0) ++seen[k][static_cast<std::size_t>(t.ring[k])];
            }
        }
        for (const auto& s : seen) FUZZ_CHECK(std::count(s.begin(), s.end(), 1) == static_cast<std::ptrdiff_t>(s.size()));
        for (std::size_t k = 0; k < K; ++k) {
            const std::vector<dvec2> p = si.at(si.times()[k]);
            FUZZ_CHECK(p.size() == si.vertexCount());
            for (std::size_t j = 0; j < si.trackCount(); ++j) {
                const RingTrack& t = si.tracks()[j];
                for (std::size_t i = 0; i < t.association.keys[k].size(); ++i) {
                    const dvec2 q = p[si.offsets()[j] + i];
                    const int v = t.association.original[k][i];
                    if (t.ring[k] < 0) FUZZ_CHECK(q == t.point[k]);
                    else if (v >= 0) FUZZ_CHECK(q == keys[k][static_cast<std::size_t>(t.ring[k])].points[static_cast<std::size_t>(v)]);
                }
            }
        }
        for (int i = 0; i < 3; ++i) {
            double f = in.unit();
            if (!(f >= 0 && f <= 1)) f = 0.5;
            FUZZ_CHECK(fuzz::allFinite(si.at(si.times().front() + f * (si.times().back() - si.times().front()))));
        }
    });
}
