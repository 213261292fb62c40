// SPDX-License-Identifier: MIT
// inbetween/parallel.hpp: how many threads the data-parallel kernels use.
//
// The batch kernels (Lattice::deform, FeatureMorph, MeshMorph and SequenceMorph frames (a
// mesh warp: pass 1 by rows, then pass 2 by columns; meshWarp too), crossDissolve,
// Curve::points, Ease and QuaternionCurve sample, slerpBatch, the grid and polyline
// deformers, taper / twist / bend / deformChain) cut a large call into parts run on a pool of
// persistent threads, the calling thread taking parts too. Every item is computed by the same
// code whatever the thread count, so a result has the same bytes for 1 and for 64 threads;
// an error is the one the serial loop throws (the first bad item). Calls with fewer items
// than a few thousand stay on the calling thread.
//
// The names are snake_case, unlike the rest of the API: they set the process, not the maths.
#pragma once

#include "inbetween/errors.hpp"

namespace inbetween {

// The most threads set_thread_count accepts.
constexpr unsigned max_thread_count = 64;

// Threads the data-parallel kernels use; 1 = the calling thread only (the default). Starts or
// joins pool threads as needed (never waits for a new thread to start). n outside
// 1..max_thread_count throws InvalidArgument naming set_thread_count and n. In a WebAssembly
// build without pthreads, n > 1 is accepted and the count stays 1 (there are no threads).
// Safe to call from any thread; a kernel running in another thread finishes first.
void set_thread_count(unsigned n);

// The count set_thread_count last set (1 where threads do not exist).
unsigned thread_count();

}  // namespace inbetween
