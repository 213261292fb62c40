// SPDX-License-Identifier: MIT
// Image morphing (inbetween/morph.hpp): image checks, bilinear sampling, cross-dissolve and
// sequences (Fig. 109). The feature-line morph is in morph_feature.cpp, the mesh warp in
// morph_mesh.cpp.
#include "inbetween/morph.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "morph_internal.hpp"
#include "parallel.hpp"

namespace inbetween {

using namespace morphing;  // the shared checks and pixel helpers

// ---- images --------------------------------------------------------------------------------

void checkImage(const Image& image, const char* fn, const char* arg) {
    if (image.width <= 0 || image.height <= 0)
        fail(fn, ": ", arg, " must not be empty (got ", image.width, " x ", image.height, ")");
    if (image.width > kMaxImageSide || image.height > kMaxImageSide)
        fail(fn, ": ", arg, " must be at most ", kMaxImageSide, " pixels wide and high (got ", image.width, " x ",
             image.height, ")");
    const std::size_t need = 4u * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (image.data.size() != need)
        fail(fn, ": ", arg, ".data must hold 4 * width * height = ", need, " bytes (got ", image.data.size(), ")");
}

glm::vec4 sampleBilinear(const Image& image, double x, double y) {
    const char* fn = "sampleBilinear";
    checkImage(image, fn, "image");
    detail::requireFinite(x, fn, "x");
    detail::requireFinite(y, fn, "y");
    // Same arithmetic as the kernels, on the bytes.
    const int w = image.width, h = image.height;
    const double cx = std::min(std::max(x, 0.0), static_cast<double>(w - 1));
    const double cy = std::min(std::max(y, 0.0), static_cast<double>(h - 1));
    int x0 = static_cast<int>(cx), y0 = static_cast<int>(cy);
    if (x0 > w - 2) x0 = std::max(w - 2, 0);
    if (y0 > h - 2) y0 = std::max(h - 2, 0);
    const int x1 = w > 1 ? x0 + 1 : x0, y1 = h > 1 ? y0 + 1 : y0;
    const float fx = static_cast<float>(cx - x0), fy = static_cast<float>(cy - y0);
    glm::vec4 out;
    auto at = [&](int xx, int yy, int c) {
        return static_cast<float>(image.data[4 * (static_cast<std::size_t>(yy) * w + xx) + c]);
    };
    for (int c = 0; c < 4; ++c) {
        const float top = at(x0, y0, c) + fx * (at(x1, y0, c) - at(x0, y0, c));
        const float bot = at(x0, y1, c) + fx * (at(x1, y1, c) - at(x0, y1, c));
        out[c] = top + fy * (bot - top);
    }
    return out;
}

Image crossDissolve(const Image& a, const Image& b, double t) {
    const char* fn = "crossDissolve";
    checkImage(a, fn, "a");
    checkImage(b, fn, "b");
    checkSameSize(a, b, fn, "a", "b");
    requireT(t, fn);
    Image out{a.width, a.height, std::vector<std::uint8_t>(a.data.size())};
    const float s = static_cast<float>(1.0 - t), u = static_cast<float>(t);
    // Each byte on its own, in parts of 64 KiB (16384 pixels) across the pool.
    detail::parallel_for(a.data.size(), 65536, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            out.data[i] = toByte(s * static_cast<float>(a.data[i]) + u * static_cast<float>(b.data[i]));
    });
    return out;
}

// ---- sequences (Fig. 109) ------------------------------------------------------------------

namespace {
void checkKeys(const std::vector<LineKey>& keys, const char* fn) {
    if (keys.empty()) fail(fn, ": keys needs at least 1 key (got 0)");
    for (std::size_t i = 0; i < keys.size(); ++i) {
        detail::requireFinite(keys[i].frame, fn, "keys[].frame");
        if (i > 0 && !(keys[i].frame > keys[i - 1].frame))
            fail(fn, ": keys[", i, "].frame must be greater than keys[", i - 1, "].frame (got ", keys[i].frame,
                 " after ", keys[i - 1].frame, ")");
        if (keys[i].lines.size() != keys[0].lines.size())
            fail(fn, ": keys[", i, "].lines must have as many line pairs as keys[0].lines (", keys[0].lines.size(),
                 "), got ", keys[i].lines.size());
        const std::string arg = "keys[" + std::to_string(i) + "].lines";
        checkLines(keys[i].lines, fn, arg.c_str());
    }
}
}  // namespace

