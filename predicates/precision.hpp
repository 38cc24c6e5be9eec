// Precision policies: compile-time types that say which number type a kernel
// is instantiated with and what an uncertain sign means.
//
//   Double      IEEE double; every sign is taken at face value.
//   Interval    CGAL::Interval_nt; an uncertain sign makes the verdict
//               Undecided. One rounding-mode guard per evaluation.
//   Exact       GMP rationals; always right.
//   Filtered    stages, each certified, the next tried on an uncertain sign:
//               the static filter (static_filter_double.hpp, NS-hom), the
//               semi-static bound (division-free kernels), BoundedDouble
//               (certified midpoint-radius arithmetic in round-to-nearest),
//               then the exact instantiation on the exact input (fixed-width
//               integers where they fit, GMP otherwise). Right, and fast
//               where the input is not degenerate. kernels/evaluate.hpp
//               counts which stage decided.
//   Mpfr<Bits>  MPFR at exactly Bits bits (0: the thread's run-time setting).
//
// kernels/evaluate.hpp turns a kernel and a policy into a verdict.
#pragma once

#include "predicates/number_types.hpp"

namespace fc::precision {


struct Double {
  using number = double;
  static constexpr const char* name = "double";
};
struct Interval {
  using number = fc::Interval;
  static constexpr const char* name = "interval";
};
struct Exact {
  using number = Rational;
  static constexpr const char* name = "exact";
};
struct Filtered {
  using number = BoundedDouble;
  using exact_number = Rational;
  static constexpr const char* name = "filtered";
};
template <int Bits>
struct Mpfr {
  using number = MpfrNumber<Bits>;
  static constexpr const char* name = "mpfr";
};

}  // namespace fc::precision
