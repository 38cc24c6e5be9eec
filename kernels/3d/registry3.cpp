#include "kernels/3d/registry3.hpp"

#include <stdexcept>

#include "kernels/3d/evaluate3.hpp"
#include "kernels/3d/gjk6.hpp"
#include "kernels/3d/hull_exact3d.hpp"
#include "kernels/3d/lp6.hpp"
#include "kernels/3d/ns3.hpp"
#include "kernels/3d/qhull6.hpp"
#include "kernels/3d/zc6.hpp"
#include "kernels/3d/zw6.hpp"
#include "kernels/registry_entries.hpp"
#include "predicates/mpfr_number.hpp"

namespace fc {

namespace {

using Kind = PrecisionChoice::Kind;
using Runner3 = std::function<Verdict(const Grasp3&, ClassifyStats&)>;

// The reduction kernels, templated over the number type, under the chosen policy.
template <class Kernel>
Runner3 bind_policy3(const PrecisionChoice& p) {
  const Kernel kernel;
  switch (p.kind) {
    case Kind::Double:
      return [kernel](const Grasp3& g, ClassifyStats&) { return evaluate3<precision::Double>(kernel, g); };
    case Kind::Interval:
      return [kernel](const Grasp3& g, ClassifyStats&) { return evaluate3<precision::Interval>(kernel, g); };
    case Kind::Exact:
      return [kernel](const Grasp3& g, ClassifyStats&) { return evaluate3<precision::Exact>(kernel, g); };
    case Kind::Filtered:
      return [kernel](const Grasp3& g, ClassifyStats& s) {
        return evaluate3<precision::Filtered>(kernel, g, &s.filter);
      };
    case Kind::Mpfr: {
      const int bits = p.bits;
      return [kernel, bits](const Grasp3& g, ClassifyStats&) {
        MpfrNumber<0>::set_precision(bits);  // per call: the classifier may move between threads
        return evaluate3<precision::Mpfr<0>>(kernel, g);
      };
    }
  }
  throw std::logic_error("unhandled precision");
}

const std::vector<Kind> kAllPrecisions = {Kind::Double, Kind::Interval, Kind::Exact, Kind::Filtered};
const std::vector<Kind> kDoubleOnly = {Kind::Double};
const char* const kLinearized =
    "a circular cone is replaced by its inscribed pyramid of --facets edges (default 16), a subset of it: "
    "a grasp in force closure only thanks to the rest of the cone is called not force closure";

struct Entry3 {
  KernelInfo info;
  std::function<Runner3(const PrecisionChoice&, const Kernel3Options&)> bind;
};

const std::vector<Entry3>& entries3() {
  static const std::vector<Entry3> table = {
      {{"ns", "Prop. 5 reduction to the contact plane (cones sliced exactly), then the paper's planar NS",
        "Paper Sec. 5 (Li et al.'s Prop. 5) with Algorithms 1-2; touching cones decided from the definition",
        kAllPrecisions, true, "", nullptr},
       [](const PrecisionChoice& p, const Kernel3Options&) { return bind_policy3<Ns3Kernel>(p); }},
      {{"ns-hom", "Prop. 5 reduction, then the division-free planar NS",
        "Paper Sec. 5 with the homogeneous planar NS (ours)", kAllPrecisions, true, "", nullptr},
       [](const PrecisionChoice& p, const Kernel3Options&) { return bind_policy3<Ns3HomogeneousKernel>(p); }},
      {{"hull-exact", "Exact reference in R^6: rank 6 and an exact LP (CGAL), circular cones sandwiched "
                      "between rational pyramids",
        "Positive spanning of the wrenches, decided exactly; shares nothing with the reduction", {Kind::Exact},
        false, "prints ? where the sandwich of a circular cone never decides (counted as undecided)", nullptr},
       [](const PrecisionChoice&, const Kernel3Options&) -> Runner3 {
         return [](const Grasp3& g, ClassifyStats&) { return hull_exact3d(g); };
       }},
      {{"gjk", "GJK in R^6 (Wolfe's active-set distance): is the origin in the hull of the wrenches?",
        "Paper Sec. 6 (Gilbert et al.)", kDoubleOnly, false,
        std::string("cannot tell boundary from interior; ") + kLinearized, nullptr},
       [](const PrecisionChoice&, const Kernel3Options& o) -> Runner3 {
         const int facets = o.facets;
         return [facets](const Grasp3& g, ClassifyStats&) { return verdict(gjk6_force_closure(g, facets)); };
       }},
      {{"zc", "Zheng-Chew numerical ray shooting in R^6, tolerance --epsilon", "Paper Sec. 6 (Zheng and Chew)",
        kDoubleOnly, false, std::string("a tolerance; ") + kLinearized, nullptr},
       [](const PrecisionChoice&, const Kernel3Options& o) -> Runner3 {
         const int facets = o.facets;
         const double eps = o.zc_epsilon;
         return [facets, eps](const Grasp3& g, ClassifyStats&) {
           return verdict(zc6_force_closure(g, facets, eps));
         };
       }},
      {{"zw", "Zhu-Wang Q distance in R^6, regular-simplex ruler, Q+ and Q- as LPs (GLPK)",
        "Paper Sec. 6 (Zhu and Wang)", kDoubleOnly, false, kLinearized, nullptr},
       [](const PrecisionChoice&, const Kernel3Options& o) -> Runner3 {
         const int facets = o.facets;
         return [facets](const Grasp3& g, ClassifyStats&) { return verdict(zw6_force_closure(g, facets)); };
       }},
      {{"qhull", "libqhull_r 6D hull of the wrenches, origin strictly inside every facet (GraspIt's test)",
        "Barber et al., Qhull; as GraspIt uses it", kDoubleOnly, false,
        std::string("a Qhull error counts as not force closure (--stats counts them); ") + kLinearized, nullptr},
       [](const PrecisionChoice&, const Kernel3Options& o) -> Runner3 {
         const int facets = o.facets;
         return [facets](const Grasp3& g, ClassifyStats& s) {
           const QhullResult r = qhull6_force_closure(g, facets);
           s.library_precision_errors += r.precision_error;
           return verdict(r.force_closure);
         };
       }},
      {{"lp", "GLPK feasibility LP: a strictly positive combination of the wrenches is zero, and rank 6",
        "Linear programming (GLPK simplex), the usual general-purpose test", kDoubleOnly, false,
        std::string("tolerances of the simplex and of the rank; ") + kLinearized, nullptr},
       [](const PrecisionChoice&, const Kernel3Options& o) -> Runner3 {
         const int facets = o.facets;
         return [facets](const Grasp3& g, ClassifyStats& s) {
           const Lp6Result r = lp6_force_closure(g, facets);
           s.library_precision_errors += r.library_error;
           return verdict(r.force_closure);
         };
       }},
  };
  return table;
}


}  // namespace

const std::vector<KernelInfo>& kernel3_catalog() {
  static const std::vector<KernelInfo> catalog = infos_of(entries3());
  return catalog;
}

const KernelInfo* find_kernel3(std::string_view name) { return find_in(kernel3_catalog(), name); }

std::string kernel3_names() { return names_of(kernel3_catalog()); }

Classifier3::Classifier3(std::string_view kernel, const PrecisionChoice& precision, const Kernel3Options& options)
    : info_(&checked_kernel(kernel3_catalog(), kernel, precision, "3D kernel")) {
  if (options.facets < kMinPyramidFacets || options.facets > kMaxPyramidFacets)
    throw std::invalid_argument("facets must be from " + std::to_string(kMinPyramidFacets) + " to " +
                                std::to_string(kMaxPyramidFacets));
  if (!(options.zc_epsilon > 0)) throw std::invalid_argument("epsilon must be a positive number");
  run_ = find_entry_in(entries3(), kernel)->bind(precision, options);
}

Verdict Classifier3::classify(const Grasp3& g) {
  const Verdict v = run_(g, stats_);
  ++stats_.grasps;
  stats_.force_closure += v == Verdict::ForceClosure;
  stats_.undecided += v == Verdict::Undecided;
  return v;
}

}  // namespace fc
