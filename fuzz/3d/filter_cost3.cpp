#include "fuzz/3d/filter_cost3.hpp"

#include <stdexcept>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/ns3.hpp"
#include "fuzz/prepared_cost.hpp"

namespace fc {

namespace {

template <class Kernel>
FilterCost measure(const Kernel& kernel, const std::vector<Grasp3>& grasps) {
  using Filter = Evaluate3<precision::Filtered>;
  return measure_prepared_cost<Filter>(
      kernel, grasps, [](const Grasp3& g) { return to_grasp3_view<double>(g); },
      [](const Grasp3& g) { return to_grasp3_view<Filter::filter_number>(g); });
}

}  // namespace

const std::vector<std::string>& filter_cost3_kernels() {
  static const std::vector<std::string> names = {"ns", "ns-hom"};
  return names;
}

FilterCost measure_filter_cost3(const std::string& kernel, const std::vector<Grasp3>& grasps) {
  if (kernel == "ns") return measure(Ns3Kernel{}, grasps);
  if (kernel == "ns-hom") return measure(Ns3HomogeneousKernel{}, grasps);
  throw std::invalid_argument("no filtered-cost measurement for 3D kernel '" + kernel + "'");
}

}  // namespace fc
