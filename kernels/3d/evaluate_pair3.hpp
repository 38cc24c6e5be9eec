// evaluate_pair3<Policy>(a, b): the pair test of kernels/3d/pair_pruning.hpp
// under a precision policy, the one place where its uncertain signs are
// caught (as evaluate3 does for the triple kernels):
//   Double, Mpfr<B>  taken at face value;
//   Interval         an uncertain sign keeps the pair (SetsMeet): pruning
//                    may only drop what it has proven droppable;
//   Exact            rationals, CORE::Expr for circular boundaries;
//   Filtered         BoundedDouble (certified, square roots included);
//                    uncertain -> the exact build; fallbacks counted.
// The *_prepared forms take the contacts already converted (the study
// converts each contact once, not once per pair).
#pragma once

#include <CGAL/FPU.h>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/grasp3_view.hpp"
#include "kernels/3d/pair_pruning.hpp"
#include "kernels/evaluate.hpp"
#include "predicates/precision.hpp"

namespace fc {

template <class Policy>
struct EvaluatePair3 {
  static PairCase run(const Contact3& a, const Contact3& b, FilterStats* = nullptr) {
    using NT = typename Policy::number;
    return prune_pair(to_contact3_view<NT>(a), to_contact3_view<NT>(b));
  }
};

template <>
struct EvaluatePair3<precision::Interval> {
  static PairCase run(const Contact3& a, const Contact3& b, FilterStats* = nullptr) {
    CGAL::Protect_FPU_rounding<true> upward;
    try {
      return prune_pair(to_contact3_view<fc::Interval>(a), to_contact3_view<fc::Interval>(b));
    } catch (const Uncertain&) {
      return PairCase::SetsMeet;
    }
  }
};

template <>
struct EvaluatePair3<precision::Filtered> {
  static PairCase run(const Contact3& a, const Contact3& b, FilterStats* stats = nullptr) {
    return run_prepared(to_contact3_view<BoundedDouble>(a), to_contact3_view<BoundedDouble>(b), a, b, stats);
  }
  static PairCase run_prepared(const Contact3View<BoundedDouble>& fa, const Contact3View<BoundedDouble>& fb,
                               const Contact3& a, const Contact3& b, FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    try {
      return prune_pair(fa, fb);
    } catch (const Uncertain&) {
    }
    if (stats) ++stats->fallbacks;
    return EvaluatePair3<precision::Exact>::run(a, b);
  }
};

template <class Policy>
PairCase evaluate_pair3(const Contact3& a, const Contact3& b, FilterStats* stats = nullptr) {
  return EvaluatePair3<Policy>::run(a, b, stats);
}

}  // namespace fc
