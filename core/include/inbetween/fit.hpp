// SPDX-License-Identifier: MIT
// inbetween/fit.hpp: fitting a B-spline to position-time constraints (Figs. 32, 48-49).
//
// Given pairs (t_j, P_j), find control points B_i of P(t) = sum B_i N_i,k(t) (EQ 48) so that
// P(t_j) = P_j: the collocation system N B = P (EQ 49-50), solved exactly when it is square
// (EQ 51) and in the least-squares sense when there are more constraints than control
// points (EQ 52). EQ 52 forms the normal equations N^T N B = N^T P, which squares the
// condition number; we solve the same least-squares problem by Householder QR of N.
// The curve's parameter is time: its domain is [t_min, t_max] of the constraints.
#pragma once

#include <vector>

#include "inbetween/curves.hpp"

namespace inbetween {

struct FitOptions {
    int degree = 3;         // >= 1
    int controlPoints = 0;  // 0: as many as constraints (exact fit); else degree + 1 <= n <=
                            // number of distinct times
};

struct FitResult {
    Curve curve;                             // clamped B-spline, parameter = time
    std::vector<glm::dvec3> controlPoints;  // B_i
    std::vector<double> knots;              // the knot vector used
    std::vector<double> residuals;          // |P(t_j) - P_j| per constraint, in order
    double rms = 0.0;                       // root mean square of the residuals
    bool exact = false;                     // square system (EQ 51)
};

// times.size() == positions.size() >= 2; positions are 1D (dim 1: give dvec3 with y = z = 0
// through PointList(flat, n, 1)), 2D or 3D. Throws for NaN, fewer distinct times than
// control points (underdetermined), or a singular system (e.g. all constraints in one knot
// span: the Schoenberg-Whitney condition fails).
FitResult fitPositionTime(const std::vector<double>& times, const PointList& positions,
                          const FitOptions& options = {});

}  // namespace inbetween
