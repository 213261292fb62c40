// SPDX-License-Identifier: MIT
// For the tests of split kernels: waiting until the pool's threads take parts.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <thread>

#include "../../core/src/parallel.hpp"

namespace th {

// True once a split call has had a part run by a thread other than the caller (false after
// `limit` of tries). A new pool thread starts on its own, and on a loaded machine a woken
// one may need milliseconds to run: so the caller's part waits (up to 20 ms) until another
// thread has taken a part, rather than racing it with short parts of its own.
inline bool poolTakesParts(std::chrono::seconds limit = std::chrono::seconds(30)) {
    using Clock = std::chrono::steady_clock;
    const auto caller = std::this_thread::get_id();
    const auto deadline = Clock::now() + limit;
    std::atomic<int> others{0};
    while (others.load() == 0 && Clock::now() < deadline) {
        inbetween::detail::parallel_for(64, 1, [&](std::size_t, std::size_t) {
            if (std::this_thread::get_id() != caller) {
                others.fetch_add(1);
                return;
            }
            const auto until = Clock::now() + std::chrono::milliseconds(20);
            while (others.load() == 0 && Clock::now() < until) std::this_thread::sleep_for(std::chrono::microseconds(100));
        });
    }
    return others.load() > 0;
}

}  // namespace th
