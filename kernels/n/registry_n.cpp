#include "kernels/n/registry_n.hpp"

#include <stdexcept>

#include "kernels/n/evaluate_n.hpp"
#include "kernels/n/ns_n.hpp"
#include "kernels/n/references_n.hpp"
#include "kernels/registry_entries.hpp"

namespace fc {
namespace {

using Kind = PrecisionChoice::Kind;

template <class Kernel>
NRunner bind_policy_n(const PrecisionChoice& p, Kernel kernel = Kernel{}) {
  switch (p.kind) {
    case Kind::Double:
      return [kernel](const NGrasp& g, ClassifyStats&) { return evaluate_n<precision::Double>(kernel, g); };
    case Kind::Interval:
      return [kernel](const NGrasp& g, ClassifyStats&) { return evaluate_n<precision::Interval>(kernel, g); };
    case Kind::Exact:
      return [kernel](const NGrasp& g, ClassifyStats&) { return evaluate_n<precision::Exact>(kernel, g); };
    case Kind::Filtered:
      return [kernel](const NGrasp& g, ClassifyStats& s) {
        return evaluate_n<precision::Filtered>(kernel, g, &s.filter);
      };
    case Kind::Mpfr: {
      const int bits = p.bits;
      return [kernel, bits](const NGrasp& g, ClassifyStats&) {
        MpfrNumber<0>::set_precision(bits);  // per call: the runner may move between threads
        return evaluate_n<precision::Mpfr<0>>(kernel, g);
      };
    }
  }
  throw std::logic_error("unhandled precision");
}

struct EntryN {
  KernelInfo info;
  std::function<NRunner(const PrecisionChoice&)> bind;
};

const std::vector<Kind> kAllPrecisions = {Kind::Double, Kind::Interval, Kind::Exact, Kind::Filtered};

const std::vector<EntryN>& entries() {
  static const std::vector<EntryN> table = {
      {{"ns-n", "NS for N contacts: two division-free dual hulls, no separating line (O(N log N))",
        "Paper Sec. 3.4 (ours: homogeneous dual points; the README, N contacts)", kAllPrecisions, true, "",
        nullptr},
       [](const PrecisionChoice& p) { return bind_policy_n<NsNKernel>(p); }},
      {{"hull-exact", "Exact reference: 3D convex hull of all the wrenches, origin strictly inside",
        "Paper Sec. 4.1.7 (CGAL convex_hull_3 over exact rationals)", {Kind::Exact}, false, "", nullptr},
       [](const PrecisionChoice&) -> NRunner {
         return [](const NGrasp& g, ClassifyStats&) { return verdict(hull_exact_n_force_closure(g)); };
       }},
      {{"qhull", "libqhull_r hull of all the wrenches, origin inside every facet (GraspIt's check)",
        "Barber et al., Qhull; as used by GraspIt (options Pp n Qx C-0.0001)", {Kind::Double}, false,
        "a Qhull precision error is reported as not force closure (counted in --stats)", nullptr},
       [](const PrecisionChoice&) -> NRunner {
         return [](const NGrasp& g, ClassifyStats& s) {
           const QhullResult r = qhull_n_force_closure(to_n_cone_grasp<double>(g));
           s.library_precision_errors += r.precision_error;
           return verdict(r.force_closure);
         };
       }},
      {{"lp", "GLPK: rank 3 and a strictly positive combination of the wrenches equal to zero",
        "Linear programming (GLPK simplex), the textbook positive-span test", {Kind::Double}, false,
        "a rank threshold (1e-10 relative) and GLPK's tolerances decide boundary grasps", nullptr},
       [](const PrecisionChoice&) -> NRunner {
         return [](const NGrasp& g, ClassifyStats& s) {
           const LpNResult r = lp_n_force_closure(to_n_cone_grasp<double>(g));
           s.library_precision_errors += r.library_error;
           return verdict(r.force_closure);
         };
       }},
  };
  return table;
}

}  // namespace

const std::vector<KernelInfo>& n_kernel_catalog() {
  static const std::vector<KernelInfo> catalog = infos_of(entries());
  return catalog;
}

const KernelInfo* find_n_kernel(std::string_view name) { return find_in(n_kernel_catalog(), name); }

NRunner bind_n_kernel(std::string_view name, const PrecisionChoice& precision) {
  checked_kernel(n_kernel_catalog(), name, precision, "N-contact kernel");
  return find_entry_in(entries(), name)->bind(precision);
}

}  // namespace fc
