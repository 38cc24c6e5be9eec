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

#include "kernels/cone_grasp.hpp"
#include "predicates/semi_static_double.hpp"
#include "predicates/static_filter_double.hpp"

namespace fc {

namespace detail {

inline double plain_value(double v) { return v; }
inline double plain_value(const SemiStaticDouble& v) { return v.value(); }

// The power of two 2^-k taking m (the largest magnitude of a group) into
// [1, 2); ok becomes false when m is not in [2^-900, 2^1023) (zero,
// subnormal, tiny, huge, inf or NaN).
inline double unit_scale(double m, bool& ok) {
  std::uint64_t bits;
  std::memcpy(&bits, &m, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // m >= 0: no sign bit
  ok &= biased >= 1023 - 900 && biased <= 2045;
  const std::uint64_t scale_bits = static_cast<std::uint64_t>(2046 - biased) << 52;
  double s;
  std::memcpy(&s, &scale_bits, sizeof s);
  return s;
}

}  // namespace detail

// The static filter's grasp from a double (or semi-static) one; false, with
// `out` unspecified, if the filter's contract cannot be met.
template <class NT>
bool to_static_filter_grasp(const ConeGrasp<NT>& in, ConeGrasp<StaticFilterDouble>& out) {
  using detail::plain_value;
  double positions = 0, finite = 0;  // finite stays 0 unless some value is inf or NaN
  for (const auto& c : in.c) {
    const double x = plain_value(c.x), y = plain_value(c.y);
    positions = std::max({positions, std::fabs(x), std::fabs(y)});
    finite += x * 0.0 + y * 0.0;
  }
  bool ok = true;
  const double sp = detail::unit_scale(positions, ok);
  for (int i = 0; i < 3; ++i) {
    const auto& c = in.c[i];
    auto& o = out.c[i];
    const double lx = plain_value(c.lx), ly = plain_value(c.ly), rx = plain_value(c.rx), ry = plain_value(c.ry);
    finite += lx * 0.0 + ly * 0.0 + rx * 0.0 + ry * 0.0;
    const double sl = detail::unit_scale(std::max(std::fabs(lx), std::fabs(ly)), ok);
    const double sr = detail::unit_scale(std::max(std::fabs(rx), std::fabs(ry)), ok);
    o.x = plain_value(c.x) * sp;
    o.y = plain_value(c.y) * sp;
    o.lx = lx * sl;
    o.ly = ly * sl;
    o.rx = rx * sr;
    o.ry = ry * sr;
  }
  return ok && finite == 0.0;
}

// False when one of the four torques NS-hom's step 2 takes about contact 0
// (its default origin) is within the static bound, which is exactly when
// the static kernel would throw on it: the same expression in the same
// double operations. A zero torque (a dual point at infinity, a repeated
// contact) is the commonest degeneracy, and a C++ throw costs some twenty
// double builds of NS-hom, so the filtered policy asks this first.
inline bool static_torques_certain(const ConeGrasp<StaticFilterDouble>& g) {
  const auto& o = g.c[0];
  bool certain = true;
  for (int i = 1; i < 3; ++i) {
    const auto& c = g.c[i];
    const double dx = (c.x - o.x).value(), dy = (c.y - o.y).value();
    for (const double t : {dx * c.ly.value() - dy * c.lx.value(), dx * c.ry.value() - dy * c.rx.value()})
      certain &= t > StaticFilterDouble::kTorque || t < -StaticFilterDouble::kTorque;
  }
  return certain;
}

}  // namespace fc
