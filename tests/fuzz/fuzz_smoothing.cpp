// fuzz_smoothing: linear, cubic and convolution smoothing of 1D to 3D data (open, closed,
// uniform or with times and a period), the kernels and the convolution weights.
// Checks on a normal return: outputs finite; linear and convolution smoothing are convex
// combinations of the data (documented non-negative weights summing to 1), so every output
// coordinate lies within the data's range; the weights are positive and sum to 1; the
// kernel integral runs from 0 to 1.
#include <algorithm>
#include <cmath>

#include "fuzz.hpp"
#include "inbetween/smoothing.hpp"

using namespace inbetween;

namespace {

void checkInRange(const std::vector<double>& data, int dim, const std::vector<double>& out) {
    for (int d = 0; d < dim; ++d) {
        double lo = HUGE_VAL, hi = -HUGE_VAL;
        for (std::size_t i = d; i < data.size(); i += dim) lo = std::min(lo, data[i]), hi = std::max(hi, data[i]);
        const double tol = 1e-12 * std::max(std::fabs(lo), std::fabs(hi));
        for (std::size_t i = d; i < out.size(); i += dim) FUZZ_CHECK(out[i] >= lo - tol && out[i] <= hi + tol);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return fuzz::run([&] {
        fuzz::Input in(data, size);
        const int method = static_cast<int>(in.choice(4));
        const int dim = in.byte() == 0xFF ? in.count(-1, 5) : 1 + static_cast<int>(in.choice(3));
        const std::size_t count = in.choice(200);
        const std::vector<double> values = in.numbers(count * static_cast<std::size_t>(std::max(dim, 1)));
        std::vector<double> out(values.size());
        const bool closed = in.flag();
        std::vector<double> times;
        if (in.flag()) times = in.increasing(count + (in.byte() == 0xFF ? 1 : 0), in.number());
        const double period = in.flag() ? 0.0 : in.number();
        switch (method) {
            case 0: {
                LinearSmoothing o;
                o.iterations = in.wild(0, 100000, 40);
                o.closed = closed;
                smoothLinear(values.data(), count, dim, out.data(), o);
                FUZZ_CHECK(fuzz::allFinite(out));
                checkInRange(values, dim, out);
                return;
            }
            case 1: {
                CubicSmoothing o;
                o.ends = static_cast<SmoothingEnds>(in.choice(2));
                o.iterations = in.wild(0, 100000, 40);
                o.closed = closed;
                o.times = times;
                o.period = period;
                smoothCubic(values.data(), count, dim, out.data(), o);
                FUZZ_CHECK(fuzz::allFinite(out));
                return;
            }
            case 2: {
                ConvolutionSmoothing o;
                o.kernel = static_cast<SmoothingKernel>(in.choice(3));
                o.width = in.positive();
                o.times = times;
                o.edges = static_cast<SmoothingEdges>(in.choice(3));
                o.closed = closed;
                o.period = period;
                smoothConvolve(values.data(), count, dim, out.data(), o);
                FUZZ_CHECK(fuzz::allFinite(out));
                checkInRange(values, dim, out);
                const std::size_t index = in.choice(count + 2);
                fuzz::tries([&] {
                    const StepWeights w = convolutionWeights(count, index, o);
                    FUZZ_CHECK(w.indices.size() == w.weights.size() && !w.weights.empty());
                    double sum = 0.0;
                    for (std::size_t k = 0; k < w.weights.size(); ++k) {
                        FUZZ_CHECK(w.indices[k] < count && w.weights[k] > 0.0);
                        if (k > 0) FUZZ_CHECK(w.indices[k] > w.indices[k - 1]);
                        sum += w.weights[k];
                    }
                    FUZZ_CHECK(std::fabs(sum - 1.0) <= 1e-9);
                });
                fuzz::tries([&] {
                    const std::vector<double> e = stepEdges(count, times, closed, period);
                    FUZZ_CHECK(e.size() == count + 1 && fuzz::allFinite(e));
                    for (std::size_t k = 1; k < e.size(); ++k) FUZZ_CHECK(e[k] > e[k - 1]);
                });
                return;
            }
            default: {
                const auto kernel = static_cast<SmoothingKernel>(in.choice(3));
                const double width = in.positive(), u = in.number();
                const double g = kernelValue(kernel, width, u);
                FUZZ_CHECK(std::isfinite(g) && g >= 0.0);
                const double G = kernelIntegral(kernel, width, u);
                FUZZ_CHECK(std::isfinite(G) && G >= 0.0 && G <= 1.0 + 1e-12);
                FUZZ_CHECK(kernelIntegral(kernel, width, -width) <= 1e-12);
                FUZZ_CHECK(std::fabs(kernelIntegral(kernel, width, width) - 1.0) <= 1e-12);
                return;
            }
        }
    });
}
