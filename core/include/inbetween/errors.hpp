// SPDX-License-Identifier: MIT
// inbetween/errors.hpp: the one exception type every public function throws on bad input.
//
// The message always names the argument and the rule it broke, e.g.
//   "catmullRom: points needs at least 2 points (got 1)".
// The WASM bindings rethrow it as a JS RangeError with the same message.
#pragma once

#include <stdexcept>
#include <string>

namespace inbetween {

struct InvalidArgument : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

}  // namespace inbetween
