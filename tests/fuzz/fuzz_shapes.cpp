// fuzz_shapes: associateShapes (index and arc-length modes, rotation and reversal search,
// any sample count) and ShapeInterpolator (times, spline modes, pin radius) with moving
// point constraints.
// Checks on a normal return: the association has the same vertex count per key, parameters
// increasing in [0, 1], every original vertex kept unmoved; in-betweens finite; at a key's
// time the in-between is that key (without pins); a pin is met at its key times.
#include <algorithm>
#include <cmath>

#include "fuzz.hpp"
#include "inbetween/shapes.hpp"

using namespace inbetween;
using glm::dvec2;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        const bool closed = in.flag();
        std::vector<KeyShape> shapes(in.choice(5));
        for (KeyShape& s : shapes) {
            s.points = in.points2(in.choice(24));
            s.closed = in.byte() == 0xFF ? !closed : closed;
        }
        ShapeInterpolatorOptions o;
        if (in.flag()) o.times = in.increasing(shapes.size() + (in.byte() == 0xFF ? 1 : 0), in.number());
        o.spline = static_cast<ShapeSpline>(in.choice(3));
        o.association.mode = static_cast<ShapeAssociationMode>(in.choice(3));
        o.association.rotate = in.flag();
        o.association.reverse = in.flag();
        const std::uint8_t samplesTag = in.byte();
        o.association.samples = samplesTag < 0x80 ? 0 : samplesTag < 0xF0 ? 8 << (samplesTag % 6) : in.wild(-1, 1 << 20, 300);
        o.pinRadius = in.flag() ? 0.15 : in.unit();

        const ShapeAssociation a = associateShapes(shapes, o.association);
        const std::size_t n = a.size();
        FUZZ_CHECK(a.keys.size() == shapes.size() && a.original.size() == shapes.size());
        for (std::size_t i = 0; i < n; ++i) {
            FUZZ_CHECK(a.parameter[i] >= 0.0 && a.parameter[i] <= 1.0);
            if (i > 0) FUZZ_CHECK(a.parameter[i] >= a.parameter[i - 1]);  // repeated points share one
        }
        for (std::size_t k = 0; k < shapes.size(); ++k) {
            FUZZ_CHECK(a.keys[k].size() == n && a.original[k].size() == n && fuzz::allFinite(a.keys[k]));
            std::vector<char> seen(shapes[k].points.size(), 0);
            for (std::size_t i = 0; i < n; ++i) {
                const int v = a.original[k][i];
                if (v < 0) continue;
                FUZZ_CHECK(static_cast<std::size_t>(v) < shapes[k].points.size());
                FUZZ_CHECK(a.keys[k][i] == shapes[k].points[static_cast<std::size_t>(v)]);
                seen[static_cast<std::size_t>(v)] = 1;
            }
            FUZZ_CHECK(std::count(seen.begin(), seen.end(), 0) == 0);
        }
        for (double c : a.cost) FUZZ_CHECK(std::isfinite(c) && c >= -1e-9);

        ShapeInterpolator si(shapes, o);
        FUZZ_CHECK(si.vertexCount() == n);
        const std::vector<double>& times = si.times();
        for (std::size_t k = 0; k < times.size(); ++k) {
            const std::vector<dvec2> p = si.at(times[k]);
            FUZZ_CHECK(p.size() == n);
            const auto& key = si.association().keys[k];
            double scale = 0.0;
            for (const dvec2& q : key) scale = std::max(scale, glm::length(q));
            for (std::size_t i = 0; i < n; ++i) FUZZ_CHECK(glm::length(p[i] - key[i]) <= 1e-9 * (1.0 + scale));
        }
        for (int i = 0; i < 4; ++i) {
            double f = in.unit();
            if (!(f >= 0 && f <= 1)) f = 0.5;
            FUZZ_CHECK(fuzz::allFinite(si.at(times.front() + f * (times.back() - times.front()))));
        }

        std::vector<MovingPoint> pins(in.choice(4));
        for (MovingPoint& p : pins) {
            p.index = in.choice(n + 1);
            p.times = in.increasing(1 + in.choice(4), times.front());
            p.positions = in.points2(p.times.size() + (in.byte() == 0xFF ? 1 : 0));
        }
        si.setPins(pins);
        for (const MovingPoint& p : pins)
            for (std::size_t j = 0; j < p.times.size(); ++j) {
                const double t = p.times[j];
                if (!(t >= times.front() && t <= times.back())) continue;
                const std::vector<dvec2> at = si.at(t);
                FUZZ_CHECK(fuzz::allFinite(at));
                const dvec2 want = p.positions[j];
                // Met to round-off of the path's own keys, whatever the shapes' scale or how
                // close the pins are (a pinned vertex is its target).
                FUZZ_CHECK(glm::length(at[p.index] - want) <= 1e-12 * (1e-300 + glm::length(want)));
            }
        const std::size_t shape = in.choice(shapes.size() + 1), vertex = in.choice(30);
        fuzz::tries([&] { FUZZ_CHECK(si.commonIndex(shape, vertex) < n); });
    });
}
