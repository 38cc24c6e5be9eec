// The number types the precision policies instantiate kernels with, and how an
// exact rational input enters each of them:
//   double         rounded to nearest (with correct subnormal rounding);
//   Interval_nt    the tightest interval enclosing the rational;
//   BoundedDouble  rounded to nearest, radius = the rounding error's bound;
//   SemiStaticDouble rounded to nearest, magnitude = |value| (one rounding
//                  budgeted per input);
//   mpq_class      exactly;
//   mpz_class      only through kernels/integer_cone_grasp.hpp (exact, scaled);
//   MpfrNumber<B>  rounded to nearest at B bits.
#pragma once

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>
#include <gmpxx.h>

#include <cmath>
#include <limits>

#include "predicates/bounded_double.hpp"
#include "predicates/mpfr_number.hpp"
#include "predicates/semi_static_double.hpp"
#include "predicates/sign.hpp"

namespace fc {

using Interval = CGAL::Interval_nt<false>;  // needs a Protect_FPU_rounding guard
using Rational = mpq_class;

inline int sign(const Rational& x) { return sgn(x); }
inline int sign(const mpz_class& x) { return sgn(x); }

inline int sign(const Interval& x) {
  if (x.inf() > 0) return 1;
  if (x.sup() < 0) return -1;
  if (x.inf() == 0 && x.sup() == 0) return 0;
  throw Uncertain();
}

// Round to nearest double, ties to even, subnormals rounded once (not twice
// as mpq_get_d, which truncates, or a naive 53-bit MPFR round would).
double nearest_double(const Rational& q);

template <class NT>
NT from_rational(const Rational& q);

template <>
inline double from_rational<double>(const Rational& q) { return nearest_double(q); }

template <>
inline Rational from_rational<Rational>(const Rational& q) { return q; }

template <>
inline Interval from_rational<Interval>(const Rational& q) {
  auto p = CGAL::to_interval(q);
  return Interval(p.first, p.second);
}

// Is q exactly a double? q = A 2^E with A odd is one iff |A| < 2^53 and
// A 2^E lies in double's range: E >= -1074 (the least subnormal's bit) and
// E + bits(A) <= 1024 (below 2^1024). Decided from the sizes and trailing
// zeros of q's numerator and denominator, which GMP reads in place: no
// Rational is built (the old test, Rational(d) == q, allocated one per
// input). A canonical q has a positive denominator coprime to its
// numerator, so q is a dyadic number iff its denominator is a power of two.
inline bool is_exactly_double(const Rational& q) {
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_sgn(num) == 0) return true;
  const auto den_bits = static_cast<long>(mpz_sizeinbase(den, 2));
  if (static_cast<long>(mpz_scan1(den, 0)) != den_bits - 1) return false;  // not a power of two
  const auto num_zeros = static_cast<long>(mpz_scan1(num, 0));
  const long odd_bits = static_cast<long>(mpz_sizeinbase(num, 2)) - num_zeros;
  const long exponent = num_zeros - (den_bits - 1);
  return odd_bits <= 53 && exponent >= -1074 && exponent + odd_bits <= 1024;
}

template <>
inline BoundedDouble from_rational<BoundedDouble>(const Rational& q) {
  const double d = nearest_double(q);
  // Beyond double's range: no enclosure, so every sign is uncertain (and
  // Rational(inf) would raise SIGFPE inside GMP).
  if (!std::isfinite(d)) return BoundedDouble(d, std::numeric_limits<double>::infinity());
  if (is_exactly_double(q)) return BoundedDouble(d);  // then d == q: q is its own nearest
  return BoundedDouble(d, BoundedDouble::u * std::fabs(d) + BoundedDouble::eta);
}

// The semi-static bound assumes each input is off by at most u relative. A
// nonzero number that rounds to 0 (below 2^-1075) breaks that: it would pass
// as an exact zero of magnitude 0. Its magnitude is therefore the least
// subnormal, below SemiStaticDouble::kSafeMin, and so is every value computed
// from it that it could dominate: the filtered policy's range check sends
// such a grasp to the exact stage (found by the verdict-agreement fuzzer).
template <>
inline SemiStaticDouble from_rational<SemiStaticDouble>(const Rational& q) {
  const double d = nearest_double(q);
  if (d == 0 && sgn(q) != 0) return SemiStaticDouble(0.0, std::numeric_limits<double>::denorm_min());
  return SemiStaticDouble(d);
}

namespace detail {
template <class NT> struct is_mpfr : std::false_type {};
template <int B> struct is_mpfr<MpfrNumber<B>> : std::true_type {};
}  // namespace detail

template <class NT>
NT from_rational(const Rational& q) {
  static_assert(detail::is_mpfr<NT>::value, "no rounding rule for this number type");
  return NT(q);
}

}  // namespace fc
