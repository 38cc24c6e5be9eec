// What the filtered build of a spatial kernel costs beside its double
// build, on one family's grasps, as fuzz/filter_cost.hpp measures it for
// planar kernels: both timed on inputs converted beforehand, the filtered
// side with its exact fallbacks. For the kernels templated over the number
// type (the reduction kernels ns and ns-hom).
#pragma once

#include <string>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "fuzz/filter_cost.hpp"

namespace fc {

const std::vector<std::string>& filter_cost3_kernels();

// Throws std::invalid_argument for a kernel not in filter_cost3_kernels().
FilterCost measure_filter_cost3(const std::string& kernel, const std::vector<Grasp3>& grasps);

}  // namespace fc
