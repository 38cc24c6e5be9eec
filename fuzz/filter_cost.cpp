#include "fuzz/filter_cost.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "kernels/bm/bm.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/llc/llc.hpp"
#include "kernels/ns/ns.hpp"
#include "fuzz/prepared_cost.hpp"

namespace fc {

namespace {

template <class Kernel>
FilterCost measure(const Kernel& kernel, const std::vector<Grasp>& grasps) {
  using Filter = Evaluate<precision::Filtered>;
  return measure_prepared_cost<Filter>(
      kernel, grasps, [](const Grasp& g) { return to_cone_grasp<double>(g); },
      [](const Grasp& g) { return to_cone_grasp<Filter::filter_number<Kernel>>(g); });
}

struct Entry {
  std::string name;
  std::function<FilterCost(const std::vector<Grasp>&)> measure;
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> e = {
      {"ns", [](const std::vector<Grasp>& g) { return measure(NsKernel{}, g); }},
      {"ns-hom", [](const std::vector<Grasp>& g) { return measure(NsHomogeneousKernel{}, g); }},
      {"bm", [](const std::vector<Grasp>& g) { return measure(BmKernel{}, g); }},
      {"llc", [](const std::vector<Grasp>& g) { return measure(LlcKernel{}, g); }},
      {"gjk", [](const std::vector<Grasp>& g) { return measure(GjkKernel{}, g); }},
  };
  return e;
}

}  // namespace

const std::vector<std::string>& filter_cost_kernels() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Entry& e : entries()) n.push_back(e.name);
    return n;
  }();
  return names;
}

FilterCost measure_filter_cost(const std::string& kernel, const std::vector<Grasp>& grasps) {
  for (const Entry& e : entries())
    if (e.name == kernel) return e.measure(grasps);
  throw std::invalid_argument("no filtered-cost measurement for kernel '" + kernel + "'");
}

}  // namespace fc
