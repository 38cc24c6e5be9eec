// The input of the static filter (predicates/static_filter_double.hpp): the
// double grasp brought to unit size by powers of two, positions by one
// common factor so that the largest |coordinate| lies in [1, 2), each cone
// edge by its own to the same range. That keeps the verdict (a similarity of
// the positions, a positive factor per edge) and is exact on doubles (but for
// results below 2^-1022, see below), and it is what turns the error bounds
// into constants.
//
// Why the result meets the filter's input contract (|x~| < 2 with error
// <= 2^-51, |e~| < 2 with error <= 2^-47, errors against the exact grasp
// scaled by the same powers of two):
//  - a position is the input rational rounded to nearest: error <= u |x|
//    <= 2.01u < 2^-51 after scaling, or <= 2^-1075 before scaling when it
//    lands below 2^-1022;
//  - an edge given directly is rounded once, likewise; an edge from a normal,
//    lx = nx - mu ny (and the three others alike), is computed from rounded
//    nx, ny, mu with a product and a difference: error <= gamma_4 (|nx| +
//    mu |ny|) <= gamma_4 |l|_2 (Cauchy-Schwarz: |l|_2 = |n|_2 sqrt(1 + mu^2))
//    <= gamma_4 sqrt 2 max(|lx|, |ly|) < 11.4u < 2^-49 after scaling;
//  - the absolute terms (inputs or scaled values below 2^-1022, each off by
//    at most 2^-1075 before scaling) are multiplied by at most 2^900 here,
//    as every group's largest number must be at least 2^-900: at most
//    2^-175, inside the contract's margins. Larger groups, values that are
//    not finite and groups that are all zero are refused (the semi-static
//    stage takes them).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "kernels/cone_grasp.hpp"
#include "predicates/semi_static_double.hpp"
#include "predicates/static_filter_double.hpp"

namespace fc {

namespace detail {

inline double plain_value(double v) { return v; }
inline double plain_value(const SemiStaticDouble& v) { return v.value(); }

// The magnitude of v as its bits without the sign: for doubles, |a| < |b|
// iff these compare so as unsigned integers, and every NaN lies above inf,
// so the largest of a group is found in integer max operations and a value
// that is not finite makes its group's largest not finite too (no separate
// finiteness test, no fabs).
inline std::uint64_t magnitude_bits(double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits & ~(std::uint64_t{1} << 63);
}

// The power of two 2^-k taking m (the magnitude bits of a group's largest
// number) into [1, 2); ok becomes false when that number is not in
// [2^-900, 2^1023) (zero, subnormal, tiny, huge, inf or NaN).
inline double unit_scale(std::uint64_t m, bool& ok) {
  const int biased = static_cast<int>(m >> 52);
  ok &= biased >= 1023 - 900 && biased <= 2045;
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(2046 - biased) << 52;
  double s;
  std::memcpy(&s, &scale_bits, sizeof s);
  return s;
}

// The same for m given as a double (a group's largest |value|, as the
// vectorised batch lanes compute it). Without this overload a double would
// convert silently to the integer above by its value, not its bits.
inline double unit_scale(double m, bool& ok) { return unit_scale(magnitude_bits(m), ok); }

}  // namespace detail

// The static filter's grasp from a double (or semi-static) one, in either
// form of the static filter's number (throwing or flagging); false, with
// `out` unspecified, if the filter's contract cannot be met.
template <class NT, class U>
bool to_static_filter_grasp(const ConeGrasp<NT>& in, ConeGrasp<BasicStaticFilterDouble<U>>& out) {
  using detail::magnitude_bits;
  using detail::plain_value;
  std::uint64_t positions = 0;
  for (const auto& c : in.c)
    positions = std::max({positions, magnitude_bits(plain_value(c.x)), magnitude_bits(plain_value(c.y))});
  bool ok = true;
  const double sp = detail::unit_scale(positions, ok);
  for (int i = 0; i < 3; ++i) {
    const auto& c = in.c[i];
    auto& o = out.c[i];
    const double lx = plain_value(c.lx), ly = plain_value(c.ly), rx = plain_value(c.rx), ry = plain_value(c.ry);
    const double sl = detail::unit_scale(std::max(magnitude_bits(lx), magnitude_bits(ly)), ok);
    const double sr = detail::unit_scale(std::max(magnitude_bits(rx), magnitude_bits(ry)), ok);
    o.x = plain_value(c.x) * sp;
    o.y = plain_value(c.y) * sp;
    o.lx = lx * sl;
    o.ly = ly * sl;
    o.rx = rx * sr;
    o.ry = ry * sr;
  }
  return ok;
}

// A static-filter kernel (has_static_filter) that also declares
// `static constexpr bool static_filter_no_throw = true` may run on
// FlaggingStaticDouble: its control flow is finite and in range for any
// sequence of signs (predicates/static_filter_double.hpp argues it for
// NS-hom), so an uncertain sign costs a flag instead of a throw.
template <class Kernel, class = void>
struct has_no_throw_static_filter : std::false_type {};
template <class Kernel>
struct has_no_throw_static_filter<Kernel, std::void_t<decltype(Kernel::static_filter_no_throw)>>
    : std::bool_constant<Kernel::static_filter_no_throw> {};

}  // namespace fc
