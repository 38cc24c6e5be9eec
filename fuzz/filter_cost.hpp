// What the filtered build costs beside the double build, on one family's
// grasps: both timed on inputs converted beforehand (the conversion from
// exact rationals is the same for both and would drown the difference), the
// filtered side including its exact fallbacks. For the kernels templated
// over the number type (ns, ns-hom, bm, llc, gjk).
#pragma once

#include <string>
#include <vector>

#include "corpus/grasp.hpp"
#include "kernels/evaluate.hpp"

namespace fc {

struct FilterCost {
  double double_ns = 0;    // per grasp, best of three passes
  double filtered_ns = 0;  // per grasp, fallbacks included, best of three
  FilterStats filter;      // of one pass
  double ratio() const { return double_ns > 0 ? filtered_ns / double_ns : 0; }
};

// The kernels measure_filter_cost knows.
const std::vector<std::string>& filter_cost_kernels();

// Throws std::invalid_argument for a kernel not in filter_cost_kernels().
FilterCost measure_filter_cost(const std::string& kernel, const std::vector<Grasp>& grasps);

}  // namespace fc
