// SPDX-License-Identifier: MIT
// Internal: numeric constants shared by the core's sources.
#pragma once

namespace inbetween {
namespace detail {

constexpr double kPi = 3.14159265358979323846;

// A parameter outside its domain [lo, hi] by less than kDomainSlack * (hi - lo) is the
// round-off of the caller's arithmetic (i / n * segments, a sum of steps): it is clamped into
// the domain instead of rejected.
constexpr double kDomainSlack = 1e-12;

}  // namespace detail
}  // namespace inbetween
