// A dynamically scheduled parallel loop with a sum reduction, for the hot
// loops (the kernels over all triples, the exact reference, campaigns):
// `#pragma omp parallel for schedule(dynamic) reduction(+:...)`. OpenMP is a
// required dependency of the build, so there is no other implementation. The
// result is the exact integer sum of body(i), so counts never depend on the
// thread count or on the interleaving.
//
// body(i) may throw: the first exception stops the remaining items and is
// rethrown in the caller (an exception must not escape an OpenMP region,
// which would terminate the process).
// tick() is called by thread 0 only, after each item it completes, so a
// progress callback behind it never runs concurrently with itself.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>

#include <omp.h>

#ifndef _OPENMP
#error "fcstudy's parallel loops need OpenMP (-fopenmp): the build links OpenMP::OpenMP_CXX"
#endif

namespace fc {

namespace detail {
inline std::atomic<int>& processes_sharing_cores() {
  static std::atomic<int> n{1};
  return n;
}
}  // namespace detail

// How many processes share this machine's cores (the MPI ranks started on
// one node): "all hardware threads" is then each one's share, so P ranks of
// a node do not each start a thread per core and oversubscribe it P times.
inline void set_processes_sharing_cores(int processes) {
  detail::processes_sharing_cores().store(std::max(1, processes));
}

// 0 (or less) means all hardware threads (this process's share of them);
// never less than 1.
inline int resolve_thread_count(int requested) {
  if (requested > 0) return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  const int all = hw == 0 ? 1 : static_cast<int>(hw);
  return std::max(1, all / detail::processes_sharing_cores().load());
}

template <class Body, class Tick>
std::uint64_t parallel_sum(std::size_t items, int threads, Body&& body, Tick&& tick) {
  // threads <= 0 means all hardware threads, as everywhere else.
  threads = std::max(1, std::min<int>(resolve_thread_count(threads), static_cast<int>(std::min<std::size_t>(items, 1 << 16))));
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  auto record = [&](std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(error_mutex);
    if (!error) error = e;
    failed.store(true, std::memory_order_relaxed);
  };
  std::uint64_t total = 0;
  const long long n = static_cast<long long>(items);
#pragma omp parallel for schedule(dynamic) num_threads(threads) reduction(+ : total)
  for (long long i = 0; i < n; ++i) {
    if (failed.load(std::memory_order_relaxed)) continue;
    try {
      total += body(static_cast<std::size_t>(i));
      if (omp_get_thread_num() == 0) tick();
    } catch (...) {
      record(std::current_exception());
    }
  }
  if (error) std::rethrow_exception(error);
  return total;
}

template <class Body>
std::uint64_t parallel_sum(std::size_t items, int threads, Body&& body) {
  return parallel_sum(items, threads, std::forward<Body>(body), [] {});
}

}  // namespace fc
