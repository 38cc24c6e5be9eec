// evaluate<Policy>(kernel, grasp): the precision policies (kernels/
// policy_evaluation.hpp) for three-contact planar grasps. A kernel is a
// function object templated over the number type of a ConeGrasp; what this
// grasp kind adds is its rounding (to_cone_grasp), the static stage of the
// kernels that declare one (kernels/static_filter_grasp.hpp), the
// power-of-two rescale of the semi-static stage (kernels/unit_size.hpp) and
// the exact routes (fixed-width integers, GMP integers, rationals).
#pragma once

#include <optional>
#include <type_traits>

#include "corpus/grasp.hpp"
#include "kernels/cone_grasp.hpp"
#include "kernels/fixed_width_grasp.hpp"
#include "kernels/integer_cone_grasp.hpp"
#include "kernels/policy_evaluation.hpp"
#include "kernels/sized_integer_grasp.hpp"
#include "kernels/small_integer_grasp.hpp"
#include "kernels/static_filter_grasp.hpp"
#include "kernels/unit_size.hpp"
#include "kernels/verdict.hpp"
#include "predicates/precision.hpp"

namespace fc {

// Integers that fit a fixed width are decided on the stack, built from the
// input's limbs: in one 128-bit word where its odd parts are short
// (kernels/small_integer_grasp.hpp), else at the width its sizes call for
// (kernels/sized_integer_grasp.hpp); the GMP-built fixed-width stage
// (kernels/fixed_width_grasp.hpp) takes what those bounds refuse, GMP the rest.
template <class Kernel>
bool exact_force_closure(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
  if constexpr (is_exact_on_integers<Kernel>::value) {
    if (const std::optional<bool> small = small_integer_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *small;
    }
    if (const std::optional<bool> sized = sized_integer_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *sized;
    }
    if (const std::optional<bool> fixed = fixed_width_force_closure(kernel, g)) {
      count_stage(stats, FilterStage::ExactFixed);
      return *fixed;
    }
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_integer_cone_grasp(g));
  } else {
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_cone_grasp<Rational>(g));
  }
}

inline bool semi_static_range_ok(const ConeGrasp<SemiStaticDouble>& g) {
  return cones_in_semi_static_range(g.c, [](auto& c) -> auto& { return c; });
}

// The unit-size rescale of kernels/unit_size.hpp; false, leaving g
// unchanged, where it refuses.
inline bool rescale_to_unit_size(ConeGrasp<SemiStaticDouble>& g) {
  ConeGrasp<SemiStaticDouble> unit = g;
  if (!rescale_cones_to_unit_size(unit.c, [](auto& c) -> auto& { return c; })) return false;
  g = unit;
  return true;
}

// The three-contact planar grasp kind of PolicyEvaluation.
struct PlanarGrasps : WithoutOptionalStages {
  using Input = Grasp;
  template <class NT>
  static ConeGrasp<NT> rounded(const Grasp& g) {
    return to_cone_grasp<NT>(g);
  }
  // A division-free kernel's first double stage is the cheap semi-static
  // bound; any other kernel gets BoundedDouble.
  template <class Kernel>
  using filter_number_for = std::conditional_t<is_division_free<Kernel>::value, SemiStaticDouble, BoundedDouble>;
  struct Names {
    template <class Kernel>
    using filter_number = filter_number_for<Kernel>;
  };
  static constexpr bool bounded_after_uncertain = true;

  static bool in_semi_static_range(const ConeGrasp<SemiStaticDouble>& g) { return semi_static_range_ok(g); }
  static bool rescale_to_unit_size(ConeGrasp<SemiStaticDouble>& g) { return fc::rescale_to_unit_size(g); }

  template <class Kernel>
  static constexpr bool static_stage_for = has_static_filter<Kernel>::value;
  // The unit-size grasp in the kernel's static number type, run through
  // certified_run: FlaggingStaticDouble where the kernel allows the no-throw
  // protocol (an uncertain sign, mostly an exact zero on a degenerate grasp,
  // then costs a flag instead of a throw), else StaticFilterDouble.
  // Flattened: left to itself GCC keeps the kernel out of line here (behind
  // certified_run's handler), and the call, the copy of the dual
  // configuration and the lost scheduling made the stage cost about twice
  // the double kernel, which the callers' loops inline.
  template <class Kernel, class Fast>
  FC_FLATTEN static std::optional<bool> static_stage(const Kernel& kernel, const Fast& fast) {
    using NT = std::conditional_t<has_no_throw_static_filter<Kernel>::value, FlaggingStaticDouble, StaticFilterDouble>;
    ConeGrasp<NT> unit;
    if (!to_static_filter_grasp(fast, unit)) return std::nullopt;  // the semi-static stage tries next
    return certified_run(kernel, unit);
  }

  // Where the static bound fails the value is mostly an exact zero (a
  // degenerate grasp), which no inexact stage certifies: on small integers
  // the exact answer costs less than trying them (kernels/small_integer_grasp.hpp).
  template <class Kernel, class ExactGrasp>
  static std::optional<bool> exact_after_static(const Kernel& kernel, ExactGrasp&& exact) {
    if constexpr (is_exact_on_integers<Kernel>::value) return small_integer_force_closure(kernel, exact(), 127);
    return std::nullopt;
  }

  template <class Kernel>
  static bool exact(const Kernel& kernel, const Grasp& g, FilterStats* stats) {
    return exact_force_closure(kernel, g, stats);
  }
};

template <class Policy>
using Evaluate = PolicyEvaluation<PlanarGrasps, Policy>;

template <class Policy, class Kernel>
Verdict evaluate(const Kernel& kernel, const Grasp& g, FilterStats* stats = nullptr) {
  return Evaluate<Policy>::run(kernel, g, stats);
}

}  // namespace fc
