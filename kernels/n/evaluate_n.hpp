// evaluate_n<Policy>(kernel, grasp): the precision policies for N-contact
// kernels. The same contract as kernels/evaluate.hpp, whose Verdict,
// FilterStats and kernel traits (division_free, exact_on_integers) it
// uses: only the grasp type differs (an NGrasp, rounded by to_n_cone_grasp).
//   Double, Mpfr<B>  the kernel on the rounded input;
//   Interval         one rounding guard per evaluation; uncertain -> Undecided;
//   Exact            GMP integers when the kernel takes integer wrenches
//                    (integer_n_wrenches), else rationals;
//   Filtered         a division-free kernel first in SemiStaticDouble (when
//                    every input magnitude is in its safe range), any other
//                    in BoundedDouble; uncertain -> the exact build on the
//                    exact input, counted as a fallback.
#pragma once

#include <CGAL/FPU.h>

#include <type_traits>

#include "corpus/n/n_grasp.hpp"
#include "kernels/evaluate.hpp"
#include "kernels/n/n_cone_grasp.hpp"
#include "predicates/precision.hpp"

namespace fc {

template <class Kernel>
bool exact_force_closure_n(const Kernel& kernel, const NGrasp& g) {
  if constexpr (is_exact_on_integers<Kernel>::value) {
    return kernel(integer_n_wrenches(g));
  } else {
    return kernel(to_n_cone_grasp<Rational>(g));
  }
}

// The semi-static bound holds only for inputs of moderate magnitude; a grasp
// outside goes straight to the exact build.
inline bool semi_static_range_ok(const NConeGrasp<SemiStaticDouble>& g) {
  bool ok = true;
  for (const auto& k : g.c)
    for (const SemiStaticDouble* v : {&k.cone.x, &k.cone.y, &k.cone.lx, &k.cone.ly, &k.cone.rx, &k.cone.ry})
      ok &= SemiStaticDouble::in_safe_range(v->magnitude());
  return ok;
}

template <class Policy>
struct EvaluateN {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const NGrasp& g, FilterStats* = nullptr) {
    return verdict(kernel(to_n_cone_grasp<typename Policy::number>(g)));
  }
};

template <>
struct EvaluateN<precision::Exact> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const NGrasp& g, FilterStats* = nullptr) {
    return verdict(exact_force_closure_n(kernel, g));
  }
};

template <>
struct EvaluateN<precision::Interval> {
  template <class Kernel>
  static Verdict run(const Kernel& kernel, const NGrasp& g, FilterStats* = nullptr) {
    CGAL::Protect_FPU_rounding<true> upward;  // once per evaluation, not per operation
    try {
      return verdict(kernel(to_n_cone_grasp<fc::Interval>(g)));
    } catch (const Uncertain&) {
      return Verdict::Undecided;
    }
  }
};

template <>
struct EvaluateN<precision::Filtered> {
  template <class Kernel>
  using filter_number = std::conditional_t<is_division_free<Kernel>::value, SemiStaticDouble, BoundedDouble>;

  template <class Kernel>
  static Verdict run(const Kernel& kernel, const NGrasp& g, FilterStats* stats = nullptr) {
    return run_prepared(kernel, to_n_cone_grasp<filter_number<Kernel>>(g), g, stats);
  }
  // For callers that convert the input once (the benchmark): `fast` is
  // to_n_cone_grasp<filter_number<Kernel>>(g).
  template <class Kernel>
  static Verdict run_prepared(const Kernel& kernel, const NConeGrasp<filter_number<Kernel>>& fast, const NGrasp& g,
                              FilterStats* stats = nullptr) {
    if (stats) ++stats->evaluations;
    bool usable = true;
    if constexpr (is_division_free<Kernel>::value) usable = semi_static_range_ok(fast);
    if (usable) {
      try {
        return verdict(kernel(fast));
      } catch (const Uncertain&) {
      }
    }
    if (stats) ++stats->fallbacks;
    return verdict(exact_force_closure_n(kernel, g));
  }
};

template <class Policy, class Kernel>
Verdict evaluate_n(const Kernel& kernel, const NGrasp& g, FilterStats* stats = nullptr) {
  return EvaluateN<Policy>::run(kernel, g, stats);
}

}  // namespace fc
