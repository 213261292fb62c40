// SPDX-License-Identifier: MIT
// Internal: what the ease families' sources share.
#pragma once

namespace inbetween {
namespace detail {

// s(t) and its first two derivatives at one t.
struct D3 {
    double f, d1, d2;
};

}  // namespace detail
}  // namespace inbetween
