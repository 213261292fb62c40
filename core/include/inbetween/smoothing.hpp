// SPDX-License-Identifier: MIT
// inbetween/smoothing.hpp: smoothing sampled data (a 1D signal, or a 2D / 3D polyline such
// as a digitized or motion-captured path), open or closed (the last point joins the first).
//
// Three families, all in double precision, never modifying the input:
// - Linear averaging (EQ 59, Fig. 63): P'_i = (P_{i-1} + 2 P_i + P_{i+1}) / 4, iterated.
//   Open data keeps its two end points (they have one neighbour only).
// - Cubic smoothing (EQ 60-62, Figs. 64-65): the cubic through P_{i-2}, P_{i-1}, P_{i+1},
//   P_{i+2} (EQ 61 puts them at u = 0, 1/4, 3/4, 1) evaluated at P_i's parameter (u = 1/2)
//   gives the estimate E_i = (-P_{i-2} + 4 P_{i-1} + 4 P_{i+1} - P_{i+2}) / 6, and the new
//   point is the average (P_i + E_i) / 2. With `times` the cubic is fitted at those times
//   instead (Lagrange form), so non-uniform samples of a cubic are reproduced too.
//   Open ends (Figs. 66-68): the next-to-end point P_1 is estimated by the parabola through
//   P_0, P_2, P_3 (Fig. 67: P_2 + (P_0 - P_3) / 3 for uniform spacing) and averaged with
//   P_1, in both end modes. Ends::Parabolic also smooths the end point P_0 with the
//   parabola through P_1, P_2, P_3 extrapolated to P_0's parameter (3 P_1 - 3 P_2 + P_3)
//   averaged with P_0 (Fig. 68a); Ends::Fixed leaves P_0 unsmoothed (Fig. 68b). The same
//   at the other end. Each iteration computes every estimate from the previous iteration.
// - Convolution (EQ 63, Figs. 69-72): the data points define a step function (Fig. 70):
//   sample j holds its value over the interval between the midpoints to its neighbours
//   (half a spacing beyond the ends); the smoothed value at sample i is the integral of
//   that step function against a kernel g centred on t_i, i.e. each sample's value weighted
//   by the area of the kernel over its step (Fig. 72: the tent of width 1 over unit steps
//   gives 1/8, 3/4, 1/8). The kernel is normalized (integrates to 1) with support
//   [-width, width]: `width` is the HALF-width s of EQ 63, in the units of the abscissa
//   (sample steps when `times` is not given). Kernels (Fig. 71):
//     box:      g(u) = 1 / (2 s)
//     tent:     g(u) = (s - |u|) / s^2
//     gaussian: sigma = s / 3, truncated at |u| = s (3 sigma) and renormalized:
//               g(u) = exp(-u^2 / (2 sigma^2)) / (sigma sqrt(2 pi) erf(3 / sqrt 2)).
//   Samples are uniform (t_i = i) or at strictly increasing `times` whose neighbours' midpoint
//   lies strictly between them (not one ulp apart: each step needs a width). Edges of open data:
//     clamp:   the step function continues with the end values (the kernel's area beyond
//              an end goes to the end sample);
//     reflect: the step function is mirrored about the outer edges of the end steps
//              (half-sample symmetric: step -1 is step 0, step -2 is step 1, ...);
//     shrink:  the kernel is cut at the edges and the weights renormalized to sum to 1.
//   Closed data is periodic: uniform with period n; with times the period is `period`
//   (default: t_{n-1} - t_0 plus the mean spacing).
//   Cost O(n * (taps)) with taps = steps under the kernel; uniform samples use weights
//   computed once (interior) and a vectorizable loop.
//
// Every smoothed point is an affine combination of the data (weights summing to 1), so all
// three methods keep a straight line straight (points stay on the line) and constants
// constant; the linear and convolution weights are also non-negative (no overshoot), the
// cubic estimate's are not (-1/6 on the outer neighbours).
// Inputs are interleaved: `count` points of `dim` numbers (x0 [y0 [z0]] x1 ...); GLM
// overloads are given for 2D and 3D and a std::vector<double> overload for 1D signals.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

#include "inbetween/errors.hpp"

