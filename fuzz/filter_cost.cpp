#include "fuzz/filter_cost.hpp"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "kernels/bm/bm.hpp"
#include "kernels/gjk/gjk.hpp"
#include "kernels/llc/llc.hpp"
#include "kernels/ns/ns.hpp"
#include "support/timing.hpp"

namespace fc {

namespace {

// Best of three passes of `pass`, in ns per grasp.
template <class Pass>
double best_ns(std::size_t n, Pass&& pass) {
  const double best = best_of(3, pass).best_seconds;
  return n ? best * 1e9 / static_cast<double>(n) : 0;
}

template <class Kernel>
FilterCost measure(const Kernel& kernel, const std::vector<Grasp>& grasps) {
  using Filter = Evaluate<precision::Filtered>;
  std::vector<ConeGrasp<double>> as_double;
  std::vector<ConeGrasp<Filter::filter_number<Kernel>>> as_filter;
  for (const Grasp& g : grasps) {
    as_double.push_back(to_cone_grasp<double>(g));
    as_filter.push_back(to_cone_grasp<Filter::filter_number<Kernel>>(g));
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
