// fc::square_root(x) for every number type the 3D kernels instantiate with a
// square root in them (the edges of a circular cone's slice by the contact
// plane are r ± sqrt(E) k). The argument is always a value whose sign the
// caller has already certified positive; each floating type rounds as its
// other operations do, and the certified types keep their guarantee:
//   double            std::sqrt, correctly rounded;
//   Interval          CGAL's sqrt (outward rounded; needs the guard);
//   BoundedDouble     the rounded root with a certified radius (below);
//   MpfrNumber<B>     rounded to nearest at B bits;
//   CORE::Expr        the exact algebraic number (core_expr.hpp).
// There is none for mpq_class on purpose: an exact build cannot round a
// root, and the exact 3D path switches to CORE::Expr instead.
#pragma once

#include <cmath>

#include "predicates/number_types.hpp"

namespace fc {

inline double square_root(double x) { return std::sqrt(x); }

inline Interval square_root(const Interval& x) {
  if (!(x.inf() > 0)) throw Uncertain();  // CGAL would clamp a negative bound to 0
  return CGAL::sqrt(x);
}

// For every t in [v - r, v + r] with t >= 0,
//   |sqrt(t) - sqrt(v)| = |t - v| / (sqrt(t) + sqrt(v)) <= r / sqrt(v),
// so r / s bounds the propagated error, s = fl(sqrt(v)) within (1 + u) of
// sqrt(v); the factor (1 + 4u) covers that and the rounding of r / s. The
// root's own rounding adds u s. An enclosure that reaches 0 is uncertain: the
// root's derivative is unbounded there. Overflowed or NaN inputs end as an
// infinite or NaN radius, which sign() refuses.
inline BoundedDouble square_root(const BoundedDouble& x) {
  const double v = x.value(), r = x.radius();
  if (!(v > r)) throw Uncertain();
  const double s = std::sqrt(v);
  return BoundedDouble(s, r / s * (1 + 4 * BoundedDouble::u) + BoundedDouble::u * s + BoundedDouble::eta);
}

template <int Bits>
MpfrNumber<Bits> square_root(const MpfrNumber<Bits>& x) {
  return sqrt(x);
}

}  // namespace fc
