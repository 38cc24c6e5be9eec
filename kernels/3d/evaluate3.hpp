// evaluate3<Policy>(kernel, grasp3): the 3D counterpart of evaluate.hpp, the
// one wrapper where an uncertain sign (fc::Uncertain) is caught. The kernel is
// a function object templated over the number type of a Grasp3View
// (kernels/3d/ns3.hpp); the rounding of the input happens in
// to_grasp3_view<NT>.
//   Double    taken at face value.
//   Interval  CGAL::Interval_nt, one rounding guard per evaluation;
//             uncertain -> Undecided.
//   Exact     rationals (and CORE::Expr where slice roots enter).
//   Filtered  BoundedDouble (certified, roots included); uncertain -> the
//             exact build on the exact input; fallbacks counted.
//   Mpfr<B>   MpfrNumber<B> (B = 0: the thread's run-time precision, set by
//             the caller with MpfrNumber<0>::set_precision).
#pragma once

#include <CGAL/FPU.h>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/grasp3_view.hpp"
#include "kernels/evaluate.hpp"
#include "predicates/precision.hpp"

namespace fc {

template <class Policy>
struct Evaluate3 {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp3& g, FilterStats* = nullptr) {
    return verdict(kernel(to_grasp3_view<typename Policy::number>(g)));
  }
};

template <>
struct Evaluate3<precision::Interval> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp3& g, FilterStats* = nullptr) {
    CGAL::Protect_FPU_rounding<true> upward;  // once per evaluation, not per operation
    try {
      return verdict(kernel(to_grasp3_view<fc::Interval>(g)));
    } catch (const Uncertain&) {
      return Verdict::Undecided;
    }
  }
};

template <>
struct Evaluate3<precision::Filtered> {
  using filter_number = BoundedDouble;

  template <class Kernel>
  static Verdict run(const Kernel& kernel, const Grasp3& g, FilterStats* stats = nullptr) {
    return run_prepared(kernel, to_grasp3_view<filter_number>(g), g, stats);
  }
  // For callers (benchmarks, campaigns) that convert the input once: `fast`
  // is to_grasp3_view<filter_number>(g).
  template <class Kernel>
  static Verdict run_prepared(const Kernel& kernel, const Grasp3View<filter_number>& fast, const Grasp3& g,
                              FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    try {
      return verdict(kernel(fast));
    } catch (const Uncertain&) {
    }
    if (stats) ++stats->fallbacks;
    return verdict(kernel(to_grasp3_view<Rational>(g)));
  }
};

template <class Policy, class Kernel>
Verdict evaluate3(const Kernel& kernel, const Grasp3& g, FilterStats* stats = nullptr) {
  return Evaluate3<Policy>::run(kernel, g, stats);
}

}  // namespace fc