namespace inbetween {

enum class SmoothingEnds { Parabolic, Fixed };
// Kernel half-widths accepted (a kernel's height is about 1 / width).
inline constexpr double kMinKernelWidth = 1e-100;
inline constexpr double kMaxKernelWidth = 1e100;

enum class SmoothingKernel { Box, Tent, Gaussian };
enum class SmoothingEdges { Clamp, Reflect, Shrink };

struct LinearSmoothing {
    int iterations = 1;  // 0 .. 100000 (0 returns a copy)
    bool closed = false;
};

struct CubicSmoothing {
    SmoothingEnds ends = SmoothingEnds::Parabolic;  // open data only
    int iterations = 1;                             // 0 .. 100000
    bool closed = false;
    std::vector<double> times;  // empty: uniform; else one per point, strictly increasing
    double period = 0.0;        // closed with times: > t_{n-1} - t_0; 0 = default
};

struct ConvolutionSmoothing {
    SmoothingKernel kernel = SmoothingKernel::Gaussian;
    double width = 3.0;  // half-width s > 0 (Gaussian: sigma = s / 3, i.e. 1 sample step)
    std::vector<double> times;  // empty: uniform; else one per point, strictly increasing
    SmoothingEdges edges = SmoothingEdges::Clamp;  // open data only
    bool closed = false;
    double period = 0.0;  // closed with times: > t_{n-1} - t_0; 0 = default
};

// ---- linear (EQ 59): at least 3 points ------------------------------------------------------
// Flat: data and out hold count * dim numbers (dim 1, 2 or 3); out must not overlap data.
void smoothLinear(const double* data, std::size_t count, int dim, double* out,
                  const LinearSmoothing& options = {});
std::vector<double> smoothLinear(const std::vector<double>& signal, const LinearSmoothing& options = {});
std::vector<glm::dvec2> smoothLinear(const std::vector<glm::dvec2>& points, const LinearSmoothing& options = {});
std::vector<glm::dvec3> smoothLinear(const std::vector<glm::dvec3>& points, const LinearSmoothing& options = {});

// ---- cubic (EQ 60-62, parabolic ends Figs. 66-68): at least 5 points -------------------------
void smoothCubic(const double* data, std::size_t count, int dim, double* out,
                 const CubicSmoothing& options = {});
std::vector<double> smoothCubic(const std::vector<double>& signal, const CubicSmoothing& options = {});
std::vector<glm::dvec2> smoothCubic(const std::vector<glm::dvec2>& points, const CubicSmoothing& options = {});
std::vector<glm::dvec3> smoothCubic(const std::vector<glm::dvec3>& points, const CubicSmoothing& options = {});

// ---- convolution (EQ 63, Figs. 69-72): at least 2 points --------------------------------------
void smoothConvolve(const double* data, std::size_t count, int dim, double* out,
                    const ConvolutionSmoothing& options = {});
std::vector<double> smoothConvolve(const std::vector<double>& signal, const ConvolutionSmoothing& options = {});
std::vector<glm::dvec2> smoothConvolve(const std::vector<glm::dvec2>& points,
                                       const ConvolutionSmoothing& options = {});
std::vector<glm::dvec3> smoothConvolve(const std::vector<glm::dvec3>& points,
                                       const ConvolutionSmoothing& options = {});

// ---- the kernels and weights, for plots and checks ----------------------------------------
// g(u): the normalized kernel of half-width `width` (0 outside [-width, width]).
double kernelValue(SmoothingKernel kernel, double width, double u);
// G(u) = integral of g from -width to u (0 below -width, 1 above width).
double kernelIntegral(SmoothingKernel kernel, double width, double u);

// The step function's interval edges: count + 1 increasing numbers, step j = [e_j, e_{j+1}]
// (uniform: j - 1/2; with times: midpoints, half a spacing beyond the ends; closed: the
// last step reaches e_0 + period).
std::vector<double> stepEdges(std::size_t count, const std::vector<double>& times = {},
                              bool closed = false, double period = 0.0);

// The weight each data sample gets in smoothConvolve's value at sample `index` (Fig. 72c),
// after the edge rule (clamped, reflected and wrapped-around areas added to the sample they
// come from): indices increasing, weights > 0, summing to 1.
struct StepWeights {
    std::vector<std::size_t> indices;
    std::vector<double> weights;
};
StepWeights convolutionWeights(std::size_t count, std::size_t index, const ConvolutionSmoothing& options = {});

}  // namespace inbetween
