// evaluate_n<Policy>(kernel, grasp): the precision policies (kernels/
// policy_evaluation.hpp, where an uncertain sign is caught and the filter's
// stages are counted) for N-contact kernels. What this grasp kind adds:
//   rounding      to_n_cone_grasp (kernels/n/n_cone_grasp.hpp);
//   semi-static   a division-free kernel's first stage, on the input brought
//                 to unit size by powers of two when it is beyond the
//                 semi-static range (kernels/unit_size.hpp: positions by one
//                 common 2^a, each edge by its own 2^b, the argument of the
//                 three-contact stage, which holds for any number of
//                 contacts); any other kernel starts in BoundedDouble;
//   certified     after an uncertain semi-static run of a kernel that takes
//                 its signs through ns-n's point predicates: each uncertain
//                 predicate decided alone exactly (kernels/n/certified_n.hpp);
//   exact         integer wrenches (integer_n_wrenches) for a kernel that
//                 takes them: fixed-width stack integers when their bit
//                 lengths fit (kernels/n/fixed_width_n.hpp), else GMP;
//                 other kernels: rationals.
#pragma once

#include <optional>
#include <type_traits>

#include "corpus/n/n_grasp.hpp"
#include "kernels/n/certified_n.hpp"
#include "kernels/n/fixed_width_n.hpp"
#include "kernels/n/n_cone_grasp.hpp"
#include "kernels/policy_evaluation.hpp"
#include "kernels/unit_size.hpp"
#include "kernels/verdict.hpp"
#include "predicates/precision.hpp"

namespace fc {

template <class Kernel>
bool exact_force_closure_n(const Kernel& kernel, const NGrasp& g, FilterStats* stats = nullptr) {
  if constexpr (is_exact_on_integers<Kernel>::value) {
    if (const std::optional<bool> fixed = fixed_width_n_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *fixed;
    }
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(integer_n_wrenches(g));
  } else {
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_n_cone_grasp<Rational>(g));
  }
}

inline bool semi_static_range_ok(const NConeGrasp<SemiStaticDouble>& g) {
  return cones_in_semi_static_range(g.c, [](auto& k) -> auto& { return k.cone; });
}

// The unit-size rescale of kernels/unit_size.hpp, in place; false where it
// refuses (g is then partly scaled: the filtered policy scales a copy).
inline bool rescale_to_unit_size(NConeGrasp<SemiStaticDouble>& g) {
  return rescale_cones_to_unit_size(g.c, [](auto& k) -> auto& { return k.cone; });
}

// The N-contact grasp kind of PolicyEvaluation.
struct NGrasps : WithoutOptionalStages {
  using Input = NGrasp;
  template <class NT>
  static NConeGrasp<NT> rounded(const NGrasp& g) {
    return to_n_cone_grasp<NT>(g);
  }
  template <class Kernel>
  using filter_number_for = std::conditional_t<is_division_free<Kernel>::value, SemiStaticDouble, BoundedDouble>;
  struct Names {
    template <class Kernel>
    using filter_number = filter_number_for<Kernel>;
  };
  // After an uncertain semi-static sign the grasp goes to the exact stages:
  // at large N a BoundedDouble rerun costs several double runs and rarely
  // certifies what the semi-static bound could not.
  static constexpr bool bounded_after_uncertain = false;

  static bool in_semi_static_range(const NConeGrasp<SemiStaticDouble>& g) { return semi_static_range_ok(g); }
  static bool rescale_to_unit_size(NConeGrasp<SemiStaticDouble>& g) { return fc::rescale_to_unit_size(g); }

  // After an uncertain semi-static run, the same run with each uncertain
  // predicate decided alone exactly (kernels/n/certified_n.hpp).
  template <class Kernel>
  static constexpr bool certified_stage_for = certifies_predicates<Kernel>::value;
  template <class Kernel>
  static std::optional<bool> certified_stage(const Kernel& kernel, const NConeGrasp<SemiStaticDouble>& semi_static,
                                             const NGrasp& g) {
    return certified_force_closure(kernel, semi_static, g);
  }

  template <class Kernel>
  static bool exact(const Kernel& kernel, const NGrasp& g, FilterStats* stats) {
    return exact_force_closure_n(kernel, g, stats);
  }
};

template <class Policy>
using EvaluateN = PolicyEvaluation<NGrasps, Policy>;

template <class Policy, class Kernel>
Verdict evaluate_n(const Kernel& kernel, const NGrasp& g, FilterStats* stats = nullptr) {
  return EvaluateN<Policy>::run(kernel, g, stats);
}

}  // namespace fc
