// The catalogue of spatial (3D three-contact) kernels by name, and a
// Classifier3 that binds one to a precision chosen at run time (`fcstudy
// classify3d --kernel --precision --facets`). The 2D registry's types are
// reused (kernels/registry.hpp): what a kernel is (KernelInfo), a precision
// (PrecisionChoice) and the counters --stats prints (ClassifyStats).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/wrenches6.hpp"
#include "kernels/registry.hpp"

namespace fc {

struct Kernel3Options {
  int facets = kDefaultPyramidFacets;  // the 6D peers' inscribed pyramid of a circular cone
  double zc_epsilon = 1e-6;            // zc's termination tolerance
};

// Facet counts the peers accept for a circular cone's pyramid.
inline constexpr int kMinPyramidFacets = 3;
inline constexpr int kMaxPyramidFacets = 1024;

const std::vector<KernelInfo>& kernel3_catalog();
const KernelInfo* find_kernel3(std::string_view name);
std::string kernel3_names();  // "ns, ns-hom, hull-exact, ...", catalogue order

class Classifier3 {
 public:
  // Throws std::invalid_argument, naming what is wrong and what is allowed,
  // for an unknown kernel, a precision the kernel refuses, facets outside
  // [kMinPyramidFacets, kMaxPyramidFacets] or a non-positive epsilon.
  Classifier3(std::string_view kernel, const PrecisionChoice& precision, const Kernel3Options& options = {});
  Verdict classify(const Grasp3& g);
  const ClassifyStats& stats() const { return stats_; }
  const KernelInfo& kernel() const { return *info_; }

 private:
  const KernelInfo* info_;
  ClassifyStats stats_;
  std::function<Verdict(const Grasp3&, ClassifyStats&)> run_;
};

}  // namespace fc
