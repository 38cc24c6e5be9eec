// Eigen::NumTraits for the number types the 3D kernels do vector algebra in
// (Eigen::Matrix<NT, 3, 1>). CGAL already provides them for Interval_nt and
// CORE::Expr; double is Eigen's own. The traits only tell Eigen how to treat
// the type (not an integer, needs construction, rough operation costs); the
// 3D kernels use nothing from Eigen that depends on a precision (no
// epsilon-based comparisons, no decompositions), so epsilon() is 0 for the
// exact type and the unit roundoff for the floating ones.
#pragma once

#include <Eigen/Core>
#include <gmpxx.h>

#include "predicates/bounded_double.hpp"
#include "predicates/mpfr_number.hpp"
#include "predicates/semi_static_double.hpp"

namespace fc::detail {

// Traits shared by the non-builtin number types below.
template <class T, int Add, int Mul>
struct ScalarNumTraits {
  using Real = T;
  using NonInteger = T;
  using Nested = T;
  using Literal = T;
  enum {
    IsInteger = 0,
    IsSigned = 1,
    IsComplex = 0,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = Add,
    MulCost = Mul
  };
  static inline int digits10() { return 0; }
};

}  // namespace fc::detail

namespace Eigen {

template <>
struct NumTraits<mpq_class> : fc::detail::ScalarNumTraits<mpq_class, 150, 100> {
  static inline Real epsilon() { return 0; }
  static inline Real dummy_precision() { return 0; }
};

template <>
struct NumTraits<fc::BoundedDouble> : fc::detail::ScalarNumTraits<fc::BoundedDouble, 4, 6> {
  static inline Real epsilon() { return fc::BoundedDouble::u; }
  static inline Real dummy_precision() { return fc::BoundedDouble::u; }
};

template <>
struct NumTraits<fc::SemiStaticDouble> : fc::detail::ScalarNumTraits<fc::SemiStaticDouble, 2, 2> {
  static inline Real epsilon() { return fc::BoundedDouble::u; }
  static inline Real dummy_precision() { return fc::BoundedDouble::u; }
};

template <int Bits>
struct NumTraits<fc::MpfrNumber<Bits>> : fc::detail::ScalarNumTraits<fc::MpfrNumber<Bits>, 50, 50> {
  static inline fc::MpfrNumber<Bits> epsilon() { return fc::MpfrNumber<Bits>(0); }
  static inline fc::MpfrNumber<Bits> dummy_precision() { return fc::MpfrNumber<Bits>(0); }
};

}  // namespace Eigen
