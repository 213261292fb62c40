// SPDX-License-Identifier: MIT
// wasm/bindings/smoothing.cpp: Embind glue for inbetween/smoothing.hpp.
//
// The JS layer (wasm/js/smoothing.js) has checked types and option names and hands over the
// points as one interleaved Float64Array with its dim (1, 2 or 3), enum choices as their
// index in the C++ enum order, and `times` as a Float64Array (empty: uniform). Results leave
// as fresh Float64Arrays (weights: indices as an Int32Array), or into the caller's `out`
// (checked in JS to be a Float64Array long enough; it may even be the input, which has been
// copied into the heap first).
#include "common.hpp"

#include "inbetween/smoothing.hpp"

#include <algorithm>

namespace inbetween::wasm {
namespace {

// Reused between calls, so a per-frame call on a large signal allocates nothing new.
struct Buffers {
    std::vector<double> in, out;
};
Buffers& buffers() {
    static Buffers b;
    return b;
}

std::size_t pointCount(const std::vector<double>& flat, int dim) {
    return dim >= 1 && dim <= 3 ? flat.size() / static_cast<std::size_t>(dim) : 0;
}

val jsSmoothLinear(val points, int dim, int iterations, bool closed, val out) {
    Buffers& b = buffers();
    copyIn(points, b.in);
    const std::size_t n = pointCount(b.in, dim);
    b.out.resize(b.in.size());
    LinearSmoothing o;
    o.iterations = iterations;
    o.closed = closed;
    smoothLinear(b.in.data(), n, dim, b.out.data(), o);
    return copyOut(b.out.data(), b.in.size(), out);
}

// ends: 0 parabolic, 1 fixed (SmoothingEnds order).
constexpr std::pair<const char*, SmoothingEnds> kEnds[] = {{"parabolic", SmoothingEnds::Parabolic},
                                                            {"fixed", SmoothingEnds::Fixed}};
constexpr std::pair<const char*, SmoothingKernel> kKernels[] = {
    {"box", SmoothingKernel::Box}, {"tent", SmoothingKernel::Tent}, {"gaussian", SmoothingKernel::Gaussian}};
constexpr std::pair<const char*, SmoothingEdges> kEdges[] = {
    {"clamp", SmoothingEdges::Clamp}, {"reflect", SmoothingEdges::Reflect}, {"shrink", SmoothingEdges::Shrink}};

val jsSmoothCubic(val points, int dim, val ends, int iterations, bool closed, val times, double period, val out) {
    Buffers& b = buffers();
    copyIn(points, b.in);
    const std::size_t n = pointCount(b.in, dim);
    b.out.resize(b.in.size());
    CubicSmoothing o;
    o.ends = enumArg(ends, "options.ends", kEnds);
    o.iterations = iterations;
    o.closed = closed;
    o.times = toVector(times);
    o.period = period;
    smoothCubic(b.in.data(), n, dim, b.out.data(), o);
    return copyOut(b.out.data(), b.in.size(), out);
}

ConvolutionSmoothing convOptions(const val& kernel, double width, const val& times, const val& edges, bool closed,
                                 double period) {
    ConvolutionSmoothing o;
    o.kernel = enumArg(kernel, "options.kernel", kKernels);
    o.width = width;
    o.times = toVector(times);
    o.edges = enumArg(edges, "options.edges", kEdges);
    o.closed = closed;
    o.period = period;
    return o;
}

val jsSmoothConvolve(val points, int dim, val kernel, double width, val times, val edges, bool closed, double period,
                     val out) {
    Buffers& b = buffers();
    copyIn(points, b.in);
    const std::size_t n = pointCount(b.in, dim);
    b.out.resize(b.in.size());
    const ConvolutionSmoothing o = convOptions(kernel, width, times, edges, closed, period);
    smoothConvolve(b.in.data(), n, dim, b.out.data(), o);
    return copyOut(b.out.data(), b.in.size(), out);
}

// g(u) (integral = false) or G(u) (integral = true) at every u.
val jsSmoothingKernel(val kernel, double width, val us, bool integral) {
    const std::vector<double> u = toVector(us);
    std::vector<double> v(u.size());
    const SmoothingKernel k = enumArg(kernel, "kernel", kKernels);
    for (std::size_t i = 0; i < u.size(); ++i)
        v[i] = integral ? kernelIntegral(k, width, u[i]) : kernelValue(k, width, u[i]);
    if (u.empty()) (void)kernelValue(k, width, 0.0);  // still check the kernel and width
    return copyOut(v);
}

val jsSmoothingWeights(double count, double index, val kernel, double width, val times, val edges, bool closed,
                       double period) {
    const ConvolutionSmoothing o = convOptions(kernel, width, times, edges, closed, period);
    const StepWeights w = convolutionWeights(static_cast<std::size_t>(count), static_cast<std::size_t>(index), o);
    std::vector<int> idx(w.indices.begin(), w.indices.end());
    val result = val::object();
    result.set("indices", val(emscripten::typed_memory_view(idx.size(), idx.data())).call<val>("slice"));
    result.set("weights", copyOut(w.weights));
    return result;
}

val jsSmoothingSteps(double count, val times, bool closed, double period) {
    return copyOut(stepEdges(static_cast<std::size_t>(count), toVector(times), closed, period));
}

}  // namespace
}  // namespace inbetween::wasm

EMSCRIPTEN_BINDINGS(inbetween_smoothing) {
    using namespace emscripten;
    using namespace inbetween::wasm;

    IB_FUNCTION("smoothLinear", jsSmoothLinear);
    IB_FUNCTION("smoothCubic", jsSmoothCubic);
    IB_FUNCTION("smoothConvolve", jsSmoothConvolve);
    IB_FUNCTION("smoothingKernel", jsSmoothingKernel);
    IB_FUNCTION("smoothingWeights", jsSmoothingWeights);
    IB_FUNCTION("smoothingSteps", jsSmoothingSteps);
}
