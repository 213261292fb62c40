// SPDX-License-Identifier: MIT
// The thread pool behind inbetween::set_thread_count and detail::parallel_for.
//
// Persistent workers sleep on a condition variable. A split call publishes one Job: its
// items cut into parts fixed by (count, grain, thread_count()), claimed one at a time through
// an atomic counter by the calling thread and by whichever workers are awake. Nothing ever
// waits for a worker to *start*: a worker that has not started yet (on a browser's main
// thread a new pthread starts only once the page yields) simply claims no part, and the
// caller takes the parts nobody claimed. The caller then waits only for parts already being
// run, which needs no yield. Which thread runs a part does not change its bytes: every item
// is computed by the same code on its own.
#include "parallel.hpp"

#include <cstdint>
#include <string>

#include "check.hpp"

#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
#define INBETWEEN_NO_THREADS 1
#else
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>
#endif

namespace inbetween {
namespace {

void checkThreadCount(unsigned n) {
    if (n < 1 || n > max_thread_count)
        detail::fail("set_thread_count: n must be an integer in 1..", max_thread_count, " (got ", n, ")");
}

}  // namespace

#ifdef INBETWEEN_NO_THREADS

// A WebAssembly module built without pthreads has no threads to start: the count stays 1.
void set_thread_count(unsigned n) { checkThreadCount(n); }
unsigned thread_count() { return 1; }

namespace detail {
bool parallelWorthIt(std::size_t, std::size_t) { return false; }
unsigned parallelReadyWorkers() { return 0; }
void parallelRun(std::size_t count, std::size_t, RangeFunction fn) { fn(0, count); }
}  // namespace detail

#else

namespace {

// Parts per thread: a few, so that a thread slowed by the machine's other work leaves its
// share to the others, few enough that claiming a part costs nothing next to running it.
constexpr std::size_t kPartsPerThread = 4;

// True on a pool worker always, and on a calling thread while it runs its parts: a
// parallel_for from inside a part runs serially.
thread_local bool tInsideParallel = false;

struct InsideParallel {
    bool before = tInsideParallel;
    InsideParallel() { tInsideParallel = true; }
    ~InsideParallel() { tInsideParallel = before; }
};

struct Job {
    detail::RangeFunction fn;
    std::uint64_t count;
    std::uint64_t parts;
    std::atomic<std::uint64_t> next{0};      // the next part to claim
    std::atomic<std::uint64_t> finished{0};  // parts run (or skipped after an earlier part failed)
    std::atomic<std::uint64_t> failedPart{UINT64_MAX};
    std::exception_ptr error;  // the lowest failed part's, under errorMutex
    std::mutex errorMutex;
    unsigned busy = 0;  // workers inside runParts, under Pool::mutex

    Job(detail::RangeFunction f, std::uint64_t c, std::uint64_t p) : fn(f), count(c), parts(p) {}

    // Part p is [p * count / parts, (p + 1) * count / parts): every part at least
    // floor(count / parts) >= grain items.
    void runParts() {
        for (;;) {
            const std::uint64_t p = next.fetch_add(1);
            if (p >= parts) return;
            if (p < failedPart.load()) {
                try {
                    fn(static_cast<std::size_t>(p * count / parts), static_cast<std::size_t>((p + 1) * count / parts));
                } catch (...) {
                    std::lock_guard<std::mutex> lock(errorMutex);
                    if (p < failedPart.load()) {
                        failedPart.store(p);
                        error = std::current_exception();
                    }
                }
            }
            finished.fetch_add(1);
        }
    }
};

struct Worker {
    std::thread thread;
    bool started = false;  // under Pool::mutex
    bool stop = false;     // under Pool::mutex
};

class Pool {
public:
    ~Pool() { resize(1); }

    unsigned threads() const { return threads_.load(std::memory_order_relaxed); }

