// SPDX-License-Identifier: MIT
// The thread pool (inbetween/parallel.hpp, core/src/parallel.cpp): set_thread_count's checks,
// parallel_for's partition (every item exactly once), its error rule (the lowest part's
// exception, as the serial loop throws it), nested and concurrent calls, shrink and grow.
#include "helpers.hpp"

#include <atomic>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "inbetween/parallel.hpp"
#include "../../core/src/parallel.hpp"
#include "pool_helpers.hpp"

using namespace inbetween;
using th::has;

namespace {

// Restores one thread when a test ends, whatever it set.
struct ThreadCountGuard {
    ~ThreadCountGuard() { set_thread_count(1); }
};

// Counts how often each item in [0, n) was visited by parallel_for with this grain (empty if a
// part was shorter than the grain).
std::vector<int> visits(std::size_t n, std::size_t grain) {
    std::vector<std::atomic<int>> seen(n);
    std::atomic<int> shortParts{0};  // Catch2's macros are not thread-safe: checked after the call
    detail::parallel_for(n, grain, [&](std::size_t b, std::size_t e) {
        if (!(b < e && e - b >= std::min(grain, n))) shortParts.fetch_add(1);  // under two grains: one part
        for (std::size_t i = b; i < e; ++i) seen[i].fetch_add(1);
    });
    if (shortParts.load() != 0) return {};  // fails the caller's count (REQUIRE is not thread-safe either)
    std::vector<int> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = seen[i].load();
    return out;
}

}  // namespace

TEST_CASE("set_thread_count accepts 1..64 and names itself and n otherwise", "[parallel]") {
    ThreadCountGuard guard;
    CHECK(thread_count() == 1);  // the default
    REQUIRE_THROWS_AS(set_thread_count(0), InvalidArgument);
    REQUIRE_THROWS_WITH(set_thread_count(0), has("set_thread_count: n must be an integer in 1..64 (got 0)"));
    REQUIRE_THROWS_WITH(set_thread_count(65), has("set_thread_count: n must be an integer in 1..64 (got 65)"));
    REQUIRE_THROWS_WITH(set_thread_count(4000000000u), has("(got 4000000000)"));
    CHECK(thread_count() == 1);  // a refused count changes nothing
    set_thread_count(max_thread_count);
    CHECK(thread_count() == 64);
    set_thread_count(3);
    CHECK(thread_count() == 3);
}

TEST_CASE("parallel_for visits every item once, in parts of at least the grain", "[parallel]") {
    ThreadCountGuard guard;
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        set_thread_count(threads);
        for (std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{100}, std::size_t{1001}, std::size_t{65537}}) {
            const auto v = visits(n, 50);
            CHECK(std::count(v.begin(), v.end(), 1) == static_cast<std::ptrdiff_t>(n));
        }
    }
}

TEST_CASE("parallel_for splits a large call across threads", "[parallel]") {
    ThreadCountGuard guard;
    set_thread_count(2);
    CHECK(th::poolTakesParts());
}

TEST_CASE("parallel_for rethrows the lowest part's exception after every part finished", "[parallel]") {
    ThreadCountGuard guard;
    const std::size_t n = 100000;
    // Items 70000 and 90000 are bad: the serial loop names 70000, and so must every count.
    auto kernel = [&](std::atomic<std::size_t>& done) {
        detail::parallel_for(n, 1000, [&](std::size_t b, std::size_t e) {
            for (std::size_t i = b; i < e; ++i) {
                if (i == 70000 || i == 90000) throw InvalidArgument("kernel: items[" + std::to_string(i) + "] is bad");
                done.fetch_add(1);
            }
        });
    };
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        set_thread_count(threads);
        std::atomic<std::size_t> done{0};
        REQUIRE_THROWS_AS(kernel(done), InvalidArgument);
        done = 0;
        REQUIRE_THROWS_WITH(kernel(done), "kernel: items[70000] is bad");
        CHECK(done.load() >= 70000);  // everything before the bad item ran, as serially
    }
}

TEST_CASE("a parallel_for inside a part runs serially on that thread", "[parallel]") {
    ThreadCountGuard guard;
    set_thread_count(3);
    std::vector<std::atomic<int>> seen(200 * 300);
    std::atomic<int> splitInside{0};
    detail::parallel_for(200, 1, [&](std::size_t b, std::size_t e) {
        for (std::size_t row = b; row < e; ++row) {
            const auto outer = std::this_thread::get_id();
            detail::parallel_for(300, 1, [&](std::size_t cb, std::size_t ce) {
                // One part, on the thread running the outer part.
                if (cb != 0 || ce != 300 || std::this_thread::get_id() != outer) splitInside.fetch_add(1);
                for (std::size_t c = cb; c < ce; ++c) seen[row * 300 + c].fetch_add(1);
            });
        }
    });
    CHECK(splitInside.load() == 0);
    for (auto& s : seen) REQUIRE(s.load() == 1);
    // set_thread_count from inside a part would wait for itself: refused.
    REQUIRE_THROWS_WITH(detail::parallel_for(100, 1, [](std::size_t, std::size_t) { set_thread_count(2); }),
                        has("set_thread_count: cannot be called from inside a parallel kernel"));
    CHECK(thread_count() == 3);
}

TEST_CASE("concurrent split calls from user threads each visit their items once", "[parallel]") {
    ThreadCountGuard guard;
    set_thread_count(2);
    std::vector<std::thread> users;
    std::atomic<int> bad{0};
    for (int u = 0; u < 4; ++u)
        users.emplace_back([&] {
            for (int k = 0; k < 20; ++k) {
                const auto v = visits(5000, 100);
                if (std::count(v.begin(), v.end(), 1) != 5000) bad.fetch_add(1);
            }
        });
    // Resizing meanwhile waits for a running split call, never breaks it.
    for (unsigned n : {3u, 1u, 4u, 2u}) set_thread_count(n);
    for (auto& t : users) t.join();
    CHECK(bad.load() == 0);
}

TEST_CASE("the pool shrinks and grows repeatedly", "[parallel]") {
    ThreadCountGuard guard;
    for (int round = 0; round < 20; ++round) {
        const unsigned n = 1 + static_cast<unsigned>((round * 7) % 9);
        set_thread_count(n);
        CHECK(thread_count() == n);
        const auto v = visits(20000, 500);
        REQUIRE(std::count(v.begin(), v.end(), 1) == 20000);
    }
}
