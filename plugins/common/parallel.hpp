// Work inside one node split over the workers the run allows (`--threads`).
// The split is a fixed partition and every caller either writes each
// item's own result or combines the parts in part order with an exact
// operation (min, an integer count), so the outputs are the same bit for
// bit whatever the thread count: the determinism rule of conventions.md.
//
// A node learns its workers from ProcessContext::threads() where the
// framework provides it; built against a framework without it, a node
// runs on one worker (the detection below keeps both building).
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace ladderflow {

namespace parallel_detail {
template <class Context>
auto threads_of(const Context& context, int) -> decltype(static_cast<int>(context.threads())) {
  return static_cast<int>(context.threads());
}
template <class Context>
int threads_of(const Context&, long) {
  return 1;
}
}  // namespace parallel_detail

// The workers a node may use inside process().
template <class Context>
int worker_threads(const Context& context) {
  return std::max(1, parallel_detail::threads_of(context, 0));
}

// Calls body(begin, end) on `threads` contiguous ranges of [0, n), the
// first on the calling thread. Below `min_per_thread` items per worker
// fewer workers are used: starting a thread costs tens of microseconds.
// The first exception thrown (by range order) is rethrown after all join.
template <class Body>
void parallel_ranges(std::size_t n, int threads, Body&& body, std::size_t min_per_thread = 2048) {
  std::size_t workers = static_cast<std::size_t>(std::max(1, threads));
  workers = std::min(workers, std::max<std::size_t>(1, n / std::max<std::size_t>(1, min_per_thread)));
  if (workers <= 1) {
    body(std::size_t{0}, n);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  std::vector<std::thread> pool;
  const auto run = [&](std::size_t w) {
    try {
      body(n * w / workers, n * (w + 1) / workers);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

// Calls task(k) for k in [0, count) on up to `threads` workers, task k on
// worker k % workers: for a few large independent tasks (poses to judge).
template <class Task>
void parallel_tasks(std::size_t count, int threads, Task&& task) {
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), count);
  if (workers <= 1) {
    for (std::size_t k = 0; k < count; ++k) task(k);
    return;
  }
  std::vector<std::exception_ptr> errors(count);
  std::vector<std::thread> pool;
  const auto run = [&](std::size_t w) {
    for (std::size_t k = w; k < count; k += workers) {
      try {
        task(k);
      } catch (...) {
        errors[k] = std::current_exception();
      }
    }
  };
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(run, w);
  run(0);
  for (auto& t : pool) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace ladderflow
