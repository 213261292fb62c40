// SPDX-License-Identifier: MIT
// Internal: parallel_for, the one way a kernel splits its items across the pool that
// inbetween::set_thread_count sizes (core/src/parallel.cpp).
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "inbetween/parallel.hpp"

namespace inbetween {
namespace detail {

// A non-owning reference to a callable fn(begin, end): two words, no allocation.
class RangeFunction {
public:
    template <class Fn, std::enable_if_t<!std::is_same_v<std::decay_t<Fn>, RangeFunction>, int> = 0>
    explicit RangeFunction(Fn& fn)
        : object_(static_cast<void*>(&fn)),
          call_([](void* object, std::size_t begin, std::size_t end) { (*static_cast<Fn*>(object))(begin, end); }) {}
    void operator()(std::size_t begin, std::size_t end) const { call_(object_, begin, end); }

private:
    void* object_;
    void (*call_)(void*, std::size_t, std::size_t);
};

// True when a call of count items with this grain may split (more than one thread set, at
// least two grains of items, not already inside a parallel_for on this thread).
bool parallelWorthIt(std::size_t count, std::size_t grain);
// The split run: the items cut into parts of at least grain, fixed by count, grain and
// thread_count(); the caller and the pool's ready threads take parts until none is left.
void parallelRun(std::size_t count, std::size_t grain, RangeFunction fn);

// Pool threads that have started and wait for parts (tests wait for them before measuring a
// split; 0 where threads do not exist).
unsigned parallelReadyWorkers();

// fn(begin, end) over [0, count) in contiguous parts of at least `grain` items (grain >= 1).
// fn must compute each item on its own (no state carried from one item to the next that could
// change a result), so the bytes are the same for every thread count. If parts throw, the
// exception of the lowest part is rethrown after every part has finished: the error the
// serial loop would throw. Inside a part, a nested parallel_for runs serially.
template <class Fn>
void parallel_for(std::size_t count, std::size_t grain, Fn&& fn) {
    if (count == 0) return;
    if (!parallelWorthIt(count, grain)) {
        fn(std::size_t{0}, count);
        return;
    }
    parallelRun(count, grain, RangeFunction(fn));
}

}  // namespace detail
}  // namespace inbetween
