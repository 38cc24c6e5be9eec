#include "batch_path.hpp"

#include <algorithm>
#include <array>
#include <ctime>
#include <vector>

#include <omp.h>

#include "kernels/batch/force_closure_batch.hpp"
#include "support/parallel.hpp"
#include "support/timing.hpp"

namespace fc::python {

namespace {

// Lanes a batch call: large enough that the per-call Classifier costs
// nothing, small enough that a thread's arrays stay in cache and the
// dynamic schedule balances uneven chunks (the filter's fallbacks).
constexpr std::size_t kChunk = 4096;

// One thread's structure of arrays for a chunk, reused chunk after chunk.
struct Lanes {
  std::array<std::array<std::vector<double>, 3>, 5> v;  // x, y, nx, ny, mu; per contact
  std::vector<Verdict> verdicts;

  GraspBatch fill(const GraspArrays& a, std::size_t begin, std::size_t n) {
    for (auto& field : v)
      for (auto& contact : field) contact.resize(n);
    verdicts.resize(n);
    for (std::size_t c = 0; c < 3; ++c) {
      double *x = v[0][c].data(), *y = v[1][c].data(), *nx = v[2][c].data(), *ny = v[3][c].data(),
             *mu = v[4][c].data();
      for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = begin + j;
        x[j] = a.point(i, c, 0);
        y[j] = a.point(i, c, 1);
        nx[j] = a.normal(i, c, 0);
        ny[j] = a.normal(i, c, 1);
        mu[j] = a.mu(i, c);
      }
    }
    GraspBatch b;
    b.size = n;
    for (std::size_t c = 0; c < 3; ++c) {
      b.x[c] = v[0][c].data();
      b.y[c] = v[1][c].data();
      b.nx[c] = v[2][c].data();
      b.ny[c] = v[3][c].data();
      b.mu[c] = v[4][c].data();
    }
    return b;
  }
};

std::int8_t code(Verdict v) { return v == Verdict::ForceClosure ? 1 : v == Verdict::NotForceClosure ? 0 : -1; }

}  // namespace

bool batch_takes(std::string_view kernel, const KernelOptions& options) {
  return kernel != "zc" || options.zc_epsilon == KernelOptions{}.zc_epsilon;
}

void batch_verdicts(const GraspArrays& arrays, std::string_view kernel, const PrecisionChoice& precision,
                    int threads, std::int8_t* out) {
  const std::size_t m = arrays.size();
  const std::size_t chunks = (m + kChunk - 1) / kChunk;
  threads = std::max(1, std::min<int>(resolve_thread_count(threads), static_cast<int>(std::max<std::size_t>(chunks, 1))));
  std::vector<Lanes> lanes(static_cast<std::size_t>(threads));
  parallel_sum(chunks, threads, [&](std::size_t k) -> std::uint64_t {
    Lanes& own = lanes[static_cast<std::size_t>(omp_get_thread_num())];
    const std::size_t begin = k * kChunk, n = std::min(kChunk, m - begin);
    const GraspBatch b = own.fill(arrays, begin, n);
    fc::force_closure(b, Span<Verdict>(own.verdicts), kernel, precision);
    for (std::size_t j = 0; j < n; ++j) out[begin + j] = code(own.verdicts[j]);
    return 0;
  });
}

BatchTiming time_batch_call(const GraspArrays& arrays, std::string_view kernel, const PrecisionChoice& precision,
                            int passes) {
  Lanes all;
  const GraspBatch b = all.fill(arrays, 0, arrays.size());
  passes = std::max(passes, 1);
  const std::clock_t cpu0 = std::clock();
  const Timing t = best_of(passes, [&] {
    fc::force_closure(b, Span<Verdict>(all.verdicts), kernel, precision);
    std::uint64_t closures = 0;
    for (Verdict v : all.verdicts) closures += v == Verdict::ForceClosure;
    return closures;
  });
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / passes;
  return {t.best_seconds, cpu, t.result};
}

}  // namespace fc::python
