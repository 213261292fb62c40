// SPDX-License-Identifier: MIT
// wasm/bindings/morph.cpp: Embind glue for inbetween/morph.hpp.
//
// The JS layer (wasm/js/morph.js) has checked the types and hands over image sizes and their
// bytes (Uint8Array / Uint8ClampedArray), line pairs as a Float64Array of 8 numbers each
// (a1 a2 b1 b2), grids as cols, rows and a Float64Array of 2 numbers per point, option codes
// as ints. Frames leave as a copy: into the caller's typed array (`out`) when given, else a
// fresh Uint8Array. The rules (sizes, lengths, topology) are the core's.
#include "common.hpp"

#include "inbetween/morph.hpp"

namespace inbetween::wasm {
namespace {

using JsFeatureMorph = Owned<FeatureMorph>;
using JsMeshMorph = Owned<MeshMorph>;
using JsSequenceMorph = Owned<SequenceMorph>;

Image toImage(int width, int height, const val& data) {
    Image im;
    im.width = width;
    im.height = height;
    im.data.resize(lengthOf(data));
    if (!im.data.empty())
        val(emscripten::typed_memory_view(im.data.size(), im.data.data())).call<void>("set", data);
    return im;
}

std::vector<LinePair> toLines(const val& flat) {
    const std::vector<double> v = toVector(flat);
    std::vector<LinePair> lines(v.size() / 8);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const double* p = &v[8 * i];
        lines[i] = {{p[0], p[1]}, {p[2], p[3]}, {p[4], p[5]}, {p[6], p[7]}};
    }
    return lines;
}

val fromLines(const std::vector<LinePair>& lines) {
    std::vector<double> v;
    v.reserve(8 * lines.size());
    for (const LinePair& l : lines)
        for (const glm::dvec2& p : {l.a1, l.a2, l.b1, l.b2}) {
            v.push_back(p.x);
            v.push_back(p.y);
        }
    return copyOut(v);
}

val fromSegments(const std::vector<Segment>& segs) {
    std::vector<double> v;
    v.reserve(4 * segs.size());
    for (const Segment& s : segs) {
        v.push_back(s.p1.x);
        v.push_back(s.p1.y);
        v.push_back(s.p2.x);
        v.push_back(s.p2.y);
    }
    return copyOut(v);
}

MeshGrid toGrid(int cols, int rows, const val& flat) {
    const std::vector<double> v = toVector(flat);
    MeshGrid g{cols, rows, std::vector<glm::dvec2>(v.size() / 2)};
    for (std::size_t i = 0; i < g.points.size(); ++i) g.points[i] = {v[2 * i], v[2 * i + 1]};
    return g;
}

val fromGrid(const MeshGrid& g) {
    std::vector<double> v(2 * g.points.size());
    for (std::size_t i = 0; i < g.points.size(); ++i) {
        v[2 * i] = g.points[i].x;
        v[2 * i + 1] = g.points[i].y;
    }
    return copyOut(v);
}

constexpr std::pair<const char*, LineMode> kModes[] = {{"absolute", LineMode::Absolute}, {"relative", LineMode::Relative}};
constexpr std::pair<const char*, LineInterpolation> kInterpolations[] = {
    {"endpoints", LineInterpolation::Endpoints}, {"centerAngleLength", LineInterpolation::CenterAngleLength}};

FeatureMorphOptions toOptions(double a, double b, double p, const val& mode, const val& interpolation, bool simd) {
    FeatureMorphOptions o;
    o.a = a;
    o.b = b;
    o.p = p;
    o.mode = enumArg(mode, "options.mode", kModes);
    o.interpolation = enumArg(interpolation, "options.interpolation", kInterpolations);
    o.simd = simd;
    return o;
}

// The frame buffer shared by every render call (bindings are single-threaded): after the
// first frame of a size no allocation happens per call.
std::vector<std::uint8_t>& frameBuffer(std::size_t n) {
    static std::vector<std::uint8_t> buf;
    if (buf.size() < n) buf.resize(n);
    return buf;
}

val bytesOut(const std::uint8_t* p, std::size_t n, const val& out) {
    const val view(emscripten::typed_memory_view(n, p));
    if (out.isUndefined() || out.isNull()) return view.call<val>("slice");
    out.call<void>("set", view);
    return out;
}

template <class M, class F>
val render(M& m, int width, int height, const val& out, F&& f) {
    const std::size_t n = 4u * static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    std::vector<std::uint8_t>& buf = frameBuffer(n);
    f(m, buf.data());
    return bytesOut(buf.data(), n, out);
}

// which: 0 warpA, 1 warpB, 2 frame (the two-image morphs, FeatureMorph and MeshMorph).
template <class M>
val renderWhich(M& m, int which, double t, const val& out) {
    return render(m, m.width(), m.height(), out, [&](M& mm, std::uint8_t* buf) {
        if (which == 0) mm.warpA(t, buf);
        else if (which == 1) mm.warpB(t, buf);
        else mm.frame(t, buf);
    });
}

// frameAndWarps: three buffers, three copies out ({ frame, warpA, warpB }).
template <class M>
val renderAll(M& m, double t, const val& outF, const val& outA, const val& outB) {
    const std::size_t n = 4u * static_cast<std::size_t>(m.width()) * static_cast<std::size_t>(m.height());
    static std::vector<std::uint8_t> buf;
    if (buf.size() < 3 * n) buf.resize(3 * n);
    m.frameAndWarps(t, buf.data(), buf.data() + n, buf.data() + 2 * n);
    val r = val::object();
    r.set("frame", bytesOut(buf.data(), n, outF));
    r.set("warpA", bytesOut(buf.data() + n, n, outA));
    r.set("warpB", bytesOut(buf.data() + 2 * n, n, outB));
    return r;
}

// ---- feature lines -------------------------------------------------------------------------

JsFeatureMorph jsFeatureMorph(int width, int height, val dataA, val dataB, val lines, double a, double b, double p,
                               val mode, val interpolation, bool simd) {
    return JsFeatureMorph(FeatureMorph(toImage(width, height, dataA), toImage(width, height, dataB), toLines(lines),
                                           toOptions(a, b, p, mode, interpolation, simd)));
}

val featureRender(JsFeatureMorph& self, int which, double t, val out) {
    return renderWhich(self.value, which, t, out);
}
val featureRenderAll(JsFeatureMorph& self, double t, val outF, val outA, val outB) {
    return renderAll(self.value, t, outF, outA, outB);
}
val featureRenderRows(JsFeatureMorph& self, double t, int y0, int y1, val out) {
    FeatureMorph& m = self.value;
    const int rows = std::max(y1 - y0, 0);
    const std::size_t n = 4u * static_cast<std::size_t>(m.width()) * static_cast<std::size_t>(rows);
    std::vector<std::uint8_t>& buf = frameBuffer(n);
    m.frameRows(t, y0, y1, buf.data());
    return bytesOut(buf.data(), n, out);
}
void featureSetLines(JsFeatureMorph& self, val lines) { self.value.setLines(toLines(lines)); }
void featureSetOptions(JsFeatureMorph& self, double a, double b, double p, val mode, val interpolation, bool simd) {
    self.value.setOptions(toOptions(a, b, p, mode, interpolation, simd));
}
val featureLines(const JsFeatureMorph& self) { return fromLines(self.value.lines()); }
val featureLinesAt(const JsFeatureMorph& self, double t) {
    return fromSegments(self.value.linesAt(t));
}
int featureWidth(const JsFeatureMorph& self) { return self.value.width(); }
int featureHeight(const JsFeatureMorph& self) { return self.value.height(); }

// ---- mesh ----------------------------------------------------------------------------------

JsMeshMorph jsMeshMorph(int width, int height, val dataA, val dataB, int colsA, int rowsA, val pointsA, int colsB,
                        int rowsB, val pointsB, bool simd) {
    return JsMeshMorph(MeshMorph(toImage(width, height, dataA), toImage(width, height, dataB),
                                 toGrid(colsA, rowsA, pointsA), toGrid(colsB, rowsB, pointsB), simd));
}
val meshRender(JsMeshMorph& self, int which, double t, val out) {
    return renderWhich(self.value, which, t, out);
}
val meshRenderAll(JsMeshMorph& self, double t, val outF, val outA, val outB) {
    return renderAll(self.value, t, outF, outA, outB);
}
void meshSetGrids(JsMeshMorph& self, int colsA, int rowsA, val pointsA, int colsB, int rowsB, val pointsB) {
    self.value.setGrids(toGrid(colsA, rowsA, pointsA), toGrid(colsB, rowsB, pointsB));
}
val meshGridAt(const JsMeshMorph& self, double t) { return fromGrid(self.value.gridAt(t)); }
int meshWidth(const JsMeshMorph& self) { return self.value.width(); }
int meshHeight(const JsMeshMorph& self) { return self.value.height(); }
val meshRenderColumns(JsMeshMorph& self, double t, int x0, int x1, val out) {
    MeshMorph& m = self.value;
    const std::size_t n = 4u * static_cast<std::size_t>(std::max(x1 - x0, 0)) * static_cast<std::size_t>(m.height());
    std::vector<std::uint8_t>& buf = frameBuffer(n);
    m.frameColumns(t, x0, x1, buf.data());
    return bytesOut(buf.data(), n, out);
}
int meshCols(const JsMeshMorph& self) { return self.value.gridA().cols; }
int meshRows(const JsMeshMorph& self) { return self.value.gridA().rows; }

// ---- sequences -----------------------------------------------------------------------------

// keyFrames: Float64Array of frame indices; keyLines: 8 numbers per pair, pairsPerKey pairs
// per key (a key whose pairs are not all there gets none: the core reports the count).
std::vector<LineKey> toLineKeys(val keyFrames, val keyLines, int pairsPerKey) {
    const std::vector<double> frames = toVector(keyFrames);
    const std::vector<LinePair> all = toLines(keyLines);
    std::vector<LineKey> keys(frames.size());
    const std::size_t per = static_cast<std::size_t>(std::max(pairsPerKey, 0));
    for (std::size_t k = 0; k < keys.size(); ++k) {
        keys[k].frame = frames[k];
        if ((k + 1) * per <= all.size())
            keys[k].lines.assign(all.begin() + static_cast<std::ptrdiff_t>(k * per),
                                 all.begin() + static_cast<std::ptrdiff_t>((k + 1) * per));
    }
    return keys;
}

// framesA / framesB: JS arrays of byte arrays (one per frame, width x height each); keyFrames:
// Float64Array of frame indices; keyLines: 8 numbers per pair, pairsPerKey pairs per key.
JsSequenceMorph jsSequenceMorph(int width, int height, val framesA, val framesB, val keyFrames, val keyLines,
                                 int pairsPerKey, double a, double b, double p, val mode, val interpolation, bool simd) {
    std::vector<Image> fa, fb;
    for (std::size_t i = 0; i < lengthOf(framesA); ++i) fa.push_back(toImage(width, height, framesA[i]));
    for (std::size_t i = 0; i < lengthOf(framesB); ++i) fb.push_back(toImage(width, height, framesB[i]));
    std::vector<LineKey> keys = toLineKeys(keyFrames, keyLines, pairsPerKey);
    return JsSequenceMorph(
        SequenceMorph(std::move(fa), std::move(fb), std::move(keys), toOptions(a, b, p, mode, interpolation, simd)));
}
val sequenceRender(JsSequenceMorph& self, int i, double t, bool defaultT, val out) {
    SequenceMorph& m = self.value;
    return render(m, m.width(), m.height(), out, [&](SequenceMorph& mm, std::uint8_t* buf) {
        const double tt = defaultT ? (mm.frames() > 1 ? static_cast<double>(i) / (mm.frames() - 1) : 0.0) : t;
        mm.frame(i, tt, buf);
    });
}
val sequenceRenderRows(JsSequenceMorph& self, int i, double t, bool defaultT, int y0, int y1, val out) {
    SequenceMorph& m = self.value;
    const double tt = defaultT ? (m.frames() > 1 ? static_cast<double>(i) / (m.frames() - 1) : 0.0) : t;
    const int rows = std::max(y1 - y0, 0);
    const std::size_t n = 4u * static_cast<std::size_t>(m.width()) * static_cast<std::size_t>(rows);
    std::vector<std::uint8_t>& buf = frameBuffer(n);
    m.frameRows(i, tt, y0, y1, buf.data());
    return bytesOut(buf.data(), n, out);
}
val sequenceLinesAt(const JsSequenceMorph& self, int i) { return fromLines(self.value.linesAt(i)); }
int sequenceFrames(const JsSequenceMorph& self) { return self.value.frames(); }
int sequenceWidth(const JsSequenceMorph& self) { return self.value.width(); }
int sequenceHeight(const JsSequenceMorph& self) { return self.value.height(); }

// ---- free functions ------------------------------------------------------------------------

val jsMorphGrid(int width, int height, int cols, int rows) {
    return fromGrid(regularGrid(width, height, cols, rows));
}
val jsCrossDissolve(int width, int height, val dataA, val dataB, int widthB, int heightB, double t) {
    const Image r = crossDissolve(toImage(width, height, dataA), toImage(widthB, heightB, dataB), t);
    return val(emscripten::typed_memory_view(r.data.size(), r.data.data())).call<val>("slice");
}
val jsSampleBilinear(int width, int height, val data, double x, double y) {
    const glm::vec4 c = sampleBilinear(toImage(width, height, data), x, y);
    val a = val::array();
    for (int k = 0; k < 4; ++k) a.set(k, static_cast<double>(c[k]));
    return a;
}
val jsInterpolateLines(val lines, double t, val interpolation) {
    return fromSegments(interpolateLines(toLines(lines), t, enumArg(interpolation, "options.interpolation", kInterpolations)));
}
val jsLinesAtFrame(val keyFrames, val keyLines, int pairsPerKey, double f) {
    std::vector<LineKey> keys = toLineKeys(keyFrames, keyLines, pairsPerKey);
    return fromLines(linesAtFrame(keys, f));
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_morph) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_CLASS(JsFeatureMorph, "FeatureMorph")
        .method<&featureRender>("render")
        .method<&featureRenderRows>("renderRows")
        .method<&featureRenderAll>("renderAll")
        .method<&featureSetLines>("setLines")
        .method<&featureSetOptions>("setOptions")
        .method<&featureLines>("lines")
        .method<&featureLinesAt>("linesAt")
        .method<&featureWidth>("width")
        .method<&featureHeight>("height");
    IB_CLASS(JsMeshMorph, "MeshMorph")
        .method<&meshRender>("render")
        .method<&meshRenderAll>("renderAll")
        .method<&meshSetGrids>("setGrids")
        .method<&meshGridAt>("gridAt")
        .method<&meshRenderColumns>("renderColumns", "frameColumns")
        .method<&meshWidth>("width")
        .method<&meshHeight>("height")
        .method<&meshCols>("cols")
        .method<&meshRows>("rows");
    IB_CLASS(JsSequenceMorph, "SequenceMorph")
        .method<&sequenceRender>("render", "frame")
        .method<&sequenceRenderRows>("renderRows", "frameRows")
        .method<&sequenceLinesAt>("linesAt")
        .method<&sequenceFrames>("frames")
        .method<&sequenceWidth>("width")
        .method<&sequenceHeight>("height");

    IB_FUNCTION("featureMorph", jsFeatureMorph);
    IB_FUNCTION("meshMorph", jsMeshMorph);
    IB_FUNCTION("sequenceMorph", jsSequenceMorph);
    IB_FUNCTION("morphGrid", jsMorphGrid);
    IB_FUNCTION_AS("morphCrossDissolve", jsCrossDissolve, "crossDissolve");
    IB_FUNCTION_AS("morphSampleBilinear", jsSampleBilinear, "sampleBilinear");
    IB_FUNCTION_AS("morphInterpolateLines", jsInterpolateLines, "interpolateLines");
    IB_FUNCTION_AS("morphLinesAtFrame", jsLinesAtFrame, "linesAtFrame");
}
