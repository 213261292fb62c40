// fuzz_morph: images of any size and content (wrong byte counts and zero sizes included),
// cross-dissolve, feature-line warps and morphs (lines, options, t), mesh grids (regular
// and moved, folds included), mesh warps and morphs, and sequence morphs with line keys.
// Checks on a normal return: results have the morph's size; bilinear samples lie in
// [0, 255]; at t = 0 a cross-dissolve is image A; the scalar and 4-lane kernels give the
// same bytes; frameAndWarps equals the three separate calls; intermediate lines and grids
// finite.
#include <algorithm>
#include <cmath>

#include "fuzz.hpp"
#include "inbetween/morph.hpp"

using namespace inbetween;
using glm::dvec2;

namespace {

Image image(fuzz::Input& in, int w, int h) {
    Image im;
    im.width = w;
    im.height = h;
    const std::size_t n = 4u * static_cast<std::size_t>(std::max(w, 0)) * static_cast<std::size_t>(std::max(h, 0));
    im.data.resize(n);
    const std::uint8_t pattern = in.byte();
    for (std::size_t i = 0; i < n; ++i) im.data[i] = static_cast<std::uint8_t>(pattern * (i * 7 + 3) + (i >> 4));
    for (std::size_t k = in.choice(8); k > 0 && n > 0; --k) im.data[in.count(0, 65535) % n] = in.byte();
    if (in.byte() == 0xFF) im.data.resize(in.choice(n + 8));  // a wrong byte count
    return im;
}

std::vector<LinePair> lines(fuzz::Input& in, int w, int h) {
    std::vector<LinePair> v(in.choice(5));
    const dvec2 size(w, h);
    for (LinePair& l : v) {
        l.a1 = in.vec2() * size / 12.0 + size / 2.0;
        l.a2 = in.vec2() * size / 12.0 + size / 2.0;
        l.b1 = in.vec2() * size / 12.0 + size / 2.0;
        l.b2 = in.vec2() * size / 12.0 + size / 2.0;
    }
    return v;
}

FeatureMorphOptions featureOptions(fuzz::Input& in) {
    FeatureMorphOptions o;
    if (in.flag()) o.a = in.positive();
    if (in.flag()) o.b = in.positive() / 2.0;
    if (in.flag()) o.p = in.unit();
    o.mode = static_cast<LineMode>(in.choice(2));
    o.interpolation = static_cast<LineInterpolation>(in.choice(2));
    return o;
}

MeshGrid grid(fuzz::Input& in, int w, int h) {
    const int cols = in.wild(2, 4096, 6), rows = in.wild(2, 4096, 6);
    MeshGrid g = regularGrid(w, h, cols, rows);
    for (std::size_t k = in.choice(8); k > 0 && !g.points.empty(); --k)
        g.points[in.count(0, 65535) % g.points.size()] += in.vec2() / 4.0;
    return g;
}

void sameBytes(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) { FUZZ_CHECK(a == b); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        const int w = in.byte() == 0xFF ? in.wild(1, 1 << 20, 40) : in.count(1, 24);
        const int h = in.byte() == 0xFF ? in.wild(1, 1 << 20, 40) : in.count(1, 24);
        if (static_cast<long long>(w) * h > 4096 || w <= 0 || h <= 0) {
            // Bad or large sizes: only the cheap checks (the images are not allocated).
            Image bad;
            bad.width = w, bad.height = h;
            fuzz::tries([&] { checkImage(bad, "fuzz", "image"); FUZZ_CHECK(false); });
            const int cols = in.wild(2, 4096, 8), rows = in.wild(2, 4096, 8);
            fuzz::tries([&] {
                const MeshGrid g = regularGrid(w, h, cols, rows);
                FUZZ_CHECK(g.points.size() == static_cast<std::size_t>(cols) * rows && fuzz::allFinite(g.points));
            });
            return;
        }
        const Image a = image(in, w, h), b = image(in, w, h);
        const double t = in.flag() ? in.unit() : in.number();
        const glm::vec4 s = sampleBilinear(a, in.number(), in.number());
        for (int c = 0; c < 4; ++c) FUZZ_CHECK(s[c] >= 0.0f && s[c] <= 255.0f);

        switch (in.choice(4)) {
            case 0: {
                const Image d = crossDissolve(a, b, t);
                FUZZ_CHECK(d.width == w && d.height == h && d.data.size() == a.data.size());
                if (t == 0.0) sameBytes(d.data, a.data);
                return;
            }
            case 1: {
                FeatureMorphOptions o = featureOptions(in);
                const std::vector<LinePair> ls = lines(in, w, h);
                for (const Segment& sg : interpolateLines(ls, t, o.interpolation))
                    FUZZ_CHECK(fuzz::finite(sg.p1) && fuzz::finite(sg.p2));
                FeatureMorph m(a, b, ls, o);
                std::vector<std::uint8_t> f(a.data.size()), wa(f.size()), wb(f.size());
                std::vector<std::uint8_t> f2(f.size()), wa2(f.size()), wb2(f.size());
                m.frameAndWarps(t, f.data(), wa.data(), wb.data());
                m.frame(t, f2.data());
                m.warpA(t, wa2.data());
                m.warpB(t, wb2.data());
                sameBytes(f, f2), sameBytes(wa, wa2), sameBytes(wb, wb2);
                o.simd = !o.simd;
                m.setOptions(o);
                m.frame(t, f2.data());
                sameBytes(f, f2);
                const int y0 = in.count(0, h), y1 = in.count(0, h);
                if (y0 < y1) {
                    std::vector<std::uint8_t> rows(4u * w * (y1 - y0));
                    m.frameRows(t, y0, y1, rows.data());
                    FUZZ_CHECK(std::equal(rows.begin(), rows.end(), f.begin() + 4u * w * y0));
                }
                return;
            }
            case 2: {
                const MeshGrid ga = grid(in, w, h), gb = in.flag() ? ga : grid(in, w, h);
                const MeshGrid mid = interpolateGrid(ga, gb, t);
                FUZZ_CHECK(fuzz::allFinite(mid.points));
                const Image warped = meshWarp(a, ga, gb);
                FUZZ_CHECK(warped.width == w && warped.height == h);
                MeshMorph m(a, b, ga, gb, in.flag());
                std::vector<std::uint8_t> f(a.data.size()), wa(f.size()), wb(f.size()), f2(f.size());
                m.frameAndWarps(t, f.data(), wa.data(), wb.data());
                m.frame(t, f2.data());
                sameBytes(f, f2);
                MeshMorph scalar(a, b, ga, gb, false), lanes(a, b, ga, gb, true);
                std::vector<std::uint8_t> f3(f.size());
                scalar.frame(t, f2.data());
                lanes.frame(t, f3.data());
                sameBytes(f2, f3);
                return;
            }
            default: {
                const std::size_t frames = 1 + in.choice(3);
                std::vector<Image> fa, fb;
                for (std::size_t i = 0; i < frames; ++i) fa.push_back(image(in, w, h)), fb.push_back(image(in, w, h));
                if (in.byte() == 0xFF) fb.pop_back();
                std::vector<LineKey> keys(in.choice(4));
                const std::vector<double> at = in.increasing(keys.size(), in.number());
                const std::vector<LinePair> base = lines(in, w, h);
                for (std::size_t k = 0; k < keys.size(); ++k) {
                    keys[k].frame = at[k];
                    keys[k].lines = base;
                    for (LinePair& l : keys[k].lines) l.b2 += in.vec2();
                    if (in.byte() == 0xFF && !keys[k].lines.empty()) keys[k].lines.pop_back();
                }
                const double f = in.number();
                fuzz::tries([&] {
                    for (const LinePair& l : linesAtFrame(keys, f))
                        FUZZ_CHECK(fuzz::finite(l.a1) && fuzz::finite(l.a2) && fuzz::finite(l.b1) && fuzz::finite(l.b2));
                });
                SequenceMorph sm(fa, fb, keys, featureOptions(in));
                FUZZ_CHECK(sm.frames() == static_cast<int>(frames));
                const int i = in.count(-1, static_cast<int>(frames));
                const Image out = sm.frame(i);
                FUZZ_CHECK(out.width == w && out.height == h && out.data.size() == 4u * w * h);
                return;
            }
        }
    });
}
