#include "fuzz/3d/filter_cost3.hpp"

#include <stdexcept>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/ns3.hpp"
#include "support/timing.hpp"

namespace fc {

namespace {

template <class Pass>
double best_ns(std::size_t n, Pass&& pass) {
  const double best = best_of(3, pass).best_seconds;
  return n ? best * 1e9 / static_cast<double>(n) : 0;
}

template <class Kernel>
FilterCost measure(const Kernel& kernel, const std::vector<Grasp3>& grasps) {
  using Filter = Evaluate3<precision::Filtered>;
  std::vector<Grasp3View<double>> as_double;
  std::vector<Grasp3View<Filter::filter_number>> as_filter;
  for (const Grasp3& g : grasps) {
    as_double.push_back(to_grasp3_view<double>(g));
    as_filter.push_back(to_grasp3_view<Filter::filter_number>(g));
  }
  FilterCost c;
  c.double_ns = best_ns(grasps.size(), [&] {
    std::size_t fc = 0;
    for (const auto& g : as_double) fc += kernel(g);
    return fc;
  });
  c.filtered_ns = best_ns(grasps.size(), [&] {
    std::size_t fc = 0;
    FilterStats stats;
    for (std::size_t i = 0; i < grasps.size(); ++i)
      fc += Filter::run_prepared(kernel, as_filter[i], grasps[i], &stats) == Verdict::ForceClosure;
    c.filter = stats;
    return fc;
  });
  return c;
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
