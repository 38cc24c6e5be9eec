// The measurement behind FilterCost, written once for planar and spatial
// grasps: a kernel in double and under the filtered policy `Filter`, both on
// inputs converted beforehand (the conversion from exact rationals is the
// same for both and would drown the difference), best of three passes, the
// filtered side including its exact fallbacks.
#pragma once

#include <cstddef>
#include <vector>

#include "fuzz/filter_cost.hpp"
#include "support/timing.hpp"

namespace fc {

// Best of three passes of `pass`, in ns per grasp.
template <class Pass>
double best_ns_per_grasp(std::size_t n, Pass&& pass) {
  const double best = best_of(3, pass).best_seconds;
  return n ? best * 1e9 / static_cast<double>(n) : 0;
}

// `as_double(g)` and `as_filter(g)` are the kernel's inputs for grasp g in
// double and in Filter's filter number type.
template <class Filter, class Kernel, class Grasp, class AsDouble, class AsFilter>
FilterCost measure_prepared_cost(const Kernel& kernel, const std::vector<Grasp>& grasps, AsDouble as_double,
                                 AsFilter as_filter) {
  std::vector<decltype(as_double(grasps.front()))> doubles;
  std::vector<decltype(as_filter(grasps.front()))> filters;
  for (const Grasp& g : grasps) {
    doubles.push_back(as_double(g));
    filters.push_back(as_filter(g));
  }
  FilterCost c;
  c.double_ns = best_ns_per_grasp(grasps.size(), [&] {
    std::size_t fc = 0;
    for (const auto& g : doubles) fc += kernel(g);
    return fc;
  });
  c.filtered_ns = best_ns_per_grasp(grasps.size(), [&] {
    std::size_t fc = 0;
    FilterStats stats;
    for (std::size_t i = 0; i < grasps.size(); ++i)
      fc += Filter::run_prepared(kernel, filters[i], grasps[i], &stats) == Verdict::ForceClosure;
    c.filter = stats;
    return fc;
  });
  return c;
}

}  // namespace fc