    // Called with callMutex held: no split call runs meanwhile.
    void resize(unsigned n) {
        const std::size_t wanted = n - 1;  // the calling thread is the n-th
        if (workers_.size() > wanted) {
            std::vector<std::shared_ptr<Worker>> leaving(workers_.begin() + static_cast<std::ptrdiff_t>(wanted), workers_.end());
            workers_.resize(wanted);
            {
                std::lock_guard<std::mutex> lock(mutex_);
                for (auto& w : leaving) w->stop = true;
            }
            wake_.notify_all();
            for (auto& w : leaving) joinOrDetach(*w);
        }
        while (workers_.size() < wanted) {
            auto w = std::make_shared<Worker>();
            try {
                w->thread = std::thread([this, w] { workerLoop(*w); });
            } catch (const std::system_error&) {
                break;  // no more threads to be had: the others (and the caller) take their parts
            }
            workers_.push_back(std::move(w));
        }
        threads_.store(n, std::memory_order_relaxed);
    }

    void run(std::size_t count, std::size_t grain, detail::RangeFunction fn) {
        // Whichever way the parts run, a parallel_for inside them runs serially.
        InsideParallel inside;
        std::unique_lock<std::mutex> call(callMutex, std::try_to_lock);
        // Another thread is splitting a call: this one runs on its own thread.
        if (!call.owns_lock()) return fn(0, count);
        const std::uint64_t byGrain = count / grain;
        const std::uint64_t byThreads = std::uint64_t{threads()} * kPartsPerThread;
        Job job(fn, count, byGrain < byThreads ? byGrain : byThreads);
        bool anyReady;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            anyReady = ready_ > 0;
            if (anyReady) job_ = &job;
        }
        if (!anyReady) {  // no worker has started yet: all parts are the caller's
            call.unlock();
            return fn(0, count);
        }
        wake_.notify_all();
        job.runParts();
        {
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, [&] { return job.busy == 0 && job.finished.load() == job.parts; });
            job_ = nullptr;
        }
        if (job.error) std::rethrow_exception(job.error);
    }

    unsigned ready() {
        std::lock_guard<std::mutex> lock(mutex_);
        return ready_;
    }

    std::mutex callMutex;  // held by a split call and by set_thread_count

private:
    void workerLoop(Worker& self) {
        tInsideParallel = true;
        std::unique_lock<std::mutex> lock(mutex_);
        self.started = true;
        ++ready_;
        for (;;) {
            wake_.wait(lock, [&] { return self.stop || (job_ != nullptr && job_->next.load() < job_->parts); });
            if (self.stop) break;
            Job& job = *job_;
            ++job.busy;
            lock.unlock();
            job.runParts();
            lock.lock();
            if (--job.busy == 0) done_.notify_all();
        }
        --ready_;
    }

    void joinOrDetach(Worker& w) {
        bool started;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            started = w.started;
        }
#ifdef __EMSCRIPTEN__
        // A pthread that has not started cannot start while the browser's main thread blocks
        // in a join: it is left to start, see its stop flag and end on its own.
        if (!started) {
            w.thread.detach();
            return;
        }
#else
        (void)started;
#endif
        w.thread.join();
    }

    std::atomic<unsigned> threads_{1};
    std::vector<std::shared_ptr<Worker>> workers_;  // under callMutex
    std::mutex mutex_;
    std::condition_variable wake_;  // workers: a job or a stop
    std::condition_variable done_;  // the caller: the last busy worker left
    Job* job_ = nullptr;            // under mutex_
    unsigned ready_ = 0;            // started workers, under mutex_
};

Pool& pool() {
    static Pool instance;
    return instance;
}

}  // namespace

void set_thread_count(unsigned n) {
    checkThreadCount(n);
    if (tInsideParallel) detail::fail("set_thread_count: cannot be called from inside a parallel kernel (n = ", n, ")");
    Pool& p = pool();
    std::lock_guard<std::mutex> call(p.callMutex);
    p.resize(n);
}

unsigned thread_count() { return pool().threads(); }

namespace detail {

bool parallelWorthIt(std::size_t count, std::size_t grain) {
    return !tInsideParallel && count / (grain < 1 ? 1 : grain) >= 2 && pool().threads() > 1;
}

void parallelRun(std::size_t count, std::size_t grain, RangeFunction fn) {
    pool().run(count, grain < 1 ? 1 : grain, fn);
}

unsigned parallelReadyWorkers() { return pool().ready(); }

}  // namespace detail

#endif

}  // namespace inbetween
