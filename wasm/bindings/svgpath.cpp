// SPDX-License-Identifier: MIT
// wasm/bindings/svgpath.cpp: Embind glue for inbetween/svgpath.hpp.
//
// parseSvgPath returns every subpath in four flat arrays (all points interleaved x, y; all
// segment degrees; per subpath the index of its first segment, and its closed flag) that
// wasm/js/svgpath.js cuts into one object per subpath with views, so a path of many subpaths
// crosses the boundary in four copies. fromSvgPath and easeFromSvgPath return the Curve and
// Ease handles bound in curves.cpp and easing.cpp.
#include "common.hpp"

#include "inbetween/svgpath.hpp"

namespace inbetween::wasm {
namespace {

using JsCurve = Owned<Curve>;
using JsEase = Owned<Ease>;

SvgPathOptions pathOptions(double arcTolerance) {
    SvgPathOptions o;
    o.arcTolerance = arcTolerance;
    return o;
}

val flat(const std::vector<SvgSubpath>& subpaths) {
    std::size_t points = 0, segments = 0;
    for (const SvgSubpath& sp : subpaths) {
        points += sp.points.size();
        segments += sp.degrees.size();
    }
    std::vector<double> xy;
    xy.reserve(2 * points);
    std::vector<unsigned char> degrees;
    degrees.reserve(segments);
    std::vector<std::uint32_t> firstSegment;
    std::vector<unsigned char> closed;
    for (const SvgSubpath& sp : subpaths) {
        firstSegment.push_back(static_cast<std::uint32_t>(degrees.size()));
        closed.push_back(sp.closed ? 1 : 0);
        for (const glm::dvec2& p : sp.points) {
            xy.push_back(p.x);
            xy.push_back(p.y);
        }
        degrees.insert(degrees.end(), sp.degrees.begin(), sp.degrees.end());
    }
    firstSegment.push_back(static_cast<std::uint32_t>(degrees.size()));
    val out = val::object();
    out.set("points", copyOut(xy));
    out.set("degrees", val(emscripten::typed_memory_view(degrees.size(), degrees.data())).call<val>("slice"));
    out.set("firstSegment", val(emscripten::typed_memory_view(firstSegment.size(), firstSegment.data())).call<val>("slice"));
    out.set("closed", val(emscripten::typed_memory_view(closed.size(), closed.data())).call<val>("slice"));
    return out;
}

val parse(val d, double arcTolerance) {
    return flat(parseSvgPath(d.as<std::string>(), pathOptions(arcTolerance)));
}

JsCurve curveFromPath(val d, int index, double arcTolerance) {
    return JsCurve(fromSvgPath(d.as<std::string>(), index, pathOptions(arcTolerance)));
}

JsEase easeFromPath(val d, double arcTolerance) {
    return JsEase(easeFromSvgPath(d.as<std::string>(), pathOptions(arcTolerance)));
}

// Every subpath with segments as a polygon: { flats: [Float64Array], closed: [bool] }.
val polygons(val d, double flatness) {
    const std::vector<SvgSubpath> all = parseSvgPath(d.as<std::string>());
    double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
    for (const SvgSubpath& sp : all)
        for (const glm::dvec2& p : sp.points)
            for (int k = 0; k < 2; ++k) {
                lo[k] = std::min(lo[k], p[k]);
                hi[k] = std::max(hi[k], p[k]);
            }
    const double size = std::max(hi[0] - lo[0], hi[1] - lo[1]);
    val flats = val::array(), closed = val::array();
    int i = 0;
    for (const SvgSubpath& sp : all) {
        if (sp.degrees.empty()) continue;
        const std::vector<glm::dvec2> poly = flattenSvgSubpath(sp, flatness * (size > 0 ? size : 1.0));
        std::vector<double> xy(2 * poly.size());
        for (std::size_t j = 0; j < poly.size(); ++j) {
            xy[2 * j] = poly[j].x;
            xy[2 * j + 1] = poly[j].y;
        }
        flats.set(i, copyOut(xy));
        closed.set(i, sp.closed);
        ++i;
    }
    val out = val::object();
    out.set("flats", flats);
    out.set("closed", closed);
    return out;
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_svgpath) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    // nullptr: the core's messages keep their own function names (parseSvgPath, fromSvgPath,
    // easeFromSvgPath are the JS names too; svgPathPolygons serves several shape functions).
    IB_FUNCTION_AS("parseSvgPath", parse, nullptr);
    IB_FUNCTION_AS("fromSvgPath", curveFromPath, nullptr);
    IB_FUNCTION_AS("easeFromSvgPath", easeFromPath, nullptr);
    IB_FUNCTION_AS("svgPathPolygons", polygons, nullptr);
}
