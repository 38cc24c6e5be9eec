// evaluate3<Policy>(kernel, grasp3): the precision policies (kernels/
// policy_evaluation.hpp, where an uncertain sign is caught) for three 3D
// contacts. The kernel is a function object templated over the number type
// of a Grasp3View (kernels/3d/ns3.hpp); the rounding of the input happens in
// to_grasp3_view<NT>.
//   Double    taken at face value.
//   Interval  CGAL::Interval_nt, one rounding guard per evaluation;
//             uncertain -> Undecided.
//   Exact     rationals (and CORE::Expr where slice roots enter).
//   Filtered  for the reduction kernels, first the static reduction
//             (kernels/3d/static_filter_grasp3.hpp: a cone certainly missing
//             the contact plane settles the grasp); then the semi-static
//             reduction, then BoundedDouble (certified, roots
//             included) where the semi-static stage cannot be used;
//             uncertain -> the exact build on the exact input; stages and
//             fallbacks counted.
//   Mpfr<B>   MpfrNumber<B> (B = 0: the thread's run-time precision, set by
//             the caller with MpfrNumber<0>::set_precision).
#pragma once

#include <CGAL/FPU.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>

#include "corpus/3d/grasp3.hpp"
#include "kernels/3d/grasp3_view.hpp"
#include "kernels/3d/static_filter_grasp3.hpp"
#include "kernels/policy_evaluation.hpp"
#include "kernels/verdict.hpp"
#include "predicates/precision.hpp"

namespace fc {

// The exact input brought near unit size by powers of two, which keeps the
// verdict (positions by one common factor, each normal and edge by its own)
// and is exact in rationals. Why: CORE::Expr, which decides the planar test
// of circular slices, keeps a double estimate of each value, and with
// positions near 2^+-600 those estimates underflow; CORE then writes a
// warning to a file `Core_Diagnostics` in the working directory and exits
// the process if it cannot. A kernel must do neither, so the exact build
// never hands CORE numbers that far from 1.
inline long binary_exponent(const mpq_class& q) {
  if (sgn(q) == 0) return LONG_MIN;
  return static_cast<long>(mpz_sizeinbase(q.get_num_mpz_t(), 2)) -
         static_cast<long>(mpz_sizeinbase(q.get_den_mpz_t(), 2));
}

inline Grasp3 rescaled_to_unit_size(const Grasp3& in) {
  Grasp3 g = in;
  auto largest = [](const Vec3Q& v, long e) {
    for (const mpq_class& x : v) e = std::max(e, binary_exponent(x));
    return e;
  };
  auto scale = [](Vec3Q& v, long e) {
    if (e == LONG_MIN || e == 0) return;
    for (mpq_class& x : v) {
      if (e > 0) mpq_div_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(e));
      else mpq_mul_2exp(x.get_mpq_t(), x.get_mpq_t(), static_cast<mp_bitcnt_t>(-e));
    }
  };
  long positions = LONG_MIN;
  for (const Contact3& c : g.contacts) positions = largest(c.p, positions);
  for (Contact3& c : g.contacts) {
    scale(c.p, positions);
    if (c.form == Contact3::Form::Circular) scale(c.n, largest(c.n, LONG_MIN));
    for (Vec3Q& e : c.edges) scale(e, largest(e, LONG_MIN));
  }
  return g;
}

// The semi-static bound holds only while every input magnitude is 0 or in
// [2^-100, 2^100] (predicates/semi_static_double.hpp).
inline bool semi_static_range_ok(const Grasp3View<SemiStaticDouble>& g) {
  bool ok = true;
  auto check = [&](const Vector3<SemiStaticDouble>& x) {
    for (int k = 0; k < 3; ++k) ok &= SemiStaticDouble::in_safe_range(x[k].magnitude());
  };
  for (const auto& c : g.c) {
    check(c.p);
    if (c.form == Contact3::Form::Circular) {
      check(c.n);
      ok &= SemiStaticDouble::in_safe_range(c.mu.magnitude());
    } else {
      for (const auto& e : c.edges) check(e);
    }
  }
  return ok;
}

