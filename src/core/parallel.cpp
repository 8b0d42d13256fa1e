#include "acyclic/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <thread>
#include <vector>

namespace acyclic {

int hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

void parallelFor(int n, int threads, const std::function<void(int)>& job) {
  if (n <= 0) return;
  const int t = std::min(n, threads <= 0 ? hardwareThreads() : threads);
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  auto worker = [&]() {
    for (int i = next++; i < n; i = next++) {
      if (failed) continue;
      try {
        job(i);
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = std::current_exception();
        failed = true;
      }
    }
  };
  if (t <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int k = 1; k < t; ++k) pool.emplace_back(worker);
    worker();
    for (std::thread& th : pool) th.join();
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace acyclic
