// The one timing loop of the benchmarks (`fcstudy bench`, `bench3d`, the fuzz
// report's filter cost): the best of several passes of the same work, since
// the minimum is the figure least disturbed by other load on the machine.
// Each pass returns a count (force-closure verdicts, say) that the caller
// checks or prints, which also keeps the compiler from dropping the work.
#pragma once

#include <chrono>
#include <cstdint>
#include <limits>

namespace fc {

struct Timing {
  double best_seconds = 0;     // the fastest pass
  std::uint64_t result = 0;    // what the last pass returned
};

template <class Pass>
Timing best_of(int passes, Pass&& pass) {
  using Clock = std::chrono::steady_clock;
  Timing t;
  t.best_seconds = std::numeric_limits<double>::infinity();
  volatile std::uint64_t sink = 0;  // the work's result stays observable
  for (int p = 0; p < (passes < 1 ? 1 : passes); ++p) {
    const auto t0 = Clock::now();
    sink = static_cast<std::uint64_t>(pass());
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s < t.best_seconds) t.best_seconds = s;
  }
  t.result = sink;
  return t;
}

}  // namespace fc
