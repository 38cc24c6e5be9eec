// CORE::Expr (CGAL's header-only CORE library) as the exact number type of
// the 3D kernels wherever a square root enters: a circular cone's slice by
// the contact plane has edges r ± sqrt(E) k with rational r, k, E, and the
// planar test's signs are then signs of expressions in up to three distinct
// square roots. CORE decides them exactly: a floating-point filter first,
// and for a sign it cannot separate from zero, a root separation bound
// beyond which the value is provably zero. Rounding a root would not be
// exact, and squaring each predicate by hand would need one derivation per
// predicate of the planar test.
//
// The choice was measured (kernels/3d/ns3.hpp records the figures).
#pragma once

#include <CGAL/CORE_Expr.h>
#include <gmpxx.h>

#include <type_traits>

#include "predicates/number_types.hpp"

namespace fc {

// A template on purpose: CORE declares its own non-template
// CORE::sign(const Expr&), which argument-dependent lookup finds from inside
// the kernels' templates; a non-template fc::sign of the same signature
// would make every such call ambiguous. Overload resolution prefers CORE's
// non-template, and qualified calls fc::sign(x) reach this one; both give
// the exact sign.
template <class T, std::enable_if_t<std::is_same<T, CORE::Expr>::value, int> = 0>
int sign(const T& x) {
  return x.sign();
}

template <>
inline CORE::Expr from_rational<CORE::Expr>(const Rational& q) {
  return CORE::Expr(CORE::BigRat(q.get_mpq_t()));
}

inline CORE::Expr square_root(const CORE::Expr& x) { return CORE::sqrt(x); }

}  // namespace fc
