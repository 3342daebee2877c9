// SPDX-License-Identifier: MIT
// parallel_for(): run fn(k) for k = 0 … count−1 on up to `threads` worker threads. Each index runs exactly once and
// writes its own result slot, so results never depend on the thread count or the schedule (the probes' pool).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "polygrain/core/error.hpp"

namespace polygrain::protocol {

/// Workers take the next index from a shared counter (dynamic scheduling: clones differ in how long they take to
/// relax). threads = 1 runs inline on the calling thread. If a call throws, no new index is started, the workers
/// are joined, and the first exception (by index, for reproducible errors) is rethrown.
template <class Fn>
void parallel_for(std::size_t count, unsigned threads, Fn&& fn) {
  if (threads == 0) throw invalid_argument("parallel_for: threads must be >= 1");
  std::size_t const workers = std::min<std::size_t>(threads, count);
  if (workers <= 1) {
    for (std::size_t k = 0; k < count; ++k) fn(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex mutex;
  std::size_t failed_index = count;
  std::exception_ptr error;
  auto work = [&] {
    while (!failed.load()) {
      std::size_t const k = next.fetch_add(1);
      if (k >= count) return;
      try {
        fn(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (k < failed_index) {
          failed_index = k;
          error = std::current_exception();
        }
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace polygrain::protocol