// The verdict is unchanged when every position is multiplied by one
// positive number and each normal or edge by its own: by powers of two this
// is exact on normal doubles, and the semi-static magnitudes scale with it.
// Brings the largest position coordinate, and the largest coordinate of
// each normal and edge, into [1, 2), in place; false if some number is not
// finite, is subnormal or an input that rounded to zero, or would become
// subnormal (then the bound would miss a rounding).
inline bool rescale_to_unit_size(Grasp3View<SemiStaticDouble>& g) {
  bool exact = true;
  auto largest_exponent = [&](const Vector3<SemiStaticDouble>& x, int current) {
    for (int k = 0; k < 3; ++k) {
      const double m = x[k].magnitude();
      exact &= std::isfinite(x[k].value()) && (m == 0.0 || std::isnormal(m));
      if (m != 0.0) current = std::max(current, std::ilogb(m));
    }
    return current;
  };
  auto scale = [&](Vector3<SemiStaticDouble>& x, int by) {
    for (int k = 0; k < 3; ++k) {
      const double m = std::ldexp(x[k].magnitude(), by);
      exact &= m == 0.0 || std::isnormal(m);
      x[k] = SemiStaticDouble(std::ldexp(x[k].value(), by), m);
    }
  };
  constexpr int none = -100000;
  int positions = none;
  for (const auto& c : g.c) positions = largest_exponent(c.p, positions);
  for (auto& c : g.c) {
    if (positions != none) scale(c.p, -positions);
    if (c.form == Contact3::Form::Circular) {
      const int e = largest_exponent(c.n, none);
      if (e != none) scale(c.n, -e);
    } else {
      for (auto& edge : c.edges) {
        const int e = largest_exponent(edge, none);
        if (e != none) scale(edge, -e);
      }
    }
  }
  return exact;
}

// The 3D grasp kind of PolicyEvaluation. Filtered: the reduction (a
// polynomial computation) with semi-static bounds, the roots and the planar
// test in BoundedDouble certified from them (kernels/3d/reduction3.hpp,
// lift); inputs beyond the semi-static range that powers of two cannot bring
// into it go through BoundedDouble throughout; a sign the semi-static stage
// leaves uncertain reruns the exact build (BoundedDouble would rarely do
// better on the same near-degenerate reduction).
struct Grasps3 : WithoutOptionalStages {
  using Input = Grasp3;
  template <class NT>
  static Grasp3View<NT> rounded(const Grasp3& g) {
    return to_grasp3_view<NT>(g);
  }
  template <class Kernel>
  using filter_number_for = SemiStaticDouble;
  struct Names {
    using filter_number = SemiStaticDouble;
  };
  static constexpr bool bounded_after_uncertain = false;

  // The static stage (kernels/3d/static_filter_grasp3.hpp) for the kernels
  // that decide by the reduction; it throws nothing, and leaves the planar
  // test and every sign it cannot certify to the semi-static stage.
  template <class Kernel>
  static constexpr bool static_stage_for = is_reduction3_kernel<Kernel>::value;
  template <class Kernel>
  static std::optional<bool> static_stage(const Kernel&, const Grasp3View<SemiStaticDouble>& fast) {
    return static_reduction3_verdict(fast);
  }
  // No cheap exact route: what the static bounds leave is mostly a tangent
  // cone or a near-collinear grasp, which the semi-static stage often still
  // certifies.
  template <class Kernel, class ExactGrasp>
  static std::optional<bool> exact_after_static(const Kernel&, ExactGrasp&&) {
    return std::nullopt;
  }

  static bool in_semi_static_range(const Grasp3View<SemiStaticDouble>& g) { return semi_static_range_ok(g); }
  static bool rescale_to_unit_size(Grasp3View<SemiStaticDouble>& g) { return fc::rescale_to_unit_size(g); }

  template <class Kernel>
  static bool exact(const Kernel& kernel, const Grasp3& g, FilterStats* stats) {
    count_stage(stats, FilterStage::ExactGmp);
    return kernel(to_grasp3_view<Rational>(rescaled_to_unit_size(g)));
  }
};

template <class Policy>
using Evaluate3 = PolicyEvaluation<Grasps3, Policy>;

template <class Policy, class Kernel>
Verdict evaluate3(const Kernel& kernel, const Grasp3& g, FilterStats* stats = nullptr) {
  return Evaluate3<Policy>::run(kernel, g, stats);
}

}  // namespace fc