std::vector<LinePair> linesAtFrame(const std::vector<LineKey>& keys, double f) {
    const char* fn = "linesAtFrame";
    checkKeys(keys, fn);
    detail::requireFinite(f, fn, "frame");
    if (f <= keys.front().frame) return keys.front().lines;
    if (f >= keys.back().frame) return keys.back().lines;
    std::size_t k = 0;
    while (k + 1 < keys.size() && keys[k + 1].frame < f) ++k;
    const LineKey &k0 = keys[k], &k1 = keys[k + 1];
    const double s = (f - k0.frame) / (k1.frame - k0.frame);
    std::vector<LinePair> out(k0.lines.size());
    auto mix = [s](const glm::dvec2& p, const glm::dvec2& q) { return p + (q - p) * s; };
    for (std::size_t i = 0; i < out.size(); ++i) {
        const LinePair &p = k0.lines[i], &q = k1.lines[i];
        out[i] = {mix(p.a1, q.a1), mix(p.a2, q.a2), mix(p.b1, q.b1), mix(p.b2, q.b2)};
        // Lerped endpoints of two valid lines can meet; keep such a frame valid.
        if (!(glm::length(out[i].a2 - out[i].a1) > kMinLength) || !(glm::length(out[i].b2 - out[i].b1) > kMinLength))
            out[i] = s < 0.5 ? p : q;
    }
    return out;
}

SequenceMorph::SequenceMorph(std::vector<Image> framesA, std::vector<Image> framesB, std::vector<LineKey> keys,
                             const FeatureMorphOptions& options) {
    const char* fn = "sequenceMorph";
    if (framesA.empty()) fail(fn, ": framesA needs at least 1 image (got 0)");
    if (framesB.size() != framesA.size())
        fail(fn, ": framesB must have as many images as framesA (", framesA.size(), "), got ", framesB.size());
    for (std::size_t i = 0; i < framesA.size(); ++i) {
        const std::string an = "framesA[" + std::to_string(i) + "]", bn = "framesB[" + std::to_string(i) + "]";
        checkImage(framesA[i], fn, an.c_str());
        checkImage(framesB[i], fn, bn.c_str());
        checkSameSize(framesA[0], framesA[i], fn, "framesA[0]", an.c_str());
        checkSameSize(framesA[0], framesB[i], fn, "framesA[0]", bn.c_str());
    }
    checkKeys(keys, fn);
    checkOptions(options, fn);
    a_ = std::move(framesA);
    b_ = std::move(framesB);
    keys_ = std::move(keys);
    options_ = options;
}
SequenceMorph::SequenceMorph(SequenceMorph&&) noexcept = default;
SequenceMorph& SequenceMorph::operator=(SequenceMorph&&) noexcept = default;
SequenceMorph::~SequenceMorph() = default;

int SequenceMorph::frames() const { return static_cast<int>(a_.size()); }
int SequenceMorph::width() const { return a_[0].width; }
int SequenceMorph::height() const { return a_[0].height; }

std::vector<LinePair> SequenceMorph::linesAt(int i) const {
    if (i < 0 || i >= frames()) fail("SequenceMorph.linesAt: i must be in [0, ", frames() - 1, "] (got ", i, ")");
    return linesAtFrame(keys_, i);
}

FeatureMorph& SequenceMorph::morphAt(int i, double t, const char* fn) {
    if (i < 0 || i >= frames()) fail(fn, ": i must be in [0, ", frames() - 1, "] (got ", i, ")");
    requireT(t, fn);
    if (current_ != i || !morph_) {
        morph_ = std::make_unique<FeatureMorph>(a_[i], b_[i], linesAtFrame(keys_, i), options_);
        current_ = i;
    }
    return *morph_;
}
void SequenceMorph::frame(int i, double t, std::uint8_t* out) { morphAt(i, t, "SequenceMorph.frame").frame(t, out); }
void SequenceMorph::frameRows(int i, double t, int y0, int y1, std::uint8_t* out) {
    const char* fn = "SequenceMorph.frameRows";
    if (!(y0 >= 0 && y0 < y1 && y1 <= height()))
        fail(fn, ": rows must satisfy 0 <= y0 < y1 <= height = ", height(), " (got ", y0, ", ", y1, ")");
    morphAt(i, t, fn).frameRows(t, y0, y1, out);
}
Image SequenceMorph::frame(int i, double t) {
    return renderedImage(width(), height(), [&](std::uint8_t* o) { frame(i, t, o); });
}
Image SequenceMorph::frame(int i) { return frame(i, frames() > 1 ? static_cast<double>(i) / (frames() - 1) : 0.0); }

}  // namespace inbetween
