// support/parallel.hpp: the sum is exact whatever the thread count, 0 means
// every hardware thread (not one), and an exception in the body reaches the
// caller; processes sharing the cores (MPI ranks of a node) split "every".
#include <catch2/catch.hpp>

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "support/parallel.hpp"

TEST_CASE("parallel_sum: exact sums at every thread count", "[parallel]") {
  for (int threads : {0, 1, 2, 3, 7}) {
    const std::uint64_t sum = fc::parallel_sum(10001, threads, [](std::size_t i) { return std::uint64_t(i); });
    CHECK(sum == 10001ull * 10000ull / 2);
  }
  CHECK(fc::parallel_sum(0, 0, [](std::size_t) { return std::uint64_t(1); }) == 0);
}

TEST_CASE("parallel_sum: threads 0 means all hardware threads", "[parallel]") {
  const unsigned hw = std::thread::hardware_concurrency();
  if (hw < 2) SUCCEED("one hardware thread: nothing to tell apart");
  std::atomic<int> widest{0};
  fc::parallel_sum(4096, 0, [&](std::size_t) {
    int seen = omp_get_num_threads();
    int old = widest.load();
    while (seen > old && !widest.compare_exchange_weak(old, seen)) {
    }
    return std::uint64_t(0);
  });
  CHECK(widest.load() == static_cast<int>(hw));
}

TEST_CASE("parallel_sum: the body's exception reaches the caller", "[parallel]") {
  CHECK_THROWS_AS(fc::parallel_sum(1000, 2,
                                   [](std::size_t i) -> std::uint64_t {
                                     if (i == 517) throw std::runtime_error("item 517");
                                     return 1;
                                   }),
                  std::runtime_error);
}

TEST_CASE("resolve_thread_count: processes sharing the cores each take their share", "[parallel]") {
  const unsigned hw = std::thread::hardware_concurrency();
  const int all = hw == 0 ? 1 : static_cast<int>(hw);
  CHECK(fc::resolve_thread_count(0) == all);
  CHECK(fc::resolve_thread_count(5) == 5);
  fc::set_processes_sharing_cores(2);
  CHECK(fc::resolve_thread_count(0) == std::max(1, all / 2));
  CHECK(fc::resolve_thread_count(3) == 3);  // an explicit count is kept
  fc::set_processes_sharing_cores(4 * all);  // more ranks than cores: one thread each
  CHECK(fc::resolve_thread_count(0) == 1);
  fc::set_processes_sharing_cores(0);  // nonsense counts as one process
  CHECK(fc::resolve_thread_count(0) == all);
  fc::set_processes_sharing_cores(1);
}
