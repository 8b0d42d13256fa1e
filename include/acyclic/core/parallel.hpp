#pragma once
/// @file
/// Runs independent jobs on a few threads (set-up: limbs' ROMs and sample databases). Results
/// must not depend on the thread count: each job writes only its own output.
#include <functional>

namespace acyclic {

/// Calls job(i) for i in [0, n) on min(threads, n) threads (threads <= 0: the hardware's; 1:
/// this thread, in order). Once a job throws, jobs not yet started are skipped and the
/// exception of the lowest-numbered failing job is rethrown after every thread has joined.
void parallelFor(int n, int threads, const std::function<void(int)>& job);

/// std::thread::hardware_concurrency(), at least 1.
int hardwareThreads();

}  // namespace acyclic
